//! `hyperarc MESH_OR_FILE`: what it names is checked before any window opens (status 2
//! and a message when it cannot be opened), and the window opens on it: a built-in name, a
//! mesh file, a scene file or an animation file.

use crate::common;

use std::process::Command;

#[test]
fn a_bad_argument_is_refused_with_status_2_and_no_window() {
    let dir = std::env::temp_dir().join(format!("hyperarc-open-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let broken = dir.join("broken.json");
    std::fs::write(&broken, "{\"version\": 1, \"mesh\": ").expect("file");
    for (arg, needle) in [
        ("no-such-mesh", "unknown mesh"),
        ("x2o2o2o", "lower-dimensional"),
        (broken.to_str().expect("utf-8"), "not a valid"),
        ("/no/such/file.4off", "No such file"),
    ] {
        // No display: the check comes before the window, so nothing tries to open one.
        let o = Command::new(env!("CARGO_BIN_EXE_hyperarc"))
            .arg(arg)
            .env_remove("DISPLAY")
            .env_remove("WAYLAND_DISPLAY")
            .output()
            .expect("runs");
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{arg}: {err}");
        assert!(err.contains(needle), "{arg}: {err}");
        assert!(!err.contains("window"), "{arg}: {err}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_window_opens_on_what_was_named() {
    let Some(mut h) = common::ui::harness("the_window_opens_on_what_was_named", [900.0, 600.0])
    else {
        return;
    };
    h.state_mut().open_target("120-cell");
    h.run();
    assert_eq!(h.state().mesh().vertices().len(), 600);
    let dir = std::env::temp_dir().join(format!("hyperarc-open-ui-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let scene = dir.join("s.json");
    std::fs::write(
        &scene,
        r#"{"mesh": "24-cell", "slice": {"mode": "both", "offset": 0.2}}"#,
    )
    .expect("scene");
    h.state_mut().open_target(scene.to_str().expect("utf-8"));
    h.run();
    assert_eq!(h.state().mesh().vertices().len(), 24);
    assert_eq!(
        h.state().state().view.slice.mode,
        hyperarc::scene::ViewMode::Both
    );
    let anim = dir.join("a.anim.json");
    std::fs::write(
        &anim,
        r#"{"mesh": "5-cell", "keyframes": [{"time": 0, "p": {"w": 1, "x": 0, "y": 0, "z": 0}, "q": {"w": 1, "x": 0, "y": 0, "z": 0}}]}"#,
    )
    .expect("animation");
    h.state_mut().open_target(anim.to_str().expect("utf-8"));
    h.run();
    assert_eq!(h.state().state().animation.keyframes.len(), 1);
    assert_eq!(h.state().mesh().vertices().len(), 5);
    // A name that does not exist leaves what was open.
    h.state_mut().open_target("no-such-mesh");
    h.run();
    assert_eq!(h.state().mesh().vertices().len(), 5);
    let _ = std::fs::remove_dir_all(&dir);
}
