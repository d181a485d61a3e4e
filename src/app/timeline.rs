//! The timeline's runtime state and its edits: playhead, playback, selection, clipboard,
//! keyframe editing with undo, ghost frames, the α/β plot, and the recovered animation. The keyframes
//! themselves live in [`ViewerState::animation`], so they persist and undo like the pose.
//!
//! Playback and the pointer: turning the view (a drag or a key) while playing pauses
//! playback, and the timeline says so. The view can then be turned freely to make the
//! next key.

use std::collections::BTreeSet;

use crate::anim::{Animation, Keyframe, MIN_GAP, Player};
use crate::math::Rot4;
use crate::state::{PlayMode, TimelineView, ViewerState};

mod edit;

/// Samples in the α/β plot.
const PLOT_SAMPLES: usize = 240;

/// The timeline while the app runs: its plain view, plus the player, the clipboard and the
/// recovered animation.
#[derive(Debug)]
pub struct Timeline {
    /// What the panel shows and edits.
    pub view: TimelineView,
    direction: f64,
    clipboard: Vec<Keyframe>,
    cache: Option<(Animation, Player, Vec<[f64; 3]>)>,
    retime_from: Option<Animation>,
    /// The orientation playback last showed: a different one means the user turned it.
    shown: Option<Rot4>,
    /// The rest of what the view showed with it: a zoom or a projection changed since is
    /// the user's too, and an edit of the keys then leaves the view alone.
    shown_rest: Option<ShownRest>,
    /// The animation an autosave recovery replaced, until it is discarded or kept.
    pub recovered_over: Option<Animation>,
    /// What it said since the app last asked: the app puts it in the status bar too.
    said: Vec<crate::state::Message>,
    /// The last animation file of the user's own (not the autosave), where Save goes after
    /// the autosave copy is opened.
    pub(super) own_path: Option<String>,
}

/// What the playhead sets in the view besides its orientation.
#[derive(Clone, Copy, Debug, PartialEq)]
struct ShownRest {
    projection: crate::scene::Projection4,
    camera: crate::scene::Camera3,
    slice_offset: f32,
    net: (bool, f32),
}

impl ShownRest {
    fn of(state: &ViewerState) -> Self {
        let v = &state.view;
        Self {
            projection: v.projection,
            camera: v.camera,
            slice_offset: v.slice.offset,
            net: (v.net.shown, v.net.fold),
        }
    }
}

impl Default for Timeline {
    fn default() -> Self {
        Self {
            view: TimelineView::default(),
            direction: 1.0,
            clipboard: Vec::new(),
            cache: None,
            retime_from: None,
            shown: None,
            shown_rest: None,
            recovered_over: None,
            said: Vec::new(),
            own_path: None,
        }
    }
}

impl Timeline {
    /// Says `message` in the timeline's line and, through the app, the status bar.
    pub fn tell(&mut self, message: crate::state::Message) {
        self.view.message.clone_from(&message.text);
        self.said.push(message);
    }

    /// What it said since the last call.
    pub fn take_said(&mut self) -> Vec<crate::state::Message> {
        std::mem::take(&mut self.said)
    }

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

    /// The panel's view, and (time, α, β) samples of the rotation angles over the
    /// animation in degrees, for the plot.
    pub fn view_and_plot(&mut self, anim: &Animation) -> (&mut TimelineView, &[[f64; 3]]) {
        let _ = self.player(anim);
        let plot = self
            .cache
            .as_ref()
            .map_or(&[][..], |(.., plot)| plot.as_slice());
        (&mut self.view, plot)
    }

    /// The timeline of a start: the playhead where the saved state left it.
    #[must_use]
    pub fn resumed(state: &ViewerState) -> Self {
        let mut timeline = Self::default();
        timeline.view.playhead = state.playhead_s;
        timeline
    }

    /// Shows the animation at the playhead in the view.
    pub fn show_playhead(&mut self, state: &mut ViewerState) {
        let t = self.view.playhead;
        if state.animation.keyframes.is_empty() {
            return;
        }
        if let Some(f) = self.player(&state.animation).map(|p| p.frame(t)) {
            state.set_orientation(f.orientation);
            state.view.projection = f.projection;
            state.view.camera = f.camera;
            if let Some(h) = f.slice_offset {
                state.view.slice.offset = h;
            }
            if let Some(fold) = f.net_fold {
                state.view.net.fold = fold;
                state.view.net.shown = true;
            }
            self.shown = Some(state.orientation());
            self.shown_rest = Some(ShownRest::of(state));
        }
    }

    /// Moves the playhead to `t` (clamped at 0) and shows it.
    pub fn scrub(&mut self, state: &mut ViewerState, t: f64) {
        if t.is_finite() {
            self.view.playhead = t.max(0.0);
            self.show_playhead(state);
        }
    }

    /// Starts or pauses playback.
    pub fn toggle_play(&mut self, state: &mut ViewerState) {
        if self.view.playing {
            self.view.playing = false;
            return;
        }
        if state.animation.keyframes.len() < 2 {
            self.tell(crate::state::Message::warning(
                "Add at least two keys to play.",
            ));
            return;
        }
        if self.view.mode == PlayMode::Once && self.view.playhead >= state.animation.end() {
            self.view.playhead = state.animation.start();
        }
        self.direction = 1.0;
        self.view.playing = true;
        self.view.message.clear();
        self.show_playhead(state);
    }

    /// Advances playback by `dt` seconds of wall time. Returns true while playing.
    pub fn advance(&mut self, state: &mut ViewerState, dt: f64) -> bool {
        // The state keeps the playhead for the next start (see `resumed`).
        state.playhead_s = self.view.playhead;
        if !self.view.playing || !dt.is_finite() {
            return false;
        }
        let (start, end) = (state.animation.start(), state.animation.end());
        if end - start < MIN_GAP {
            self.view.playing = false;
            return false;
        }
        let mut t = self.view.playhead.clamp(start, end) + dt * self.view.speed * self.direction;
        match self.view.mode {
            PlayMode::Once => {
                if t >= end {
                    t = end;
                    self.view.playing = false;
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
        self.view.playhead = t;
        self.show_playhead(state);
        self.view.playing
    }

    /// Pauses playback if the view was turned by hand since playback last drew it.
    pub fn pause_if_turned(&mut self, state: &ViewerState) {
        if self.view.playing
            && let Some(shown) = self.shown
            && !shown.approx_eq(&state.orientation(), 1e-9)
        {
            self.view.playing = false;
            self.tell(crate::state::Message::info(
                "Playback paused: you turned the view.",
            ));
        }
    }

    /// Jumps to the previous (`dir` < 0) or next key.
    pub fn jump_key(&mut self, state: &mut ViewerState, dir: i32) {
        let eps = 1e-9;
        let mut times = state.animation.keyframes.iter().map(|k| k.time);
        let t = if dir < 0 {
            times.rev().find(|&t| t < self.view.playhead - eps)
        } else {
            times.find(|&t| t > self.view.playhead + eps)
        };
        if let Some(t) = t {
            self.view.playing = false;
            self.scrub(state, t);
            if let Some(i) = state.animation.keyframes.iter().position(|k| k.time == t) {
                self.view.selected = BTreeSet::from([i]);
            }
        }
    }

    /// The keys just before and after the playhead, to draw as ghosts.
    #[must_use]
    pub fn ghost_rots(&self, state: &ViewerState) -> Vec<Rot4> {
        if !self.view.ghosts {
            return Vec::new();
        }
        let keys = &state.animation.keyframes;
        let eps = 1e-6;
        let before = keys
            .iter()
            .rev()
            .find(|k| k.time < self.view.playhead - eps);
        let after = keys.iter().find(|k| k.time > self.view.playhead + eps);
        before
            .into_iter()
            .chain(after)
            .filter_map(|k| k.rot().ok())
            .collect()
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
