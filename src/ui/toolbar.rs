//! The toolbar above the view (controller, default drag mode, home, snap, undo) and the
//! help window of every binding.

use crate::app::{Controller, ViewerState};
use crate::control::ArcballMode;

/// Toolbar buttons the app acts on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ToolbarAction {
    /// Back to the identity.
    Home,
    /// Animate to the nearest axis-aligned orientation.
    Snap,
    /// Undo.
    Undo,
    /// Redo.
    Redo,
    /// Toggle help.
    Help,
}

/// The toolbar contents. `undo_redo` says how many steps each way exist.
pub fn toolbar(
    ui: &mut egui::Ui,
    state: &mut ViewerState,
    undo_redo: (usize, usize),
) -> Option<ToolbarAction> {
    let mut action = None;
    ui.horizontal_wrapped(|ui| {
        let c = &mut state.controls;
        ui.selectable_value(&mut c.controller, Controller::Arcball, "Arcball");
        ui.selectable_value(&mut c.controller, Controller::RollingBall, "Rolling ball");
        ui.separator();
        egui::ComboBox::from_label("plain drag")
            .selected_text(c.default_mode.name())
            .show_ui(ui, |ui| {
                for m in ArcballMode::ALL {
                    ui.selectable_value(&mut c.default_mode, m, m.name());
                }
            });
        ui.add(egui::Slider::new(&mut c.ball_radius, 0.3..=1.5).text("ball size"));
        if c.controller == Controller::RollingBall {
            ui.checkbox(&mut c.momentum, "momentum");
        }
        ui.separator();
        for (label, a, enabled) in [
            ("Home", ToolbarAction::Home, true),
            ("Snap", ToolbarAction::Snap, true),
            ("Undo", ToolbarAction::Undo, undo_redo.0 > 0),
            ("Redo", ToolbarAction::Redo, undo_redo.1 > 0),
            ("Help (F1)", ToolbarAction::Help, true),
        ] {
            if ui.add_enabled(enabled, egui::Button::new(label)).clicked() {
                action = Some(a);
            }
        }
    });
    action
}

/// Every binding, mouse and keys.
pub const BINDINGS: &[(&str, &str)] = &[
    (
        "drag",
        "the toolbar's plain-drag mode (3D arcball on xyz by default)",
    ),
    (
        "Shift + drag",
        "4D: xw and yw (right from the centre turns w toward x)",
    ),
    ("Shift + Ctrl + drag, or middle drag", "4D depth: xw and zw"),
    ("Alt + drag", "left-isoclinic: only p moves"),
    ("Alt + Shift + drag", "right-isoclinic: only q moves"),
    (
        "hold C while dragging",
        "snap to the nearest coordinate plane (isoclinic: nearest axis)",
    ),
    ("right drag", "orbit the 3D camera"),
    ("wheel", "zoom the 3D camera"),
    ("Q / A", "xy plane + / -"),
    ("W / S", "xz plane + / -"),
    ("E / D", "xw plane + / -"),
    ("R / F", "yz plane + / -"),
    ("T / G", "yw plane + / -"),
    ("Y / H", "zw plane + / -"),
    ("Shift + those", "a fifth of the step"),
    ("Home", "back to the identity"),
    ("N", "snap to the nearest axis-aligned orientation"),
    ("Space", "pause or resume auto-rotate"),
    (
        "Ctrl+Z / Ctrl+Shift+Z",
        "undo / redo the orientation or a timeline edit",
    ),
    (
        "K",
        "add a keyframe at the playhead from the view (at the end, the playhead then moves 1 s on)",
    ),
    (
        "P",
        "play or pause the timeline (turning the view pauses it)",
    ),
    (", / .", "previous / next keyframe"),
    ("Delete", "delete the selected keyframes"),
    (
        "Ctrl+C / Ctrl+V",
        "copy the selected keyframes / paste them at the playhead",
    ),
    (
        "timeline: click, Shift+click, drag",
        "select a key, select several, retime a key or scrub",
    ),
    ("F1 or ?", "this help"),
];

/// The help window.
pub fn help_window(ctx: &egui::Context, open: &mut bool) {
    egui::Window::new("Hyperarc controls").open(open).resizable(false).show(ctx, |ui| {
        egui::Grid::new("bindings").striped(true).show(ui, |ui| {
            for (k, v) in BINDINGS {
                ui.strong(*k);
                ui.label(*v);
                ui.end_row();
            }
        });
        ui.small("The rolling ball (toolbar) composes per pointer event; the arcball depends only on the press and the current point.");
    });
}
