//! egui panels. They edit the plain state of `crate::state` and return what the user asked
//! for as actions, which the app carries out; they never touch wgpu, files or the app.

mod bindings;
mod devices_panel;
mod display_panel;
mod equation_panel;
mod export_dialog;
mod legend;
mod library;
mod mesh_file;
mod mesh_section;
mod messages;
mod net_panel;
mod readout;
mod rotation_panel;
mod side_panel;
mod timeline;
mod timeline_axes;
mod toolbar;
mod view_settings;

pub use bindings::{
    Action, CONSTRAIN_KEY, EGUI_BINDINGS, KEY_BINDINGS, KeyBinding, POINTER_BINDINGS, Trigger,
    shortcut, with_shortcut,
};
pub use equation_panel::EQUATION_PRESETS;
pub use export_dialog::{ExportAction, export_window};
pub use legend::palette_legend;
pub use mesh_file::mesh_file_details;
pub use messages::{
    CardAction, element_card, error_toast, first_start_hint, message_label, messages_window,
    status_message, toast_place,
};
pub use net_panel::PanelNet;
pub use readout::rotation_readout;
pub use side_panel::{PanelAction, PanelMesh, side_panel};
pub use timeline::{TimelineAction, timeline_panel};
pub use toolbar::{help_window, toolbar};
