//! The 4D eye's retina: the 3D volume of points r, each showing the first cell that the
//! eye's 4D ray through r meets. The ray through r is the line L(w) = (r (1 − k w), w),
//! w < 1/k, whose projection x·1/(1 − k w) is r all along; the cell seen is the crossing
//! with the largest w (nearest the eye). Here are the retina's settings, its layers (the
//! planes the GPU cuts it into), and the CPU twin that answers by ray casting.

use glam::{DMat3, DVec3, DVec4, Vec3};

use crate::math::Rot4;
use crate::mesh::Mesh4;

use super::{Camera3, Projection4};

/// The layers the retina is cut into, default and range.
pub const DEFAULT_LAYERS: u32 = 32;
/// The fewest and most layers.
pub const LAYERS: std::ops::RangeInclusive<u32> = 2..=256;

/// The retina view's settings.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RetinaSettings {
    /// Layers along the 3D camera's axis.
    pub layers: u32,
    /// Only the cells' boundaries (thin shells in the volume), not the filled cells.
    pub boundaries: bool,
}

impl Default for RetinaSettings {
    fn default() -> Self {
        Self {
            layers: DEFAULT_LAYERS,
            boundaries: false,
        }
    }
}

impl RetinaSettings {
    /// The layer count in range, or a message naming it.
    pub fn validate(&self, prefix: &str) -> Result<(), String> {
        if LAYERS.contains(&self.layers) {
            Ok(())
        } else {
            Err(format!(
                "{prefix}layers {} is outside its range {}..={}",
                self.layers,
                LAYERS.start(),
                LAYERS.end()
            ))
        }
    }

    /// The layer count forced into range.
    #[must_use]
    pub fn sanitized(self) -> Self {
        Self {
            layers: self.layers.clamp(*LAYERS.start(), *LAYERS.end()),
            ..self
        }
    }
}

/// Planes a·r = c in view3, evenly spaced: layer i at c = start + (i + ½) step.
#[derive(Clone, Copy, Debug, PartialEq)]
#[must_use]
pub struct Layering {
    /// The unit axis a.
    pub axis: Vec3,
    /// Where the first layer's slab begins along a.
    pub start: f32,
    /// The slabs' thickness.
    pub step: f32,
    /// How many.
    pub count: u32,
}

impl Layering {
    /// `count` layers across the ball of `radius` about the origin, across the 3D camera's
    /// line of sight (a points away from the camera), so the slabs face it and never go
    /// edge-on.
    pub fn facing(camera: &Camera3, radius: f32, count: u32) -> Self {
        let axis = (-camera.eye()).try_normalize().unwrap_or(Vec3::NEG_Z);
        Self::along(axis, radius, count)
    }

    /// `count` layers across the ball of `radius`, along `axis`.
    pub fn along(axis: Vec3, radius: f32, count: u32) -> Self {
        let count = count.max(1);
        Self {
            axis,
            start: -radius,
            step: 2.0 * radius / count as f32,
            count,
        }
    }

    /// The layer holding retina point `r`, if any.
    #[must_use]
    pub fn layer_of(&self, r: Vec3) -> Option<u32> {
        let i = ((r.dot(self.axis) - self.start) / self.step).floor();
        (i >= 0.0 && i < self.count as f32).then_some(i as u32)
    }

    /// The pixels layer `layer` can cover in a `size` picture seen through `clip` (view3
    /// to clip space): the screen box of its disk in the ball the layers span. `None`:
    /// none at all; the whole picture where a corner falls behind the camera.
    #[must_use]
    pub fn screen_rect(&self, layer: u32, clip: &glam::Mat4, size: [u32; 2]) -> Option<[u32; 4]> {
        let whole = Some([0, 0, size[0], size[1]]);
        let radius = self.count as f32 * self.step * 0.5;
        let c = self.start + (layer as f32 + 0.5) * self.step;
        let rho = (radius * radius - c * c).max(0.0).sqrt() * 1.05;
        let (u, v) = self.axis.any_orthonormal_pair();
        let (mut lo, mut hi) = (
            glam::Vec2::splat(f32::INFINITY),
            glam::Vec2::splat(f32::NEG_INFINITY),
        );
        for (du, dv) in [(-1.0, -1.0), (-1.0, 1.0), (1.0, -1.0), (1.0, 1.0)] {
            let p = *clip * (self.axis * c + (u * du + v * dv) * rho).extend(1.0);
            if p.w <= 1e-6 {
                return whole;
            }
            let ndc = glam::Vec2::new(p.x, p.y) / p.w;
            lo = lo.min(ndc);
            hi = hi.max(ndc);
        }
        let [w, h] = size.map(|s| s as f32);
        // NDC y up, pixel rows down.
        let x0 = ((lo.x + 1.0) * 0.5 * w).floor().clamp(0.0, w);
        let x1 = ((hi.x + 1.0) * 0.5 * w).ceil().clamp(0.0, w);
        let y0 = ((1.0 - hi.y) * 0.5 * h).floor().clamp(0.0, h);
        let y1 = ((1.0 - lo.y) * 0.5 * h).ceil().clamp(0.0, h);
        (x1 > x0 && y1 > y0).then_some([x0 as u32, y0 as u32, (x1 - x0) as u32, (y1 - y0) as u32])
    }

    /// Each layer's opacity: a slab of a 32nd of the volume's width lets 75 % through, a
    /// thinner one proportionally more, so the volume looks the same at any count.
    #[must_use]
    pub fn opacity(&self) -> f32 {
        1.0 - 0.75f32.powf(32.0 / self.count as f32)
    }
}

/// One tetrahedron of a cell (its centroid with a face triangle), in the cell's 3-flat:
/// barycentric coordinates of a point of the flat from its offset to the centroid.
#[derive(Clone, Debug)]
struct Tet {
    from_offset: DMat3,
}

/// A cell ready for ray casting: its 3-flat (centroid, normal, basis) and tetrahedra.
#[derive(Clone, Debug)]
struct TwinCell {
    centroid: DVec4,
    normal: DVec4,
    basis: [DVec4; 3],
    radius: f64,
    tets: Vec<Tet>,
}

/// The CPU twin of the GPU's retina: the mesh turned and scaled to unit circumradius, each
/// cell cut into the tetrahedra the GPU slices.
#[derive(Clone, Debug)]
pub struct RetinaTwin {
    cells: Vec<TwinCell>,
    k: f64,
}

impl RetinaTwin {
    /// The twin of `mesh` turned by `rot` and seen by `projection`.
    #[must_use]
    pub fn new(mesh: &Mesh4, rot: &Rot4, projection: &Projection4) -> Self {
        let scale = 1.0 / f64::from(mesh.circumradius()).max(1e-30);
        let world = |v: glam::Vec4| rot.rotate(v.as_dvec4() * scale);
        let cells = mesh
            .cells()
            .iter()
            .zip(mesh.cell_frames())
            .map(|(cell, (centroid, normal))| {
                let c = world(centroid);
                let n = rot.rotate(normal.as_dvec4()).normalize_or_zero();
                let basis = flat_basis(n);
                let local = |p: DVec4| {
                    let d = p - c;
                    DVec3::new(d.dot(basis[0]), d.dot(basis[1]), d.dot(basis[2]))
                };
                let mut radius = 0.0f64;
                let mut tets = Vec::new();
                for &f in cell {
                    for [a, b, d] in mesh.face_triangles(f as usize) {
                        let [a, b, d] = [a, b, d].map(|p| local(world(p)));
                        radius = radius.max(a.length()).max(b.length()).max(d.length());
                        let m = DMat3::from_cols(a, b, d);
                        if m.determinant().abs() > 1e-18 {
                            tets.push(Tet {
                                from_offset: m.inverse(),
                            });
                        }
                    }
                }
                TwinCell {
                    centroid: c,
                    normal: n,
                    basis,
                    radius,
                    tets,
                }
            })
            .collect();
        Self {
            cells,
            k: f64::from(projection.k()),
        }
    }

    /// The cell seen at retina point `r` and the w where the ray meets it, or `None`.
    #[must_use]
    pub fn seen(&self, r: Vec3) -> Option<(usize, f64)> {
        let r = r.as_dvec3();
        // L(w) = p0 + w d.
        let p0 = r.extend(0.0);
        let d = (-self.k * r).extend(1.0);
        let w_eye = if self.k > 0.0 {
            1.0 / self.k
        } else {
            f64::INFINITY
        };
        let mut best: Option<(usize, f64)> = None;
        for (i, cell) in self.cells.iter().enumerate() {
            let along = cell.normal.dot(d);
            if along.abs() < 1e-12 {
                continue;
            }
            let w = cell.normal.dot(cell.centroid - p0) / along;
            if w >= w_eye || best.is_some_and(|(_, b)| b >= w) {
                continue;
            }
            let off = p0 + w * d - cell.centroid;
            let x = DVec3::new(
                off.dot(cell.basis[0]),
                off.dot(cell.basis[1]),
                off.dot(cell.basis[2]),
            );
            if x.length() > cell.radius * (1.0 + 1e-9) {
                continue;
            }
            let inside = cell.tets.iter().any(|t| {
                let s = t.from_offset * x;
                s.min_element() >= -1e-12 && s.element_sum() <= 1.0 + 1e-12
            });
            if inside {
                best = Some((i, w));
            }
        }
        best
    }
}

/// Three unit directions spanning the 3-flat orthogonal to the unit `n`.
fn flat_basis(n: DVec4) -> [DVec4; 3] {
    let mut out: Vec<DVec4> = Vec::with_capacity(3);
    for mut a in [DVec4::X, DVec4::Y, DVec4::Z, DVec4::W] {
        a -= a.dot(n) * n;
        for e in &out {
            a -= a.dot(*e) * *e;
        }
        if a.length() > 0.3 && out.len() < 3 {
            out.push(a.normalize());
        }
    }
    while out.len() < 3 {
        out.push(DVec4::ZERO);
    }
    [out[0], out[1], out[2]]
}

/// The radius in view3 of the projected object: the ball the retina's layers span.
#[must_use]
pub fn extent(mesh: &Mesh4, rot: &Rot4, projection: &Projection4) -> f32 {
    let scale = 1.0 / mesh.circumradius().max(f32::MIN_POSITIVE);
    mesh.vertices()
        .iter()
        .filter_map(|&v| projection.view3_from_world4(rot.rotate_f32(v * scale)))
        .map(Vec3::length)
        .filter(|r| r.is_finite())
        .fold(0.0, f32::max)
        * 1.02
}

/// A radius in view3 that holds the projection of the whole unit ball: 1 / (1 − k) for the
/// perspective eye (w ≤ 1), capped where the eye comes near the ball.
#[must_use]
pub fn unit_extent(projection: &Projection4) -> f32 {
    1.0 / (1.0 - projection.k()).max(0.1)
}

/// The cell a retina picture shows at pixel `at` (x right, y down) of a `size` picture seen
/// through `camera`: along the pixel's ray, the first layer plane (nearest the camera)
/// crossed at a retina point that sees a cell, as the layers composite. `None` where
/// every layer is empty.
#[must_use]
pub fn pick(
    twin: &RetinaTwin,
    layering: &Layering,
    camera: &Camera3,
    size: [u32; 2],
    at: glam::Vec2,
) -> Option<usize> {
    let [w, h] = size.map(|v| v.max(1) as f32);
    let inverse = camera.clip_from_view3(w / h).inverse();
    let ndc = glam::Vec2::new(2.0 * at.x / w - 1.0, 1.0 - 2.0 * at.y / h);
    let unproject = |z: f32| {
        let p = inverse * glam::Vec4::new(ndc.x, ndc.y, z, 1.0);
        p.truncate() / p.w
    };
    let (near, far) = (unproject(0.0), unproject(1.0));
    let dir = far - near;
    let along = layering.axis.dot(dir);
    if along.abs() < 1e-12 || !along.is_finite() {
        return None;
    }
    // The axis points away from the camera: layer 0 is the nearest.
    (0..layering.count).find_map(|i| {
        let c = layering.start + (i as f32 + 0.5) * layering.step;
        let t = (c - layering.axis.dot(near)) / along;
        (t >= 0.0)
            .then(|| twin.seen(near + dir * t))
            .flatten()
            .map(|(cell, _)| cell)
    })
}
