//! The central 3D view: camera input, and the panes (the projection, the slice, or both
//! side by side, the retina, stereo pairs), each drawn by a paint callback
//! ([`super::scene_callback`]) into its own texture, which the view shows as an image.

use std::sync::Arc;

use super::Controls;
use super::controls::view_ball;
use super::scene_callback::{Pane, SceneCallback};
use crate::mesh::Mesh4;
use crate::render::{BlitMask, FrameUniform, Layers};
use crate::scene::ViewMode;
use crate::scene::stereo::StereoMode;
use crate::state::ViewerState;

/// A click on the view without a drag: where, in the picture's pixels at full scale.
#[derive(Clone, Copy, Debug)]
pub struct ViewClick {
    /// The pixel (x right, y down) in the view's picture.
    pub at_px: glam::Vec2,
    /// The picture's size in pixels.
    pub size_px: [u32; 2],
    /// Pixels per point.
    pub ppp: f32,
    /// Ctrl (Cmd) was held: bring what is there to the 4D eye.
    pub command: bool,
    /// A click; false: the pointer only moved over the view (to highlight what is there).
    pub clicked: bool,
}

/// The 3D view filling the given ui; returns a click on it, or the pointer moving over it.
pub fn scene_view(
    ui: &mut egui::Ui,
    state: &mut ViewerState,
    controls: &mut Controls,
    mesh: &Arc<Mesh4>,
    mesh_key: u64,
    ghosts: &[crate::math::Rot4],
    (quality, redraws): (crate::scene::preview::Quality, u64),
) -> Option<ViewClick> {
    let rect = ui.available_rect_before_wrap();
    // The view's edges belong to the panels' resize handles: a drag there resizes a
    // panel instead of turning the object.
    let margin = ui.style().interaction.resize_grab_radius_side + 2.0;
    let response = ui.allocate_rect(rect, egui::Sense::hover());
    let response = ui.interact(
        rect.shrink(margin),
        response.id.with("turn"),
        egui::Sense::click_and_drag(),
    );
    let ball = view_ball(rect, state.controls.ball_radius);
    controls.pointer(ui, &response, ball, state);
    let background = state.view.style.background;
    // No egui fill beneath: each pane's blit covers it and clears to the background,
    // and on a software rasteriser a fill of the whole view costs as much as the scene.
    let ppp = ui.ctx().pixels_per_point();
    let size_px = [
        (rect.width() * ppp).round() as u32,
        (rect.height() * ppp).round() as u32,
    ];
    if size_px[0] == 0 || size_px[1] == 0 {
        // Minimised or squeezed to nothing: there is nothing to draw into.
        return None;
    }
    // A click, or else the pointer moving over the view with no button down (hover).
    let moving = ui.input(|i| i.pointer.delta() != egui::Vec2::ZERO && !i.pointer.any_down());
    let click = if response.clicked() {
        response.interact_pointer_pos().map(|p| (p, true))
    } else {
        response.hover_pos().filter(|_| moving).map(|p| (p, false))
    }
    .map(|(pos, clicked)| ViewClick {
        at_px: glam::Vec2::new((pos.x - rect.min.x) * ppp, (pos.y - rect.min.y) * ppp),
        size_px,
        ppp,
        command: ui.input(|i| i.modifiers.command),
        clicked,
    });
    let rot = state.orientation();
    let view = &state.view;
    let trace = view.slice.trace;
    // Each pane, and the eye it shows in a stereo pair (true: the right eye).
    let panes: Vec<(egui::Rect, Pane, Option<bool>)> = match view.slice.mode {
        ViewMode::Projection => match state.display.stereo {
            StereoMode::SideBySide | StereoMode::CrossEye => {
                let (left, right) = rect.split_left_right_at_fraction(0.5);
                let cross = state.display.stereo == StereoMode::CrossEye;
                vec![
                    (left, Pane::Projection { trace }, Some(cross)),
                    (right, Pane::Projection { trace }, Some(!cross)),
                ]
            }
            StereoMode::Anaglyph => vec![
                (rect, Pane::Projection { trace }, Some(false)),
                (rect, Pane::Projection { trace }, Some(true)),
            ],
            StereoMode::Off => vec![(rect, Pane::Projection { trace }, None)],
        },
        ViewMode::Slice => vec![(rect, Pane::Slice, None)],
        ViewMode::Retina => match state.display.stereo {
            // A volume is where stereo helps most.
            StereoMode::SideBySide | StereoMode::CrossEye => {
                let (left, right) = rect.split_left_right_at_fraction(0.5);
                let cross = state.display.stereo == StereoMode::CrossEye;
                vec![
                    (left, Pane::Retina, Some(cross)),
                    (right, Pane::Retina, Some(!cross)),
                ]
            }
            StereoMode::Anaglyph => vec![
                (rect, Pane::Retina, Some(false)),
                (rect, Pane::Retina, Some(true)),
            ],
            StereoMode::Off => vec![(rect, Pane::Retina, None)],
        },
        ViewMode::Both => {
            let (left, right) = rect.split_left_right_at_fraction(0.5);
            vec![
                (left, Pane::Projection { trace }, None),
                (right, Pane::Slice, None),
            ]
        }
    };
    let layers = Layers::from_style(&view.style);
    for (index, (pane_rect, pane, eye)) in panes.into_iter().enumerate() {
        let eye_view = eye.map(|right| crate::scene::ViewSettings {
            camera: crate::scene::stereo::eye_camera(
                &view.camera,
                state.display.eye_angle_deg,
                right,
            ),
            ..view.clone()
        });
        let view = eye_view.as_ref().unwrap_or(view);
        // Whole pixels, so the texture maps onto them one to one at full scale.
        let pane_rect = egui::Rect::from_min_max(
            (pane_rect.min.to_vec2() * ppp).round().to_pos2() / ppp,
            (pane_rect.max.to_vec2() * ppp).round().to_pos2() / ppp,
        );
        let px = [pane_rect.width(), pane_rect.height()]
            .map(|w| (w * ppp * quality.scale).round().max(1.0) as u32);
        // Line widths and dot sizes are in points: they scale with the texture.
        let tex_ppp = ppp * quality.scale;
        let mut frame = FrameUniform::new(view, &rot, px, tex_ppp, mesh.circumradius());
        if pane == Pane::Retina {
            // The preview also halves the layers: each keeps its share of the opacity,
            // so the volume looks the same, only coarser in depth.
            let layers = if quality.scale < 1.0 {
                (view.retina.layers / 2).max(8)
            } else {
                view.retina.layers
            };
            let layering = crate::scene::retina::Layering::facing(
                &view.camera,
                crate::scene::retina::unit_extent(&view.projection),
                layers,
            );
            frame = frame.with_retina(&layering, view.retina.boundaries);
        }
        let ghosts = match pane {
            Pane::Projection { .. } => ghosts
                .iter()
                .map(|g| FrameUniform::new(view, g, px, tex_ppp, mesh.circumradius()).ghost())
                .collect(),
            Pane::Slice | Pane::Retina => Vec::new(),
        };
        let second_eye = eye.is_some() && index == 1;
        let mask = match (state.display.stereo, eye) {
            (StereoMode::Anaglyph, Some(false)) => BlitMask::Red,
            (StereoMode::Anaglyph, Some(true)) => BlitMask::Cyan,
            _ => BlitMask::All,
        };
        let callback = SceneCallback {
            index,
            pane,
            size: px,
            background,
            frame,
            layers,
            mesh: Arc::clone(mesh),
            mesh_key,
            redraws,
            // The ghosts' slots are the first eye's.
            ghosts: if second_eye { Vec::new() } else { ghosts },
            second_eye,
            mask,
            // What the blit writes: the pane within the callback's clip, as egui scissors it.
            pane_px: pixel_rect(pane_rect.intersect(ui.clip_rect()), ppp),
        };
        ui.painter()
            .add(egui_wgpu::Callback::new_paint_callback(pane_rect, callback));
    }
    if state.view.slice.mode == ViewMode::Both {
        label_panes(ui, rect);
    }
    draw_feedback(ui, state, controls, ball);
    click
}

/// The side-by-side panes' names at their top left, so the two pictures are told apart.
fn label_panes(ui: &egui::Ui, rect: egui::Rect) {
    let (left, right) = rect.split_left_right_at_fraction(0.5);
    for (pane, name) in [(left, "Projection"), (right, "Slice w = h")] {
        ui.painter().text(
            pane.left_top() + egui::vec2(8.0, 6.0),
            egui::Align2::LEFT_TOP,
            name,
            egui::FontId::proportional(13.0),
            ui.visuals().weak_text_color(),
        );
    }
}

/// The arcball's circle(s) and the arc from the press point while dragging, and the two
/// discs of the two-ball mode when it is the plain-drag mode.
fn draw_feedback(
    ui: &egui::Ui,
    state: &ViewerState,
    controls: &Controls,
    ball: crate::control::Ball,
) {
    let painter = ui.painter();
    if let Some((balls, arc)) = &controls.feedback {
        let stroke = egui::Stroke::new(
            1.5,
            egui::Color32::from_rgba_unmultiplied(255, 255, 255, 90),
        );
        for b in balls {
            painter.circle_stroke(
                egui::pos2(b.center.x as f32, b.center.y as f32),
                b.radius as f32,
                stroke,
            );
        }
        if arc.len() > 1 {
            painter.add(egui::Shape::line(
                arc.clone(),
                egui::Stroke::new(2.5, egui::Color32::from_rgb(255, 200, 80)),
            ));
        }
    } else if state.controls.default_mode == crate::control::ArcballMode::TwoBall {
        let color = egui::Color32::from_rgba_unmultiplied(255, 255, 255, 50);
        for (b, label) in ball.halves().iter().zip(["p", "q"]) {
            let c = egui::pos2(b.center.x as f32, b.center.y as f32);
            painter.circle_stroke(c, b.radius as f32, egui::Stroke::new(1.0, color));
            painter.text(
                c,
                egui::Align2::CENTER_CENTER,
                label,
                egui::FontId::proportional(18.0),
                color,
            );
        }
    }
}

/// Says in the view itself why it could not be drawn, and what to try.
pub fn say_view_failed(ui: &mut egui::Ui, reason: &str) {
    let text = format!(
        "The 3D view could not be drawn: {reason}\n\nTry another graphics backend \
         (WGPU_BACKEND=vulkan or WGPU_BACKEND=gl), a smaller window, or \
         `hyperarc render` for pictures without a window."
    );
    let rect = ui.max_rect().shrink(24.0);
    let label = egui::Label::new(
        egui::RichText::new(text)
            .size(15.0)
            .color(ui.visuals().error_fg_color),
    )
    .wrap();
    ui.put(rect, label);
}

/// `rect` (in points, on whole pixels) as `[x, y, width, height]` in pixels.
fn pixel_rect(rect: egui::Rect, ppp: f32) -> [u32; 4] {
    let px = |v: f32| (v * ppp).round().max(0.0) as u32;
    let (x, y) = (px(rect.min.x), px(rect.min.y));
    [
        x,
        y,
        px(rect.max.x).saturating_sub(x),
        px(rect.max.y).saturating_sub(y),
    ]
}
