//! The window's panels drawn by [`UiPainter`] instead of egui-wgpu, on a software
//! rasteriser. egui-wgpu's fragment shader branches on two uniforms (dithering and a
//! manual four-tap filter for test snapshots); llvmpipe runs both sides of every branch for
//! every pixel, which cost a third of the 120-cell's window frame (BENCHMARKS.md).
//!
//! An egui plugin's output hook, which egui calls after each pass and before the backend,
//! tessellates each run of shapes between two paint callbacks (the 3D view's), and puts
//! in its place one paint callback that draws it with [`UiPainter`]. It also copies every
//! texture change egui sends, so the painter's textures follow egui's. A mesh whose
//! texture the painter lacks goes back to egui as a mesh.

use std::collections::HashSet;
use std::sync::{Arc, Mutex, PoisonError};

use egui::epaint::{self, ClippedShape, ImageDelta, Primitive, Shape, TextureId};

use super::panel_frame::{BatchSlot, FrameUi};
use crate::render::{UiLayerFrame, UiPainter, UiSampling, UiTexels, UiWrap};

/// What the window's target is cleared to before egui draws (`eframe::App::clear_color`),
/// which the painter's kept layer is cleared to too.
#[must_use]
pub fn window_clear(visuals: &egui::Visuals) -> [f32; 4] {
    visuals.panel_fill.to_normalized_gamma_f32()
}

/// Installs the painter and the plugin when the window draws with a software
/// rasteriser into a gamma-encoded target; elsewhere egui-wgpu's own pass is kept.
pub(super) fn install(cc: &eframe::CreationContext<'_>) -> bool {
    let Some(rs) = &cc.wgpu_render_state else {
        return false;
    };
    let software = rs.adapter.get_info().device_type == wgpu::DeviceType::Cpu;
    if !software || !UiPainter::supports(rs.target_format) {
        return false;
    }
    let painter = UiPainter::new(&rs.device, rs.target_format);
    rs.renderer.write().callback_resources.insert(painter);
    cc.egui_ctx.add_plugin(PanelPaint::default());
    true
}

/// A change to one of the painter's textures, in the order egui made them.
enum TextureOp {
    Set { id: u64, texels: OwnedTexels },
    Free(u64),
}

struct OwnedTexels {
    size: [u32; 2],
    origin: Option<[u32; 2]>,
    rgba: Vec<u8>,
    sampling: UiSampling,
}

/// The texture changes not yet given to the painter: the first callback of a frame that
/// is drawn applies them all before its upload.
type PendingOps = Arc<Mutex<Vec<TextureOp>>>;

/// Textures the painter failed to take (and so does not hold): the plugin forgets them at
/// its next frame, and their meshes go back to egui.
type Failed = Arc<Mutex<HashSet<u64>>>;

/// Set when the painter could not upload a frame's geometry (more than its device's
/// buffers hold): from then on egui draws the panels again, rather than none being drawn.
type GaveUp = Arc<std::sync::atomic::AtomicBool>;

/// The egui plugin: see the module's doc.
#[derive(Default)]
pub struct PanelPaint {
    pending: PendingOps,
    failed: Failed,
    gave_up: GaveUp,
    /// The textures the painter will hold once the pending changes are applied.
    known: HashSet<u64>,
    /// egui frees textures after the frame that names them is drawn: these go to the
    /// painter with the next frame's changes.
    free_next: Vec<u64>,
}

impl egui::Plugin for PanelPaint {
    fn debug_name(&self) -> &'static str {
        "hyperarc panel painter"
    }

    fn output_hook(&mut self, ctx: &egui::Context, output: &mut egui::FullOutput) {
        if self.gave_up.load(std::sync::atomic::Ordering::Relaxed) {
            return; // egui's own shapes, drawn by egui-wgpu.
        }
        self.queue_textures(&output.textures_delta);
        let shapes = std::mem::take(&mut output.shapes);
        output.shapes = self.replace_runs(ctx, shapes, output.pixels_per_point);
    }
}

impl PanelPaint {
    fn queue_textures(&mut self, delta: &epaint::textures::TexturesDelta) {
        for id in self
            .failed
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .drain()
        {
            self.known.remove(&id);
        }
        let mut ops = Vec::new();
        for id in self.free_next.drain(..) {
            self.known.remove(&id);
            ops.push(TextureOp::Free(id));
        }
        for (id, images) in &delta.set {
            let id = texture_key(*id);
            for image in images {
                if let Some(texels) = owned_texels(image) {
                    if texels.origin.is_none() {
                        self.known.insert(id);
                    } else if !self.known.contains(&id) {
                        // A patch of a texture the painter does not hold (it failed to
                        // take it): egui draws with it, the painter has nothing to patch.
                        continue;
                    }
                    ops.push(TextureOp::Set { id, texels });
                } else {
                    // A change we cannot copy: leave the texture to egui from now on.
                    self.known.remove(&id);
                    ops.push(TextureOp::Free(id));
                }
            }
        }
        self.free_next
            .extend(delta.free.iter().map(|id| texture_key(*id)));
        if !ops.is_empty() {
            self.pending
                .lock()
                .unwrap_or_else(PoisonError::into_inner)
                .extend(ops);
        }
    }

    /// The shapes with each run between paint callbacks tessellated into one of ours.
    fn replace_runs(
        &self,
        ctx: &egui::Context,
        shapes: Vec<ClippedShape>,
        pixels_per_point: f32,
    ) -> Vec<ClippedShape> {
        let screen = ctx.viewport_rect();
        let mut frame = FrameUi::over(screen, window_clear(&ctx.global_style().visuals));
        let mut out = Vec::new();
        let mut run = Vec::new();
        for shape in shapes {
            if matches!(shape.shape, Shape::Callback(_)) {
                self.flush(ctx, &mut run, pixels_per_point, &mut frame, &mut out);
                out.push(shape);
            } else {
                run.push(shape);
            }
        }
        self.flush(ctx, &mut run, pixels_per_point, &mut frame, &mut out);
        frame.layer_first = out.first().is_some_and(|s| match &s.shape {
            Shape::Callback(cb) => cb
                .callback
                .downcast_ref::<BatchSlot>()
                .is_some_and(|b| b.0 == 0),
            _ => false,
        });
        let frame = Arc::new(frame);
        for shape in &mut out {
            if let Shape::Callback(cb) = &mut shape.shape
                && let Some(batch) = cb.callback.downcast_ref::<BatchSlot>()
            {
                let batch = BatchCallback {
                    frame: Arc::clone(&frame),
                    index: batch.0,
                    pending: Arc::clone(&self.pending),
                    failed: Arc::clone(&self.failed),
                    gave_up: Arc::clone(&self.gave_up),
                    ctx: ctx.clone(),
                };
                *cb = egui_wgpu::Callback::new_paint_callback(screen, batch);
            }
        }
        out
    }

    /// Tessellates `run` into `frame` as one batch (a placeholder callback in `out`);
    /// meshes with a texture the painter lacks go back to egui in their place.
    fn flush(
        &self,
        ctx: &egui::Context,
        run: &mut Vec<ClippedShape>,
        pixels_per_point: f32,
        frame: &mut FrameUi,
        out: &mut Vec<ClippedShape>,
    ) {
        if run.is_empty() {
            return;
        }
        let mut draws = Vec::new();
        for prim in ctx.tessellate(std::mem::take(run), pixels_per_point) {
            let Primitive::Mesh(mesh) = prim.primitive else {
                continue;
            };
            let texture = texture_key(mesh.texture_id);
            if !self.known.contains(&texture) {
                frame.close_batch(&mut draws, out);
                out.push(ClippedShape::new(prim.clip_rect, Shape::mesh(mesh)));
                continue;
            }
            draws.extend(frame.push_mesh(&mesh, texture, prim.clip_rect, pixels_per_point));
        }
        frame.close_batch(&mut draws, out);
    }
}

/// Draws batch `index` of `frame`; the first batch also uploads the frame.
struct BatchCallback {
    frame: Arc<FrameUi>,
    index: usize,
    pending: PendingOps,
    failed: Failed,
    gave_up: GaveUp,
    /// To ask for the next frame after a failure, which draws what this one could not.
    ctx: egui::Context,
}

impl egui_wgpu::CallbackTrait for BatchCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        screen: &egui_wgpu::ScreenDescriptor,
        encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        let Some(painter) = resources.get_mut::<UiPainter>() else {
            return Vec::new();
        };
        if self.index == 0 {
            let ops =
                std::mem::take(&mut *self.pending.lock().unwrap_or_else(PoisonError::into_inner));
            // New texels may show under unchanged triangles, but for the font atlas's
            // patches: egui writes them only where no glyph was, apart from the others.
            // A freed texture is no longer drawn: its triangles are gone, so counted.
            let atlas = texture_key(TextureId::default());
            // (When the atlas overflows, epaint patches over glyphs, and sends the whole
            // atlas the next frame: a layer drawn before shows old glyphs for one frame.)
            let textures_changed = ops.iter().any(|op| match op {
                TextureOp::Set { id, texels } => *id != atlas || texels.origin.is_none(),
                TextureOp::Free(_) => false,
            });
            // Forgotten now, even when this frame keeps no layer: a later one may.
            if textures_changed {
                painter.forget_layer();
            }
            if apply(painter, device, queue, ops, &self.failed) {
                self.ctx.request_repaint();
            }
            let ppp = screen.pixels_per_point.max(f32::MIN_POSITIVE);
            let points = screen.size_in_pixels.map(|p| p as f32 / ppp);
            if let Err(e) = painter.upload(
                device,
                queue,
                points,
                &self.frame.vertices,
                &self.frame.indices,
            ) {
                log::warn!("the panel painter cannot draw this interface, egui draws it: {e}");
                self.gave_up
                    .store(true, std::sync::atomic::Ordering::Relaxed);
                self.ctx.request_repaint();
            } else if let (true, Some(draws)) = (self.frame.layer_first, self.frame.batches.first())
            {
                let layer = UiLayerFrame {
                    draws,
                    vertices: &self.frame.vertices,
                    indices: &self.frame.indices,
                    size_px: screen.size_in_pixels,
                    pixels_per_point: ppp,
                    clear: self.frame.clear,
                };
                painter.refresh_layer(device, queue, encoder, &layer);
            }
        }
        Vec::new()
    }

    fn paint(
        &self,
        info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        if let (Some(painter), Some(draws)) = (
            resources.get::<UiPainter>(),
            self.frame.batches.get(self.index),
        ) {
            // Batch 0 comes from the kept layer when the painter kept it this frame.
            let kept = self.index == 0 && painter.paint_layer(pass, info.screen_size_px);
            if !kept {
                painter.paint(pass, draws, info.screen_size_px);
            }
        }
    }
}

/// Applies the texture changes; true when one failed (the next frame draws its meshes
/// through egui).
fn apply(
    painter: &mut UiPainter,
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    ops: Vec<TextureOp>,
    failed: &Failed,
) -> bool {
    let mut any = false;
    for op in ops {
        match op {
            TextureOp::Set { id, texels } => {
                let view = UiTexels {
                    size: texels.size,
                    origin: texels.origin,
                    rgba: &texels.rgba,
                    sampling: texels.sampling,
                };
                if let Err(e) = painter.update_texture(device, queue, id, &view) {
                    log::warn!("a panel texture was not updated, egui draws it: {e}");
                    painter.free_texture(id);
                    // The plugin still counts it as held: it must hear, or the texture's
                    // meshes would be skipped in silence.
                    failed
                        .lock()
                        .unwrap_or_else(PoisonError::into_inner)
                        .insert(id);
                    any = true;
                }
            }
            TextureOp::Free(id) => painter.free_texture(id),
        }
    }
    any
}

/// egui's texture id as the painter's key: managed ids even, user ids odd.
fn texture_key(id: TextureId) -> u64 {
    match id {
        TextureId::Managed(n) => n.wrapping_mul(2),
        TextureId::User(n) => n.wrapping_mul(2) | 1,
    }
}

/// The texels of an egui texture change, or `None` when its sizes do not add up.
fn owned_texels(delta: &ImageDelta) -> Option<OwnedTexels> {
    let epaint::ImageData::Color(image) = &delta.image;
    let [w, h] = image.size;
    if image.pixels.len() != w.checked_mul(h)? {
        return None;
    }
    let size = [u32::try_from(w).ok()?, u32::try_from(h).ok()?];
    let origin = match delta.pos {
        Some([x, y]) => Some([u32::try_from(x).ok()?, u32::try_from(y).ok()?]),
        None => None,
    };
    let rgba = image.pixels.iter().flat_map(|c| c.to_array()).collect();
    let options = delta.options;
    let nearest = |f| f == epaint::textures::TextureFilter::Nearest;
    let wrap = match options.wrap_mode {
        epaint::textures::TextureWrapMode::ClampToEdge => UiWrap::Clamp,
        epaint::textures::TextureWrapMode::Repeat => UiWrap::Repeat,
        epaint::textures::TextureWrapMode::MirroredRepeat => UiWrap::Mirror,
    };
    Some(OwnedTexels {
        size,
        origin,
        rgba,
        sampling: UiSampling {
            nearest_magnify: nearest(options.magnification),
            nearest_minify: nearest(options.minification),
            wrap,
        },
    })
}
