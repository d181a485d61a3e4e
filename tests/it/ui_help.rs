//! Help: generated from the one bindings table, it names every key the window answers to,
//! scrolls in a small window, and the README's table of inputs is the same table.

use crate::common;

use egui_kittest::kittest::Queryable;
use hyperarc::app::help_rows;

/// The README's table of inputs, as (input, does) rows.
fn readme_rows() -> Vec<(String, String)> {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md"))
        .expect("README.md");
    let start = text
        .find("| input | does |")
        .expect("the README's table of inputs");
    text[start..]
        .lines()
        .skip(2)
        .take_while(|l| l.starts_with('|'))
        .map(|l| {
            let cells: Vec<&str> = l.trim_matches('|').split(" | ").collect();
            (
                cells[0].trim().replace("\\|", "|"),
                cells.get(1).map_or("", |c| c.trim()).to_owned(),
            )
        })
        .collect()
}

#[test]
fn the_readmes_table_of_inputs_is_the_help_table() {
    let help = help_rows();
    let table: String = help
        .iter()
        .map(|(k, v)| format!("| {} | {v} |\n", k.replace('|', "\\|")))
        .collect();
    assert_eq!(
        readme_rows(),
        help,
        "the README's table should read, row for row:\n{table}"
    );
}

#[test]
fn help_names_every_key_and_scrolls_in_a_small_window() {
    let Some(mut h) = common::ui::harness(
        "help_names_every_key_and_scrolls_in_a_small_window",
        [800.0, 600.0],
    ) else {
        return;
    };
    h.key_press(egui::Key::F1);
    h.run();
    for key in [
        "Ctrl+Q", "F3", "F11", "F12", "Ctrl+O", "Ctrl+S", "Esc", "Tab",
    ] {
        assert!(
            h.query_all_by_label(key).next().is_some(),
            "help lists {key}"
        );
    }
    for (key, _) in help_rows() {
        assert!(
            h.query_all_by_label(&key).next().is_some(),
            "help shows its row {key}"
        );
    }
    // The window starts inside the 600-point-high window (it scrolls rather than grows).
    let title = h.get_by_label("Hyperarc controls").rect();
    assert!(title.min.y >= 0.0 && title.max.y < 600.0, "{title:?}");
}
