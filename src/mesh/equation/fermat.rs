//! Fermat surfaces z₁ⁿ + z₂ⁿ = 1 in C², by Hanson's construction ("A construction for
//! computer visualization of certain complex curves", Notices AMS 41, 1994): n² patches
//! z₁ = e^{2πi k₁/n} cosh(ξ + iθ)^{2/n}, z₂ = e^{2πi k₂/n} (−i sinh(ξ + iθ))^{2/n} over
//! ξ ∈ [−a, a], θ ∈ [0, π/2], each a part of its own colour. Then z₁ⁿ + z₂ⁿ =
//! cosh² − sinh² = 1.

use glam::Vec4;
use num_complex::Complex64 as C;

use crate::mesh::{Mesh4, MeshError, Part};

/// The largest n.
pub const MAX_N: u32 = 12;

/// The half width a of ξ's range: far enough out that the patches read as a surface.
const XI: f64 = 1.25;

/// Builds `fermat:n` with an `m × m` grid per patch.
pub fn fermat(n: u32, m: usize) -> Result<Mesh4, MeshError> {
    if !(2..=MAX_N).contains(&n) {
        return Err(MeshError::BadParameters(format!(
            "fermat:{n}: n is 2 to {MAX_N} (fermat:3 is the cubic)"
        )));
    }
    super::check_points(m, m)?;
    let patches = (n * n) as usize;
    if (m + 1) * (m + 1) * patches > super::MAX_POINTS {
        return Err(MeshError::BadParameters(format!(
            "fermat:{n} @ {m}: {} points is too many (at most {})",
            (m + 1) * (m + 1) * patches,
            super::MAX_POINTS
        )));
    }
    let nf = f64::from(n);
    let root = |k: u32| C::from_polar(1.0, std::f64::consts::TAU * f64::from(k) / nf);
    let (mut vertices, mut edges, mut faces, mut parts) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut colors = Vec::new();
    for k1 in 0..n {
        for k2 in 0..n {
            let (v0, e0, f0) = (vertices.len(), edges.len(), faces.len());
            for i in 0..=m {
                for j in 0..=m {
                    let xi = -XI + 2.0 * XI * i as f64 / m as f64;
                    let theta = std::f64::consts::FRAC_PI_2 * j as f64 / m as f64;
                    let s = C::new(xi, theta);
                    let z1 = root(k1) * s.cosh().powf(2.0 / nf);
                    let z2 = root(k2) * (C::new(0.0, -1.0) * s.sinh()).powf(2.0 / nf);
                    vertices.push(Vec4::new(
                        z1.re as f32,
                        z1.im as f32,
                        z2.re as f32,
                        z2.im as f32,
                    ));
                }
            }
            let at = |i: usize, j: usize| (v0 + i * (m + 1) + j) as u32;
            for i in 0..m {
                for j in 0..m {
                    faces.push(vec![at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)]);
                    edges.push([at(i, j), at(i + 1, j)]);
                    edges.push([at(i, j), at(i, j + 1)]);
                }
                edges.push([at(i, m), at(i + 1, m)]);
            }
            for j in 0..m {
                edges.push([at(m, j), at(m, j + 1)]);
            }
            // Hanson's colouring: the patch's two roots of unity pick hue and lightness.
            let hue = f64::from(k1) / nf;
            let light = 0.45 + 0.35 * f64::from(k2) / nf.max(2.0);
            let color = hsl(hue, 0.7, light);
            colors.extend(std::iter::repeat_n(color, faces.len() - f0));
            parts.push(Part {
                name: format!("patch k1={k1} k2={k2}"),
                color: Some(color),
                vertices: v0..vertices.len(),
                edges: e0..edges.len(),
                faces: f0..faces.len(),
            });
        }
    }
    Mesh4::new(format!("fermat:{n}"), vertices, edges, faces, Vec::new())?
        .with_face_colors(colors)?
        .with_parts(parts)
}

/// An opaque RGBA colour from hue, saturation and lightness, each 0 to 1.
fn hsl(h: f64, s: f64, l: f64) -> [f32; 4] {
    let c = (1.0 - (2.0 * l - 1.0).abs()) * s;
    let x = c * (1.0 - ((h * 6.0) % 2.0 - 1.0).abs());
    let (r, g, b) = match (h * 6.0) as u32 {
        0 => (c, x, 0.0),
        1 => (x, c, 0.0),
        2 => (0.0, c, x),
        3 => (0.0, x, c),
        4 => (x, 0.0, c),
        _ => (c, 0.0, x),
    };
    let m = l - c / 2.0;
    [(r + m) as f32, (g + m) as f32, (b + m) as f32, 1.0]
}
