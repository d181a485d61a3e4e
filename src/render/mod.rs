//! The wgpu renderer. Owns every wgpu object; knows nothing of egui widgets.
//!
//! The same scene renders into the window (through an egui paint callback) or offscreen
//! into a texture (headless CLI, tests).

mod error;
mod gpu;
mod readback;

pub use error::RenderError;
pub use gpu::Gpu;
pub use readback::read_texture_rgba8;
