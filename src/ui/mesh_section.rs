//! The side panel's Mesh section: the box of built-in forms, the typed mesh (a name,
//! diagram, product or path) with its live check, the library, the file browser's button,
//! and what the open file holds.

use super::PanelAction;
use super::side_panel::ok_color;
use crate::state::{EditBuffers, MeshFileView, ViewerState};

/// The typed mesh: Enter or Show opens it; Show is enabled only on a valid name or a path,
/// and the line under the field is always there, so nothing moves while typing.
fn mesh_field(
    ui: &mut egui::Ui,
    text: &mut String,
    open: &str,
    failed: Option<&(String, String)>,
    action: &mut Option<PanelAction>,
) {
    let (mut enter, mut show) = (false, false);
    let trimmed = text.trim().to_owned();
    // Live validation: names and diagrams are checked as they are typed; a file is
    // checked when it is opened.
    let verdict = if trimmed.is_empty() {
        Err("type a name, diagram, product or file path".to_owned())
    } else if trimmed == open {
        Ok("open now")
    } else {
        match crate::mesh::check_name(&trimmed) {
            Ok(()) => Ok("valid"),
            Err(_) if crate::mesh::looks_like_file(&trimmed) => {
                Ok("a file: it is read when you press Enter or Show")
            }
            Err(e) => Err(e.to_string()),
        }
    };
    // On a narrow panel (a small window's) the field goes under its label.
    let row = |ui: &mut egui::Ui, add: &mut dyn FnMut(&mut egui::Ui)| {
        if ui.available_width() < 300.0 {
            ui.horizontal_wrapped(|ui| add(ui));
        } else {
            ui.horizontal(|ui| add(ui));
        }
    };
    row(ui, &mut |ui: &mut egui::Ui| {
        let l = ui.label("Diagram, product or file");
        let r = ui
            .add(egui::TextEdit::singleline(text).desired_width(120.0))
            .labelled_by(l.id)
            .on_hover_text(
                "A built-in name (120-cell), a Coxeter–Dynkin diagram (x4o3o3o), a product \
                 (duoprism:5,7) or a file path; Enter shows it",
            );
        enter = r.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
        show = ui
            .add_enabled(verdict.is_ok(), egui::Button::new("Show"))
            .on_hover_text("Show the typed mesh (Enter)")
            .on_disabled_hover_text("Type a valid name, diagram, product or a file path")
            .clicked();
    });
    // It reads, but this very text failed when shown: why, not "valid" (Show stays, to
    // try again once a file is mended).
    let build_failed = failed.filter(|(t, _)| *t == trimmed).map(|(_, why)| why);
    match (&verdict, build_failed) {
        (Ok(_), Some(why)) if trimmed != open => ui.colored_label(ui.visuals().error_fg_color, why),
        // Green that reads on either theme.
        (Ok(note), _) => ui.colored_label(ok_color(ui), *note),
        (Err(e), _) if trimmed.is_empty() => ui.weak(e),
        (Err(e), _) => ui.colored_label(ui.visuals().error_fg_color, e),
    };
    if verdict.is_ok() && (enter || show) {
        *action = Some(PanelAction::LoadMesh);
    }
}

/// The mesh box's width, points.
const MESH_BOX_WIDTH: f32 = 180.0;

pub(super) fn mesh_section(
    ui: &mut egui::Ui,
    state: &mut ViewerState,
    edits: &mut EditBuffers,
    file: &mut MeshFileView,
    action: &mut Option<PanelAction>,
) {
    // One line, cut with an ellipsis at a fixed width: a typed equation's whole formula
    // squeezed the label into a column of letters and widened the panel.
    ui.horizontal(|ui| {
        let combo = ui.scope(|ui| {
            ui.set_max_width(MESH_BOX_WIDTH);
            egui::ComboBox::from_id_salt("mesh box")
                .selected_text(state.mesh.to_string())
                .width(MESH_BOX_WIDTH)
                .truncate()
                .show_ui(ui, |ui| {
                    for name in crate::mesh::builtin_names() {
                        let source = crate::scene::MeshSource::Builtin(name.to_owned());
                        ui.selectable_value(&mut state.mesh, source, name);
                    }
                })
                .response
        });
        let label = ui.label("mesh");
        combo
            .inner
            .labelled_by(label.id)
            .on_hover_text("The built-in polytopes and shapes; or type any diagram below");
    });
    mesh_field(
        ui,
        &mut edits.mesh,
        &state.mesh.to_string(),
        edits.failed_source.as_ref(),
        action,
    );
    if let Some(name) = super::library::library_ui(ui, &mut edits.library, &mut edits.library_shown)
    {
        edits.mesh = name;
        *action = Some(PanelAction::LoadMesh);
    }
    if ui
        .button("Open file…")
        .on_hover_text(super::with_shortcut(
            "Browse for a mesh, scene or animation file",
            &super::Action::OpenFile,
        ))
        .clicked()
    {
        *action = Some(PanelAction::Browse);
    }
    // On its own line, so it wraps to the panel instead of widening it.
    ui.weak("or drop a mesh file (4OFF, OFF, MESH, SKEL, LIST, FRAMES…) or a scene on the window");
    if !state.recent.is_empty() {
        ui.label("Recent:");
        for (i, p) in state.recent.iter().enumerate() {
            let name = p.file_name().map_or_else(
                || p.display().to_string(),
                |n| n.to_string_lossy().into_owned(),
            );
            if ui
                .small_button(name)
                .on_hover_text(p.display().to_string())
                .clicked()
            {
                *action = Some(PanelAction::OpenRecent(i));
            }
        }
    }
    if super::mesh_file_details(ui, file) {
        *action = Some(PanelAction::SwitchReading);
    }
    ui.weak(
        "Diagrams: x4o3o3o (tesseract), o5o3o3x (600-cell), x5x3x3x, x3o3o *b3o, star marks \
         as in x5/2o5o3o, Schläfli symbols as in {5/2,5,3} … Products: duoprism:5,7, \
         clifford-torus:32,32, hopf:grid,4, torus-knot:2,3. Files: 4OFF, nOFF, OFF, 4MESH and \
         the MESH family, nSKEL, VECT, DOT, LINE, LIST, FRAMES.",
    );
}
