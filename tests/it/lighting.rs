//! 4D lighting: the cells' normals are unit and outward, the shader's shading of a cell
//! equals the formula (ambient + diffuse · max(n·L, 0)) worked out here for the cell's
//! turned normal, the CPU twin agrees, and a symmetry of the mesh leaves the lit picture
//! as it was while a turn that is not one changes it.

use crate::common;

use glam::{Vec3, Vec4};
use hyperarc::math::{Plane, Rot4};
use hyperarc::mesh::{self, Mesh4};
use hyperarc::render::HeadlessRender;
use hyperarc::scene::{LightingMode, Scene};

const W: u32 = 320;
const H: u32 = 240;

#[test]
fn cell_normals_are_unit_and_outward() {
    for name in ["5-cell", "tesseract", "24-cell", "120-cell", "x3x4o3o"] {
        let m = mesh::builtin(name).expect("mesh");
        let centre = m.vertices().iter().copied().sum::<Vec4>() / m.vertices().len() as f32;
        for (c, n) in m.cell_frames() {
            assert!(
                (n.length() - 1.0).abs() < 1e-5,
                "{name}: |n| = {}",
                n.length()
            );
            assert!(
                n.dot(c - centre) > 0.0,
                "{name}: the normal points away from the centre"
            );
        }
    }
}

/// One tetrahedral cell in the hyperplane w = 0.3, with a fifth vertex below it (in no
/// face) so that its outward normal is +w.
fn one_cell() -> Mesh4 {
    let s = 0.5;
    let v = |x: f32, y: f32, z: f32| Vec4::new(x * s, y * s, z * s, 0.3);
    let vertices = vec![
        v(1.0, 1.0, 1.0),
        v(1.0, -1.0, -1.0),
        v(-1.0, 1.0, -1.0),
        v(-1.0, -1.0, 1.0),
        Vec4::new(0.0, 0.0, 0.0, -1.0),
    ];
    let faces = vec![vec![0, 1, 2], vec![0, 1, 3], vec![0, 2, 3], vec![1, 2, 3]];
    let edges = vec![[0, 1], [0, 2], [0, 3], [1, 2], [1, 3], [2, 3]];
    Mesh4::new("one cell", vertices, edges, faces, vec![vec![0, 1, 2, 3]]).expect("mesh")
}

#[test]
fn the_shader_lights_a_cell_as_the_formula_says() {
    let m = one_cell();
    let Some(r) = common::gpu::gpu_or_skip("the_shader_lights_a_cell_as_the_formula_says")
        .map(|_| HeadlessRender::new(false, &m).expect("renderer"))
    else {
        return;
    };
    let (n0, _) = (m.cell_frames()[0].1, ());
    assert!((n0 - Vec4::W).length() < 1e-5, "{n0}");
    let grey = 0.4;
    let mut scene = Scene::default();
    let st = &mut scene.style;
    st.edges = false;
    st.vertices = false;
    st.faces = true;
    st.face_opacity = 1.0;
    st.color_by_w = false;
    st.face_color = [grey; 3];
    st.depth_cue = 0.0;
    st.background = [0.0; 3];
    st.lighting.mode = LightingMode::FourD;
    st.lighting.specular = 0.0;
    let mut seen = Vec::new();
    for (deg, light) in [
        (0.0_f64, [0.0, 0.0, 0.0, 1.0]),
        (30.0, [0.35, 0.5, 0.3, 0.73]),
        (-50.0, [1.0, 0.0, 0.0, 0.2]),
        (70.0, [-0.6, 0.2, 0.1, 0.5]),
    ] {
        scene.style.lighting.light = light;
        let rot = Rot4::from_plane_angle(Plane::Xw, deg.to_radians()).expect("finite");
        let img = r.render(&scene.view(), &rot, [W, H]).expect("render");
        // The formula, here: the turned normal against the unit light.
        let n = rot.rotate_f32(Vec4::W).normalize();
        let l = Vec4::from_array(light).normalize();
        let f = 0.25 + 0.75 * n.dot(l).max(0.0);
        // And the CPU twin says the same.
        let (twin, _) = hyperarc::scene::cell_light(n, Vec4::W, l, 0.0);
        assert!((twin - f).abs() < 1e-6, "{twin} vs {f}");
        // Inside the projected tetrahedron two faces cover each pixel, each adding its
        // colour at opacity 1 over a black background.
        let want = 2.0 * grey * f * 255.0;
        let cx = (W / 2) as usize;
        let cy = (H / 2) as usize;
        let at = |x: usize, y: usize| f32::from(img[(y * W as usize + x) * 4]);
        let got = at(cx, cy);
        assert!(
            (got - want).abs() <= 4.0,
            "xw {deg}°: pixel {got}, formula {want:.1}"
        );
        seen.push(got);
    }
    // The cases differ, so the check is not of a constant.
    assert!(seen.iter().any(|&g| (g - seen[0]).abs() > 20.0), "{seen:?}");
}

#[test]
fn the_3d_factor_lights_both_sides_alike() {
    let toward = Vec3::new(0.0, 0.0, 3.0);
    for n in [Vec3::Z, -Vec3::Z, Vec3::new(0.6, 0.0, 0.8)] {
        let f = hyperarc::scene::triangle_light(n, toward);
        assert!((f - (0.35 + 0.65 * n.z.abs())).abs() < 1e-6, "{n}: {f}");
    }
}

fn differing(a: &[u8], b: &[u8]) -> usize {
    a.chunks(4)
        .zip(b.chunks(4))
        .filter(|(x, y)| x.iter().zip(y.iter()).any(|(p, q)| p.abs_diff(*q) > 40))
        .count()
}

#[test]
fn a_symmetry_leaves_the_lit_picture_and_another_turn_changes_it() {
    let t = mesh::tesseract();
    let Some(r) = common::gpu::gpu_or_skip("a_symmetry_leaves_the_lit_picture")
        .map(|_| HeadlessRender::new(true, &t).expect("renderer"))
    else {
        return;
    };
    let mut scene = Scene::default();
    scene.style.lighting.mode = LightingMode::Both;
    scene.style.face_opacity = 0.35;
    let plane = |p, deg: f64| Rot4::from_plane_angle(p, deg.to_radians()).expect("finite");
    let base = r
        .render(&scene.view(), &Rot4::IDENTITY, [W, H])
        .expect("render");
    let symmetric = r
        .render(&scene.view(), &plane(Plane::Xw, 90.0), [W, H])
        .expect("render");
    let turned = r
        .render(&scene.view(), &plane(Plane::Xw, 30.0), [W, H])
        .expect("render");
    let allowed = (W * H) as usize / 100;
    assert!(
        differing(&base, &symmetric) <= allowed,
        "{}",
        differing(&base, &symmetric)
    );
    assert!(differing(&base, &turned) > allowed);
    // Unlit, the same two pictures: lighting changes what is drawn.
    scene.style.lighting.mode = LightingMode::None;
    let unlit = r
        .render(&scene.view(), &Rot4::IDENTITY, [W, H])
        .expect("render");
    assert!(differing(&base, &unlit) > allowed);
}
