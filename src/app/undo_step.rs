//! One step of the undo history that turns, timeline edits, changes of the cells shown
//! and a reset to defaults share: what it restores, and how the status bar names it.

use crate::state::{Pose, ViewerState};

/// One undo step: the pose before a turn, or the animation before a timeline edit. One
/// history holds both, so Ctrl+Z undoes whatever was done last.
#[derive(Clone, Debug, PartialEq)]
pub enum UndoStep {
    /// Where the object was turned to.
    Pose(Pose),
    /// The keyframes.
    Timeline(Box<crate::anim::Animation>),
    /// Which cells are shown: those marked by hand (hidden, highlighted) and the types
    /// hidden, before a card's Hide it, Highlight, Hide its type, Only its type or Show
    /// all cells.
    Cells(Box<CellsShown>),
    /// Every setting before Reset to defaults: the mesh, the view, bookmarks and recent
    /// files (the animation is not reset, nor brought back).
    Settings(Box<ViewerState>),
}

/// What a card's cell buttons change.
#[derive(Clone, Debug, PartialEq)]
pub struct CellsShown {
    /// The cells marked by hand.
    pub marks: crate::scene::CellMarks,
    /// The style's hidden cell types (bit t: type t).
    pub hidden_types: u32,
}

impl CellsShown {
    /// What `state` shows now.
    pub(super) fn of(state: &ViewerState) -> Self {
        Self {
            marks: state.view.style.marks.clone(),
            hidden_types: state.view.style.cells.hidden_types,
        }
    }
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
                "a timeline edit (now {} {})",
                anim.keyframes.len(),
                if anim.keyframes.len() == 1 {
                    "key"
                } else {
                    "keys"
                }
            ),
            Self::Settings(_) => "a reset to defaults".to_owned(),
            // What it leaves, which the user can check against the view.
            Self::Cells(to) => format!(
                "a change of the cells shown (now {} hidden, {} highlighted)",
                to.marks.hidden.len(),
                to.marks.highlighted.len()
            ),
        }
    }

    /// The same kind of step, holding what `state` has now.
    pub(super) fn current(&self, state: &ViewerState) -> Self {
        match self {
            Self::Pose(_) => Self::Pose(state.pose()),
            Self::Timeline(_) => Self::Timeline(Box::new(state.animation.clone())),
            Self::Cells(_) => Self::Cells(Box::new(CellsShown::of(state))),
            Self::Settings(_) => Self::Settings(Box::new(state.clone())),
        }
    }

    /// Restores what this step holds.
    pub(super) fn apply(self, state: &mut ViewerState) {
        match self {
            Self::Pose(p) => state.set_pose(p),
            Self::Timeline(a) => state.animation = *a,
            Self::Cells(c) => {
                state.view.style.marks = c.marks;
                state.view.style.cells.hidden_types = c.hidden_types;
            }
            Self::Settings(s) => {
                // The keys and the file paths as they are now: a reset never touched
                // them, and a path restored from before would have the next Save write
                // the keys shown now over another file.
                let animation = std::mem::take(&mut state.animation);
                let scene_path = std::mem::take(&mut state.scene_path);
                let animation_path = std::mem::take(&mut state.animation_path);
                *state = *s;
                state.animation = animation;
                state.scene_path = scene_path;
                state.animation_path = animation_path;
            }
        }
    }
}
