//! 4D meshes: vertices, edges, polygonal faces and cells, and the generators that make them.
//!
//! Pure: no GPU, no file IO. Construction validates every index.

mod coxeter;
mod mesh4;
mod off;
mod oogl;
mod products;
mod synthetic;
mod tesseract;
mod wythoff;

pub use coxeter::Diagram;
pub use mesh4::{Mesh4, MeshError, Part};
pub use off::{MAX_ELEMENTS, OffError, OffKind, parse_off4, write_4off};
pub use oogl::{
    Base, Dim, Keyword, OoglError, OoglMesh, Reading, first_keyword, parse_keyword, parse_oogl,
};
pub use products::{
    HopfBase, MAX_GENERATED_VERTICES, clifford_torus, duoprism, hopf_fibration, torus_knot,
};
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

/// The prisms over the Platonic solids, as Wythoff diagrams with a 2 branch.
pub const PLATONIC_PRISMS: [(&str, &str); 5] = [
    ("tetrahedral-prism", "x3o3o2x"),
    ("cubic-prism", "x4o3o2x"),
    ("octahedral-prism", "o4o3x2x"),
    ("dodecahedral-prism", "x5o3o2x"),
    ("icosahedral-prism", "o5o3x2x"),
];

/// The names of the built-in meshes, for the CLI and the mesh panel.
pub const BUILTIN_NAMES: &[&str] = &[
    "5-cell",
    "tesseract",
    "16-cell",
    "24-cell",
    "120-cell",
    "600-cell",
    "tetrahedral-prism",
    "cubic-prism",
    "octahedral-prism",
    "dodecahedral-prism",
    "icosahedral-prism",
    "duoprism:5,7",
    "clifford-torus:32,32",
    "hopf:latitude,12",
    "hopf:grid,4",
    "torus-knot:2,3",
];

/// `name:a,b` → (name, [a, b]).
fn parameters(text: &str) -> Option<(&str, Vec<&str>)> {
    let (name, args) = text.split_once(':')?;
    Some((name.trim(), args.split(',').map(str::trim).collect()))
}

fn numbers<T: std::str::FromStr>(name: &str, args: &[&str], n: usize) -> Result<Vec<T>, MeshError> {
    if args.len() != n {
        return Err(MeshError::BadParameters(format!(
            "{name} takes {n} numbers after the colon, got {}",
            args.len()
        )));
    }
    args.iter()
        .map(|a| {
            a.parse::<T>().map_err(|_| {
                MeshError::BadParameters(format!("{name}: {a:?} is not a whole number"))
            })
        })
        .collect()
}

fn parametric(name: &str, args: &[&str]) -> Result<Mesh4, MeshError> {
    match name {
        "duoprism" => {
            let v = numbers::<usize>(name, args, 2)?;
            duoprism(v[0], v[1])
        }
        "clifford-torus" | "flat-torus" => {
            let v = numbers::<usize>(name, args, 2)?;
            clifford_torus(v[0], v[1])
        }
        "torus-knot" => {
            let v = numbers::<u32>(name, args, 2)?;
            let segments = 64usize.saturating_mul(v[0] as usize + v[1] as usize);
            torus_knot(v[0], v[1], segments)
        }
        "hopf" => match args.first().copied() {
            Some("latitude") => {
                let v = numbers::<usize>(name, &args[1..], 1)?;
                hopf_fibration(
                    HopfBase::Latitude {
                        latitude: 0.5,
                        count: v[0],
                    },
                    96,
                )
            }
            Some("grid") => {
                let v = numbers::<usize>(name, &args[1..], 1)?;
                hopf_fibration(HopfBase::Grid { n: v[0] }, 96)
            }
            _ => Err(MeshError::BadParameters(
                "hopf takes latitude,N or grid,N".into(),
            )),
        },
        _ => Err(MeshError::UnknownName(name.to_owned())),
    }
}

/// Checks a built-in name, diagram or product without building it (cheap enough to run
/// on every keystroke).
pub fn check_name(name: &str) -> Result<(), MeshError> {
    let lower = name.trim().to_ascii_lowercase();
    if let Some((n, args)) = parameters(&lower) {
        return match n {
            "duoprism" | "clifford-torus" | "flat-torus" | "torus-knot" => {
                numbers::<usize>(n, &args, 2).map(|_| ())
            }
            "hopf" if matches!(args.first().copied(), Some("latitude" | "grid")) => {
                numbers::<usize>(n, &args[1..], 1).map(|_| ())
            }
            _ => Err(MeshError::UnknownName(name.to_owned())),
        };
    }
    let known = ["tesseract", "8-cell", "hypercube", "simplex", "pentachoron"];
    if known.contains(&lower.as_str())
        || REGULAR
            .iter()
            .chain(&PLATONIC_PRISMS)
            .any(|(n, _)| *n == lower)
    {
        return Ok(());
    }
    if lower.starts_with(['x', 'o']) && lower.len() >= 7 {
        return Diagram::parse(&lower).map(|_| ());
    }
    Err(MeshError::UnknownName(name.to_owned()))
}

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
    if let Some((name, args)) = parameters(&lower) {
        return parametric(name, &args);
    }
    if let Some((regular, diagram)) = REGULAR
        .iter()
        .chain(&PLATONIC_PRISMS)
        .find(|(n, _)| *n == lower)
    {
        let mesh = wythoff(&Diagram::parse(diagram)?)?;
        return Ok(mesh.renamed(regular));
    }
    if lower.chars().next().is_some_and(|c| c == 'x' || c == 'o') && lower.len() >= 7 {
        return wythoff(&Diagram::parse(&lower)?);
    }
    Err(MeshError::UnknownName(name.to_owned()))
}
