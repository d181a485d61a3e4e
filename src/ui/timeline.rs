//! The timeline panel: transport buttons, the time ruler with key markers and playhead,
//! the α/β plot, and the selected key's editor. It returns what the user asked for; the
//! app carries it out (with undo).

use crate::anim::{Animation, Interpolation, Keyframe};
use crate::state::{PlayMode, TimelineView};

/// What the user asked the timeline for.
#[derive(Clone, Debug, PartialEq)]
pub enum TimelineAction {
    /// Play or pause.
    TogglePlay,
    /// Jump to the previous key.
    PrevKey,
    /// Jump to the next key.
    NextKey,
    /// Put the playhead here (seconds).
    Scrub(f64),
    /// Add a key at the playhead from the view.
    AddKey,
    /// Replace the selected keys with the view.
    Replace,
    /// Delete the selected keys.
    Delete,
    /// Copy the selected keys.
    Copy,
    /// Paste at the playhead.
    Paste,
    /// Select a key; `true` adds to (toggles in) the selection.
    Select(usize, bool),
    /// Drag key `0` to time `1`.
    Retime(usize, f64),
    /// The retime drag ended.
    RetimeEnd,
    /// The animation's method.
    SetInterpolation(Interpolation),
    /// Key `index` edited; `coalesce` continues the previous edit's undo step (a drag).
    EditKey {
        /// Which key.
        index: usize,
        /// Its new value.
        key: Keyframe,
        /// Part of the same drag as the last edit.
        coalesce: bool,
    },
    /// Put back the animation an autosave recovery replaced.
    DiscardRecovered,
    /// Start a new, empty animation.
    New,
    /// Open the file in the path field.
    Open,
    /// Save to the path field.
    Save,
    /// Open the export dialog.
    Export,
}

/// The timeline panel. `plot` holds (time, α, β) samples in degrees; `path` is the
/// animation file field.
pub fn timeline_panel(
    ui: &mut egui::Ui,
    timeline: &mut TimelineView,
    anim: &Animation,
    plot: &[[f64; 3]],
    path: &mut String,
) -> Vec<TimelineAction> {
    let mut out = Vec::new();
    let selected = timeline.selected.clone();
    ui.horizontal_wrapped(|ui| {
        if ui
            .button("|< Prev key")
            .on_hover_text("Previous key (,)")
            .clicked()
        {
            out.push(TimelineAction::PrevKey);
        }
        let play = if timeline.playing { "Pause" } else { "Play" };
        // One width for both labels, so the buttons after it do not shift.
        let play_button = egui::Button::new(play).min_size(egui::vec2(56.0, 0.0));
        if ui
            .add(play_button)
            .on_hover_text("Play or pause (P)")
            .clicked()
        {
            out.push(TimelineAction::TogglePlay);
        }
        if ui
            .button("Next key >|")
            .on_hover_text("Next key (.)")
            .clicked()
        {
            out.push(TimelineAction::NextKey);
        }
        egui::ComboBox::from_label("at end")
            .selected_text(timeline.mode.name())
            .show_ui(ui, |ui| {
                for m in PlayMode::ALL {
                    ui.selectable_value(&mut timeline.mode, m, m.name());
                }
            })
            .response
            .on_hover_text("What playback does at the last key: stop, loop or go back and forth");
        ui.add(
            egui::DragValue::new(&mut timeline.speed)
                .range(0.05..=8.0)
                .speed(0.01)
                .prefix("speed ×"),
        )
        .on_hover_text("Playback speed, 0.05 to 8 times real time (drag or click and type)");
        playhead_label(ui, timeline.playhead, anim);
        ui.separator();
        if ui
            .button(super::with_shortcut(
                "Add key",
                &super::Action::Timeline(TimelineAction::AddKey),
            ))
            .on_hover_text("A key of the current view at the playhead")
            .clicked()
        {
            out.push(TimelineAction::AddKey);
        }
        ui.toggle_value(&mut timeline.recording, "Record")
            .on_hover_text(
                "While on, each turn to the 4D eye (Ctrl+click, View from, a card's button) adds \
             a key of where it arrives",
            );
        let some = !selected.is_empty();
        for (label, action, tip) in [
            (
                "Replace",
                TimelineAction::Replace,
                "The selected keys take the current view",
            ),
            ("Delete", TimelineAction::Delete, "Delete the selected keys"),
            ("Copy", TimelineAction::Copy, "Copy the selected keys"),
        ] {
            // The key, if one is bound, from the one bindings table.
            let tip = super::with_shortcut(tip, &super::Action::Timeline(action.clone()));
            if ui
                .add_enabled(some, egui::Button::new(label))
                .on_hover_text(&tip)
                .on_disabled_hover_text(format!("{tip}: select a key first"))
                .clicked()
            {
                out.push(action);
            }
        }
        let paste = ui.add_enabled(timeline.can_paste, egui::Button::new("Paste"));
        let tip = super::with_shortcut(
            "Paste the copied keys at the playhead",
            &super::Action::Timeline(TimelineAction::Paste),
        );
        if paste
            .on_hover_text(&tip)
            .on_disabled_hover_text(format!("{tip}. Nothing copied yet: select keys and Copy."))
            .clicked()
        {
            out.push(TimelineAction::Paste);
        }
        ui.separator();
        let mut method = anim.interpolation;
        egui::ComboBox::from_label("interpolation")
            .selected_text(method.name())
            .show_ui(ui, |ui| {
                for m in Interpolation::ALL {
                    ui.selectable_value(&mut method, m, m.name());
                }
            })
            .response
            .on_hover_text(
                "How the orientation goes from key to key: slerp (constant speed, a corner at \
                 each key) or a smooth quaternion spline (squad, Catmull-Rom, B-spline, \
                 Bézier); p and q move together with one joint sign",
            );
        if method != anim.interpolation {
            out.push(TimelineAction::SetInterpolation(method));
        }
        if !anim.interpolation.interpolates() {
            ui.label(
                egui::RichText::new(
                    "B-spline: smooth (C²) but passes near the inner keys, not through them",
                )
                .weak(),
            );
        }
        ui.checkbox(&mut timeline.ghosts, "Ghosts")
            .on_hover_text("Draw the keys before and after the playhead faintly");
    });
    super::timeline_axes::ruler(ui, timeline, anim, &selected, &mut out);
    super::timeline_axes::angle_plot(ui, plot, anim, timeline.playhead);
    ui.horizontal_wrapped(|ui| {
        if selected.len() == 1
            && let Some(&i) = selected.first()
            && let Some(k) = anim.keyframes.get(i)
        {
            key_editor(ui, i, k, anim.interpolation, &mut out);
        } else if selected.len() > 1 {
            ui.label(format!("{} keys selected", selected.len()));
        } else {
            ui.label(
                egui::RichText::new(
                    "Turn the object, then Add key (K). Click a marker to select it \
                     (Shift or Ctrl: several), drag it to retime, drag the ruler to scrub \
                     (to 0.05 s; Alt: any time).",
                )
                .weak(),
            );
        }
        ui.separator();
        let label = ui.label("animation file");
        ui.add(egui::TextEdit::singleline(path).desired_width(180.0))
            .labelled_by(label.id)
            .on_hover_text("The animation file that Open and Save use (JSON)");
        for (label, action, tip) in [
            (
                "New animation",
                TimelineAction::New,
                "Start an empty animation (undoable)",
            ),
            (
                "Open animation",
                TimelineAction::Open,
                "Read the animation file named on the left; a bad file changes nothing",
            ),
            (
                "Save animation",
                TimelineAction::Save,
                "Write the keys to the animation file named on the left, atomically",
            ),
            (
                "Export…",
                TimelineAction::Export,
                "Render the animation to a GIF, PNG frames or an MP4",
            ),
        ] {
            if ui.button(label).on_hover_text(tip).clicked() {
                out.push(action);
            }
        }
    });
    // The status bar says every result; the line here only while it offers a way back (a
    // recovered autosave, a sweep's replaced keys), which needs its words beside it.
    // Shown always, it repeated the status bar, stayed after later errors, and moved the
    // timeline up and down as it came and went.
    // Its words are the way back's own, not the last message (a later one would stand
    // beside a button it is not about).
    if timeline.can_discard_recovered {
        ui.horizontal(|ui| {
            let (said, label, tip) = if timeline.replaced_by_sweep {
                (
                    "The sweep replaced your keys.",
                    "Put back the animation the sweep replaced",
                    "The keys you had before the sweep",
                )
            } else {
                (
                    "The autosave was recovered over the animation saved with the settings.",
                    "Discard the recovered animation",
                    "Put back the animation saved with the settings",
                )
            };
            ui.label(egui::RichText::new(said).color(ui.visuals().warn_fg_color));
            if ui.button(label).on_hover_text(tip).clicked() {
                out.push(TimelineAction::DiscardRecovered);
            }
        });
    }
    out
}

fn key_editor(
    ui: &mut egui::Ui,
    index: usize,
    key: &Keyframe,
    global: Interpolation,
    out: &mut Vec<TimelineAction>,
) {
    let mut k = key.clone();
    let mut coalesce = false;
    let mut changed = false;
    ui.label(format!("key {}:", index + 1));
    let mut label = k.label.clone().unwrap_or_default();
    let r = ui.add(
        egui::TextEdit::singleline(&mut label)
            .hint_text("label")
            .desired_width(90.0),
    );
    if r.changed() {
        k.label = (!label.is_empty()).then_some(label);
        changed = true;
        coalesce = true;
    }
    let mut drag =
        |ui: &mut egui::Ui, v: &mut f64, range: std::ops::RangeInclusive<f64>, name: &str, tip| {
            let r = ui
                .add(
                    egui::DragValue::new(v)
                        .range(range)
                        .speed(0.01)
                        .max_decimals(2)
                        .prefix(name),
                )
                .on_hover_text(tip);
            if r.changed() {
                changed = true;
                coalesce |= r.dragged() && !r.drag_started();
            }
        };
    drag(
        ui,
        &mut k.time,
        0.0..=86_400.0,
        "time ",
        "When the key is reached, seconds",
    );
    drag(
        ui,
        &mut k.hold,
        0.0..=3600.0,
        "hold ",
        "Seconds the view rests at the key",
    );
    let ease = "0: constant speed through the key; 1: slow to a stop there";
    drag(ui, &mut k.ease_in, 0.0..=1.0, "ease in ", ease);
    drag(ui, &mut k.ease_out, 0.0..=1.0, "ease out ", ease);
    let current = k.interpolation;
    egui::ComboBox::from_label("next segment")
        .selected_text(match current {
            Some(m) => m.name().to_owned(),
            None => format!("default ({})", global.name()),
        })
        .show_ui(ui, |ui| {
            ui.selectable_value(&mut k.interpolation, None, "default");
            for m in Interpolation::ALL {
                ui.selectable_value(&mut k.interpolation, Some(m), m.name());
            }
        });
    if k.interpolation != current {
        changed = true;
    }
    if changed {
        out.push(TimelineAction::EditKey {
            index,
            key: k,
            coalesce,
        });
    }
}

/// "1.50 s / 4.00 s"; past the last key (where K puts the next one) it says so, rather
/// than a playhead beyond the length. It has a fixed width, so that the buttons after it
/// stay where they are as it changes.
fn playhead_label(ui: &mut egui::Ui, playhead: f64, anim: &Animation) {
    // Room for "10.00 s, after the last key (9.00 s)".
    const WIDTH: f32 = 270.0;
    let end = anim.end();
    let past = !anim.keyframes.is_empty() && playhead > end + 1e-9;
    let text = if past {
        format!("{playhead:.2} s, after the last key ({end:.2} s)")
    } else {
        format!("{playhead:.2} s / {end:.2} s")
    };
    let size = egui::vec2(WIDTH, ui.spacing().interact_size.y);
    ui.allocate_ui_with_layout(
        size,
        egui::Layout::left_to_right(egui::Align::Center),
        |ui| {
            ui.set_min_width(WIDTH);
            let label = ui.add(egui::Label::new(text).truncate());
            if past {
                label.on_hover_text(
                    "K adds the next key here; the comma key goes back to the last key",
                );
            }
        },
    );
}
