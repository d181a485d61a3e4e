//! What the user's cell marks leave of the plain layers. The cells' own layers read each
//! cell's mark in the shader; the plain faces, edges and vertex dots are drawn once each
//! for the whole mesh, so the ones that only hidden cells hold are left out when it is
//! uploaded, and the picture keeps its look (drawn cell by cell, every shared edge was
//! drawn once per cell: thicker and darker).

use std::collections::HashMap;

use super::{CELL_HIDDEN, Mesh4};

/// Which plain elements are drawn: for each face, edge and vertex of the mesh, false only
/// when some cell holds it and every cell holding it is hidden.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ShownElements {
    /// Per face.
    pub faces: Vec<bool>,
    /// Per edge.
    pub edges: Vec<bool>,
    /// Per vertex.
    pub vertices: Vec<bool>,
}

/// How a cell shows what it holds: 1 hidden, 2 shown. An element no cell holds stays at 0;
/// one is drawn unless its level is 1 (only hidden cells hold it).
fn level(mesh: &Mesh4, cell: usize) -> u8 {
    if mesh.cell_mark(cell) & CELL_HIDDEN != 0 {
        1
    } else {
        2
    }
}

/// The plain elements that stay, or `None` when no cell is hidden (every one is drawn):
/// found once when the marks are set ([`Mesh4::with_cell_marks`]).
#[must_use]
pub fn shown_elements(mesh: &Mesh4) -> Option<&ShownElements> {
    mesh.shown()
}

/// Works out [`shown_elements`] from the cells' marks.
pub(super) fn find_shown(mesh: &Mesh4) -> Option<ShownElements> {
    let cells = mesh.cells();
    if !(0..cells.len()).any(|i| mesh.cell_mark(i) & CELL_HIDDEN != 0) {
        return None;
    }
    let faces = mesh.faces();
    let mut face_level = vec![0u8; faces.len()];
    for (i, cell) in cells.iter().enumerate() {
        let l = level(mesh, i);
        for &f in cell {
            if let Some(x) = face_level.get_mut(f as usize) {
                *x = (*x).max(l);
            }
        }
    }
    let mut vertex_level = vec![0u8; mesh.vertices().len()];
    let mut side_level: HashMap<(u32, u32), u8> = HashMap::new();
    for (f, face) in faces.iter().enumerate() {
        // A drawn face (held by a shown cell, or by none) keeps its corners and sides.
        let l = if face_level[f] == 1 { 1 } else { 2 };
        for (k, &v) in face.iter().enumerate() {
            if let Some(x) = vertex_level.get_mut(v as usize) {
                *x = (*x).max(l);
            }
            let w = face[(k + 1) % face.len()];
            let side = side_level.entry((v.min(w), v.max(w))).or_insert(0);
            *side = (*side).max(l);
        }
    }
    let edges = mesh
        .edges()
        .iter()
        .map(|&[a, b]| side_level.get(&(a.min(b), a.max(b))).copied() != Some(1))
        .collect();
    Some(ShownElements {
        faces: face_level.into_iter().map(|l| l != 1).collect(),
        edges,
        vertices: vertex_level.into_iter().map(|l| l != 1).collect(),
    })
}

/// For each vertex of `mesh`, whether its dot is drawn (see [`shown_elements`]).
#[must_use]
pub fn shown_vertices(mesh: &Mesh4) -> Option<Vec<bool>> {
    shown_elements(mesh).map(|s| s.vertices.clone())
}
