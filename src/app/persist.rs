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

/// Seconds from a change of the orientation alone to its write: while auto-rotate or
/// playback turns the view, the settings are not rewritten every second.
pub const POSE_SECONDS: f64 = 10.0;

/// When a kept state's write is due: [`AUTOSAVE_SECONDS`] after its first unsaved change.
#[derive(Debug, Default, Clone, Copy)]
pub struct Deadline {
    since: Option<Instant>,
    /// Seconds from `since` to the write.
    after: f64,
}

impl Deadline {
    /// Notes whether the state has unsaved changes at `now`; true when its write is due,
    /// `after` seconds from the first change (the smallest asked for since then wins), or
    /// at once with `now_please` (focus loss, exit).
    pub fn due_after(&mut self, dirty: bool, now: Instant, now_please: bool, after: f64) -> bool {
        if !dirty {
            self.since = None;
            return false;
        }
        if self.since.is_none() {
            self.after = after;
        }
        self.after = self.after.min(after);
        let since = *self.since.get_or_insert(now);
        now_please || now.saturating_duration_since(since).as_secs_f64() >= self.after
    }

    /// How long until the pending write is due; `None` with nothing pending.
    #[must_use]
    pub fn wait(&self, now: Instant) -> Option<Duration> {
        let since = self.since?;
        let due = since + Duration::from_secs_f64(self.after.max(0.0));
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
    failures: mpsc::Receiver<(&'static str, String)>,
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
                        let _ = report.send((job.what, format!("{} not saved: {e:#}", job.what)));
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
    /// A failure when no thread runs comes back at once.
    pub fn send(
        &self,
        path: PathBuf,
        bytes: Vec<u8>,
        what: &'static str,
    ) -> Option<(&'static str, String)> {
        let job = Job { path, bytes, what };
        let job = match &self.jobs {
            Some(tx) => match tx.send(job) {
                Ok(()) => return None,
                Err(mpsc::SendError(job)) => job,
            },
            None => job,
        };
        write(&job).err().map(|e| {
            (
                job.what,
                format!("{what} not saved: {e:#}", what = job.what),
            )
        })
    }

    /// The failures reported since the last call: the state and the message.
    pub fn failures(&self) -> Vec<(&'static str, String)> {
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
        self.take_due_after(value, now, now_please, |_, _| AUTOSAVE_SECONDS)
    }

    /// [`Self::take_due`] with the delay a change deserves: `after(written, value)`.
    pub fn take_due_after(
        &mut self,
        value: &T,
        now: Instant,
        now_please: bool,
        after: impl Fn(&T, &T) -> f64,
    ) -> Option<PathBuf> {
        let path = self.path.clone()?;
        let dirty = self.written.as_ref() != Some(value);
        let seconds = self
            .written
            .as_ref()
            .filter(|_| dirty)
            .map_or(AUTOSAVE_SECONDS, |w| after(w, value));
        if !self.deadline.due_after(dirty, now, now_please, seconds) {
            return None;
        }
        self.mark_written(value);
        Some(path)
    }

    /// The last write failed: the value counts as unsaved again, and is retried.
    pub fn forget(&mut self) {
        self.written = None;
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
        let mut failed = self.writer.failures();
        if let Some(path) = self.animation.take_due(&state.animation, now, now_please) {
            match state.animation.to_json() {
                Ok(json) => failed.extend(self.writer.send(path, json.into_bytes(), "Autosave")),
                Err(e) => failed.push(("Autosave", format!("Autosave not saved: {e}"))),
            }
        }
        let after = |written: &crate::state::ViewerState, now: &crate::state::ViewerState| {
            let mut same_but_pose = written.clone();
            (same_but_pose.base, same_but_pose.playhead_s) = (now.base, now.playhead_s);
            if same_but_pose == *now {
                POSE_SECONDS
            } else {
                AUTOSAVE_SECONDS
            }
        };
        if let Some(path) = self.settings.take_due_after(state, now, now_please, after) {
            match serde_json::to_vec(state) {
                Ok(json) => failed.extend(self.writer.send(path, json, "Settings")),
                Err(e) => failed.push(("Settings", format!("Settings not saved: {e}"))),
            }
        }
        // What failed is unsaved still: it is tried again at its next deadline.
        for (what, _) in &failed {
            match *what {
                "Autosave" => self.animation.forget(),
                _ => self.settings.forget(),
            }
        }
        let wait = [self.animation.wait(now), self.settings.wait(now)]
            .into_iter()
            .flatten()
            .min();
        (failed.into_iter().map(|(_, m)| m).collect(), wait)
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
        assert!(!d.due_after(false, t0, false, AUTOSAVE_SECONDS));
        assert_eq!(d.wait(t0), None);
        assert!(!d.due_after(true, t0, false, AUTOSAVE_SECONDS));
        let later = t0 + Duration::from_millis(500);
        // Further changes do not push the deadline back.
        assert!(!d.due_after(true, later, false, AUTOSAVE_SECONDS));
        assert_eq!(
            d.wait(later),
            Some(Duration::from_secs_f64(AUTOSAVE_SECONDS) - Duration::from_millis(500))
        );
        assert!(d.due_after(
            true,
            t0 + Duration::from_secs_f64(AUTOSAVE_SECONDS),
            false,
            AUTOSAVE_SECONDS
        ));
        // Focus loss or exit: at once.
        let mut e = Deadline::default();
        assert!(e.due_after(true, t0, true, AUTOSAVE_SECONDS));
    }

    #[test]
    fn a_change_of_the_orientation_alone_waits_longer() {
        let t0 = Instant::now();
        let mut k = Kept::<(u32, u32)> {
            path: Some(PathBuf::from("x")),
            ..Kept::default()
        };
        // The second field plays the pose: changing it alone waits POSE_SECONDS.
        let after = |w: &(u32, u32), v: &(u32, u32)| {
            if w.0 == v.0 {
                POSE_SECONDS
            } else {
                AUTOSAVE_SECONDS
            }
        };
        k.mark_written(&(1, 1));
        let just_after = t0 + Duration::from_secs_f64(AUTOSAVE_SECONDS + 0.1);
        assert_eq!(k.take_due_after(&(1, 2), t0, false, after), None);
        assert_eq!(
            k.take_due_after(&(1, 3), just_after, false, after),
            None,
            "pose only"
        );
        let later = t0 + Duration::from_secs_f64(POSE_SECONDS);
        assert!(k.take_due_after(&(1, 3), later, false, after).is_some());
        // Any other change is due after AUTOSAVE_SECONDS, counted from the first change.
        assert_eq!(k.take_due_after(&(1, 4), later, false, after), None);
        assert_eq!(
            k.take_due_after(&(2, 4), later + Duration::from_secs_f64(0.5), false, after),
            None
        );
        assert!(
            k.take_due_after(
                &(2, 4),
                later + Duration::from_secs_f64(AUTOSAVE_SECONDS),
                false,
                after
            )
            .is_some()
        );
        // A failed write is retried: the value counts as unsaved.
        k.forget();
        assert_eq!(k.take_due_after(&(2, 4), later, false, after), None);
        assert!(k.take_due_after(&(2, 4), later, true, after).is_some());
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
