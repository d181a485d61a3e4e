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

/// An equation that reads but cannot be built: the section says why beside Show, where
/// "valid" stood (the toast says it too), and a shown equation that works is "valid".
#[test]
fn an_equation_that_fails_to_build_says_why_in_place_of_valid() {
    let Some(mut h) = common::ui::harness(
        "an_equation_that_fails_to_build_says_why_in_place_of_valid",
        [1280.0, 800.0],
    ) else {
        return;
    };
    common::ui::open_section(&mut h, "Equation");
    let typed = "implicit: x^2 + y^2 + z^2 + w^2 + 1 @ 6";
    let area = egui::accesskit::Role::MultilineTextInput;
    h.get_by_role(area).focus();
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    h.get_by_role(area).type_text(typed);
    h.run();
    assert!(h.query_all_by_value(typed).count() >= 1, "typed");
    h.get_by_label("valid");
    h.get_all_by_label("Show")
        .last()
        .expect("a Show button")
        .click_accesskit();
    h.run();
    let said = h.state().status().to_owned();
    assert!(said.contains("does not cross the domain"), "{said}");
    // Neither the Equation section nor the Mesh field (which Show filled) calls it valid:
    // both say why, and Show stays to try again.
    assert!(h.query_by_label("valid").is_none(), "not valid beside Show");
    // Beside both Shows, and in the status bar and the toast.
    assert_eq!(h.query_all_by_label(&said).count(), 4);
    // A working equation shown again is valid once more.
    h.get_by_role(area).focus();
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    h.get_by_role(area).type_text("implicit: glome @ 6");
    h.run();
    h.get_by_label("valid");
    h.get_all_by_label("Show")
        .last()
        .expect("a Show button")
        .click_accesskit();
    h.run();
    assert_eq!(h.query_all_by_label(&said).count(), 0);
}
