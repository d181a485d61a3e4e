//! The 3D camera's controls: orbiting by a drag and zooming by the wheel, in the same units
//! the pointer delivers (logical pixels and scroll points).

use crate::scene::Camera3;

/// Degrees of orbit per pixel of drag.
const ORBIT_DEG_PER_PX: f32 = 0.4;

/// Zoom factor exponent per scroll point: a scroll of `s` scales the distance by e^(−s k).
const ZOOM_PER_POINT: f32 = 0.002;

/// Orbits by a drag of (`dx`, `dy`) pixels: right turns the yaw down (the object seems
/// to follow the pointer), down raises the pitch, which stays short of the poles.
pub fn orbit(cam: &mut Camera3, dx: f32, dy: f32) {
    cam.yaw_deg = (cam.yaw_deg - dx * ORBIT_DEG_PER_PX).rem_euclid(360.0);
    cam.pitch_deg = (cam.pitch_deg + dy * ORBIT_DEG_PER_PX).clamp(-89.0, 89.0);
}

/// Zooms by a scroll of `scroll` points (positive: closer), keeping the distance in
/// 0.2..=500.
pub fn zoom(cam: &mut Camera3, scroll: f32) {
    if scroll.is_finite() {
        cam.distance = (cam.distance * (-scroll * ZOOM_PER_POINT).exp()).clamp(0.2, 500.0);
    }
}
