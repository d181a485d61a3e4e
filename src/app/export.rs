//! The window's animation export, on a worker thread with its own offscreen GPU device,
//! so the UI stays responsive; progress and cancel go through atomics.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc;

use crate::anim::Animation;
use crate::files::{ExportOptions, ExportSummary, ExportTarget};
use crate::mesh::Mesh4;
use crate::scene::Scene;
use crate::state::{ExportFormat, ExportSettings};
use crate::ui::ExportAction;

/// A running export.
#[derive(Debug)]
pub struct ExportJob {
    done: Arc<AtomicUsize>,
    total: Arc<AtomicUsize>,
    cancel: Arc<AtomicBool>,
    result: mpsc::Receiver<Result<ExportSummary, String>>,
    path: String,
}

impl ExportJob {
    /// Starts exporting `anim` as `settings` say.
    pub fn start(
        anim: &Animation,
        mesh: Arc<Mesh4>,
        scene: &Scene,
        settings: &ExportSettings,
    ) -> Self {
        let path = std::path::PathBuf::from(settings.path.trim());
        let target = match settings.format {
            ExportFormat::Gif => ExportTarget::Gif(path),
            ExportFormat::Frames => ExportTarget::Frames(path),
            ExportFormat::Mp4 => ExportTarget::Mp4(path),
        };
        let opts = ExportOptions {
            fps: settings.fps,
            size: [settings.width, settings.height],
            target,
            force: false,
        };
        let (done, total, cancel) = (
            Arc::new(AtomicUsize::new(0)),
            Arc::new(AtomicUsize::new(0)),
            Arc::new(AtomicBool::new(false)),
        );
        let (tx, rx) = mpsc::channel();
        let (anim, scene) = (anim.clone(), scene.clone());
        let (d, t, c) = (Arc::clone(&done), Arc::clone(&total), Arc::clone(&cancel));
        std::thread::spawn(move || {
            let r = crate::files::export_animation(&anim, &mesh, &scene, &opts, &mut |n, of| {
                d.store(n, Ordering::Relaxed);
                t.store(of, Ordering::Relaxed);
                !c.load(Ordering::Relaxed)
            });
            let _ = tx.send(r.map_err(|e| format!("{e:#}")));
        });
        Self {
            done,
            total,
            cancel,
            result: rx,
            path: settings.path.trim().to_owned(),
        }
    }

    /// (frames done, frames in all).
    #[must_use]
    pub fn progress(&self) -> (usize, usize) {
        (
            self.done.load(Ordering::Relaxed),
            self.total.load(Ordering::Relaxed),
        )
    }

    /// Asks the worker to stop after the current frame.
    pub fn cancel(&self) {
        self.cancel.store(true, Ordering::Relaxed);
    }

    /// The outcome as a message, once the worker has finished.
    pub fn finished(&self) -> Option<String> {
        match self.result.try_recv() {
            Ok(Ok(s)) if s.completed => {
                Some(format!("Exported {} frames to {}.", s.frames, self.path))
            }
            Ok(Ok(s)) => Some(format!("Cancelled after {} frames.", s.frames)),
            Ok(Err(e)) => Some(format!("Export failed: {e}")),
            Err(mpsc::TryRecvError::Empty) => None,
            Err(mpsc::TryRecvError::Disconnected) => {
                Some("Export failed: the worker stopped.".into())
            }
        }
    }
}

impl super::ViewerApp {
    /// The export dialog, and the running export's progress and result.
    pub(super) fn export_dialog(&mut self, ctx: &egui::Context) {
        if let Some(job) = &self.export_job {
            if let Some(msg) = job.finished() {
                self.export_status = msg;
                self.export_job = None;
            } else {
                ctx.request_repaint_after(std::time::Duration::from_millis(100));
            }
        }
        let progress = self.export_job.as_ref().map(ExportJob::progress);
        match crate::ui::export_window(ctx, &mut self.export, progress, &self.export_status) {
            Some(ExportAction::Start) => {
                let scene = Scene::new(
                    self.open.source_name(),
                    self.state.orientation(),
                    &self.state.view,
                );
                self.export_status.clear();
                self.export_job = Some(ExportJob::start(
                    &self.state.animation,
                    Arc::clone(self.open.shown()),
                    &scene,
                    &self.export,
                ));
            }
            Some(ExportAction::Cancel) => {
                if let Some(job) = &self.export_job {
                    job.cancel();
                }
            }
            None => {}
        }
    }
}
