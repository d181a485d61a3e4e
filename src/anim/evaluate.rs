//! Playing an animation: from a time in seconds to the orientation, projection and
//! camera, through holds, easing and the per-segment method.

use crate::math::Rot4;
use crate::scene::{Camera3, Projection4};

use super::{AnimError, Animation, Interpolation, PairCurve};

/// The most frames [`Animation::sample_times`] makes (a day at 60 fps would be 5 million).
pub const MAX_FRAMES: usize = 1_000_000;

/// What an animation shows at one time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AnimFrame {
    /// The orientation (p, q).
    pub orientation: Rot4,
    /// The 4D projection.
    pub projection: Projection4,
    /// The 3D camera.
    pub camera: Camera3,
    /// The slice's offset, when the keys set one.
    pub slice_offset: Option<f32>,
    /// The net's fold, when the keys set one (0 folded, 1 flat).
    pub net_fold: Option<f32>,
}

/// The eased local parameter: a cubic Hermite from 0 to 1 whose end slopes are 1 − ease
/// (so full easing arrives or leaves at rest, none is linear). It stays monotonic.
#[must_use]
pub fn ease(s: f64, ease_out: f64, ease_in: f64) -> f64 {
    let (m0, m1) = (
        1.0 - ease_out.clamp(0.0, 1.0),
        1.0 - ease_in.clamp(0.0, 1.0),
    );
    let (s2, s3) = (s * s, s * s * s);
    (3.0 * s2 - 2.0 * s3) + m0 * (s3 - 2.0 * s2 + s) + m1 * (s3 - s2)
}

/// An animation made ready to evaluate: the curve is built once, its keys aligned jointly
/// once for the whole sequence.
#[derive(Clone, Debug)]
pub struct Player {
    anim: Animation,
    curve: PairCurve,
    /// Motion time: seconds with the holds taken out, the Catmull–Rom knots.
    knots: Vec<f64>,
}

impl Player {
    /// Validates `anim` and builds its curve.
    pub fn new(anim: &Animation) -> Result<Self, AnimError> {
        anim.validate()?;
        let keys: Vec<Rot4> = anim
            .keyframes
            .iter()
            .map(|k| k.rot().unwrap_or_default())
            .collect();
        let mut knots = Vec::with_capacity(keys.len());
        let mut tau = 0.0;
        for (i, k) in anim.keyframes.iter().enumerate() {
            if i > 0 {
                tau += k.time - anim.keyframes[i - 1].leave_time();
            }
            knots.push(tau);
        }
        Ok(Self {
            curve: PairCurve::new(&keys, &knots),
            anim: anim.clone(),
            knots,
        })
    }

    /// The animation played.
    #[must_use]
    pub fn animation(&self) -> &Animation {
        &self.anim
    }

    /// Which segment `t` falls in and the eased local parameter there; holds give s = 0.
    #[must_use]
    pub fn locate(&self, t: f64) -> (usize, f64) {
        let keys = &self.anim.keyframes;
        if keys.len() < 2 || !t.is_finite() {
            return (0, 0.0);
        }
        let t = t.clamp(self.anim.start(), self.anim.end());
        let i = keys.partition_point(|k| k.time <= t).clamp(1, keys.len()) - 1;
        if i + 1 == keys.len() {
            return (i - 1, 1.0);
        }
        let (a, b) = (&keys[i], &keys[i + 1]);
        let s = ((t - a.leave_time()) / (b.time - a.leave_time())).clamp(0.0, 1.0);
        (i, ease(s, a.ease_out, b.ease_in))
    }

    /// The method of segment `i`.
    #[must_use]
    pub fn method(&self, i: usize) -> Interpolation {
        self.anim
            .keyframes
            .get(i)
            .and_then(|k| k.interpolation)
            .unwrap_or(self.anim.interpolation)
    }

    /// The orientation at `t` seconds (clamped to the animation).
    pub fn orientation(&self, t: f64) -> Rot4 {
        let (i, s) = self.locate(t);
        self.curve.at(self.method(i), i, s)
    }

    /// Everything shown at `t`: the orientation, and the projection and camera blended
    /// linearly between the segment's keys with the same eased parameter.
    #[must_use]
    pub fn frame(&self, t: f64) -> AnimFrame {
        let (i, s) = self.locate(t);
        let keys = &self.anim.keyframes;
        let base_proj = self.anim.projection.unwrap_or_default();
        let base_cam = self.anim.camera.unwrap_or_default();
        let proj = |j: usize| keys.get(j).and_then(|k| k.projection).unwrap_or(base_proj);
        let cam = |j: usize| keys.get(j).and_then(|k| k.camera).unwrap_or(base_cam);
        let (s32, j) = (s as f32, (i + 1).min(keys.len().saturating_sub(1)));
        let base_offset = self.anim.slice.map(|sl| f64::from(sl.offset));
        let slice_offset = self.channel(i, s, |k| k.slice_offset, base_offset);
        // The fold stays in 0..1: Catmull–Rom may overshoot between keys.
        let net_fold = self
            .channel(i, s, |k| k.net_fold, None)
            .map(|f| f.clamp(0.0, 1.0));
        let (p0, p1) = (proj(i), proj(j));
        let (c0, c1) = (cam(i), cam(j));
        let lerp = |a: f32, b: f32| a + (b - a) * s32;
        AnimFrame {
            orientation: self.curve.at(self.method(i), i, s),
            projection: Projection4 {
                blend: lerp(p0.blend, p1.blend),
                eye_distance: lerp(p0.eye_distance, p1.eye_distance),
            },
            camera: Camera3 {
                yaw_deg: lerp(c0.yaw_deg, c1.yaw_deg),
                pitch_deg: lerp(c0.pitch_deg, c1.pitch_deg),
                distance: lerp(c0.distance, c1.distance),
                fov_deg: lerp(c0.fov_deg, c1.fov_deg),
                orthographic: if s < 0.5 {
                    c0.orthographic
                } else {
                    c1.orthographic
                },
            },
            slice_offset,
            net_fold,
        }
    }

    /// A keyed channel (the slice offset, the net's fold) in segment `i` at eased
    /// parameter `s`: a cubic through the keys' values with Catmull–Rom tangents (C¹, and
    /// straight for a two-key sweep); keys without one take `base`, else 0. `None` when no
    /// key sets one.
    fn channel(
        &self,
        i: usize,
        s: f64,
        get: impl Fn(&super::Keyframe) -> Option<f64>,
        base: Option<f64>,
    ) -> Option<f32> {
        let keys = &self.anim.keyframes;
        if keys.iter().all(|k| get(k).is_none()) {
            return None;
        }
        let h = |j: usize| get(&keys[j]).or(base).unwrap_or(0.0);
        let last = keys.len().saturating_sub(1);
        let (j0, j1) = (i.min(last), (i + 1).min(last));
        let tangent = |j: usize| {
            let (a, b) = (j.saturating_sub(1), (j + 1).min(last));
            if b > a {
                (h(b) - h(a)) / (b - a) as f64
            } else {
                0.0
            }
        };
        let (h0, h1, m0, m1) = (h(j0), h(j1), tangent(j0), tangent(j1));
        let (s2, s3) = (s * s, s * s * s);
        let value = (2.0 * s3 - 3.0 * s2 + 1.0) * h0
            + (s3 - 2.0 * s2 + s) * m0
            + (-2.0 * s3 + 3.0 * s2) * h1
            + (s3 - s2) * m1;
        Some(value as f32)
    }

    /// The Catmull–Rom knots: each key's time with the holds before it taken out.
    #[must_use]
    pub fn knots(&self) -> &[f64] {
        &self.knots
    }
}

impl Animation {
    /// Frame times at `fps` from the first key to the end inclusive: start + k/fps, and the
    /// end itself when the last step falls short of it.
    pub fn sample_times(&self, fps: f64) -> Result<Vec<f64>, AnimError> {
        if !(fps.is_finite() && fps > 0.0 && fps <= 1000.0) {
            return Err(AnimError::Argument(format!(
                "frame rate {} must be more than 0 and at most 1000 frames per second",
                crate::scene::limits::shown_number(fps)
            )));
        }
        let (start, end) = (self.start(), self.end());
        let steps = ((end - start) * fps + 1e-9).floor();
        if steps >= MAX_FRAMES as f64 {
            return Err(AnimError::Argument(format!(
                "{} s at {} fps is more than {MAX_FRAMES} frames",
                crate::scene::limits::shown_number(end - start),
                crate::scene::limits::shown_number(fps)
            )));
        }
        let mut times: Vec<f64> = (0..=steps as usize)
            .map(|k| start + k as f64 / fps)
            .collect();
        if times.last().is_some_and(|&t| end - t > 1e-9) {
            times.push(end);
        }
        Ok(times)
    }
}
