//! Where a 4D point lands in a rendered picture, by the scene's own projection and camera:
//! the CPU twin the GPU pictures are checked against.

use glam::Vec4;
use hyperarc::scene::{Scene, curve};

/// The pixel (x right, y down) of world point `x` in a picture of `w` × `h` of `scene`.
pub fn image_point(scene: &Scene, [w, h]: [u32; 2], x: Vec4) -> (f32, f32) {
    let clip = scene.camera.clip_from_view3(w as f32 / h as f32);
    let viewport = glam::Vec2::new(w as f32, h as f32);
    let p = scene.projection.view3_from_world4(x).expect("in front");
    let px = curve::pixels_from_view3(&clip, viewport, p).expect("in front");
    (w as f32 / 2.0 + px.x, h as f32 / 2.0 - px.y)
}

/// A stereographic scene framed on `m` at `rot` for a picture of `w` × `h`, as the window
/// frames it.
pub fn stereographic_framed(
    m: &hyperarc::mesh::Mesh4,
    rot: &hyperarc::math::Rot4,
    [w, h]: [u32; 2],
) -> Scene {
    let mut scene = Scene::default();
    scene.projection = scene
        .projection
        .with_kind(hyperarc::scene::ProjectionKind::Stereographic);
    scene.camera.distance = hyperarc::scene::framing::framed_distance(
        m,
        rot,
        &scene.projection,
        &scene.camera,
        w as f32 / h as f32,
    );
    scene
}
