//! The written form of a quaternion: named fields, real part first for people.

use glam::DQuat;

/// A quaternion as `{"w": …, "x": …, "y": …, "z": …}` in JSON files and output.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)] // The component names are the documentation.
pub struct QuatWxyz {
    pub w: f64,
    pub x: f64,
    pub y: f64,
    pub z: f64,
}

impl From<DQuat> for QuatWxyz {
    fn from(q: DQuat) -> Self {
        Self {
            w: q.w,
            x: q.x,
            y: q.y,
            z: q.z,
        }
    }
}

impl From<QuatWxyz> for DQuat {
    fn from(q: QuatWxyz) -> Self {
        DQuat::from_xyzw(q.x, q.y, q.z, q.w)
    }
}
