//! The retina pass: the 4D eye's retina cut into layers facing the 3D camera, each layer
//! the cells' tetrahedra sliced by that layer's hyperplane in the vertex shader
//! (`vs_retina`), with a 4D depth test so each texel holds the colour and id of the cell
//! nearest the 4D eye; the layers are then composited back to front over the picture
//! (`retina_composite.wgsl`). The CPU uploads only the uniform per frame: a layer's plane
//! comes from its index, which is the draw's vertex range (vertices 6i..6i+6).

use std::collections::HashMap;
use std::sync::Mutex;

use super::offscreen::{OFFSCREEN_DEPTH, OFFSCREEN_FORMAT};
use super::pipeline::{layout_of, vec4_attributes};
use super::retina_targets::RetinaTargets;
use super::scene_renderer::SceneRenderer;
use super::uniform::FrameUniform;
use super::{RETINA_WGSL, RenderError, SCENE_WGSL};

use super::retina_targets::CELL_FORMAT;

/// The retina's pipelines.
pub struct Retina {
    device: wgpu::Device,
    layout: wgpu::PipelineLayout,
    shader: wgpu::ShaderModule,
    /// `vs_retina` for each value of the frame's flags (its shader constant).
    draws: Mutex<HashMap<u32, wgpu::RenderPipeline>>,
    composite_shader: wgpu::ShaderModule,
    composite_layout: wgpu::PipelineLayout,
    /// The compositing for each picture format (GL's shown pictures are sRGB textures).
    composites: Mutex<HashMap<(wgpu::TextureFormat, bool), wgpu::RenderPipeline>>,
    textures_layout: wgpu::BindGroupLayout,
    /// The compute binning, where the device has it.
    bins: Mutex<Option<super::retina_bins::RetinaBins>>,
}

impl std::fmt::Debug for Retina {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Retina")
    }
}

impl Retina {
    /// The pipelines, for `renderer`'s frame uniform and mesh buffers.
    #[must_use]
    pub fn new(device: &wgpu::Device, renderer: &SceneRenderer) -> Self {
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("scene.wgsl (retina)"),
            source: wgpu::ShaderSource::Wgsl(SCENE_WGSL.into()),
        });
        let composite_shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("retina_composite.wgsl"),
            source: wgpu::ShaderSource::Wgsl(RETINA_WGSL.into()),
        });
        let texture_entry = |binding, sample_type| wgpu::BindGroupLayoutEntry {
            binding,
            visibility: wgpu::ShaderStages::FRAGMENT,
            ty: wgpu::BindingType::Texture {
                sample_type,
                view_dimension: wgpu::TextureViewDimension::D2,
                multisampled: false,
            },
            count: None,
        };
        let textures_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("retina layer"),
            entries: &[
                texture_entry(0, wgpu::TextureSampleType::Float { filterable: false }),
                texture_entry(1, wgpu::TextureSampleType::Uint),
            ],
        });
        let composite_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("retina composite"),
            bind_group_layouts: &[Some(renderer.frame_layout()), Some(&textures_layout)],
            immediate_size: 0,
        });
        Self {
            device: device.clone(),
            layout: renderer.pipeline_layout().clone(),
            shader,
            draws: Mutex::new(HashMap::new()),
            composite_shader,
            composite_layout,
            composites: Mutex::new(HashMap::new()),
            textures_layout,
            bins: Mutex::new(super::retina_bins::RetinaBins::new(device, renderer)),
        }
    }

    fn draw_pipeline(&self, flags: u32) -> wgpu::RenderPipeline {
        let mut draws = self
            .draws
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        draws
            .entry(flags)
            .or_insert_with(|| self.build_draw(flags))
            .clone()
    }

    fn composite_pipeline(
        &self,
        format: wgpu::TextureFormat,
        boundaries: bool,
    ) -> wgpu::RenderPipeline {
        let mut composites = self
            .composites
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        let constants = [("BOUNDARIES", f64::from(u8::from(boundaries)))];
        composites
            .entry((format, boundaries))
            .or_insert_with(|| {
                self.device
                    .create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                        label: Some("retina composite"),
                        layout: Some(&self.composite_layout),
                        vertex: wgpu::VertexState {
                            module: &self.composite_shader,
                            entry_point: Some("vs_composite"),
                            compilation_options: Default::default(),
                            buffers: &[],
                        },
                        primitive: wgpu::PrimitiveState::default(),
                        depth_stencil: None,
                        multisample: wgpu::MultisampleState::default(),
                        fragment: Some(wgpu::FragmentState {
                            module: &self.composite_shader,
                            entry_point: Some("fs_composite"),
                            compilation_options: wgpu::PipelineCompilationOptions {
                                constants: &constants,
                                ..Default::default()
                            },
                            targets: &[Some(wgpu::ColorTargetState {
                                format,
                                blend: Some(wgpu::BlendState::ALPHA_BLENDING),
                                write_mask: wgpu::ColorWrites::ALL,
                            })],
                        }),
                        multiview_mask: None,
                        cache: None,
                    })
            })
            .clone()
    }

    fn build_draw(&self, flags: u32) -> wgpu::RenderPipeline {
        layer_pipeline(&self.device, &self.layout, &self.shader, "vs_retina", flags)
    }
}

/// A layer's pipeline: entry `vs` (`vs_retina` reads the cell triangles as instances,
/// `vs_retina_binned` from storage) and `fs_retina`, with the 4D depth test.
fn layer_pipeline(
    device: &wgpu::Device,
    layout: &wgpu::PipelineLayout,
    shader: &wgpu::ShaderModule,
    vs: &str,
    flags: u32,
) -> wgpu::RenderPipeline {
    let constants = [("FLAGS", f64::from(flags))];
    let attributes = vec4_attributes(super::vertex::attributes_for("vs_retina"));
    let instanced = [Some(layout_of(&attributes, wgpu::VertexStepMode::Instance))];
    let buffers: &[Option<wgpu::VertexBufferLayout<'_>>] =
        if vs == "vs_retina" { &instanced } else { &[] };
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("retina layer"),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module: shader,
            entry_point: Some(vs),
            compilation_options: wgpu::PipelineCompilationOptions {
                constants: &constants,
                ..Default::default()
            },
            buffers,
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
            module: shader,
            entry_point: Some("fs_retina"),
            compilation_options: wgpu::PipelineCompilationOptions {
                constants: &constants,
                ..Default::default()
            },
            targets: &[
                Some(wgpu::ColorTargetState {
                    format: OFFSCREEN_FORMAT,
                    blend: None,
                    write_mask: wgpu::ColorWrites::ALL,
                }),
                Some(wgpu::ColorTargetState {
                    format: CELL_FORMAT,
                    blend: None,
                    write_mask: wgpu::ColorWrites::ALL,
                }),
            ],
        }),
        multiview_mask: None,
        cache: None,
    })
}

impl Retina {
    /// The same pipelines drawing every layer from all tetrahedra, as on a device without
    /// compute binning (for tests of that path).
    #[must_use]
    pub fn unbinned(self) -> Self {
        *self
            .bins
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner) = None;
        self
    }

    /// Prepares the binning for this frame (the uniform written): true when the layers
    /// will be drawn from their own lists.
    pub fn encode_binning(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        renderer: &SceneRenderer,
        layers: u32,
        slot: usize,
    ) -> bool {
        let mut bins = self
            .bins
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        let Some(b) = bins.as_mut() else {
            return false;
        };
        if !b.prepare(renderer, layers) {
            return false;
        }
        b.encode_binning(encoder, layers, slot);
        true
    }

    /// One layer's targets of `size` pixels.
    pub fn targets(&self, size: [u32; 2]) -> Result<RetinaTargets, RenderError> {
        RetinaTargets::new(&self.device, &self.textures_layout, size)
    }

    /// Encodes layer `layer` into `targets` (cleared first), with the frame `renderer`
    /// last prepared (its flags `flags`).
    #[allow(clippy::too_many_arguments)] // One layer's pass: each is part of it.
    pub fn encode_layer(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        renderer: &SceneRenderer,
        targets: &RetinaTargets,
        layer: u32,
        flags: u32,
        binned: bool,
        slot: usize,
    ) {
        let color = targets.color.create_view(&Default::default());
        let cell = targets.cell.create_view(&Default::default());
        let depth = targets.depth.create_view(&Default::default());
        // Only ids and depth are cleared: the composite reads a colour only where this
        // layer wrote an id, so the colour's old texels never show (and a clear of it
        // would cost a whole picture's writes per layer on a software rasteriser).
        let attach = |view, load| {
            Some(wgpu::RenderPassColorAttachment {
                view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load,
                    store: wgpu::StoreOp::Store,
                },
            })
        };
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("retina layer"),
            color_attachments: &[
                attach(&color, wgpu::LoadOp::Load),
                attach(&cell, wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT)),
            ],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &depth,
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
        let Some(mesh) = renderer.mesh() else {
            return;
        };
        if mesh.cell_triangle_count == 0 {
            return;
        }
        if binned {
            let bins = self
                .bins
                .lock()
                .unwrap_or_else(std::sync::PoisonError::into_inner);
            if let Some(b) = bins.as_ref() {
                pass.set_pipeline(&b.draw_pipeline(flags, |layout, shader, vs, flags| {
                    layer_pipeline(&self.device, layout, shader, vs, flags)
                }));
                renderer.bind_frame_at(&mut pass, slot);
                b.draw_layer(&mut pass, layer);
            }
            return;
        }
        pass.set_pipeline(&self.draw_pipeline(flags));
        renderer.bind_frame_at(&mut pass, slot);
        pass.set_vertex_buffer(0, mesh.cell_triangles.slice(..));
        let first = layer * 6;
        pass.draw(first..first + 6, 0..mesh.cell_triangle_count);
    }

    /// Composites the layer in `targets` over `into` (kept, not cleared), a view of a
    /// texture of `format`.
    #[allow(clippy::too_many_arguments)] // One layer's compositing: each is part of it.
    pub fn encode_composite(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        renderer: &SceneRenderer,
        targets: &RetinaTargets,
        into: &wgpu::TextureView,
        format: wgpu::TextureFormat,
        frame: &FrameUniform,
        layer: u32,
        slot: usize,
    ) {
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("retina composite"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: into,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Load,
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: None,
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_pipeline(&self.composite_pipeline(format, frame.retina_mode == 1));
        let layering = crate::scene::retina::Layering {
            axis: glam::Vec3::from_slice(&frame.retina_axis[..3]),
            start: frame.retina_start,
            step: frame.retina_step,
            count: frame.retina_layers,
        };
        let clip = glam::Mat4::from_cols_array_2d(&frame.clip_from_view3);
        if let Some([x, y, w, h]) = layering.screen_rect(layer, &clip, targets.size()) {
            pass.set_scissor_rect(x, y, w, h);
        } else {
            return;
        }
        renderer.bind_frame_at(&mut pass, slot);
        pass.set_bind_group(1, &targets.bind, &[]);
        pass.draw(0..3, 0..1);
    }

    /// Encodes the whole retina over `into` (cleared to `background` first): every layer,
    /// back to front, sliced and composited.
    #[allow(clippy::too_many_arguments)] // One pass sequence: each is part of it.
    pub fn encode_picture(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        renderer: &SceneRenderer,
        targets: &RetinaTargets,
        frame: &FrameUniform,
        into: &wgpu::Texture,
        background: [f32; 3],
        slot: usize,
    ) {
        let (layers, flags) = (frame.retina_layers, frame.flags);
        let format = into.format();
        let into = &into.create_view(&Default::default());
        let [r, g, b] = background.map(f64::from);
        drop(encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("retina background"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: into,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a: 1.0 }),
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: None,
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        }));
        let binned = self.encode_binning(encoder, renderer, layers, slot);
        // The axis points away from the camera: the last layer is the farthest.
        for layer in (0..layers).rev() {
            self.encode_layer(encoder, renderer, targets, layer, flags, binned, slot);
            self.encode_composite(encoder, renderer, targets, into, format, frame, layer, slot);
        }
    }
}
