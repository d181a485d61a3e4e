//! The side panel at a first start: its sections in the order of use, only Mesh and
//! Rotation open, and Devices only when a device is there.

use crate::common;

use egui_kittest::kittest::{NodeT as _, Queryable};

#[test]
fn the_panel_opens_on_mesh_and_rotation_in_the_order_of_use() {
    let Some(mut h) = common::ui::harness(
        "the_panel_opens_on_mesh_and_rotation_in_the_order_of_use",
        [1280.0, 800.0],
    ) else {
        return;
    };
    let header = |h: &egui_kittest::Harness<'_, hyperarc::app::ViewerApp>, title: &str| {
        let n = h
            .get_all_by_label(title)
            .find(|n| n.accesskit_node().data().is_expanded().is_some())
            .unwrap_or_else(|| panic!("a section {title}"));
        (
            n.rect().min.y,
            n.accesskit_node().data().is_expanded() == Some(true),
        )
    };
    let mut last = f32::NEG_INFINITY;
    // Closed, every header is on screen: their order is their height.
    for (i, title) in common::ui::SECTIONS.iter().enumerate() {
        let (y, open) = header(&h, title);
        assert_eq!(
            open,
            i < 2,
            "{title} starts {}",
            if i < 2 { "open" } else { "closed" }
        );
        assert!(y > last, "{title} comes after the one before");
        last = y;
    }
    assert!(
        h.query_by_label("Devices").is_none(),
        "no device, no Devices section"
    );
    h.state_mut().set_pad_source(Box::new(common::ui::QuietPad));
    h.run();
    let (_, open) = header(&h, "Devices");
    assert!(open, "a pad plugged in: its section shows, open");
    h.get_by_label_contains("gamepads: Quiet Pad");
}

#[test]
fn a_first_start_shows_how_to_turn_in_4d_until_dismissed() {
    let Some(mut h) = common::ui::harness(
        "a_first_start_shows_how_to_turn_in_4d_until_dismissed",
        [1280.0, 800.0],
    ) else {
        return;
    };
    let text = h.get_by_label_contains("Shift-drag: turn in 4D (w)").rect();
    let hint = text.union(h.get_by_label("Got it").rect()).expand(8.0);
    // Nothing of the object lies under the hint: the same place with the hint gone shows
    // only the view's background (at the bottom, it covered the tesseract's lower edges).
    let with_hint = h.render().expect("render");
    h.get_by_label("Got it").click();
    // The pointer away, so its arrow is not counted as the object.
    h.hover_at(egui::pos2(100.0, 700.0));
    h.run();
    let without = h.render().expect("render");
    let _ = with_hint.save(std::env::temp_dir().join("hyperarc-first-start-hint.png"));
    let _ = without.save(std::env::temp_dir().join("hyperarc-first-start-no-hint.png"));
    let background = *without.get_pixel(hint.left() as u32 - 12, hint.top() as u32);
    let drawn = (hint.top() as u32..hint.bottom() as u32)
        .flat_map(|y| (hint.left() as u32..hint.right() as u32).map(move |x| (x, y)))
        .filter(|&(x, y)| {
            let p = without.get_pixel(x, y);
            (0..3).any(|c| p[c].abs_diff(background[c]) > 24)
        })
        .count();
    assert_eq!(drawn, 0, "the object shows under the hint at {hint:?}");
    assert!(
        h.query_by_label_contains("Shift-drag: turn in 4D")
            .is_none()
    );
    assert!(
        h.state().state().display.hint_dismissed,
        "kept with the settings"
    );
    // The card of a picked cell opens at the view's top left: the hint keeps clear of its
    // buttons, as the toasts do.
    let Some(mut h2) = common::ui::harness("the first start hint and a card", [1280.0, 800.0])
    else {
        return;
    };
    common::ui::click_at(&mut h2, egui::pos2(820.0, 330.0));
    let card = [
        "Hide its type",
        "Only its type",
        "Unfold from here",
        "Show all cells",
    ]
    .iter()
    .map(|b| h2.get_by_label(b).rect())
    .reduce(|a, b| a.union(b))
    .expect("the card's buttons");
    let hint = h2
        .get_by_label_contains("Shift-drag: turn in 4D (w)")
        .rect()
        .union(h2.get_by_label("Got it").rect());
    assert!(!hint.intersects(card), "{hint:?} over the card's {card:?}");
}

/// The hint points to F1, and gives way to the help window it covered.
#[test]
fn the_first_start_hint_gives_way_to_the_help() {
    let Some(mut h) = common::ui::harness(
        "the_first_start_hint_gives_way_to_the_help",
        [1280.0, 800.0],
    ) else {
        return;
    };
    let hint = |h: &egui_kittest::Harness<'_, hyperarc::app::ViewerApp>| {
        h.query_by_label_contains("Shift-drag: turn in 4D (w)")
            .is_some()
    };
    assert!(hint(&h));
    h.key_press(egui::Key::F1);
    h.run();
    h.get_by_label("Hyperarc controls");
    assert!(!hint(&h), "the help is not covered");
    // Closed again, the hint is back: it was not dismissed.
    h.key_press(egui::Key::F1);
    h.run();
    assert!(h.query_by_label("Hyperarc controls").is_none());
    assert!(hint(&h) && !h.state().state().display.hint_dismissed);
}

#[test]
fn a_small_window_starts_without_the_empty_timeline_and_says_so() {
    let Some(mut h) = common::ui::harness(
        "a_small_window_starts_without_the_empty_timeline_and_says_so",
        [900.0, 600.0],
    ) else {
        return;
    };
    assert!(
        !h.state().state().display.timeline,
        "the view gets the room"
    );
    // With the side panel open, the view keeps at least 60 % of a 900 × 600 window: the
    // panel is at most about a third of the width, and the toolbar one row.
    h.run();
    let [w, h_px] = h.state().view_px();
    let share = f64::from(w) * f64::from(h_px) / (900.0 * 600.0);
    assert!(
        share >= 0.6,
        "the view is {w} × {h_px} px, {:.0} % of the window",
        share * 100.0
    );
    assert!(h.state().state().display.side_panel, "with the panel shown");
    assert!(
        h.state().status().contains("timeline is hidden"),
        "{}",
        h.state().status()
    );
    let Some(big) = common::ui::harness(
        "a_small_window_starts_without_the_empty_timeline_and_says_so (1280 × 800)",
        [1280.0, 800.0],
    ) else {
        return;
    };
    assert!(
        big.state().state().display.timeline,
        "a big window keeps it"
    );
}

/// Solid cells cannot bend: "Curved edges" is greyed out with its reason while they are
/// on, and one click next to it turns them off and curved edges on.
#[test]
fn curved_edges_under_solid_cells_say_why_and_offer_the_fix() {
    let Some(mut h) = common::ui::harness(
        "curved_edges_under_solid_cells_say_why_and_offer_the_fix",
        [1280.0, 800.0],
    ) else {
        return;
    };
    common::ui::open_section(&mut h, "Style");
    h.state_mut().state_mut().view.style.solid = true;
    h.run();
    let boxed = h.get_by_label("Curved edges in stereographic");
    assert!(
        boxed.accesskit_node().is_disabled(),
        "greyed under solid cells"
    );
    h.get_by_label("Curve instead of solid").click_accesskit();
    h.run();
    let style = &h.state().state().view.style;
    assert!(!style.solid && style.curved, "solid off, curved on");
    assert!(
        !h.get_by_label("Curved edges in stereographic")
            .accesskit_node()
            .is_disabled()
    );
    assert!(h.query_by_label("Curve instead of solid").is_none());
}

/// "Colour by orbit" turns the colourings that would paint over it off, colours the shown
/// mesh (the tesseract's eight cubes apart from their neighbours), and says what it did in
/// the status bar; turning 4D depth back on turns it off again.
#[test]
fn colour_by_orbit_colours_the_mesh_and_says_so() {
    let Some(mut h) = common::ui::harness(
        "colour_by_orbit_colours_the_mesh_and_says_so",
        [1280.0, 800.0],
    ) else {
        return;
    };
    common::ui::open_section(&mut h, "Style");
    assert!(
        h.state().mesh().cell_colors().is_empty(),
        "no colours before"
    );
    h.get_by_label("Colour by orbit").click_accesskit();
    h.run();
    let style = &h.state().state().view.style;
    assert!(
        style.color_by_orbit && !style.color_by_w,
        "orbit on, depth off"
    );
    let cells = h.state().mesh().cell_colors().to_vec();
    assert_eq!(cells.len(), 8, "each cube coloured");
    // Each cube touches all but its opposite: four pairs, four colours at the fewest.
    let mut distinct: Vec<[u32; 4]> = cells.iter().map(|c| c.map(f32::to_bits)).collect();
    distinct.sort_unstable();
    distinct.dedup();
    assert_eq!(distinct.len(), 4, "{cells:?}");
    let status = h.state().status().to_owned();
    assert!(
        status.contains("coloured by orbit: 1 face orbit, 1 edge orbit, 1 vertex orbit")
            && status.contains("no two neighbours alike"),
        "{status}"
    );
    h.get_by_label("Colour by 4D depth (w)").click_accesskit();
    h.run();
    assert!(
        !h.state().state().view.style.color_by_orbit,
        "depth turns orbit off"
    );
    assert!(
        h.state().mesh().cell_colors().is_empty(),
        "the colours go with it"
    );
}

/// The 4D eye's distance shapes only perspective and the blends beside it: orthographic
/// and stereographic grey its slider out, and the named points turn it back on.
#[test]
fn the_eye_distance_is_greyed_out_where_it_changes_nothing() {
    let Some(mut h) = common::ui::harness(
        "the_eye_distance_is_greyed_out_where_it_changes_nothing",
        [1280.0, 800.0],
    ) else {
        return;
    };
    common::ui::open_section(&mut h, "Projection 4D to 3D");
    let greyed = |h: &egui_kittest::Harness<'_, hyperarc::app::ViewerApp>| {
        h.get_by_role_and_label(egui::accesskit::Role::Slider, "4D eye distance")
            .accesskit_node()
            .is_disabled()
    };
    for (name, blend, off) in [
        ("Stereographic", 2.0, true),
        ("Perspective", 1.0, false),
        ("Orthographic", 0.0, true),
    ] {
        h.get_by_label(name).click_accesskit();
        h.run();
        assert_eq!(h.state().state().view.projection.blend, blend, "{name}");
        assert_eq!(greyed(&h), off, "{name}");
    }
    // A blend between perspective and stereographic still uses it.
    h.state_mut().state_mut().view.projection.blend = 1.5;
    h.run();
    assert!(!greyed(&h));
}
