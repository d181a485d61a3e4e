//! The app under egui_kittest: a harness on wgpu (skipping loudly without a GPU, failing
//! with HYPERARC_REQUIRE_GPU=1) and dropping files on the window.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use egui_kittest::Harness;
use hyperarc::app::ViewerApp;

/// The app in a window of `size` points, run until it settles. Sample count 1: kittest's
/// render pass is not multisampled.
pub fn harness(test: &str, size: [f32; 2]) -> Option<Harness<'static, ViewerApp>> {
    super::gpu::gpu_or_skip(test)?;
    // Camera glides (framing, wheel zoom) take a few dozen frames to settle.
    let mut h = Harness::builder()
        .with_size(size)
        .with_max_steps(64)
        .wgpu()
        .build_eframe(|cc| ViewerApp::new(cc, 1));
    h.run();
    Some(h)
}

/// A file dropped on the window.
#[derive(Debug)]
pub struct Dropped(pub PathBuf);

impl egui::DroppedFile for Dropped {
    fn path(&self) -> &Path {
        &self.0
    }
    fn bytes(&self) -> Result<Vec<u8>, String> {
        std::fs::read(&self.0).map_err(|e| e.to_string())
    }
}

/// Drops `path` on the window and runs until it settles.
pub fn drop_file(h: &mut Harness<'_, ViewerApp>, path: &Path) {
    h.input_mut()
        .dropped_files
        .push(Arc::new(Dropped(path.to_path_buf())));
    h.run();
}

/// Opens the side panel's section `title` (only Mesh and Rotation start open) and runs
/// until it settles; an open one stays open.
pub fn open_section(h: &mut Harness<'_, ViewerApp>, title: &str) {
    use egui_kittest::kittest::{NodeT as _, Queryable as _};
    let clicked = match h
        .get_all_by_label(title)
        .find(|n| n.accesskit_node().data().is_expanded() == Some(false))
    {
        Some(n) => {
            n.click_accesskit();
            true
        }
        None => false,
    };
    if clicked {
        h.run();
    }
}

/// The side panel's sections in their order (Devices, shown only with hardware, aside);
/// the first two start open.
pub const SECTIONS: [&str; 12] = [
    "Mesh",
    "Rotation",
    "Projection 4D to 3D",
    "Style",
    "Slice",
    "Readout",
    "Net",
    "Equation",
    "Bookmarks",
    "Camera",
    "Display",
    "Scene file",
];

/// Opens every section of the side panel.
pub fn open_all_sections(h: &mut Harness<'_, ViewerApp>) {
    for title in &SECTIONS[2..] {
        open_section(h, title);
    }
}

/// A gamepad that is plugged in and does nothing: the Devices section shows for it.
#[derive(Debug)]
pub struct QuietPad;

impl hyperarc::control::PadSource for QuietPad {
    fn poll(&mut self) -> Vec<(usize, hyperarc::control::PadEvent)> {
        Vec::new()
    }
    fn pads(&self) -> Vec<String> {
        vec!["Quiet Pad".to_owned()]
    }
}

/// A plain click at `at` (the pointer moved there, pressed and released, each followed by
/// a run).
pub fn click_at(h: &mut Harness<'_, ViewerApp>, at: egui::Pos2) {
    h.hover_at(at);
    h.run();
    for pressed in [true, false] {
        h.event(egui::Event::PointerButton {
            pos: at,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: egui::Modifiers::NONE,
        });
        h.run();
    }
}
