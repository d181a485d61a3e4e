//! What the app tells the user: the status bar's latest message (coloured and marked by
//! level), an error's toast by the view that stays until dismissed or replaced, and the log
//! of the last messages, which opens from the status bar. Every part of the app hands its
//! messages here rather than writing a line of its own.

use std::collections::VecDeque;

use crate::state::{Level, Message};

/// Messages the log keeps.
pub const LOG_LENGTH: usize = 100;

/// The status bar's message, the toast and the log.
#[derive(Debug, Default)]
pub struct Messages {
    status: Message,
    /// An animation file opened this frame: its message stays after the mesh it names is
    /// opened.
    opened_animation: Option<Message>,
    /// The error shown by the view, until dismissed or replaced.
    toast: Option<Message>,
    /// The last [`LOG_LENGTH`] messages, oldest first.
    log: VecDeque<Message>,
    /// The log's window is open.
    pub log_open: bool,
}

impl Messages {
    /// Says `message` in the status bar (an error also by the view) and logs it.
    pub fn say(&mut self, message: Message) {
        if message.is_empty() {
            return;
        }
        if message.continues
            && let Some(last) = self.log.back_mut()
        {
            last.clone_from(&message);
        } else {
            if self.log.len() == LOG_LENGTH {
                self.log.pop_front();
            }
            self.log.push_back(message.clone());
        }
        self.toast = (message.level == Level::Error).then(|| message.clone());
        self.status = message;
    }

    /// Clears the status bar (a new mesh is being opened and will say so).
    pub fn clear(&mut self) {
        self.status = Message::default();
    }

    /// Says that an animation file was opened (or not); a mesh it names is said after it.
    pub fn animation_opened(&mut self, message: Message) {
        self.say(message.clone());
        self.opened_animation = Some(message);
    }

    /// What opening a mesh said this frame, if anything: after an animation opened this
    /// frame its message stays, unless the mesh failed, which is said after it.
    pub fn mesh_opened(&mut self, message: Option<Message>) {
        let animation = self.opened_animation.take();
        let Some(msg) = message else { return };
        match animation {
            Some(_) if msg.level == Level::Info => self.log_only(msg),
            Some(anim) => self.say(Message {
                level: msg.level,
                text: format!("{} {}", anim.text, msg.text),
                continues: false,
            }),
            None => self.say(msg),
        }
    }

    /// Logs `message` without showing it.
    fn log_only(&mut self, message: Message) {
        if self.log.len() == LOG_LENGTH {
            self.log.pop_front();
        }
        self.log.push_back(message);
    }

    /// The status bar's message.
    #[must_use]
    pub fn status(&self) -> &Message {
        &self.status
    }

    /// The error the view shows, if any.
    #[must_use]
    pub fn toast(&self) -> Option<&Message> {
        self.toast.as_ref()
    }

    /// The user closed the toast.
    pub fn dismiss_toast(&mut self) {
        self.toast = None;
    }

    /// The log, oldest first.
    pub fn log(&self) -> impl DoubleEndedIterator<Item = &Message> + ExactSizeIterator {
        self.log.iter()
    }
}

/// `path` made absolute against the folder the viewer runs in, for messages: where a
/// relative path was written is otherwise a guess.
pub(super) fn full_path(path: &std::path::Path) -> std::path::PathBuf {
    std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_toast_until_replaced_and_the_log_keeps_the_last_hundred() {
        let mut m = Messages::default();
        m.say(Message::error("Not opened: line 1"));
        assert_eq!(
            m.toast().map(|t| t.text.as_str()),
            Some("Not opened: line 1")
        );
        m.say(Message::info("Opened the 24-cell."));
        assert!(m.toast().is_none(), "a success replaces the error's toast");
        m.say(Message::error("again"));
        m.dismiss_toast();
        assert!(m.toast().is_none());
        assert_eq!(m.status().text, "again", "dismissing keeps the status line");
        for i in 0..150 {
            m.say(Message::info(format!("{i}")));
        }
        assert_eq!(m.log().len(), LOG_LENGTH);
        assert_eq!(m.log().next().map(|l| l.text.as_str()), Some("50"));
        assert_eq!(m.log().last().map(|l| l.text.as_str()), Some("149"));
    }

    #[test]
    fn progress_takes_the_last_line_of_the_log_and_a_result_adds_its_own() {
        let mut m = Messages::default();
        m.say(Message::info("Building implicit: glome @ 20…"));
        for p in [10, 40, 90] {
            m.say(Message::progress(format!(
                "Building implicit: glome @ 20… {p} %"
            )));
            assert_eq!(
                m.status().text,
                format!("Building implicit: glome @ 20… {p} %")
            );
        }
        m.say(Message::info("Opened implicit: glome @ 20."));
        let lines: Vec<&str> = m.log().map(|l| l.text.as_str()).collect();
        assert_eq!(
            lines,
            [
                "Building implicit: glome @ 20… 90 %",
                "Opened implicit: glome @ 20."
            ]
        );
    }
}
