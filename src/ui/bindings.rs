//! The one `Action` every control asks for (keys, the toolbar, the panels, the timeline),
//! the keyboard's one table of bindings, and the pointer's rows for help: data only. The
//! app's dispatcher acts on it, the help window lists it and tooltips take their shortcut
//! from it ([`shortcut`]), so a key cannot work without being documented, be documented
//! without working, or be named wrongly in a tooltip.

use egui::Key;

use super::{PanelAction, TimelineAction};

/// The key held to snap a drag to the nearest coordinate plane (or axis).
pub const CONSTRAIN_KEY: Key = Key::C;

/// What a control asks the app to do.
#[derive(Clone, Debug, PartialEq)]
pub enum Action {
    /// Undo the last turn or timeline edit.
    Undo,
    /// Redo it.
    Redo,
    /// Open or close the help window.
    Help,
    /// Back to the identity.
    Home,
    /// Snap to the nearest axis-aligned orientation.
    Snap,
    /// Fit the camera to the projected object.
    Frame,
    /// Pause or resume auto-rotate.
    ToggleAutoRotate,
    /// Step plane `Plane::ALL[plane]` by `sign` key steps (a fifth with Shift).
    Step {
        /// Index into [`Plane::ALL`].
        plane: usize,
        /// +1 or −1.
        sign: i8,
    },
    /// Step the slice's offset by `sign` steps (a quarter with Shift).
    SliceStep {
        /// +1 or −1.
        sign: i8,
    },
    /// A timeline action.
    Timeline(TimelineAction),
    /// A side panel action.
    Panel(PanelAction),
    /// Show or hide the stats in the status bar.
    Stats,
    /// Hide both panels (side and timeline), or show them again.
    TogglePanels,
    /// Close the help window, the export dialog and the file browser.
    CloseDialogs,
    /// Full screen on or off.
    FullScreen,
    /// Open a mesh, scene or animation file (the file browser).
    OpenFile,
    /// Save the scene to the side panel's scene path.
    SaveScene,
    /// Save a PNG of the view at its own size.
    Screenshot,
    /// Close the window (what changed is saved first).
    Quit,
}

/// What sets a binding off.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Trigger {
    /// The key with any modifiers.
    Any(Key),
    /// The key without Ctrl/Cmd or Alt (Shift allowed).
    Plain(Key),
    /// Ctrl/Cmd and the key, without Shift.
    Command(Key),
    /// Ctrl/Cmd, Shift and the key.
    CommandShift(Key),
    /// A typed character.
    Text(&'static str),
    /// The platform's copy shortcut.
    Copy,
    /// The platform's paste shortcut.
    Paste,
}

/// One row of the table.
#[derive(Clone, Debug)]
pub struct KeyBinding {
    /// The keys as help shows them.
    pub label: &'static str,
    /// What they do, as help says it.
    pub help: &'static str,
    /// What sets it off.
    pub triggers: &'static [Trigger],
    /// What it does.
    pub action: Action,
    /// Whether a held key repeats it.
    pub repeats: bool,
}

/// Every key binding: the dispatcher reads it, and so does the help window.
pub const KEY_BINDINGS: &[KeyBinding] = &[
    KeyBinding {
        label: "Q",
        help: "xy plane +",
        triggers: &[Trigger::Plain(Key::Q)],
        action: Action::Step { plane: 0, sign: 1 },
        repeats: true,
    },
    KeyBinding {
        label: "A",
        help: "xy plane −",
        triggers: &[Trigger::Plain(Key::A)],
        action: Action::Step { plane: 0, sign: -1 },
        repeats: true,
    },
    KeyBinding {
        label: "W",
        help: "xz plane − (as a drag right: z toward x; Shift: a fifth of the step)",
        triggers: &[Trigger::Plain(Key::W)],
        action: Action::Step { plane: 1, sign: -1 },
        repeats: true,
    },
    KeyBinding {
        label: "S",
        help: "xz plane + (as a drag left; Shift: a fifth of the step)",
        triggers: &[Trigger::Plain(Key::S)],
        action: Action::Step { plane: 1, sign: 1 },
        repeats: true,
    },
    KeyBinding {
        label: "E",
        help: "xw plane − (as a Shift-drag right: w toward x; Shift: a fifth of the step)",
        triggers: &[Trigger::Plain(Key::E)],
        action: Action::Step { plane: 2, sign: -1 },
        repeats: true,
    },
    KeyBinding {
        label: "D",
        help: "xw plane + (as a Shift-drag left; Shift: a fifth of the step)",
        triggers: &[Trigger::Plain(Key::D)],
        action: Action::Step { plane: 2, sign: 1 },
        repeats: true,
    },
    KeyBinding {
        label: "R",
        help: "yz plane − (as a drag up: z toward y; Shift: a fifth of the step)",
        triggers: &[Trigger::Plain(Key::R)],
        action: Action::Step { plane: 3, sign: -1 },
        repeats: true,
    },
    KeyBinding {
        label: "F",
        help: "yz plane + (as a drag down; Shift: a fifth of the step)",
        triggers: &[Trigger::Plain(Key::F)],
        action: Action::Step { plane: 3, sign: 1 },
        repeats: true,
    },
    KeyBinding {
        label: "T",
        help: "yw plane − (as a Shift-drag up: w toward y; Shift: a fifth of the step)",
        triggers: &[Trigger::Plain(Key::T)],
        action: Action::Step { plane: 4, sign: -1 },
        repeats: true,
    },
    KeyBinding {
        label: "G",
        help: "yw plane + (as a Shift-drag down; Shift: a fifth of the step)",
        triggers: &[Trigger::Plain(Key::G)],
        action: Action::Step { plane: 4, sign: 1 },
        repeats: true,
    },
    KeyBinding {
        label: "Y",
        help: "zw plane +",
        triggers: &[Trigger::Plain(Key::Y)],
        action: Action::Step { plane: 5, sign: 1 },
        repeats: true,
    },
    KeyBinding {
        label: "H",
        help: "zw plane −",
        triggers: &[Trigger::Plain(Key::H)],
        action: Action::Step { plane: 5, sign: -1 },
        repeats: true,
    },
    KeyBinding {
        label: "Home",
        help: "back to the identity, the camera fitted to the object",
        triggers: &[Trigger::Any(Key::Home)],
        action: Action::Home,
        repeats: true,
    },
    KeyBinding {
        label: "V",
        help: "frame the view: fit the camera to the projected object",
        triggers: &[Trigger::Plain(Key::V)],
        action: Action::Frame,
        repeats: false,
    },
    KeyBinding {
        label: "N",
        help: "snap to the nearest axis-aligned orientation",
        triggers: &[Trigger::Plain(Key::N)],
        action: Action::Snap,
        repeats: true,
    },
    KeyBinding {
        label: "Space",
        help: "pause or resume auto-rotate",
        triggers: &[Trigger::Any(Key::Space)],
        action: Action::ToggleAutoRotate,
        repeats: true,
    },
    KeyBinding {
        label: "Ctrl+Z",
        help: "undo a turn, a timeline edit or a change of the cells shown",
        triggers: &[Trigger::Command(Key::Z)],
        action: Action::Undo,
        repeats: true,
    },
    KeyBinding {
        label: "Ctrl+Shift+Z or Ctrl+Y",
        help: "redo",
        triggers: &[
            Trigger::CommandShift(Key::Z),
            Trigger::Command(Key::Y),
            Trigger::CommandShift(Key::Y),
        ],
        action: Action::Redo,
        repeats: true,
    },
    KeyBinding {
        label: "[",
        help: "slice offset h down (Shift: finer)",
        triggers: &[Trigger::Plain(Key::OpenBracket)],
        action: Action::SliceStep { sign: -1 },
        repeats: true,
    },
    KeyBinding {
        label: "]",
        help: "slice offset h up (Shift: finer)",
        triggers: &[Trigger::Plain(Key::CloseBracket)],
        action: Action::SliceStep { sign: 1 },
        repeats: true,
    },
    KeyBinding {
        label: "K",
        help: "add a keyframe at the playhead from the view (at the end, the playhead then moves 1 s on)",
        triggers: &[Trigger::Plain(Key::K)],
        action: Action::Timeline(TimelineAction::AddKey),
        repeats: false,
    },
    KeyBinding {
        label: "P",
        help: "play or pause the timeline (turning the view pauses it)",
        triggers: &[Trigger::Plain(Key::P)],
        action: Action::Timeline(TimelineAction::TogglePlay),
        repeats: false,
    },
    KeyBinding {
        label: ",",
        help: "previous keyframe",
        triggers: &[Trigger::Plain(Key::Comma)],
        action: Action::Timeline(TimelineAction::PrevKey),
        repeats: false,
    },
    KeyBinding {
        label: ".",
        help: "next keyframe",
        triggers: &[Trigger::Plain(Key::Period)],
        action: Action::Timeline(TimelineAction::NextKey),
        repeats: false,
    },
    KeyBinding {
        label: "Delete",
        help: "delete the selected keyframes",
        triggers: &[Trigger::Plain(Key::Delete)],
        action: Action::Timeline(TimelineAction::Delete),
        repeats: false,
    },
    KeyBinding {
        label: "Ctrl+C",
        help: "copy the selected keyframes",
        triggers: &[Trigger::Copy],
        action: Action::Timeline(TimelineAction::Copy),
        repeats: false,
    },
    KeyBinding {
        label: "Ctrl+V",
        help: "paste the copied keyframes at the playhead",
        triggers: &[Trigger::Paste],
        action: Action::Timeline(TimelineAction::Paste),
        repeats: false,
    },
    KeyBinding {
        label: "F1 or ?",
        help: "this help",
        triggers: &[Trigger::Any(Key::F1), Trigger::Text("?")],
        action: Action::Help,
        repeats: true,
    },
    KeyBinding {
        label: "Tab",
        help: "hide both panels for the whole window as view, or show them again",
        triggers: &[Trigger::Plain(Key::Tab)],
        action: Action::TogglePanels,
        repeats: false,
    },
    KeyBinding {
        label: "Esc",
        help: "close help, the export dialog and the file browser",
        triggers: &[Trigger::Any(Key::Escape)],
        action: Action::CloseDialogs,
        repeats: false,
    },
    KeyBinding {
        label: "F11",
        help: "full screen on or off",
        triggers: &[Trigger::Any(Key::F11)],
        action: Action::FullScreen,
        repeats: false,
    },
    KeyBinding {
        label: "Ctrl+O",
        help: "open a mesh, scene or animation file",
        triggers: &[Trigger::Command(Key::O)],
        action: Action::OpenFile,
        repeats: false,
    },
    KeyBinding {
        label: "Ctrl+S",
        help: "save the scene to the side panel's scene path",
        triggers: &[Trigger::Command(Key::S)],
        action: Action::SaveScene,
        repeats: false,
    },
    KeyBinding {
        label: "F12",
        help: "save a PNG of the view, at its own size, in Pictures",
        triggers: &[Trigger::Any(Key::F12)],
        action: Action::Screenshot,
        repeats: false,
    },
    KeyBinding {
        label: "F3",
        help: "stats in the status bar: fps, frame time, counts, adapter",
        triggers: &[Trigger::Any(Key::F3)],
        action: Action::Stats,
        repeats: false,
    },
    KeyBinding {
        label: "Ctrl+Q",
        help: "quit (what changed is saved first)",
        triggers: &[Trigger::Command(Key::Q)],
        action: Action::Quit,
        repeats: false,
    },
];

/// The pointer's bindings, listed in help before the keys (the pointer is handled in
/// `controls`, which these rows describe).
pub const POINTER_BINDINGS: &[(&str, &str)] = &[
    (
        "drag",
        "the toolbar's plain-drag mode (3D arcball on xyz by default)",
    ),
    (
        "Shift + drag",
        "4D: xw and yw (right from the centre turns w toward x)",
    ),
    ("Shift + Ctrl + drag, or middle drag", "4D depth: xw and zw"),
    (
        "Alt + drag",
        "left-isoclinic: only p moves (most Linux window managers take Alt + drag for \
         moving windows: pick the mode in the toolbar's plain-drag menu instead)",
    ),
    ("Alt + Shift + drag", "right-isoclinic: only q moves"),
    (
        "two-ball mode (toolbar)",
        "left disc drives p, right disc drives q, each like the 3D ball",
    ),
    (
        "hold C while dragging",
        "snap to the nearest coordinate plane (isoclinic: nearest axis)",
    ),
    (
        "click",
        "name the vertex, edge or cell under the pointer, and open its card of facts and actions",
    ),
    (
        "Ctrl + click",
        "bring it to the 4D eye: the shortest turn that puts its centre on +w (one undo step)",
    ),
    ("right drag", "orbit the 3D camera"),
    ("wheel", "zoom the 3D camera"),
    (
        "timeline: click, Shift+click, drag",
        "select a key, select several, retime a key or scrub",
    ),
];

/// Keys egui answers itself, listed in help after the app's own so help names every key
/// the window answers to.
pub const EGUI_BINDINGS: &[(&str, &str)] = &[(
    "Ctrl + / Ctrl − / Ctrl 0",
    "zoom the whole interface in, out, back (egui's own)",
)];

/// The first key bound to `action`, as help shows it (`Ctrl+Z`), for tooltips.
#[must_use]
pub fn shortcut(action: &Action) -> Option<&'static str> {
    KEY_BINDINGS
        .iter()
        .find(|b| b.action == *action)
        .map(|b| b.label.split(" or ").next().unwrap_or(b.label))
}

/// `text` with the shortcut of `action` after it in brackets, as every tooltip ends.
#[must_use]
pub fn with_shortcut(text: &str, action: &Action) -> String {
    match shortcut(action) {
        Some(k) => format!("{text} ({k})"),
        None => text.to_owned(),
    }
}
