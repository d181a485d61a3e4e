//! Quaternion splines on S³, applied to p and q in tandem.
//!
//! End rules (conventions, stated once): squad takes s₀ = q₀ and s_{N−1} = q_{N−1};
//! Catmull–Rom duplicates the end keys as their missing neighbours. The spline parameter
//! u runs over [0, N−1], key i at u = i.

use glam::DQuat;

use crate::math::{Rot4, quat_exp, quat_log, slerp};

/// Which curve joins the keys.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Interpolation {
    /// Piecewise geodesic: slerp of each factor with one joint sign.
    Slerp,
    /// Shoemake's squad.
    Squad,
    /// Catmull–Rom as the Barry–Goldman pyramid of slerps.
    CatmullRom,
    /// Catmull–Rom tangents as Bézier control points, by de Casteljau of slerps.
    CatmullRomBezier,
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

fn log_between(a: DQuat, b: DQuat) -> glam::DVec3 {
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

/// One factor's curve at u ∈ [0, N−1].
fn factor_curve(method: Interpolation, qs: &[DQuat], s: &[DQuat], u: f64) -> DQuat {
    let n = qs.len();
    if n == 1 {
        return qs[0];
    }
    let u = u.clamp(0.0, (n - 1) as f64);
    let i = (u.floor() as usize).min(n - 2);
    let t = u - i as f64;
    match method {
        Interpolation::Slerp => slerp(qs[i], qs[i + 1], t, false),
        Interpolation::Squad => slerp(
            slerp(qs[i], qs[i + 1], t, false),
            slerp(s[i], s[i + 1], t, false),
            2.0 * t * (1.0 - t),
            false,
        ),
        Interpolation::CatmullRom => {
            let at = |j: isize| qs[j.clamp(0, n as isize - 1) as usize];
            let (q0, q1, q2, q3) = (
                at(i as isize - 1),
                at(i as isize),
                at(i as isize + 1),
                at(i as isize + 2),
            );
            let l01 = slerp(q0, q1, t + 1.0, false);
            let l12 = slerp(q1, q2, t, false);
            let l23 = slerp(q2, q3, t - 1.0, false);
            slerp(
                slerp(l01, l12, (t + 1.0) / 2.0, false),
                slerp(l12, l23, t / 2.0, false),
                t,
                false,
            )
        }
        Interpolation::CatmullRomBezier => {
            bezier_de_casteljau(&catmull_rom_bezier_controls(qs, i), t)
        }
    }
}

/// The orientation at u ∈ [0, N−1] on the curve through `keys`: the keys are aligned
/// jointly, then the same curve runs on the p list and the q list.
pub fn pair_curve(method: Interpolation, keys: &[Rot4], u: f64) -> Rot4 {
    if keys.is_empty() {
        return Rot4::IDENTITY;
    }
    let aligned = align_keys(keys);
    let ps: Vec<DQuat> = aligned.iter().map(|k| k.0).collect();
    let qs: Vec<DQuat> = aligned.iter().map(|k| k.1).collect();
    let (sp, sq) = if method == Interpolation::Squad {
        (squad_controls(&ps), squad_controls(&qs))
    } else {
        (Vec::new(), Vec::new())
    };
    let u = if u.is_finite() { u } else { 0.0 };
    Rot4::from_pair(
        factor_curve(method, &ps, &sp, u),
        factor_curve(method, &qs, &sq, u),
    )
    .unwrap_or_default()
}
