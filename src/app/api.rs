//! What the app shows of itself to tests and the benchmark: its state to read, the panels'
//! own access to the plain state they edit, and [`ViewerApp::apply`], which carries out an
//! action as its key or button would. No component's fields are public.

use super::{Action, Controls, OpenMesh, Timeline, ViewerApp};
use crate::mesh::Mesh4;
use crate::state::ViewerState;

impl ViewerApp {
    /// The state, as the panels show it.
    #[must_use]
    pub fn state(&self) -> &ViewerState {
        &self.state
    }

    /// The state as the panels edit it: each widget writes it in place, and the app
    /// carries out what follows (a new mesh, a new style) on its next frame.
    pub fn state_mut(&mut self) -> &mut ViewerState {
        &mut self.state
    }

    /// The 3D view's size in pixels, as the last frame laid it out.
    #[must_use]
    pub fn view_px(&self) -> [u32; 2] {
        self.window.frame_facts.view_px
    }

    /// What the pointer is over in the view and outlined (the hover highlight).
    #[must_use]
    pub fn hovered(&self) -> Option<crate::scene::pick::Element> {
        self.pointing.hovered()
    }

    /// Drags, undo history and the help window.
    #[must_use]
    pub fn controls(&self) -> &Controls {
        &self.controls
    }

    /// The open mesh and its file's view.
    #[must_use]
    pub fn open_mesh(&self) -> &OpenMesh {
        &self.open
    }

    /// The open file's view (parts, frames) as its panel edits it.
    pub fn file_view_mut(&mut self) -> &mut crate::state::MeshFileView {
        &mut self.open.file_view
    }

    /// The timeline's playhead, playback and selection.
    #[must_use]
    pub fn timeline(&self) -> &Timeline {
        &self.timeline
    }

    /// The export dialog's fields.
    #[must_use]
    pub fn export_settings(&self) -> &crate::state::ExportSettings {
        self.exporter.settings()
    }

    /// The export dialog's fields as the dialog edits them.
    pub fn export_settings_mut(&mut self) -> &mut crate::state::ExportSettings {
        self.exporter.settings_mut()
    }

    /// Carries out `action` as its key, button or menu entry would.
    pub fn apply(&mut self, action: Action) {
        self.dispatch(action, false);
    }

    /// The side panel's status line (what was opened, saved or refused).
    #[must_use]
    pub fn status(&self) -> &str {
        &self.messages.status().text
    }

    /// The status line with its level.
    #[must_use]
    pub fn status_message(&self) -> &crate::state::Message {
        self.messages.status()
    }

    /// True while an export runs in the background.
    #[must_use]
    pub fn exporting(&self) -> bool {
        self.exporter.running()
    }

    /// The export's last result or error.
    #[must_use]
    pub fn export_status(&self) -> &str {
        self.exporter.status()
    }

    /// The mesh shown.
    #[must_use]
    pub fn mesh(&self) -> &Mesh4 {
        self.open.shown()
    }

    /// The last click's front-most face by the GPU's id pass and by the CPU twin, once the
    /// GPU has answered.
    #[must_use]
    pub fn gpu_check(&self) -> Option<super::GpuCheck> {
        self.pointing.gpu_check()
    }

    /// Pane pictures the 3D view has drawn since the window opened: a frame in which
    /// nothing the view shows changed draws none (tests, the window benchmark).
    #[must_use]
    pub fn scene_pictures(&self) -> u64 {
        self.window.view_report.pictures()
    }
}
