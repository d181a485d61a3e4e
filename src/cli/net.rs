//! `hyperarc net`: a polychoron's net, its tree and its cells at a fold, as JSON, or the
//! flat net as a 3D model (OBJ, STL or 3D OFF).

use std::path::PathBuf;

use anyhow::{Context, bail};
use serde::Serialize;

use crate::mesh::net::{self, Net, NetOptions};

/// Arguments of `hyperarc net`.
#[derive(Debug, clap::Args)]
#[command(
    after_help = "Examples:\n  hyperarc net --mesh tesseract --fold 0.5 --json\n  \
    hyperarc net --mesh 120-cell -o net.stl\n  hyperarc net --mesh 24-cell --root 3 --seed 7 --json"
)]
pub struct NetArgs {
    /// The mesh: a name, diagram, product or file with cells.
    #[arg(long, default_value = "tesseract")]
    pub mesh: String,
    /// The fold: 0 the polychoron, 1 the flat net.
    #[arg(long, default_value_t = 1.0, value_parser = super::number::f64_arg)]
    pub fold: f64,
    /// The root cell, which stays in place (cells in 4OFF order).
    #[arg(long)]
    pub root: Option<usize>,
    /// 0: the breadth-first tree, then the steepest, then random ones; S > 0: random trees
    /// from S on.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Trees tried at most before settling for the one with fewest overlaps.
    #[arg(long, default_value_t = net::DEFAULT_TRIES)]
    pub tries: usize,
    /// Write the flat net (fold 1) as a 3D model: .obj or .off (faces, for paper) or .stl
    /// (closed cells, for a 3D printer).
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Print exactly one JSON object: {"root", "tree", "cells", "search"}.
    #[arg(long)]
    pub json: bool,
}

#[derive(Serialize)]
struct CellRow {
    cell: usize,
    ids: Vec<u32>,
    vertices: Vec<[f64; 4]>,
}

#[derive(Serialize)]
struct SearchRow {
    tries: usize,
    tree: String,
    overlaps: Option<usize>,
    message: String,
}

#[derive(Serialize)]
struct Report {
    mesh: String,
    fold: f64,
    root: usize,
    tree: Vec<[usize; 2]>,
    cells: Vec<CellRow>,
    search: SearchRow,
}

/// Prints the net, or writes it as a model.
pub fn run(args: &NetArgs) -> anyhow::Result<()> {
    net::check_fold(args.fold)?;
    let mesh = crate::files::load_mesh(&args.mesh)?;
    let options = NetOptions {
        root: args.root,
        seed: args.seed,
        tries: args.tries,
    };
    let unfolded = Net::new(&mesh, &options)?;
    let search = unfolded.search();
    if let Some(path) = &args.output {
        write_model(path, &unfolded)?;
        super::output::note(&format!(
            "wrote the flat net of {} to {} ({} cells; {})",
            mesh.name(),
            path.display(),
            mesh.cells().len(),
            search.describe()
        ));
        if !args.json {
            return Ok(());
        }
    }
    let rows = unfolded.cell_vertices(args.fold)?;
    let report = Report {
        mesh: mesh.name().to_owned(),
        fold: args.fold,
        root: unfolded.root(),
        tree: unfolded.tree(),
        cells: unfolded
            .cell_ids()
            .into_iter()
            .zip(rows)
            .enumerate()
            .map(|(cell, (ids, vs))| CellRow {
                cell,
                ids: ids.to_vec(),
                vertices: vs.iter().map(|v| v.to_array()).collect(),
            })
            .collect(),
        search: SearchRow {
            tries: search.tries,
            tree: search.tree.to_string(),
            overlaps: search.overlaps,
            message: search.describe(),
        },
    };
    if args.json {
        super::output::line(&serde_json::to_string(&report)?)?;
    } else {
        super::output::text(&format!(
            "net of {}: root cell {}, {} joins; {}\n",
            report.mesh,
            report.root,
            report.tree.len(),
            search.describe()
        ))?;
    }
    Ok(())
}

fn write_model(path: &std::path::Path, unfolded: &Net) -> anyhow::Result<()> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let cells = unfolded.flat_cells();
    let text = match ext.as_deref() {
        Some("obj") => net::net_obj(&cells),
        Some("stl") => net::net_stl(&cells),
        Some("off") => net::net_off(&cells),
        _ => bail!(
            "cannot tell the model format of {}: name it .obj, .stl or .off",
            path.display()
        ),
    };
    crate::files::write_atomic(path, text.as_bytes())
        .with_context(|| format!("cannot write the net to {}", path.display()))
}
