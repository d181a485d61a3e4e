//! Unit-quaternion helpers that glam lacks: checked normalisation, log, exp and powers.
//!
//! All use the atan2 form of the angle, which is accurate both for tiny angles and near π,
//! where `acos` of a dot product loses half the digits.

use glam::{DQuat, DVec3};

use super::MathError;

/// Normalises `q`, refusing zero, NaN and infinite input.
///
/// Scales by the largest component first, so huge or tiny (but nonzero) inputs do not
/// overflow or underflow on the way.
pub fn unit_quat(q: DQuat, what: &'static str) -> Result<DQuat, MathError> {
    if !q.is_finite() {
        return Err(MathError::NonFinite { what });
    }
    let m = q.x.abs().max(q.y.abs()).max(q.z.abs()).max(q.w.abs());
    if m == 0.0 {
        return Err(MathError::Zero { what });
    }
    // Already unit to rounding: leave the bits alone, so stored orientations read back
    // exactly.
    if (q.length_squared() - 1.0).abs() <= 4.0 * f64::EPSILON {
        return Ok(q);
    }
    let s = q / m;
    Ok(s / s.length())
}

/// Splits a unit quaternion into (angle, axis) with q = cos(angle) + axis·sin(angle),
/// angle in [0, π]. The axis is `None` when q is real (±1), where any axis would do.
pub(crate) fn angle_axis_half(q: DQuat) -> (f64, Option<DVec3>) {
    let v = q.xyz();
    let s = v.length();
    let angle = s.atan2(q.w);
    if s > 0.0 {
        (angle, Some(v / s))
    } else {
        (angle, None)
    }
}

/// log of a unit quaternion: the pure quaternion axis·angle with q = exp(axis·angle),
/// angle in [0, π], returned as a 3-vector. log(−1) is taken as π·i by convention.
#[must_use]
pub fn quat_log(q: DQuat) -> DVec3 {
    match angle_axis_half(q) {
        (angle, Some(axis)) => axis * angle,
        (angle, None) => DVec3::X * angle,
    }
}

/// exp of the pure quaternion `v`: cos|v| + (v/|v|) sin|v|.
#[must_use]
pub fn quat_exp(v: DVec3) -> DQuat {
    let a = v.length();
    // sin(a)/a by its Taylor series where the division would lose digits.
    let sinc = if a < 1e-4 {
        1.0 - a * a / 6.0
    } else {
        a.sin() / a
    };
    let u = v * sinc;
    DQuat::from_xyzw(u.x, u.y, u.z, a.cos())
}

/// q^t for a unit quaternion, along the arc of angle ≤ π from 1 to q.
#[must_use]
pub fn quat_pow(q: DQuat, t: f64) -> DQuat {
    quat_exp(quat_log(q) * t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn log_exp_round_trip_near_pi_and_zero() {
        for angle in [0.0, 1e-9, 1e-3, 1.0, std::f64::consts::PI - 1e-6] {
            let axis = DVec3::new(1.0, -2.0, 0.5).normalize();
            let q = quat_exp(axis * angle);
            let back = quat_exp(quat_log(q));
            assert!((back.xyz() - q.xyz()).length() < 1e-14);
            assert!((back.w - q.w).abs() < 1e-14);
        }
    }

    #[test]
    fn unit_quat_refuses_zero_and_nan() {
        assert!(unit_quat(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0), "p").is_err());
        assert!(unit_quat(DQuat::from_xyzw(f64::NAN, 0.0, 0.0, 1.0), "p").is_err());
        assert!(unit_quat(DQuat::from_xyzw(f64::INFINITY, 0.0, 0.0, 1.0), "p").is_err());
        let big = unit_quat(DQuat::from_xyzw(1e300, 0.0, 0.0, 1e300), "p").expect("nonzero");
        assert!((big.length() - 1.0).abs() < 1e-15);
    }
}
