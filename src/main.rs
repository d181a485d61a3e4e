//! The `hyperarc` binary: parses the command line and reports errors once, plainly.

use std::process::ExitCode;

use clap::Parser;
use hyperarc::cli::{Cli, Command};

fn main() -> ExitCode {
    // wgpu probes OpenGL even when Vulkan works and logs its failure as an error; a real
    // GL failure still surfaces as "no adapter". RUST_LOG overrides this.
    env_logger::Builder::from_env(
        env_logger::Env::default()
            .default_filter_or("warn,wgpu_hal::gles=off,eframe::native::run=off"),
    )
    .init();
    let cli = Cli::parse();
    let result = match &cli.command {
        Some(Command::Rotation(args)) => hyperarc::cli::rotation::run(args),
        Some(Command::Render(args)) => hyperarc::cli::render::run(args),
        Some(Command::Bench(args)) => hyperarc::cli::bench::run(args),
        Some(Command::Mesh(args)) => hyperarc::cli::mesh::run(args),
        Some(Command::Keyframes(args)) => hyperarc::cli::keyframes::run(args),
        Some(Command::Animate(args)) => hyperarc::cli::animate::run(args),
        None => hyperarc::app::run(),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
