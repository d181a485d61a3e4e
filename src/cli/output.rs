//! Writing to standard output without panicking: `println!` panics on a full disk
//! (`> /dev/full`) or a closed pipe (`| head`). Here a closed pipe ends the program quietly
//! with status 141, as Unix tools do, and any other failure is an error with a message.

use std::io::Write;

/// Why standard output could not be written.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// The reader went away (`| head`): not worth a message.
    #[error("standard output was closed")]
    BrokenPipe,
    /// Anything else (a full disk, a device error).
    #[error("cannot write to standard output: {0}")]
    Io(std::io::Error),
}

impl From<std::io::Error> for OutputError {
    fn from(e: std::io::Error) -> Self {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            Self::BrokenPipe
        } else {
            Self::Io(e)
        }
    }
}

/// The exit status for a closed standard output: 128 + SIGPIPE.
pub const BROKEN_PIPE_STATUS: u8 = 141;

/// Writes `text` to standard output and flushes it.
pub fn text(text: &str) -> Result<(), OutputError> {
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())?;
    out.flush()?;
    Ok(())
}

/// Writes `text` and a newline to standard output.
pub fn line(text: &str) -> Result<(), OutputError> {
    self::text(&format!("{text}\n"))
}

/// Writes a note to standard error; a closed standard error is no reason to fail.
pub fn note(text: &str) {
    let _ = writeln!(std::io::stderr(), "{text}");
}
