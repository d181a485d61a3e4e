//! Style presets: switching keeps the user's edits under each preset, untouched defaults
//! follow the mesh (solid cells for a big polytope, and back), a surface file takes the
//! surface look without losing the user's style; in the window the preset buttons and the
//! culling threshold slider work; golden images of the solid 120-cell, the lit tesseract
//! and the omnitruncated 120-cell as it first opens.

use crate::common;

use egui_kittest::kittest::Queryable;
use hyperarc::math::{Plane, Rot4};
use hyperarc::mesh;
use hyperarc::render::HeadlessRender;
use hyperarc::scene::{LightingMode, MeshSize, Scene, StylePreset};
use hyperarc::state::ViewerState;

const SMALL: MeshSize = MeshSize {
    vertices: 16,
    edges: 32,
    cells: true,
};
const BIG: MeshSize = MeshSize {
    vertices: 14_400,
    edges: 28_800,
    cells: true,
};
const SURFACE: MeshSize = MeshSize {
    vertices: 1600,
    edges: 3120,
    cells: false,
};

#[test]
fn switching_presets_keeps_the_users_edits() {
    let mut s = ViewerState::default();
    s.view.style.edge_width = 5.0;
    s.switch_preset(StylePreset::Solid, SMALL);
    assert!(s.view.style.solid);
    assert_eq!(s.view.style, StylePreset::Solid.style_for(SMALL));
    s.view.style.cells.shrink = 0.6;
    s.switch_preset(StylePreset::Translucent, SMALL);
    assert_eq!(
        s.view.style.edge_width, 5.0,
        "the translucent edit came back"
    );
    assert!(!s.view.style.solid);
    s.switch_preset(StylePreset::Solid, SMALL);
    assert_eq!(s.view.style.cells.shrink, 0.6, "the solid edit came back");
}

/// Marked cells are not an edit of the look: a style at its defaults with a cell
/// highlighted still follows the mesh (a big surface had 7-px dots on 27,000 vertices),
/// and keeps the marks for the app to judge.
#[test]
fn marked_cells_do_not_stop_the_defaults_following_the_mesh() {
    let big_surface = MeshSize {
        vertices: 27_508,
        edges: 54_000,
        cells: false,
    };
    let mut s = ViewerState::default();
    s.view.style.marks.highlighted = vec![1];
    s.adapt_to_mesh(SMALL, big_surface, false);
    assert!(!s.view.style.vertices, "no dots on a big mesh");
    assert_eq!(s.view.style.edge_width, 1.0);
    assert_eq!(s.view.style.marks.highlighted, vec![1]);
}

#[test]
fn untouched_defaults_follow_the_mesh_and_edits_stay() {
    let mut s = ViewerState::default();
    s.adapt_to_mesh(SMALL, BIG, false);
    assert_eq!(s.preset, StylePreset::Solid, "a big polytope opens solid");
    assert!(!s.view.style.vertices && s.view.style.cells.cull_back);
    s.adapt_to_mesh(BIG, SMALL, false);
    assert_eq!(
        s.preset,
        StylePreset::Translucent,
        "and a small one translucent again"
    );
    assert_eq!(s.view.style, StylePreset::Translucent.style_for(SMALL));
    // An edited style is the user's: a big mesh does not replace it.
    s.view.style.face_opacity = 0.5;
    s.adapt_to_mesh(SMALL, BIG, false);
    assert_eq!(s.preset, StylePreset::Translucent);
    assert_eq!(s.view.style.face_opacity, 0.5);
    // A surface takes the surface look, and the next polytope gives the user's style back.
    s.adapt_to_mesh(BIG, SURFACE, true);
    assert_eq!(s.preset, StylePreset::Surface);
    assert!(!s.view.style.vertices && s.view.style.faces);
    s.adapt_to_mesh(SURFACE, SMALL, false);
    assert_eq!(s.preset, StylePreset::Translucent);
    assert_eq!(
        s.view.style.face_opacity, 0.5,
        "not overwritten by the surface look"
    );
}

#[test]
fn the_preset_buttons_and_the_culling_slider_work_in_the_window() {
    let Some(mut h) = common::ui::harness("the_preset_buttons_work_in_the_window", [1280.0, 800.0])
    else {
        return;
    };
    common::ui::open_all_sections(&mut h);
    h.state_mut().state_mut().view.style.edge_width = 4.0;
    h.get_by_label("Solid").click_accesskit();
    h.run();
    assert_eq!(h.state().state().preset, StylePreset::Solid);
    assert!(h.state().state().view.style.solid);
    h.get_by_label("Translucent").click_accesskit();
    h.run();
    assert_eq!(h.state().state().view.style.edge_width, 4.0);
    // The culling threshold changes what is drawn.
    h.state_mut().open_target("120-cell");
    h.state_mut().state_mut().view.style.cells.cull_back = true;
    h.run();
    let before = h.render().expect("render");
    h.get_by_label("Cells").click_accesskit();
    h.run();
    h.get_by_role_and_label(egui::accesskit::Role::Slider, "culling threshold")
        .set_value_accesskit(0.8);
    h.run();
    assert!((h.state().state().view.style.cells.cull_threshold - 0.8).abs() < 1e-6);
    let after = h.render().expect("render");
    let differing = before
        .as_raw()
        .chunks(4)
        .zip(after.as_raw().chunks(4))
        .filter(|(a, b)| a.iter().zip(b.iter()).any(|(x, y)| x.abs_diff(*y) > 40))
        .count();
    assert!(differing > 2000, "{differing} pixels changed");
}

#[test]
fn golden_styles() {
    if common::gpu::gpu_or_skip("golden_styles").is_none() {
        return;
    }
    let size = [400, 250];
    let r = |p, deg: f64| Rot4::from_plane_angle(p, deg.to_radians()).expect("finite");
    let rot = r(Plane::Xw, 25.0) * r(Plane::Yz, 35.0) * r(Plane::Zw, 15.0);
    let mut g = common::golden::Goldens::default();
    let mut draw = |name: &str, m: &mesh::Mesh4, scene: &Scene| {
        let h = HeadlessRender::new(true, m).expect("renderer");
        g.check(
            name,
            &h.render(&scene.view(), &rot, size).expect("render"),
            size,
        );
    };
    let c120 = mesh::builtin("120-cell").expect("120-cell");
    let solid = Scene {
        style: StylePreset::Solid.style_for(MeshSize::of(&c120)),
        ..Scene::default()
    };
    draw("solid-120-cell", &c120, &solid);
    let t = mesh::tesseract();
    let mut lit = Scene::default();
    lit.style.lighting.mode = LightingMode::Both;
    lit.style.face_opacity = 0.35;
    draw("lit-tesseract", &t, &lit);
    let omni = mesh::builtin("x5x3x3x").expect("x5x3x3x");
    let size_of = MeshSize::of(&omni);
    let first = Scene {
        style: StylePreset::default_for(size_of).style_for(size_of),
        ..Scene::default()
    };
    assert!(first.style.cells.cull_back, "culled on first open");
    draw("x5x3x3x-first-open", &omni, &first);
    g.finish();
}

#[test]
fn a_drag_turns_the_light_when_asked_and_leaves_the_object() {
    use egui::{Event, Modifiers, PointerButton, pos2};
    let Some(mut h) = common::ui::harness("a_drag_turns_the_light_when_asked", [1280.0, 800.0])
    else {
        return;
    };
    h.state_mut().state_mut().controls.turn_light = true;
    h.state_mut().state_mut().view.style.lighting.mode = LightingMode::FourD;
    let light_before = h
        .state()
        .state()
        .view
        .style
        .lighting
        .direction()
        .expect("light");
    let pose_before = h.state().state().pose();
    // A Shift-drag (the 4D arcball) across the view.
    let (from, to) = (pos2(880.0, 320.0), pos2(960.0, 300.0));
    h.event(Event::ModifiersChanged(Modifiers::SHIFT));
    h.hover_at(from);
    h.run();
    let press = |h: &mut egui_kittest::Harness<'_, hyperarc::app::ViewerApp>, p, down| {
        h.event(Event::PointerButton {
            pos: p,
            button: PointerButton::Primary,
            pressed: down,
            modifiers: Modifiers::SHIFT,
        });
        h.run();
    };
    press(&mut h, from, true);
    for i in 1..=8 {
        h.hover_at(from + (to - from) * (i as f32 / 8.0));
        h.run();
    }
    press(&mut h, to, false);
    h.event(Event::ModifiersChanged(Modifiers::NONE));
    h.run();
    let light_after = h
        .state()
        .state()
        .view
        .style
        .lighting
        .direction()
        .expect("light");
    assert!(
        (light_after - light_before).length() > 0.05,
        "{light_before} → {light_after}"
    );
    assert!(
        (light_after.length() - 1.0).abs() < 1e-4,
        "still a unit direction"
    );
    assert_eq!(
        h.state().state().pose(),
        pose_before,
        "the object did not turn"
    );
}

#[test]
fn the_cells_marked_by_hand_stay_through_a_change_of_preset() {
    let mut s = ViewerState::default();
    s.view.style.marks.hidden = vec![5];
    s.view.style.marks.highlighted = vec![1];
    for to in [
        StylePreset::Solid,
        StylePreset::Wire,
        StylePreset::Translucent,
    ] {
        s.switch_preset(to, SMALL);
        assert_eq!(s.view.style.marks.hidden, vec![5], "{to:?}");
        assert_eq!(s.view.style.marks.highlighted, vec![1], "{to:?}");
    }
    // Cleared in one preset, they are cleared in all.
    s.view.style.marks = hyperarc::scene::CellMarks::default();
    s.switch_preset(StylePreset::Solid, SMALL);
    assert!(s.view.style.marks.hidden.is_empty() && s.view.style.marks.highlighted.is_empty());
}
