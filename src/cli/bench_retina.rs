//! `hyperarc bench --retina`: the retina frame against the projection frame of the same
//! scene, in one run, offscreen: the 120-cell and the omnitruncated 120-cell, at the
//! target's size and its half (the preview's scale), with the retina's default layers.

use anyhow::Context;

use crate::math::{Plane, Rot4};
use crate::render::HeadlessRender;
use crate::scene::{Scene, StylePreset, ViewMode, retina};

/// The median of frames timed for `seconds` (at least 3).
fn median_ms(seconds: f64, mut frame: impl FnMut() -> anyhow::Result<()>) -> anyhow::Result<f64> {
    frame()?; // Pipelines and targets made, not timed.
    let start = std::time::Instant::now();
    let mut times = Vec::new();
    while times.len() < 3 || start.elapsed().as_secs_f64() < seconds {
        let t = std::time::Instant::now();
        frame()?;
        times.push(t.elapsed().as_secs_f64() * 1e3);
    }
    times.sort_by(f64::total_cmp);
    Ok(times[times.len() / 2])
}

/// Prints the table.
pub fn run(size: [u32; 2], seconds: f64) -> anyhow::Result<()> {
    super::output::line(&format!(
        "retina ({} layers) against projection, median ms per frame:",
        retina::DEFAULT_LAYERS
    ))?;
    let rot = Rot4::from_plane_angle(Plane::Xw, 0.5).context("a turn")?
        * Rot4::from_plane_angle(Plane::Yz, 0.3).context("a turn")?;
    for name in ["120-cell", "x5x3x3x"] {
        let mesh = crate::mesh::builtin(name)?;
        let r = HeadlessRender::new(true, &mesh)?;
        let mut scene = Scene::default();
        scene.style = StylePreset::default_for(crate::scene::MeshSize::of(&mesh))
            .style_for(crate::scene::MeshSize::of(&mesh));
        scene.camera.distance = crate::scene::framing::framed_distance(
            &mesh,
            &rot,
            &scene.projection,
            &scene.camera,
            size[0] as f32 / size[1].max(1) as f32,
        );
        for (label, px) in [("full", size), ("half", size.map(|v| (v / 2).max(1)))] {
            let target = r.target(px)?;
            let projection = median_ms(seconds, || {
                r.render_on(&target, &scene.view(), &rot)
                    .map(|_| ())
                    .map_err(Into::into)
            })?;
            let mut view = scene.view();
            view.slice.mode = ViewMode::Retina;
            let retina_ms = median_ms(seconds, || {
                r.render_on(&target, &view, &rot)
                    .map(|_| ())
                    .map_err(Into::into)
            })?;
            super::output::line(&format!(
                "  {name:<9} {label} {}×{}: projection {projection:.1} ms, retina {retina_ms:.1} ms ({:.1}×)",
                px[0],
                px[1],
                retina_ms / projection
            ))?;
        }
    }
    Ok(())
}
