//! Opening the window: eframe's options, the view's sample count for the adapter, what
//! a failure to open means for the user, and the two ways in, the viewer (`run`) and the
//! window benchmark (`run_bench`).

use super::{ViewerApp, WINDOW_MSAA, WindowBenchReport, frame_stats, window_bench};

/// The smallest window the viewer asks the window manager for, logical pixels.
const MIN_WINDOW: [f32; 2] = [560.0, 400.0];

/// The window's options at `size` logical pixels.
fn native_options(size: [f32; 2]) -> eframe::NativeOptions {
    eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("Hyperarc")
            .with_inner_size(size)
            // Below this the toolbar wraps over the view and the panels overlap; a window
            // asked smaller (the benchmark's) is let be.
            .with_min_inner_size([size[0].min(MIN_WINDOW[0]), size[1].min(MIN_WINDOW[1])]),
        // egui's own pass needs neither: the 3D view has its own MSAA and depth.
        multisampling: 1,
        depth_buffer: 0,
        renderer: eframe::Renderer::Wgpu,
        ..Default::default()
    }
}

/// The view's sample count for this adapter: on a software rasteriser 4× MSAA costs ten
/// times the scene, and the edges are anti-aliased in their shader anyway.
fn samples_for(cc: &eframe::CreationContext<'_>) -> u32 {
    let software = cc
        .wgpu_render_state
        .as_ref()
        .is_some_and(|rs| rs.adapter.get_info().device_type == wgpu::DeviceType::Cpu);
    if software { 1 } else { WINDOW_MSAA }
}

/// What eframe's error means for the user.
/// Decided by the error's kind and the environment, not by searching its text.
fn window_error(e: &eframe::Error) -> anyhow::Error {
    let text = without_source_location(&e.to_string());
    let unset = |v: &str| std::env::var_os(v).is_none_or(|s| s.is_empty());
    let no_display = ["DISPLAY", "WAYLAND_DISPLAY", "WAYLAND_SOCKET"]
        .into_iter()
        .all(unset);
    match e {
        eframe::Error::WinitEventLoop(_) | eframe::Error::Winit(_) if no_display => {
            anyhow::anyhow!(
                "cannot open the viewer window: there is no display (neither DISPLAY nor \
                 WAYLAND_DISPLAY is set). Run it in a desktop session, or headless under \
                 Xvfb: xvfb-run -a hyperarc"
            )
        }
        eframe::Error::Wgpu(_) => {
            anyhow::anyhow!("{}", crate::render::RenderError::NoAdapter(text))
        }
        _ => anyhow::anyhow!("cannot open the viewer window: {text}"),
    }
}

/// winit's "os error at /path/to/registry/…/file.rs:765: why" without the path, which
/// means nothing to the user.
fn without_source_location(text: &str) -> String {
    match text.find(" os error at ") {
        Some(at) => {
            let rest = &text[at + " os error at ".len()..];
            let why = rest
                .find(".rs:")
                .and_then(|i| rest[i..].find(": ").map(|j| &rest[i + j + 2..]))
                .unwrap_or(rest);
            format!("{} {why}", &text[..at])
        }
        None => text.to_owned(),
    }
}

/// Opens the window on `open` at `size` pixels, holds it still for a second, turns it
/// continuously for `seconds` (after half a second untimed) and closes it:
/// `hyperarc bench --window`. Settings are neither read nor saved (a
/// private storage folder under `scratch`), so the run is the defaults' and the user's
/// state is untouched.
pub fn run_bench(
    open: &str,
    view: crate::scene::ViewMode,
    seconds: f64,
    size: [u32; 2],
    scratch: &std::path::Path,
) -> anyhow::Result<WindowBenchReport> {
    let out = std::sync::Arc::new(std::sync::Mutex::new(None));
    let mut options = native_options(size.map(|v| v as f32));
    options.persistence_path = Some(scratch.join("bench-storage.ron"));
    let open = open.to_owned();
    let sink = std::sync::Arc::clone(&out);
    let launched = std::time::Instant::now();
    eframe::run_native(
        "Hyperarc",
        options,
        Box::new(move |cc| {
            let mut app = ViewerApp::with_storage(cc, samples_for(cc), None);
            app.open_target(&open);
            app.state_mut().view.slice.mode = view;
            let bench = window_bench::WindowBench::new(seconds, sink, launched);
            Ok(Box::new(window_bench::BenchApp::new(app, bench)))
        }),
    )
    .map_err(|e| window_error(&e))?;
    let report = out.lock().ok().and_then(|mut o| o.take());
    report.ok_or_else(|| anyhow::anyhow!("the window closed before the benchmark ended"))
}

/// Opens the viewer window, on `open` when given (a mesh name, diagram or file, or a scene
/// or animation file). Returns when it closes; an error (no adapter, no display) comes back
/// as a plain message naming the fix.
pub fn run(open: Option<&str>) -> anyhow::Result<()> {
    let open = open.map(str::to_owned);
    eframe::run_native(
        "Hyperarc",
        native_options([1280.0, 800.0]),
        Box::new(move |cc| {
            let mut app = ViewerApp::new(cc, samples_for(cc));
            // Ctrl-C or SIGTERM closes the window as its close button does, so the last
            // autosave is written.
            let ctx = cc.egui_ctx.clone();
            crate::files::on_interrupt_close_with(Box::new(move || {
                ctx.send_viewport_cmd(egui::ViewportCommand::Close);
                ctx.request_repaint();
            }));
            app.window.frame_stats = frame_stats::FrameStats::from_env();
            if let Some(target) = &open {
                app.open_target(target);
            }
            Ok(Box::new(app))
        }),
    )
    .map_err(|e| window_error(&e))
}
