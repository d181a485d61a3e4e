//! `hyperarc keyframes sample` and `hyperarc animate` through the built binary: the path
//! passes through the file's keys, exports are deterministic and complete, and bad input
//! fails plainly without leaving files.

use crate::common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use hyperarc::math::Rot4;

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_hyperarc"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("hyperarc-cli-anim-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir.join(name)
}

fn s(p: &Path) -> &str {
    p.to_str().expect("utf-8 path")
}

const TOUR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/tour.anim.json");

fn quat(v: &serde_json::Value) -> glam::DQuat {
    let f = |k: &str| v[k].as_f64().expect("number");
    glam::DQuat::from_xyzw(f("x"), f("y"), f("z"), f("w"))
}

/// A short two-key animation, written for the test.
fn short_file(name: &str) -> PathBuf {
    let path = tmp(name);
    std::fs::write(
        &path,
        r#"{"version": 1, "interpolation": "squad", "keyframes": [
          {"time": 0, "p": {"w": 1, "x": 0, "y": 0, "z": 0}, "q": {"w": 1, "x": 0, "y": 0, "z": 0}},
          {"time": 0.5, "p": {"w": 0.9238795325112867, "x": 0.3826834323650898, "y": 0, "z": 0},
                        "q": {"w": 0.9238795325112867, "x": -0.3826834323650898, "y": 0, "z": 0}}]}"#,
    )
    .expect("write");
    path
}

#[test]
fn sample_prints_json_lines_through_every_key() {
    let o = run(&["keyframes", "sample", TOUR, "--fps", "4"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let lines: Vec<serde_json::Value> = String::from_utf8_lossy(&o.stdout)
        .lines()
        .map(|l| serde_json::from_str(l).expect("a JSON object per line"))
        .collect();
    let file: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(TOUR).expect("read")).expect("json");
    let keys = file["keyframes"].as_array().expect("keys");
    let last = keys.last().expect("a key");
    let end = last["time"].as_f64().expect("t") + last["hold"].as_f64().unwrap_or(0.0);
    assert_eq!(lines[0]["time"].as_f64(), keys[0]["time"].as_f64());
    assert_eq!(lines.last().expect("line")["time"].as_f64(), Some(end));
    assert_eq!(lines.len(), (end * 4.0) as usize + 1);
    // The tour's keys fall on quarter seconds, so each is a sample, equal to the key as
    // written in the file (Catmull–Rom interpolates).
    for k in keys {
        let t = k["time"].as_f64().expect("t");
        let line = lines
            .iter()
            .find(|l| l["time"].as_f64() == Some(t))
            .expect("a sample at the key");
        let want = Rot4::from_pair(quat(&k["p"]), quat(&k["q"])).expect("unit");
        let got = Rot4::from_pair(quat(&line["p"]), quat(&line["q"])).expect("unit");
        assert!(got.approx_eq(&want, 1e-12), "at {t} s");
    }
}

#[test]
fn gif_and_png_exports_are_complete_and_deterministic() {
    if common::gpu::gpu_or_skip("gif_and_png_exports_are_complete_and_deterministic").is_none() {
        return;
    }
    let file = short_file("short.json");
    let (a, b) = (tmp("a.gif"), tmp("b.gif"));
    for out in [&a, &b] {
        let o = run(&[
            "animate",
            s(&file),
            "--fps",
            "10",
            "--width",
            "64",
            "--height",
            "48",
            "--gif",
            s(out),
            "-q",
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    let bytes = std::fs::read(&a).expect("gif");
    assert_eq!(
        bytes,
        std::fs::read(&b).expect("gif"),
        "same file, same bytes"
    );
    use image::AnimationDecoder;
    let frames = image::codecs::gif::GifDecoder::new(std::io::Cursor::new(&bytes))
        .expect("a GIF")
        .into_frames()
        .collect_frames()
        .expect("frames");
    assert_eq!(frames.len(), 6, "0 to 0.5 s inclusive at 10 fps");
    assert_eq!(frames[0].buffer().dimensions(), (64, 48));
    assert_ne!(frames[0].buffer(), frames[5].buffer(), "the object turned");
    assert!(!a.with_extension("partial.gif").exists());

    let dir = tmp("frames");
    let _ = std::fs::remove_dir_all(&dir);
    let o = run(&[
        "animate",
        s(&file),
        "--fps",
        "10",
        "--width",
        "64",
        "--height",
        "48",
        "--out",
        s(&dir),
        "-q",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .expect("dir")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names.len(), 6);
    assert_eq!(names[0], "frame_00000.png");
    assert_eq!(names[5], "frame_00005.png");
    // The first PNG shows the same picture as the first GIF frame, up to GIF's palette.
    let png = image::open(dir.join(&names[0])).expect("png").to_rgba8();
    let gif0 = frames[0].buffer();
    let close = png
        .pixels()
        .zip(gif0.pixels())
        .filter(|(p, g)| p.0.iter().zip(g.0).all(|(x, y)| x.abs_diff(y) < 24))
        .count();
    assert!(close as f64 > 0.95 * f64::from(64 * 48), "{close}");
}

#[test]
fn bad_input_fails_plainly_and_writes_nothing() {
    let gif = tmp("never.gif");
    let file = short_file("bad-args.json");
    let cases: Vec<(Vec<String>, &str)> = vec![
        (
            vec![
                "animate".into(),
                "/nonexistent/x.json".into(),
                "--gif".into(),
                s(&gif).into(),
            ],
            "cannot read animation file",
        ),
        (vec!["animate".into(), s(&file).into()], "--out"),
        (
            vec![
                "animate".into(),
                s(&file).into(),
                "--fps".into(),
                "0".into(),
                "--gif".into(),
                s(&gif).into(),
            ],
            "frame rate",
        ),
        (
            vec![
                "animate".into(),
                s(&file).into(),
                "--width".into(),
                "0".into(),
                "--gif".into(),
                s(&gif).into(),
            ],
            "frame size",
        ),
        (
            vec![
                "keyframes".into(),
                "sample".into(),
                s(&file).into(),
                "--fps".into(),
                "-3".into(),
            ],
            "",
        ),
    ];
    for (args, want) in cases {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let o = run(&args);
        assert!(!o.status.success(), "{args:?} succeeded");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(want), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
    assert!(!gif.exists());
    // A corrupt file: truncated JSON.
    let broken = tmp("broken.json");
    let text = std::fs::read_to_string(TOUR).expect("read");
    std::fs::write(&broken, &text[..text.len() / 3]).expect("write");
    let o = run(&["keyframes", "sample", s(&broken)]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("not a valid animation file"));
    // MP4 without ffmpeg says so; with it, a file appears.
    let mp4 = tmp("x.mp4");
    let o = run(&[
        "animate",
        s(&file),
        "--width",
        "64",
        "--height",
        "48",
        "--mp4",
        s(&mp4),
        "-q",
    ]);
    if hyperarc::files::ffmpeg_available() {
        assert!(o.status.success() && mp4.exists());
    } else {
        assert!(!o.status.success());
        assert!(String::from_utf8_lossy(&o.stderr).contains("ffmpeg, which is not installed"));
        assert!(!mp4.exists());
    }
}

/// The GIF plays for as long as its frames are: each delay carries the rounding
/// remainder, so n frames at `fps` last round(100 n / fps) hundredths, within 1 cs of
/// n / fps (where whole-hundredth delays alone made the 9 s tour 8.68 s at 24 fps and
/// 10.82 s at 60 fps).
#[test]
fn gif_delays_add_up_to_the_animations_length() {
    for (fps, frames, want_cs) in [(24.0, 217, 904), (60.0, 541, 902), (30.0, 271, 903)] {
        let total: u32 = (0..frames)
            .map(|i| hyperarc::files::gif_delay_cs(i, fps))
            .sum();
        assert_eq!(total, want_cs, "{fps} fps");
        let exact = 100.0 * frames as f64 / fps;
        assert!(
            (f64::from(total) - exact).abs() <= 1.0,
            "{fps} fps: {total} vs {exact}"
        );
        // Every delay is a whole number of hundredths a GIF can hold.
        assert!((0..frames).all(|i| hyperarc::files::gif_delay_cs(i, fps) >= 1));
    }
    if common::gpu::gpu_or_skip("gif_delays_add_up_to_the_animations_length").is_none() {
        return;
    }
    // And the file written holds those delays: the 9 s tour at 24 fps, 217 frames.
    let tour = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/tour.anim.json");
    let gif = tmp("tour.gif");
    let o = run(&[
        "animate",
        s(&tour),
        "--fps",
        "24",
        "--width",
        "16",
        "--height",
        "12",
        "--gif",
        s(&gif),
        "-q",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    use image::AnimationDecoder;
    let frames = image::codecs::gif::GifDecoder::new(std::io::Cursor::new(
        std::fs::read(&gif).expect("gif"),
    ))
    .expect("a GIF")
    .into_frames()
    .collect_frames()
    .expect("frames");
    assert_eq!(frames.len(), 217);
    let ms: u32 = frames
        .iter()
        .map(|f| {
            let (n, d) = f.delay().numer_denom_ms();
            n / d
        })
        .sum();
    assert_eq!(ms, 9040, "217 frames at 24 fps: 9.04 s");
}
