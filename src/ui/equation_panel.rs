//! The Equation section: objects typed as equations, with presets to start from, a text
//! area for longer formulas, the grid as a slider, and the same live check as the mesh
//! field. Show opens it as the mesh field would.

use super::PanelAction;

/// Presets: a label and the text it puts in the area.
pub const EQUATION_PRESETS: [(&str, &str); 14] = [
    ("glome (the 3-sphere)", "implicit: glome @ 12"),
    ("spheritorus", "implicit: spheritorus @ 12"),
    ("torisphere", "implicit: torisphere @ 12"),
    // @ 10: at 12 its 282,480 cells' layers (258 MiB) passed a software adapter's
    // 256 MiB buffers, and were drawn without shrink, culling or per-type colour.
    ("tiger", "implicit: tiger @ 10"),
    ("ditorus", "implicit: ditorus @ 12"),
    ("duocylinder", "implicit: duocylinder @ 12"),
    (
        "a thin tiger (sizes typed)",
        "implicit: tiger(1, 1, 0.25) @ 16",
    ),
    (
        "Clifford torus (surface)",
        "surface: u in [0, 2*pi], v in [0, 2*pi]; (cos(u), sin(u), cos(v), sin(v)) @ 40x40",
    ),
    (
        "trefoil on the 3-sphere (curve)",
        "curve: t in [0, 2*pi]; (cos(2*t)/sqrt(2), sin(2*t)/sqrt(2), cos(3*t)/sqrt(2), sin(3*t)/sqrt(2)) @ 300",
    ),
    ("w = z² (complex graph)", "complex: z^2 @ 32"),
    ("w = 1/z (a pole)", "complex: 1/z @ 32"),
    ("w = exp(z)", "complex: exp(z) in 2 @ 32"),
    ("Fermat z₁³ + z₂³ = 1", "fermat:3 @ 12"),
    ("Fermat z₁⁵ + z₂⁵ = 1", "fermat:5 @ 10"),
];

/// The grid resolution after the last `@`, if any: "12" or "40x40" (its first number).
fn grid_of(text: &str) -> Option<u32> {
    let (_, after) = text.rsplit_once('@')?;
    after
        .trim()
        .split(|c: char| !c.is_ascii_digit())
        .next()?
        .parse()
        .ok()
}

/// `text` with its grid set to `n` (both numbers of an N×M grid), appended if it has none.
fn with_grid(text: &str, n: u32) -> String {
    match text.rsplit_once('@') {
        Some((before, after)) if after.contains('x') => format!("{}@ {n}x{n}", before),
        Some((before, _)) => format!("{}@ {n}", before),
        None => format!("{} @ {n}", text.trim_end()),
    }
}

/// The Equation section's widgets: the text in `text`, opened by writing it into the mesh
/// field's `mesh` and asking for [`PanelAction::LoadMesh`].
pub fn equation_ui(
    ui: &mut egui::Ui,
    text: &mut String,
    mesh: &mut String,
    failed: Option<&(String, String)>,
    action: &mut Option<PanelAction>,
) {
    egui::ComboBox::from_label("preset")
        .selected_text("Start from…")
        .show_ui(ui, |ui| {
            for (label, preset) in EQUATION_PRESETS {
                // Shown at once, as a menu's choice is; the text stays to edit and
                // Show again.
                if ui
                    .selectable_label(false, label)
                    .on_hover_text(preset)
                    .clicked()
                {
                    *text = preset.to_owned();
                    preset.clone_into(mesh);
                    *action = Some(PanelAction::LoadMesh);
                }
            }
        })
        .response
        .on_hover_text("A named shape or classic surface: shown at once, then edit it and Show");
    ui.add(
        egui::TextEdit::multiline(text)
            .desired_rows(3)
            .desired_width(f32::INFINITY)
            .code_editor(),
    )
    .on_hover_text(
        "surface: u in [A, B], v in [C, D]; (X, Y, Z, W) @ NxM · curve: t in [A, B]; (X, Y, \
         Z, W) @ N · complex: F in R @ N · fermat:N @ M · implicit: F in [A, B]^4 @ N",
    );
    if let Some(n) = grid_of(text) {
        let mut grid = n;
        let (lo, hi) = if text.trim_start().starts_with("implicit") {
            (2, 24)
        } else {
            (2, 400)
        };
        if ui
            .add(egui::Slider::new(&mut grid, lo..=hi).text("grid"))
            .on_hover_text("The grid's resolution (after @): finer is smoother and bigger")
            .changed()
        {
            *text = with_grid(text, grid);
        }
    }
    let verdict = crate::mesh::check_name(text.trim());
    // It reads, but this very text failed to build when shown: why, not "valid".
    let build_failed = failed.filter(|(t, _)| t == text.trim()).map(|(_, why)| why);
    match (&verdict, build_failed) {
        (Ok(()), Some(why)) => ui.colored_label(ui.visuals().error_fg_color, why),
        (Ok(()), None) => ui
            .colored_label(egui::Color32::from_rgb(90, 200, 120), "valid")
            .on_hover_text("It reads; Show builds it"),
        (Err(e), _) => ui.colored_label(ui.visuals().error_fg_color, e.to_string()),
    };
    if ui
        .add_enabled(verdict.is_ok(), egui::Button::new("Show"))
        .on_hover_text("Build and show it (big grids are built off the window's thread)")
        .on_disabled_hover_text("Fix the equation first: the line above says what is wrong")
        .clicked()
    {
        text.trim().clone_into(mesh);
        *action = Some(PanelAction::LoadMesh);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_grid_is_read_and_rewritten_after_the_last_at() {
        assert_eq!(grid_of("implicit: glome @ 12"), Some(12));
        assert_eq!(grid_of("surface: …; (u, v, 0, 0) @ 40x30"), Some(40));
        assert_eq!(grid_of("fermat:3"), None);
        assert_eq!(
            with_grid("implicit: glome @ 12", 20),
            "implicit: glome @ 20"
        );
        assert_eq!(with_grid("surface: s @ 40x30", 8), "surface: s @ 8x8");
        assert_eq!(with_grid("fermat:3", 9), "fermat:3 @ 9");
    }
}
