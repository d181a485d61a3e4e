//! Products and surfaces: duoprisms, the Clifford torus, Hopf fibres and torus knots.
//! (Prisms over the Platonic solids come from Wythoff diagrams with a 2, see `builtin`.)

use std::f32::consts::TAU;

use glam::{Vec3, Vec4};

use super::{Mesh4, MeshError};

/// The most vertices a parametric generator will make.
pub const MAX_GENERATED_VERTICES: usize = 2_000_000;

fn check_size(what: &str, n: usize) -> Result<(), MeshError> {
    if n > MAX_GENERATED_VERTICES {
        // A count that saturated is no count: say only that it is too many.
        let count = if n == usize::MAX {
            format!("more than {}", usize::MAX)
        } else {
            n.to_string()
        };
        return Err(MeshError::BadParameters(format!(
            "{what} would have {count} vertices; at most {MAX_GENERATED_VERTICES}"
        )));
    }
    Ok(())
}

/// The uniform duoprism {p}×{q} (all edges of length 1): pq vertices, 2pq edges,
/// p + q + pq faces, and p + q cells (q p-gonal prisms, p q-gonal prisms).
pub fn duoprism(p: usize, q: usize) -> Result<Mesh4, MeshError> {
    if p < 3 || q < 3 {
        return Err(MeshError::BadParameters(format!(
            "duoprism {p},{q}: both need at least 3 sides"
        )));
    }
    check_size("the duoprism", p.saturating_mul(q))?;
    let radius = |n: usize| 0.5 / (std::f32::consts::PI / n as f32).sin();
    let (rp, rq) = (radius(p), radius(q));
    let id = |i: usize, j: usize| ((i % p) * q + j % q) as u32;
    let mut vertices = Vec::with_capacity(p * q);
    for i in 0..p {
        let a = TAU * i as f32 / p as f32;
        for j in 0..q {
            let b = TAU * j as f32 / q as f32;
            vertices.push(Vec4::new(
                rp * a.cos(),
                rp * a.sin(),
                rq * b.cos(),
                rq * b.sin(),
            ));
        }
    }
    let mut edges = Vec::with_capacity(2 * p * q);
    for i in 0..p {
        for j in 0..q {
            edges.push([id(i, j), id(i + 1, j)]);
            edges.push([id(i, j), id(i, j + 1)]);
        }
    }
    // Faces: q p-gons (one per j), p q-gons (one per i), then pq squares.
    let mut faces: Vec<Vec<u32>> = (0..q).map(|j| (0..p).map(|i| id(i, j)).collect()).collect();
    faces.extend((0..p).map(|i| (0..q).map(|j| id(i, j)).collect::<Vec<_>>()));
    let square = |i: usize, j: usize| (q + p + i * q + j) as u32;
    for i in 0..p {
        for j in 0..q {
            faces.push(vec![id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    let mut cells = Vec::with_capacity(p + q);
    for j in 0..q {
        let mut c = vec![j as u32, ((j + 1) % q) as u32];
        c.extend((0..p).map(|i| square(i, j)));
        cells.push(c);
    }
    for i in 0..p {
        let mut c = vec![(q + i) as u32, (q + (i + 1) % p) as u32];
        c.extend((0..q).map(|j| square(i, j)));
        cells.push(c);
    }
    let types = (0..q).map(|_| 0).chain((0..p).map(|_| 1)).collect();
    Mesh4::new(format!("duoprism:{p},{q}"), vertices, edges, faces, cells)?.with_cell_types(
        types,
        vec![format!("{p}-gonal prism"), format!("{q}-gonal prism")],
    )
}

/// The Clifford torus on the unit 3-sphere, (cos u, sin u, cos v, sin v)/√2, as an
/// `nu × nv` grid of quads (its flat metric makes every quad the same square).
pub fn clifford_torus(nu: usize, nv: usize) -> Result<Mesh4, MeshError> {
    if nu < 3 || nv < 3 {
        return Err(MeshError::BadParameters(format!(
            "clifford torus {nu},{nv}: each density needs at least 3"
        )));
    }
    check_size("the Clifford torus", nu.saturating_mul(nv))?;
    let id = |i: usize, j: usize| ((i % nu) * nv + j % nv) as u32;
    let s = std::f32::consts::FRAC_1_SQRT_2;
    let mut vertices = Vec::with_capacity(nu * nv);
    for i in 0..nu {
        let u = TAU * i as f32 / nu as f32;
        for j in 0..nv {
            let v = TAU * j as f32 / nv as f32;
            vertices.push(Vec4::new(u.cos(), u.sin(), v.cos(), v.sin()) * s);
        }
    }
    let mut edges = Vec::new();
    let mut faces = Vec::new();
    for i in 0..nu {
        for j in 0..nv {
            edges.push([id(i, j), id(i + 1, j)]);
            edges.push([id(i, j), id(i, j + 1)]);
            faces.push(vec![id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    Mesh4::new(
        format!("clifford-torus:{nu},{nv}"),
        vertices,
        edges,
        faces,
        Vec::new(),
    )
}

/// Which points of S² the Hopf fibres lie over.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum HopfBase {
    /// `count` points on the circle of latitude at `latitude` radians.
    Latitude {
        /// Latitude in radians, −π/2..π/2.
        latitude: f32,
        /// How many fibres.
        count: usize,
    },
    /// A latitude–longitude grid of `n` × `2n` points (poles excluded).
    Grid {
        /// Latitude rows.
        n: usize,
    },
}

/// Great-circle fibres of the Hopf map h(q) = q i q̄ over the chosen base points: the fibre
/// over s is {q_s e^{it}} with q_s i q̄_s = s. Each fibre is a closed polyline of
/// `segments` edges.
pub fn hopf_fibration(base: HopfBase, segments: usize) -> Result<Mesh4, MeshError> {
    if segments < 3 {
        return Err(MeshError::BadParameters(
            "a Hopf fibre needs at least 3 segments".into(),
        ));
    }
    // Counted before anything is allocated: hopf:grid,100000 would be 2·10¹⁰ points.
    let fibres = match base {
        HopfBase::Latitude { count, .. } => count,
        HopfBase::Grid { n } => n.saturating_mul(n).saturating_mul(2),
    };
    check_size("the Hopf fibration", fibres.saturating_mul(segments))?;
    let points: Vec<Vec3> = match base {
        HopfBase::Latitude { latitude, count } => {
            if count == 0 || !latitude.is_finite() {
                return Err(MeshError::BadParameters(
                    "give at least one fibre and a finite latitude".into(),
                ));
            }
            (0..count)
                .map(|k| {
                    let lon = TAU * k as f32 / count as f32;
                    Vec3::new(
                        latitude.cos() * lon.cos(),
                        latitude.cos() * lon.sin(),
                        latitude.sin(),
                    )
                })
                .collect()
        }
        HopfBase::Grid { n } => {
            if n == 0 {
                return Err(MeshError::BadParameters(
                    "the grid needs at least one row".into(),
                ));
            }
            (0..n)
                .flat_map(|r| {
                    let lat = std::f32::consts::PI * ((r as f32 + 0.5) / n as f32 - 0.5);
                    (0..2 * n).map(move |k| {
                        let lon = TAU * k as f32 / (2 * n) as f32;
                        Vec3::new(lat.cos() * lon.cos(), lat.cos() * lon.sin(), lat.sin())
                    })
                })
                .collect()
        }
    };
    let mut vertices = Vec::with_capacity(points.len() * segments);
    let mut edges = Vec::with_capacity(points.len() * segments);
    for s in &points {
        let qs = glam::Quat::from_rotation_arc(Vec3::X, s.normalize_or(Vec3::X));
        let first = vertices.len() as u32;
        for k in 0..segments {
            let t = TAU * k as f32 / segments as f32;
            let q = qs * glam::Quat::from_xyzw(t.sin(), 0.0, 0.0, t.cos());
            vertices.push(Vec4::from(q));
            edges.push([first + k as u32, first + ((k + 1) % segments) as u32]);
        }
    }
    Mesh4::new(
        "hopf fibration".to_owned(),
        vertices,
        edges,
        Vec::new(),
        Vec::new(),
    )
}

/// The (p, q) torus knot on the Clifford torus, (cos pt, sin pt, cos qt, sin qt)/√2, as a
/// closed polyline of `segments` edges.
pub fn torus_knot(p: u32, q: u32, segments: usize) -> Result<Mesh4, MeshError> {
    if p == 0 || q == 0 || segments < 3 {
        return Err(MeshError::BadParameters(format!(
            "torus knot {p},{q}: p and q must be positive"
        )));
    }
    check_size("the torus knot", segments)?;
    let s = std::f32::consts::FRAC_1_SQRT_2;
    let vertices = (0..segments)
        .map(|k| {
            let t = TAU * k as f32 / segments as f32;
            Vec4::new(
                (p as f32 * t).cos(),
                (p as f32 * t).sin(),
                (q as f32 * t).cos(),
                (q as f32 * t).sin(),
            ) * s
        })
        .collect();
    let edges = (0..segments)
        .map(|k| [k as u32, ((k + 1) % segments) as u32])
        .collect();
    Mesh4::new(
        format!("torus-knot:{p},{q}"),
        vertices,
        edges,
        Vec::new(),
        Vec::new(),
    )
}
