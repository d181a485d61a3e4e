//! The `hyperarc` binary: parses the command line and reports errors once, plainly.

use std::io::Write;
use std::process::ExitCode;

use clap::Parser;
use hyperarc::cli::output::{BROKEN_PIPE_STATUS, OutputError};
use hyperarc::cli::{Cli, Command};

fn main() -> ExitCode {
    // wgpu probes OpenGL even when Vulkan works and logs its failure as an error; a real
    // GL failure still surfaces as "no adapter". RUST_LOG overrides this.
    env_logger::Builder::from_env(
        env_logger::Env::default()
            .default_filter_or("warn,wgpu_hal::gles=off,eframe::native::run=off"),
    )
    .init();
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let _ = e.print();
            // A value that does not parse is a bad value like any other (status 1); other
            // usage errors keep clap's 2, and --help and --version 0.
            let code = match e.kind() {
                clap::error::ErrorKind::ValueValidation | clap::error::ErrorKind::InvalidValue => 1,
                _ => e.exit_code(),
            };
            return ExitCode::from(u8::try_from(code).unwrap_or(2));
        }
    };
    // Ctrl-C or SIGTERM mid-export leaves no temporary file behind.
    if let Err(e) = hyperarc::files::on_interrupt_remove_temporaries() {
        log::warn!("interrupts will not clean up temporary files: {e}");
    }
    let result = match &cli.command {
        Some(Command::Rotation(args)) => hyperarc::cli::rotation::run(args),
        Some(Command::Render(args)) => hyperarc::cli::render::run(args),
        Some(Command::Bench(args)) => hyperarc::cli::bench::run(args),
        Some(Command::Slice(args)) => hyperarc::cli::slice::run(args),
        Some(Command::Project(args)) => hyperarc::cli::project::run(args),
        Some(Command::Center(args)) => hyperarc::cli::center::run(args),
        Some(Command::Pick(args)) => hyperarc::cli::pick::run(args),
        Some(Command::Net(args)) => hyperarc::cli::net::run(args),
        Some(Command::Retina(args)) => hyperarc::cli::retina::run(args),
        Some(Command::Devices(args)) => hyperarc::cli::devices::run(args),
        Some(Command::Mesh(args)) => hyperarc::cli::mesh::run(args),
        Some(Command::Keyframes(args)) => hyperarc::cli::keyframes::run(args),
        Some(Command::Animate(args)) => hyperarc::cli::animate::run(args),
        None => match &cli.open {
            Some(target) => match hyperarc::cli::check_open(target) {
                Ok(()) => hyperarc::app::run(Some(target)),
                Err(e) => {
                    let _ = writeln!(std::io::stderr(), "error: {e}");
                    return ExitCode::from(2);
                }
            },
            None => hyperarc::app::run(None),
        },
    };
    match result {
        // A window closed by an interrupt exits as the interrupt asks (130, 143).
        Ok(()) => hyperarc::files::interrupted().map_or(ExitCode::SUCCESS, ExitCode::from),
        // A closed pipe (`hyperarc … | head`) ends quietly, as Unix tools do.
        Err(e) if matches!(e.downcast_ref(), Some(OutputError::BrokenPipe)) => {
            ExitCode::from(BROKEN_PIPE_STATUS)
        }
        Err(e) => {
            // A closed standard error is no reason to panic either.
            let _ = writeln!(std::io::stderr(), "error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
