//! The panel painter against egui-wgpu's own renderer. The same interface is run in two
//! egui contexts, one with the [`PanelPaint`] plugin, and both outputs are drawn by
//! egui-wgpu's `Renderer` (dithering and manual filtering off) into an offscreen target:
//! the plugin's output is then paint callbacks that [`UiPainter`] draws. The two
//! pictures must agree, with the reference made by egui's code, not ours.

use crate::common;

use common::gpu::gpu_or_skip;
use egui::{Color32, CornerRadius, Rect, Shape, Stroke, pos2, vec2};
use hyperarc::app::PanelPaint;
use hyperarc::render::{Gpu, UiDraw, UiPainter, UiSampling, UiTexels, read_texture_rgba8};

pub(crate) const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;
pub(crate) const CLEAR: [u8; 4] = [27, 27, 27, 255];

/// A paint callback that draws nothing: it splits the shapes into two runs, as the 3D
/// view's callback does in the window.
pub(crate) struct Nothing;

impl egui_wgpu::CallbackTrait for Nothing {
    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        _pass: &mut wgpu::RenderPass<'static>,
        _resources: &egui_wgpu::CallbackResources,
    ) {
    }
}

/// Text, widgets, fills, strokes, translucency, a clipped scroll area, a paint callback
/// and shapes drawn over it, and a window above the panels.
fn interface(ui: &mut egui::Ui) {
    egui::Panel::left("side").show(ui, |ui| {
        ui.heading("Hyperarc");
        ui.label("The 120-cell, {5,3,3}: 600 vertices, 1200 edges");
        let _ = ui.button("Open file…");
        let mut on = true;
        ui.checkbox(&mut on, "Auto-rotate");
        let mut v = 0.4_f32;
        ui.add(egui::Slider::new(&mut v, 0.0..=1.0).text("opacity"));
        let mut text = String::from("x5o3o3o");
        ui.text_edit_singleline(&mut text);
        egui::ScrollArea::vertical()
            .max_height(60.0)
            .show(ui, |ui| {
                for i in 0..12 {
                    ui.label(format!("clipped line {i}"));
                }
            });
    });
    let rect = ui.available_rect_before_wrap();
    let painter = ui.painter();
    painter.rect_filled(
        rect.shrink(8.0),
        CornerRadius::same(6),
        Color32::from_gray(10),
    );
    let cb = egui_wgpu::Callback::new_paint_callback(rect.shrink(20.0), Nothing);
    painter.add(cb);
    // Over the callback: translucent fills, a stroke, a circle and text.
    let c = rect.center();
    painter.rect_filled(
        Rect::from_center_size(c, vec2(120.0, 60.0)),
        CornerRadius::same(8),
        Color32::from_rgba_unmultiplied(255, 200, 80, 120),
    );
    painter.circle_stroke(c, 70.0, Stroke::new(2.0, Color32::LIGHT_BLUE));
    painter.line_segment(
        [rect.left_top() + vec2(30.0, 30.0), c],
        Stroke::new(3.0, Color32::from_rgb(255, 200, 80)),
    );
    painter.text(
        c + vec2(0.0, 50.0),
        egui::Align2::CENTER_CENTER,
        "preview (35 % scale)",
        egui::FontId::proportional(14.0),
        Color32::WHITE,
    );
    painter.add(Shape::convex_polygon(
        vec![
            pos2(c.x - 90.0, c.y - 80.0),
            pos2(c.x - 40.0, c.y - 95.0),
            pos2(c.x - 60.0, c.y - 40.0),
        ],
        Color32::from_rgba_unmultiplied(80, 160, 255, 90),
        Stroke::NONE,
    ));
    egui::Window::new("Help")
        .default_pos(pos2(300.0, 200.0))
        .show(ui.ctx(), |ui| ui.label("F1: this help"));
}

pub(crate) fn input(size: [f32; 2], pixels_per_point: f32) -> egui::RawInput {
    let mut raw = egui::RawInput {
        screen_rect: Some(Rect::from_min_size(pos2(0.0, 0.0), size.into())),
        ..Default::default()
    };
    raw.viewports
        .entry(egui::ViewportId::ROOT)
        .or_default()
        .native_pixels_per_point = Some(pixels_per_point);
    raw
}

/// Three frames of `interface` (fonts and layout settle), with the deltas of all of them.
fn run(ctx: &egui::Context, size: [f32; 2], pixels_per_point: f32) -> egui::FullOutput {
    let mut all = egui::FullOutput::default();
    for _ in 0..3 {
        all.append(ctx.run_ui(input(size, pixels_per_point), interface));
    }
    all
}

/// egui-wgpu's renderer as the tests use it (dithering and manual filtering off), with
/// `painter` in its callback resources.
pub(crate) fn renderer(gpu: &Gpu, painter: Option<UiPainter>) -> egui_wgpu::Renderer {
    let options = egui_wgpu::RendererOptions {
        dithering: false,
        predictable_texture_filtering: false,
        ..Default::default()
    };
    let mut renderer = egui_wgpu::Renderer::new(&gpu.device, FORMAT, options);
    if let Some(p) = painter {
        renderer.callback_resources.insert(p);
    }
    renderer
}

/// Draws `output` with egui-wgpu's renderer into a fresh target; returns its RGBA bytes.
fn draw(
    gpu: &Gpu,
    ctx: &egui::Context,
    output: egui::FullOutput,
    painter: Option<UiPainter>,
) -> Vec<u8> {
    draw_with(gpu, ctx, output, &mut renderer(gpu, painter))
}

/// A target of `size` pixels to draw into and read back, and its view.
pub(crate) fn target(gpu: &Gpu, [width, height]: [u32; 2]) -> (wgpu::Texture, wgpu::TextureView) {
    let usage = wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC;
    let texture =
        hyperarc::render::texture_2d(&gpu.device, "ui test", [width, height], (FORMAT, usage));
    let view = texture.create_view(&Default::default());
    (texture, view)
}

/// Draws `output` with `renderer` (kept between frames) into a fresh target, cleared to
/// [`CLEAR`]; returns its RGBA bytes.
pub(crate) fn draw_with(
    gpu: &Gpu,
    ctx: &egui::Context,
    output: egui::FullOutput,
    renderer: &mut egui_wgpu::Renderer,
) -> Vec<u8> {
    let (device, queue) = (&gpu.device, &gpu.queue);
    let egui::FullOutput {
        mut textures_delta,
        shapes,
        pixels_per_point: ppp,
        ..
    } = output;
    let size_px = ctx.viewport_rect().size() * ppp;
    let size = [size_px.x.round() as u32, size_px.y.round() as u32];
    let screen = egui_wgpu::ScreenDescriptor {
        size_in_pixels: size,
        pixels_per_point: ppp,
    };
    for (id, deltas) in &textures_delta.set {
        for delta in deltas {
            renderer.update_texture(device, queue, *id, delta);
        }
    }
    // Applied: epaint checks, in debug builds, that no delta is dropped unapplied.
    textures_delta.clear();
    let prims = ctx.tessellate(shapes, ppp);
    let (target, view) = target(gpu, size);
    let mut encoder = device.create_command_encoder(&Default::default());
    let extra = renderer.update_buffers(device, queue, &mut encoder, &prims, &screen);
    {
        let [r, g, b, a] = CLEAR.map(|c| f64::from(c) / 255.0);
        let pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("ui test"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &view,
                resolve_target: None,
                depth_slice: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a }),
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: None,
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        renderer.render(&mut pass.forget_lifetime(), &prims, &screen);
    }
    queue.submit(extra.into_iter().chain([encoder.finish()]));
    read_texture_rgba8(device, queue, &target).expect("readback")
}

fn shape_kinds(output: &egui::FullOutput) -> (usize, usize) {
    let callbacks = output
        .shapes
        .iter()
        .filter(|s| matches!(s.shape, Shape::Callback(_)))
        .count();
    (callbacks, output.shapes.len() - callbacks)
}

fn compare_at(pixels_per_point: f32) {
    let Some(gpu) = gpu_or_skip("panel_painter_draws_what_egui_draws") else {
        return;
    };
    let size = [420.0, 300.0];
    let reference_ctx = egui::Context::default();
    let reference_out = run(&reference_ctx, size, pixels_per_point);
    let ours_ctx = egui::Context::default();
    ours_ctx.add_plugin(PanelPaint::default());
    let ours_out = run(&ours_ctx, size, pixels_per_point);

    // egui's own output: many shapes and one callback. Ours: only callbacks, our two
    // batches around the test's callback.
    let (ref_callbacks, ref_shapes) = shape_kinds(&reference_out);
    assert_eq!(ref_callbacks, 1);
    assert!(ref_shapes > 20, "{ref_shapes} shapes");
    assert_eq!(shape_kinds(&ours_out), (3, 0));

    let reference = draw(&gpu, &reference_ctx, reference_out, None);
    let painter = UiPainter::new(&gpu.device, FORMAT);
    let ours = draw(&gpu, &ours_ctx, ours_out, Some(painter));

    let drawn = reference.chunks(4).filter(|p| *p != CLEAR).count();
    let total = reference.len() / 4;
    assert!(
        drawn * 10 > total,
        "the reference is nearly empty: {drawn} of {total}"
    );
    let off: Vec<usize> = reference
        .chunks(4)
        .zip(ours.chunks(4))
        .enumerate()
        .filter(|(_, (a, b))| a.iter().zip(b.iter()).any(|(x, y)| x.abs_diff(*y) > 2))
        .map(|(i, _)| i)
        .collect();
    assert!(
        off.is_empty(),
        "{} of {total} pixels differ at {pixels_per_point} px/pt, first at {:?}",
        off.len(),
        off.first().map(|i| (
            i % (size[0] * pixels_per_point) as usize,
            i / (size[0] * pixels_per_point) as usize
        ))
    );
}

#[test]
fn panel_painter_draws_what_egui_draws() {
    compare_at(1.0);
}

#[test]
fn panel_painter_draws_what_egui_draws_at_a_fractional_scale() {
    compare_at(1.5);
}

/// Bad texels are refused with an error and leave the painter as it was; draws past the
/// target or with a missing texture are skipped, not passed to wgpu.
#[test]
fn the_painter_refuses_bad_texels() {
    let Some(gpu) = gpu_or_skip("the_painter_refuses_bad_texels") else {
        return;
    };
    let (device, queue) = (&gpu.device, &gpu.queue);
    let mut painter = UiPainter::new(device, FORMAT);
    let texels = |size: [u32; 2], origin, rgba: &'static [u8]| UiTexels {
        size,
        origin,
        rgba,
        sampling: UiSampling::default(),
    };
    static FOUR: [u8; 16] = [255; 16];
    assert!(
        painter
            .update_texture(device, queue, 0, &texels([2, 2], None, &FOUR))
            .is_ok()
    );
    assert!(painter.has_texture(0));
    // Too few texels, a zero size, a patch past the edge, a patch on no texture.
    assert!(
        painter
            .update_texture(device, queue, 0, &texels([3, 2], None, &FOUR))
            .is_err()
    );
    assert!(
        painter
            .update_texture(device, queue, 2, &texels([0, 0], None, &[]))
            .is_err()
    );
    assert!(
        painter
            .update_texture(device, queue, 0, &texels([2, 2], Some([1, 0]), &FOUR))
            .is_err()
    );
    assert!(
        painter
            .update_texture(device, queue, 4, &texels([2, 2], Some([0, 0]), &FOUR))
            .is_err()
    );
    assert!(!painter.has_texture(2) && !painter.has_texture(4));
    // The texture that was made is still whole: a patch inside it is taken.
    assert!(
        painter
            .update_texture(device, queue, 0, &texels([2, 2], Some([0, 0]), &FOUR))
            .is_ok()
    );

    // Paint a draw whose scissor runs past the target and one with no texture: wgpu
    // would fail validation (a panic) on the first if it were passed on.
    painter
        .upload(
            device,
            queue,
            [16.0, 16.0],
            &[Default::default(); 3],
            &[0, 1, 2],
        )
        .expect("fits");
    let target = device.create_texture(&wgpu::TextureDescriptor {
        label: None,
        size: wgpu::Extent3d {
            width: 16,
            height: 16,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: FORMAT,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
        view_formats: &[],
    });
    let view = target.create_view(&Default::default());
    let mut encoder = device.create_command_encoder(&Default::default());
    {
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: None,
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &view,
                resolve_target: None,
                depth_slice: None,
                ops: wgpu::Operations::default(),
            })],
            depth_stencil_attachment: None,
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        let draws = [
            UiDraw {
                indices: 0..3,
                base_vertex: 0,
                texture: 0,
                scissor: [10, 10, 100, 100],
                plain: false,
            },
            UiDraw {
                indices: 0..3,
                base_vertex: 0,
                texture: 6,
                scissor: [0, 0, 16, 16],
                plain: true,
            },
        ];
        painter.paint(&mut pass, &draws, [16, 16]);
    }
    queue.submit([encoder.finish()]);
    device
        .poll(wgpu::PollType::wait_indefinitely())
        .expect("the GPU finishes");
}

/// A texture the painter cannot take (here wider than the device allows) is freed by the
/// painter, the plugin hears of it, and from the next frame on the meshes on it go back to
/// egui instead of being skipped in silence.
#[test]
fn a_texture_the_painter_cannot_take_goes_back_to_egui() {
    let Some(gpu) = gpu_or_skip("a_texture_the_painter_cannot_take_goes_back_to_egui") else {
        return;
    };
    let wide = gpu.device.limits().max_texture_dimension_2d as usize + 1;
    let ctx = egui::Context::default();
    ctx.add_plugin(PanelPaint::default());
    let raw = || {
        let mut raw = input([200.0, 100.0], 1.0);
        raw.max_texture_side = Some(wide);
        raw
    };
    // egui checks a texture against the last frame's input: one frame first.
    ctx.run_ui(raw(), |_| {}).textures_delta.clear();
    let texture = ctx.load_texture(
        "too wide",
        egui::ColorImage::filled([wide, 1], Color32::RED),
        egui::TextureOptions::default(),
    );
    let ui = |ui: &mut egui::Ui| {
        ui.image((texture.id(), vec2(100.0, 10.0)));
    };
    let mut first = ctx.run_ui(raw(), ui);
    // Every shape is ours while the plugin believes the painter holds the texture.
    assert_eq!(
        shape_kinds(&first).1,
        0,
        "all shapes are the painter's at first"
    );
    // egui-wgpu never gets the texture either (wgpu would refuse it); the painter's copy
    // is tried in the callbacks' prepare, and fails.
    let key = texture.id();
    first.textures_delta.set.retain(|id, _| *id != key);
    let _ = draw(&gpu, &ctx, first, Some(UiPainter::new(&gpu.device, FORMAT)));
    let mut second = ctx.run_ui(raw(), ui);
    second.textures_delta.clear();
    let (_, egui_shapes) = shape_kinds(&second);
    assert!(
        egui_shapes >= 1,
        "the image's mesh goes back to egui: {egui_shapes} plain shapes"
    );
}
