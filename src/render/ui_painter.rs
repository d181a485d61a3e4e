//! [`UiPainter`]: draws a user interface's triangle meshes (positions in points, a texture
//! coordinate, a premultiplied sRGB colour) into a gamma-encoded pass with one texture
//! sample a pixel (`shaders/ui.wgsl`). The window uses it on software rasterisers for the
//! panels, where egui-wgpu's shader, with its two uniform-steered branches, cost most of
//! the frame. It knows nothing of egui: the app hands it plain vertices, draws and texels.

use std::collections::HashMap;
use std::ops::Range;

use super::RenderError;
use super::shaders::UI_WGSL;
use super::ui_layer::KeptLayer;

/// One vertex: `pos` in points from the top left, `uv` in the texture's unit square,
/// `color` as `[r, g, b, a]` bytes (sRGB, premultiplied alpha) read as a little-endian
/// `u32`. Mirrors `vs_ui`'s inputs.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct UiVertex {
    /// Position in points.
    pub pos: [f32; 2],
    /// Texture coordinate.
    pub uv: [f32; 2],
    /// Colour bytes, r first.
    pub color: u32,
}

/// The painter's uniform: mirrors `Ui` in `shaders/ui.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct UiUniform {
    /// The screen's size in points.
    pub screen_points: [f32; 2],
    /// Keeps `fill` on a 16-byte boundary.
    pub pad: [f32; 2],
    /// What the kept layer is cleared to where it is drawn again: egui's clear colour.
    pub fill: [f32; 4],
}

/// How a texture is sampled.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct UiSampling {
    /// Nearest texel when magnified (else linear).
    pub nearest_magnify: bool,
    /// Nearest texel when minified (else linear).
    pub nearest_minify: bool,
    /// Outside the unit square.
    pub wrap: UiWrap,
}

/// A sampler's address mode.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum UiWrap {
    /// The edge texel.
    #[default]
    Clamp,
    /// Tiled.
    Repeat,
    /// Tiled, every other tile mirrored.
    Mirror,
}

/// New texels for a texture: all of it (`origin` `None`), or a patch at `origin`.
#[derive(Clone, Copy, Debug)]
pub struct UiTexels<'a> {
    /// The patch's size in texels.
    pub size: [u32; 2],
    /// Where the patch goes; `None` replaces the texture with one of `size`.
    pub origin: Option<[u32; 2]>,
    /// `size[0] * size[1]` RGBA8 texels, row by row.
    pub rgba: &'a [u8],
    /// How the texture is sampled from now on.
    pub sampling: UiSampling,
}

/// One draw: a range of the uploaded indices, offset by `base_vertex`, with texture
/// `texture`, clipped to `scissor` (`[x, y, width, height]` in pixels).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UiDraw {
    /// Indices into the upload's index list.
    pub indices: Range<u32>,
    /// Added to every index.
    pub base_vertex: i32,
    /// The texture's id, as given to [`UiPainter::update_texture`].
    pub texture: u64,
    /// The clip rectangle in pixels.
    pub scissor: [u32; 4],
    /// Its triangles sample only the texture's white texel: drawn without the sample.
    pub plain: bool,
}

struct UiTexture {
    texture: wgpu::Texture,
    group: wgpu::BindGroup,
    sampling: UiSampling,
}

/// The pipeline, textures and buffers of the UI painter, for one target format.
pub struct UiPainter {
    pipeline: wgpu::RenderPipeline,
    /// The same without the texture sample, for runs of untextured shapes.
    plain_pipeline: wgpu::RenderPipeline,
    /// The kept layer's: clear a rect of it, and copy it into the frame.
    pub(super) fill_pipeline: wgpu::RenderPipeline,
    pub(super) copy_pipeline: wgpu::RenderPipeline,
    pub(super) format: wgpu::TextureFormat,
    /// The uniform's contents, written at each upload and each layer refresh.
    pub(super) uniform_value: UiUniform,
    pub(super) uniform: wgpu::Buffer,
    pub(super) uniform_group: wgpu::BindGroup,
    pub(super) texture_layout: wgpu::BindGroupLayout,
    samplers: HashMap<UiSampling, wgpu::Sampler>,
    textures: HashMap<u64, UiTexture>,
    pub(super) vertices: Option<wgpu::Buffer>,
    indices: Option<wgpu::Buffer>,
    /// Whether the last upload fitted, so that its draws can be drawn.
    pub(super) uploaded: bool,
    /// The panels under the 3D view, kept between frames.
    pub(super) layer: KeptLayer,
    /// The sampler bound with the layer (the copy reads texels, not samples).
    pub(super) layer_sampler: wgpu::Sampler,
}

impl UiPainter {
    /// Whether it can draw into `format`: it writes colours as they come, so only into a
    /// gamma-encoded (not sRGB) target.
    #[must_use]
    pub fn supports(format: wgpu::TextureFormat) -> bool {
        !format.is_srgb()
    }

    /// A painter into single-sampled targets of `format`, without depth (egui's pass).
    #[must_use]
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat) -> Self {
        let uniform_layout = super::ui_pipeline::uniform_layout(device);
        let texture_layout = super::ui_pipeline::texture_layout(device);
        let layouts = (&uniform_layout, &texture_layout);
        let shader = &super::ui_pipeline::shader(device, UI_WGSL);
        let pipeline = super::ui_pipeline::pipeline(device, format, layouts, shader, "fs_ui");
        let plain_pipeline =
            super::ui_pipeline::pipeline(device, format, layouts, shader, "fs_ui_plain");
        let screen = |groups: &[_], fs| {
            super::ui_pipeline::screen_pipeline(device, format, groups, shader, fs)
        };
        // The fill reads only the uniform: the texture being drawn cannot be bound too.
        let fill_pipeline = screen(&[Some(&uniform_layout)], "fs_fill");
        let copy_pipeline = screen(&[Some(&uniform_layout), Some(&texture_layout)], "fs_copy");
        let uniform = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("ui uniform"),
            size: std::mem::size_of::<UiUniform>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let uniform_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("ui uniform"),
            layout: &uniform_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: uniform.as_entire_binding(),
            }],
        });
        let layer_sampler = super::ui_pipeline::sampler(device, UiSampling::default());
        Self {
            pipeline,
            plain_pipeline,
            fill_pipeline,
            copy_pipeline,
            format,
            uniform_value: UiUniform::default(),
            uniform,
            uniform_group,
            texture_layout,
            samplers: HashMap::new(),
            textures: HashMap::new(),
            vertices: None,
            indices: None,
            uploaded: false,
            layer: KeptLayer::default(),
            layer_sampler,
        }
    }

    /// Whether texture `id` is there to draw with.
    #[must_use]
    pub fn has_texture(&self, id: u64) -> bool {
        self.textures.contains_key(&id)
    }

    /// Makes texture `id` (`origin` `None`) or writes a patch into it.
    ///
    /// # Errors
    /// When the texel count is not `size`'s, the size is zero or over the device's limit,
    /// or a patch lands on a texture that is not there or runs past its edge. The texture
    /// is then left as it was.
    pub fn update_texture(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        id: u64,
        texels: &UiTexels<'_>,
    ) -> Result<(), RenderError> {
        let [w, h] = texels.size;
        let max = device.limits().max_texture_dimension_2d;
        let bad_size = RenderError::BadSize {
            width: w,
            height: h,
            max,
        };
        if w == 0 || h == 0 || w > max || h > max {
            return Err(bad_size);
        }
        if texels.rgba.len() as u64 != u64::from(w) * u64::from(h) * 4 {
            return Err(bad_size);
        }
        let origin = match texels.origin {
            None => {
                self.keep(device, id, new_texture(device, [w, h]), texels.sampling);
                [0, 0]
            }
            Some(origin) => {
                let Some(old) = self.textures.get(&id) else {
                    return Err(bad_size);
                };
                let fits =
                    |o: u32, s: u32, total: u32| o.checked_add(s).is_some_and(|e| e <= total);
                let size = old.texture.size();
                if !fits(origin[0], w, size.width) || !fits(origin[1], h, size.height) {
                    return Err(bad_size);
                }
                if old.sampling != texels.sampling {
                    let texture = old.texture.clone();
                    self.keep(device, id, texture, texels.sampling);
                }
                origin
            }
        };
        let Some(target) = self.textures.get(&id) else {
            return Err(bad_size);
        };
        queue.write_texture(
            wgpu::TexelCopyTextureInfo {
                texture: &target.texture,
                mip_level: 0,
                origin: wgpu::Origin3d {
                    x: origin[0],
                    y: origin[1],
                    z: 0,
                },
                aspect: wgpu::TextureAspect::All,
            },
            texels.rgba,
            wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(4 * w),
                rows_per_image: Some(h),
            },
            wgpu::Extent3d {
                width: w,
                height: h,
                depth_or_array_layers: 1,
            },
        );
        Ok(())
    }

    /// Forgets texture `id`.
    pub fn free_texture(&mut self, id: u64) {
        self.textures.remove(&id);
    }

    /// Uploads this frame's vertices and indices, and the screen's size in points. The
    /// buffers grow (to the next power of two) and are kept.
    ///
    /// # Errors
    /// When either list is larger than the device's largest buffer; nothing is drawn
    /// until an upload fits.
    pub fn upload(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        screen_points: [f32; 2],
        vertices: &[UiVertex],
        indices: &[u32],
    ) -> Result<(), RenderError> {
        self.uploaded = false;
        self.layer.not_ready();
        let max = device.limits().max_buffer_size;
        let bytes =
            (std::mem::size_of_val(vertices) as u64).max(std::mem::size_of_val(indices) as u64);
        if bytes > max / 2 {
            return Err(RenderError::Gpu {
                what: "user interface's buffers".to_owned(),
                message: format!("{bytes} bytes, over the {} this device allows", max / 2),
            });
        }
        self.uniform_value.screen_points = screen_points;
        queue.write_buffer(&self.uniform, 0, bytemuck::bytes_of(&self.uniform_value));
        let vertex_bytes: &[u8] = bytemuck::cast_slice(vertices);
        let index_bytes: &[u8] = bytemuck::cast_slice(indices);
        let usage = wgpu::BufferUsages::COPY_DST;
        write_growing(
            device,
            queue,
            &mut self.vertices,
            vertex_bytes,
            usage | wgpu::BufferUsages::VERTEX,
        );
        write_growing(
            device,
            queue,
            &mut self.indices,
            index_bytes,
            usage | wgpu::BufferUsages::INDEX,
        );
        self.uploaded = true;
        Ok(())
    }

    /// Draws `draws` from the last upload into a pass over a `target` of that many
    /// pixels. Draws whose texture is missing, or whose scissor is empty once kept inside
    /// the target, are skipped.
    pub fn paint(&self, pass: &mut wgpu::RenderPass<'_>, draws: &[UiDraw], target: [u32; 2]) {
        if let Some(indices) = &self.indices {
            self.draw_list(pass, draws, target, indices);
        }
    }

    /// Draws `draws`, indices from `indices`, vertices from the last upload.
    pub(super) fn draw_list(
        &self,
        pass: &mut wgpu::RenderPass<'_>,
        draws: &[UiDraw],
        target: [u32; 2],
        indices: &wgpu::Buffer,
    ) {
        let (Some(vertices), true) = (&self.vertices, self.uploaded) else {
            return;
        };
        let [tw, th] = target;
        pass.set_viewport(0.0, 0.0, tw as f32, th as f32, 0.0, 1.0);
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &self.uniform_group, &[]);
        pass.set_vertex_buffer(0, vertices.slice(..));
        pass.set_index_buffer(indices.slice(..), wgpu::IndexFormat::Uint32);
        let index_capacity = indices.size() / 4;
        let mut plain = false;
        for draw in draws {
            let Some(texture) = self.textures.get(&draw.texture) else {
                continue;
            };
            let [x, y, w, h] = draw.scissor;
            let (x, y) = (x.min(tw), y.min(th));
            let (w, h) = (w.min(tw - x), h.min(th - y));
            if w == 0 || h == 0 || u64::from(draw.indices.end) > index_capacity {
                continue;
            }
            pass.set_scissor_rect(x, y, w, h);
            if draw.plain != plain {
                plain = draw.plain;
                pass.set_pipeline(if plain {
                    &self.plain_pipeline
                } else {
                    &self.pipeline
                });
            }
            pass.set_bind_group(1, &texture.group, &[]);
            pass.draw_indexed(draw.indices.clone(), draw.base_vertex, 0..1);
        }
        pass.set_scissor_rect(0, 0, tw, th);
    }

    /// Keeps `texture` as texture `id`, bound with the sampler for `sampling`.
    fn keep(
        &mut self,
        device: &wgpu::Device,
        id: u64,
        texture: wgpu::Texture,
        sampling: UiSampling,
    ) {
        let group = self.bind(device, &texture, sampling);
        self.textures.insert(
            id,
            UiTexture {
                texture,
                group,
                sampling,
            },
        );
    }

    fn bind(
        &mut self,
        device: &wgpu::Device,
        texture: &wgpu::Texture,
        sampling: UiSampling,
    ) -> wgpu::BindGroup {
        let sampler = self
            .samplers
            .entry(sampling)
            .or_insert_with(|| super::ui_pipeline::sampler(device, sampling));
        let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
        super::texture_binding::bind(device, &self.texture_layout, &view, sampler, "ui texture")
    }
}

fn new_texture(device: &wgpu::Device, size: [u32; 2]) -> wgpu::Texture {
    // egui's texels are gamma-encoded and filtered as they are.
    let format = wgpu::TextureFormat::Rgba8Unorm;
    let usage = wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST;
    super::texture::texture_2d(device, "ui texture", size, (format, usage))
}

/// Writes `bytes` at the start of `buffer`, first making it larger when they do not fit.
pub(super) fn write_growing(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    buffer: &mut Option<wgpu::Buffer>,
    bytes: &[u8],
    usage: wgpu::BufferUsages,
) {
    let needed = (bytes.len() as u64).max(4);
    if buffer.as_ref().is_none_or(|b| b.size() < needed) {
        *buffer = Some(device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("ui geometry"),
            size: needed.next_power_of_two(),
            usage,
            mapped_at_creation: false,
        }));
    }
    if let Some(b) = buffer.as_ref().filter(|_| !bytes.is_empty()) {
        queue.write_buffer(b, 0, bytes);
    }
}
