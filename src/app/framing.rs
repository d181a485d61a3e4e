//! Framing the view: the camera fits the projected object when the projection or the mesh
//! changes, on F, and at Home, gliding there (`control::ZoomGlide`). The fit itself is
//! pure (`scene::framing`).

use super::ViewerApp;

/// What the view was last framed for.
#[derive(Debug, Default)]
pub(super) struct Framer {
    /// The projection and mesh the camera was last fitted to.
    fitted: Option<(crate::scene::Projection4, u64)>,
    /// The view's width over height, from the last layout.
    pub aspect: Option<f32>,
    /// F or Home asked for a fit.
    pub requested: bool,
}

impl ViewerApp {
    /// Notes the view's shape from its rectangle: a stereo pair side by side, or the
    /// projection beside the slice, gives each picture half the width.
    pub(super) fn set_view_aspect(&mut self, view: egui::Rect) {
        use crate::scene::{ViewMode, stereo::StereoMode};
        let pair = matches!(
            self.state.display.stereo,
            StereoMode::SideBySide | StereoMode::CrossEye
        );
        let mode = self.state.view.slice.mode;
        let halves = mode == ViewMode::Both || (pair && mode == ViewMode::Projection);
        let width = if halves {
            view.width() / 2.0
        } else {
            view.width()
        };
        self.aspect_from(width, view.height());
    }

    fn aspect_from(&mut self, width: f32, height: f32) {
        self.framer.aspect = (height > 0.0).then(|| width / height);
    }

    /// Fits the camera if the projection or the mesh changed, or a fit was asked for.
    /// Waits for the first layout, which gives the view's shape.
    pub(super) fn frame_if_changed(&mut self) {
        let Some(aspect) = self.framer.aspect else {
            return;
        };
        let now = (self.state.view.projection, self.open.key());
        if self.framer.fitted == Some(now) && !self.framer.requested {
            return;
        }
        self.framer.fitted = Some(now);
        self.framer.requested = false;
        let target = crate::scene::framing::framed_distance(
            self.open.shown(),
            &self.state.orientation(),
            &self.state.view.projection,
            &self.state.view.camera,
            aspect,
        );
        self.controls.zoom = Some(crate::control::ZoomGlide { target });
    }
}
