//! Rendering a scene offscreen into a texture and reading it back: the headless CLI,
//! tests and benchmarks use this; the window uses the same [`SceneRenderer`].

use super::scene_renderer::{Layers, SceneRenderer};
use super::uniform::FrameUniform;
use super::{Gpu, RenderError, read_texture_rgba8};

/// The offscreen colour format: 8-bit, not sRGB, like the window's surface, so colours
/// come out the same in both.
pub const OFFSCREEN_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// The offscreen depth format (the solid style's depth test).
pub const OFFSCREEN_DEPTH: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// The most pixels one offscreen image may have (8192 × 8192): with 4× MSAA that is
/// already 1.3 GB of targets, and more exhausts the memory of ordinary machines.
pub const MAX_IMAGE_PIXELS: u64 = 8192 * 8192;

/// Can textures on this adapter be viewed in another format (an sRGB view of a plain
/// one)? WebGPU guarantees it; GL adapters (llvmpipe's, old GPUs') lack the downlevel flag
/// `VIEW_FORMATS`, and a texture asking for one is an error that draws nothing.
#[must_use]
pub fn srgb_views(adapter: &wgpu::Adapter) -> bool {
    adapter
        .get_downlevel_capabilities()
        .flags
        .contains(wgpu::DownlevelFlags::VIEW_FORMATS)
}

/// An offscreen colour target (with its multisampled twin when MSAA is on).
#[derive(Debug)]
pub struct Offscreen {
    resolve: wgpu::Texture,
    /// Where the pass draws when that is not `resolve`: the multisampled twin, or for a
    /// shown target with one sample a plain twin copied over after the pass.
    draw: Option<wgpu::Texture>,
    /// Where a multisampled pass resolves when `resolve` cannot take it: a shown target
    /// on an adapter without sRGB views (see [`srgb_views`]) keeps `resolve` sRGB, and
    /// the resolve is copied over.
    resolve_plain: Option<wgpu::Texture>,
    depth: wgpu::Texture,
    size: [u32; 2],
    sample_count: u32,
}

impl Offscreen {
    /// A `width × height` target with `sample_count` samples; refuses sizes of 0 or over
    /// the adapter's limit.
    pub fn new(gpu: &Gpu, size: [u32; 2], sample_count: u32) -> Result<Self, RenderError> {
        Self::build(&gpu.device, size, sample_count, None)
    }

    /// As [`Self::new`], on any device, for a picture that is also shown: its texture can
    /// be bound, through an sRGB view too ([`Self::display_view`]). The pass never draws
    /// into that texture itself: on lavapipe drawing into a bindable texture with an
    /// sRGB view ran the scene three times slower, so a single-sampled one is drawn
    /// beside it and copied over. `srgb_views` is [`srgb_views`] of the adapter: without
    /// them the shown texture is sRGB itself, and the bytes are copied into it unchanged.
    pub fn shown_on(
        device: &wgpu::Device,
        size: [u32; 2],
        sample_count: u32,
        srgb_views: bool,
    ) -> Result<Self, RenderError> {
        Self::build(device, size, sample_count, Some(srgb_views))
    }

    /// `shown`: `None` for a picture only read back, else whether sRGB views exist.
    fn build(
        device: &wgpu::Device,
        size: [u32; 2],
        sample_count: u32,
        shown: Option<bool>,
    ) -> Result<Self, RenderError> {
        let max = device.limits().max_texture_dimension_2d;
        let [width, height] = size;
        if width == 0 || height == 0 || width > max || height > max {
            return Err(RenderError::BadSize { width, height, max });
        }
        if u64::from(width) * u64::from(height) > MAX_IMAGE_PIXELS {
            return Err(RenderError::TooManyPixels {
                width,
                height,
                max: MAX_IMAGE_PIXELS,
            });
        }
        let srgb = [OFFSCREEN_FORMAT.add_srgb_suffix()];
        let texture = |samples: u32, usage, format, view_formats: &[wgpu::TextureFormat]| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: Some("offscreen"),
                size: wgpu::Extent3d {
                    width,
                    height,
                    depth_or_array_layers: 1,
                },
                mip_level_count: 1,
                sample_count: samples,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage,
                view_formats,
            })
        };
        // A picture the adapter allows may still not fit in memory: that is an error.
        let shown_usage = wgpu::TextureUsages::RENDER_ATTACHMENT
            | wgpu::TextureUsages::COPY_SRC
            | wgpu::TextureUsages::COPY_DST
            | wgpu::TextureUsages::TEXTURE_BINDING;
        let (resolve, draw, resolve_plain, depth) = super::guard::guarded(device, "image", || {
            let resolve = match shown {
                Some(true) => texture(1, shown_usage, OFFSCREEN_FORMAT, &srgb),
                // Copies between a format and its sRGB twin keep the bytes.
                Some(false) => texture(1, shown_usage, srgb[0], &[]),
                None => texture(
                    1,
                    wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
                    OFFSCREEN_FORMAT,
                    &[],
                ),
            };
            let resolve_plain = (sample_count > 1 && shown == Some(false)).then(|| {
                texture(
                    1,
                    wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
                    OFFSCREEN_FORMAT,
                    &[],
                )
            });
            let draw = (sample_count > 1 || shown.is_some()).then(|| {
                texture(
                    sample_count,
                    wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
                    OFFSCREEN_FORMAT,
                    &[],
                )
            });
            let depth = texture(
                sample_count,
                wgpu::TextureUsages::RENDER_ATTACHMENT,
                OFFSCREEN_DEPTH,
                &[],
            );
            (resolve, draw, resolve_plain, depth)
        })?;
        Ok(Self {
            resolve,
            draw,
            resolve_plain,
            depth,
            size,
            sample_count,
        })
    }

    /// The finished picture as egui shows it: the resolved texture through an sRGB view,
    /// so egui's sampling decodes exactly what the scene's shaders wrote.
    #[must_use]
    pub fn display_view(&self) -> wgpu::TextureView {
        self.resolve.create_view(&wgpu::TextureViewDescriptor {
            format: Some(OFFSCREEN_FORMAT.add_srgb_suffix()),
            ..Default::default()
        })
    }

    /// The finished picture through a plain view (its bytes as written), where the
    /// adapter allows one: an sRGB texture made for lack of views has none.
    #[must_use]
    pub fn plain_view(&self) -> Option<wgpu::TextureView> {
        (!self.resolve.format().is_srgb()).then(|| self.resolve.create_view(&Default::default()))
    }

    /// The finished picture's own texture (single-sampled), for passes of its own such as
    /// the retina's compositing, and its readback.
    #[must_use]
    pub fn resolve_texture(&self) -> &wgpu::Texture {
        &self.resolve
    }

    /// The sample count it draws with.
    #[must_use]
    pub fn sample_count(&self) -> u32 {
        self.sample_count
    }

    /// Size in pixels.
    #[must_use]
    pub fn size(&self) -> [u32; 2] {
        self.size
    }

    /// Encodes one frame: clears to `background` (sRGB), runs `under` (drawn first, so
    /// beneath the scene: ghosts, baselines), then draws the scene.
    pub fn encode(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        renderer: &SceneRenderer,
        layers: Layers,
        background: [f32; 3],
        under: impl FnOnce(&mut wgpu::RenderPass<'_>),
    ) {
        self.encode_with(encoder, background, |pass| {
            under(pass);
            renderer.paint(pass, layers);
        });
    }

    /// Encodes one frame: clears to `background` (sRGB), then runs `draw` in the pass.
    pub fn encode_with(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        background: [f32; 3],
        draw: impl FnOnce(&mut wgpu::RenderPass<'_>),
    ) {
        let resolve_view = self.resolve.create_view(&Default::default());
        let draw_view = self
            .draw
            .as_ref()
            .map(|t| t.create_view(&Default::default()));
        let plain_view = self
            .resolve_plain
            .as_ref()
            .map(|t| t.create_view(&Default::default()));
        let (view, resolve_target) = match &draw_view {
            Some(m) if self.sample_count > 1 => {
                (m, Some(plain_view.as_ref().unwrap_or(&resolve_view)))
            }
            Some(m) => (m, None),
            None => (&resolve_view, None),
        };
        let depth_view = self.depth.create_view(&Default::default());
        let [r, g, b] = background.map(f64::from);
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("scene offscreen"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view,
                depth_slice: None,
                resolve_target,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a: 1.0 }),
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
        draw(&mut pass);
        drop(pass);
        let copied = match &self.resolve_plain {
            Some(plain) => Some(plain),
            None => self.draw.as_ref().filter(|_| self.sample_count == 1),
        };
        if let Some(plain) = copied {
            let extent = wgpu::Extent3d {
                width: self.size[0],
                height: self.size[1],
                depth_or_array_layers: 1,
            };
            encoder.copy_texture_to_texture(
                plain.as_image_copy(),
                self.resolve.as_image_copy(),
                extent,
            );
        }
    }

    /// Runs `draw` in a pass cleared to `background` and reads the image back.
    pub fn render_with(
        &self,
        gpu: &Gpu,
        background: [f32; 3],
        draw: impl FnOnce(&mut wgpu::RenderPass<'_>),
    ) -> Result<Vec<u8>, RenderError> {
        let mut encoder = gpu.device.create_command_encoder(&Default::default());
        self.encode_with(&mut encoder, background, draw);
        gpu.queue.submit([encoder.finish()]);
        read_texture_rgba8(&gpu.device, &gpu.queue, &self.resolve)
    }

    /// Renders one frame and reads it back as RGBA8 rows, top first.
    pub fn render(
        &self,
        gpu: &Gpu,
        renderer: &SceneRenderer,
        frame: &FrameUniform,
        layers: Layers,
        background: [f32; 3],
    ) -> Result<Vec<u8>, RenderError> {
        self.render_with_ghosts(gpu, renderer, frame, &[], layers, background)
    }

    /// [`Self::render`] with up to [`super::GHOST_SLOTS`] ghost frames drawn beneath.
    pub fn render_with_ghosts(
        &self,
        gpu: &Gpu,
        renderer: &SceneRenderer,
        frame: &FrameUniform,
        ghosts: &[FrameUniform],
        layers: Layers,
        background: [f32; 3],
    ) -> Result<Vec<u8>, RenderError> {
        renderer.prepare(&gpu.queue, frame);
        renderer.prepare_ghosts(&gpu.queue, ghosts);
        let mut encoder = gpu.device.create_command_encoder(&Default::default());
        self.encode(&mut encoder, renderer, layers, background, |pass| {
            renderer.paint_ghosts(pass, ghosts.len())
        });
        gpu.queue.submit([encoder.finish()]);
        read_texture_rgba8(&gpu.device, &gpu.queue, &self.resolve)
    }
}

/// The sample count to use for `format`: 4 where the adapter supports it and `msaa` is
/// asked for, else 1. (2 is never used: some drivers list it but egui's pipelines reject it.)
#[must_use]
pub fn sample_count_for(adapter: &wgpu::Adapter, format: wgpu::TextureFormat, msaa: bool) -> u32 {
    let flags = adapter.get_texture_format_features(format).flags;
    if msaa && flags.sample_count_supported(4) {
        4
    } else {
        1
    }
}
