//! Which file format can hold a mesh, and writing it: Stella4D's 4OFF for meshes whose
//! edges all lie on faces, Geomview's `nSKEL 4` for edges with no faces (curves, knots,
//! fibrations). A mesh neither holds whole is refused, naming the format that would do,
//! so every export reads back as the mesh it was.

use std::fmt::Write as _;

use super::Mesh4;

/// A 4D mesh file format Hyperarc writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MeshFormat {
    /// Stella4D's `4OFF`: vertices, faces, cells (`.4off`, `.off`).
    Off4,
    /// Geomview's `nSKEL 4`: vertices and polylines (`.skel`).
    Skel4,
}

/// Why a mesh was not exported.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ExportError {
    /// The file name's extension names no format written.
    #[error(
        "{0:?} names no 4D mesh format: use .4off or .off (Stella4D's 4OFF: faces and cells) \
         or .skel (Geomview's nSKEL 4: edges)"
    )]
    UnknownExtension(String),
    /// The format cannot hold all of the mesh.
    #[error("{mesh} cannot be written as {format}: {why}; export it as {instead}")]
    DoesNotFit {
        /// The mesh's name.
        mesh: String,
        /// The format asked for.
        format: &'static str,
        /// What would be lost.
        why: String,
        /// The format to use.
        instead: &'static str,
    },
}

impl MeshFormat {
    /// The format a file name asks for, by its extension (any case).
    pub fn from_path(path: &std::path::Path) -> Result<Self, ExportError> {
        let ext = path
            .extension()
            .map(|e| e.to_string_lossy().to_ascii_lowercase())
            .unwrap_or_default();
        match ext.as_str() {
            "4off" | "off" => Ok(Self::Off4),
            "skel" => Ok(Self::Skel4),
            _ => Err(ExportError::UnknownExtension(
                path.file_name()
                    .map_or_else(String::new, |n| n.to_string_lossy().into_owned()),
            )),
        }
    }

    /// The format's name in messages.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Off4 => "4OFF",
            Self::Skel4 => "nSKEL 4",
        }
    }

    /// The file's text, or why the format cannot hold `mesh`.
    pub fn write(self, mesh: &Mesh4) -> Result<String, ExportError> {
        let refuse = |why: String, instead: &'static str| ExportError::DoesNotFit {
            mesh: mesh.name().to_owned(),
            format: self.name(),
            why,
            instead,
        };
        match self {
            Self::Off4 => {
                let loose = loose_edges(mesh);
                if loose > 0 {
                    return Err(refuse(
                        format!(
                            "{loose} of its {} edges lie on no face, and 4OFF keeps only the \
                             edges of faces",
                            mesh.edges().len()
                        ),
                        ".skel (nSKEL 4)",
                    ));
                }
                Ok(super::write_4off(mesh))
            }
            Self::Skel4 => {
                if !mesh.faces().is_empty() {
                    return Err(refuse(
                        format!(
                            "it has {} faces, and SKEL holds only edges",
                            mesh.faces().len()
                        ),
                        ".4off",
                    ));
                }
                Ok(write_nskel4(mesh))
            }
        }
    }
}

/// How many edges lie on no face.
fn loose_edges(mesh: &Mesh4) -> usize {
    let on_faces: std::collections::HashSet<(u32, u32)> = mesh
        .faces()
        .iter()
        .flat_map(|f| super::face_edges(f))
        .map(|[a, b]| (a.min(b), a.max(b)))
        .collect();
    mesh.edges()
        .iter()
        .filter(|[a, b]| !on_faces.contains(&(*a.min(b), *a.max(b))))
        .count()
}

/// Geomview's `nSKEL 4`: the vertices, then each edge as a two-vertex polyline (with its
/// colour when the mesh has edge colours).
#[must_use]
pub fn write_nskel4(mesh: &Mesh4) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "nSKEL 4\n# {}", mesh.name().replace(['\n', '\r'], " "));
    let _ = writeln!(out, "{} {}", mesh.vertices().len(), mesh.edges().len());
    for v in mesh.vertices() {
        let _ = writeln!(out, "{} {} {} {}", v.x, v.y, v.z, v.w);
    }
    for (i, [a, b]) in mesh.edges().iter().enumerate() {
        let _ = write!(out, "2 {a} {b}");
        if let Some([r, g, bl, al]) = mesh.edge_colors().get(i) {
            let _ = write!(out, " {r} {g} {bl} {al}");
        }
        out.push('\n');
    }
    out
}
