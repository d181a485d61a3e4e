//! Opening meshes in the app: drag and drop, the file browser, recent files, a bad file
//! that leaves the open mesh, and the mesh field's live validation.

use crate::common;

use common::ui::drop_file;

use std::path::{Path, PathBuf};

use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable};
use hyperarc::app::ViewerApp;

fn harness(test: &str) -> Option<Harness<'static, ViewerApp>> {
    common::ui::harness(test, [1200.0, 900.0])
}

/// Where the browser starts with nothing opened yet: the home folder.
fn browser_start() -> String {
    std::env::var_os("HOME")
        .map(PathBuf::from)
        .filter(|h| h.is_dir())
        .or_else(|| std::env::current_dir().ok())
        .expect("a folder")
        .display()
        .to_string()
}

fn asset(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("assets")
        .join(name)
}

/// Clicks into the open browser's path box (it shows the folder it starts in) and selects
/// its text, for what is typed next to replace it.
fn select_the_path_box(h: &mut Harness<'_, ViewerApp>) {
    let cwd = browser_start();
    let at = h
        .get_all_by_role(egui::accesskit::Role::TextInput)
        .find(|n| n.value().as_deref() == Some(cwd.as_str()))
        .map(|n| n.rect().center())
        .expect("the path box");
    common::ui::click_at(h, at);
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    h.run();
}

#[test]
fn dropping_a_mesh_opens_it_and_a_bad_one_keeps_the_open_mesh() {
    let Some(mut h) = harness("dropping_a_mesh_opens_it_and_a_bad_one_keeps_the_open_mesh") else {
        return;
    };
    drop_file(&mut h, &asset("24-cell.4off"));
    assert_eq!(h.state().mesh().vertices().len(), 24);
    assert_eq!(h.state().mesh().cells().len(), 24);
    use hyperarc::state::Level;
    assert_eq!(h.state().status_message().level, Level::Info);
    assert!(
        h.state().status().starts_with("Opened"),
        "{}",
        h.state().status()
    );
    assert_eq!(
        h.state().state().recent.first(),
        Some(&asset("24-cell.4off"))
    );

    let bad = std::env::temp_dir().join(format!("hyperarc-bad-drop-{}.4off", std::process::id()));
    std::fs::write(&bad, "4OFF\n1 0 0 0\n0 0 NaN 0\n").expect("write");
    drop_file(&mut h, &bad);
    assert_eq!(h.state().mesh().vertices().len(), 24, "the open mesh stays");
    // The refusal is in the status bar, as an error in the theme's error colour, and in
    // a toast by the view, which stays until closed.
    assert_eq!(h.get_all_by_label_contains("line 3").count(), 2);
    assert_eq!(h.state().status_message().level, Level::Error);
    for _ in 0..3 {
        h.step();
    }
    assert_eq!(
        h.get_all_by_label_contains("line 3").count(),
        2,
        "the toast stays"
    );
    h.get_by_label("Close").click();
    h.run();
    assert_eq!(
        h.get_all_by_label_contains("line 3").count(),
        1,
        "closed, the status bar keeps it"
    );
    // The log keeps both messages, newest first.
    h.get_by_label_contains("Messages (").click();
    h.run();
    let log: Vec<String> = h
        .get_all_by_label_contains("pened")
        .filter_map(|n| {
            n.accesskit_node()
                .label()
                .or_else(|| n.accesskit_node().value())
        })
        .collect();
    assert!(log.iter().any(|l| l.starts_with("Opened")), "{log:?}");
    assert!(log.iter().any(|l| l.starts_with("Not opened")), "{log:?}");
    assert!(
        h.state().status().starts_with("Not opened"),
        "{}",
        h.state().status()
    );
}

#[test]
fn the_file_browser_opens_a_sample() {
    let Some(mut h) = harness("the_file_browser_opens_a_sample") else {
        return;
    };
    // The browser opens in the folder of the file opened last.
    drop_file(&mut h, &asset("24-cell.4off"));
    h.get_by_label("Open file…").click_accesskit();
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
    // The field starts with the open mesh's name: replace it.
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    h.get_by_label("Diagram, product or file")
        .type_text("x6o3o3o");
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

#[test]
fn enter_opens_the_typed_mesh_show_waits_for_valid_text_and_the_field_names_what_is_open() {
    let Some(mut h) = harness("enter_opens_the_typed_mesh") else {
        return;
    };
    let field_text =
        |h: &Harness<'_, ViewerApp>| h.get_by_label("Diagram, product or file").value();
    assert_eq!(
        field_text(&h).as_deref(),
        Some("tesseract"),
        "names the open mesh"
    );
    let field = h.get_by_label("Diagram, product or file");
    field.focus();
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    h.get_by_label("Diagram, product or file")
        .type_text("x7o3o3o");
    h.run();
    assert!(
        h.get_by_label("Show").accesskit_node().is_disabled(),
        "invalid text: Show is off"
    );
    h.key_press(egui::Key::Enter);
    h.run();
    assert_eq!(
        h.state().mesh().vertices().len(),
        16,
        "Enter on invalid text opens nothing"
    );
    let field = h.get_by_label("Diagram, product or file");
    field.focus();
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    h.get_by_label("Diagram, product or file")
        .type_text("5-cell");
    h.run();
    assert!(!h.get_by_label("Show").accesskit_node().is_disabled());
    h.key_press(egui::Key::Enter);
    h.run();
    assert_eq!(
        h.state().mesh().vertices().len(),
        5,
        "Enter opens the 5-cell"
    );
    // Opened another way (a dropped file), the field follows.
    let dir = std::env::temp_dir().join(format!("hyperarc-field-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let path = dir.join("cube.4off");
    std::fs::write(
        &path,
        hyperarc::mesh::write_4off(&hyperarc::mesh::tesseract()),
    )
    .expect("file");
    drop_file(&mut h, &path);
    assert_eq!(
        field_text(&h).as_deref(),
        path.to_str(),
        "the field shows the file"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_browser_goes_by_typed_path_filters_and_finds_meshes_without_extensions() {
    let Some(mut h) = harness("the_browser_goes_by_typed_path") else {
        return;
    };
    let dir = std::env::temp_dir().join(format!("hyperarc-browse-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    // A Geomview-style SKEL file with no extension, and a text file that is not a mesh.
    std::fs::write(
        dir.join("triangle"),
        "# a comment first\nSKEL\n3 1\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2 0\n",
    )
    .expect("skel");
    std::fs::write(dir.join("notes"), "hello, not a mesh\n").expect("notes");
    std::fs::write(
        dir.join("tri-copy.skel"),
        "SKEL\n3 1\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2 0\n",
    )
    .expect("skel copy");
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::O);
    h.run();
    // The path box shows the folder the browser is in: type another and press Enter.
    select_the_path_box(&mut h);
    h.event(egui::Event::Text(dir.display().to_string()));
    h.key_press(egui::Key::Enter);
    h.run();
    h.get_by_label("triangle");
    h.get_by_label("tri-copy.skel");
    assert!(
        h.query_by_label("notes").is_none(),
        "not a mesh, not listed"
    );
    h.get_all_by_label("Filter")
        .find(|n| n.accesskit_node().role() == egui::accesskit::Role::TextInput)
        .expect("the filter field")
        .focus();
    h.run();
    h.event(egui::Event::Text("copy".into()));
    h.run();
    assert!(h.query_by_label("triangle").is_none(), "filtered out");
    h.get_by_label("tri-copy.skel").click();
    h.run();
    assert_eq!(h.state().mesh().vertices().len(), 3, "the SKEL opened");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The path box completes on Tab as a shell does: to what every match shares, with a
/// slash after a lone folder, and says so when nothing matches.
#[test]
fn tab_completes_the_path_box() {
    let dir = std::env::temp_dir().join(format!("hyperarc-complete-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("meshes")).expect("dir");
    for f in ["klein1.mesh", "klein2.mesh", "torus.off", ".hidden"] {
        std::fs::write(dir.join(f), "x").expect("file");
    }
    let d = dir.display().to_string();
    let complete = hyperarc::files::complete_path;
    assert_eq!(complete(&format!("{d}/kl")), Some(format!("{d}/klein")));
    assert_eq!(complete(&format!("{d}/me")), Some(format!("{d}/meshes/")));
    assert_eq!(complete(&format!("{d}/t")), Some(format!("{d}/torus.off")));
    assert_eq!(complete(&format!("{d}/zz")), None);
    assert_eq!(complete(&format!("{d}/.h")), Some(format!("{d}/.hidden")));
    assert_eq!(complete(&format!("{d}/nowhere/x")), None);
    assert_eq!(
        hyperarc::files::common_prefix(["réseau", "rése", "résumé"].into_iter()),
        Some("rés".to_owned()),
        "on character boundaries"
    );

    let Some(mut h) = harness("tab_completes_the_path_box") else {
        return;
    };
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::O);
    h.run();
    let cwd = browser_start();
    let field = h
        .get_all_by_role(egui::accesskit::Role::TextInput)
        .find(|n| n.value().as_deref() == Some(cwd.as_str()))
        .expect("the path box");
    field.focus();
    h.run();
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    h.run();
    h.event(egui::Event::Text(format!("{d}/kl")));
    h.run();
    h.key_press(egui::Key::Tab);
    h.run();
    let want = format!("{d}/klein");
    let completed = h
        .get_all_by_role(egui::accesskit::Role::TextInput)
        .find(|n| n.value().as_deref() == Some(want.as_str()))
        .expect("the path box completed");
    assert!(completed.is_focused(), "Tab stays in the box");
    // Typing goes on at the end, and Enter opens the file.
    h.event(egui::Event::Text("2.mesh".into()));
    h.run();
    assert!(
        h.query_all_by_role(egui::accesskit::Role::TextInput)
            .any(|n| n.value() == Some(format!("{d}/klein2.mesh"))),
        "the cursor was at the end"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// The export dialog's Browse… chooses a folder and keeps the file name.
#[test]
fn export_browse_chooses_the_folder_and_keeps_the_name() {
    let Some(mut h) = harness("export_browse_chooses_the_folder") else {
        return;
    };
    let dir = std::env::temp_dir().join(format!("hyperarc-export-to-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("renders")).expect("dir");
    h.state_mut().set_export_dir(Some(dir.clone()));
    h.state_mut().export_settings_mut().path = "spin.gif".into();
    h.get_by_label("Export…").click();
    h.run();
    h.get_by_label("Browse…").click();
    h.run();
    h.get_by_role_and_label(egui::accesskit::Role::Window, "Choose the export folder");
    // It starts where the export goes, and lists folders only.
    h.get_by_label("renders/").click();
    h.run();
    h.get_by_label("Use this folder").click();
    h.run();
    assert_eq!(
        PathBuf::from(&h.state().export_settings().path),
        dir.join("renders").join("spin.gif")
    );
    assert!(
        h.query_by_role_and_label(egui::accesskit::Role::Window, "Choose the export folder")
            .is_none(),
        "the browser closes"
    );
    h.get_by_role_and_label(egui::accesskit::Role::Window, "Export animation");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Opens the library and types `filter` into its Find field.
fn open_library_and_find(
    h: &mut egui_kittest::Harness<'_, hyperarc::app::ViewerApp>,
    filter: &str,
) {
    h.get_by_role_and_label(
        egui::accesskit::Role::DisclosureTriangle,
        "Library of forms",
    )
    .click_accesskit();
    h.run_steps(4);
    let find = h
        .get_all_by_role(egui::accesskit::Role::TextInput)
        .find(|n| n.accesskit_node().label().as_deref() == Some("Find"))
        .expect("the filter");
    find.focus();
    h.run_steps(2);
    h.event(egui::Event::Text(filter.into()));
}

/// The library: open it, the facts arrive a few a frame, the filter narrows it, and a
/// click opens the form.
#[test]
fn the_library_lists_forms_with_their_counts_and_opens_one() {
    let Some(mut h) = harness("the_library_lists_forms") else {
        return;
    };
    open_library_and_find(&mut h, "*b3x");
    h.run_steps(20);
    h.get_by_label_contains("96 V, 288 E, 240 F, 48 C; 24 × x3o3x, 24 × x2x2x");
    assert!(h.query_by_label("x3o3o *b3o").is_none(), "filtered out");
    let _ = h
        .render()
        .map(|img| img.save(std::env::temp_dir().join("hyperarc-ui-library.png")));
    h.get_by_label("x3o3x *b3x").click();
    h.run();
    assert_eq!(
        h.state().mesh().vertices().len(),
        96,
        "the rectified 24-cell opened"
    );
}

/// The star family in the library: found by a Bowers name, with its density, the
/// abstract counts and a thumbnail (looked at in the saved picture).
#[test]
fn the_library_finds_star_polychora_by_bowers_name_with_their_density() {
    let Some(mut h) = harness("the_library_finds_star_polychora") else {
        return;
    };
    open_library_and_find(&mut h, "stellated 120");
    h.run_steps(30);
    h.get_by_label_contains("120 V, 720 E, 720 F, 120 C; 120 × x5/2o5o; density 66");
    h.get_by_label_contains("gashi, {5/2,5,5/2}");
    let _ = h
        .render()
        .map(|img| img.save(std::env::temp_dir().join("hyperarc-ui-library-star.png")));
    h.get_by_label("grand-stellated-120-cell").click();
    h.run();
    assert_eq!(h.state().mesh().edges().len(), 720, "it opened");
}

#[test]
fn a_file_whose_name_is_not_utf8_or_reads_as_a_diagram_opens_as_a_file() {
    use std::os::unix::ffi::OsStrExt as _;
    if common::gpu::gpu_or_skip(
        "a_file_whose_name_is_not_utf8_or_reads_as_a_diagram_opens_as_a_file",
    )
    .is_none()
    {
        return;
    }
    // The name is shown lossily, with U+FFFD, which egui's fonts draw as a box: kittest
    // panics on that unless told it is expected.
    let mut h = Harness::builder()
        .with_size([1200.0, 900.0])
        .with_max_steps(64)
        .allow_missing_glyphs()
        .wgpu()
        .build_eframe(|cc| ViewerApp::new(cc, 1));
    h.run();
    let dir = std::env::temp_dir().join(format!("hyperarc-names-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    // A Latin-1 "é": not UTF-8, so no string holds this path.
    let odd = dir.join(std::ffi::OsStr::from_bytes(b"caf\xe9.4off"));
    std::fs::copy(asset("24-cell.4off"), &odd).expect("copy");
    drop_file(&mut h, &odd);
    assert_eq!(
        h.state().mesh().vertices().len(),
        24,
        "{}",
        h.state().status()
    );
    assert_eq!(
        h.state().state().mesh,
        hyperarc::scene::MeshSource::File(odd.clone())
    );
    assert_eq!(h.state().state().recent.first(), Some(&odd));
    // A file named like a diagram is read as the file (the 24-cell), not built as the
    // diagram's 120-cell.
    let diagram_named = dir.join("x5o3o3o");
    std::fs::copy(asset("24-cell.4off"), &diagram_named).expect("copy");
    drop_file(&mut h, &diagram_named);
    assert_eq!(
        h.state().mesh().vertices().len(),
        24,
        "{}",
        h.state().status()
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// The library finds forms by English word starts, names them beside their Bowers names,
/// and says so when nothing matches.
#[test]
fn the_library_finds_by_english_words_and_says_when_nothing_matches() {
    let Some(mut h) = harness("the_library_finds_by_english_words") else {
        return;
    };
    open_library_and_find(&mut h, "rect 600");
    // The facts and thumbnail arrive over a few frames; the row settles after them.
    h.run_steps(20);
    h.get_by_label("rectified 600-cell");
    h.get_by_label("o5o3x3o").click();
    h.run();
    assert_eq!(
        h.state().mesh().vertices().len(),
        720,
        "the rectified 600-cell: {}",
        h.state().status()
    );
    let find = h
        .get_all_by_role(egui::accesskit::Role::TextInput)
        .find(|n| n.accesskit_node().label().as_deref() == Some("Find"))
        .expect("the filter");
    find.focus();
    h.run_steps(2);
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    h.event(egui::Event::Text("no such form".into()));
    h.run();
    h.get_by_label_contains("No forms match");
}

#[test]
fn keys_typed_in_the_browser_stay_there_and_turn_nothing_behind_it() {
    let Some(mut h) = harness("keys_typed_in_the_browser_stay_there") else {
        return;
    };
    let turned = |h: &Harness<'_, ViewerApp>| {
        h.state().state().orientation() != hyperarc::math::Rot4::IDENTITY
    };
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::O);
    h.run();
    select_the_path_box(&mut h);
    let missing = "/no-such-hyperarc-folder/x.4off";
    h.event(egui::Event::Text(missing.into()));
    h.key_press(egui::Key::Enter);
    h.run();
    h.get_by_label_contains("no such file or folder");
    // The box keeps the keyboard: the next key is text in it, not a turn (E turns xy).
    h.event(egui::Event::Key {
        key: egui::Key::E,
        physical_key: None,
        pressed: true,
        repeat: false,
        modifiers: egui::Modifiers::NONE,
    });
    h.event(egui::Event::Text("e".into()));
    h.run();
    assert!(!turned(&h), "E typed in the path box turned the object");
    let typed = format!("{missing}e");
    assert!(
        h.get_all_by_role(egui::accesskit::Role::TextInput)
            .any(|n| n.value().as_deref() == Some(typed.as_str())),
        "the e went into the path box"
    );
    // Nothing focused, the browser still open: a shortcut acts on nothing behind it.
    h.ctx.memory_mut(|m| m.stop_text_input());
    h.run();
    h.key_press(egui::Key::E);
    h.run();
    assert!(!turned(&h), "E turned the object behind the open browser");
    h.key_press(egui::Key::Escape);
    h.run();
    assert!(
        h.query_by_label("Open a mesh or scene").is_none(),
        "Esc closes it"
    );
    h.key_press(egui::Key::E);
    h.run();
    assert!(turned(&h), "with the browser closed E turns");
}

#[test]
fn a_long_message_ends_in_the_status_bar_not_past_the_window() {
    let Some(mut h) = harness("a_long_message_ends_in_the_status_bar") else {
        return;
    };
    let long = std::env::temp_dir()
        .join("a-folder-whose-name-goes-on-and-on-past-the-edge-of-any-window-a-user-has".repeat(3))
        .join("missing.4off");
    drop_file(&mut h, &long);
    let said = h.state().status().to_owned();
    assert!(said.starts_with("Not opened"), "{said}");
    let width = h.ctx.content_rect().width();
    // The status bar's line: the lowest node that says it (the toast says it too).
    let line = h
        .get_all_by_label_contains("Not opened")
        .max_by(|a, b| a.rect().top().total_cmp(&b.rect().top()))
        .expect("the status bar says it");
    assert!(
        line.rect().right() <= width + 0.5,
        "the message ends at {} in a window {width} wide",
        line.rect().right()
    );
}

#[test]
fn a_long_mesh_name_is_cut_in_the_mesh_box_and_leaves_its_label_alone() {
    let Some(mut h) = harness("a_long_mesh_name_is_cut_in_the_mesh_box") else {
        return;
    };
    let dir = std::env::temp_dir().join(format!("hyperarc-long-name-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let file = dir.join(format!(
        "{}.skel",
        "a-triangle-with-a-very-long-name-".repeat(4)
    ));
    std::fs::write(&file, "SKEL\n3 1\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2 0\n").expect("skel");
    let label = |h: &Harness<'_, ViewerApp>| {
        h.get_all_by_value("mesh")
            .chain(h.get_all_by_label("mesh"))
            .find(|n| n.accesskit_node().role() != egui::accesskit::Role::ComboBox)
            .map(|n| n.rect())
            .expect("the mesh box's label")
    };
    let before = label(&h);
    drop_file(&mut h, &file);
    assert!(
        h.state().status().starts_with("Opened"),
        "{}",
        h.state().status()
    );
    let after = label(&h);
    assert!(
        (after.width() - before.width()).abs() < 1.0
            && (after.height() - before.height()).abs() < 1.0,
        "the label keeps its size: {before:?} then {after:?}"
    );
    let combo = h
        .get_all_by_role(egui::accesskit::Role::ComboBox)
        .map(|n| n.rect())
        .next()
        .expect("the mesh box");
    assert!(
        combo.width() < 200.0 && combo.height() < 40.0,
        "one short line: {combo:?}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_browser_says_a_device_is_no_file_to_open() {
    let Some(mut h) = harness("the_browser_says_a_device_is_no_file_to_open") else {
        return;
    };
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::O);
    h.run();
    select_the_path_box(&mut h);
    h.event(egui::Event::Text("/dev/zero".into()));
    h.key_press(egui::Key::Enter);
    h.run();
    h.get_by_label_contains(
        "/dev/zero is neither a folder nor a regular file (only regular files are read)",
    );
}
