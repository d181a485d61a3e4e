//! A click on the view: what is under the pointer (the CPU pick of `scene::pick`) is said
//! in the status bar; with Ctrl it is brought to the 4D eye by the shortest turn, animated
//! and one undo step.

use super::ViewerApp;
use super::view::ViewClick;
use crate::scene::pick;
use crate::state::Message;

impl ViewerApp {
    /// Names what the click is on, or with Ctrl turns it to the eye.
    pub(super) fn point_at(&mut self, click: ViewClick) {
        let slice = &self.state.view.slice;
        if slice.mode != crate::scene::ViewMode::Projection
            || self.state.display.stereo != crate::scene::stereo::StereoMode::Off
        {
            self.messages.say(Message::info(
                "Pointing works in the projection view alone, for now (not the slice or a \\
                 stereo pair).",
            ));
            return;
        }
        let mesh = std::sync::Arc::clone(self.open.shown());
        let rot = self.state.orientation();
        let Some(e) = pick::pick(
            &mesh,
            &rot,
            &self.state.view,
            click.size_px,
            click.ppp,
            click.at_px,
        ) else {
            return;
        };
        let facts = pick::describe(&mesh, e).unwrap_or_default();
        if !click.command {
            self.messages.say(Message::info(format!(
                "{facts}. Ctrl+click brings it to the 4D eye."
            )));
            return;
        }
        match pick::turn_to_eye(&mesh, e, &rot) {
            Ok((turn, angle)) => {
                self.controls.glide_to(&self.state, turn * rot);
                self.messages.say(Message::info(format!(
                    "Turning {} {} to the 4D eye ({angle:.1}°; Ctrl+Z turns back).",
                    e.kind(),
                    e.index()
                )));
            }
            Err(err) => self
                .messages
                .say(Message::warning(format!("Not turned: {err}."))),
        }
    }
}
