//! The timeline through the real app under egui_kittest: add keys with K and the button,
//! play, scrub the ruler, retime a marker, select several, copy and paste, undo and redo,
//! the playback policy (a turn pauses), ghosts, and a short GIF export from the dialog.

use crate::common;

use egui::{Event, Modifiers, PointerButton, Pos2, pos2};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use hyperarc::app::{Action, ViewerApp};
use hyperarc::math::{Plane, Rot4};
use hyperarc::ui::TimelineAction;

fn harness(test: &str) -> Option<Harness<'static, ViewerApp>> {
    common::ui::harness(test, [1280.0, 800.0])
}

fn tmp(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("hyperarc-ui-timeline-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir.join(name)
}

fn click_at(h: &mut Harness<'_, ViewerApp>, pos: Pos2, modifiers: Modifiers) {
    h.event(Event::ModifiersChanged(modifiers));
    h.hover_at(pos);
    h.step();
    for pressed in [true, false] {
        h.event(Event::PointerButton {
            pos,
            button: PointerButton::Primary,
            pressed,
            modifiers,
        });
        h.step();
    }
    h.event(Event::ModifiersChanged(Modifiers::NONE));
    h.step();
}

fn drag_path(h: &mut Harness<'_, ViewerApp>, from: Pos2, to: Pos2) {
    h.hover_at(from);
    h.step();
    h.event(Event::PointerButton {
        pos: from,
        button: PointerButton::Primary,
        pressed: true,
        modifiers: Modifiers::NONE,
    });
    h.step();
    for k in 1..=6 {
        let t = k as f32 / 6.0;
        h.hover_at(from + (to - from) * t);
        h.step();
    }
    h.event(Event::PointerButton {
        pos: to,
        button: PointerButton::Primary,
        pressed: false,
        modifiers: Modifiers::NONE,
    });
    h.step();
    h.step();
}

/// The ruler's x for time `t`, from its drawn layout: 8 px margins, span as the panel
/// computes it (the animation's end × 1.15 + 1, at least 5 s).
fn ruler_x(h: &Harness<'_, ViewerApp>, t: f64) -> (f32, f32) {
    let r = h.get_by_label("timeline ruler").rect();
    let anim = &h.state().state().animation;
    let span = (anim.end().max(h.state().timeline().view.playhead) * 1.15 + 1.0).max(5.0);
    (
        r.left() + 8.0 + (r.width() - 16.0) * (t / span) as f32,
        r.top() + 14.0,
    )
}

fn turn(h: &mut Harness<'_, ViewerApp>, key: egui::Key, times: usize) {
    for _ in 0..times {
        h.key_press(key);
        h.step();
    }
}

#[test]
fn author_play_scrub_undo_and_export_a_gif() {
    let Some(mut h) = harness("author_play_scrub_undo_and_export_a_gif") else {
        return;
    };
    // Key 1 at 0 s with K; the playhead then moves a second on.
    let k0 = h.state().state().orientation();
    h.key_press(egui::Key::K);
    h.run();
    assert_eq!(h.state().state().animation.keyframes.len(), 1);
    assert_eq!(h.state().timeline().view.playhead, 1.0);
    // Turn 30° in xw (D steps 5°, x toward w), then key 2 with the button.
    turn(&mut h, egui::Key::D, 6);
    let k1 = h.state().state().orientation();
    let want = Rot4::from_plane_angle(Plane::Xw, 30f64.to_radians()).expect("plane") * k0;
    assert!(k1.approx_eq(&want, 1e-9));
    h.get_by_label("Add key (K)").click();
    h.run();
    let keys = h.state().state().animation.keyframes.clone();
    assert_eq!(keys.len(), 2);
    assert_eq!((keys[0].time, keys[1].time), (0.0, 1.0));
    assert!(keys[0].rot().expect("rot").approx_eq(&k0, 1e-12));
    assert!(keys[1].rot().expect("rot").approx_eq(&k1, 1e-12));

    // Scrub: a click on the ruler at 0.5 s shows the slerp midpoint (the default method).
    let (x, y) = ruler_x(&h, 0.5);
    click_at(&mut h, pos2(x, y + 12.0), Modifiers::NONE);
    let t = h.state().timeline().view.playhead;
    assert!((t - 0.5).abs() < 0.01, "playhead at {t}");
    let mid = k0.slerp(k1, t);
    assert!(h.state().state().orientation().approx_eq(&mid, 1e-9));

    // Play from the start: each step is 0.1 s (the app clamps dt), so after 3 steps the
    // playhead is near 0.3 s and the view between the keys.
    h.state_mut()
        .apply(Action::Timeline(TimelineAction::Scrub(0.0)));
    h.key_press(egui::Key::P);
    for _ in 0..3 {
        h.step();
    }
    assert!(h.state().timeline().view.playing);
    let t = h.state().timeline().view.playhead;
    assert!(t > 0.15 && t < 0.45, "playhead {t}");
    assert!(
        h.state()
            .state()
            .orientation()
            .approx_eq(&k0.slerp(k1, t), 1e-9)
    );
    // The policy: turning the view pauses playback, and the timeline says so.
    h.key_press(egui::Key::Q);
    h.step();
    h.step();
    assert!(!h.state().timeline().view.playing);
    assert!(h.state().timeline().view.message.contains("paused"));

    // Retime key 2 by dragging its marker from 1 s to about 2 s.
    let (x1, y1) = ruler_x(&h, 1.0);
    let (x2, _) = ruler_x(&h, 2.0);
    drag_path(&mut h, pos2(x1, y1), pos2(x2, y1));
    let t1 = h.state().state().animation.keyframes[1].time;
    // Dropped by eye near 2 s, it lands on 2 s: times snap to 0.05 s.
    assert!((t1 - 2.0).abs() < 1e-12, "retimed to {t1}");
    // Said where the user looks.
    assert_eq!(
        h.state().status(),
        format!("Key moved from 1.00 s to {t1:.2} s (Ctrl+Z takes it back).")
    );

    // Undo: first the retime, then the added key; redo brings the key back.
    let cmd_z = |h: &mut Harness<'_, ViewerApp>, shift: bool| {
        let m = if shift {
            Modifiers::COMMAND | Modifiers::SHIFT
        } else {
            Modifiers::COMMAND
        };
        h.key_press_modifiers(m, egui::Key::Z);
        h.step();
        h.step();
    };
    // One history, newest first: the retime, the Q turn, then key 2.
    cmd_z(&mut h, false);
    assert_eq!(h.state().state().animation.keyframes[1].time, 1.0);
    let before_q = h.state().state().orientation();
    cmd_z(&mut h, false);
    assert!(!h.state().state().orientation().approx_eq(&before_q, 1e-6));
    cmd_z(&mut h, false);
    assert_eq!(h.state().state().animation.keyframes.len(), 1);
    cmd_z(&mut h, true);
    assert_eq!(h.state().state().animation.keyframes.len(), 2);

    // Select both (Shift-click), copy, paste at 3 s: four keys, spacing kept.
    let (xa, ya) = ruler_x(&h, 0.0);
    click_at(&mut h, pos2(xa, ya), Modifiers::NONE);
    let (xb, yb) = ruler_x(&h, 1.0);
    click_at(&mut h, pos2(xb, yb), Modifiers::SHIFT);
    assert_eq!(h.state().timeline().view.selected.len(), 2);
    h.get_by_label("Copy").click_accesskit();
    h.run();
    assert_eq!(h.state().timeline().view.message, "Copied 2 key(s).");
    h.state_mut()
        .apply(Action::Timeline(TimelineAction::Scrub(3.0)));
    h.get_by_label("Paste").click_accesskit();
    h.run();
    let times: Vec<f64> = h
        .state()
        .state()
        .animation
        .keyframes
        .iter()
        .map(|k| k.time)
        .collect();
    assert_eq!(
        times,
        vec![0.0, 1.0, 3.0, 4.0],
        "{}",
        h.state().timeline().view.message
    );
    h.get_by_label("Delete").click();
    h.run();
    assert_eq!(h.state().state().animation.keyframes.len(), 2);

    // Ghosts: the neighbouring keys are drawn, and the picture changes.
    h.state_mut()
        .apply(Action::Timeline(TimelineAction::Scrub(0.5)));
    h.get_by_label("Ghosts").click();
    h.run();
    assert_eq!(h.state().timeline().ghost_rots(h.state().state()).len(), 2);

    // Export a short GIF through the dialog.
    let gif = tmp("ui.gif");
    let _ = std::fs::remove_file(&gif);
    h.get_by_label("Export…").click();
    h.run();
    {
        let e = h.state_mut().export_settings_mut();
        e.path = gif.display().to_string();
        e.width = 96;
        e.height = 64;
        e.fps = 10.0;
    }
    h.run();
    h.get_by_label("Start export").click();
    h.step();
    let start = std::time::Instant::now();
    while h.state().exporting() {
        assert!(start.elapsed().as_secs() < 120, "export did not finish");
        std::thread::sleep(std::time::Duration::from_millis(50));
        h.step();
    }
    let status = h.state().export_status().to_owned();
    assert_eq!(
        status,
        format!("Exported 11 frames to {}.", gif.display()),
        "names the absolute path"
    );
    h.run();
    h.get_by_label("Open folder");
    use image::AnimationDecoder;
    let frames = image::codecs::gif::GifDecoder::new(std::io::BufReader::new(
        std::fs::File::open(&gif).expect("the GIF"),
    ))
    .expect("a GIF")
    .into_frames()
    .collect_frames()
    .expect("frames");
    assert_eq!(frames.len(), 11, "0 to 1 s at 10 fps, inclusive");
    assert_eq!(frames[0].buffer().dimensions(), (96, 64));
}

#[test]
fn export_can_be_cancelled_and_writes_nothing() {
    let Some(mut h) = harness("export_can_be_cancelled_and_writes_nothing") else {
        return;
    };
    h.key_press(egui::Key::K);
    h.run();
    // The playhead moves first: scrubbing shows the animation's pose there.
    h.state_mut()
        .apply(Action::Timeline(TimelineAction::Scrub(60.0)));
    turn(&mut h, egui::Key::T, 4);
    h.key_press(egui::Key::K);
    h.run();
    let gif = tmp("cancelled.gif");
    let _ = std::fs::remove_file(&gif);
    h.get_by_label("Export…").click();
    h.run();
    {
        let e = h.state_mut().export_settings_mut();
        e.path = gif.display().to_string();
        (e.width, e.height, e.fps) = (64, 48, 30.0);
    }
    h.run();
    h.get_by_label("Start export").click();
    h.step();
    // The UI keeps running while the worker renders: the progress bar and Cancel show.
    let start = std::time::Instant::now();
    while h.state().exporting() && start.elapsed().as_secs() < 2 {
        h.step();
    }
    assert!(
        h.state().exporting(),
        "1800 frames should take longer than 2 s"
    );
    h.get_by_label("Cancel").click();
    h.step();
    while h.state().exporting() {
        assert!(
            start.elapsed().as_secs() < 60,
            "cancel did not stop the export"
        );
        std::thread::sleep(std::time::Duration::from_millis(20));
        h.step();
    }
    assert!(
        h.state().export_status().starts_with("Cancelled"),
        "{}",
        h.state().export_status()
    );
    assert!(!gif.exists());
}

#[test]
fn bad_animation_files_leave_the_open_animation() {
    let Some(mut h) = harness("bad_animation_files_leave_the_open_animation") else {
        return;
    };
    h.key_press(egui::Key::K);
    h.run();
    let before = h.state().state().animation.clone();
    let path = tmp("bad.json");
    for text in [
        "{\"version\": 1, \"keyframes\": [",
        "{\"version\": 99, \"keyframes\": []}",
        "\u{0}\u{1}",
    ] {
        std::fs::write(&path, text).expect("write");
        h.state_mut().state_mut().animation_path = path.display().to_string();
        h.get_by_label("Open animation").click();
        h.run();
        assert_eq!(h.state().state().animation, before, "{text:?}");
        assert!(
            h.state().timeline().view.message.starts_with("Not opened"),
            "{}",
            h.state().timeline().view.message
        );
    }
    // Save, then open the saved file: the same keys.
    let good = tmp("good.json");
    h.state_mut().state_mut().animation_path = good.display().to_string();
    h.get_by_label("Save animation").click();
    h.run();
    h.get_by_label("New animation").click();
    h.run();
    assert!(h.state().state().animation.keyframes.is_empty());
    h.get_by_label("Open animation").click();
    h.run();
    assert_eq!(h.state().state().animation.keyframes, before.keyframes);
}

#[test]
fn autosave_writes_edits_and_a_new_app_recovers_them() {
    let Some(mut h) = harness("autosave_writes_edits_and_a_new_app_recovers_them") else {
        return;
    };
    let path = tmp("autosave.json");
    let _ = std::fs::remove_file(&path);
    h.state_mut().set_autosave_path(Some(path.clone()));
    h.key_press(egui::Key::K);
    h.run();
    assert!(!path.exists(), "not before its time");
    // By the clock, not by frames: one frame after AUTOSAVE_SECONDS hands the write to
    // its thread, however few frames came before.
    std::thread::sleep(std::time::Duration::from_secs_f64(
        hyperarc::app::AUTOSAVE_SECONDS + 0.1,
    ));
    h.step();
    let start = std::time::Instant::now();
    let saved = loop {
        match hyperarc::files::load_animation(&path) {
            Ok(a) if !a.keyframes.is_empty() => break a,
            _ if start.elapsed().as_secs() < 5 => {
                std::thread::sleep(std::time::Duration::from_millis(20))
            }
            other => panic!("not autosaved within 5 s of its deadline: {other:?}"),
        }
    };
    assert_eq!(saved.keyframes, h.state().state().animation.keyframes);
    // Losing focus writes at once: the second key reaches the file with no frame after
    // the one that lost focus.
    h.key_press(egui::Key::K);
    h.input_mut().events.push(egui::Event::WindowFocused(false));
    h.step();
    let start = std::time::Instant::now();
    let saved = loop {
        match hyperarc::files::load_animation(&path) {
            Ok(a) if a.keyframes.len() == 2 => break a,
            _ if start.elapsed().as_secs() < 5 => {
                std::thread::sleep(std::time::Duration::from_millis(20))
            }
            other => panic!("focus loss did not write the autosave: {other:?}"),
        }
    };
    assert_eq!(saved.keyframes, h.state().state().animation.keyframes);
    let Some(mut h2) = harness("autosave recovery") else {
        return;
    };
    assert!(h2.state().state().animation.keyframes.is_empty());
    h2.state_mut().set_autosave_path(Some(path));
    h2.run();
    assert_eq!(h2.state().state().animation.keyframes, saved.keyframes);
    assert!(h2.state().timeline().view.message.contains("Recovered"));
    // The recovery can be refused: the animation saved with the settings comes back.
    h2.get_by_label("Discard the recovered animation").click();
    h2.run();
    assert!(
        h2.state().state().animation.keyframes.is_empty(),
        "discarded"
    );
    assert!(
        h2.query_by_label("Discard the recovered animation")
            .is_none()
    );
    // And the discard is one undo step.
    h2.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    h2.run();
    assert_eq!(h2.state().state().animation.keyframes, saved.keyframes);
    // A start whose settings kept the same keys as the autosave: nothing to recover, and
    // it says which keys are back.
    let Some(mut h3) = harness("autosave equal") else {
        return;
    };
    h3.state_mut().state_mut().animation = saved.clone();
    h3.state_mut().set_autosave_path(Some(tmp("autosave.json")));
    h3.run();
    assert_eq!(
        h3.state().status(),
        format!(
            "The last session's animation is back: {} keys, as autosaved.",
            saved.keyframes.len()
        )
    );
    assert!(
        h3.query_by_label("Discard the recovered animation")
            .is_none()
    );
    // New animation says what it cleared, and Ctrl+Z brings it back.
    h3.get_by_label("New animation").click();
    h3.run();
    assert_eq!(
        h3.state().status(),
        format!(
            "A new animation: {} keys cleared (Ctrl+Z brings them back).",
            saved.keyframes.len()
        )
    );
    h3.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    h3.run();
    assert_eq!(h3.state().state().animation.keyframes, saved.keyframes);
}

#[test]
fn a_dropped_animation_file_opens_on_the_timeline() {
    let Some(mut h) = harness("a_dropped_animation_file_opens_on_the_timeline") else {
        return;
    };
    // Another mesh open first: the tour names the tesseract, which opens with it.
    h.state_mut().open_target("5-cell");
    h.run();
    let tour = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/tour.anim.json");
    common::ui::drop_file(&mut h, &tour);
    let want = hyperarc::files::load_animation(&tour).expect("the tour");
    assert_eq!(h.state().state().animation.keyframes, want.keyframes);
    // The status bar says the animation opened, not only the mesh it names.
    assert!(
        h.state().status().contains("tour.anim.json"),
        "{}",
        h.state().status()
    );
    // The view shows the first key.
    let k0 = want.keyframes[0].rot().expect("rot");
    assert!(h.state().state().orientation().approx_eq(&k0, 1e-9));
}

/// After a restart the playhead is where it was, with the orientation it showed: the
/// settings keep it, and a new app built on them resumes there.
#[test]
fn a_restart_keeps_the_playhead_with_its_orientation() {
    let Some(mut h) = harness("a_restart_keeps_the_playhead_with_its_orientation") else {
        return;
    };
    h.key_press(egui::Key::K);
    h.run();
    turn(&mut h, egui::Key::D, 6);
    h.key_press(egui::Key::K);
    h.run();
    h.state_mut()
        .apply(Action::Timeline(TimelineAction::Scrub(0.5)));
    h.run();
    assert_eq!(h.state().state().playhead_s, 0.5);
    let halfway = h.state().state().orientation();
    let want = Rot4::from_plane_angle(Plane::Xw, 15f64.to_radians()).expect("plane");
    assert!(halfway.approx_eq(&want, 1e-9), "0.5 s shows 15° of the 30°");
    let dir = tmp("restart");
    std::fs::create_dir_all(&dir).expect("dir");
    let json = serde_json::to_vec(h.state().state()).expect("state as JSON");
    std::fs::write(dir.join("settings.json"), json).expect("settings written");
    let mut again = egui_kittest::Harness::builder()
        .with_size([1280.0, 800.0])
        .wgpu()
        .build_eframe(|cc| ViewerApp::with_storage(cc, 1, Some(dir.clone())));
    again.run();
    assert_eq!(again.state().timeline().view.playhead, 0.5);
    assert!(
        again
            .state()
            .state()
            .orientation()
            .approx_eq(&halfway, 1e-12)
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn adding_deleting_and_home_say_what_they_did_in_the_status_bar() {
    let Some(mut h) = harness("adding_deleting_and_home_say_what_they_did") else {
        return;
    };
    h.key_press(egui::Key::Delete);
    h.run();
    assert_eq!(
        h.state().status(),
        "Select a key to delete (click its marker)."
    );
    h.key_press(egui::Key::K);
    h.run();
    assert_eq!(
        h.state().status(),
        "Key added at 0.00 s (1 in all; Ctrl+Z takes it back)."
    );
    // The playhead moved on to where the next key goes: after the last key, and said so (it
    // read "1.00 s / 0.00 s").
    h.get_by_label("1.00 s, after the last key (0.00 s)");
    // Said once, in the status bar: not again on a line of the timeline's own.
    assert_eq!(
        h.query_all_by_label_contains("Key added at 0.00 s").count(),
        1,
        "the message once"
    );
    h.key_press(egui::Key::K);
    h.run();
    assert_eq!(
        h.state().status(),
        "Key added at 1.00 s (2 in all; Ctrl+Z takes it back)."
    );
    // The key just added is selected: Delete deletes it.
    h.key_press(egui::Key::Delete);
    h.run();
    assert_eq!(h.state().status(), "1 key deleted (Ctrl+Z brings it back).");
    assert_eq!(h.state().state().animation.keyframes.len(), 1);
    h.key_press(egui::Key::E);
    h.run();
    h.get_by_label("Home").click();
    h.run();
    assert_eq!(
        h.state().status(),
        "Home: back to the identity orientation (Ctrl+Z goes back)."
    );
    assert_eq!(h.state().state().orientation(), Rot4::IDENTITY);
}

#[test]
fn the_autosave_file_opens_as_a_copy_and_save_never_writes_over_it() {
    let Some(mut h) = harness("the_autosave_file_opens_as_a_copy_and_save_never_writes_over_it")
    else {
        return;
    };
    let autosave = tmp("copy-autosave.anim.json");
    let mine = tmp("copy-mine.json");
    let _ = std::fs::remove_file(&mine);
    // An autosave with two keys, as a last session left it.
    let mut a = hyperarc::anim::Animation::default();
    for t in [0.0, 1.0] {
        a.keyframes.push(hyperarc::anim::Keyframe::new(
            t,
            Rot4::from_plane_angle(Plane::Xw, t).expect("finite"),
        ));
    }
    std::fs::write(&autosave, a.to_json().expect("json")).expect("written");
    h.state_mut().set_autosave_path(Some(autosave.clone()));
    h.state_mut().state_mut().animation_path = mine.display().to_string();
    h.run();
    // Opened from the file browser (or dropped): its keys come, but Save still goes to
    // the user's own file, and the message says so.
    common::ui::drop_file(&mut h, &autosave);
    h.run();
    assert_eq!(h.state().state().animation.keyframes.len(), 2);
    assert_eq!(h.state().state().animation_path, mine.display().to_string());
    let said = h.state().status();
    assert!(said.starts_with("Opened the autosave copy"), "{said}");
    assert!(said.contains("copy-mine.json, not over it."), "{said}");
    h.state_mut().apply(Action::Timeline(TimelineAction::Save));
    h.run();
    assert_eq!(
        hyperarc::files::load_animation(&mine)
            .expect("saved")
            .keyframes
            .len(),
        2
    );
    // Typed by hand, the autosave's path is refused for Save, with the reason.
    let before = std::fs::read(&autosave).expect("read");
    h.state_mut().state_mut().animation_path = autosave.display().to_string();
    h.state_mut().apply(Action::Timeline(TimelineAction::Save));
    h.run();
    let said = h.state().status();
    assert!(
        said.starts_with("Not saved:") && said.contains("is the autosave file"),
        "{said}"
    );
    assert_eq!(std::fs::read(&autosave).expect("read"), before, "untouched");
}

#[test]
fn the_key_editor_shows_the_time_as_the_playhead_and_the_messages_do() {
    use egui_kittest::kittest::NodeT as _;
    let Some(mut h) = harness("the_key_editor_shows_the_time_as_the_playhead") else {
        return;
    };
    h.state_mut()
        .apply(Action::Timeline(TimelineAction::Scrub(2.536)));
    h.state_mut()
        .apply(Action::Timeline(TimelineAction::AddKey));
    h.run();
    assert_eq!(
        h.state().status(),
        "Key added at 2.54 s (1 in all; Ctrl+Z takes it back)."
    );
    // The playhead moved a second on, past the key it names as the ruler does.
    h.get_by_label("3.54 s, after the last key (2.54 s)");
    // The selected key's editor: its time to the same two decimals, not "2.536".
    let shown: Vec<String> = h
        .get_all_by_role(egui::accesskit::Role::SpinButton)
        .filter_map(|n| n.accesskit_node().value().map(|v| v.to_string()))
        .collect();
    assert!(shown.iter().any(|v| v == "time 2.54"), "{shown:?}");
    assert!(!shown.iter().any(|v| v.contains("2.536")), "{shown:?}");
}

#[test]
fn a_view_at_the_playhead_follows_a_retimed_key_and_its_undo() {
    let Some(mut h) = harness("a_view_at_the_playhead_follows_a_retimed_key_and_its_undo") else {
        return;
    };
    // Keys at 0 s and 1 s, 90° apart in xw (D steps 5°), the playhead at 0.5 s: the view
    // shows the slerp midpoint, 45° from the first key.
    let k0 = h.state().state().orientation();
    h.key_press(egui::Key::K);
    h.run();
    turn(&mut h, egui::Key::D, 18);
    h.key_press(egui::Key::K);
    h.run();
    let at = |deg: f64| Rot4::from_plane_angle(Plane::Xw, deg.to_radians()).expect("plane") * k0;
    let act = |h: &mut Harness<'_, ViewerApp>, a: TimelineAction| {
        h.state_mut().apply(Action::Timeline(a));
        h.run();
    };
    act(&mut h, TimelineAction::Scrub(0.5));
    assert!(h.state().state().orientation().approx_eq(&at(45.0), 1e-9));
    // The second key moves to 2 s: 0.5 s is now a quarter of the way, 22.5°.
    act(&mut h, TimelineAction::Retime(1, 2.0));
    act(&mut h, TimelineAction::RetimeEnd);
    assert_eq!(h.state().state().animation.keyframes[1].time, 2.0);
    assert!(h.state().state().orientation().approx_eq(&at(22.5), 1e-9));
    // Ctrl+Z puts the key back at 1 s, and the view back at 45°.
    h.key_press_modifiers(Modifiers::COMMAND, egui::Key::Z);
    h.run();
    assert_eq!(h.state().state().animation.keyframes[1].time, 1.0);
    assert!(h.state().state().orientation().approx_eq(&at(45.0), 1e-9));
    // A pose turned to and not keyed yet stays through an edit of the keys.
    turn(&mut h, egui::Key::D, 2);
    let posed = h.state().state().orientation();
    assert!(posed.approx_eq(&at(55.0), 1e-9));
    act(&mut h, TimelineAction::Retime(1, 2.0));
    act(&mut h, TimelineAction::RetimeEnd);
    assert!(h.state().state().orientation().approx_eq(&posed, 1e-12));
    // Keyed there (K at 0.5 s), the pose is what the playhead shows: it stays, and the
    // view follows that key when it moves to 0.8 s: 0.5 s is then 5/8 of the way from
    // 0° to 55°, 34.375°.
    h.key_press(egui::Key::K);
    h.run();
    assert_eq!(h.state().state().animation.keyframes.len(), 3);
    assert!(h.state().state().orientation().approx_eq(&posed, 1e-12));
    act(&mut h, TimelineAction::Retime(1, 0.8));
    act(&mut h, TimelineAction::RetimeEnd);
    assert_eq!(h.state().state().animation.keyframes[1].time, 0.8);
    assert!(h.state().state().orientation().approx_eq(&at(34.375), 1e-9));
    // A drag of its time in the key editor, to 1 s, is followed at every step: 0.5 s is
    // then half way to 55°.
    let mut key = h.state().state().animation.keyframes[1].clone();
    key.time = 1.0;
    act(
        &mut h,
        TimelineAction::EditKey {
            index: 1,
            key,
            coalesce: true,
        },
    );
    assert!(h.state().state().orientation().approx_eq(&at(27.5), 1e-9));
    // A zoom since is the user's: the next edit leaves the view, zoom and all.
    let zoomed = h.state().state().view.camera.distance * 1.5;
    h.state_mut().state_mut().view.camera.distance = zoomed;
    act(&mut h, TimelineAction::Retime(1, 0.8));
    act(&mut h, TimelineAction::RetimeEnd);
    assert!(h.state().state().orientation().approx_eq(&at(27.5), 1e-9));
    assert_eq!(h.state().state().view.camera.distance, zoomed);
    // K on a pose turned to between keys, then Ctrl+Z: the key goes, the pose stays (it
    // was the view before the key). At 1.5 s the playhead shows 55° + 35° × 0.7/1.2.
    act(&mut h, TimelineAction::Scrub(1.5));
    let shown = at(55.0 + 35.0 * 0.7 / 1.2);
    assert!(h.state().state().orientation().approx_eq(&shown, 1e-9));
    turn(&mut h, egui::Key::D, 2);
    let posed = h.state().state().orientation();
    h.key_press(egui::Key::K);
    h.run();
    assert_eq!(h.state().state().animation.keyframes.len(), 4);
    h.key_press_modifiers(Modifiers::COMMAND, egui::Key::Z);
    h.run();
    assert_eq!(h.state().state().animation.keyframes.len(), 3);
    assert!(h.state().state().orientation().approx_eq(&posed, 1e-12));
    // A Delete of the key at the playhead, undone and done again: the view shows the key,
    // then the keys around it, as the Delete did.
    act(&mut h, TimelineAction::Scrub(0.8));
    assert!(h.state().state().orientation().approx_eq(&at(55.0), 1e-9));
    act(&mut h, TimelineAction::Select(1, false));
    act(&mut h, TimelineAction::Delete);
    // Keys at 0 s (0°) and 2 s (90°): 0.8 s is 36°.
    assert!(h.state().state().orientation().approx_eq(&at(36.0), 1e-9));
    h.key_press_modifiers(Modifiers::COMMAND, egui::Key::Z);
    h.run();
    assert!(h.state().state().orientation().approx_eq(&at(55.0), 1e-9));
    h.key_press_modifiers(Modifiers::COMMAND | Modifiers::SHIFT, egui::Key::Z);
    h.run();
    assert_eq!(h.state().state().animation.keyframes.len(), 2);
    assert!(h.state().state().orientation().approx_eq(&at(36.0), 1e-9));
}

#[test]
fn a_click_on_the_ruler_snaps_the_playhead_to_a_twentieth_of_a_second_unless_alt() {
    let Some(mut h) = harness("a_click_on_the_ruler_snaps_the_playhead") else {
        return;
    };
    h.key_press(egui::Key::K);
    h.run();
    // 2.53 s, away from the key at 0 s: the playhead goes to 2.55 s, the nearest step.
    let (x, y) = ruler_x(&h, 2.53);
    click_at(&mut h, pos2(x, y + 12.0), Modifiers::NONE);
    let t = h.state().timeline().view.playhead;
    assert!((t - 2.55).abs() < 1e-9, "snapped to {t}");
    // With Alt, where the pointer is (within a pixel of the ruler's 2.53 s).
    let (x, y) = ruler_x(&h, 2.53);
    click_at(&mut h, pos2(x, y + 12.0), Modifiers::ALT);
    let t = h.state().timeline().view.playhead;
    assert!(
        (t - 2.53).abs() < 0.01 && (t - 2.55).abs() > 1e-6,
        "free at {t}"
    );
}
