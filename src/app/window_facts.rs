//! What the app knows of its window rather than of the object: the adapter, the frame
//! meter, a full-screen request, and whether something outside drives the view (the
//! window benchmark), with what each frame drew for it.

/// The window's own facts.
#[derive(Default)]
pub struct WindowFacts {
    /// The adapter's name and whether it is a software rasteriser (the stats line).
    pub adapter: Option<(String, bool)>,
    /// Why the 3D view could not be drawn, said in the view.
    pub view_failure: super::view_texture::ViewFailure,
    /// `HYPERARC_FRAME_STATS=1`'s meter.
    pub frame_stats: Option<super::frame_stats::FrameStats>,
    /// F11 asked to switch full screen, until the window has been told.
    pub toggle_full_screen: bool,
    /// Something outside turns the view every frame (the window benchmark's `BenchApp`):
    /// the app runs and previews as it does while moving.
    pub driven: bool,
    /// What this frame drew, for that driver: the 3D view's size in pixels and the
    /// preview's description (recorded only while driven).
    pub frame_facts: ([u32; 2], String),
}

impl WindowFacts {
    /// Counts a frame on the meter; the line to print once a second.
    pub fn tick(&mut self) -> Option<String> {
        self.frame_stats
            .as_mut()
            .and_then(super::frame_stats::FrameStats::tick)
    }
}
