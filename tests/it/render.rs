//! Rendering checks on the real renderer (lavapipe in CI): golden images, the vertex
//! positions the CPU math predicts, and the double cover.
//!
//! Golden images live in tests/golden/. `HYPERARC_UPDATE_GOLDEN=1 cargo test --test render`
//! rewrites them; look at each one before committing it.

use crate::common;

use common::golden::differing_pixels;
use glam::{DQuat, DVec3, Vec4};
use hyperarc::math::{Plane, Rot4};
use hyperarc::mesh::{self, Mesh4};
use hyperarc::render::HeadlessRender;
use hyperarc::scene::{ProjectionKind, Scene};

const W: u32 = 400;
const H: u32 = 250;

fn renderer(test: &str, mesh: &Mesh4) -> Option<HeadlessRender> {
    common::gpu::gpu_or_skip(test)?;
    Some(HeadlessRender::new(true, mesh).expect("renderer"))
}

fn check_golden(name: &str, rgba: &[u8]) {
    common::golden::check_golden(name, rgba, [W, H]);
}

/// A test's golden cases, each reported on its own.
fn goldens() -> common::golden::Goldens {
    common::golden::Goldens::default()
}

/// Pixels that are not the background.
fn lit_pixels(rgba: &[u8], background: [f32; 3]) -> usize {
    let bg = background.map(|c| (c * 255.0).round() as i32);
    rgba.chunks(4)
        .filter(|p| (0..3).any(|c| (i32::from(p[c]) - bg[c]).abs() > 12))
        .count()
}

fn plane(p: Plane, deg: f64) -> Rot4 {
    Rot4::from_plane_angle(p, deg.to_radians()).expect("finite")
}

/// The framed camera distance for `mesh` at [`generic`] in `scene`.
fn framed(mesh: &Mesh4, scene: &Scene) -> f32 {
    hyperarc::scene::framing::framed_distance(
        mesh,
        &generic(),
        &scene.projection,
        &scene.camera,
        W as f32 / H as f32,
    )
}

/// A generic orientation, so no two tesseract vertices overlap on screen.
fn generic() -> Rot4 {
    plane(Plane::Xw, 25.0)
        * plane(Plane::Yz, 35.0)
        * plane(Plane::Zw, 15.0)
        * plane(Plane::Xy, 10.0)
}

#[test]
fn golden_images() {
    let tesseract = mesh::tesseract();
    let Some(r) = renderer("golden_images", &tesseract) else {
        return;
    };
    let scene = Scene::default();
    let mut cases: Vec<(String, Scene, Rot4)> =
        vec![("identity".into(), scene.clone(), Rot4::IDENTITY)];
    // +90° in a coordinate plane maps the tesseract onto itself, so those six pictures
    // equal the identity's (an exact symmetry); +30° shows each plane's own turn.
    for p in Plane::ALL {
        cases.push((
            format!("plane-{}-90", p.name()),
            scene.clone(),
            plane(p, 90.0),
        ));
        cases.push((
            format!("plane-{}-30", p.name()),
            scene.clone(),
            plane(p, 30.0),
        ));
    }
    let axis = DVec3::new(1.0, 1.0, 1.0);
    cases.push((
        "left-isoclinic-40".into(),
        scene.clone(),
        Rot4::left_isoclinic(axis, 40f64.to_radians()).expect("ok"),
    ));
    let r3 = DQuat::from_axis_angle(DVec3::new(1.0, 1.0, 0.0).normalize(), 50f64.to_radians());
    cases.push((
        "rot3-p-equals-q".into(),
        scene.clone(),
        Rot4::from_rot3(r3).expect("unit"),
    ));
    for kind in [
        ProjectionKind::Orthographic,
        ProjectionKind::Perspective,
        ProjectionKind::Stereographic,
    ] {
        let mut s = scene.clone();
        s.projection = s.projection.with_kind(kind);
        if kind == ProjectionKind::Stereographic {
            // Framed as the window and the CLI frame it (curved edges since this round).
            s.camera.distance = framed(&tesseract, &s);
        }
        cases.push((format!("projection-{kind:?}").to_lowercase(), s, generic()));
    }
    let mut blend = scene.clone();
    blend.projection.blend = 1.5;
    blend.camera.distance = framed(&tesseract, &blend);
    cases.push(("projection-blend-1.5".into(), blend, generic()));
    let identity = r
        .render(&scene.view(), &Rot4::IDENTITY, [W, H])
        .expect("render");
    let mut g = goldens();
    for (name, s, rot) in cases {
        let img = r.render(&s.view(), &rot, [W, H]).expect("render");
        if lit_pixels(&img, s.style.background) <= 2000 {
            g.fail(format!("{name}: the image is (nearly) empty"));
        }
        g.check(&name, &img, [W, H]);
        if name.ends_with("-90") {
            // The symmetry itself, not only each picture against its own golden file:
            // only the order edges blend in (and f32 rounding) may differ.
            let differing = differing_pixels(&img, &identity);
            if differing > (W * H) as usize / 100 {
                g.fail(format!(
                    "{name}: {differing} pixels differ from the identity"
                ));
            }
        }
    }
    g.finish();
    // And the check can fail: a turn that is not a symmetry differs from the identity.
    let turned = r
        .render(&scene.view(), &plane(Plane::Xw, 30.0), [W, H])
        .expect("render");
    assert!(differing_pixels(&turned, &identity) > (W * H) as usize / 100);
}

/// Pixels where a channel differs by more than 40 levels.
#[test]
fn vertices_land_where_the_cpu_math_predicts() {
    let tesseract = mesh::tesseract();
    let Some(r) = renderer("vertices_land_where_the_cpu_math_predicts", &tesseract) else {
        return;
    };
    for (label, kind) in [
        ("perspective", ProjectionKind::Perspective),
        ("orthographic", ProjectionKind::Orthographic),
    ] {
        let mut scene = Scene::default();
        scene.projection = scene.projection.with_kind(kind);
        let st = &mut scene.style;
        (st.edges, st.faces, st.vertices, st.color_by_w, st.depth_cue) =
            (false, false, true, false, 0.0);
        st.vertex_size = 5.0;
        st.vertex_color = [1.0, 1.0, 1.0];
        st.background = [0.0, 0.0, 0.0];
        let rot = generic();
        let (w, h) = (640u32, 480u32);
        let img = r.render(&scene.view(), &rot, [w, h]).expect("render");
        // The CPU's prediction, step by step: rotate (f64 math core), scale to unit
        // circumradius, project 4D → 3D, then 3D → clip → pixels.
        let scale = 1.0 / tesseract.circumradius();
        let clip_from_view3 = scene.camera.clip_from_view3(w as f32 / h as f32);
        let predicted: Vec<(f32, f32)> = tesseract
            .vertices()
            .iter()
            .map(|v| {
                let world4 = rot.rotate_f32(*v * scale);
                let view3 = scene
                    .projection
                    .view3_from_world4(world4)
                    .expect("in front of the eye");
                let clip = clip_from_view3 * view3.extend(1.0);
                let ndc = clip.truncate() / clip.w;
                (
                    (ndc.x + 1.0) / 2.0 * w as f32,
                    (1.0 - ndc.y) / 2.0 * h as f32,
                )
            })
            .collect();
        let lit = |x: i32, y: i32| -> f32 {
            if x < 0 || y < 0 || x >= w as i32 || y >= h as i32 {
                return 0.0;
            }
            f32::from(img[((y as u32 * w + x as u32) * 4) as usize]) / 255.0
        };
        for (i, &(px, py)) in predicted.iter().enumerate() {
            // Centroid of the brightness within 6 px of the prediction.
            let (mut sx, mut sy, mut sw) = (0.0, 0.0, 0.0);
            for dy in -6..=6 {
                for dx in -6..=6 {
                    let (x, y) = (px as i32 + dx, py as i32 + dy);
                    let b = lit(x, y);
                    sx += b * (x as f32 + 0.5);
                    sy += b * (y as f32 + 0.5);
                    sw += b;
                }
            }
            assert!(
                sw > 5.0,
                "{label}: vertex {i} not drawn near ({px:.1}, {py:.1})"
            );
            let (cx, cy) = (sx / sw, sy / sw);
            let err = ((cx - px).powi(2) + (cy - py).powi(2)).sqrt();
            assert!(
                err < 0.75,
                "{label}: vertex {i} drawn at ({cx:.2}, {cy:.2}), predicted ({px:.2}, {py:.2})"
            );
        }
        // And nothing is drawn anywhere else.
        for y in 0..h as i32 {
            for x in 0..w as i32 {
                if lit(x, y) > 0.1 {
                    let near = predicted.iter().any(|&(px, py)| {
                        (x as f32 + 0.5 - px).abs() < 6.0 && (y as f32 + 0.5 - py).abs() < 6.0
                    });
                    assert!(near, "{label}: stray pixel at ({x}, {y})");
                }
            }
        }
    }
}

#[test]
fn double_cover_renders_byte_identical() {
    let tesseract = mesh::tesseract();
    let Some(r) = renderer("double_cover_renders_byte_identical", &tesseract) else {
        return;
    };
    let scene = Scene::default();
    for rot in [
        generic(),
        Rot4::left_isoclinic(DVec3::Z, 0.7).expect("ok"),
        plane(Plane::Yw, 123.0),
    ] {
        let minus = Rot4::from_pair(-rot.p(), -rot.q()).expect("unit");
        let a = r.render(&scene.view(), &rot, [W, H]).expect("render");
        let b = r.render(&scene.view(), &minus, [W, H]).expect("render");
        assert!(lit_pixels(&a, scene.style.background) > 2000);
        assert!(a == b, "(p, q) and (-p, -q) must give the same bytes");
        // While (-p, q) = -R is a different picture.
        let c = r
            .render(&scene.view(), &rot.negated_matrix(), [W, H])
            .expect("render");
        assert!(a != c, "-R should differ from R");
    }
}

#[test]
fn geometry_behind_the_4d_eye_is_clipped_not_inverted() {
    // The eye just outside the mesh: every pixel stays finite (no NaN smears) and the
    // picture is not empty.
    let tesseract = mesh::tesseract();
    let Some(r) = renderer(
        "geometry_behind_the_4d_eye_is_clipped_not_inverted",
        &tesseract,
    ) else {
        return;
    };
    let mut scene = Scene::default();
    scene.projection.eye_distance = 1.1;
    let img = r.render(&scene.view(), &generic(), [W, H]).expect("render");
    let lit = lit_pixels(&img, scene.style.background);
    assert!(lit > 500, "something is drawn");
    assert!(
        lit < (W * H) as usize * 9 / 10,
        "not a screen-filling smear"
    );
    // A point straight at the eye projects nowhere on the CPU too.
    assert!(
        scene
            .projection
            .view3_from_world4(Vec4::new(0.0, 0.0, 0.0, 1.1))
            .is_none()
    );
}

#[test]
fn an_edge_reaching_past_the_eye_fades_out_and_stops_where_the_clip_says() {
    // One edge on the unit sphere, from a = (0.6, 0, 0, −0.8) to b near the pole, seen
    // stereographically (k = 1) through an orthographic 3D camera wide enough to show where
    // b itself would project (x ≈ 14). Both ends lie on the sphere, so the edge is drawn as
    // its great-circle arc, the unit circle of the xw plane, whose image is the x axis. It
    // must end where the arc crosses the eye margin, w = 1 − EYE_MARGIN, at
    // x = √(1 − w²), which this test computes itself: removing the clip in the shader
    // draws the edge on toward b and fails here, and so does a straight chord (its
    // crossing is at x ≈ 3).
    let a = Vec4::new(0.6, 0.0, 0.0, -0.8);
    let b = Vec4::new((1.0f32 - 0.99 * 0.99).sqrt(), 0.0, 0.0, 0.99);
    let edge = Mesh4::new("edge", vec![a, b], vec![[0, 1]], Vec::new(), Vec::new()).expect("mesh");
    let Some(r) = renderer(
        "an_edge_reaching_past_the_eye_fades_out_and_stops_where_the_clip_says",
        &edge,
    ) else {
        return;
    };
    let mut scene = Scene::default();
    scene.projection = scene.projection.with_kind(ProjectionKind::Stereographic);
    scene.camera.yaw_deg = 0.0;
    scene.camera.pitch_deg = 0.0;
    scene.camera.orthographic = true;
    scene.camera.distance = 40.0;
    scene.style.vertices = false;
    scene.style.depth_cue = 0.0;
    let img = r
        .render(&scene.view(), &Rot4::IDENTITY, [W, H])
        .expect("render");
    // Screen x of a view3 x: the orthographic half-width is d·tan(fov/2)·aspect.
    let half_w = 40.0 * (35f32.to_radians() / 2.0).tan() * (W as f32 / H as f32);
    let px = |x: f32| W as f32 / 2.0 + x / half_w * W as f32 / 2.0;
    let limit = 1.0 - hyperarc::scene::EYE_MARGIN; // w where 1 − k w = margin, k = 1
    let cut = Vec4::new((1.0 - limit * limit).sqrt(), 0.0, 0.0, limit);
    let (x_a, x_cut, x_b) = (
        px(a.x / (1.0 - a.w)),
        px(cut.x / (1.0 - cut.w)),
        px(b.x / (1.0 - b.w)),
    );
    assert!(
        x_b > x_cut + 60.0 && x_b < W as f32 - 10.0,
        "b would show: {x_cut} vs {x_b}"
    );
    // The brightest channel in a column.
    let column = |x: u32| {
        (0..H)
            .flat_map(|y| {
                let i = ((y * W + x) * 4) as usize;
                img[i..i + 3].to_vec()
            })
            .max()
            .unwrap_or(0)
    };
    let lit_columns: Vec<u32> = (0..W).filter(|&x| column(x) > 20).collect();
    let (first, last) = (
        lit_columns[0] as f32,
        *lit_columns.last().expect("lit") as f32,
    );
    assert!((first - x_a).abs() < 4.0, "starts at a: {first} vs {x_a}");
    assert!(
        last < x_cut + 4.0,
        "nothing past the clip: {last} vs {x_cut} (b at {x_b})"
    );
    // Toward the eye the arc fades out, from where 1 − w is 1.5 eye margins (w = 0.925)
    // to the clip, rather than stopping in mid-air: bright before the fade, dim close to
    // the clip.
    let at_w = |w: f32| px((1.0 - w * w).sqrt() / (1.0 - w)).round() as u32;
    let (before, near) = (column(at_w(0.9)), column(at_w(limit - 0.006)));
    assert!(before > 60, "bright before the fade: {before}");
    assert!(
        u32::from(near) * 3 < u32::from(before),
        "faded near the clip: {near} vs {before}"
    );
    // As the CPU twin says: 1 − w = 0.056 there, 1.12 margins, so some 15 % of the colour.
    let left = hyperarc::scene::curve::edge_eye_fade(limit - 0.006, 1.0);
    assert!((0.12..0.17).contains(&left), "{left}");
    assert!(f32::from(near) < f32::from(before) * (left + 0.1));
    assert_eq!(hyperarc::scene::curve::edge_eye_fade(0.92, 1.0), 1.0);
    assert!(hyperarc::scene::curve::edge_eye_fade(limit, 1.0) < 1e-6);
    assert_eq!(hyperarc::scene::curve::edge_eye_fade(5.0, 0.0), 1.0);
}

#[test]
fn a_frame_uploads_only_the_uniform() {
    use std::sync::atomic::Ordering::Relaxed;
    let big = mesh::random_edges(20_000, 7).expect("mesh");
    let Some(r) = renderer("a_frame_uploads_only_the_uniform", &big) else {
        return;
    };
    let up = r.renderer.uploads();
    let mesh_bytes = up.mesh_bytes.load(Relaxed);
    assert_eq!(up.meshes.load(Relaxed), 1);
    assert!(
        mesh_bytes >= 20_000 * 32,
        "the edges went up once ({mesh_bytes} bytes)"
    );
    for (i, rot) in [Rot4::IDENTITY, generic(), plane(Plane::Zw, 40.0)]
        .iter()
        .enumerate()
    {
        r.render(&Scene::default().view(), rot, [64, 64])
            .expect("render");
        assert_eq!(up.meshes.load(Relaxed), 1, "no mesh re-upload");
        assert_eq!(up.mesh_bytes.load(Relaxed), mesh_bytes);
        let per_frame = hyperarc::render::FRAME_UNIFORM_SIZE as u64;
        assert_eq!(
            up.frame_bytes.load(Relaxed),
            per_frame * (i as u64 + 1),
            "one uniform per frame, nothing else"
        );
    }
}

#[test]
fn cell_golden_images() {
    let mut scene = Scene::default();
    scene.style.vertices = false;
    scene.style.edge_width = 1.5;
    let mut g = goldens();
    for name in ["24-cell", "120-cell"] {
        let m = mesh::builtin(name).expect("mesh");
        let Some(r) = renderer("cell_golden_images", &m) else {
            return;
        };
        for (label, shrink) in [("whole", 1.0), ("shrink", 0.6)] {
            let mut s = scene.clone();
            s.style.cells.shrink = shrink;
            s.style.cells.color_by_type = shrink < 1.0;
            let img = r.render(&s.view(), &generic(), [W, H]).expect("render");
            if lit_pixels(&img, s.style.background) <= 2000 {
                g.fail(format!("{name} {label}: the image is (nearly) empty"));
            }
            g.check(&format!("{name}-{label}"), &img, [W, H]);
        }
    }
    g.finish();
}

#[test]
fn back_cell_culling_keeps_only_the_cells_facing_the_eye() {
    // The tesseract in perspective at the identity: only the cube at w = +1 faces the eye
    // (its normal +w points at the eye on the w axis; every other cube's normal points
    // away from it). So culling must draw exactly what that one cube draws alone.
    let tesseract = mesh::tesseract();
    let Some(r) = renderer(
        "back_cell_culling_keeps_only_the_cells_facing_the_eye",
        &tesseract,
    ) else {
        return;
    };
    let mut scene = Scene::default();
    (
        scene.style.vertices,
        scene.style.color_by_w,
        scene.style.depth_cue,
    ) = (false, false, 0.0);
    scene.style.cells.cull_back = true;
    let culled = r
        .render(&scene.view(), &Rot4::IDENTITY, [W, H])
        .expect("render");
    // The seven cubes facing away are left out of the draws, not only culled by the
    // shader: the near cube's 6 squares are 12 triangles, and its 12 edges.
    assert_eq!(r.renderer.cell_elements_drawn(), [12, 12]);

    let near_cell = tesseract
        .cells()
        .iter()
        .position(|c| {
            c.iter().all(|&f| {
                tesseract.faces()[f as usize]
                    .iter()
                    .all(|&v| tesseract.vertices()[v as usize].w > 0.0)
            })
        })
        .expect("the w = +1 cube");
    let faces: Vec<Vec<u32>> = tesseract.cells()[near_cell]
        .iter()
        .map(|&f| tesseract.faces()[f as usize].clone())
        .collect();
    let cube = Mesh4::new(
        "near cube",
        tesseract.vertices().to_vec(),
        Vec::new(),
        faces.clone(),
        vec![(0..6).collect()],
    )
    .expect("cube");
    let mut alone = HeadlessRender::new(true, &cube).expect("renderer");
    // Same circumradius scaling as the whole tesseract: all 16 vertices are kept.
    alone.set_mesh(&cube).expect("upload");
    // Drawn the same way (by cell, culling on: its one cell faces the eye).
    let want = alone
        .render(&scene.view(), &Rot4::IDENTITY, [W, H])
        .expect("render");
    let _ = image::save_buffer(
        std::env::temp_dir().join("hyperarc-culled.png"),
        &culled,
        W,
        H,
        image::ExtendedColorType::Rgba8,
    );
    let _ = image::save_buffer(
        std::env::temp_dir().join("hyperarc-near-cube.png"),
        &want,
        W,
        H,
        image::ExtendedColorType::Rgba8,
    );
    let differing = culled
        .chunks(4)
        .zip(want.chunks(4))
        .filter(|(a, b)| a.iter().zip(b.iter()).any(|(x, y)| x.abs_diff(*y) > 8))
        .count();
    assert!(
        differing < 50,
        "{differing} pixels differ from the near cube alone"
    );
    assert!(lit_pixels(&culled, scene.style.background) > 2000);
}

#[test]
fn face_colours_from_a_file_are_drawn() {
    // One big red square face, flat colours, opaque: the middle of the picture is red.
    let text = "nOFF 4\n4 1 4\n-1 -1 0 0\n1 -1 0 0\n1 1 0 0\n-1 1 0 0\n4 0 1 2 3 255 0 0\n";
    let (m, _) = mesh::parse_off4(text, "red square").expect("reads");
    let Some(r) = renderer("face_colours_from_a_file_are_drawn", &m) else {
        return;
    };
    let mut scene = Scene::default();
    (
        scene.style.color_by_w,
        scene.style.face_opacity,
        scene.style.edges,
        scene.style.vertices,
    ) = (false, 1.0, false, false);
    scene.camera.yaw_deg = 0.0;
    scene.camera.pitch_deg = 0.0;
    scene.style.depth_cue = 0.0;
    let img = r
        .render(&scene.view(), &Rot4::IDENTITY, [W, H])
        .expect("render");
    let mid = ((H / 2 * W + W / 2) * 4) as usize;
    assert_eq!(&img[mid..mid + 3], &[255, 0, 0], "the face's own colour");
}

/// Ghost frames: the neighbouring keys' edges drawn faintly beneath the frame. With the
/// ghost at the frame's own orientation nothing new appears; at another orientation new
/// pixels appear in the ghost colour, and the frame's own pixels stay on top.
#[test]
fn ghost_frames_draw_faint_edges_beneath() {
    use hyperarc::render::{FrameUniform, Layers};
    let tess = mesh::tesseract();
    let Some(r) = renderer("ghost_frames_draw_faint_edges_beneath", &tess) else {
        return;
    };
    let scene = Scene::default();
    let size = [W, H];
    let target = r.target(size).expect("target");
    let frame_of =
        |rot: &Rot4| FrameUniform::new(&scene.view(), rot, size, 1.0, tess.circumradius());
    let layers = Layers::from_style(&scene.style);
    let bg = scene.style.background;
    let draw = |ghosts: &[FrameUniform]| {
        target
            .render_with_ghosts(
                &r.gpu,
                &r.renderer,
                &frame_of(&generic()),
                ghosts,
                layers,
                bg,
            )
            .expect("render")
    };
    let plain = draw(&[]);
    assert_eq!(
        plain,
        r.render(&scene.view(), &generic(), size).expect("render")
    );
    let same = draw(&[frame_of(&generic()).ghost()]);
    let changed = plain
        .chunks(4)
        .zip(same.chunks(4))
        .filter(|(a, b)| a.iter().zip(b.iter()).any(|(x, y)| x.abs_diff(*y) > 40))
        .count();
    assert!(
        changed < 200,
        "a ghost under the frame itself barely shows ({changed} px)"
    );
    let other = plane(Plane::Xw, 35.0) * generic();
    let ghosted = draw(&[
        frame_of(&other).ghost(),
        frame_of(&(plane(Plane::Yz, -30.0) * generic())).ghost(),
    ]);
    assert!(lit_pixels(&ghosted, bg) > lit_pixels(&plain, bg) + 500);
    check_golden("ghosts-tesseract", &ghosted);
}

/// Three classic data sets read from their files: Geomview's flat torus and 120-cell
/// skeleton, and a torus-knot tube in Meshview's 4uvMESH format. Surfaces are drawn as the
/// app draws them: translucent faces coloured by 4D depth and thin grid lines.
#[test]
fn classic_data_set_golden_images() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/");
    let mut surface = Scene::default();
    surface.style.vertices = false;
    surface.style.edge_width = 1.0;
    surface.style.face_opacity = 0.3;
    let mut g = goldens();
    for (name, file, scene) in [
        ("classic-flat-torus", "geomview/flattorus", &surface),
        ("classic-torus-knot", "oogl/torus-knot-2-3.4mesh", &surface),
        (
            "classic-120-cell-skeleton",
            "geomview/dodecaplex.skel",
            &Scene::default(),
        ),
    ] {
        let m = hyperarc::files::load_mesh(&format!("{dir}{file}")).expect(file);
        let Some(r) = renderer(name, &m) else {
            return;
        };
        let rgba = r.render(&scene.view(), &generic(), [W, H]).expect("render");
        if lit_pixels(&rgba, scene.style.background) <= 4000 {
            g.fail(format!("{name} is empty"));
        }
        g.check(name, &rgba, [W, H]);
    }
    g.finish();
}

/// Edge colours from a file are drawn when the picture is not coloured by 4D depth:
/// Geomview's 4D axes are red, green, blue and white.
#[test]
fn file_edge_colours_are_drawn_flat() {
    let m = hyperarc::files::load_mesh(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/geomview/4daxes"
    ))
    .expect("axes");
    let Some(r) = renderer("file_edge_colours_are_drawn_flat", &m) else {
        return;
    };
    let mut scene = Scene::default();
    scene.style.color_by_w = false;
    scene.style.vertices = false;
    scene.style.edge_width = 5.0;
    let rgba = r.render(&scene.view(), &generic(), [W, H]).expect("render");
    let count = |f: &dyn Fn(&[u8]) -> bool| rgba.chunks(4).filter(|p| f(p)).count();
    let red = count(&|p| p[0] > 200 && p[1] < 60 && p[2] < 60);
    let green = count(&|p| p[1] > 200 && p[0] < 60 && p[2] < 60);
    let blue = count(&|p| p[2] > 200 && p[0] < 60 && p[1] < 60);
    assert!(
        red > 100 && green > 100 && blue > 100,
        "{red} {green} {blue}"
    );
    // Coloured by 4D depth instead, the file's red disappears.
    let w = r
        .render(&Scene::default().view(), &generic(), [W, H])
        .expect("render");
    let red_w = w
        .chunks(4)
        .filter(|p| p[0] > 200 && p[1] < 60 && p[2] < 60)
        .count();
    assert!(red_w < red / 10, "{red_w}");
}

#[test]
fn the_windows_shown_targets_draw_the_same_bytes_as_plain_ones() {
    // The window draws each pane into a target it can bind (with one sample, drawn
    // beside it and copied over); the picture must be the CLI's, byte for byte.
    for msaa in [false, true] {
        let Some(r) = common::gpu::gpu_or_skip("shown_targets")
            .map(|_| HeadlessRender::new(msaa, &mesh::tesseract()).expect("renderer"))
        else {
            return;
        };
        let scene = Scene::default();
        let plain = r.target([W, H]).expect("target");
        let a = r
            .render_on(&plain, &scene.view(), &generic())
            .expect("render");
        assert!(
            lit_pixels(&a, scene.style.background) > 2000,
            "msaa {msaa}: drawn"
        );
        // With sRGB views, and as on GL without them (an sRGB texture the bytes are
        // copied into).
        for views in [true, false] {
            let shown = r.shown_target_as([W, H], views).expect("shown target");
            let b = r
                .render_on(&shown, &scene.view(), &generic())
                .expect("render");
            assert!(
                a == b,
                "msaa {msaa}, sRGB views {views}: {} pixels differ",
                differing_pixels(&a, &b)
            );
        }
    }
}

/// The golden comparison counts against what is drawn, not the whole picture, and lists
/// every case that failed (with its images written), not only the first.
#[test]
fn golden_tolerance_is_relative_to_the_drawing_and_every_failure_is_listed() {
    let (w, h) = (100usize, 100usize);
    let bg = [10u8, 10, 10, 255];
    let mut expected: Vec<u8> = bg.repeat(w * h);
    // A 10 × 10 square drawn: 100 foreground pixels.
    for y in 0..10 {
        for x in 0..10 {
            expected[4 * (y * w + x)..4 * (y * w + x) + 4].copy_from_slice(&[200, 200, 200, 255]);
        }
    }
    let mut two_off = expected.clone();
    for i in [0, 1] {
        two_off[4 * i] = 0;
    }
    let size = [w as u32, h as u32];
    assert_eq!(
        common::golden::compare("same", &expected, &expected, size),
        None
    );
    // One of 100 drawn pixels may differ, not one of 10 000 pixels in all.
    let mut one_off = expected.clone();
    one_off[0] = 0;
    assert_eq!(
        common::golden::compare("one", &expected, &one_off, size),
        None
    );
    let why = common::golden::compare("two", &expected, &two_off, size).expect("fails");
    assert!(
        why.contains("2 pixels differ (allowed 1, 1 % of the 100 drawn)"),
        "{why}"
    );
    let dir = why.rsplit(" are in ").next().expect("a folder");
    for suffix in ["expected", "actual", "diff"] {
        assert!(
            std::path::Path::new(dir)
                .join(format!("two-{suffix}.png"))
                .is_file(),
            "{suffix} written"
        );
    }
    if std::env::var("HYPERARC_UPDATE_GOLDEN").as_deref() == Ok("1") {
        return; // It would write these made-up cases as golden images.
    }
    let mut g = common::golden::Goldens::default();
    g.check("no-such-golden-a", &expected, size);
    g.check("no-such-golden-b", &expected, size);
    let listed = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| g.finish()))
        .expect_err("two failures");
    let text = listed.downcast_ref::<String>().cloned().unwrap_or_default();
    assert!(
        text.contains("2 golden case(s) failed")
            && text.contains("no-such-golden-a")
            && text.contains("no-such-golden-b"),
        "{text}"
    );
}
