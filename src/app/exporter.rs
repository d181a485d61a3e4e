//! The export dialog and F12's screenshot as one component: the dialog's fields, the
//! running export and where results go. It returns what it has to say; the app routes it.

use std::sync::Arc;
use std::sync::mpsc;

use super::export::{ExportJob, file_stem, utc_stamp};
use crate::anim::Animation;
use crate::mesh::Mesh4;
use crate::scene::Scene;
use crate::state::{ExportSettings, Message};
use crate::ui::ExportAction;

/// The export dialog and the F12 screenshot: their settings, the running job and where
/// results go.
#[derive(Debug, Default)]
pub struct Exporter {
    /// The export dialog's fields.
    settings: ExportSettings,
    job: Option<ExportJob>,
    /// The dialog's line: the export's last result or error.
    status: String,
    /// Where exports and screenshots go when their path is relative: the Pictures folder
    /// (or home) in the window; `None` (the working folder) until set.
    dir: Option<std::path::PathBuf>,
    /// The F12 screenshot's worker, while it runs.
    screenshot: Option<mpsc::Receiver<Message>>,
    /// Where the last finished export went, for "Open folder".
    folder: Option<std::path::PathBuf>,
}

/// What the exporter asks of the app.
#[derive(Debug)]
pub enum ExportEvent {
    /// Say this in the status bar.
    Said(Message),
    /// Open the folder browser for the export's folder, starting here.
    Browse(Option<std::path::PathBuf>),
}

impl Exporter {
    /// The dialog's fields.
    #[must_use]
    pub fn settings(&self) -> &ExportSettings {
        &self.settings
    }

    /// The dialog's fields, as the dialog edits them.
    pub fn settings_mut(&mut self) -> &mut ExportSettings {
        &mut self.settings
    }

    /// True while an export runs in the background.
    #[must_use]
    pub fn running(&self) -> bool {
        self.job.is_some()
    }

    /// The export's last result or error.
    #[must_use]
    pub fn status(&self) -> &str {
        &self.status
    }

    /// The folder relative paths go into.
    #[must_use]
    pub fn dir(&self) -> Option<&std::path::Path> {
        self.dir.as_deref()
    }

    /// Where relative export paths and screenshots go; the dialog's path becomes
    /// absolute in it.
    pub fn set_dir(&mut self, dir: Option<std::path::PathBuf>) {
        if let Some(d) = &dir
            && std::path::Path::new(&self.settings.path).is_relative()
        {
            self.settings.path = d.join(&self.settings.path).display().to_string();
        }
        self.dir = dir;
    }

    /// Opens or closes the dialog.
    pub fn show_dialog(&mut self, open: bool) {
        self.settings.open = open;
    }

    /// The export dialog, and the running export's progress and result. `scene` makes the
    /// view to export when one starts; `animation` and `mesh` are what it plays.
    pub fn dialog(
        &mut self,
        ctx: &egui::Context,
        scene: impl FnOnce() -> Scene,
        animation: &Animation,
        mesh: &Arc<Mesh4>,
    ) -> Option<ExportEvent> {
        let mut event = self.poll_job(ctx);
        let progress = self.job.as_ref().map(ExportJob::progress);
        let folder = self.folder.is_some();
        match crate::ui::export_window(ctx, &mut self.settings, progress, (&self.status, folder)) {
            Some(ExportAction::Start) => {
                self.status.clear();
                self.folder = None;
                self.job = Some(ExportJob::start(
                    animation,
                    Arc::clone(mesh),
                    &scene(),
                    &self.settings,
                    self.dir.as_deref(),
                ));
            }
            Some(ExportAction::Cancel) => {
                if let Some(job) = &self.job {
                    job.cancel();
                }
            }
            Some(ExportAction::Browse) => event = Some(ExportEvent::Browse(self.target_dir())),
            Some(ExportAction::OpenFolder) => {
                if let Some(dir) = &self.folder
                    && let Err(e) = crate::files::open_folder(dir)
                {
                    // The export's success stays in the dialog; this goes to the status bar.
                    event = Some(ExportEvent::Said(Message::warning(format!(
                        "Folder not shown: {e:#}"
                    ))));
                }
            }
            None => {}
        }
        event
    }

    /// The running export's result, once it has one (said in the dialog, and returned for
    /// the status bar, where the eye is).
    fn poll_job(&mut self, ctx: &egui::Context) -> Option<ExportEvent> {
        let job = self.job.as_ref()?;
        let Some((msg, ok)) = job.finished() else {
            ctx.request_repaint_after(std::time::Duration::from_millis(100));
            return None;
        };
        self.status.clone_from(&msg.text);
        // The folder the export went into (a frames export is a folder itself).
        self.folder = ok.then(|| {
            let p = std::path::PathBuf::from(job.path());
            match self.settings.format {
                crate::state::ExportFormat::Frames => p,
                _ => p.parent().map(std::path::Path::to_path_buf).unwrap_or(p),
            }
        });
        self.job = None;
        Some(ExportEvent::Said(msg))
    }

    /// The folder the export path points into now (a relative path from the export
    /// folder), for the browser to start in.
    fn target_dir(&self) -> Option<std::path::PathBuf> {
        let typed = std::path::PathBuf::from(self.settings.path.trim());
        let full = match &self.dir {
            Some(dir) if typed.is_relative() => dir.join(&typed),
            _ => typed,
        };
        full.parent().map(std::path::Path::to_path_buf)
    }

    /// The export goes into `dir`, keeping its file (or frames folder) name.
    pub fn export_into(&mut self, dir: &std::path::Path) {
        let typed = std::path::PathBuf::from(self.settings.path.trim());
        let name = typed
            .file_name()
            .map_or_else(|| "hyperarc".into(), std::ffi::OsStr::to_os_string);
        self.settings.path = dir.join(name).display().to_string();
        self.settings.open = true;
    }

    /// F12: renders `mesh` seen as `view` and `rot` offscreen at `size` (the view's own,
    /// or the export dialog's when the view has none) on a worker and saves it as
    /// `hyperarc-<mesh>-<date>-<time>.png` in the export folder. Returns the status line.
    pub fn start_screenshot(
        &mut self,
        view: crate::scene::ViewSettings,
        rot: crate::math::Rot4,
        mesh: Arc<Mesh4>,
        size: [u32; 2],
    ) -> Message {
        let size = if size.contains(&0) {
            [self.settings.width, self.settings.height]
        } else {
            size
        };
        let secs = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_secs());
        let name = format!(
            "hyperarc-{}-{}.png",
            file_stem(mesh.name()),
            utc_stamp(secs)
        );
        let path = self
            .dir
            .as_ref()
            .map_or_else(|| std::path::PathBuf::from(&name), |d| d.join(&name));
        let (tx, rx) = mpsc::channel();
        std::thread::spawn(move || {
            let r = crate::render::render_scene_rgba(&view, &rot, &mesh, size)
                .map_err(anyhow::Error::from)
                .and_then(|rgba| crate::files::save_png(&path, size, &rgba));
            let _ = tx.send(match r {
                Ok(()) => Message::info(format!(
                    "Saved the view ({}×{}) to {}.",
                    size[0],
                    size[1],
                    path.display()
                )),
                Err(e) => Message::error(format!("Screenshot not saved: {e:#}")),
            });
        });
        self.screenshot = Some(rx);
        Message::info("Saving a screenshot…")
    }

    /// The screenshot worker's result, once it has one.
    pub fn poll_screenshot(&mut self, ctx: &egui::Context) -> Option<Message> {
        let rx = self.screenshot.as_ref()?;
        match rx.try_recv() {
            Ok(msg) => {
                self.screenshot = None;
                Some(msg)
            }
            Err(mpsc::TryRecvError::Empty) => {
                ctx.request_repaint_after(std::time::Duration::from_millis(100));
                None
            }
            Err(mpsc::TryRecvError::Disconnected) => {
                self.screenshot = None;
                Some(Message::error("Screenshot not saved: the worker stopped."))
            }
        }
    }
}
