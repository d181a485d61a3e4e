//! One decision of the look for a mesh, however it is opened: a big polytope opens Solid
//! from the command line, the mesh field, the library, a dropped file and the recent list.

use crate::common;

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use hyperarc::app::ViewerApp;
use hyperarc::scene::StylePreset;

fn harness(test: &str) -> Option<Harness<'static, ViewerApp>> {
    common::ui::harness(test, [1280.0, 800.0])
}

fn opened_solid(h: &Harness<'_, ViewerApp>, how: &str) {
    assert_eq!(
        h.state().mesh().vertices().len(),
        14_400,
        "{how}: x5x3x3x is open ({})",
        h.state().status()
    );
    assert_eq!(
        h.state().state().preset,
        StylePreset::Solid,
        "{how}: a big polytope opens solid"
    );
}

#[test]
fn x5x3x3x_opens_solid_from_the_command_line_and_the_mesh_field() {
    let Some(mut h) = harness("x5x3x3x_opens_solid_from_the_command_line_and_the_mesh_field")
    else {
        return;
    };
    h.state_mut().open_target("x5x3x3x");
    h.run();
    opened_solid(&h, "the command line");

    let Some(mut h) = harness("x5x3x3x_opens_solid_the_mesh_field") else {
        return;
    };
    let field = h.get_by_label("Diagram, product or file");
    field.focus();
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    h.get_by_label("Diagram, product or file")
        .type_text("x5x3x3x");
    h.run();
    h.key_press(egui::Key::Enter);
    h.run();
    opened_solid(&h, "the mesh field");
}

#[test]
fn x5x3x3x_opens_solid_from_a_dropped_file_and_the_recent_list() {
    let Some(mut h) = harness("x5x3x3x_opens_solid_from_a_dropped_file_and_the_recent_list") else {
        return;
    };
    let dir = std::env::temp_dir().join(format!("hyperarc-defaults-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let file = dir.join("omni.4off");
    let mesh = hyperarc::mesh::builtin("x5x3x3x").expect("x5x3x3x");
    std::fs::write(&file, hyperarc::mesh::write_4off(&mesh)).expect("write");
    common::ui::drop_file(&mut h, &file);
    opened_solid(&h, "a dropped file");
    // Back to a small one (the style follows), then the recent list.
    h.state_mut().open_target("tesseract");
    h.run();
    assert_eq!(h.state().state().preset, StylePreset::Translucent);
    h.get_by_label("omni.4off").click_accesskit();
    h.run();
    opened_solid(&h, "the recent list");
    let _ = std::fs::remove_dir_all(&dir);
}
