//! `hyperarc render`: a PNG of a scene, offscreen, with no window and no X server.

use std::path::PathBuf;

use anyhow::Context;

use crate::math::Rot4;
use crate::render::HeadlessRender;
use crate::scene::{Palette, ProjectionKind, Scene};

/// Arguments of `hyperarc render`. Flags override the scene file, which overrides the
/// defaults.
#[derive(Debug, clap::Args)]
#[command(
    after_help = "Example:\n  hyperarc render --mesh tesseract --p 0.9659 0 0 0.2588 --q 0.9659 0 0 -0.2588 \
    --width 1920 --height 1080 --projection perspective -o out.png"
)]
pub struct RenderArgs {
    /// The output PNG (written atomically); `render` needs it.
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// A scene file (JSON) as the window saves it.
    #[arg(long)]
    pub scene: Option<PathBuf>,
    /// The mesh: a name (tesseract, 120-cell, …), a diagram like x5o3o3o, a product like
    /// duoprism:5,7, or a .4off / nOFF file.
    #[arg(long)]
    pub mesh: Option<String>,
    /// The orientation: --p/--q or --plane/--angle (else the scene file's).
    #[command(flatten)]
    pub orientation: super::rotation::OrientationArgs,
    /// Image width in pixels.
    #[arg(long, default_value_t = 1280)]
    pub width: u32,
    /// Image height in pixels.
    #[arg(long, default_value_t = 800)]
    pub height: u32,
    /// The 4D → 3D projection.
    #[arg(long, value_parser = super::number::named::<ProjectionKind>())]
    pub projection: Option<ProjectionKind>,
    /// A point on the continuous projection blend: 0 orthographic, 1 perspective, 2
    /// stereographic.
    #[arg(value_parser = super::number::f32_arg, long)]
    pub blend: Option<f32>,
    /// Perspective eye distance along w, in circumradii.
    #[arg(value_parser = super::number::f32_arg, long)]
    pub eye_distance: Option<f32>,
    /// Edge width in pixels.
    #[arg(value_parser = super::number::f32_arg, long)]
    pub edge_width: Option<f32>,
    /// Vertex diameter in pixels.
    #[arg(value_parser = super::number::f32_arg, long)]
    pub vertex_size: Option<f32>,
    /// Face opacity 0..1.
    #[arg(value_parser = super::number::f32_arg, long)]
    pub face_opacity: Option<f32>,
    /// Depth-cue strength 0..1.
    #[arg(value_parser = super::number::f32_arg, long)]
    pub depth_cue: Option<f32>,
    /// Palette for 4D depth.
    #[arg(long, value_parser = super::number::named::<Palette>())]
    pub palette: Option<Palette>,
    /// Flat colours instead of colouring by 4D depth.
    #[arg(long)]
    pub flat: bool,
    /// Do not draw faces.
    #[arg(long)]
    pub no_faces: bool,
    /// Do not draw edges.
    #[arg(long)]
    pub no_edges: bool,
    /// Do not draw vertices.
    #[arg(long)]
    pub no_vertices: bool,
    /// Turn multisampling off.
    #[arg(long)]
    pub no_msaa: bool,
    /// Orthographic 3D camera.
    #[arg(long)]
    pub camera_orthographic: bool,
    /// Camera yaw in degrees.
    #[arg(value_parser = super::number::f32_arg, long, allow_negative_numbers = true)]
    pub yaw: Option<f32>,
    /// Camera pitch in degrees.
    #[arg(value_parser = super::number::f32_arg, long, allow_negative_numbers = true)]
    pub pitch: Option<f32>,
    /// Shrink each cell toward its centroid by this factor (1 = none).
    #[arg(value_parser = super::number::f32_arg, long)]
    pub shrink: Option<f32>,
    /// Hide cells that face away from the 4D eye.
    #[arg(long)]
    pub cull_back: bool,
    /// Colour cells by type (their Wythoffian cell).
    #[arg(long)]
    pub color_by_type: bool,
    /// Hide cells of this type (0-based, as `mesh info` lists them); repeatable.
    #[arg(long)]
    pub hide_type: Vec<u32>,
    /// Camera distance.
    #[arg(value_parser = super::number::f32_arg, long)]
    pub distance: Option<f32>,
    /// Draw the section by the hyperplane w = H after the turn (shows the slice view
    /// unless --view says otherwise).
    #[arg(value_parser = super::number::f32_arg, long, value_name = "H", allow_negative_numbers = true)]
    pub slice: Option<f32>,
    /// The view: the projection, the slice, both side by side (each half the width), or
    /// the net (the projection of the cells unfolded by --fold).
    #[arg(long, value_enum)]
    pub view: Option<super::view_arg::ViewArg>,
    /// The net: its fold, root and tree.
    #[command(flatten)]
    pub net: super::view_arg::NetViewArgs,
    /// The retina: its layers and look.
    #[command(flatten)]
    pub retina: super::view_arg::RetinaArgs,
    /// Draw the hyperplane's trace (the section's outline) in the projection.
    #[arg(long)]
    pub trace: bool,
    /// Colour slice faces by the cell's 4D normal instead of its type or colour.
    #[arg(long)]
    pub slice_by_normal: bool,
    /// Lighting, culling, the 4D-depth window, colouring.
    #[command(flatten)]
    pub look: super::look::LookArgs,
    /// A stereo pair: anaglyph (red left, cyan right, full size), side-by-side (left eye
    /// on the left) or cross-eye (right eye on the left), each eye half the width.
    #[arg(long, value_parser = super::number::named::<crate::scene::stereo::StereoMode>())]
    pub stereo: Option<crate::scene::stereo::StereoMode>,
    /// The angle between the two eyes at the origin, degrees (0 to 20; 4 by default).
    #[arg(value_parser = super::number::f32_arg, long)]
    pub eye_angle: Option<f32>,
}

/// The scene and orientation the arguments describe.
/// `base_style`, when given, replaces the scene's style before the flags apply (a style
/// preset scaled to the mesh).
pub fn scene_from_args(
    args: &RenderArgs,
    base_style: Option<crate::scene::Style>,
) -> anyhow::Result<(Scene, Rot4)> {
    use crate::scene::limits::{
        BLEND, DISTANCE, EDGE_WIDTH, EYE_DISTANCE, PITCH_DEG, SHRINK, UNIT, VERTEX_SIZE, YAW_DEG,
        check,
    };
    // Out-of-range flags are refused, not clamped: the user meant something else.
    for (flag, value, range) in [
        ("--blend", args.blend, BLEND),
        ("--eye-distance", args.eye_distance, EYE_DISTANCE),
        ("--edge-width", args.edge_width, EDGE_WIDTH),
        ("--vertex-size", args.vertex_size, VERTEX_SIZE),
        ("--face-opacity", args.face_opacity, UNIT),
        ("--depth-cue", args.depth_cue, UNIT),
        ("--yaw", args.yaw, YAW_DEG),
        ("--pitch", args.pitch, PITCH_DEG),
        ("--distance", args.distance, DISTANCE),
        ("--shrink", args.shrink, SHRINK),
        ("--slice", args.slice, crate::scene::limits::SLICE_OFFSET),
    ] {
        if let Some(v) = value {
            check(flag, v, &range).map_err(anyhow::Error::msg)?;
        }
    }
    let mut scene = match &args.scene {
        Some(path) => crate::files::load_scene(path)?,
        None => Scene::default(),
    };
    if let Some(m) = &args.mesh {
        scene.mesh.clone_from(m);
    }
    if let Some(s) = base_style {
        scene.style = s;
    }
    let rot = match args.orientation.rot()? {
        Some(r) => r,
        None => scene.orientation.rot()?,
    };
    scene.orientation = rot.into();
    if let Some(kind) = args.projection {
        scene.projection = scene.projection.with_kind(kind);
    }
    set(&mut scene.projection.blend, args.blend);
    set(&mut scene.projection.eye_distance, args.eye_distance);
    let st = &mut scene.style;
    set(&mut st.edge_width, args.edge_width);
    set(&mut st.vertex_size, args.vertex_size);
    set(&mut st.face_opacity, args.face_opacity);
    set(&mut st.depth_cue, args.depth_cue);
    if let Some(p) = args.palette {
        st.palette = p;
    }
    st.color_by_w &= !args.flat;
    st.faces &= !args.no_faces;
    st.edges &= !args.no_edges;
    st.vertices &= !args.no_vertices;
    st.msaa &= !args.no_msaa;
    set(&mut st.cells.shrink, args.shrink);
    st.cells.cull_back |= args.cull_back;
    st.cells.color_by_type |= args.color_by_type;
    for &t in &args.hide_type {
        if t >= 32 {
            anyhow::bail!("--hide-type takes a cell type from 0 to 31, got {t}");
        }
        st.cells.hidden_types |= 1 << t;
    }
    scene.camera.orthographic |= args.camera_orthographic;
    set(&mut scene.camera.yaw_deg, args.yaw);
    set(&mut scene.camera.pitch_deg, args.pitch);
    set(&mut scene.camera.distance, args.distance);
    let slice = &mut scene.slice;
    if let Some(h) = args.slice {
        slice.offset = h;
        slice.mode = crate::scene::ViewMode::Slice;
    }
    slice.trace |= args.trace;
    if args.slice_by_normal {
        slice.color = crate::scene::SliceColor::Normal;
    }
    args.net.apply(args.view, &mut scene)?;
    args.retina.apply(&mut scene)?;
    args.look.apply(&mut scene.style)?;
    Ok((scene.sanitized(), rot))
}

fn set<T: Copy>(slot: &mut T, value: Option<T>) {
    if let Some(v) = value {
        *slot = v;
    }
}

/// Refuses a `--hide-type` the mesh has no cells of.
fn check_hidden_types(types: &[u32], mesh: &crate::mesh::Mesh4) -> anyhow::Result<()> {
    let n = mesh.cell_type_names().len();
    for &t in types {
        if n == 0 {
            anyhow::bail!(
                "--hide-type {t}: {} has no cell types to hide (its cells are not typed)",
                mesh.name()
            );
        }
        if t as usize >= n {
            anyhow::bail!(
                "--hide-type {t}: {} has {n} cell type{} ({})",
                mesh.name(),
                if n == 1 { "" } else { "s" },
                if n == 1 {
                    "0 only".to_owned()
                } else {
                    format!("0 to {}", n - 1)
                }
            );
        }
    }
    Ok(())
}

/// Renders and saves the PNG, printing where.
pub fn run(args: &RenderArgs) -> anyhow::Result<()> {
    let Some(output) = &args.output else {
        anyhow::bail!("give the picture to write: -o FILE.png");
    };
    // Before any work: a destination that is a device, a FIFO or a folder is refused, and
    // so is a name that promises another format than the PNG written.
    crate::files::check_destination(output)?;
    let is_png = output
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("png"));
    if !is_png {
        anyhow::bail!(
            "{}: render writes a PNG picture; give a file name ending in .png",
            output.display()
        );
    }
    let size = [args.width, args.height];
    use crate::scene::stereo::{self, StereoMode};
    let mode = args.stereo.unwrap_or_default();
    let angle = args.eye_angle.unwrap_or(stereo::DEFAULT_EYE_ANGLE_DEG);
    if !stereo::EYE_ANGLE_DEG.contains(&angle) {
        anyhow::bail!(
            "--eye-angle takes 0 to 20 degrees, got {}",
            crate::scene::limits::shown_number(f64::from(angle))
        );
    }
    if matches!(mode, StereoMode::SideBySide | StereoMode::CrossEye)
        && (args.width < 2 || args.width % 2 == 1)
    {
        let name = if mode == StereoMode::SideBySide {
            "side-by-side"
        } else {
            "cross-eye"
        };
        let w = args.width;
        anyhow::bail!(
            "--stereo {name} needs an even --width of 2 or more (each eye gets half), got {w}{}",
            if w > 2 {
                format!(": use {} or {}", w - 1, w + 1)
            } else {
                String::new()
            }
        );
    }
    // Side by side, each eye has half the width.
    let eye_size = match mode {
        StereoMode::SideBySide | StereoMode::CrossEye => [args.width / 2, args.height],
        _ => size,
    };
    let (scene, rot, mesh) = framed_scene(args, eye_size)?;
    let renderer = HeadlessRender::new(scene.style.msaa, &mesh)?;
    for n in renderer.notes() {
        super::output::note(&format!("note: {n}"));
    }
    let eye = |right: bool| {
        let mut view = scene.view();
        view.camera = stereo::eye_camera(&scene.camera, angle, right);
        renderer
            .render(&view, &rot, eye_size)
            .context("rendering failed")
    };
    let pixels = match mode {
        StereoMode::Off => renderer
            .render(&scene.view(), &rot, size)
            .context("rendering failed")?,
        StereoMode::Anaglyph => stereo::anaglyph(&eye(false)?, &eye(true)?)
            .context("the eyes' pictures differ in size")?,
        StereoMode::SideBySide => stereo::side_by_side(&eye(false)?, &eye(true)?, eye_size)
            .context("the eyes' pictures differ in size")?,
        StereoMode::CrossEye => stereo::side_by_side(&eye(true)?, &eye(false)?, eye_size)
            .context("the eyes' pictures differ in size")?,
    };
    crate::files::save_png(output, size, &pixels)?;
    super::output::line(&format!(
        "wrote {} ({}×{}, {})",
        output.display(),
        size[0],
        size[1],
        renderer.gpu.describe()
    ))?;
    Ok(())
}

/// The scene, orientation and mesh the flags describe, the camera framed for a picture of
/// `size` as the window frames it (unless a distance was given, by flag or scene file):
/// what `render` draws and `pick` points into.
pub fn framed_scene(
    args: &RenderArgs,
    size: [u32; 2],
) -> anyhow::Result<(Scene, Rot4, crate::mesh::Mesh4)> {
    let (scene, rot) = scene_from_args(args, None)?;
    let mesh = match (&args.scene, &args.mesh) {
        (Some(file), None) => crate::files::load_mesh(&scene.mesh)
            .with_context(|| format!("the mesh of scene file {}", file.display()))?,
        _ => crate::files::load_mesh(&scene.mesh)?,
    };
    check_hidden_types(&args.hide_type, &mesh)?;
    let mesh = match crate::scene::net::shown_mesh(&mesh, &scene.net)? {
        Some(net) => net,
        None => mesh,
    };
    let marks = &scene.style.marks;
    let mesh = mesh.with_cell_marks(&marks.hidden, &marks.highlighted);
    // Without a scene file's style, the style is a preset's defaults for this mesh.
    let (mut scene, rot) = if args.scene.is_none() || args.look.style.is_some() {
        let preset = args.look.style.unwrap_or_else(|| {
            crate::scene::StylePreset::default_for(crate::scene::MeshSize::of(&mesh))
        });
        scene_from_args(
            args,
            Some(preset.style_for(crate::scene::MeshSize::of(&mesh))),
        )?
    } else {
        (scene, rot)
    };
    if args.scene.is_none() && args.distance.is_none() {
        scene.camera.distance = crate::scene::framing::framed_distance(
            &mesh,
            &rot,
            &scene.projection,
            &scene.camera,
            size[0] as f32 / size[1].max(1) as f32,
        );
    }
    let mesh = if scene.style.color_by_orbit {
        mesh.orbit_colored().0
    } else {
        mesh
    };
    Ok((scene, rot, mesh))
}
