//! The Equation section: a preset fills the text area, the grid slider shows, and Show
//! opens the typed object as the mesh field would, with the status bar saying so.

use crate::common;

use egui_kittest::kittest::Queryable;

#[test]
fn a_preset_shown_from_the_equation_section_opens_the_object() {
    let Some(mut h) = common::ui::harness(
        "a_preset_shown_from_the_equation_section_opens_the_object",
        [1280.0, 800.0],
    ) else {
        return;
    };
    common::ui::open_section(&mut h, "Equation");
    assert!(h.get_all_by_value("implicit: glome @ 12").count() >= 1);
    h.get_by_label("preset").click_accesskit();
    h.run();
    h.get_by_label("w = z² (complex graph)").click_accesskit();
    h.run();
    // A preset is shown at once.
    let opened = |h: &mut egui_kittest::Harness<'_, hyperarc::app::ViewerApp>, name: &str| {
        let start = std::time::Instant::now();
        while !(h.state().status().starts_with("Opened") && h.state().status().contains(name)) {
            assert!(start.elapsed().as_secs() < 60, "{}", h.state().status());
            std::thread::sleep(std::time::Duration::from_millis(20));
            h.step();
        }
    };
    opened(&mut h, "complex: z^2 @ 32");
    // A 32 × 32 grid of squares: 33² vertices.
    assert_eq!(h.state().mesh().vertices().len(), 33 * 33);
    assert!(h.get_all_by_value("complex: z^2 @ 32").count() >= 1);
    // Edited (the grid slider) and shown again.
    h.get_by_role_and_label(egui::accesskit::Role::Slider, "grid")
        .set_value_accesskit(16.0);
    h.run();
    assert!(h.get_all_by_value("complex: z^2 @ 16").count() >= 1);
    h.get_by_label("valid");
    // The section's Show is the last one (the mesh field has its own).
    h.get_all_by_label("Show")
        .last()
        .expect("a Show button")
        .click_accesskit();
    h.run();
    opened(&mut h, "complex: z^2 @ 16");
    assert_eq!(h.state().mesh().vertices().len(), 17 * 17);
}
