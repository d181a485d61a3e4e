//! The one dispatcher of [`Action`]s (keys, the toolbar, devices; panel and timeline
//! actions through it), and the help window's rows, read from the one bindings table in
//! `ui::bindings`.

use super::ViewerApp;
use crate::math::Plane;
pub use crate::ui::{Action, CONSTRAIN_KEY, KEY_BINDINGS, KeyBinding, POINTER_BINDINGS, Trigger};

/// The slice offset's key step, in circumradii.
const SLICE_STEP: f32 = 0.02;

/// The help window's rows: the pointer, then every key binding, a plane's + and − keys
/// on one row.
#[must_use]
pub fn help_rows() -> Vec<(String, String)> {
    let mut rows: Vec<(String, String)> = POINTER_BINDINGS
        .iter()
        .map(|&(k, v)| (k.to_owned(), v.to_owned()))
        .collect();
    let mut keys = KEY_BINDINGS.iter().peekable();
    while let Some(b) = keys.next() {
        if let Action::Step { plane, sign: 1 } = b.action
            && let Some(minus) = keys.next_if(|n| n.action == Action::Step { plane, sign: -1 })
            && let Some(p) = Plane::ALL.get(plane)
        {
            rows.push((
                format!("{} / {}", b.label, minus.label),
                format!("{} plane + / − (Shift: a fifth of the step)", p.name()),
            ));
        } else {
            rows.push((b.label.to_owned(), b.help.to_owned()));
        }
    }
    rows.extend(
        crate::ui::EGUI_BINDINGS
            .iter()
            .map(|&(k, v)| (k.to_owned(), v.to_owned())),
    );
    rows
}

impl Trigger {
    fn matches(self, event: &egui::Event) -> bool {
        match (self, event) {
            (Self::Text(t), egui::Event::Text(typed)) => typed == t,
            (Self::Copy, egui::Event::Copy) => true,
            (Self::Paste, egui::Event::Paste(_)) => true,
            (
                _,
                egui::Event::Key {
                    key,
                    pressed: true,
                    modifiers: m,
                    ..
                },
            ) => match self {
                Self::Any(k) => k == *key,
                Self::Plain(k) => k == *key && !m.command && !m.alt,
                Self::Command(k) => k == *key && m.command && !m.shift,
                Self::CommandShift(k) => k == *key && m.command && m.shift,
                Self::Text(_) | Self::Copy | Self::Paste => false,
            },
            _ => false,
        }
    }
}

/// The binding an event sets off, if any.
#[must_use]
pub fn binding_for(event: &egui::Event) -> Option<&'static KeyBinding> {
    let repeat = matches!(event, egui::Event::Key { repeat: true, .. });
    KEY_BINDINGS
        .iter()
        .find(|b| (b.repeats || !repeat) && b.triggers.iter().any(|t| t.matches(event)))
}

impl ViewerApp {
    /// Acts on this frame's keys, unless a text field has the keyboard.
    pub(super) fn keys(&mut self, ctx: &egui::Context) {
        if ctx.memory(|m| m.focused().is_some()) {
            return;
        }
        // The file browser in front takes no shortcut but Esc and Ctrl+Q: a key meant for
        // its path box or filter must not turn, play or delete behind it. (The export
        // dialog stays open through a whole export: the view's keys still work then.)
        let dialog = self.browser.open;
        let events = ctx.input(|i| i.events.clone());
        for event in &events {
            let Some(binding) = binding_for(event) else {
                continue;
            };
            if dialog && !matches!(binding.action, Action::CloseDialogs | Action::Quit) {
                continue;
            }
            let shift = matches!(event, egui::Event::Key { modifiers, .. } if modifiers.shift);
            if binding.action == Action::TogglePanels {
                // Tab is ours while nothing has the keyboard: egui would otherwise move
                // focus to a button, which then swallows the single-key shortcuts.
                ctx.memory_mut(|m| m.move_focus(egui::FocusDirection::None));
            }
            self.dispatch(binding.action.clone(), shift);
        }
    }

    /// The one dispatcher: every key, toolbar button and (through `Panel` and `Timeline`)
    /// panel action ends here.
    pub(super) fn dispatch(&mut self, action: Action, shift: bool) {
        let (st, co) = (&mut self.state, &mut self.controls);
        match action {
            // What it undid is the status bar's message, as any result: a later one
            // replaces it (it was a note of its own, kept through later actions).
            Action::Undo | Action::Redo => {
                let mesh_before = st.mesh.clone();
                let keys_before = st.animation.clone();
                if action == Action::Undo {
                    co.undo(st);
                } else {
                    co.redo(st);
                }
                if st.animation != keys_before {
                    // A view that followed the playhead follows the keys back.
                    let undo = action == Action::Undo;
                    self.timeline.follow_undo(undo, &keys_before, st);
                }
                if st.mesh != mesh_before {
                    // A step that brings a mesh back (Reset's) brings its marks with it.
                    self.pointing.marks_for = Some(st.mesh.clone());
                }
                let said = std::mem::take(&mut co.said);
                if !said.is_empty() {
                    self.messages.say(crate::state::Message::info(said));
                }
            }
            Action::Help => co.help_open = !co.help_open,
            Action::Home => {
                co.home(st);
                self.framer.requested = true;
                self.messages.say(crate::state::Message::info(
                    "Home: back to the identity orientation (Ctrl+Z goes back).",
                ));
            }
            Action::Frame => self.framer.requested = true,
            Action::Snap => co.snap(st),
            Action::ToggleAutoRotate => st.auto_rotate.on = !st.auto_rotate.on,
            Action::Step { plane, sign } => {
                let fine = if shift { 0.2 } else { 1.0 };
                let deg = f64::from(st.controls.key_step_deg) * fine * f64::from(sign);
                if let Some(&p) = Plane::ALL.get(plane) {
                    co.key_step(st, p, deg);
                }
            }
            Action::SliceStep { sign } => {
                let step = if shift { 0.005 } else { SLICE_STEP };
                let slice = &mut st.view.slice;
                if slice.mode == crate::scene::ViewMode::Retina {
                    // Moved unseen, the hyperplane would come back elsewhere in the slice.
                    self.messages.say(crate::state::Message::info(
                        "The retina has no hyperplane: [ and ] move it in the other modes.",
                    ));
                } else {
                    slice.offset = (slice.offset + step * f32::from(sign)).clamp(-1.5, 1.5);
                }
            }
            Action::Timeline(a) => self.act_timeline(a),
            Action::Panel(a) => {
                let pose = self.state.pose();
                self.act(a, pose);
            }
            Action::Stats => st.display.stats = !st.display.stats,
            Action::TogglePanels => {
                let d = &mut st.display;
                let show = !(d.side_panel || d.timeline);
                (d.side_panel, d.timeline) = (show, show);
            }
            Action::CloseDialogs
            | Action::FullScreen
            | Action::OpenFile
            | Action::SaveScene
            | Action::Screenshot
            | Action::Quit => self.act_window_key(&action),
        }
    }

    /// The keys that act on the window and its dialogs rather than the state.
    fn act_window_key(&mut self, action: &Action) {
        let pose = self.state.pose();
        match action {
            Action::CloseDialogs => {
                // The one in front: the browser (it may be the export dialog's, for its
                // folder), else the others.
                if self.browser.open {
                    self.browser.open = false;
                } else {
                    self.controls.help_open = false;
                    self.exporter.show_dialog(false);
                }
            }
            Action::FullScreen => self.window.toggle_full_screen = true,
            Action::OpenFile => self.act(crate::ui::PanelAction::Browse, pose),
            Action::SaveScene => self.act(crate::ui::PanelAction::SaveScene, pose),
            Action::Screenshot => self.start_screenshot(),
            Action::Quit => self.window.quit = true,
            _ => {}
        }
    }
}
