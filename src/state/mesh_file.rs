//! What the mesh panel shows and edits about the open mesh file: a LIST's parts and which
//! are shown, a FRAMES file's frame position and playback, and how a leading `4` was read.

use crate::mesh::Reading;

/// What the panel shows and edits about the open mesh file.
#[derive(Clone, Debug, PartialEq)]
pub struct MeshFileView {
    /// Part names and colours (a LIST's objects).
    pub parts: Vec<(String, Option<[f32; 4]>)>,
    /// Which parts are shown.
    pub visible: Vec<bool>,
    /// The reader's notes.
    pub notes: Vec<String>,
    /// How a leading 4 was read.
    pub reading: Option<Reading>,
    /// The other reading is as plausible.
    pub ambiguous: bool,
    /// Keyframes of a FRAMES file (0: none).
    pub frames: usize,
    /// The frame position, 0 ..= frames − 1 (fractions morph).
    pub frame: f32,
    /// Morphing on its own.
    pub frame_playing: bool,
    /// Frames per second of that playback.
    pub frame_fps: f32,
    /// Take the frame from the timeline's playhead instead.
    pub follow_timeline: bool,
}

impl Default for MeshFileView {
    fn default() -> Self {
        Self {
            parts: Vec::new(),
            visible: Vec::new(),
            notes: Vec::new(),
            reading: None,
            ambiguous: false,
            frames: 0,
            frame: 0.0,
            frame_playing: false,
            frame_fps: 4.0,
            follow_timeline: false,
        }
    }
}
