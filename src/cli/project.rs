//! `hyperarc project`: the mesh as the projection draws it, in the 3D space before the
//! camera: vertices, and edges as polylines (curved arcs in stereographic), as JSON.

use anyhow::Context;
use serde::Serialize;

use crate::math::Rot4;
use crate::scene::ProjectionKind;
use crate::scene::curve;

/// Arguments of `hyperarc project`.
#[derive(Debug, clap::Args)]
#[command(
    after_help = "Examples:\n  hyperarc project --mesh 24-cell --projection stereographic \
    --json\n  hyperarc project --mesh tesseract --plane xw --angle 30 --blend 1.5 --segments 8 --json"
)]
pub struct ProjectArgs {
    /// The mesh: a name, diagram, product or file.
    #[arg(long, default_value = "tesseract")]
    pub mesh: String,
    /// The orientation: --p/--q or --plane/--angle (the identity when neither).
    #[command(flatten)]
    pub orientation: super::rotation::OrientationArgs,
    /// The projection's named point (perspective when neither this nor --blend is given).
    #[arg(long, value_parser = super::number::named::<ProjectionKind>())]
    pub projection: Option<ProjectionKind>,
    /// The projection blend, 0 (orthographic) to 2 (stereographic).
    #[arg(value_parser = super::number::f32_arg, long)]
    pub blend: Option<f32>,
    /// The perspective eye's distance along w, in circumradii.
    #[arg(value_parser = super::number::f32_arg, long)]
    pub eye_distance: Option<f32>,
    /// Segments a curved edge, 1 to 1024 (default: what the viewer draws at most for this
    /// mesh); straight edges are always one.
    #[arg(long)]
    pub segments: Option<u32>,
    /// Print the JSON: {"mesh","projection","vertices","edges","edge_of"}.
    #[arg(long)]
    pub json: bool,
    /// Write the projected model as closed 3D shells: .obj (with a .mtl beside it), .stl
    /// or .glb; edges as tubes, vertices as spheres, in the JSON's units.
    #[arg(short, long)]
    pub output: Option<std::path::PathBuf>,
    /// The tubes' radius, in the model's units.
    #[arg(value_parser = super::number::f32_arg, long, default_value_t = 0.02)]
    pub tube_radius: f32,
    /// The vertex spheres' radius (0 leaves them out).
    #[arg(value_parser = super::number::f32_arg, long, default_value_t = 0.045)]
    pub vertex_radius: f32,
}

#[derive(Serialize)]
struct Report<'a> {
    mesh: &'a str,
    projection: ProjectionReport,
    vertices: Vec<Option<[f32; 3]>>,
    edges: Vec<Vec<[f32; 3]>>,
    /// For each entry of `edges`, the mesh edge it belongs to (a clipped edge has several
    /// pieces, a wholly clipped one none).
    edge_of: Vec<usize>,
}

#[derive(Serialize)]
struct ProjectionReport {
    blend: f32,
    eye_distance: f32,
    k: f32,
    curvature: f32,
    curved: bool,
    segments: u32,
}

/// The most points the projection may hold (vertices and every edge's polyline): about
/// 140 MB of JSON, or 48 MB of model before its tubes. The JSON and the model files share
/// it, and it is checked before anything is built.
pub const MAX_POINTS: usize = 4_000_000;

/// Refuses a projection whose points would pass [`MAX_POINTS`], naming the most segments
/// that fit.
fn check_points(edges: usize, vertices: usize, curved: bool, segments: u32) -> anyhow::Result<()> {
    let per_edge = if curved { segments as usize + 1 } else { 2 };
    let points = edges.saturating_mul(per_edge).saturating_add(vertices);
    if points <= MAX_POINTS {
        return Ok(());
    }
    let fit = (MAX_POINTS.saturating_sub(vertices) / edges.max(1)).saturating_sub(1);
    if curved && fit >= 1 {
        anyhow::bail!(
            "the projection would hold {points} points ({edges} edges of {segments} segments), \
             more than the {MAX_POINTS} allowed; --segments {fit} or fewer fits this mesh"
        );
    }
    anyhow::bail!(
        "the projection would hold {points} points, more than the {MAX_POINTS} allowed, \
         even with straight edges: this mesh is too large to project"
    );
}

/// Runs `hyperarc project`.
pub fn run(args: &ProjectArgs) -> anyhow::Result<()> {
    use crate::scene::limits::{BLEND, EYE_DISTANCE, check};
    let mut projection = crate::scene::Projection4::default();
    if let Some(kind) = args.projection {
        projection = projection.with_kind(kind);
    }
    if let Some(b) = args.blend {
        check("--blend", b, &BLEND).map_err(anyhow::Error::msg)?;
        projection.blend = b;
    }
    if let Some(d) = args.eye_distance {
        check("--eye-distance", d, &EYE_DISTANCE).map_err(anyhow::Error::msg)?;
        projection.eye_distance = d;
    }
    if let Some(n) = args.segments
        && !(1..=1024).contains(&n)
    {
        anyhow::bail!("--segments takes 1 to 1024, got {n}");
    }
    if let Some(path) = &args.output {
        crate::files::check_destination(path)?;
    }
    let rot = args.orientation.rot()?.unwrap_or(Rot4::IDENTITY);
    let mesh = crate::files::load_mesh(&args.mesh)?;
    let on_sphere = mesh.on_sphere(curve::ON_SPHERE_TOLERANCE);
    let c = curve::curvature(&projection);
    let sub = curve::Subdivision::for_mesh(c, on_sphere, mesh.edges().len(), mesh.triangle_count());
    let segments = args.segments.unwrap_or(sub.edge_segments);
    let curved = on_sphere && c > 0.0;
    check_points(mesh.edges().len(), mesh.vertices().len(), curved, segments)?;
    let model = curve::projected_model(&mesh, &rot, &projection, segments);
    let (mut edges, mut edge_of) = (Vec::new(), Vec::new());
    for (i, pieces) in model.edges.iter().enumerate() {
        for piece in pieces {
            edges.push(piece.iter().map(|p| p.to_array()).collect());
            edge_of.push(i);
        }
    }
    let report = Report {
        mesh: mesh.name(),
        projection: ProjectionReport {
            blend: projection.blend,
            eye_distance: projection.eye_distance,
            k: projection.k(),
            curvature: if curved { c } else { 0.0 },
            curved,
            segments: if curved { segments } else { 1 },
        },
        vertices: model
            .vertices
            .iter()
            .map(|v| v.map(|p| p.to_array()))
            .collect(),
        edges,
        edge_of,
    };
    if let Some(path) = &args.output {
        let style = crate::scene::Style::default();
        let opts = crate::scene::model3::ModelOptions {
            tube_radius: args.tube_radius,
            sphere_radius: args.vertex_radius,
            edge_color: style.edge_color,
            vertex_color: style.vertex_color,
        };
        let m = crate::scene::model3::model3(&model, &opts)?;
        let written = crate::files::write_model(path, &m)
            .with_context(|| format!("cannot write the model to {}", path.display()))?;
        let names: Vec<String> = written.iter().map(|p| p.display().to_string()).collect();
        let line = format!(
            "wrote {} ({} triangles, {} parts)",
            names.join(" and "),
            m.triangles.len(),
            m.parts.len()
        );
        if args.json {
            super::output::note(&line);
        } else {
            super::output::line(&line)?;
        }
    }
    if args.json || args.output.is_none() {
        super::output::line(&serde_json::to_string(&report)?)?;
    }
    Ok(())
}
