//! The slice offset as a keyframed channel: through every key, C¹ at the inner keys,
//! straight for a two-key sweep, eased with the orientation, saved and read back; the
//! window's Sweep button makes and plays it; an exported sweep shows the slice moving.

use crate::common;

use egui_kittest::kittest::Queryable;
use hyperarc::anim::{Animation, Interpolation, Keyframe, Player};
use hyperarc::app::Action;
use hyperarc::math::{Plane, Rot4};
use hyperarc::ui::TimelineAction;

fn key(t: f64, deg: f64, h: Option<f64>) -> Keyframe {
    let mut k = Keyframe::new(
        t,
        Rot4::from_plane_angle(Plane::Xw, deg.to_radians()).expect("finite"),
    );
    k.slice_offset = h;
    k
}

fn offsets(keys: Vec<Keyframe>) -> Player {
    Player::new(&Animation::new(Interpolation::CatmullRom, keys)).expect("valid")
}

#[test]
fn the_offset_passes_through_each_key_and_is_c1_between() {
    let p = offsets(vec![
        key(0.0, 0.0, Some(-0.8)),
        key(1.0, 20.0, Some(0.1)),
        key(2.5, 40.0, Some(0.3)),
        key(3.0, 50.0, Some(-0.2)),
    ]);
    for (t, h) in [(0.0, -0.8), (1.0, 0.1), (2.5, 0.3), (3.0, -0.2)] {
        let got = p.frame(t).slice_offset.expect("keyed");
        assert!((f64::from(got) - h).abs() < 1e-6, "t = {t}: {got} vs {h}");
    }
    // One-sided slopes (per unit of each segment's local parameter) agree at the inner keys.
    let d = 1e-4;
    for (t, before, after) in [(1.0, 1.0, 1.5), (2.5, 1.5, 0.5)] {
        let h = |x: f64| f64::from(p.frame(x).slice_offset.expect("keyed"));
        let left = (h(t) - h(t - d)) / d * before;
        let right = (h(t + d) - h(t)) / d * after;
        assert!((left - right).abs() < 1e-2, "t = {t}: {left} vs {right}");
    }
}

#[test]
fn a_two_key_sweep_is_straight_and_keys_without_offsets_drive_nothing() {
    let p = offsets(vec![key(0.0, 30.0, Some(-1.0)), key(4.0, 30.0, Some(1.0))]);
    for i in 0..=8 {
        let t = f64::from(i) * 0.5;
        let h = f64::from(p.frame(t).slice_offset.expect("keyed"));
        assert!((h - (-1.0 + t / 2.0)).abs() < 1e-6, "t = {t}: {h}");
    }
    let plain = offsets(vec![key(0.0, 0.0, None), key(1.0, 10.0, None)]);
    assert_eq!(plain.frame(0.5).slice_offset, None);
}

#[test]
fn easing_bends_the_offset_with_the_orientation() {
    let mut a = key(0.0, 0.0, Some(-1.0));
    a.ease_out = 1.0;
    let p = offsets(vec![a, key(1.0, 60.0, Some(1.0))]);
    // Leaving at rest: a tenth of the way in, far less than a tenth of the travel.
    let h = f64::from(p.frame(0.1).slice_offset.expect("keyed"));
    assert!(h + 1.0 < 0.1 * 2.0 * 0.5, "{h}");
}

#[test]
fn the_offset_is_saved_and_read_back_and_a_bad_one_refused() {
    let anim = Animation::new(
        Interpolation::Slerp,
        vec![key(0.0, 0.0, Some(-0.25)), key(1.0, 10.0, Some(0.5))],
    );
    let text = anim.to_json().expect("json");
    assert!(text.contains("\"slice_offset\": -0.25"), "{text}");
    assert_eq!(Animation::from_json(&text).expect("reads"), anim);
    let bad = text.replace("\"slice_offset\": 0.5", "\"slice_offset\": 1e9");
    let e = Animation::from_json(&bad)
        .expect_err("out of range")
        .to_string();
    assert!(e.contains("keyframe 1: slice_offset"), "{e}");
}

#[test]
fn the_sweep_button_makes_and_plays_the_slice_movie() {
    let Some(mut h) = common::ui::harness(
        "the_sweep_button_makes_and_plays_the_slice_movie",
        [1280.0, 800.0],
    ) else {
        return;
    };
    common::ui::open_all_sections(&mut h);
    h.get_by_label("Sweep h across the object")
        .click_accesskit();
    // It plays, so the app keeps repainting: a few frames, not "until it settles".
    h.run_steps(3);
    let app = h.state();
    assert_eq!(app.state().animation.keyframes.len(), 2);
    assert!(app.timeline().view.playing, "it plays");
    assert_eq!(
        app.state().view.slice.mode,
        hyperarc::scene::ViewMode::Slice
    );
    let (a, b) = (
        app.state().animation.keyframes[0]
            .slice_offset
            .expect("keyed"),
        app.state().animation.keyframes[1]
            .slice_offset
            .expect("keyed"),
    );
    // The tesseract at the identity spans w = −½..½.
    assert!(a < -0.5 && b > 0.5, "{a} .. {b}");
    // Half way, the view shows the middle of the sweep.
    h.state_mut()
        .apply(Action::Timeline(TimelineAction::TogglePlay));
    let player = Player::new(&h.state().state().animation).expect("valid");
    let mid = player.frame(3.0).slice_offset.expect("keyed");
    assert!(mid.abs() < 1e-6, "{mid}");
    // Undo takes the sweep back.
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    h.run_steps(3);
    assert!(h.state().state().animation.keyframes.is_empty());
}

#[test]
fn a_sweep_keeps_the_users_keys_one_click_from_coming_back() {
    let Some(mut h) = common::ui::harness(
        "a_sweep_keeps_the_users_keys_one_click_from_coming_back",
        [1280.0, 800.0],
    ) else {
        return;
    };
    common::ui::open_all_sections(&mut h);
    // Three keys of the user's.
    for t in [0.0, 1.0, 2.0] {
        h.state_mut()
            .apply(Action::Timeline(TimelineAction::Scrub(t)));
        h.state_mut()
            .apply(Action::Timeline(TimelineAction::AddKey));
    }
    h.run();
    let mine = h.state().state().animation.clone();
    assert_eq!(mine.keyframes.len(), 3);
    h.get_by_label("Sweep h across the object")
        .click_accesskit();
    h.run_steps(3);
    assert_eq!(h.state().state().animation.keyframes.len(), 2, "the sweep");
    // The status bar says the keys are kept, and how to bring them back.
    assert!(
        h.state().status().contains("Your 3 key(s) are kept"),
        "{}",
        h.state().status()
    );
    h.get_by_label("Put back the animation the sweep replaced")
        .click_accesskit();
    h.run_steps(3);
    assert_eq!(h.state().state().animation, mine);
    assert_eq!(
        h.state().status(),
        "Put back the animation the sweep replaced."
    );
    assert!(
        h.query_by_label("Put back the animation the sweep replaced")
            .is_none()
    );
}

#[test]
fn an_exported_sweep_shows_the_section_moving() {
    if common::gpu::gpu_or_skip("an_exported_sweep_shows_the_section_moving").is_none() {
        return;
    }
    let dir = std::env::temp_dir().join(format!("hyperarc-sweep-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("dir");
    let mut anim = Animation::new(
        Interpolation::Slerp,
        vec![key(0.0, 30.0, Some(-0.9)), key(2.0, 30.0, Some(0.9))],
    );
    anim.mesh = Some("24-cell".into());
    anim.slice = Some(hyperarc::scene::SliceSettings {
        mode: hyperarc::scene::ViewMode::Slice,
        ..Default::default()
    });
    let file = dir.join("sweep.anim.json");
    std::fs::write(&file, anim.to_json().expect("json")).expect("write");
    let frames = dir.join("frames");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_hyperarc"))
        .args([
            "animate",
            file.to_str().expect("utf-8"),
            "--fps",
            "2",
            "--width",
            "160",
            "--height",
            "120",
            "--quiet",
            "--out",
        ])
        .arg(&frames)
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let lit = |i: usize| {
        let img = image::open(frames.join(format!("frame_{i:05}.png")))
            .expect("frame")
            .to_rgba8();
        img.pixels()
            .filter(|p| p.0[..3].iter().any(|&c| c > 40))
            .count()
    };
    // Near the ends the section is small; in the middle it is the largest.
    let (first, middle, last) = (lit(0), lit(2), lit(4));
    assert!(
        middle > 2 * first.max(last).max(1),
        "{first} {middle} {last}"
    );
    assert!(middle > 2000, "{middle}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_retina_hides_the_hyperplanes_controls_and_keys_no_offset() {
    let Some(mut h) = common::ui::harness(
        "the_retina_hides_the_hyperplanes_controls_and_keys_no_offset",
        [1280.0, 800.0],
    ) else {
        return;
    };
    common::ui::open_section(&mut h, "Slice");
    assert!(h.query_by_label("Sweep h across the object").is_some());
    h.state_mut().state_mut().view.slice.mode = hyperarc::scene::ViewMode::Retina;
    h.run();
    assert!(
        h.query_by_label("Sweep h across the object").is_none(),
        "no sweep: no hyperplane cuts the retina"
    );
    assert!(h.query_by_label_contains("offset h").is_none());
    assert!(
        h.query_by_label("The retina sees the whole object: no hyperplane cuts it.")
            .is_some()
    );
    // [ and ] move no hyperplane there, and say so.
    h.key_press(egui::Key::CloseBracket);
    h.run();
    assert_eq!(h.state().state().view.slice.offset, 0.0);
    assert_eq!(
        h.state().status(),
        "The retina has no hyperplane: [ and ] move it in the other modes."
    );
    // A key made in the retina carries no slice offset, which would move a hyperplane
    // that is not shown.
    h.state_mut()
        .apply(Action::Timeline(TimelineAction::AddKey));
    h.run();
    let keys = &h.state().state().animation.keyframes;
    assert_eq!(keys.len(), 1);
    assert_eq!(keys[0].slice_offset, None);
}
