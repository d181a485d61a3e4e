//! The projected model as closed 3D shells, for Blender, printing or the web: each edge
//! polyline a tube with capped ends, each vertex a sphere, in the same 3D units as
//! `hyperarc project --json` (the space before the camera). Every shell is watertight
//! and wound outward on its own; shells may cross one another.

use glam::Vec3;

use super::curve::ProjectedModel;

/// Sides of a tube and of a sphere's rings.
pub const SIDES: u32 = 10;

/// Rings of a sphere between its poles.
const STACKS: u32 = 6;

/// Triangles a model may have at most: larger models are refused before any is made.
pub const MAX_TRIANGLES: usize = 4_000_000;

/// The tubes' and spheres' radius, in the model's units (the object's circumradius is
/// about 1): smaller tubes have degenerate triangles, larger ones swallow the object.
pub const RADIUS: std::ops::RangeInclusive<f32> = 1e-4..=10.0;

/// A 3D model file format the projected model is saved as.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ModelFormat {
    /// Wavefront OBJ, with its MTL.
    Obj,
    /// Binary STL.
    Stl,
    /// Binary glTF.
    Glb,
}

super::names::named_enum!(
    ModelFormat,
    [
        ("obj", ModelFormat::Obj),
        ("stl", ModelFormat::Stl),
        ("glb", ModelFormat::Glb)
    ]
);

impl ModelFormat {
    /// The file name's extension.
    #[must_use]
    pub fn extension(self) -> &'static str {
        super::Named::name(self)
    }
}

/// Why a model could not be made.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum ModelError {
    /// A radius outside [`RADIUS`].
    #[error(
        "the {what} radius takes {} to {} (the object's radius is about 1), got {}",
        RADIUS.start(),
        RADIUS.end(),
        crate::scene::limits::shown_number(f64::from(*value))
    )]
    Radius {
        /// Which radius.
        what: &'static str,
        /// What it was.
        value: f32,
    },
    /// Too many triangles.
    #[error("the model would have {0} triangles, more than the {MAX_TRIANGLES} allowed")]
    TooBig(usize),
    /// Nothing to draw.
    #[error("nothing to write: no edge or vertex is in front of the 4D eye")]
    Empty,
}

/// One named, coloured group of triangles.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelPart {
    /// "edges" or "vertices".
    pub name: &'static str,
    /// Linear RGB, 0..1.
    pub color: [f32; 3],
    /// Its triangles, a range of [`Model3::triangles`].
    pub triangles: std::ops::Range<usize>,
}

/// Closed triangle shells.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Model3 {
    /// Vertex positions.
    pub positions: Vec<Vec3>,
    /// Triangles, counter-clockwise seen from outside.
    pub triangles: Vec<[u32; 3]>,
    /// The groups, in order.
    pub parts: Vec<ModelPart>,
}

/// How the model is built.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModelOptions {
    /// Tube radius, view3 units.
    pub tube_radius: f32,
    /// Sphere radius, view3 units; 0 leaves the vertices out.
    pub sphere_radius: f32,
    /// The edges' colour.
    pub edge_color: [f32; 3],
    /// The vertices' colour.
    pub vertex_color: [f32; 3],
}

/// Triangles of a tube along `points` distinct points.
fn tube_triangles(points: usize) -> usize {
    (points.saturating_sub(1) * 2 + 2) * SIDES as usize
}

/// Triangles of one sphere.
fn sphere_triangles() -> usize {
    (2 * (STACKS as usize - 1)) * SIDES as usize
}

/// `model` as tubes and spheres.
pub fn model3(model: &ProjectedModel, opts: &ModelOptions) -> Result<Model3, ModelError> {
    let positive = |what, value: f32| {
        // Below this a tube's triangles are degenerate in f32 at the model's unit scale.
        if value.is_finite() && RADIUS.contains(&value) {
            Ok(())
        } else {
            Err(ModelError::Radius { what, value })
        }
    };
    positive("tube", opts.tube_radius)?;
    if opts.sphere_radius != 0.0 {
        positive("sphere", opts.sphere_radius)?;
    }
    let lines: Vec<Vec<Vec3>> = model
        .edges
        .iter()
        .flatten()
        .map(|l| distinct(l))
        .filter(|l| l.len() >= 2)
        .collect();
    let spheres: Vec<Vec3> = if opts.sphere_radius > 0.0 {
        model.vertices.iter().flatten().copied().collect()
    } else {
        Vec::new()
    };
    let total = lines.iter().map(|l| tube_triangles(l.len())).sum::<usize>()
        + spheres.len() * sphere_triangles();
    if total > MAX_TRIANGLES {
        return Err(ModelError::TooBig(total));
    }
    if total == 0 {
        return Err(ModelError::Empty);
    }
    let mut m = Model3::default();
    m.triangles.reserve(total);
    for l in &lines {
        tube(&mut m, l, opts.tube_radius);
    }
    m.parts.push(ModelPart {
        name: "edges",
        color: opts.edge_color,
        triangles: 0..m.triangles.len(),
    });
    let start = m.triangles.len();
    for &c in &spheres {
        sphere(&mut m, c, opts.sphere_radius);
    }
    if !spheres.is_empty() {
        m.parts.push(ModelPart {
            name: "vertices",
            color: opts.vertex_color,
            triangles: start..m.triangles.len(),
        });
    }
    m.parts.retain(|p| !p.triangles.is_empty());
    Ok(m)
}

/// The points with repeats (closer than a millionth) dropped, so every tube segment has a
/// direction.
fn distinct(points: &[Vec3]) -> Vec<Vec3> {
    let mut out: Vec<Vec3> = Vec::with_capacity(points.len());
    for &p in points {
        if p.is_finite() && out.last().is_none_or(|q| q.distance(p) > 1e-6) {
            out.push(p);
        }
    }
    out
}

/// A unit vector at right angles to `t`.
fn any_normal(t: Vec3) -> Vec3 {
    let a = if t.x.abs() < 0.9 { Vec3::X } else { Vec3::Y };
    t.cross(a).normalize()
}

/// A closed tube of `radius` along `points` (at least two, distinct): a ring at each
/// point, turned along by parallel transport so it does not twist, and a cap at each end.
fn tube(m: &mut Model3, points: &[Vec3], radius: f32) {
    let n = points.len();
    let base = m.positions.len() as u32;
    let tangent = |i: usize| {
        let (a, b) = (points[i.saturating_sub(1)], points[(i + 1).min(n - 1)]);
        (b - a).normalize_or(Vec3::Z)
    };
    let mut normal = any_normal(tangent(0));
    for (i, &p) in points.iter().enumerate() {
        let t = tangent(i);
        // Parallel transport: the last normal, made perpendicular to the new tangent.
        normal = (normal - t * normal.dot(t)).normalize_or(any_normal(t));
        let binormal = t.cross(normal);
        for k in 0..SIDES {
            let a = k as f32 / SIDES as f32 * std::f32::consts::TAU;
            m.positions
                .push(p + (normal * a.cos() + binormal * a.sin()) * radius);
        }
    }
    let ring = |i: u32, k: u32| base + i * SIDES + k % SIDES;
    for i in 0..n as u32 - 1 {
        for k in 0..SIDES {
            let (a, b, c, d) = (
                ring(i, k),
                ring(i, k + 1),
                ring(i + 1, k),
                ring(i + 1, k + 1),
            );
            // The ring runs counter-clockwise about the tangent: these face outward.
            m.triangles.push([a, b, c]);
            m.triangles.push([b, d, c]);
        }
    }
    // Caps: a centre each, fanned to its ring, facing away from the tube.
    let (first, last) = (points[0], points[n - 1]);
    let c0 = m.positions.len() as u32;
    m.positions.push(first);
    m.positions.push(last);
    let end = n as u32 - 1;
    for k in 0..SIDES {
        m.triangles.push([c0, ring(0, k + 1), ring(0, k)]);
        m.triangles.push([c0 + 1, ring(end, k), ring(end, k + 1)]);
    }
}

/// A closed sphere of `radius` about `c`: poles and STACKS − 1 rings.
fn sphere(m: &mut Model3, c: Vec3, radius: f32) {
    let base = m.positions.len() as u32;
    m.positions.push(c + Vec3::Z * radius);
    m.positions.push(c - Vec3::Z * radius);
    for s in 1..STACKS {
        let phi = s as f32 / STACKS as f32 * std::f32::consts::PI;
        for k in 0..SIDES {
            let th = k as f32 / SIDES as f32 * std::f32::consts::TAU;
            let d = Vec3::new(phi.sin() * th.cos(), phi.sin() * th.sin(), phi.cos());
            m.positions.push(c + d * radius);
        }
    }
    let ring = |s: u32, k: u32| base + 2 + (s - 1) * SIDES + k % SIDES;
    for k in 0..SIDES {
        m.triangles.push([base, ring(1, k), ring(1, k + 1)]);
        m.triangles
            .push([base + 1, ring(STACKS - 1, k + 1), ring(STACKS - 1, k)]);
    }
    for s in 1..STACKS - 1 {
        for k in 0..SIDES {
            let (a, b, c2, d) = (
                ring(s, k),
                ring(s, k + 1),
                ring(s + 1, k),
                ring(s + 1, k + 1),
            );
            m.triangles.push([a, c2, b]);
            m.triangles.push([b, c2, d]);
        }
    }
}
