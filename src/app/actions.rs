//! Carrying out the side panel's actions, and opening dropped or picked files. A failed open or typed edit leaves what was there.

use super::ViewerApp;
use super::undo_step::UndoStep;
use crate::state::Message;
use crate::state::{Bookmark, Pose};
use crate::ui::{PanelAction, TimelineAction};

/// How long the slice sweep takes.
const SWEEP_SECONDS: f64 = 6.0;

impl ViewerApp {
    /// Opens a scene file (one undo step), says how it went in the status, and returns
    /// whether it opened. A failed load leaves the open scene as it was.
    fn open_scene(&mut self, path: &std::path::Path) -> bool {
        match crate::files::load_scene(path) {
            Ok(scene) => {
                self.controls.record(&self.state);
                self.state.load_scene(scene);
                self.pointing.marks_for = Some(self.state.mesh.clone());
                self.messages
                    .say(Message::info(format!("Opened {}.", path.display())));
                true
            }
            Err(e) => {
                self.messages
                    .say(Message::error(format!("Not opened: {e:#}")));
                false
            }
        }
    }

    /// Keeps why the source a load just took (`asked`) failed to build, when it is what
    /// the Mesh field or the Equation section holds: they then say so instead of "valid".
    /// A load of it that works clears it.
    pub(super) fn note_source_build(&mut self, asked: &str, said: Option<&Message>) {
        let edits = &mut self.edits;
        if asked != edits.equation.trim() && asked != edits.mesh.trim() {
            return;
        }
        match said {
            Some(m) if m.level == crate::state::Level::Error => {
                edits.failed_source = Some((asked.to_owned(), m.text.clone()));
            }
            Some(_) => edits.failed_source = None,
            None => {}
        }
    }

    /// Opens a dropped or picked file: a scene (.json) or a mesh (anything else). A failed
    /// open leaves what was open.
    pub(super) fn open_path(&mut self, path: &std::path::Path) {
        let is_scene = path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("json"));
        // Read capped, and only if it is a regular file: a dropped FIFO must not hang the window.
        let is_animation = is_scene
            && crate::files::read_text(path, "file", crate::files::MAX_DOCUMENT_BYTES)
                .ok()
                .and_then(|t| crate::scene::file_header(&t, "file", u32::MAX).ok())
                .is_some_and(|h| h.has_keyframes);
        if is_animation {
            // An animation file: open it on the timeline, as its Open button does. The path
            // it replaces in the field is the user's own file, unless it is the autosave.
            let before =
                std::mem::replace(&mut self.state.animation_path, path.display().to_string());
            let autosave = self.persist.animation.path.as_deref();
            if !before.trim().is_empty()
                && !autosave
                    .is_some_and(|a| super::timeline_actions::same_file(a, before.trim().as_ref()))
            {
                self.timeline.own_path = Some(before);
            }
            // Its result goes to the status bar too (see `act_timeline`).
            self.act_timeline(TimelineAction::Open);
        } else if is_scene {
            if self.open_scene(path) {
                self.state.scene_path = path.display().to_string();
            }
        } else {
            self.open.forced_reading = None;
            self.state.mesh = crate::scene::MeshSource::File(path.to_path_buf());
            self.messages.clear();
        }
    }

    pub(super) fn act(&mut self, action: PanelAction, pose_before: Pose) {
        let path = std::path::PathBuf::from(self.state.scene_path.trim());
        match action {
            PanelAction::SliderEdit => self.controls.history.record(UndoStep::Pose(pose_before)),
            PanelAction::Refused(why) => self.messages.say(Message::error(why)),
            PanelAction::LoadMesh => {
                self.open.forced_reading = None;
                self.state.mesh = crate::files::source_of(self.edits.mesh.trim());
            }
            PanelAction::SwitchReading => {
                if let Some(r) = self.open.file_view.reading {
                    self.open.forced_reading = Some(r.other());
                    self.open.reload();
                }
            }
            PanelAction::OpenRecent(i) => {
                if let Some(p) = self.state.recent.get(i).cloned() {
                    self.open_path(&p);
                }
            }
            PanelAction::Browse => self
                .browser
                // In the folder of the file opened last, when there is one.
                .open_for(
                    super::file_browser::Purpose::Open,
                    self.state.recent.first().and_then(|p| p.parent()),
                ),
            PanelAction::ApplyPq => match parse_pq(&self.edits.p, &self.edits.q) {
                Ok(r) => {
                    self.controls.record(&self.state);
                    self.state.set_orientation(r);
                    self.edits.error.clear();
                }
                // The orientation stays as it was; the status bar says why, as the panel.
                Err(e) => {
                    self.edits.error = e.to_string();
                    self.messages
                        .say(Message::error(format!("p and q not applied: {e}")));
                }
            },
            PanelAction::AddBookmark => {
                let name = self.edits.bookmark_name.trim();
                let name = if name.is_empty() {
                    format!("view {}", self.state.bookmarks.len() + 1)
                } else {
                    name.to_owned()
                };
                self.state.bookmarks.push(Bookmark {
                    name,
                    pose: self.state.pose(),
                });
                self.edits.bookmark_name.clear();
            }
            PanelAction::GoBookmark(i) => {
                if let Some(b) = self.state.bookmarks.get(i) {
                    let pose = b.pose;
                    self.controls.record(&self.state);
                    self.state.set_pose(pose);
                }
            }
            PanelAction::DeleteBookmark(i) => {
                if i < self.state.bookmarks.len() {
                    self.state.bookmarks.remove(i);
                }
            }
            PanelAction::Reset => {
                // Reset restores view settings; the keyframes and files are the user's work.
                let old = std::mem::take(&mut self.state);
                self.state.scene_path.clone_from(&old.scene_path);
                self.state.animation.clone_from(&old.animation);
                self.state.animation_path.clone_from(&old.animation_path);
                // One undo step: it also took the bookmarks and the recent files.
                self.controls
                    .history
                    .record(UndoStep::Settings(Box::new(old)));
                self.messages.say(Message::info(
                    "Defaults restored (Ctrl+Z brings your settings, bookmarks and recent \
                     files back).",
                ));
                self.framer.requested = true;
            }
            PanelAction::SaveScene => {
                self.messages
                    .say(match crate::files::save_scene(&path, &self.state.scene()) {
                        Ok(()) => Message::info(format!(
                            "Saved {}.",
                            super::messages::full_path(&path).display()
                        )),
                        Err(e) => Message::error(format!("Not saved: {e:#}")),
                    });
            }
            PanelAction::OpenScene => {
                self.open_scene(&path);
            }
            PanelAction::Preset(p) => {
                let size = crate::scene::MeshSize::of(self.open.shown());
                self.state.switch_preset(p, size);
            }
            PanelAction::ClearMarks => self.clear_marks(),
            PanelAction::HighlightOverlaps => self.highlight_overlaps(),
            PanelAction::SaveModel(format) => self.save_model(format),
            PanelAction::ViewFrom(kind) => self.view_from(kind),
            PanelAction::NetLayFlat => self.lay_net_flat(),
            PanelAction::NetUnfold(unfold) => {
                let net = &mut self.state.view.net;
                net.shown = true;
                let target = if unfold { 1.0 } else { 0.0 };
                self.net_motion.start(net.fold, target);
            }
            PanelAction::Sweep => {
                let rot = self.state.orientation();
                match crate::mesh::section(self.open.shown(), &rot, 0.0) {
                    Ok(s) => self.timeline.sweep(
                        &mut self.state,
                        &mut self.controls,
                        s.w_range,
                        SWEEP_SECONDS,
                    ),
                    Err(e) => self.messages.say(Message::error(format!("No sweep: {e}"))),
                }
            }
        }
    }

    /// The Net section's Highlight the overlapping cells: they join the highlighted ones,
    /// as one undo step.
    fn highlight_overlaps(&mut self) {
        let Some(cells) = self.open.overlapping_cells() else {
            self.messages
                .say(Message::warning("No net is shown: Show the net first."));
            return;
        };
        let before = super::undo_step::CellsShown::of(&self.state);
        let marks = &mut self.state.view.style.marks;
        let mut added = 0usize;
        for c in cells.iter().filter_map(|&c| u32::try_from(c).ok()) {
            if !marks.highlighted.contains(&c)
                && marks.highlighted.len() < crate::scene::CellMarks::MAX
            {
                marks.highlighted.push(c);
                added += 1;
            }
        }
        if added > 0 {
            self.controls
                .history
                .record(UndoStep::Cells(Box::new(before)));
        }
        self.messages.say(Message::info(if cells.is_empty() {
            "No cells overlap in this net.".to_owned()
        } else if added == 0 {
            format!(
                "The {} overlapping cells are highlighted already.",
                cells.len()
            )
        } else {
            format!(
                "{added} overlapping cells highlighted (Ctrl+Z or Style's Clear marks takes \
                 it back)."
            )
        }));
    }

    /// The Net section's Lay it flat: a glide that turns the net's root 3-space to face the
    /// 4D eye, as one undo step, said in the status bar. A net unfolded in a turned view
    /// lies in a tilted 3-space, which the projection squashes into skewed boxes.
    fn lay_net_flat(&mut self) {
        let Some(normal) = self.open.net_root_normal() else {
            self.messages
                .say(Message::warning("No net is shown: Show the net first."));
            return;
        };
        let rot = self.state.orientation();
        match crate::scene::net::lay_flat(normal, &rot) {
            Ok((_, angle)) if angle < 1e-6 => self.messages.say(Message::info(
                "The net already faces the 4D eye: it lies in the view's 3-space.",
            )),
            Ok((turn, angle)) => {
                self.controls.glide_to(&self.state, turn * rot);
                self.messages.say(Message::info(format!(
                    "Laying the net flat: its 3-space turns {angle:.1}° to face the 4D eye \
                     (Ctrl+Z turns back)."
                )));
            }
            Err(e) => self
                .messages
                .say(Message::warning(format!("Not turned: {e}."))),
        }
    }

    /// Style's Clear marks: every hidden cell shown, none highlighted, as one undo step
    /// (as a card's cell buttons are), and said in the status bar.
    fn clear_marks(&mut self) {
        let before = super::undo_step::CellsShown::of(&self.state);
        let (hidden, lit) = (before.marks.hidden.len(), before.marks.highlighted.len());
        self.state.view.style.marks = crate::scene::CellMarks::default();
        if before.marks != self.state.view.style.marks {
            self.controls
                .history
                .record(UndoStep::Cells(Box::new(before)));
        }
        self.messages.say(Message::info(format!(
            "Marks cleared: {hidden} shown again, {lit} no longer highlighted (Ctrl+Z brings \
             them back)."
        )));
    }
}

/// Parses typed p and q ("w x y z" each, commas allowed). Zero, NaN or a wrong count is
/// refused with a message.
pub fn parse_pq(p: &str, q: &str) -> Result<crate::math::Rot4, PqError> {
    let four = |which: &'static str, s: &str| -> Result<[f64; 4], PqError> {
        let nums: Result<Vec<f64>, _> = s
            .split(|c: char| c.is_whitespace() || c == ',')
            .filter(|t| !t.is_empty())
            .map(str::parse)
            .collect();
        let nums = nums.map_err(|_| PqError::NotANumber {
            which,
            text: s.to_owned(),
        })?;
        <[f64; 4]>::try_from(nums.as_slice()).map_err(|_| PqError::Count {
            which,
            got: nums.len(),
        })
    };
    crate::math::Rot4::from_wxyz(four("p", p)?, four("q", q)?).map_err(PqError::Rotation)
}

/// Why typed p and q were refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PqError {
    /// A word that is not a number.
    #[error("{which}: not a number in {text:?}")]
    NotANumber {
        /// "p" or "q".
        which: &'static str,
        /// What was typed.
        text: String,
    },
    /// Not four numbers.
    #[error("{which}: give 4 numbers (w x y z), got {got}")]
    Count {
        /// "p" or "q".
        which: &'static str,
        /// How many there were.
        got: usize,
    },
    /// Four numbers that are no rotation (a zero quaternion, NaN).
    #[error("{0}")]
    Rotation(crate::math::MathError),
}
