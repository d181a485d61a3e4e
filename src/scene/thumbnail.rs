//! A form's thumbnail for the library: its edges turned to a general view, projected in
//! perspective from 4D and dropped to the screen plane, as line segments in a −1..1
//! square. Cheap: no GPU, and at most [`MAX_SEGMENTS`] edges (spread over the mesh).

use glam::{Vec2, Vec4};

use crate::math::{Plane, Rot4};
use crate::mesh::Mesh4;

use super::Projection4;

/// The most edges a thumbnail draws: enough to show a form's shape at icon size.
pub const MAX_SEGMENTS: usize = 600;

/// The view every thumbnail is drawn from: turned off every axis and every cell's plane,
/// so no edges line up behind one another (xw 20°, yz 25°, xy 15°).
pub fn thumbnail_rotation() -> Rot4 {
    [(Plane::Xw, 20.0f64), (Plane::Yz, 25.0), (Plane::Xy, 15.0)]
        .into_iter()
        .filter_map(|(p, deg)| Rot4::from_plane_angle(p, deg.to_radians()).ok())
        .fold(Rot4::IDENTITY, |acc, r| r * acc)
}

/// The segments (x0, y0, x1, y1), y up, scaled so the farthest end is at 1.
#[must_use]
pub fn thumbnail(mesh: &Mesh4) -> Vec<[f32; 4]> {
    let rot = thumbnail_rotation();
    let projection = Projection4::default();
    let scale = 1.0 / mesh.circumradius().max(f32::MIN_POSITIVE);
    let screen = |v: Vec4| {
        projection
            .view3_from_world4(rot.rotate_f32(v * scale))
            .map(|p| Vec2::new(p.x, p.y))
    };
    let vs = mesh.vertices();
    let step = mesh.edges().len().div_ceil(MAX_SEGMENTS).max(1);
    let ends: Vec<(Vec2, Vec2)> = mesh
        .edges()
        .iter()
        .step_by(step)
        .filter_map(|&[a, b]| Some((screen(vs[a as usize])?, screen(vs[b as usize])?)))
        .collect();
    let reach = ends
        .iter()
        .flat_map(|(a, b)| [a.abs().max_element(), b.abs().max_element()])
        .fold(0.0f32, f32::max);
    if !(reach.is_finite() && reach > 0.0) {
        return Vec::new();
    }
    ends.into_iter()
        .map(|(a, b)| [a.x / reach, a.y / reach, b.x / reach, b.y / reach])
        .collect()
}
