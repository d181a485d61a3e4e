//! The six coordinate planes of 4D space.

use std::fmt;
use std::str::FromStr;

use glam::DQuat;

use super::MathError;

/// One of the six coordinate planes. A rotation in plane `ab` by a positive angle turns
/// axis a toward axis b and leaves the complementary plane fixed pointwise.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
#[allow(missing_docs)] // The names say it all.
pub enum Plane {
    Xy,
    Xz,
    Xw,
    Yz,
    Yw,
    Zw,
}

impl Plane {
    /// All six, in the order used everywhere (sliders, readouts, files).
    pub const ALL: [Self; 6] = [Self::Xy, Self::Xz, Self::Xw, Self::Yz, Self::Yw, Self::Zw];

    /// The two axes (a, b) as indices into (x, y, z, w).
    #[must_use]
    pub const fn axes(self) -> (usize, usize) {
        match self {
            Self::Xy => (0, 1),
            Self::Xz => (0, 2),
            Self::Xw => (0, 3),
            Self::Yz => (1, 2),
            Self::Yw => (1, 3),
            Self::Zw => (2, 3),
        }
    }

    /// The lowercase name, e.g. "xw".
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Xy => "xy",
            Self::Xz => "xz",
            Self::Xw => "xw",
            Self::Yz => "yz",
            Self::Yw => "yw",
            Self::Zw => "zw",
        }
    }
}

/// The unit quaternion of coordinate axis `i` of (x, y, z, w): i, j, k or 1.
pub(crate) fn axis_quat(i: usize) -> DQuat {
    let mut a = [0.0; 4];
    a[i] = 1.0;
    DQuat::from_array(a)
}

impl fmt::Display for Plane {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Plane {
    type Err = MathError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let lower = s.trim().to_ascii_lowercase();
        Self::ALL
            .into_iter()
            .find(|p| p.name() == lower)
            .ok_or_else(|| MathError::UnknownPlane(s.to_owned()))
    }
}
