//! Keyframes and the animation they make, as plain serde data: the animation file is this
//! struct as JSON, versioned, with quaternions as `{"w", "x", "y", "z"}`.

use crate::math::{MathError, Rot4};
use crate::scene::{Camera3, Orientation, Projection4, Style};

use super::Interpolation;

/// The animation file format version this build writes and reads.
pub const ANIMATION_VERSION: u32 = 1;

/// The largest key time or hold, in seconds (about 115 days): longer than any animation
/// needs, and far from where f64 frame times 1 ms apart coincide (about 4.5e12 s, where
/// the 1e15 s repeated sample times).
pub const MAX_KEY_TIME: f64 = 1e7;

/// The smallest time between two keys, and the least motion left after a hold (seconds).
pub const MIN_GAP: f64 = 1e-3;

/// Why an animation could not be used.
#[derive(Debug, thiserror::Error)]
pub enum AnimError {
    /// Not valid JSON for an animation (serde's message, which names the field and place).
    #[error("not a valid animation file: {}", crate::scene::plain_serde(.0))]
    Parse(serde_json::Error),
    /// Not an animation file at all, or of a version this build does not read.
    #[error("{0}")]
    Kind(String),
    /// A key's (p, q) is not a rotation.
    // Not named `source`, which thiserror would also make the cause: a chain printer
    // (anyhow's `{:#}`) would then say it twice.
    #[error("keyframe {index}: {problem}")]
    Orientation {
        /// Which key (0-based).
        index: usize,
        /// What is wrong with it.
        problem: MathError,
    },
    /// A key's time, hold or easing is unusable.
    #[error("keyframe {index}: {message}")]
    Key {
        /// Which key (0-based).
        index: usize,
        /// What is wrong with it.
        message: String,
    },
    /// A bad argument: frame rate, time.
    #[error("{0}")]
    Argument(String),
}

impl From<serde_json::Error> for AnimError {
    fn from(e: serde_json::Error) -> Self {
        Self::Parse(e)
    }
}

impl From<crate::scene::SceneError> for AnimError {
    fn from(e: crate::scene::SceneError) -> Self {
        match e {
            crate::scene::SceneError::Parse(e) => Self::Parse(e),
            other => Self::Kind(other.to_string()),
        }
    }
}

/// One keyframe: where the object is turned at a time, and how the motion leaves and
/// arrives. In files its p and q stand beside the time (see [`KeyframeFields`]).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(from = "KeyframeFields", into = "KeyframeFields")]
pub struct Keyframe {
    /// When the key is reached, in seconds.
    pub time: f64,
    /// The orientation (p, q).
    pub orientation: Orientation,
    /// Seconds the orientation is held after `time` before moving on.
    pub hold: f64,
    /// 0..1: how much the motion slows to rest arriving at this key (0 = none).
    pub ease_in: f64,
    /// 0..1: how much the motion starts from rest leaving this key.
    pub ease_out: f64,
    /// A name shown on the timeline.
    pub label: Option<String>,
    /// The 4D projection at this key (else the animation's).
    pub projection: Option<Projection4>,
    /// The 3D camera at this key (else the animation's).
    pub camera: Option<Camera3>,
    /// The method of the segment that leaves this key (else the animation's).
    pub interpolation: Option<Interpolation>,
    /// The slice's offset h at this key: a channel interpolated with the orientation.
    pub slice_offset: Option<f64>,
    /// The net's fold at this key (0 folded, 1 flat): a channel like the slice offset.
    pub net_fold: Option<f64>,
}

/// A keyframe as the file spells it: p and q beside the time. A field of its own rather
/// than serde's `flatten`, so a misspelt field is refused (flatten cannot deny them).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct KeyframeFields {
    /// When the key is reached, in seconds.
    pub time: f64,
    /// Left quaternion.
    pub p: crate::math::QuatWxyz,
    /// Right quaternion.
    pub q: crate::math::QuatWxyz,
    /// Seconds the orientation is held after `time` before moving on.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub hold: f64,
    /// 0..1: how much the motion slows to rest arriving at this key (0 = none).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub ease_in: f64,
    /// 0..1: how much the motion starts from rest leaving this key.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub ease_out: f64,
    /// A name shown on the timeline.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub label: Option<String>,
    /// The 4D projection at this key (else the animation's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub projection: Option<Projection4>,
    /// The 3D camera at this key (else the animation's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub camera: Option<Camera3>,
    /// The method of the segment that leaves this key (else the animation's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub interpolation: Option<Interpolation>,
    /// The slice's offset h at this key.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub slice_offset: Option<f64>,
    /// The net's fold at this key (0 folded, 1 flat).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub net_fold: Option<f64>,
}

impl From<KeyframeFields> for Keyframe {
    fn from(k: KeyframeFields) -> Self {
        Self {
            time: k.time,
            orientation: Orientation { p: k.p, q: k.q },
            hold: k.hold,
            ease_in: k.ease_in,
            ease_out: k.ease_out,
            label: k.label,
            projection: k.projection,
            camera: k.camera,
            interpolation: k.interpolation,
            slice_offset: k.slice_offset,
            net_fold: k.net_fold,
        }
    }
}

impl From<Keyframe> for KeyframeFields {
    fn from(k: Keyframe) -> Self {
        Self {
            time: k.time,
            p: k.orientation.p,
            q: k.orientation.q,
            hold: k.hold,
            ease_in: k.ease_in,
            ease_out: k.ease_out,
            label: k.label,
            projection: k.projection,
            camera: k.camera,
            interpolation: k.interpolation,
            slice_offset: k.slice_offset,
            net_fold: k.net_fold,
        }
    }
}

#[allow(clippy::trivially_copy_pass_by_ref)] // serde's skip_serializing_if passes a reference
fn is_zero(x: &f64) -> bool {
    *x == 0.0
}

impl Keyframe {
    /// A plain key: `rot` at `time`, no hold, no easing.
    #[must_use]
    pub fn new(time: f64, rot: Rot4) -> Self {
        Self {
            time,
            orientation: rot.into(),
            hold: 0.0,
            ease_in: 0.0,
            ease_out: 0.0,
            label: None,
            projection: None,
            camera: None,
            interpolation: None,
            slice_offset: None,
            net_fold: None,
        }
    }

    /// The orientation as a rotation (normalised; an error for zero or NaN).
    pub fn rot(&self) -> Result<Rot4, MathError> {
        self.orientation.rot()
    }

    /// When the motion out of this key starts: after the hold.
    #[must_use]
    pub fn leave_time(&self) -> f64 {
        self.time + self.hold
    }
}

fn default_version() -> u32 {
    ANIMATION_VERSION
}

/// A keyframed animation, plus optionally the scene it is seen in.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Animation {
    /// The file format version.
    #[serde(default = "default_version")]
    pub version: u32,
    /// The method of every segment that does not choose its own.
    #[serde(default)]
    pub interpolation: Interpolation,
    /// The keys, in time order.
    pub keyframes: Vec<Keyframe>,
    /// The mesh: a built-in name, a diagram or a file path.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mesh: Option<String>,
    /// The 4D projection of keys that do not set their own.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub projection: Option<Projection4>,
    /// The drawing style.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub style: Option<Style>,
    /// The 3D camera of keys that do not set their own.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub camera: Option<Camera3>,
    /// The slice: view mode, colouring, and the offset of keys that do not set their own.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub slice: Option<crate::scene::SliceSettings>,
    /// The net's settings (shown, fold where keys set none, root, tree).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub net: Option<crate::scene::NetSettings>,
}

impl Default for Animation {
    fn default() -> Self {
        Self {
            version: ANIMATION_VERSION,
            interpolation: Interpolation::default(),
            keyframes: Vec::new(),
            mesh: None,
            projection: None,
            style: None,
            camera: None,
            slice: None,
            net: None,
        }
    }
}

impl Animation {
    /// An animation of `keys` with one method.
    #[must_use]
    pub fn new(interpolation: Interpolation, keys: Vec<Keyframe>) -> Self {
        Self {
            interpolation,
            keyframes: keys,
            ..Self::default()
        }
    }

    /// Parses an animation file's text: refuses newer versions, bad JSON, non-rotations,
    /// times out of order, and holds that leave no time to move.
    pub fn from_json(text: &str) -> Result<Self, AnimError> {
        let header = crate::scene::file_header(text, "animation file", ANIMATION_VERSION)?;
        if !header.has_keyframes {
            return Err(AnimError::Kind(
                "this file has no \"keyframes\", so it is not an animation file (a scene file \
                 opens with `hyperarc render --scene`)"
                    .into(),
            ));
        }
        let mut anim: Self = serde_json::from_str(text)?;
        anim.validate()?;
        anim.validate_view().map_err(AnimError::Kind)?;
        anim.version = ANIMATION_VERSION;
        anim.projection = anim.projection.map(Projection4::sanitized);
        anim.camera = anim.camera.map(Camera3::sanitized);
        anim.style = anim.style.map(Style::sanitized);
        for k in &mut anim.keyframes {
            k.projection = k.projection.map(Projection4::sanitized);
            k.camera = k.camera.map(Camera3::sanitized);
        }
        Ok(anim)
    }

    /// Every projection, camera and style number in its range, or a message naming the
    /// first that is not.
    fn validate_view(&self) -> Result<(), String> {
        if let Some(p) = &self.projection {
            p.validate("projection.")?;
        }
        if let Some(c) = &self.camera {
            c.validate("camera.")?;
        }
        if let Some(s) = &self.style {
            s.validate("style.")?;
        }
        if let Some(s) = &self.slice {
            s.validate("slice.")?;
        }
        if let Some(n) = &self.net {
            n.validate("net.")?;
        }
        for (i, k) in self.keyframes.iter().enumerate() {
            if let Some(p) = &k.projection {
                p.validate(&format!("keyframe {i}: projection."))?;
            }
            if let Some(c) = &k.camera {
                c.validate(&format!("keyframe {i}: camera."))?;
            }
            if let Some(fold) = k.net_fold {
                crate::scene::limits::check(
                    &format!("keyframe {i}: net_fold"),
                    fold as f32,
                    &crate::scene::net::FOLD,
                )?;
            }
            if let Some(h) = k.slice_offset {
                crate::scene::limits::check(
                    &format!("keyframe {i}: slice_offset"),
                    h as f32,
                    &crate::scene::limits::SLICE_OFFSET,
                )?;
            }
        }
        Ok(())
    }

    /// The animation as pretty JSON.
    pub fn to_json(&self) -> Result<String, serde_json::Error> {
        serde_json::to_string_pretty(self)
    }

    /// Checks what evaluation relies on: finite times at least [`MIN_GAP`] apart in order,
    /// holds ≥ 0 that leave [`MIN_GAP`] of motion, easing in 0..1, real rotations, and a
    /// B-spline never mixed with other methods (it does not pass through the keys, so a
    /// mixed boundary would jump).
    pub fn validate(&self) -> Result<(), AnimError> {
        let bad = |index: usize, message: String| AnimError::Key { index, message };
        let global_b = self.interpolation == Interpolation::BSpline;
        for (i, k) in self.keyframes.iter().enumerate() {
            let _checked = k
                .rot()
                .map_err(|problem| AnimError::Orientation { index: i, problem })?;
            if !k.time.is_finite() {
                return Err(bad(
                    i,
                    format!("time {} is not a number of seconds", k.time),
                ));
            }
            if k.time.abs() > MAX_KEY_TIME {
                return Err(bad(
                    i,
                    format!(
                        "time {} s is beyond ±{MAX_KEY_TIME:e} s (115 days), longer than any \
                         animation; far out, frame times 1 ms apart would coincide",
                        crate::scene::limits::shown_number(k.time)
                    ),
                ));
            }
            if !(k.hold.is_finite() && (0.0..=MAX_KEY_TIME).contains(&k.hold)) {
                return Err(bad(
                    i,
                    format!(
                        "hold {} must be 0 to {MAX_KEY_TIME:e} seconds",
                        crate::scene::limits::shown_number(k.hold)
                    ),
                ));
            }
            for (name, e) in [("ease_in", k.ease_in), ("ease_out", k.ease_out)] {
                if !(0.0..=1.0).contains(&e) {
                    return Err(bad(i, format!("{name} {e} must be between 0 and 1")));
                }
            }
            if let Some(m) = k.interpolation
                && (m == Interpolation::BSpline) != global_b
            {
                return Err(bad(
                    i,
                    "a B-spline cannot be mixed with other methods: it does not pass \
                     through the keys, so the picture would jump where they meet"
                        .into(),
                ));
            }
            if let Some(next) = self.keyframes.get(i + 1)
                && (next.time - k.leave_time() < MIN_GAP || next.time.is_nan())
            {
                return Err(bad(
                    i + 1,
                    format!(
                        "time {} s comes too soon after key {i} at {} s (held {} s): keys \
                         must be in order, at least {MIN_GAP} s apart",
                        next.time, k.time, k.hold
                    ),
                ));
            }
        }
        Ok(())
    }

    /// The first key's time (0 without keys).
    #[must_use]
    pub fn start(&self) -> f64 {
        self.keyframes.first().map_or(0.0, |k| k.time)
    }

    /// The end: the last key's time plus its hold (0 without keys).
    #[must_use]
    pub fn end(&self) -> f64 {
        self.keyframes.last().map_or(0.0, Keyframe::leave_time)
    }

    /// Where a key at `time` would go to keep the keys in time order.
    #[must_use]
    pub fn insertion_index(&self, time: f64) -> usize {
        self.keyframes.partition_point(|k| k.time <= time)
    }

    /// The key at `time`, closer than [`MIN_GAP`], if there is one.
    #[must_use]
    pub fn key_at(&self, time: f64) -> Option<usize> {
        self.keyframes
            .iter()
            .position(|k| (k.time - time).abs() < MIN_GAP)
    }
}
