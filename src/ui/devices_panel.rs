//! The Devices section: the space mouse's state and live axes, and the mapping from its
//! six axes to the six planes (mode, dead zone, speed, response curve, invert, swap).

use crate::control::{DeviceMode, DeviceSettings};

/// The axes' names, in the order the device reports them, and the plane each drives.
const AXES: [(&str, &str); 6] = [
    ("tx", "xw"),
    ("ty", "yw"),
    ("tz", "zw"),
    ("rx", "yz"),
    ("ry", "zx"),
    ("rz", "xy"),
];

/// Draws the section: `status` and `axes` from the app, `s` edited.
pub fn devices_ui(ui: &mut egui::Ui, s: &mut DeviceSettings, status: &str, axes: [f32; 6]) {
    ui.label(if status.is_empty() {
        "space mouse: not looked for yet"
    } else {
        status
    });
    ui.label("Gamepads: not supported in this build yet");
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
            let v = axes[i].clamp(-1.0, 1.0);
            ui.add(
                egui::ProgressBar::new(0.5 * (v + 1.0))
                    .desired_width(120.0)
                    .text(format!("{axis} {v:+.2}, turns {plane}")),
            );
        });
    }
}
