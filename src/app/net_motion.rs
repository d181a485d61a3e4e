//! The net's Fold and Unfold buttons: the fold moved to 0 or 1 over two seconds by the
//! clock, eased at both ends; touching the slider meanwhile stops it.

/// Seconds a whole fold or unfold takes.
const SECONDS: f64 = 2.0;

/// A fold on its way to a target.
#[derive(Debug, Default)]
pub struct NetMotion {
    /// (target, the fold last set), while moving.
    moving: Option<(f32, f32)>,
}

impl NetMotion {
    /// Starts moving the fold to `target`.
    pub fn start(&mut self, fold: f32, target: f32) {
        self.moving = (fold != target).then_some((target, fold));
    }

    /// Moves `fold` on by `dt` seconds; true while it moves.
    pub fn advance(&mut self, dt: f64, fold: &mut f32) -> bool {
        let Some((target, last)) = self.moving else {
            return false;
        };
        if *fold != last {
            // The user took the slider: their fold stands.
            self.moving = None;
            return false;
        }
        let step = (dt / SECONDS) as f32;
        let next = if target > *fold {
            (*fold + step).min(target)
        } else {
            (*fold - step).max(target)
        };
        *fold = next;
        self.moving = (next != target).then_some((target, next));
        self.moving.is_some()
    }
}
