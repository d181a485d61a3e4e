//! One frame's panel geometry for [`super::panel_paint`]: egui's meshes copied into one
//! upload, batched between the 3D view's paint callbacks, each mesh a draw (or two: its
//! leading run of untextured shapes drawn without the texture sample).

use std::sync::Arc;

use egui::epaint::{self, ClippedShape, Shape};

use crate::render::{UiDraw, UiVertex};

/// Marks where batch `.0` goes until the frame's geometry is complete.
pub(super) struct BatchSlot(pub(super) usize);

/// One frame's panel geometry: every batch's vertices and indices in one upload.
pub(super) struct FrameUi {
    /// The screen in points: every batch's callback covers it.
    screen: egui::Rect,
    pub(super) vertices: Vec<UiVertex>,
    pub(super) indices: Vec<u32>,
    pub(super) batches: Vec<Vec<UiDraw>>,
    /// Batch 0 is the first thing drawn over the cleared target, so the painter may keep
    /// it between frames (`render::ui_layer`).
    pub(super) layer_first: bool,
    /// What the target is cleared to: egui's clear colour.
    pub(super) clear: [f32; 4],
}

impl FrameUi {
    pub(super) fn over(screen: egui::Rect, clear: [f32; 4]) -> Self {
        Self {
            screen,
            vertices: Vec::new(),
            indices: Vec::new(),
            batches: Vec::new(),
            layer_first: false,
            clear,
        }
    }

    /// Appends `mesh`; returns its draw, or `None` when it is empty or clipped away.
    pub(super) fn push_mesh(
        &mut self,
        mesh: &epaint::Mesh,
        texture: u64,
        clip: egui::Rect,
        pixels_per_point: f32,
    ) -> Vec<UiDraw> {
        let (Some(scissor), Ok(base_vertex), Ok(start), Ok(end)) = (
            scissor_px(clip, pixels_per_point),
            i32::try_from(self.vertices.len()),
            u32::try_from(self.indices.len()),
            u32::try_from(self.indices.len() + mesh.indices.len()),
        ) else {
            return Vec::new();
        };
        if mesh.indices.is_empty() {
            return Vec::new();
        }
        // egui draws a widget's fill before its text, so a mesh starts with a run of
        // untextured triangles (uv at the white texel): that run is drawn without the
        // texture sample, the rest as before, in the same order.
        let white = |i: &u32| {
            mesh.vertices
                .get(*i as usize)
                .is_some_and(|v| v.uv == epaint::WHITE_UV)
        };
        // Only the font atlas keeps a white texel there; an image's (0, 0) is its corner.
        let atlas = mesh.texture_id == egui::TextureId::default();
        let plain_run = if atlas {
            mesh.indices
                .chunks_exact(3)
                .take_while(|t| t.iter().all(white))
                .count() as u32
                * 3
        } else {
            0
        };
        self.vertices.extend(mesh.vertices.iter().map(|v| UiVertex {
            pos: [v.pos.x, v.pos.y],
            uv: [v.uv.x, v.uv.y],
            color: u32::from_le_bytes(v.color.to_array()),
        }));
        self.indices.extend_from_slice(&mesh.indices);
        let draw = |indices: std::ops::Range<u32>, plain| UiDraw {
            indices,
            base_vertex,
            texture,
            scissor,
            plain,
        };
        let split = start + plain_run;
        [draw(start..split, true), draw(split..end, false)]
            .into_iter()
            .filter(|d| !d.indices.is_empty())
            .collect()
    }

    /// Ends the current batch: a placeholder callback over the screen in `out`.
    pub(super) fn close_batch(&mut self, draws: &mut Vec<UiDraw>, out: &mut Vec<ClippedShape>) {
        if draws.is_empty() {
            return;
        }
        let index = self.batches.len();
        self.batches.push(std::mem::take(draws));
        let slot = epaint::PaintCallback {
            rect: self.screen,
            callback: Arc::new(BatchSlot(index)),
        };
        out.push(ClippedShape::new(self.screen, Shape::Callback(slot)));
    }
}

/// A clip rectangle in points as a scissor `[x, y, width, height]` in pixels, rounded
/// as egui-wgpu rounds it; `None` when it is empty.
fn scissor_px(clip: egui::Rect, pixels_per_point: f32) -> Option<[u32; 4]> {
    let px = |v: f32| (v * pixels_per_point).round().max(0.0) as u32;
    let (x0, y0) = (px(clip.min.x), px(clip.min.y));
    let (x1, y1) = (px(clip.max.x).max(x0), px(clip.max.y).max(y0));
    (x1 > x0 && y1 > y0).then_some([x0, y0, x1 - x0, y1 - y0])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn triangle(mesh: &mut epaint::Mesh, uv: egui::Pos2) {
        let first = mesh.vertices.len() as u32;
        for p in [
            egui::pos2(0.0, 0.0),
            egui::pos2(9.0, 0.0),
            egui::pos2(0.0, 9.0),
        ] {
            mesh.vertices.push(epaint::Vertex {
                pos: p,
                uv,
                color: egui::Color32::WHITE,
            });
        }
        mesh.indices.extend([first, first + 1, first + 2]);
    }

    #[test]
    fn a_meshs_leading_untextured_run_is_drawn_plain_and_the_rest_in_order() {
        let screen = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(64.0, 64.0));
        let mut frame = FrameUi::over(screen, [0.0; 4]);
        let mut mesh = epaint::Mesh::default();
        triangle(&mut mesh, epaint::WHITE_UV);
        triangle(&mut mesh, epaint::WHITE_UV);
        triangle(&mut mesh, egui::pos2(0.5, 0.5)); // a glyph
        triangle(&mut mesh, epaint::WHITE_UV); // after it: stays textured, in order
        let draws = frame.push_mesh(&mesh, 0, screen, 1.0);
        let runs: Vec<_> = draws.iter().map(|d| (d.indices.clone(), d.plain)).collect();
        assert_eq!(runs, [(0..6, true), (6..12, false)]);
        // An image's (0, 0) is its corner, not a white texel: never plain.
        mesh.texture_id = egui::TextureId::User(7);
        let draws = frame.push_mesh(&mesh, 7, screen, 1.0);
        assert!(draws.iter().all(|d| !d.plain) && draws.len() == 1);
        // All untextured: one plain draw.
        let mut fills = epaint::Mesh::default();
        triangle(&mut fills, epaint::WHITE_UV);
        let draws = frame.push_mesh(&fills, 0, screen, 1.0);
        assert_eq!(draws.len(), 1);
        assert!(draws[0].plain);
    }
}
