//! The export dialog's settings: format, output path, size and frame rate.

/// The export formats.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ExportFormat {
    /// An animated GIF.
    #[default]
    Gif,
    /// Numbered PNGs in a folder.
    Frames,
    /// MP4 through ffmpeg.
    Mp4,
}

/// The dialog's fields.
#[derive(Clone, Debug, PartialEq)]
pub struct ExportSettings {
    /// Shown.
    pub open: bool,
    /// Format.
    pub format: ExportFormat,
    /// The output file or folder.
    pub path: String,
    /// Frames per second.
    pub fps: f64,
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
}

impl Default for ExportSettings {
    fn default() -> Self {
        Self {
            open: false,
            format: ExportFormat::Gif,
            path: "animation.gif".into(),
            fps: 30.0,
            width: 640,
            height: 400,
        }
    }
}
