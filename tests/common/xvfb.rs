//! A private Xvfb for the tests that open the real window.

use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// One window test at a time in this process: four lavapipe windows at once on two cores
/// would race the tests' deadlines.
static ONE_AT_A_TIME: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// A private X server, stopped on drop.
pub struct Xvfb {
    child: Child,
    _turn: std::sync::MutexGuard<'static, ()>,
    /// Its display, as `DISPLAY` takes it: `:123`.
    pub display: String,
}

impl Drop for Xvfb {
    fn drop(&mut self) {
        // SIGTERM, so it removes its lock file and socket; SIGKILL only if it lingers.
        if let Ok(pid) = i32::try_from(self.child.id()) {
            // SAFETY: a signal to our own child, whose pid is still reserved (not waited).
            unsafe {
                libc::kill(pid, libc::SIGTERM);
            }
        }
        let start = Instant::now();
        while start.elapsed() < Duration::from_secs(3) {
            if self.child.try_wait().ok().flatten().is_some() {
                return;
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// Starts one on a free display that Xvfb picks itself (`-displayfd`: a fixed number can
/// collide with another test's server or with the lock file a killed one left behind);
/// `None` after a loud skip when there is no Xvfb and HYPERARC_REQUIRE_GPU is not 1.
pub fn xvfb(test: &str) -> Option<Xvfb> {
    let turn = ONE_AT_A_TIME
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    let child = Command::new("Xvfb")
        .args([
            "-displayfd",
            "1",
            "-screen",
            "0",
            "1024x768x24",
            "-nolisten",
            "tcp",
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn();
    let mut child = match child {
        Ok(c) => c,
        Err(e) => {
            assert!(
                std::env::var("HYPERARC_REQUIRE_GPU").as_deref() != Ok("1"),
                "{test}: Xvfb is required (HYPERARC_REQUIRE_GPU=1) but cannot start: {e}"
            );
            eprintln!("{test}: SKIPPED, no Xvfb: {e}");
            return None;
        }
    };
    // Xvfb writes its display number, then a newline, once it accepts connections.
    let mut out = child.stdout.take().expect("Xvfb's standard output");
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let mut line = String::new();
        let mut byte = [0u8; 1];
        while std::io::Read::read(&mut out, &mut byte).is_ok_and(|n| n == 1) && byte[0] != b'\n' {
            line.push(char::from(byte[0]));
        }
        let _ = tx.send(line);
    });
    let n = rx
        .recv_timeout(Duration::from_secs(20))
        .ok()
        .and_then(|l| l.trim().parse::<u32>().ok())
        .unwrap_or_else(|| {
            let _ = child.kill();
            let _ = child.wait();
            panic!("{test}: Xvfb did not say which display it took within 20 s")
        });
    // It writes the number once it accepts connections: nothing more to wait for.
    Some(Xvfb {
        child,
        _turn: turn,
        display: format!(":{n}"),
    })
}
