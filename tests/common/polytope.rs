//! The geometry every uniform polytope has, checked the same way for convex and star
//! forms.

use glam::Vec4;
use hyperarc::mesh::{self, Mesh4};

/// Equal edges of length 2, one circumsphere, faces closed cycles of edges lying in a
/// 2-plane, every cell closed (each of its edges on exactly two of its faces).
pub fn assert_geometry(text: &str, m: &Mesh4) {
    let vs = m.vertices();
    let r = vs[0].length();
    assert!(
        vs.iter().all(|p| (p.length() - r).abs() < 1e-3 * r),
        "{text}: sphere"
    );
    for &[a, b] in m.edges() {
        let len = (vs[a as usize] - vs[b as usize]).length();
        assert!((len - 2.0).abs() < 1e-3, "{text}: edge of length {len}");
    }
    let edge_set: std::collections::HashSet<(u32, u32)> = m
        .edges()
        .iter()
        .map(|&[a, b]| (a.min(b), a.max(b)))
        .collect();
    for f in m.faces() {
        for [a, b] in mesh::face_edges(f) {
            assert!(
                edge_set.contains(&(a.min(b), a.max(b))),
                "{text}: side not an edge"
            );
        }
        // In a 2-plane: every corner is in the span of the first three, about the centre.
        let c = f.iter().map(|&i| vs[i as usize]).sum::<Vec4>() / f.len() as f32;
        let u = (vs[f[0] as usize] - c).normalize();
        let w0 = vs[f[1] as usize] - c;
        let w = (w0 - u * w0.dot(u)).normalize();
        for &i in f {
            let d = vs[i as usize] - c;
            let off = d - u * d.dot(u) - w * d.dot(w);
            assert!(off.length() < 1e-3, "{text}: a face is not flat");
        }
    }
    for cell in m.cells() {
        let mut uses = std::collections::HashMap::new();
        for &fi in cell {
            for [a, b] in mesh::face_edges(&m.faces()[fi as usize]) {
                *uses.entry((a.min(b), a.max(b))).or_insert(0) += 1;
            }
        }
        assert!(
            uses.values().all(|&u| u == 2),
            "{text}: a cell is not closed"
        );
    }
}
