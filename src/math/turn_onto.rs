//! The shortest turn that carries one direction onto another: a simple rotation in the
//! plane they span, by the angle between them (MagicCube4D's "bring it to the eye").

use glam::{DMat4, DVec4};

use super::{MathError, Rot4};

impl Rot4 {
    /// The simple rotation in the plane of `from` and `to` that turns `from`'s direction
    /// onto `to`'s, and its angle in radians (0 to π). Opposite directions span no plane:
    /// the turn is then taken in the plane of `from` and the first axis orthogonal to it.
    /// Fails on zero or non-finite vectors.
    pub fn turn_onto(from: DVec4, to: DVec4) -> Result<(Self, f64), MathError> {
        for (v, what) in [(from, "direction to turn"), (to, "direction to turn onto")] {
            if !v.is_finite() {
                return Err(MathError::NonFinite { what });
            }
            if v.length_squared() == 0.0 {
                return Err(MathError::Zero { what });
            }
        }
        let u = from.normalize();
        let t = to.normalize();
        let cos = u.dot(t).clamp(-1.0, 1.0);
        let angle = cos.acos();
        if angle < 1e-12 {
            return Ok((Self::IDENTITY, 0.0));
        }
        // v: the unit vector of the plane orthogonal to u, on t's side.
        let rest = t - cos * u;
        let v = if rest.length() > 1e-9 {
            rest.normalize()
        } else {
            let axis = [DVec4::X, DVec4::Y, DVec4::Z, DVec4::W]
                .into_iter()
                .map(|a| a - a.dot(u) * u)
                .max_by(|a, b| a.length_squared().total_cmp(&b.length_squared()))
                .unwrap_or(DVec4::X);
            axis.normalize()
        };
        // R = I + (cos θ − 1)(u uᵀ + v vᵀ) + sin θ (v uᵀ − u vᵀ): R u = cos θ u + sin θ v.
        let outer = |a: DVec4, b: DVec4| DMat4::from_cols(a * b.x, a * b.y, a * b.z, a * b.w);
        let (s, c) = angle.sin_cos();
        let m = DMat4::IDENTITY
            + (outer(u, u) + outer(v, v)) * (c - 1.0)
            + (outer(v, u) - outer(u, v)) * s;
        Ok((Self::from_mat4(m)?, angle))
    }
}
