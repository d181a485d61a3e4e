//! The preview: while the view moves (a drag, auto-rotate, playback, a device), the window
//! draws it at a lower render scale when frames run over budget, and in full again once it
//! is still. Only the scale changes: the same style, lighting and curves, so the picture
//! keeps its look (a solid object once turned into a tangle of edges while it moved).
//! Pure policy: it sees only frame times, so tests can drive it exactly.
//!
//! MSAA is not one of its steps: the window picks the sample count once, by adapter (on a
//! software rasteriser none: there 4× cost ten times the scene, and switching counts
//! made lavapipe recompile shaders every frame).

/// The frame time the preview aims for, seconds (24 fps: the rate below which turning
/// an object stops looking continuous). A tighter budget only blurs the view: on lavapipe
/// 1/30 s gained nothing counted from outside, even with the panels drawn cheaply
/// (BENCHMARKS.md, "The panels drawn by our own painter").
pub const FRAME_BUDGET_S: f64 = 1.0 / 24.0;

/// A smoothed frame time under this fraction of the budget steps quality back up.
const FAST_FRACTION: f64 = 0.5;

/// Frames drawn at a step before its smoothed time is judged.
const SETTLE_FRAMES: u32 = 6;

/// A step down must cut the smoothed frame time by this fraction, or it is undone: when
/// the panels, not the scene, take the time, a smaller scale only blurs the view.
const MIN_GAIN: f64 = 0.05;

/// Frames after which a step judged useless is tried again: frame times on a shared
/// machine are noisy, and one unlucky comparison must not pin the view at a slow step.
/// Each retry that fails again in the same motion doubles the wait, up to
/// [`MAX_RETRY_FRAMES`]: a scene whose cost is its geometry (the x5x3x3x on llvmpipe)
/// gains nothing from a smaller scale, and a trial every 90 frames made its scale change
/// every few seconds of a long drag. A still view ends the motion and the backoff.
const RETRY_FRAMES: u32 = 90;

/// The longest wait before a useless step is tried again, judged frames.
const MAX_RETRY_FRAMES: u32 = 90 * 16;

/// Weight of the newest frame in the smoothed frame time.
const SMOOTHING: f64 = 0.3;

/// A frame this many times over the budget is judged at once, without settling: a big
/// mesh on a software rasteriser (300 ms a frame in full) would otherwise spend the first
/// six frames of every drag, nearly two seconds, at full quality.
const WAY_OVER: f64 = 2.0;
/// A gap longer than this between frames is idle time, not a slow frame.
const IDLE_GAP_S: f64 = 0.5;

/// The preview's render scales. Step 0 is full quality. Half scale is the floor: below it
/// lines break into steps and a played animation looks jagged.
const STEPS: [f32; 3] = [1.0, 0.75, 0.5];

/// How one frame of the view is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
#[must_use]
pub struct Quality {
    /// Texture pixels per window pixel, in (0, 1].
    pub scale: f32,
}

impl Quality {
    /// Everything, at full resolution.
    pub const FULL: Self = Self { scale: 1.0 };

    /// True when anything is left out or reduced.
    #[must_use]
    pub fn is_preview(&self) -> bool {
        *self != Self::FULL
    }

    /// What the status bar says: empty at full quality, else the preview's scale.
    #[must_use]
    pub fn describe(&self) -> String {
        if !self.is_preview() {
            return String::new();
        }
        format!("preview ({:.0} % scale)", self.scale * 100.0)
    }
}

/// Chooses each frame's quality from the frame times so far: steps down while the
/// smoothed frame time is over budget, keeps a step only if it helped, and starts the
/// next motion where the last one ended.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PreviewGovernor {
    step: usize,
    /// The smoothed frame time of this motion, seconds.
    smoothed: Option<f64>,
    frames_at_step: u32,
    /// The step changed for the frame whose time comes next: that frame pays one-off
    /// costs (a target of the new size, shaders the new form uses for the first time, a
    /// third of a second on lavapipe), so it is not judged.
    fresh_step: bool,
    /// The smoothed time just before the last step down, while that step is on trial.
    before_step: Option<f64>,
    /// Steps past this one did not help, for this many more frames.
    useless_from: Option<(usize, u32)>,
    /// The wait after the next step found useless (0: [`RETRY_FRAMES`]).
    retry_wait: u32,
}

impl PreviewGovernor {
    /// The quality of the next frame. `moving`: the view changes every frame;
    /// `last_frame_s`: the time the last frame took;
    /// `enabled`: the user's switch (off: always full quality).
    pub fn next(&mut self, moving: bool, last_frame_s: f64, enabled: bool) -> Quality {
        if !enabled || !moving {
            // Still: full quality. The step is kept, so the next motion starts where
            // this one ended instead of learning the budget again.
            self.smoothed = None;
            self.frames_at_step = 0;
            self.before_step = None;
            // The first moving frame's time is a still frame's, drawn in full.
            self.fresh_step = true;
            // The backoff is for one long motion: what changes between motions (the
            // style, the window's size) may make a useless step useful again.
            self.retry_wait = 0;
            if let Some((_, left)) = &mut self.useless_from {
                *left = (*left).min(RETRY_FRAMES);
            }
            return Quality::FULL;
        }
        let fresh = std::mem::take(&mut self.fresh_step);
        if !fresh && last_frame_s.is_finite() && (0.0..IDLE_GAP_S).contains(&last_frame_s) {
            let way_over = self.before_step.is_none() && last_frame_s > WAY_OVER * FRAME_BUDGET_S;
            // Judged at once, the slow frame is the time a step down must beat.
            let t = match self.smoothed {
                Some(s) if !way_over => s + SMOOTHING * (last_frame_s - s),
                _ => last_frame_s,
            };
            self.smoothed = Some(t);
            self.frames_at_step += 1;
            if self.frames_at_step >= SETTLE_FRAMES || way_over {
                self.judge(t);
            }
        }
        Quality {
            scale: STEPS[self.step],
        }
    }

    /// The step for a settled smoothed frame time `t`.
    fn judge(&mut self, t: f64) {
        if let Some((_, left)) = &mut self.useless_from {
            *left = left.saturating_sub(1);
            if *left == 0 {
                self.useless_from = None;
            }
        }
        let last = self
            .useless_from
            .map_or(STEPS.len(), |(u, _)| u.min(STEPS.len()))
            - 1;
        if let Some(before) = self.before_step.take() {
            if t > before * (1.0 - MIN_GAIN) {
                // No gain: back up, and do not try this far down again for a while,
                // twice as long as after the last useless try.
                let wait = self.retry_wait.max(RETRY_FRAMES);
                self.useless_from = Some((self.step, wait));
                self.retry_wait = wait.saturating_mul(2).min(MAX_RETRY_FRAMES);
                self.go_to(self.step - 1);
            } else {
                self.retry_wait = RETRY_FRAMES;
            }
        } else if t > FRAME_BUDGET_S && self.step < last {
            self.before_step = Some(t);
            self.go_to(self.step + 1);
        } else if t < FRAME_BUDGET_S * FAST_FRACTION && self.step > 0 {
            self.go_to(self.step - 1);
        }
    }

    /// Moves to `step`, to be judged by its own frames alone, its first one left out.
    fn go_to(&mut self, step: usize) {
        self.step = step;
        self.frames_at_step = 0;
        self.fresh_step = true;
        self.smoothed = None;
    }

    /// The render scale step now (0 is full scale).
    #[must_use]
    pub fn step(&self) -> usize {
        self.step
    }

    /// Forgets what it learnt (a new mesh costs differently).
    pub fn reset(&mut self) {
        *self = Self::default();
    }
}
