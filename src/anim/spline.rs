//! Quaternion splines on S³, applied to p and q in tandem.
//!
//! End rules (conventions, stated once):
//! - squad takes s₀ = q₀ and s_{N−1} = q_{N−1};
//! - Catmull–Rom and Bézier duplicate the end keys as their missing neighbours;
//! - the B-spline adds phantom controls reflected through the end keys,
//!   c₋₁ = q₀ q₁⁻¹ q₀ (and likewise at the far end), so the curve starts at the first key
//!   and ends at the last, while approximating the keys between.
//!
//! Segment i joins key i to key i+1 with a local parameter s ∈ [0, 1]. Only Catmull–Rom
//! uses the key times as knots (Barry–Goldman), so it stays C¹ in time when keys are
//! unevenly spaced; the other methods are C¹ (B-spline C²) in the key index.

use glam::{DQuat, DVec3};

use crate::math::{Rot4, quat_exp, quat_log, slerp};

/// Which curve joins the keys.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Interpolation {
    /// Piecewise geodesic: slerp of each factor with one joint sign.
    #[default]
    Slerp,
    /// Shoemake's squad.
    Squad,
    /// Catmull–Rom as the Barry–Goldman pyramid of slerps, knots at the key times.
    CatmullRom,
    /// Kim–Kim–Shin cumulative cubic B-spline: C², but it approximates the inner keys.
    BSpline,
    /// Cubic Bézier segments by de Casteljau of slerps, with Catmull–Rom tangents as the
    /// inner control points.
    Bezier,
}

impl Interpolation {
    /// Every method, in menu order.
    pub const ALL: [Self; 5] = [
        Self::Slerp,
        Self::Squad,
        Self::CatmullRom,
        Self::BSpline,
        Self::Bezier,
    ];

    /// The name in files and menus.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Slerp => "slerp",
            Self::Squad => "squad",
            Self::CatmullRom => "catmull-rom",
            Self::BSpline => "b-spline",
            Self::Bezier => "bezier",
        }
    }

    /// True when the curve passes through every key.
    #[must_use]
    pub fn interpolates(self) -> bool {
        self != Self::BSpline
    }
}

/// The keys as (p, q) pairs with signs aligned jointly: each key becomes (−p, −q) when
/// p·p′ + q·q′ < 0 against the previous aligned key. Never one factor alone.
#[must_use]
pub fn align_keys(keys: &[Rot4]) -> Vec<(DQuat, DQuat)> {
    let mut out: Vec<(DQuat, DQuat)> = Vec::with_capacity(keys.len());
    for k in keys {
        let (mut p, mut q) = (k.p(), k.q());
        if let Some(&(pp, pq)) = out.last()
            && pp.dot(p) + pq.dot(q) < 0.0
        {
            p = -p;
            q = -q;
        }
        out.push((p, q));
    }
    out
}

fn log_between(a: DQuat, b: DQuat) -> DVec3 {
    quat_log(a.conjugate() * b)
}

/// Shoemake's squad controls s_i = q_i exp(−(log(q_i⁻¹q_{i+1}) + log(q_i⁻¹q_{i−1}))/4),
/// with s₀ = q₀ and s_{N−1} = q_{N−1}.
#[must_use]
pub fn squad_controls(qs: &[DQuat]) -> Vec<DQuat> {
    let n = qs.len();
    (0..n)
        .map(|i| {
            if i == 0 || i + 1 == n {
                qs[i]
            } else {
                let v = (log_between(qs[i], qs[i + 1]) + log_between(qs[i], qs[i - 1])) / -4.0;
                qs[i] * quat_exp(v)
            }
        })
        .collect()
}

/// The Bézier controls of Catmull–Rom segment i → i+1: b₁ = q_i exp(T_i/3),
/// b₂ = q_{i+1} exp(−T_{i+1}/3), T_j = (log(q_{j−1}⁻¹q_j) + log(q_j⁻¹q_{j+1}))/2 with the end
/// keys duplicated.
#[must_use]
pub fn catmull_rom_bezier_controls(qs: &[DQuat], i: usize) -> [DQuat; 4] {
    let at = |j: isize| qs[j.clamp(0, qs.len() as isize - 1) as usize];
    let tangent = |j: isize| (log_between(at(j - 1), at(j)) + log_between(at(j), at(j + 1))) / 2.0;
    let i = i as isize;
    [
        at(i),
        at(i) * quat_exp(tangent(i) / 3.0),
        at(i + 1) * quat_exp(-tangent(i + 1) / 3.0),
        at(i + 1),
    ]
}

/// De Casteljau's algorithm with slerps on any number of controls.
#[must_use]
pub fn bezier_de_casteljau(controls: &[DQuat], t: f64) -> DQuat {
    let mut level: Vec<DQuat> = controls.to_vec();
    while level.len() > 1 {
        level = level
            .windows(2)
            .map(|w| slerp(w[0], w[1], t, false))
            .collect();
    }
    level.first().copied().unwrap_or(DQuat::IDENTITY)
}

/// The cumulative cubic B-spline basis B̃₁, B̃₂, B̃₃ (Kim, Kim and Shin 1995).
#[must_use]
pub fn bspline_cumulative_basis(s: f64) -> [f64; 3] {
    let (s2, s3) = (s * s, s * s * s);
    [
        (5.0 + 3.0 * s - 3.0 * s2 + s3) / 6.0,
        (1.0 + 3.0 * s + 3.0 * s2 - 2.0 * s3) / 6.0,
        s3 / 6.0,
    ]
}

/// One factor's precomputed curve data.
#[derive(Clone, Debug)]
struct FactorCurve {
    keys: Vec<DQuat>,
    squad: Vec<DQuat>,
    /// B-spline controls with the reflected phantoms: N + 2 of them.
    bspline: Vec<DQuat>,
}

impl FactorCurve {
    fn new(keys: Vec<DQuat>) -> Self {
        let n = keys.len();
        let bspline = if n >= 2 {
            let first = keys[0] * keys[1].conjugate() * keys[0];
            let last = keys[n - 1] * keys[n - 2].conjugate() * keys[n - 1];
            std::iter::once(first)
                .chain(keys.iter().copied())
                .chain(std::iter::once(last))
                .collect()
        } else {
            keys.clone()
        };
        Self {
            squad: squad_controls(&keys),
            keys,
            bspline,
        }
    }

    /// Segment `i` at local s ∈ [0, 1]; `knots` are the key times (Catmull–Rom only).
    fn at(&self, method: Interpolation, knots: &[f64], i: usize, s: f64) -> DQuat {
        let qs = &self.keys;
        let n = qs.len();
        if n == 1 {
            return qs[0];
        }
        let i = i.min(n - 2);
        match method {
            Interpolation::Slerp => slerp(qs[i], qs[i + 1], s, false),
            Interpolation::Squad => {
                let sq = &self.squad;
                slerp(
                    slerp(qs[i], qs[i + 1], s, false),
                    slerp(sq[i], sq[i + 1], s, false),
                    2.0 * s * (1.0 - s),
                    false,
                )
            }
            Interpolation::CatmullRom => catmull_rom_pyramid(qs, knots, i, s),
            Interpolation::BSpline => {
                let c = &self.bspline[i..i + 4];
                let b = bspline_cumulative_basis(s);
                let mut out = c[0];
                for k in 0..3 {
                    out *= quat_exp(log_between(c[k], c[k + 1]) * b[k]);
                }
                out.normalize()
            }
            Interpolation::Bezier => bezier_de_casteljau(&catmull_rom_bezier_controls(qs, i), s),
        }
    }
}

/// Barry–Goldman: three levels of slerps over keys i−1..i+2 with knots t_{i−1}..t_{i+2}.
/// The end keys are duplicated, and their knots mirrored, so every level is defined.
fn catmull_rom_pyramid(qs: &[DQuat], knots: &[f64], i: usize, s: f64) -> DQuat {
    let n = qs.len() as isize;
    let at = |j: isize| qs[j.clamp(0, n - 1) as usize];
    let knot = |j: isize| -> f64 {
        let k = |j: isize| knots.get(j as usize).copied().unwrap_or(j as f64);
        if knots.len() != qs.len() {
            j as f64
        } else if j < 0 {
            2.0 * k(0) - k(1)
        } else if j >= n {
            2.0 * k(n - 1) - k(n - 2)
        } else {
            k(j)
        }
    };
    let i = i as isize;
    let (t0, t1, t2, t3) = (knot(i - 1), knot(i), knot(i + 1), knot(i + 2));
    let t = t1 + s * (t2 - t1);
    let frac = |a: f64, b: f64| if b > a { (t - a) / (b - a) } else { 0.0 };
    let l01 = slerp(at(i - 1), at(i), frac(t0, t1), false);
    let l12 = slerp(at(i), at(i + 1), frac(t1, t2), false);
    let l23 = slerp(at(i + 1), at(i + 2), frac(t2, t3), false);
    slerp(
        slerp(l01, l12, frac(t0, t2), false),
        slerp(l12, l23, frac(t1, t3), false),
        frac(t1, t2),
        false,
    )
}

/// A curve through (or, for the B-spline, near) a list of (p, q) keys: the keys are
/// aligned jointly once, then each factor gets the same curve with the same parameter.
#[derive(Clone, Debug)]
pub struct PairCurve {
    p: FactorCurve,
    q: FactorCurve,
    knots: Vec<f64>,
}

impl PairCurve {
    /// The curve through `keys`, with `knots` the key times (for Catmull–Rom; give
    /// `0, 1, 2, …` or an empty slice for uniform knots).
    #[must_use]
    pub fn new(keys: &[Rot4], knots: &[f64]) -> Self {
        let keys = if keys.is_empty() {
            vec![Rot4::IDENTITY]
        } else {
            keys.to_vec()
        };
        let aligned = align_keys(&keys);
        let knots = if knots.len() == keys.len() {
            knots.to_vec()
        } else {
            (0..keys.len()).map(|i| i as f64).collect()
        };
        Self {
            p: FactorCurve::new(aligned.iter().map(|k| k.0).collect()),
            q: FactorCurve::new(aligned.iter().map(|k| k.1).collect()),
            knots,
        }
    }

    /// The number of segments (keys − 1, at least 0).
    #[must_use]
    pub fn segments(&self) -> usize {
        self.p.keys.len().saturating_sub(1)
    }

    /// Segment `i` at local parameter `s` ∈ [0, 1] (clamped), drawn with `method`.
    pub fn at(&self, method: Interpolation, i: usize, s: f64) -> Rot4 {
        let s = if s.is_finite() {
            s.clamp(0.0, 1.0)
        } else {
            0.0
        };
        Rot4::from_pair(
            self.p.at(method, &self.knots, i, s),
            self.q.at(method, &self.knots, i, s),
        )
        .unwrap_or_default()
    }

    /// The curve at the spline parameter u ∈ [0, N−1] (key i at u = i).
    pub fn at_u(&self, method: Interpolation, u: f64) -> Rot4 {
        let n = self.segments();
        if n == 0 {
            return self.at(method, 0, 0.0);
        }
        let u = if u.is_finite() {
            u.clamp(0.0, n as f64)
        } else {
            0.0
        };
        let i = (u.floor() as usize).min(n - 1);
        self.at(method, i, u - i as f64)
    }
}

/// The orientation at u ∈ [0, N−1] on the curve through `keys` with uniform knots.
pub fn pair_curve(method: Interpolation, keys: &[Rot4], u: f64) -> Rot4 {
    PairCurve::new(keys, &[]).at_u(method, u)
}
