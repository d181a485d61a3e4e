//! `hyperarc center`: the orientation that brings one element of a mesh (a cell, face,
//! edge or vertex) to the 4D eye, MagicCube4D's Ctrl-click: the shortest turn from the
//! given orientation, a simple rotation in the plane of the element's rotated centre and
//! +w, that lands the centre on +w.

use anyhow::bail;
use serde::Serialize;

use crate::math::QuatWxyz;
use crate::scene::pick::{self, Element};

/// Arguments of `hyperarc center`.
#[derive(Debug, clap::Args)]
#[command(
    after_help = "Examples:\n  hyperarc center --mesh 120-cell --cell 7 --json\n  \
    hyperarc center --mesh tesseract --vertex 0 --p 1 0 0 0 --q 1 0 0 0 --json"
)]
pub struct CenterArgs {
    /// The mesh: a name, diagram, product or file.
    #[arg(long, default_value = "tesseract")]
    pub mesh: String,
    /// The cell to bring to the eye (cells in 4OFF order).
    #[arg(long)]
    pub cell: Option<usize>,
    /// The face (faces in 4OFF order).
    #[arg(long)]
    pub face: Option<usize>,
    /// The edge (edges in the mesh's order, as `mesh info` counts them).
    #[arg(long)]
    pub edge: Option<usize>,
    /// The vertex (vertices in 4OFF order).
    #[arg(long)]
    pub vertex: Option<usize>,
    /// The orientation to turn from: --p/--q or --plane/--angle (the identity when neither).
    #[command(flatten)]
    pub orientation: super::rotation::OrientationArgs,
    /// Print exactly one JSON object: {"p","q","angle_deg","element","index"}.
    #[arg(long)]
    pub json: bool,
}

#[derive(Serialize)]
struct Report {
    p: QuatWxyz,
    q: QuatWxyz,
    angle_deg: f64,
    element: &'static str,
    index: usize,
}

/// The one element the flags name.
fn element(args: &CenterArgs) -> anyhow::Result<Element> {
    let given: Vec<Element> = [
        args.cell.map(Element::Cell),
        args.face.map(Element::Face),
        args.edge.map(Element::Edge),
        args.vertex.map(Element::Vertex),
    ]
    .into_iter()
    .flatten()
    .collect();
    match given.as_slice() {
        [e] => Ok(*e),
        [] => bail!("name the element: one of --cell I, --face I, --edge I or --vertex I"),
        _ => bail!("name one element: give only one of --cell, --face, --edge and --vertex"),
    }
}

/// Prints the orientation that brings the element to the eye.
pub fn run(args: &CenterArgs) -> anyhow::Result<()> {
    let e = element(args)?;
    let rot = args
        .orientation
        .rot()?
        .unwrap_or(crate::math::Rot4::IDENTITY);
    let mesh = crate::files::load_mesh(&args.mesh)?;
    let (turn, angle_deg) = pick::turn_to_eye(&mesh, e, &rot)?;
    let to = turn * rot;
    let report = Report {
        p: to.p().into(),
        q: to.q().into(),
        angle_deg,
        element: e.kind(),
        index: e.index(),
    };
    if args.json {
        super::output::line(&serde_json::to_string(&report)?)?;
    } else {
        let p = report.p;
        let q = report.q;
        super::output::text(&format!(
            "{} {} of {}: turn {angle_deg:.3}° to\n  p = ({:+.6}, {:+.6}, {:+.6}, {:+.6})\n  \
             q = ({:+.6}, {:+.6}, {:+.6}, {:+.6})\n",
            e.kind(),
            e.index(),
            mesh.name(),
            p.w,
            p.x,
            p.y,
            p.z,
            q.w,
            q.x,
            q.y,
            q.z
        ))?;
    }
    Ok(())
}
