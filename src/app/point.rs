//! A click on the view: what is under the pointer (the CPU pick of `scene::pick`) is said
//! in the status bar; with Ctrl it is brought to the 4D eye by the shortest turn, animated
//! and one undo step. Moving over the view outlines what a click would pick.

use super::ViewerApp;
use super::view::ViewClick;
use crate::scene::pick::{self, Element};
use crate::state::Message;

/// The element the user last clicked, and its facts, for the card by the view.
#[derive(Debug, Default)]
pub struct Pointing {
    pub(super) picked: Option<(Element, String)>,
    /// What is under the pointer while it moves over the view, outlined.
    hovered: Option<Element>,
    /// The CPU twin's answer at the last click, awaiting the GPU's.
    pub(super) twin: Option<super::gpu_pick::TwinAnswer>,
    /// The last click's front-most face by the GPU's id pass and by the CPU twin.
    pub(super) gpu_check: Option<super::GpuCheck>,
    /// The index *View from* brings next, per kind (cell, face, edge, vertex).
    next: [usize; 4],
    /// The mesh the marks came with (a scene, an animation, the restored settings), until
    /// it opens: marks kept for it, not cleared as another mesh's.
    pub(super) marks_for: Option<crate::scene::MeshSource>,
}

impl Pointing {
    /// The last click's GPU check, once the GPU has answered.
    #[must_use]
    pub fn gpu_check(&self) -> Option<super::GpuCheck> {
        self.gpu_check
    }

    /// The cell whose card is open, if a cell was picked: drawn highlighted meanwhile, in
    /// every view, so the card and the picture point at the same thing.
    #[must_use]
    pub fn picked_cell(&self) -> Option<u32> {
        match self.picked {
            Some((Element::Cell(i), _)) => u32::try_from(i).ok(),
            _ => None,
        }
    }

    /// What the pointer is over and outlined, if anything.
    #[must_use]
    pub fn hovered(&self) -> Option<Element> {
        self.hovered
    }

    /// Another mesh: its elements are not these.
    pub fn forget(&mut self) {
        (self.picked, self.hovered) = (None, None);
        self.next = [0; 4];
    }
}

impl ViewerApp {
    /// Names what the click is on, or with Ctrl turns it to the eye.
    pub(super) fn point_at(&mut self, click: ViewClick) {
        if !click.clicked {
            self.pointing.hovered = self.hovered_at(click);
            return;
        }
        use crate::scene::ViewMode;
        let mode = self.state.view.slice.mode;
        let retina = mode == ViewMode::Retina;
        let mesh = std::sync::Arc::clone(self.open.shown());
        let rot = self.state.orientation();
        // A stereo pair (projection and retina): the eye whose picture was clicked.
        let (click, eye_view) = self.in_eye_pane(click);
        let view = eye_view.as_ref().unwrap_or(&self.state.view);
        // Both: the left pane is the projection, the right the slice.
        let half = click.size_px[0] / 2;
        let in_slice =
            mode == ViewMode::Slice || (mode == ViewMode::Both && click.at_px.x >= half as f32);
        let click = if mode == ViewMode::Both {
            let x = if in_slice { half as f32 } else { 0.0 };
            ViewClick {
                at_px: click.at_px - glam::Vec2::new(x, 0.0),
                size_px: [half.max(1), click.size_px[1]],
                ..click
            }
        } else {
            click
        };
        let picked = if in_slice {
            crate::scene::pick_slice::pick_slice(&mesh, &rot, view, click.size_px, click.at_px)
        } else if retina {
            // The cell the volume shows there: the first layer along the pixel's ray.
            let twin = crate::scene::retina::RetinaTwin::new(&mesh, &rot, &view.projection);
            let layering = crate::scene::retina::Layering::facing(
                &view.camera,
                crate::scene::retina::unit_extent(&view.projection),
                view.retina.layers,
            );
            crate::scene::retina::pick(&twin, &layering, &view.camera, click.size_px, click.at_px)
                .map(Element::Cell)
        } else {
            pick::pick(&mesh, &rot, view, click.size_px, click.ppp, click.at_px)
        };
        // The projection alone: the GPU reads its picture at the pixel, and the twin's
        // answer waits for its own (a vertex or an edge is the twin's to say).
        let single = self.state.display.stereo == crate::scene::stereo::StereoMode::Off;
        let gpu = mode == ViewMode::Projection && single;
        if gpu {
            self.ask_gpu(click, picked);
        }
        let Some(e) = picked else {
            // A click on nothing closes the card and says so, at once: where the GPU is
            // asked too, its answer (a cell the twin missed) comes a few frames later and
            // replaces this; a pick given up, or a view that moved, leaves it said.
            self.pointing.picked = None;
            self.messages.say(Message::info("Nothing is drawn there."));
            return;
        };
        let facts = self.open.facts_of(e);
        if !click.command {
            self.messages.say(Message::info(format!(
                "{facts}. Ctrl+click brings it to the 4D eye."
            )));
            self.pointing.picked = Some((e, facts));
            return;
        }
        // The card follows: left on the element picked before, its buttons acted on that.
        if self.pointing.picked.is_some() {
            self.pointing.picked = Some((e, facts));
        }
        self.bring_to_eye(e);
    }

    /// `click` within the stereo pane it fell in, and that eye's view; unchanged, with no
    /// view of its own, outside a pair (and in the slice view and Both, which draw none).
    fn in_eye_pane(&self, click: ViewClick) -> (ViewClick, Option<crate::scene::ViewSettings>) {
        use crate::scene::{ViewMode, stereo};
        let mode = self.state.view.slice.mode;
        if !matches!(mode, ViewMode::Projection | ViewMode::Retina) {
            return (click, None);
        }
        let (eye, left, width) =
            stereo::eye_at(self.state.display.stereo, click.at_px.x, click.size_px[0]);
        let Some(right) = eye else {
            return (click, None);
        };
        let view = crate::scene::ViewSettings {
            camera: stereo::eye_camera(
                &self.state.view.camera,
                self.state.display.eye_angle_deg,
                right,
            ),
            ..self.state.view.clone()
        };
        let click = ViewClick {
            at_px: click.at_px - glam::Vec2::new(left as f32, 0.0),
            size_px: [width, click.size_px[1]],
            ..click
        };
        (click, Some(view))
    }

    /// What the pointer is over, where the outline can show it: the projection, without a
    /// stereo pair (the outline is drawn once, over a single picture).
    fn hovered_at(&self, at: ViewClick) -> Option<Element> {
        let plain = self.state.view.slice.mode == crate::scene::ViewMode::Projection
            && self.state.display.stereo == crate::scene::stereo::StereoMode::Off;
        let mesh = self.open.shown();
        let rot = self.state.orientation();
        plain.then(|| pick::pick(mesh, &rot, &self.state.view, at.size_px, at.ppp, at.at_px))?
    }

    /// The outlines over the view: the picked element in gold while its card is open (a
    /// picked cell is gold in the picture too, as highlighted ones are: its outline tells
    /// it from them), and what the pointer is over in cyan. They are painted on the view's
    /// own layer, so a window over the view (help, messages) covers them, and nothing is
    /// hovered through such a window.
    fn hover_outline(&mut self, ctx: &egui::Context, view: egui::Rect) {
        let over = ctx.pointer_hover_pos().is_some_and(|p| {
            view.contains(p)
                && ctx
                    .layer_id_at(p)
                    .is_none_or(|l| l.order == egui::Order::Background)
        });
        if !over || ctx.input(|i| i.pointer.any_down()) {
            self.pointing.hovered = None;
        }
        // Where the hover shows (the projection, one picture): elsewhere the outline
        // would be the projection's, not what the view draws (a slice's section, a pane).
        let plain = self.state.view.slice.mode == crate::scene::ViewMode::Projection
            && self.state.display.stereo == crate::scene::stereo::StereoMode::Off;
        let picked = self
            .pointing
            .picked
            .as_ref()
            .map(|(e, _)| *e)
            .filter(|_| plain);
        let painter = ctx
            .layer_painter(egui::LayerId::background())
            .with_clip_rect(view);
        let gold = egui::Color32::from_rgb(255, 204, 64);
        let cyan = egui::Color32::from_rgb(110, 240, 255);
        for (e, color) in [(picked, gold), (self.pointing.hovered, cyan)] {
            if let Some(e) = e {
                self.paint_outline(ctx, &painter, view, e, color);
            }
        }
    }

    /// Outlines element `e` over the view in `color`.
    fn paint_outline(
        &mut self,
        ctx: &egui::Context,
        painter: &egui::Painter,
        view: egui::Rect,
        e: Element,
        color: egui::Color32,
    ) {
        let ppp = ctx.pixels_per_point();
        let size = [view.width(), view.height()].map(|v| (v * ppp).round() as u32);
        let style = &self.state.view.style;
        let curvature = if style.curved && self.open.shown_on_sphere() {
            crate::scene::curve::curvature(&self.state.view.projection)
        } else {
            0.0
        };
        let rot = self.state.orientation();
        let lines = crate::scene::outline::outline(
            self.open.shown(),
            &rot,
            &self.state.view,
            size,
            e,
            curvature,
        );
        let at = |p: glam::Vec2| view.min + egui::vec2(p.x, p.y) / ppp;
        let stroke = egui::Stroke::new(2.0, color);
        for line in lines {
            if let [p] = line[..] {
                painter.circle_stroke(at(p), 0.5 * style.vertex_size + 4.0, stroke);
            } else {
                painter.add(egui::Shape::line(
                    line.into_iter().map(at).collect(),
                    stroke,
                ));
            }
        }
    }

    /// Glides `e` to the 4D eye, as one undo step.
    fn bring_to_eye(&mut self, e: Element) {
        let mesh = std::sync::Arc::clone(self.open.shown());
        let rot = self.state.orientation();
        match pick::turn_to_eye(&mesh, e, &rot) {
            Ok((turn, angle)) => {
                self.controls.glide_to(&self.state, turn * rot);
                if self.timeline.view.recording {
                    let (st, co) = (&mut self.state, &mut self.controls);
                    self.timeline.add_key_of(st, co, Some(turn * rot));
                }
                self.messages.say(Message::info(format!(
                    "Turning {} {} to the 4D eye ({angle:.1}°; Ctrl+Z turns back).",
                    e.kind(),
                    e.index()
                )));
            }
            Err(err) => self
                .messages
                .say(Message::warning(format!("Not turned: {err}."))),
        }
    }
}

impl ViewerApp {
    /// The picked element's card over the view, and what it asks for; returns where the
    /// card is, if one is open.
    pub(super) fn element_card(
        &mut self,
        ctx: &egui::Context,
        view: egui::Rect,
    ) -> Option<egui::Rect> {
        self.hover_outline(ctx, view);
        self.follow_gpu_pick(ctx);
        let (e, facts) = self.pointing.picked.clone()?;
        let mesh = std::sync::Arc::clone(self.open.shown());
        let cell_type = match e {
            Element::Cell(i) if i < mesh.cells().len() => Some(mesh.cell_type(i)),
            _ => None,
        };
        let type_name = cell_type.map(|t| {
            mesh.cell_type_names()
                .get(t as usize)
                .cloned()
                .unwrap_or_else(|| format!("type {t} cell"))
        });
        let (action, card) = crate::ui::element_card(ctx, view, &facts, type_name.as_deref());
        let Some(action) = action else {
            return Some(card);
        };
        // The card's cell buttons are one undo step each, as a turn is.
        let shown_before = super::undo_step::CellsShown::of(&self.state);
        self.act_on_card(action, e, &facts, cell_type, ctx);
        if super::undo_step::CellsShown::of(&self.state) != shown_before {
            self.controls
                .history
                .record(super::UndoStep::Cells(Box::new(shown_before)));
        }
        // Closed by its own button, or still open (the toast keeps clear of it).
        self.pointing.picked.as_ref().map(|_| card)
    }

    /// Carries out the card's button `action` on the picked element `e`.
    fn act_on_card(
        &mut self,
        action: crate::ui::CardAction,
        e: Element,
        facts: &str,
        cell_type: Option<u32>,
        ctx: &egui::Context,
    ) {
        let cells = &mut self.state.view.style.cells;
        let bit = cell_type.map_or(0, |t| 1u32.checked_shl(t).unwrap_or(0));
        match action {
            crate::ui::CardAction::HideType => cells.hidden_types |= bit,
            crate::ui::CardAction::OnlyType => cells.hidden_types = !bit,
            crate::ui::CardAction::ShowAll => {
                cells.hidden_types = 0;
                self.state.view.style.marks.hidden.clear();
            }
            crate::ui::CardAction::ToEye => self.bring_to_eye(e),
            crate::ui::CardAction::HideCell | crate::ui::CardAction::Highlight => {
                self.mark_cell(e, action == crate::ui::CardAction::HideCell);
            }
            crate::ui::CardAction::UnfoldHere => {
                // And unfolds it, as the Net section's Unfold (it only set the root).
                if let Ok(root) = u32::try_from(e.index()) {
                    self.net_motion.unfold_from(&mut self.state.view.net, root);
                }
            }
            crate::ui::CardAction::Copy => {
                ctx.copy_text(facts.to_owned());
                self.messages.say(Message::info("Copied the facts."));
            }
            crate::ui::CardAction::Close => self.pointing.picked = None,
        }
        if matches!(
            action,
            crate::ui::CardAction::HideType
                | crate::ui::CardAction::OnlyType
                | crate::ui::CardAction::ShowAll
        ) {
            self.messages.say(Message::info(match action {
                crate::ui::CardAction::ShowAll => "Every cell is shown.".to_owned(),
                _ => format!(
                    "Cells by type: {} (Style, Cells, or Show all cells brings them back).",
                    if action == crate::ui::CardAction::HideType {
                        "its type hidden"
                    } else {
                        "only its type shown"
                    }
                ),
            }));
        }
    }
}

impl ViewerApp {
    /// *View from*: the next element of `kind` to the 4D eye, cycling through them.
    pub(super) fn view_from(&mut self, kind: &str) {
        let mesh = std::sync::Arc::clone(self.open.shown());
        let (slot, count, make): (usize, usize, fn(usize) -> Element) = match kind {
            "cell" => (0, mesh.cells().len(), Element::Cell),
            "face" => (1, mesh.faces().len(), Element::Face),
            "edge" => (2, mesh.edges().len(), Element::Edge),
            _ => (3, mesh.vertices().len(), Element::Vertex),
        };
        if count == 0 {
            self.messages.say(Message::warning(format!(
                "{} has no {kind}s to view from.",
                mesh.name()
            )));
            return;
        }
        let i = self.pointing.next[slot] % count;
        self.pointing.next[slot] = (i + 1) % count;
        self.bring_to_eye(make(i));
    }
}
