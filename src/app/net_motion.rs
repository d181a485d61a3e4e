//! The net's Fold and Unfold buttons: the fold moved to 0 or 1 over two seconds by the
//! clock, eased at both ends; touching the slider meanwhile stops it. A new root for an
//! unfolded net folds it up first, so the cells are seen to regroup about the new root.

/// Seconds a whole fold or unfold takes.
const SECONDS: f64 = 2.0;

/// The longest frame a fold follows in full. The other motions take at most 0.1 s a frame,
/// so a stall does not make them jump; a big net's fold is made anew each frame, and at
/// half a second a frame it took ten seconds instead of two. Coarser steps on time are
/// better there.
const LONGEST_STEP: f64 = 0.5;

/// The seconds a fold moves on in a frame that took `frame_s`.
#[must_use]
pub fn fold_step_seconds(frame_s: f64) -> f64 {
    if frame_s.is_finite() {
        frame_s.clamp(0.0, LONGEST_STEP)
    } else {
        0.0
    }
}

/// A fold on its way to a target.
#[derive(Debug, Default)]
pub struct NetMotion {
    /// (target, the fold last set), while moving.
    moving: Option<(f32, f32)>,
    /// The root to unfold from once the fold reaches 0.
    reroot: Option<u32>,
}

impl NetMotion {
    /// Starts moving the fold to `target`.
    pub fn start(&mut self, fold: f32, target: f32) {
        self.moving = (fold != target).then_some((target, fold));
        self.reroot = None;
    }

    /// Shows the net unfolded from `root`. A net shown partly or wholly unfolded from
    /// another root is folded up first, then unfolded from the new one: a jump from one
    /// flat net to another would hide which cell is which.
    pub fn unfold_from(&mut self, net: &mut crate::scene::NetSettings, root: u32) {
        let other_root = net.root.unwrap_or(0) != root;
        if net.shown && other_root && net.fold > 0.0 {
            self.start(net.fold, 0.0);
            self.reroot = Some(root);
        } else {
            net.shown = true;
            net.root = Some(root);
            self.start(net.fold, 1.0);
        }
    }

    /// Moves the fold on by `dt` seconds; true while it moves.
    pub fn advance(&mut self, dt: f64, net: &mut crate::scene::NetSettings) -> bool {
        let Some((target, last)) = self.moving else {
            return false;
        };
        let fold = &mut net.fold;
        if *fold != last || !net.shown {
            // The user took the slider, or hid the net: their choice stands.
            self.moving = None;
            self.reroot = None;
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
        if self.moving.is_none()
            && let Some(root) = self.reroot.take()
        {
            // Folded up: the net is made again from the new root, and unfolds.
            net.root = Some(root);
            self.moving = Some((1.0, next));
        }
        self.moving.is_some()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::NetSettings;

    fn shown(fold: f32, root: Option<u32>) -> NetSettings {
        NetSettings {
            shown: true,
            fold,
            root,
            ..NetSettings::default()
        }
    }

    #[test]
    fn a_new_root_for_a_flat_net_folds_up_then_unfolds_from_it() {
        let mut m = NetMotion::default();
        let mut net = shown(1.0, Some(2));
        m.unfold_from(&mut net, 5);
        assert_eq!(net.root, Some(2), "the old root until folded up");
        // A second at a time: half the way down, folded, then up from the new root.
        assert!(m.advance(1.0, &mut net));
        assert_eq!((net.fold, net.root), (0.5, Some(2)));
        assert!(m.advance(1.0, &mut net));
        assert_eq!((net.fold, net.root), (0.0, Some(5)));
        assert!(m.advance(1.0, &mut net));
        assert_eq!(net.fold, 0.5);
        assert!(!m.advance(1.0, &mut net));
        assert_eq!((net.fold, net.root), (1.0, Some(5)));
    }

    #[test]
    fn a_slow_frame_moves_the_fold_on_by_its_own_time() {
        let mut m = NetMotion::default();
        let mut net = shown(0.0, None);
        m.start(0.0, 1.0);
        // A big net at 0.4 s a frame: a fifth of the fold each, done in the two seconds.
        for _ in 0..4 {
            assert!(m.advance(fold_step_seconds(0.4), &mut net));
        }
        assert!((net.fold - 0.8).abs() < 1e-6, "{}", net.fold);
        assert!(!m.advance(fold_step_seconds(0.4), &mut net));
        assert_eq!(net.fold, 1.0);
        // A stall of a minute is half a second; nonsense is nothing.
        assert_eq!(fold_step_seconds(60.0), 0.5);
        assert_eq!(fold_step_seconds(f64::NAN), 0.0);
        assert_eq!(fold_step_seconds(-1.0), 0.0);
    }

    #[test]
    fn a_folded_or_hidden_net_takes_its_new_root_at_once() {
        let mut m = NetMotion::default();
        let mut net = shown(0.0, Some(2));
        m.unfold_from(&mut net, 5);
        assert_eq!(net.root, Some(5));
        let mut hidden = NetSettings {
            fold: 1.0,
            ..NetSettings::default()
        };
        m.unfold_from(&mut hidden, 3);
        assert!(hidden.shown);
        assert_eq!(hidden.root, Some(3));
    }

    #[test]
    fn the_slider_taken_midway_cancels_the_new_root_too() {
        let mut m = NetMotion::default();
        let mut net = shown(1.0, None);
        m.unfold_from(&mut net, 4);
        assert!(m.advance(0.5, &mut net));
        net.fold = 0.9;
        assert!(!m.advance(0.5, &mut net));
        assert!(!m.advance(5.0, &mut net));
        assert_eq!((net.fold, net.root), (0.9, None));
    }
}
