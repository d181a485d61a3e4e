//! Frame pacing: how each frame of the view is drawn (full, or the preview while moving,
//! from [`PreviewGovernor`]), and the frame rate the stats overlay (F3) shows.

use std::collections::VecDeque;
use std::time::{Duration, Instant};

use crate::scene::preview::{PreviewGovernor, Quality};

/// Frame intervals the shown frame rate averages over.
const RATE_WINDOW: usize = 30;

/// A still view is timed no sooner than this after the window's first frame: frames in
/// its first half second take twice as long as later ones (the 120-cell's 50-80 ms in
/// full against 30-35 ms), with or without the pipelines' warm-up, and a time from then
/// started the next drag at half scale for nothing.
const SETTLED_AFTER: Duration = Duration::from_millis(800);

/// The window's frame clock and preview choice.
pub struct Pacing {
    governor: PreviewGovernor,
    first_frame: Option<Instant>,
    last_frame: Option<Instant>,
    /// The quality the last frame was drawn at.
    pub quality: Quality,
    /// When the still view is to be timed (after a motion, for the next one's start):
    /// drawn again in full, and timed by the frame asked at once after it.
    timing_due: Option<Instant>,
    /// The last frame was the one timed: this frame's start ends it.
    timing: bool,
    /// Bumped for a frame that draws the still view again though nothing in it changed
    /// (the view's pictures are keyed by it), to time it.
    pub redraws: u64,
    /// The scene pictures drawn by the last frame's start.
    pictures: u64,
    intervals: VecDeque<Duration>,
}

impl Pacing {
    /// Pacing from the first frame.
    #[must_use]
    pub fn new() -> Self {
        Self {
            governor: PreviewGovernor::default(),
            first_frame: None,
            last_frame: None,
            quality: Quality::FULL,
            timing_due: None,
            timing: false,
            redraws: 0,
            pictures: 0,
            intervals: VecDeque::with_capacity(RATE_WINDOW),
        }
    }

    /// Counts a frame begun `now` and chooses its quality; `pictures`: the scene pictures
    /// drawn so far (the paint callbacks count them after this call, so a change since
    /// the last call is the last frame's). Returns the quality, and when one more frame
    /// must follow, if one must: at once after the refined still frame after a preview
    /// or a frame being timed, later for a timing not yet due.
    pub fn frame(
        &mut self,
        now: Instant,
        moving: bool,
        (enabled, pictures): (bool, u64),
    ) -> (Quality, Option<Duration>) {
        let first = *self.first_frame.get_or_insert(now);
        let last = self.last_frame.replace(now);
        let dt = last.map_or(f64::INFINITY, |t| (now - t).as_secs_f64());
        if let Some(t) = last {
            if self.intervals.len() == RATE_WINDOW {
                self.intervals.pop_front();
            }
            self.intervals.push_back(now - t);
        }
        let drew = pictures != std::mem::replace(&mut self.pictures, pictures);
        // A frame that showed the kept picture says nothing of the scene's cost.
        let cost = if drew { dt } else { f64::NAN };
        let quality = self.governor.next(moving, cost, enabled);
        if std::mem::take(&mut self.timing) && !moving {
            // The next motion starts from what full scale costs now.
            self.governor.still_frame(cost);
        }
        let refine = !moving && self.quality.is_preview();
        self.quality = quality;
        if moving {
            self.timing_due = None;
            return (quality, None);
        }
        if refine || self.governor.take_still_timing() {
            self.timing_due = Some(now.max(first + SETTLED_AFTER));
        }
        let mut repaint = refine.then_some(Duration::ZERO);
        if let Some(due) = self.timing_due {
            // Not the refined frame itself: the first at full scale after a preview pays
            // one-off costs (the retina's layer targets are made anew for its size). The
            // same picture is drawn again instead.
            if now >= due && !refine {
                self.timing_due = None;
                self.timing = true;
                self.redraws += 1;
                repaint = Some(Duration::ZERO);
            } else if repaint.is_none() {
                repaint = Some(due - now);
            }
        }
        (quality, repaint)
    }

    /// [`Self::frame`] for a frame of `ctx` begun now, asking the frame it wants next.
    pub fn pace(&mut self, ctx: &egui::Context, moving: bool, facts: (bool, u64)) -> Quality {
        let (quality, repaint) = self.frame(Instant::now(), moving, facts);
        match repaint {
            Some(after) if after.is_zero() => ctx.request_repaint(),
            Some(after) => ctx.request_repaint_after(after),
            None => {}
        }
        quality
    }

    /// A new mesh: the preview learns its cost again.
    pub fn reset(&mut self) {
        self.governor.reset();
        self.timing_due = None;
        self.timing = false;
    }

    /// Frames per second and mean frame time in ms over the last frames, once there are
    /// any. While the view is still egui draws only on events, so this is the rate of
    /// the last motion.
    #[must_use]
    pub fn rate(&self) -> Option<(f64, f64)> {
        let total: Duration = self.intervals.iter().sum();
        (!self.intervals.is_empty() && !total.is_zero()).then(|| {
            let mean = total.as_secs_f64() / self.intervals.len() as f64;
            (1.0 / mean, mean * 1000.0)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A motion of four frames 100 ms apart from `start` ms (the first frame's time is
    /// the gap before it; the other three, drawn, are judged and the governor tries half
    /// scale at the fourth), then still 400 ms after `start`: the answers as (scale,
    /// repaint).
    fn after_a_slow_motion(
        p: &mut Pacing,
        t0: Instant,
        start: u64,
    ) -> Vec<(f32, Option<Duration>)> {
        let ms = |n: u64| t0 + Duration::from_millis(start + n);
        let mut out = Vec::new();
        for (i, n) in [0, 100, 200, 300].into_iter().enumerate() {
            let (q, r) = p.frame(ms(n), true, (true, i as u64));
            out.push((q.scale, r));
        }
        let (q, r) = p.frame(ms(400), false, (true, 4));
        out.push((q.scale, r));
        out
    }

    #[test]
    fn a_still_view_is_timed_once_the_window_has_settled_and_starts_the_next_drag() {
        let t0 = Instant::now();
        let ms = |n: u64| t0 + Duration::from_millis(n);
        for (timed_ms, first_scale) in [(80, 0.5), (30, 1.0)] {
            let mut p = Pacing::new();
            let frames = after_a_slow_motion(&mut p, t0, 0);
            // Half scale from the fourth frame; the refined still frame asks the next.
            assert_eq!(
                frames.last(),
                Some(&(1.0, Some(Duration::ZERO))),
                "{frames:?}"
            );
            assert_eq!(frames[3].0, 0.5, "{frames:?}");
            // 450 ms: not settled; the timing is due at 800 ms, the clock wakes for it.
            let (_, r) = p.frame(ms(450), false, (true, 5));
            assert_eq!(r, Some(Duration::from_millis(350)));
            assert_eq!(p.redraws, 0);
            // 800 ms: the same picture is drawn again, and the next frame asked at once.
            let (_, r) = p.frame(ms(800), false, (true, 5));
            assert_eq!((r, p.redraws), (Some(Duration::ZERO), 1));
            // Its time ends it; nothing more is asked.
            let (_, r) = p.frame(ms(800 + timed_ms), false, (true, 6));
            assert_eq!(r, None);
            let (q, _) = p.frame(ms(3000), true, (true, 6));
            assert_eq!(q.scale, first_scale, "timed at {timed_ms} ms");
        }
    }

    #[test]
    fn a_drag_before_the_timing_is_due_cancels_it() {
        let t0 = Instant::now();
        let ms = |n: u64| t0 + Duration::from_millis(n);
        let mut p = Pacing::new();
        after_a_slow_motion(&mut p, t0, 0);
        let (q, r) = p.frame(ms(500), true, (true, 5));
        assert_eq!((q.scale, r), (1.0, None));
        let (_, r) = p.frame(ms(600), false, (true, 6));
        assert_eq!((r, p.redraws), (None, 0), "nothing left to time");
    }

    #[test]
    fn the_refined_frame_is_not_timed_itself_but_drawn_again() {
        // The window settled long ago; the motion runs from 1 s, still at 1.4 s.
        let t0 = Instant::now();
        let ms = |n: u64| t0 + Duration::from_millis(n);
        let mut p = Pacing::new();
        assert_eq!(p.frame(t0, false, (true, 0)).0, Quality::FULL);
        let frames = after_a_slow_motion(&mut p, t0, 1000);
        assert_eq!(frames[3].0, 0.5, "{frames:?}");
        assert_eq!(p.redraws, 0);
        // 1.45 s: the refined frame took 50 ms, and is not the time taken; the same
        // picture is drawn again now, timed by the frame after it (80 ms).
        let (_, r) = p.frame(ms(1450), false, (true, 5));
        assert_eq!((r, p.redraws), (Some(Duration::ZERO), 1));
        let (_, r) = p.frame(ms(1530), false, (true, 6));
        assert_eq!(r, None);
        let (q, _) = p.frame(ms(3000), true, (true, 6));
        assert_eq!(q.scale, 0.5, "timed at 80 ms");
    }
}
