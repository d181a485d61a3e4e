//! The mesh library: every built-in form, family by family, with its diagram, counts and
//! cell types, and a filter. A click opens the form.

use crate::state::LibraryView;

/// Draws the library (inside a collapsing header the caller gives); returns the form
/// clicked, as what opens it. Sets `shown` while it is open, so facts keep coming.
pub fn library_ui(ui: &mut egui::Ui, lib: &mut LibraryView, shown: &mut bool) -> Option<String> {
    let mut open = None;
    let header = egui::CollapsingHeader::new("Library of forms")
        .default_open(false)
        .show(ui, |ui| {
            if lib.entries.is_empty() {
                *lib = LibraryView::new();
            }
            ui.horizontal(|ui| {
                let l = ui.label("Find");
                ui.add(egui::TextEdit::singleline(&mut lib.filter).desired_width(160.0))
                    .labelled_by(l.id)
                    .on_hover_text(
                        "Forms by English name (word starts: \"rect 600\"), Bowers's short \
                         name, diagram or family",
                    );
            });
            let mut family = "";
            let mut any = false;
            for (e, f) in lib.entries.iter().zip(&lib.facts) {
                if !crate::mesh::library_matches(e, &lib.filter) {
                    continue;
                }
                any = true;
                if e.family != family {
                    family = e.family;
                    ui.strong(family);
                }
                let thumb = match f {
                    Some(Ok(f)) => f.thumbnail.as_slice(),
                    _ => &[],
                };
                let facts = match f {
                    Some(Ok(f)) => {
                        let [v, ed, fa, c] = f.counts;
                        let density = f
                            .star_density
                            .map(|d| format!("; density {d}"))
                            .unwrap_or_default();
                        format!("{v} V, {ed} E, {fa} F, {c} C; {}{density}", f.cells)
                    }
                    Some(Err(e)) => e.clone(),
                    None => "…".to_owned(),
                };
                ui.horizontal_wrapped(|ui| {
                    draw_thumbnail(ui, thumb);
                    if ui
                        .button(&e.name)
                        .on_hover_text(format!("Open {}", e.name))
                        .clicked()
                    {
                        open = Some(e.name.clone());
                    }
                    if let Some(english) = &e.english {
                        ui.label(english);
                    }
                    if let Some(d) = &e.diagram
                        && d != &e.name
                    {
                        ui.weak(d);
                    }
                    if !e.aliases.is_empty() {
                        ui.weak(e.aliases.join(", "));
                    }
                    ui.weak(facts);
                });
            }
            if !any {
                ui.weak("No forms match: try an English name (\"rectified\", \"trunc\"), a short name or a diagram.");
            }
        });
    *shown = header.body_returned.is_some();
    open
}

/// The side of a thumbnail, in points.
const THUMB: f32 = 40.0;

/// A form's edges, small, in the weak text colour; an empty square until they are made.
fn draw_thumbnail(ui: &mut egui::Ui, segments: &[[f32; 4]]) {
    let (rect, _) = ui.allocate_exact_size(egui::vec2(THUMB, THUMB), egui::Sense::hover());
    let painter = ui.painter_at(rect);
    let c = rect.center();
    let half = 0.5 * THUMB - 2.0;
    let at = |x: f32, y: f32| egui::pos2(c.x + x * half, c.y - y * half);
    let stroke = egui::Stroke::new(0.6, ui.visuals().weak_text_color());
    for [x0, y0, x1, y1] in segments {
        painter.line_segment([at(*x0, *y0), at(*x1, *y1)], stroke);
    }
}
