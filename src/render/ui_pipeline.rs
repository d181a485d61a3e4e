//! The [`super::UiPainter`]'s fixed parts: its bind group layouts, its pipelines (egui's
//! blending: premultiplied colour over, alpha kept for the compositor; and the kept
//! layer's fill and copy, which replace) and its samplers.

use super::UiVertex;
use super::ui_painter::{UiSampling, UiWrap};

/// Group 0: the uniform (the screen's size in points, read by the vertex stage, and the
/// kept layer's clear colour, by the fill's fragment stage).
pub(super) fn uniform_layout(device: &wgpu::Device) -> wgpu::BindGroupLayout {
    device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("ui uniform"),
        entries: &[wgpu::BindGroupLayoutEntry {
            binding: 0,
            visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
            ty: wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Uniform,
                has_dynamic_offset: false,
                min_binding_size: None,
            },
            count: None,
        }],
    })
}

/// Group 1: a texture and its sampler.
pub(super) fn texture_layout(device: &wgpu::Device) -> wgpu::BindGroupLayout {
    super::texture_binding::layout(device, "ui texture")
}

/// `ui.wgsl`, compiled once for all the painter's pipelines.
pub(super) fn shader(device: &wgpu::Device, source: &str) -> wgpu::ShaderModule {
    device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("ui.wgsl"),
        source: wgpu::ShaderSource::Wgsl(source.into()),
    })
}

fn pipeline_layout(
    device: &wgpu::Device,
    groups: &[Option<&wgpu::BindGroupLayout>],
) -> wgpu::PipelineLayout {
    device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some("ui"),
        bind_group_layouts: groups,
        immediate_size: 0,
    })
}

/// The pipeline drawing [`UiVertex`] triangle lists into `format` with fragment entry
/// `fs` (`fs_ui`, sampling the texture, or `fs_ui_plain`, not).
pub(super) fn pipeline(
    device: &wgpu::Device,
    format: wgpu::TextureFormat,
    (uniform_layout, texture_layout): (&wgpu::BindGroupLayout, &wgpu::BindGroupLayout),
    shader: &wgpu::ShaderModule,
    fs: &str,
) -> wgpu::RenderPipeline {
    let layout = pipeline_layout(device, &[Some(uniform_layout), Some(texture_layout)]);
    let attributes = wgpu::vertex_attr_array![0 => Float32x2, 1 => Float32x2, 2 => Uint32];
    // The same blend as egui's: colours arrive premultiplied.
    let blend = wgpu::BlendState {
        color: wgpu::BlendComponent {
            src_factor: wgpu::BlendFactor::One,
            dst_factor: wgpu::BlendFactor::OneMinusSrcAlpha,
            operation: wgpu::BlendOperation::Add,
        },
        alpha: wgpu::BlendComponent {
            src_factor: wgpu::BlendFactor::OneMinusDstAlpha,
            dst_factor: wgpu::BlendFactor::One,
            operation: wgpu::BlendOperation::Add,
        },
    };
    let buffers = [Some(wgpu::VertexBufferLayout {
        array_stride: std::mem::size_of::<UiVertex>() as u64,
        step_mode: wgpu::VertexStepMode::Vertex,
        attributes: &attributes,
    })];
    build(
        device,
        &layout,
        shader,
        ("vs_ui", &buffers),
        (fs, format, Some(blend)),
    )
}

/// A pipeline drawing one triangle over the whole target (`vs_screen`) with fragment
/// entry `fs` (`fs_fill`, the layer's clear colour, or `fs_copy`, the layer's texels),
/// replacing what is there, with bind groups `groups`.
pub(super) fn screen_pipeline(
    device: &wgpu::Device,
    format: wgpu::TextureFormat,
    groups: &[Option<&wgpu::BindGroupLayout>],
    shader: &wgpu::ShaderModule,
    fs: &str,
) -> wgpu::RenderPipeline {
    let layout = pipeline_layout(device, groups);
    build(
        device,
        &layout,
        shader,
        ("vs_screen", &[]),
        (fs, format, None),
    )
}

/// One of the painter's pipelines: vertex entry `vs` with `buffers`, fragment entry `fs`
/// into `format` with `blend`, triangle lists, no depth, one sample.
fn build(
    device: &wgpu::Device,
    layout: &wgpu::PipelineLayout,
    shader: &wgpu::ShaderModule,
    (vs, buffers): (&str, &[Option<wgpu::VertexBufferLayout<'_>>]),
    (fs, format, blend): (&str, wgpu::TextureFormat, Option<wgpu::BlendState>),
) -> wgpu::RenderPipeline {
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("ui"),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module: shader,
            entry_point: Some(vs),
            compilation_options: Default::default(),
            buffers,
        },
        fragment: Some(wgpu::FragmentState {
            module: shader,
            entry_point: Some(fs),
            compilation_options: Default::default(),
            targets: &[Some(wgpu::ColorTargetState {
                format,
                blend,
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        primitive: wgpu::PrimitiveState::default(),
        depth_stencil: None,
        multisample: wgpu::MultisampleState::default(),
        multiview_mask: None,
        cache: None,
    })
}

/// The sampler for `sampling`.
pub(super) fn sampler(device: &wgpu::Device, sampling: UiSampling) -> wgpu::Sampler {
    let filter = |nearest: bool| {
        if nearest {
            wgpu::FilterMode::Nearest
        } else {
            wgpu::FilterMode::Linear
        }
    };
    let address = match sampling.wrap {
        UiWrap::Clamp => wgpu::AddressMode::ClampToEdge,
        UiWrap::Repeat => wgpu::AddressMode::Repeat,
        UiWrap::Mirror => wgpu::AddressMode::MirrorRepeat,
    };
    device.create_sampler(&wgpu::SamplerDescriptor {
        label: Some("ui"),
        mag_filter: filter(sampling.nearest_magnify),
        min_filter: filter(sampling.nearest_minify),
        address_mode_u: address,
        address_mode_v: address,
        ..Default::default()
    })
}
