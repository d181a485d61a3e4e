//! A gamepad as a 6-DOF controller: its sticks, triggers and buttons, mapped onto the
//! device layer's six axes (tx, ty, tz, rx, ry, rz) or onto actions. Pure: the events come
//! from whatever source the caller has (gilrs in the window, a script in tests).
//!
//! The default mapping: the left stick drives xw and yw, the right stick does the 3D
//! turn, the triggers drive ±zw and the shoulders ±xy; A adds a key, B undoes, Start plays.

use super::device::Axes6;

/// A gamepad's analog controls, as gilrs names them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum PadAxis {
    /// The left stick, right positive.
    LeftStickX,
    /// The left stick, up positive.
    LeftStickY,
    /// The right stick, right positive.
    RightStickX,
    /// The right stick, up positive.
    RightStickY,
    /// The left trigger, 0 (released) to 1.
    LeftTrigger,
    /// The right trigger, 0 to 1.
    RightTrigger,
}

/// A gamepad's buttons, by position (South is A on an Xbox pad, ✕ on a PlayStation one).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum PadButton {
    /// A / ✕.
    South,
    /// B / ○.
    East,
    /// Y / △.
    North,
    /// X / □.
    West,
    /// The left shoulder (LB, L1).
    LeftShoulder,
    /// The right shoulder (RB, R1).
    RightShoulder,
    /// Start / Options.
    Start,
    /// Back / Select / Share.
    Select,
    /// The pad's up.
    DPadUp,
    /// The pad's down.
    DPadDown,
    /// The pad's left.
    DPadLeft,
    /// The pad's right.
    DPadRight,
}

/// Every analog control, in the order the panel lists them.
pub const PAD_AXES: [PadAxis; 6] = [
    PadAxis::LeftStickX,
    PadAxis::LeftStickY,
    PadAxis::RightStickX,
    PadAxis::RightStickY,
    PadAxis::LeftTrigger,
    PadAxis::RightTrigger,
];

/// Every button, in the order the panel lists them.
pub const PAD_BUTTONS: [PadButton; 12] = [
    PadButton::South,
    PadButton::East,
    PadButton::North,
    PadButton::West,
    PadButton::LeftShoulder,
    PadButton::RightShoulder,
    PadButton::Start,
    PadButton::Select,
    PadButton::DPadUp,
    PadButton::DPadDown,
    PadButton::DPadLeft,
    PadButton::DPadRight,
];

/// One event from a gamepad.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub enum PadEvent {
    /// An analog control moved to `value` (sticks −1..1, triggers 0..1).
    Axis(PadAxis, f32),
    /// A button went down (true) or up.
    Button(PadButton, bool),
    /// The pad was unplugged: everything it held is released.
    Disconnected,
}

/// What a button does when pressed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum PadAction {
    /// Add a keyframe at the current orientation.
    AddKey,
    /// Undo the last change.
    Undo,
    /// Play or pause the animation.
    Play,
    /// Go back to the home orientation.
    Home,
    /// Switch between six axes and three.
    ToggleMode,
}

/// Where an analog control or a held button goes: one of the six device axes (tx, ty,
/// tz, rx, ry, rz: 0..6) with a sign, or nothing.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct AxisTarget {
    /// The device axis, 0..6.
    pub axis: u8,
    /// Whether it drives the axis negatively.
    pub negative: bool,
}

/// What a button is bound to.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum ButtonBinding {
    /// Nothing.
    #[default]
    None,
    /// Held, it pushes a device axis fully.
    Axis(AxisTarget),
    /// Pressed, it acts.
    Action(PadAction),
}

/// The whole mapping, as the Devices panel edits it and the settings keep it.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct PadMapping {
    /// Each analog control's target, in [`PAD_AXES`] order.
    pub axes: [Option<AxisTarget>; 6],
    /// Each button's binding, in [`PAD_BUTTONS`] order.
    pub buttons: [ButtonBinding; 12],
}

const fn to(axis: u8, negative: bool) -> AxisTarget {
    AxisTarget { axis, negative }
}

impl Default for PadMapping {
    fn default() -> Self {
        use ButtonBinding::{Action, Axis, None};
        Self {
            // Left stick: tx (xw), ty (yw). Right stick: right turns about y (ry), up
            // about x (rx, reversed so up tips the top away). Triggers: ∓tz (zw).
            axes: [
                Some(to(0, false)),
                Some(to(1, false)),
                Some(to(4, false)),
                Some(to(3, true)),
                Some(to(2, true)),
                Some(to(2, false)),
            ],
            buttons: [
                Action(PadAction::AddKey),
                Action(PadAction::Undo),
                None,
                None,
                // Shoulders: ∓rz (xy).
                Axis(to(5, true)),
                Axis(to(5, false)),
                Action(PadAction::Play),
                None,
                None,
                None,
                None,
                None,
            ],
        }
    }
}

/// What a gamepad holds now: the analog values and the buttons down.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PadState {
    axes: [f32; 6],
    held: [bool; 12],
}

fn axis_index(a: PadAxis) -> usize {
    PAD_AXES.iter().position(|x| *x == a).unwrap_or(0)
}

fn button_index(b: PadButton) -> usize {
    PAD_BUTTONS.iter().position(|x| *x == b).unwrap_or(0)
}

impl PadState {
    /// Takes in one event; returns the action a pressed button is bound to.
    pub fn apply(&mut self, event: PadEvent, mapping: &PadMapping) -> Option<PadAction> {
        match event {
            PadEvent::Axis(a, v) => {
                let range = if matches!(a, PadAxis::LeftTrigger | PadAxis::RightTrigger) {
                    0.0..=1.0
                } else {
                    -1.0..=1.0
                };
                self.axes[axis_index(a)] = if v.is_finite() {
                    v.clamp(*range.start(), *range.end())
                } else {
                    0.0
                };
                None
            }
            PadEvent::Button(b, down) => {
                let i = button_index(b);
                let was = std::mem::replace(&mut self.held[i], down);
                match mapping.buttons[i] {
                    ButtonBinding::Action(a) if down && !was => Some(a),
                    _ => None,
                }
            }
            PadEvent::Disconnected => {
                *self = Self::default();
                None
            }
        }
    }

    /// The six device axes the pad pushes now under `mapping`: each control's value on its
    /// target, summed where two share one, each held button pushing its axis fully, and
    /// the sums kept within −1..1.
    #[must_use]
    pub fn axes6(&self, mapping: &PadMapping) -> Axes6 {
        let mut out = [0.0f32; 6];
        let mut push = |t: AxisTarget, v: f32| {
            if let Some(o) = out.get_mut(usize::from(t.axis)) {
                *o += if t.negative { -v } else { v };
            }
        };
        for (t, v) in mapping.axes.iter().zip(self.axes) {
            if let Some(t) = t {
                push(*t, v);
            }
        }
        for (b, held) in mapping.buttons.iter().zip(self.held) {
            if let (ButtonBinding::Axis(t), true) = (b, held) {
                push(*t, 1.0);
            }
        }
        out.map(|v| v.clamp(-1.0, 1.0))
    }

    /// Whether anything the mapping reads is off rest (a stick deflected, a trigger or an
    /// axis button held).
    #[must_use]
    pub fn active(&self, mapping: &PadMapping) -> bool {
        self.axes6(mapping).iter().any(|v| *v != 0.0)
    }
}

/// Where gamepad events come from: gilrs in the window and the CLI, a script in tests
/// (gilrs cannot be faked).
pub trait PadSource: std::fmt::Debug {
    /// The events since the last call, each with the number of the pad it came from.
    fn poll(&mut self) -> Vec<(usize, PadEvent)>;
    /// The names of the pads plugged in now.
    fn pads(&self) -> Vec<String>;
    /// Why there are no gamepads at all (no input subsystem), if that is so.
    fn unavailable(&self) -> Option<String> {
        None
    }
}

/// Every pad's state, each kept on its own, and their sum.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Pads {
    states: Vec<(usize, PadState)>,
}

/// More pads than anyone plugs in: events from further ones are ignored, so a flood of
/// ids cannot grow the list.
const MAX_PADS: usize = 16;

impl Pads {
    /// Takes in an event of pad `id`; returns the action a pressed button is bound to.
    pub fn apply(&mut self, id: usize, event: PadEvent, mapping: &PadMapping) -> Option<PadAction> {
        let at = match self.states.iter().position(|(i, _)| *i == id) {
            Some(at) => at,
            None if self.states.len() < MAX_PADS => {
                self.states.push((id, PadState::default()));
                self.states.len() - 1
            }
            None => return None,
        };
        let action = self.states[at].1.apply(event, mapping);
        if event == PadEvent::Disconnected {
            self.states.remove(at);
        }
        action
    }

    /// How many pads are being followed (at most 16).
    #[must_use]
    pub fn count(&self) -> usize {
        self.states.len()
    }

    /// The six device axes all pads push together, kept within −1..1.
    #[must_use]
    pub fn axes6(&self, mapping: &PadMapping) -> Axes6 {
        let mut out = [0.0f32; 6];
        for (_, s) in &self.states {
            for (o, v) in out.iter_mut().zip(s.axes6(mapping)) {
                *o += v;
            }
        }
        out.map(|v| v.clamp(-1.0, 1.0))
    }
}
