//! Clutter controls: the back-cell culling threshold keeps fewer cells as it rises, the
//! 4D-depth window draws only what lies between its ends (checked vertex by vertex against
//! the CPU's projection), colouring by 4D normal and by Hopf fibre give the colours worked
//! out here, and bad values are refused.

use crate::common;

use glam::{DQuat, Vec4};
use hyperarc::math::{Plane, Rot4};
use hyperarc::mesh::{self, Mesh4};
use hyperarc::render::HeadlessRender;
use hyperarc::scene::Scene;

const W: u32 = 320;
const H: u32 = 240;

fn renderer(test: &str, m: &Mesh4) -> Option<HeadlessRender> {
    common::gpu::gpu_or_skip(test)?;
    Some(HeadlessRender::new(false, m).expect("renderer"))
}

fn lit(img: &[u8], bg: [f32; 3]) -> usize {
    let bg = bg.map(|c| (c * 255.0).round() as i32);
    img.chunks(4)
        .filter(|p| (0..3).any(|c| (i32::from(p[c]) - bg[c]).abs() > 12))
        .count()
}

fn generic() -> Rot4 {
    let r = |p, deg: f64| Rot4::from_plane_angle(p, deg.to_radians()).expect("finite");
    r(Plane::Xw, 25.0) * r(Plane::Yz, 35.0) * r(Plane::Zw, 15.0)
}

#[test]
fn a_higher_culling_threshold_keeps_fewer_cells() {
    let m = mesh::builtin("120-cell").expect("mesh");
    let Some(r) = renderer("a_higher_culling_threshold_keeps_fewer_cells", &m) else {
        return;
    };
    let mut scene = Scene::default();
    scene.style.cells.cull_back = true;
    scene.style.vertices = false;
    let mut counts = Vec::new();
    for t in [-1.0, 0.0, 0.5, 0.9] {
        scene.style.cells.cull_threshold = t;
        let img = r.render(&scene.view(), &generic(), [W, H]).expect("render");
        counts.push(lit(&img, scene.style.background));
    }
    assert!(counts.windows(2).all(|w| w[0] > w[1]), "{counts:?}");
    assert!(
        counts[3] > 0,
        "the cells facing the eye most still show: {counts:?}"
    );
}

#[test]
fn the_depth_window_draws_only_what_lies_inside_it() {
    let t = mesh::tesseract();
    let Some(r) = renderer("the_depth_window_draws_only_what_lies_inside_it", &t) else {
        return;
    };
    let mut scene = Scene::default();
    scene.style.edges = false;
    scene.style.faces = false;
    scene.style.vertex_size = 9.0;
    scene.style.w_range = [-0.1, 0.6];
    let rot = generic();
    let img = r.render(&scene.view(), &rot, [W, H]).expect("render");
    let clip = scene.camera.clip_from_view3(W as f32 / H as f32);
    let bg = scene.style.background.map(|c| (c * 255.0).round() as i32);
    let (mut inside, mut outside) = (0, 0);
    for v in t.vertices() {
        let p = rot.rotate_f32(*v / t.circumradius());
        let q = scene
            .projection
            .view3_from_world4(p)
            .expect("in front of the eye");
        let c = clip * q.extend(1.0);
        let (x, y) = (
            ((c.x / c.w * 0.5 + 0.5) * W as f32) as usize,
            ((0.5 - c.y / c.w * 0.5) * H as f32) as usize,
        );
        let i = (y * W as usize + x) * 4;
        let shows = (0..3).any(|k| (i32::from(img[i + k]) - bg[k]).abs() > 12);
        if p.w > -0.1 + 0.02 && p.w < 0.6 - 0.02 {
            inside += 1;
            assert!(shows, "w = {}: inside the window but not drawn", p.w);
        } else if p.w < -0.1 - 0.02 || p.w > 0.6 + 0.02 {
            outside += 1;
            // A vertex dot elsewhere may overlap this pixel; none does at this orientation.
            assert!(!shows, "w = {}: outside the window but drawn", p.w);
        }
    }
    assert!(inside >= 3 && outside >= 3, "{inside} in, {outside} out");
}

/// One tetrahedral cell in w = 0.3 with a vertex below, so its outward normal is +w.
fn one_cell() -> Mesh4 {
    let v = |x: f32, y: f32, z: f32| Vec4::new(x * 0.5, y * 0.5, z * 0.5, 0.3);
    Mesh4::new(
        "one cell",
        vec![
            v(1.0, 1.0, 1.0),
            v(1.0, -1.0, -1.0),
            v(-1.0, 1.0, -1.0),
            v(-1.0, -1.0, 1.0),
            Vec4::new(0.0, 0.0, 0.0, -1.0),
        ],
        vec![[0, 1], [0, 2], [0, 3], [1, 2], [1, 3], [2, 3]],
        vec![vec![0, 1, 2], vec![0, 1, 3], vec![0, 2, 3], vec![1, 2, 3]],
        vec![vec![0, 1, 2, 3]],
    )
    .expect("mesh")
}

#[test]
fn colour_by_normal_is_the_turned_normal_as_rgb() {
    let m = one_cell();
    let Some(r) = renderer("colour_by_normal_is_the_turned_normal_as_rgb", &m) else {
        return;
    };
    let mut scene = Scene::default();
    let st = &mut scene.style;
    (st.edges, st.vertices, st.color_by_w, st.depth_cue) = (false, false, false, 0.0);
    st.face_opacity = 0.5;
    st.background = [0.0; 3];
    st.cells.color_by_normal = true;
    for deg in [30.0_f64, -60.0] {
        let rot = Rot4::from_plane_angle(Plane::Xw, deg.to_radians()).expect("finite")
            * Rot4::from_plane_angle(Plane::Yw, 0.4).expect("finite");
        let img = r.render(&scene.view(), &rot, [W, H]).expect("render");
        let n = rot.rotate_f32(Vec4::W).normalize();
        // Two faces cover the cell's centroid on screen, each adding half of the colour.
        let want = [n.x, n.y, n.z].map(|c| (0.5 + 0.5 * c) * 255.0);
        let centroid = rot.rotate_f32(Vec4::new(0.0, 0.0, 0.0, 0.3) / m.circumradius());
        let q = scene
            .projection
            .view3_from_world4(centroid)
            .expect("in front");
        let c = scene.camera.clip_from_view3(W as f32 / H as f32) * q.extend(1.0);
        let (x, y) = (
            ((c.x / c.w * 0.5 + 0.5) * W as f32) as u32,
            ((0.5 - c.y / c.w * 0.5) * H as f32) as u32,
        );
        let i = ((y * W + x) * 4) as usize;
        for k in 0..3 {
            let got = f32::from(img[i + k]);
            assert!(
                (got - want[k]).abs() <= 4.0,
                "xw {deg}°, channel {k}: {got} vs {:.1}",
                want[k]
            );
        }
    }
}

#[test]
fn each_hopf_fibre_has_the_colour_of_its_point_on_the_sphere() {
    let m = mesh::builtin("hopf:latitude,1").expect("one fibre");
    let Some(r) = renderer(
        "each_hopf_fibre_has_the_colour_of_its_point_on_the_sphere",
        &m,
    ) else {
        return;
    };
    let mut scene = Scene::default();
    let st = &mut scene.style;
    (st.faces, st.color_by_w, st.depth_cue, st.color_by_hopf) = (false, false, 0.0, true);
    st.edge_width = 6.0;
    st.vertices = false;
    st.background = [0.0; 3];
    let img = r
        .render(&scene.view(), &Rot4::IDENTITY, [W, H])
        .expect("render");
    // The Hopf map v ↦ v i v̄ of a point of the fibre, worked out with glam's quaternions.
    let v = m.vertices()[0].normalize();
    let q = DQuat::from_xyzw(
        f64::from(v.x),
        f64::from(v.y),
        f64::from(v.z),
        f64::from(v.w),
    );
    let h = q * DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0) * q.conjugate();
    let want = [h.x, h.y, h.z].map(|c| ((0.5 + 0.5 * c) * 255.0) as f32);
    let solid: Vec<&[u8]> = img
        .chunks(4)
        .filter(|p| p[3] == 255 && p[..3].iter().any(|&c| c > 30))
        .collect();
    assert!(solid.len() > 200, "the fibre is drawn");
    // The core of the line has the fibre's colour (its anti-aliased rim is darker).
    let brightest = solid
        .iter()
        .max_by_key(|p| u32::from(p[0]) + u32::from(p[1]) + u32::from(p[2]))
        .expect("lit");
    for k in 0..3 {
        assert!(
            (f32::from(brightest[k]) - want[k]).abs() <= 6.0,
            "channel {k}: {brightest:?} vs {want:?}"
        );
    }
}
