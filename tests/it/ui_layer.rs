//! The panel painter's kept layer (`render::ui_layer`): the panels under the 3D view kept
//! in a texture and drawn again only where they changed. Frame after frame with one
//! renderer, the picture must be the one egui's own renderer draws of the last frame
//! afresh; and the copy must leave alone what a later draw says it covers.

use crate::common;
use crate::ui_paint::{CLEAR, FORMAT, Nothing, draw_with, input, renderer, target};

use common::gpu::gpu_or_skip;
use egui::{Color32, CornerRadius};
use hyperarc::app::PanelPaint;
use hyperarc::render::{UiDraw, UiLayerFrame, UiPainter, UiVertex, read_texture_rgba8};

/// A side panel whose numbers and marks change with `n`, and a callback in the middle (no
/// widget that animates, so a frame drawn again is the same frame). Every glyph of every
/// `n` is drawn at `n = 0` too, so later frames bring no new glyphs (a new glyph changes
/// the font texture, which redraws the whole layer).
fn interface(ui: &mut egui::Ui, n: usize) {
    egui::Panel::left("side").exact_size(200.0).show(ui, |ui| {
        ui.heading("Hyperarc");
        // Wider than every line below, so the panel keeps its width.
        ui.monospace("0123456789 .°- xyzw 0123456789");
        ui.colored_label(Color32::from_rgb(255, 200, 80), "marks ■");
        for plane in ["xy", "xz", "xw"] {
            ui.monospace(format!("{plane} {:>6.1}°", 12.5 + 7.3 * n as f32));
        }
        let shown = (0..n % 4).map(|_| "■").collect::<String>();
        ui.colored_label(Color32::from_rgb(255, 200, 80), format!("marks {shown}"));
    });
    let rect = ui.available_rect_before_wrap();
    ui.painter().rect_filled(
        rect.shrink(8.0),
        CornerRadius::same(6),
        Color32::from_gray(10),
    );
    ui.painter().add(egui_wgpu::Callback::new_paint_callback(
        rect.shrink(20.0),
        Nothing,
    ));
}

fn frame(ctx: &egui::Context, n: usize) -> egui::FullOutput {
    ctx.run_ui(input([420.0, 300.0], 1.0), |ui| interface(ui, n))
}

fn differing(a: &[u8], b: &[u8]) -> usize {
    a.chunks(4)
        .zip(b.chunks(4))
        .filter(|(x, y)| x.iter().zip(y.iter()).any(|(p, q)| p.abs_diff(*q) > 2))
        .count()
}

#[test]
fn the_kept_layer_draws_each_frame_as_egui_draws_it_afresh() {
    let Some(gpu) = gpu_or_skip("the_kept_layer_draws_each_frame_as_egui_draws_it_afresh") else {
        return;
    };
    let ours_ctx = egui::Context::default();
    ours_ctx.add_plugin(PanelPaint::default());
    let mut ours = renderer(&gpu, Some(UiPainter::new(&gpu.device, FORMAT)));
    let reference_ctx = egui::Context::default();
    // Fonts and layout settle over the first frames, drawn in full.
    let mut settle_ours = egui::FullOutput::default();
    let mut settle_ref = egui::FullOutput::default();
    for _ in 0..3 {
        settle_ours.append(frame(&ours_ctx, 0));
        settle_ref.append(frame(&reference_ctx, 0));
    }
    let _ = draw_with(&gpu, &ours_ctx, settle_ours, &mut ours);
    let mut reference = renderer(&gpu, None);
    let _ = draw_with(&gpu, &reference_ctx, settle_ref, &mut reference);
    let whole = 420 * 300;
    for (step, n) in [1, 2, 2, 5, 0].into_iter().enumerate() {
        let out = frame(&ours_ctx, n);
        let mine = draw_with(&gpu, &ours_ctx, out, &mut ours);
        let theirs = draw_with(
            &gpu,
            &reference_ctx,
            frame(&reference_ctx, n),
            &mut reference,
        );
        let drawn = theirs.chunks(4).filter(|p| *p != CLEAR).count();
        assert!(
            drawn * 10 > whole,
            "step {step}: the reference is nearly empty"
        );
        let off = differing(&mine, &theirs);
        assert_eq!(
            off, 0,
            "step {step} (n = {n}): {off} pixels differ from egui's"
        );
        let painter = ours
            .callback_resources
            .get::<UiPainter>()
            .expect("the painter");
        let repaint = painter.last_layer_repaint();
        if n == 2 && step == 2 {
            // The same frame again: nothing drawn again.
            assert_eq!(repaint, None, "step {step}");
        } else {
            // Only the numbers and the marks: a part of the side panel.
            let [_, _, w, h] = repaint.expect("a change is drawn again");
            assert!(
                w * h > 0 && (w * h) as usize * 4 < whole,
                "step {step}: {w} × {h}"
            );
        }
    }
}

/// A painter holding a 1 × 1 white texture.
fn white_painter(gpu: &hyperarc::render::Gpu) -> UiPainter {
    let mut painter = UiPainter::new(&gpu.device, FORMAT);
    let texels = hyperarc::render::UiTexels {
        size: [1, 1],
        origin: None,
        rgba: &[255; 4],
        sampling: Default::default(),
    };
    painter
        .update_texture(&gpu.device, &gpu.queue, 0, &texels)
        .expect("a texture");
    painter
}

/// Uploads a white square over a 32 × 32 target and keeps it as the layer; returns the
/// encoder its passes are in, not yet submitted.
fn keep_white_square(gpu: &hyperarc::render::Gpu, painter: &mut UiPainter) -> wgpu::CommandEncoder {
    let (device, queue) = (&gpu.device, &gpu.queue);
    let corner = |x: f32, y: f32| UiVertex {
        pos: [x, y],
        uv: [0.0, 0.0],
        color: u32::MAX,
    };
    let vertices = [
        corner(0.0, 0.0),
        corner(32.0, 0.0),
        corner(0.0, 32.0),
        corner(32.0, 32.0),
    ];
    let indices = [0, 1, 2, 2, 1, 3];
    painter
        .upload(device, queue, [32.0, 32.0], &vertices, &indices)
        .expect("fits");
    let draws = [UiDraw {
        indices: 0..6,
        base_vertex: 0,
        texture: 0,
        scissor: [0, 0, 32, 32],
        plain: true,
    }];
    let mut encoder = device.create_command_encoder(&Default::default());
    let layer = UiLayerFrame {
        draws: &draws,
        vertices: &vertices,
        indices: &indices,
        size_px: [32, 32],
        pixels_per_point: 1.0,
        clear: [0.0, 0.0, 0.0, 1.0],
    };
    assert!(painter.refresh_layer(device, queue, &mut encoder, &layer));
    encoder
}

/// A pass over `view`, cleared to red, into which the painter copies its layer.
fn copy_layer(encoder: &mut wgpu::CommandEncoder, view: &wgpu::TextureView, painter: &UiPainter) {
    let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: None,
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view,
            resolve_target: None,
            depth_slice: None,
            ops: wgpu::Operations {
                load: wgpu::LoadOp::Clear(wgpu::Color::RED),
                store: wgpu::StoreOp::Store,
            },
        })],
        depth_stencil_attachment: None,
        timestamp_writes: None,
        occlusion_query_set: None,
        multiview_mask: None,
    });
    assert!(painter.paint_layer(&mut pass, [32, 32]));
    // A target of another size: the layer is not this one's.
    assert!(!painter.paint_layer(&mut pass, [16, 16]));
}

/// egui-wgpu drops a frame's passes when it gets no surface texture (a resize), after the
/// callbacks' `prepare` ran: what such a frame drew into the layer is not counted as held,
/// so the next frame draws it all again, as after a frame whose passes ran without the
/// copy; once a frame's pass shows the layer, the same frame again draws nothing.
#[test]
fn a_frame_whose_passes_were_dropped_leaves_the_layer_to_be_drawn_again() {
    let Some(gpu) =
        gpu_or_skip("a_frame_whose_passes_were_dropped_leaves_the_layer_to_be_drawn_again")
    else {
        return;
    };
    let mut painter = white_painter(&gpu);
    let whole = Some([0, 0, 32, 32]);
    // Dropped: never submitted, never shown.
    drop(keep_white_square(&gpu, &mut painter));
    assert_eq!(painter.last_layer_repaint(), whole);
    let mut encoder = keep_white_square(&gpu, &mut painter);
    assert_eq!(painter.last_layer_repaint(), whole, "drawn again in full");
    let (_target, view) = target(&gpu, [32, 32]);
    copy_layer(&mut encoder, &view, &painter);
    gpu.queue.submit([encoder.finish()]);
    let encoder = keep_white_square(&gpu, &mut painter);
    assert_eq!(
        painter.last_layer_repaint(),
        None,
        "shown: nothing to draw again"
    );
    // Run but never shown (no copy in any pass): not known either.
    gpu.queue.submit([encoder.finish()]);
    let encoder = keep_white_square(&gpu, &mut painter);
    assert_eq!(
        painter.last_layer_repaint(),
        whole,
        "not shown: drawn in full"
    );
    gpu.queue.submit([encoder.finish()]);
}

#[test]
fn the_layer_is_not_copied_where_a_later_draw_covers_the_pixels() {
    let Some(gpu) = gpu_or_skip("the_layer_is_not_copied_where_a_later_draw_covers_the_pixels")
    else {
        return;
    };
    let (device, queue) = (&gpu.device, &gpu.queue);
    let mut painter = white_painter(&gpu);
    let mut encoder = keep_white_square(&gpu, &mut painter);
    painter.will_cover([8, 4, 16, 20]);
    let (target, view) = target(&gpu, [32, 32]);
    copy_layer(&mut encoder, &view, &painter);
    queue.submit([encoder.finish()]);
    let px = read_texture_rgba8(device, queue, &target).expect("readback");
    for y in 0..32 {
        for x in 0..32 {
            let at = &px[(y * 32 + x) * 4..][..4];
            // The covered rect less its one-pixel margin keeps the pass's red; the rest,
            // the margin included, is the layer's white.
            let hole = (9..23).contains(&x) && (5..23).contains(&y);
            let want: [u8; 4] = if hole {
                [255, 0, 0, 255]
            } else {
                [255, 255, 255, 255]
            };
            assert_eq!(at, want, "({x}, {y})");
        }
    }
}
