//! Stereo pairs: two 3D eyes either side of the camera, and the two ways of putting their
//! pictures in one image (an anaglyph, or side by side). Pure pixel arithmetic: the
//! renderer draws each eye.

use super::Camera3;

/// How a stereo pair is shown.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum StereoMode {
    /// One eye: no stereo.
    #[default]
    Off,
    /// Red for the left eye, cyan for the right, in one picture (red–cyan glasses).
    Anaglyph,
    /// The left eye's picture on the left, the right's on the right, each half the width
    /// (parallel viewing).
    SideBySide,
    /// The right eye's picture on the left, the left's on the right, each half the width
    /// (crossed eyes).
    CrossEye,
}

super::names::named_enum!(
    StereoMode,
    [
        ("off", StereoMode::Off),
        ("anaglyph", StereoMode::Anaglyph),
        ("side-by-side", StereoMode::SideBySide),
        ("cross-eye", StereoMode::CrossEye)
    ]
);

impl StereoMode {
    /// Every mode, in menu order.
    pub const ALL: [Self; 4] = [Self::Off, Self::Anaglyph, Self::SideBySide, Self::CrossEye];

    /// The menu name.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Off => "off",
            Self::Anaglyph => "anaglyph",
            Self::SideBySide => "side by side",
            Self::CrossEye => "cross-eye",
        }
    }
}

/// The eyes' separation as the angle they make at the origin, degrees: the default.
pub const DEFAULT_EYE_ANGLE_DEG: f32 = 4.0;

/// The valid eye angles, degrees.
pub const EYE_ANGLE_DEG: std::ops::RangeInclusive<f32> = 0.0..=20.0;

/// The camera of one eye: the camera turned about the vertical axis through the origin by
/// half the eyes' angle, to the left (`right` false) or the right. Each eye looks at the
/// origin, so a point there has no parallax and nearer points have crossed parallax.
#[must_use]
pub fn eye_camera(camera: &Camera3, eye_angle_deg: f32, right: bool) -> Camera3 {
    let half = 0.5 * eye_angle_deg.clamp(*EYE_ANGLE_DEG.start(), *EYE_ANGLE_DEG.end());
    Camera3 {
        // Yaw turns the eye toward +x (the picture's right) as it grows.
        yaw_deg: camera.yaw_deg + if right { half } else { -half },
        ..*camera
    }
}

/// Where a click at `x` (pixels from the picture's left) of a picture `width` pixels wide
/// lands in a stereo pair: the eye whose picture is there (`Some(true)`: the right eye;
/// `None`: the camera itself, for a single picture or an anaglyph, where the two eyes'
/// images lie either side of the camera's), the left edge of that eye's pane and its width.
#[must_use]
pub fn eye_at(mode: StereoMode, x: f32, width: u32) -> (Option<bool>, u32, u32) {
    let half = width / 2;
    let right_half = x >= half as f32;
    match mode {
        StereoMode::Off | StereoMode::Anaglyph => (None, 0, width),
        StereoMode::SideBySide | StereoMode::CrossEye => {
            let cross = mode == StereoMode::CrossEye;
            let left = if right_half { half } else { 0 };
            let pane = if right_half { width - half } else { half };
            (Some(right_half != cross), left, pane.max(1))
        }
    }
}

/// Rec. 709 luma of an RGBA8 pixel.
fn luma(p: &[u8]) -> u8 {
    let y = 0.2126 * f32::from(p[0]) + 0.7152 * f32::from(p[1]) + 0.0722 * f32::from(p[2]);
    y.round().clamp(0.0, 255.0) as u8
}

/// A grey anaglyph of two same-sized RGBA8 pictures: red is the left eye's brightness,
/// green and blue the right eye's, alpha opaque. `None` when the sizes differ.
#[must_use]
pub fn anaglyph(left: &[u8], right: &[u8]) -> Option<Vec<u8>> {
    if left.len() != right.len() || !left.len().is_multiple_of(4) {
        return None;
    }
    Some(
        left.chunks_exact(4)
            .zip(right.chunks_exact(4))
            .flat_map(|(l, r)| {
                let (yl, yr) = (luma(l), luma(r));
                [yl, yr, yr, 255]
            })
            .collect(),
    )
}

/// Two RGBA8 pictures of `size` each, side by side in one of twice the width: `first` on
/// the left. `None` when a picture is not that size.
#[must_use]
pub fn side_by_side(first: &[u8], second: &[u8], size: [u32; 2]) -> Option<Vec<u8>> {
    let row = size[0] as usize * 4;
    let len = row * size[1] as usize;
    if first.len() != len || second.len() != len {
        return None;
    }
    let mut out = Vec::with_capacity(2 * len);
    for (a, b) in first.chunks_exact(row).zip(second.chunks_exact(row)) {
        out.extend_from_slice(a);
        out.extend_from_slice(b);
    }
    Some(out)
}
