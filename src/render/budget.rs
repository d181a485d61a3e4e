//! What a mesh needs on the GPU, counted from the mesh before anything is built, against
//! the device's limit on one buffer: a mesh whose cell layers do not fit is drawn without
//! them (and says so); one whose plain edges, faces or vertices do not fit is refused.

use super::RenderError;
use crate::mesh::Mesh4;

/// Bytes of one vec4 of f32.
const VEC4: u64 = 16;

/// The bytes of each buffer [`super::GpuMesh`] uploads for a mesh.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MeshBudget {
    /// Edge instances: two ends and a colour.
    pub edges: u64,
    /// Vertex positions.
    pub points: u64,
    /// Face triangles: three corners, a colour and two cells' normals.
    pub triangles: u64,
    /// The baseline's edge indices.
    pub line_indices: u64,
    /// Cell triangles: three corners, centroid, normal, type, colour.
    pub cell_triangles: u64,
    /// Cell edges (at most): two ends, centroid, normal, type.
    pub cell_edges: u64,
}

/// What fits: the cell layers or not.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MeshPlan {
    /// The cell layers (shrink, culling, per-type colour) are uploaded.
    pub cells: bool,
}

impl MeshBudget {
    /// Counts `mesh`'s buffers.
    #[must_use]
    pub fn of(mesh: &Mesh4) -> Self {
        let n = |x: usize| x as u64;
        let faces = mesh.faces();
        let triangles_of: Vec<u64> = (0..faces.len())
            .map(|f| n(mesh.face_triangle_count(f)))
            .collect();
        let (mut cell_tris, mut cell_edges) = (0u64, 0u64);
        for cell in mesh.cells() {
            for &f in cell {
                if let Some(face) = faces.get(f as usize) {
                    cell_tris += triangles_of[f as usize];
                    cell_edges += n(face.len());
                }
            }
        }
        Self {
            edges: n(mesh.edges().len()) * 3 * VEC4,
            points: n(mesh.vertices().len()) * VEC4,
            triangles: triangles_of.iter().sum::<u64>() * 6 * VEC4,
            line_indices: n(mesh.edges().len()) * 8,
            cell_triangles: cell_tris * 7 * VEC4,
            cell_edges: cell_edges * 5 * VEC4,
        }
    }

    /// Which layers fit buffers of at most `max_buffer` bytes; an error naming the layer
    /// when a plain one does not.
    pub fn plan(&self, max_buffer: u64) -> Result<MeshPlan, RenderError> {
        for (layer, bytes) in [
            ("edges", self.edges),
            ("vertices", self.points),
            ("faces", self.triangles),
            ("edge indices", self.line_indices),
        ] {
            if bytes > max_buffer {
                return Err(RenderError::MeshTooLarge {
                    layer,
                    bytes,
                    limit: max_buffer,
                });
            }
        }
        Ok(MeshPlan {
            cells: self.cell_triangles <= max_buffer && self.cell_edges <= max_buffer,
        })
    }

    /// A note for the user when the cell layers are left out.
    #[must_use]
    pub fn cells_note(&self, max_buffer: u64) -> String {
        format!(
            "cells are drawn without shrink, culling or per-type colour: their {} MiB do not fit \
             this GPU's {} MiB buffers",
            self.cell_triangles.max(self.cell_edges) >> 20,
            max_buffer >> 20
        )
    }
}
