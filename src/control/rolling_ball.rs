//! Hanson's rolling ball (Graphics Gems III, 3D; Gems V, N-D) and release momentum.
//!
//! Unlike the arcball it composes per pointer event, so it depends on the path: a small
//! closed loop of the pointer leaves a net rotation about the view axis (holonomy).

use glam::{DQuat, DVec2, DVec3, DVec4};

use crate::math::{Rot4, arcball_simple, quat_exp, quat_log};

/// Which rolling ball.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum RollingMode {
    /// The 3D rolling ball on xyz: axis perpendicular to the motion, angle atan(|d|/R).
    Rot3,
    /// 4D: displacement (dx, dy, 0) rotates in the xw and yw planes, as in Meshview.
    Rot4,
    /// 4D with vertical motion on z: the xw and zw planes.
    Rot4Depth,
}

/// The rotation for one pointer step `delta` (pixels, y down) on a ball of `radius`
/// pixels. Compose it on the left of the current orientation. A zero step, zero radius or
/// non-finite input gives the identity.
pub fn rolling_step(mode: RollingMode, delta: DVec2, radius: f64) -> Rot4 {
    let d = DVec2::new(delta.x, -delta.y);
    let r = d.length();
    if !(r > 0.0 && r.is_finite() && radius > 0.0 && radius.is_finite()) {
        return Rot4::IDENTITY;
    }
    let theta = (r / radius).atan();
    match mode {
        RollingMode::Rot3 => {
            let n = DVec3::new(-d.y, d.x, 0.0) / r;
            Rot4::from_rot3(DQuat::from_axis_angle(n, theta)).unwrap_or_default()
        }
        RollingMode::Rot4 | RollingMode::Rot4Depth => {
            // Gems V: e_w ↦ cos θ e_w + sin θ n, n the unit displacement in xyz.
            let n = if mode == RollingMode::Rot4 {
                DVec3::new(d.x, d.y, 0.0)
            } else {
                DVec3::new(d.x, 0.0, d.y)
            } / r;
            let (s, c) = theta.sin_cos();
            arcball_simple(DVec4::W, (n * s).extend(c)).unwrap_or_default()
        }
    }
}

/// Angular velocity kept after a release, decaying exponentially.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Momentum {
    p_rate: DVec3,
    q_rate: DVec3,
}

/// The decay time of momentum, seconds.
pub const MOMENTUM_DECAY_S: f64 = 0.6;

impl Momentum {
    /// The momentum of the last step `step`, taken over `dt` seconds. `None` for a step too
    /// slow to keep spinning, or a zero or non-finite `dt`.
    #[must_use]
    pub fn from_step(step: Rot4, dt: f64) -> Option<Self> {
        if !(dt > 1e-4 && dt.is_finite()) {
            return None;
        }
        // The pair near (1, 1), so the logs are small angles, not near π.
        let (p, q) = if step.p().w < 0.0 {
            (-step.p(), -step.q())
        } else {
            (step.p(), step.q())
        };
        let m = Self {
            p_rate: quat_log(p) / dt,
            q_rate: quat_log(q) / dt,
        };
        (m.speed() > 0.05).then_some(m)
    }

    /// The rotation for the next `dt` seconds, and the momentum after them (`None` once it
    /// has died away).
    pub fn advance(self, dt: f64) -> (Rot4, Option<Self>) {
        let dt = if dt.is_finite() {
            dt.clamp(0.0, 0.1)
        } else {
            0.0
        };
        let step = Rot4::from_pair(quat_exp(self.p_rate * dt), quat_exp(self.q_rate * dt))
            .unwrap_or_default();
        let k = (-dt / MOMENTUM_DECAY_S).exp();
        let next = Self {
            p_rate: self.p_rate * k,
            q_rate: self.q_rate * k,
        };
        (step, (next.speed() > 0.02).then_some(next))
    }

    /// Radians per second of the faster factor.
    #[must_use]
    pub fn speed(&self) -> f64 {
        self.p_rate.length().max(self.q_rate.length())
    }
}
