//! The highlighted cells again as plain records, for views that bend: the plain pipelines
//! draw them as arcs and spherical patches, as they draw the rest, where the cell
//! pipelines' gold overlay would draw straight chords over curved edges.
//!
//! Each record is a highlighted cell's own edge or face triangle, as in the cell buffers
//! (a face two highlighted cells share comes twice, an edge once per cell), so the curved
//! overlay adds up as the straight one does. A negative colour alpha marks the record as
//! highlighted for the shader: −2 with the cell's colour from the file in rgb, −1 with
//! none (see `plain_color` in `scene.wgsl`).

use super::vertex::{EdgeVertex, FaceTriangle};
use crate::mesh::Mesh4;

/// The alpha of a highlighted record whose rgb is a colour from the file.
pub const GOLD_WITH_COLOR: f32 = -2.0;
/// The alpha of a highlighted record with no colour from the file.
pub const GOLD_PLAIN: f32 = -1.0;

/// The highlighted cells' edges and face triangles as plain records.
#[derive(Debug, Default, PartialEq)]
pub struct GoldRecords {
    /// Each highlighted cell's edges, once per cell.
    pub edges: Vec<EdgeVertex>,
    /// Each highlighted cell's face triangles, lit by that cell's normal.
    pub triangles: Vec<FaceTriangle>,
}

impl GoldRecords {
    /// The records of `mesh`'s highlighted cells that are not hidden; `frames` are its
    /// cells' centroids and normals (`Mesh4::cell_frames`, found once for the upload),
    /// `face_color` the file's colour of a face (alpha 0: none).
    #[must_use]
    pub fn of(
        mesh: &Mesh4,
        frames: &[(glam::Vec4, glam::Vec4)],
        face_color: impl Fn(usize) -> [f32; 4],
    ) -> Self {
        let mut out = Self::default();
        let lit = |i: usize| {
            let mark = mesh.cell_mark(i);
            mark & crate::mesh::CELL_HIGHLIGHTED != 0 && mark & crate::mesh::CELL_HIDDEN == 0
        };
        if !(0..mesh.cells().len()).any(lit) {
            return out;
        }
        let vs = mesh.vertices();
        for (i, (cell, (_, normal))) in mesh.cells().iter().zip(frames).enumerate() {
            if !lit(i) {
                continue;
            }
            let mut seen = std::collections::HashSet::new();
            for &f in cell {
                let Some(face) = mesh.faces().get(f as usize) else {
                    continue;
                };
                let file = mesh
                    .cell_colors()
                    .get(i)
                    .copied()
                    .unwrap_or_else(|| face_color(f as usize));
                let color = marked(file);
                for [a, b, c] in mesh.face_triangles(f as usize) {
                    out.triangles.push(FaceTriangle {
                        a4: a.to_array(),
                        b4: b.to_array(),
                        c4: c.to_array(),
                        color,
                        n1: normal.to_array(),
                        n2: [0.0; 4],
                    });
                }
                for [a, b] in crate::mesh::face_edges(face) {
                    if seen.insert((a.min(b), a.max(b))) {
                        let end = |v: u32| vs.get(v as usize).copied().unwrap_or_default();
                        // No file colour: the straight overlay's edges take the
                        // style's edge colour too.
                        out.edges.push(EdgeVertex {
                            a4: end(a).to_array(),
                            b4: end(b).to_array(),
                            color: [0.0, 0.0, 0.0, GOLD_PLAIN],
                        });
                    }
                }
            }
        }
        out
    }
}

/// `file` (alpha 0: no colour) with the highlight mark in its alpha.
fn marked(file: [f32; 4]) -> [f32; 4] {
    let [r, g, b, a] = file;
    if a > 0.0 {
        [r, g, b, GOLD_WITH_COLOR]
    } else {
        [0.0, 0.0, 0.0, GOLD_PLAIN]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_tesseract_cube_gives_twelve_edges_and_twelve_triangles_once_per_cell() {
        let m = crate::mesh::tesseract();
        assert_eq!(
            GoldRecords::of(&m, &m.cell_frames(), |_| [0.0; 4]),
            GoldRecords::default()
        );
        let one = m.clone().with_cell_marks(&[], &[0]);
        let g = GoldRecords::of(&one, &one.cell_frames(), |_| [0.0; 4]);
        // A cube: 12 edges, 6 squares of 2 triangles.
        assert_eq!((g.edges.len(), g.triangles.len()), (12, 12));
        assert!(
            g.edges
                .iter()
                .all(|e| e.color == [0.0, 0.0, 0.0, GOLD_PLAIN])
        );
        // Two cells: each its own (shared faces and edges twice, as the cell buffers).
        let two = m.clone().with_cell_marks(&[], &[0, 1]);
        let g2 = GoldRecords::of(&two, &two.cell_frames(), |_| [0.0; 4]);
        assert_eq!((g2.edges.len(), g2.triangles.len()), (24, 24));
        // Hidden and highlighted: hidden wins, as it does in the cell buffers.
        let hidden = m.clone().with_cell_marks(&[0], &[0]);
        assert_eq!(
            GoldRecords::of(&hidden, &hidden.cell_frames(), |_| [0.0; 4]),
            GoldRecords::default()
        );
        // A face colour from the file rides in rgb.
        let g = GoldRecords::of(&one, &one.cell_frames(), |_| [0.2, 0.4, 0.6, 1.0]);
        assert!(
            g.triangles
                .iter()
                .all(|t| t.color == [0.2, 0.4, 0.6, GOLD_WITH_COLOR])
        );
    }
}
