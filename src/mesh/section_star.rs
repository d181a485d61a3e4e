//! The section of a star polytope, whose cells pass through themselves: each cell is cut
//! as the union of the cones (tetrahedra) from its centre over its face triangles, the
//! solid the renderer fills and its slice view cuts (`vs_slice_face` in `scene.wgsl`). The
//! section's edges are where the face triangles cross, as the slice view draws them.

use glam::{DVec3, DVec4};

use super::Mesh4;
use super::section::{PointSet, SectionFace};
use crate::math::Rot4;

/// Where segment a–b crosses the hyperplane w = h (a above, b not).
fn cross(a: DVec4, b: DVec4, h: f64) -> DVec3 {
    let t = (h - a.w) / (b.w - a.w);
    (a + (b - a) * t).truncate()
}

/// The section polygon of the tetrahedron `v` by w = h, in order round its boundary:
/// a triangle when one corner is alone on its side, a quadrilateral when two are; empty
/// when it does not cross. Corners on the hyperplane count as below, as in the shader.
fn tetra_section(v: [DVec4; 4], h: f64) -> Vec<DVec3> {
    let above: Vec<DVec4> = v.iter().copied().filter(|p| p.w > h).collect();
    let below: Vec<DVec4> = v.iter().copied().filter(|p| p.w <= h).collect();
    match (above.len(), below.len()) {
        (1, 3) => below.iter().map(|&b| cross(above[0], b, h)).collect(),
        (3, 1) => above.iter().map(|&a| cross(a, below[0], h)).collect(),
        (2, 2) => vec![
            cross(above[0], below[0], h),
            cross(above[0], below[1], h),
            cross(above[1], below[1], h),
            cross(above[1], below[0], h),
        ],
        _ => Vec::new(),
    }
}

/// The section's edges and faces, its points added to `points`.
pub(super) fn star_section(
    mesh: &Mesh4,
    rot: &Rot4,
    offset: f64,
    points: &mut PointSet,
) -> (Vec<[u32; 2]>, Vec<SectionFace>) {
    let r = f64::from(mesh.circumradius());
    let scale = if r > 0.0 && r.is_finite() {
        1.0 / r
    } else {
        1.0
    };
    let to_world = |p: glam::Vec4| rot.rotate(p.as_dvec4() * scale);
    let frames = mesh.cell_frames();
    let mut faces = Vec::new();
    for (c, cell) in mesh.cells().iter().enumerate() {
        let Some(normal) = frames
            .get(c)
            .and_then(|(_, n)| rot.rotate(n.as_dvec4()).truncate().try_normalize())
        else {
            continue;
        };
        let centre = frames.get(c).map_or(DVec4::ZERO, |(m, _)| to_world(*m));
        for &f in cell {
            for [a, b, t] in mesh.face_triangles(f as usize) {
                let poly = tetra_section([centre, to_world(a), to_world(b), to_world(t)], offset);
                let mut ids: Vec<u32> = poly.iter().map(|&p| points.insert(p)).collect();
                ids.dedup();
                if ids.len() > 1 && ids.first() == ids.last() {
                    ids.pop();
                }
                if ids.len() < 3 {
                    continue;
                }
                let p = |i: usize| points.points[ids[i] as usize];
                if (p(1) - p(0)).cross(p(2) - p(0)).dot(normal) < 0.0 {
                    ids.reverse();
                }
                faces.push(SectionFace {
                    vertices: ids,
                    cell: c,
                    cell_type: mesh.cell_type(c),
                    color: mesh.cell_colors().get(c).copied(),
                    normal,
                });
            }
        }
    }
    // Edges: where each face triangle crosses.
    let mut edges = Vec::new();
    let mut seen = std::collections::HashSet::new();
    for f in 0..mesh.faces().len() {
        for tri in mesh.face_triangles(f) {
            let v = tri.map(to_world);
            let ends: Vec<DVec3> = [(0, 1), (1, 2), (2, 0)]
                .iter()
                .filter(|&&(i, j)| (v[i].w > offset) != (v[j].w > offset))
                .map(|&(i, j)| {
                    let (hi, lo) = if v[i].w > offset { (i, j) } else { (j, i) };
                    cross(v[hi], v[lo], offset)
                })
                .collect();
            if let [a, b] = ends[..] {
                let (a, b) = (points.insert(a), points.insert(b));
                if a != b && seen.insert((a.min(b), a.max(b))) {
                    edges.push([a, b]);
                }
            }
        }
    }
    (edges, faces)
}
