//! The timeline's runtime state and its edits: playhead, playback, selection, clipboard,
//! keyframe editing with undo, ghost frames, the α/β plot, and autosave. The keyframes
//! themselves live in [`ViewerState::animation`], so they persist and undo like the pose.
//!
//! Playback and the pointer: turning the view (a drag or a key) while playing pauses
//! playback, and the timeline says so. The view can then be turned freely to make the
//! next key.

use std::collections::BTreeSet;
use std::path::PathBuf;

use super::{Controls, ViewerState};
use crate::anim::{Animation, Interpolation, Keyframe, MIN_GAP, Player};
use crate::math::Rot4;

/// What playback does at the end.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum PlayMode {
    /// Stop at the last key.
    Once,
    /// Start again from the first.
    #[default]
    Loop,
    /// Turn round at each end.
    PingPong,
}

impl PlayMode {
    /// Every mode, in menu order.
    pub const ALL: [Self; 3] = [Self::Once, Self::Loop, Self::PingPong];

    /// The menu name.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Once => "once",
            Self::Loop => "loop",
            Self::PingPong => "ping-pong",
        }
    }
}

/// Seconds of unsaved edits autosave allows.
pub const AUTOSAVE_SECONDS: f64 = 2.0;

/// Samples in the α/β plot.
const PLOT_SAMPLES: usize = 240;

/// The timeline's state while the app runs.
#[derive(Debug)]
pub struct Timeline {
    /// Where the playhead is, in seconds.
    pub playhead: f64,
    /// Playing now.
    pub playing: bool,
    /// At the end: stop, loop or turn round.
    pub mode: PlayMode,
    /// Playback speed factor.
    pub speed: f64,
    direction: f64,
    /// The selected keys (indices).
    pub selected: BTreeSet<usize>,
    clipboard: Vec<Keyframe>,
    /// Draw the neighbouring keys faintly.
    pub ghosts: bool,
    /// What the timeline says (errors, the playback policy).
    pub message: String,
    cache: Option<(Animation, Player, Vec<[f64; 3]>)>,
    /// Where edits are autosaved (none: no autosave, as in tests).
    pub autosave_path: Option<PathBuf>,
    autosaved: Option<Animation>,
    since_autosave: f64,
    retime_from: Option<Animation>,
    /// The orientation playback last showed: a different one means the user turned it.
    shown: Option<Rot4>,
}

impl Default for Timeline {
    fn default() -> Self {
        Self {
            playhead: 0.0,
            playing: false,
            mode: PlayMode::Loop,
            speed: 1.0,
            direction: 1.0,
            selected: BTreeSet::new(),
            clipboard: Vec::new(),
            ghosts: false,
            message: String::new(),
            cache: None,
            autosave_path: None,
            autosaved: None,
            since_autosave: 0.0,
            retime_from: None,
            shown: None,
        }
    }
}

impl Timeline {
    /// The player for `anim`, rebuilt only when it changed; `None` when it is invalid.
    pub fn player(&mut self, anim: &Animation) -> Option<&Player> {
        if self.cache.as_ref().is_none_or(|(a, ..)| a != anim) {
            self.cache = Player::new(anim).ok().map(|p| {
                let plot = angle_plot(&p);
                (anim.clone(), p, plot)
            });
        }
        self.cache.as_ref().map(|(_, p, _)| p)
    }

    /// (time, α, β) samples of the rotation angles over the animation, degrees.
    pub fn plot(&mut self, anim: &Animation) -> &[[f64; 3]] {
        let _ = self.player(anim);
        self.cache
            .as_ref()
            .map_or(&[], |(.., plot)| plot.as_slice())
    }

    /// Shows the animation at the playhead in the view.
    pub fn show_playhead(&mut self, state: &mut ViewerState) {
        let t = self.playhead;
        if state.animation.keyframes.is_empty() {
            return;
        }
        if let Some(f) = self.player(&state.animation).map(|p| p.frame(t)) {
            state.set_orientation(f.orientation);
            state.scene.projection = f.projection;
            state.scene.camera = f.camera;
            self.shown = Some(state.orientation());
        }
    }

    /// Moves the playhead to `t` (clamped at 0) and shows it.
    pub fn scrub(&mut self, state: &mut ViewerState, t: f64) {
        if t.is_finite() {
            self.playhead = t.max(0.0);
            self.show_playhead(state);
        }
    }

    /// Starts or pauses playback.
    pub fn toggle_play(&mut self, state: &mut ViewerState) {
        if self.playing {
            self.playing = false;
            return;
        }
        if state.animation.keyframes.len() < 2 {
            self.message = "Add at least two keys to play.".into();
            return;
        }
        if self.mode == PlayMode::Once && self.playhead >= state.animation.end() {
            self.playhead = state.animation.start();
        }
        self.direction = 1.0;
        self.playing = true;
        self.message.clear();
        self.show_playhead(state);
    }

    /// Advances playback by `dt` seconds of wall time. Returns true while playing.
    pub fn advance(&mut self, state: &mut ViewerState, dt: f64) -> bool {
        if !self.playing || !dt.is_finite() {
            return false;
        }
        let (start, end) = (state.animation.start(), state.animation.end());
        if end - start < MIN_GAP {
            self.playing = false;
            return false;
        }
        let mut t = self.playhead.clamp(start, end) + dt * self.speed * self.direction;
        match self.mode {
            PlayMode::Once => {
                if t >= end {
                    t = end;
                    self.playing = false;
                }
            }
            PlayMode::Loop => {
                if t > end {
                    t = start + (t - end) % (end - start);
                }
            }
            PlayMode::PingPong => {
                if t > end {
                    t = end - (t - end).min(end - start);
                    self.direction = -1.0;
                } else if t < start {
                    t = start + (start - t).min(end - start);
                    self.direction = 1.0;
                }
            }
        }
        self.playhead = t;
        self.show_playhead(state);
        self.playing
    }

    /// Pauses playback if the view was turned by hand since playback last drew it.
    pub fn pause_if_turned(&mut self, state: &ViewerState) {
        if self.playing
            && let Some(shown) = self.shown
            && !shown.approx_eq(&state.orientation(), 1e-9)
        {
            self.playing = false;
            self.message = "Playback paused: you turned the view.".into();
        }
    }

    /// Jumps to the previous (`dir` < 0) or next key.
    pub fn jump_key(&mut self, state: &mut ViewerState, dir: i32) {
        let eps = 1e-9;
        let mut times = state.animation.keyframes.iter().map(|k| k.time);
        let t = if dir < 0 {
            times.rev().find(|&t| t < self.playhead - eps)
        } else {
            times.find(|&t| t > self.playhead + eps)
        };
        if let Some(t) = t {
            self.playing = false;
            self.scrub(state, t);
            if let Some(i) = state.animation.keyframes.iter().position(|k| k.time == t) {
                self.selected = BTreeSet::from([i]);
            }
        }
    }

    /// A key from the current view at `time`: orientation, projection and camera.
    fn key_from_view(state: &ViewerState, time: f64) -> Keyframe {
        let mut k = Keyframe::new(time, state.orientation());
        k.projection = Some(state.scene.projection);
        k.camera = Some(state.scene.camera);
        k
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
        let mut selected = self.selected.clone();
        edit(&mut anim, &mut selected);
        match anim.validate() {
            Ok(()) => {
                if anim != state.animation {
                    controls.record_timeline(state);
                    state.animation = anim;
                }
                self.selected = selected;
                self.message.clear();
                true
            }
            Err(e) => {
                self.message = format!("Not changed: {e}");
                false
            }
        }
    }

    /// K: adds a key at the playhead from the current view. When the playhead was at or
    /// past the end, it then moves one second on, ready for the next key.
    pub fn add_key(&mut self, state: &mut ViewerState, controls: &mut Controls) {
        let t = self.playhead;
        if let Some(k) = state
            .animation
            .keyframes
            .iter()
            .position(|k| (k.time - t).abs() < MIN_GAP)
        {
            self.selected = BTreeSet::from([k]);
            self.message = format!("A key is already at {t:.2} s: Replace updates it.");
            return;
        }
        let key = Self::key_from_view(state, t);
        let at_end = state.animation.keyframes.is_empty() || t >= state.animation.end();
        let ok = self.edit(state, controls, |a, sel| {
            let i = a.insertion_index(t);
            a.keyframes.insert(i, key);
            *sel = BTreeSet::from([i]);
        });
        if ok && at_end {
            self.playhead = t + 1.0;
            self.shown = None;
        }
    }

    /// Replaces the selected keys' orientation, projection and camera with the view's.
    pub fn replace_selected(&mut self, state: &mut ViewerState, controls: &mut Controls) {
        if self.selected.is_empty() {
            self.message = "Select a key to replace.".into();
            return;
        }
        let view = Self::key_from_view(state, 0.0);
        let sel = self.selected.clone();
        self.edit(state, controls, |a, _| {
            for &i in &sel {
                if let Some(k) = a.keyframes.get_mut(i) {
                    k.orientation = view.orientation;
                    k.projection = view.projection;
                    k.camera = view.camera;
                }
            }
        });
    }

    /// Deletes the selected keys.
    pub fn delete_selected(&mut self, state: &mut ViewerState, controls: &mut Controls) {
        let sel = self.selected.clone();
        self.edit(state, controls, |a, s| {
            for &i in sel.iter().rev() {
                if i < a.keyframes.len() {
                    a.keyframes.remove(i);
                }
            }
            s.clear();
        });
    }

    /// Copies the selected keys.
    pub fn copy(&mut self, state: &ViewerState) {
        self.clipboard = self
            .selected
            .iter()
            .filter_map(|&i| state.animation.keyframes.get(i).cloned())
            .collect();
        self.message = format!("Copied {} key(s).", self.clipboard.len());
    }

    /// Pastes the copied keys with the first at the playhead, keeping their spacing.
    pub fn paste(&mut self, state: &mut ViewerState, controls: &mut Controls) {
        let Some(first) = self.clipboard.first().map(|k| k.time) else {
            self.message = "Nothing copied.".into();
            return;
        };
        let shift = self.playhead - first;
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
            if !self.selected.remove(&i) {
                self.selected.insert(i);
            }
        } else {
            self.selected = BTreeSet::from([i]);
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
        }
    }

    /// Ends a retime drag: records it as one undo step.
    pub fn end_retime(&mut self, state: &ViewerState, controls: &mut Controls) {
        if let Some(before) = self.retime_from.take()
            && before != state.animation
        {
            controls
                .history
                .record(super::UndoStep::Timeline(Box::new(before)));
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

    /// The keys just before and after the playhead, to draw as ghosts.
    #[must_use]
    pub fn ghost_rots(&self, state: &ViewerState) -> Vec<Rot4> {
        if !self.ghosts {
            return Vec::new();
        }
        let keys = &state.animation.keyframes;
        let eps = 1e-6;
        let before = keys.iter().rev().find(|k| k.time < self.playhead - eps);
        let after = keys.iter().find(|k| k.time > self.playhead + eps);
        before
            .into_iter()
            .chain(after)
            .filter_map(|k| k.rot().ok())
            .collect()
    }

    /// Writes the animation to the autosave file when it changed and
    /// [`AUTOSAVE_SECONDS`] have passed. Returns an error message to show.
    pub fn autosave_tick(&mut self, anim: &Animation, dt: f64) -> Option<String> {
        let path = self.autosave_path.as_ref()?;
        self.since_autosave += dt.max(0.0);
        if self.autosaved.as_ref() == Some(anim) || self.since_autosave < AUTOSAVE_SECONDS {
            return None;
        }
        self.since_autosave = 0.0;
        self.autosaved = Some(anim.clone());
        crate::files::save_animation(path, anim)
            .err()
            .map(|e| format!("Autosave failed: {e:#}"))
    }

    /// Marks `anim` as already autosaved (after loading it).
    pub fn mark_autosaved(&mut self, anim: &Animation) {
        self.autosaved = Some(anim.clone());
    }
}

/// The two rotation angles of the orientation over the animation.
fn angle_plot(player: &Player) -> Vec<[f64; 3]> {
    let anim = player.animation();
    if anim.keyframes.len() < 2 {
        return Vec::new();
    }
    let (start, end) = (anim.start(), anim.end());
    (0..=PLOT_SAMPLES)
        .map(|i| {
            let t = start + (end - start) * i as f64 / PLOT_SAMPLES as f64;
            let [a, b] = player.orientation(t).decompose().angles;
            [t, a.to_degrees(), b.to_degrees()]
        })
        .collect()
}
