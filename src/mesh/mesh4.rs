//! [`Mesh4`]: the general 4D mesh type every generator and file reader produces.

use glam::Vec4;

/// Why a mesh could not be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MeshError {
    /// An edge or face names a vertex that does not exist.
    #[error("{what} {index} refers to vertex {vertex}, but there are only {count} vertices")]
    VertexOutOfRange {
        /// "edge" or "face".
        what: &'static str,
        /// Which edge or face.
        index: usize,
        /// The bad vertex index.
        vertex: u32,
        /// How many vertices there are.
        count: usize,
    },
    /// A cell names a face that does not exist.
    #[error("cell {index} refers to face {face}, but there are only {count} faces")]
    FaceOutOfRange {
        /// Which cell.
        index: usize,
        /// The bad face index.
        face: u32,
        /// How many faces there are.
        count: usize,
    },
    /// A face with fewer than three vertices.
    #[error("face {index} has {len} vertices; a face needs at least 3")]
    DegenerateFace {
        /// Which face.
        index: usize,
        /// Its vertex count.
        len: usize,
    },
    /// An edge from a vertex to itself.
    #[error("edge {index} joins vertex {vertex} to itself")]
    LoopEdge {
        /// Which edge.
        index: usize,
        /// The vertex.
        vertex: u32,
    },
    /// NaN or infinite coordinates.
    #[error("vertex {index} has a NaN or infinite coordinate")]
    NonFinite {
        /// Which vertex.
        index: usize,
    },
    /// More elements than 32-bit indices can address.
    #[error("too many vertices ({0}) for 32-bit indices")]
    TooLarge(usize),
    /// A built-in name that does not exist.
    #[error(
        "unknown mesh {0:?}; built-in meshes: {names}, or a Coxeter-Dynkin diagram like x4o3o3o",
        names = super::BUILTIN_NAMES.join(", ")
    )]
    UnknownName(String),
    /// Parameters a generator cannot use.
    #[error("{0}")]
    BadParameters(String),
    /// A diagram that cannot be read or has no polytope.
    #[error("bad diagram {text:?}: {why}")]
    BadDiagram {
        /// The text given.
        text: String,
        /// What is wrong.
        why: String,
    },
}

/// A 4D mesh: vertices, edges (vertex pairs), polygonal faces (vertex cycles) and cells
/// (sets of faces). Every index is valid; build it with [`Mesh4::new`].
#[derive(Clone, Debug, PartialEq)]
pub struct Mesh4 {
    name: String,
    vertices: Vec<Vec4>,
    edges: Vec<[u32; 2]>,
    faces: Vec<Vec<u32>>,
    cells: Vec<Vec<u32>>,
}

impl Mesh4 {
    /// Checks every index and coordinate, then builds the mesh.
    pub fn new(
        name: impl Into<String>,
        vertices: Vec<Vec4>,
        edges: Vec<[u32; 2]>,
        faces: Vec<Vec<u32>>,
        cells: Vec<Vec<u32>>,
    ) -> Result<Self, MeshError> {
        let n = vertices.len();
        if u32::try_from(n).is_err() {
            return Err(MeshError::TooLarge(n));
        }
        if let Some(index) = vertices.iter().position(|v| !v.is_finite()) {
            return Err(MeshError::NonFinite { index });
        }
        let check = |what, index, vertex: u32| {
            if vertex as usize >= n {
                Err(MeshError::VertexOutOfRange {
                    what,
                    index,
                    vertex,
                    count: n,
                })
            } else {
                Ok(())
            }
        };
        for (i, &[a, b]) in edges.iter().enumerate() {
            check("edge", i, a)?;
            check("edge", i, b)?;
            if a == b {
                return Err(MeshError::LoopEdge {
                    index: i,
                    vertex: a,
                });
            }
        }
        for (i, face) in faces.iter().enumerate() {
            if face.len() < 3 {
                return Err(MeshError::DegenerateFace {
                    index: i,
                    len: face.len(),
                });
            }
            for &v in face {
                check("face", i, v)?;
            }
        }
        for (i, cell) in cells.iter().enumerate() {
            if let Some(&face) = cell.iter().find(|&&f| f as usize >= faces.len()) {
                return Err(MeshError::FaceOutOfRange {
                    index: i,
                    face,
                    count: faces.len(),
                });
            }
        }
        Ok(Self {
            name: name.into(),
            vertices,
            edges,
            faces,
            cells,
        })
    }

    /// The same mesh under another name.
    #[must_use]
    pub fn renamed(mut self, name: &str) -> Self {
        name.clone_into(&mut self.name);
        self
    }

    /// The mesh's name, for the UI.
    #[must_use]
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The vertices.
    #[must_use]
    pub fn vertices(&self) -> &[Vec4] {
        &self.vertices
    }

    /// The edges, as vertex index pairs.
    #[must_use]
    pub fn edges(&self) -> &[[u32; 2]] {
        &self.edges
    }

    /// The faces, each a cycle of vertex indices.
    #[must_use]
    pub fn faces(&self) -> &[Vec<u32>] {
        &self.faces
    }

    /// The cells, each a list of face indices.
    #[must_use]
    pub fn cells(&self) -> &[Vec<u32>] {
        &self.cells
    }

    /// The largest distance of a vertex from the origin.
    #[must_use]
    pub fn circumradius(&self) -> f32 {
        self.vertices.iter().map(|v| v.length()).fold(0.0, f32::max)
    }

    /// The same mesh scaled about the origin so its circumradius is 1 (unchanged if all
    /// vertices are at the origin).
    #[must_use]
    pub fn scaled_to_unit(mut self) -> Self {
        let r = self.circumradius();
        if r > 0.0 {
            for v in &mut self.vertices {
                *v /= r;
            }
        }
        self
    }

    /// The faces cut into triangles (fans from each face's first vertex).
    #[must_use]
    pub fn triangles(&self) -> Vec<[u32; 3]> {
        self.faces
            .iter()
            .flat_map(|f| (1..f.len() - 1).map(move |i| [f[0], f[i], f[i + 1]]))
            .collect()
    }
}
