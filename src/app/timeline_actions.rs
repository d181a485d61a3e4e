//! Carrying out the timeline panel's actions: transport, edits (with undo), and the
//! animation file's New, Open and Save.

use super::ViewerApp;
use crate::state::Message;
use crate::ui::TimelineAction;

impl ViewerApp {
    /// Carries out what the timeline panel (or a key) asked for.
    pub(super) fn act_timeline(&mut self, action: TimelineAction) {
        use TimelineAction as A;
        // The autosave file is the viewer's own: the user's Save never goes there, since the
        // next autosave would write over it and Discard would put an older animation in it.
        let autosave = self.persist.animation.path.clone();
        let is_autosave =
            |p: &std::path::Path| autosave.as_deref().is_some_and(|a| same_file(a, p));
        let (tl, st, co) = (&mut self.timeline, &mut self.state, &mut self.controls);
        let messages = &mut self.messages;
        let marks_for = &mut self.pointing.marks_for;
        match action {
            A::TogglePlay => tl.toggle_play(st),
            A::PrevKey => tl.jump_key(st, -1),
            A::NextKey => tl.jump_key(st, 1),
            A::Scrub(t) => {
                tl.view.playing = false;
                tl.scrub(st, t);
            }
            A::AddKey => tl.add_key(st, co),
            A::DiscardRecovered => {
                if let Some(saved) = tl.recovered_over.take() {
                    // Undoable like any timeline edit; the autosave then writes it over.
                    co.history
                        .record(super::UndoStep::Timeline(Box::new(st.animation.clone())));
                    st.animation = saved;
                    tl.tell(Message::info(if tl.view.replaced_by_sweep {
                        "Put back the animation the sweep replaced."
                    } else {
                        "Discarded the recovered animation."
                    }));
                }
                tl.view.can_discard_recovered = false;
                tl.view.replaced_by_sweep = false;
            }
            A::Replace => tl.replace_selected(st, co),
            A::Delete => tl.delete_selected(st, co),
            A::Copy => tl.copy(st),
            A::Paste => tl.paste(st, co),
            A::Select(i, additive) => tl.select(i, additive),
            A::Retime(i, t) => tl.retime(st, i, t),
            A::RetimeEnd => tl.end_retime(st, co),
            A::SetInterpolation(m) => tl.set_interpolation(st, co, m),
            A::EditKey {
                index,
                key,
                coalesce,
            } => {
                if coalesce {
                    let mut a = st.animation.clone();
                    if let Some(k) = a.keyframes.get_mut(index) {
                        *k = key;
                    }
                    if a.validate().is_ok() {
                        st.animation = a;
                        // Each step of a drag in the key editor, as its first.
                        tl.follow_edit(st);
                    }
                } else {
                    tl.edit_key(st, co, index, key);
                }
            }
            A::New => {
                let keys = st.animation.keyframes.len();
                co.record_timeline(st);
                st.animation = crate::anim::Animation::default();
                messages.say(Message::info(if keys == 0 {
                    "A new animation: no keys yet.".to_owned()
                } else {
                    format!(
                        "A new animation: {keys} {} cleared (Ctrl+Z brings {} back).",
                        if keys == 1 { "key" } else { "keys" },
                        if keys == 1 { "it" } else { "them" }
                    )
                }));
                tl.view.selected.clear();
                tl.view.playing = false;
                tl.view.playhead = 0.0;
            }
            A::Open => {
                let path = std::path::PathBuf::from(st.animation_path.trim());
                // A failed load leaves the open animation as it was.
                let said = match crate::files::load_animation(&path) {
                    Ok(a) => {
                        co.record_timeline(st);
                        if let Some(m) = &a.mesh {
                            st.mesh = crate::files::source_of(m);
                        }
                        if let Some(style) = &a.style {
                            st.view.style = style.clone();
                            // Its marks are its mesh's.
                            *marks_for = Some(st.mesh.clone());
                        }
                        st.animation = a;
                        tl.view.selected.clear();
                        tl.view.playhead = st.animation.start();
                        tl.show_playhead(st);
                        if is_autosave(&path) {
                            // Opened as a copy: Save goes to the user's own file.
                            st.animation_path = tl
                                .own_path
                                .clone()
                                .unwrap_or_else(|| "animation.json".into());
                            Message::info(format!(
                                "Opened the autosave copy {}. Save writes to {}, not over it.",
                                path.display(),
                                super::messages::full_path(std::path::Path::new(
                                    &st.animation_path
                                ))
                                .display()
                            ))
                        } else {
                            tl.own_path = Some(st.animation_path.clone());
                            Message::info(format!("Opened {}.", path.display()))
                        }
                    }
                    Err(e) => Message::error(format!("Not opened: {e:#}")),
                };
                // Said in the status bar, where the eye is; a mesh the file names is
                // opened later this frame and says so then, after this.
                tl.view.message.clone_from(&said.text);
                messages.animation_opened(said);
            }
            A::Save => {
                let path = std::path::PathBuf::from(st.animation_path.trim());
                let mut a = st.animation.clone();
                a.mesh = Some(st.mesh.to_string());
                a.style = Some(st.view.style.clone());
                let result = if is_autosave(&path) {
                    Err(anyhow::anyhow!(
                        "{} is the autosave file, which the viewer writes over; give the \
                         animation a file of its own",
                        path.display()
                    ))
                } else {
                    crate::files::save_animation(&path, &a)
                };
                if result.is_ok() {
                    tl.own_path = Some(st.animation_path.clone());
                }
                let said = match result {
                    // The whole path: a relative one is in the folder the viewer started
                    // in, which the file browser (at home) does not show first.
                    Ok(()) => Message::info(format!(
                        "Saved {}.",
                        super::messages::full_path(&path).display()
                    )),
                    Err(e) => Message::error(format!("Not saved: {e:#}")),
                };
                tl.view.message.clone_from(&said.text);
                messages.say(said);
            }
            A::Export => self.exporter.show_dialog(true),
        }
    }
}

/// Whether `a` and `b` name one file: by their real paths where both exist, else by their
/// whole paths.
pub(super) fn same_file(a: &std::path::Path, b: &std::path::Path) -> bool {
    match (std::fs::canonicalize(a), std::fs::canonicalize(b)) {
        (Ok(a), Ok(b)) => a == b,
        _ => super::messages::full_path(a) == super::messages::full_path(b),
    }
}
