//! Frame pacing: how each frame of the view is drawn (full, or the preview while moving,
//! from [`PreviewGovernor`]), and the frame rate the stats overlay (F3) shows.

use std::collections::VecDeque;
use std::time::{Duration, Instant};

use crate::scene::preview::{PreviewGovernor, Quality};

/// Frame intervals the shown frame rate averages over.
const RATE_WINDOW: usize = 30;

/// The window's frame clock and preview choice.
pub struct Pacing {
    governor: PreviewGovernor,
    last_frame: Option<Instant>,
    /// The quality the last frame was drawn at.
    pub quality: Quality,
    /// The last frame was the refined still frame after a preview, and the frame after
    /// it was asked at once: this frame's start times it.
    refining: bool,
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
            last_frame: None,
            quality: Quality::FULL,
            refining: false,
            pictures: 0,
            intervals: VecDeque::with_capacity(RATE_WINDOW),
        }
    }

    /// Counts a frame begun `now` and chooses its quality; `pictures`: the scene pictures
    /// drawn so far (the paint callbacks count them after this call, so a change since
    /// the last call is the last frame's). Returns the quality, and whether one more frame
    /// must follow: the refined still frame after a preview.
    pub fn frame(
        &mut self,
        now: Instant,
        moving: bool,
        (enabled, pictures): (bool, u64),
    ) -> (Quality, bool) {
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
        if self.refining && !moving {
            // The next motion starts from what full scale costs now.
            self.governor.still_frame(cost);
        }
        let refine = !moving && self.quality.is_preview();
        self.refining = refine;
        self.quality = quality;
        (quality, refine)
    }

    /// A new mesh: the preview learns its cost again.
    pub fn reset(&mut self) {
        self.governor.reset();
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
