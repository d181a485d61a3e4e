//! `hyperarc bench`: offscreen frame times of the renderer, with the two baselines older
//! viewers use, on whatever adapter this machine has. Results go in BENCHMARKS.md.
//!
//! Each frame: write the uniform for a new orientation, encode, submit (the app's CPU
//! time), then wait for the GPU (the frame time). The CPU-transform baseline instead
//! rotates and projects every vertex on the CPU and re-uploads them, then draws 1-px lines.

use std::time::{Duration, Instant};

use anyhow::Context;

use crate::math::{Plane, Rot4};
use crate::mesh::{self, Mesh4};
use crate::render::{
    BaselineRenderer, FrameUniform, Gpu, Layers, OFFSCREEN_FORMAT, Offscreen, SceneRenderer,
};
use crate::scene::Scene;

/// Arguments of `hyperarc bench`.
#[derive(Debug, clap::Args)]
pub struct BenchArgs {
    /// Target width.
    #[arg(long, default_value_t = 1280)]
    pub width: u32,
    /// Target height.
    #[arg(long, default_value_t = 800)]
    pub height: u32,
    /// Time spent per measurement, seconds (at least 3 frames are timed, 1 below 0.1 s);
    /// with `--window`, how long the window turns [default: 1.5, with --window 5].
    #[arg(value_parser = super::number::f64_arg, long)]
    pub seconds: Option<f64>,
    /// Largest synthetic mesh, edges.
    #[arg(long, default_value_t = 1_000_000)]
    pub max_edges: usize,
    /// Only the mesh library table (generation and polychoron frame times).
    #[arg(long)]
    pub meshes_only: bool,
    /// Only how long each form of the library takes to build (no GPU needed).
    #[arg(long, conflicts_with_all = ["window", "meshes_only"])]
    pub library: bool,
    /// Only the retina frame against the projection frame (120-cell, x5x3x3x).
    #[arg(long, conflicts_with_all = ["window", "meshes_only", "library"])]
    pub retina: bool,
    /// Time the real window instead: it opens on `--mesh`, stays still for 1 s (as before
    /// a first drag), turns continuously with continuous repaint for 0.5 s untimed and
    /// then `--seconds`, and closes (needs a display).
    #[arg(long)]
    pub window: bool,
    /// With `--window`: the mesh (a name, diagram or file).
    #[arg(long, default_value = "tesseract", requires = "window")]
    pub mesh: String,
    /// With `--window`: the view (projection, slice, both, retina).
    #[arg(long, default_value = "projection", requires = "window", value_parser = super::number::named::<crate::scene::ViewMode>())]
    pub view: crate::scene::ViewMode,
    /// With `--window`: print one JSON object instead of a line.
    #[arg(long, requires = "window")]
    pub json: bool,
}

/// The shortest time per measurement `--seconds` takes (a frame is timed anyway).
const MIN_SECONDS: f64 = 0.01;

/// The longest: ten minutes a row is already longer than any honest benchmark needs.
const MAX_SECONDS: f64 = 600.0;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Path {
    Quads,
    Quads4x,
    OnePixel,
    CpuTransform,
    /// The slice view: the section by w = h cut on the GPU.
    Slice,
}

impl Path {
    fn name(self) -> &'static str {
        match self {
            Self::Quads => "GPU, thick AA quads",
            Self::Quads4x => "GPU, thick AA quads, MSAA 4",
            Self::OnePixel => "GPU, 1-px LineList",
            Self::CpuTransform => "CPU transform + upload, 1-px lines",
            Self::Slice => "GPU slice view",
        }
    }
}

pub(super) struct Timing {
    pub cpu_ms: f64,
    pub frame_ms: f64,
    pub frames: usize,
}

/// Runs the benchmark and prints a Markdown table.
pub fn run(args: &BenchArgs) -> anyhow::Result<()> {
    let seconds = args.seconds.unwrap_or(if args.window { 5.0 } else { 1.5 });
    if !(MIN_SECONDS..=MAX_SECONDS).contains(&seconds) {
        anyhow::bail!(
            "--seconds {} is outside {MIN_SECONDS}..={MAX_SECONDS} (the time per measurement)",
            crate::scene::limits::shown_number(seconds)
        );
    }
    if args.window {
        return super::bench_window::run(args, seconds);
    }
    if args.library {
        return super::bench_library::run();
    }
    let size = [args.width, args.height];
    if args.retina {
        return super::bench_retina::run(size, seconds);
    }
    let gpu = Gpu::headless()?;
    super::output::line(&format!("adapter: {}", gpu.describe()))?;
    super::output::line(&format!(
        "target: {}×{} {:?}; {:.1} s per row\n",
        size[0], size[1], OFFSCREEN_FORMAT, seconds
    ))?;
    mesh_table(&gpu, size, seconds)?;
    if args.meshes_only {
        return Ok(());
    }
    let mut meshes = vec![
        mesh::tesseract(),
        mesh::random_edges(1_200, 1)?,
        mesh::random_edges(30_000, 2)?,
    ];
    if args.max_edges >= 1_000_000 {
        meshes.push(mesh::random_edges(1_000_000, 3)?);
    }
    let plain = SceneRenderer::new(&gpu.device, OFFSCREEN_FORMAT, 1);
    let msaa = SceneRenderer::new(&gpu.device, OFFSCREEN_FORMAT, 4);
    let targets = [
        Offscreen::new(&gpu, size, 1)?,
        Offscreen::new(&gpu, size, 4)?,
    ];
    super::output::line(
        "| mesh | edges | upload ms | path | CPU ms/frame (median) | frame ms (median) | frames |",
    )?;
    super::output::line("|---|---:|---:|---|---:|---:|---:|")?;
    for (key, mesh) in meshes.iter().enumerate() {
        let mut renderers = [fresh(&gpu, &plain), fresh(&gpu, &msaa)];
        let upload_ms = upload(&gpu, &mut renderers[0], key as u64 + 1, mesh)?;
        upload(&gpu, &mut renderers[1], key as u64 + 1, mesh)?;
        for path in [
            Path::Quads,
            Path::Quads4x,
            Path::OnePixel,
            Path::CpuTransform,
        ] {
            let (renderer, target) = if path == Path::Quads4x {
                (&renderers[1], &targets[1])
            } else {
                (&renderers[0], &targets[0])
            };
            let edges_only = Layers {
                solid: false,
                faces: false,
                edges: true,
                vertices: false,
                cells: false,
            };
            let budget = Duration::from_secs_f64(seconds);
            let t = time_path(
                &gpu,
                renderer,
                target,
                mesh,
                path,
                &Scene::default(),
                edges_only,
                budget,
            )?;
            super::output::line(&format!(
                "| {} | {} | {:.1} | {} | {:.3} | {:.2} | {} |",
                mesh.name(),
                mesh.edges().len(),
                upload_ms,
                path.name(),
                t.cpu_ms,
                t.frame_ms,
                t.frames
            ))?;
        }
    }
    Ok(())
}

/// Generation time of the big polychora, and their frame times in the default style and
/// drawn cell by cell (shrunk, coloured by type).
fn mesh_table(gpu: &Gpu, size: [u32; 2], seconds: f64) -> anyhow::Result<()> {
    let size_px = size;
    super::output::line(
        "| mesh | V, E, F, C | generate ms (median of 5) | style | CPU ms/frame | frame ms | frames |",
    )?;
    super::output::line("|---|---|---:|---|---:|---:|---:|")?;
    let target = Offscreen::new(gpu, size, 1)?;
    for name in ["120-cell", "600-cell", "x5x3x3x"] {
        let mut times = Vec::new();
        let mut mesh = mesh::builtin(name)?;
        for _ in 0..5 {
            let t = Instant::now();
            mesh = mesh::builtin(name)?;
            times.push(t.elapsed().as_secs_f64() * 1e3);
        }
        let gen_ms = median(&mut times);
        let mut renderer = SceneRenderer::new(&gpu.device, OFFSCREEN_FORMAT, 1);
        renderer.set_mesh(&gpu.device, 1, &mesh)?;
        let mut scene = Scene::default();
        let default = crate::scene::Style::default();
        let mut shrunk = default.clone();
        shrunk.cells.shrink = 0.7;
        shrunk.cells.color_by_type = true;
        let mut lit = default.clone();
        lit.lighting.mode = crate::scene::LightingMode::Both;
        let size = crate::scene::MeshSize::of(&mesh);
        let solid = crate::scene::StylePreset::Solid.style_for(size);
        let curved = default.clone();
        let straight = crate::scene::Style {
            curved: false,
            ..default.clone()
        };
        let edges_only = |s: &crate::scene::Style| crate::scene::Style {
            faces: false,
            vertices: false,
            ..s.clone()
        };
        let (curved_edges, straight_edges) = (edges_only(&curved), edges_only(&straight));
        for (label, style, path) in [
            (
                "default (faces, edges, vertices)",
                default.clone(),
                Path::Quads,
            ),
            ("cells shrunk 0.7, by type", shrunk, Path::Quads),
            ("lit in 4D and 3D", lit, Path::Quads),
            (
                "solid preset (opaque cells, depth, lit, culled)",
                solid,
                Path::Quads,
            ),
            ("slice view, h = 0.1", default.clone(), Path::Slice),
            (
                "stereographic, straight chords",
                straight.clone(),
                Path::Quads,
            ),
            (
                "stereographic, curved (arcs, spherical faces)",
                curved.clone(),
                Path::Quads,
            ),
            (
                "stereographic, curved, edges only",
                curved_edges,
                Path::Quads,
            ),
            (
                "stereographic, straight, edges only",
                straight_edges,
                Path::Quads,
            ),
        ] {
            // The last four rows are stereographic; the rest perspective.
            scene.projection.blend = if label.starts_with("stereographic") {
                2.0
            } else {
                1.0
            };
            scene.camera.distance = crate::scene::framing::framed_distance(
                &mesh,
                &Rot4::IDENTITY,
                &scene.projection,
                &Scene::default().camera,
                size_px[0] as f32 / size_px[1].max(1) as f32,
            );
            scene.style = style;
            scene.slice.offset = 0.1;
            let layers = Layers::from_style(&scene.style);
            let budget = Duration::from_secs_f64(seconds);
            let t = time_path(gpu, &renderer, &target, &mesh, path, &scene, layers, budget)?;
            let counts = format!(
                "{}, {}, {}, {}",
                mesh.vertices().len(),
                mesh.edges().len(),
                mesh.faces().len(),
                mesh.cells().len()
            );
            super::output::line(&format!(
                "| {name} | {counts} | {gen_ms:.1} | {label} | {:.3} | {:.2} | {} |",
                t.cpu_ms, t.frame_ms, t.frames
            ))?;
        }
    }
    super::output::line("")?;
    slice_table()
}

/// `hyperarc slice`'s own work, the CPU section (median of 5), for the big polytopes.
fn slice_table() -> anyhow::Result<()> {
    super::output::line("| mesh | section ms (CPU, median of 5) | V, E, F |")?;
    super::output::line("|---|---:|---|")?;
    let rot = Rot4::from_plane_angle(Plane::Xw, 0.4)? * Rot4::from_plane_angle(Plane::Yz, 0.3)?;
    for name in ["120-cell", "600-cell", "x5x3x3x"] {
        let mesh = mesh::builtin(name)?;
        let mut times = Vec::new();
        let mut counts = (0, 0, 0);
        for _ in 0..5 {
            let t = Instant::now();
            let s = mesh::section(&mesh, &rot, 0.1)?;
            times.push(t.elapsed().as_secs_f64() * 1e3);
            counts = (s.vertices.len(), s.edges.len(), s.faces.len());
        }
        super::output::line(&format!(
            "| {name} | {:.2} | {}, {}, {} |",
            median(&mut times),
            counts.0,
            counts.1,
            counts.2
        ))?;
    }
    super::output::line("")?;
    Ok(())
}

// Pipelines are cheap to rebuild; a fresh renderer per mesh keeps each mesh's upload
// measured from nothing.
fn fresh(gpu: &Gpu, r: &SceneRenderer) -> SceneRenderer {
    SceneRenderer::new(&gpu.device, r.format(), r.sample_count())
}

fn wait(gpu: &Gpu) {
    let _ = gpu.device.poll(wgpu::PollType::wait_indefinitely());
}

/// The one-off upload of a mesh's buffers, waited for, in ms.
fn upload(gpu: &Gpu, renderer: &mut SceneRenderer, key: u64, mesh: &Mesh4) -> anyhow::Result<f64> {
    wait(gpu);
    let t = Instant::now();
    renderer.set_mesh(&gpu.device, key, mesh)?;
    gpu.queue.submit([]);
    wait(gpu);
    Ok(t.elapsed().as_secs_f64() * 1e3)
}

/// Times frames of `mesh` along `path`, drawing `layers` in `scene`'s style.
#[allow(clippy::too_many_arguments)] // Each is one axis of the benchmark.
pub(super) fn time_path(
    gpu: &Gpu,
    renderer: &SceneRenderer,
    target: &Offscreen,
    mesh: &Mesh4,
    path: Path,
    scene: &Scene,
    layers: Layers,
    budget: Duration,
) -> anyhow::Result<Timing> {
    let radius = mesh.circumradius();
    let index_count = mesh.edges().len() as u32 * 2;
    let cpu_buffer = (path == Path::CpuTransform).then(|| {
        gpu.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("cpu-transformed positions"),
            size: (mesh.vertices().len().max(1) * 16) as u64,
            usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        })
    });
    let mut scratch: Vec<crate::render::View3Vertex> = Vec::with_capacity(mesh.vertices().len());
    let view = scene.view();
    let flags = FrameUniform::new(&view, &Rot4::IDENTITY, target.size(), 1.0, radius).flags;
    let baseline = BaselineRenderer::new(&gpu.device, renderer, flags);
    let (mut cpu, mut total) = (Vec::new(), Vec::new());
    let started = Instant::now();
    // One untimed warm-up frame compiles pipelines and touches the buffers.
    for i in 0.. {
        let t0 = Instant::now();
        let rot = Rot4::from_plane_angle(Plane::Xw, f64::from(i) * 0.01)
            .and_then(|r| Ok(Rot4::from_plane_angle(Plane::Yz, f64::from(i) * 0.007)? * r))
            .context("rotation")?;
        let frame = FrameUniform::new(&view, &rot, target.size(), 1.0, radius);
        if path == Path::Slice {
            renderer.prepare_slice(&gpu.queue, &frame);
        } else {
            renderer.prepare(&gpu.queue, &frame);
        }
        let mut encoder = gpu.device.create_command_encoder(&Default::default());
        // The baselines draw their lines beneath the scene's other layers.
        let no_edges = Layers {
            edges: false,
            ..layers
        };
        match (&cpu_buffer, path) {
            (Some(buffer), _) => {
                cpu_transform(mesh, &rot, scene, &mut scratch);
                gpu.queue
                    .write_buffer(buffer, 0, bytemuck::cast_slice(&scratch));
                target.encode(&mut encoder, renderer, no_edges, [0.0; 3], |pass| {
                    baseline.paint_view3_lines(pass, renderer, buffer, index_count);
                });
            }
            (None, Path::Slice) => {
                target.encode_with(&mut encoder, [0.0; 3], |pass| renderer.paint_slice(pass));
            }
            (None, Path::OnePixel) => {
                target.encode(&mut encoder, renderer, no_edges, [0.0; 3], |pass| {
                    baseline.paint_gpu_lines(pass, renderer);
                });
            }
            (None, _) => target.encode(&mut encoder, renderer, layers, [0.0; 3], |_| {}),
        }
        gpu.queue.submit([encoder.finish()]);
        let t1 = Instant::now();
        wait(gpu);
        let t2 = Instant::now();
        if i > 0 {
            cpu.push((t1 - t0).as_secs_f64() * 1e3);
            total.push((t2 - t0).as_secs_f64() * 1e3);
        }
        // A median of 3 frames at least, except for a smoke run (--seconds under 0.1),
        // which times one: 3 frames of a million edges on lavapipe take seconds each.
        let least = if budget < Duration::from_millis(100) {
            1
        } else {
            3
        };
        if cpu.len() >= least && started.elapsed() > budget {
            break;
        }
    }
    Ok(Timing {
        cpu_ms: median(&mut cpu),
        frame_ms: median(&mut total),
        frames: cpu.len(),
    })
}

/// The median: robust to the odd frame where the OS or a software rasteriser's worker
/// threads got in the way.
pub(super) fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// What a CPU-side viewer does every frame: rotate every vertex by the 4×4 matrix,
/// project it to 3D, keep w for colour.
fn cpu_transform(
    mesh: &Mesh4,
    rot: &Rot4,
    scene: &Scene,
    out: &mut Vec<crate::render::View3Vertex>,
) {
    let m = rot.to_mat4_f32();
    let scale = 1.0 / mesh.circumradius().max(f32::MIN_POSITIVE);
    let k = scene.projection.k();
    out.clear();
    out.extend(mesh.vertices().iter().map(|v| {
        let r = m * (*v * scale);
        let denom = (1.0 - k * r.w).max(crate::scene::EYE_MARGIN);
        crate::render::View3Vertex {
            v3: [r.x / denom, r.y / denom, r.z / denom, r.w],
        }
    }));
}
