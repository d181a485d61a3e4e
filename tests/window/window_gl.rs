//! The window on wgpu's GL backend (llvmpipe under Xvfb), which the README offers for a
//! machine without Vulkan: its view is drawn, and it is the picture the Vulkan backend
//! draws. GL adapters lack sRGB views of plain textures; the view once asked for one and
//! stayed empty.

use crate::common;

use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use common::xvfb::xvfb;
use common::xwd::{Screen, capture, colours, save};

/// The viewer, killed on drop.
struct Viewer(Child);

impl Drop for Viewer {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// The settled screen of a fresh viewer on `backend`.
fn settled(display: &str, backend: &str, dir: &std::path::Path) -> Screen {
    let home = dir.join(backend);
    std::fs::create_dir_all(&home).expect("home");
    let _viewer = Viewer(
        Command::new(env!("CARGO_BIN_EXE_hyperarc"))
            .current_dir(dir)
            .env("DISPLAY", display)
            .env_remove("WAYLAND_DISPLAY")
            .env("WGPU_BACKEND", backend)
            .env("HOME", &home)
            .env("XDG_DATA_HOME", &home)
            .env("XDG_CONFIG_HOME", &home)
            .env("XDG_RUNTIME_DIR", dir)
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("the viewer starts"),
    );
    let start = Instant::now();
    loop {
        let a = capture(display);
        std::thread::sleep(Duration::from_millis(400));
        let b = capture(display);
        if colours(&b.view()) > 20 && a.view() == b.view() {
            return b;
        }
        assert!(
            start.elapsed() < Duration::from_secs(90),
            "the {backend} window draws its view and settles (colours in the view: {})",
            colours(&b.view())
        );
    }
}

#[test]
fn the_gl_backend_draws_the_view_as_vulkan_does() {
    let Some(x) = xvfb("the_gl_backend_draws_the_view_as_vulkan_does") else {
        return;
    };
    let dir = std::env::temp_dir().join(format!("hyperarc-window-gl-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("dir");
    let gl = settled(&x.display, "gl", &dir);
    let vulkan = settled(&x.display, "vulkan", &dir);
    let (g, v) = (gl.view(), vulkan.view());
    save("gl", &gl, &g);
    save("vulkan", &vulkan, &v);
    // Two rasterisers: edges may fall a pixel apart, colours not.
    let far = g
        .iter()
        .zip(&v)
        .filter(|(a, b)| a.iter().zip(b.iter()).any(|(x, y)| x.abs_diff(*y) > 24))
        .count();
    assert!(
        far * 100 < g.len(),
        "{far} of {} view pixels differ between GL and Vulkan (see hyperarc-window-gl.png)",
        g.len()
    );
    let _ = std::fs::remove_dir_all(&dir);
}
