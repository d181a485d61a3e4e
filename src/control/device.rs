//! The device-neutral 3-DOF and 6-DOF controller (Hanson, *Visualizing Quaternions*,
//! ch. 29): six axes from a space mouse or a gamepad become six plane rates
//! ω = (xy, xz, xw, yz, yw, zw) in radians a second, composed into the orientation as the
//! exponential of the bivector, like the rolling ball, and as path-dependent.
//!
//! The three translations drive xw, yw and zw (the 3-DOF controller that generalises the
//! rolling ball); the three rotations drive yz, zx and xy, the ordinary 3D turn.

use crate::math::Rot4;

/// How the six axes are used.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum DeviceMode {
    /// All six planes.
    #[default]
    SixDof,
    /// Only the translations, driving xw, yw and zw.
    ThreeDof,
    /// Only the strongest axis moves its plane.
    Dominant,
}

/// The mapping from axes to rates.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct DeviceSettings {
    /// Six axes, three or one.
    pub mode: DeviceMode,
    /// Axis values below this (of full scale, 0..1) count as rest.
    pub dead_zone: f32,
    /// Degrees a second at full deflection.
    pub speed_deg_per_s: f32,
    /// The response curve's exponent: 1 linear, 2 gentle near rest.
    pub curve: f32,
    /// Reverse an axis: tx, ty, tz, rx, ry, rz.
    pub invert: [bool; 6],
    /// Swap the translations with the rotations (devices that report them the other way).
    pub swap: bool,
    /// How a gamepad's sticks, triggers and buttons map onto the six axes and actions.
    pub pad: super::gamepad::PadMapping,
}

impl Default for DeviceSettings {
    fn default() -> Self {
        Self {
            mode: DeviceMode::SixDof,
            dead_zone: 0.08,
            speed_deg_per_s: 90.0,
            curve: 1.5,
            invert: [false; 6],
            swap: false,
            pad: super::gamepad::PadMapping::default(),
        }
    }
}

/// One reading of a device's six axes, each −1..1 of full scale: translations tx, ty,
/// tz, then rotations rx, ry, rz.
pub type Axes6 = [f32; 6];

/// The plane rates, radians a second, in xy, xz, xw, yz, yw, zw order, for `axes`.
#[must_use]
pub fn plane_rates(axes: Axes6, s: &DeviceSettings) -> [f64; 6] {
    let mut a = axes.map(|v| {
        if v.is_finite() {
            v.clamp(-1.0, 1.0)
        } else {
            0.0
        }
    });
    if s.swap {
        a = [a[3], a[4], a[5], a[0], a[1], a[2]];
    }
    for (v, inv) in a.iter_mut().zip(s.invert) {
        if inv {
            *v = -*v;
        }
    }
    let dz = s.dead_zone.clamp(0.0, 0.99);
    let curve = if s.curve.is_finite() {
        s.curve.clamp(0.2, 5.0)
    } else {
        1.0
    };
    // Past the dead zone the response starts from 0, so there is no jump at its edge.
    let shaped = a.map(|v| {
        let m = ((v.abs() - dz) / (1.0 - dz)).max(0.0);
        m.powf(curve) * v.signum()
    });
    let shaped = match s.mode {
        DeviceMode::SixDof => shaped,
        DeviceMode::ThreeDof => [shaped[0], shaped[1], shaped[2], 0.0, 0.0, 0.0],
        DeviceMode::Dominant => {
            let i = (0..6)
                .max_by(|&i, &j| shaped[i].abs().total_cmp(&shaped[j].abs()))
                .unwrap_or(0);
            std::array::from_fn(|k| if k == i { shaped[k] } else { 0.0 })
        }
    };
    let speed = f64::from(if s.speed_deg_per_s.is_finite() {
        s.speed_deg_per_s.clamp(0.0, 3600.0)
    } else {
        0.0
    })
    .to_radians();
    let [tx, ty, tz, rx, ry, rz] = shaped.map(f64::from);
    // +tx turns x toward w; rx turns y toward z, ry z toward x (so −xz), rz x toward y.
    [rz, -ry, tx, rx, ty, tz].map(|r| r * speed)
}

/// The turn of `dt` seconds at `rates`: the exponential of the bivector, identity when
/// nothing moves.
pub fn device_step(rates: [f64; 6], dt: f64) -> Rot4 {
    if !dt.is_finite() || dt <= 0.0 {
        return Rot4::IDENTITY;
    }
    Rot4::from_plane_rates(rates.map(|r| r * dt)).unwrap_or(Rot4::IDENTITY)
}

/// Whether a reading moves anything (outside the dead zone, in the mode's axes).
#[must_use]
pub fn moving(axes: Axes6, s: &DeviceSettings) -> bool {
    plane_rates(axes, s).iter().any(|r| *r != 0.0)
}
