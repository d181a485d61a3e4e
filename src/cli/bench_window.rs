//! `hyperarc bench --window`: the real window's frame times, next to the offscreen frame
//! of the same scene at the window's size, measured in the same run.

use std::time::Duration;

use super::bench::{BenchArgs, Path, median, time_path};
use crate::render::{Gpu, Layers, OFFSCREEN_FORMAT, Offscreen, SceneRenderer};
use crate::scene::Scene;

/// The largest window side the benchmark asks for, pixels.
const MAX_SIDE: u32 = 8192;

/// Runs the window benchmark and prints a line, or one JSON object with `--json`.
pub fn run(args: &BenchArgs, seconds: f64) -> anyhow::Result<()> {
    let size = [args.width, args.height];
    if size.iter().any(|s| !(1..=MAX_SIDE).contains(s)) {
        anyhow::bail!(
            "--width {} --height {} is outside 1..={MAX_SIDE} pixels a side",
            size[0],
            size[1]
        );
    }
    // The mesh is checked before any window opens, as `hyperarc MESH` does.
    super::check_open(&args.mesh)?;
    let scratch = std::env::temp_dir().join(format!("hyperarc-bench-{}", std::process::id()));
    std::fs::create_dir_all(&scratch)?;
    let report = crate::app::run_bench(&args.mesh, args.view, seconds, size, &scratch);
    let _ = std::fs::remove_dir_all(&scratch);
    let report = report?;
    if report.frame_ms.is_empty() {
        anyhow::bail!("the window drew no frame to time");
    }
    let offscreen_ms = offscreen_frame_ms(&args.mesh, &report.view, size, seconds.min(3.0))?;
    let mut times = report.frame_ms.clone();
    let p50 = median(&mut times);
    let p95 = percentile(&mut times, 0.95);
    let frames = report.frame_ms.len();
    let fps = frames as f64 / report.seconds.max(f64::MIN_POSITIVE);
    let json = serde_json::json!({
        "mesh": args.mesh,
        "view": crate::scene::Named::name(args.view),
        "width": size[0],
        "height": size[1],
        "frames": frames,
        "fps": fps,
        "frame_ms_p50": p50,
        "frame_ms_p95": p95,
        "offscreen_frame_ms": offscreen_ms,
        "view_width": report.view_px[0],
        "view_height": report.view_px[1],
        "vertices": report.mesh.1,
        "edges": report.mesh.2,
        "preview": report.quality,
        "preview_scale": report.preview_scale,
        "preview_scale_changes": report.scale_changes.iter()
            .map(|&(t, s)| serde_json::json!({"t_s": t, "scale": s}))
            .collect::<Vec<_>>(),
        "worst_first_second_ms": report.worst_first_second_ms,
        "worst_still_ms": report.worst_still_ms,
        "first_frame_ms": report.first_frame_ms,
        "adapter": report.adapter.name,
        "software": report.adapter.software,
        "backend": report.adapter.backend,
    });
    let text = if args.json {
        json.to_string()
    } else {
        format!(
            "{} in a {}×{} window ({}×{} view) on {} ({}): {frames} frames, {fps:.1} fps, \
             frame p50 {p50:.1} ms, p95 {p95:.1} ms, worst in the first second {:.0} ms; \
             offscreen {offscreen_ms:.1} ms; {}",
            args.mesh,
            size[0],
            size[1],
            report.view_px[0],
            report.view_px[1],
            report.adapter.name,
            report.adapter.backend,
            report.worst_first_second_ms,
            if report.quality.is_empty() {
                "full quality"
            } else {
                &report.quality
            }
        )
    };
    Ok(super::output::line(&text)?)
}

/// The `q` quantile (nearest rank) of `v`.
fn percentile(v: &mut [f64], q: f64) -> f64 {
    v.sort_by(f64::total_cmp);
    let rank = ((v.len() as f64 * q).ceil() as usize).clamp(1, v.len());
    v[rank - 1]
}

/// The offscreen frame of the window's scene at `size`, at the sample count the window
/// uses on this adapter (none on a software rasteriser), median over `seconds`.
fn offscreen_frame_ms(
    mesh_name: &str,
    view: &crate::scene::ViewSettings,
    size: [u32; 2],
    seconds: f64,
) -> anyhow::Result<f64> {
    let gpu = Gpu::headless()?;
    let mesh = crate::files::load_mesh(mesh_name)?;
    let software = gpu.adapter.get_info().device_type == wgpu::DeviceType::Cpu;
    let samples = if software { 1 } else { crate::app::WINDOW_MSAA };
    let mut renderer = SceneRenderer::new(&gpu.device, OFFSCREEN_FORMAT, samples);
    renderer.set_mesh(&gpu.device, 1, &mesh)?;
    let target = Offscreen::new(&gpu, size, samples)?;
    let scene = Scene {
        projection: view.projection,
        camera: view.camera,
        style: view.style.clone(),
        slice: view.slice,
        ..Scene::default()
    };
    let layers = Layers::from_style(&view.style);
    let budget = Duration::from_secs_f64(seconds);
    let t = time_path(
        &gpu,
        &renderer,
        &target,
        &mesh,
        Path::Quads,
        &scene,
        layers,
        budget,
    )?;
    Ok(t.frame_ms)
}
