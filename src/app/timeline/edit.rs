//! The timeline's keyframe edits: add, replace, delete, copy and paste, retime, edit a key
//! and set the method. Each keeps the animation valid and records one undo step, or says
//! why it changed nothing.

use std::collections::BTreeSet;

use super::Timeline;
use crate::anim::{Animation, Interpolation, Keyframe, MIN_GAP};
use crate::app::Controls;
use crate::state::ViewerState;

impl Timeline {
    /// A key from the current view at `time`: orientation, projection and camera.
    fn key_from_view(state: &ViewerState, time: f64) -> Keyframe {
        let mut k = Keyframe::new(time, state.orientation());
        k.projection = Some(state.view.projection);
        k.camera = Some(state.view.camera);
        // While the slice is on screen its offset is a keyframed channel too.
        let slice = state.view.slice;
        if slice.shows_hyperplane() {
            k.slice_offset = Some(f64::from(slice.offset));
        }
        // So is the net's fold while the net is shown: a folding movie is two keys.
        if state.view.net.shown {
            k.net_fold = Some(f64::from(state.view.net.fold));
        }
        k
    }

    /// The classic slice movie in one step: a new animation that sweeps the offset across
    /// the whole object (`w_range`, a little beyond each end) in `seconds`, at the current
    /// orientation, shown in the slice view; one undo step, then it plays.
    pub fn sweep(
        &mut self,
        state: &mut ViewerState,
        controls: &mut Controls,
        w_range: (f64, f64),
        seconds: f64,
    ) {
        let margin = 0.02;
        let (lo, hi) = (w_range.0 - margin, w_range.1 + margin);
        let mut first = Self::key_from_view(state, 0.0);
        first.slice_offset = Some(lo);
        let mut last = first.clone();
        last.time = seconds;
        last.slice_offset = Some(hi);
        let mut shown = state.view.slice;
        if shown.mode == crate::scene::ViewMode::Projection {
            shown.mode = crate::scene::ViewMode::Slice;
        }
        shown.offset = lo as f32;
        let before = state.animation.clone();
        let done = self.edit(state, controls, |a, sel| {
            *a = Animation::new(Interpolation::Slerp, vec![first, last]);
            a.slice = Some(shown);
            sel.clear();
        });
        if done {
            state.view.slice.mode = shown.mode;
            self.view.playhead = 0.0;
            self.toggle_play(state);
            let kept = if before.keyframes.is_empty() {
                String::new()
            } else {
                // The user's keys are kept aside, one click from coming back.
                let n = before.keyframes.len();
                self.recovered_over = Some(before);
                self.view.can_discard_recovered = true;
                self.view.replaced_by_sweep = true;
                format!(" Your {n} key(s) are kept: \"Put back\" brings them back.")
            };
            self.tell(crate::state::Message::info(format!(
                "Sweep: w = {lo:.2} to {hi:.2} in {seconds:.0} s (an ordinary animation: edit, \
                 save or export it).{kept}"
            )));
        }
    }

    /// Applies `edit` to a copy of the animation; keeps it (one undo step) only when the
    /// result is valid, else says why and changes nothing.
    fn edit(
        &mut self,
        state: &mut ViewerState,
        controls: &mut Controls,
        edit: impl FnOnce(&mut Animation, &mut BTreeSet<usize>),
    ) -> bool {
        let mut anim = state.animation.clone();
        let mut selected = self.view.selected.clone();
        edit(&mut anim, &mut selected);
        match anim.validate() {
            Ok(()) => {
                if anim != state.animation {
                    controls.record_timeline(state);
                    state.animation = anim;
                    self.follow_edit(state);
                }
                self.view.selected = selected;
                self.view.message.clear();
                true
            }
            Err(e) => {
                self.tell(crate::state::Message::error(format!("Not changed: {e}")));
                false
            }
        }
    }

    /// K: adds a key at the playhead from the current view. When the playhead was at or
    /// past the end, it then moves one second on, ready for the next key.
    pub fn add_key(&mut self, state: &mut ViewerState, controls: &mut Controls) {
        let (before, t) = (state.animation.keyframes.len(), self.view.playhead);
        self.add_key_of(state, controls, None);
        // Said here, not for a key recorded from a turn: its turn says what it does.
        if state.animation.keyframes.len() > before {
            self.tell(crate::state::Message::info(format!(
                "Key added at {t:.2} s ({} in all; Ctrl+Z takes it back).",
                state.animation.keyframes.len()
            )));
        }
    }

    /// [`Self::add_key`] of the view turned to `orientation` (where a glide will arrive),
    /// or of the view as it is.
    pub fn add_key_of(
        &mut self,
        state: &mut ViewerState,
        controls: &mut Controls,
        orientation: Option<crate::math::Rot4>,
    ) {
        let t = self.view.playhead;
        if let Some(k) = state.animation.key_at(t) {
            self.view.selected = BTreeSet::from([k]);
            self.tell(crate::state::Message::warning(format!(
                "A key is already at {t:.2} s: Replace updates it."
            )));
            return;
        }
        let mut key = Self::key_from_view(state, t);
        if let Some(r) = orientation {
            key.orientation = r.into();
        }
        let at_end = state.animation.keyframes.is_empty() || t >= state.animation.end();
        // The new key is the view's pose, or where its glide lands: the playhead shows it
        // as it is, so nothing follows the edit (a glide cut short would).
        let shown = (self.shown.take(), self.shown_rest);
        let ok = self.edit(state, controls, |a, sel| {
            let i = a.insertion_index(t);
            a.keyframes.insert(i, key);
            *sel = BTreeSet::from([i]);
        });
        (self.shown, self.shown_rest) = match (ok, at_end) {
            (false, _) => shown,
            (true, true) => {
                self.view.playhead = t + 1.0;
                (None, None)
            }
            (true, false) => (
                Some(orientation.unwrap_or_else(|| state.orientation())),
                Some(super::ShownRest::of(state)),
            ),
        };
    }

    /// Replaces the selected keys' orientation, projection and camera with the view's.
    pub fn replace_selected(&mut self, state: &mut ViewerState, controls: &mut Controls) {
        if self.view.selected.is_empty() {
            self.tell(crate::state::Message::warning("Select a key to replace."));
            return;
        }
        let view = Self::key_from_view(state, 0.0);
        let sel = self.view.selected.clone();
        let ok = self.edit(state, controls, |a, _| {
            for &i in &sel {
                if let Some(k) = a.keyframes.get_mut(i) {
                    k.orientation = view.orientation;
                    k.projection = view.projection;
                    k.camera = view.camera;
                }
            }
        });
        if ok {
            self.tell(crate::state::Message::info(format!(
                "{} replaced by the view (Ctrl+Z takes it back).",
                keys(sel.len())
            )));
        }
    }

    /// Deletes the selected keys.
    pub fn delete_selected(&mut self, state: &mut ViewerState, controls: &mut Controls) {
        let sel = self.view.selected.clone();
        if sel.is_empty() {
            self.tell(crate::state::Message::warning(
                "Select a key to delete (click its marker).",
            ));
            return;
        }
        let ok = self.edit(state, controls, |a, s| {
            for &i in sel.iter().rev() {
                if i < a.keyframes.len() {
                    a.keyframes.remove(i);
                }
            }
            s.clear();
        });
        if ok {
            self.tell(crate::state::Message::info(format!(
                "{} deleted (Ctrl+Z brings {} back).",
                keys(sel.len()),
                if sel.len() == 1 { "it" } else { "them" }
            )));
        }
    }

    /// Copies the selected keys.
    pub fn copy(&mut self, state: &ViewerState) {
        self.clipboard = self
            .view
            .selected
            .iter()
            .filter_map(|&i| state.animation.keyframes.get(i).cloned())
            .collect();
        self.view.can_paste = !self.clipboard.is_empty();
        self.tell(crate::state::Message::info(format!(
            "Copied {} key(s).",
            self.clipboard.len()
        )));
    }

    /// Pastes the copied keys with the first at the playhead, keeping their spacing.
    pub fn paste(&mut self, state: &mut ViewerState, controls: &mut Controls) {
        let Some(first) = self.clipboard.first().map(|k| k.time) else {
            self.tell(crate::state::Message::warning("Nothing copied."));
            return;
        };
        let shift = self.view.playhead - first;
        let keys: Vec<Keyframe> = self
            .clipboard
            .iter()
            .map(|k| Keyframe {
                time: k.time + shift,
                ..k.clone()
            })
            .collect();
        let times: Vec<f64> = keys.iter().map(|k| k.time).collect();
        self.edit(state, controls, |a, sel| {
            a.keyframes.extend(keys);
            a.keyframes.sort_by(|x, y| x.time.total_cmp(&y.time));
            *sel = a
                .keyframes
                .iter()
                .enumerate()
                .filter(|(_, k)| times.contains(&k.time))
                .map(|(i, _)| i)
                .collect();
        });
    }

    /// Selects key `i`; `additive` toggles it in the selection instead.
    pub fn select(&mut self, i: usize, additive: bool) {
        if additive {
            if !self.view.selected.remove(&i) {
                self.view.selected.insert(i);
            }
        } else {
            self.view.selected = BTreeSet::from([i]);
        }
    }

    /// Moves key `i` to `time`, kept between its neighbours; a whole drag is one undo
    /// step (see [`Self::end_retime`]).
    pub fn retime(&mut self, state: &mut ViewerState, i: usize, time: f64) {
        if self.retime_from.is_none() {
            self.retime_from = Some(state.animation.clone());
        }
        let keys = &state.animation.keyframes;
        let Some(k) = keys.get(i) else { return };
        let lo = if i == 0 {
            0.0
        } else {
            keys[i - 1].leave_time() + MIN_GAP
        };
        let hi = keys
            .get(i + 1)
            .map_or(f64::INFINITY, |n| n.time - k.hold - MIN_GAP);
        if time.is_finite() && lo <= hi {
            state.animation.keyframes[i].time = time.clamp(lo, hi);
            self.follow_edit(state);
        }
    }

    /// After an edit of the keys (or its undo): a view that shows the playhead (nothing
    /// turned, zoomed or projected it since) shows the edited animation there, as the
    /// ruler now says it is. A pose the user turned to and has not keyed yet stays.
    pub(in crate::app) fn follow_edit(&mut self, state: &mut ViewerState) {
        if self.shows_playhead(state) {
            self.show_playhead(state);
        }
    }

    /// Whether the view is as the playhead last set it: nothing turned, zoomed or
    /// projected it since.
    fn shows_playhead(&self, state: &ViewerState) -> bool {
        self.shown
            .is_some_and(|shown| shown.approx_eq(&state.orientation(), 1e-9))
            && self.shown_rest == Some(super::ShownRest::of(state))
    }

    /// After an undo (`undo`) or redo that changed the keys from `before`: the view
    /// follows, as after an edit, except when an undo took away the key made of the pose it
    /// shows (K at the playhead): that pose was the view before the key, and stays. A redo
    /// that takes a key away is a Delete done again, and follows as the Delete did.
    pub(in crate::app) fn follow_undo(
        &mut self,
        undo: bool,
        before: &Animation,
        state: &mut ViewerState,
    ) {
        let t = self.view.playhead;
        let keyed_pose = before
            .key_at(t)
            .and_then(|i| before.keyframes.get(i))
            .and_then(|k| k.rot().ok());
        let unkeyed = undo
            && keyed_pose.is_some_and(|r| r.approx_eq(&state.orientation(), 1e-9))
            && state.animation.key_at(t).is_none();
        if unkeyed {
            // No longer what the playhead shows: later edits leave it too.
            self.shown = None;
        } else {
            self.follow_edit(state);
        }
    }

    /// Ends a retime drag: records it as one undo step.
    pub fn end_retime(&mut self, state: &ViewerState, controls: &mut Controls) {
        if let Some(before) = self.retime_from.take()
            && before != state.animation
        {
            // The key that moved, said where the user looks.
            let moved = before
                .keyframes
                .iter()
                .zip(&state.animation.keyframes)
                .find(|(a, b)| a.time != b.time)
                .map(|(a, b)| (a.time, b.time));
            controls
                .history
                .record(crate::app::UndoStep::Timeline(Box::new(before)));
            if let Some((from, to)) = moved {
                self.tell(crate::state::Message::info(format!(
                    "Key moved from {from:.2} s to {to:.2} s (Ctrl+Z takes it back)."
                )));
            }
        }
    }

    /// Replaces key `i` with an edited copy, if the animation stays valid.
    pub fn edit_key(
        &mut self,
        state: &mut ViewerState,
        controls: &mut Controls,
        i: usize,
        key: Keyframe,
    ) {
        self.edit(state, controls, |a, _| {
            if let Some(k) = a.keyframes.get_mut(i) {
                *k = key;
            }
        });
    }

    /// Sets the animation's method (per-key overrides stay).
    pub fn set_interpolation(
        &mut self,
        state: &mut ViewerState,
        controls: &mut Controls,
        m: Interpolation,
    ) {
        self.edit(state, controls, |a, _| a.interpolation = m);
    }
}

/// "1 key", "3 keys".
fn keys(n: usize) -> String {
    format!("{n} {}", if n == 1 { "key" } else { "keys" })
}
