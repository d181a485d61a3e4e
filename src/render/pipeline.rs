//! Building the render pipelines: every pipeline draws instanced or listed vec4 vertex data
//! into one colour target with a blend, sharing the frame's bind group layout, and is
//! compiled for one value of the frame's flags, on first use or at once.

use std::sync::{Arc, OnceLock};

/// Bytes in one vec4 of f32.
pub const VEC4: u64 = 16;

/// `n` vec4 attributes at locations 0..n, packed.
#[must_use]
pub fn vec4_attributes(n: u32) -> Vec<wgpu::VertexAttribute> {
    (0..n)
        .map(|i| wgpu::VertexAttribute {
            format: wgpu::VertexFormat::Float32x4,
            offset: u64::from(i) * VEC4,
            shader_location: i,
        })
        .collect()
}

/// A vertex buffer of the packed `attributes`, stepped per vertex or per instance.
#[must_use]
pub fn layout_of(
    attributes: &[wgpu::VertexAttribute],
    step_mode: wgpu::VertexStepMode,
) -> wgpu::VertexBufferLayout<'_> {
    wgpu::VertexBufferLayout {
        array_stride: attributes.len() as u64 * VEC4,
        step_mode,
        attributes,
    }
}

/// What every pipeline of one renderer shares.
pub struct PipelineContext<'a> {
    /// The device.
    pub device: &'a wgpu::Device,
    /// The frame's pipeline layout.
    pub layout: &'a wgpu::PipelineLayout,
    /// The shader module.
    pub shader: &'a wgpu::ShaderModule,
    /// The colour target's format.
    pub format: wgpu::TextureFormat,
    /// The colour target's sample count.
    pub sample_count: u32,
    /// The pass's depth attachment format, if it has one (offscreen, and the window;
    /// not egui_kittest's pass).
    pub depth: Option<wgpu::TextureFormat>,
    /// The frame's flags the pipelines are for: the shaders' `FLAGS` constant.
    pub flags: u32,
}

/// How a pipeline uses the depth buffer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DepthUse {
    /// Not at all: drawn in order, as the translucent and line layers are.
    Ignore,
    /// Tested (nearer or equal passes), not written: lines over solid faces.
    Test,
    /// Tested and written: opaque solid faces, pushed back a little so lines on them win.
    TestWrite,
}

/// One pipeline's own choices.
pub struct PipelineSpec<'a> {
    /// Its label.
    pub label: &'a str,
    /// Vertex entry point.
    pub vs: &'a str,
    /// Fragment entry point.
    pub fs: &'a str,
    /// Its vertex buffer.
    pub buffer: wgpu::VertexBufferLayout<'a>,
    /// Its primitive topology.
    pub topology: wgpu::PrimitiveTopology,
    /// Its blend.
    pub blend: wgpu::BlendState,
    /// Its use of the depth buffer.
    pub depth: DepthUse,
    /// Whether it draws only straight edges and flat faces: the shader's `STRAIGHT`, which
    /// compiles the arc and grid code out of its vertex stage.
    pub straight: bool,
}

impl PipelineContext<'_> {
    /// Builds the pipeline `spec` describes.
    #[must_use]
    pub fn build(&self, spec: PipelineSpec<'_>) -> wgpu::RenderPipeline {
        let flags = ("FLAGS", f64::from(self.flags));
        let vertex_constants = [flags, ("STRAIGHT", 1.0)];
        let vertex_constants = &vertex_constants[..if spec.straight { 2 } else { 1 }];
        self.device
            .create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(spec.label),
                layout: Some(self.layout),
                vertex: wgpu::VertexState {
                    module: self.shader,
                    entry_point: Some(spec.vs),
                    compilation_options: wgpu::PipelineCompilationOptions {
                        constants: vertex_constants,
                        ..Default::default()
                    },
                    buffers: &[Some(spec.buffer)],
                },
                primitive: wgpu::PrimitiveState {
                    topology: spec.topology,
                    ..Default::default()
                },
                depth_stencil: self.depth.map(|format| {
                    let (write, compare, bias) = match spec.depth {
                        DepthUse::Ignore => (false, wgpu::CompareFunction::Always, 0),
                        DepthUse::Test => (false, wgpu::CompareFunction::LessEqual, 0),
                        DepthUse::TestWrite => (true, wgpu::CompareFunction::Less, 2),
                    };
                    wgpu::DepthStencilState {
                        format,
                        depth_write_enabled: Some(write),
                        depth_compare: Some(compare),
                        stencil: wgpu::StencilState::default(),
                        bias: wgpu::DepthBiasState {
                            constant: bias,
                            slope_scale: if bias > 0 { 1.5 } else { 0.0 },
                            clamp: 0.0,
                        },
                    }
                }),
                multisample: wgpu::MultisampleState {
                    count: self.sample_count,
                    ..Default::default()
                },
                fragment: Some(wgpu::FragmentState {
                    module: self.shader,
                    entry_point: Some(spec.fs),
                    compilation_options: wgpu::PipelineCompilationOptions {
                        constants: &[flags],
                        ..Default::default()
                    },
                    targets: &[Some(wgpu::ColorTargetState {
                        format: self.format,
                        blend: Some(spec.blend),
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            })
    }
}

/// A [`PipelineSpec`] whose parts are all `'static`, its vertex buffer named by its count of
/// vec4 attributes and its step: what a pipeline built later needs.
#[derive(Clone, Copy, Debug)]
pub struct Recipe {
    pub label: &'static str,
    pub vs: &'static str,
    pub fs: &'static str,
    pub step: wgpu::VertexStepMode,
    pub topology: wgpu::PrimitiveTopology,
    pub blend: wgpu::BlendState,
    pub depth: DepthUse,
    pub straight: bool,
}

/// A [`PipelineContext`] that owns its parts (handles, cheap to clone).
#[derive(Clone, Debug)]
struct OwnedContext {
    device: wgpu::Device,
    layout: wgpu::PipelineLayout,
    shader: wgpu::ShaderModule,
    format: wgpu::TextureFormat,
    sample_count: u32,
    depth: Option<wgpu::TextureFormat>,
    flags: u32,
}

/// The shared part of the lazy pipelines of one set.
#[derive(Clone, Debug)]
pub struct LazyContext(Arc<OwnedContext>);

impl LazyContext {
    /// Keeps what `ctx` names, for pipelines built later.
    #[must_use]
    pub fn of(ctx: &PipelineContext<'_>) -> Self {
        Self(Arc::new(OwnedContext {
            device: ctx.device.clone(),
            layout: ctx.layout.clone(),
            shader: ctx.shader.clone(),
            format: ctx.format,
            sample_count: ctx.sample_count,
            depth: ctx.depth,
            flags: ctx.flags,
        }))
    }

    /// The same, for frames with these `flags`.
    #[must_use]
    pub fn with_flags(&self, flags: u32) -> Self {
        Self(Arc::new(OwnedContext {
            flags,
            ..(*self.0).clone()
        }))
    }

    /// The frame's flags its pipelines are for.
    #[must_use]
    pub fn flags(&self) -> u32 {
        self.0.flags
    }

    /// The sample count its pipelines are for.
    #[must_use]
    pub fn sample_count(&self) -> u32 {
        self.0.sample_count
    }

    /// The pipeline `recipe` describes, built the first time it is drawn with.
    #[must_use]
    pub fn pipeline(&self, recipe: Recipe) -> LazyPipeline {
        LazyPipeline {
            ctx: self.clone(),
            recipe,
            built: OnceLock::new(),
        }
    }
}

/// A pipeline built on first use: a software rasteriser compiles a pipeline's shaders in
/// tens of milliseconds, and a style draws with a few of a set's twenty.
#[derive(Debug)]
pub struct LazyPipeline {
    ctx: LazyContext,
    recipe: Recipe,
    built: OnceLock<wgpu::RenderPipeline>,
}

impl LazyPipeline {
    /// The pipeline, built now if it is not yet.
    #[must_use]
    pub fn get(&self) -> &wgpu::RenderPipeline {
        self.built.get_or_init(|| {
            let c = &self.ctx.0;
            let r = self.recipe;
            let attributes = vec4_attributes(super::vertex::attributes_for(r.vs));
            let ctx = PipelineContext {
                device: &c.device,
                layout: &c.layout,
                shader: &c.shader,
                format: c.format,
                sample_count: c.sample_count,
                depth: c.depth,
                flags: c.flags,
            };
            ctx.build(PipelineSpec {
                label: r.label,
                vs: r.vs,
                fs: r.fs,
                buffer: layout_of(&attributes, r.step),
                topology: r.topology,
                blend: r.blend,
                depth: r.depth,
                straight: r.straight,
            })
        })
    }

    /// Whether it has been built.
    #[must_use]
    pub fn is_built(&self) -> bool {
        self.built.get().is_some()
    }
}
