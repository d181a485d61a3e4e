//! The controls through the real app under egui_kittest: drags in every arcball mode, the
//! drag-back identity, keys, undo, typed edits, help.

use crate::common;

use egui::{Event, Modifiers, PointerButton, Pos2, pos2};
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use glam::DVec4;
use hyperarc::app::ViewerApp;
use hyperarc::control::ArcballMode;
use hyperarc::math::Plane;
use hyperarc::state::Controller;

fn harness(test: &str) -> Option<Harness<'static, ViewerApp>> {
    common::ui::harness(test, [1200.0, 800.0])
}

/// A point in the 3D view, right of the side panel: offset from its centre.
fn view(dx: f32, dy: f32) -> Pos2 {
    pos2(780.0 + dx, 410.0 + dy)
}

fn button(
    h: &Harness<'_, ViewerApp>,
    pos: Pos2,
    button: PointerButton,
    pressed: bool,
    modifiers: Modifiers,
) {
    h.event(Event::PointerButton {
        pos,
        button,
        pressed,
        modifiers,
    });
}

/// Press at `from`, move through `path`, optionally release, with `modifiers` held.
fn drag(
    h: &mut Harness<'_, ViewerApp>,
    from: Pos2,
    path: &[Pos2],
    release: bool,
    modifiers: Modifiers,
    b: PointerButton,
) {
    h.event(Event::ModifiersChanged(modifiers));
    h.hover_at(from);
    h.run();
    button(h, from, b, true, modifiers);
    h.run();
    for p in path {
        h.hover_at(*p);
        h.run();
    }
    if release {
        let last = *path.last().unwrap_or(&from);
        button(h, last, b, false, modifiers);
        h.run();
    }
    h.event(Event::ModifiersChanged(Modifiers::NONE));
    h.run();
}

/// A click at `at` (press and release, no drag) with `modifiers` held, and a frame.
fn click(h: &mut Harness<'_, ViewerApp>, at: Pos2, modifiers: Modifiers) {
    h.event(Event::ModifiersChanged(modifiers));
    button(h, at, PointerButton::Primary, true, modifiers);
    button(h, at, PointerButton::Primary, false, modifiers);
    h.event(Event::ModifiersChanged(Modifiers::NONE));
    h.run();
}

/// Clicks the cell at the view's middle (the tesseract's front cube), opening its card.
fn pick_the_middle_cell(h: &mut Harness<'_, ViewerApp>) {
    let at = view(12.0, 9.0);
    h.hover_at(at);
    h.run();
    click(h, at, Modifiers::NONE);
}

/// A point of the view over a vertex, found by hovering a grid of points.
fn a_vertex_in_the_view(h: &mut Harness<'_, ViewerApp>) -> Pos2 {
    (-20..=20)
        .flat_map(|i| (-20..=20).map(move |j| view(8.0 * i as f32, 8.0 * j as f32)))
        .find(|&p| {
            h.hover_at(p);
            h.run();
            matches!(
                h.state().hovered(),
                Some(hyperarc::scene::pick::Element::Vertex(_))
            )
        })
        .expect("a vertex under some point of the view")
}

fn orientation(h: &Harness<'_, ViewerApp>) -> hyperarc::math::Rot4 {
    h.state().state().orientation()
}

#[test]
fn plain_drag_is_3d_and_fixes_w_shift_drag_is_4d() {
    let Some(mut h) = harness("plain_drag_is_3d_and_fixes_w_shift_drag_is_4d") else {
        return;
    };
    drag(
        &mut h,
        view(0.0, 0.0),
        &[view(40.0, 10.0), view(90.0, 30.0)],
        true,
        Modifiers::NONE,
        PointerButton::Primary,
    );
    let r = orientation(&h);
    assert!(r.decompose().angles[0] > 0.1, "the drag turned it");
    assert!(
        (r.rotate(DVec4::W) - DVec4::W).length() < 1e-12,
        "3D mode fixes w"
    );

    h.key_press(egui::Key::Home);
    h.run();
    assert_eq!(orientation(&h), hyperarc::math::Rot4::IDENTITY);
    drag(
        &mut h,
        view(0.0, 0.0),
        &[view(40.0, 0.0), view(100.0, 0.0)],
        true,
        Modifiers::SHIFT,
        PointerButton::Primary,
    );
    let r = orientation(&h);
    let w = r.rotate(DVec4::W);
    assert!(
        w.x > 0.1,
        "Shift+drag right from the centre turns w toward x: {w}"
    );
    assert!(
        (r.rotate(DVec4::Z) - DVec4::Z).length() < 1e-9,
        "z is untouched"
    );
    // The keys agree with the drags: the upper key of a plane a drag turns turns it as a
    // drag right (or up) does, a plain drag in xz and yz, a Shift-drag in xw and yw.
    let cases = [
        (egui::Key::E, Modifiers::SHIFT, (100.0, 0.0), DVec4::W, 0),
        (egui::Key::T, Modifiers::SHIFT, (0.0, -100.0), DVec4::W, 1),
        (egui::Key::W, Modifiers::NONE, (100.0, 0.0), DVec4::Z, 0),
        (egui::Key::R, Modifiers::NONE, (0.0, -100.0), DVec4::Z, 1),
    ];
    for (key, modifiers, (dx, dy), depth, toward) in cases {
        for by_key in [false, true] {
            h.key_press(egui::Key::Home);
            h.run();
            if by_key {
                h.key_press(key);
                h.run();
            } else {
                drag(
                    &mut h,
                    view(0.0, 0.0),
                    &[view(dx * 0.4, dy * 0.4), view(dx, dy)],
                    true,
                    modifiers,
                    PointerButton::Primary,
                );
            }
            // Screen y is down: a drag up (dy < 0) moves the depth axis toward +y.
            let moved = orientation(&h).rotate(depth)[toward];
            assert!(
                moved > 0.05,
                "{key:?} (by key: {by_key}) moves the depth axis toward +{}: {moved}",
                ["x", "y"][toward]
            );
        }
    }
}

#[test]
fn every_mode_turns_and_dragging_back_restores_the_press_exactly() {
    let Some(mut h) = harness("every_mode_turns_and_dragging_back_restores_the_press_exactly")
    else {
        return;
    };
    // Start from a generic orientation so exactness is not trivial.
    h.state_mut().state_mut().base =
        hyperarc::math::Rot4::from_wxyz([0.8, 0.1, -0.3, 0.5], [0.6, -0.2, 0.4, 0.3])
            .expect("nonzero")
            .into();
    h.run();
    let cases = [
        (Modifiers::NONE, PointerButton::Primary, "3D"),
        (Modifiers::SHIFT, PointerButton::Primary, "4D"),
        (
            Modifiers::SHIFT | Modifiers::CTRL,
            PointerButton::Primary,
            "4D depth",
        ),
        (Modifiers::NONE, PointerButton::Middle, "4D depth (middle)"),
        (Modifiers::ALT, PointerButton::Primary, "left-isoclinic"),
        (
            Modifiers::ALT | Modifiers::SHIFT,
            PointerButton::Primary,
            "right-isoclinic",
        ),
    ];
    for (mods, b, name) in cases {
        let before = h.state().state().pose();
        let start = orientation(&h);
        let press = view(-30.0, 20.0);
        // Out and about, not yet released: the orientation moved...
        drag(
            &mut h,
            press,
            &[view(20.0, -10.0), view(80.0, -60.0), view(60.0, 40.0)],
            false,
            mods,
            b,
        );
        let moved = orientation(&h);
        assert!(
            !moved.approx_eq(&start, 1e-3),
            "{name}: the drag turned nothing"
        );
        // (The app keeps sliders ∘ base, so the other factor is recomputed: equal to
        // rounding here; tests/control.rs proves it bit for bit in the pure module.)
        match name {
            "left-isoclinic" => {
                assert!((moved.q() - start.q()).length() < 1e-12, "{name}: q moved")
            }
            "right-isoclinic" => {
                assert!((moved.p() - start.p()).length() < 1e-12, "{name}: p moved")
            }
            _ => {}
        }
        // ...and back at the press point it is exactly the press pose.
        h.hover_at(press);
        h.run();
        button(&h, press, b, false, mods);
        h.run();
        assert_eq!(
            h.state().state().pose(),
            before,
            "{name}: not restored exactly"
        );
    }
}

#[test]
fn two_ball_and_rolling_ball() {
    let Some(mut h) = harness("two_ball_and_rolling_ball") else {
        return;
    };
    h.state_mut().state_mut().controls.default_mode = ArcballMode::TwoBall;
    h.run();
    let start = orientation(&h);
    // The left disc drives p only.
    drag(
        &mut h,
        view(-150.0, 0.0),
        &[view(-120.0, -20.0), view(-90.0, -40.0)],
        true,
        Modifiers::NONE,
        PointerButton::Primary,
    );
    let r = orientation(&h);
    assert!((r.q() - start.q()).length() < 1e-12, "q stays");
    assert!((r.p() - start.p()).length() > 1e-3, "p moves");

    h.state_mut().state_mut().controls.controller = Controller::RollingBall;
    h.state_mut().state_mut().controls.momentum = false;
    let before = orientation(&h);
    drag(
        &mut h,
        view(0.0, 0.0),
        &[view(30.0, 0.0), view(60.0, 0.0)],
        true,
        Modifiers::SHIFT,
        PointerButton::Primary,
    );
    let after = orientation(&h);
    assert!(
        !after.approx_eq(&before, 1e-3),
        "the rolling ball turned it"
    );
    let (bw, aw) = (before.rotate(DVec4::W), after.rotate(DVec4::W));
    assert!((aw - bw).length() > 0.05, "the 4D rolling ball moved w");
}

/// One sensitivity: a short Shift-drag near the centre turns by the same angle with the
/// 4D arcball and the 4D rolling ball (the arcball's 2 radians a radius near its centre).
#[test]
fn the_arcball_and_the_rolling_ball_turn_alike_for_the_same_drag() {
    let Some(mut h) = harness("the_arcball_and_the_rolling_ball_turn_alike") else {
        return;
    };
    let mut turned = Vec::new();
    for controller in [Controller::Arcball, Controller::RollingBall] {
        h.key_press(egui::Key::Home);
        h.run();
        h.state_mut().state_mut().controls.controller = controller;
        h.state_mut().state_mut().controls.momentum = false;
        let path: Vec<Pos2> = (1..=6).map(|i| view(4.0 * i as f32, 0.0)).collect();
        drag(
            &mut h,
            view(0.0, 0.0),
            &path,
            true,
            Modifiers::SHIFT,
            PointerButton::Primary,
        );
        // The turn's own angle (the larger of its two plane angles): the press need not
        // be at the ball's very centre, where w would be the point that moves most.
        turned.push(orientation(&h).decompose().angles[0]);
    }
    let (arc, roll) = (turned[0], turned[1]);
    assert!(arc > 0.05, "the arcball turned w by {arc} rad");
    assert!(
        (roll / arc - 1.0).abs() < 0.03,
        "the same drag: arcball {arc} rad, rolling ball {roll} rad"
    );
}

#[test]
fn keys_undo_redo_home_and_help() {
    let Some(mut h) = harness("keys_undo_redo_home_and_help") else {
        return;
    };
    let start = h.state().state().pose();
    h.key_press(egui::Key::D);
    h.run();
    let stepped = h.state().state().pose();
    let r = orientation(&h);
    let d = r.decompose();
    assert!(
        (d.angles[0] - 5f64.to_radians()).abs() < 1e-9,
        "D turns 5° in xw"
    );
    assert!(
        (r.rotate(DVec4::X).w - 5f64.to_radians().sin()).abs() < 1e-12,
        "x toward w"
    );
    h.key_press(egui::Key::S);
    h.run();
    h.key_press_modifiers(Modifiers::COMMAND, egui::Key::Z);
    h.run();
    assert_eq!(h.state().state().pose(), stepped, "undo restores exactly");
    h.key_press_modifiers(Modifiers::COMMAND, egui::Key::Z);
    h.run();
    assert_eq!(h.state().state().pose(), start);
    h.key_press_modifiers(Modifiers::COMMAND | Modifiers::SHIFT, egui::Key::Z);
    h.run();
    assert_eq!(h.state().state().pose(), stepped, "redo");
    h.key_press(egui::Key::Home);
    h.run();
    assert_eq!(orientation(&h), hyperarc::math::Rot4::IDENTITY);
    h.key_press(egui::Key::F1);
    h.run();
    h.get_by_label("Hyperarc controls");
    h.get_by_label_contains("snap to the nearest coordinate plane");
}

#[test]
fn snap_animates_to_an_axis_aligned_orientation() {
    let Some(mut h) = harness("snap_animates_to_an_axis_aligned_orientation") else {
        return;
    };
    h.key_press(egui::Key::E);
    h.key_press(egui::Key::R);
    h.run();
    h.key_press(egui::Key::N);
    for _ in 0..60 {
        h.step();
    }
    h.run();
    let m = orientation(&h).to_mat4();
    for c in 0..4 {
        assert!(
            m.col(c).abs().max_element() > 1.0 - 1e-9,
            "column {c} is axis-aligned: {m}"
        );
    }
    h.key_press_modifiers(Modifiers::COMMAND, egui::Key::Z);
    h.run();
    assert!(
        orientation(&h).decompose().angles[0] > 0.05,
        "the snap is one undo step"
    );
}

#[test]
fn typed_p_q_apply_and_invalid_entries_change_nothing() {
    let Some(mut h) = harness("typed_p_q_apply_and_invalid_entries_change_nothing") else {
        return;
    };
    common::ui::open_all_sections(&mut h);
    h.key_press(egui::Key::T);
    h.run();
    let before = h.state().state().pose();
    use hyperarc::app::PqError;
    for (p, q, why) in [
        ("0 0 0 0", "1 0 0 0", "rotation"),
        ("1 0 0", "1 0 0 0", "count"),
        ("NaN 0 0 0", "1 0 0 0", "rotation"),
        ("one 0 0 0", "1 0 0 0", "number"),
    ] {
        let e = hyperarc::app::parse_pq(p, q).expect_err("refused");
        let kind = match e {
            PqError::Rotation(_) => "rotation",
            PqError::Count { which: "p", got: 3 } => "count",
            PqError::NotANumber { which: "p", .. } => "number",
            other => panic!("{p} / {q}: {other:?}"),
        };
        assert_eq!(kind, why, "{p} / {q}");
    }
    // Through the panel: type a zero p and apply; the orientation stays.
    h.get_by_label("p").focus();
    h.get_by_label("p").type_text("0 0 0 0");
    h.get_by_label("q").focus();
    h.get_by_label("q").type_text("1 0 0 0");
    h.get_by_label("Apply p, q").click_accesskit();
    h.run();
    assert_eq!(
        h.state().state().pose(),
        before,
        "a refused entry changes nothing"
    );
    assert!(
        h.query_all_by_label_contains("zero").count() >= 2,
        "the panel says why, and the status bar"
    );
    assert!(
        h.state().status().starts_with("p and q not applied: ")
            && h.state().status().contains("zero"),
        "the status bar says why: {}",
        h.state().status()
    );
    // A valid, unnormalised entry is normalised and applied: (2,0,0,2)/|.| = 90° isoclinic.
    h.get_by_label("p").focus();
    h.key_press_modifiers(Modifiers::COMMAND, egui::Key::A);
    h.get_by_label("p").type_text("2 0 0 2");
    h.run();
    h.get_by_label("Apply p, q").click_accesskit();
    h.run();
    let r = orientation(&h);
    assert!(
        (r.p().w - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-12
            && (r.p().z - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-12,
        "{r:?}"
    );
    assert_eq!(r.q(), glam::DQuat::IDENTITY);
}

#[test]
fn holding_c_constrains_the_drag_to_a_coordinate_plane() {
    let Some(mut h) = harness("holding_c_constrains_the_drag_to_a_coordinate_plane") else {
        return;
    };
    h.key_down(egui::Key::C);
    h.run();
    drag(
        &mut h,
        view(-20.0, 10.0),
        &[view(30.0, -5.0), view(70.0, -30.0)],
        true,
        Modifiers::SHIFT,
        PointerButton::Primary,
    );
    h.key_up(egui::Key::C);
    h.run();
    let r = orientation(&h);
    let fixed = [DVec4::X, DVec4::Y, DVec4::Z, DVec4::W]
        .iter()
        .filter(|e| (r.rotate(**e) - **e).length() < 1e-9)
        .count();
    assert!(r.decompose().angles[0] > 0.05, "it turned");
    assert_eq!(fixed, 2, "a constrained drag turns in one coordinate plane");
}

#[test]
fn bookmarks_go_back_and_persist_in_the_state() {
    let Some(mut h) = harness("bookmarks_go_back_and_persist_in_the_state") else {
        return;
    };
    common::ui::open_all_sections(&mut h);
    h.key_press(egui::Key::E);
    h.key_press(egui::Key::Y);
    h.run();
    let saved = h.state().state().pose();
    h.get_by_label("Name").focus();
    h.get_by_label("Name").type_text("corner view");
    h.get_by_label("Add").click_accesskit();
    h.run();
    // The name field still has the keyboard, so keys go to it: use the toolbar.
    h.get_by_label("Home").click_accesskit();
    h.run();
    assert_ne!(h.state().state().pose(), saved);
    h.get_by_label("Go").click_accesskit();
    h.run();
    assert_eq!(h.state().state().pose(), saved);
    let b = &h.state().state().bookmarks;
    assert_eq!((b.len(), b[0].name.as_str()), (1, "corner view"));
}

#[test]
fn a_million_auto_rotate_frames_stay_normalised() {
    let mut s = hyperarc::state::ViewerState::default();
    s.auto_rotate.on = true;
    for mode in [
        hyperarc::state::AutoMode::Planes,
        hyperarc::state::AutoMode::Invariant,
    ] {
        s.auto_rotate.mode = mode;
        for _ in 0..500_000 {
            s.advance(1.0 / 60.0);
        }
        let r = s.orientation();
        assert!(
            (r.p().length() - 1.0).abs() < 1e-12 && (r.q().length() - 1.0).abs() < 1e-12,
            "{mode:?}"
        );
    }
}

#[test]
fn the_ball_shows_in_the_frame_of_the_press_and_a_click_changes_nothing() {
    let Some(mut h) = harness("the_ball_shows_in_the_frame_of_the_press") else {
        return;
    };
    let start = h.state().state().pose();
    let depth = h.state().controls().history.depth();
    h.hover_at(view(40.0, 10.0));
    h.run();
    assert!(
        h.state().controls().feedback.is_none(),
        "no ball before the press"
    );
    button(
        &h,
        view(40.0, 10.0),
        PointerButton::Primary,
        true,
        Modifiers::NONE,
    );
    h.step();
    assert!(
        h.state().controls().feedback.is_some(),
        "the ball is drawn in the press's own frame, before any motion"
    );
    button(
        &h,
        view(40.0, 10.0),
        PointerButton::Primary,
        false,
        Modifiers::NONE,
    );
    h.run();
    assert!(
        h.state().controls().feedback.is_none(),
        "gone at the release"
    );
    assert_eq!(h.state().state().pose(), start, "a click turns nothing");
    assert_eq!(
        h.state().controls().history.depth(),
        depth,
        "and records no undo"
    );
}

#[test]
fn the_status_bar_names_the_mesh_and_f3_shows_the_stats() {
    let Some(mut h) = harness("the_status_bar_names_the_mesh_and_f3_shows_the_stats") else {
        return;
    };
    h.get_by_label("tesseract: 16 vertices, 32 edges, 24 faces, 8 cells");
    assert!(
        h.query_by_label_contains(" fps").is_none(),
        "stats start hidden"
    );
    h.key_press(egui::Key::F3);
    h.run();
    assert!(h.state().state().display.stats);
    let stats = h.get_by_label_contains(" fps");
    let text = format!("{stats:?}");
    assert!(text.contains(" · "), "rate and adapter: {text}");
    h.key_press(egui::Key::F3);
    h.run();
    assert!(
        h.query_by_label_contains(" fps").is_none(),
        "F3 hides them again"
    );
}

#[test]
fn tab_hides_both_panels_esc_closes_help_and_ctrl_o_opens_the_browser() {
    let Some(mut h) = harness("tab_hides_both_panels") else {
        return;
    };
    h.get_by_label("Hyperarc");
    h.get_by_label("Add key (K)");
    h.key_press(egui::Key::Tab);
    h.run();
    assert!(
        h.query_by_label("Hyperarc").is_none(),
        "the side panel is hidden"
    );
    assert!(
        h.query_by_label("Add key (K)").is_none(),
        "the timeline is hidden"
    );
    // The single-key shortcuts still work: Tab moved no focus onto a button.
    h.key_press(egui::Key::E);
    h.run();
    let d = orientation(&h).decompose();
    assert!(
        (d.angles[0] - 5f64.to_radians()).abs() < 1e-9,
        "E still turns"
    );
    h.key_press(egui::Key::Tab);
    h.run();
    h.get_by_label("Hyperarc");
    h.get_by_label("Add key (K)");
    h.key_press(egui::Key::F1);
    h.run();
    h.get_by_label("Hyperarc controls");
    h.key_press(egui::Key::Escape);
    h.run();
    assert!(
        h.query_by_label("Hyperarc controls").is_none(),
        "Esc closed help"
    );
    h.key_press_modifiers(Modifiers::COMMAND, egui::Key::O);
    h.run();
    assert!(h.state().state().display.side_panel);
    h.get_by_label("Open a mesh or scene");
    h.key_press(egui::Key::Escape);
    h.run();
    assert!(
        h.query_by_label("Open a mesh or scene").is_none(),
        "Esc closed the browser"
    );
}

#[test]
fn dragging_the_side_panels_edge_resizes_it_and_turns_nothing() {
    let Some(mut h) = harness("dragging_the_side_panels_edge") else {
        return;
    };
    let start = h.state().state().pose();
    // Find the panel's edge as the user does: coming from the view, where the pointer
    // first becomes a resize cursor (sliders inside the panel show one too).
    let y = 400.0;
    let resize = |h: &mut Harness<'_, ViewerApp>, x: f32| {
        h.hover_at(pos2(x, y));
        h.run();
        matches!(
            h.output().platform_output.cursor_icon,
            egui::CursorIcon::ResizeHorizontal
                | egui::CursorIcon::ResizeColumn
                | egui::CursorIcon::ResizeEast
                | egui::CursorIcon::ResizeWest
        )
    };
    let edge = (150..800)
        .rev()
        .map(|x| x as f32)
        .find(|&x| resize(&mut h, x))
        .expect("a resize cursor over the side panel's edge");
    let width_before = h.get_by_label("Hyperarc").rect().left();
    drag(
        &mut h,
        pos2(edge, y),
        &[pos2(edge + 40.0, y), pos2(edge + 80.0, y)],
        true,
        Modifiers::NONE,
        PointerButton::Primary,
    );
    assert_eq!(
        h.state().state().pose(),
        start,
        "the edge's drag turned nothing"
    );
    assert!(
        resize(&mut h, edge + 80.0) || resize(&mut h, edge + 79.0) || resize(&mut h, edge + 81.0),
        "the edge moved with the drag"
    );
    assert_eq!(h.get_by_label("Hyperarc").rect().left(), width_before);
}

#[test]
fn ctrl_s_saves_the_scene_and_plain_s_still_turns() {
    let Some(mut h) = harness("ctrl_s_saves_the_scene") else {
        return;
    };
    let dir = std::env::temp_dir().join(format!("hyperarc-ctrl-s-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let path = dir.join("saved.json");
    h.state_mut().state_mut().scene_path = path.to_string_lossy().into_owned();
    h.key_press(egui::Key::S);
    h.run();
    assert!(!path.exists(), "plain S is a key step, not a save");
    let turned = h.state().state().pose();
    h.key_press_modifiers(Modifiers::COMMAND, egui::Key::S);
    h.run();
    let text = std::fs::read_to_string(&path).expect("Ctrl+S wrote the scene");
    let scene = hyperarc::scene::Scene::from_json(&text).expect("a scene file");
    assert_eq!(scene.mesh, "tesseract");
    assert_eq!(h.state().state().pose(), turned, "Ctrl+S turned nothing");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn undo_and_redo_say_what_they_did_and_opening_names_the_counts() {
    let Some(mut h) = harness("undo_and_redo_say_what_they_did") else {
        return;
    };
    h.state_mut().open_target("5-cell");
    h.run();
    h.get_by_label_contains(": 5 vertices, 10 edges, 10 faces, 5 cells in ");
    h.key_press_modifiers(Modifiers::COMMAND, egui::Key::Z);
    h.run();
    h.get_by_label("Nothing to undo.");
    for _ in 0..6 {
        h.key_press(egui::Key::E);
        h.run();
    }
    // Six presses are six steps of 5°: undo takes back the last one.
    h.key_press_modifiers(Modifiers::COMMAND, egui::Key::Z);
    h.run();
    h.get_by_label("Undid a turn of 5.0°.");
    h.key_press_modifiers(Modifiers::COMMAND | Modifiers::SHIFT, egui::Key::Z);
    h.run();
    h.get_by_label("Redid a turn of 5.0°.");
    // It is the status bar's message: the next result replaces it.
    h.key_press(egui::Key::K);
    h.run();
    assert!(
        h.state().status().starts_with("Key added"),
        "{}",
        h.state().status()
    );
    assert!(
        h.query_by_label("Redid a turn of 5.0°.").is_none(),
        "the undo note stays"
    );
    // An angle that rounds to zero reads 0.0, not -0.0: a turn of -0.01° in yz.
    let tiny =
        hyperarc::math::Rot4::from_plane_angle(Plane::Yz, (-0.01f64).to_radians()).expect("finite");
    h.state_mut().state_mut().set_orientation(tiny);
    h.run();
    let yz = h.get_by_role_and_label(egui::accesskit::Role::SpinButton, "yz");
    assert_eq!(yz.accesskit_node().value().as_deref(), Some("0.0°"));
}

#[test]
fn named_controls_explain_themselves_on_hover() {
    let Some(mut h) = harness("named_controls_explain_themselves_on_hover") else {
        return;
    };
    for (control, tip) in [
        ("Snap (N)", "Snap to the nearest"),
        ("own planes", "own invariant planes"),
        ("Ball size:", "arcball's radius"),
        ("Plain drag:", "without modifier keys"),
        ("Replace", "take the current view"),
        ("Side panel", "Tab hides"),
    ] {
        let at = h
            .get_all_by_label(control)
            .next()
            .expect("the control")
            .rect()
            .center();
        h.hover_at(at);
        for _ in 0..30 {
            h.step();
            if h.query_by_label_contains(tip).is_some() {
                break;
            }
        }
        assert!(
            h.query_by_label_contains(tip).is_some(),
            "{control:?} shows a tooltip with {tip:?}"
        );
        h.hover_at(pos2(5.0, 790.0));
        h.run();
    }
}

#[test]
fn f12_saves_the_view_at_its_own_size_named_by_mesh_and_time() {
    let Some(mut h) = harness("f12_saves_the_view_at_its_own_size_named_by_mesh_and_time") else {
        return;
    };
    let dir = std::env::temp_dir().join(format!("hyperarc-f12-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    h.state_mut().set_export_dir(Some(dir.clone()));
    h.state_mut().export_settings_mut().width = 120;
    h.state_mut().export_settings_mut().height = 80;
    h.key_press(egui::Key::F12);
    h.run();
    let start = std::time::Instant::now();
    while !h.state().status().starts_with("Saved the view") {
        assert!(start.elapsed().as_secs() < 60, "{}", h.state().status());
        std::thread::sleep(std::time::Duration::from_millis(50));
        h.step();
    }
    let status = h.state().status().to_owned();
    assert!(
        !status.contains("(120×80)"),
        "not the export size: {status}"
    );
    let png = std::fs::read_dir(&dir)
        .expect("dir")
        .filter_map(Result::ok)
        .map(|e| e.path())
        .find(|p| p.extension().is_some_and(|e| e == "png"))
        .expect("a PNG in the folder");
    assert!(status.contains(&png.display().to_string()), "{status}");
    // hyperarc-<mesh>-<YYYY-MM-DD>-<HHMMSS>.png
    let name = png.file_name().and_then(|n| n.to_str()).expect("a name");
    let stamp = name
        .strip_prefix("hyperarc-tesseract-")
        .and_then(|s| s.strip_suffix(".png"))
        .unwrap_or_else(|| panic!("{name}"));
    let digits: String = stamp.chars().filter(char::is_ascii_digit).collect();
    assert!(
        stamp.len() == 17 && digits.len() == 14 && stamp.starts_with("20"),
        "{name}"
    );
    let img = image::open(&png).expect("a PNG").to_rgba8();
    // The view: the window (1200 × 800 points, one pixel each) less its panels.
    let (w, hgt) = img.dimensions();
    assert!(
        (500..1200).contains(&w) && (300..800).contains(&hgt),
        "the view's own size: {w}×{hgt}"
    );
    assert!(
        status.contains(&format!("({w}×{hgt})")),
        "the status names the size: {status}"
    );
    let bg = img.get_pixel(0, 0).0;
    let lit = img.pixels().filter(|p| p.0 != bg).count();
    assert!(lit > 500, "the tesseract is in it ({lit} pixels)");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A plane nudge dragged 40 px turns about 10° in its plane, shows the turn while held and
/// after (the turn in its plane since Home), and the whole drag is one undo step.
#[test]
fn dragging_a_nudge_turns_a_quarter_degree_a_pixel_and_keeps_showing_it() {
    let Some(mut h) = harness("dragging_a_nudge_turns_a_quarter_degree_a_pixel") else {
        return;
    };
    let shown = |h: &Harness<'_, ViewerApp>| {
        h.get_by_role_and_label(egui::accesskit::Role::SpinButton, "xz")
            .accesskit_node()
            .numeric_value()
    };
    let depth = h.state().controls().history.depth().0;
    let c = h
        .get_by_role_and_label(egui::accesskit::Role::SpinButton, "xz")
        .rect()
        .center();
    let path: Vec<Pos2> = (1..=8)
        .map(|i| c + egui::vec2(5.0 * i as f32, 0.0))
        .collect();
    drag(
        &mut h,
        c,
        &path,
        false,
        Modifiers::NONE,
        PointerButton::Primary,
    );
    // egui counts the move only once it is decidedly a drag (a few pixels in).
    let held = shown(&h).expect("a value");
    assert!((8.0..=10.0).contains(&held), "about 40 px × 0.25°: {held}");
    let turned =
        |deg: f64| hyperarc::math::Rot4::from_plane_angle(Plane::Xz, deg.to_radians()).expect("ok");
    assert!(
        orientation(&h).approx_eq(&turned(held), 1e-9),
        "it shows the turn made"
    );
    button(
        &h,
        c + egui::vec2(40.0, 0.0),
        PointerButton::Primary,
        false,
        Modifiers::NONE,
    );
    h.run();
    h.run();
    let rest = shown(&h).expect("a value");
    assert!(
        (rest - held).abs() < 1e-9,
        "let go, it shows the turn since Home: {rest} vs {held}"
    );
    assert!(
        orientation(&h).approx_eq(&turned(held), 1e-9),
        "{:?}",
        orientation(&h)
    );
    assert_eq!(
        h.state().controls().history.depth().0,
        depth + 1,
        "one undo step"
    );
    // The step buttons turn by the key step, each one undo step.
    h.state_mut().state_mut().controls.key_step_deg = 5.0;
    h.run();
    let plus = h.get_all_by_label("+").nth(1).expect("the xz + button");
    plus.click();
    h.run();
    assert!(orientation(&h).approx_eq(&turned(held + 5.0), 1e-9));
    assert_eq!(h.state().controls().history.depth().0, depth + 2);
}

/// Per-plane auto-rotate is one constant angular velocity: a single plane's speed turns
/// exactly that plane, and two planes that commute (xy and zw) give their product.
#[test]
fn per_plane_auto_rotate_is_a_constant_angular_velocity() {
    let mut s = hyperarc::state::ViewerState::default();
    s.auto_rotate.on = true;
    s.auto_rotate.speeds_deg_per_s = [6.0, 0.0, 0.0, 0.0, 0.0, -9.0];
    for _ in 0..120 {
        s.advance(1.0 / 60.0);
    }
    let want = hyperarc::math::Rot4::from_plane_angle(Plane::Xy, 12f64.to_radians()).expect("ok")
        * hyperarc::math::Rot4::from_plane_angle(Plane::Zw, (-18f64).to_radians()).expect("ok");
    assert!(
        s.orientation().approx_eq(&want, 1e-9),
        "{:?}",
        s.orientation()
    );
}

/// The space mouse in the window, from a stand-in spacenavd: its pushes turn the view
/// (20 full tx pushes of 10 ms at 90°/s: 18° in xw), as one undo step; when they stop the
/// view stands still; button 2 goes home; the Devices section shows the daemon.
#[test]
fn the_space_mouse_turns_the_view_as_one_undo_step() {
    use std::io::Write;
    let Some(mut h) = harness("the_space_mouse_turns_the_view") else {
        return;
    };
    let dir = std::env::temp_dir().join(format!("hyperarc-ui-spnav-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let sock = dir.join("spnav.sock");
    let _ = std::fs::remove_file(&sock);
    let listener = std::os::unix::net::UnixListener::bind(&sock).expect("bind");
    let (tx, rx) = std::sync::mpsc::channel::<()>();
    let server = std::thread::spawn(move || {
        let (mut s, _) = listener.accept().expect("accept");
        let event = |w: [i32; 8]| -> Vec<u8> { w.iter().flat_map(|x| x.to_le_bytes()).collect() };
        for _ in 0..20 {
            s.write_all(&event([0, 350, 0, 0, 0, 0, 0, 10]))
                .expect("motion");
        }
        // Wait for the test, then press button 2.
        let _ = rx.recv();
        s.write_all(&event([1, 2, 0, 0, 0, 0, 0, 0]))
            .expect("press");
        let _ = rx.recv();
    });
    let depth = h.state().controls().history.depth().0;
    h.state_mut().set_spacenav_socket(sock.clone());
    for _ in 0..30 {
        h.step();
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    let want = hyperarc::math::Rot4::from_plane_angle(Plane::Xw, 18f64.to_radians()).expect("ok");
    assert!(
        orientation(&h).approx_eq(&want, 1e-6),
        "{:?}",
        orientation(&h)
    );
    assert_eq!(
        h.state().controls().history.depth().0,
        depth + 1,
        "one undo step"
    );
    h.get_by_label_contains("space mouse: connected");
    // Stopped: it stands still.
    let still = orientation(&h);
    for _ in 0..10 {
        h.step();
    }
    assert_eq!(orientation(&h), still, "still after the motion");
    tx.send(()).expect("go on");
    for _ in 0..30 {
        h.step();
        std::thread::sleep(std::time::Duration::from_millis(5));
        if orientation(&h) == hyperarc::math::Rot4::IDENTITY {
            break;
        }
    }
    assert_eq!(
        orientation(&h),
        hyperarc::math::Rot4::IDENTITY,
        "button 2 is Home"
    );
    let _ = tx.send(());
    server.join().expect("server");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A click names what is under the pointer; Ctrl+click turns it to the 4D eye, animated,
/// as one undo step.
/// In the slice view, and in Both's slice pane, a click names the cell whose section face
/// is there: a cell the hyperplane cuts.
#[test]
fn a_click_in_the_slice_names_the_cut_cell() {
    let Some(mut h) = harness("a_click_in_the_slice_names_the_cut_cell") else {
        return;
    };
    let cut = |h: &Harness<'_, ViewerApp>, c: usize| {
        let m = h.state().mesh();
        let ws: Vec<f32> = m.cells()[c]
            .iter()
            .flat_map(|&f| m.faces()[f as usize].iter())
            .map(|&v| m.vertices()[v as usize].w / m.circumradius())
            .collect();
        let h0 = h.state().state().view.slice.offset;
        ws.iter().any(|&w| w < h0) && ws.iter().any(|&w| w > h0)
    };
    for (mode, dx) in [
        (hyperarc::scene::ViewMode::Slice, 12.0),
        (hyperarc::scene::ViewMode::Both, 230.0),
    ] {
        h.state_mut().state_mut().view.slice.mode = mode;
        h.state_mut().state_mut().view.slice.offset = 0.2;
        h.run();
        let at = view(dx, 9.0);
        h.hover_at(at);
        h.run();
        click(&mut h, at, Modifiers::NONE);
        let said = h.state().status().to_owned();
        let cell: usize = said
            .strip_prefix("cell ")
            .and_then(|r| r.split(',').next())
            .and_then(|n| n.parse().ok())
            .unwrap_or_else(|| panic!("{mode:?}: a cell named: {said}"));
        assert!(cut(&h, cell), "{mode:?}: cell {cell} is cut by w = 0.2");
    }
}

/// While recording, a turn to the 4D eye adds a key of where it arrives; the glide still
/// runs, and the key's orientation is the one it reaches (the cell's centre on +w).
#[test]
fn recording_makes_a_key_of_a_turn_to_the_eye() {
    let Some(mut h) = harness("recording_makes_a_key_of_a_turn_to_the_eye") else {
        return;
    };
    h.get_by_label("Record").click();
    h.run();
    assert!(h.state().timeline().view.recording);
    let at = view(12.0, 9.0);
    h.hover_at(at);
    h.run();
    click(&mut h, at, Modifiers::COMMAND);
    let said = h.state().status().to_owned();
    let cell: usize = said
        .strip_prefix("Turning cell ")
        .and_then(|r| r.split(' ').next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("a turn to the eye: {said}"));
    for _ in 0..120 {
        h.step();
    }
    h.run();
    let keys = &h.state().state().animation.keyframes;
    assert_eq!(keys.len(), 1, "one key recorded");
    let arrived = orientation(&h);
    let key = keys[0].orientation.rot().expect("a rotation");
    assert!(
        key.approx_eq(&arrived, 1e-6),
        "the key is where the glide arrived"
    );
    // The cell's centre (the mean of its vertices, computed here) is on +w there.
    let m = h.state().mesh();
    let ids: std::collections::BTreeSet<u32> = m.cells()[cell]
        .iter()
        .flat_map(|&f| m.faces()[f as usize].iter().copied())
        .collect();
    let c = ids
        .iter()
        .map(|&v| m.vertices()[v as usize])
        .sum::<glam::Vec4>()
        / ids.len() as f32;
    let on = arrived.rotate_f32(c).normalize();
    assert!((on - glam::Vec4::W).length() < 1e-4, "centre at {on}");
}

/// Moving over the view outlines what a click there would pick: the same element the
/// click then names; leaving the view, or pressing a button, drops the outline.
#[test]
fn hovering_outlines_what_a_click_would_pick() {
    let Some(mut h) = harness("hovering_outlines_what_a_click_would_pick") else {
        return;
    };
    assert_eq!(h.state().hovered(), None);
    let at = view(12.0, 9.0);
    h.hover_at(at - egui::vec2(3.0, 0.0));
    h.run();
    h.hover_at(at);
    h.run();
    let hovered = h.state().hovered().expect("something under the pointer");
    click(&mut h, at, Modifiers::NONE);
    let said = h.state().status().to_owned();
    assert!(
        said.starts_with(&format!("{} {}", hovered.kind(), hovered.index())),
        "the click names what was outlined ({hovered:?}): {said}"
    );
    h.hover_at(view(12.0, 9.0) + egui::vec2(1.0, 1.0));
    h.run();
    assert!(h.state().hovered().is_some());
    h.hover_at(pos2(40.0, 300.0));
    h.run();
    assert_eq!(h.state().hovered(), None, "off the view: no outline");
}

#[test]
fn a_click_names_the_cell_and_ctrl_click_brings_it_to_the_eye() {
    let Some(mut h) = harness("a_click_names_the_cell_and_ctrl_click_brings_it_to_the_eye") else {
        return;
    };
    let at = view(12.0, 9.0);
    h.hover_at(at);
    h.run();
    click(&mut h, at, Modifiers::NONE);
    let said = h.state().status().to_owned();
    assert!(
        said.starts_with("cell ") && said.contains("Ctrl+click brings it"),
        "{said}"
    );
    let cell: usize = said["cell ".len()..]
        .split(',')
        .next()
        .and_then(|n| n.parse().ok())
        .expect("the cell's index");
    assert_eq!(
        orientation(&h),
        hyperarc::math::Rot4::IDENTITY,
        "a click does not turn"
    );
    assert_eq!(
        h.state().mesh().cell_mark(cell),
        hyperarc::mesh::CELL_HIGHLIGHTED,
        "the picked cell is drawn highlighted while its card is open"
    );
    // Its card: hide its type, then show all again.
    h.get_by_label("Hide its type").click();
    h.run();
    assert_eq!(
        h.state().state().view.style.cells.hidden_types,
        1,
        "the cubes hidden"
    );
    h.get_by_label("Show all cells").click();
    h.run();
    assert_eq!(h.state().state().view.style.cells.hidden_types, 0);
    // Highlight it (sticky), then hide it alone: the shown mesh marks it, and a click at
    // the same place names the cell behind it.
    h.get_by_label("Highlight").click();
    h.run();
    let index = u32::try_from(cell).expect("small");
    assert_eq!(h.state().state().view.style.marks.highlighted, vec![index]);
    assert!(
        h.state().status().contains("highlighted"),
        "{}",
        h.state().status()
    );
    assert_eq!(
        h.state().mesh().cell_mark(cell),
        hyperarc::mesh::CELL_HIGHLIGHTED
    );
    h.get_by_label("Hide it").click();
    h.run();
    assert_eq!(h.state().state().view.style.marks.hidden, vec![index]);
    assert_ne!(
        h.state().mesh().cell_mark(cell) & hyperarc::mesh::CELL_HIDDEN,
        0
    );
    click(&mut h, at, Modifiers::NONE);
    let behind = h.state().status().to_owned();
    assert!(
        behind.starts_with("cell ") && !behind.starts_with(&format!("cell {cell},")),
        "the hidden cell is not picked: {behind}"
    );
    h.get_by_label("Show all cells").click();
    h.run();
    assert!(h.state().state().view.style.marks.hidden.is_empty());
    assert_eq!(
        h.state().mesh().cell_mark(cell),
        hyperarc::mesh::CELL_HIGHLIGHTED
    );
    h.state_mut().state_mut().view.style.marks = hyperarc::scene::CellMarks::default();
    h.run();

    click(&mut h, at, Modifiers::COMMAND);
    assert!(
        h.state()
            .status()
            .starts_with(&format!("Turning cell {cell} to the 4D eye")),
        "{}",
        h.state().status()
    );
    for _ in 0..40 {
        h.step();
    }
    let mesh = hyperarc::mesh::tesseract();
    let c = hyperarc::scene::pick::centre(&mesh, hyperarc::scene::pick::Element::Cell(cell))
        .expect("cell");
    let landed = orientation(&h).rotate(c.as_dvec4()).normalize();
    assert!((landed - DVec4::W).length() < 1e-6, "on +w: {landed:?}");
    h.key_press_modifiers(Modifiers::COMMAND, egui::Key::Z);
    h.run();
    assert_eq!(
        orientation(&h),
        hyperarc::math::Rot4::IDENTITY,
        "one undo step"
    );
}

/// View from: each press brings the next cell to the 4D eye.
#[test]
fn view_from_steps_through_the_cells() {
    let Some(mut h) = harness("view_from_steps_through_the_cells") else {
        return;
    };
    let mesh = hyperarc::mesh::tesseract();
    for i in 0..2 {
        h.get_by_role_and_label(egui::accesskit::Role::Button, "cell")
            .click_accesskit();
        h.run();
        assert!(
            h.state()
                .status()
                .starts_with(&format!("Turning cell {i} to the 4D eye")),
            "{}",
            h.state().status()
        );
        for _ in 0..40 {
            h.step();
        }
        let c = hyperarc::scene::pick::centre(&mesh, hyperarc::scene::pick::Element::Cell(i))
            .expect("cell");
        let landed = orientation(&h).rotate(c.as_dvec4()).normalize();
        assert!(
            (landed - DVec4::W).length() < 1e-6,
            "cell {i} on +w: {landed:?}"
        );
    }
}

/// Clicks at `at` and renders frames until the GPU's pick has answered (the harness
/// renders only when asked, and the pick waits for rendered frames, a few, as the window
/// draws them); the click is made without `run`, which would give the pick up.
fn click_for_the_gpu(h: &mut Harness<'_, ViewerApp>, at: Pos2) -> hyperarc::app::GpuCheck {
    button(h, at, PointerButton::Primary, true, Modifiers::NONE);
    button(h, at, PointerButton::Primary, false, Modifiers::NONE);
    h.step();
    for _ in 0..12 {
        // Each rendered frame runs the paint callbacks, which carry the pick along.
        h.render().expect("render");
        h.step();
        if let Some(check) = h.state().gpu_check() {
            return check;
        }
    }
    panic!("the GPU did not answer within a dozen frames");
}

/// A click in the projection also reads the GPU's id pass at the pixel, with the frame's
/// own uniform, a few frames later and without waiting: its front-most face is the CPU
/// twin's.
#[test]
fn a_click_reads_the_gpu_id_pass_beside_the_cpu_twin() {
    let Some(mut h) = harness("a_click_reads_the_gpu_id_pass_beside_the_cpu_twin") else {
        return;
    };
    h.run();
    let check = click_for_the_gpu(&mut h, view(12.0, 9.0));
    assert!(
        check.gpu.is_some(),
        "a face under the cell's pixel: {check:?}"
    );
    assert_eq!(check.gpu, check.twin, "the GPU and the twin agree");
}

/// In the solid style the GPU reads the cell the picture draws at the click (the shrunk,
/// culled cells), and the card names that cell.
#[test]
fn a_click_on_solid_cells_is_named_by_the_cell_drawn_there() {
    let Some(mut h) = harness("a_click_on_solid_cells_is_named_by_the_cell_drawn_there") else {
        return;
    };
    {
        let style = &mut h.state_mut().state_mut().view.style;
        style.solid = true;
        style.cells.shrink = 0.8;
    }
    h.run();
    let check = click_for_the_gpu(&mut h, view(12.0, 9.0));
    assert_eq!(check.kind, hyperarc::render::IdKind::Cells);
    // The view's middle, inside the front cube: a cell is drawn there.
    let cell = check.gpu.expect("a cell is drawn at the view's middle");
    let status = h.state().status().to_owned();
    assert!(
        status.starts_with(&format!("cell {cell},")),
        "{check:?}: {status}"
    );
}

#[test]
fn a_press_is_no_motion_until_it_turns_something() {
    // The preview starts with a motion: a press, or a click to point at something, that
    // has not turned the object leaves the view drawn as it was.
    let Some(mut h) = harness("a_press_is_no_motion_until_it_turns_something") else {
        return;
    };
    let turning = |h: &Harness<'_, ViewerApp>| {
        let app = h.state();
        app.controls().turning(app.state())
    };
    let (at, to) = (view(40.0, 10.0), view(90.0, 40.0));
    h.hover_at(at);
    h.run();
    button(&h, at, PointerButton::Primary, true, Modifiers::NONE);
    h.step();
    assert!(
        h.state().controls().feedback.is_some(),
        "the press is a drag"
    );
    assert!(!turning(&h), "pressed, not moved");
    h.hover_at(to);
    h.run();
    assert!(turning(&h), "moved: the object turned");
    button(&h, to, PointerButton::Primary, false, Modifiers::NONE);
    h.run();
    assert!(!turning(&h), "released");
}

/// Types `text` into plane `plane`'s nudge and presses Enter.
fn type_in_nudge(h: &mut Harness<'_, ViewerApp>, plane: &str, text: &str) {
    h.get_by_role_and_label(egui::accesskit::Role::SpinButton, plane)
        .click();
    h.run();
    // A key at a time, as a user types: no turn is made before Enter.
    let before = orientation(h);
    for c in text.chars() {
        h.event(Event::Text(c.to_string()));
        h.run();
        assert_eq!(orientation(h), before, "typing {text}: turned at {c}");
    }
    h.key_press(egui::Key::Enter);
    h.run();
}

#[test]
fn an_angle_typed_in_a_nudge_turns_and_one_out_of_range_is_refused_in_the_status_bar() {
    let Some(mut h) = harness("an_angle_typed_in_a_nudge_turns") else {
        return;
    };
    let start = orientation(&h);
    for (typed, says) in [
        (
            "1e308",
            "xw: 1e308 is outside −360° to 360°; nothing turned.",
        ),
        ("400", "xw: 400 is outside −360° to 360°; nothing turned."),
        (
            "abc",
            "xw: \"abc\" is not an angle (degrees, −360 to 360); nothing turned.",
        ),
        (
            "inf",
            "xw: \"inf\" is not an angle (degrees, −360 to 360); nothing turned.",
        ),
    ] {
        type_in_nudge(&mut h, "xw", typed);
        assert_eq!(h.state().status(), says, "typed {typed}");
        assert!(
            orientation(&h).approx_eq(&start, 1e-12),
            "typed {typed}: nothing turned"
        );
    }
    type_in_nudge(&mut h, "xw", "30");
    let turned =
        hyperarc::math::Rot4::from_plane_angle(Plane::Xw, 30f64.to_radians()).expect("finite");
    assert!(
        orientation(&h).approx_eq(&(turned * start), 1e-9),
        "30 typed turns 30° in xw: {:?}",
        orientation(&h)
    );
}

#[test]
fn ctrl_click_on_another_element_moves_the_open_card_to_it() {
    let Some(mut h) = harness("ctrl_click_on_another_element_moves_the_open_card") else {
        return;
    };
    pick_the_middle_cell(&mut h);
    assert!(h.query_all_by_label_contains("a cube (6 faces)").count() > 0);
    // A vertex somewhere in the view, found by hovering.
    let vertex_at = a_vertex_in_the_view(&mut h);
    click(&mut h, vertex_at, Modifiers::COMMAND);
    assert!(
        h.state().status().starts_with("Turning vertex "),
        "{}",
        h.state().status()
    );
    assert!(
        h.query_by_label_contains("a cube (6 faces)").is_none(),
        "the card no longer describes the cell"
    );
    h.get_by_label_contains("on 4 edges");
}

#[test]
fn a_click_on_nothing_in_the_slice_closes_the_card_and_says_so() {
    let Some(mut h) = harness("a_click_on_nothing_in_the_slice_closes_the_card") else {
        return;
    };
    h.state_mut().state_mut().view.slice.mode = hyperarc::scene::ViewMode::Slice;
    h.run();
    pick_the_middle_cell(&mut h);
    assert!(
        h.state().status().starts_with("cell "),
        "{}",
        h.state().status()
    );
    assert!(h.query_by_label("Unfold from here").is_some(), "its card");
    // The view's bottom right, where no section is (the first-start hint keeps the top).
    let corner = view(400.0, 140.0);
    h.hover_at(corner);
    h.run();
    click(&mut h, corner, Modifiers::NONE);
    assert_eq!(h.state().status(), "Nothing is drawn there.");
    assert!(
        h.query_by_label("Unfold from here").is_none(),
        "the card closed"
    );
}

#[test]
fn the_cards_hide_and_highlight_are_undo_steps() {
    let Some(mut h) = harness("the_cards_hide_and_highlight_are_undo_steps") else {
        return;
    };
    pick_the_middle_cell(&mut h);
    h.get_by_label("Highlight").click();
    h.run();
    h.get_by_label("Hide it").click();
    h.run();
    let marks = |h: &Harness<'_, ViewerApp>| h.state().state().view.style.marks.clone();
    assert_eq!(
        (marks(&h).hidden.len(), marks(&h).highlighted.len()),
        (1, 1)
    );
    h.key_press_modifiers(Modifiers::COMMAND, egui::Key::Z);
    h.run();
    assert_eq!(
        (marks(&h).hidden.len(), marks(&h).highlighted.len()),
        (0, 1)
    );
    assert_eq!(
        h.state().status(),
        "Undid a change of the cells shown (now 0 hidden, 1 highlighted)."
    );
    h.key_press_modifiers(Modifiers::COMMAND, egui::Key::Z);
    h.run();
    assert_eq!(
        (marks(&h).hidden.len(), marks(&h).highlighted.len()),
        (0, 0)
    );
    h.key_press_modifiers(Modifiers::COMMAND | Modifiers::SHIFT, egui::Key::Z);
    h.run();
    assert_eq!(
        (marks(&h).hidden.len(), marks(&h).highlighted.len()),
        (0, 1)
    );
}

#[test]
fn styles_clear_marks_is_an_undo_step_and_says_what_it_did() {
    let Some(mut h) = harness("styles_clear_marks_is_an_undo_step") else {
        return;
    };
    pick_the_middle_cell(&mut h);
    h.get_by_label("Highlight").click();
    h.run();
    h.get_by_label("Hide it").click();
    h.run();
    let marks = |h: &Harness<'_, ViewerApp>| {
        let m = &h.state().state().view.style.marks;
        (m.hidden.len(), m.highlighted.len())
    };
    assert_eq!(marks(&h), (1, 1));
    common::ui::open_section(&mut h, "Style");
    h.get_by_label("Clear marks").click_accesskit();
    h.run();
    assert_eq!(marks(&h), (0, 0));
    assert_eq!(
        h.state().status(),
        "Marks cleared: 1 shown again, 1 no longer highlighted (Ctrl+Z brings them back)."
    );
    h.key_press_modifiers(Modifiers::COMMAND, egui::Key::Z);
    h.run();
    assert_eq!(marks(&h), (1, 1), "Ctrl+Z brings both marks back");
}

#[test]
fn an_error_toast_keeps_clear_of_the_open_card() {
    let Some(mut h) = harness("an_error_toast_keeps_clear_of_the_open_card") else {
        return;
    };
    let at = view(12.0, 9.0);
    h.hover_at(at);
    h.run();
    click(&mut h, at, Modifiers::NONE);
    // An error the user caused: an animation file that is not there.
    h.state_mut().state_mut().animation_path = "/nonexistent/keys.json".to_owned();
    h.state_mut().apply(hyperarc::ui::Action::Timeline(
        hyperarc::ui::TimelineAction::Open,
    ));
    h.run();
    let said = h.state().status().to_owned();
    assert!(said.starts_with("Not opened"), "{said}");
    let card = h.get_by_label_contains("a cube (6 faces)").rect();
    let buttons: Vec<egui::Rect> = ["To the eye", "Highlight", "Hide it", "Show all cells"]
        .iter()
        .map(|b| h.get_by_label(b).rect())
        .collect();
    // The toast: the message's label that is not in the status bar (at the window's foot).
    let toast = h
        .get_all_by_label(&said)
        .map(|n| n.rect())
        .find(|r| r.bottom() < 700.0)
        .expect("the toast");
    for r in buttons.iter().chain([&card]) {
        assert!(!toast.intersects(*r), "toast {toast:?} covers {r:?}");
    }
    // And the card's buttons still act.
    h.get_by_label("Hide it").click();
    h.run();
    assert_eq!(h.state().state().view.style.marks.hidden.len(), 1);
}

#[test]
fn the_toast_goes_beside_the_card_or_below_it_never_over_it() {
    use egui::{Rect, pos2 as p};
    let view = Rect::from_min_max(p(360.0, 30.0), p(1200.0, 770.0));
    // No card: centred at the top, 560 wide.
    let (at, w) = hyperarc::ui::toast_place(view, None);
    assert_eq!((at, w), (p(500.0, 42.0), 560.0));
    // A card at the top left: beside it, as wide as the room (1200 - 12 - 804).
    let card = Rect::from_min_max(p(372.0, 42.0), p(792.0, 300.0));
    let (at, w) = hyperarc::ui::toast_place(view, Some(card));
    assert_eq!((at, w), (p(804.0, 42.0), 384.0));
    // A narrow view: no room beside, so below the card.
    let narrow = Rect::from_min_max(p(360.0, 30.0), p(900.0, 770.0));
    let (at, w) = hyperarc::ui::toast_place(narrow, Some(card));
    assert_eq!((at, w), (p(376.0, 312.0), 508.0));
    // A card far enough left of the centred toast: the toast stays centred.
    let small = Rect::from_min_max(p(372.0, 42.0), p(480.0, 100.0));
    assert_eq!(
        hyperarc::ui::toast_place(view, Some(small)).0,
        p(500.0, 42.0)
    );
}

/// In the projection, where the GPU is asked too, a click on nothing closes the card and
/// says so, once the GPU agrees that nothing is drawn there (it used to say nothing).
#[test]
fn a_click_on_nothing_in_the_projection_says_so() {
    let Some(mut h) = harness("a_click_on_nothing_in_the_projection_says_so") else {
        return;
    };
    pick_the_middle_cell(&mut h);
    assert!(h.query_by_label("Unfold from here").is_some(), "its card");
    // Which coordinates its numbers are in, named on the card.
    h.get_by_label(
        "Coordinates: the shown object's own units, before the turn and before the \
         view scales it to unit circumradius.",
    );
    assert!(
        h.state().status().contains("centre (x "),
        "{}",
        h.state().status()
    );
    // The bottom right: the first-start hint keeps the top.
    let corner = view(400.0, 140.0);
    h.hover_at(corner);
    h.run();
    let check = click_for_the_gpu(&mut h, corner);
    assert_eq!((check.gpu, check.twin), (None, None), "nothing there");
    h.run();
    assert_eq!(h.state().status(), "Nothing is drawn there.");
    assert!(
        h.query_by_label("Unfold from here").is_none(),
        "the card closed"
    );
}

/// Gold pixels of the picked vertex's or edge's outline (255, 204, 64) in the window.
fn outline_gold(h: &mut Harness<'_, ViewerApp>) -> usize {
    let img = h.render().expect("render");
    img.as_raw()
        .chunks(4)
        .filter(|p| p[0] > 235 && (180..=225).contains(&p[1]) && p[2] < 110)
        .count()
}

/// A picked vertex keeps a gold ring while its card is open, with the pointer gone from
/// it (a cell shows gold in the picture; a vertex or an edge had only the hover's cyan).
#[test]
fn a_picked_vertex_keeps_a_gold_ring_while_its_card_is_open() {
    let Some(mut h) = harness("a_picked_vertex_keeps_a_gold_ring") else {
        return;
    };
    h.state_mut().state_mut().display.hint_dismissed = true;
    h.run();
    let vertex_at = a_vertex_in_the_view(&mut h);
    // The pointer away, in the side panel: nothing hovered.
    h.hover_at(pos2(100.0, 700.0));
    h.run();
    let before = outline_gold(&mut h);
    h.hover_at(vertex_at);
    h.run();
    click(&mut h, vertex_at, Modifiers::NONE);
    h.hover_at(pos2(100.0, 700.0));
    h.run();
    assert!(h.state().hovered().is_none());
    let ring = outline_gold(&mut h);
    assert!(
        ring > before + 40,
        "a gold ring: {ring} gold pixels against {before}"
    );
    h.get_by_label("Close").click();
    h.run();
    assert!(outline_gold(&mut h) <= before, "gone with the card");
    // A picked cell stands out from a highlighted one: the same cell highlighted by
    // hand, then picked.
    let at = view(12.0, 9.0);
    h.hover_at(at);
    h.run();
    click(&mut h, at, Modifiers::NONE);
    h.get_by_label("Highlight").click();
    h.run();
    h.get_by_label("Close").click();
    h.hover_at(pos2(100.0, 700.0));
    h.run();
    let highlighted = outline_gold(&mut h);
    h.hover_at(at);
    h.run();
    click(&mut h, at, Modifiers::NONE);
    h.hover_at(pos2(100.0, 700.0));
    h.run();
    let picked = outline_gold(&mut h);
    assert!(
        picked > highlighted + 200,
        "the picked cell's outline: {picked} gold pixels against {highlighted}"
    );
}

/// Nothing is hovered, and no outline drawn, through a window over the view (help).
#[test]
fn nothing_is_hovered_through_the_help_window() {
    let Some(mut h) = harness("nothing_is_hovered_through_the_help_window") else {
        return;
    };
    h.key_press(egui::Key::F1);
    h.run();
    // The window's node holds the whole window: points of the view inside it.
    let window = h.get_by_label("Hyperarc controls").rect();
    let under: Vec<Pos2> = (0..30)
        .flat_map(|i| (0..15).map(move |j| (i, j)))
        .map(|(i, j)| {
            pos2(
                400.0 + 12.0 * i as f32,
                window.top() + 40.0 + 12.0 * j as f32,
            )
        })
        .filter(|p| window.shrink(8.0).contains(*p))
        .collect();
    assert!(
        !under.is_empty(),
        "the window lies over the view: {window:?}"
    );
    h.key_press(egui::Key::F1);
    h.run();
    assert!(h.query_by_label("Hyperarc controls").is_none(), "closed");
    let over_element: Vec<Pos2> = under
        .into_iter()
        .filter(|&p| {
            h.hover_at(p);
            h.run();
            h.state().hovered().is_some()
        })
        .collect();
    assert!(!over_element.is_empty(), "some of them are over the object");
    h.key_press(egui::Key::F1);
    h.run();
    h.get_by_label("Hyperarc controls");
    for p in over_element {
        h.hover_at(p);
        h.run();
        assert_eq!(
            h.state().hovered(),
            None,
            "hovered through the window at {p:?}"
        );
    }
}

/// Marks name cells by number: opened on another mesh they would mark unrelated cells, so
/// they are cleared, and said with the open. A scene's marks come with its mesh and stay.
#[test]
fn another_mesh_clears_the_marks_and_a_scene_keeps_its_own() {
    let Some(mut h) = harness("another_mesh_clears_the_marks") else {
        return;
    };
    {
        let marks = &mut h.state_mut().state_mut().view.style.marks;
        (marks.hidden, marks.highlighted) = (vec![2], vec![1, 5]);
    }
    h.run();
    // The scene as it is now, marks and all, for later.
    let dir = std::env::temp_dir().join(format!("hyperarc-marks-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let scene = dir.join("marked.json");
    hyperarc::files::save_scene(&scene, &h.state().state().scene()).expect("saved");
    h.state_mut().open_target("24-cell");
    h.run();
    let marks = &h.state().state().view.style.marks;
    assert!(!marks.any(), "cleared: {marks:?}");
    let said = h.state().status();
    assert!(
        said.ends_with(
            "The last mesh's marks (1 hidden, 2 highlighted) are cleared: their numbers name \
             other cells here."
        ),
        "{said}"
    );
    assert!(said.contains("24-cell"), "said with the open: {said}");
    // The scene brings the tesseract back with its own marks.
    h.state_mut().open_target(scene.to_str().expect("utf-8"));
    h.run();
    assert_eq!(h.state().mesh().cells().len(), 8);
    let marks = &h.state().state().view.style.marks;
    assert_eq!(
        (marks.hidden.clone(), marks.highlighted.clone()),
        (vec![2], vec![1, 5])
    );
}

/// Undo never puts one mesh's marks on another: the card's steps go with the marks they
/// made, and a step that brings a mesh back (Reset's) brings its own marks with it.
#[test]
fn undo_keeps_each_meshs_marks_on_that_mesh() {
    use hyperarc::app::Action;
    let Some(mut h) = harness("undo_keeps_each_meshs_marks_on_that_mesh") else {
        return;
    };
    // Cell 3 highlighted, then the middle cell by the card: its undo step holds cell 3.
    h.state_mut().state_mut().view.style.marks.highlighted = vec![3];
    h.run();
    pick_the_middle_cell(&mut h);
    h.get_by_label("Highlight").click();
    h.run();
    assert_eq!(h.state().state().view.style.marks.highlighted.len(), 2);
    h.state_mut().open_target("24-cell");
    h.run();
    assert!(!h.state().state().view.style.marks.any(), "cleared");
    h.state_mut().apply(Action::Undo);
    h.run();
    assert!(
        !h.state().state().view.style.marks.any(),
        "the tesseract's highlight not put on the 24-cell"
    );
    // On the 24-cell, a mark; Reset goes to the tesseract and clears it; Ctrl+Z brings the
    // 24-cell back with its mark.
    h.state_mut().state_mut().view.style.marks.highlighted = vec![7];
    h.run();
    h.get_by_label("Reset to defaults").click_accesskit();
    h.run();
    assert_eq!(h.state().mesh().cells().len(), 8, "{}", h.state().status());
    h.state_mut().apply(Action::Undo);
    h.run();
    assert_eq!(h.state().mesh().cells().len(), 24, "{}", h.state().status());
    assert_eq!(h.state().state().view.style.marks.highlighted, vec![7]);
}
