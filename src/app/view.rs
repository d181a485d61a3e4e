//! The central 3D view: camera input and the egui paint callback that hands the frame to
//! [`SceneRenderer`].

use std::sync::Arc;

use super::ViewerState;
use crate::mesh::Mesh4;
use crate::render::{EdgeMode, FrameUniform, Layers, SceneRenderer};

/// One frame's draw, as egui's paint callback.
struct SceneCallback {
    frame: FrameUniform,
    layers: Layers,
    mesh: Arc<Mesh4>,
    mesh_key: u64,
}

impl egui_wgpu::CallbackTrait for SceneCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen: &egui_wgpu::ScreenDescriptor,
        _encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Some(renderer) = resources.get_mut::<SceneRenderer>() {
            // Uploads only when the mesh changed; otherwise only the uniform is written.
            renderer.set_mesh(device, self.mesh_key, &self.mesh);
            renderer.prepare(queue, &self.frame);
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        if let Some(renderer) = resources.get::<SceneRenderer>() {
            renderer.paint(pass, self.layers, EdgeMode::Quads);
        }
    }
}

/// The 3D view filling the given ui.
pub fn scene_view(ui: &mut egui::Ui, state: &mut ViewerState, mesh: &Arc<Mesh4>, mesh_key: u64) {
    let rect = ui.available_rect_before_wrap();
    let response = ui.allocate_rect(rect, egui::Sense::click_and_drag());
    let cam = &mut state.scene.camera;
    if response.dragged_by(egui::PointerButton::Secondary) {
        let d = response.drag_delta();
        cam.yaw_deg = (cam.yaw_deg - d.x * 0.4).rem_euclid(360.0);
        cam.pitch_deg = (cam.pitch_deg + d.y * 0.4).clamp(-89.0, 89.0);
    }
    if response.hovered() {
        let scroll = ui.input(|i| i.smooth_scroll_delta.y);
        if scroll != 0.0 {
            cam.distance = (cam.distance * (-scroll * 0.002).exp()).clamp(0.2, 500.0);
        }
    }
    let [r, g, b] = state.scene.style.background.map(|c| (c * 255.0) as u8);
    ui.painter()
        .rect_filled(rect, 0.0, egui::Color32::from_rgb(r, g, b));
    let ppp = ui.ctx().pixels_per_point();
    let size_px = [
        (rect.width() * ppp).round() as u32,
        (rect.height() * ppp).round() as u32,
    ];
    if size_px[0] == 0 || size_px[1] == 0 {
        // Minimised or squeezed to nothing: there is nothing to draw into.
        return;
    }
    let rot = state.orientation();
    let frame = FrameUniform::new(&state.scene, &rot, size_px, ppp, mesh.circumradius());
    let style = &state.scene.style;
    let layers = Layers {
        faces: style.faces,
        edges: style.edges,
        vertices: style.vertices,
    };
    let callback = SceneCallback {
        frame,
        layers,
        mesh: Arc::clone(mesh),
        mesh_key,
    };
    ui.painter()
        .add(egui_wgpu::Callback::new_paint_callback(rect, callback));
}
