//! What the status bar says: the last result or error the user caused, with its level.
//! Every part of the app hands its messages here rather than writing the line itself.

use crate::state::{Level, Message};

/// The status bar's message.
#[derive(Debug, Default)]
pub struct Messages {
    status: Message,
    /// An animation file opened this frame: its message stays after the mesh it names is
    /// opened.
    opened_animation: Option<Message>,
}

impl Messages {
    /// Says `message` in the status bar.
    pub fn say(&mut self, message: Message) {
        self.status = message;
    }

    /// Clears the status bar (a new mesh is being opened and will say so).
    pub fn clear(&mut self) {
        self.status = Message::default();
    }

    /// Says that an animation file was opened (or not); a mesh it names is said after it.
    pub fn animation_opened(&mut self, message: Message) {
        self.status = message.clone();
        self.opened_animation = Some(message);
    }

    /// What opening a mesh said this frame, if anything: after an animation opened this
    /// frame its message stays, unless the mesh failed, which is said after it.
    pub fn mesh_opened(&mut self, message: Option<Message>) {
        let animation = self.opened_animation.take();
        let Some(msg) = message else { return };
        self.status = match animation {
            Some(anim) if msg.level == Level::Info => anim,
            Some(anim) => Message {
                level: msg.level,
                text: format!("{} {}", anim.text, msg.text),
            },
            None => msg,
        };
    }

    /// The status bar's message.
    #[must_use]
    pub fn status(&self) -> &Message {
        &self.status
    }
}
