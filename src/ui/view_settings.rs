//! The view settings' widgets: the 4D projection, the 3D camera, the style and the cells.
//! Each function destructures its struct, so a new setting does not compile until it has
//! a widget (or is named here as having none, with the reason).

use crate::scene::{
    Camera3, CellStyle, Lighting, LightingMode, Palette, Projection4, SliceColor, SliceSettings,
    Style, ViewMode,
};

/// The projection blend, its named points, and the 4D eye's distance.
pub fn projection_ui(ui: &mut egui::Ui, projection: &mut Projection4) {
    let Projection4 {
        blend,
        eye_distance,
    } = projection;
    ui.add(egui::Slider::new(blend, 0.0..=2.0).text("ortho - persp - stereo"))
        .on_hover_text(
            "0: orthographic (drop w), 1: perspective from the 4D eye, 2: stereographic \
             from the pole; values between blend the two",
        );
    ui.horizontal(|ui| {
        for (label, value, tip) in [
            (
                "Orthographic",
                0.0,
                "Drop w: parallel projection along the w axis",
            ),
            (
                "Perspective",
                1.0,
                "Central projection from the 4D eye on the w axis: far in w is smaller",
            ),
            (
                "Stereographic",
                2.0,
                "From the pole of the sphere through the vertices: angles are kept",
            ),
        ] {
            if ui
                .selectable_label((*blend - value).abs() < 1e-6, label)
                .on_hover_text(tip)
                .clicked()
            {
                *blend = value;
            }
        }
    });
    // Orthographic looks from infinitely far, stereographic from the pole: the distance
    // shapes only perspective and the blends on either side of it.
    // Within the named points' own tolerance, as their labels show it.
    let has_eye = *blend > 1e-6 && *blend < 2.0 - 1e-6;
    ui.add_enabled(
        has_eye,
        egui::Slider::new(eye_distance, 1.1..=20.0)
            .logarithmic(true)
            .text("4D eye distance"),
    )
    .on_hover_text("How far the 4D eye is on the w axis, in circumradii: nearer is stronger")
    .on_disabled_hover_text(
        "No eye distance here: orthographic looks from infinitely far along w, \
         stereographic from the pole of the sphere. It shapes perspective and the blends \
         between.",
    );
}

/// The 3D camera. Yaw and pitch have no widget: right-drag sets them.
pub fn camera_ui(ui: &mut egui::Ui, camera: &mut Camera3) {
    let Camera3 {
        yaw_deg: _,
        pitch_deg: _,
        distance,
        fov_deg,
        orthographic,
    } = camera;
    ui.checkbox(orthographic, "Orthographic")
        .on_hover_text("A parallel 3D camera: no 3D perspective (the 4D projection is above)");
    ui.add(
        egui::Slider::new(fov_deg, 10.0..=90.0)
            .text("field of view")
            .suffix("°"),
    )
    .on_hover_text("The 3D camera's vertical angle of view");
    ui.add(
        egui::Slider::new(distance, 0.5..=30.0)
            .logarithmic(true)
            .text("distance"),
    )
    .on_hover_text("The 3D camera's distance from the object (the mouse wheel)");
    ui.weak("Right-drag orbits, the wheel zooms.");
}

/// The drawing style. MSAA has no widget here: it is the window's (the headless renders'
/// `--no-msaa`).
///
/// Returns true when Clear marks was clicked: the app clears them, as one undo step.
#[must_use]
pub fn style_ui(ui: &mut egui::Ui, style: &mut Style, cell_types: &[String]) -> bool {
    let mut clear_marks = false;
    let Style {
        background,
        edges,
        edge_width,
        vertices,
        vertex_size,
        faces,
        face_opacity,
        color_by_w,
        palette,
        depth_cue,
        edge_color,
        face_color,
        vertex_color,
        msaa: _,
        cells,
        marks,
        lighting,
        w_range,
        color_by_hopf,
        color_by_orbit,
        solid,
        curved,
    } = style;
    if marks.any() {
        ui.horizontal(|ui| {
            let hidden = marks.hidden.len();
            // Short, so that the panel does not widen when it appears.
            ui.label(format!(
                "{hidden} {} hidden, {} highlighted",
                if hidden == 1 { "cell" } else { "cells" },
                marks.highlighted.len()
            ))
            .on_hover_text(
                "Cells hidden and highlighted by hand: click a cell, then its card's buttons",
            );
            if ui
                .button("Clear marks")
                .on_hover_text("Show every hidden cell and highlight none")
                .clicked()
            {
                clear_marks = true;
            }
        });
    }
    ui.horizontal(|ui| {
        ui.checkbox(edges, "Edges").on_hover_text("Draw the edges");
        ui.add(egui::Slider::new(edge_width, 0.5..=12.0).text("width px"))
            .on_hover_text("Edge width on screen, in pixels");
    });
    ui.horizontal(|ui| {
        ui.checkbox(vertices, "Vertices")
            .on_hover_text("Draw the vertices as dots");
        ui.add(egui::Slider::new(vertex_size, 1.0..=30.0).text("size px"))
            .on_hover_text("Dot diameter on screen, in pixels");
    });
    // Solid cells are each drawn as a flat 3D solid, so nothing of them can bend: the box
    // says so where the user looks, greyed with the reason, beside the one-click way out.
    let curve_tip = "Draw each edge as the image of its great-circle arc, and faces as spherical \
                     patches, for meshes on a sphere; off, straight chords between the vertices";
    ui.horizontal_wrapped(|ui| {
        ui.add_enabled(
            !*solid,
            egui::Checkbox::new(curved, "Curved edges in stereographic"),
        )
        .on_hover_text(curve_tip)
        .on_disabled_hover_text(
            "Not with solid cells: each cell is drawn as its own flat 3D solid, so its edges \
             stay straight. Turn Solid cells off to draw curved edges and faces",
        );
        if *solid
            && ui
                .small_button("Curve instead of solid")
                .on_hover_text("Turn Solid cells off and Curved edges on")
                .clicked()
        {
            (*solid, *curved) = (false, true);
        }
    });
    ui.checkbox(solid, "Solid cells").on_hover_text(
        "Cells opaque with a depth test: with shrink and back-cell culling, the solid view",
    );
    ui.horizontal(|ui| {
        ui.checkbox(faces, "Faces")
            .on_hover_text("Draw the 2D faces");
        ui.add(egui::Slider::new(face_opacity, 0.0..=1.0).text("opacity"))
            .on_hover_text("How opaque the faces are: 0 is invisible, 1 hides what is behind");
    });
    if ui
        .checkbox(color_by_w, "Colour by 4D depth (w)")
        .on_hover_text("Colour each point by its w after the turn, with the palette below")
        .changed()
        && *color_by_w
    {
        *color_by_orbit = false;
    }
    if *color_by_w {
        egui::ComboBox::from_label("palette")
            .selected_text(palette.name())
            .show_ui(ui, |ui| {
                for p in Palette::ALL {
                    ui.selectable_value(palette, p, p.name());
                }
            })
            .response
            .on_hover_text("The colours from w = -1 to w = +1 (the legend below)");
        super::palette_legend(ui, *palette);
    } else {
        ui.horizontal(|ui| {
            color_button(ui, edge_color).on_hover_text("The edges' colour");
            ui.label("edges");
            color_button(ui, face_color).on_hover_text("The faces' colour");
            ui.label("faces");
            color_button(ui, vertex_color).on_hover_text("The vertices' colour");
            ui.label("vertices");
        });
    }
    ui.add(egui::Slider::new(depth_cue, 0.0..=1.0).text("depth cue"))
        .on_hover_text("Fade what is far in 4D (large w distance from the eye): 0 is off");
    ui.checkbox(color_by_hopf, "Colour by Hopf fibre")
        .on_hover_text("Each point by where the Hopf map sends it on S²: every fibre one colour");
    if ui
        .checkbox(color_by_orbit, "Colour by orbit")
        .on_hover_text(
            "Faces, edges and vertices by their orbit under the symmetry group (polytopes \
             built from a diagram), else faces by their kind of polygon; cells of a single \
             type so that no two neighbours share a colour",
        )
        .changed()
        && *color_by_orbit
    {
        // The other colourings paint over the orbits' colours.
        *color_by_w = false;
        *color_by_hopf = false;
        cells.color_by_type = false;
        cells.color_by_normal = false;
    }
    depth_window_ui(ui, w_range);
    ui.collapsing("Cells", |ui| cells_ui(ui, cells, cell_types));
    ui.collapsing("Lighting", |ui| lighting_ui(ui, lighting));
    ui.horizontal(|ui| {
        color_button(ui, background).on_hover_text("The view's background colour");
        ui.label("background");
    });
    clear_marks
}

/// Cell shrink, culling, colouring by type, and a checkbox per cell type.
fn cells_ui(ui: &mut egui::Ui, cells: &mut CellStyle, cell_types: &[String]) {
    let CellStyle {
        shrink,
        cull_back,
        color_by_type,
        hidden_types,
        cull_threshold,
        color_by_normal,
    } = cells;
    ui.add(egui::Slider::new(shrink, 0.05..=1.0).text("shrink"))
        .on_hover_text("Shrink each cell toward its centre, so the cells come apart: 1 is off");
    ui.checkbox(cull_back, "Hide cells facing away from the 4D eye")
        .on_hover_text("4D back-face culling: the far half of the boundary is not drawn");
    ui.add_enabled(
        *cull_back,
        egui::Slider::new(cull_threshold, -1.0..=1.0).text("culling threshold"),
    )
    .on_hover_text(
        "Keep only cells whose normal makes more than this cosine with the direction to the \
         4D eye: raise it to see only the cells facing you most",
    )
    .on_disabled_hover_text("Turn on hiding the cells facing away to set its threshold");
    ui.checkbox(color_by_type, "Colour by cell type")
        .on_hover_text("One colour for each kind of cell (the list below)");
    ui.checkbox(color_by_normal, "Colour by 4D normal")
        .on_hover_text("Each cell by the direction it faces in 4D");
    for (t, name) in cell_types.iter().enumerate().take(32) {
        let mut shown = *hidden_types & (1 << t) == 0;
        if ui
            .checkbox(&mut shown, format!("show {name}"))
            .on_hover_text(format!("Draw the {name} cells"))
            .changed()
        {
            *hidden_types ^= 1 << t;
        }
    }
    if cell_types.is_empty() {
        ui.weak("This mesh has no cell types.");
    }
}

/// The slice: the view mode, the offset h (also [ and ] keys), face colouring, the trace,
/// the section's counts (`None` while they are being worked out), and the sweep button.
/// Returns true when the user asked for a sweep.
pub fn slice_ui(
    ui: &mut egui::Ui,
    slice: &mut SliceSettings,
    counts: Option<(usize, usize, usize)>,
) -> bool {
    let SliceSettings {
        mode,
        offset,
        color,
        trace,
    } = slice;
    ui.horizontal(|ui| {
        for m in ViewMode::ALL {
            ui.selectable_value(mode, m, m.name())
                .on_hover_text(mode_tip(m));
        }
    });
    if *mode == ViewMode::Retina {
        // The retina is the whole object seen by the 4D eye: no hyperplane cuts it, so the
        // offset, the section's colours and counts and the sweep would act on nothing shown.
        ui.weak("The retina sees the whole object: no hyperplane cuts it.");
        return false;
    }
    ui.add(
        egui::Slider::new(offset, -1.0..=1.0)
            .text("offset h")
            .step_by(0.001),
    )
    .on_hover_text("The hyperplane w = h after the turn, in circumradii ([ and ] step it)");
    ui.horizontal(|ui| {
        ui.selectable_value(color, SliceColor::Cell, "by cell")
            .on_hover_text("Colour the slice's faces by the cell each comes from");
        ui.selectable_value(color, SliceColor::Normal, "by 4D normal")
            .on_hover_text("Colour the slice's faces by their cell's 4D normal");
    });
    ui.checkbox(trace, "Trace in the projection")
        .on_hover_text("Draw where the hyperplane cuts the object, in the projection");
    match counts {
        Some((0, _, _)) => ui.label("The hyperplane misses the object."),
        Some((v, e, f)) => ui.label(format!("Section: {v} vertices, {e} edges, {f} faces")),
        None => ui.label("Section: …"),
    };
    ui.button("Sweep h across the object")
        .on_hover_text(
            "Make an animation that moves the hyperplane through the whole object at this \
             orientation, and play it (the classic slice movie; export it from the timeline)",
        )
        .clicked()
}

/// The light: the shading mode, the direction toward the light in the 4D view frame (shown
/// normalised), and the specular strength.
fn lighting_ui(ui: &mut egui::Ui, lighting: &mut Lighting) {
    let Lighting {
        mode,
        light,
        specular,
    } = lighting;
    ui.horizontal(|ui| {
        for m in LightingMode::ALL {
            ui.selectable_value(mode, m, m.name()).on_hover_text(
                "4D: each cell's faces by the cell's 4D normal; 3D: each projected triangle \
                 by its 3D normal; both multiply",
            );
        }
    });
    for (axis, c) in ["x", "y", "z", "w"].iter().zip(light.iter_mut()) {
        ui.add(egui::Slider::new(c, -1.0..=1.0).text(format!("light {axis}")))
            .on_hover_text("The direction toward the light in the 4D view frame");
    }
    let shown = lighting_direction_text(light);
    ui.label(shown);
    ui.add(egui::Slider::new(specular, 0.0..=1.0).text("specular"))
        .on_hover_text("The highlight against the 4D eye");
}

/// The light's unit direction as the panels show it.
pub fn lighting_direction_text(light: &[f32; 4]) -> String {
    let v = glam::Vec4::from_array(*light);
    match v.try_normalize() {
        Some(u) => format!(
            "light toward ({:+.2}, {:+.2}, {:+.2}, {:+.2})",
            u.x, u.y, u.z, u.w
        ),
        None => "a zero light: set a direction".into(),
    }
}

/// The 4D-depth window: two sliders for the least and greatest w drawn, kept in order.
fn depth_window_ui(ui: &mut egui::Ui, w_range: &mut [f32; 2]) {
    let end = crate::scene::limits::W_RANGE_END;
    let [lo, hi] = w_range;
    ui.add(egui::Slider::new(lo, -end..=end).text("w from"))
        .on_hover_text("Draw only what lies at or above this w after the turn");
    ui.add(egui::Slider::new(hi, -end..=end).text("w to"))
        .on_hover_text("Draw only what lies at or below this w after the turn");
    if *lo >= *hi {
        *hi = (*lo + 0.01).min(end);
        *lo = (*hi - 0.01).min(*lo);
    }
}

/// A colour button that writes the colour back only when the user changed it: egui's own
/// writes back its HSVA round trip every frame (0.06 came back 0.060000010), so an
/// untouched style no longer equalled its preset's and a big mesh kept the translucent look.
fn color_button(ui: &mut egui::Ui, rgb: &mut [f32; 3]) -> egui::Response {
    let mut edited = *rgb;
    let response = ui.color_edit_button_rgb(&mut edited);
    if response.changed() {
        *rgb = edited;
    }
    response
}

/// The retina view's layers and look.
pub fn retina_ui(ui: &mut egui::Ui, retina: &mut crate::scene::retina::RetinaSettings) {
    let crate::scene::retina::RetinaSettings { layers, boundaries } = retina;
    ui.add(
        egui::Slider::new(layers, crate::scene::retina::LAYERS)
            .logarithmic(true)
            .text("retina layers"),
    )
    .on_hover_text(
        "Layers the 4D eye's retina is cut into along the camera's axis: more is finer and \
         slower (32 suits a software rasteriser)",
    );
    ui.checkbox(boundaries, "Cell boundaries only")
        .on_hover_text(
            "Show only where one seen cell meets another: the 4D surface as thin shells",
        );
}

/// What each view mode shows, for its button's tooltip.
fn mode_tip(m: ViewMode) -> &'static str {
    match m {
        ViewMode::Projection => "The object projected from 4D to 3D, then to the screen",
        ViewMode::Slice => "The object's section by the hyperplane w = h: a 3D solid",
        ViewMode::Both => "The projection and the slice side by side",
        ViewMode::Retina => {
            "The 4D eye's own view: its 3D retina, where each cell shows as the region it \
             covers, nearer cells hiding farther ones (true 4D occlusion), drawn as stacked \
             layers"
        }
    }
}
