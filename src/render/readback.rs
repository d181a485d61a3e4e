//! Copying a rendered texture back to the CPU as tightly packed RGBA8, in bands of rows
//! small enough for one buffer each, so a picture larger than the device's largest buffer
//! still reads back.

use super::RenderError;
use super::guard::guarded;

/// The largest readback buffer used, whatever the device allows: a band of this many
/// bytes is mapped at a time.
const MAX_BAND_BYTES: u64 = 64 << 20;

/// Reads an `Rgba8Unorm`(-srgb) texture into `width × height × 4` bytes, rows top first.
pub fn read_texture_rgba8(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    texture: &wgpu::Texture,
) -> Result<Vec<u8>, RenderError> {
    let (width, height) = (texture.width(), texture.height());
    let unpadded = width * 4;
    // Buffer rows must be multiples of 256 bytes.
    let align = wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
    let padded = unpadded.div_ceil(align) * align;
    let band_bytes = device.limits().max_buffer_size.min(MAX_BAND_BYTES);
    let rows_per_band = (band_bytes / u64::from(padded)).clamp(1, u64::from(height)) as u32;
    let total = u64::from(unpadded) * u64::from(height);
    let mut out = Vec::new();
    out.try_reserve_exact(usize::try_from(total).unwrap_or(usize::MAX))
        .map_err(|_| RenderError::Readback(format!("no memory for a {total}-byte image")))?;
    let buffer = guarded(device, "readback buffer", || {
        device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("readback"),
            size: u64::from(padded) * u64::from(rows_per_band),
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        })
    })?;
    let mut y = 0;
    while y < height {
        let rows = rows_per_band.min(height - y);
        read_band(
            device, queue, texture, &buffer, y, rows, padded, unpadded, &mut out,
        )?;
        y += rows;
    }
    Ok(out)
}

/// Copies rows `y .. y + rows` into `buffer`, maps it and appends them to `out`.
#[allow(clippy::too_many_arguments)] // One band of one copy: each is part of its address.
fn read_band(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    texture: &wgpu::Texture,
    buffer: &wgpu::Buffer,
    y: u32,
    rows: u32,
    padded: u32,
    unpadded: u32,
    out: &mut Vec<u8>,
) -> Result<(), RenderError> {
    let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
        label: Some("readback"),
    });
    encoder.copy_texture_to_buffer(
        wgpu::TexelCopyTextureInfo {
            texture,
            mip_level: 0,
            origin: wgpu::Origin3d { x: 0, y, z: 0 },
            aspect: wgpu::TextureAspect::All,
        },
        wgpu::TexelCopyBufferInfo {
            buffer,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(padded),
                rows_per_image: Some(rows),
            },
        },
        wgpu::Extent3d {
            width: texture.width(),
            height: rows,
            depth_or_array_layers: 1,
        },
    );
    queue.submit([encoder.finish()]);
    let slice = buffer.slice(..u64::from(padded) * u64::from(rows));
    let (tx, rx) = std::sync::mpsc::channel();
    slice.map_async(wgpu::MapMode::Read, move |r| {
        let _ = tx.send(r);
    });
    device
        .poll(wgpu::PollType::wait_indefinitely())
        .map_err(|e| RenderError::Readback(e.to_string()))?;
    rx.recv()
        .map_err(|e| RenderError::Readback(e.to_string()))?
        .map_err(|e| RenderError::Readback(e.to_string()))?;
    let view = slice
        .get_mapped_range()
        .map_err(|e| RenderError::Readback(e.to_string()))?;
    for row in view.chunks(padded as usize) {
        out.extend_from_slice(&row[..unpadded as usize]);
    }
    drop(view);
    buffer.unmap();
    Ok(())
}
