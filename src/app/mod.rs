//! The window app (eframe): owns the state, wires the panels to the renderer, persists
//! settings, and does the window's file IO.

mod controls;
mod export;
mod file_browser;
mod state;
mod timeline;
mod view;

use std::sync::Arc;

pub use controls::{CONSTRAIN_KEY, Controls, PLANE_KEYS, UndoStep, mode_for};
pub use state::{AutoMode, AutoRotate, Bookmark, ControlSettings, Controller, Pose, ViewerState};
pub use timeline::{AUTOSAVE_SECONDS, PlayMode, Timeline};

use crate::mesh::{self, Mesh4};
use crate::ui::{self, EditBuffers, PanelAction, ToolbarAction};

/// The sample count of the window's egui render pass, and so of our pipelines in it.
/// WebGPU guarantees 4× for every renderable format, so every adapter supports it.
pub const WINDOW_MSAA: u32 = 4;

const STORAGE_KEY: &str = "hyperarc-viewer-state";

/// The viewer.
pub struct ViewerApp {
    /// The editable state (public for tests).
    pub state: ViewerState,
    /// Drags, undo history, animations (public for tests).
    pub controls: Controls,
    mesh: Arc<Mesh4>,
    /// The mesh as loaded; `mesh` is it with hidden parts removed, at the shown frame.
    source_mesh: Arc<Mesh4>,
    /// The open file's parts, frames, notes and reading (public for tests).
    pub file_view: ui::MeshFileView,
    forced_reading: Option<crate::mesh::Reading>,
    /// Renderer keys of the derived meshes, so going back to one uploads nothing.
    derived_keys: std::collections::HashMap<(Vec<bool>, i64), u64>,
    shown: (Vec<bool>, i64),
    next_key: u64,
    /// False until `new` has restored the saved mesh: styles are the user's until then.
    started: bool,
    /// The name or path the shown mesh came from.
    mesh_source: String,
    mesh_key: u64,
    status: String,
    edits: EditBuffers,
    browser: file_browser::FileBrowser,
    /// The timeline's playhead, playback and selection (public for tests).
    pub timeline: Timeline,
    /// The export dialog's fields (public for tests).
    pub export: ui::ExportSettings,
    export_job: Option<export::ExportJob>,
    export_status: String,
}

impl ViewerApp {
    /// Builds the app inside eframe: restores the saved state and puts the scene renderer
    /// into egui's callback resources. `sample_count` must equal the egui render pass's
    /// (the window: [`WINDOW_MSAA`]).
    pub fn new(cc: &eframe::CreationContext<'_>, sample_count: u32) -> Self {
        let state = Self::restore(cc.storage);
        if let Some(rs) = &cc.wgpu_render_state {
            let renderer =
                crate::render::SceneRenderer::new(&rs.device, rs.target_format, sample_count);
            rs.renderer.write().callback_resources.insert(renderer);
        }
        let mut app = Self {
            state,
            controls: Controls::default(),
            mesh: Arc::new(mesh::tesseract()),
            source_mesh: Arc::new(mesh::tesseract()),
            file_view: ui::MeshFileView::default(),
            forced_reading: None,
            derived_keys: std::collections::HashMap::new(),
            shown: (Vec::new(), 0),
            next_key: 2,
            started: false,
            mesh_source: "tesseract".into(),
            mesh_key: 1,
            status: String::new(),
            edits: EditBuffers::default(),
            browser: file_browser::FileBrowser::default(),
            timeline: Timeline::default(),
            export: ui::ExportSettings::default(),
            export_job: None,
            export_status: String::new(),
        };
        // Autosave only for a real window (with storage): tests choose their own path.
        if cc.storage.is_some() {
            app.set_autosave_path(
                eframe::storage_dir("Hyperarc").map(|d| d.join("autosave.anim.json")),
            );
        }
        app.load_mesh();
        app.refresh_mesh();
        app.started = true;
        app
    }

    /// Where timeline edits are autosaved. An autosave found there that differs from the
    /// restored animation is newer (eframe saves less often), so it is recovered.
    pub fn set_autosave_path(&mut self, path: Option<std::path::PathBuf>) {
        if let Some(p) = &path
            && p.is_file()
        {
            match crate::files::load_animation(p) {
                Ok(a) if a != self.state.animation => {
                    self.state.animation = a;
                    self.timeline.message =
                        format!("Recovered the autosaved animation from {}.", p.display());
                }
                Ok(_) => {}
                Err(e) => self.timeline.message = format!("Autosave not recovered: {e:#}"),
            }
        }
        self.timeline.autosave_path = path;
        self.timeline.mark_autosaved(&self.state.animation);
    }

    /// True while an export runs in the background.
    #[must_use]
    pub fn exporting(&self) -> bool {
        self.export_job.is_some()
    }

    /// The export's last result or error.
    #[must_use]
    pub fn export_status(&self) -> &str {
        &self.export_status
    }

    fn act_timeline(&mut self, action: ui::TimelineAction) {
        use ui::TimelineAction as A;
        let (tl, st, co) = (&mut self.timeline, &mut self.state, &mut self.controls);
        match action {
            A::TogglePlay => tl.toggle_play(st),
            A::PrevKey => tl.jump_key(st, -1),
            A::NextKey => tl.jump_key(st, 1),
            A::Scrub(t) => {
                tl.playing = false;
                tl.scrub(st, t);
            }
            A::AddKey => tl.add_key(st, co),
            A::Replace => tl.replace_selected(st, co),
            A::Delete => tl.delete_selected(st, co),
            A::Copy => tl.copy(st),
            A::Paste => tl.paste(st, co),
            A::Select(i, additive) => tl.select(i, additive),
            A::Retime(i, t) => tl.retime(st, i, t),
            A::RetimeEnd => tl.end_retime(st, co),
            A::SetInterpolation(m) => tl.set_interpolation(st, co, m),
            A::EditKey {
                index,
                key,
                coalesce,
            } => {
                if coalesce {
                    let mut a = st.animation.clone();
                    if let Some(k) = a.keyframes.get_mut(index) {
                        *k = key;
                    }
                    if a.validate().is_ok() {
                        st.animation = a;
                    }
                } else {
                    tl.edit_key(st, co, index, key);
                }
            }
            A::New => {
                co.record_timeline(st);
                st.animation = crate::anim::Animation::default();
                tl.selected.clear();
                tl.playing = false;
                tl.playhead = 0.0;
            }
            A::Open => {
                let path = std::path::PathBuf::from(st.animation_path.trim());
                // A failed load leaves the open animation as it was.
                tl.message = match crate::files::load_animation(&path) {
                    Ok(a) => {
                        co.record_timeline(st);
                        if let Some(m) = &a.mesh {
                            st.scene.mesh.clone_from(m);
                        }
                        if let Some(style) = &a.style {
                            st.scene.style = style.clone();
                        }
                        st.animation = a;
                        tl.selected.clear();
                        tl.playhead = st.animation.start();
                        tl.show_playhead(st);
                        format!("Opened {}.", path.display())
                    }
                    Err(e) => format!("Not opened: {e:#}"),
                };
            }
            A::Save => {
                let path = std::path::PathBuf::from(st.animation_path.trim());
                let mut a = st.animation.clone();
                a.mesh = Some(st.scene.mesh.clone());
                a.style = Some(st.scene.style.clone());
                tl.message = match crate::files::save_animation(&path, &a) {
                    Ok(()) => format!("Saved {}.", path.display()),
                    Err(e) => format!("Not saved: {e:#}"),
                };
            }
            A::Export => self.export.open = true,
        }
    }

    /// K, P, comma, period, Delete, copy and paste, when no text field has the keyboard.
    fn timeline_keys(&mut self, ctx: &egui::Context) {
        if ctx.memory(|m| m.focused().is_some()) {
            return;
        }
        let events = ctx.input(|i| i.events.clone());
        for e in events {
            let action = match e {
                egui::Event::Key {
                    key,
                    pressed: true,
                    repeat: false,
                    modifiers,
                    ..
                } if !modifiers.command && !modifiers.alt => match key {
                    egui::Key::K => Some(ui::TimelineAction::AddKey),
                    egui::Key::P => Some(ui::TimelineAction::TogglePlay),
                    egui::Key::Comma => Some(ui::TimelineAction::PrevKey),
                    egui::Key::Period => Some(ui::TimelineAction::NextKey),
                    egui::Key::Delete => Some(ui::TimelineAction::Delete),
                    _ => None,
                },
                egui::Event::Copy => Some(ui::TimelineAction::Copy),
                egui::Event::Paste(_) => Some(ui::TimelineAction::Paste),
                _ => None,
            };
            if let Some(a) = action {
                self.act_timeline(a);
            }
        }
    }

    fn export_dialog(&mut self, ctx: &egui::Context) {
        if let Some(job) = &self.export_job {
            if let Some(msg) = job.finished() {
                self.export_status = msg;
                self.export_job = None;
            } else {
                ctx.request_repaint_after(std::time::Duration::from_millis(100));
            }
        }
        let progress = self.export_job.as_ref().map(export::ExportJob::progress);
        match ui::export_window(ctx, &mut self.export, progress, &self.export_status) {
            Some(ui::ExportAction::Start) => {
                let mut scene = self.state.scene.clone();
                scene.mesh.clone_from(&self.mesh_source);
                self.export_status.clear();
                self.export_job = Some(export::ExportJob::start(
                    &self.state.animation,
                    Arc::clone(&self.mesh),
                    &scene,
                    &self.export,
                ));
            }
            Some(ui::ExportAction::Cancel) => {
                if let Some(job) = &self.export_job {
                    job.cancel();
                }
            }
            None => {}
        }
    }

    /// The state saved by [`eframe::App::save`] in a previous run, or the defaults (also
    /// when the saved state is unreadable: a bad settings file never stops the viewer).
    #[must_use]
    pub fn restore(storage: Option<&dyn eframe::Storage>) -> ViewerState {
        storage
            .and_then(|s| eframe::get_value::<ViewerState>(s, STORAGE_KEY))
            .map(ViewerState::sanitized)
            .unwrap_or_default()
    }

    /// The mesh shown.
    #[must_use]
    pub fn mesh(&self) -> &Mesh4 {
        &self.mesh
    }

    fn load_mesh(&mut self) {
        if self.mesh_source == self.state.scene.mesh {
            return;
        }
        let first = !self.started;
        match crate::files::load_mesh_with(&self.state.scene.mesh, self.forced_reading) {
            Ok(loaded) => {
                let m = loaded.mesh;
                let is_file = crate::files::is_mesh_path(&self.state.scene.mesh);
                // Surfaces from files (Meshview's, Geomview's) read best as translucent
                // faces and thin grid lines, without a dot at every grid point.
                if is_file && !first && m.faces().len() >= 100 && m.cells().is_empty() {
                    let st = &mut self.state.scene.style;
                    st.vertices = false;
                    st.edge_width = st.edge_width.min(1.2);
                    st.faces = true;
                    st.face_opacity = st.face_opacity.max(0.3);
                    self.status = "Surface style: faces on, vertices off (Style panel).".into();
                }
                self.file_view = ui::MeshFileView {
                    parts: m
                        .parts()
                        .iter()
                        .map(|p| (p.name.clone(), p.color))
                        .collect(),
                    visible: vec![true; m.parts().len()],
                    notes: loaded.notes,
                    reading: loaded.reading,
                    ambiguous: loaded.ambiguous,
                    frames: m.frames().len(),
                    ..ui::MeshFileView::default()
                };
                self.source_mesh = Arc::new(m);
                self.derived_keys.clear();
                self.shown = (Vec::new(), -1);
                self.mesh_source.clone_from(&self.state.scene.mesh);
                if is_file && std::path::Path::new(&self.mesh_source).is_file() {
                    self.state.remember_recent(&self.mesh_source);
                }
                self.refresh_mesh();
            }
            // A failed load keeps the open mesh.
            Err(e) => {
                self.status = format!("Not opened: {e:#}");
                self.state.scene.mesh = self.mesh_source.clone();
            }
        }
    }

    /// Sub-steps per FRAMES keyframe: the morph is drawn from this many meshes per
    /// keyframe interval, each uploaded once and then reused from the renderer's cache.
    const FRAME_STEPS: f32 = 8.0;

    /// Rebuilds the shown mesh when part visibility or the frame changed.
    fn refresh_mesh(&mut self) {
        let v = &self.file_view;
        let step = if v.frames > 1 {
            (v.frame * Self::FRAME_STEPS).round() as i64
        } else {
            0
        };
        let want = (v.visible.clone(), step);
        if want == self.shown {
            return;
        }
        let mut m = if v.frames > 1 {
            self.source_mesh.at_frame(step as f32 / Self::FRAME_STEPS)
        } else {
            (*self.source_mesh).clone()
        };
        if v.visible.iter().any(|s| !s) {
            m = m.with_visible_parts(&v.visible);
        }
        let key = *self.derived_keys.entry(want.clone()).or_insert_with(|| {
            self.next_key += 1;
            self.next_key
        });
        self.mesh = Arc::new(m);
        self.mesh_key = key;
        self.shown = want;
    }

    /// Advances a FRAMES morph: on its own, or following the timeline's playhead.
    fn advance_frames(&mut self, dt: f64) -> bool {
        let v = &mut self.file_view;
        if v.frames < 2 {
            return false;
        }
        let span = (v.frames - 1) as f32;
        if v.follow_timeline {
            v.frame = (self.timeline.playhead as f32 * v.frame_fps).rem_euclid(span);
        } else if v.frame_playing {
            v.frame = (v.frame + dt as f32 * v.frame_fps).rem_euclid(span);
        }
        v.frame = v.frame.clamp(0.0, span);
        v.frame_playing
    }

    /// Opens a dropped or picked file: a scene (.json) or a mesh (anything else). A failed
    /// open leaves what was open.
    fn open_path(&mut self, path: &std::path::Path) {
        let is_scene = path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("json"));
        let is_animation =
            is_scene && std::fs::read_to_string(path).is_ok_and(|t| t.contains("\"keyframes\""));
        if is_animation {
            // An animation file: open it on the timeline, as its Open button does.
            self.state.animation_path = path.display().to_string();
            self.act_timeline(ui::TimelineAction::Open);
            self.status.clone_from(&self.timeline.message);
        } else if is_scene {
            self.status = match crate::files::load_scene(path) {
                Ok(scene) => {
                    self.controls.record(&self.state);
                    self.state.load_scene(scene);
                    self.state.scene_path = path.display().to_string();
                    format!("Opened {}.", path.display())
                }
                Err(e) => format!("Not opened: {e:#}"),
            };
        } else {
            self.forced_reading = None;
            self.state.scene.mesh = path.display().to_string();
            self.status.clear();
        }
    }

    fn act(&mut self, action: PanelAction, pose_before: Pose) {
        let path = std::path::PathBuf::from(self.state.scene_path.trim());
        match action {
            PanelAction::SliderEdit => self.controls.history.record(UndoStep::Pose(pose_before)),
            PanelAction::LoadMesh => {
                self.forced_reading = None;
                self.state.scene.mesh = self.edits.mesh.trim().to_owned();
            }
            PanelAction::SwitchReading => {
                if let Some(r) = self.file_view.reading {
                    self.forced_reading = Some(r.other());
                    // Read the same file again.
                    self.mesh_source.clear();
                }
            }
            PanelAction::OpenRecent(i) => {
                if let Some(p) = self.state.recent.get(i).cloned() {
                    self.open_path(std::path::Path::new(&p));
                }
            }
            PanelAction::Browse => self.browser.open = true,
            PanelAction::ApplyPq => match parse_pq(&self.edits.p, &self.edits.q) {
                Ok(r) => {
                    self.controls.record(&self.state);
                    self.state.set_orientation(r);
                    self.edits.error.clear();
                }
                // The orientation stays as it was.
                Err(e) => self.edits.error = e,
            },
            PanelAction::AddBookmark => {
                let name = self.edits.bookmark_name.trim();
                let name = if name.is_empty() {
                    format!("view {}", self.state.bookmarks.len() + 1)
                } else {
                    name.to_owned()
                };
                self.state.bookmarks.push(Bookmark {
                    name,
                    pose: self.state.pose(),
                });
                self.edits.bookmark_name.clear();
            }
            PanelAction::GoBookmark(i) => {
                if let Some(b) = self.state.bookmarks.get(i) {
                    let pose = b.pose;
                    self.controls.record(&self.state);
                    self.state.set_pose(pose);
                }
            }
            PanelAction::DeleteBookmark(i) => {
                if i < self.state.bookmarks.len() {
                    self.state.bookmarks.remove(i);
                }
            }
            PanelAction::Reset => {
                // Reset restores view settings; the keyframes and files are the user's work.
                let path = std::mem::take(&mut self.state.scene_path);
                let animation = std::mem::take(&mut self.state.animation);
                let animation_path = std::mem::take(&mut self.state.animation_path);
                self.state = ViewerState {
                    scene_path: path,
                    animation,
                    animation_path,
                    ..ViewerState::default()
                };
                self.status = "Defaults restored.".into();
            }
            PanelAction::SaveScene => {
                self.state.sync_scene();
                self.status = match crate::files::save_scene(&path, &self.state.scene) {
                    Ok(()) => format!("Saved {}.", path.display()),
                    Err(e) => format!("Not saved: {e:#}"),
                };
            }
            PanelAction::OpenScene => {
                // A failed load leaves the open scene as it was.
                self.status = match crate::files::load_scene(&path) {
                    Ok(scene) => {
                        self.controls.record(&self.state);
                        self.state.load_scene(scene);
                        format!("Opened {}.", path.display())
                    }
                    Err(e) => format!("Not opened: {e:#}"),
                };
            }
        }
    }
}

impl eframe::App for ViewerApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let dt = ui.input(|i| f64::from(i.stable_dt).min(0.1));
        self.state.advance(dt);
        let animating = self.controls.animate(&mut self.state, dt);
        let playing = self.timeline.advance(&mut self.state, dt);
        let morphing = self.advance_frames(dt);
        if self.state.auto_rotate.on || animating || playing || morphing {
            ui.ctx().request_repaint();
        }
        if let Some(msg) = self.timeline.autosave_tick(&self.state.animation, dt) {
            self.timeline.message = msg;
        }
        self.controls.keys(ui.ctx(), &mut self.state);
        self.timeline_keys(ui.ctx());
        let pose_before = self.state.pose();

        let mut tool = None;
        egui::Panel::top("toolbar").show(ui, |ui| {
            tool = ui::toolbar(ui, &mut self.state, self.controls.history.depth());
        });
        match tool {
            Some(ToolbarAction::Home) => self.controls.home(&mut self.state),
            Some(ToolbarAction::Snap) => self.controls.snap(&self.state),
            Some(ToolbarAction::Undo) => self.controls.undo(&mut self.state),
            Some(ToolbarAction::Redo) => self.controls.redo(&mut self.state),
            Some(ToolbarAction::Help) => self.controls.help_open = !self.controls.help_open,
            None => {}
        }
        egui::Panel::bottom("status bar").show(ui, |ui| {
            ui.horizontal(|ui| {
                let mode = if self.controls.status.is_empty() {
                    format!(
                        "{:?}: plain drag = {}",
                        self.state.controls.controller,
                        self.state.controls.default_mode.name()
                    )
                } else {
                    self.controls.status.clone()
                };
                ui.label(mode);
                if self.state.auto_rotate.on {
                    ui.separator();
                    ui.label("auto-rotating (Space pauses)");
                }
            });
        });
        let mut timeline_actions = Vec::new();
        egui::Panel::bottom("timeline").show(ui, |ui| {
            timeline_actions = ui::timeline_panel(
                ui,
                &mut self.timeline,
                &self.state.animation,
                &mut self.state.animation_path,
            );
        });
        for a in timeline_actions {
            self.act_timeline(a);
        }
        self.export_dialog(ui.ctx());
        let mut action = None;
        egui::Panel::left("side panel")
            .resizable(true)
            .default_size(340.0)
            .show(ui, |ui| {
                action = ui::side_panel(
                    ui,
                    &mut self.state,
                    &mut self.edits,
                    self.mesh.cell_type_names(),
                    &self.status,
                    &mut self.file_view,
                );
            });
        if let Some(a) = action {
            self.act(a, pose_before);
        }
        // Files dropped onto the window, and the file browser.
        let dropped: Vec<std::path::PathBuf> = ui.ctx().input(|i| {
            i.raw
                .dropped_files
                .iter()
                .map(|f| f.path().to_path_buf())
                .filter(|p| !p.as_os_str().is_empty())
                .collect()
        });
        if let Some(p) = dropped.first() {
            self.open_path(p);
        }
        if let Some(p) = self.browser.show(ui.ctx()) {
            self.open_path(&p);
        }
        let mut help_open = self.controls.help_open;
        ui::help_window(ui.ctx(), &mut help_open);
        self.controls.help_open = help_open;
        self.state.scene = std::mem::take(&mut self.state.scene).sanitized();
        self.load_mesh();
        self.refresh_mesh();
        self.state.sync_scene();
        let ghosts = self.timeline.ghost_rots(&self.state);
        egui::CentralPanel::default()
            .frame(egui::Frame::NONE)
            .show(ui, |ui| {
                view::scene_view(
                    ui,
                    &mut self.state,
                    &mut self.controls,
                    &self.mesh,
                    self.mesh_key,
                    &ghosts,
                )
            });
        // The policy: turning the view by hand pauses playback.
        self.timeline.pause_if_turned(&self.state);
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        eframe::set_value(storage, STORAGE_KEY, &self.state);
    }
}

/// Parses typed p and q ("w x y z" each, commas allowed). Zero, NaN or a wrong count is
/// refused with a message.
pub fn parse_pq(p: &str, q: &str) -> Result<crate::math::Rot4, String> {
    let four = |name: &str, s: &str| -> Result<[f64; 4], String> {
        let nums: Result<Vec<f64>, _> = s
            .split(|c: char| c.is_whitespace() || c == ',')
            .filter(|t| !t.is_empty())
            .map(str::parse)
            .collect();
        let nums = nums.map_err(|_| format!("{name}: not a number in {s:?}"))?;
        <[f64; 4]>::try_from(nums.as_slice())
            .map_err(|_| format!("{name}: give 4 numbers (w x y z), got {}", nums.len()))
    };
    crate::math::Rot4::from_wxyz(four("p", p)?, four("q", q)?).map_err(|e| e.to_string())
}

/// Opens the viewer window. Returns when it closes; an error (no adapter, no display)
/// comes back as a plain message naming the fix.
pub fn run() -> anyhow::Result<()> {
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("Hyperarc")
            .with_inner_size([1280.0, 800.0])
            .with_min_inner_size([1.0, 1.0]),
        multisampling: WINDOW_MSAA as u16,
        renderer: eframe::Renderer::Wgpu,
        ..Default::default()
    };
    eframe::run_native(
        "Hyperarc",
        options,
        Box::new(|cc| Ok(Box::new(ViewerApp::new(cc, WINDOW_MSAA)))),
    )
    .map_err(|e| {
        let text = e.to_string();
        if text.to_lowercase().contains("adapter") || matches!(e, eframe::Error::Wgpu(_)) {
            anyhow::anyhow!("{}", crate::render::RenderError::NoAdapter(text))
        } else {
            anyhow::anyhow!("cannot open the viewer window: {text}")
        }
    })
}
