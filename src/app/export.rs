//! The window's animation export, on a worker thread with its own offscreen GPU device,
//! so the UI stays responsive; progress and cancel go through atomics.

use crate::state::Message;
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
        export_dir: Option<&std::path::Path>,
    ) -> Self {
        // Absolute from the start, so the message names exactly where it went; a relative
        // path is taken from the Pictures folder (or home), not the working folder.
        let typed = std::path::PathBuf::from(settings.path.trim());
        let path = match export_dir {
            Some(dir) if typed.is_relative() => dir.join(typed),
            _ => std::path::absolute(&typed).unwrap_or(typed),
        };
        let shown_path = path.display().to_string();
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
            path: shown_path,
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

    /// The absolute path it writes.
    #[must_use]
    pub fn path(&self) -> &str {
        &self.path
    }

    /// Asks the worker to stop after the current frame.
    pub fn cancel(&self) {
        self.cancel.store(true, Ordering::Relaxed);
    }

    /// The outcome as a message, and whether it wrote everything, once the worker has
    /// finished: the message, and whether the export completed.
    pub fn finished(&self) -> Option<(Message, bool)> {
        match self.result.try_recv() {
            Ok(Ok(s)) if s.completed => Some((
                Message::info(format!("Exported {} frames to {}.", s.frames, self.path)),
                true,
            )),
            Ok(Ok(s)) => Some((
                Message::warning(format!("Cancelled after {} frames.", s.frames)),
                false,
            )),
            Ok(Err(e)) => Some((Message::error(format!("Export failed: {e}")), false)),
            Err(mpsc::TryRecvError::Empty) => None,
            Err(mpsc::TryRecvError::Disconnected) => {
                Some((Message::error("Export failed: the worker stopped."), false))
            }
        }
    }
}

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

    /// The export dialog, and the running export's progress and result. `scene` is the
    /// view to export, `animation` and `mesh` what it plays.
    pub fn dialog(
        &mut self,
        ctx: &egui::Context,
        scene: &Scene,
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
                    scene,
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
                    self.status = format!("{e:#}");
                    event = Some(ExportEvent::Said(Message::error(format!("{e:#}"))));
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

    /// F12: renders `mesh` seen as `view` and `rot` offscreen at the export dialog's size
    /// on a worker and saves it as a PNG in the export folder. Returns the status line.
    pub fn start_screenshot(
        &mut self,
        view: crate::scene::ViewSettings,
        rot: crate::math::Rot4,
        mesh: Arc<Mesh4>,
    ) -> Message {
        let size = [self.settings.width, self.settings.height];
        let secs = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_secs());
        let name = format!("hyperarc-{secs}.png");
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

impl super::ViewerApp {
    /// The export dialog; what it says goes to the status bar, a browse to the browser.
    pub(super) fn export_dialog(&mut self, ctx: &egui::Context) {
        let scene = Scene::new(
            &self.open.source().to_string(),
            self.state.orientation(),
            &self.state.view,
        );
        let event = self
            .exporter
            .dialog(ctx, &scene, &self.state.animation, self.open.shown());
        match event {
            Some(ExportEvent::Said(msg)) => self.messages.say(msg),
            Some(ExportEvent::Browse(dir)) => self
                .browser
                .open_for(super::file_browser::Purpose::ExportFolder, dir.as_deref()),
            None => {}
        }
    }

    /// F12's screenshot of the view as it is.
    pub(super) fn start_screenshot(&mut self) {
        let said = self.exporter.start_screenshot(
            self.state.view.clone(),
            self.state.orientation(),
            Arc::clone(self.open.shown()),
        );
        self.messages.say(said);
    }

    /// The screenshot's result, into the status bar.
    pub(super) fn poll_screenshot(&mut self, ctx: &egui::Context) {
        if let Some(msg) = self.exporter.poll_screenshot(ctx) {
            self.messages.say(msg);
        }
    }
}

impl super::ViewerApp {
    /// Saves the projected model as `hyperarc-MESH.EXT` in the export folder, as
    /// `hyperarc project -o` would, and says where in the status line.
    pub(super) fn save_model(&mut self, format: crate::scene::model3::ModelFormat) {
        let ext = format.extension();
        let mesh = self.open.shown();
        let view = &self.state.view;
        let sub = crate::scene::curve::Subdivision::for_mesh(
            crate::scene::curve::curvature(&view.projection),
            mesh.on_sphere(crate::scene::curve::ON_SPHERE_TOLERANCE),
            mesh.edges().len(),
            mesh.triangle_count(),
        );
        let model = crate::scene::curve::projected_model(
            mesh,
            &self.state.orientation(),
            &view.projection,
            if view.style.curved {
                sub.edge_segments
            } else {
                1
            },
        );
        let opts = crate::scene::model3::ModelOptions {
            tube_radius: 0.02,
            sphere_radius: if view.style.vertices { 0.045 } else { 0.0 },
            edge_color: view.style.edge_color,
            vertex_color: view.style.vertex_color,
        };
        let stem: String = mesh
            .name()
            .chars()
            .map(|c| {
                if c.is_ascii_alphanumeric() || c == '-' {
                    c
                } else {
                    '_'
                }
            })
            .collect();
        let name = format!("hyperarc-{stem}.{ext}");
        let path = self
            .exporter
            .dir()
            .map_or_else(|| std::path::PathBuf::from(&name), |d| d.join(&name));
        let said = match crate::scene::model3::model3(&model, &opts)
            .map_err(anyhow::Error::from)
            .and_then(|m| crate::files::write_model(&path, &m).map(|w| (w, m.triangles.len())))
        {
            Ok((written, tris)) => Message::info(format!(
                "Saved the 3D model ({tris} triangles) to {}.",
                written
                    .iter()
                    .map(|p| p.display().to_string())
                    .collect::<Vec<_>>()
                    .join(" and ")
            )),
            Err(e) => Message::error(format!("Could not save the 3D model: {e:#}")),
        };
        self.messages.say(said);
    }
}
