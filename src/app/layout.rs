//! The window's layout: toolbar, status bar, timeline, side panel and the 3D view, in the
//! order egui needs them (outer panels first, the central view last).

use super::ViewerApp;
use crate::state::Pose;

impl ViewerApp {
    /// A small window (under 700 points high) starts without the timeline while it holds
    /// no keys, so the view keeps most of the window; the status bar says how to show it.
    pub(super) fn fit_small_window(&mut self, size: egui::Vec2) {
        let d = &mut self.state.display;
        if size.y < super::SMALL_WINDOW_POINTS
            && d.timeline
            && self.state.animation.keyframes.is_empty()
        {
            d.timeline = false;
            self.messages.say(crate::state::Message::info(
                "A small window: the timeline is hidden for the view (the toolbar's Timeline, \
                 or Tab twice, shows it).",
            ));
        }
    }

    /// Draws every panel and acts on what they return.
    pub(super) fn layout(&mut self, ui: &mut egui::Ui, pose_before: Pose) {
        let mut tool = None;
        egui::Panel::top("toolbar")
            .frame(unfilled(ui, egui::Frame::side_top_panel))
            .show(ui, |ui| {
                tool = crate::ui::toolbar(ui, &mut self.state, self.controls.history.depth());
            });
        if let Some(t) = tool {
            self.dispatch(t, false);
        }
        egui::Panel::bottom("status bar")
            .frame(unfilled(ui, egui::Frame::side_top_panel))
            .show(ui, |ui| self.status_bar(ui));
        let mut timeline_actions = Vec::new();
        // The view keeps at least this much of the window, however the panels are dragged.
        let room = ui.available_size() - egui::vec2(MIN_VIEW_POINTS, MIN_VIEW_POINTS);
        let (mut timeline_shown, mut side_shown) =
            (self.state.display.timeline, self.state.display.side_panel);
        egui::Panel::bottom("timeline")
            .frame(unfilled(ui, egui::Frame::side_top_panel))
            .resizable(true)
            .max_size(room.y.max(60.0))
            .show_collapsible(ui, &mut timeline_shown, |ui| {
                let (view, plot) = self.timeline.view_and_plot(&self.state.animation);
                timeline_actions = crate::ui::timeline_panel(
                    ui,
                    view,
                    &self.state.animation,
                    plot,
                    &mut self.state.animation_path,
                );
            });
        for a in timeline_actions {
            self.act_timeline(a);
        }
        self.export_dialog(ui.ctx());
        let mut action = None;
        let shown = std::sync::Arc::clone(self.open.shown());
        let on_sphere = self.open.shown_on_sphere();
        let now = ui.input(|i| i.time);
        let slicing = self.state.view.slice.shows_hyperplane();
        let slice_counts = if slicing {
            self.slice_readout.counts(
                &shown,
                self.open.key(),
                &self.state.orientation(),
                self.state.view.slice.offset,
                now,
            )
        } else {
            None
        };
        let net_status = self.open.net_status();
        let net_tilt = self
            .open
            .net_root_normal()
            .and_then(|n| crate::scene::net::lay_flat(n, &self.state.orientation()).ok())
            .map(|(_, deg)| deg);
        let cells = self.open.source_cells();
        egui::Panel::left("side panel")
            .frame(unfilled(ui, egui::Frame::side_top_panel))
            .resizable(true)
            // Narrower on a small window, so the view keeps most of it: at most about a
            // third of the width there (its rows wrap), and never past the view's minimum.
            .default_size((ui.available_width() * 0.3).clamp(220.0, 340.0))
            .max_size(
                room.x
                    .max(120.0)
                    .min(small_window_panel(ui.available_width())),
            )
            .show_collapsible(ui, &mut side_shown, |ui| {
                action = crate::ui::side_panel(
                    ui,
                    &mut self.state,
                    &mut self.edits,
                    crate::ui::PanelMesh {
                        cell_types: shown.cell_type_names(),
                        on_sphere,
                        net: crate::ui::PanelNet {
                            cells,
                            status: net_status.as_deref(),
                            overlaps: self.open.net_overlaps(),
                            tilt_deg: net_tilt,
                        },
                    },
                    &mut self.open.file_view,
                    slice_counts,
                );
            });
        // The library, while on screen, makes a few more forms' facts each frame.
        if std::mem::take(&mut self.edits.library_shown) && self.edits.library.fill(2) {
            ui.ctx().request_repaint();
        }
        // Dragged shut or open by their edges.
        (self.state.display.timeline, self.state.display.side_panel) = (timeline_shown, side_shown);
        if let Some(a) = action {
            self.act(a, pose_before);
        }
        self.dropped_and_browsed(ui.ctx());
        if self.messages.log_open {
            let mut open = true;
            crate::ui::messages_window(ui.ctx(), &mut open, self.messages.log());
            self.messages.log_open = open;
        }
        if self.controls.help_open {
            let mut help_open = true;
            crate::ui::help_window(ui.ctx(), &mut help_open, &super::keys::help_rows());
            self.controls.help_open = help_open;
        }
    }

    /// The status bar: the drag's mode while dragging, else the mesh and its counts;
    /// then auto-rotate, the preview and, with F3, the stats.
    fn status_bar(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            let log = format!("Messages ({})", self.messages.log().len());
            if ui
                .small_button(log)
                .on_hover_text("Everything the viewer said, newest first")
                .clicked()
            {
                self.messages.log_open = !self.messages.log_open;
            }
            let mesh = self.open.shown();
            let first = if self.controls.status.is_empty() {
                format!("{}: {}", mesh.name(), super::open_mesh::counts(mesh))
            } else {
                self.controls.status.clone()
            };
            // At most 40 % of the bar: a long name (a typed equation) leaves room for the
            // message after it.
            let room = ui.available_width() * 0.4;
            ui.scope(|ui| {
                ui.set_max_width(room);
                ui.add(egui::Label::new(first).truncate());
            });
            if self.state.auto_rotate.on {
                ui.separator();
                ui.label("auto-rotating (Space pauses)");
            }
            let preview = self.pacing.quality.describe();
            if !preview.is_empty() {
                ui.separator();
                ui.label(preview).on_hover_text(
                    "Drawn cheaper while the view moves, full again when it stops \
                     (View settings: preview while moving)",
                );
            }
            if self.state.display.stats {
                ui.separator();
                ui.label(self.stats_line());
            }
            // What the user's last action did (opened, saved, refused, undone), where they
            // look: last, so that cut to the room left it ends in "…" inside the window.
            if !self.messages.status().is_empty() {
                ui.separator();
                crate::ui::status_message(ui, self.messages.status());
            }
        });
    }

    /// F3's line: frame rate and time, and the adapter.
    fn stats_line(&self) -> String {
        let rate = self.pacing.rate().map_or_else(
            || "– fps".to_owned(),
            |(fps, ms)| format!("{fps:.1} fps, {ms:.1} ms a frame"),
        );
        let adapter = match &self.window.adapter {
            Some(a) if a.software => format!("{} (software rasteriser, {})", a.name, a.backend),
            Some(a) => format!("{} ({})", a.name, a.backend),
            None => "no GPU adapter".to_owned(),
        };
        format!("{rate} · {adapter}")
    }

    /// Files dropped onto the window, and the file browser's pick.
    fn dropped_and_browsed(&mut self, ctx: &egui::Context) {
        let dropped: Option<std::path::PathBuf> = ctx.input(|i| {
            i.raw
                .dropped_files
                .iter()
                .map(|f| f.path().to_path_buf())
                .find(|p| !p.as_os_str().is_empty())
        });
        if let Some(p) = dropped {
            self.open_path(&p);
        }
        match self.browser.show(ctx) {
            Some(super::file_browser::Picked::File(p)) => self.open_path(&p),
            Some(super::file_browser::Picked::ExportFolder(dir)) => self.exporter.export_into(&dir),
            None => {}
        }
    }
}

/// The 3D view's smallest side, points: dragging a panel never squeezes it below this.
const MIN_VIEW_POINTS: f32 = 200.0;

/// A panel's frame without its fill: the window is cleared to the panel colour instead
/// ([`ViewerApp::clear_color`]), because on a software rasteriser egui's fill of every
/// panel cost a third of the frame, and a clear is nearly free.
fn unfilled(ui: &egui::Ui, frame: fn(&egui::Style) -> egui::Frame) -> egui::Frame {
    frame(ui.style()).fill(egui::Color32::TRANSPARENT)
}

/// The widest the side panel may be in a window `width` points wide: about a third of a
/// small window (900 points: 279), so the view keeps 60 % of its area; unbounded from
/// 1100 points up.
fn small_window_panel(width: f32) -> f32 {
    if width < 1100.0 {
        (width * 0.31).max(240.0)
    } else {
        f32::INFINITY
    }
}
