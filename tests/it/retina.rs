//! The retina: the GPU's layers hold, at each voxel, the cell the CPU twin finds by ray
//! casting (`scene::retina::RetinaTwin`), on convex polytopes at random orientations in both
//! projections, at voxels away from cell boundaries; the tesseract's known cases hold; and
//! `hyperarc retina` refuses bad points files.

use glam::{DQuat, Vec3};
use hyperarc::math::{Plane, Rot4};
use hyperarc::render::HeadlessRender;
use hyperarc::scene::retina::{Layering, RetinaTwin, extent};
use hyperarc::scene::{Projection4, ProjectionKind, Scene, ViewMode};

const GRID: u32 = 96;
const LAYERS: u32 = 24;

/// A reproducible rotation from `seed` (two unit quaternions from a small LCG).
fn random_rot(seed: u64) -> Rot4 {
    let mut s = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1);
    let mut next = || {
        s = s
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        ((s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    };
    let p = DQuat::from_xyzw(next(), next(), next(), next()).normalize();
    let q = DQuat::from_xyzw(next(), next(), next(), next()).normalize();
    Rot4::from_pair(p, q).expect("unit quaternions")
}

/// The GPU's ids and the voxel centres they stand for, for one case.
struct Case {
    twin: RetinaTwin,
    ids: Vec<Vec<u32>>,
    layering: Layering,
    extent: f32,
}

impl Case {
    fn new(
        r: &mut Option<HeadlessRender>,
        name: &str,
        rot: &Rot4,
        kind: ProjectionKind,
    ) -> Option<Self> {
        let mesh = hyperarc::mesh::builtin(name).expect("a form");
        crate::common::gpu::gpu_or_skip("retina")?;
        let renderer = match r {
            Some(h) => {
                h.set_mesh(&mesh).expect("upload");
                h
            }
            None => r.insert(HeadlessRender::new(false, &mesh).expect("renderer")),
        };
        let projection = Projection4::default().with_kind(kind);
        let mut scene = Scene::default();
        scene.slice.mode = ViewMode::Retina;
        scene.projection = projection;
        let e = extent(&mesh, rot, &projection);
        let layering = Layering::along(Vec3::Z, e, LAYERS);
        let ids = renderer
            .retina_cells(&scene.view(), rot, &layering, GRID, e)
            .expect("the retina");
        Some(Self {
            twin: RetinaTwin::new(&mesh, rot, &projection),
            ids,
            layering,
            extent: e,
        })
    }

    /// The centre of voxel (layer, row, col).
    fn centre(&self, layer: u32, row: u32, col: u32) -> Vec3 {
        let texel = 2.0 * self.extent / GRID as f32;
        Vec3::new(
            -self.extent + (col as f32 + 0.5) * texel,
            self.extent - (row as f32 + 0.5) * texel,
            self.layering.start + (layer as f32 + 0.5) * self.layering.step,
        )
    }

    fn gpu(&self, layer: u32, row: u32, col: u32) -> Option<usize> {
        self.ids[layer as usize][(row * GRID + col) as usize]
            .checked_sub(1)
            .map(|i| i as usize)
    }

    /// The twin's cell at `p`, if the same over the voxel round it (no boundary there).
    fn clear(&self, p: Vec3) -> Option<Option<usize>> {
        let h = Vec3::new(
            self.extent / GRID as f32,
            self.extent / GRID as f32,
            self.layering.step * 0.5,
        );
        let at = |d: Vec3| self.twin.seen(p + d * h).map(|(c, _)| c);
        let here = at(Vec3::ZERO);
        let probes = [Vec3::X, -Vec3::X, Vec3::Y, -Vec3::Y, Vec3::Z, -Vec3::Z];
        probes.iter().all(|&d| at(d) == here).then_some(here)
    }

    /// (agreeing, compared) over every `stride`-th voxel that sees a cell and is clear of
    /// boundaries.
    fn agreement(&self, stride: u32) -> (usize, usize) {
        let (mut agree, mut total) = (0, 0);
        for layer in 0..LAYERS {
            for row in (0..GRID).step_by(stride as usize) {
                for col in (0..GRID).step_by(stride as usize) {
                    let p = self.centre(layer, row, col);
                    let Some(want) = self.clear(p) else { continue };
                    let got = self.gpu(layer, row, col);
                    if want.is_none() && got.is_none() {
                        continue;
                    }
                    total += 1;
                    agree += usize::from(want == got);
                }
            }
        }
        (agree, total)
    }
}

#[test]
fn the_tesseract_at_the_identity_shows_only_its_nearest_cell() {
    let mesh = hyperarc::mesh::builtin("tesseract").expect("a form");
    // The cell nearest the eye: every vertex at the largest w.
    let near = (0..mesh.cells().len())
        .find(|&c| {
            mesh.cells()[c]
                .iter()
                .flat_map(|&f| mesh.faces()[f as usize].iter())
                .all(|&v| mesh.vertices()[v as usize].w > 0.0)
        })
        .expect("a cell at w > 0");
    let mut r = None;
    let Some(case) = Case::new(
        &mut r,
        "tesseract",
        &Rot4::IDENTITY,
        ProjectionKind::Perspective,
    ) else {
        return;
    };
    let mut seen = 0;
    for layer in 0..LAYERS {
        for row in 0..GRID {
            for col in 0..GRID {
                let p = case.centre(layer, row, col);
                let twin = case.twin.seen(p).map(|(c, _)| c);
                if p.abs().max_element() < 0.45 {
                    assert_eq!(twin, Some(near), "the twin at {p}");
                }
                if let Some(c) = case.gpu(layer, row, col) {
                    assert_eq!(c, near, "the GPU at {p}: only the nearest cell is seen");
                    seen += 1;
                }
            }
        }
    }
    assert!(seen > 10_000, "the whole silhouette is seen: {seen} voxels");
}

#[test]
fn after_a_30_degree_xw_turn_two_cells_are_seen_where_the_twin_says() {
    let rot = Rot4::from_plane_angle(Plane::Xw, 30f64.to_radians()).expect("finite");
    let mut r = None;
    let Some(case) = Case::new(&mut r, "tesseract", &rot, ProjectionKind::Perspective) else {
        return;
    };
    let mut cells = std::collections::BTreeSet::new();
    for layer in 0..LAYERS {
        for row in 0..GRID {
            for col in 0..GRID {
                if let Some(c) = case.gpu(layer, row, col) {
                    cells.insert(c);
                }
            }
        }
    }
    assert_eq!(cells.len(), 2, "two cells face the eye: {cells:?}");
    let (agree, total) = case.agreement(2);
    assert!(total > 2000, "{total} points compared");
    assert!(agree as f64 >= 0.98 * total as f64, "{agree} of {total}");
}

#[test]
fn gpu_and_twin_agree_on_convex_polytopes_in_both_projections() {
    let mut r = None;
    let mut report = Vec::new();
    for (i, name) in ["tesseract", "16-cell", "24-cell", "120-cell"]
        .into_iter()
        .enumerate()
    {
        for kind in [ProjectionKind::Perspective, ProjectionKind::Orthographic] {
            let rot = random_rot(i as u64 * 7 + 3);
            let Some(case) = Case::new(&mut r, name, &rot, kind) else {
                return;
            };
            let (agree, total) = case.agreement(3);
            report.push(format!("{name} {kind:?}: {agree} of {total}"));
            assert!(
                total > 1000,
                "{name} {kind:?}: only {total} points compared"
            );
            assert!(
                agree as f64 >= 0.98 * total as f64,
                "{name} {kind:?}: {agree} of {total} agree"
            );
        }
    }
    eprintln!("{}", report.join("\n"));
}

#[test]
fn bad_points_files_are_refused_with_a_message() {
    let dir = std::env::temp_dir().join(format!("hyperarc-retina-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temp dir");
    let run = |file: &std::path::Path| {
        std::process::Command::new(env!("CARGO_BIN_EXE_hyperarc"))
            .args([
                "retina",
                "--points",
                file.to_str().expect("utf-8"),
                "--json",
            ])
            .output()
            .expect("the binary runs")
    };
    for (name, text, says) in [
        (
            "short.json",
            "[[1, 2]]",
            "not a JSON list of [x, y, z] points",
        ),
        (
            "words.json",
            "{\"points\": 3}",
            "not a JSON list of [x, y, z] points",
        ),
        ("huge.json", "[[1e999, 0, 0]]", "number out of range"),
    ] {
        let path = dir.join(name);
        std::fs::write(&path, text).expect("write");
        let o = run(&path);
        assert!(!o.status.success(), "{name}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(says), "{name}: {err}");
    }
    let o = run(&dir.join("missing.json"));
    assert!(String::from_utf8_lossy(&o.stderr).contains("cannot read points file"));
    // Too many points: refused before any is looked at.
    let many = format!("[{}]", vec!["[0,0,0]"; 1_000_001].join(","));
    let path = dir.join("many.json");
    std::fs::write(&path, many).expect("write");
    let o = run(&path);
    assert!(String::from_utf8_lossy(&o.stderr).contains("at most 1000000 are read"));
    // And a good one answers in JSON.
    let path = dir.join("good.json");
    std::fs::write(&path, "[[0, 0, 0], [0, 0, 5]]").expect("write");
    let o = run(&path);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
    assert!(j["cells"][0].is_u64(), "the centre sees a cell: {j}");
    assert!(j["cells"][1].is_null(), "outside the retina nothing: {j}");
    assert_eq!(j["voxel"].as_array().expect("voxel").len(), 3);
    let _ = std::fs::remove_dir_all(&dir);
}

/// Golden images of the retina view, which a person has looked at: the tesseract after a
/// 30° xw turn (two cells, filled) and the 120-cell's cell boundaries, as `render --view
/// retina` draws them.
#[test]
fn retina_golden_images() {
    let mut g = crate::common::golden::Goldens::default();
    for (name, form, boundaries, angle) in [
        ("retina-tesseract-xw30", "tesseract", false, 30.0f64),
        ("retina-120-cell-boundaries", "120-cell", true, 20.0),
    ] {
        let mesh = hyperarc::mesh::builtin(form).expect("a form");
        let Some(r) = crate::common::gpu::gpu_or_skip("retina_golden_images")
            .map(|_| HeadlessRender::new(false, &mesh).expect("renderer"))
        else {
            return;
        };
        let rot = Rot4::from_plane_angle(Plane::Xw, angle.to_radians()).expect("finite")
            * Rot4::from_plane_angle(Plane::Yz, 0.4).expect("finite");
        let mut scene = Scene::default();
        scene.slice.mode = ViewMode::Retina;
        scene.retina.boundaries = boundaries;
        scene.camera.distance = hyperarc::scene::framing::framed_distance(
            &mesh,
            &rot,
            &scene.projection,
            &scene.camera,
            1.6,
        );
        let img = r.render(&scene.view(), &rot, [320, 200]).expect("render");
        g.check(name, &img, [320, 200]);
    }
    g.finish();
}

#[test]
fn the_path_without_compute_binning_sees_the_same_cells() {
    let mesh = hyperarc::mesh::builtin("24-cell").expect("a form");
    if crate::common::gpu::gpu_or_skip("retina unbinned").is_none() {
        return;
    }
    let rot = random_rot(11);
    let projection = Projection4::default();
    let mut scene = Scene::default();
    scene.slice.mode = ViewMode::Retina;
    let e = extent(&mesh, &rot, &projection);
    let layering = Layering::along(Vec3::Z, e, LAYERS);
    let binned = HeadlessRender::new(false, &mesh).expect("renderer");
    let plain = HeadlessRender::new(false, &mesh)
        .expect("renderer")
        .without_retina_binning();
    let a = binned
        .retina_cells(&scene.view(), &rot, &layering, GRID, e)
        .expect("binned");
    let b = plain
        .retina_cells(&scene.view(), &rot, &layering, GRID, e)
        .expect("plain");
    let seen = a.iter().flatten().filter(|&&id| id > 0).count();
    assert!(seen > 10_000, "{seen} voxels see a cell");
    let differ = a
        .iter()
        .flatten()
        .zip(b.iter().flatten())
        .filter(|(x, y)| x != y)
        .count();
    assert!(
        differ * 1000 < seen,
        "{differ} of {seen} voxels differ between the paths"
    );
}

/// Pixels in columns `xs` of the view (right of the side panel) that differ from the
/// background, and where they are.
fn lit(img: &image::RgbaImage, xs: std::ops::Range<u32>) -> Vec<(u32, u32)> {
    let bg = [13u8, 13, 17];
    let mut out = Vec::new();
    for y in 60..img.height().saturating_sub(160) {
        for x in xs.clone() {
            let p = img.get_pixel(x, y).0;
            if (0..3).any(|c| p[c].abs_diff(bg[c]) > 40) {
                out.push((x, y));
            }
        }
    }
    out
}

#[test]
fn the_window_draws_the_retina_and_its_stereo_pair() {
    let Some(mut h) = crate::common::ui::harness(
        "the_window_draws_the_retina_and_its_stereo_pair",
        [1280.0, 800.0],
    ) else {
        return;
    };
    let rot = Rot4::from_plane_angle(Plane::Xw, 30f64.to_radians()).expect("finite");
    {
        let s = h.state_mut().state_mut();
        s.set_orientation(rot);
        s.view.slice.mode = ViewMode::Retina;
        s.display.hint_dismissed = true;
    }
    h.run();
    let one = h.render().expect("render");
    let _ = one.save(std::env::temp_dir().join("hyperarc-window-retina.png"));
    let (w, _) = one.dimensions();
    let single = lit(&one, 360..w);
    assert!(
        single.len() > 20_000,
        "the retina is drawn: {} pixels",
        single.len()
    );
    h.state_mut().state_mut().display.stereo = hyperarc::scene::stereo::StereoMode::SideBySide;
    h.run();
    let pair = h.render().expect("render");
    let _ = pair.save(std::env::temp_dir().join("hyperarc-window-retina-stereo.png"));
    // Two eyes side by side: a picture in each half of the view, and not the same one
    // (the eyes are apart), both drawn (each eye its own uniform slot).
    let mid = 360 + (w - 360) / 2;
    let left = lit(&pair, 360..mid);
    let right = lit(&pair, mid..w);
    assert!(
        left.len() > 5_000 && right.len() > 5_000,
        "{} and {}",
        left.len(),
        right.len()
    );
    let shifted: std::collections::HashSet<(u32, u32)> =
        right.iter().map(|&(x, y)| (x - (mid - 360), y)).collect();
    let same = left.iter().filter(|p| shifted.contains(p)).count();
    assert!(same < left.len(), "the eyes see from two places");
}

#[test]
fn a_click_on_the_retina_names_the_cell_the_picture_shows_there() {
    use hyperarc::scene::retina::{pick, unit_extent};
    let mesh = hyperarc::mesh::builtin("tesseract").expect("a form");
    let rot = Rot4::from_plane_angle(Plane::Xw, 30f64.to_radians()).expect("finite")
        * Rot4::from_plane_angle(Plane::Yz, 0.4).expect("finite");
    let Some(r) = crate::common::gpu::gpu_or_skip("retina pick")
        .map(|_| HeadlessRender::new(false, &mesh).expect("renderer"))
    else {
        return;
    };
    let (w, h) = (320u32, 200u32);
    let mut scene = Scene::default();
    scene.slice.mode = ViewMode::Retina;
    scene.camera.distance = hyperarc::scene::framing::framed_distance(
        &mesh,
        &rot,
        &scene.projection,
        &scene.camera,
        w as f32 / h as f32,
    );
    let img = r.render(&scene.view(), &rot, [w, h]).expect("render");
    let twin = RetinaTwin::new(&mesh, &rot, &scene.projection);
    let layering = Layering::facing(
        &scene.camera,
        unit_extent(&scene.projection),
        scene.retina.layers,
    );
    let bg = scene.style.background.map(|c| (c * 255.0).round() as i32);
    let mut sums: std::collections::BTreeMap<usize, ([i64; 3], i64)> = Default::default();
    let (mut agree, mut total) = (0, 0);
    for y in (4..h - 4).step_by(6) {
        for x in (4..w - 4).step_by(6) {
            let at = glam::Vec2::new(x as f32 + 0.5, y as f32 + 0.5);
            let named = pick(&twin, &layering, &scene.camera, [w, h], at);
            // Only where the neighbours agree: away from silhouettes and cell boundaries.
            let near = [(-3.0, 0.0), (3.0, 0.0), (0.0, -3.0), (0.0, 3.0)].map(|(dx, dy)| {
                pick(
                    &twin,
                    &layering,
                    &scene.camera,
                    [w, h],
                    at + glam::Vec2::new(dx, dy),
                )
            });
            if near.iter().any(|n| *n != named) {
                continue;
            }
            let i = ((y * w + x) * 4) as usize;
            let px = [img[i], img[i + 1], img[i + 2]].map(i32::from);
            let drawn = (0..3).any(|c| (px[c] - bg[c]).abs() > 24);
            total += 1;
            agree += usize::from(drawn == named.is_some());
            if let Some(c) = named {
                let e = sums.entry(c).or_default();
                for (sum, v) in e.0.iter_mut().zip(px) {
                    *sum += i64::from(v);
                }
                e.1 += 1;
            }
        }
    }
    assert!(total > 500, "{total} pixels compared");
    assert!(
        agree as f64 >= 0.98 * total as f64,
        "drawn where a cell is named: {agree} of {total}"
    );
    assert_eq!(
        sums.len(),
        2,
        "the two cells the eye sees are named: {:?}",
        sums.keys()
    );
    let means: Vec<[i64; 3]> = sums.values().map(|(s, n)| s.map(|v| v / n)).collect();
    let apart: i64 = (0..3).map(|k| (means[0][k] - means[1][k]).abs()).sum();
    assert!(
        apart > 60,
        "each named cell has its own colour in the picture: {means:?}"
    );
}
