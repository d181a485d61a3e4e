//! The side panel's display choices: stereo pairs and the theme, and the line that says
//! which edges the projection draws.

/// The view as a stereo pair, and the eyes' angle.
pub(super) fn stereo_choice(ui: &mut egui::Ui, display: &mut crate::state::DisplaySettings) {
    use crate::scene::stereo::{EYE_ANGLE_DEG, StereoMode};
    ui.horizontal(|ui| {
        ui.label("Stereo:");
        for (m, tip) in [
            (StereoMode::Off, "One picture"),
            (
                StereoMode::Anaglyph,
                "Red for the left eye, cyan for the right: for red-cyan glasses",
            ),
            (
                StereoMode::SideBySide,
                "The left eye's picture on the left: look parallel, as into the distance",
            ),
            (
                StereoMode::CrossEye,
                "The right eye's picture on the left: cross your eyes until the two meet",
            ),
        ] {
            ui.selectable_value(&mut display.stereo, m, m.name())
                .on_hover_text(tip);
        }
    });
    if display.stereo != StereoMode::Off {
        ui.add(egui::Slider::new(&mut display.eye_angle_deg, EYE_ANGLE_DEG).text("eye angle °"))
            .on_hover_text("The angle between the two eyes at the object's centre: more is deeper");
    }
}

/// Buttons that save the projected model (tubes and spheres) as OBJ, STL or glTF; the
/// extension of the one pressed.
pub(super) fn model_buttons(ui: &mut egui::Ui) -> Option<crate::scene::model3::ModelFormat> {
    use crate::scene::model3::ModelFormat;
    let mut asked = None;
    ui.horizontal(|ui| {
        ui.label("Save the 3D model:");
        for (name, format, tip) in [
            (
                "OBJ",
                ModelFormat::Obj,
                "Wavefront OBJ with its MTL colours, for Blender and most 3D tools",
            ),
            (
                "STL",
                ModelFormat::Stl,
                "Binary STL for printing: every tube and sphere a closed shell",
            ),
            (
                "glTF",
                ModelFormat::Glb,
                "Binary glTF (.glb) with colours, for the web and Blender",
            ),
        ] {
            if ui
                .button(name)
                .on_hover_text(format!(
                    "{tip}; the projected model as the view shows it (edges as tubes, \
                     vertices as spheres), saved in the export folder"
                ))
                .clicked()
            {
                asked = Some(format);
            }
        }
    });
    asked
}

/// Light, dark, or the system's (the default): egui keeps the choice between runs.
pub(super) fn theme_choice(ui: &mut egui::Ui) {
    let mut pref = ui.ctx().options(|o| o.theme_preference);
    let before = pref;
    ui.horizontal(|ui| {
        ui.label("Theme:");
        for (p, name, tip) in [
            (
                egui::ThemePreference::System,
                "system",
                "Follow the desktop's light or dark setting",
            ),
            (
                egui::ThemePreference::Light,
                "light",
                "Dark text on light panels",
            ),
            (
                egui::ThemePreference::Dark,
                "dark",
                "Light text on dark panels",
            ),
        ] {
            ui.selectable_value(&mut pref, p, name).on_hover_text(tip);
        }
    });
    if pref != before {
        ui.ctx().set_theme(pref);
    }
}

/// Which edges the view draws, and why: curved arcs or straight chords.
pub(super) fn curve_note(
    projection: &crate::scene::Projection4,
    on_sphere: bool,
    style: &crate::scene::Style,
) -> String {
    let c = crate::scene::curve::curvature(projection);
    let by_cell = style.cells.active();
    if c <= 0.0 {
        "Edges: straight (this projection keeps lines straight)".into()
    } else if !style.curved {
        "Edges: straight chords (curved edges are off, under Style)".into()
    } else if !on_sphere {
        "Edges: straight chords (the mesh is not on a sphere: a surface or curve)".into()
    } else if by_cell {
        "Edges: straight chords (cells drawn one by one: shrink, culling or colour by cell)".into()
    } else {
        format!(
            "Edges: great-circle arcs, faces spherical ({:.0} % bent)",
            c * 100.0
        )
    }
}
