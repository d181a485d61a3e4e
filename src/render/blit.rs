//! [`Blit`]: copies a finished picture into another pass, scaled to its viewport. The
//! window draws the 3D view into its own texture (its own MSAA, a lower scale while
//! moving) and blits it into egui's pass through a paint callback.

use super::shaders::BLIT_WGSL;

/// Which channels a blit writes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum BlitMask {
    /// The picture as it is.
    #[default]
    All,
    /// Its brightness into red only: an anaglyph's left eye.
    Red,
    /// Its brightness into green and blue: an anaglyph's right eye.
    Cyan,
}

/// The pipelines and sampler of the blit, for one target format.
#[derive(Debug)]
pub struct Blit {
    /// Plain, the anaglyph's red (left eye) and its cyan (right eye), in [`BlitMask`]'s
    /// order.
    pipelines: [wgpu::RenderPipeline; 3],
    layout: wgpu::BindGroupLayout,
    sampler: wgpu::Sampler,
    target_srgb: bool,
}

impl Blit {
    /// A blit into single-sampled targets of `format` without depth (egui's pass), of
    /// pictures made with `srgb_views` ([`super::srgb_views`] of the adapter).
    #[must_use]
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat, srgb_views: bool) -> Self {
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("blit.wgsl"),
            source: wgpu::ShaderSource::Wgsl(BLIT_WGSL.into()),
        });
        let layout = super::texture_binding::layout(device, "blit");
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("blit"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let pipeline_for = |entry: &str, write_mask| {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some("blit"),
                layout: Some(&pipeline_layout),
                vertex: wgpu::VertexState {
                    module: &shader,
                    entry_point: Some("vs_blit"),
                    compilation_options: Default::default(),
                    buffers: &[],
                },
                fragment: Some(wgpu::FragmentState {
                    module: &shader,
                    entry_point: Some(entry),
                    compilation_options: Default::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format,
                        blend: None,
                        write_mask,
                    })],
                }),
                primitive: wgpu::PrimitiveState::default(),
                depth_stencil: None,
                multisample: wgpu::MultisampleState::default(),
                multiview_mask: None,
                cache: None,
            })
        };
        // A plain target showing a picture that only has an sRGB view encodes it again.
        let encoded = !format.is_srgb() && !srgb_views;
        let (blit, luma) = if encoded {
            ("fs_blit_encoded", "fs_luma_encoded")
        } else {
            ("fs_blit", "fs_luma")
        };
        let pipelines = [
            pipeline_for(blit, wgpu::ColorWrites::ALL),
            pipeline_for(luma, wgpu::ColorWrites::RED | wgpu::ColorWrites::ALPHA),
            pipeline_for(luma, wgpu::ColorWrites::GREEN | wgpu::ColorWrites::BLUE),
        ];
        // Linear: a preview drawn at a lower scale is magnified smoothly; at full scale
        // every pixel samples its own texel's centre and comes out unchanged.
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("blit"),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            ..Default::default()
        });
        Self {
            pipelines,
            layout,
            sampler,
            target_srgb: format.is_srgb(),
        }
    }

    /// The bind group that shows `picture`. An sRGB target encodes what the shader
    /// returns, so it reads the picture through an sRGB view (decoded): either way the
    /// bytes come out as the scene's shaders wrote them.
    #[must_use]
    pub fn bind(&self, device: &wgpu::Device, picture: &super::Offscreen) -> wgpu::BindGroup {
        let view = if self.target_srgb {
            picture.display_view()
        } else {
            picture
                .plain_view()
                .unwrap_or_else(|| picture.display_view())
        };
        super::texture_binding::bind(device, &self.layout, &view, &self.sampler, "blit")
    }

    /// Draws the picture bound by `picture` over the pass's viewport.
    pub fn paint(&self, pass: &mut wgpu::RenderPass<'_>, picture: &wgpu::BindGroup) {
        self.paint_masked(pass, picture, BlitMask::All);
    }

    /// Draws the picture into the channels `mask` names: all, or as an anaglyph's eye.
    pub fn paint_masked(
        &self,
        pass: &mut wgpu::RenderPass<'_>,
        picture: &wgpu::BindGroup,
        mask: BlitMask,
    ) {
        pass.set_pipeline(&self.pipelines[mask as usize]);
        pass.set_bind_group(0, picture, &[]);
        pass.draw(0..3, 0..1);
    }
}
