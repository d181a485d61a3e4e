//! The window's animation export, on a worker thread with its own offscreen GPU device,
//! so the UI stays responsive; progress and cancel go through atomics.

use crate::state::Message;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc;

use super::exporter::ExportEvent;
use crate::anim::Animation;
use crate::files::{ExportOptions, ExportSummary, ExportTarget};
use crate::mesh::Mesh4;
use crate::scene::Scene;
use crate::state::{ExportFormat, ExportSettings};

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
    /// The export dialog; what it says goes to the status bar, a browse to the browser.
    pub(super) fn export_dialog(&mut self, ctx: &egui::Context) {
        // The scene exported, made only when an export starts (not every frame).
        let (open, state) = (&self.open, &self.state);
        let scene = || Scene::new(&open.source().to_string(), state.orientation(), &state.view);
        let event = self
            .exporter
            .dialog(ctx, scene, &state.animation, open.shown());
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
            self.window.frame_facts.view_px,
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
        let name = format!("hyperarc-{}.{ext}", file_stem(mesh.name()));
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

/// A mesh's name as part of a file name: letters, digits and `-`, the rest `_`.
pub(super) fn file_stem(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// `secs` since the Unix epoch as `YYYY-MM-DD-HHMMSS` in UTC (Howard Hinnant's
/// days-to-civil algorithm), so screenshots sort by when they were taken.
pub(super) fn utc_stamp(secs: u64) -> String {
    let days = (secs / 86_400) as i64;
    let rest = secs % 86_400;
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!(
        "{year:04}-{month:02}-{day:02}-{:02}{:02}{:02}",
        rest / 3600,
        rest / 60 % 60,
        rest % 60
    )
}

#[cfg(test)]
mod tests {
    #[test]
    fn screenshot_names_carry_the_utc_date_and_time() {
        assert_eq!(super::utc_stamp(0), "1970-01-01-000000");
        // `date -u -d @1797723296`: Sat Dec 19 23:34:56 UTC 2026.
        assert_eq!(super::utc_stamp(1_797_723_296), "2026-12-19-233456");
        // A leap day: `date -u -d @951782400` is Tue Feb 29 00:00:00 UTC 2000.
        assert_eq!(super::utc_stamp(951_782_400), "2000-02-29-000000");
        assert_eq!(
            super::file_stem("great 120-cell {5,5/2}"),
            "great_120-cell__5_5_2_"
        );
    }
}
