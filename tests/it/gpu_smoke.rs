//! The GPU is there: a wgpu device clears an offscreen texture and the pixels come back.

use crate::common;

#[test]
fn clear_offscreen_texture() {
    let Some(gpu) = common::gpu::gpu_or_skip("clear_offscreen_texture") else {
        return;
    };
    let (w, h) = (20, 7); // not a multiple of the row alignment, on purpose
    let texture = gpu.device.create_texture(&wgpu::TextureDescriptor {
        label: Some("smoke"),
        size: wgpu::Extent3d {
            width: w,
            height: h,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: wgpu::TextureFormat::Rgba8Unorm,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        view_formats: &[],
    });
    let view = texture.create_view(&Default::default());
    let mut encoder = gpu.device.create_command_encoder(&Default::default());
    encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some("clear"),
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view: &view,
            depth_slice: None,
            resolve_target: None,
            ops: wgpu::Operations {
                load: wgpu::LoadOp::Clear(wgpu::Color {
                    r: 0.25,
                    g: 0.5,
                    b: 0.75,
                    a: 1.0,
                }),
                store: wgpu::StoreOp::Store,
            },
        })],
        depth_stencil_attachment: None,
        timestamp_writes: None,
        occlusion_query_set: None,
        multiview_mask: None,
    });
    gpu.queue.submit([encoder.finish()]);
    let pixels =
        hyperarc::render::read_texture_rgba8(&gpu.device, &gpu.queue, &texture).expect("readback");
    assert_eq!(pixels.len(), (w * h * 4) as usize);
    for px in pixels.chunks(4) {
        // 0.25·255 = 63.75, 0.5·255 = 127.5, 0.75·255 = 191.25: allow rounding either way.
        let want = [64, 128, 191, 255];
        for (got, want) in px.iter().zip(want) {
            assert!(got.abs_diff(want) <= 1, "pixel {px:?}, want {want:?}");
        }
    }
}
