//! One step of the undo history that turns and timeline edits share: what it restores,
//! and how the status bar names it.

use crate::state::{Pose, ViewerState};

/// One undo step: the pose before a turn, or the animation before a timeline edit. One
/// history holds both, so Ctrl+Z undoes whatever was done last.
#[derive(Clone, Debug, PartialEq)]
pub enum UndoStep {
    /// Where the object was turned to.
    Pose(Pose),
    /// The keyframes.
    Timeline(Box<crate::anim::Animation>),
}

impl UndoStep {
    /// What going from `state` to this step changes, for the status bar.
    pub(super) fn describe(&self, state: &ViewerState) -> String {
        match self {
            Self::Pose(pose) => {
                let mut to = state.clone();
                to.set_pose(*pose);
                let turn = to.orientation() * state.orientation().inverse();
                let [a, b] = turn.decompose().angles.map(f64::to_degrees);
                if b > 0.05 {
                    format!("a turn of {a:.1}° and {b:.1}°")
                } else {
                    format!("a turn of {a:.1}°")
                }
            }
            Self::Timeline(anim) => format!(
                "a timeline edit ({} keys to {})",
                state.animation.keyframes.len(),
                anim.keyframes.len()
            ),
        }
    }

    /// The same kind of step, holding what `state` has now.
    pub(super) fn current(&self, state: &ViewerState) -> Self {
        match self {
            Self::Pose(_) => Self::Pose(state.pose()),
            Self::Timeline(_) => Self::Timeline(Box::new(state.animation.clone())),
        }
    }

    /// Restores what this step holds.
    pub(super) fn apply(self, state: &mut ViewerState) {
        match self {
            Self::Pose(p) => state.set_pose(p),
            Self::Timeline(a) => state.animation = *a,
        }
    }
}
