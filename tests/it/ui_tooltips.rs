//! Every interactive widget the window and its dialogs show explains itself on hover: the test walks the
//! accessibility tree for buttons, check boxes, sliders, value fields, text fields and
//! menus, hovers each one, and looks for a tooltip. Enabled or not: a disabled control
//! says why it is disabled.

use crate::common;

use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{By, NodeT, Queryable};
use hyperarc::app::ViewerApp;

/// The roles a user clicks, drags or types into. Collapsing headers (disclosure
/// triangles) are left out: their title is all they have to say.
const INTERACTIVE: [Role; 10] = [
    Role::Button,
    Role::CheckBox,
    Role::RadioButton,
    Role::ComboBox,
    Role::Slider,
    Role::SpinButton,
    Role::TextInput,
    Role::MultilineTextInput,
    Role::Link,
    Role::ColorWell,
];

type Widget = (Role, String, egui::Pos2);

/// Each interactive node of `nodes` wholly inside `area`: its role, label and centre.
fn widgets<'t>(
    nodes: impl Iterator<Item = egui_kittest::Node<'t>>,
    area: egui::Rect,
) -> Vec<Widget> {
    nodes
        .filter(|n| INTERACTIVE.contains(&n.accesskit_node().role()))
        .filter(|n| area.contains_rect(n.rect()) && n.rect().area() > 4.0)
        .map(|n| {
            let a = n.accesskit_node();
            (a.role(), a.label().unwrap_or_default(), n.rect().center())
        })
        .collect()
}

/// The widgets of `all` that show no tooltip when hovered, hovering from `away` to each.
fn silent(h: &mut Harness<'_, ViewerApp>, all: &[Widget], away: egui::Pos2) -> Vec<String> {
    let mut out = Vec::new();
    for (role, label, at) in all {
        // Away first, so a tooltip left from the last widget cannot count for this one.
        h.hover_at(away);
        h.run();
        assert!(h.query_by_role(Role::Tooltip).is_none(), "no tooltip away");
        h.hover_at(*at);
        let shown = (0..8).any(|_| {
            h.step();
            h.query_by_role(Role::Tooltip).is_some()
        });
        if !shown {
            out.push(format!("{role:?} {label:?} at {at:?}"));
        }
    }
    out
}

fn assert_none_silent(what: &str, all: &[Widget], silent: &[String]) {
    assert!(
        silent.is_empty(),
        "{what}: {} of {} widgets show no tooltip:\n{}",
        silent.len(),
        all.len(),
        silent.join("\n")
    );
}

/// A harness tall enough that the side panel does not scroll, with tooltips at once.
fn tall(test: &str, size: egui::Vec2) -> Option<Harness<'static, ViewerApp>> {
    let mut h = common::ui::harness(test, size.into())?;
    h.ctx.all_styles_mut(|s| s.interaction.tooltip_delay = 0.0);
    h.run();
    Some(h)
}

/// The whole window: toolbar, side panel (every section opened), timeline and status bar.
#[test]
fn every_interactive_widget_of_the_window_has_a_tooltip() {
    let size = egui::vec2(1500.0, 3800.0);
    let Some(mut h) = tall("every_interactive_widget_of_the_window_has_a_tooltip", size) else {
        return;
    };
    // A pad plugged in, so the Devices section (shown only with hardware) is there too.
    h.state_mut().set_pad_source(Box::new(common::ui::QuietPad));
    h.run();
    common::ui::open_all_sections(&mut h);
    for section in [
        "Auto-rotate speeds (°/s)",
        "Cells",
        "Lighting",
        "Gamepad mapping",
    ] {
        h.get_by_role_and_label(Role::DisclosureTriangle, section)
            .click();
        h.run();
    }
    let window = egui::Rect::from_min_size(egui::Pos2::ZERO, size);
    let all = widgets(h.query_all(By::new()), window);
    assert!(
        all.len() > 80,
        "the walk finds the controls ({})",
        all.len()
    );
    let away = egui::pos2(size.x - 3.0, size.y - 3.0);
    let silent = silent(&mut h, &all, away);
    assert_none_silent("the window", &all, &silent);
}

/// Help, the export dialog and the file browser: the widgets inside each window.
#[test]
fn every_interactive_widget_of_the_dialogs_has_a_tooltip() {
    let size = egui::vec2(1500.0, 1000.0);
    let Some(mut h) = tall(
        "every_interactive_widget_of_the_dialogs_has_a_tooltip",
        size,
    ) else {
        return;
    };
    // A file opened first: the browser then opens in its folder, which has entries.
    let asset = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/24-cell.4off");
    common::ui::drop_file(&mut h, &asset);
    // Each dialog, how it opens, and how many controls it has at least (Help is text).
    type Open = dyn Fn(&mut Harness<'_, ViewerApp>);
    let dialogs: [(&str, &Open, usize); 4] = [
        ("Hyperarc controls", &|h| h.key_press(egui::Key::F1), 0),
        (
            "Export animation",
            &|h| h.get_by_label("Export…").click(),
            6,
        ),
        (
            "Open a mesh or scene",
            &|h| h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::O),
            5,
        ),
        (
            "Choose the export folder",
            &|h| {
                h.get_by_label("Export…").click();
                h.run();
                h.get_by_label("Browse…").click();
            },
            3,
        ),
    ];
    for (title, open, at_least) in dialogs {
        open(&mut h);
        h.run();
        let dialog = h.get_by_role_and_label(Role::Window, title);
        let area = dialog.rect();
        // egui's own title-bar buttons (collapse, close) are every window's chrome, as a
        // desktop's title bar is: the only widgets let off.
        let all: Vec<Widget> = widgets(dialog.query_all(By::new()), area)
            .into_iter()
            .filter(|(_, label, _)| !["Hide", "Show", "Close window"].contains(&label.as_str()))
            .collect();
        assert!(all.len() >= at_least, "{title} has its controls: {all:?}");
        let away = egui::pos2(3.0, size.y - 3.0);
        assert!(!area.contains(away), "{title} leaves the corner free");
        let silent = silent(&mut h, &all, away);
        assert_none_silent(title, &all, &silent);
        h.key_press(egui::Key::Escape);
        h.run();
        assert!(
            h.query_by_role_and_label(Role::Window, title).is_none(),
            "Esc closes {title}"
        );
    }
}

/// Tooltips take their key from the one bindings table: the first key of its row, and no
/// brackets for an action no key is bound to.
#[test]
fn tooltips_name_the_key_the_bindings_table_binds() {
    use hyperarc::ui::{Action, TimelineAction, with_shortcut};
    for (action, want) in [
        (Action::Undo, "Undo (Ctrl+Z)"),
        (Action::Redo, "Undo (Ctrl+Shift+Z)"),
        (Action::Help, "Undo (F1)"),
        (Action::Home, "Undo (Home)"),
        (Action::Timeline(TimelineAction::AddKey), "Undo (K)"),
        (Action::Timeline(TimelineAction::Copy), "Undo (Ctrl+C)"),
        (Action::Timeline(TimelineAction::Replace), "Undo"),
    ] {
        assert_eq!(with_shortcut("Undo", &action), want, "{action:?}");
    }
}
