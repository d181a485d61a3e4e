//! `hyperarc bench --window` under a private Xvfb: the real window opens on the named
//! mesh, turns, closes by itself, and prints well-formed JSON. Timings are not checked
//! (they belong in BENCHMARKS.md), only that they are there and consistent.
//! Without Xvfb the test skips loudly, and fails with HYPERARC_REQUIRE_GPU=1 (CI
//! installs it).

use crate::common;

use std::process::Command;

use common::xvfb::xvfb;

#[test]
fn the_window_benchmark_opens_on_the_mesh_and_prints_json() {
    let test = "the_window_benchmark_opens_on_the_mesh_and_prints_json";
    let Some(x) = xvfb(test) else { return };
    let runtime = std::env::temp_dir().join(format!("hyperarc-xdg-{}", std::process::id()));
    std::fs::create_dir_all(&runtime).expect("runtime dir");
    let out = Command::new(env!("CARGO_BIN_EXE_hyperarc"))
        .args(["bench", "--window", "--mesh", "120-cell", "--seconds", "1"])
        .args(["--width", "640", "--height", "480", "--json"])
        .env("DISPLAY", &x.display)
        .env_remove("WAYLAND_DISPLAY")
        .env("XDG_RUNTIME_DIR", &runtime)
        .output()
        .expect("runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    let text = String::from_utf8(out.stdout).expect("utf-8");
    let v: serde_json::Value = serde_json::from_str(text.trim()).expect("one JSON object");
    assert_eq!(v["mesh"], "120-cell");
    assert_eq!(
        (v["width"].as_u64(), v["height"].as_u64()),
        (Some(640), Some(480))
    );
    assert_eq!(v["vertices"], 600, "the window opened on the 120-cell");
    assert_eq!(v["edges"], 1200);
    let frames = v["frames"].as_u64().expect("frames");
    assert!(frames >= 2, "{v}");
    let num = |k: &str| v[k].as_f64().unwrap_or_else(|| panic!("{k} in {v}"));
    assert!(num("fps") > 0.0 && num("offscreen_frame_ms") > 0.0, "{v}");
    assert!(
        num("frame_ms_p50") > 0.0 && num("frame_ms_p50") <= num("frame_ms_p95"),
        "{v}"
    );
    // The figures: the first second's worst frame is one of its frames (at
    // least the median), the scale is a preview's or full, the backend is named.
    assert!(
        num("worst_first_second_ms") >= num("frame_ms_p50") * 0.5,
        "{v}"
    );
    assert!(num("first_frame_ms") > 0.0, "{v}");
    // Still first, as before a user's first drag: the first draw's frame is there.
    assert!(num("worst_still_ms") > 0.0, "{v}");
    let scale = num("preview_scale");
    assert!([0.5, 0.75, 1.0].contains(&scale), "{v}");
    assert!(v["preview_scale_changes"].is_array(), "{v}");
    assert!(
        ["vulkan", "gl", "metal", "dx12"].contains(&v["backend"].as_str().unwrap_or("")),
        "{v}"
    );
    let (vw, vh) = (num("view_width"), num("view_height"));
    assert!(
        vw > 0.0 && vw <= 640.0 && vh > 0.0 && vh <= 480.0,
        "the view is inside: {v}"
    );
    let _ = std::fs::remove_dir_all(&runtime);
}

#[test]
fn bad_window_benchmark_arguments_are_refused_before_any_window() {
    for (args, needle) in [
        (&["--width", "0"][..], "outside 1..=8192"),
        (&["--mesh", "no-such-mesh"][..], "unknown mesh"),
        (&["--seconds", "1e9"][..], "outside"),
    ] {
        let o = Command::new(env!("CARGO_BIN_EXE_hyperarc"))
            .args(["bench", "--window"])
            .args(args)
            .env_remove("DISPLAY")
            .env_remove("WAYLAND_DISPLAY")
            .output()
            .expect("runs");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success(), "{args:?}");
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(
            !err.contains("DISPLAY"),
            "{args:?} failed before the window: {err}"
        );
    }
    // --mesh and --json belong to --window.
    let o = Command::new(env!("CARGO_BIN_EXE_hyperarc"))
        .args(["bench", "--json"])
        .output()
        .expect("runs");
    assert_eq!(o.status.code(), Some(2));
}
