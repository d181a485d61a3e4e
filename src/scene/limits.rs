//! The valid range of every number in a scene, in one table: files and command-line flags
//! outside them are refused with a message naming the value and its range, and state
//! restored from storage is clamped into them.

use std::ops::RangeInclusive;

/// The projection blend: 0 orthographic, 1 perspective, 2 stereographic.
pub const BLEND: RangeInclusive<f32> = 0.0..=2.0;
/// The 4D eye's distance along w, in circumradii: outside the unit 3-sphere.
pub const EYE_DISTANCE: RangeInclusive<f32> = 1.1..=100.0;
/// Edge width in points.
pub const EDGE_WIDTH: RangeInclusive<f32> = 0.1..=50.0;
/// Vertex diameter in points.
pub const VERTEX_SIZE: RangeInclusive<f32> = 0.5..=100.0;
/// Opacities, strengths and colour components.
pub const UNIT: RangeInclusive<f32> = 0.0..=1.0;
/// Cell shrink toward the centroid (1 = none).
pub const SHRINK: RangeInclusive<f32> = 0.05..=1.0;
/// The 3D camera's vertical field of view, degrees.
pub const FOV_DEG: RangeInclusive<f32> = 5.0..=120.0;
/// The 3D camera's distance from the origin.
pub const DISTANCE: RangeInclusive<f32> = 0.2..=500.0;
/// The 3D camera's pitch, degrees: short of the poles, where "up" is undefined.
pub const PITCH_DEG: RangeInclusive<f32> = -89.0..=89.0;
/// A cosine: the back-cell culling threshold.
pub const COSINE: RangeInclusive<f32> = -1.0..=1.0;
/// Where the default 4D-depth window ends: beyond everything a unit mesh reaches.
pub const W_RANGE_END: f32 = 2.0;
/// The ends of the 4D-depth window.
pub const W_RANGE: RangeInclusive<f32> = -W_RANGE_END..=W_RANGE_END;
/// The slice's offset h (the object spans −1..1; beyond it the section is empty).
pub const SLICE_OFFSET: RangeInclusive<f32> = -100.0..=100.0;
/// The 3D camera's yaw, degrees (wrapped into 0..360 afterwards).
pub const YAW_DEG: RangeInclusive<f32> = -36_000.0..=36_000.0;

/// A number as messages show it: plainly when it is of ordinary size, in exponent form
/// when it is huge or tiny (1e30, not thirty-one digits).
#[must_use]
pub fn shown_number(x: f64) -> String {
    if !x.is_finite() || x == 0.0 {
        return format!("{x}");
    }
    // At most 6 significant digits: a value typed with 300 is not echoed with 300.
    let e = format!("{x:.5e}");
    let (mantissa, exp) = e.split_once('e').unwrap_or((&e, "0"));
    let mantissa = if mantissa.contains('.') {
        mantissa.trim_end_matches('0').trim_end_matches('.')
    } else {
        mantissa
    };
    let exp: i32 = exp.parse().unwrap_or(0);
    if (-4..6).contains(&exp) {
        let rounded: f64 = format!("{mantissa}e{exp}").parse().unwrap_or(x);
        format!("{rounded}")
    } else {
        format!("{mantissa}e{exp}")
    }
}

/// [`shown_number`] for an `f32`, in its own shortest digits.
fn shown_f32(x: f32) -> String {
    shown_number(format!("{x}").parse().unwrap_or(f64::from(x)))
}

/// `value` if it is finite and in `range`, else a message naming `name`, the value and
/// the range.
pub fn check(name: &str, value: f32, range: &RangeInclusive<f32>) -> Result<f32, String> {
    if value.is_finite() && range.contains(&value) {
        Ok(value)
    } else if !value.is_finite() {
        Err(format!(
            "{name} {} is not a finite number; its range is {}..={}",
            shown_f32(value),
            range.start(),
            range.end()
        ))
    } else {
        Err(format!(
            "{name} {} is outside its range {}..={}",
            shown_f32(value),
            range.start(),
            range.end()
        ))
    }
}

/// `value` clamped into `range`, or `default` when it is not a number (for restored state,
/// which must never stop the viewer).
#[must_use]
pub fn clamp(value: f32, range: &RangeInclusive<f32>, default: f32) -> f32 {
    if value.is_finite() {
        value.clamp(*range.start(), *range.end())
    } else {
        default
    }
}
