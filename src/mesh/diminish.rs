//! A polytope less some of its vertices, the step the snub 24-cell and the grand
//! antiprism share: the kept vertices renumbered, the edges among them, and each cell's
//! corners.

use std::collections::BTreeSet;

use glam::Vec4;

use super::Mesh4;

/// What is left of a mesh once some vertices are removed.
pub(super) struct Kept {
    /// Each old vertex's new index (`u32::MAX` for a removed one).
    pub index: Vec<u32>,
    /// The kept vertices, in their old order.
    pub vertices: Vec<Vec4>,
    /// The edges between kept vertices, renumbered.
    pub edges: Vec<[u32; 2]>,
    removed: Vec<bool>,
}

impl Kept {
    /// `mesh` less the vertices `removed` marks.
    pub(super) fn new(mesh: &Mesh4, removed: Vec<bool>) -> Self {
        let mut index = vec![u32::MAX; mesh.vertices().len()];
        let mut vertices = Vec::new();
        for (i, v) in mesh.vertices().iter().enumerate() {
            if !removed[i] {
                index[i] = vertices.len() as u32;
                vertices.push(*v);
            }
        }
        let edges = mesh
            .edges()
            .iter()
            .filter(|e| e.iter().all(|&v| !removed[v as usize]))
            .map(|e| e.map(|v| index[v as usize]))
            .collect();
        Self {
            index,
            vertices,
            edges,
            removed,
        }
    }

    /// Whether old vertex `v` is kept.
    pub(super) fn kept(&self, v: u32) -> bool {
        !self.removed[v as usize]
    }

    /// Old vertices, renumbered.
    pub(super) fn renumber(&self, vs: &[u32]) -> Vec<u32> {
        vs.iter().map(|&v| self.index[v as usize]).collect()
    }
}

/// The corners of cell `cell` of `mesh` (old indices).
pub(super) fn corners(mesh: &Mesh4, cell: &[u32]) -> BTreeSet<u32> {
    cell.iter()
        .flat_map(|&f| mesh.faces()[f as usize].iter().copied())
        .collect()
}
