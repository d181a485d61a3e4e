//! What the app knows of its window rather than of the object: the adapter, the frame
//! meter, a full-screen request, and whether something outside drives the view (the
//! window benchmark), with what each frame drew for it.

/// The adapter the window draws with, as F3's line and the benchmark name it.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct AdapterFacts {
    /// Its name ("llvmpipe (LLVM 15.0.6, 256 bits)").
    pub name: String,
    /// A software rasteriser (lavapipe, llvmpipe).
    pub software: bool,
    /// wgpu's backend: "vulkan", "gl", "metal", "dx12".
    pub backend: String,
}

impl AdapterFacts {
    /// The facts of `info`.
    #[must_use]
    pub fn of(info: &wgpu::AdapterInfo) -> Self {
        Self {
            name: info.name.clone(),
            software: info.device_type == wgpu::DeviceType::Cpu,
            backend: info.backend.to_str().to_owned(),
        }
    }
}

/// What one frame drew, for the window benchmark.
#[derive(Clone, Debug)]
pub struct FrameFacts {
    /// The 3D view's size in pixels.
    pub view_px: [u32; 2],
    /// The quality it was drawn at.
    pub quality: crate::scene::preview::Quality,
}

impl Default for FrameFacts {
    fn default() -> Self {
        Self {
            view_px: [0, 0],
            quality: crate::scene::preview::Quality::FULL,
        }
    }
}

/// The window's own facts.
#[derive(Default)]
pub struct WindowFacts {
    /// The adapter (the stats line).
    pub adapter: Option<AdapterFacts>,
    /// Why the 3D view could not be drawn (said in the view), and its pictures drawn.
    pub view_report: super::view_texture::ViewReport,
    /// The GPU's pick on its way back from the projection's paint callback.
    pub gpu_pick: super::gpu_pick::GpuPick,
    /// `HYPERARC_FRAME_STATS=1`'s meter.
    pub frame_stats: Option<super::frame_stats::FrameStats>,
    /// F11 asked to switch full screen, until the window has been told.
    pub toggle_full_screen: bool,
    /// Ctrl+Q asked to close the window, until it has been told.
    pub quit: bool,
    /// The first frame has been laid out (a small window's first look is chosen then).
    pub laid_out: bool,
    /// Something outside turns the view every frame (the window benchmark's `BenchApp`):
    /// the app runs and previews as it does while moving.
    pub driven: bool,
    /// What this frame drew: the view's size and quality (F12 and the benchmark read it).
    pub frame_facts: FrameFacts,
}

impl WindowFacts {
    /// Counts a frame on the meter; the line to print once a second.
    pub fn tick(&mut self) -> Option<String> {
        self.frame_stats
            .as_mut()
            .and_then(super::frame_stats::FrameStats::tick)
    }
}
