//! Framing: the 3D camera's distance at which the projected object fits the picture.
//!
//! The bound is robust: a vertex near the stereographic pole projects far away, and
//! fitting it would shrink everything else to a dot, so the radius fitted is the largest
//! projected distance from the origin, but at most [`OUTLIER_FACTOR`] times the
//! [`BOUND_PERCENTILE`] one.

use glam::Vec3;

use super::{Camera3, Projection4, curve};
use crate::math::Rot4;
use crate::mesh::Mesh4;

/// The fraction of points whose distance sets the robust scale.
pub const BOUND_PERCENTILE: f32 = 0.9;

/// The fitted radius is at most this many times the percentile's distance.
pub const OUTLIER_FACTOR: f32 = 2.0;

/// Room around the fitted radius, as a factor: the object does not touch the border.
pub const FRAME_MARGIN: f32 = 1.12;

/// Points taken at most (evenly through the list): framing a huge mesh stays quick.
const MAX_POINTS: usize = 50_000;

/// The robust radius of `points` about the origin, or `None` for no finite point.
#[must_use]
pub fn robust_radius(points: &[Vec3]) -> Option<f32> {
    let mut r: Vec<f32> = points
        .iter()
        .map(|p| p.length())
        .filter(|r| r.is_finite())
        .collect();
    if r.is_empty() {
        return None;
    }
    r.sort_by(f32::total_cmp);
    let max = *r.last()?;
    let at = ((r.len() - 1) as f32 * BOUND_PERCENTILE).round() as usize;
    let typical = r[at.min(r.len() - 1)];
    Some(max.min(OUTLIER_FACTOR * typical))
}

/// The camera distance at which a sphere of `radius` about the origin fits a picture of
/// `aspect` (width / height) with [`FRAME_MARGIN`] to spare, for `camera`'s field of view
/// and kind, within the camera's distance limits.
#[must_use]
pub fn distance_to_fit(radius: f32, camera: &Camera3, aspect: f32) -> f32 {
    let aspect = if aspect.is_finite() && aspect > 0.0 {
        aspect
    } else {
        1.0
    };
    let r = radius * FRAME_MARGIN;
    let tan_v = (camera.fov_deg.to_radians() / 2.0).tan();
    let d = if camera.orthographic {
        // The orthographic half-height is distance · tan(fov / 2).
        r / (tan_v * aspect.min(1.0))
    } else {
        // The sphere touches the narrower half-angle of the view cone.
        let half = tan_v.atan().min((tan_v * aspect).atan());
        r / half.sin()
    };
    let limits = super::limits::DISTANCE;
    if d.is_finite() {
        d.clamp(*limits.start(), *limits.end())
    } else {
        camera.distance
    }
}

/// The projected points framing uses: the vertices, and in a curved projection the middle
/// of each edge's arc and of each face's patch (both can bulge past the vertices), in
/// view3.
#[must_use]
pub fn framing_points(mesh: &Mesh4, rot: &Rot4, projection: &Projection4) -> Vec<Vec3> {
    let scale = 1.0 / mesh.circumradius().max(f32::MIN_POSITIVE);
    let world = |v: glam::Vec4| rot.rotate_f32(v * scale);
    let vs = mesh.vertices();
    let step = vs.len().div_ceil(MAX_POINTS).max(1);
    let mut out: Vec<Vec3> = vs
        .iter()
        .step_by(step)
        .filter_map(|&v| projection.view3_from_world4(world(v)))
        .collect();
    let c = curve::curvature(projection);
    if c > 0.0 && mesh.on_sphere(curve::ON_SPHERE_TOLERANCE) {
        let es = mesh.edges();
        let step = es.len().div_ceil(MAX_POINTS).max(1);
        out.extend(es.iter().step_by(step).filter_map(|&[a, b]| {
            let (a, b) = (world(vs[a as usize]), world(vs[b as usize]));
            projection.view3_from_world4(curve::edge_point(a, b, 0.5, c))
        }));
        // And a face's middle: the patches of the cells near the eye bulge outward.
        let fs = mesh.faces();
        let step = fs.len().div_ceil(MAX_POINTS).max(1);
        out.extend(fs.iter().step_by(step).filter_map(|f| {
            let n = f.len().max(1) as f32;
            let mid = f.iter().map(|&i| world(vs[i as usize])).sum::<glam::Vec4>() / n;
            let r = f
                .iter()
                .map(|&i| world(vs[i as usize]).length())
                .sum::<f32>()
                / n;
            let len = mid.length();
            let pushed = if len > 0.0 {
                mid * (1.0 + (r / len - 1.0) * c)
            } else {
                mid
            };
            // Faded out near the eye, it does not count there.
            (curve::eye_fade(pushed.w, projection.k()) > 0.25)
                .then(|| projection.view3_from_world4(pushed))
                .flatten()
        }));
    }
    out
}

/// The camera distance that frames `mesh` turned by `rot` in `projection`, for a picture
/// of `aspect`; the camera's own distance where nothing projects.
#[must_use]
pub fn framed_distance(
    mesh: &Mesh4,
    rot: &Rot4,
    projection: &Projection4,
    camera: &Camera3,
    aspect: f32,
) -> f32 {
    match robust_radius(&framing_points(mesh, rot, projection)) {
        Some(r) if r > 0.0 => distance_to_fit(r, camera, aspect),
        _ => camera.distance,
    }
}
