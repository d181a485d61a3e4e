//! The side panel's rotation section: a nudge for each coordinate plane (drag, type or
//! step; at rest it shows the orientation's angle in its plane, the turn there since Home)
//! and auto-rotate.

use crate::math::{Plane, Rot4};
use crate::state::{AutoMode, AutoRotate, EditBuffers, ViewerState};

use super::PanelAction;

/// The keys that step each plane back (−) and on (+), in [`Plane::ALL`]'s order, for the
/// tooltips. In the planes a drag turns, the upper key turns as a drag right or up does
/// (z or w toward x or y: a negative angle).
const PLANE_KEYS: [(&str, &str); 6] = [
    ("A", "Q"),
    ("W", "S"),
    ("E", "D"),
    ("R", "F"),
    ("T", "G"),
    ("H", "Y"),
];

/// Degrees a pixel of nudge drag: a full turn is 1,440 px, so a small drag is a small turn.
const NUDGE_DEG_PER_PX: f64 = 0.25;

pub(super) fn rotation_section(
    ui: &mut egui::Ui,
    state: &mut ViewerState,
    edits: &mut EditBuffers,
    action: &mut Option<PanelAction>,
) {
    ui.label("Turn in a plane: drag a value sideways, type an angle, or step");
    let step = f64::from(state.controls.key_step_deg);
    // Each plane's angle of the orientation (Home is the identity), read once a frame.
    let since_home = state.orientation().plane_angles().map(f64::to_degrees);
    egui::Grid::new("plane nudges").show(ui, |ui| {
        for (i, &plane) in Plane::ALL.iter().enumerate() {
            plane_nudge(ui, state, edits, action, (i, plane, since_home[i]), step);
            ui.end_row();
        }
    });
    ui.horizontal_wrapped(|ui| {
        ui.label("View from the next:");
        for kind in ["cell", "face", "edge", "vertex"] {
            if ui
                .button(kind)
                .on_hover_text(format!(
                    "Turn the next {kind} to the 4D eye (the shortest turn onto +w); press \
                     again for the one after"
                ))
                .clicked()
            {
                *action = Some(PanelAction::ViewFrom(kind));
            }
        }
    });
    let AutoRotate {
        on,
        speeds_deg_per_s,
        mode,
        invariant_speed_deg_per_s,
    } = &mut state.auto_rotate;
    ui.horizontal(|ui| {
        ui.checkbox(on, "Auto-rotate")
            .on_hover_text("Spin by itself (Space)");
        ui.selectable_value(mode, AutoMode::Planes, "per plane")
            .on_hover_text("A constant speed in each coordinate plane (the speeds below)");
        ui.selectable_value(mode, AutoMode::Invariant, "own planes")
            .on_hover_text("Spin in the current rotation's own invariant planes, keeping its kind");
    });
    ui.collapsing("Auto-rotate speeds (°/s)", |ui| {
        ui.add(egui::Slider::new(invariant_speed_deg_per_s, -90.0..=90.0).text("own planes"))
            .on_hover_text("Degrees a second of the larger angle, when spinning in own planes");
        for (plane, speed) in Plane::ALL.iter().zip(speeds_deg_per_s.iter_mut()) {
            let name = plane.name();
            ui.add(egui::Slider::new(speed, -90.0..=90.0).text(name))
                .on_hover_text(format!(
                    "Degrees a second in {name}, when spinning per plane"
                ));
        }
    });
}

/// The largest angle a plane nudge takes, degrees, either way (a whole turn).
const NUDGE_MAX_DEG: f64 = 360.0;

/// An angle typed in a plane nudge, degrees: a number from −360 to 360, with or without a
/// degree sign (spaces and the minus sign U+2212 as egui's own parser takes them); else
/// why not.
fn typed_angle(text: &str) -> Result<f64, String> {
    let t: String = text
        .chars()
        .filter(|c| !c.is_whitespace())
        .map(|c| if c == '−' { '-' } else { c })
        .collect();
    let t = t.strip_suffix('°').unwrap_or(&t);
    match t.parse::<f64>() {
        Ok(v) if v.is_finite() && v.abs() <= NUDGE_MAX_DEG => Ok(v),
        Ok(v) if v.is_finite() => Err(format!(
            "{} is outside −{NUDGE_MAX_DEG}° to {NUDGE_MAX_DEG}°; nothing turned.",
            text.trim()
        )),
        // NaN, inf, or not a number at all.
        _ => Err(format!(
            "\"{}\" is not an angle (degrees, −{NUDGE_MAX_DEG} to {NUDGE_MAX_DEG}); nothing turned.",
            text.trim()
        )),
    }
}

/// One plane's nudge: at rest it shows the orientation's angle in its plane (the turn
/// there since Home, so a 64° xw drag reads 64° in xw); dragged or typed, it turns the
/// object by each change, and it takes up the orientation's angle again when let go.
fn plane_nudge(
    ui: &mut egui::Ui,
    state: &mut ViewerState,
    edits: &mut EditBuffers,
    action: &mut Option<PanelAction>,
    (i, plane, rest): (usize, Plane, f64),
    step: f64,
) {
    let name = plane.name();
    let (back_key, on_key) = PLANE_KEYS[i];
    let mut stepped = 0.0;
    if ui
        .button("-")
        .on_hover_text(format!("Turn {step}° back in {name} ({back_key})"))
        .clicked()
    {
        stepped -= step;
    }
    let label = ui.label(name);
    let value = &mut edits.nudge_deg[i];
    if !edits.nudging[i] {
        *value = rest;
    }
    let before = *value;
    // What the parser made of the text this frame: `Some(None)` an angle, `Some(Some(why))`
    // refused (egui then keeps the value: without this the field took 1e308, clamped it to
    // 360 and turned the object a whole turn, saying nothing).
    let parsed = std::cell::Cell::new(None);
    let r = ui
        .add_sized(
            [64.0, ui.spacing().interact_size.y],
            egui::DragValue::new(value)
                .speed(NUDGE_DEG_PER_PX)
                .range(-NUDGE_MAX_DEG..=NUDGE_MAX_DEG)
                // Applied once the field is left (Enter), not at each key: typing 400
                // turned 4°, then 40°, before the 400 was refused.
                .update_while_editing(false)
                .custom_parser(|text| {
                    let got = typed_angle(text);
                    parsed.set(Some(got.as_ref().err().map(|why| format!("{name}: {why}"))));
                    got.ok()
                })
                .fixed_decimals(1)
                // No "-0.0°": an angle that rounds to zero reads 0.0 whatever its sign.
                .custom_formatter(|v, _| format!("{:.1}", if v.abs() < 0.05 { 0.0 } else { v }))
                .suffix("°"),
        )
        .labelled_by(label.id)
        .on_hover_text(format!(
            "Turn in the {name} plane: drag sideways ({NUDGE_DEG_PER_PX}° a pixel) or click \
             and type an angle; Shift drags slower. At rest it shows the orientation's angle in \
             {name}, the turn there since Home (a turn in other planes as well changes it too). \
             Keys {back_key} (−) and {on_key} (+)"
        ));
    let dragged_or_typed = *value - before;
    if let Some(refused) = parsed.take() {
        edits.nudge_refused[i] = refused;
    }
    if r.lost_focus()
        && let Some(why) = edits.nudge_refused[i].take()
    {
        *action = Some(PanelAction::Refused(why));
    }
    edits.nudging[i] = r.dragged() || r.has_focus();
    if ui
        .button("+")
        .on_hover_text(format!("Turn {step}° on in {name} ({on_key})"))
        .clicked()
    {
        stepped += step;
    }
    let turn = dragged_or_typed + stepped;
    // A drag or a typed angle is one undo step from its start (the history drops a repeat
    // of the same pose); a step button, or a value set by a screen reader, is one each.
    if r.drag_started() || r.gained_focus() || (turn != 0.0 && !r.dragged() && !r.has_focus()) {
        *action = Some(PanelAction::SliderEdit);
    }
    if turn != 0.0
        && let Ok(rot) = Rot4::from_plane_angle(plane, turn.to_radians())
    {
        state.turn(rot);
    }
}
