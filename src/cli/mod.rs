//! The command line: argument definitions and dispatch to each subcommand.
//!
//! With no subcommand the binary opens the viewer window; every subcommand runs without
//! a window. Errors are reported once, by `main`, through anyhow.

pub mod animate;
pub mod bench;
mod bench_library;
mod bench_retina;
mod bench_window;
pub mod center;
pub mod devices;
pub mod keyframes;
pub mod look;
pub mod mesh;
pub mod net;
pub(crate) mod number;
pub mod output;
pub mod pick;
pub mod project;
pub mod render;
pub mod retina;
pub mod rotation;
pub mod slice;
pub mod view_arg;

use clap::{Parser, Subcommand};

/// Hyperarc: turn 4D objects with double quaternions.
///
/// With no command the viewer window opens, on the tesseract or on what you name: a mesh
/// (`hyperarc 120-cell`, `hyperarc x5x3x3x`, `hyperarc Klein1.4mesh`), a scene file or an
/// animation file (`.json`).
#[derive(Debug, Parser)]
#[command(
    name = "hyperarc",
    version,
    about,
    long_about,
    args_conflicts_with_subcommands = true
)]
pub struct Cli {
    /// What to do; with none, the viewer window opens.
    #[command(subcommand)]
    pub command: Option<Command>,
    /// Open the viewer on this: a mesh name, diagram, product or file, or a scene or
    /// animation file.
    #[arg(value_name = "MESH_OR_FILE")]
    pub open: Option<String>,
}

/// A command-line argument the viewer cannot open: reported like clap's own errors, with
/// status 2 and no window.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct UsageError(pub String);

/// Checks what `hyperarc MESH_OR_FILE` names before any window opens.
pub fn check_open(target: &str) -> Result<(), UsageError> {
    let path = std::path::Path::new(target);
    let is_json = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("json"));
    let result = if is_json {
        let text = crate::files::read_text(path, "file", crate::files::MAX_DOCUMENT_BYTES);
        text.and_then(|t| {
            let header = crate::scene::file_header(&t, "scene or animation file", u32::MAX)?;
            if header.has_keyframes {
                crate::files::load_animation(path).map(|_| ())
            } else {
                crate::files::load_scene(path).map(|_| ())
            }
        })
    } else {
        crate::files::load_mesh(target).map(|_| ())
    };
    result.map_err(|e| UsageError(format!("cannot open {target:?}: {e:#}")))
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Explain a 4D rotation: its (p, q), matrix, invariant planes, angles and kind.
    Rotation(rotation::RotationArgs),
    /// Render a scene to a PNG offscreen, with no window.
    Render(render::RenderArgs),
    /// Facts about a mesh, or export it as 4OFF.
    Mesh(mesh::MeshArgs),
    /// An animation's path as data (JSON lines).
    Keyframes(keyframes::KeyframesArgs),
    /// Render an animation file to PNG frames, a GIF or an MP4, offscreen.
    Animate(animate::AnimateArgs),
    /// The section of a mesh by the hyperplane w = h, as counts, JSON or a 3D model.
    Slice(slice::SliceArgs),
    /// The mesh as the projection draws it, in 3D: vertices and edge polylines (curved in
    /// stereographic), as JSON.
    Project(project::ProjectArgs),
    /// The orientation that brings a cell, face, edge or vertex to the 4D eye (the
    /// shortest turn onto +w), as p and q.
    Center(center::CenterArgs),
    /// What a picture drawn as `render` would show at one pixel: a vertex, edge, face or
    /// cell, by index (for scripts and tests).
    Pick(pick::PickArgs),
    /// A polychoron's net: the tree, every cell at a fold (0 folded, 1 flat) as JSON, or
    /// the flat net as a 3D model (OBJ, STL, OFF).
    Net(net::NetArgs),
    /// Which cell the GPU's retina (the 4D eye's view, true 4D occlusion) holds at given
    /// retina points, as JSON (for tests and scripts).
    Retina(retina::RetinaArgs),
    /// Input devices: the space mouse (spacenavd) and gamepads; --watch shows their events.
    Devices(devices::DevicesArgs),
    /// Time the renderer offscreen against the 1-px and CPU-transform baselines.
    Bench(bench::BenchArgs),
}
