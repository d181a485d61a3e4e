//! What must survive a crash, written by the clock rather than by frames.
//!
//! An idle egui window draws no frames, so a budget counted in frame times is never
//! reached. Each kept state instead remembers *when* its first unsaved change happened; the
//! write is due [`AUTOSAVE_SECONDS`] after that, and the app asks egui for a repaint at that
//! moment (`request_repaint_after`), so it happens whatever the window does. A write is also
//! due at once when the window loses focus, and at exit.
//!
//! The states kept this way, each in the app's storage folder:
//! - `autosave.anim.json`: the timeline's animation, offered back after a crash;
//! - `settings.json`: the whole viewer state (settings, bookmarks, recent files, the pose and
//!   the animation). eframe's own store is written only every 30 s, not atomically, so it is
//!   only the fallback for a first start after an upgrade.
//!
//! The writes run on a thread of their own: no file IO on the UI thread.

use std::path::PathBuf;
use std::sync::mpsc;
use std::time::{Duration, Instant};

/// Seconds from the first unsaved change to its write.
pub const AUTOSAVE_SECONDS: f64 = 1.0;

/// When a kept state's write is due: [`AUTOSAVE_SECONDS`] after its first unsaved change.
#[derive(Debug, Default, Clone, Copy)]
pub struct Deadline {
    since: Option<Instant>,
}

impl Deadline {
    /// Notes whether the state has unsaved changes at `now`; true when its write is due
    /// (`now_please`: at once, as on focus loss or exit).
    pub fn due(&mut self, dirty: bool, now: Instant, now_please: bool) -> bool {
        if !dirty {
            self.since = None;
            return false;
        }
        let since = *self.since.get_or_insert(now);
        now_please || now.saturating_duration_since(since).as_secs_f64() >= AUTOSAVE_SECONDS
    }

    /// How long until the pending write is due; `None` with nothing pending.
    #[must_use]
    pub fn wait(&self, now: Instant) -> Option<Duration> {
        let since = self.since?;
        let due = since + Duration::from_secs_f64(AUTOSAVE_SECONDS);
        Some(due.saturating_duration_since(now))
    }

    /// The write was handed over: nothing is pending.
    pub fn written(&mut self) {
        self.since = None;
    }
}

/// One file to write.
struct Job {
    path: PathBuf,
    bytes: Vec<u8>,
    what: &'static str,
}

/// The writing thread: jobs in, error messages out. Dropping it waits for what was handed
/// over, so an exit never cuts a write short.
pub struct Writer {
    jobs: Option<mpsc::Sender<Job>>,
    failures: mpsc::Receiver<String>,
    thread: Option<std::thread::JoinHandle<()>>,
}

impl Writer {
    /// Starts the thread; `wake` is called after a failure so the window shows it.
    #[must_use]
    pub fn new(wake: Box<dyn Fn() + Send>) -> Self {
        let (jobs, inbox) = mpsc::channel::<Job>();
        let (report, failures) = mpsc::channel();
        let thread = std::thread::Builder::new()
            .name("hyperarc-autosave".into())
            .spawn(move || {
                for job in inbox {
                    if let Err(e) = write(&job) {
                        let _ = report.send(format!("{} not saved: {e:#}", job.what));
                        wake();
                    }
                }
            });
        let (jobs, thread) = match thread {
            Ok(t) => (Some(jobs), Some(t)),
            // No thread: the jobs are written where they are handed over (see `send`).
            Err(_) => (None, None),
        };
        Self {
            jobs,
            failures,
            thread,
        }
    }

    /// Hands `bytes` over to be written to `path`; `what` names the state in messages.
    pub fn send(&self, path: PathBuf, bytes: Vec<u8>, what: &'static str) -> Option<String> {
        let job = Job { path, bytes, what };
        let job = match &self.jobs {
            Some(tx) => match tx.send(job) {
                Ok(()) => return None,
                Err(mpsc::SendError(job)) => job,
            },
            None => job,
        };
        write(&job)
            .err()
            .map(|e| format!("{what} not saved: {e:#}", what = job.what))
    }

    /// The failures reported since the last call.
    pub fn failures(&self) -> Vec<String> {
        self.failures.try_iter().collect()
    }

    /// Waits until everything handed over is written.
    pub fn finish(&mut self) {
        drop(self.jobs.take());
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

impl Drop for Writer {
    fn drop(&mut self) {
        self.finish();
    }
}

fn write(job: &Job) -> anyhow::Result<()> {
    // The storage folder does not exist before eframe's first save.
    if let Some(dir) = job.path.parent()
        && !dir.as_os_str().is_empty()
    {
        std::fs::create_dir_all(dir)?;
    }
    crate::files::write_atomic(&job.path, &job.bytes)
}

/// One kept state: where it goes, what was last handed over, and its deadline.
pub struct Kept<T> {
    /// Where it is written (none: not kept, as in tests).
    pub path: Option<PathBuf>,
    written: Option<T>,
    deadline: Deadline,
}

impl<T> Default for Kept<T> {
    fn default() -> Self {
        Self {
            path: None,
            written: None,
            deadline: Deadline::default(),
        }
    }
}

impl<T: Clone + PartialEq> Kept<T> {
    /// Marks `value` as already on disk (just loaded).
    pub fn mark_written(&mut self, value: &T) {
        self.written = Some(value.clone());
        self.deadline.written();
    }

    /// The value to write now, if it changed and its write is due; marks it as handed over.
    pub fn take_due(&mut self, value: &T, now: Instant, now_please: bool) -> Option<PathBuf> {
        let path = self.path.clone()?;
        let dirty = self.written.as_ref() != Some(value);
        if !self.deadline.due(dirty, now, now_please) {
            return None;
        }
        self.mark_written(value);
        Some(path)
    }

    /// How long until a pending write is due.
    #[must_use]
    pub fn wait(&self, now: Instant) -> Option<Duration> {
        self.path.as_ref()?;
        self.deadline.wait(now)
    }
}

/// The states the window keeps by the clock (see the module docs).
pub struct Persist {
    /// The timeline's animation, for recovery after a crash.
    pub animation: Kept<crate::anim::Animation>,
    /// The whole viewer state.
    pub settings: Kept<crate::state::ViewerState>,
    writer: Writer,
}

impl Persist {
    /// Nothing kept until paths are set; `wake` repaints the window after a failed write.
    #[must_use]
    pub fn new(wake: Box<dyn Fn() + Send>) -> Self {
        Self {
            animation: Kept::default(),
            settings: Kept::default(),
            writer: Writer::new(wake),
        }
    }

    /// Hands over whatever is due at `now` (`now_please`: everything changed, at once).
    /// Returns the failures to show, and how long until the next write is due.
    pub fn tick(
        &mut self,
        state: &crate::state::ViewerState,
        now: Instant,
        now_please: bool,
    ) -> (Vec<String>, Option<Duration>) {
        let mut failures = self.writer.failures();
        if let Some(path) = self.animation.take_due(&state.animation, now, now_please) {
            match state.animation.to_json() {
                Ok(json) => failures.extend(self.writer.send(path, json.into_bytes(), "Autosave")),
                Err(e) => failures.push(format!("Autosave not saved: {e}")),
            }
        }
        if let Some(path) = self.settings.take_due(state, now, now_please) {
            match serde_json::to_vec(state) {
                Ok(json) => failures.extend(self.writer.send(path, json, "Settings")),
                Err(e) => failures.push(format!("Settings not saved: {e}")),
            }
        }
        let wait = [self.animation.wait(now), self.settings.wait(now)]
            .into_iter()
            .flatten()
            .min();
        (failures, wait)
    }

    /// Writes everything changed and waits until it is on disk (at exit).
    pub fn finish(&mut self, state: &crate::state::ViewerState) {
        let _ = self.tick(state, Instant::now(), true);
        self.writer.finish();
    }
}

/// The viewer state a previous run wrote to `path`, if it reads back.
#[must_use]
pub fn read_settings(path: &std::path::Path) -> Option<crate::state::ViewerState> {
    if !path.is_file() {
        return None;
    }
    let text =
        crate::files::read_text(path, "settings file", crate::files::MAX_DOCUMENT_BYTES).ok()?;
    serde_json::from_str::<crate::state::ViewerState>(&text)
        .ok()
        .map(crate::state::ViewerState::sanitized)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_write_is_due_by_the_clock_from_the_first_change() {
        let t0 = Instant::now();
        let mut d = Deadline::default();
        assert!(!d.due(false, t0, false));
        assert_eq!(d.wait(t0), None);
        assert!(!d.due(true, t0, false));
        let later = t0 + Duration::from_millis(500);
        // Further changes do not push the deadline back.
        assert!(!d.due(true, later, false));
        assert_eq!(
            d.wait(later),
            Some(Duration::from_secs_f64(AUTOSAVE_SECONDS) - Duration::from_millis(500))
        );
        assert!(d.due(true, t0 + Duration::from_secs_f64(AUTOSAVE_SECONDS), false));
        // Focus loss or exit: at once.
        let mut e = Deadline::default();
        assert!(e.due(true, t0, true));
    }

    #[test]
    fn a_kept_state_is_handed_over_once_per_change() {
        let t0 = Instant::now();
        let mut k = Kept::<u32> {
            path: Some(PathBuf::from("x")),
            ..Kept::default()
        };
        k.mark_written(&1);
        assert_eq!(k.take_due(&1, t0, true), None, "unchanged");
        assert_eq!(k.take_due(&2, t0, false), None, "not yet due");
        let due = t0 + Duration::from_secs(3);
        assert_eq!(k.take_due(&2, due, false), Some(PathBuf::from("x")));
        assert_eq!(k.take_due(&2, due, false), None, "already handed over");
        assert_eq!(k.wait(due), None);
    }
}
