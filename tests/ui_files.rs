//! Opening meshes in the app: drag and drop, the file browser, recent files, a bad file
//! that leaves the open mesh, and the mesh field's live validation.

mod common;

use common::ui::drop_file;

use std::path::{Path, PathBuf};

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use hyperarc::app::ViewerApp;

fn harness(test: &str) -> Option<Harness<'static, ViewerApp>> {
    common::ui::harness(test, [1200.0, 900.0])
}

fn asset(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("assets")
        .join(name)
}

#[test]
fn dropping_a_mesh_opens_it_and_a_bad_one_keeps_the_open_mesh() {
    let Some(mut h) = harness("dropping_a_mesh_opens_it_and_a_bad_one_keeps_the_open_mesh") else {
        return;
    };
    drop_file(&mut h, &asset("24-cell.4off"));
    assert_eq!(h.state().mesh().vertices().len(), 24);
    assert_eq!(h.state().mesh().cells().len(), 24);
    assert_eq!(
        h.state().state.recent.first().map(String::as_str),
        Some(asset("24-cell.4off").to_str().expect("utf-8"))
    );

    let bad = std::env::temp_dir().join(format!("hyperarc-bad-drop-{}.4off", std::process::id()));
    std::fs::write(&bad, "4OFF\n1 0 0 0\n0 0 NaN 0\n").expect("write");
    drop_file(&mut h, &bad);
    assert_eq!(h.state().mesh().vertices().len(), 24, "the open mesh stays");
    h.get_by_label_contains("line 3");
}

#[test]
fn the_file_browser_opens_a_sample() {
    let Some(mut h) = harness("the_file_browser_opens_a_sample") else {
        return;
    };
    h.get_by_label("Open file…").click_accesskit();
    h.run();
    h.get_by_label("assets/").click();
    h.run();
    h.get_by_label("duoprism-5-7.4off").click();
    h.run();
    assert_eq!(h.state().mesh().vertices().len(), 35);
    assert_eq!(
        h.state().mesh().cell_type_names().len(),
        0,
        "a file's cells carry no types"
    );
}

#[test]
fn the_mesh_field_validates_as_you_type() {
    let Some(mut h) = harness("the_mesh_field_validates_as_you_type") else {
        return;
    };
    let field = h.get_by_label("Diagram, product or file");
    field.focus();
    field.type_text("x6o3o3o");
    h.run();
    h.get_by_label_contains("use 2, 3, 4 or 5");
    let field = h.get_by_label("Diagram, product or file");
    field.focus();
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    h.get_by_label("Diagram, product or file")
        .type_text("x3o4o3o");
    h.run();
    h.get_by_label("valid");
    h.get_by_label("Show").click_accesskit();
    h.run();
    assert_eq!(h.state().mesh().vertices().len(), 24, "the 24-cell");
}
