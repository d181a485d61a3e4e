//! Curved edges in the stereographic projection, the CPU twin (`scene::curve`) against
//! independent geometry and against the GPU's pixels, and framing (`scene::framing`)
//! against the camera's own clip maths and the rendered picture's border.

use crate::common;

use glam::{Vec3, Vec4};
use hyperarc::math::{Plane, Rot4};
use hyperarc::mesh::{self, Mesh4};
use hyperarc::render::HeadlessRender;
use hyperarc::scene::curve::{self, Subdivision};
use hyperarc::scene::framing;
use hyperarc::scene::{Camera3, Projection4, ProjectionKind, Scene};

const W: u32 = 400;
const H: u32 = 300;

fn plane(p: Plane, deg: f64) -> Rot4 {
    Rot4::from_plane_angle(p, deg.to_radians()).expect("finite")
}

fn generic() -> Rot4 {
    plane(Plane::Xw, 25.0) * plane(Plane::Yz, 40.0) * plane(Plane::Zw, 15.0)
}

fn stereographic() -> Projection4 {
    Projection4::default().with_kind(ProjectionKind::Stereographic)
}

/// The inverse of stereographic projection from the pole (0, 0, 0, 1): the point of the
/// unit 3-sphere that projects to `p`.
fn lift(p: Vec3) -> Vec4 {
    let s = p.length_squared();
    (p * 2.0 / (1.0 + s)).extend((s - 1.0) / (s + 1.0))
}

/// Distance from `x` to the plane through the origin spanned by `a` and `b`.
fn off_plane(x: Vec4, a: Vec4, b: Vec4) -> f32 {
    let e1 = a.normalize();
    let e2 = (b - e1 * b.dot(e1)).normalize();
    (x - e1 * x.dot(e1) - e2 * x.dot(e2)).length()
}

/// Every polyline point of every edge of two polytopes, seen stereographically and lifted
/// back to S³ by the inverse map, lies on the great circle through the edge's ends.
#[test]
fn stereographic_polylines_lie_on_great_circles() {
    let proj = stereographic();
    let rot = generic();
    let mut checked = 0;
    for name in ["24-cell", "120-cell", "5-cell"] {
        let m = mesh::builtin(name).expect("mesh");
        assert!(
            m.on_sphere(curve::ON_SPHERE_TOLERANCE),
            "{name} lies on a sphere"
        );
        let scale = 1.0 / m.circumradius();
        let world = |i: u32| rot.rotate_f32(m.vertices()[i as usize] * scale);
        for &[i, j] in m.edges() {
            let (a, b) = (world(i), world(j));
            for x in curve::edge_polyline(a, b, 16, curve::curvature(&proj)) {
                let Some(p) = proj.view3_from_world4(x) else {
                    continue;
                };
                let back = lift(p);
                assert!((back.length() - 1.0).abs() < 1e-5, "{name}: on S³");
                assert!(
                    off_plane(back, a, b) < 1e-5,
                    "{name}: {back} off the arc of {a}, {b}"
                );
                checked += 1;
            }
        }
    }
    assert!(checked > 20_000, "{checked} points");
}

/// In perspective the polylines are straight, and the subdivision is one segment.
#[test]
fn perspective_polylines_are_straight() {
    let proj = Projection4::default().with_kind(ProjectionKind::Perspective);
    assert_eq!(curve::curvature(&proj), 0.0);
    let m = mesh::builtin("24-cell").expect("mesh");
    let rot = generic();
    let world = |i: u32| rot.rotate_f32(m.vertices()[i as usize] / m.circumradius());
    for &[i, j] in m.edges() {
        let pts: Vec<Vec3> = curve::edge_polyline(world(i), world(j), 8, 0.0)
            .into_iter()
            .map(|x| proj.view3_from_world4(x).expect("in front of the eye"))
            .collect();
        let (first, last) = (pts[0], pts[8]);
        for p in &pts {
            let off = (*p - first).cross(last - first).length() / (last - first).length();
            assert!(off < 1e-5, "straight: {off}");
        }
    }
    assert_eq!(
        Subdivision::for_mesh(0.0, true, m.edges().len(), 96),
        Subdivision::STRAIGHT
    );
}

/// The blend bends chords continuously; meshes off a sphere, and straight projections,
/// are never subdivided; budgets hold for big meshes.
#[test]
fn curvature_follows_the_blend_and_the_budget() {
    let at = |blend| {
        curve::curvature(&Projection4 {
            blend,
            ..Projection4::default()
        })
    };
    assert_eq!((at(0.0), at(1.0), at(1.5), at(2.0)), (0.0, 0.0, 0.5, 1.0));
    // Two radii: not on a sphere.
    let lumpy = Mesh4::new(
        "lumpy",
        vec![Vec4::X, Vec4::Y * 0.5],
        vec![[0, 1]],
        Vec::new(),
        Vec::new(),
    )
    .expect("mesh");
    assert!(!lumpy.on_sphere(curve::ON_SPHERE_TOLERANCE));
    assert_eq!(
        Subdivision::for_mesh(1.0, false, 1, 0),
        Subdivision::STRAIGHT
    );
    // A big mesh: two segments an edge (the least that bends), faces flat.
    let big = Subdivision::for_mesh(1.0, true, 28_800, 28_800);
    assert_eq!((big.edge_segments, big.face_grid), (2, 1));
    // A middling one: within the budgets.
    let mid = Subdivision::for_mesh(1.0, true, 1200, 2160);
    assert!(mid.edge_segments * 1200 <= curve::EDGE_SEGMENT_BUDGET);
    assert!(mid.face_grid.pow(2) * 2160 <= curve::FACE_TRIANGLE_BUDGET);
    assert!(mid.edge_segments >= 2 && mid.face_grid >= 2, "{mid:?}");
    // Face grids are powers of two (the shader's grids divide one another): 2160
    // triangles afford 5 small ones each, a grid of 2.
    assert_eq!(mid.face_grid, 2);
    assert_eq!(
        Subdivision::for_mesh(1.0, true, 32, 120).face_grid,
        8,
        "102 a triangle: 10, drawn at 8"
    );
    let at_most: Vec<u32> = [0, 1, 2, 3, 5, 8, 11, 16, 23]
        .map(curve::power_of_two_at_most)
        .to_vec();
    assert_eq!(at_most, [1, 1, 2, 2, 4, 8, 8, 16, 16]);
    // The tesseract's 48 triangles take the finest grid.
    let small = Subdivision::for_mesh(1.0, true, 32, 48);
    assert_eq!(small.edge_segments, curve::MAX_EDGE_SEGMENTS);
    assert_eq!(small.face_grid, curve::MAX_FACE_GRID);
    // The segment rule: a quarter pixel off at most, n ≥ 2√s.
    assert_eq!(curve::segments_for_sagitta(0.0, 32), 1);
    assert_eq!(curve::segments_for_sagitta(0.25, 32), 1);
    assert_eq!(curve::segments_for_sagitta(25.0, 32), 10);
    assert_eq!(curve::segments_for_sagitta(1e9, 32), 32);
}

fn renderer(test: &str, mesh: &Mesh4) -> Option<HeadlessRender> {
    common::gpu::gpu_or_skip(test)?;
    Some(HeadlessRender::new(true, mesh).expect("renderer"))
}

fn lit(img: &[u8], x: i32, y: i32) -> bool {
    if x < 0 || y < 0 || x >= W as i32 || y >= H as i32 {
        return false;
    }
    let i = ((y as u32 * W + x as u32) * 4) as usize;
    img[i..i + 3].iter().any(|&c| c > 80)
}

/// The GPU draws one curved edge where the CPU twin puts its arc, within a pixel, and
/// not along the straight chord.
#[test]
fn the_gpu_draws_the_arc_where_the_twin_puts_it() {
    let a = Vec4::new(0.8, 0.0, 0.0, -0.6);
    let b = Vec4::new(0.0, 0.6, 0.48, 0.64).normalize();
    let edge = Mesh4::new("arc", vec![a, b], vec![[0, 1]], Vec::new(), Vec::new()).expect("mesh");
    let Some(r) = renderer("the_gpu_draws_the_arc_where_the_twin_puts_it", &edge) else {
        return;
    };
    let mut scene = Scene {
        projection: stereographic(),
        ..Scene::default()
    };
    scene.camera.yaw_deg = 0.0;
    scene.camera.pitch_deg = 0.0;
    scene.camera.distance = 10.0;
    scene.style.vertices = false;
    scene.style.edge_width = 1.5;
    scene.style.depth_cue = 0.0;
    scene.style.color_by_w = false;
    scene.style.edge_color = [1.0, 1.0, 1.0];
    let img = r
        .render(&scene.view(), &Rot4::IDENTITY, [W, H])
        .expect("render");
    let _ = image::save_buffer(
        std::env::temp_dir().join("hyperarc-one-arc.png"),
        &img,
        W,
        H,
        image::ExtendedColorType::Rgba8,
    );
    let to_image = |x: Vec4| common::screen::image_point(&scene, [W, H], x);
    let near_lit = |(x, y): (f32, f32)| {
        let (x, y) = (x.round() as i32, y.round() as i32);
        (-1..=1).any(|dx| (-1..=1).any(|dy| lit(&img, x + dx, y + dy)))
    };
    for i in 1..40 {
        let t = i as f32 / 40.0;
        let at = to_image(curve::edge_point(a, b, t, 1.0));
        assert!(near_lit(at), "t = {t}: nothing drawn at {at:?}");
    }
    let arc_mid = to_image(curve::edge_point(a, b, 0.5, 1.0));
    let chord_mid = to_image(a.lerp(b, 0.5));
    let gap = ((arc_mid.0 - chord_mid.0).powi(2) + (arc_mid.1 - chord_mid.1).powi(2)).sqrt();
    assert!(gap > 8.0, "the arc bends away from the chord ({gap} px)");
    assert!(
        !near_lit(chord_mid),
        "nothing along the chord at {chord_mid:?}"
    );
}

/// The fitted distance puts a sphere of the radius inside the picture, nearly touching
/// it, by the camera's own clip matrix, for both camera kinds and several shapes.
#[test]
fn the_fitted_distance_holds_the_sphere_in_the_picture() {
    for aspect in [0.5f32, 1.0, 1.6, 3.0] {
        for ortho in [false, true] {
            let mut cam = Camera3 {
                orthographic: ortho,
                ..Camera3::default()
            };
            let radius = 2.5;
            cam.distance = framing::distance_to_fit(radius, &cam, aspect);
            let clip = cam.clip_from_view3(aspect);
            let mut most = 0.0f32;
            for i in 0..2000 {
                // A Fibonacci sphere of directions.
                let z = 1.0 - 2.0 * (i as f32 + 0.5) / 2000.0;
                let phi = i as f32 * 2.399_963;
                let r = (1.0 - z * z).sqrt();
                let p = Vec3::new(r * phi.cos(), r * phi.sin(), z) * radius;
                let c = clip * p.extend(1.0);
                let ndc = (c.x / c.w).abs().max((c.y / c.w).abs());
                assert!(
                    c.w > 0.0 && ndc <= 1.0,
                    "inside: {ndc} (aspect {aspect}, ortho {ortho})"
                );
                most = most.max(ndc);
            }
            assert!(
                most > 0.8,
                "fills it: {most} (aspect {aspect}, ortho {ortho})"
            );
        }
    }
    // The robust radius: one far point does not set the scale.
    let mut pts = vec![Vec3::X; 99];
    pts.push(Vec3::X * 1000.0);
    assert_eq!(framing::robust_radius(&pts), Some(framing::OUTLIER_FACTOR));
    assert_eq!(framing::robust_radius(&[Vec3::Y * 2.0; 10]), Some(2.0));
    assert_eq!(framing::robust_radius(&[]), None);
}

fn lit_fraction_and_border(img: &[u8], background: [f32; 3]) -> (f32, usize) {
    let bg = background.map(|c| (c * 255.0).round() as i32);
    let on = |x: u32, y: u32| {
        let i = ((y * W + x) * 4) as usize;
        (0..3).any(|c| (i32::from(img[i + c]) - bg[c]).abs() > 12)
    };
    let lit = (0..H)
        .flat_map(|y| (0..W).map(move |x| (x, y)))
        .filter(|&(x, y)| on(x, y));
    let n = lit.count();
    let border = (0..W)
        .flat_map(|x| [(x, 0), (x, H - 1)])
        .chain((0..H).flat_map(|y| [(0, y), (W - 1, y)]))
        .filter(|&(x, y)| on(x, y))
        .count();
    (n as f32 / (W * H) as f32, border)
}

/// Headless renders framed as the window frames them: the whole object inside the picture
/// in every projection, at a sane size, when no edge's arc comes near the pole; with a
/// vertex at the pole (the 16-cell at the identity), whose arcs run off to infinity, the
/// robust bound keeps a sane size.
#[test]
fn framed_renders_fit_the_picture_in_every_projection() {
    let cases: [(&str, Rot4); 3] = [
        // Turned in 3D only: every vertex keeps w = ±½.
        ("tesseract", plane(Plane::Xy, 20.0) * plane(Plane::Yz, 35.0)),
        // v ↦ p v with p = (1 + i + j + k)/2: every vertex at w = ±½.
        (
            "16-cell",
            Rot4::from_wxyz([0.5, 0.5, 0.5, 0.5], [1.0, 0.0, 0.0, 0.0]).expect("unit")
                * plane(Plane::Xy, 15.0),
        ),
        ("24-cell", plane(Plane::Xy, 15.0) * plane(Plane::Yz, 25.0)),
    ];
    for (name, rot) in cases {
        let m = mesh::builtin(name).expect("mesh");
        let Some(r) = renderer("framed_renders_fit_the_picture_in_every_projection", &m) else {
            return;
        };
        // Checked here, not assumed: no edge's great-circle arc comes near the pole
        // (sampled as normalised chord points, the arc's own definition).
        let world = |i: u32| rot.rotate_f32(m.vertices()[i as usize] / m.circumradius());
        let top_w = m
            .edges()
            .iter()
            .flat_map(|&[i, j]| (0..=32).map(move |k| (i, j, k as f32 / 32.0)))
            .map(|(i, j, t)| world(i).lerp(world(j), t).normalize().w)
            .fold(f32::MIN, f32::max);
        assert!(top_w < 0.85, "{name}: highest w on an arc {top_w}");
        for kind in [
            ProjectionKind::Orthographic,
            ProjectionKind::Perspective,
            ProjectionKind::Stereographic,
        ] {
            let mut scene = Scene::default();
            scene.projection = scene.projection.with_kind(kind);
            scene.camera.distance = framing::framed_distance(
                &m,
                &rot,
                &scene.projection,
                &scene.camera,
                W as f32 / H as f32,
            );
            let img = r.render(&scene.view(), &rot, [W, H]).expect("render");
            let (fraction, border) = lit_fraction_and_border(&img, scene.style.background);
            let _ = image::save_buffer(
                std::env::temp_dir().join(format!("hyperarc-framed-{name}-{kind:?}.png")),
                &img,
                W,
                H,
                image::ExtendedColorType::Rgba8,
            );
            assert_eq!(border, 0, "{name} {kind:?}: lit on the border");
            assert!(
                (0.04..0.6).contains(&fraction),
                "{name} {kind:?}: {:.1} % lit",
                fraction * 100.0
            );
        }
    }
    // A vertex at the pole: its edges run off to infinity, the rest keeps a sane size.
    let m = mesh::builtin("16-cell").expect("mesh");
    let top = m
        .vertices()
        .iter()
        .map(|v| v.w / m.circumradius())
        .fold(f32::MIN, f32::max);
    assert!(
        (top - 1.0).abs() < 1e-6,
        "the 16-cell has a vertex at the pole"
    );
    let Some(r) = renderer("framed_renders_fit_the_picture_in_every_projection", &m) else {
        return;
    };
    let mut scene = Scene {
        projection: stereographic(),
        ..Scene::default()
    };
    scene.camera.distance = framing::framed_distance(
        &m,
        &Rot4::IDENTITY,
        &scene.projection,
        &scene.camera,
        W as f32 / H as f32,
    );
    let img = r
        .render(&scene.view(), &Rot4::IDENTITY, [W, H])
        .expect("render");
    let (fraction, _) = lit_fraction_and_border(&img, scene.style.background);
    assert!(
        (0.04..0.6).contains(&fraction),
        "16-cell with a vertex at the pole: {:.1} % lit",
        fraction * 100.0
    );
}

/// Golden images of the curved 24-cell and 120-cell, framed, which a person has looked at.
#[test]
fn curved_golden_images() {
    let mut g = common::golden::Goldens::default();
    for name in ["24-cell", "120-cell"] {
        let m = mesh::builtin(name).expect("mesh");
        let Some(r) = renderer("curved_golden_images", &m) else {
            return;
        };
        let mut scene = Scene {
            projection: stereographic(),
            ..Scene::default()
        };
        let rot = generic();
        scene.camera.distance =
            framing::framed_distance(&m, &rot, &scene.projection, &scene.camera, 1.6);
        let img = r.render(&scene.view(), &rot, [480, 300]).expect("render");
        g.check(&format!("curved-{name}"), &img, [480, 300]);
    }
    g.finish();
}

fn project_json(args: &[&str]) -> serde_json::Value {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_hyperarc"))
        .arg("project")
        .args(args)
        .output()
        .expect("run hyperarc");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("JSON")
}

fn point(v: &serde_json::Value) -> Vec3 {
    let a: Vec<f32> = v
        .as_array()
        .expect("[x, y, z]")
        .iter()
        .map(|x| x.as_f64().expect("number") as f32)
        .collect();
    Vec3::new(a[0], a[1], a[2])
}

/// `hyperarc project --json`: each edge a polyline from its first vertex to its second,
/// lying on the image of a great circle in stereographic, straight in perspective; bad
/// values are refused with their range.
#[test]
fn project_prints_the_polylines_the_view_draws() {
    let d = project_json(&[
        "--mesh",
        "24-cell",
        "--plane",
        "xw",
        "--angle",
        "20",
        "--projection",
        "stereographic",
        "--segments",
        "12",
        "--json",
    ]);
    assert_eq!(d["projection"]["curved"], true);
    let vertices = d["vertices"].as_array().expect("vertices");
    assert_eq!(vertices.len(), 24);
    let edges = d["edges"].as_array().expect("edges");
    let edge_of = d["edge_of"].as_array().expect("edge_of");
    assert_eq!(edges.len(), edge_of.len());
    let mut whole = 0;
    for e in edges {
        let pts: Vec<Vec3> = e.as_array().expect("polyline").iter().map(point).collect();
        // A whole edge has 13 points; one that nears the eye is cut into pieces.
        assert!((2..=13).contains(&pts.len()));
        whole += usize::from(pts.len() == 13);
        let (a, b) = (lift(pts[0]), lift(pts[pts.len() - 1]));
        for p in &pts {
            assert!(off_plane(lift(*p), a, b) < 2e-5, "on the great circle");
        }
    }
    assert!(whole >= 90, "{whole} of 96 edges whole");
    let d = project_json(&["--mesh", "24-cell", "--projection", "perspective", "--json"]);
    assert_eq!(d["projection"]["curved"], false);
    assert!(
        d["edges"]
            .as_array()
            .expect("edges")
            .iter()
            .all(|e| e.as_array().map(Vec::len) == Some(2)),
        "straight: two points an edge"
    );
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_hyperarc"))
        .args(["project", "--segments", "0", "--json"])
        .output()
        .expect("run");
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("1 to 1024"));
}

/// Curved faces are watertight: each face of the tesseract, drawn alone and opaque in the
/// stereographic view, covers its region with no holes. Triangles of one face that took
/// their own grid counts met in T-junctions, which left specks of background along the
/// face's diagonals (and black specks on a highlighted cell's gold).
#[test]
fn curved_faces_leave_no_specks_between_their_triangles() {
    const SW: u32 = 640;
    const SH: u32 = 480;
    let m = mesh::tesseract();
    let Some(mut r) = common::gpu::gpu_or_skip("curved_faces_leave_no_specks")
        .map(|_| HeadlessRender::new(false, &m).expect("renderer"))
    else {
        return;
    };
    let mut holes = 0;
    let mut covered_total = 0;
    let mut tested = 0;
    for (k, rot) in [generic(), plane(Plane::Xw, 50.0) * plane(Plane::Yw, 35.0)]
        .into_iter()
        .enumerate()
    {
        let mut scene = common::screen::stereographic_framed(&m, &rot, [SW, SH]);
        let style = &mut scene.style;
        (style.edges, style.vertices, style.color_by_w) = (false, false, false);
        (style.depth_cue, style.face_opacity) = (0.0, 1.0);
        assert!(style.curved);
        for (f, face) in m.faces().iter().enumerate() {
            // Only faces short of the fade toward the 4D eye (its last half of w), whose
            // pixels are all the face's full colour.
            let w = |v: u32| (rot.rotate_f32(m.vertices()[v as usize] / m.circumradius())).w;
            if face.iter().any(|&v| w(v) > 0.4) {
                continue;
            }
            tested += 1;
            let alone = Mesh4::new(
                "one face",
                m.vertices().to_vec(),
                Vec::new(),
                vec![face.clone()],
                Vec::new(),
            )
            .expect("mesh");
            r.set_mesh(&alone).expect("upload");
            let img = r.render(&scene.view(), &rot, [SW, SH]).expect("render");
            let bg = img[..4].to_vec();
            let on = |x: u32, y: u32| {
                let i = ((y * SW + x) * 4) as usize;
                img[i..i + 3]
                    .iter()
                    .zip(&bg)
                    .any(|(a, b)| a.abs_diff(*b) > 6)
            };
            let mut face_holes = 0;
            for y in 1..SH - 1 {
                for x in 1..SW - 1 {
                    if on(x, y) {
                        covered_total += 1;
                    } else if (on(x - 1, y) && on(x + 1, y)) || (on(x, y - 1) && on(x, y + 1)) {
                        // Background with the face on both sides: a crack.
                        face_holes += 1;
                    }
                }
            }
            if face_holes > 0 {
                let _ = image::save_buffer(
                    std::env::temp_dir().join(format!("hyperarc-specks-{k}-{f}.png")),
                    &img,
                    SW,
                    SH,
                    image::ExtendedColorType::Rgba8,
                );
            }
            holes += face_holes;
        }
    }
    assert!(tested >= 16, "{tested} faces tested");
    assert!(
        covered_total > 20_000,
        "faces drawn: {covered_total} pixels"
    );
    assert_eq!(holes, 0, "specks of background inside the faces");
}

/// Curved edges have no holes: every point of the twin's arc of every 120-cell edge (short
/// of the fade toward the 4D eye) lands on a lit pixel. Segments met at the polyline's
/// joints with no overlap, and a bend's outer wedge let single pixels of background
/// through the line.
#[test]
fn curved_edges_leave_no_pixel_gaps_at_their_joints() {
    const SW: u32 = 800;
    const SH: u32 = 600;
    let m = mesh::builtin("120-cell").expect("120-cell");
    let Some(mut r) = common::gpu::gpu_or_skip("curved_edges_leave_no_pixel_gaps")
        .map(|_| HeadlessRender::new(false, &m).expect("renderer"))
    else {
        return;
    };
    r.set_mesh(&m).expect("upload");
    let mut misses = Vec::new();
    let mut samples = 0;
    for rot in [generic(), plane(Plane::Xw, 50.0) * plane(Plane::Yw, 35.0)] {
        let mut scene = common::screen::stereographic_framed(&m, &rot, [SW, SH]);
        let style = &mut scene.style;
        (style.faces, style.vertices, style.color_by_w) = (false, false, false);
        (style.depth_cue, style.edge_width) = (0.0, 2.5);
        style.edge_color = [1.0, 1.0, 1.0];
        let img = r.render(&scene.view(), &rot, [SW, SH]).expect("render");
        let bright = |x: f32, y: f32| {
            let (x, y) = (x.floor() as i64, y.floor() as i64);
            if x < 0 || y < 0 || x >= i64::from(SW) || y >= i64::from(SH) {
                return true;
            }
            let i = ((y as u32 * SW + x as u32) * 4) as usize;
            img[i..i + 3].iter().all(|&c| c > 150)
        };
        let world = |v: Vec4| rot.rotate_f32(v / m.circumradius());
        for &[a, b] in m.edges() {
            let (a, b) = (
                world(m.vertices()[a as usize]),
                world(m.vertices()[b as usize]),
            );
            if a.w > 0.3 || b.w > 0.3 {
                continue;
            }
            for i in 0..=200 {
                let p = curve::edge_point(a, b, i as f32 / 200.0, 1.0);
                let (x, y) = common::screen::image_point(&scene, [SW, SH], p);
                samples += 1;
                if !bright(x, y) {
                    misses.push((x, y));
                }
            }
        }
        let _ = image::save_buffer(
            std::env::temp_dir().join("hyperarc-curved-edges-gaps.png"),
            &img,
            SW,
            SH,
            image::ExtendedColorType::Rgba8,
        );
    }
    assert!(samples > 50_000, "{samples} samples");
    assert!(
        misses.is_empty(),
        "{} gaps, first at {:?}",
        misses.len(),
        misses.first()
    );
}
