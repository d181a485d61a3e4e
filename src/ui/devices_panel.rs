//! The Devices section: the space mouse's and the gamepads' state and live axes, the
//! mapping from six axes to the six planes (mode, dead zone, speed, response curve,
//! invert, swap), and the gamepad's remapping.

use crate::control::{
    AxisTarget, ButtonBinding, DeviceMode, DeviceSettings, PAD_AXES, PAD_BUTTONS, PadAction,
    PadAxis, PadButton, PadMapping,
};
use crate::state::EditBuffers;

/// The axes' names, in the order the device reports them, and the plane each drives.
const AXES: [(&str, &str); 6] = [
    ("tx", "xw"),
    ("ty", "yw"),
    ("tz", "zw"),
    ("rx", "yz"),
    ("ry", "zx"),
    ("rz", "xy"),
];

/// Draws the section: the status lines and bars from `edits`, `s` edited.
pub fn devices_ui(ui: &mut egui::Ui, s: &mut DeviceSettings, edits: &EditBuffers) {
    ui.label(if edits.device_status.is_empty() {
        "space mouse: not looked for yet"
    } else {
        &edits.device_status
    });
    ui.label(if edits.pad_status.is_empty() {
        "gamepads: not looked for yet"
    } else {
        &edits.pad_status
    });
    ui.horizontal(|ui| {
        for (m, name, tip) in [
            (
                DeviceMode::SixDof,
                "6 axes",
                "Translations turn xw, yw, zw; rotations the 3D turn",
            ),
            (
                DeviceMode::ThreeDof,
                "3 axes",
                "Only the translations: Hanson's 3-DOF controller",
            ),
            (
                DeviceMode::Dominant,
                "dominant",
                "Only the strongest axis moves its plane",
            ),
        ] {
            ui.selectable_value(&mut s.mode, m, name).on_hover_text(tip);
        }
    });
    ui.add(egui::Slider::new(&mut s.dead_zone, 0.0..=0.5).text("dead zone"))
        .on_hover_text("Axis values below this fraction of full scale count as rest");
    ui.add(egui::Slider::new(&mut s.speed_deg_per_s, 5.0..=360.0).text("speed °/s"))
        .on_hover_text("Degrees a second at full deflection");
    ui.add(egui::Slider::new(&mut s.curve, 0.5..=3.0).text("curve"))
        .on_hover_text("The response's exponent: 1 is linear, more is gentler near rest");
    ui.checkbox(&mut s.swap, "swap translations and rotations")
        .on_hover_text("For devices that report them the other way round");
    for (i, (axis, plane)) in AXES.iter().enumerate() {
        ui.horizontal(|ui| {
            ui.checkbox(&mut s.invert[i], format!("invert {axis}"))
                .on_hover_text(format!("Reverse {axis}, which turns {plane}"));
            // The space mouse's and the gamepads' push on this axis, whichever is larger.
            let (m, p) = (edits.device_axes[i], edits.pad_axes[i]);
            let v = if p.abs() > m.abs() { p } else { m }.clamp(-1.0, 1.0);
            ui.add(
                egui::ProgressBar::new(0.5 * (v + 1.0))
                    .desired_width(120.0)
                    .text(format!("{axis} {v:+.2}, turns {plane}")),
            );
        });
    }
    egui::CollapsingHeader::new("Gamepad mapping")
        .default_open(false)
        .show(ui, |ui| pad_mapping_ui(ui, &mut s.pad));
}

fn axis_name(a: PadAxis) -> &'static str {
    match a {
        PadAxis::LeftStickX => "left stick x",
        PadAxis::LeftStickY => "left stick y",
        PadAxis::RightStickX => "right stick x",
        PadAxis::RightStickY => "right stick y",
        PadAxis::LeftTrigger => "left trigger",
        PadAxis::RightTrigger => "right trigger",
    }
}

fn button_name(b: PadButton) -> &'static str {
    match b {
        PadButton::South => "A (south)",
        PadButton::East => "B (east)",
        PadButton::North => "Y (north)",
        PadButton::West => "X (west)",
        PadButton::LeftShoulder => "left shoulder",
        PadButton::RightShoulder => "right shoulder",
        PadButton::Start => "Start",
        PadButton::Select => "Back / Select",
        PadButton::DPadUp => "pad up",
        PadButton::DPadDown => "pad down",
        PadButton::DPadLeft => "pad left",
        PadButton::DPadRight => "pad right",
    }
}

/// A target's words: "+tx (xw)".
fn target_text(t: Option<AxisTarget>) -> String {
    match t {
        Some(t) => {
            let (axis, plane) = AXES[usize::from(t.axis).min(5)];
            format!("{}{axis} ({plane})", if t.negative { '-' } else { '+' })
        }
        None => "nothing".to_owned(),
    }
}

/// Every target a control can drive: nothing, or ± each of the six axes.
fn targets() -> impl Iterator<Item = Option<AxisTarget>> {
    std::iter::once(None).chain(
        (0..6u8).flat_map(|axis| [false, true].map(|negative| Some(AxisTarget { axis, negative }))),
    )
}

fn binding_text(b: ButtonBinding) -> String {
    match b {
        ButtonBinding::None => "nothing".to_owned(),
        ButtonBinding::Axis(t) => format!("hold: {}", target_text(Some(t))),
        ButtonBinding::Action(a) => action_text(a).to_owned(),
    }
}

fn action_text(a: PadAction) -> &'static str {
    match a {
        PadAction::AddKey => "add a key",
        PadAction::Undo => "undo",
        PadAction::Play => "play or pause",
        PadAction::Home => "home",
        PadAction::ToggleMode => "6 axes / 3 axes",
    }
}

const ACTIONS: [PadAction; 5] = [
    PadAction::AddKey,
    PadAction::Undo,
    PadAction::Play,
    PadAction::Home,
    PadAction::ToggleMode,
];

/// What each stick, trigger and button drives: a combo box each, and a reset.
fn pad_mapping_ui(ui: &mut egui::Ui, m: &mut PadMapping) {
    for (k, control) in PAD_AXES.iter().enumerate() {
        let name = axis_name(*control);
        egui::ComboBox::new(("pad axis", k), name)
            .selected_text(target_text(m.axes[k]))
            .show_ui(ui, |ui| {
                for t in targets() {
                    ui.selectable_value(&mut m.axes[k], t, target_text(t));
                }
            })
            .response
            .on_hover_text(format!("Which device axis {name} pushes"));
    }
    for (k, button) in PAD_BUTTONS.iter().enumerate() {
        let name = button_name(*button);
        egui::ComboBox::new(("pad button", k), name)
            .selected_text(binding_text(m.buttons[k]))
            .show_ui(ui, |ui| {
                let choices = std::iter::once(ButtonBinding::None)
                    .chain(ACTIONS.map(ButtonBinding::Action))
                    .chain(targets().flatten().map(ButtonBinding::Axis));
                for b in choices {
                    ui.selectable_value(&mut m.buttons[k], b, binding_text(b));
                }
            })
            .response
            .on_hover_text(format!(
                "What {name} does: an action when pressed, or an axis pushed while held"
            ));
    }
    if ui
        .button("Default mapping")
        .on_hover_text(
            "Left stick xw and yw, right stick the 3D turn, triggers zw, shoulders xy; \
             A adds a key, B undoes, Start plays",
        )
        .clicked()
    {
        *m = PadMapping::default();
    }
}
