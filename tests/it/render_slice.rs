//! The slice on the GPU against the pure section: the solid's silhouette on screen is the
//! convex hull of the CPU section's vertices pushed through the same camera, pixel for
//! pixel up to a margin; golden images of the slice and of both views side by side.

use crate::common;

use glam::{DVec2, Vec4};
use hyperarc::math::{Plane, Rot4};
use hyperarc::mesh::{self, Mesh4};
use hyperarc::render::HeadlessRender;
use hyperarc::scene::{Scene, ViewMode};

const W: u32 = 400;
const H: u32 = 250;

fn renderer(test: &str, mesh: &Mesh4) -> Option<HeadlessRender> {
    common::gpu::gpu_or_skip(test)?;
    Some(HeadlessRender::new(true, mesh).expect("renderer"))
}

fn generic() -> Rot4 {
    let r = |p, deg: f64| Rot4::from_plane_angle(p, deg.to_radians()).expect("finite");
    r(Plane::Xw, 25.0) * r(Plane::Yz, 35.0) * r(Plane::Zw, 15.0) * r(Plane::Xy, 10.0)
}

fn lit(rgba: &[u8], x: u32, y: u32, bg: [f32; 3]) -> bool {
    let i = ((y * W + x) * 4) as usize;
    (0..3).any(|c| (i32::from(rgba[i + c]) - (bg[c] * 255.0).round() as i32).abs() > 12)
}

/// The CPU section's vertices in screen pixels, through the scene's camera.
fn screen_points(scene: &Scene, s: &mesh::Section) -> Vec<DVec2> {
    let clip = scene.camera.clip_from_view3(W as f32 / H as f32);
    s.vertices
        .iter()
        .map(|p| {
            let c = clip * Vec4::new(p.x as f32, p.y as f32, p.z as f32, 1.0);
            let ndc = c.truncate().truncate() / c.w;
            DVec2::new(
                f64::from((ndc.x * 0.5 + 0.5) * W as f32),
                f64::from((0.5 - ndc.y * 0.5) * H as f32),
            )
        })
        .collect()
}

/// The convex hull of 2D points, counter-clockwise (y down: clockwise on screen).
fn hull(mut pts: Vec<DVec2>) -> Vec<DVec2> {
    pts.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    let cross = |o: DVec2, a: DVec2, b: DVec2| (a - o).perp_dot(b - o);
    let half = |it: &mut dyn Iterator<Item = DVec2>| {
        let mut out: Vec<DVec2> = Vec::new();
        for p in it {
            while out.len() >= 2 && cross(out[out.len() - 2], out[out.len() - 1], p) <= 0.0 {
                out.pop();
            }
            out.push(p);
        }
        out.pop();
        out
    };
    let mut h = half(&mut pts.clone().into_iter());
    h.extend(half(&mut pts.into_iter().rev()));
    h
}

/// The signed distance of `p` inside the convex polygon (negative outside).
fn inside_by(poly: &[DVec2], p: DVec2) -> f64 {
    (0..poly.len())
        .map(|i| {
            let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
            (b - a).perp_dot(p - a) / (b - a).length()
        })
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn the_gpu_slice_fills_exactly_the_cpu_sections_silhouette() {
    for (name, h) in [("24-cell", 0.1), ("600-cell", -0.2), ("x3x3o3o", 0.3)] {
        let m = mesh::builtin(name).expect("mesh");
        let Some(r) = renderer(
            "the_gpu_slice_fills_exactly_the_cpu_sections_silhouette",
            &m,
        ) else {
            return;
        };
        let mut scene = Scene::default();
        scene.slice.mode = ViewMode::Slice;
        scene.slice.offset = h;
        let rot = generic();
        let img = r.render(&scene.view(), &rot, [W, H]).expect("render");
        let s = mesh::section(&m, &rot, f64::from(h)).expect("finite");
        assert!(s.faces.len() >= 4, "{name}: a solid");
        let silhouette = hull(screen_points(&scene, &s));
        let bg = scene.style.background;
        let (mut inside, mut outside) = (0, 0);
        for y in 0..H {
            for x in 0..W {
                let d = inside_by(
                    &silhouette,
                    DVec2::new(f64::from(x) + 0.5, f64::from(y) + 0.5),
                );
                if d > 3.0 {
                    inside += 1;
                    assert!(
                        lit(&img, x, y, bg),
                        "{name}: ({x}, {y}) is inside the section but dark"
                    );
                } else if d < -3.0 {
                    outside += 1;
                    assert!(
                        !lit(&img, x, y, bg),
                        "{name}: ({x}, {y}) is outside the section but lit"
                    );
                }
            }
        }
        assert!(
            inside > 2000 && outside > 2000,
            "{name}: {inside} in, {outside} out"
        );
    }
}

#[test]
fn a_hyperplane_through_a_boundary_cell_draws_that_cell() {
    // The tesseract at the identity, h = ½: the section is the cell w = ½ itself, a cube.
    let t = mesh::tesseract();
    let Some(r) = renderer("a_hyperplane_through_a_boundary_cell_draws_that_cell", &t) else {
        return;
    };
    for h in [0.5, -0.5] {
        let mut scene = Scene::default();
        scene.slice.mode = ViewMode::Slice;
        scene.slice.offset = h;
        let img = r
            .render(&scene.view(), &Rot4::IDENTITY, [W, H])
            .expect("render");
        let lit_count = (0..H)
            .flat_map(|y| (0..W).map(move |x| (x, y)))
            .filter(|&(x, y)| lit(&img, x, y, scene.style.background))
            .count();
        assert!(
            lit_count > 5000,
            "h = {h}: the cube is drawn ({lit_count} px)"
        );
    }
    // Beyond the object nothing is drawn.
    let mut scene = Scene::default();
    scene.slice.mode = ViewMode::Slice;
    scene.slice.offset = 0.7;
    let img = r
        .render(&scene.view(), &Rot4::IDENTITY, [W, H])
        .expect("render");
    assert!(
        (0..H).all(|y| (0..W).all(|x| !lit(&img, x, y, scene.style.background))),
        "an empty section draws nothing"
    );
}

#[test]
fn golden_slices() {
    let c24 = mesh::builtin("24-cell").expect("24-cell");
    let Some(mut r) = renderer("golden_slices", &c24) else {
        return;
    };
    let mut g = common::golden::Goldens::default();
    let mut scene = Scene::default();
    scene.slice.mode = ViewMode::Slice;
    scene.slice.offset = 0.1;
    let img = r.render(&scene.view(), &generic(), [W, H]).expect("render");
    g.check("slice-24-cell", &img, [W, H]);
    scene.slice.color = hyperarc::scene::SliceColor::Normal;
    let img = r.render(&scene.view(), &generic(), [W, H]).expect("render");
    g.check("slice-24-cell-by-normal", &img, [W, H]);
    let c120 = mesh::builtin("120-cell").expect("120-cell");
    r.set_mesh(&c120).expect("upload");
    let mut both = Scene::default();
    both.slice.mode = ViewMode::Both;
    both.slice.trace = true;
    both.slice.offset = 0.0;
    let size = [2 * W, H];
    let img = r.render(&both.view(), &generic(), size).expect("render");
    g.check("both-120-cell-trace", &img, size);
    g.finish();
}

/// A star polytope's slice: its cells pass through themselves, so the section is no
/// convex hull. The CPU cuts each cell as the cones from its centre over its face
/// triangles, as the GPU does; each pixel well inside one of the CPU's polygons is lit,
/// each far from all of them dark.
#[test]
fn a_star_polytopes_slice_is_the_cones_the_gpu_fills() {
    let test = "a_star_polytopes_slice_is_the_cones_the_gpu_fills";
    for (name, h) in [("small-stellated-120-cell", 0.15), ("great-120-cell", -0.1)] {
        let m = mesh::builtin(name).expect("mesh");
        assert!(m.self_intersecting(), "{name}");
        let Some(r) = renderer(test, &m) else {
            return;
        };
        let mut scene = Scene::default();
        scene.slice.mode = ViewMode::Slice;
        scene.slice.offset = h;
        let rot = generic();
        let img = r.render(&scene.view(), &rot, [W, H]).expect("render");
        let _ = image::save_buffer(
            std::env::temp_dir().join(format!("hyperarc-star-slice-{name}.png")),
            &img,
            W,
            H,
            image::ExtendedColorType::Rgba8,
        );
        let s = mesh::section(&m, &rot, f64::from(h)).expect("finite");
        assert!(
            s.faces.len() > 100,
            "{name}: the cones' pieces ({})",
            s.faces.len()
        );
        let px = screen_points(&scene, &s);
        let polys: Vec<Vec<DVec2>> = s
            .faces
            .iter()
            .map(|f| {
                let p: Vec<DVec2> = f.vertices.iter().map(|&i| px[i as usize]).collect();
                hull(p)
            })
            .filter(|p| p.len() >= 3)
            .collect();
        let bg = scene.style.background;
        let (mut inside, mut outside) = (0, 0);
        for y in 0..H {
            for x in 0..W {
                let c = DVec2::new(f64::from(x) + 0.5, f64::from(y) + 0.5);
                let depth = polys
                    .iter()
                    .map(|p| inside_by(p, c))
                    .fold(f64::NEG_INFINITY, f64::max);
                if depth > 2.0 {
                    inside += 1;
                    assert!(
                        lit(&img, x, y, bg),
                        "{name}: ({x}, {y}) is in the section but dark"
                    );
                } else if depth < -3.0 {
                    outside += 1;
                    assert!(
                        !lit(&img, x, y, bg),
                        "{name}: ({x}, {y}) is off the section but lit"
                    );
                }
            }
        }
        assert!(
            inside > 1000 && outside > 1000,
            "{name}: {inside} in, {outside} out"
        );
    }
}

/// In stereographic with curved edges the trace bends with the curved faces: its pixels lie
/// on the test's own curved trace (each face's crossing pushed to the sphere as the faces
/// are), and where that curve stands well off its chord, the chord's middle is not drawn.
#[test]
fn the_trace_curves_with_the_faces_in_stereographic() {
    let m = mesh::builtin("24-cell").expect("mesh");
    let Some(r) = renderer("the_trace_curves_with_the_faces_in_stereographic", &m) else {
        return;
    };
    let mut scene = Scene::default();
    scene.projection = scene
        .projection
        .with_kind(hyperarc::scene::ProjectionKind::Stereographic);
    scene.style.curved = true;
    scene.style.edges = false;
    scene.style.faces = false;
    scene.style.vertices = false;
    scene.slice.trace = true;
    let h = 0.55f32;
    scene.slice.offset = h;
    scene.camera.distance = 9.0;
    let rot = generic();
    let img = r.render(&scene.view(), &rot, [W, H]).expect("render");
    let magenta = |x: i32, y: i32| {
        if x < 0 || y < 0 || x >= W as i32 || y >= H as i32 {
            return false;
        }
        let i = ((y as u32 * W + x as u32) * 4) as usize;
        img[i] > 150 && img[i + 1] < 110 && img[i + 2] > 130
    };
    // The test's own trace: each face triangle's crossing with w = h, pushed from the flat
    // triangle to the radius its corners' radii give (unit circumradius, so 1).
    let world: Vec<Vec4> = m
        .vertices()
        .iter()
        .map(|&v| rot.rotate_f32(v / m.circumradius()))
        .collect();
    let px = |p: Vec4| {
        let (x, y) = common::screen::image_point(&scene, [W, H], p);
        DVec2::new(f64::from(x), f64::from(y))
    };
    let mut curve: Vec<DVec2> = Vec::new();
    let mut bends: Vec<(f64, DVec2, DVec2)> = Vec::new();
    for f in 0..m.faces().len() {
        let ids = &m.faces()[f];
        for k in 1..ids.len() - 1 {
            let t = [
                world[ids[0] as usize],
                world[ids[k] as usize],
                world[ids[k + 1] as usize],
            ];
            let cuts: Vec<Vec4> = (0..3)
                .filter_map(|i| {
                    let (p, q) = (t[i], t[(i + 1) % 3]);
                    ((p.w > h) != (q.w > h)).then(|| p.lerp(q, (h - p.w) / (q.w - p.w)))
                })
                .collect();
            let [ca, cb] = cuts[..] else { continue };
            let at = |s: f32| {
                let flat = ca.lerp(cb, s);
                flat / flat.length()
            };
            for i in 0..=32 {
                curve.push(px(at(i as f32 / 32.0)));
            }
            let (mid, chord) = (px(at(0.5)), (px(ca) + px(cb)) * 0.5);
            bends.push(((mid - chord).length(), mid, chord));
        }
    }
    let mut drawn = 0;
    // Inside the picture (at its rim the greatly magnified arcs run off it).
    for y in 8..H as i32 - 8 {
        for x in 8..W as i32 - 8 {
            if magenta(x, y) {
                drawn += 1;
                let p = DVec2::new(f64::from(x) + 0.5, f64::from(y) + 0.5);
                let near = curve
                    .iter()
                    .map(|c| (*c - p).length())
                    .fold(f64::MAX, f64::min);
                assert!(
                    near < 3.0,
                    "a trace pixel at ({x}, {y}) is {near:.1} px off the curve"
                );
            }
        }
    }
    assert!(drawn > 200, "the trace is drawn ({drawn} pixels)");
    // Crossings that bend visibly, whose chord's middle is clear of every part of the
    // trace: there the straight trace would be drawn and the curved one is not.
    let clear = |p: DVec2| curve.iter().all(|c| (*c - p).length() > 5.0);
    let lit_near =
        |p: DVec2| (-1..=1).any(|dy| (-1..=1).any(|dx| magenta(p.x as i32 + dx, p.y as i32 + dy)));
    let inside =
        |p: DVec2| p.x > 8.0 && p.y > 8.0 && p.x < f64::from(W) - 8.0 && p.y < f64::from(H) - 8.0;
    let bent: Vec<_> = bends
        .iter()
        .filter(|(off, mid, chord)| *off > 6.0 && clear(*chord) && inside(*mid) && inside(*chord))
        .collect();
    assert!(
        !bent.is_empty(),
        "some crossing bends visibly, clear of the rest"
    );
    for (off, mid, chord) in bent {
        assert!(
            lit_near(*mid),
            "the curve's middle is drawn ({off:.1} px off its chord)"
        );
        assert!(!lit_near(*chord), "the chord's middle is not ({off:.1} px)");
    }
}
