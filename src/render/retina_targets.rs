//! The retina's layer targets: one layer's colour, cell id (R32Uint, index + 1, 0 for
//! none) and 4D depth, reused for every layer, with the bind group the compositing reads
//! them through.

use super::RenderError;
use super::offscreen::{OFFSCREEN_DEPTH, OFFSCREEN_FORMAT};

/// The id target's format: the cell's index + 1 (0: no cell).
pub const CELL_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::R32Uint;

/// One layer's targets: colour, cell id and 4D depth, reused for every layer.
pub struct RetinaTargets {
    pub(super) color: wgpu::Texture,
    pub(super) cell: wgpu::Texture,
    pub(super) depth: wgpu::Texture,
    pub(super) bind: wgpu::BindGroup,
    size: [u32; 2],
}

impl RetinaTargets {
    /// One layer's targets of `size` pixels, bound for compositing with `layout`.
    pub fn new(
        device: &wgpu::Device,
        layout: &wgpu::BindGroupLayout,
        size: [u32; 2],
    ) -> Result<Self, RenderError> {
        let [width, height] = size;
        let max = device.limits().max_texture_dimension_2d;
        if width == 0 || height == 0 || width > max || height > max {
            return Err(RenderError::BadSize { width, height, max });
        }
        let texture = |label, format, usage| {
            super::texture::texture_2d(device, label, [width, height], (format, usage))
        };
        let sampled = wgpu::TextureUsages::RENDER_ATTACHMENT
            | wgpu::TextureUsages::TEXTURE_BINDING
            | wgpu::TextureUsages::COPY_SRC;
        let (color, cell, depth) = super::guard::guarded(device, "retina layer", || {
            (
                texture("retina colour", OFFSCREEN_FORMAT, sampled),
                texture("retina cell", CELL_FORMAT, sampled),
                texture(
                    "retina depth",
                    OFFSCREEN_DEPTH,
                    wgpu::TextureUsages::RENDER_ATTACHMENT,
                ),
            )
        })?;
        let bind = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("retina layer"),
            layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::TextureView(
                        &color.create_view(&Default::default()),
                    ),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::TextureView(
                        &cell.create_view(&Default::default()),
                    ),
                },
            ],
        });
        Ok(Self {
            color,
            cell,
            depth,
            bind,
            size,
        })
    }

    /// Size in pixels.
    #[must_use]
    pub fn size(&self) -> [u32; 2] {
        self.size
    }

    /// The cell-id texture (R32Uint: index + 1, 0 for none).
    #[must_use]
    pub fn cell_texture(&self) -> &wgpu::Texture {
        &self.cell
    }
}
