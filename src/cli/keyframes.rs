//! `hyperarc keyframes`: an animation's path as data, for other tools.

use std::io::Write;
use std::path::PathBuf;

use crate::anim::Player;
use crate::scene::Orientation;

/// Arguments of `hyperarc keyframes`.
#[derive(Debug, clap::Args)]
pub struct KeyframesArgs {
    /// What to do.
    #[command(subcommand)]
    pub command: KeyframesCommand,
}

/// The `keyframes` subcommands.
#[derive(Debug, clap::Subcommand)]
pub enum KeyframesCommand {
    /// Print the path as JSON lines {"time", "p", "q"}, from the first key's time to the
    /// last's inclusive.
    #[command(
        after_help = "Example:\n  hyperarc keyframes sample assets/tour.anim.json --fps 30 > path.jsonl"
    )]
    Sample {
        /// The animation file (JSON).
        file: PathBuf,
        /// Samples per second.
        #[arg(long, default_value_t = 30.0)]
        fps: f64,
    },
}

#[derive(serde::Serialize)]
struct Sample {
    time: f64,
    #[serde(flatten)]
    orientation: Orientation,
}

/// Runs `hyperarc keyframes`.
pub fn run(args: &KeyframesArgs) -> anyhow::Result<()> {
    match &args.command {
        KeyframesCommand::Sample { file, fps } => {
            let anim = crate::files::load_animation(file)?;
            if anim.keyframes.is_empty() {
                anyhow::bail!(
                    "{} has no keyframes: there is no path to sample",
                    file.display()
                );
            }
            let player = Player::new(&anim)?;
            let times = anim.sample_times(*fps)?;
            let stdout = std::io::stdout();
            let mut out = std::io::BufWriter::new(stdout.lock());
            for t in times {
                let line = serde_json::to_string(&Sample {
                    time: t,
                    orientation: player.orientation(t).into(),
                })?;
                writeln!(out, "{line}").map_err(super::output::OutputError::from)?;
            }
            out.flush().map_err(super::output::OutputError::from)?;
            Ok(())
        }
    }
}
