//! The side panel: mesh, rotation (`rotation_panel`), readout, bookmarks, the view
//! settings (`view_settings`) and scene files, one function a section.

use crate::math::Rot4;
use crate::scene::ViewSettings;
use crate::state::{EditBuffers, MeshFileView, ViewerState};

/// What the user asked for that the panel cannot do itself.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PanelAction {
    /// Show the mesh typed in the mesh field.
    LoadMesh,
    /// Read the open file with the other reading of a leading 4.
    SwitchReading,
    /// Open recent file i.
    OpenRecent(usize),
    /// Open the file browser.
    Browse,
    /// A plane nudge started to turn the object: one undo step.
    SliderEdit,
    /// Apply the typed p and q.
    ApplyPq,
    /// Save the current pose under the typed name.
    AddBookmark,
    /// Go to bookmark i.
    GoBookmark(usize),
    /// Delete bookmark i.
    DeleteBookmark(usize),
    /// Restore the default settings.
    Reset,
    /// Save the scene to the path in the field.
    SaveScene,
    /// Open the scene at the path in the field.
    OpenScene,
    /// Make and play the slice sweep across the object.
    Sweep,
    /// Switch the style preset (the current style is kept under the old one).
    Preset(crate::scene::StylePreset),
    /// Save the projected model as a 3D file with this extension (obj, stl, glb).
    SaveModel(crate::scene::model3::ModelFormat),
    /// Bring the next element of this kind to the 4D eye: "cell", "face", "edge" or
    /// "vertex" (Schlegel-like views, stepped through).
    ViewFrom(&'static str),
    /// Unfold the net flat (true) or fold it back (false), animated.
    NetUnfold(bool),
    /// Turn the net's root 3-space to face the 4D eye, so the flat net shows undistorted.
    NetLayFlat,
    /// Show every hidden cell and highlight none: one undo step.
    ClearMarks,
    /// Highlight the cells that overlap in the flat net: one undo step.
    HighlightOverlaps,
    /// A typed value was refused: what the status bar says (nothing changed).
    Refused(String),
}

/// What the panel shows of the open mesh.
#[derive(Clone, Copy, Debug)]
pub struct PanelMesh<'a> {
    /// The names of its cell types.
    pub cell_types: &'a [String],
    /// Its vertices lie on a sphere: stereographic draws its edges curved.
    pub on_sphere: bool,
    /// Its cells and its net's state.
    pub net: super::PanelNet<'a>,
}

/// Draws the panel's contents, editing `state` (what the app says is in the status bar).
pub fn side_panel(
    ui: &mut egui::Ui,
    state: &mut ViewerState,
    edits: &mut EditBuffers,
    mesh: PanelMesh<'_>,
    file: &mut MeshFileView,
    slice_counts: Option<(usize, usize, usize)>,
) -> Option<PanelAction> {
    let mut action = None;
    // A new run opens the panel at the top, wherever the last one left it.
    let mut scroll = egui::ScrollArea::vertical();
    if !std::mem::replace(&mut edits.panel_drawn, true) {
        scroll = scroll.vertical_scroll_offset(0.0);
    }
    scroll.show(ui, |ui| {
        ui.heading("Hyperarc");
        // In the order of use; only Mesh and Rotation start open (egui remembers the rest).
        section(ui, "Mesh", true, |ui| {
            super::mesh_section::mesh_section(ui, state, edits, file, &mut action);
        });
        section(ui, "Rotation", true, |ui| {
            super::rotation_panel::rotation_section(ui, state, edits, &mut action)
        });
        let ViewSettings {
            projection,
            camera: _,
            style,
            slice,
            // Drawn after the Readout, which reads the orientation.
            net: _,
            retina,
        } = &mut state.view;
        section(ui, "Projection 4D to 3D", false, |ui| {
            super::view_settings::projection_ui(ui, projection);
            ui.label(super::display_panel::curve_note(
                projection,
                mesh.on_sphere,
                style,
            ));
            if let Some(format) = super::display_panel::model_buttons(ui) {
                action = Some(PanelAction::SaveModel(format));
            }
        });
        let preset = state.preset;
        section(ui, "Style", false, |ui| {
            ui.horizontal(|ui| {
                for p in crate::scene::StylePreset::CHOICES {
                    if ui
                        .selectable_label(preset == p, p.name())
                        .on_hover_text(
                            "A preset to start from; your changes are kept under each preset",
                        )
                        .clicked()
                        && p != preset
                    {
                        action = Some(PanelAction::Preset(p));
                    }
                }
            });
            if super::view_settings::style_ui(ui, style, mesh.cell_types) {
                action = Some(PanelAction::ClearMarks);
            }
        });
        section(ui, "Slice", false, |ui| {
            if super::view_settings::slice_ui(ui, slice, slice_counts) {
                action = Some(PanelAction::Sweep);
            }
            if slice.mode == crate::scene::ViewMode::Retina {
                super::view_settings::retina_ui(ui, retina);
            }
        });
        section(ui, "Readout", false, |ui| {
            readout_section(ui, state.orientation(), edits, &mut action);
            let lighting = &state.view.style.lighting;
            if lighting.mode != crate::scene::LightingMode::None {
                ui.label(super::view_settings::lighting_direction_text(
                    &lighting.light,
                ));
            }
        });
        section(ui, "Net", false, |ui| {
            super::net_panel::net_ui(ui, &mut state.view.net, mesh.net, &mut action);
        });
        section(ui, "Equation", false, |ui| {
            if edits.equation.is_empty() {
                super::EQUATION_PRESETS[0].1.clone_into(&mut edits.equation);
            }
            super::equation_panel::equation_ui(
                ui,
                &mut edits.equation,
                &mut edits.mesh,
                edits.failed_source.as_ref(),
                &mut action,
            );
        });
        section(ui, "Bookmarks", false, |ui| {
            bookmarks_section(ui, state, edits, &mut action);
        });
        section(ui, "Camera", false, |ui| {
            super::view_settings::camera_ui(ui, &mut state.view.camera)
        });
        section(ui, "Display", false, |ui| {
            ui.checkbox(&mut state.display.preview, "Preview while moving")
                .on_hover_text(
                    "While the view moves and frames run over 1/24 s, draw it at a lower \
                     scale (the same look); full again when it stops",
                );
            ui.checkbox(
                &mut state.display.stats,
                super::with_shortcut("Stats in the status bar", &super::Action::Stats),
            )
            .on_hover_text("Frames per second, frame time and the graphics adapter");
            super::display_panel::stereo_choice(ui, &mut state.display);
            super::display_panel::theme_choice(ui);
        });
        // Only with hardware to set up: a space mouse daemon or a gamepad seen.
        if edits.devices_seen {
            section(ui, "Devices", true, |ui| {
                super::devices_panel::devices_ui(ui, &mut state.controls.device, edits);
            });
        }
        section(ui, "Scene file", false, |ui| {
            scene_file_section(ui, &mut state.scene_path, &mut action);
        });
        ui.separator();
        if ui
            .button("Reset to defaults")
            .on_hover_text(
                "Every setting back to a first start's, with the camera fitted: orientation, \
                 mesh, view, bookmarks and recent files (the animation and the file paths \
                 are kept)",
            )
            .clicked()
        {
            action = Some(PanelAction::Reset);
        }
    });
    action
}

pub(super) fn ok_color(ui: &egui::Ui) -> egui::Color32 {
    if ui.visuals().dark_mode {
        egui::Color32::LIGHT_GREEN
    } else {
        egui::Color32::DARK_GREEN
    }
}

fn section(ui: &mut egui::Ui, title: &str, open: bool, body: impl FnOnce(&mut egui::Ui)) {
    egui::CollapsingHeader::new(title)
        .default_open(open)
        .show(ui, body);
}

fn readout_section(
    ui: &mut egui::Ui,
    rot: Rot4,
    edits: &mut EditBuffers,
    action: &mut Option<PanelAction>,
) {
    super::rotation_readout(ui, &rot);
    ui.label("Type p and q (w x y z), normalised on Apply:");
    for (name, buf, side) in [("p", &mut edits.p, "left"), ("q", &mut edits.q, "right")] {
        ui.horizontal(|ui| {
            let l = ui.label(name);
            ui.text_edit_singleline(buf)
                .labelled_by(l.id)
                .on_hover_text(format!(
                    "The {side} quaternion as four numbers w x y z, e.g. 0.966 0 0 0.259"
                ));
        });
    }
    ui.horizontal(|ui| {
        if ui
            .button("Apply p, q")
            .on_hover_text("Turn the object to the typed (p, q), normalised; one undo step")
            .clicked()
        {
            *action = Some(PanelAction::ApplyPq);
        }
        if ui
            .button("Copy current")
            .on_hover_text("Fill the p and q fields with the orientation shown now")
            .clicked()
        {
            let f = |q: glam::DQuat| format!("{:.6} {:.6} {:.6} {:.6}", q.w, q.x, q.y, q.z);
            edits.p = f(rot.p());
            edits.q = f(rot.q());
        }
    });
    if !edits.error.is_empty() {
        ui.colored_label(ui.visuals().error_fg_color, &edits.error);
    }
}

fn bookmarks_section(
    ui: &mut egui::Ui,
    state: &ViewerState,
    edits: &mut EditBuffers,
    action: &mut Option<PanelAction>,
) {
    ui.horizontal(|ui| {
        let l = ui.label("Name");
        ui.text_edit_singleline(&mut edits.bookmark_name)
            .labelled_by(l.id)
            .on_hover_text("A name for the orientation to keep");
        if ui
            .button("Add")
            .on_hover_text("Keep the current orientation under the typed name")
            .clicked()
        {
            *action = Some(PanelAction::AddBookmark);
        }
    });
    for (i, b) in state.bookmarks.iter().enumerate() {
        ui.horizontal(|ui| {
            if ui
                .button("Go")
                .on_hover_text("Turn back to this orientation (one undo step)")
                .clicked()
            {
                *action = Some(PanelAction::GoBookmark(i));
            }
            if ui
                .button("Delete")
                .on_hover_text("Forget this bookmark")
                .clicked()
            {
                *action = Some(PanelAction::DeleteBookmark(i));
            }
            ui.label(&b.name);
        });
    }
}

fn scene_file_section(ui: &mut egui::Ui, path: &mut String, action: &mut Option<PanelAction>) {
    ui.horizontal(|ui| {
        let label = ui.label("Path");
        ui.text_edit_singleline(path)
            .labelled_by(label.id)
            .on_hover_text("The scene file (JSON: mesh, orientation, projection, camera, style)");
    });
    ui.horizontal(|ui| {
        if ui
            .button("Save")
            .on_hover_text(super::with_shortcut(
                "Write the scene to the path, atomically",
                &super::Action::SaveScene,
            ))
            .clicked()
        {
            *action = Some(PanelAction::SaveScene);
        }
        if ui
            .button("Open")
            .on_hover_text("Read the scene at the path; a bad file changes nothing")
            .clicked()
        {
            *action = Some(PanelAction::OpenScene);
        }
    });
}
