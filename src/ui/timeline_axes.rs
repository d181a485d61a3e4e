//! The timeline's time axis: the ruler with key markers, holds and the playhead (click,
//! drag and scrub on it), and the α/β plot beneath it on the same time scale.

use std::collections::BTreeSet;

use egui::{Color32, Pos2, Rect, Sense, Stroke, pos2, vec2};

use super::TimelineAction;
use crate::anim::Animation;
use crate::state::TimelineView;

/// How near a marker (pixels) a press must be to grab it.
const MARKER_HIT: f32 = 7.0;

/// The visible time span: the animation and a little room to add keys after it.
fn span(anim: &Animation, playhead: f64) -> f64 {
    (anim.end().max(playhead) * 1.15 + 1.0).max(5.0)
}

fn x_of(rect: Rect, span: f64, t: f64) -> f32 {
    rect.left() + 8.0 + (rect.width() - 16.0) * (t / span) as f32
}

fn t_of(rect: Rect, span: f64, x: f32) -> f64 {
    (f64::from(x - rect.left() - 8.0) / f64::from((rect.width() - 16.0).max(1.0)) * span).max(0.0)
}

/// The step a dragged key and the playhead snap to, seconds: a key dropped by eye landed
/// at 3.01 s. A twentieth of a second is finer than a pointer places a key on a ruler of
/// a few seconds; the key editor types any time.
const SNAP_S: f64 = 0.05;

/// `t` on the nearest step of [`SNAP_S`], unless `free` (Alt held).
#[must_use]
fn snapped(t: f64, free: bool) -> f64 {
    if free || !t.is_finite() {
        t
    } else {
        (t / SNAP_S).round() * SNAP_S
    }
}

pub(super) fn ruler(
    ui: &mut egui::Ui,
    timeline: &TimelineView,
    anim: &Animation,
    selected: &BTreeSet<usize>,
    out: &mut Vec<TimelineAction>,
) {
    let width = ui.available_width().max(40.0);
    let (rect, response) = ui.allocate_exact_size(vec2(width, 44.0), Sense::click_and_drag());
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Slider, true, "timeline ruler"));
    let response = response.on_hover_text(
        "Drag to scrub; click a key's marker to select it (Shift or Ctrl: several), drag a \
         marker to retime it. Times snap to 0.05 s; hold Alt for any time.",
    );
    let span = span(anim, timeline.playhead);
    let painter = ui.painter_at(rect);
    let visuals = ui.visuals();
    painter.rect_filled(rect, 4.0, visuals.extreme_bg_color);
    // Ticks: a step that keeps labels apart.
    let step = [0.1, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0, 30.0, 60.0]
        .into_iter()
        .find(|s| (rect.width() as f64) / (span / s) >= 50.0)
        .unwrap_or(120.0);
    let mut t = 0.0;
    while t <= span {
        let x = x_of(rect, span, t);
        painter.line_segment(
            [pos2(x, rect.bottom() - 8.0), pos2(x, rect.bottom())],
            Stroke::new(1.0, visuals.weak_text_color()),
        );
        painter.text(
            pos2(x + 2.0, rect.bottom() - 9.0),
            egui::Align2::LEFT_BOTTOM,
            format!("{t}"),
            egui::FontId::proportional(10.0),
            visuals.weak_text_color(),
        );
        t += step;
    }
    let mid = rect.top() + 14.0;
    // Holds as bars after their keys.
    for k in &anim.keyframes {
        if k.hold > 0.0 {
            painter.line_segment(
                [
                    pos2(x_of(rect, span, k.time), mid),
                    pos2(x_of(rect, span, k.leave_time()), mid),
                ],
                Stroke::new(4.0, Color32::from_rgb(90, 120, 170)),
            );
        }
    }
    for (i, k) in anim.keyframes.iter().enumerate() {
        let c = pos2(x_of(rect, span, k.time), mid);
        let fill = if selected.contains(&i) {
            Color32::from_rgb(255, 200, 80)
        } else {
            Color32::from_rgb(150, 170, 210)
        };
        let r = 6.0;
        painter.add(egui::Shape::convex_polygon(
            vec![
                c + vec2(0.0, -r),
                c + vec2(r, 0.0),
                c + vec2(0.0, r),
                c + vec2(-r, 0.0),
            ],
            fill,
            Stroke::new(1.0, Color32::BLACK),
        ));
        if let Some(label) = &k.label {
            painter.text(
                c + vec2(r + 2.0, -2.0),
                egui::Align2::LEFT_CENTER,
                label,
                egui::FontId::proportional(10.0),
                visuals.text_color(),
            );
        }
    }
    let px = x_of(rect, span, timeline.playhead);
    let red = Color32::from_rgb(230, 70, 70);
    painter.line_segment(
        [pos2(px, rect.top()), pos2(px, rect.bottom())],
        Stroke::new(2.0, red),
    );
    painter.add(egui::Shape::convex_polygon(
        vec![
            pos2(px - 5.0, rect.top()),
            pos2(px + 5.0, rect.top()),
            pos2(px, rect.top() + 7.0),
        ],
        red,
        Stroke::NONE,
    ));

    let hit = |p: Pos2| -> Option<usize> {
        anim.keyframes
            .iter()
            .enumerate()
            .map(|(i, k)| (i, (x_of(rect, span, k.time) - p.x).abs()))
            .filter(|(_, d)| *d <= MARKER_HIT)
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(i, _)| i)
    };
    let drag_id = response.id.with("retime");
    let additive = ui.input(|i| i.modifiers.shift || i.modifiers.command);
    let free = ui.input(|i| i.modifiers.alt);
    // The marker under the press, not under the pointer once the drag threshold is passed.
    if response.drag_started()
        && let Some(p) = ui.input(|i| i.pointer.press_origin())
    {
        let grabbed = hit(p);
        ui.data_mut(|d| d.insert_temp(drag_id, grabbed));
        if let Some(i) = grabbed
            && !selected.contains(&i)
        {
            out.push(TimelineAction::Select(i, additive));
        }
    }
    let grabbed: Option<usize> = ui.data(|d| d.get_temp(drag_id)).flatten();
    if response.dragged()
        && let Some(p) = response.interact_pointer_pos()
    {
        let t = snapped(t_of(rect, span, p.x), free);
        out.push(match grabbed {
            Some(i) => TimelineAction::Retime(i, t),
            None => TimelineAction::Scrub(t),
        });
    }
    if response.drag_stopped() {
        if grabbed.is_some() {
            out.push(TimelineAction::RetimeEnd);
        }
        ui.data_mut(|d| d.remove::<Option<usize>>(drag_id));
    }
    if response.clicked()
        && let Some(p) = response.interact_pointer_pos()
    {
        match hit(p) {
            Some(i) => {
                out.push(TimelineAction::Select(i, additive));
                out.push(TimelineAction::Scrub(anim.keyframes[i].time));
            }
            None => out.push(TimelineAction::Scrub(snapped(t_of(rect, span, p.x), free))),
        }
    }
}

pub(super) fn angle_plot(ui: &mut egui::Ui, plot: &[[f64; 3]], anim: &Animation, playhead: f64) {
    let width = ui.available_width().max(40.0);
    let (rect, _) = ui.allocate_exact_size(vec2(width, 54.0), Sense::hover());
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 4.0, ui.visuals().faint_bg_color);
    let span = span(anim, playhead);
    // Scaled to the largest angle (in 15° steps), so small motions still show.
    let top = plot
        .iter()
        .map(|s| s[1])
        .fold(15.0_f64, f64::max)
        .div_euclid(15.0)
        .mul_add(15.0, 15.0)
        .min(180.0);
    let y_of = |deg: f64| rect.bottom() - 3.0 - (rect.height() - 6.0) * (deg / top) as f32;
    let colors = [
        Color32::from_rgb(240, 160, 60),
        Color32::from_rgb(90, 180, 240),
    ];
    for (j, color) in colors.iter().enumerate() {
        let pts: Vec<Pos2> = plot
            .iter()
            .map(|s| pos2(x_of(rect, span, s[0]), y_of(s[j + 1])))
            .collect();
        if pts.len() > 1 {
            painter.add(egui::Shape::line(pts, Stroke::new(1.5, *color)));
        }
    }
    // The labels on the plot's own background, the panel's opaque fill and the faint
    // tint over it (which is additive: alone it hid nothing), so a curve near the top no
    // longer runs through them.
    let visuals = ui.visuals();
    let label = |at: Pos2, text: String, font: egui::FontId, color: Color32| {
        let galley = painter.layout_no_wrap(text, font, color);
        let behind = egui::Rect::from_min_size(at, galley.size()).expand(2.0);
        painter.rect_filled(behind, 2.0, visuals.panel_fill);
        painter.rect_filled(behind, 2.0, visuals.faint_bg_color);
        painter.galley(at, galley, color);
    };
    for (j, (name, color)) in ["α", "β"].iter().zip(colors).enumerate() {
        label(
            pos2(rect.right() - 60.0 + 28.0 * j as f32, rect.top() + 2.0),
            (*name).to_owned(),
            egui::FontId::proportional(12.0),
            color,
        );
    }
    label(
        pos2(rect.left() + 4.0, rect.top() + 2.0),
        format!("rotation angles α ≥ β, 0–{top:.0}°"),
        egui::TextStyle::Body.resolve(ui.style()),
        ui.visuals().weak_text_color(),
    );
    // The playhead over all, labels included.
    let px = x_of(rect, span, playhead);
    painter.line_segment(
        [pos2(px, rect.top()), pos2(px, rect.bottom())],
        Stroke::new(1.0, Color32::from_rgb(230, 70, 70)),
    );
}
