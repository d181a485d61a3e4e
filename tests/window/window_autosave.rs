//! The real window under a private Xvfb, keys typed with `xdotool` (which `.ci/run`
//! installs): keyframes added and then left alone reach the autosave by the clock, though
//! an idle window draws no frames; after a `kill -9` a new window takes them back.

use crate::common;

use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use common::xvfb::xvfb;

/// The viewer, killed (as by `kill -9`) on drop.
struct Viewer(Child);

impl Drop for Viewer {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// Starts the viewer with its home in `home`; its standard error goes to `home/stderr-N.txt`
/// so that a test that waits for it in vain can say what it said.
fn viewer(display: &str, home: &Path) -> Viewer {
    let n = std::fs::read_dir(home).map_or(0, Iterator::count);
    let log = std::fs::File::create(home.join(format!("stderr-{n}.txt"))).expect("a log file");
    let child = Command::new(env!("CARGO_BIN_EXE_hyperarc"))
        .env("DISPLAY", display)
        .env_remove("WAYLAND_DISPLAY")
        .env("HOME", home)
        .env("XDG_DATA_HOME", home)
        .env("XDG_CONFIG_HOME", home)
        .stdout(Stdio::null())
        .stderr(log)
        .spawn()
        .expect("the viewer starts");
    Viewer(child)
}

fn xdotool(display: &str, args: &[&str]) -> String {
    let out = Command::new("xdotool")
        .args(args)
        .env("DISPLAY", display)
        .output();
    let out = match out {
        Ok(o) => o,
        Err(e) => panic!("xdotool runs (apt-get install xdotool): {e}"),
    };
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// Why no window came: whether the viewer is still running, what it wrote to its standard
/// error (in `home`), and how loaded the machine was.
fn why_no_window(v: &mut Viewer, home: &Path) -> String {
    let state = match v.0.try_wait() {
        Ok(Some(s)) => format!("the viewer exited: {s}"),
        Ok(None) => "the viewer is still running".to_owned(),
        Err(e) => format!("the viewer's state is unknown: {e}"),
    };
    let mut said = String::new();
    for e in std::fs::read_dir(home).into_iter().flatten().flatten() {
        let name = e.file_name().to_string_lossy().into_owned();
        if name.starts_with("stderr-") {
            let text = std::fs::read_to_string(e.path()).unwrap_or_default();
            let start = text.len().saturating_sub(2000);
            let start = (start..=text.len())
                .find(|&i| text.is_char_boundary(i))
                .unwrap_or(0);
            said.push_str(&format!("\n{name}:\n{}", &text[start..]));
        }
    }
    let load = std::fs::read_to_string("/proc/loadavg").unwrap_or_default();
    format!("{state}; load average {}{said}", load.trim())
}

/// Waits until the window is mapped and has drawn, then gives it the keyboard (with no
/// window manager nobody else does).
fn wait_for_window(display: &str, v: &mut Viewer, home: &Path) {
    let start = Instant::now();
    let id = loop {
        let found = xdotool(display, &["search", "--onlyvisible", "--name", "Hyperarc"]);
        if let Some(id) = found.split_whitespace().next() {
            break id.to_owned();
        }
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "no window in 60 s: {}",
            why_no_window(v, home)
        );
        std::thread::sleep(Duration::from_millis(100));
    };
    // The first frames (shaders built on lavapipe) come after the map.
    std::thread::sleep(Duration::from_secs(3));
    xdotool(display, &["windowfocus", "--sync", &id]);
    std::thread::sleep(Duration::from_millis(300));
}

/// The keyframe count in the animation file at `path` once it has at least `want`, polled
/// until `limit` has passed since `from`.
fn keys_in(path: &Path, want: usize, from: Instant, limit: Duration) -> Option<usize> {
    loop {
        if let Ok(a) = hyperarc::files::load_animation(path)
            && a.keyframes.len() >= want
        {
            return Some(a.keyframes.len());
        }
        if from.elapsed() > limit {
            return None;
        }
        std::thread::sleep(Duration::from_millis(50));
    }
}

/// The settings file's keyframe count, polled as [`keys_in`].
fn settings_keys(path: &Path, want: usize, from: Instant, limit: Duration) -> Option<usize> {
    loop {
        if let Ok(text) = std::fs::read_to_string(path)
            && let Ok(s) = serde_json::from_str::<hyperarc::state::ViewerState>(&text)
            && s.animation.keyframes.len() >= want
        {
            return Some(s.animation.keyframes.len());
        }
        if from.elapsed() > limit {
            return None;
        }
        std::thread::sleep(Duration::from_millis(50));
    }
}

#[test]
fn keys_reach_the_autosave_while_the_window_idles_and_survive_kill_9() {
    let Some(x) = xvfb("keys_reach_the_autosave") else {
        return;
    };
    if common::gpu::gpu_or_skip("keys_reach_the_autosave").is_none() {
        return;
    }
    let dir = std::env::temp_dir().join(format!("hyperarc-autosave-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a scratch folder");
    let store = dir.join("hyperarc");
    let autosave = store.join("autosave.anim.json");
    let settings = store.join("settings.json");

    let mut first = viewer(&x.display, &dir);
    wait_for_window(&x.display, &mut first, &dir);
    for _ in 0..4 {
        xdotool(&x.display, &["key", "k"]);
        std::thread::sleep(Duration::from_millis(150));
    }
    // Now the window is left alone: no pointer, no keys, no frames asked for.
    let idle = Instant::now();
    let got = keys_in(&autosave, 4, idle, Duration::from_secs(3));
    assert_eq!(
        got,
        Some(4),
        "the four keys reach {} within 3 s of the last edit",
        autosave.display()
    );
    assert_eq!(
        settings_keys(&settings, 4, idle, Duration::from_secs(3)),
        Some(4),
        "and the settings file holds them too"
    );
    drop(first); // kill -9: no exit hook runs

    // A crash before the settings were kept: only the autosave has the keys, and the new
    // window takes them back (and keeps them in its own settings within the deadline).
    std::fs::remove_file(&settings).expect("the settings file is there to remove");
    // eframe's own store too, if it was written: only the autosave may bring the keys back.
    for e in std::fs::read_dir(&store).expect("the store").flatten() {
        if e.file_name() != "autosave.anim.json" {
            let _ = std::fs::remove_file(e.path());
        }
    }
    let mut second = viewer(&x.display, &dir);
    let start = Instant::now();
    assert_eq!(
        settings_keys(&settings, 4, start, Duration::from_secs(60)),
        Some(4),
        "the new window recovered the four keys from the autosave: {}",
        why_no_window(&mut second, &dir)
    );
    assert!(
        std::fs::read_dir(&store)
            .expect("the store")
            .flatten()
            .all(|e| !e.file_name().to_string_lossy().ends_with(".tmp")),
        "no temporary file left in the store"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn sigterm_closes_the_window_as_its_close_button_does_and_keeps_the_keys() {
    let Some(x) = xvfb("sigterm_closes_the_window") else {
        return;
    };
    if common::gpu::gpu_or_skip("sigterm_closes_the_window").is_none() {
        return;
    }
    let dir = std::env::temp_dir().join(format!("hyperarc-sigterm-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a scratch folder");
    let autosave = dir.join("hyperarc").join("autosave.anim.json");
    let mut v = viewer(&x.display, &dir);
    wait_for_window(&x.display, &mut v, &dir);
    xdotool(&x.display, &["key", "k"]);
    std::thread::sleep(Duration::from_millis(150));
    xdotool(&x.display, &["key", "k"]);
    // At once, before the autosave's deadline.
    common::signal(&v.0, libc::SIGTERM);
    let start = Instant::now();
    let status = loop {
        if let Some(s) = v.0.try_wait().expect("wait") {
            break s;
        }
        assert!(
            start.elapsed() < Duration::from_secs(20),
            "still running 20 s after SIGTERM"
        );
        std::thread::sleep(Duration::from_millis(50));
    };
    assert_eq!(
        status.code(),
        Some(143),
        "SIGTERM exits with 143: {status:?}"
    );
    assert_eq!(
        keys_in(&autosave, 2, Instant::now(), Duration::from_secs(1)),
        Some(2),
        "the keys were written as the window closed"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
