//! The viewer's plain state, shared by the panels (`ui`) and the window (`app`) and
//! depending on neither: the viewer state that persists, the timeline's view, the open
//! mesh file's view, the export settings and the text being typed. `ui` edits these and
//! returns actions; `app` owns them and carries the actions out.
//!
//! Pure data: no egui, no wgpu, no IO.

mod edits;
mod export;
mod library;
mod mesh_file;
mod message;
mod timeline;
mod viewer;

pub use edits::EditBuffers;
pub use export::{ExportFormat, ExportSettings};
pub use library::{LibraryFacts, LibraryView};
pub use mesh_file::MeshFileView;
pub use message::{Level, Message};
pub use timeline::{PlayMode, TimelineView};
pub use viewer::{
    AutoMode, AutoRotate, Bookmark, ControlSettings, Controller, DisplaySettings, Pose, ViewerState,
};
