//! 4D meshes: vertices, edges, polygonal faces and cells, and the generators that make them.
//!
//! Pure: no GPU, no file IO. Construction validates every index.

mod coxeter;
mod mesh4;
mod synthetic;
mod tesseract;
mod wythoff;

pub use coxeter::Diagram;
pub use mesh4::{Mesh4, MeshError};
pub use synthetic::random_edges;
pub use tesseract::tesseract;
pub use wythoff::wythoff;

/// The six convex regular polychora by name, with their diagrams.
pub const REGULAR: [(&str, &str); 6] = [
    ("5-cell", "x3o3o3o"),
    ("tesseract", "x4o3o3o"),
    ("16-cell", "o4o3o3x"),
    ("24-cell", "x3o4o3o"),
    ("120-cell", "x5o3o3o"),
    ("600-cell", "o5o3o3x"),
];

/// The names of the built-in meshes, for the CLI and the mesh panel.
pub const BUILTIN_NAMES: &[&str] = &[
    "5-cell",
    "tesseract",
    "16-cell",
    "24-cell",
    "120-cell",
    "600-cell",
];

/// A built-in mesh by name: a regular polychoron's name, or a diagram like `x5o3o3x`.
pub fn builtin(name: &str) -> Result<Mesh4, MeshError> {
    let lower = name.trim().to_ascii_lowercase();
    let lower = match lower.as_str() {
        "8-cell" | "hypercube" => "tesseract".to_owned(),
        "simplex" | "pentachoron" => "5-cell".to_owned(),
        other => other.to_owned(),
    };
    if lower == "tesseract" {
        return Ok(tesseract());
    }
    if let Some((regular, diagram)) = REGULAR.iter().find(|(n, _)| *n == lower) {
        let mesh = wythoff(&Diagram::parse(diagram)?)?;
        return Ok(mesh.renamed(regular));
    }
    if lower.chars().next().is_some_and(|c| c == 'x' || c == 'o') && lower.len() >= 7 {
        return wythoff(&Diagram::parse(&lower)?);
    }
    Err(MeshError::UnknownName(name.to_owned()))
}
