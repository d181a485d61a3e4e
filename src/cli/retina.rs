//! `hyperarc retina`: which cell the GPU's retina holds at given retina points (for tests
//! and scripts), and the voxel size. The retina is cut into layers along view3's z, each
//! a square grid of texels over the projected object.

use std::path::PathBuf;

use anyhow::{Context, bail};
use serde::Serialize;

use crate::scene::retina::{self, Layering, RetinaSettings};
use crate::scene::{Projection4, ProjectionKind, Scene, ViewMode};

/// Points a file may list at most.
pub const MAX_POINTS: usize = 1_000_000;

/// Texels across a layer, default and range.
const GRID: std::ops::RangeInclusive<u32> = 16..=2048;

/// Arguments of `hyperarc retina`.
#[derive(Debug, clap::Args)]
#[command(after_help = "Example:\n  echo '[[0,0,0],[0.2,0.1,0]]' > pts.json\n  \
    hyperarc retina --mesh tesseract --plane xw --angle 30 --points pts.json --json")]
pub struct RetinaArgs {
    /// The mesh: a name, diagram, product or file with cells.
    #[arg(long, default_value = "tesseract")]
    pub mesh: String,
    /// The orientation: --p/--q or --plane/--angle (the identity when neither).
    #[command(flatten)]
    pub orientation: super::rotation::OrientationArgs,
    /// The 4D → 3D projection.
    #[arg(long, value_parser = super::number::named::<ProjectionKind>())]
    pub projection: Option<ProjectionKind>,
    /// The perspective eye's distance along w, in circumradii.
    #[arg(long, value_parser = super::number::f32_arg)]
    pub eye_distance: Option<f32>,
    /// Layers along z (2 to 256).
    #[arg(long, default_value_t = retina::DEFAULT_LAYERS)]
    pub layers: u32,
    /// Texels across each layer (16 to 2048).
    #[arg(long, default_value_t = 256)]
    pub grid: u32,
    /// A JSON list of [x, y, z] retina points.
    #[arg(long)]
    pub points: PathBuf,
    /// Print exactly one JSON object: {"cells": [id or null, …], "voxel": [dx, dy, dz]}.
    #[arg(long)]
    pub json: bool,
}

#[derive(Serialize)]
struct Report {
    cells: Vec<Option<u32>>,
    voxel: [f32; 3],
}

/// Reads the points file: a list of finite [x, y, z].
fn read_points(path: &std::path::Path) -> anyhow::Result<Vec<glam::Vec3>> {
    let text = crate::files::read_text(path, "points file", crate::files::MAX_DOCUMENT_BYTES)?;
    let raw: Vec<[f64; 3]> = serde_json::from_str(&text)
        .with_context(|| format!("{} is not a JSON list of [x, y, z] points", path.display()))?;
    if raw.len() > MAX_POINTS {
        bail!(
            "{} lists {} points; at most {MAX_POINTS} are read",
            path.display(),
            raw.len()
        );
    }
    raw.iter()
        .enumerate()
        .map(|(i, p)| {
            let v = glam::DVec3::from_array(*p).as_vec3();
            if v.is_finite() {
                Ok(v)
            } else {
                bail!("point {i} of {} is not finite: {p:?}", path.display())
            }
        })
        .collect()
}

/// Prints the GPU retina's cell at each point.
pub fn run(args: &RetinaArgs) -> anyhow::Result<()> {
    RetinaSettings {
        layers: args.layers,
        boundaries: false,
    }
    .validate("--")
    .map_err(anyhow::Error::msg)?;
    if !GRID.contains(&args.grid) {
        bail!(
            "--grid {} is outside its range {}..={}",
            args.grid,
            GRID.start(),
            GRID.end()
        );
    }
    let points = read_points(&args.points)?;
    let rot = args
        .orientation
        .rot()?
        .unwrap_or(crate::math::Rot4::IDENTITY);
    let mesh = crate::files::load_mesh(&args.mesh)?;
    if mesh.cells().is_empty() {
        bail!(
            "{} has no cells, so its retina shows nothing: the retina shows cells",
            mesh.name()
        );
    }
    let mut scene = Scene::default();
    scene.slice.mode = ViewMode::Retina;
    let mut projection = Projection4::default();
    if let Some(kind) = args.projection {
        projection = projection.with_kind(kind);
    }
    if let Some(d) = args.eye_distance {
        projection.eye_distance = d;
    }
    projection.validate("--").map_err(anyhow::Error::msg)?;
    scene.projection = projection;
    let extent = retina::extent(&mesh, &rot, &projection);
    let layering = Layering::along(glam::Vec3::Z, extent, args.layers);
    let renderer = crate::render::HeadlessRender::new(false, &mesh)?;
    let ids = renderer.retina_cells(&scene.view(), &rot, &layering, args.grid, extent)?;
    let texel = 2.0 * extent / args.grid as f32;
    let cells = points
        .iter()
        .map(|p| {
            let layer = layering.layer_of(*p)?;
            let col = ((p.x + extent) / texel).floor();
            let row = ((extent - p.y) / texel).floor();
            let g = args.grid as f32;
            if !(0.0..g).contains(&col) || !(0.0..g).contains(&row) {
                return None;
            }
            let id = ids[layer as usize][row as usize * args.grid as usize + col as usize];
            id.checked_sub(1)
        })
        .collect();
    let report = Report {
        cells,
        voxel: [texel, texel, layering.step],
    };
    if args.json {
        super::output::line(&serde_json::to_string(&report)?)?;
    } else {
        let seen = report.cells.iter().filter(|c| c.is_some()).count();
        super::output::text(&format!(
            "{} of {} points see a cell; voxel {} × {} × {}\n",
            seen,
            report.cells.len(),
            report.voxel[0],
            report.voxel[1],
            report.voxel[2]
        ))?;
    }
    Ok(())
}
