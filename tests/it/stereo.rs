//! Stereo pairs: the eyes differ by a horizontal parallax, the anaglyph puts the left eye
//! in red and the right in cyan, and side by side puts each eye in its half.

use crate::common;

use hyperarc::math::{Plane, Rot4};
use hyperarc::mesh;
use hyperarc::render::HeadlessRender;
use hyperarc::scene::Scene;
use hyperarc::scene::stereo::{self, StereoMode};

#[test]
fn anaglyph_and_side_by_side_place_each_eye() {
    // Pure red on the left, pure blue on the right: Rec. 709 luma, 54 and 18.
    let left = [255, 0, 0, 255].repeat(4);
    let right = [0, 0, 255, 255].repeat(4);
    let a = stereo::anaglyph(&left, &right).expect("same size");
    assert_eq!(&a[..4], &[54, 18, 18, 255]);
    assert_eq!(stereo::anaglyph(&left, &right[..8]), None);
    // 2 × 2 pictures side by side: rows interleave.
    let s = stereo::side_by_side(&left, &right, [2, 2]).expect("sizes");
    assert_eq!(s.len(), 32);
    assert_eq!(
        (&s[0..4], &s[8..12], &s[16..20]),
        (&left[..4], &right[..4], &left[..4])
    );
    assert_eq!(stereo::side_by_side(&left, &right, [3, 2]), None);
    assert_eq!(StereoMode::ALL.len(), 4);
}

/// The horizontal shift (in pixels, −40..=40) that best lines `b` up with `a`, and how far
/// any vertical shift does better than none.
fn best_shifts(a: &[u8], b: &[u8], [w, h]: [u32; 2]) -> (i32, i32) {
    let lum = |img: &[u8], x: i32, y: i32| -> i32 {
        if x < 0 || y < 0 || x >= w as i32 || y >= h as i32 {
            return 0;
        }
        let i = ((y as u32 * w + x as u32) * 4) as usize;
        i32::from(img[i]) + i32::from(img[i + 1]) + i32::from(img[i + 2])
    };
    let cost = |dx: i32, dy: i32| -> i64 {
        let mut c = 0i64;
        for y in (0..h as i32).step_by(2) {
            for x in (0..w as i32).step_by(2) {
                c += i64::from((lum(a, x, y) - lum(b, x + dx, y + dy)).abs());
            }
        }
        c
    };
    let dx = (-40..=40).min_by_key(|&dx| cost(dx, 0)).expect("shifts");
    let dy = (-6..=6).min_by_key(|&dy| cost(dx, dy)).expect("shifts");
    (dx, dy)
}

/// The two eyes' pictures differ by a horizontal parallax, with no vertical one.
#[test]
fn the_eyes_differ_by_a_horizontal_parallax() {
    let m = mesh::builtin("24-cell").expect("mesh");
    if common::gpu::gpu_or_skip("the_eyes_differ_by_a_horizontal_parallax").is_none() {
        return;
    }
    let r = HeadlessRender::new(true, &m).expect("renderer");
    let mut scene = Scene::default();
    scene.style.faces = false;
    // A vertex dot well in front of the origin parallaxes most; the whole object shifts.
    let rot = Rot4::from_plane_angle(Plane::Xw, 0.3).expect("finite");
    let size = [320, 240];
    let pic = |right: bool| {
        let mut view = scene.view();
        view.camera = stereo::eye_camera(&scene.camera, 6.0, right);
        r.render(&view, &rot, size).expect("render")
    };
    let (left, right) = (pic(false), pic(true));
    assert_ne!(left, right, "the eyes see differently");
    let (dx, dy) = best_shifts(&left, &right, size);
    assert!(dx != 0, "a horizontal parallax: {dx}");
    assert_eq!(dy, 0, "no vertical parallax");
    // No separation: the eye is the camera itself, and the pair has no parallax.
    let mut view = scene.view();
    view.camera = stereo::eye_camera(&scene.camera, 0.0, true);
    let centre = r.render(&scene.view(), &rot, size).expect("render");
    assert_eq!(r.render(&view, &rot, size).expect("render"), centre);
    assert_eq!(best_shifts(&centre, &centre, size), (0, 0));
}

/// `hyperarc render --stereo anaglyph`: red and cyan differ where the object is, and the
/// background stays grey; side by side is one picture of the given width.
#[test]
fn render_writes_an_anaglyph_and_a_side_by_side_pair() {
    if common::gpu::gpu_or_skip("render_writes_an_anaglyph_and_a_side_by_side_pair").is_none() {
        return;
    }
    let dir = std::env::temp_dir().join(format!("hyperarc-stereo-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let run = |mode: &str, out: &std::path::Path| {
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_hyperarc"))
            .args([
                "render", "--mesh", "24-cell", "--plane", "xw", "--angle", "20",
            ])
            .args([
                "--stereo",
                mode,
                "--eye-angle",
                "6",
                "--width",
                "400",
                "--height",
                "240",
            ])
            .arg("-o")
            .arg(out)
            .output()
            .expect("run");
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        image::open(out).expect("png").to_rgba8()
    };
    let a = run("anaglyph", &dir.join("a.png"));
    assert_eq!(a.dimensions(), (400, 240));
    let fringe = a.pixels().filter(|p| p[0].abs_diff(p[1]) > 30).count();
    assert!(
        fringe > 500,
        "red and cyan differ where the object is ({fringe} pixels)"
    );
    let corner = a.get_pixel(2, 2);
    assert_eq!(
        (corner[1], corner[2]),
        (corner[1], corner[1]),
        "cyan is green and blue alike"
    );
    assert!(
        corner[0].abs_diff(corner[1]) <= 1,
        "the background is grey: {corner:?}"
    );
    let s = run("side-by-side", &dir.join("s.png"));
    assert_eq!(s.dimensions(), (400, 240));
    let c = run("cross-eye", &dir.join("c.png"));
    // Cross-eye is side by side with the halves swapped.
    let half = |img: &image::RgbaImage, x0: u32| {
        image::imageops::crop_imm(img, x0, 0, 200, 240).to_image()
    };
    assert_eq!(half(&s, 0), half(&c, 200));
    assert_eq!(half(&s, 200), half(&c, 0));
    let bad = std::process::Command::new(env!("CARGO_BIN_EXE_hyperarc"))
        .args(["render", "--stereo", "anaglyph", "--eye-angle", "90", "-o"])
        .arg(dir.join("bad.png"))
        .output()
        .expect("run");
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("0 to 20"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_click_in_a_stereo_pair_lands_in_the_eye_whose_picture_is_there() {
    // Side by side: the left eye on the left; cross-eye: the right eye on the left.
    assert_eq!(
        stereo::eye_at(StereoMode::SideBySide, 10.0, 800),
        (Some(false), 0, 400)
    );
    assert_eq!(
        stereo::eye_at(StereoMode::SideBySide, 400.0, 800),
        (Some(true), 400, 400)
    );
    assert_eq!(
        stereo::eye_at(StereoMode::CrossEye, 10.0, 800),
        (Some(true), 0, 400)
    );
    assert_eq!(
        stereo::eye_at(StereoMode::CrossEye, 799.0, 801),
        (Some(false), 400, 401)
    );
    // One picture: the camera itself, the whole width.
    assert_eq!(stereo::eye_at(StereoMode::Off, 500.0, 800), (None, 0, 800));
    assert_eq!(
        stereo::eye_at(StereoMode::Anaglyph, 500.0, 800),
        (None, 0, 800)
    );
    // Degenerate widths still give a pane of a pixel.
    let (_, left, width) = stereo::eye_at(StereoMode::SideBySide, 0.0, 1);
    assert_eq!((left, width), (0, 1));
}

/// In a stereo pair a click names what that eye's picture shows: at each pane's centre,
/// which both eyes see the origin through (no parallax there), the cell the single view
/// names at its centre.
#[test]
fn a_click_on_either_picture_of_a_stereo_pair_names_the_cell_there() {
    use egui::{Event, Modifiers, PointerButton, Pos2, pos2};
    let Some(mut h) = common::ui::harness(
        "a_click_on_either_picture_of_a_stereo_pair_names_the_cell_there",
        [1200.0, 800.0],
    ) else {
        return;
    };
    let click = |h: &mut egui_kittest::Harness<'_, hyperarc::app::ViewerApp>, pos: Pos2| {
        for pressed in [true, false] {
            h.event(Event::PointerButton {
                pos,
                button: PointerButton::Primary,
                pressed,
                modifiers: Modifiers::NONE,
            });
        }
        h.run();
        h.state().status().to_owned()
    };
    h.run();
    let ppp = h.ctx.pixels_per_point();
    let width = h.state().view_px()[0] as f32 / ppp;
    // The view's centre, right of the side panel (as the other window tests place it).
    let centre = pos2(780.0, 410.0);
    let single = click(&mut h, centre);
    assert!(single.starts_with("cell "), "{single}");
    let cell = single.split(',').next().unwrap_or_default().to_owned();
    for mode in [StereoMode::SideBySide, StereoMode::CrossEye] {
        h.state_mut().state_mut().display.stereo = mode;
        h.run();
        for side in [-1.0, 1.0] {
            let said = click(&mut h, centre + egui::vec2(side * width / 4.0, 0.0));
            assert!(
                said.starts_with(&format!("{cell},")),
                "{mode:?} {side}: {said}"
            );
        }
    }
}
