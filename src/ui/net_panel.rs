//! The Net section: unfold the polychoron into its net, the fold slider, Fold and Unfold
//! buttons that animate, the root cell and the tree.

use crate::scene::NetSettings;

use super::PanelAction;

/// What the Net section shows of the open mesh.
#[derive(Clone, Copy, Debug, Default)]
pub struct PanelNet<'a> {
    /// The open mesh's cells (0: it has no net).
    pub cells: usize,
    /// What the net's search found, or why there is no net.
    pub status: Option<&'a str>,
    /// Some of its cells overlap in the flat net.
    pub overlaps: bool,
    /// The angle, degrees, between the shown net's 3-space and the view's (its root's
    /// normal against the 4D eye's axis); `None` with no net shown (or none made).
    pub tilt_deg: Option<f64>,
}

/// A net tilted more than this from the view's 3-space is offered "Lay it flat": a
/// perspective view of it is then visibly squashed.
const TILTED_DEG: f64 = 1.0;

/// The Net section's widgets.
pub fn net_ui(
    ui: &mut egui::Ui,
    net: &mut NetSettings,
    info: PanelNet<'_>,
    action: &mut Option<PanelAction>,
) {
    let NetSettings {
        shown,
        fold,
        root,
        seed,
    } = net;
    if info.cells == 0 {
        ui.label("This mesh has no cells, so it has no net.");
        *shown = false;
        return;
    }
    ui.checkbox(shown, "Show the net")
        .on_hover_text("Unfold the cells about their shared faces into the root's 3-space");
    ui.add_enabled(*shown, egui::Slider::new(fold, 0.0..=1.0).text("fold"))
        .on_hover_text("0: the polychoron, 1: the flat net; every hinge turns by this share")
        .on_disabled_hover_text("Show the net first: the fold moves its hinges");
    ui.horizontal(|ui| {
        if ui
            .button("Unfold")
            .on_hover_text("Open every hinge to the flat net, in two seconds")
            .clicked()
        {
            *shown = true;
            *action = Some(PanelAction::NetUnfold(true));
        }
        if ui
            .add_enabled(*shown, egui::Button::new("Fold"))
            .on_hover_text("Close every hinge back to the polychoron, in two seconds")
            .on_disabled_hover_text("Show the net first (or Unfold)")
            .clicked()
        {
            *action = Some(PanelAction::NetUnfold(false));
        }
    });
    ui.horizontal(|ui| {
        let mut r = root.unwrap_or(0);
        let last = u32::try_from(info.cells.saturating_sub(1)).unwrap_or(u32::MAX);
        if ui
            .add(
                egui::DragValue::new(&mut r)
                    .range(0..=last)
                    .prefix("root cell "),
            )
            .on_hover_text("The cell that stays in place (or click a cell: Unfold from here)")
            .changed()
        {
            *root = Some(r);
        }
        if ui
            .button("Another tree")
            .on_hover_text("Draw another spanning tree of the cells (a random one)")
            .clicked()
        {
            *seed = seed.saturating_add(1);
        }
        if *seed != 0
            && ui
                .button("First tree")
                .on_hover_text("Back to the search's first choice")
                .clicked()
        {
            *seed = 0;
        }
    });
    let tilted = info.tilt_deg.filter(|t| *t > TILTED_DEG);
    if ui
        .add_enabled(tilted.is_some(), egui::Button::new("Lay it flat"))
        .on_hover_text(
            "Turn the root cell's 3-space to face the 4D eye: the unfolded net then lies in \
             the view's 3-space and shows undistorted, as a 3D object (Ctrl+Z turns back)",
        )
        .on_disabled_hover_text(if info.tilt_deg.is_some() {
            "The net already faces the 4D eye: it lies in the view's 3-space"
        } else if *shown {
            "No net to lay flat: the line below says why"
        } else {
            "Show the net first (or Unfold)"
        })
        .clicked()
    {
        *action = Some(PanelAction::NetLayFlat);
    }
    // Folded up, nothing lies flat yet: the button still turns it, ready to unfold.
    if let Some(t) = tilted.filter(|_| *fold > 0.0) {
        ui.weak(format!(
            "The net's 3-space is turned {t:.0}° from the view's, so the view squashes \
             it: Lay it flat shows it as it is."
        ));
    }
    if let Some(status) = info.status {
        ui.label(status);
    }
    if info.overlaps
        && ui
            .button("Highlight the overlapping cells")
            .on_hover_text(
                "Draw in gold the cells that overlap another in the flat net (Style's Clear \
                 marks, or Ctrl+Z, takes it back)",
            )
            .clicked()
    {
        *action = Some(PanelAction::HighlightOverlaps);
    }
}
