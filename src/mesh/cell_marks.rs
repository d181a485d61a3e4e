//! What the user's cell marks leave of the plain layers: which vertices still belong to a
//! cell that is drawn. The cells' own layers read each cell's mark in the shader; the
//! vertex dots are one layer for the whole mesh, so the ones that only hidden cells hold
//! are left out when it is uploaded.

use super::{CELL_HIDDEN, Mesh4};

/// Whether any cell of `mesh` is marked (hidden or highlighted): the picture then draws
/// its faces and edges cell by cell, whatever the style.
#[must_use]
pub fn any_cell_marked(mesh: &Mesh4) -> bool {
    (0..mesh.cells().len()).any(|i| mesh.cell_mark(i) != 0)
}

/// For each vertex of `mesh`, whether a dot is drawn for it: false only for a vertex that
/// some cell holds and every cell holding it is hidden. `None` when no cell is hidden
/// (every vertex is drawn).
#[must_use]
pub fn shown_vertices(mesh: &Mesh4) -> Option<Vec<bool>> {
    let cells = mesh.cells();
    if !(0..cells.len()).any(|i| mesh.cell_mark(i) & CELL_HIDDEN != 0) {
        return None;
    }
    // 0: no cell holds it; 1: only hidden cells; 2: a shown cell.
    let mut held = vec![0u8; mesh.vertices().len()];
    for (i, cell) in cells.iter().enumerate() {
        let level = if mesh.cell_mark(i) & CELL_HIDDEN != 0 {
            1
        } else {
            2
        };
        for &f in cell {
            for &v in mesh.faces().get(f as usize).map_or(&[][..], Vec::as_slice) {
                if let Some(h) = held.get_mut(v as usize) {
                    *h = (*h).max(level);
                }
            }
        }
    }
    Some(held.into_iter().map(|h| h != 1).collect())
}
