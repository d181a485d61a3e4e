//! egui panels. They edit plain state and return what the user asked for; they never touch
//! wgpu or files.

mod export_dialog;
mod legend;
mod mesh_file;
mod readout;
mod side_panel;
mod timeline;
mod toolbar;

pub use export_dialog::{ExportAction, ExportFormat, ExportSettings, export_window};
pub use legend::palette_legend;
pub use mesh_file::{MeshFileView, mesh_file_details};
pub use readout::rotation_readout;
pub use side_panel::{EditBuffers, PanelAction, side_panel};
pub use timeline::{TimelineAction, timeline_panel};
pub use toolbar::{ToolbarAction, help_window, toolbar};
