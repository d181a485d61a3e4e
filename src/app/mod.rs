//! The window app (eframe): owns the state, carries out what the panels ask for, wires the
//! view to the renderer, persists settings, and does the window's file IO.
//!
//! One concept a file: `open_mesh` (loading and deriving the shown mesh), `keys` (the one
//! bindings table and its dispatcher), `controls` (pointer, motion, undo), `undo_step`,
//! `actions` and `timeline_actions` (carrying out panel actions), `layout` (the panels),
//! `view` (the 3D view and its paint callback), `timeline` (playback and edits), `export`
//! (the export worker and dialog), `file_browser` and `panel_paint` (the panels drawn by
//! the renderer's `UiPainter` on a software rasteriser).

mod actions;
mod api;
mod controls;
mod devices;
mod export;
mod exporter;
mod file_browser;
mod frame_stats;
mod framing;
mod gpu_pick;
mod keys;
mod launch;
mod layout;
mod marks;
mod messages;
mod net_motion;
mod open_mesh;
mod pacing;
mod panel_frame;
mod panel_paint;
mod persist;
mod point;
mod recovery;
mod scene_callback;
mod slice;
mod timeline;
mod timeline_actions;
mod undo_step;
mod view;
mod view_texture;
mod window_bench;
mod window_facts;

pub use actions::{PqError, parse_pq};
pub use controls::{Controls, mode_for};
pub use gpu_pick::GpuCheck;
pub use keys::{
    Action, CONSTRAIN_KEY, KEY_BINDINGS, KeyBinding, POINTER_BINDINGS, Trigger, help_rows,
};
pub use launch::{run, run_bench};
pub use open_mesh::OpenMesh;
pub use panel_paint::PanelPaint;
pub use persist::AUTOSAVE_SECONDS;
pub use timeline::Timeline;
pub use undo_step::UndoStep;
pub use window_bench::{BenchApp, WindowBenchReport};

use std::io::Write as _;

use crate::state::{EditBuffers, ViewerState};

/// The 3D view's MSAA on a GPU (none on a software rasteriser). The view draws into its
/// own texture, so egui's pass over the whole window needs none. WebGPU guarantees 4× for
/// every renderable format, so every adapter supports it.
pub const WINDOW_MSAA: u32 = 4;

const STORAGE_KEY: &str = "hyperarc-viewer-state";

/// Windows less high than this start without an empty timeline, points.
const SMALL_WINDOW_POINTS: f32 = 700.0;

/// The viewer.
pub struct ViewerApp {
    /// The editable state, which the panels edit.
    state: ViewerState,
    /// Drags, undo history, animations.
    controls: Controls,
    /// The open mesh and the file's view.
    open: OpenMesh,
    /// False until `new` has restored the saved mesh: styles are the user's until then.
    started: bool,
    /// The status bar's message.
    messages: messages::Messages,
    /// The element last clicked, for its card.
    pointing: point::Pointing,
    edits: EditBuffers,
    browser: file_browser::FileBrowser,
    /// The timeline's playhead, playback and selection.
    timeline: Timeline,
    /// The export dialog, its job and the screenshot.
    exporter: exporter::Exporter,
    slice_readout: slice::SliceReadout,
    pacing: pacing::Pacing,
    /// The adapter, the frame meter, full screen, the benchmark's driving.
    window: window_facts::WindowFacts,
    /// When the camera was last fitted to the object.
    framer: framing::Framer,
    /// The space mouse.
    devices: devices::Devices,
    /// What must survive a crash, written by the clock.
    persist: persist::Persist,
    /// The net's Fold and Unfold.
    net_motion: net_motion::NetMotion,
}

impl ViewerApp {
    /// Builds the app inside eframe: restores the saved state and puts the view's renderer
    /// into egui's callback resources. `sample_count` is the view's MSAA when still (the
    /// window: [`WINDOW_MSAA`]); the view draws into its own textures, so it need not
    /// match egui's pass.
    pub fn new(cc: &eframe::CreationContext<'_>, sample_count: u32) -> Self {
        let dir = cc.storage.and_then(|_| eframe::storage_dir("Hyperarc"));
        Self::with_storage(cc, sample_count, dir)
    }

    /// [`Self::new`] keeping its settings and autosave in `dir` (none: kept nowhere, as
    /// in the window benchmark).
    pub fn with_storage(
        cc: &eframe::CreationContext<'_>,
        sample_count: u32,
        dir: Option<std::path::PathBuf>,
    ) -> Self {
        // The settings file is written by the clock and atomically; eframe's store (every
        // 30 s) is the fallback.
        let settings_path = dir.as_ref().map(|d| d.join("settings.json"));
        let state = settings_path
            .as_deref()
            .and_then(persist::read_settings)
            .unwrap_or_else(|| Self::restore(cc.storage));
        let ctx = cc.egui_ctx.clone();
        let mut persist = persist::Persist::new(Box::new(move || ctx.request_repaint()));
        persist.settings.path = settings_path;
        persist.settings.mark_written(&state);
        let view_report = view_texture::ViewReport::new(cc.egui_ctx.clone());
        let gpu_pick = gpu_pick::GpuPick::default();
        if let Some(rs) = &cc.wgpu_render_state {
            let scene = view_texture::WindowScene::new(
                &rs.adapter,
                &rs.device,
                rs.target_format,
                sample_count,
                (view_report.clone(), gpu_pick.clone()),
            );
            rs.renderer.write().callback_resources.insert(scene);
        }
        panel_paint::install(cc);
        let adapter = cc
            .wgpu_render_state
            .as_ref()
            .map(|rs| window_facts::AdapterFacts::of(&rs.adapter.get_info()));
        let gpu_buffer_limit = cc
            .wgpu_render_state
            .as_ref()
            .map(|rs| rs.device.limits().max_buffer_size);
        let mut app = Self {
            timeline: Timeline::resumed(&state),
            state,
            controls: Controls::default(),
            open: OpenMesh::default(),
            started: false,
            messages: messages::Messages::default(),
            pointing: point::Pointing::default(),
            edits: EditBuffers::default(),
            browser: file_browser::FileBrowser::default(),
            exporter: exporter::Exporter::default(),
            slice_readout: slice::SliceReadout::default(),
            pacing: pacing::Pacing::new(),
            window: window_facts::WindowFacts {
                adapter,
                view_report,
                gpu_pick,
                ..window_facts::WindowFacts::default()
            },
            framer: framing::Framer::default(),
            devices: devices::Devices::default(),
            persist,
            net_motion: net_motion::NetMotion::default(),
        };
        app.open.gpu_buffer_limit = gpu_buffer_limit;
        // Exports go to the Pictures folder (or home), not the process's working folder.
        if cc.storage.is_some() {
            app.set_export_dir(crate::files::default_export_dir());
        }
        // Autosave only for a real window (with storage): tests choose their own path.
        if let Some(d) = &dir {
            app.set_autosave_path(Some(d.join("autosave.anim.json")));
        }
        // The restored marks are the restored mesh's.
        app.pointing.marks_for = Some(app.state.mesh.clone());
        app.load_mesh();
        app.edits.mesh = app.open.source().to_string();
        app.started = true;
        if let Some(rs) = &cc.wgpu_render_state {
            app.warm_up(rs);
        }
        app
    }

    /// Starts building the pipelines the first frames will draw with, on a worker: the
    /// view's style as restored, and its ghosts'.
    fn warm_up(&self, rs: &egui_wgpu::RenderState) {
        let frame = crate::render::FrameUniform::new(
            &self.state.view,
            &self.state.orientation(),
            [1, 1],
            1.0,
            self.open.shown().circumradius(),
        );
        let flags = vec![frame.flags, frame.ghost().flags];
        if let Some(scene) = rs
            .renderer
            .read()
            .callback_resources
            .get::<view_texture::WindowScene>()
        {
            scene.renderer.warm_up(flags);
        }
    }

    /// Where relative export paths and screenshots go (tests choose their own); the
    /// export dialog's path becomes absolute in it.
    pub fn set_export_dir(&mut self, dir: Option<std::path::PathBuf>) {
        self.exporter.set_dir(dir);
    }

    /// The state saved by [`eframe::App::save`] in a previous run, or the defaults (also
    /// when the saved state is unreadable: a bad settings file never stops the viewer).
    #[must_use]
    pub fn restore(storage: Option<&dyn eframe::Storage>) -> ViewerState {
        // A store with nothing in it is a first start; no store (tests) the plain defaults.
        storage.map_or_else(ViewerState::default, |s| {
            eframe::get_value::<ViewerState>(s, STORAGE_KEY)
                .map_or_else(ViewerState::first_start, ViewerState::sanitized)
        })
    }

    /// Opens what the command line named: an existing file as a dropped one would be, else a
    /// built-in name or diagram. A failure leaves what was open and says so.
    pub fn open_target(&mut self, target: &str) {
        let path = std::path::Path::new(target);
        if path.exists() {
            self.open_path(path);
        } else {
            self.open.forced_reading = None;
            self.state.mesh = crate::scene::MeshSource::typed(target);
        }
        self.load_mesh();
    }

    /// Loads the state's mesh if it changed, and rebuilds the shown mesh.
    fn load_mesh(&mut self) {
        let before = self.open.source_id();
        let source_before = self.open.source().clone();
        let asked = self.state.mesh.to_string();
        let mut said = self.open.load(&mut self.state, self.started);
        self.note_source_build(&asked, said.as_ref());
        if self.open.source_id() != before
            && let Some(cleared) = self.clear_marks_of_another_mesh()
        {
            // Said with what was opened, which the status bar shows.
            said = Some(match said {
                Some(m) => crate::state::Message {
                    text: format!("{} {cleared}", m.text),
                    ..m
                },
                None => crate::state::Message::info(cleared),
            });
        }
        self.messages.mesh_opened(said);
        if let Some(said) = self.open.follow_net(&mut self.state.view.net) {
            self.messages.say(said);
        }
        self.open.follow_marks(&self.shown_marks());
        self.open
            .follow_orbit_colors(self.state.view.style.color_by_orbit);
        self.open.refresh();
        if let Some(line) = self.open.take_orbit_line() {
            self.messages.say(crate::state::Message::info(line));
        }
        if self.open.source_id() != before {
            // Another mesh costs differently: the preview learns it again; what was
            // picked on the old one is gone. (A mesh derived from the same one, for a
            // mark or a fold, keeps its cells' numbers: the pick stays.)
            self.pacing.reset();
            self.pointing.forget();
        }
        if *self.open.source() != source_before {
            // The field names what is open, however it was opened (browser, drop, Enter).
            self.edits.mesh = self.open.source().to_string();
        }
    }

    /// Chooses this frame's quality: the preview while the view moves and frames run
    /// slow, full quality (one more frame, refined) once it is still; and asks the frame
    /// that times the still view, when the pacing wants one.
    fn pace(&mut self, ctx: &egui::Context, running: bool) -> crate::scene::preview::Quality {
        let moving = running || self.controls.turning(&self.state);
        let enabled = self.state.display.preview;
        let pictures = self.window.view_report.pictures();
        self.pacing.pace(ctx, moving, (enabled, pictures))
    }

    /// Moves everything that runs by itself on by the last frame's `frame_s` seconds, at
    /// most 0.1 s (the net's fold follows longer frames, see `net_motion`); true while
    /// something does.
    fn advance(&mut self, frame_s: f64) -> bool {
        let dt = frame_s.min(0.1);
        self.state.advance(dt);
        let animating = self.controls.animate(&mut self.state, dt);
        let playing = self.timeline.advance(&mut self.state, dt);
        let morphing = self.open.advance_frames(dt, self.timeline.view.playhead);
        let fold_s = net_motion::fold_step_seconds(frame_s);
        let folding = self.net_motion.advance(fold_s, &mut self.state.view.net);
        self.state.auto_rotate.on || animating || playing || morphing || folding
    }

    /// Hands what is due to the autosave writer, by the clock: within
    /// [`AUTOSAVE_SECONDS`] of the first unsaved change, at once when the window loses
    /// focus. An idle window is woken for it.
    fn keep(&mut self, ctx: &egui::Context) {
        let focus_lost = ctx.input(|i| {
            i.events
                .iter()
                .any(|e| matches!(e, egui::Event::WindowFocused(false)))
        });
        let (failures, wait) =
            self.persist
                .tick(&self.state, std::time::Instant::now(), focus_lost);
        if let Some(wait) = wait {
            ctx.request_repaint_after(wait);
        }
        if let Some(last) = failures.into_iter().last() {
            self.timeline.view.message.clone_from(&last);
            self.messages.say(crate::state::Message::error(last));
        }
    }
}

impl eframe::App for ViewerApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let frame_s = ui.input(|i| f64::from(i.stable_dt));
        let mut running = self.advance(frame_s);
        if self.window.driven {
            running = true;
        }
        if running {
            ui.ctx().request_repaint();
        }
        self.keys(ui.ctx());
        self.poll_devices(ui.ctx());
        self.poll_screenshot(ui.ctx());
        if std::mem::take(&mut self.window.quit) {
            // As the close button: `on_exit` saves what changed.
            ui.ctx().send_viewport_cmd(egui::ViewportCommand::Close);
        }
        if std::mem::take(&mut self.window.toggle_full_screen) {
            let on = ui.input(|i| i.viewport().fullscreen).unwrap_or(false);
            ui.ctx()
                .send_viewport_cmd(egui::ViewportCommand::Fullscreen(!on));
        }
        if !std::mem::replace(&mut self.window.laid_out, true) {
            self.fit_small_window(ui.ctx().content_rect().size());
        }
        let pose_before = self.state.pose();
        self.layout(ui, pose_before);
        for said in self.timeline.take_said() {
            self.messages.say(said);
        }
        self.state.view = std::mem::take(&mut self.state.view).sanitized();
        self.load_mesh();
        if self.open.building() {
            // A worker builds the next mesh: look for it again soon.
            ui.ctx()
                .request_repaint_after(std::time::Duration::from_millis(50));
        }
        let ghosts = self.timeline.ghost_rots(&self.state);
        let quality = self.pace(ui.ctx(), running);
        // The view's size (F12 saves at it) and quality (the benchmark reads them).
        let ppp = ui.ctx().pixels_per_point();
        let r = ui.available_rect_before_wrap();
        let px = [r.width(), r.height()].map(|v| (v * ppp).round().max(0.0) as u32);
        self.window.frame_facts = window_facts::FrameFacts {
            view_px: px,
            quality,
        };
        self.set_view_aspect(ui.available_rect_before_wrap());
        self.frame_if_changed();
        egui::CentralPanel::default()
            .frame(egui::Frame::NONE)
            .show(ui, |ui| {
                let click = view::scene_view(
                    ui,
                    &mut self.state,
                    &mut self.controls,
                    self.open.shown(),
                    self.open.key(),
                    &ghosts,
                    (quality, self.pacing.redraws),
                );
                if let Some(click) = click {
                    self.point_at(click);
                }
                let card = self.element_card(ui.ctx(), ui.max_rect());
                if let Some(reason) = self.window.view_report.reason() {
                    view::say_view_failed(ui, &reason);
                }
                if let Some(toast) = self.messages.toast() {
                    if crate::ui::error_toast(ui.ctx(), ui.max_rect(), card, toast) {
                        self.messages.dismiss_toast();
                    }
                } else if !self.state.display.hint_dismissed
                    && !self.controls.help_open
                    && crate::ui::first_start_hint(ui.ctx(), ui.max_rect(), card)
                {
                    // Until dismissed (it is saved with the settings); it gives way to a
                    // toast, which takes its place, and to the help it points to, which
                    // it covered.
                    self.state.display.hint_dismissed = true;
                }
            });
        // The policy: turning the view by hand pauses playback.
        self.timeline.pause_if_turned(&self.state);
        self.keep(ui.ctx());
        if let Some(line) = self.window.tick() {
            // A closed stderr must not stop the viewer.
            let _ = writeln!(std::io::stderr(), "{line}");
        }
    }

    /// The panels' colour: the panels draw no fill of their own (see `layout::unfilled`).
    fn clear_color(&self, visuals: &egui::Visuals) -> [f32; 4] {
        panel_paint::window_clear(visuals)
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        eframe::set_value(storage, STORAGE_KEY, &self.state);
    }

    /// At exit everything changed is written, and the app waits until it is on disk.
    fn on_exit(&mut self) {
        self.persist.finish(&self.state);
    }
}
