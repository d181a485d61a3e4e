//! The live readout of the rotation: (p, q), the matrix, the invariant-plane angles, the
//! kind.

use crate::math::Rot4;

/// Shows `rot`.
pub fn rotation_readout(ui: &mut egui::Ui, rot: &Rot4) {
    let d = rot.decompose();
    let q4 = |q: glam::DQuat| format!("({:+.4}, {:+.4}, {:+.4}, {:+.4})", q.w, q.x, q.y, q.z);
    egui::Grid::new("pq readout").num_columns(2).show(ui, |ui| {
        ui.label("p (w, x, y, z)");
        ui.monospace(q4(rot.p()));
        ui.end_row();
        ui.label("q (w, x, y, z)");
        ui.monospace(q4(rot.q()));
        ui.end_row();
        ui.label("kind");
        ui.monospace(d.kind.name());
        ui.end_row();
        ui.label("angles");
        ui.monospace(format!(
            "α = {:.2}°, β = {:.2}°",
            d.angles[0].to_degrees(),
            d.angles[1].to_degrees()
        ));
        ui.end_row();
    });
    ui.label("matrix, v' = M v, (x, y, z, w):");
    let m = rot.to_mat4();
    egui::Grid::new("matrix readout").show(ui, |ui| {
        for row in 0..4 {
            for col in 0..4 {
                ui.monospace(format!("{:+.3}", m.col(col)[row]));
            }
            ui.end_row();
        }
    });
}
