//! A private Xvfb for the tests that open the real window.

use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// A private X server, killed on drop.
pub struct Xvfb {
    child: Child,
    /// Its display, as `DISPLAY` takes it: `:123`.
    pub display: String,
}

impl Drop for Xvfb {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// Starts one on a display of this test binary's own; `None` after a loud skip when
/// there is no Xvfb and HYPERARC_REQUIRE_GPU is not 1.
pub fn xvfb(test: &str, offset: u32) -> Option<Xvfb> {
    // A display number of our own: several test binaries may run at once.
    let n = 100 + (std::process::id() + offset) % 800;
    let child = Command::new("Xvfb")
        .arg(format!(":{n}"))
        .args(["-screen", "0", "1024x768x24", "-nolisten", "tcp"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn();
    let child = match child {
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
    let socket = format!("/tmp/.X11-unix/X{n}");
    let start = Instant::now();
    while !std::path::Path::new(&socket).exists() {
        assert!(
            start.elapsed() < Duration::from_secs(20),
            "Xvfb :{n} did not start"
        );
        std::thread::sleep(Duration::from_millis(50));
    }
    Some(Xvfb {
        child,
        display: format!(":{n}"),
    })
}
