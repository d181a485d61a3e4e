//! Text being typed into the panels, kept between frames until it is applied.

/// Text being typed in the panel, kept between frames.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct EditBuffers {
    /// p as typed, "w x y z".
    pub p: String,
    /// q as typed.
    pub q: String,
    /// The name for a new bookmark.
    pub bookmark_name: String,
    /// The last typed-edit error.
    pub error: String,
    /// A mesh name, diagram, product or file path being typed.
    pub mesh: String,
    /// The angle, in degrees, each plane nudge shows: the orientation's angle in its
    /// plane at rest, that plus the turn being made while dragged or typed.
    pub nudge_deg: [f64; 6],
    /// Which nudges are being dragged or typed in (their value is the user's, not the
    /// orientation's).
    pub nudging: [bool; 6],
    /// What the status bar says of the text typed last in each nudge when it is not an
    /// angle the nudge takes (said once the field is left; `None`: it was one).
    pub nudge_refused: [Option<String>; 6],
    /// The library of built-in forms, its filter and the facts made so far.
    pub library: super::LibraryView,
    /// The library was on screen this frame: the app makes a few more facts.
    pub library_shown: bool,
    /// The space mouse's last axes (−1..1), for the Devices section's bars.
    pub device_axes: [f32; 6],
    /// What the Devices section says of the space mouse.
    pub device_status: String,
    /// The six axes the gamepads push now (−1..1).
    pub pad_axes: [f32; 6],
    /// What the Devices section says of the gamepads.
    pub pad_status: String,
    /// A space mouse daemon or a gamepad has been seen: the Devices section shows.
    pub devices_seen: bool,
    /// The side panel has been drawn once this run (it opens at the top).
    pub panel_drawn: bool,
    /// The Equation section's text.
    pub equation: String,
    /// The last typed source (a mesh or an equation) that was shown and could not be
    /// built, and why: the Mesh field and the Equation section say so beside it, rather
    /// than "valid" (which only means it reads).
    pub failed_source: Option<(String, String)>,
}
