//! The timeline's plain state: the playhead, playback settings, the selection and what the
//! timeline says. The keyframes live in [`super::ViewerState::animation`]; the player and
//! the autosave bookkeeping live in the app.

use std::collections::BTreeSet;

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

/// What the timeline panel shows and edits.
#[derive(Clone, Debug, PartialEq)]
pub struct TimelineView {
    /// Where the playhead is, in seconds.
    pub playhead: f64,
    /// Playing now.
    pub playing: bool,
    /// At the end: stop, loop or turn round.
    pub mode: PlayMode,
    /// Playback speed factor.
    pub speed: f64,
    /// The selected keys (indices).
    pub selected: BTreeSet<usize>,
    /// Draw the neighbouring keys faintly.
    pub ghosts: bool,
    /// What the timeline says (errors, the playback policy).
    pub message: String,
    /// An autosave was recovered over the saved animation, which can still come back.
    pub can_discard_recovered: bool,
    /// The animation that can come back is the one a sweep replaced, not a saved one.
    pub replaced_by_sweep: bool,
    /// Keys have been copied, so Paste has something to paste.
    pub can_paste: bool,
    /// Recording: each turn to the 4D eye (Ctrl+click, *View from*, a card's button) adds a
    /// key of where it arrives, at the playhead.
    pub recording: bool,
}

impl Default for TimelineView {
    fn default() -> Self {
        Self {
            playhead: 0.0,
            playing: false,
            mode: PlayMode::Loop,
            speed: 1.0,
            selected: BTreeSet::new(),
            ghosts: false,
            message: String::new(),
            can_discard_recovered: false,
            replaced_by_sweep: false,
            can_paste: false,
            recording: false,
        }
    }
}
