//! What the app tells the user: a line of text with a level, so the status bar can colour
//! it and an error never reads like a success.

/// How much a message matters.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Level {
    /// A result: opened, saved, restored.
    #[default]
    Info,
    /// Done, but not all of it, or not as asked.
    Warning,
    /// Not done: the reason, and what was kept.
    Error,
}

/// One message to the user.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Message {
    /// How much it matters.
    pub level: Level,
    /// What it says.
    pub text: String,
    /// It carries on the message before it (a build's progress): it takes that one's
    /// place in the log rather than adding a line.
    pub continues: bool,
}

impl Message {
    /// A result.
    #[must_use]
    pub fn info(text: impl Into<String>) -> Self {
        Self {
            level: Level::Info,
            text: text.into(),
            continues: false,
        }
    }

    /// A partial result.
    #[must_use]
    pub fn warning(text: impl Into<String>) -> Self {
        Self {
            level: Level::Warning,
            text: text.into(),
            continues: false,
        }
    }

    /// A refusal or failure.
    #[must_use]
    pub fn error(text: impl Into<String>) -> Self {
        Self {
            level: Level::Error,
            text: text.into(),
            continues: false,
        }
    }

    /// A step of work under way (a build's progress), carrying on the last message.
    #[must_use]
    pub fn progress(text: impl Into<String>) -> Self {
        Self {
            continues: true,
            ..Self::info(text)
        }
    }

    /// Nothing to say.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.text.is_empty()
    }
}
