//! 4D meshes: vertices, edges, polygonal faces and cells, and the generators that make them.
//!
//! Pure: no GPU, no file IO. Construction validates every index.

mod alternation;
mod cell_marks;
mod cell_shape;
mod coxeter;
mod diminish;
pub mod equation;
mod export;
mod grand_antiprism;
mod library;
mod mesh4;
mod names;
pub mod net;
mod off;
mod off_types;
mod oogl;
mod orbits;
mod products;
mod read;
mod section;
mod section_files;
mod section_star;
mod snub;
mod star;
mod synthetic;
mod tesseract;
mod wythoff;

pub use alternation::{Alternation, check as check_alternation};
pub use cell_marks::{ShownElements, shown_elements, shown_vertices};
pub use cell_shape::{CellShape, Promise, promised as promised_cell_shape};
pub use coxeter::Diagram;
pub use export::{ExportError, MeshFormat, write_nskel4};
pub use grand_antiprism::grand_antiprism;
pub use library::{LibraryEntry, library, matches as library_matches};
pub use mesh4::{
    CELL_HIDDEN, CELL_HIGHLIGHTED, Mesh4, MeshError, Part, cell_type_color, face_edges,
};
pub use names::{
    BOWERS_NAMES, MESH_EXTENSIONS, NAMED_MESHES, NamedMesh, PRODUCT_EXAMPLES, builtin_names,
    has_mesh_extension, looks_like_diagram, looks_like_file, looks_like_mesh_header,
    looks_like_product, named_mesh, shown_name,
};
pub use off::{MAX_ELEMENTS, OffError, OffKind, parse_off4, write_4off};
pub use oogl::{
    Base, Dim, Keyword, OoglError, OoglMesh, Reading, Resolve, first_keyword, parse_keyword,
    parse_oogl,
};
pub use orbits::{OrbitSummary, Orbits};
pub use products::{
    HopfBase, MAX_GENERATED_VERTICES, clifford_torus, duoprism, hopf_fibration, torus_knot,
};
pub use read::{ReadError, read};
pub use section::{SECTION_EPSILON, Section, SectionError, SectionFace, section};
pub use section_files::{section_obj, section_off, section_stl};
pub use snub::snub_24_cell;
pub use star::{STAR_POLYCHORA, StarPolychoron, density, schlafli_diagram};
pub use synthetic::random_edges;
pub use tesseract::tesseract;
pub use wythoff::wythoff;

/// Checks a built-in name, diagram or product without building it (cheap enough to run
/// on every keystroke).
pub fn check_name(name: &str) -> Result<(), MeshError> {
    names::Builtin::parse(name).map(|_| ())
}

/// The Coxeter–Dynkin diagram a built-in name, alias, Schläfli symbol or diagram stands
/// for; `None` for products, files and the forms that have none.
#[must_use]
pub fn diagram_of(name: &str) -> Option<Diagram> {
    match names::Builtin::parse(name).ok()? {
        names::Builtin::Named(m) => Diagram::parse(m.diagram).ok(),
        names::Builtin::Diagram(d) | names::Builtin::HalfForm(d, _) => Some(d),
        _ => None,
    }
}

/// A built-in mesh by name: a regular polychoron's name or alias, a product such as
/// `duoprism:5,7`, or a diagram like `x5o3o3x`.
pub fn builtin(name: &str) -> Result<Mesh4, MeshError> {
    match names::Builtin::parse(name)? {
        // The hand-made tesseract keeps its vertex order (and so the golden images).
        names::Builtin::Named(m) if m.name == "tesseract" => Ok(tesseract()),
        names::Builtin::Named(m) => Ok(wythoff(&Diagram::parse(m.diagram)?)?.renamed(m.name)),
        names::Builtin::Product(p) => p.build(),
        names::Builtin::Diagram(d) => wythoff(&d),
        names::Builtin::GrandAntiprism => grand_antiprism(),
        names::Builtin::Snub24Cell => snub_24_cell(),
        names::Builtin::HalfForm(d, name) => Ok(wythoff(&d)?.renamed(&name)),
        names::Builtin::Equation(text) => equation::build(&text),
    }
}
