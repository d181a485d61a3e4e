//! The window app (eframe): owns the state, wires the panels to the renderer, persists
//! settings, and does the window's file IO.

mod state;
mod view;

use std::sync::Arc;

pub use state::{AutoRotate, ViewerState};

use crate::mesh::{self, Mesh4};
use crate::ui::{self, PanelAction};

/// The sample count of the window's egui render pass, and so of our pipelines in it.
/// WebGPU guarantees 4× for every renderable format, so every adapter supports it.
pub const WINDOW_MSAA: u32 = 4;

const STORAGE_KEY: &str = "hyperarc-viewer-state";

/// The viewer.
pub struct ViewerApp {
    /// The editable state (public for tests).
    pub state: ViewerState,
    mesh: Arc<Mesh4>,
    mesh_key: u64,
    status: String,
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
            mesh: Arc::new(mesh::tesseract()),
            mesh_key: 1,
            status: String::new(),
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
        if self.mesh.name() == self.state.scene.mesh {
            return;
        }
        match mesh::builtin(&self.state.scene.mesh) {
            Ok(m) => {
                self.mesh = Arc::new(m);
                self.mesh_key += 1;
            }
            Err(e) => {
                self.status = e.to_string();
                self.state.scene.mesh = self.mesh.name().to_owned();
            }
        }
    }

    fn act(&mut self, action: PanelAction) {
        let path = std::path::PathBuf::from(self.state.scene_path.trim());
        match action {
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
        if self.state.auto_rotate.on {
            ui.ctx().request_repaint();
        }
        let mut action = None;
        egui::Panel::left("side panel")
            .resizable(true)
            .default_size(330.0)
            .show(ui, |ui| {
                action = ui::side_panel(ui, &mut self.state, &self.status);
            });
        if let Some(a) = action {
            self.act(a);
        }
        self.state.scene = std::mem::take(&mut self.state.scene).sanitized();
        self.load_mesh();
        self.state.sync_scene();
        egui::CentralPanel::default()
            .frame(egui::Frame::NONE)
            .show(ui, |ui| {
                view::scene_view(ui, &mut self.state, &self.mesh, self.mesh_key)
            });
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        eframe::set_value(storage, STORAGE_KEY, &self.state);
    }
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
