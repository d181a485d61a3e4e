//! The retina's binning, where the device has compute shaders and storage in the vertex
//! stage: once per frame a compute pass turns every cell tetrahedron into world4 and lists
//! it under each layer its image crosses, with each layer's indirect draw; the layers then
//! draw only their own tetrahedra. Without it every layer runs the vertex shader for every
//! tetrahedron, which on a software rasteriser is most of the retina's time.

use super::RETINA_BINS_WGSL;
use super::scene_renderer::SceneRenderer;

/// Bytes one layer's indirect draw takes (four u32).
const DRAW_ARGS: u64 = 16;

/// Whether `device` can bin: storage buffers in the vertex and compute stages.
#[must_use]
pub fn supported(device: &wgpu::Device) -> bool {
    let l = device.limits();
    l.max_storage_buffers_per_shader_stage >= 4 && l.max_compute_invocations_per_workgroup >= 64
}

/// The pipelines, and the buffers for one mesh and layer count.
pub struct RetinaBins {
    device: wgpu::Device,
    shader: wgpu::ShaderModule,
    draw_layout: wgpu::PipelineLayout,
    bin: wgpu::ComputePipeline,
    reset: wgpu::ComputePipeline,
    compute_group: wgpu::BindGroupLayout,
    draw_group: wgpu::BindGroupLayout,
    /// The frame uniform as the compute pass sees it (the scene's group is for drawing).
    compute_frame: wgpu::BindGroup,
    draws: std::sync::Mutex<std::collections::HashMap<u32, wgpu::RenderPipeline>>,
    buffers: Option<Buffers>,
}

struct Buffers {
    key: (u64, u32),
    triangles: u32,
    draws: wgpu::Buffer,
    compute: wgpu::BindGroup,
    draw: wgpu::BindGroup,
}

fn entry(binding: u32, buffer: &wgpu::Buffer) -> wgpu::BindGroupEntry<'_> {
    wgpu::BindGroupEntry {
        binding,
        resource: buffer.as_entire_binding(),
    }
}

fn storage(
    binding: u32,
    read_only: bool,
    visibility: wgpu::ShaderStages,
) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Storage { read_only },
            has_dynamic_offset: false,
            min_binding_size: None,
        },
        count: None,
    }
}

impl RetinaBins {
    /// The pipelines, or `None` where the device refuses them.
    #[must_use]
    pub fn new(device: &wgpu::Device, renderer: &SceneRenderer) -> Option<Self> {
        if !supported(device) {
            return None;
        }
        let built = super::guard::guarded(device, "retina binning", || {
            let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some("retina_bins.wgsl"),
                source: wgpu::ShaderSource::Wgsl(RETINA_BINS_WGSL.into()),
            });
            let c = wgpu::ShaderStages::COMPUTE;
            let compute_group = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some("retina bins (compute)"),
                entries: &[
                    storage(0, true, c),
                    storage(1, false, c),
                    storage(2, false, c),
                    storage(3, false, c),
                ],
            });
            let v = wgpu::ShaderStages::VERTEX;
            let draw_group = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some("retina bins (draw)"),
                entries: &[
                    storage(4, true, v),
                    storage(5, true, v),
                    storage(6, true, v),
                ],
            });
            let frame_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some("frame (compute)"),
                entries: &[wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: c,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: true,
                        min_binding_size: std::num::NonZeroU64::new(
                            super::FRAME_UNIFORM_SIZE as u64,
                        ),
                    },
                    count: None,
                }],
            });
            let compute_frame = device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("frame (compute)"),
                layout: &frame_layout,
                entries: &[wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                        buffer: renderer.frame_buffer(),
                        offset: 0,
                        size: std::num::NonZeroU64::new(super::FRAME_UNIFORM_SIZE as u64),
                    }),
                }],
            });
            let layout = |frame: &wgpu::BindGroupLayout, group: &wgpu::BindGroupLayout| {
                device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                    label: Some("retina bins"),
                    bind_group_layouts: &[Some(frame), Some(group)],
                    immediate_size: 0,
                })
            };
            let compute_layout = layout(&frame_layout, &compute_group);
            let compute = |entry| {
                device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                    label: Some(entry),
                    layout: Some(&compute_layout),
                    module: &shader,
                    entry_point: Some(entry),
                    compilation_options: Default::default(),
                    cache: None,
                })
            };
            let bin = compute("cs_retina_bin");
            let reset = compute("cs_retina_reset");
            Self {
                device: device.clone(),
                draw_layout: layout(renderer.frame_layout(), &draw_group),
                compute_frame,
                shader,
                bin,
                reset,
                compute_group,
                draw_group,
                draws: std::sync::Mutex::new(std::collections::HashMap::new()),
                buffers: None,
            }
        });
        built.ok()
    }

    /// The layer draw for the frame's `flags`.
    pub fn draw_pipeline(
        &self,
        flags: u32,
        build: impl FnOnce(
            &wgpu::PipelineLayout,
            &wgpu::ShaderModule,
            &str,
            u32,
        ) -> wgpu::RenderPipeline,
    ) -> wgpu::RenderPipeline {
        let mut draws = self
            .draws
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        draws
            .entry(flags)
            .or_insert_with(|| build(&self.draw_layout, &self.shader, "vs_retina_binned", flags))
            .clone()
    }

    /// Makes the buffers for `renderer`'s mesh and `layers` layers, unless made; false when
    /// they do not fit the device (the caller then draws unbinned).
    pub fn prepare(&mut self, renderer: &SceneRenderer, layers: u32) -> bool {
        let Some(mesh) = renderer.mesh() else {
            return false;
        };
        let key = (mesh.key, layers);
        if self.buffers.as_ref().is_some_and(|b| b.key == key) {
            return true;
        }
        self.buffers = None;
        let t = u64::from(mesh.cell_triangle_count.max(1));
        let lists = t * u64::from(layers) * 4;
        let corners = t * 4 * 16;
        let limits = self.device.limits();
        let most = limits
            .max_storage_buffer_binding_size
            .min(limits.max_buffer_size);
        if lists > most || corners > most || mesh.cell_triangle_count == 0 {
            return false;
        }
        let device = &self.device;
        let made = super::guard::guarded(device, "retina bins", || {
            let buffer = |label, size, usage| {
                device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some(label),
                    size,
                    usage,
                    mapped_at_creation: false,
                })
            };
            let st = wgpu::BufferUsages::STORAGE;
            let corners = buffer("retina corners", corners, st);
            let lists = buffer("retina lists", lists, st);
            let draws = buffer(
                "retina draws",
                u64::from(layers) * DRAW_ARGS,
                st | wgpu::BufferUsages::INDIRECT,
            );

            let compute = device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("retina bins (compute)"),
                layout: &self.compute_group,
                entries: &[
                    entry(0, &mesh.cell_triangles),
                    entry(1, &corners),
                    entry(2, &lists),
                    entry(3, &draws),
                ],
            });
            let draw = device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("retina bins (draw)"),
                layout: &self.draw_group,
                entries: &[
                    entry(4, &mesh.cell_triangles),
                    entry(5, &corners),
                    entry(6, &lists),
                ],
            });
            Buffers {
                key,
                triangles: mesh.cell_triangle_count,
                draws,
                compute,
                draw,
            }
        });
        self.buffers = made.ok();
        self.buffers.is_some()
    }

    /// Encodes this frame's binning (after the frame uniform was written).
    pub fn encode_binning(&self, encoder: &mut wgpu::CommandEncoder, layers: u32, slot: usize) {
        let Some(b) = &self.buffers else {
            return;
        };
        let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some("retina binning"),
            timestamp_writes: None,
        });
        pass.set_bind_group(0, &self.compute_frame, &[super::slot_offset(slot)]);
        pass.set_bind_group(1, &b.compute, &[]);
        pass.set_pipeline(&self.reset);
        pass.dispatch_workgroups(layers.div_ceil(64), 1, 1);
        pass.set_pipeline(&self.bin);
        pass.dispatch_workgroups(b.triangles.div_ceil(64), 1, 1);
    }

    /// Draws layer `layer`'s own tetrahedra in `pass` (its pipeline set).
    pub fn draw_layer(&self, pass: &mut wgpu::RenderPass<'_>, layer: u32) {
        if let Some(b) = &self.buffers {
            pass.set_bind_group(1, &b.draw, &[]);
            pass.draw_indirect(&b.draws, u64::from(layer) * DRAW_ARGS);
        }
    }
}
