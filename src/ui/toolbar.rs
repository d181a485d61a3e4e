//! The toolbar above the view (controller, default drag mode, home, snap, undo) and the
//! help window, which lists the bindings the app gives it.

use super::Action;
use crate::control::ArcballMode;
use crate::state::{Controller, ViewerState};

/// Below this width the toolbar folds the ball's settings into a menu and shortens its
/// buttons: 900 points then hold it in one row.
const NARROW_POINTS: f32 = 1100.0;

/// The ball's size, the rolling ball's momentum and "turn the light".
fn ball_settings(ui: &mut egui::Ui, c: &mut crate::state::ControlSettings) {
    let ball_tip = "The arcball's radius, as a fraction of half the view's smaller side";
    let l = ui.label("Ball size:");
    let id = l.id;
    l.on_hover_text(ball_tip);
    ui.add(egui::Slider::new(&mut c.ball_radius, 0.3..=1.5))
        .labelled_by(id)
        .on_hover_text(ball_tip);
    if c.controller == Controller::RollingBall {
        ui.checkbox(&mut c.momentum, "momentum");
    }
    ui.checkbox(&mut c.turn_light, "turn the light")
        .on_hover_text("Arcball drags turn the 4D light (Style, Lighting) instead of the object");
}

/// The toolbar contents. `undo_redo` says how many steps each way exist.
pub fn toolbar(
    ui: &mut egui::Ui,
    state: &mut ViewerState,
    undo_redo: (usize, usize),
) -> Option<Action> {
    let mut action = None;
    let narrow = ui.available_width() < NARROW_POINTS;
    ui.horizontal_wrapped(|ui| {
        let c = &mut state.controls;
        ui.selectable_value(&mut c.controller, Controller::Arcball, "Arcball")
            .on_hover_text(
                "The 4D Arcball: the turn depends only on where the drag started and where \
                 it is now, so dragging back undoes it",
            );
        ui.selectable_value(&mut c.controller, Controller::RollingBall, "Rolling ball")
            .on_hover_text(
                "Hanson's rolling ball: each small move rolls the object on, like a ball under \
                 the hand; it keeps spinning after a flick if Momentum is on",
            );
        ui.separator();
        // Each label before its own control: "plain drag" had read as the ball's label.
        let drag_tip = "What a drag without modifier keys does (Help lists the modifiers)";
        let l = ui.label(if narrow { "Drag:" } else { "Plain drag:" });
        let id = l.id;
        l.on_hover_text(drag_tip);
        egui::ComboBox::from_id_salt("plain drag")
            .selected_text(c.default_mode.name())
            .show_ui(ui, |ui| {
                for m in ArcballMode::ALL {
                    ui.selectable_value(&mut c.default_mode, m, m.name());
                }
            })
            .response
            .labelled_by(id)
            .on_hover_text(drag_tip);
        ui.separator();
        // On a narrow window the ball's settings fold into a menu, so the toolbar keeps
        // to one row and the view its height.
        if narrow {
            ui.menu_button("Ball…", |ui| ball_settings(ui, c))
                .response
                .on_hover_text("The ball's size, momentum and whether drags turn the light");
        } else {
            ball_settings(ui, c);
        }
        ui.separator();
        let d = &mut state.display;
        ui.toggle_value(
            &mut d.side_panel,
            if narrow { "Panel" } else { "Side panel" },
        )
        .on_hover_text("Show or hide the side panel (Tab hides or shows both panels)");
        ui.toggle_value(&mut d.timeline, "Timeline")
            .on_hover_text("Show or hide the timeline (Tab hides or shows both panels)");
        ui.separator();
        for (label, a, enabled, tip) in [
            (
                "Home",
                Action::Home,
                true,
                "Back to the identity, with the camera fitted to the object",
            ),
            (
                "Frame",
                Action::Frame,
                true,
                "Fit the camera to the projected object, gliding there",
            ),
            (
                "Snap",
                Action::Snap,
                true,
                "Snap to the nearest axis-aligned orientation, animated",
            ),
            (
                "Undo",
                Action::Undo,
                undo_redo.0 > 0,
                "Undo the last turn or timeline edit",
            ),
            ("Redo", Action::Redo, undo_redo.1 > 0, "Redo"),
            ("Help", Action::Help, true, "Every key and pointer binding"),
        ] {
            // The key, from the one bindings table: on the button where it fits the old
            // label (Frame, Snap, Help), and in every tooltip.
            let label = match (label, super::shortcut(&a)) {
                ("Frame" | "Snap" | "Help", Some(k)) if !narrow => format!("{label} ({k})"),
                _ => label.to_owned(),
            };
            let tip = super::with_shortcut(tip, &a);
            if ui
                .add_enabled(enabled, egui::Button::new(label))
                .on_hover_text(&tip)
                .on_disabled_hover_text(&tip)
                .clicked()
            {
                action = Some(a);
            }
        }
    });
    action
}

/// The help window, listing `rows` of (input, what it does).
pub fn help_window(ctx: &egui::Context, open: &mut bool, rows: &[(String, String)]) {
    // Never taller than the window: it scrolls, so every key can be read at any size.
    let room = ctx.content_rect().size() - egui::vec2(40.0, 80.0);
    egui::Window::new("Hyperarc controls")
        .open(open)
        .resizable(true)
        .max_height(room.y.max(120.0))
        .max_width(room.x.max(200.0))
        .show(ctx, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| {
                egui::Grid::new("bindings").striped(true).show(ui, |ui| {
                    for (k, v) in rows {
                        ui.strong(k);
                        ui.label(v);
                        ui.end_row();
                    }
                });
                ui.weak(
                    "The rolling ball (toolbar) composes per pointer event; the arcball \
                     depends only on the press and the current point.",
                );
            });
        });
}
