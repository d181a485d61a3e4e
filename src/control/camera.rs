//! The 3D camera's controls: orbiting by a drag, and zooming in even wheel notches that
//! glide to their target.

use crate::scene::Camera3;

/// Degrees of orbit per pixel of drag.
const ORBIT_DEG_PER_PX: f32 = 0.4;

/// Orbits by a drag of (`dx`, `dy`) pixels: right turns the yaw down (the object seems
/// to follow the pointer), down raises the pitch, which stays short of the poles.
pub fn orbit(cam: &mut Camera3, dx: f32, dy: f32) {
    cam.yaw_deg = (cam.yaw_deg - dx * ORBIT_DEG_PER_PX).rem_euclid(360.0);
    cam.pitch_deg = (cam.pitch_deg + dy * ORBIT_DEG_PER_PX).clamp(-89.0, 89.0);
}

/// The distance factor of one wheel notch: every notch the same step, in and out.
pub const ZOOM_STEP: f32 = 1.1;

/// Scroll points counted as one notch when the wheel reports points (touchpads).
pub const POINTS_PER_NOTCH: f32 = 50.0;

/// Seconds in which a zoom covers about 95 % of the way to its target.
pub const ZOOM_SECONDS: f32 = 0.15;

/// The distance `notches` wheel notches (positive: closer) from `distance`, within the
/// camera's limits.
#[must_use]
pub fn zoomed(distance: f32, notches: f32) -> f32 {
    let limits = crate::scene::limits::DISTANCE;
    if !notches.is_finite() || !distance.is_finite() {
        return distance;
    }
    (distance * ZOOM_STEP.powf(-notches)).clamp(*limits.start(), *limits.end())
}

/// A smooth move of the camera's distance to a target: framing and wheel notches glide
/// rather than jump.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ZoomGlide {
    /// Where the distance is going.
    pub target: f32,
}

impl ZoomGlide {
    /// Moves `cam` on by `dt` seconds toward the target (exponentially, so each frame
    /// covers the same fraction whatever the rate); false once it has arrived.
    pub fn step(&self, cam: &mut Camera3, dt: f32) -> bool {
        let left = self.target - cam.distance;
        // NaN counts as arrived.
        let far = left.abs() > self.target.abs() * 1e-4;
        if !far || !dt.is_finite() {
            cam.distance = self.target;
            return false;
        }
        // 95 % in ZOOM_SECONDS: e^(−3) ≈ 0.05.
        let keep = (-3.0 * dt.max(0.0) / ZOOM_SECONDS).exp();
        cam.distance = self.target - left * keep;
        true
    }
}
