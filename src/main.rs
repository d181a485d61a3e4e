//! The `hyperarc` binary: parses the command line and reports errors once, plainly.

use std::process::ExitCode;

use clap::Parser;
use hyperarc::cli::{Cli, Command};

fn main() -> ExitCode {
    env_logger::Builder::from_env(env_logger::Env::default().default_filter_or("warn")).init();
    let cli = Cli::parse();
    let result = match &cli.command {
        Some(Command::Rotation(args)) => hyperarc::cli::rotation::run(args),
        Some(Command::Render(args)) => hyperarc::cli::render::run(args),
        None => {
            eprintln!("the viewer window is not built yet; try `hyperarc rotation --help`");
            Ok(())
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
