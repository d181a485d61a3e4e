//! 4D meshes: vertices, edges, polygonal faces and cells, and the generators that make them.
//!
//! Pure: no GPU, no file IO. Construction validates every index.

mod mesh4;
mod synthetic;
mod tesseract;

pub use mesh4::{Mesh4, MeshError};
pub use synthetic::random_edges;
pub use tesseract::tesseract;

/// The names of the built-in meshes, for the CLI and the mesh panel.
pub const BUILTIN_NAMES: &[&str] = &["tesseract"];

/// A built-in mesh by name.
pub fn builtin(name: &str) -> Result<Mesh4, MeshError> {
    match name.trim().to_ascii_lowercase().as_str() {
        "tesseract" | "8-cell" | "hypercube" => Ok(tesseract()),
        _ => Err(MeshError::UnknownName(name.to_owned())),
    }
}
