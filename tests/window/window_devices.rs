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
use common::xwd::{capture, colours, differing, save};

/// The viewer, killed on drop.
struct Viewer(Child);

impl Drop for Viewer {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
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
    save("spnav-before", &shot, &before);
    save("spnav-pushing", &shot, &pushing_1);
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
    save("spnav-after", &shot, &after);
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
