//! What an interrupted program must not leave behind: every temporary file and lock file
//! in use is registered here, and on SIGINT or SIGTERM a watcher thread removes them all
//! and exits with 128 + the signal (130, 143), as shells expect.
//!
//! The handler runs on an ordinary thread (signal-hook's iterator), not in signal context,
//! so it may take the registry's lock and call the file system. A window registers a way
//! to close itself ([`on_interrupt_close_with`]): it is asked to close as its close button
//! would (so its last autosave is written), and the process exits with 130 or 143 once it
//! has, or after [`CLOSE_GRACE`] if it does not.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

static LIVE: Mutex<BTreeSet<PathBuf>> = Mutex::new(BTreeSet::new());

/// How to close the window on an interrupt, when one is open.
type Close = Box<dyn Fn() + Send>;
static CLOSE: Mutex<Option<Close>> = Mutex::new(None);

/// The signal that interrupted the program (0: none).
static SIGNAL: std::sync::atomic::AtomicI32 = std::sync::atomic::AtomicI32::new(0);

/// How long a window may take to close on an interrupt before the process exits anyway.
pub const CLOSE_GRACE: std::time::Duration = std::time::Duration::from_secs(5);

/// On SIGINT or SIGTERM, `close` is called instead of exiting at once (the window closes
/// and saves); the program's exit status is then [`interrupted`]'s.
pub fn on_interrupt_close_with(close: Close) {
    if let Ok(mut c) = CLOSE.lock() {
        *c = Some(close);
    }
}

/// The exit status an interrupt asks for (130 for SIGINT, 143 for SIGTERM), if one came.
#[must_use]
pub fn interrupted() -> Option<u8> {
    let sig = SIGNAL.load(std::sync::atomic::Ordering::SeqCst);
    u8::try_from(128 + sig).ok().filter(|_| sig > 0)
}

/// Registers `path` for removal if the program is interrupted.
pub fn register(path: &Path) {
    if let Ok(mut live) = LIVE.lock() {
        live.insert(path.to_path_buf());
    }
}

/// `path` is gone or kept for good: no longer removed on an interrupt.
pub fn unregister(path: &Path) {
    if let Ok(mut live) = LIVE.lock() {
        live.remove(path);
    }
}

/// Removes every registered path (on an interrupt).
fn remove_all() {
    let paths = match LIVE.lock() {
        Ok(mut live) => std::mem::take(&mut *live),
        Err(poisoned) => std::mem::take(&mut *poisoned.into_inner()),
    };
    for p in paths {
        let _ = std::fs::remove_file(&p);
    }
}

/// Starts the watcher: on SIGINT or SIGTERM, the temporaries go and the program exits with
/// 130 or 143. Fails only when the signals cannot be watched.
pub fn on_interrupt_remove_temporaries() -> std::io::Result<()> {
    use signal_hook::consts::{SIGINT, SIGTERM};
    let mut signals = signal_hook::iterator::Signals::new([SIGINT, SIGTERM])?;
    std::thread::Builder::new()
        .name("hyperarc-signals".into())
        .spawn(move || {
            if let Some(sig) = signals.forever().next() {
                remove_all();
                SIGNAL.store(sig, std::sync::atomic::Ordering::SeqCst);
                let close = CLOSE.lock().ok().and_then(|mut c| c.take());
                if let Some(close) = close {
                    close();
                    std::thread::sleep(CLOSE_GRACE);
                    remove_all();
                }
                std::process::exit(128 + sig);
            }
        })?;
    Ok(())
}
