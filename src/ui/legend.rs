//! The legend of the 4D-depth palette.

use crate::scene::Palette;

/// A horizontal gradient of `palette` labelled by w, far side left.
pub fn palette_legend(ui: &mut egui::Ui, palette: Palette) {
    let width = ui.available_width().clamp(80.0, 260.0);
    let (rect, _) = ui.allocate_exact_size(egui::vec2(width, 14.0), egui::Sense::hover());
    let n = 32;
    for i in 0..n {
        let t0 = i as f32 / n as f32;
        let t1 = (i + 1) as f32 / n as f32;
        let c = palette.at((t0 + t1) / 2.0);
        let color = egui::Color32::from_rgb(
            (c[0] * 255.0) as u8,
            (c[1] * 255.0) as u8,
            (c[2] * 255.0) as u8,
        );
        let r = egui::Rect::from_min_max(
            egui::pos2(rect.left() + t0 * width, rect.top()),
            egui::pos2(rect.left() + t1 * width + 0.5, rect.bottom()),
        );
        ui.painter().rect_filled(r, 0.0, color);
    }
    // The labels' row is exactly the bar's width, so "w = +1" ends where the bar ends.
    let row = egui::vec2(width, ui.text_style_height(&egui::TextStyle::Body));
    ui.allocate_ui_with_layout(
        row,
        egui::Layout::left_to_right(egui::Align::Center),
        |ui| {
            ui.weak("w = −1 (far)");
            ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                ui.weak("w = +1 (near)")
                    .on_hover_text("The side nearest the 4D eye");
            });
        },
    );
}
