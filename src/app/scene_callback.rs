//! One pane's draw as egui's paint callback: [`SceneCallback`] has [`SceneRenderer`] draw
//! the pane into its own texture before egui's pass (or keeps the texture when nothing it
//! is drawn from changed), and blits it in the pass.

use std::sync::Arc;

use super::view_texture::WindowScene;
use crate::mesh::Mesh4;
use crate::render::{BlitMask, FrameUniform, Layers, SceneRenderer};

/// What one callback draws.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Pane {
    /// The projection, with the hyperplane's trace when asked.
    Projection { trace: bool },
    /// The section by the hyperplane.
    Slice,
    /// The 4D eye's retina, composited in layers.
    Retina,
}

/// One pane's draw, as egui's paint callback.
pub(super) struct SceneCallback {
    /// Which of the view's textures it draws into.
    pub(super) index: usize,
    pub(super) pane: Pane,
    /// The texture's size in pixels.
    pub(super) size: [u32; 2],
    pub(super) background: [f32; 3],
    pub(super) frame: FrameUniform,
    pub(super) layers: Layers,
    pub(super) mesh: Arc<Mesh4>,
    pub(super) mesh_key: u64,
    /// The pacing's count of still views drawn again to be timed: part of the key, so
    /// such a frame draws though nothing else changed.
    pub(super) redraws: u64,
    /// Neighbouring keyframes drawn faintly behind the frame.
    pub(super) ghosts: Vec<FrameUniform>,
    /// A stereo pair's second eye: its own uniform slot, since both eyes' uniforms are
    /// written before either pass runs.
    pub(super) second_eye: bool,
    /// The channels its picture goes into (an anaglyph's eyes).
    pub(super) mask: BlitMask,
    /// The pane in the window's pixels, `[x, y, width, height]`.
    pub(super) pane_px: [u32; 4],
}

impl SceneCallback {
    /// Everything the pane's picture is drawn from, as bytes: two frames with the same
    /// key draw the same picture (the mesh is named by its key and its allocation, the
    /// rest is the uniforms and the pass's settings).
    fn picture_key(&self) -> Vec<u8> {
        let mut key = Vec::with_capacity(std::mem::size_of::<FrameUniform>() * 3 + 64);
        key.extend_from_slice(bytemuck::bytes_of(&self.frame));
        for ghost in &self.ghosts {
            key.extend_from_slice(bytemuck::bytes_of(ghost));
        }
        let pane = match self.pane {
            Pane::Projection { trace: false } => 0u8,
            Pane::Projection { trace: true } => 1,
            Pane::Slice => 2,
            Pane::Retina => 3,
        };
        let l = self.layers;
        let layers = [l.faces, l.edges, l.vertices, l.cells, l.solid].map(u8::from);
        key.extend_from_slice(&[pane, u8::from(self.second_eye), self.ghosts.len() as u8]);
        key.extend_from_slice(&layers);
        for v in self.size {
            key.extend_from_slice(&v.to_le_bytes());
        }
        for c in self.background {
            key.extend_from_slice(&c.to_bits().to_le_bytes());
        }
        key.extend_from_slice(&self.mesh_key.to_le_bytes());
        key.extend_from_slice(&self.redraws.to_le_bytes());
        key.extend_from_slice(&(Arc::as_ptr(&self.mesh) as usize).to_le_bytes());
        key
    }
}

impl egui_wgpu::CallbackTrait for SceneCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen: &egui_wgpu::ScreenDescriptor,
        encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        let Some(scene) = resources.get_mut::<WindowScene>() else {
            return Vec::new();
        };
        let report = scene.report();
        if self.pane == Pane::Retina {
            if let Err(e) = scene.set_mesh(device, self.mesh_key, &self.mesh) {
                log::warn!("{e}");
            }
            let drawn = scene.encode_retina(
                device,
                queue,
                encoder,
                self.index,
                self.size,
                &self.frame,
                self.background,
                self.second_eye,
            );
            report.set_failure(drawn.err().map(|e| e.to_string()));
            scene.forget_pane(self.index);
            return Vec::new();
        }
        // egui draws a frame after every frame with input, most often with nothing
        // changed: the pane's texture then still holds this picture, and is shown again.
        let key = self.picture_key();
        let unchanged = scene.holds(self.index, &key);
        let (renderer, target) = match scene.prepare_pane(device, self.index, self.size) {
            Ok(parts) => parts,
            Err(e) => {
                // The app says why in the view itself; the log keeps it too.
                log::warn!("{e}");
                report.set_failure(Some(e.to_string()));
                scene.forget_pane(self.index);
                return Vec::new();
            }
        };
        // Uploads only when the mesh changed; otherwise only the uniform is written.
        // The app checked the mesh against this device's limits when it opened it;
        // should the GPU still refuse, the last mesh stays drawn.
        let mesh_ok = match renderer.set_mesh(device, self.mesh_key, &self.mesh) {
            Ok(_) => true,
            Err(e) => {
                log::warn!("{e}");
                false
            }
        };
        match self.pane {
            Pane::Projection { .. } if self.second_eye => {
                renderer.prepare_second_eye(queue, &self.frame);
            }
            Pane::Projection { .. } => renderer.prepare(queue, &self.frame),
            Pane::Slice => renderer.prepare_slice(queue, &self.frame),
            Pane::Retina => {}
        }
        if !self.ghosts.is_empty() {
            renderer.prepare_ghosts(queue, &self.ghosts);
        }
        let renderer: &SceneRenderer = renderer;
        report.set_failure(None);
        // Encoded before egui's own pass, which then shows the texture.
        if !unchanged {
            report.drew_picture();
            target.encode_with(encoder, self.background, |pass| match self.pane {
                Pane::Projection { .. } if self.second_eye => {
                    renderer.paint_second_eye(pass, self.layers);
                }
                Pane::Projection { trace } => {
                    renderer.paint_ghosts(pass, self.ghosts.len());
                    renderer.paint(pass, self.layers);
                    if trace {
                        renderer.paint_trace(pass);
                    }
                }
                Pane::Slice => renderer.paint_slice(pass),
                Pane::Retina => {}
            });
        }
        // The key names the mesh asked for: kept only when that mesh is the one drawn.
        match (unchanged, mesh_ok) {
            (true, _) => {}
            (false, true) => scene.drawing_pane(self.index, key),
            (false, false) => scene.forget_pane(self.index),
        }
        // A click's GPU pick reads the single projection's picture, with its uniform.
        if matches!(self.pane, Pane::Projection { .. }) && !self.second_eye && self.index == 0 {
            scene.advance_pick(device, encoder, self.frame.flags, self.size);
        }
        // The blit will replace the whole pane: the panels' kept layer need not be copied
        // under it. An anaglyph's eye writes only some channels, so it covers nothing.
        if self.mask == BlitMask::All
            && let Some(painter) = resources.get_mut::<crate::render::UiPainter>()
        {
            painter.will_cover(self.pane_px);
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        // Drawn in `prepare`, into the pane's texture; egui set the viewport to the pane.
        if let Some(scene) = resources.get::<WindowScene>() {
            scene.paint_pane(pass, self.index, self.mask);
        }
    }
}
