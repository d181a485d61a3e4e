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

impl super::ViewerApp {
    /// The export dialog, and the running export's progress and result.
    pub(super) fn export_dialog(&mut self, ctx: &egui::Context) {
        if let Some(job) = &self.export_job {
            if let Some((msg, ok)) = job.finished() {
                // In the dialog, and in the status bar where the eye is.
                self.export_status.clone_from(&msg.text);
                self.status = msg;
                // The folder the export went into (a frames export is a folder itself).
                self.export_folder = ok.then(|| {
                    let p = std::path::PathBuf::from(job.path());
                    match self.export.format {
                        crate::state::ExportFormat::Frames => p,
                        _ => p.parent().map(std::path::Path::to_path_buf).unwrap_or(p),
                    }
                });
                self.export_job = None;
            } else {
                ctx.request_repaint_after(std::time::Duration::from_millis(100));
            }
        }
        let progress = self.export_job.as_ref().map(ExportJob::progress);
        let folder = self.export_folder.is_some();
        match crate::ui::export_window(
            ctx,
            &mut self.export,
            progress,
            (&self.export_status, folder),
        ) {
            Some(ExportAction::Start) => {
                let scene = Scene::new(
                    self.open.source_name(),
                    self.state.orientation(),
                    &self.state.view,
                );
                self.export_status.clear();
                self.export_folder = None;
                self.export_job = Some(ExportJob::start(
                    &self.state.animation,
                    Arc::clone(self.open.shown()),
                    &scene,
                    &self.export,
                    self.export_dir.as_deref(),
                ));
            }
            Some(ExportAction::Cancel) => {
                if let Some(job) = &self.export_job {
                    job.cancel();
                }
            }
            Some(ExportAction::Browse) => {
                let dir = self.export_target_dir();
                self.browser
                    .open_for(super::file_browser::Purpose::ExportFolder, dir.as_deref());
            }
            Some(ExportAction::OpenFolder) => {
                if let Some(dir) = &self.export_folder
                    && let Err(e) = crate::files::open_folder(dir)
                {
                    self.export_status = format!("{e:#}");
                    self.status = Message::error(format!("{e:#}"));
                }
            }
            None => {}
        }
    }
}

impl super::ViewerApp {
    /// The folder the export path points into now (a relative path from the export
    /// folder), for the browser to start in.
    fn export_target_dir(&self) -> Option<std::path::PathBuf> {
        let typed = std::path::PathBuf::from(self.export.path.trim());
        let full = match &self.export_dir {
            Some(dir) if typed.is_relative() => dir.join(&typed),
            _ => typed,
        };
        full.parent().map(std::path::Path::to_path_buf)
    }

    /// The export goes into `dir`, keeping its file (or frames folder) name.
    pub(super) fn export_into(&mut self, dir: &std::path::Path) {
        let typed = std::path::PathBuf::from(self.export.path.trim());
        let name = typed
            .file_name()
            .map_or_else(|| "hyperarc".into(), std::ffi::OsStr::to_os_string);
        self.export.path = dir.join(name).display().to_string();
        self.export.open = true;
    }

    /// F12: renders the view offscreen at the export dialog's size on a worker and saves
    /// it as a PNG in the Pictures folder (or home); the status line says where.
    pub(super) fn start_screenshot(&mut self) {
        let view = self.state.view.clone();
        let rot = self.state.orientation();
        let mesh = Arc::clone(self.open.shown());
        let size = [self.export.width, self.export.height];
        let secs = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_secs());
        let name = format!("hyperarc-{secs}.png");
        let path = self
            .export_dir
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
        self.status = Message::info("Saving a screenshot…");
        self.screenshot = Some(rx);
    }

    /// The screenshot worker's result, once it has one.
    pub(super) fn poll_screenshot(&mut self, ctx: &egui::Context) {
        if let Some(rx) = &self.screenshot {
            match rx.try_recv() {
                Ok(msg) => {
                    self.status = msg;
                    self.screenshot = None;
                }
                Err(mpsc::TryRecvError::Empty) => {
                    ctx.request_repaint_after(std::time::Duration::from_millis(100));
                }
                Err(mpsc::TryRecvError::Disconnected) => {
                    self.status = Message::error("Screenshot not saved: the worker stopped.");
                    self.screenshot = None;
                }
            }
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
            .export_dir
            .as_ref()
            .map_or_else(|| std::path::PathBuf::from(&name), |d| d.join(&name));
        self.status = match crate::scene::model3::model3(&model, &opts)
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
    }
}
