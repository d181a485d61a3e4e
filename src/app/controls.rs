//! Turning the object from the view: arcball and rolling-ball drags, camera orbit and
//! zoom, home, snap, undo and redo (of [`UndoStep`]s). The pure maths lives in
//! `crate::control`; this is the egui glue.

use glam::DVec2;

use super::keys::CONSTRAIN_KEY;
use super::undo_step::UndoStep;
use crate::control::{
    ArcballDrag, ArcballMode, Ball, History, Momentum, RollingMode, nearest_axis_aligned,
    rolling_step,
};
use crate::math::{Plane, Rot4};
use crate::state::{Controller, Pose, ViewerState};

const SNAP_SECONDS: f64 = 0.3;

/// A drag in progress.
#[derive(Clone, Copy, Debug)]
enum Drag {
    Arcball(ArcballDrag),
    Rolling {
        mode: RollingMode,
        last: DVec2,
        last_step: Rot4,
        last_dt: f64,
    },
}

/// Control state that lives only while the app runs.
#[derive(Debug)]
pub struct Controls {
    drag: Option<(Drag, Pose)>,
    /// Undo history of poses and timeline edits.
    pub history: History<UndoStep>,
    snap: Option<(Rot4, Rot4, f64)>,
    momentum: Option<Momentum>,
    /// What the status bar says about the pointer.
    pub status: String,
    /// What the last undo or redo did, for the status bar.
    pub said: String,
    /// The ball and the arc to draw while dragging: (ball, points on the disc in pixels).
    pub feedback: Option<(Vec<Ball>, Vec<egui::Pos2>)>,
    /// The help window is open.
    pub help_open: bool,
    /// The light's direction when a light-turning drag began.
    light_at_press: Option<[f32; 4]>,
    /// The camera's distance gliding to a wheel step's or a framing's target.
    pub zoom: Option<crate::control::ZoomGlide>,
}

impl Default for Controls {
    fn default() -> Self {
        Self {
            drag: None,
            history: History::new(200),
            snap: None,
            momentum: None,
            status: String::new(),
            said: String::new(),
            feedback: None,
            help_open: false,
            light_at_press: None,
            zoom: None,
        }
    }
}

/// The arcball mode the held modifiers and button choose.
#[must_use]
pub fn mode_for(default: ArcballMode, m: egui::Modifiers, middle: bool) -> ArcballMode {
    match (m.alt, m.shift, m.command || m.ctrl, middle) {
        (true, true, _, _) => ArcballMode::RightIsoclinic,
        (true, false, _, _) => ArcballMode::LeftIsoclinic,
        (false, true, true, _) | (false, _, _, true) => ArcballMode::Rot4Depth,
        (false, true, false, false) => ArcballMode::Rot4,
        _ => default,
    }
}

fn rolling_for(mode: ArcballMode) -> RollingMode {
    match mode {
        ArcballMode::Rot4 => RollingMode::Rot4,
        ArcballMode::Rot4Depth => RollingMode::Rot4Depth,
        _ => RollingMode::Rot3,
    }
}

impl Controls {
    /// Records the pose before a discrete change (key step, snap, typed edit, home...).
    pub fn record(&mut self, state: &ViewerState) {
        self.history.record(UndoStep::Pose(state.pose()));
    }

    /// Records the animation before a timeline edit.
    pub fn record_timeline(&mut self, state: &ViewerState) {
        self.history
            .record(UndoStep::Timeline(Box::new(state.animation.clone())));
    }

    /// Undo (Ctrl+Z).
    pub fn undo(&mut self, state: &mut ViewerState) {
        self.stop_motion();
        let Some(current) = self.history.peek_undo().map(|s| s.current(state)) else {
            self.said = "Nothing to undo.".into();
            return;
        };
        if let Some(step) = self.history.undo(current) {
            self.said = format!("Undid {}.", step.describe(state));
            step.apply(state);
        }
    }

    /// Redo (Ctrl+Shift+Z).
    pub fn redo(&mut self, state: &mut ViewerState) {
        self.stop_motion();
        let Some(current) = self.history.peek_redo().map(|s| s.current(state)) else {
            self.said = "Nothing to redo.".into();
            return;
        };
        if let Some(step) = self.history.redo(current) {
            self.said = format!("Redid {}.", step.describe(state));
            step.apply(state);
        }
    }

    fn stop_motion(&mut self) {
        self.snap = None;
        self.momentum = None;
    }

    /// Back to the identity, as one undo step.
    pub fn home(&mut self, state: &mut ViewerState) {
        self.stop_motion();
        self.record(state);
        state.base = Rot4::IDENTITY.into();
    }

    /// Starts the animated snap to the nearest axis-aligned orientation (one undo step).
    pub fn snap(&mut self, state: &ViewerState) {
        self.momentum = None;
        self.record(state);
        let from = state.orientation();
        self.snap = Some((from, nearest_axis_aligned(&from), 0.0));
    }

    /// Glides, animated as the snap is, to `to` (one undo step).
    pub fn glide_to(&mut self, state: &ViewerState, to: Rot4) {
        self.momentum = None;
        self.record(state);
        self.snap = Some((state.orientation(), to, 0.0));
    }

    /// Turns by `step_deg` in `plane` (a key press; one undo step).
    pub fn key_step(&mut self, state: &mut ViewerState, plane: Plane, step_deg: f64) {
        self.stop_motion();
        self.record(state);
        if let Ok(r) = Rot4::from_plane_angle(plane, step_deg.to_radians()) {
            state.turn(r);
        }
    }

    /// Advances the snap animation and momentum by `dt`; true while something moves.
    pub fn animate(&mut self, state: &mut ViewerState, dt: f64) -> bool {
        if let Some((from, to, t)) = self.snap {
            let t = (t + dt / SNAP_SECONDS).min(1.0);
            let eased = t * t * (3.0 - 2.0 * t);
            state.set_orientation(if t >= 1.0 { to } else { from.slerp(to, eased) });
            self.snap = (t < 1.0).then_some((from, to, t));
        }
        if let Some(m) = self.momentum {
            let (step, next) = m.advance(dt);
            state.turn(step);
            self.momentum = next;
        }
        if let Some(z) = self.zoom
            && !z.step(&mut state.view.camera, dt as f32)
        {
            self.zoom = None;
        }
        self.snap.is_some() || self.momentum.is_some() || self.zoom.is_some()
    }

    /// Handles the pointer over the view: presses, drags and releases with the primary
    /// or middle button turn the object on `ball`; the secondary button orbits the camera
    /// and the wheel zooms it.
    pub fn pointer(
        &mut self,
        ui: &egui::Ui,
        response: &egui::Response,
        ball: Ball,
        state: &mut ViewerState,
    ) {
        self.camera(ui, response, state);
        let settings = state.controls.clone();
        let (modifiers, constrained, dt) = ui.input(|i| {
            (
                i.modifiers,
                i.key_down(CONSTRAIN_KEY),
                f64::from(i.stable_dt),
            )
        });
        let pos = response
            .interact_pointer_pos()
            .map(|p| DVec2::new(f64::from(p.x), f64::from(p.y)));
        let primary = response.dragged_by(egui::PointerButton::Primary);
        let middle = response.dragged_by(egui::PointerButton::Middle);

        // A drag begins at the press, not when egui sees a drag (after a few pixels):
        // the ball shows in the very frame the button goes down.
        let (pressed_primary, pressed_middle, any_down) = ui.input(|i| {
            (
                i.pointer.button_pressed(egui::PointerButton::Primary),
                i.pointer.button_pressed(egui::PointerButton::Middle),
                i.pointer.any_down(),
            )
        });
        let pressed_here =
            response.is_pointer_button_down_on() && (pressed_primary || pressed_middle);
        let middle = middle || pressed_middle;
        if (response.drag_started_by(egui::PointerButton::Primary)
            || response.drag_started_by(egui::PointerButton::Middle)
            || pressed_here)
            && self.drag.is_none()
        {
            // Where the button went down, not where egui decided it was a drag.
            let origin = ui.input(|i| i.pointer.press_origin());
            if let Some(press) = origin.or_else(|| response.interact_pointer_pos()) {
                let press = DVec2::new(f64::from(press.x), f64::from(press.y));
                self.stop_motion();
                self.said.clear();
                let mode = mode_for(settings.default_mode, modifiers, middle);
                let drag = match settings.controller {
                    Controller::Arcball => {
                        Drag::Arcball(ArcballDrag::new(state.orientation(), mode, ball, press))
                    }
                    Controller::RollingBall => Drag::Rolling {
                        mode: rolling_for(mode),
                        last: press,
                        last_step: Rot4::IDENTITY,
                        last_dt: 0.0,
                    },
                };
                self.feedback = Some(match &drag {
                    Drag::Arcball(d) => arc_feedback(d, press),
                    Drag::Rolling { .. } => (vec![ball], Vec::new()),
                });
                self.drag = Some((drag, state.pose()));
                self.light_at_press = state.view.style.lighting.direction().map(|l| l.to_array());
            }
        }

        if let (Some((drag, press_pose)), Some(pos), true) =
            (&mut self.drag, pos, primary || middle)
        {
            match drag {
                Drag::Arcball(d) if settings.turn_light => {
                    // The light turns with the drag, in the view frame; the object stays.
                    let delta = d.delta(pos, constrained);
                    if let Some(at_press) = self.light_at_press {
                        let turned = delta.rotate_f32(glam::Vec4::from_array(at_press));
                        state.view.style.lighting.light = turned.to_array();
                    }
                    self.status = format!("Turning the 4D light ({})", d.mode.name());
                    self.feedback = Some(arc_feedback(d, pos));
                }
                Drag::Arcball(d) => {
                    let delta = d.delta(pos, constrained);
                    if delta == Rot4::IDENTITY {
                        // Back at the press point: exactly the pose of the press.
                        state.set_pose(*press_pose);
                    } else {
                        state.set_orientation(delta * d.start);
                    }
                    self.status = format!(
                        "Arcball {}{}",
                        d.mode.name(),
                        if constrained { ", constrained" } else { "" }
                    );
                    self.feedback = Some(arc_feedback(d, pos));
                }
                Drag::Rolling {
                    mode,
                    last,
                    last_step,
                    last_dt,
                } => {
                    let step = rolling_step(*mode, pos - *last, ball.radius / 2.0); // as the arcball
                    state.turn(step);
                    *last = pos;
                    if step != Rot4::IDENTITY {
                        (*last_step, *last_dt) = (step, dt);
                    }
                    self.status = format!("Rolling ball {mode:?}");
                    self.feedback = Some((vec![ball], Vec::new()));
                }
            }
        }

        // A press released without a drag (a click) ends too.
        if response.drag_stopped() || (self.drag.is_some() && !any_down) {
            if let Some((drag, press_pose)) = self.drag.take() {
                if state.pose() != press_pose {
                    self.history.record(UndoStep::Pose(press_pose));
                }
                if let Drag::Rolling {
                    last_step, last_dt, ..
                } = drag
                    && settings.momentum
                {
                    self.momentum = Momentum::from_step(last_step, last_dt);
                }
            }
            self.feedback = None;
            self.status.clear();
        }
    }
}

/// The view's ball: centred in `rect`, its radius the settings' fraction of half the
/// smaller side. Built once a frame, for the drag and for what is drawn of it.
#[must_use]
pub fn view_ball(rect: egui::Rect, radius_fraction: f32) -> Ball {
    Ball {
        center: DVec2::new(f64::from(rect.center().x), f64::from(rect.center().y)),
        radius: f64::from(rect.width().min(rect.height()) * 0.5 * radius_fraction),
    }
}

impl Controls {
    /// True while a drag turns the object or the light and has turned it since its
    /// press: a press alone, or a click to point at something, leaves the view as it
    /// was, and the preview does not start for it (it would draw the same picture at a
    /// lower scale, then again in full).
    #[must_use]
    pub fn turning(&self, state: &ViewerState) -> bool {
        self.drag.as_ref().is_some_and(|(_, press)| {
            let light = state.view.style.lighting.direction().map(|l| l.to_array());
            state.pose() != *press || light != self.light_at_press
        })
    }

    /// Secondary drag orbits the 3D camera; the wheel over the view zooms it.
    fn camera(&mut self, ui: &egui::Ui, response: &egui::Response, state: &mut ViewerState) {
        let cam = &mut state.view.camera;
        if response.dragged_by(egui::PointerButton::Secondary) {
            let d = response.drag_delta();
            crate::control::orbit(cam, d.x, d.y);
        }
        if response.hovered() {
            // Raw wheel events, so every notch is the same step whatever the platform's
            // line height; the glide makes it smooth.
            let notches: f32 = ui.input(|i| {
                i.raw
                    .events
                    .iter()
                    .filter_map(|e| match e {
                        egui::Event::MouseWheel { unit, delta, .. } => Some(match unit {
                            egui::MouseWheelUnit::Point => {
                                delta.y / crate::control::POINTS_PER_NOTCH
                            }
                            egui::MouseWheelUnit::Line => delta.y,
                            egui::MouseWheelUnit::Page => delta.y * 10.0,
                        }),
                        _ => None,
                    })
                    .sum()
            });
            if notches != 0.0 {
                let from = self.zoom.map_or(cam.distance, |z| z.target);
                self.zoom = Some(crate::control::ZoomGlide {
                    target: crate::control::zoomed(from, notches),
                });
            }
        }
    }
}

/// The ball circle(s) and the arc from the press point to the current point, in pixels.
fn arc_feedback(d: &ArcballDrag, pos: DVec2) -> (Vec<Ball>, Vec<egui::Pos2>) {
    let ball = d.active_ball();
    let (xa, xb) = d.disc_points(pos);
    let lift =
        |x: glam::DVec2| glam::DVec3::new(x.x, x.y, (1.0 - x.length_squared()).max(0.0).sqrt());
    let (a, b) = (lift(xa), lift(xb));
    let arc = (0..=32)
        .map(|i| {
            let t = f64::from(i) / 32.0;
            // The great-circle arc on the ball, drawn by its (x, y) on the disc.
            let v = crate::math::slerp(
                glam::DQuat::from_vec4(a.extend(0.0)),
                glam::DQuat::from_vec4(b.extend(0.0)),
                t,
                false,
            );
            egui::pos2(
                (ball.center.x + v.x * ball.radius) as f32,
                (ball.center.y - v.y * ball.radius) as f32,
            )
        })
        .collect();
    let balls = if d.mode == ArcballMode::TwoBall {
        d.ball.halves().to_vec()
    } else {
        vec![ball]
    };
    (balls, arc)
}
