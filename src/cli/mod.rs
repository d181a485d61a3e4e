//! The command line: argument definitions and dispatch to each subcommand.
//!
//! With no subcommand the binary opens the viewer window; every subcommand runs without
//! a window. Errors are reported once, by `main`, through anyhow.

pub mod animate;
pub mod bench;
pub mod keyframes;
pub mod mesh;
pub mod output;
pub mod render;
pub mod rotation;
pub mod slice;

use clap::{Parser, Subcommand};

/// Hyperarc: turn 4D objects with double quaternions.
#[derive(Debug, Parser)]
#[command(name = "hyperarc", version, about)]
pub struct Cli {
    /// What to do; with none, the viewer window opens.
    #[command(subcommand)]
    pub command: Option<Command>,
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
    /// Time the renderer offscreen against the 1-px and CPU-transform baselines.
    Bench(bench::BenchArgs),
}
