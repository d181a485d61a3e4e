//! Spherical linear interpolation on S³, stable for tiny and near-π arcs.

use glam::{DQuat, DVec4};

/// Slerp from `q0` to `q1` at parameter `t` (any real t: outside [0, 1] it extrapolates
/// along the same great circle, which the Catmull–Rom pyramid needs).
///
/// With `shortest`, `q1` is replaced by `−q1` when q0·q1 < 0, so the arc is at most π/2
/// on S³; without it the arc to `q1` itself is taken, which is what pair interpolation
/// needs after its joint sign choice.
///
/// The arc angle is 2·atan2(|a−b|, |a+b|) and the result cos(tΩ)a + sin(tΩ)e with e the
/// unit tangent toward b: no division by sin Ω, so a 1e-6 arc is as accurate as a large
/// one. For exactly antipodal inputs the great circle is not unique; it is taken through
/// q0·i.
#[must_use]
pub fn slerp(q0: DQuat, q1: DQuat, t: f64, shortest: bool) -> DQuat {
    let a = DVec4::from(q0);
    let mut b = DVec4::from(q1);
    if shortest && a.dot(b) < 0.0 {
        b = -b;
    }
    let omega = 2.0 * (a - b).length().atan2((a + b).length());
    if omega == 0.0 {
        return q0;
    }
    let tangent = b - a * a.dot(b);
    let len = tangent.length();
    let e = if len > 0.0 {
        tangent / len
    } else {
        DVec4::from(q0 * DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0))
    };
    let (s, c) = (t * omega).sin_cos();
    DQuat::from_vec4(a * c + e * s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn endpoints_are_exact_enough() {
        let q0 = DQuat::from_xyzw(0.1, 0.2, 0.3, 0.9).normalize();
        let q1 = DQuat::from_xyzw(-0.5, 0.4, 0.1, 0.2).normalize();
        assert!((slerp(q0, q1, 0.0, false) - q0).length() < 1e-15);
        assert!((slerp(q0, q1, 1.0, false) - q1).length() < 1e-14);
    }

    #[test]
    fn exactly_antipodal_goes_through_q0_i() {
        let q0 = DQuat::from_xyzw(0.0, 0.0, 0.0, 1.0);
        let mid = slerp(q0, -q0, 0.5, false);
        assert!((mid - DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0)).length() < 1e-15);
    }
}
