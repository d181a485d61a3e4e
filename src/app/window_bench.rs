//! `hyperarc bench --window`: the real window, still for a moment as a user's is before
//! the first drag, then driven by a scripted continuous turn with continuous repaint for
//! a fixed time, then closed. It records every frame's interval,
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
    /// The adapter: its name, whether it is a software rasteriser, its backend.
    pub adapter: super::window_facts::AdapterFacts,
    /// What the status bar said of the preview at the end ("" at full quality).
    pub quality: String,
    /// The preview's render scale at the end.
    pub preview_scale: f32,
    /// Each change of the preview's scale: seconds since the turn began, and the new
    /// scale (the governor's record: it should settle, not oscillate).
    pub scale_changes: Vec<(f64, f32)>,
    /// The longest frame interval in the first second of the turn, warm-up included:
    /// what a user sees as the first drag's stall, ms.
    pub worst_first_second_ms: f64,
    /// The longest frame interval before the turn (the first draw's), ms.
    pub worst_still_ms: f64,
    /// From opening the window to its first frame, ms.
    pub first_frame_ms: f64,
    /// The mesh drawn: name, vertices, edges.
    pub mesh: (String, usize, usize),
    /// The view drawn, for the offscreen comparison.
    pub view: ViewSettings,
}

/// The window is still this long before the turn begins: its first frames upload the
/// mesh and build pipelines, as they do before a user's first drag.
const STILL: Duration = Duration::from_secs(1);

/// Frames of the turn drawn before timing starts: the preview settles in them.
const WARM_UP: Duration = Duration::from_millis(500);

/// The benchmark's driver inside the app.
pub struct WindowBench {
    /// The first frame, and the last still frame (the turn is set from the next one on).
    opened: Option<Instant>,
    started: Option<Instant>,
    last: Option<Instant>,
    seconds: f64,
    /// The report is out; frames after the close request are not counted.
    done: bool,
    report: WindowBenchReport,
    out: Arc<Mutex<Option<WindowBenchReport>>>,
    /// When the window was asked for.
    launched: Instant,
}

impl WindowBench {
    /// A run of `seconds` that leaves its report in `out` when the window closes; the
    /// window was asked for at `launched`.
    #[must_use]
    pub fn new(
        seconds: f64,
        out: Arc<Mutex<Option<WindowBenchReport>>>,
        launched: Instant,
    ) -> Self {
        Self {
            launched,
            opened: None,
            started: None,
            last: None,
            seconds,
            done: false,
            report: WindowBenchReport::default(),
            out,
        }
    }

    /// Whether the scripted turn has begun (the app previews as it does while moving).
    #[must_use]
    pub fn turning(&self) -> bool {
        self.started.is_some()
    }

    /// One frame: holds the view still at first, then turns the object to the script's
    /// orientation for now, counts the frame, and closes the window once the time is up.
    pub fn drive(&mut self, ctx: &egui::Context, state: &mut ViewerState) {
        if self.done {
            return;
        }
        let now = Instant::now();
        let opened = *self.opened.get_or_insert_with(|| {
            self.report.first_frame_ms = (now - self.launched).as_secs_f64() * 1000.0;
            now
        });
        if self.started.is_none() {
            if let Some(last) = self.last {
                let ms = (now - last).as_secs_f64() * 1000.0;
                self.report.worst_still_ms = self.report.worst_still_ms.max(ms);
            }
            self.last = Some(now);
            if now - opened < STILL {
                ctx.request_repaint();
                return;
            }
            self.started = Some(now);
            self.last = None;
        }
        let started = self.started.unwrap_or(now);
        let t = (now - started).as_secs_f64();
        if t <= 1.0
            && let Some(last) = self.last
        {
            let ms = (now - last).as_secs_f64() * 1000.0;
            self.report.worst_first_second_ms = self.report.worst_first_second_ms.max(ms);
        }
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
        facts: &super::window_facts::FrameFacts,
        adapter: Option<&super::window_facts::AdapterFacts>,
        mesh: &crate::mesh::Mesh4,
        view: &ViewSettings,
    ) {
        let t = self
            .started
            .map_or(0.0, |s| (Instant::now() - s).as_secs_f64());
        let r = &mut self.report;
        let scale = facts.quality.scale;
        if self.started.is_some()
            && r.scale_changes
                .last()
                .map_or(scale < 1.0, |&(_, s)| s != scale)
        {
            r.scale_changes.push((t, scale));
        }
        r.preview_scale = scale;
        r.view_px = facts.view_px;
        r.adapter = adapter.cloned().unwrap_or_default();
        r.quality = facts.quality.describe();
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
    pub fn new(app: super::ViewerApp, bench: WindowBench) -> Self {
        Self { app, bench }
    }
}

impl eframe::App for BenchApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        self.app.window.driven = self.bench.turning();
        self.app.ui(ui, frame);
        self.bench.describe(
            &self.app.window.frame_facts,
            self.app.window.adapter.as_ref(),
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
