//! Curved edges and faces in the stereographic and blended projections: the CPU twin of
//! the shader's `edge_point`, `face_point` and segment counts.
//!
//! A polytope's vertices lie on a 3-sphere, and the stereographic image of a great-circle
//! arc is a circular arc: only the vertices of a straight chord are stereographic. So for a
//! mesh on a sphere about the origin each edge is drawn as the image of the great-circle
//! arc between its ends (Jenn3d's way: interpolate in 4D, push back onto the sphere, then
//! project), and each face triangle as the spherical triangle over it. Between perspective
//! (blend 1) and stereographic (blend 2) the chord bends into the arc as the blend goes,
//! so the picture changes continuously.

use glam::{Mat4, Vec2, Vec4};

use super::Projection4;

/// Edge segments a whole mesh may draw: the per-edge limit is this over the edge count.
/// Every segment costs six vertex-shader runs whether the edge needs it or not, so the
/// budget is what a software rasteriser affords (see BENCHMARKS.md).
pub const EDGE_SEGMENT_BUDGET: u32 = 12_000;

/// Segments one edge may have at most.
pub const MAX_EDGE_SEGMENTS: u32 = 32;

/// Small triangles a whole mesh's faces may draw: the grid of a face triangle is at most
/// n × n small ones, with n² × triangles within this (each drawn twice: the faces' two
/// blending passes). 48 × 16²: the tesseract's triangles at the finest grid.
pub const FACE_TRIANGLE_BUDGET: u32 = 12_288;

/// The finest face grid, n (n² small triangles a face triangle). A power of two, as every
/// grid is (see [`power_of_two_at_most`]).
pub const MAX_FACE_GRID: u32 = 16;

/// Vertices within this fraction of the circumradius of it count as on the sphere.
pub const ON_SPHERE_TOLERANCE: f32 = 1e-3;

/// How far chords bend toward great-circle arcs: 0 up to perspective (blend ≤ 1), rising
/// to 1 at stereographic (blend 2).
#[must_use]
pub fn curvature(projection: &Projection4) -> f32 {
    (projection.blend - 1.0).clamp(0.0, 1.0)
}

/// How finely one frame subdivides: segments an edge and the face grid, at most. 1 and 1
/// draw straight chords and flat triangles.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[must_use]
pub struct Subdivision {
    /// Segments an edge may have (each edge takes what its picture needs, up to this).
    pub edge_segments: u32,
    /// A face triangle is drawn as an n × n grid of small ones, n up to this (a power of
    /// two).
    pub face_grid: u32,
}

impl Subdivision {
    /// Straight edges, flat faces.
    pub const STRAIGHT: Self = Self {
        edge_segments: 1,
        face_grid: 1,
    };

    /// The subdivision for a mesh with `edges` edges and `triangles` face triangles: curved
    /// only where `curvature` > 0 and the mesh lies on a sphere, within the budgets.
    pub fn for_mesh(curvature: f32, on_sphere: bool, edges: usize, triangles: usize) -> Self {
        let bends = curvature > 0.0;
        if !bends || !on_sphere {
            return Self::STRAIGHT;
        }
        let per =
            |budget: u32, count: usize| budget / u32::try_from(count.max(1)).unwrap_or(u32::MAX);
        Self {
            // Two at least: even a huge mesh's edges bend (a quarter of the sagitta off).
            edge_segments: per(EDGE_SEGMENT_BUDGET, edges).clamp(2, MAX_EDGE_SEGMENTS),
            face_grid: power_of_two_at_most(
                per(FACE_TRIANGLE_BUDGET, triangles)
                    .isqrt()
                    .clamp(1, MAX_FACE_GRID),
            ),
        }
    }

    /// Whether anything is curved.
    #[must_use]
    pub fn curved(self) -> bool {
        self != Self::STRAIGHT
    }
}

/// The largest power of two at most `n` (1 for 0): a face grid. The shader's grids are
/// powers of two, so that a coarser one divides a finer one and neighbouring triangles meet
/// without cracks; a count between two would only be drawn at the lower.
#[must_use]
pub fn power_of_two_at_most(n: u32) -> u32 {
    n.checked_ilog2().map_or(1, |bits| 1 << bits)
}

/// The point at `t` (0..1) of the edge `a`–`b` (rotated, unit circumradius), as the
/// shader's `edge_point` computes it: on the ray of the great-circle arc's point at angle
/// t·Ω, at a radius from the chord's (curvature 0) to the arc's (curvature 1).
#[must_use]
pub fn edge_point(a: Vec4, b: Vec4, t: f32, curvature: f32) -> Vec4 {
    let (la, lb) = (a.length(), b.length());
    let chord = a.lerp(b, t);
    if la <= 0.0 || lb <= 0.0 {
        return chord;
    }
    let cos_o = (a.dot(b) / (la * lb)).clamp(-1.0, 1.0);
    let o = cos_o.acos();
    let s = o.sin();
    if o < 1e-4 || s < 1e-4 {
        return chord;
    }
    let dir = (a / la * ((1.0 - t) * o).sin() + b / lb * (t * o).sin()) / s;
    let r_arc = la + (lb - la) * t;
    let r_chord = r_arc * (0.5 * o).cos() / (o * (t - 0.5)).cos();
    dir * (r_chord + (r_arc - r_chord) * curvature)
}

/// The point of a face triangle at barycentric `(u, v)` (weights 1 − u − v, u, v on `a`,
/// `b`, `c`), pushed from the flat triangle toward the sphere by `curvature`.
#[must_use]
pub fn face_point(a: Vec4, b: Vec4, c: Vec4, u: f32, v: f32, curvature: f32) -> Vec4 {
    let w = 1.0 - u - v;
    let p = a * w + b * u + c * v;
    let r = a.length() * w + b.length() * u + c.length() * v;
    let lp = p.length();
    if lp <= 0.0 {
        return p;
    }
    p * (1.0 + (r / lp - 1.0) * curvature)
}

/// Segments for a curve whose middle stands `sagitta_px` pixels off its chord: n segments
/// of a circular arc stand about sagitta/n² off the arc, kept under a quarter pixel.
#[must_use]
pub fn segments_for_sagitta(sagitta_px: f32, max: u32) -> u32 {
    let off = sagitta_px > 0.0;
    if !off {
        return 1;
    }
    let n = (2.0 * sagitta_px.sqrt()).ceil();
    if n >= max as f32 {
        max
    } else {
        (n as u32).max(1)
    }
}

/// The polyline of the edge `a`–`b` in `n` even steps of angle: n + 1 world4 points from
/// `a` to `b`.
#[must_use]
pub fn edge_polyline(a: Vec4, b: Vec4, n: u32, curvature: f32) -> Vec<Vec4> {
    let n = n.max(1);
    (0..=n)
        .map(|i| edge_point(a, b, i as f32 / n as f32, curvature))
        .collect()
}

/// Pixels from the centre of a `viewport_px` picture (y up) of a view3 point, as the
/// shader's `pixels_from_clip`; `None` behind the camera.
#[must_use]
pub fn pixels_from_view3(clip_from_view3: &Mat4, viewport_px: Vec2, p: glam::Vec3) -> Option<Vec2> {
    let c = *clip_from_view3 * p.extend(1.0);
    (c.w > 0.0).then(|| Vec2::new(c.x, c.y) / c.w * 0.5 * viewport_px)
}

/// Faces fade to nothing over this last stretch of w before the 4D eye's limit.
pub const FACE_FADE_W: f32 = 0.5;

/// Curves whose points come this near the eye's limit in w take every subdivision.
pub const NEAR_EYE_W: f32 = 0.2;

/// A face's opacity factor at 4D depth `w` (rotated, unit circumradius) for projection
/// strength `k`: 1, falling smoothly to 0 over the last [`FACE_FADE_W`] before the eye's
/// limit, where stereographic magnification grows without bound. The twin of the
/// shader's `eye_fade`.
#[must_use]
pub fn eye_fade(w: f32, k: f32) -> f32 {
    if k <= 0.0 {
        return 1.0;
    }
    let lim = (1.0 - super::EYE_MARGIN) / k;
    let t = ((w - (lim - FACE_FADE_W)) / FACE_FADE_W).clamp(0.0, 1.0);
    1.0 - t * t * (3.0 - 2.0 * t)
}

/// How much of an edge's colour is left at 4D depth `w` (projection factor `k`): 1 until
/// the projection's denominator 1 − k w falls to 1.5 eye margins, 0 at the eye's limit
/// (one margin), smoothly between, so an arc running toward the eye fades out instead of
/// stopping where it is clipped. The twin of the shader's `edge_eye_fade`.
#[must_use]
pub fn edge_eye_fade(w: f32, k: f32) -> f32 {
    if k <= 0.0 {
        return 1.0;
    }
    let m = super::EYE_MARGIN;
    let t = ((1.0 - k * w - m) / (0.5 * m)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// A mesh as the projection draws it, in view3 (the 3D space before the camera).
#[derive(Clone, Debug, PartialEq)]
pub struct ProjectedModel {
    /// Each vertex's point; `None` at or behind the 4D eye.
    pub vertices: Vec<Option<glam::Vec3>>,
    /// Each edge as polylines from its first vertex toward its second: one polyline when
    /// the edge is wholly in front of the 4D eye, the pieces in front of it when not.
    pub edges: Vec<Vec<Vec<glam::Vec3>>>,
}

/// `mesh` turned by `rot`, scaled to unit circumradius and projected: its vertices, and its
/// edges as polylines of `segments` steps, curved as `projection` curves them (straight
/// unless the mesh lies on a sphere). The CPU twin of the shader's edges.
#[must_use]
pub fn projected_model(
    mesh: &crate::mesh::Mesh4,
    rot: &crate::math::Rot4,
    projection: &Projection4,
    segments: u32,
) -> ProjectedModel {
    let scale = 1.0 / mesh.circumradius().max(f32::MIN_POSITIVE);
    let world: Vec<Vec4> = mesh
        .vertices()
        .iter()
        .map(|&v| rot.rotate_f32(v * scale))
        .collect();
    let c = if mesh.on_sphere(ON_SPHERE_TOLERANCE) {
        curvature(projection)
    } else {
        0.0
    };
    let n = if c > 0.0 { segments.max(1) } else { 1 };
    let edges = mesh
        .edges()
        .iter()
        .map(|&[a, b]| {
            let mut pieces: Vec<Vec<glam::Vec3>> = vec![Vec::new()];
            for x in edge_polyline(world[a as usize], world[b as usize], n, c) {
                match projection.view3_from_world4(x) {
                    Some(p) => pieces.last_mut().map_or((), |piece| piece.push(p)),
                    None => pieces.push(Vec::new()),
                }
            }
            pieces.retain(|p| p.len() >= 2);
            pieces
        })
        .collect();
    ProjectedModel {
        vertices: world
            .iter()
            .map(|&v| projection.view3_from_world4(v))
            .collect(),
        edges,
    }
}
