//! The preview's render scales, a frame's [`Quality`], and what each scale costs in one
//! motion: a frame time measured (the median of its frames) or fitted as `a + b·scale²`
//! (a part the scale does not change, and one by pixel count) through two measured
//! scales. Pure arithmetic, for the governor in `preview`.

/// The preview's render scales. Step 0 is full quality. Half scale is the floor: below it
/// lines break into steps and a played animation looks jagged.
pub const STEPS: [f32; 3] = [1.0, 0.75, 0.5];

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

/// A step's frame time, seconds.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Known {
    /// The median of its frames.
    Measured(f64),
    /// Fitted through two measured steps.
    Fitted(f64),
}

impl Known {
    fn seconds(self) -> f64 {
        match self {
            Self::Measured(t) | Self::Fitted(t) => t,
        }
    }

    /// The same kind of time, `factor` times as long.
    fn scaled(self, factor: f64) -> Self {
        match self {
            Self::Measured(t) => Self::Measured(t * factor),
            Self::Fitted(t) => Self::Fitted(t * factor),
        }
    }
}

/// Each step's frame time as far as it is known in this motion.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepTimes([Option<Known>; STEPS.len()]);

impl StepTimes {
    /// Step `step`'s time, seconds, measured or fitted.
    #[must_use]
    pub fn seconds(&self, step: usize) -> Option<f64> {
        self.0.get(step).copied().flatten().map(Known::seconds)
    }

    /// Step `step` was judged at `t`. Measured twice, the scene's cost changed (playback
    /// zoomed, say): the other steps' times are taken to change in proportion. A time
    /// only fitted is not scaled from: that gave round trips between two steps forever.
    pub fn judged(&mut self, step: usize, t: f64) {
        if let Some(Some(Known::Measured(e))) = self.0.get(step).copied()
            && e > 0.0
        {
            for known in self.0.iter_mut().flatten() {
                *known = known.scaled(t / e);
            }
        }
        self.measured(step, t);
    }

    /// Step `step` took `t`, as measured, whatever was known of it.
    pub fn measured(&mut self, step: usize, t: f64) {
        if let Some(slot) = self.0.get_mut(step) {
            *slot = Some(Known::Measured(t));
        }
    }

    /// Nothing is known of step `step`.
    pub fn forget(&mut self, step: usize) {
        if let Some(slot) = self.0.get_mut(step) {
            *slot = None;
        }
    }

    /// The largest scale from `high`'s step (exclusive) down to `low`'s (inclusive) whose
    /// frame time, fitted through both, is within `budget`; `low`'s step when none is.
    /// The steps between are known as fitted. The part that grows with the pixel count
    /// is at most all of `low`'s time (noise can make `high` look slower than that).
    pub fn fit(&mut self, high: (usize, f64), low: (usize, f64), budget: f64) -> usize {
        let area = |step: usize| STEPS.get(step).map_or(0.0, |s| f64::from(s * s));
        let slope = (high.1 - low.1) / (area(high.0) - area(low.0));
        let per_area = slope.min(low.1 / area(low.0)).max(0.0);
        let fixed = low.1 - per_area * area(low.0);
        let mut chosen = low.0;
        for step in (high.0 + 1..low.0.min(STEPS.len())).rev() {
            let t = fixed + per_area * area(step);
            self.0[step] = Some(Known::Fitted(t));
            if t <= budget {
                chosen = step;
            }
        }
        chosen
    }
}
