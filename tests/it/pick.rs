//! Pointing at the object: the CPU pick names the vertex, edge or cell under a pixel and
//! agrees with the GPU picture about what is drawn; `center` brings an element to the 4D
//! eye by the shortest, simple turn, checked against a reference computed here.

use crate::common;

use glam::{DVec4, Vec2, Vec4};
use hyperarc::math::{Plane, Rot4, RotationKind};
use hyperarc::mesh::{self, Mesh4};
use hyperarc::render::HeadlessRender;
use hyperarc::scene::Scene;
use hyperarc::scene::pick::{self, Element};

pub(crate) const W: u32 = 320;
pub(crate) const H: u32 = 240;

pub(crate) fn generic() -> Rot4 {
    let r = |p, d: f64| Rot4::from_plane_angle(p, d.to_radians()).expect("finite");
    r(Plane::Xw, 25.0) * r(Plane::Yz, 35.0) * r(Plane::Zw, 15.0)
}

/// A scene framed on `mesh` at `rot`, as the window frames it.
pub(crate) fn framed_scene(mesh: &Mesh4, rot: &Rot4) -> Scene {
    let mut scene = Scene::default();
    scene.camera.distance = hyperarc::scene::framing::framed_distance(
        mesh,
        rot,
        &scene.projection,
        &scene.camera,
        W as f32 / H as f32,
    );
    scene
}

/// What the pick names at the middle of the `W`×`H` picture of `scene`.
pub(crate) fn at_the_middle(m: &Mesh4, rot: &Rot4, scene: &Scene) -> Option<Element> {
    pick::pick(
        m,
        rot,
        &scene.view(),
        [W, H],
        1.0,
        Vec2::new(W as f32 / 2.0, H as f32 / 2.0),
    )
}

/// Mesh `name` on the GPU (a loud skip without one), the generic turn, and the scene framed
/// on it as the window frames it.
fn on_gpu(test: &str, name: &str) -> Option<(Mesh4, HeadlessRender, Rot4, Scene)> {
    let m = mesh::builtin(name).expect("mesh");
    common::gpu::gpu_or_skip(test)?;
    let r = HeadlessRender::new(false, &m).expect("renderer");
    let rot = generic();
    let scene = framed_scene(&m, &rot);
    Some((m, r, rot, scene))
}

/// Where the test's own projection (tests/common/screen.rs) puts model point `v`.
fn pixel_of(scene: &Scene, mesh: &Mesh4, rot: &Rot4, v: Vec4) -> Vec2 {
    let world = rot.rotate_f32(v / mesh.circumradius());
    let (x, y) = common::screen::image_point(scene, [W, H], world);
    Vec2::new(x, y)
}

#[test]
fn a_vertex_and_an_edge_are_picked_where_they_are_drawn() {
    let m = mesh::tesseract();
    let rot = generic();
    let scene = framed_scene(&m, &rot);
    let view = scene.view();
    for (i, &v) in m.vertices().iter().enumerate() {
        let at = pixel_of(&scene, &m, &rot, v) + Vec2::new(1.5, -1.0);
        assert_eq!(
            pick::pick(&m, &rot, &view, [W, H], 1.0, at),
            Some(Element::Vertex(i))
        );
    }
    // An edge at its middle (far from its ends), when no other edge crosses there.
    let mut checked = 0;
    for (i, &[a, b]) in m.edges().iter().enumerate() {
        let mid = (m.vertices()[a as usize] + m.vertices()[b as usize]) * 0.5;
        let at = pixel_of(&scene, &m, &rot, mid);
        let hit = pick::pick(&m, &rot, &view, [W, H], 1.0, at);
        // A vertex drawn over this edge's middle takes the click, as it should.
        if let Some(Element::Vertex(v)) = hit {
            let pv = pixel_of(&scene, &m, &rot, m.vertices()[v]);
            assert!((pv - at).length() < 8.0, "vertex {v} at edge {i}'s middle");
            continue;
        }
        if matches!(hit, Some(Element::Edge(_))) {
            checked += 1;
            let Some(Element::Edge(j)) = hit else {
                unreachable!()
            };
            if j != i {
                // Another edge crosses this midpoint on screen: both must pass it.
                let [c, d] = m.edges()[j];
                let (pc, pd) = (
                    pixel_of(&scene, &m, &rot, m.vertices()[c as usize]),
                    pixel_of(&scene, &m, &rot, m.vertices()[d as usize]),
                );
                let t = ((at - pc).dot(pd - pc) / (pd - pc).length_squared()).clamp(0.0, 1.0);
                assert!(
                    (pc + (pd - pc) * t - at).length() < 6.0,
                    "edge {j} at edge {i}'s middle"
                );
                continue;
            }
        }
        assert_eq!(hit, Some(Element::Edge(i)), "edge {i}'s middle");
    }
    assert!(checked >= 24, "{checked} of 32 edges checked");
}

/// Judges a pick against a GPU picture of `scene` on a grid of pixels (every `step`),
/// away from the antialiased rims of what is drawn: a pixel is judged where its whole
/// 5 × 5 neighbourhood agrees on the GPU. Returns how many were judged, on how many the
/// pick disagrees about whether something is drawn, and what it named.
fn judge(
    rgba: &[u8],
    scene: &Scene,
    step: usize,
    pick_at: impl Fn(Vec2) -> Option<Element>,
) -> (usize, usize, Vec<Element>) {
    let bg = scene.style.background.map(|c| (c * 255.0).round() as i32);
    let drawn = |x: u32, y: u32| {
        let i = 4 * (y * W + x) as usize;
        (0..3).any(|c| (i32::from(rgba[i + c]) - bg[c]).abs() > 12)
    };
    let (mut judged, mut wrong, mut hits) = (0, 0, Vec::new());
    for y in (4..H - 4).step_by(step) {
        for x in (4..W - 4).step_by(step) {
            let here = drawn(x, y);
            let uniform = (x - 2..=x + 2).all(|a| (y - 2..=y + 2).all(|b| drawn(a, b) == here));
            if !uniform {
                continue;
            }
            judged += 1;
            let hit = pick_at(Vec2::new(x as f32 + 0.5, y as f32 + 0.5));
            if hit.is_some() != here {
                wrong += 1;
            }
            hits.extend(hit);
        }
    }
    (judged, wrong, hits)
}

#[test]
fn the_cpu_pick_agrees_with_the_gpu_picture_on_what_is_drawn() {
    for name in ["tesseract", "24-cell", "x3o3x3o"] {
        let Some((m, r, rot, scene)) = on_gpu("the_cpu_pick_agrees_with_the_gpu_picture", name)
        else {
            return;
        };
        let view = scene.view();
        let rgba = r.render(&view, &rot, [W, H]).expect("render");
        let (judged, wrong, _) = judge(&rgba, &scene, 7, |at| {
            pick::pick(&m, &rot, &view, [W, H], 1.0, at)
        });
        assert!(judged > 500, "{name}: {judged} pixels judged");
        assert!(
            wrong * 100 <= judged,
            "{name}: the pick and the picture disagree on {wrong} of {judged} pixels"
        );
    }
}

#[test]
fn a_face_pick_names_the_front_cell_and_the_background_nothing() {
    let m = mesh::tesseract();
    let rot = generic();
    let scene = framed_scene(&m, &rot);
    let view = scene.view();
    // Inside the projected tesseract, away from its edges and dots, a cell is named.
    let mut cells = std::collections::BTreeSet::new();
    for y in (0..H).step_by(5) {
        for x in (0..W).step_by(5) {
            let at = Vec2::new(x as f32, y as f32);
            if let Some(Element::Cell(c)) = pick::pick(&m, &rot, &view, [W, H], 1.0, at) {
                assert!(c < 8);
                cells.insert(c);
            }
        }
    }
    // A generic 3D view of the projected hull shows three of its faces, one cell each.
    assert!(cells.len() >= 3, "the front cells are found: {cells:?}");
    assert_eq!(
        pick::pick(&m, &rot, &view, [W, H], 1.0, Vec2::new(1.0, 1.0)),
        None,
        "the corner is background"
    );
}

#[test]
fn center_lands_the_element_on_plus_w_by_the_shortest_simple_turn() {
    let meshes = ["tesseract", "120-cell", "x3o3x3o", "24-cell"];
    let starts = [Rot4::IDENTITY, generic(), generic() * generic()];
    for name in meshes {
        let m = mesh::builtin(name).expect("mesh");
        let picks = [
            Element::Cell(m.cells().len() - 1),
            Element::Face(m.faces().len() / 2),
            Element::Edge(m.edges().len() / 3),
            Element::Vertex(1),
        ];
        for rot in &starts {
            for e in picks {
                let (turn, angle_deg) = pick::turn_to_eye(&m, e, rot).expect("turn");
                // The reference: the centre as the test computes it, rotated, and the
                // angle between it and +w.
                let ids: Vec<u32> = match e {
                    Element::Vertex(i) => vec![i as u32],
                    Element::Edge(i) => m.edges()[i].to_vec(),
                    Element::Face(i) => m.faces()[i].clone(),
                    Element::Cell(i) => {
                        let mut v: Vec<u32> = m.cells()[i]
                            .iter()
                            .flat_map(|&f| m.faces()[f as usize].clone())
                            .collect();
                        v.sort_unstable();
                        v.dedup();
                        v
                    }
                };
                let c: DVec4 = ids
                    .iter()
                    .map(|&i| m.vertices()[i as usize].as_dvec4())
                    .sum::<DVec4>()
                    / ids.len() as f64;
                let seen = rot.rotate(c).normalize();
                let want_deg = seen.w.clamp(-1.0, 1.0).acos().to_degrees();
                // The centre is summed in f32, as the mesh stores it.
                assert!(
                    (angle_deg - want_deg).abs() < 1e-4,
                    "{name} {e:?}: {angle_deg} against {want_deg}"
                );
                let landed = (turn * *rot).rotate(c).normalize();
                assert!(
                    (landed - DVec4::W).length() < 1e-6,
                    "{name} {e:?}: the centre lands on +w ({landed:?})"
                );
                let d = turn.decompose();
                assert!(
                    matches!(d.kind, RotationKind::Simple | RotationKind::Identity),
                    "{name} {e:?}: a simple turn ({:?})",
                    d.kind
                );
                assert!(
                    (d.angles[0].to_degrees() - want_deg).abs() < 1e-4 && d.angles[1].abs() < 1e-6,
                    "{name} {e:?}: by the angle between them ({:?})",
                    d.angles
                );
            }
        }
    }
}

#[test]
fn bad_elements_are_refused_with_the_valid_range() {
    let m = mesh::tesseract();
    let e = pick::turn_to_eye(&m, Element::Cell(8), &Rot4::IDENTITY).expect_err("no cell 8");
    assert_eq!(
        e.to_string(),
        "cell 8 does not exist: the mesh has 8 cells (0 to 7)"
    );
    assert!(hyperarc::scene::pick_facts::describe(&m, Element::Edge(32)).is_err());
    let d = hyperarc::scene::pick_facts::describe(&m, Element::Cell(0)).expect("cell 0");
    assert!(d.starts_with("cell 0, a cube (6 faces)"), "{d}");
    assert!(d.contains("6 faces") && d.contains("6 neighbours"), "{d}");
    // No "-0.000": the card once wrote the +z cell's normal (-0.000, 0.000, 1.000, 0.000).
    let all: Vec<String> = (0..8)
        .map(|i| hyperarc::scene::pick_facts::describe(&m, Element::Cell(i)).expect("a cell"))
        .collect();
    assert!(all.iter().all(|d| !d.contains("-0.000")), "{all:#?}");
    assert!(
        all.iter().any(|d| d
            .contains("centre (x 0.000, y 0.000, z 1.000, w 0.000), normal (x 0.000, y 0.000, z 1.000, w 0.000)")),
        "{all:#?}"
    );
}

#[test]
fn the_center_command_prints_p_q_and_the_angle_and_refuses_bad_input() {
    let bin = env!("CARGO_BIN_EXE_hyperarc");
    let out = std::process::Command::new(bin)
        .args(["center", "--mesh", "tesseract", "--vertex", "0", "--json"])
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON object");
    // Vertex 0 of the tesseract is (−½, −½, −½, −½): 120° from +w.
    assert!(
        (v["angle_deg"].as_f64().expect("angle") - 120.0).abs() < 1e-9,
        "{v}"
    );
    let q = |k: &str| {
        let o = &v[k];
        glam::DQuat::from_xyzw(
            o["x"].as_f64().expect("x"),
            o["y"].as_f64().expect("y"),
            o["z"].as_f64().expect("z"),
            o["w"].as_f64().expect("w"),
        )
    };
    let r = Rot4::from_pair(q("p"), q("q")).expect("unit");
    let landed = r.rotate(DVec4::new(-0.5, -0.5, -0.5, -0.5)).normalize();
    assert!((landed - DVec4::W).length() < 1e-9, "{landed:?}");
    for (args, says) in [
        (
            vec!["--cell", "9"],
            "cell 9 does not exist: the mesh has 8 cells (0 to 7)",
        ),
        (vec![], "name the element"),
        (vec!["--cell", "1", "--vertex", "2"], "name one element"),
    ] {
        let out = std::process::Command::new(bin)
            .args(["center", "--mesh", "tesseract"])
            .args(&args)
            .output()
            .expect("runs");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            !out.status.success() && err.contains(says),
            "{args:?}: {err}"
        );
    }
}

/// Runs `hyperarc pick` and returns its JSON.
fn cli_pick(args: &[&str]) -> serde_json::Value {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_hyperarc"))
        .arg("pick")
        .args(args)
        .arg("--json")
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("one JSON object")
}

#[test]
fn the_pick_command_names_what_render_draws_at_a_pixel() {
    if common::gpu::gpu_or_skip("the_pick_command_names_what_render_draws_at_a_pixel").is_none() {
        return;
    }
    let dir = std::env::temp_dir().join(format!("hyperarc-pick-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let png = dir.join("p.png");
    let view = [
        "--mesh", "24-cell", "--plane", "xw", "--angle", "20", "--width", "160", "--height", "120",
    ];
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_hyperarc"))
        .arg("render")
        .args(view)
        .arg("-o")
        .arg(&png)
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let img = image::open(&png).expect("png").to_rgba8();
    let bg = *img.get_pixel(0, 0);
    let drawn = |x: u32, y: u32| {
        let p = img.get_pixel(x, y);
        (0..3).any(|c| p[c].abs_diff(bg[c]) > 12)
    };
    let (mut judged, mut wrong) = (0, 0);
    for y in (6..114).step_by(12) {
        for x in (6..154).step_by(12) {
            let here = drawn(x, y);
            if !(x - 2..=x + 2).all(|a| (y - 2..=y + 2).all(|b| drawn(a, b) == here)) {
                continue;
            }
            judged += 1;
            let (xs, ys) = (x.to_string(), y.to_string());
            let mut args = view.to_vec();
            args.extend(["--x", &xs, "--y", &ys]);
            let v = cli_pick(&args);
            if (v["kind"] != "none") != here {
                wrong += 1;
            }
        }
    }
    assert!(judged >= 40, "{judged} pixels judged");
    assert!(
        wrong * 20 <= judged,
        "pick and render disagree on {wrong} of {judged} pixels"
    );
    // Off the picture: refused with the range.
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_hyperarc"))
        .args([
            "pick", "--width", "160", "--height", "120", "--x", "160", "--y", "5",
        ])
        .output()
        .expect("runs");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && err.contains("x is 0 to 159"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// Pixels whose colour is the highlight's gold (red high, green a little lower, blue low).
fn gold(img: &[u8]) -> usize {
    img.chunks(4)
        .filter(|p| p[0] > 150 && p[1] > 90 && f32::from(p[1]) < 0.9 * f32::from(p[0]) && p[2] < 90)
        .count()
}

#[test]
fn hidden_and_highlighted_cells_are_drawn_so_and_saved_in_the_scene() {
    use hyperarc::scene::{CellMarks, StylePreset};
    let m = mesh::tesseract();
    let rot = generic();
    let mut scene = framed_scene(&m, &rot);
    scene.style = StylePreset::Solid.style_for(hyperarc::scene::MeshSize::of(&m));
    // Shrunk, each cell stands on its own: a hidden one leaves a gap (unshrunk, its
    // neighbours' copies of its faces would close it).
    scene.style.cells.shrink = 0.75;
    // The cell the pick names at the picture's middle: the one in front there.
    let Some(Element::Cell(front)) = at_the_middle(&m, &rot, &scene) else {
        panic!("a cell at the middle");
    };
    let Some(mut r) = common::gpu::gpu_or_skip("hidden_and_highlighted_cells")
        .map(|_| hyperarc::render::HeadlessRender::new(false, &m).expect("renderer"))
    else {
        return;
    };
    let mut draw = |hidden: &[u32], lit: &[u32]| {
        r.set_mesh(&m.clone().with_cell_marks(hidden, lit))
            .expect("upload");
        r.render(&scene.view(), &rot, [W, H]).expect("render")
    };
    let c = u32::try_from(front).expect("small");
    let plain = draw(&[], &[]);
    let lit = draw(&[], &[c]);

    let hidden = draw(&[c], &[]);
    for (name, img) in [("plain", &plain), ("lit", &lit), ("hidden", &hidden)] {
        let _ = image::save_buffer(
            std::env::temp_dir().join(format!("hyperarc-marks-{name}.png")),
            img,
            W,
            H,
            image::ExtendedColorType::Rgba8,
        );
    }
    assert!(
        gold(&lit) > gold(&plain) + 500,
        "highlighted: {} gold pixels, before {}",
        gold(&lit),
        gold(&plain)
    );
    let changed = common::golden::differing_pixels(&plain, &hidden);
    assert!(
        changed > 500,
        "hiding the front cell changes {changed} pixels"
    );
    // The pick looks past it.
    let marked = m.clone().with_cell_marks(&[c], &[]);
    let behind = at_the_middle(&marked, &rot, &scene);
    assert!(
        matches!(behind, Some(Element::Cell(b)) if b != front),
        "{behind:?}"
    );
    // Marks are part of the scene file.
    scene.style.marks = CellMarks {
        hidden: vec![c],
        highlighted: vec![1, 2],
    };
    let text = scene.to_json().expect("JSON");
    let back = hyperarc::scene::Scene::from_json(&text).expect("a scene");
    assert_eq!(back.style.marks, scene.style.marks);
}

/// The hover outline lies where the test's own projection puts the element: a vertex at
/// its pixel, an edge from end to end, a cell as every side of its faces (a cube: 12).
#[test]
fn the_hover_outline_is_drawn_where_the_element_is() {
    use hyperarc::scene::outline::outline;
    let m = mesh::tesseract();
    let rot = generic();
    let scene = framed_scene(&m, &rot);
    let view = scene.view();
    let near = |a: Vec2, b: Vec2| (a - b).length() < 0.01;
    for (i, &v) in m.vertices().iter().enumerate() {
        let lines = outline(&m, &rot, &view, [W, H], Element::Vertex(i), 0.0);
        assert_eq!(lines.len(), 1);
        assert!(
            near(lines[0][0], pixel_of(&scene, &m, &rot, v)),
            "vertex {i}"
        );
    }
    for (i, &[a, b]) in m.edges().iter().enumerate() {
        let lines = outline(&m, &rot, &view, [W, H], Element::Edge(i), 0.0);
        let (pa, pb) = (
            pixel_of(&scene, &m, &rot, m.vertices()[a as usize]),
            pixel_of(&scene, &m, &rot, m.vertices()[b as usize]),
        );
        assert_eq!(lines.len(), 1);
        assert_eq!(lines[0].len(), 2, "straight: one segment");
        assert!(near(lines[0][0], pa) && near(lines[0][1], pb), "edge {i}");
    }
    let cell = outline(&m, &rot, &view, [W, H], Element::Cell(3), 0.0);
    assert_eq!(cell.len(), 12, "a cube's twelve sides");
    // Curved, an edge is a polyline from the same ends through more points.
    let curved = outline(&m, &rot, &view, [W, H], Element::Edge(0), 1.0);
    assert!(curved[0].len() > 2);
    let [a, b] = m.edges()[0];
    assert!(near(
        curved[0][0],
        pixel_of(&scene, &m, &rot, m.vertices()[a as usize])
    ));
    assert!(near(
        *curved[0].last().expect("points"),
        pixel_of(&scene, &m, &rot, m.vertices()[b as usize])
    ));
    // A bad element outlines nothing.
    assert!(outline(&m, &rot, &view, [W, H], Element::Cell(8), 0.0).is_empty());
}

/// In the slice view a section face names its cell: the CPU pick agrees with the GPU's
/// slice picture on what is drawn, and every cell it names is cut by the hyperplane.
#[test]
fn the_slice_pick_agrees_with_the_gpu_slice_picture() {
    use hyperarc::scene::ViewMode;
    use hyperarc::scene::pick_slice::pick_slice;
    for name in ["tesseract", "24-cell", "x3o3x3o"] {
        let Some((m, r, rot, mut scene)) =
            on_gpu("the_slice_pick_agrees_with_the_gpu_slice_picture", name)
        else {
            return;
        };
        scene.slice.mode = ViewMode::Slice;
        scene.slice.offset = 0.1;
        let view = scene.view();
        let rgba = r.render(&view, &rot, [W, H]).expect("render");
        let (judged, wrong, hits) = judge(&rgba, &scene, 5, |at| {
            pick_slice(&m, &rot, &view, [W, H], at)
        });
        let named: std::collections::BTreeSet<usize> = hits
            .iter()
            .filter_map(|e| match e {
                Element::Cell(c) => Some(*c),
                _ => None,
            })
            .collect();
        assert!(judged > 500, "{name}: {judged} pixels judged");
        assert!(
            wrong * 100 <= judged,
            "{name}: the slice pick and picture disagree on {wrong} of {judged} pixels"
        );
        // Each named cell straddles the hyperplane w = 0.1 after the turn (computed here).
        assert!(named.len() >= 2, "{name}: {named:?}");
        for &c in &named {
            let ws: Vec<f32> = m.cells()[c]
                .iter()
                .flat_map(|&f| m.faces()[f as usize].iter())
                .map(|&v| {
                    rot.rotate_f32(m.vertices()[v as usize] / m.circumradius())
                        .w
                })
                .collect();
            let (lo, hi) = ws
                .iter()
                .fold((f32::MAX, f32::MIN), |(a, b), &w| (a.min(w), b.max(w)));
            assert!(lo < 0.1 && hi > 0.1, "{name}: cell {c} is cut ({lo}..{hi})");
        }
    }
}

/// `n` pixels scattered over a `w × h` picture by a fixed linear congruential sequence.
pub(crate) fn scatter(n: usize, [w, h]: [u32; 2]) -> Vec<(u32, u32)> {
    let mut s: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut next = |m: u32| {
        s = s
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        ((s >> 33) % u64::from(m)) as u32
    };
    (0..n).map(|_| (next(w), next(h))).collect()
}

#[test]
fn the_gpu_id_pass_equals_the_cpu_twin_on_many_random_pixels() {
    for name in ["tesseract", "24-cell", "x3o3x3o", "120-cell"] {
        let Some((m, r, rot, scene)) = on_gpu("the_gpu_id_pass_equals_the_cpu_twin", name) else {
            return;
        };
        let view = scene.view();
        let gpu = r.face_ids(&view, &rot, [W, H], [0, 0, W, H]).expect("ids");
        assert_eq!(gpu.len(), (W * H) as usize);
        let pixels = scatter(3000, [W, H]);
        let (mut on_faces, mut wrong) = (0, 0);
        for &(x, y) in &pixels {
            let g = gpu[(y * W + x) as usize];
            let at = Vec2::new(x as f32 + 0.5, y as f32 + 0.5);
            let c = pick::front_face_at(&m, &rot, &view, [W, H], at);
            on_faces += usize::from(g.is_some());
            wrong += usize::from(g != c);
        }
        eprintln!(
            "{name}: {wrong} of {} differ, {on_faces} on faces",
            pixels.len()
        );
        assert!(on_faces > 600, "{name}: only {on_faces} pixels on faces");
        // Only pixels on a triangle's boundary may fall either way.
        assert!(
            wrong * 200 <= pixels.len(),
            "{name}: the GPU and the twin disagree on {wrong} of {} pixels",
            pixels.len()
        );
        // A click's pick draws and reads one pixel: the same face as the whole picture.
        for &(x, y) in pixels.iter().take(12) {
            let one = r
                .face_ids(&view, &rot, [W, H], [x, y, 1, 1])
                .expect("one id");
            assert_eq!(one, vec![gpu[(y * W + x) as usize]], "{name} at {x}, {y}");
        }
    }
}

#[test]
fn the_pick_command_reads_the_gpu_id_pass_beside_the_twin() {
    if common::gpu::gpu_or_skip("the_pick_command_reads_the_gpu_id_pass").is_none() {
        return;
    }
    let base = [
        "--mesh", "24-cell", "--plane", "xw", "--angle", "20", "--width", "160", "--height", "120",
    ];
    let mut agreed = 0;
    for (x, y) in [(80, 60), (70, 55), (95, 66), (3, 3)] {
        let (xs, ys) = (x.to_string(), y.to_string());
        let mut args = base.to_vec();
        args.extend(["--x", &xs, "--y", &ys, "--gpu"]);
        let v = cli_pick(&args);
        let g = &v["gpu"];
        assert!(g.is_object(), "{v}");
        if (x, y) == (3, 3) {
            assert!(
                g["face"].is_null() && g["twin_face"].is_null(),
                "the corner is empty: {v}"
            );
        } else if g["face"] == g["twin_face"] && g["face"].is_u64() {
            agreed += 1;
        }
    }
    assert!(
        agreed >= 2,
        "the GPU and the twin name the same face at the centre pixels"
    );
}

#[test]
fn the_gpu_cell_ids_follow_the_solid_picture_gaps_included() {
    let Some((m, r, rot, mut scene)) =
        on_gpu("the_gpu_cell_ids_follow_the_solid_picture", "120-cell")
    else {
        return;
    };
    scene.style = hyperarc::scene::StylePreset::Solid.style_for(hyperarc::scene::MeshSize::of(&m));
    assert!(scene.style.cells.shrink < 1.0 && scene.style.cells.cull_back);
    let view = scene.view();
    let rgba = r.render(&view, &rot, [W, H]).expect("render");
    let cells = r.cell_ids(&view, &rot, [W, H], [0, 0, W, H]).expect("ids");
    // Where the picture shows a cell the id pass names one, and where it shows the
    // background (the gaps between shrunk cells among them) it names none.
    let (judged, wrong, hits) = judge(&rgba, &scene, 5, |at| {
        cells[(at.y as u32 * W + at.x as u32) as usize].map(Element::Cell)
    });
    assert!(judged > 1000, "{judged} pixels judged");
    assert!(
        wrong * 100 <= judged,
        "{wrong} of {judged} pixels disagree with the picture"
    );
    assert!(hits.len() > 300);
    // The gaps: pixels the unshrunk faces cover but the shrunk cells leave open.
    let gaps = scatter(3000, [W, H])
        .into_iter()
        .filter(|&(x, y)| {
            let at = Vec2::new(x as f32 + 0.5, y as f32 + 0.5);
            cells[(y * W + x) as usize].is_none()
                && pick::front_face_at(&m, &rot, &view, [W, H], at).is_some()
        })
        .count();
    assert!(
        gaps > 30,
        "only {gaps} gap pixels: the ids are not the shrunk cells"
    );
    // Only cells the culling keeps: none of them faces away from the 4D eye.
    let named: std::collections::BTreeSet<usize> = cells.iter().flatten().copied().collect();
    assert!(
        named.len() < m.cells().len() / 2 + 10,
        "{} cells named",
        named.len()
    );
}

/// In the solid style (opaque, unshrunk, nothing culled) a tesseract turned in xyz alone
/// shows only the outer cube of its projection: every other cell lies inside it. So a click
/// may name only that cube's vertices and edges (all at one w), though in the translucent
/// style the same clicks name the inner cube's too.
#[test]
fn in_the_solid_style_no_hidden_vertex_or_edge_is_picked() {
    let m = mesh::tesseract();
    let r = |p, d: f64| Rot4::from_plane_angle(p, d.to_radians()).expect("finite");
    let rot = r(Plane::Xy, 20.0) * r(Plane::Yz, 30.0);
    let mut scene = framed_scene(&m, &rot);
    let named_w = |scene: &Scene| {
        let mut ws = std::collections::BTreeSet::new();
        for y in (0..H).step_by(3) {
            for x in (0..W).step_by(3) {
                let at = Vec2::new(x as f32 + 0.5, y as f32 + 0.5);
                let ends: Vec<u32> = match pick::pick(&m, &rot, &scene.view(), [W, H], 1.0, at) {
                    Some(Element::Vertex(v)) => vec![v as u32],
                    Some(Element::Edge(e)) => m.edges()[e].to_vec(),
                    _ => Vec::new(),
                };
                for v in ends {
                    ws.insert(m.vertices()[v as usize].w as i32);
                }
            }
        }
        ws
    };
    assert_eq!(
        named_w(&scene).len(),
        2,
        "translucent: both cubes' elements are named"
    );
    scene.style = hyperarc::scene::StylePreset::Solid.style_for(hyperarc::scene::MeshSize::of(&m));
    scene.style.cells.shrink = 1.0;
    scene.style.cells.cull_back = false;
    scene.style.vertices = true;
    let solid = named_w(&scene);
    assert_eq!(
        solid.len(),
        1,
        "solid: only the outer cube's, at one w: {solid:?}"
    );
}
