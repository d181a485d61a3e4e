//! `hyperarc mesh`: facts about a mesh, and export to 4OFF.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::Context;

/// `hyperarc mesh …`
#[derive(Debug, clap::Args)]
pub struct MeshArgs {
    /// What to do.
    #[command(subcommand)]
    pub command: MeshCommand,
}

/// The mesh subcommands.
#[derive(Debug, clap::Subcommand)]
pub enum MeshCommand {
    /// Counts of vertices, edges, faces and cells, and more.
    Info {
        /// A name (5-cell, tesseract, 16-cell, 24-cell, 120-cell, 600-cell, …), a diagram
        /// like x4o3o3o, a product like duoprism:5,7, or a .4off / nOFF file.
        mesh: String,
        /// Print one JSON object.
        #[arg(long)]
        json: bool,
        /// How to read a leading 4 in an OOGL keyword (4OFF, 4MESH): 4d (Meshview) or
        /// homogeneous (Geomview's homogeneous 3D). By default, the likeliest.
        #[arg(long, value_enum)]
        reading: Option<ReadingArg>,
    },
    /// Write a mesh (atomically) as Stella4D's 4OFF (.4off, .off: faces and cells) or
    /// Geomview's nSKEL 4 (.skel: edges with no faces), by the output's extension.
    Export {
        /// As for `info`.
        mesh: String,
        /// The output file: .4off, .off or .skel.
        #[arg(short, long)]
        output: PathBuf,
    },
}

/// How a leading `4` in an OOGL keyword is read, as `--reading` names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ReadingArg {
    /// Meshview's: four coordinates.
    #[value(name = "4d")]
    FourD,
    /// Geomview's: homogeneous 3D.
    Homogeneous,
}

impl From<ReadingArg> for crate::mesh::Reading {
    fn from(r: ReadingArg) -> Self {
        match r {
            ReadingArg::FourD => Self::FourD,
            ReadingArg::Homogeneous => Self::Homogeneous3D,
        }
    }
}

/// The JSON of `mesh info --json`.
#[derive(Debug, serde::Serialize)]
struct Info {
    name: String,
    vertices: usize,
    edges: usize,
    faces: usize,
    cells: usize,
    euler_characteristic: i64,
    circumradius: f32,
    generate_ms: f64,
    /// How many times the cells wind round the centre, where it is known (1: convex).
    density: Option<u32>,
    /// Cell types (e.g. the Wythoffian cells) and how many cells of each.
    cell_types: Vec<(String, usize)>,
    /// The parts of a LIST: name, vertices, edges, faces.
    parts: Vec<(String, usize, usize, usize)>,
    /// Keyframes of a FRAMES file.
    frames: usize,
    /// How a leading 4 was read ("4d" or "homogeneous"), if the file had one.
    reading: Option<&'static str>,
    /// True when the other reading is as plausible.
    ambiguous: bool,
    /// What the reader noticed.
    notes: Vec<String>,
}

/// Runs `hyperarc mesh`.
pub fn run(args: &MeshArgs) -> anyhow::Result<()> {
    match &args.command {
        MeshCommand::Info {
            mesh,
            json,
            reading,
        } => {
            let t = Instant::now();
            let forced = reading.map(crate::mesh::Reading::from);
            if forced.is_some() && !crate::files::is_mesh_path(mesh) {
                anyhow::bail!(
                    "--reading applies to a file whose keyword has a leading 4; {:?} is a built-in mesh",
                    crate::mesh::shown_name(mesh)
                );
            }
            let loaded = crate::files::load_mesh_with(mesh, forced)?;
            let m = &loaded.mesh;
            let generate_ms = t.elapsed().as_secs_f64() * 1e3;
            let (v, e, f, c) = (
                m.vertices().len(),
                m.edges().len(),
                m.faces().len(),
                m.cells().len(),
            );
            let diagram = if crate::files::is_mesh_path(mesh) {
                None
            } else {
                crate::mesh::diagram_of(mesh)
            };
            let info = Info {
                density: diagram.as_ref().and_then(crate::mesh::density),
                name: m.name().to_owned(),
                vertices: v,
                edges: e,
                faces: f,
                cells: c,
                euler_characteristic: v as i64 - e as i64 + f as i64 - c as i64,
                circumradius: m.circumradius(),
                generate_ms,
                cell_types: m
                    .cell_type_names()
                    .iter()
                    .enumerate()
                    .map(|(t, name)| {
                        (
                            name.clone(),
                            (0..c).filter(|&i| m.cell_type(i) as usize == t).count(),
                        )
                    })
                    .collect(),
                parts: m
                    .parts()
                    .iter()
                    .map(|p| {
                        (
                            p.name.clone(),
                            p.vertices.len(),
                            p.edges.len(),
                            p.faces.len(),
                        )
                    })
                    .collect(),
                frames: m.frames().len(),
                reading: loaded.reading.map(|r| match r {
                    crate::mesh::Reading::FourD => "4d",
                    crate::mesh::Reading::Homogeneous3D => "homogeneous",
                }),
                ambiguous: loaded.ambiguous,
                notes: {
                    let mut notes = loaded.notes.clone();
                    // A branched D4 diagram repeats a B4 or F4 form: say which.
                    if let Some(form) = diagram.as_ref().and_then(|d| d.d4_form()) {
                        notes.push(format!("a D4 form of the {form}"));
                    }
                    if diagram.as_ref().is_some_and(|d| d.is_star()) {
                        notes.push(
                            "a star polytope: its faces or cells pass through one another, and \
                             the counts are those of the abstract polytope"
                                .to_owned(),
                        );
                    }
                    notes
                },
            };
            if *json {
                super::output::line(&serde_json::to_string(&info)?)?;
            } else {
                super::output::line(&format!(
                    "{}: {v} vertices, {e} edges, {f} faces, {c} cells (V - E + F - C = {}), circumradius {:.6}, made in {generate_ms:.1} ms",
                    info.name, info.euler_characteristic, info.circumradius
                ))?;
                if let Some(d) = info.density {
                    super::output::line(&format!("  density {d}"))?;
                }
                for (t, (name, n)) in info.cell_types.iter().enumerate() {
                    super::output::line(&format!("  cell type {t}: {n} × {name}"))?;
                }
                for (name, v, e, f) in &info.parts {
                    super::output::line(&format!("  {name}: {v} vertices, {e} edges, {f} faces"))?;
                }
                if info.frames > 0 {
                    super::output::line(&format!("  {} frames (vertex keyframes)", info.frames))?;
                }
                for n in &info.notes {
                    super::output::line(&format!("  note: {n}"))?;
                }
            }
        }
        MeshCommand::Export { mesh, output } => {
            crate::files::check_destination(output)?;
            let format = crate::mesh::MeshFormat::from_path(output)?;
            let m = crate::files::load_mesh(mesh)?;
            let text = format.write(&m)?;
            crate::files::write_atomic(output, text.as_bytes())
                .with_context(|| format!("cannot export {}", m.name()))?;
            super::output::line(&format!(
                "wrote {} ({}) to {}",
                m.name(),
                format.name(),
                output.display()
            ))?;
            if !m.vertex_colors().is_empty() {
                super::output::note(
                    "note: the vertex colours are not written (the format has none)",
                );
            }
        }
    }
    Ok(())
}
