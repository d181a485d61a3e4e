//! The whole viewer app, headless through egui_kittest on wgpu (lavapipe in CI): it starts,
//! draws a tesseract, and a plane nudge turns it: the readout and the picture change.

use crate::common;

use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use hyperarc::app::ViewerApp;
use hyperarc::math::{Plane, Rot4};

fn harness(test: &str) -> Option<Harness<'static, ViewerApp>> {
    common::ui::harness(test, [1100.0, 720.0])
}

/// Pixels of the 3D view (right of the side panel) that are not the background.
fn lit_in_view(img: &image::RgbaImage) -> usize {
    let bg = img.get_pixel(img.width() - 2, 2).0;
    let x0 = img.width() / 2;
    let mut n = 0;
    for y in 0..img.height() {
        for x in x0..img.width() {
            let p = img.get_pixel(x, y).0;
            if (0..3).any(|c| p[c].abs_diff(bg[c]) > 12) {
                n += 1;
            }
        }
    }
    n
}

/// The value a plane nudge shows.
fn nudge_value(h: &Harness<'static, ViewerApp>, plane: &str) -> Option<f64> {
    h.get_by_role_and_label(Role::SpinButton, plane)
        .accesskit_node()
        .numeric_value()
}

fn rot(plane: Plane, deg: f64) -> Rot4 {
    Rot4::from_plane_angle(plane, deg.to_radians()).expect("finite")
}

#[test]
fn starts_draws_and_a_nudge_turns_the_tesseract() {
    let Some(mut h) = harness("starts_draws_and_a_nudge_turns_the_tesseract") else {
        return;
    };
    common::ui::open_all_sections(&mut h);
    assert!(!h.state().state().auto_rotate.on, "starts still");
    h.get_by_label("identity");
    let before = h.render().expect("render");
    let lit = lit_in_view(&before);
    assert!(lit > 20_000, "the tesseract is drawn ({lit} lit pixels)");

    h.get_by_role_and_label(Role::SpinButton, "xw")
        .set_value_accesskit(30.0);
    h.run();
    h.run();
    assert!(
        h.state()
            .state()
            .orientation()
            .approx_eq(&rot(Plane::Xw, 30.0), 1e-12)
    );
    // The readout: a simple rotation by 30°; the nudge shows the turn in its plane since
    // Home, and the other planes none.
    h.get_by_label("simple");
    h.get_by_label_contains("α = 30.00°");
    let xw = nudge_value(&h, "xw").expect("a value");
    assert!((xw - 30.0).abs() < 1e-9, "xw reads {xw}");
    assert_eq!(nudge_value(&h, "yw"), Some(0.0));
    // A second nudge turns on from there, in world coordinates, and one undo takes it back.
    h.get_by_role_and_label(Role::SpinButton, "yw")
        .set_value_accesskit(-20.0);
    h.run();
    let want = rot(Plane::Yw, -20.0) * rot(Plane::Xw, 30.0);
    assert!(h.state().state().orientation().approx_eq(&want, 1e-12));
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    h.run();
    assert!(
        h.state()
            .state()
            .orientation()
            .approx_eq(&rot(Plane::Xw, 30.0), 1e-12)
    );
    let after = h.render().expect("render");
    // Kept for a person to look at.
    let _ = after.save(std::env::temp_dir().join("hyperarc-ui-after-slider.png"));
    let x0 = after.width() / 2;
    let changed = (0..after.height())
        .flat_map(|y| (x0..after.width()).map(move |x| (x, y)))
        .filter(|&(x, y)| before.get_pixel(x, y) != after.get_pixel(x, y))
        .count();
    assert!(changed > 2000, "the picture changed ({changed} pixels)");
}

/// egui draws a frame after every frame with input; the view's paint callback then finds
/// nothing it draws from changed and shows its kept texture: no picture is drawn again,
/// and the window shows the same view. A turn draws one, and shows the turn.
#[test]
fn a_frame_with_nothing_changed_in_the_view_draws_no_new_picture() {
    let Some(mut h) = harness("a_frame_with_nothing_changed_in_the_view_draws_no_new_picture")
    else {
        return;
    };
    common::ui::open_all_sections(&mut h);
    let first = h.render().expect("render");
    let drawn = h.state().scene_pictures();
    assert!(drawn >= 1, "the first frame draws the view");
    // Frames that change the panels (the pointer over a button) but not the view.
    h.hover_at(h.get_by_label("Home").rect().center());
    h.run();
    let again = h.render().expect("render");
    assert_eq!(h.state().scene_pictures(), drawn, "no picture drawn again");
    assert!(lit_in_view(&again) > 20_000, "the kept picture is shown");
    // The middle of the view (clear of the bars and the hint) is the same picture.
    let (w, hh) = (first.width(), first.height());
    let view_differs = (hh / 5..hh / 2)
        .flat_map(|y| (w / 2..w - 20).map(move |x| (x, y)))
        .filter(|&(x, y)| first.get_pixel(x, y) != again.get_pixel(x, y))
        .count();
    assert_eq!(view_differs, 0, "the view shows the same picture");
    // A turn draws the view again, and shows it turned.
    h.get_by_role_and_label(Role::SpinButton, "xw")
        .set_value_accesskit(30.0);
    h.run();
    let turned = h.render().expect("render");
    assert!(h.state().scene_pictures() > drawn, "the turn is drawn");
    let moved = (0..turned.height())
        .flat_map(|y| (turned.width() / 2..turned.width()).map(move |x| (x, y)))
        .filter(|&(x, y)| turned.get_pixel(x, y) != again.get_pixel(x, y))
        .count();
    assert!(moved > 2_000, "the turned view differs: {moved} pixels");
}

#[test]
fn tiny_and_restored_window_sizes_do_not_panic() {
    let Some(mut h) = harness("tiny_and_restored_window_sizes_do_not_panic") else {
        return;
    };
    for size in [[1.0, 1.0], [0.0, 0.0], [200.0, 1.0], [1100.0, 720.0]] {
        h.set_size(egui::Vec2::from(size));
        h.run();
    }
    let img = h.render().expect("render");
    assert!(lit_in_view(&img) > 20_000, "draws again after being tiny");
}

#[test]
fn reset_restores_the_defaults() {
    let Some(mut h) = harness("reset_restores_the_defaults") else {
        return;
    };
    common::ui::open_all_sections(&mut h);
    h.get_by_role_and_label(Role::SpinButton, "yw")
        .set_value_accesskit(-45.0);
    h.run();
    assert!(
        h.state()
            .state()
            .orientation()
            .approx_eq(&rot(Plane::Yw, -45.0), 1e-12)
    );
    h.state_mut().state_mut().view.style.edge_width = 7.0;
    let pose = h.state().state().pose();
    h.state_mut()
        .state_mut()
        .bookmarks
        .push(hyperarc::state::Bookmark {
            name: "mine".to_owned(),
            pose,
        });
    h.run();
    // The button is below the fold of the scrolling panel: press it as a screen reader would.
    h.get_by_label("Reset to defaults").click_accesskit();
    h.run();
    assert_eq!(h.state().state().orientation(), Rot4::IDENTITY);
    h.get_by_label("identity");
    assert!(h.state().state().bookmarks.is_empty());
    assert_eq!(
        h.state().status(),
        "Defaults restored (Ctrl+Z brings your settings, bookmarks and recent files back)."
    );
    // It took the bookmarks and the recent files too: one undo step brings all back, but
    // not a file path from before (the keys shown now were saved under the new one).
    h.state_mut().state_mut().animation_path = "b.json".to_owned();
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    h.run();
    assert_eq!(h.state().state().animation_path, "b.json");
    assert_eq!(h.state().status(), "Undid a reset to defaults.");
    let state = h.state().state();
    assert_eq!(state.bookmarks.len(), 1);
    assert_eq!(state.view.style.edge_width, 7.0);
    assert!(state.orientation().approx_eq(&rot(Plane::Yw, -45.0), 1e-12));
}

/// An in-memory eframe storage, as the native one is a file.
#[derive(Default)]
struct MemoryStorage(std::collections::HashMap<String, String>);

impl eframe::Storage for MemoryStorage {
    fn get_string(&self, key: &str) -> Option<String> {
        self.0.get(key).cloned()
    }
    fn set_string(&mut self, key: &str, value: String) {
        self.0.insert(key.to_owned(), value);
    }
    fn remove_string(&mut self, key: &str) {
        self.0.remove(key);
    }
    fn flush(&mut self) {}
}

#[test]
fn settings_persist_between_runs() {
    let Some(mut h) = harness("settings_persist_between_runs") else {
        return;
    };
    h.get_by_role_and_label(Role::SpinButton, "zw")
        .set_value_accesskit(12.5);
    h.run();
    h.state_mut().state_mut().view.style.edge_width = 4.0;
    let mut storage = MemoryStorage::default();
    eframe::App::save(h.state_mut(), &mut storage);
    let restored = ViewerApp::restore(Some(&storage));
    assert!(
        restored
            .orientation()
            .approx_eq(&rot(Plane::Zw, 12.5), 1e-12)
    );
    assert_eq!(restored.view.style.edge_width, 4.0);
    assert_eq!(&restored, h.state().state());
    // Garbage in the settings gives a first start's state, not a crash.
    storage.0.values_mut().for_each(|v| *v = "garbage(".into());
    assert_eq!(
        ViewerApp::restore(Some(&storage)),
        hyperarc::state::ViewerState::first_start()
    );
}

/// A first start (a store with nothing saved) opens the object turned 25° in xw and 15° in
/// yw at once, so the tesseract reads as 4D; with no store at all (tests) it is the identity.
#[test]
fn a_first_start_turns_the_object_a_little_in_4d() {
    let first = ViewerApp::restore(Some(&MemoryStorage::default()));
    let angles = first.orientation().plane_angles().map(f64::to_degrees);
    for (got, want) in angles.iter().zip([0.0, 0.0, 25.0, 0.0, 15.0, 0.0]) {
        assert!((got - want).abs() < 1e-9, "{angles:?}");
    }
    let w = first.orientation().rotate(glam::DVec4::W);
    assert!(w.x < -0.3 && w.y < -0.1, "w leans into x and y: {w}");
    let z = first.orientation().rotate(glam::DVec4::Z);
    assert!(
        (z - glam::DVec4::Z).length() < 1e-12,
        "a turn in 4D only: z stays ({z})"
    );
    assert_eq!(
        ViewerApp::restore(None).orientation(),
        hyperarc::math::Rot4::IDENTITY
    );
}

#[test]
fn high_dpi_draws_the_same_scene() {
    if common::gpu::gpu_or_skip("high_dpi_draws_the_same_scene").is_none() {
        return;
    }
    let mut h = Harness::builder()
        .with_size([900.0, 600.0])
        .with_pixels_per_point(2.0)
        .wgpu()
        .build_eframe(|cc| ViewerApp::new(cc, 1));
    h.run();
    let img = h.render().expect("render");
    assert_eq!(img.width(), 1800, "rendered at 2 physical pixels per point");
    assert!(
        lit_in_view(&img) > 4 * 20_000 / 2,
        "the tesseract is drawn at high DPI"
    );
}

#[test]
fn settings_saved_by_the_old_layout_keep_their_mesh_and_style() {
    // Before the state layer, the viewer stored a whole scene under "scene".
    let old = r#"{"scene": {"mesh": "24-cell", "style": {"edge_width": 6.5},
                  "camera": {"distance": 9.0}},
                  "plane_angles_deg": [0, 0, 30, 0, 0, 0],
                  "bookmarks": [{"name": "old", "pose": {"plane_angles_deg": [0, 0, 0, 0, 45, 0],
                                 "base": {"p": [1, 0, 0, 0], "q": [1, 0, 0, 0]}}}]}"#;
    let state: hyperarc::state::ViewerState = serde_json::from_str(old).expect("old settings");
    let state = state.sanitized();
    assert_eq!(
        state.mesh,
        hyperarc::scene::MeshSource::Builtin("24-cell".into())
    );
    assert_eq!(state.view.style.edge_width, 6.5);
    assert_eq!(state.view.camera.distance, 9.0);
    // The old sliders' angles are folded into the orientation.
    assert!(state.orientation().approx_eq(&rot(Plane::Xw, 30.0), 1e-12));
    let old_bookmark = state.bookmarks[0].pose.base.rot().expect("a rotation");
    assert!(old_bookmark.approx_eq(&rot(Plane::Yw, 45.0), 1e-12));
    // Saving writes the new layout only.
    let saved = serde_json::to_string(&state).expect("json");
    assert!(!saved.contains("plane_angles_deg"), "{saved}");
    assert!(!saved.contains("\"scene\":"), "{saved}");
    assert!(saved.contains("\"view\":"), "{saved}");
}

/// The theme follows the system's light or dark setting unless the user picks one.
#[test]
fn the_theme_follows_the_system_unless_chosen() {
    let Some(mut h) = harness("the_theme_follows_the_system_unless_chosen") else {
        return;
    };
    common::ui::open_all_sections(&mut h);
    h.get_by_label("system").click_accesskit();
    h.input_mut().system_theme = Some(egui::Theme::Light);
    h.run();
    assert_eq!(h.ctx.theme(), egui::Theme::Light, "the system says light");
    h.input_mut().system_theme = Some(egui::Theme::Dark);
    h.run();
    assert_eq!(h.ctx.theme(), egui::Theme::Dark, "the system says dark");
    h.input_mut().system_theme = Some(egui::Theme::Light);
    h.get_by_label("dark").click_accesskit();
    h.run();
    assert_eq!(
        h.ctx.theme(),
        egui::Theme::Dark,
        "chosen over the system's light"
    );
    // Light panels with the view still drawn.
    h.get_by_label("light").click_accesskit();
    h.run();
    assert_eq!(h.ctx.theme(), egui::Theme::Light);
    let img = h.render().expect("render");
    let _ = img.save(std::env::temp_dir().join("hyperarc-light-theme.png"));
    assert!(
        lit_in_view(&img) > 20_000,
        "the tesseract is drawn in the light theme"
    );
}

/// Choosing stereographic bends the edges (the panel says so) and reframes the camera;
/// V frames on demand, and wheel notches are even steps that glide there.
#[test]
fn stereographic_curves_the_edges_and_reframes_the_camera() {
    let Some(mut h) = harness("stereographic_curves_the_edges_and_reframes_the_camera") else {
        return;
    };
    common::ui::open_all_sections(&mut h);
    h.get_by_label_contains("Edges: straight (this projection");
    let before = h.state().state().view.camera.distance;
    h.get_by_label("Stereographic").click_accesskit();
    h.run();
    h.get_by_label_contains("Edges: great-circle arcs");
    let framed = h.state().state().view.camera.distance;
    assert!(
        (framed - before).abs() > 0.5,
        "reframed: {before} to {framed}"
    );
    // Eight notches in: 1.1⁸ closer, whatever the platform's line height.
    let view = egui::pos2(800.0, 360.0);
    h.hover_at(view);
    h.run();
    for _ in 0..8 {
        h.event(egui::Event::MouseWheel {
            unit: egui::MouseWheelUnit::Line,
            delta: egui::vec2(0.0, 1.0),
            modifiers: egui::Modifiers::NONE,
            phase: egui::TouchPhase::Move,
            source: egui::MouseWheelSource::Wheel,
        });
    }
    h.step();
    let gliding = h.state().state().view.camera.distance;
    h.run();
    let zoomed = h.state().state().view.camera.distance;
    let want = framed / 1.1f32.powi(8);
    assert!((zoomed - want).abs() < 1e-3 * want, "{zoomed} vs {want}");
    assert!(gliding > zoomed && gliding < framed, "it glides: {gliding}");
    // V frames again.
    h.key_press(egui::Key::V);
    h.run();
    let again = h.state().state().view.camera.distance;
    assert!(
        (again - framed).abs() < 1e-3 * framed,
        "{again} vs {framed}"
    );
    // Back to perspective: straight again.
    h.get_by_label("Perspective").click_accesskit();
    h.run();
    h.get_by_label_contains("Edges: straight (this projection");
}

/// Side by side, the view shows the two eyes' pictures, each framed in its half.
#[test]
fn the_view_shows_a_side_by_side_stereo_pair() {
    let Some(mut h) = harness("the_view_shows_a_side_by_side_stereo_pair") else {
        return;
    };
    common::ui::open_all_sections(&mut h);
    let single = h.state().state().view.camera.distance;
    h.get_by_label("side by side").click_accesskit();
    h.run();
    h.key_press(egui::Key::V);
    h.run();
    assert_eq!(
        h.state().state().display.stereo,
        hyperarc::scene::stereo::StereoMode::SideBySide
    );
    assert!(
        h.state().state().view.camera.distance > single * 1.2,
        "framed for a half as wide"
    );
    let img = h.render().expect("render");
    let _ = img.save(std::env::temp_dir().join("hyperarc-ui-side-by-side.png"));
    // Hide the panels for a clean split: the view then spans the window.
    h.key_press(egui::Key::Tab);
    h.run();
    let img = h.render().expect("render");
    let bg = img.get_pixel(img.width() - 2, img.height() / 2).0;
    let lit = |x0: u32, x1: u32| {
        (40..img.height() - 40)
            .flat_map(|y| (x0..x1).map(move |x| (x, y)))
            .filter(|&(x, y)| {
                let p = img.get_pixel(x, y).0;
                (0..3).any(|c| p[c].abs_diff(bg[c]) > 12)
            })
            .count()
    };
    let half = img.width() / 2;
    let (left, right) = (lit(0, half), lit(half, img.width()));
    assert!(
        left > 5000 && right > 5000,
        "both eyes drawn: {left}, {right}"
    );
}

/// The window saves the projected model as the CLI does: a glTF that loads, in the
/// export folder, and the status line names it.
#[test]
fn the_window_saves_the_projected_model() {
    let Some(mut h) = harness("the_window_saves_the_projected_model") else {
        return;
    };
    common::ui::open_all_sections(&mut h);
    let dir = std::env::temp_dir().join(format!("hyperarc-ui-model-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    h.state_mut().set_export_dir(Some(dir.clone()));
    h.get_by_label("glTF").click_accesskit();
    h.run();
    let path = dir.join("hyperarc-tesseract.glb");
    let bytes = std::fs::read(&path).expect("the model was written");
    let g = gltf::Gltf::from_slice(&bytes).expect("valid glTF");
    assert_eq!(g.meshes().count(), 1);
    assert!(
        h.state().status().contains("hyperarc-tesseract.glb"),
        "{}",
        h.state().status()
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// The window's stereo pairs: side by side, the two halves are two different eyes (each
/// with its own uniform); as an anaglyph, red and cyan differ where the object is.
#[test]
fn the_windows_eyes_differ_and_the_anaglyph_splits_red_from_cyan() {
    let Some(mut h) = harness("the_windows_eyes_differ_and_the_anaglyph_splits_red_from_cyan")
    else {
        return;
    };
    h.key_press(egui::Key::Tab);
    h.run();
    h.state_mut().state_mut().display.eye_angle_deg = 10.0;
    h.state_mut().state_mut().display.stereo = hyperarc::scene::stereo::StereoMode::SideBySide;
    h.run();
    let img = h.render().expect("render");
    let half = img.width() / 2;
    let (y0, y1) = (60, img.height() - 40);
    let differing = (y0..y1)
        .flat_map(|y| (0..half).map(move |x| (x, y)))
        .filter(|&(x, y)| img.get_pixel(x, y) != img.get_pixel(x + half, y))
        .count();
    assert!(differing > 2000, "the two eyes differ ({differing} pixels)");
    h.state_mut().state_mut().display.stereo = hyperarc::scene::stereo::StereoMode::Anaglyph;
    h.run();
    let img = h.render().expect("render");
    let _ = img.save(std::env::temp_dir().join("hyperarc-ui-anaglyph.png"));
    let fringe = (y0..y1)
        .flat_map(|y| (0..img.width()).map(move |x| (x, y)))
        .filter(|&(x, y)| {
            let p = img.get_pixel(x, y).0;
            p[0].abs_diff(p[1]) > 30
        })
        .count();
    assert!(
        fringe > 1000,
        "red and cyan differ where the object is ({fringe})"
    );
    let p = img.get_pixel(img.width() / 2, y0 + 5).0;
    assert_eq!(p[1], p[2], "cyan is green and blue alike: {p:?}");
}

/// On a software adapter (lavapipe here) the panels go through the app's own painter: the
/// plugin is installed, and the side panel's text and widgets are drawn (a painter that
/// drew nothing would leave the panel its clear colour).
#[test]
fn the_panels_are_drawn_by_the_panel_painter_on_a_software_adapter() {
    let Some(h) = harness("the_panels_are_drawn_by_the_panel_painter_on_a_software_adapter") else {
        return;
    };
    let software = h.ctx.plugin_opt::<hyperarc::app::PanelPaint>().is_some();
    let gpu = common::gpu::gpu_or_skip("adapter type").expect("a GPU, as the harness had one");
    let cpu = gpu.adapter.get_info().device_type == wgpu::DeviceType::Cpu;
    assert_eq!(
        software, cpu,
        "the plugin is installed exactly on a CPU adapter"
    );
    // Which painter draws the panels, told apart by what egui-wgpu is handed: on a CPU
    // adapter only paint callbacks (the panel painter's batches and the 3D view), else
    // egui's own shapes.
    let shapes = &h.output().shapes;
    let callbacks = shapes
        .iter()
        .filter(|s| matches!(s.shape, egui::Shape::Callback(_)))
        .count();
    if cpu {
        assert_eq!(
            callbacks,
            shapes.len(),
            "the panel painter draws every panel: {} of {} shapes are egui's",
            shapes.len() - callbacks,
            shapes.len()
        );
    } else {
        assert!(callbacks < shapes.len(), "egui draws the panels on a GPU");
    }
    let mut h = h;
    let img = h.render().expect("render");
    // The side panel: the left fifth of the window, below the toolbar.
    let panel_bg = img.get_pixel(2, img.height() / 2).0;
    let mut drawn = 0;
    for y in 30..img.height() / 2 {
        for x in 0..img.width() / 5 {
            let p = img.get_pixel(x, y).0;
            if (0..3).any(|c| p[c].abs_diff(panel_bg[c]) > 40) {
                drawn += 1;
            }
        }
    }
    assert!(
        drawn > 2_000,
        "the side panel's text and widgets ({drawn} pixels)"
    );
}

/// A saved playhead out of range (negative, huge, or with no keys to play) comes back on
/// the animation's span, never as a time the timeline cannot show.
#[test]
fn a_bad_saved_playhead_is_put_back_on_the_animation() {
    use hyperarc::state::ViewerState;
    let read = |json: &str| {
        serde_json::from_str::<ViewerState>(json)
            .expect("settings")
            .sanitized()
            .playhead_s
    };
    assert_eq!(read(r#"{"playhead_s": 1e308}"#), 0.0, "no keys: the start");
    assert_eq!(read(r#"{"playhead_s": -3.0}"#), 0.0);
    let mut with_keys = ViewerState::default();
    with_keys.animation.keyframes = vec![
        hyperarc::anim::Keyframe::new(0.0, hyperarc::math::Rot4::IDENTITY),
        hyperarc::anim::Keyframe::new(2.0, rot(Plane::Xw, 30.0)),
    ];
    for (saved, want) in [(1e308, 2.0), (-3.0, 0.0), (1.25, 1.25)] {
        with_keys.playhead_s = saved;
        let json = serde_json::to_string(&with_keys).expect("json");
        assert_eq!(read(&json), want, "saved {saved}");
    }
}
