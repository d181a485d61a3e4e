//! What a start finds of the last session's animation: an autosave newer than the
//! restored state is recovered over it (and can be discarded), and either way the user is
//! told which keys they have.

impl super::ViewerApp {
    /// Where timeline edits are autosaved. An autosave found there that differs from the
    /// restored animation is newer (eframe saves less often), so it is recovered.
    pub fn set_autosave_path(&mut self, path: Option<std::path::PathBuf>) {
        if let Some(p) = &path
            && p.is_file()
        {
            match crate::files::load_animation(p) {
                Ok(a) if a != self.state.animation => {
                    let saved = std::mem::replace(&mut self.state.animation, a);
                    self.timeline.recovered_over = Some(saved);
                    self.timeline.view.can_discard_recovered = true;
                    self.timeline.tell(crate::state::Message::info(format!(
                        "Recovered the autosaved animation from {}.",
                        p.display()
                    )));
                }
                // The settings kept the keys as the autosave did: said, so that after a
                // crash the user knows the keys are the ones they left.
                Ok(a) if !a.keyframes.is_empty() => {
                    self.timeline.tell(crate::state::Message::info(format!(
                        "The last session's animation is back: {} {}, as autosaved.",
                        a.keyframes.len(),
                        if a.keyframes.len() == 1 {
                            "key"
                        } else {
                            "keys"
                        }
                    )));
                }
                Ok(_) => {}
                Err(e) => self.timeline.tell(crate::state::Message::error(format!(
                    "Autosave not recovered: {e:#}"
                ))),
            }
        }
        self.persist.animation.path = path;
        self.persist.animation.mark_written(&self.state.animation);
    }
}
