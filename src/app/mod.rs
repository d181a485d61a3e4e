//! The window app (eframe): owns the state, wires the panels to the renderer, persists
//! settings, and does the window's file IO.

mod controls;
mod file_browser;
mod state;
mod view;

use std::sync::Arc;

pub use controls::{CONSTRAIN_KEY, Controls, PLANE_KEYS, mode_for};
pub use state::{AutoMode, AutoRotate, Bookmark, ControlSettings, Controller, Pose, ViewerState};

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
    /// The name or path the shown mesh came from.
    mesh_source: String,
    mesh_key: u64,
    status: String,
    edits: EditBuffers,
    browser: file_browser::FileBrowser,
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
            mesh_source: "tesseract".into(),
            mesh_key: 1,
            status: String::new(),
            edits: EditBuffers::default(),
            browser: file_browser::FileBrowser::default(),
        };
        app.load_mesh();
        app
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
        match crate::files::load_mesh(&self.state.scene.mesh) {
            Ok(m) => {
                self.mesh = Arc::new(m);
                self.mesh_key += 1;
                self.mesh_source.clone_from(&self.state.scene.mesh);
                if std::path::Path::new(&self.mesh_source).is_file() {
                    self.state.remember_recent(&self.mesh_source);
                }
            }
            // A failed load keeps the open mesh.
            Err(e) => {
                self.status = format!("Not opened: {e:#}");
                self.state.scene.mesh = self.mesh_source.clone();
            }
        }
    }

    /// Opens a dropped or picked file: a scene (.json) or a mesh (anything else). A failed
    /// open leaves what was open.
    fn open_path(&mut self, path: &std::path::Path) {
        let is_scene = path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("json"));
        if is_scene {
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
            self.state.scene.mesh = path.display().to_string();
            self.status.clear();
        }
    }

    fn act(&mut self, action: PanelAction, pose_before: Pose) {
        let path = std::path::PathBuf::from(self.state.scene_path.trim());
        match action {
            PanelAction::SliderEdit => self.controls.history.record(pose_before),
            PanelAction::LoadMesh => self.state.scene.mesh = self.edits.mesh.trim().to_owned(),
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
                let path = std::mem::take(&mut self.state.scene_path);
                self.state = ViewerState {
                    scene_path: path,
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
        if self.state.auto_rotate.on || animating {
            ui.ctx().request_repaint();
        }
        self.controls.keys(ui.ctx(), &mut self.state);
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
        self.state.sync_scene();
        egui::CentralPanel::default()
            .frame(egui::Frame::NONE)
            .show(ui, |ui| {
                view::scene_view(
                    ui,
                    &mut self.state,
                    &mut self.controls,
                    &self.mesh,
                    self.mesh_key,
                )
            });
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
