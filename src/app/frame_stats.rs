//! An opt-in frame meter for the real window: with `HYPERARC_FRAME_STATS=1` the viewer
//! prints, once a second, how many frames it drew and how long they took. It exists to
//! measure the window on software renderers (lavapipe), where offscreen timings leave out
//! egui, presentation and the X server.

use std::time::{Duration, Instant};

/// Frames counted since the last line printed.
pub struct FrameStats {
    window_start: Instant,
    last_frame: Instant,
    frames: u32,
    worst: Duration,
}

impl FrameStats {
    /// A meter when `HYPERARC_FRAME_STATS` is exactly `1`; any other value or none: off.
    #[must_use]
    pub fn from_env() -> Option<Self> {
        (std::env::var("HYPERARC_FRAME_STATS").as_deref() == Ok("1")).then(Self::new)
    }

    fn new() -> Self {
        let now = Instant::now();
        Self {
            window_start: now,
            last_frame: now,
            frames: 0,
            worst: Duration::ZERO,
        }
    }

    /// Counts one frame; returns the line to print once a second has passed.
    pub fn tick(&mut self) -> Option<String> {
        let now = Instant::now();
        self.worst = self.worst.max(now - self.last_frame);
        self.last_frame = now;
        self.frames += 1;
        let span = now - self.window_start;
        if span < Duration::from_secs(1) {
            return None;
        }
        let line = format!(
            "frames: {} in {:.2} s ({:.1} fps, mean {:.1} ms, worst {:.1} ms)",
            self.frames,
            span.as_secs_f64(),
            f64::from(self.frames) / span.as_secs_f64(),
            span.as_secs_f64() * 1000.0 / f64::from(self.frames),
            self.worst.as_secs_f64() * 1000.0,
        );
        self.window_start = now;
        self.frames = 0;
        self.worst = Duration::ZERO;
        Some(line)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn prints_once_a_second_and_starts_again() {
        let mut stats = FrameStats::new();
        assert_eq!(stats.tick(), None, "a line before a second has passed");
        std::thread::sleep(Duration::from_millis(1050));
        let line = stats.tick().expect("a line after a second");
        assert!(line.starts_with("frames: 2 in 1."), "{line}");
        assert!(
            line.contains("worst 10") || line.contains("worst 1"),
            "{line}"
        );
        assert_eq!(stats.tick(), None, "the count starts again");
    }
}
