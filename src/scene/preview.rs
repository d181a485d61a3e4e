//! The preview: while the view moves (a drag, auto-rotate, playback, a device), the window
//! draws it at a lower render scale when frames run over budget, and in full again once it
//! is still. Only the scale changes: the same style, lighting and curves, so the picture
//! keeps its look (a solid object once turned into a tangle of edges while it moved).
//! Pure policy: it sees only frame times, so tests can drive it exactly.
//!
//! The scales, and what each costs, measured or fitted, are `preview_times`'.
//!
//! MSAA is not one of its steps: the window picks the sample count once, by adapter (on a
//! software rasteriser none: there 4× cost ten times the scene, and switching counts
//! made lavapipe recompile shaders every frame).

pub use super::preview_times::Quality;
use super::preview_times::{STEPS, StepTimes};

/// The frame time the preview aims for, seconds (24 fps: the rate below which turning
/// an object stops looking continuous). A tighter budget only blurs the view: on lavapipe
/// 1/30 s gained nothing counted from outside, even with the panels drawn cheaply
/// (BENCHMARKS.md, "The panels drawn by our own painter").
pub const FRAME_BUDGET_S: f64 = 1.0 / 24.0;

/// Frames drawn at a step before it is judged, on their median: three, so that a motion
/// settles in two or three judgements of four frames each (the first at a step is left
/// out), half a second at 16 fps, and one slow frame among them (the X server, a shared
/// machine) does not decide.
const JUDGE_FRAMES: usize = 3;

/// Frames whose median must run over budget before a step down is tried from a step that
/// has held the budget in this motion (about a third of a second at 30 fps). A median of
/// three is quick to find a step but not to keep one: near the budget (the 120-cell on
/// lavapipe, 29-35 ms a frame in full, a few frames of 45-60 ms when the X server or
/// another program takes the core) two slow frames in three sent a held step down and
/// back up one to six times in a 4 s drag.
const SUSTAIN_FRAMES: usize = 9;

/// A median of three this many times over budget at a held step is tried at once: the
/// scene's cost changed (a zoom, another style), which noise of a frame or two is not.
/// It also chooses where any step down goes: an overrun up to it (the median of three, or
/// of nine at a held step) tries the step just below, a larger one the lowest step.
const HELD_OVER: f64 = 1.5;

/// A step down must cut the judged frame time by this fraction, or it is undone: when
/// the panels, not the scene, take the time, a smaller scale only blurs the view.
const MIN_GAIN: f64 = 0.05;

/// Judged frames after which a step judged useless is tried again: frame times on a shared
/// machine are noisy, and one unlucky comparison must not pin the view at a slow step.
/// Each retry that fails again in the same motion doubles the wait, up to
/// [`MAX_RETRY_FRAMES`]: a scene whose cost is its geometry (the x5x3x3x on llvmpipe)
/// gains nothing from a smaller scale, and a trial every 90 frames made its scale change
/// every few seconds of a long drag. A still view ends the motion and the backoff.
const RETRY_FRAMES: u32 = 90;

/// A judged frame time under this fraction of the budget steps quality back up when
/// nothing is known of the step above in this motion.
const FAST_FRACTION: f64 = 0.5;

/// The longest wait before a useless step is tried again, judged frames.
const MAX_RETRY_FRAMES: u32 = 90 * 16;

/// A frame this many times over the budget is judged at once, without waiting for the
/// median, at a step not yet measured in this motion and once a motion: a big mesh on a
/// software rasteriser (300 ms a frame in full) would otherwise spend the first frames of
/// every drag at full quality. Three times, not two: one frame of the x5x3x3x's first
/// second of turning now and then takes 95-110 ms (against 45-75 ms) and started that
/// path, which settles later than the median's.
const WAY_OVER: f64 = 3.0;
/// Full scale must have cost this many times the budget at the end of the last motion for
/// the next to start at a lower scale: one frame, and near the budget (the 120-cell on GL,
/// 34-39 ms) a slow one would otherwise start a trial now and then.
const LAST_MOTION_OVER: f64 = 1.25;

/// A gap longer than this between frames is idle time, not a slow frame.
const IDLE_GAP_S: f64 = 0.5;

/// Chooses each frame's quality from the frame times so far. A little over budget, it
/// tries the step just below. Far over, it tries the lowest step at once and, if that
/// helped, fits the frame time to `a + b·scale²` (a part the scale does not change, and
/// one by pixel count) through the two steps it measured, and goes to the largest scale
/// the fit puts within budget. So a motion settles after two or three judgements, not
/// one per step, and a step the fit or a measure puts over budget is not stepped up to. A step
/// that has held the budget is left only for a sustained overrun or a large one. The
/// next motion starts where the last one ended, or, when a still frame in full after it
/// ran well over budget, with a trial of the lowest step.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PreviewGovernor {
    step: usize,
    /// The last frame times at this step in this motion, seconds, oldest first: up to
    /// [`SUSTAIN_FRAMES`].
    recent: Vec<f64>,
    /// A judgement at this step found it within budget in this motion: from now on only
    /// a sustained overrun, or a large one, steps down from it.
    held: bool,
    /// The step changed for the frame whose time comes next: that frame pays one-off
    /// costs (a target of the new size, shaders the new form uses for the first time, a
    /// third of a second on lavapipe), so it is not judged.
    fresh_step: bool,
    /// While a lower step is on trial: the step it was tried from and its time.
    trial: Option<Trial>,
    /// After a trial against a lone slow frame gained: the lowest step and its time,
    /// until the step it came from is measured again and the two decide.
    recheck: Option<(usize, f64)>,
    /// Steps from this one on did not help, for this many more judged frames.
    useless_from: Option<(usize, u32)>,
    /// The wait after the next step found useless (0: [`RETRY_FRAMES`]).
    retry_wait: u32,
    /// What each step's frame time is in this motion: measured (a median), or fitted.
    known: StepTimes,
    /// A frame way over budget was judged alone in this motion: later ones wait for the
    /// median, so one-off costs start one trial at most.
    slow_frame_judged: bool,
    /// Judged frames left in which a median over budget counts against the last step up
    /// (0: none is watched).
    climbed: u32,
    /// Judged frames left in which no step up is made: the last one ran over budget.
    /// Each such landing in one motion doubles the wait, as for useless steps: frame
    /// times' noise near the budget (the 120-cell on GL) otherwise sent the scale up and
    /// down every second or two.
    up_blocked: u32,
    /// The block after the next step up that lands over budget (0: [`RETRY_FRAMES`]).
    up_wait: u32,
    /// What full scale cost at the end of the last motion (a still frame drawn in full
    /// just after it), until the next motion starts: well over budget, that motion starts
    /// with a trial.
    full_at_end: Option<f64>,
    /// The motion just ended in full, its frames well over budget: the window should draw
    /// the still view once more, and time it ([`Self::take_still_timing`]).
    time_still: bool,
    /// The next frame is a motion's first: its time is a still frame's, not judged.
    motion_start: bool,
    /// The lowest step was kept in this motion without a gain over the time from before
    /// it: the step it was tried from, where the next motion starts.
    unproven_from: Option<usize>,
}

/// A trial of a lower step: the lowest, or after a small overrun the one just below.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Trial {
    /// The step it was tried from.
    from: usize,
    /// The time there, seconds, which the step on trial must beat.
    before: f64,
    /// What `before` is.
    basis: Basis,
}

/// What a trial's time to beat is.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Basis {
    /// The median of the step's frames in this motion.
    Median,
    /// One frame way over budget: it may have paid one-off costs (a window's first
    /// draw), so a gain is checked against a median of the step it left.
    OneFrame,
    /// What full scale cost at the end of the last motion. A motion's own load (the
    /// pointer's events, a program grabbing the screen) can make every step slower than
    /// that was, so no gain keeps the lowest step, and marks nothing useless.
    LastMotion,
}

/// A step up needs the step above expected within this fraction of the budget: a scene
/// near the budget at full scale (the 120-cell on GL, 34-39 ms a frame) otherwise went up
/// and down every second or two with the noise of its frame times. (A margin for steps
/// down too, 10 %, left the 120-cell's drag at 22 fps in full, against 27 at 0.75.)
const UP_MARGIN: f64 = 0.85;

/// Judged frames after a step up in which a median over budget blocks the next step up
/// (about a second at 30 fps): on GL the 120-cell's step up to full often held for half
/// a second before its noise sent it down again, every second or two.
const CLIMB_WATCH: u32 = 30;

impl PreviewGovernor {
    /// The quality of the next frame. `moving`: the view changes every frame;
    /// `last_frame_s`: the time the last frame took, NaN when it drew nothing of the scene
    /// (a press before the pointer moves shows the kept picture: its time says nothing of
    /// the scene's cost); `enabled`: the user's switch (off: always full quality).
    pub fn next(&mut self, moving: bool, last_frame_s: f64, enabled: bool) -> Quality {
        if !enabled || !moving {
            self.end_motion();
            if !enabled {
                // Switched off, nothing is timed: a time kept through the drags made
                // meanwhile would start the first one after it is switched on again.
                self.full_at_end = None;
                self.time_still = false;
            }
            return Quality::FULL;
        }
        let last_motion = self.full_at_end.take();
        // The first moving frame's time is a still frame's; NaN: the frame drew nothing
        // of the scene. Neither is a measure, and neither uses up the left-out frame at
        // a new step (a press before the pointer moves shows the kept picture).
        let starting = std::mem::take(&mut self.motion_start);
        if !starting && !last_frame_s.is_nan() {
            self.take_frame(last_frame_s);
        }
        if let Some(t) = last_motion {
            // After this frame's own time (a still frame's): the next frame's, the
            // first at the step tried, is then left out.
            self.start_from_last_motion(t);
        }
        Quality {
            scale: STEPS[self.step],
        }
    }

    /// Counts the last frame's time `t`, unless it was the first at its step or idle
    /// time, and judges the step once there are enough.
    fn take_frame(&mut self, t: f64) {
        let fresh = std::mem::take(&mut self.fresh_step);
        if fresh || !t.is_finite() || !(0.0..IDLE_GAP_S).contains(&t) {
            return;
        }
        if self.recent.len() == SUSTAIN_FRAMES {
            self.recent.remove(0);
        }
        self.recent.push(t);
        let way_over = !self.slow_frame_judged
            && self.trial.is_none()
            && self.known.seconds(self.step).is_none()
            && t > WAY_OVER * FRAME_BUDGET_S;
        if way_over {
            // Judged at once, the slow frame is the time a step down must beat.
            self.slow_frame_judged = true;
            self.judge(t, Basis::OneFrame);
        } else if let Some(last) = self.recent.len().checked_sub(JUDGE_FRAMES) {
            let t = median(&self.recent[last..]);
            self.known.judged(self.step, t);
            self.judge(t, Basis::Median);
        }
    }

    /// Still: full quality. The step is kept, so the next motion starts where this one
    /// ended instead of learning the budget again.
    fn end_motion(&mut self) {
        // A trial not yet judged is not where a next motion should start, nor a lowest
        // step kept without a gain.
        let step = self
            .unproven_from
            .unwrap_or_else(|| self.trial.map_or(self.step, |trial| trial.from));
        // What was measured and the backoffs are for one motion: what changes between
        // motions (the style, the window's size) may make a useless step useful again,
        // so only its wait is kept, cut to the first one.
        let useless_from = self
            .useless_from
            .map(|(from, left)| (from, left.min(RETRY_FRAMES)));
        // A motion that ended in full before its first judgement (a window's opening
        // glide, a short drag) may say that full scale is over budget. Its own frames
        // cannot be trusted for it: a window's first frames after its first draw take
        // twice as long as later ones (the 120-cell's 80 ms against 35), so a still
        // frame drawn again in full is timed instead.
        let last_frames = &self.recent[self.recent.len().saturating_sub(JUDGE_FRAMES)..];
        let time_still = self.step == 0
            && self.lowest_allowed() > 0
            && !last_frames.is_empty()
            && last_frames
                .iter()
                .all(|&t| t > LAST_MOTION_OVER * FRAME_BUDGET_S);
        *self = Self {
            step,
            useless_from,
            motion_start: true,
            full_at_end: self.full_at_end,
            time_still,
            ..Self::default()
        };
    }

    /// Whether the window should draw the still view once more in full, though nothing
    /// in it changed, and time it by the frame after ([`Self::still_frame`]): asked once,
    /// on the first still frame after a motion that ended in full over budget.
    pub fn take_still_timing(&mut self) -> bool {
        std::mem::take(&mut self.time_still)
    }

    /// A still frame in full, drawn just after a motion (after its preview, or asked by
    /// [`Self::take_still_timing`]), took `t` seconds: what the next motion's frames
    /// would cost if it started in full. A time that is no frame's (an
    /// idle gap, NaN: a frame that drew nothing) changes nothing.
    pub fn still_frame(&mut self, t: f64) {
        if t > 0.0 && t < IDLE_GAP_S {
            self.full_at_end = Some(t);
        }
    }

    /// A motion starts in full, and full scale cost well over budget at the end of the
    /// last one (a window's first drag, after its opening glide): the lowest step is
    /// tried at once. Else the x5x3x3x's first drag drew two or three frames of 95-120 ms
    /// in full, each a stall of 133-167 ms counted from outside.
    fn start_from_last_motion(&mut self, t: f64) {
        let last = self.lowest_allowed();
        let over = t > LAST_MOTION_OVER * FRAME_BUDGET_S;
        if self.step == 0 && self.trial.is_none() && over && last > 0 {
            self.try_step(last, t, Basis::LastMotion);
        }
    }

    /// The lowest step not judged useless.
    fn lowest_allowed(&self) -> usize {
        self.useless_from
            .map_or(STEPS.len(), |(u, _)| u.clamp(1, STEPS.len()))
            - 1
    }

    /// The step for a judged frame time `t` (`basis`: a median, or a single frame way
    /// over).
    fn judge(&mut self, t: f64, basis: Basis) {
        self.up_blocked = self.up_blocked.saturating_sub(1);
        self.climbed = self.climbed.saturating_sub(1);
        if self.climbed > 0 && t > FRAME_BUDGET_S {
            self.climbed = 0;
            self.up_blocked = back_off(&mut self.up_wait);
        }
        if let Some((_, left)) = &mut self.useless_from {
            *left = left.saturating_sub(1);
            if *left == 0 {
                self.useless_from = None;
            }
        }
        let last = self.lowest_allowed();
        // Any step this judgement moves to is held by its own frames alone.
        self.held |= t <= FRAME_BUDGET_S;
        if let Some(trial) = self.trial.take() {
            self.end_trial(trial, t);
        } else if let Some(low) = self.recheck.take() {
            // Back at the step a lone slow frame left, over budget: a gain of the lowest
            // step against its median decides. No gain may be the lowest step's own
            // first frames (measured just after the slow one): a proper trial checks.
            if t > FRAME_BUDGET_S {
                if low.1 <= t * (1.0 - MIN_GAIN) {
                    self.decide((self.step, t), low);
                } else if self.step < last {
                    self.try_step(last, t, Basis::Median);
                }
            }
        } else if t > FRAME_BUDGET_S && self.step < last {
            if let Some(before) = self.overrun(t) {
                // A small overrun is tried one step down: the lowest step's trial would
                // show half scale's blur for a few frames though the step between fits.
                let to = if before > HELD_OVER * FRAME_BUDGET_S {
                    last
                } else {
                    self.step + 1
                };
                self.try_step(to, before, basis);
            }
        } else if self.step > 0 && self.up_blocked == 0 && self.fits_above(t) {
            self.go_to(self.step - 1);
            self.climbed = CLIMB_WATCH;
        }
    }

    /// This step judged over budget at `t`: the time a step down must beat, if one is to
    /// be tried now. A step not yet held in this motion is left at once; a held one when
    /// `t` is far over budget, or when the median of its last [`SUSTAIN_FRAMES`] frames
    /// is over it too.
    fn overrun(&self, t: f64) -> Option<f64> {
        if !self.held || t > HELD_OVER * FRAME_BUDGET_S {
            return Some(t);
        }
        let sustained = median(&self.recent);
        (self.recent.len() == SUSTAIN_FRAMES && sustained > FRAME_BUDGET_S).then_some(sustained)
    }

    /// Puts the lower step `step` on trial against this step's time `t`.
    fn try_step(&mut self, step: usize, t: f64, basis: Basis) {
        self.trial = Some(Trial {
            from: self.step,
            before: t,
            basis,
        });
        self.go_to(step);
    }

    /// The step on trial took `t`. Against a lone slow frame a gain is checked by
    /// measuring the step it came from again; against the last motion's time no gain
    /// keeps the lowest step; else the two measures decide.
    fn end_trial(&mut self, trial: Trial, t: f64) {
        let gain = t <= trial.before * (1.0 - MIN_GAIN);
        match trial.basis {
            Basis::OneFrame if gain => {
                self.recheck = Some((self.step, t));
                self.go_to(trial.from);
            }
            // Measured under the motion's own load, the lowest step may look no faster
            // than full scale did when still (the x5x3x3x's half scale takes 65-80 ms
            // in a drag grabbed from outside, full scale 60-75 ms in its opening glide):
            // going back to measure full scale would be the stall this trial avoids.
            Basis::LastMotion if !gain => {
                self.known.measured(self.step, t);
                // Kept for this motion only: a scene whose cost is not its pixels gains
                // nothing here, and the next motion tries again from where this one began.
                self.unproven_from = Some(trial.from);
            }
            Basis::LastMotion => {
                let low = self.step;
                self.decide((trial.from, trial.before), (low, t));
                // Only the lowest step's time is this motion's: the one from before it,
                // and what was fitted through it, would keep a scene that now fits (after
                // a change of style, say) from stepping up.
                for step in 0..low {
                    self.known.forget(step);
                }
            }
            Basis::Median | Basis::OneFrame => {
                self.decide((trial.from, trial.before), (self.step, t));
            }
        }
    }

    /// From `high`'s step, measured over budget, and `low`'s, lower: back to `high`'s if
    /// `low`'s gained nothing, else to the largest scale fitted within budget.
    fn decide(&mut self, high: (usize, f64), low: (usize, f64)) {
        let lowest = self.lowest_allowed();
        if low.1 > high.1 * (1.0 - MIN_GAIN) && low.0 < lowest {
            // The step just below gained too little to show through the frames' noise
            // (the 120-cell's 0.75 saves 10-20 % on full scale): the lowest step, which
            // gains most, decides before anything is judged useless. Else a noisy trial
            // sent the view back to full scale, over budget, for 90 judged frames.
            self.trial = Some(Trial {
                from: high.0,
                before: high.1,
                basis: Basis::Median,
            });
            self.go_to(lowest);
        } else if low.1 > high.1 * (1.0 - MIN_GAIN) {
            // No gain: do not try below it again for a while, twice as long as after
            // the last useless try.
            self.useless_from = Some((high.0 + 1, back_off(&mut self.retry_wait)));
            self.go_to(high.0);
        } else {
            self.retry_wait = RETRY_FRAMES;
            // The two measures are this motion's news: times scaled from older ones
            // (a retry after the scene's cost changed) give way to them.
            self.known.measured(high.0, high.1);
            self.known.measured(low.0, low.1);
            let step = self.known.fit(high, low, FRAME_BUDGET_S);
            self.climbed = if step < low.0 { CLIMB_WATCH } else { 0 };
            self.go_to(step);
        }
    }

    /// Whether the step above this one would fit the budget, judged at this step's time
    /// `t`: by its time known in this motion, with a margin; else if `t` is under half
    /// the budget, or if all of `t` growing with the pixel count (the most a larger scale
    /// can cost) still fits.
    fn fits_above(&self, t: f64) -> bool {
        let up = self.step.saturating_sub(1);
        let growth = f64::from(STEPS[up] / STEPS[self.step]).powi(2);
        match self.known.seconds(up) {
            Some(k) => k <= FRAME_BUDGET_S * UP_MARGIN,
            None => t < FRAME_BUDGET_S * FAST_FRACTION || t * growth <= FRAME_BUDGET_S,
        }
    }

    /// Moves to `step`, to be judged by its own frames alone, its first one left out.
    fn go_to(&mut self, step: usize) {
        if step != self.step {
            self.step = step;
            self.recent.clear();
            self.held = false;
            self.fresh_step = true;
        }
    }

    /// The render scale step now (0 is full scale).
    #[must_use]
    pub fn step(&self) -> usize {
        self.step
    }

    /// Forgets what it learnt (a new mesh costs differently).
    pub fn reset(&mut self) {
        *self = Self {
            // The next frame's time is the old mesh's, or its upload's.
            fresh_step: true,
            ..Self::default()
        };
    }
}

/// The middle of up to [`SUSTAIN_FRAMES`] frame times (0 for none), without allocating:
/// it runs every moving frame.
fn median(t: &[f64]) -> f64 {
    let n = t.len().min(SUSTAIN_FRAMES);
    let mut sorted = [0.0; SUSTAIN_FRAMES];
    sorted[..n].copy_from_slice(&t[..n]);
    sorted[..n].sort_by(f64::total_cmp);
    if n == 0 { 0.0 } else { sorted[n / 2] }
}

/// The wait to use now, from a doubling backoff's `next` (0: the first,
/// [`RETRY_FRAMES`]), which doubles up to [`MAX_RETRY_FRAMES`].
fn back_off(next: &mut u32) -> u32 {
    let wait = (*next).max(RETRY_FRAMES);
    *next = wait.saturating_mul(2).min(MAX_RETRY_FRAMES);
    wait
}
