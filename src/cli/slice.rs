//! `hyperarc slice`: the section of a mesh by the hyperplane w = h after the turn, as
//! counts (or JSON) and optionally as a closed 3D model (OFF, OBJ, STL).

use std::path::PathBuf;

use anyhow::Context;
use serde::Serialize;

use crate::math::Rot4;

/// Arguments of `hyperarc slice`.
#[derive(Debug, clap::Args)]
#[command(
    after_help = "Examples:\n  hyperarc slice --mesh tesseract --offset 0 --json\n  \
    hyperarc slice --mesh 24-cell --plane xw --angle 30 --offset 0.2 -o section.stl"
)]
pub struct SliceArgs {
    /// The mesh: a name, diagram, product or file.
    #[arg(long, default_value = "tesseract")]
    pub mesh: String,
    /// The orientation: --p/--q or --plane/--angle (the identity when neither).
    #[command(flatten)]
    pub orientation: super::rotation::OrientationArgs,
    /// The hyperplane w = OFFSET after the turn, in circumradii (the object spans −1..1 at
    /// most).
    #[arg(value_parser = super::number::f64_arg, long, allow_negative_numbers = true)]
    pub offset: f64,
    /// Print JSON: {"offset","vertices","edges","faces","empty","w_range"}.
    #[arg(long)]
    pub json: bool,
    /// Write the section as a closed 3D model: .off (with cell colours), .obj or .stl.
    #[arg(short, long)]
    pub output: Option<PathBuf>,
}

#[derive(Serialize)]
struct Report {
    offset: f64,
    vertices: usize,
    edges: usize,
    faces: usize,
    empty: bool,
    w_range: [f64; 2],
}

/// The model format of `path`, by its extension.
fn format_of(path: &std::path::Path) -> anyhow::Result<fn(&crate::mesh::Section) -> String> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    Ok(match ext.as_deref() {
        Some("off") => crate::mesh::section_off,
        Some("obj") => crate::mesh::section_obj,
        Some("stl") => crate::mesh::section_stl,
        _ => anyhow::bail!(
            "{}: the section is written as .off, .obj or .stl; give one of those extensions",
            path.display()
        ),
    })
}

/// Runs `hyperarc slice`.
pub fn run(args: &SliceArgs) -> anyhow::Result<()> {
    if !args.offset.is_finite() {
        anyhow::bail!("--offset {} is not a finite number", args.offset);
    }
    let writer = match &args.output {
        Some(path) => {
            crate::files::check_destination(path)?;
            Some((path, format_of(path)?))
        }
        None => None,
    };
    let rot = args.orientation.rot()?.unwrap_or(Rot4::IDENTITY);
    let mesh = crate::files::load_mesh(&args.mesh)?;
    let s = crate::mesh::section(&mesh, &rot, args.offset)?;
    if let Some((path, format)) = writer {
        if s.faces.is_empty() {
            anyhow::bail!(
                "nothing to write to {}: the section at w = {} has no faces",
                path.display(),
                args.offset
            );
        }
        crate::files::write_atomic(path, format(&s).as_bytes())
            .with_context(|| format!("cannot write the section to {}", path.display()))?;
    }
    let report = Report {
        offset: args.offset,
        vertices: s.vertices.len(),
        edges: s.edges.len(),
        faces: s.faces.len(),
        empty: s.is_empty(),
        w_range: [s.w_range.0, s.w_range.1],
    };
    if args.json {
        return Ok(super::output::line(&serde_json::to_string(&report)?)?);
    }
    if s.is_empty() {
        super::output::line(&format!(
            "the hyperplane w = {} misses {}: after the turn it spans w = {:.4} to {:.4}",
            args.offset,
            mesh.name(),
            s.w_range.0,
            s.w_range.1
        ))?;
    } else {
        super::output::line(&format!(
            "section of {} at w = {}: {} vertices, {} edges, {} faces",
            mesh.name(),
            args.offset,
            report.vertices,
            report.edges,
            report.faces
        ))?;
    }
    if let Some(path) = &args.output {
        super::output::line(&format!("wrote {}", path.display()))?;
    }
    Ok(())
}
