//! `hyperarc bench --window`: the real window, driven by a scripted continuous turn with
//! continuous repaint for a fixed time, then closed. It records every frame's interval,
//! as the frame meter does, so the figures are the window's own, egui and presentation
//! included. `BenchApp` wraps the viewer: the benchmark lives around the app, not in its
//! update loop.

use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use crate::math::{Plane, Rot4};
use crate::scene::ViewSettings;
use crate::state::ViewerState;

/// What the window measured.
#[derive(Clone, Debug, Default)]
pub struct WindowBenchReport {
    /// Frame intervals after the warm-up, ms.
    pub frame_ms: Vec<f64>,
    /// Seconds those frames spanned.
    pub seconds: f64,
    /// The 3D view's size in pixels (the window less its panels).
    pub view_px: [u32; 2],
    /// The adapter's name, and whether it is a software rasteriser.
    pub adapter: (String, bool),
    /// What the status bar said of the preview at the end ("" at full quality).
    pub quality: String,
    /// The mesh drawn: name, vertices, edges.
    pub mesh: (String, usize, usize),
    /// The view drawn, for the offscreen comparison.
    pub view: ViewSettings,
}

/// Frames drawn before timing starts: the first ones build pipelines and upload.
const WARM_UP: Duration = Duration::from_millis(500);

/// The benchmark's driver inside the app.
pub struct WindowBench {
    started: Option<Instant>,
    last: Option<Instant>,
    seconds: f64,
    /// The report is out; frames after the close request are not counted.
    done: bool,
    report: WindowBenchReport,
    out: Arc<Mutex<Option<WindowBenchReport>>>,
}

impl WindowBench {
    /// A run of `seconds` that leaves its report in `out` when the window closes.
    #[must_use]
    pub fn new(seconds: f64, out: Arc<Mutex<Option<WindowBenchReport>>>) -> Self {
        Self {
            started: None,
            last: None,
            seconds,
            done: false,
            report: WindowBenchReport::default(),
            out,
        }
    }

    /// One frame: turns the object to the script's orientation for now, counts the
    /// frame, and closes the window once the time is up.
    pub fn drive(&mut self, ctx: &egui::Context, state: &mut ViewerState) {
        if self.done {
            return;
        }
        let now = Instant::now();
        let started = *self.started.get_or_insert(now);
        let t = (now - started).as_secs_f64();
        // A steady turn in two absolutely perpendicular planes: every frame differs.
        if let (Ok(a), Ok(b)) = (
            Rot4::from_plane_angle(Plane::Xw, 0.9 * t),
            Rot4::from_plane_angle(Plane::Yz, 0.6 * t),
        ) {
            state.set_orientation(a * b);
        }
        if now - started > WARM_UP
            && let Some(last) = self.last
        {
            self.report
                .frame_ms
                .push((now - last).as_secs_f64() * 1000.0);
            self.report.seconds += (now - last).as_secs_f64();
        }
        self.last = Some(now);
        if t >= self.seconds + WARM_UP.as_secs_f64() {
            if let Ok(mut out) = self.out.lock() {
                *out = Some(std::mem::take(&mut self.report));
            }
            self.done = true;
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
        } else {
            ctx.request_repaint();
        }
    }

    /// Fills in what the app knows at the end of each frame.
    pub fn describe(
        &mut self,
        view_px: [u32; 2],
        adapter: Option<&(String, bool)>,
        quality: String,
        mesh: &crate::mesh::Mesh4,
        view: &ViewSettings,
    ) {
        let r = &mut self.report;
        r.view_px = view_px;
        r.adapter = adapter.cloned().unwrap_or_default();
        r.quality = quality;
        r.mesh = (
            mesh.name().to_owned(),
            mesh.vertices().len(),
            mesh.edges().len(),
        );
        r.view = view.clone();
    }
}

/// The viewer with the benchmark around it: each frame the viewer draws, then the driver
/// reads what it drew and turns the view for the next frame.
pub struct BenchApp {
    app: super::ViewerApp,
    bench: WindowBench,
}

impl BenchApp {
    /// `app` driven by `bench`.
    #[must_use]
    pub fn new(mut app: super::ViewerApp, bench: WindowBench) -> Self {
        app.window.driven = true;
        Self { app, bench }
    }
}

impl eframe::App for BenchApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        self.app.ui(ui, frame);
        let (px, quality) = self.app.window.frame_facts.clone();
        self.bench.describe(
            px,
            self.app.window.adapter.as_ref(),
            quality,
            self.app.open.shown(),
            &self.app.state.view,
        );
        // Last, as a drag's turn lands: turning before the panels were drawn made
        // lavapipe recompile shaders every frame (see BENCHMARKS.md).
        self.bench.drive(ui.ctx(), &mut self.app.state);
    }

    fn clear_color(&self, visuals: &egui::Visuals) -> [f32; 4] {
        self.app.clear_color(visuals)
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        self.app.save(storage);
    }

    fn on_exit(&mut self) {
        self.app.on_exit();
    }
}
