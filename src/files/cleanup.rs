//! What an interrupted program must not leave behind: every temporary file and lock file
//! in use is registered here, and on SIGINT or SIGTERM a watcher thread removes them all
//! and exits with 128 + the signal (130, 143), as shells expect.
//!
//! The handler runs on an ordinary thread (signal-hook's iterator), not in signal context,
//! so it may take the registry's lock and call the file system.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

static LIVE: Mutex<BTreeSet<PathBuf>> = Mutex::new(BTreeSet::new());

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
                std::process::exit(128 + sig);
            }
        })?;
    Ok(())
}
