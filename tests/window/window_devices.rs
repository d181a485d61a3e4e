//! The real window under a private Xvfb, driven by a stand-in spacenavd on a Unix socket
//! (the original protocol): the picture turns while the device pushes and stands still
//! within half a second of the last push. The screen is read with `xwd` (x11-apps, which
//! `.ci/run` installs) and only the 3D view's part of it is compared.

use crate::common;

use std::io::Write;
use std::os::unix::net::UnixListener;
use std::process::{Child, Command, Stdio};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use common::xvfb::xvfb;

/// The viewer, killed on drop.
struct Viewer(Child);

impl Drop for Viewer {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// The screen as `xwd -root` writes it: the pixel rows after the header and colour map.
struct Screen {
    width: usize,
    height: usize,
    bytes_per_line: usize,
    bytes_per_pixel: usize,
    pixels: Vec<u8>,
}

fn capture(display: &str) -> Screen {
    let out = Command::new("xwd")
        .args(["-root", "-silent"])
        .env("DISPLAY", display)
        .output()
        .expect("xwd runs (x11-apps)");
    assert!(
        out.status.success(),
        "xwd: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let b = out.stdout;
    let word = |i: usize| {
        u32::from_be_bytes([b[4 * i], b[4 * i + 1], b[4 * i + 2], b[4 * i + 3]]) as usize
    };
    let (header, width, height) = (word(0), word(4), word(5));
    let (bits_per_pixel, bytes_per_line, ncolors) = (word(11), word(12), word(19));
    let start = header + 12 * ncolors;
    assert!(
        b.len() >= start + bytes_per_line * height,
        "a whole xwd image"
    );
    Screen {
        width,
        height,
        bytes_per_line,
        bytes_per_pixel: bits_per_pixel / 8,
        pixels: b[start..start + bytes_per_line * height].to_vec(),
    }
}

impl Screen {
    /// The 3D view's middle: right of the side panel, above the timeline.
    fn view(&self) -> Vec<[u8; 4]> {
        let (x0, x1) = (self.width * 45 / 100, self.width * 95 / 100);
        let (y0, y1) = (self.height * 10 / 100, self.height * 65 / 100);
        let mut out = Vec::new();
        for y in y0..y1 {
            for x in x0..x1 {
                let i = y * self.bytes_per_line + x * self.bytes_per_pixel;
                let mut p = [0u8; 4];
                p[..self.bytes_per_pixel.min(4)]
                    .copy_from_slice(&self.pixels[i..i + self.bytes_per_pixel.min(4)]);
                out.push(p);
            }
        }
        out
    }
}

/// Saves a view crop as a PNG in the temporary folder, to look at (xwd's 32-bit pixels
/// are blue, green, red on this byte order).
fn save(name: &str, s: &Screen, v: &[[u8; 4]]) {
    let w = (s.width * 95 / 100 - s.width * 45 / 100) as u32;
    let h = (v.len() as u32) / w.max(1);
    let rgb: Vec<u8> = v.iter().flat_map(|p| [p[2], p[1], p[0]]).collect();
    let _ = image::save_buffer(
        std::env::temp_dir().join(format!("hyperarc-window-spnav-{name}.png")),
        &rgb,
        w,
        h,
        image::ExtendedColorType::Rgb8,
    );
}

fn differing(a: &[[u8; 4]], b: &[[u8; 4]]) -> usize {
    a.iter().zip(b).filter(|(x, y)| x != y).count()
}

/// Distinct colours in the view: a drawn mesh has many, a blank window few.
fn colours(v: &[[u8; 4]]) -> usize {
    let mut c: Vec<[u8; 4]> = v.to_vec();
    c.sort_unstable();
    c.dedup();
    c.len()
}

fn motion(tx: i32) -> Vec<u8> {
    [0, tx, 0, 0, 0, 0, 0, 16]
        .iter()
        .flat_map(|w: &i32| w.to_le_bytes())
        .collect()
}

#[test]
fn the_window_turns_while_the_space_mouse_pushes_and_stands_still_after() {
    let test = "the_window_turns_while_the_space_mouse_pushes_and_stands_still_after";
    let Some(x) = xvfb(test) else { return };
    let dir = std::env::temp_dir().join(format!("hyperarc-window-spnav-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("home")).expect("dir");
    let sock = dir.join("spnav.sock");
    let listener = UnixListener::bind(&sock).expect("bind");
    let (to_daemon, go) = mpsc::channel::<()>();
    let (from_daemon, said) = mpsc::channel::<&'static str>();
    let daemon = std::thread::spawn(move || {
        let (mut s, _) = listener.accept().expect("the window connects");
        let _ = from_daemon.send("connected");
        let _ = go.recv();
        // Pushes for 1.5 s, one event each 16 ms, as the daemon sends them.
        let start = Instant::now();
        while start.elapsed() < Duration::from_millis(1500) {
            if s.write_all(&motion(350)).is_err() {
                return;
            }
            std::thread::sleep(Duration::from_millis(16));
        }
        let _ = s.write_all(&motion(0));
        let _ = from_daemon.send("stopped");
        // Keep the connection until the test ends.
        let _ = go.recv();
    });
    let _viewer = Viewer(
        Command::new(env!("CARGO_BIN_EXE_hyperarc"))
            .current_dir(&dir)
            .env("DISPLAY", &x.display)
            .env_remove("WAYLAND_DISPLAY")
            .env("HOME", dir.join("home"))
            .env("XDG_DATA_HOME", dir.join("home"))
            .env("XDG_CONFIG_HOME", dir.join("home"))
            .env("XDG_RUNTIME_DIR", &dir)
            .env("SPNAV_SOCKET", &sock)
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("the viewer starts"),
    );
    assert_eq!(
        said.recv_timeout(Duration::from_secs(60)),
        Ok("connected"),
        "the window connects to the daemon"
    );
    // Wait for a drawn, settled picture: the mesh is there and two looks agree.
    let start = Instant::now();
    let before = loop {
        let a = capture(&x.display).view();
        std::thread::sleep(Duration::from_millis(400));
        let b = capture(&x.display).view();
        if colours(&b) > 20 && a == b {
            break b;
        }
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "the window settles"
        );
    };
    to_daemon.send(()).expect("push");
    std::thread::sleep(Duration::from_millis(500));
    let shot = capture(&x.display);
    let pushing_1 = shot.view();
    save("before", &shot, &before);
    save("pushing", &shot, &pushing_1);
    std::thread::sleep(Duration::from_millis(500));
    let pushing_2 = capture(&x.display).view();
    assert!(
        differing(&before, &pushing_1) > 500,
        "the picture turns while pushed"
    );
    assert!(
        differing(&pushing_1, &pushing_2) > 500,
        "and goes on turning while pushed"
    );
    assert_eq!(said.recv_timeout(Duration::from_secs(10)), Ok("stopped"));
    std::thread::sleep(Duration::from_millis(500));
    let after = capture(&x.display).view();
    std::thread::sleep(Duration::from_millis(1000));
    let later = capture(&x.display).view();
    save("after", &shot, &after);
    assert!(colours(&after) > 20, "still drawn");
    assert!(differing(&before, &after) > 500, "it stays turned");
    assert_eq!(
        differing(&after, &later),
        0,
        "half a second after the last push the picture stands still"
    );
    let _ = to_daemon.send(());
    drop(_viewer);
    let _ = daemon.join();
    let _ = std::fs::remove_dir_all(&dir);
}
