//! `hyperarc animate`: render an animation file to PNG frames, a GIF or an MP4, offscreen.

use std::path::PathBuf;

use anyhow::Context;

use crate::files::{ExportOptions, ExportTarget};
use crate::scene::Scene;

/// Arguments of `hyperarc animate`.
#[derive(Debug, clap::Args)]
#[command(
    group = clap::ArgGroup::new("target").required(true).args(["out", "gif", "mp4"]),
    after_help = "Examples:\n  hyperarc animate assets/tour.anim.json --fps 30 --width 1920 --height 1080 --out frames/\n  \
    hyperarc animate assets/tour.anim.json --gif tour.gif --width 480 --height 300"
)]
pub struct AnimateArgs {
    /// The animation file (JSON).
    pub file: PathBuf,
    /// Frames per second.
    #[arg(value_parser = super::number::f64_arg, long, default_value_t = 30.0)]
    pub fps: f64,
    /// Frame width in pixels.
    #[arg(long, default_value_t = 1280)]
    pub width: u32,
    /// Frame height in pixels.
    #[arg(long, default_value_t = 800)]
    pub height: u32,
    /// Write numbered PNGs (frame_00000.png, …) into this folder.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Write one looping animated GIF.
    #[arg(long)]
    pub gif: Option<PathBuf>,
    /// Write an MP4 with ffmpeg (which must be installed).
    #[arg(long)]
    pub mp4: Option<PathBuf>,
    /// The mesh, overriding the file's (a name, diagram or file).
    #[arg(long)]
    pub mesh: Option<String>,
    /// No progress bar.
    #[arg(long, short)]
    pub quiet: bool,
    /// The view to export: the projection, the slice, both side by side, or the net
    /// (else the animation file's, else the projection; keys with a fold show the net).
    #[arg(long, value_enum)]
    pub view: Option<super::view_arg::ViewArg>,
    /// The net: its fold (where keys set none), root and tree.
    #[command(flatten)]
    pub net: super::view_arg::NetViewArgs,
    /// The retina: its layers and look.
    #[command(flatten)]
    pub retina: super::view_arg::RetinaArgs,
    /// Draw the hyperplane's trace in the projection.
    #[arg(long)]
    pub trace: bool,
    /// Lighting, culling, the 4D-depth window, colouring.
    #[command(flatten)]
    pub look: super::look::LookArgs,
    /// With --out: write into a folder that already holds files (frames of the same names
    /// are replaced; others stay).
    #[arg(long)]
    pub force: bool,
}

/// Runs `hyperarc animate`.
pub fn run(args: &AnimateArgs) -> anyhow::Result<()> {
    for file in [&args.gif, &args.mp4].into_iter().flatten() {
        crate::files::check_destination(file)?;
    }
    let anim = crate::files::load_animation(&args.file)?;
    let mut scene = crate::files::animation_scene(&anim, &Scene::default());
    if let Some(m) = &args.mesh {
        scene.mesh.clone_from(m);
    }
    args.net.apply(args.view, &mut scene)?;
    args.retina.apply(&mut scene)?;
    scene.slice.trace |= args.trace;
    let mesh = if args.mesh.is_some() {
        crate::files::load_mesh(&scene.mesh)?
    } else {
        crate::files::load_mesh(&scene.mesh)
            .with_context(|| format!("the mesh of animation file {}", args.file.display()))?
    };
    if let Some(p) = args.look.style {
        scene.style = p.style_for(crate::scene::MeshSize::of(&mesh));
    }
    args.look.apply(&mut scene.style)?;
    let target = match (&args.out, &args.gif, &args.mp4) {
        (Some(d), _, _) => ExportTarget::Frames(d.clone()),
        (_, Some(g), _) => ExportTarget::Gif(g.clone()),
        (_, _, Some(m)) => ExportTarget::Mp4(m.clone()),
        _ => anyhow::bail!("give one of --out DIR, --gif FILE or --mp4 FILE"),
    };
    let opts = ExportOptions {
        fps: args.fps,
        size: [args.width, args.height],
        target,
        force: args.force,
    };
    let bar = if args.quiet {
        indicatif::ProgressBar::hidden()
    } else {
        indicatif::ProgressBar::new(0)
    };
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{msg} [{bar:40}] {pos}/{len} frames, {elapsed} (eta {eta})",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar())
        .progress_chars("=> "),
    );
    bar.set_message("rendering");
    let summary =
        crate::files::export_animation(&anim, &mesh, &scene, &opts, &mut |done, total| {
            bar.set_length(total as u64);
            bar.set_position(done as u64);
            true
        })?;
    bar.finish_and_clear();
    let [w, h] = [args.width, args.height];
    // H.264's 4:2:0 needs even sizes: ffmpeg pads the frames (see `Sink::open`).
    let size = match opts.target {
        ExportTarget::Mp4(_) if w % 2 == 1 || h % 2 == 1 => format!(
            "{}×{}, padded from {w}×{h} to even sizes for H.264",
            w.next_multiple_of(2),
            h.next_multiple_of(2)
        ),
        _ => format!("{w}×{h}"),
    };
    super::output::line(&format!(
        "wrote {} frames to {} ({size}, {} fps)",
        summary.frames,
        opts.target.path().display(),
        crate::scene::limits::shown_number(args.fps)
    ))?;
    Ok(())
}
