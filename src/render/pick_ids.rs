//! The GPU's pick: the scene's flat face triangles drawn again, with the same frame
//! uniform, vertex shader corner and depth test as the picture, into an id target
//! (`R32Uint`, each triangle's number plus one; 0 is the background), then read back.
//! It answers which face is front-most under a pixel; `scene::pick` answers the same from
//! the CPU's projection, and the tests compare them on many pixels. Where the picture is
//! drawn cell by cell (the solid style, shrunk or culled cells), the cells' triangles are
//! drawn as the picture draws them, each writing its cell's index plus one: the cell the
//! picture shows there, gaps between shrunk cells included. A pick of one pixel draws
//! through a one-pixel scissor, so the rasteriser does almost nothing.

use std::collections::HashMap;
use std::sync::Mutex;

use super::offscreen::OFFSCREEN_DEPTH;
use super::pipeline::{layout_of, vec4_attributes};
use super::shaders::SCENE_WGSL;
use super::{RenderError, SceneRenderer};

/// The id target's format: one u32 a pixel.
pub const ID_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::R32Uint;

/// What an id names.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum IdKind {
    /// Face triangles, numbered in upload order (see `GpuMesh::face_of_id`).
    Triangles,
    /// Cells, by index, drawn as the by-cell styles draw them.
    Cells,
}

/// The id pipelines, one for each value of the frame's flags, built when first asked for.
#[derive(Debug)]
pub struct PickIds {
    device: wgpu::Device,
    layout: wgpu::PipelineLayout,
    shader: wgpu::ShaderModule,
    pipelines: Mutex<HashMap<(u32, bool, IdKind), wgpu::RenderPipeline>>,
}

impl PickIds {
    /// The pipelines for `renderer`'s frame uniform and mesh buffers.
    #[must_use]
    pub fn new(device: &wgpu::Device, renderer: &SceneRenderer) -> Self {
        Self {
            device: device.clone(),
            layout: renderer.pipeline_layout().clone(),
            shader: device.create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some("scene.wgsl (pick ids)"),
                source: wgpu::ShaderSource::Wgsl(SCENE_WGSL.into()),
            }),
            pipelines: Mutex::new(HashMap::new()),
        }
    }

    fn pipeline(&self, flags: u32, unrolled: bool, kind: IdKind) -> wgpu::RenderPipeline {
        let mut built = self
            .pipelines
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        built
            .entry((flags, unrolled, kind))
            .or_insert_with(|| self.build(flags, unrolled, kind))
            .clone()
    }

    fn build(&self, flags: u32, unrolled: bool, kind: IdKind) -> wgpu::RenderPipeline {
        let flags = [("FLAGS", f64::from(flags))];
        let vertex_constants = [flags[0], ("STRAIGHT", 1.0)];
        let vs = match kind {
            IdKind::Triangles => "vs_face_id",
            IdKind::Cells => "vs_cell_face_id",
        };
        let attributes = vec4_attributes(super::vertex::attributes_for(vs));
        let step = if unrolled {
            wgpu::VertexStepMode::Vertex
        } else {
            wgpu::VertexStepMode::Instance
        };
        self.device
            .create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some("pick ids"),
                layout: Some(&self.layout),
                vertex: wgpu::VertexState {
                    module: &self.shader,
                    entry_point: Some(vs),
                    compilation_options: wgpu::PipelineCompilationOptions {
                        constants: &vertex_constants,
                        ..Default::default()
                    },
                    buffers: &[Some(layout_of(&attributes, step))],
                },
                primitive: wgpu::PrimitiveState::default(),
                depth_stencil: Some(wgpu::DepthStencilState {
                    format: OFFSCREEN_DEPTH,
                    depth_write_enabled: Some(true),
                    depth_compare: Some(wgpu::CompareFunction::Less),
                    stencil: wgpu::StencilState::default(),
                    bias: wgpu::DepthBiasState::default(),
                }),
                multisample: wgpu::MultisampleState::default(),
                fragment: Some(wgpu::FragmentState {
                    module: &self.shader,
                    entry_point: Some("fs_face_id"),
                    compilation_options: wgpu::PipelineCompilationOptions {
                        constants: &flags,
                        ..Default::default()
                    },
                    targets: &[Some(wgpu::ColorTargetState {
                        format: ID_FORMAT,
                        blend: None,
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            })
    }

    /// Draws the uploaded mesh's face triangles with the frame in uniform slot 0 (written
    /// by [`SceneRenderer::prepare`] for a picture of `size`) into an id target of `size`,
    /// only within `rect` (`[x, y, w, h]`, kept inside the picture), and reads that rect's
    /// ids back, row by row from the top: 0 where no face is, else the front-most triangle
    /// plus one. Waits for the GPU: for the command line and tests; the window encodes and
    /// finishes apart ([`Self::encode`], [`IdReadback::finish`]).
    pub fn read(
        &self,
        queue: &wgpu::Queue,
        renderer: &SceneRenderer,
        (flags, kind): (u32, IdKind),
        size: [u32; 2],
        rect: [u32; 4],
    ) -> Result<Vec<u32>, RenderError> {
        let mut encoder = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("pick ids"),
            });
        let readback = self.encode(&mut encoder, renderer, (flags, kind), size, rect)?;
        queue.submit([encoder.finish()]);
        let (tx, rx) = std::sync::mpsc::channel();
        readback
            .buffer
            .slice(..)
            .map_async(wgpu::MapMode::Read, move |r| {
                let _ = tx.send(r);
            });
        let failed = |e: String| RenderError::Readback(format!("the pick's ids: {e}"));
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map_err(|e| failed(e.to_string()))?;
        rx.recv()
            .map_err(|e| failed(e.to_string()))?
            .map_err(|e| failed(e.to_string()))?;
        readback.finish()
    }

    /// Encodes the id pass of [`Self::read`] and the copy of `rect` into a buffer, into
    /// `encoder`. Once the encoder is submitted, map the buffer and [`IdReadback::finish`].
    pub fn encode(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        renderer: &SceneRenderer,
        (flags, kind): (u32, IdKind),
        size: [u32; 2],
        rect: [u32; 4],
    ) -> Result<IdReadback, RenderError> {
        let [w, h] = size;
        let device = &self.device;
        let max = device.limits().max_texture_dimension_2d;
        if w == 0 || h == 0 || w > max || h > max {
            return Err(RenderError::BadSize {
                width: w,
                height: h,
                max,
            });
        }
        if u64::from(w) * u64::from(h) > super::MAX_IMAGE_PIXELS {
            return Err(RenderError::TooManyPixels {
                width: w,
                height: h,
                max: super::MAX_IMAGE_PIXELS,
            });
        }
        let (x, y) = (rect[0].min(w - 1), rect[1].min(h - 1));
        let (rw, rh) = (rect[2].clamp(1, w - x), rect[3].clamp(1, h - y));
        // One buffer holds the rect: 4096 × 4096 ids at most (64 MiB).
        if u64::from(rw) * u64::from(rh) > 4096 * 4096 {
            return Err(RenderError::TooManyPixels {
                width: rw,
                height: rh,
                max: 4096 * 4096,
            });
        }
        let texture = |format, usage, label| {
            super::texture::texture_2d(device, label, [w, h], (format, usage))
        };
        let ids = texture(
            ID_FORMAT,
            wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            "pick ids",
        );
        let depth = texture(
            OFFSCREEN_DEPTH,
            wgpu::TextureUsages::RENDER_ATTACHMENT,
            "pick depth",
        );
        let (ids_view, depth_view) = (
            ids.create_view(&wgpu::TextureViewDescriptor::default()),
            depth.create_view(&wgpu::TextureViewDescriptor::default()),
        );
        {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("pick ids"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &ids_view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &depth_view,
                    depth_ops: Some(wgpu::Operations {
                        load: wgpu::LoadOp::Clear(1.0),
                        store: wgpu::StoreOp::Discard,
                    }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_scissor_rect(x, y, rw, rh);
            self.draw(&mut pass, renderer, flags, kind);
        }
        // Only the rect is copied: a click's pick reads one texel.
        let padded = (4 * rw).div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT)
            * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("pick ids readback"),
            size: u64::from(padded) * u64::from(rh),
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        encoder.copy_texture_to_buffer(
            wgpu::TexelCopyTextureInfo {
                texture: &ids,
                mip_level: 0,
                origin: wgpu::Origin3d { x, y, z: 0 },
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::TexelCopyBufferInfo {
                buffer: &buffer,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(padded),
                    rows_per_image: Some(rh),
                },
            },
            wgpu::Extent3d {
                width: rw,
                height: rh,
                depth_or_array_layers: 1,
            },
        );
        Ok(IdReadback {
            buffer,
            padded,
            width: rw,
        })
    }

    fn draw(
        &self,
        pass: &mut wgpu::RenderPass<'_>,
        renderer: &SceneRenderer,
        flags: u32,
        kind: IdKind,
    ) {
        let Some(mesh) = renderer.mesh() else { return };
        renderer.bind_frame(pass);
        let (count, unrolled, instanced) = match kind {
            IdKind::Triangles => (
                mesh.triangle_count,
                mesh.unrolled.triangles.as_ref(),
                &mesh.triangles,
            ),
            IdKind::Cells => (
                mesh.cell_triangle_count,
                mesh.unrolled.cell_triangles.as_ref(),
                &mesh.cell_triangles,
            ),
        };
        if count == 0 {
            return;
        }
        if let Some(triangles) = unrolled {
            pass.set_pipeline(&self.pipeline(flags, true, kind));
            pass.set_vertex_buffer(0, triangles.slice(..));
            pass.draw(0..3 * count, 0..1);
        } else {
            pass.set_pipeline(&self.pipeline(flags, false, kind));
            pass.set_vertex_buffer(0, instanced.slice(..));
            pass.draw(0..3, 0..count);
        }
    }
}

/// The ids of one pick on their way back: a buffer of `width`-id rows, `padded` bytes each.
#[derive(Debug)]
pub struct IdReadback {
    /// Map it for reading once the copy was submitted.
    pub buffer: wgpu::Buffer,
    padded: u32,
    width: u32,
}

impl IdReadback {
    /// The ids, once the buffer is mapped; unmaps it.
    pub fn finish(&self) -> Result<Vec<u32>, RenderError> {
        let slice = self.buffer.slice(..);
        let mapped = slice
            .get_mapped_range()
            .map_err(|e| RenderError::Readback(format!("the pick's ids: {e}")))?;
        let out = mapped
            .chunks(self.padded as usize)
            .flat_map(|row| row[..4 * self.width as usize].chunks_exact(4))
            .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
            .collect();
        drop(mapped);
        self.buffer.unmap();
        Ok(out)
    }
}
