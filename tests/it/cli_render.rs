//! `hyperarc render` through the built binary: a PNG appears where asked, scene files and
//! flags agree, and bad input fails with a message and leaves no file.

use crate::common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn render(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_hyperarc"))
        .arg("render")
        .args(args)
        .output()
        .expect("the binary runs")
}

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("hyperarc-cli-render-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir.join(name)
}

fn s(p: &Path) -> &str {
    p.to_str().expect("utf-8 path")
}

#[test]
fn renders_a_png_and_says_where() {
    if common::gpu::gpu_or_skip("renders_a_png_and_says_where").is_none() {
        return;
    }
    let out = tmp("ok.png");
    let o = render(&[
        "--mesh",
        "tesseract",
        "--p",
        "0.9659",
        "0",
        "0",
        "0.2588",
        "--q",
        "0.9659",
        "0",
        "0",
        "-0.2588",
        "--width",
        "320",
        "--height",
        "200",
        "--projection",
        "orthographic",
        "-o",
        s(&out),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stdout).contains(s(&out)));
    let img = image::open(&out).expect("a PNG").to_rgba8();
    assert_eq!(img.dimensions(), (320, 200));
    let bg = img.get_pixel(0, 0).0;
    assert!(
        img.pixels().filter(|p| p.0 != bg).count() > 1000,
        "the tesseract is drawn"
    );
}

#[test]
fn scene_file_and_flags_give_the_same_image() {
    if common::gpu::gpu_or_skip("scene_file_and_flags_give_the_same_image").is_none() {
        return;
    }
    // p, q of the xw-plane rotation by 30°, written by hand as a user would.
    let (c, sn) = (15f64.to_radians().cos(), 15f64.to_radians().sin());
    let scene = format!(
        r#"{{"version": 1, "mesh": "tesseract",
            "orientation": {{"p": {{"w": {c}, "x": {m}, "y": 0, "z": 0}}, "q": {{"w": {c}, "x": {sn}, "y": 0, "z": 0}}}},
            "projection": {{"blend": 0.0}}, "style": {{"edge_width": 4.0}}}}"#,
        m = -sn
    );
    let scene_path = tmp("scene.json");
    std::fs::write(&scene_path, scene).expect("write scene");
    let (a, b) = (tmp("from-scene.png"), tmp("from-flags.png"));
    let o = render(&[
        "--scene",
        s(&scene_path),
        "--width",
        "200",
        "--height",
        "150",
        "-o",
        s(&a),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // The scene file keeps its camera distance (4); flags alone would frame the object.
    let o = render(&[
        "--plane",
        "xw",
        "--angle",
        "30",
        "--projection",
        "orthographic",
        "--distance",
        "4",
        "--edge-width",
        "4",
        "--width",
        "200",
        "--height",
        "150",
        "-o",
        s(&b),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (ia, ib) = (
        image::open(&a).expect("png").to_rgba8(),
        image::open(&b).expect("png").to_rgba8(),
    );
    let differing = ia
        .pixels()
        .zip(ib.pixels())
        .filter(|(x, y)| x.0.iter().zip(y.0).any(|(u, v)| u.abs_diff(v) > 2))
        .count();
    assert!(differing < 20, "{differing} pixels differ");
}

#[test]
fn bad_input_fails_cleanly_and_writes_nothing() {
    let corrupt = tmp("corrupt.json");
    std::fs::write(&corrupt, "{\"version\": 1, \"mesh\": ").expect("write");
    let future = tmp("future.json");
    std::fs::write(&future, "{\"version\": 99}").expect("write");
    let zero_scene = tmp("zero.json");
    std::fs::write(
        &zero_scene,
        r#"{"orientation": {"p": {"w":0,"x":0,"y":0,"z":0}, "q": {"w":1,"x":0,"y":0,"z":0}}}"#,
    )
    .expect("write");
    let cases: Vec<(&str, Vec<String>, &str)> = vec![
        (
            "unknown mesh",
            vec!["--mesh".into(), "dodecahedron-ish".into()],
            "unknown mesh",
        ),
        (
            "zero p",
            "--p 0 0 0 0 --q 1 0 0 0"
                .split(' ')
                .map(String::from)
                .collect(),
            "zero",
        ),
        (
            "NaN q",
            "--p 1 0 0 0 --q NaN 0 0 0"
                .split(' ')
                .map(String::from)
                .collect(),
            "NaN",
        ),
        ("width 0", vec!["--width".into(), "0".into()], "1 to"),
        ("huge", vec!["--width".into(), "1000000".into()], "1 to"),
        (
            "corrupt scene",
            vec!["--scene".into(), s(&corrupt).into()],
            "not a valid scene",
        ),
        (
            "future scene",
            vec!["--scene".into(), s(&future).into()],
            "newer",
        ),
        (
            "zero in scene",
            vec!["--scene".into(), s(&zero_scene).into()],
            "zero",
        ),
        (
            "missing scene",
            vec!["--scene".into(), "/nonexistent/scene.json".into()],
            "cannot read",
        ),
        ("NaN blend", vec!["--blend".into(), "NaN".into()], "finite"),
    ];
    for (what, mut args, needle) in cases {
        let out = tmp(&format!("{}.png", what.replace(' ', "-")));
        args.extend(["-o".into(), s(&out).into()]);
        let o = render(&args.iter().map(String::as_str).collect::<Vec<_>>());
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success(), "{what}: should fail");
        assert!(!err.contains("panicked"), "{what}: {err}");
        assert!(
            err.contains(needle),
            "{what}: {err:?} should mention {needle:?}"
        );
        assert!(!out.exists(), "{what}: left a file");
    }
}

#[test]
fn unwritable_path_fails_without_a_partial_file() {
    if common::gpu::gpu_or_skip("unwritable_path_fails_without_a_partial_file").is_none() {
        return;
    }
    let o = render(&[
        "--width",
        "64",
        "--height",
        "64",
        "-o",
        "/nonexistent-dir/out.png",
    ]);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("cannot write /nonexistent-dir/out.png"),
        "{err}"
    );
    // A read-only directory: the temporary file cannot be made either, and nothing is left.
    let dir = tmp("readonly");
    std::fs::create_dir_all(&dir).expect("dir");
    let target = dir.join("out.png");
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(&dir, std::fs::Permissions::from_mode(0o555)).expect("chmod");
    let o = render(&["--width", "64", "--height", "64", "-o", s(&target)]);
    std::fs::set_permissions(&dir, std::fs::Permissions::from_mode(0o755)).expect("chmod back");
    // Root may write anyway; then the file must be whole.
    if o.status.success() {
        assert_eq!(image::open(&target).expect("whole PNG").width(), 64);
    } else {
        assert!(
            std::fs::read_dir(&dir).expect("list").next().is_none(),
            "no partial file"
        );
    }
}

#[test]
fn no_adapter_is_a_plain_message_naming_the_fix() {
    let out = tmp("no-adapter.png");
    let o = Command::new(env!("CARGO_BIN_EXE_hyperarc"))
        .args(["render", "-o", s(&out)])
        .env("WGPU_BACKEND", "vulkan")
        .env("VK_ICD_FILENAMES", "/nonexistent/icd.json")
        .env("VK_DRIVER_FILES", "/nonexistent/icd.json")
        .output()
        .expect("runs");
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("no usable graphics adapter"), "{err}");
    assert!(
        err.contains("mesa-vulkan-drivers") && err.contains("WGPU_BACKEND=gl"),
        "{err}"
    );
    assert!(!err.contains("panicked"), "{err}");
    assert!(!out.exists());
}
