//! `hyperarc pick`: what a picture drawn as `render` would draw it shows at one pixel (a
//! vertex, edge, face or cell), for scripts and tests: the CPU twin the window's clicks use.
//! With `--gpu` it also reads the GPU's id pass at that pixel (the front-most face, drawn
//! through a one-pixel scissor) beside the twin's front-most face, to check one against
//! the other.

use serde::Serialize;

use crate::scene::pick;

/// Arguments of `hyperarc pick`: the pixel, and `render`'s options (without `-o`).
#[derive(Debug, clap::Args)]
#[command(
    after_help = "Example:\n  hyperarc pick --mesh 24-cell --plane xw --angle 20 --width 640 --height 480 \
    --x 320 --y 240 --json"
)]
pub struct PickArgs {
    /// The pixel's column, 0 at the left.
    #[arg(long)]
    pub x: u32,
    /// The pixel's row, 0 at the top.
    #[arg(long)]
    pub y: u32,
    /// Print exactly one JSON object: {"kind","index","facts"} (with `--gpu`, also
    /// "gpu": {"face","twin_face"}).
    #[arg(long)]
    pub json: bool,
    /// Also read the front-most face at the pixel from the GPU's id pass, beside the CPU
    /// twin's (needs a GPU adapter).
    #[arg(long)]
    pub gpu: bool,
    /// The picture, as `render` takes it.
    #[command(flatten)]
    pub render: super::render::RenderArgs,
}

#[derive(Serialize)]
struct Report {
    kind: &'static str,
    index: Option<usize>,
    facts: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    gpu: Option<GpuCheck>,
}

/// The front-most face at the pixel, by the GPU's id pass and by the CPU twin.
#[derive(Serialize)]
struct GpuCheck {
    face: Option<usize>,
    twin_face: Option<usize>,
}

/// Prints what is drawn at the pixel.
pub fn run(args: &PickArgs) -> anyhow::Result<()> {
    let size = [args.render.width, args.render.height];
    if args.x >= size[0] || args.y >= size[1] {
        anyhow::bail!(
            "--x {} --y {} is outside the {}×{} picture: x is 0 to {}, y 0 to {}",
            args.x,
            args.y,
            size[0],
            size[1],
            size[0].saturating_sub(1),
            size[1].saturating_sub(1)
        );
    }
    if args
        .render
        .stereo
        .is_some_and(|s| s != crate::scene::stereo::StereoMode::Off)
    {
        anyhow::bail!("pick points into one picture: leave --stereo out");
    }
    let (scene, rot, mesh) = super::render::framed_scene(&args.render, size)?;
    // The pixel's centre.
    let at = glam::Vec2::new(args.x as f32 + 0.5, args.y as f32 + 0.5);
    let view = scene.view();
    let hit = pick::pick(&mesh, &rot, &view, size, 1.0, at);
    let gpu = if args.gpu {
        let r = crate::render::HeadlessRender::new(false, &mesh)?;
        let ids = r.face_ids(&view, &rot, size, [args.x, args.y, 1, 1])?;
        Some(GpuCheck {
            face: ids.first().copied().flatten(),
            twin_face: pick::front_face_at(&mesh, &rot, &view, size, at),
        })
    } else {
        None
    };
    let report = match hit {
        Some(e) => Report {
            kind: e.kind(),
            index: Some(e.index()),
            facts: crate::scene::pick_facts::describe(&mesh, e).ok(),
            gpu,
        },
        None => Report {
            kind: "none",
            index: None,
            facts: None,
            gpu,
        },
    };
    if args.json {
        super::output::line(&serde_json::to_string(&report)?)?;
    } else {
        super::output::line(report.facts.as_deref().unwrap_or("none: the background"))?;
        if let Some(g) = &report.gpu {
            let name = |f: Option<usize>| f.map_or("none".to_owned(), |f| format!("face {f}"));
            super::output::line(&format!(
                "front-most face: {} by the GPU's id pass, {} by the CPU twin",
                name(g.face),
                name(g.twin_face)
            ))?;
        }
    }
    Ok(())
}
