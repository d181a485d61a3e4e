//! The panels' kept layer: what the [`super::UiPainter`] draws before the 3D view, kept in
//! a texture of the target's size between frames and drawn again only where it changed
//! ([`super::ui_damage`]). The frame then copies the texture, texel for texel, instead of
//! drawing the layer's triangles.
//!
//! Why: on a software rasteriser the panels' triangles (about 9 500) cost half the
//! window's frame, though a drag changes only a few numbers in them (BENCHMARKS.md).

use std::sync::PoisonError;

use super::ui_damage::{self, DrawnTriangle, PxRect};
use super::{UiDraw, UiPainter, UiVertex};

/// One frame's layer, as the painter is asked to keep it.
#[derive(Clone, Copy, Debug)]
pub struct UiLayerFrame<'a> {
    /// The layer's draws, into the last upload's `indices`.
    pub draws: &'a [UiDraw],
    /// The last upload's vertices and indices, as uploaded.
    pub vertices: &'a [UiVertex],
    /// See `vertices`.
    pub indices: &'a [u32],
    /// The target's size in pixels.
    pub size_px: [u32; 2],
    /// Pixels a point.
    pub pixels_per_point: f32,
    /// What the target is cleared to before the layer: egui's clear colour.
    pub clear: [f32; 4],
}

/// What the texture holds.
struct Held {
    triangles: Vec<DrawnTriangle>,
    pixels_per_point: f32,
    clear: [f32; 4],
}

struct LayerTarget {
    view: wgpu::TextureView,
    group: wgpu::BindGroup,
    size: [u32; 2],
}

/// The part of the layer to draw again this frame.
pub(super) struct Repaint {
    /// Everything: the pass clears the texture instead of filling the rect.
    pub(super) whole: bool,
    pub(super) rect: PxRect,
    /// Indices (base vertex added) into the upload's vertices, and their draws.
    pub(super) indices: Vec<u32>,
    pub(super) draws: Vec<UiDraw>,
}

/// The kept texture, what it holds and whether this frame's layer is in it.
///
/// egui-wgpu runs the callbacks' `prepare` before it has the frame's surface texture, and
/// drops the frame's encoder, passes and all, when it gets none (a window being resized):
/// what a refresh drew is `drawing` until the frame's pass copies the layer, and only
/// then what the texture `held`s; a refresh that finds a drawing never shown draws it all.
#[derive(Default)]
pub(super) struct KeptLayer {
    target: Option<LayerTarget>,
    held: std::sync::Mutex<Option<Held>>,
    drawing: std::sync::Mutex<Option<Held>>,
    /// The repaint's indices, grown as needed and kept.
    pub(super) indices: Option<wgpu::Buffer>,
    /// This frame's layer is in the texture: paint copies it.
    ready: bool,
    /// This frame's rects (`[x, y, width, height]` in pixels) that a later draw covers
    /// with opaque pixels: the layer is not copied there.
    pub(super) covered: Vec<[u32; 4]>,
    /// What the last refresh drew again.
    pub(super) last_repaint: Option<[u32; 4]>,
}

impl KeptLayer {
    /// Forgets this frame's layer and what covers it (a new upload).
    pub(super) fn not_ready(&mut self) {
        self.ready = false;
        self.covered.clear();
    }

    /// Forgets what the texture holds: the next refresh draws it all.
    pub(super) fn forget(&mut self) {
        *self.held.get_mut().unwrap_or_else(PoisonError::into_inner) = None;
    }

    /// The frame's pass shows this frame's layer: what was drawn is what is held.
    pub(super) fn shown(&self) {
        let drawn = self
            .drawing
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .take();
        if let Some(drawn) = drawn {
            *self.held.lock().unwrap_or_else(PoisonError::into_inner) = Some(drawn);
        }
    }

    /// Works out what to draw again for `frame`, making the texture when there is none of
    /// its size. `Ok(None)`: nothing changed. `Err(())`: the layer cannot be kept (a size
    /// the device refuses, or indices past the vertices): draw it as it comes.
    pub(super) fn plan(
        &mut self,
        device: &wgpu::Device,
        (layout, sampler, format): (&wgpu::BindGroupLayout, &wgpu::Sampler, wgpu::TextureFormat),
        frame: &UiLayerFrame<'_>,
    ) -> Result<(Option<Repaint>, Vec<DrawnTriangle>), ()> {
        // A frame drew into the texture and no pass of it showed the layer: egui-wgpu
        // dropped its passes, or ran them without the copy. What the texture holds is
        // then not known.
        let unshown = self
            .drawing
            .get_mut()
            .unwrap_or_else(PoisonError::into_inner);
        if unshown.take().is_some() {
            self.forget();
        }
        let size = frame.size_px;
        let max = device.limits().max_texture_dimension_2d;
        let whole_rect = PxRect::whole(size).filter(|_| size[0] <= max && size[1] <= max);
        let (Some(whole_rect), Some(triangles)) = (
            whole_rect,
            ui_damage::triangles(frame.draws, frame.vertices, frame.indices),
        ) else {
            self.forget();
            return Err(());
        };
        if self.target.as_ref().is_none_or(|t| t.size != size) {
            self.target = Some(new_target(device, (layout, sampler, format), size));
            self.forget();
        }
        let same_setting =
            |h: &&Held| h.pixels_per_point == frame.pixels_per_point && h.clear == frame.clear;
        let held = self.held.get_mut().unwrap_or_else(PoisonError::into_inner);
        let held = held.as_ref().filter(same_setting);
        let (whole, rect) = match held {
            None => (true, Some(whole_rect)),
            Some(h) => (
                false,
                ui_damage::changed(&h.triangles, &triangles, frame.pixels_per_point, size),
            ),
        };
        let repaint = rect.map(|rect| {
            let scale = (frame.pixels_per_point, size);
            let (indices, draws) =
                ui_damage::draws_within(frame.draws, &triangles, frame.indices, rect, scale);
            Repaint {
                whole,
                rect,
                indices,
                draws,
            }
        });
        Ok((repaint, triangles))
    }

    /// Records that this frame's passes draw `triangles` into the texture, at `frame`'s
    /// scale and clear colour: this frame's layer is ready, and held once shown.
    pub(super) fn hold(&mut self, triangles: Vec<DrawnTriangle>, frame: &UiLayerFrame<'_>) {
        *self
            .drawing
            .get_mut()
            .unwrap_or_else(PoisonError::into_inner) = Some(Held {
            triangles,
            pixels_per_point: frame.pixels_per_point,
            clear: frame.clear,
        });
        self.ready = true;
    }

    /// A pass drawing into the texture: cleared to `clear` when `whole`, else kept.
    pub(super) fn begin<'e>(
        &self,
        encoder: &'e mut wgpu::CommandEncoder,
        whole: bool,
        clear: [f32; 4],
    ) -> Option<wgpu::RenderPass<'e>> {
        let target = self.target.as_ref()?;
        let [r, g, b, a] = clear.map(f64::from);
        let load = if whole {
            wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a })
        } else {
            wgpu::LoadOp::Load
        };
        Some(encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("ui layer"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &target.view,
                resolve_target: None,
                depth_slice: None,
                ops: wgpu::Operations {
                    load,
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: None,
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        }))
    }

    /// The texture's bind group when this frame's layer is in it and the target is
    /// `size` pixels.
    pub(super) fn ready_group(&self, size: [u32; 2]) -> Option<&wgpu::BindGroup> {
        let target = self.target.as_ref().filter(|t| t.size == size)?;
        self.ready.then_some(&target.group)
    }
}

impl UiPainter {
    /// Keeps `frame`'s layer in the kept texture, drawing again only what changed since
    /// the texture was last drawn (encoded into `encoder`, before the frame's pass), so
    /// that [`Self::paint_layer`] can copy it. Call it after [`Self::upload`], with that
    /// upload's lists. Returns false when the layer cannot be kept (a size the device
    /// refuses, indices past the vertices, no upload): paint its draws then.
    pub fn refresh_layer(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        frame: &UiLayerFrame<'_>,
    ) -> bool {
        if self.vertices.is_none() || !self.uploaded {
            return false;
        }
        let Ok((repaint, triangles)) = self.layer.plan(
            device,
            (&self.texture_layout, &self.layer_sampler, self.format),
            frame,
        ) else {
            return false;
        };
        self.layer.last_repaint = repaint.as_ref().map(|r| r.rect.scissor());
        if let Some(repaint) = repaint {
            self.uniform_value.fill = frame.clear;
            queue.write_buffer(&self.uniform, 0, bytemuck::bytes_of(&self.uniform_value));
            let bytes: &[u8] = bytemuck::cast_slice(&repaint.indices);
            let usage = wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::INDEX;
            super::ui_painter::write_growing(device, queue, &mut self.layer.indices, bytes, usage);
            let (Some(indices), Some(mut pass)) = (
                &self.layer.indices,
                self.layer.begin(encoder, repaint.whole, frame.clear),
            ) else {
                return false;
            };
            let [w, h] = frame.size_px;
            pass.set_viewport(0.0, 0.0, w as f32, h as f32, 0.0, 1.0);
            if !repaint.whole {
                let [x, y, rw, rh] = repaint.rect.scissor();
                pass.set_scissor_rect(x, y, rw, rh);
                pass.set_pipeline(&self.fill_pipeline);
                pass.set_bind_group(0, &self.uniform_group, &[]);
                pass.draw(0..3, 0..1);
            }
            self.draw_list(&mut pass, &repaint.draws, frame.size_px, indices);
        }
        self.layer.hold(triangles, frame);
        true
    }

    /// Says that a draw later in this frame (after the next [`Self::upload`]) replaces
    /// every pixel of `rect` (`[x, y, width, height]`) with opaque ones, as the 3D view's
    /// blit does: the kept layer is not copied there. A pixel of margin is kept.
    pub fn will_cover(&mut self, rect: [u32; 4]) {
        // A frame has two panes at most; frames without panels upload nothing, so this
        // is bounded rather than left to grow until the next upload.
        if self.layer.covered.len() < 8 {
            self.layer.covered.push(rect);
        }
    }

    /// Copies this frame's kept layer into a pass over a `target` of that many pixels,
    /// but for what [`Self::will_cover`] named; false (nothing drawn) when
    /// [`Self::refresh_layer`] did not keep it at that size.
    pub fn paint_layer(&self, pass: &mut wgpu::RenderPass<'_>, target: [u32; 2]) -> bool {
        let (Some(group), Some(whole)) = (
            self.layer.ready_group(target),
            ui_damage::PxRect::whole(target),
        ) else {
            return false;
        };
        let [w, h] = target;
        let holes: Vec<_> = self
            .layer
            .covered
            .iter()
            .filter_map(|r| ui_damage::shrunk(*r, 1))
            .collect();
        pass.set_viewport(0.0, 0.0, w as f32, h as f32, 0.0, 1.0);
        pass.set_pipeline(&self.copy_pipeline);
        pass.set_bind_group(0, &self.uniform_group, &[]);
        pass.set_bind_group(1, group, &[]);
        for piece in ui_damage::without(whole, &holes) {
            let [x, y, pw, ph] = piece.scissor();
            pass.set_scissor_rect(x, y, pw, ph);
            pass.draw(0..3, 0..1);
        }
        pass.set_scissor_rect(0, 0, w, h);
        self.layer.shown();
        true
    }

    /// Forgets what the kept layer holds, so that the next [`Self::refresh_layer`] draws
    /// it all: a texture it may show changed.
    pub fn forget_layer(&mut self) {
        self.layer.forget();
    }

    /// The rect (`[x, y, width, height]`) the last [`Self::refresh_layer`] drew again,
    /// or `None` when it drew nothing (the layer had not changed).
    #[must_use]
    pub fn last_layer_repaint(&self) -> Option<[u32; 4]> {
        self.layer.last_repaint
    }
}

fn new_target(
    device: &wgpu::Device,
    (layout, sampler, format): (&wgpu::BindGroupLayout, &wgpu::Sampler, wgpu::TextureFormat),
    [width, height]: [u32; 2],
) -> LayerTarget {
    // The target's own format, so blending in it gives the target's bytes.
    let usage = wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING;
    let texture = super::texture::texture_2d(device, "ui layer", [width, height], (format, usage));
    let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
    let group = super::texture_binding::bind(device, layout, &view, sampler, "ui layer");
    LayerTarget {
        view,
        group,
        size: [width, height],
    }
}
