//! The side panel: mesh, projection, camera, style, plane sliders, auto-rotate, readout
//! and scene files.

use crate::app::ViewerState;
use crate::math::Plane;
use crate::mesh::BUILTIN_NAMES;
use crate::scene::{Palette, Scene};

/// Text being typed in the panel, kept between frames.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct EditBuffers {
    /// p as typed, "w x y z".
    pub p: String,
    /// q as typed.
    pub q: String,
    /// The name for a new bookmark.
    pub bookmark_name: String,
    /// The last typed-edit error.
    pub error: String,
    /// A mesh name, diagram, product or file path being typed.
    pub mesh: String,
}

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
    /// A plane slider started to move: one undo step.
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
}

/// Draws the panel's contents, editing `state`. `status` is shown at the bottom.
pub fn side_panel(
    ui: &mut egui::Ui,
    state: &mut ViewerState,
    edits: &mut EditBuffers,
    cell_types: &[String],
    status: &str,
    file: &mut super::MeshFileView,
) -> Option<PanelAction> {
    let mut action = None;
    egui::ScrollArea::vertical().show(ui, |ui| {
        ui.heading("Hyperarc");
        section(ui, "Mesh", |ui| {
            egui::ComboBox::from_label("mesh")
                .selected_text(state.scene.mesh.clone())
                .show_ui(ui, |ui| {
                    for name in BUILTIN_NAMES {
                        ui.selectable_value(&mut state.scene.mesh, (*name).to_owned(), *name);
                    }
                });
            ui.horizontal(|ui| {
                let l = ui.label("Diagram, product or file");
                ui.text_edit_singleline(&mut edits.mesh).labelled_by(l.id);
            });
            let text = edits.mesh.trim();
            if !text.is_empty() {
                // Live validation: names and diagrams are checked as they are typed; a file
                // is checked when it is opened.
                let is_file = text.contains('/')
                    || text.contains('\\')
                    || [".off", ".4off", ".mesh", ".4mesh", ".meshc", ".skel", ".list", ".lst", ".frm", ".dot", ".line", ".vect"]
                        .iter()
                        .any(|e| text.to_ascii_lowercase().ends_with(e));
                match crate::mesh::check_name(text) {
                    Ok(()) => {
                        ui.colored_label(egui::Color32::LIGHT_GREEN, "valid");
                    }
                    Err(_) if is_file => {
                        ui.small("a file: it is read when you press Show");
                    }
                    Err(e) => {
                        ui.colored_label(egui::Color32::LIGHT_RED, e.to_string());
                    }
                }
                if ui.button("Show").clicked() {
                    action = Some(PanelAction::LoadMesh);
                }
            }
            ui.horizontal(|ui| {
                if ui.button("Open file…").clicked() {
                    action = Some(PanelAction::Browse);
                }
                ui.small("or drop a mesh file (4OFF, OFF, MESH, SKEL, LIST, FRAMES…) or a scene on the window");
            });
            if !state.recent.is_empty() {
                ui.label("Recent:");
                for (i, p) in state.recent.iter().enumerate() {
                    let name = std::path::Path::new(p).file_name().map_or(p.clone(), |n| n.to_string_lossy().into_owned());
                    if ui.small_button(name).on_hover_text(p).clicked() {
                        action = Some(PanelAction::OpenRecent(i));
                    }
                }
            }
            if super::mesh_file_details(ui, file) {
                action = Some(PanelAction::SwitchReading);
            }
            ui.small("Diagrams: x4o3o3o (tesseract), o5o3o3x (600-cell), x5x3x3x … Products: duoprism:5,7, clifford-torus:32,32, hopf:grid,4, torus-knot:2,3. Files: 4OFF, nOFF, OFF, 4MESH and the MESH family, nSKEL, VECT, DOT, LINE, LIST, FRAMES.");
        });
        section(ui, "Rotation", |ui| {
            for (plane, angle) in Plane::ALL.iter().zip(state.plane_angles_deg.iter_mut()) {
                let r = ui.add(
                    egui::Slider::new(angle, -180.0..=180.0)
                        .suffix("°")
                        .text(plane.name()),
                );
                if r.drag_started() || r.gained_focus() || (r.changed() && !r.dragged()) {
                    action = Some(PanelAction::SliderEdit);
                }
            }
            ui.horizontal(|ui| {
                ui.checkbox(&mut state.auto_rotate.on, "Auto-rotate");
                ui.selectable_value(
                    &mut state.auto_rotate.mode,
                    crate::app::AutoMode::Planes,
                    "per plane",
                );
                ui.selectable_value(
                    &mut state.auto_rotate.mode,
                    crate::app::AutoMode::Invariant,
                    "own planes",
                );
            });
            ui.horizontal(|ui| {
                if ui.button("Zero sliders").clicked() {
                    action = Some(PanelAction::SliderEdit);
                    state.plane_angles_deg = [0.0; 6];
                }
            });
            ui.collapsing("Auto-rotate speeds (°/s)", |ui| {
                ui.add(
                    egui::Slider::new(
                        &mut state.auto_rotate.invariant_speed_deg_per_s,
                        -90.0..=90.0,
                    )
                    .text("own planes"),
                );
                for (plane, speed) in Plane::ALL
                    .iter()
                    .zip(state.auto_rotate.speeds_deg_per_s.iter_mut())
                {
                    ui.add(egui::Slider::new(speed, -90.0..=90.0).text(plane.name()));
                }
            });
        });
        section(ui, "Readout", |ui| {
            super::rotation_readout(ui, &state.orientation());
            ui.label("Type p and q (w x y z), normalised on Apply:");
            for (name, buf) in [("p", &mut edits.p), ("q", &mut edits.q)] {
                ui.horizontal(|ui| {
                    let l = ui.label(name);
                    ui.text_edit_singleline(buf).labelled_by(l.id);
                });
            }
            ui.horizontal(|ui| {
                if ui.button("Apply p, q").clicked() {
                    action = Some(PanelAction::ApplyPq);
                }
                if ui.button("Copy current").clicked() {
                    let r = state.orientation();
                    let f = |q: glam::DQuat| format!("{:.6} {:.6} {:.6} {:.6}", q.w, q.x, q.y, q.z);
                    edits.p = f(r.p());
                    edits.q = f(r.q());
                }
            });
            if !edits.error.is_empty() {
                ui.colored_label(egui::Color32::LIGHT_RED, &edits.error);
            }
        });
        section(ui, "Bookmarks", |ui| {
            ui.horizontal(|ui| {
                let l = ui.label("Name");
                ui.text_edit_singleline(&mut edits.bookmark_name)
                    .labelled_by(l.id);
                if ui.button("Add").clicked() {
                    action = Some(PanelAction::AddBookmark);
                }
            });
            for (i, b) in state.bookmarks.iter().enumerate() {
                ui.horizontal(|ui| {
                    if ui.button("Go").clicked() {
                        action = Some(PanelAction::GoBookmark(i));
                    }
                    if ui.button("Delete").clicked() {
                        action = Some(PanelAction::DeleteBookmark(i));
                    }
                    ui.label(&b.name);
                });
            }
        });
        section(ui, "Projection 4D to 3D", |ui| {
            projection_ui(ui, &mut state.scene)
        });
        section(ui, "Camera", |ui| {
            let cam = &mut state.scene.camera;
            ui.checkbox(&mut cam.orthographic, "Orthographic");
            ui.add(
                egui::Slider::new(&mut cam.fov_deg, 10.0..=90.0)
                    .text("field of view")
                    .suffix("°"),
            );
            ui.add(
                egui::Slider::new(&mut cam.distance, 0.5..=30.0)
                    .logarithmic(true)
                    .text("distance"),
            );
            ui.small("Right-drag orbits, the wheel zooms.");
        });
        section(ui, "Style", |ui| style_ui(ui, &mut state.scene, cell_types));
        section(ui, "Scene file", |ui| {
            ui.horizontal(|ui| {
                let label = ui.label("Path");
                ui.text_edit_singleline(&mut state.scene_path)
                    .labelled_by(label.id);
            });
            ui.horizontal(|ui| {
                if ui.button("Save").clicked() {
                    action = Some(PanelAction::SaveScene);
                }
                if ui.button("Open").clicked() {
                    action = Some(PanelAction::OpenScene);
                }
            });
        });
        ui.separator();
        if ui.button("Reset to defaults").clicked() {
            action = Some(PanelAction::Reset);
        }
        if !status.is_empty() {
            ui.label(status);
        }
    });
    action
}

fn section(ui: &mut egui::Ui, title: &str, body: impl FnOnce(&mut egui::Ui)) {
    egui::CollapsingHeader::new(title)
        .default_open(true)
        .show(ui, body);
}

fn projection_ui(ui: &mut egui::Ui, scene: &mut Scene) {
    let proj = &mut scene.projection;
    ui.add(egui::Slider::new(&mut proj.blend, 0.0..=2.0).text("ortho - persp - stereo"));
    ui.horizontal(|ui| {
        for (label, value) in [
            ("Orthographic", 0.0),
            ("Perspective", 1.0),
            ("Stereographic", 2.0),
        ] {
            if ui
                .selectable_label((proj.blend - value).abs() < 1e-6, label)
                .clicked()
            {
                proj.blend = value;
            }
        }
    });
    ui.add(
        egui::Slider::new(&mut proj.eye_distance, 1.1..=20.0)
            .logarithmic(true)
            .text("4D eye distance"),
    );
}

fn style_ui(ui: &mut egui::Ui, scene: &mut Scene, cell_types: &[String]) {
    let st = &mut scene.style;
    ui.horizontal(|ui| {
        ui.checkbox(&mut st.edges, "Edges");
        ui.add(egui::Slider::new(&mut st.edge_width, 0.5..=12.0).text("width px"));
    });
    ui.horizontal(|ui| {
        ui.checkbox(&mut st.vertices, "Vertices");
        ui.add(egui::Slider::new(&mut st.vertex_size, 1.0..=30.0).text("size px"));
    });
    ui.horizontal(|ui| {
        ui.checkbox(&mut st.faces, "Faces");
        ui.add(egui::Slider::new(&mut st.face_opacity, 0.0..=1.0).text("opacity"));
    });
    ui.checkbox(&mut st.color_by_w, "Colour by 4D depth (w)");
    if st.color_by_w {
        egui::ComboBox::from_label("palette")
            .selected_text(st.palette.name())
            .show_ui(ui, |ui| {
                for p in Palette::ALL {
                    ui.selectable_value(&mut st.palette, p, p.name());
                }
            });
        super::palette_legend(ui, st.palette);
    } else {
        ui.horizontal(|ui| {
            ui.color_edit_button_rgb(&mut st.edge_color);
            ui.label("edges");
            ui.color_edit_button_rgb(&mut st.face_color);
            ui.label("faces");
            ui.color_edit_button_rgb(&mut st.vertex_color);
            ui.label("vertices");
        });
    }
    ui.add(egui::Slider::new(&mut st.depth_cue, 0.0..=1.0).text("depth cue"));
    ui.collapsing("Cells", |ui| {
        let c = &mut st.cells;
        ui.add(egui::Slider::new(&mut c.shrink, 0.05..=1.0).text("shrink"));
        ui.checkbox(&mut c.cull_back, "Hide cells facing away from the 4D eye");
        ui.checkbox(&mut c.color_by_type, "Colour by cell type");
        for (t, name) in cell_types.iter().enumerate().take(32) {
            let mut shown = c.hidden_types & (1 << t) == 0;
            if ui.checkbox(&mut shown, format!("show {name}")).changed() {
                c.hidden_types ^= 1 << t;
            }
        }
        if cell_types.is_empty() {
            ui.small("This mesh has no cell types.");
        }
    });
    ui.horizontal(|ui| {
        ui.color_edit_button_rgb(&mut st.background);
        ui.label("background");
    });
}
