//! The mesh section's file details: a LIST's parts (shown or hidden, with their colours),
//! a FRAMES file's frame slider and playback, what the reader noticed, and the other
//! reading of a leading `4` when a file is ambiguous.

use crate::mesh::Reading;
use crate::state::MeshFileView;

/// Draws the details; returns true when the user asked for the other reading.
pub fn mesh_file_details(ui: &mut egui::Ui, view: &mut MeshFileView) -> bool {
    let mut switch = false;
    for n in &view.notes {
        ui.weak(n);
    }
    if let Some(r) = view.reading {
        ui.horizontal_wrapped(|ui| {
            let text = format!("Read as {}.", r.describe());
            if view.ambiguous {
                ui.colored_label(ui.visuals().warn_fg_color, text);
            } else {
                ui.weak(text);
            }
            if ui
                .small_button(format!(
                    "Read as {} instead",
                    match r.other() {
                        Reading::FourD => "4D",
                        Reading::Homogeneous3D => "homogeneous 3D",
                    }
                ))
                .clicked()
            {
                switch = true;
            }
        });
    }
    if !view.parts.is_empty() {
        ui.label(format!("{} parts:", view.parts.len()));
        egui::ScrollArea::vertical()
            .id_salt("parts")
            .max_height(140.0)
            .show(ui, |ui| {
                let mut solo = None;
                for (i, ((name, color), shown)) in
                    view.parts.iter().zip(view.visible.iter_mut()).enumerate()
                {
                    ui.horizontal(|ui| {
                        if let Some([r, g, b, _]) = color {
                            let (rect, _) = ui
                                .allocate_exact_size(egui::vec2(10.0, 10.0), egui::Sense::hover());
                            ui.painter().rect_filled(
                                rect,
                                2.0,
                                egui::Color32::from_rgb(
                                    (r * 255.0) as u8,
                                    (g * 255.0) as u8,
                                    (b * 255.0) as u8,
                                ),
                            );
                        }
                        ui.checkbox(shown, name);
                        if ui
                            .small_button("only")
                            .on_hover_text(format!("Show only {name}"))
                            .clicked()
                        {
                            solo = Some(i);
                        }
                    });
                }
                if let Some(i) = solo {
                    for (j, v) in view.visible.iter_mut().enumerate() {
                        *v = j == i;
                    }
                }
            });
        ui.horizontal(|ui| {
            if ui.small_button("Show all").clicked() {
                view.visible.iter_mut().for_each(|v| *v = true);
            }
            if ui.small_button("Hide all").clicked() {
                view.visible.iter_mut().for_each(|v| *v = false);
            }
        });
    }
    if view.frames > 1 {
        let last = (view.frames - 1) as f32;
        ui.horizontal(|ui| {
            let label = ui.label("frame");
            ui.add(egui::Slider::new(&mut view.frame, 0.0..=last).step_by(0.01))
                .labelled_by(label.id);
        });
        ui.horizontal(|ui| {
            let play = if view.frame_playing {
                "Pause frames"
            } else {
                "Play frames"
            };
            if ui.button(play).clicked() {
                view.frame_playing = !view.frame_playing;
            }
            ui.add(
                egui::DragValue::new(&mut view.frame_fps)
                    .range(0.1..=60.0)
                    .speed(0.1)
                    .suffix(" frames/s"),
            );
            ui.checkbox(&mut view.follow_timeline, "follow the timeline")
                .on_hover_text("Morph with the timeline's playhead at this many frames per second");
        });
        ui.weak(format!(
            "{} vertex keyframes (Meshview FRAMES), morphed linearly",
            view.frames
        ));
    }
    switch
}
