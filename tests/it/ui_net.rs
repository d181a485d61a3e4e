//! The Net section in the window: Unfold opens every hinge over time (the fold reaches 1
//! and the view draws the net's 64 vertices), the status bar says what the search found,
//! Fold closes it again, "Unfold from here" on a picked cell roots the net there (an
//! unfolded net folds up first, then unfolds from the new root), and a
//! mesh without cells says it has no net.

use crate::common;

use egui_kittest::kittest::Queryable;

fn fold(h: &egui_kittest::Harness<'_, hyperarc::app::ViewerApp>) -> f32 {
    h.state().state().view.net.fold
}

/// Steps frames (kittest's clock advances each step) until `done` or 600 frames.
fn step_until(
    h: &mut egui_kittest::Harness<'_, hyperarc::app::ViewerApp>,
    done: impl Fn(&egui_kittest::Harness<'_, hyperarc::app::ViewerApp>) -> bool,
) {
    for _ in 0..600 {
        if done(h) {
            return;
        }
        h.step();
    }
    panic!("not done after 600 frames: fold {}", fold(h));
}

/// The net shown, flat, and the frames run until it settles.
fn show_unfolded(h: &mut egui_kittest::Harness<'_, hyperarc::app::ViewerApp>) {
    let net = &mut h.state_mut().state_mut().view.net;
    net.shown = true;
    net.fold = 1.0;
    h.run();
}

#[test]
fn unfold_and_fold_move_the_net_over_time() {
    let Some(mut h) =
        common::ui::harness("unfold_and_fold_move_the_net_over_time", [1280.0, 800.0])
    else {
        return;
    };
    common::ui::open_section(&mut h, "Net");
    h.get_by_label("Unfold").click_accesskit();
    h.step();
    h.step();
    let early = fold(&h);
    assert!(early > 0.0 && early < 0.5, "it moves, not jumps: {early}");
    assert!(h.state().state().view.net.shown);
    assert!(
        h.state()
            .status()
            .contains("Net of tesseract, from cell 0: no cells overlap"),
        "{}",
        h.state().status()
    );
    step_until(&mut h, |h| fold(h) == 1.0);
    assert_eq!(
        h.state().mesh().vertices().len(),
        64,
        "8 cubes of 8 corners each"
    );
    h.get_by_label("Fold").click_accesskit();
    step_until(&mut h, |h| fold(h) == 0.0);
    assert!(
        h.state().state().view.net.shown,
        "folded, the net is still the net"
    );
    // Turned off, it says so: the status bar named the net that is gone.
    h.state_mut().state_mut().view.net.shown = false;
    h.run();
    assert_eq!(
        h.state().status(),
        "The net is off: tesseract is shown whole."
    );
}

#[test]
fn a_mesh_without_cells_has_no_net() {
    let Some(mut h) = common::ui::harness("a_mesh_without_cells_has_no_net", [1280.0, 800.0])
    else {
        return;
    };
    h.state_mut().state_mut().view.net.shown = true;
    h.state_mut().open_target("clifford-torus:8,8");
    h.run();
    assert!(!h.state().state().view.net.shown, "turned off");
    let said = h.state().status_message();
    assert_eq!(said.level, hyperarc::state::Level::Warning, "{said:?}");
    assert!(said.text.ends_with("Show the net is off."), "{said:?}");
    common::ui::open_section(&mut h, "Net");
    h.get_by_label("This mesh has no cells, so it has no net.");
}

#[test]
fn another_root_and_another_tree_rebuild_the_net_and_say_so() {
    let Some(mut h) = common::ui::harness(
        "another_root_and_another_tree_rebuild_the_net_and_say_so",
        [1280.0, 800.0],
    ) else {
        return;
    };
    h.state_mut().open_target("24-cell");
    h.run();
    {
        let net = &mut h.state_mut().state_mut().view.net;
        net.shown = true;
        net.root = Some(5);
        net.fold = 1.0;
    }
    h.run();
    assert!(
        h.state().status().contains("from cell 5"),
        "{}",
        h.state().status()
    );
    common::ui::open_section(&mut h, "Net");
    h.get_by_label("Another tree").click_accesskit();
    h.run();
    assert_eq!(h.state().state().view.net.seed, 1);
    assert!(
        h.state().status().contains("random tree 1"),
        "{}",
        h.state().status()
    );
    assert_eq!(h.state().mesh().cells().len(), 24);
}

#[test]
fn unfold_from_here_roots_the_net_at_the_picked_cell_and_unfolds_it() {
    let Some(mut h) = common::ui::harness("unfold_from_here_roots_the_net", [1200.0, 800.0]) else {
        return;
    };
    // A click in the view (right of the side panel) picks a cell and opens its card.
    common::ui::click_at(&mut h, egui::pos2(792.0, 419.0));
    let said = h.state().status().to_owned();
    let cell: u32 = said
        .strip_prefix("cell ")
        .and_then(|r| r.split(',').next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("a cell picked: {said}"));
    h.get_by_label("Unfold from here").click();
    h.run();
    assert_eq!(h.state().state().view.net.root, Some(cell));
    step_until(&mut h, |h| fold(h) == 1.0);
    assert!(
        h.state().status().contains(&format!("from cell {cell}")),
        "{}",
        h.state().status()
    );
    // Another cell of the flat net: the net folds up about the old root, and only then
    // unfolds from the new one, so the cells are seen to regroup rather than jump.
    let other = [
        (-90.0, 0.0),
        (90.0, 0.0),
        (0.0, -90.0),
        (0.0, 90.0),
        (-150.0, 0.0),
    ]
    .into_iter()
    .find_map(|(dx, dy)| {
        common::ui::click_at(&mut h, egui::pos2(792.0 + dx, 419.0 + dy));
        let said = h.state().status().to_owned();
        said.strip_prefix("cell ")
            .and_then(|r| r.split(',').next())
            .and_then(|n| n.parse::<u32>().ok())
            .filter(|&c| c != cell)
    })
    .expect("another cell of the net picked");
    h.get_by_label("Unfold from here").click();
    // Frame by frame: `run` would play the whole motion out.
    h.step();
    h.step();
    assert_eq!(
        h.state().state().view.net.root,
        Some(cell),
        "not yet: fold {}",
        fold(&h)
    );
    step_until(&mut h, |h| fold(h) < 0.6);
    assert_eq!(
        h.state().state().view.net.root,
        Some(cell),
        "still folding up"
    );
    step_until(&mut h, |h| h.state().state().view.net.root == Some(other));
    assert!(fold(&h) < 0.05, "rerooted when folded up: {}", fold(&h));
    step_until(&mut h, |h| fold(h) == 1.0);
    assert!(
        h.state().status().contains(&format!("from cell {other}")),
        "{}",
        h.state().status()
    );
}

/// A mesh opened with the net unfolded shows its own net at once: the last mesh's net
/// stayed on screen until the fold moved, though every label named the new mesh.
#[test]
fn a_mesh_opened_with_the_net_unfolded_shows_its_own_net() {
    let Some(mut h) = common::ui::harness(
        "a_mesh_opened_with_the_net_unfolded_shows_its_own_net",
        [1280.0, 800.0],
    ) else {
        return;
    };
    show_unfolded(&mut h);
    assert_eq!(
        h.state().mesh().vertices().len(),
        64,
        "8 cubes of 8 corners"
    );
    h.state_mut().open_target("24-cell");
    h.run();
    let shown = h.state().mesh();
    assert_eq!(
        (shown.cells().len(), shown.vertices().len()),
        (24, 144),
        "24 octahedra of 6 corners each"
    );
    // And back: the tesseract's own net again, not a kept 24-cell's.
    h.state_mut().open_target("tesseract");
    h.run();
    assert_eq!(h.state().mesh().vertices().len(), 64);
}

/// A cell picked in the unfolded net is described as the polytope's cell: its own centre
/// and its six neighbours, not the net's copy (unfolded away, with none).
#[test]
fn a_cell_picked_in_the_net_is_the_polytopes_cell() {
    let Some(mut h) = common::ui::harness(
        "a_cell_picked_in_the_net_is_the_polytopes_cell",
        [1200.0, 800.0],
    ) else {
        return;
    };
    show_unfolded(&mut h);
    let at = (-20..=20)
        .flat_map(|i| {
            (-12..=12).map(move |j| egui::pos2(780.0 + 10.0 * i as f32, 410.0 + 10.0 * j as f32))
        })
        .find(|&p| {
            h.hover_at(p);
            h.run();
            matches!(
                h.state().hovered(),
                Some(hyperarc::scene::pick::Element::Cell(_))
            )
        })
        .expect("a cell of the net under some point");
    common::ui::click_at(&mut h, at);
    let said = h.state().status().to_owned();
    assert!(said.starts_with("cell "), "{said}");
    assert!(said.contains("6 neighbours; shown in its net"), "{said}");
}

/// A net whose cells overlap offers to highlight them: they turn gold (as marks), said in
/// the status bar, as one undo step.
#[test]
fn the_overlapping_cells_of_a_net_can_be_highlighted() {
    let Some(mut h) = common::ui::harness(
        "the_overlapping_cells_of_a_net_can_be_highlighted",
        [1280.0, 800.0],
    ) else {
        return;
    };
    h.state_mut().open_target("120-cell");
    h.run();
    common::ui::open_section(&mut h, "Net");
    assert!(
        h.query_by_label("Highlight the overlapping cells")
            .is_none()
    );
    {
        let net = &mut h.state_mut().state_mut().view.net;
        net.shown = true;
        net.fold = 1.0;
        // The first tree has no overlaps; a random tree has some (3 pairs).
        net.seed = 1;
    }
    h.run();
    let said = h.state().status().to_owned();
    let pairs: usize = said
        .split("fewest overlaps (")
        .nth(1)
        .and_then(|r| r.split(' ').next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("overlaps said: {said}"));
    h.get_by_label("Highlight the overlapping cells")
        .click_accesskit();
    h.run();
    let mut lit = h.state().state().view.style.marks.highlighted.clone();
    assert!(
        lit.len() >= 2 && lit.len() <= 2 * pairs,
        "{} cells for {pairs} pairs",
        lit.len()
    );
    // The library's net of the same tree names the same cells.
    let options = hyperarc::mesh::net::NetOptions {
        seed: 1,
        ..hyperarc::mesh::net::NetOptions::default()
    };
    let mesh = hyperarc::mesh::builtin("120-cell").expect("mesh");
    let net = hyperarc::mesh::net::Net::new(&mesh, &options).expect("net");
    lit.sort_unstable();
    let expected: Vec<u32> = net.overlapping_cells().iter().map(|&c| c as u32).collect();
    assert_eq!(lit, expected);
    assert_eq!(
        h.state().status(),
        format!(
            "{} overlapping cells highlighted (Ctrl+Z or Style's Clear marks takes it back).",
            lit.len()
        )
    );
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    h.run();
    assert!(h.state().state().view.style.marks.highlighted.is_empty());
}

/// A net unfolded in a turned view lies in a tilted 3-space, which the projection
/// squashes: the Net section says so, and "Lay it flat" glides the root cell's 3-flat to
/// face the 4D eye (the net then lies at one w of the view), as one undo step, said in
/// the status bar.
#[test]
fn lay_it_flat_turns_the_nets_3_space_to_face_the_eye() {
    let Some(mut h) = common::ui::harness(
        "lay_it_flat_turns_the_nets_3_space_to_face_the_eye",
        [1280.0, 800.0],
    ) else {
        return;
    };
    common::ui::open_section(&mut h, "Net");
    // Turned 30° in xw (D, 5° a press: it tilts the net) and 20° in yz (R: a 3D turn,
    // which does not), then unfolded.
    for (key, n) in [(egui::Key::D, 6), (egui::Key::R, 4)] {
        for _ in 0..n {
            h.key_press(key);
            h.step();
        }
    }
    show_unfolded(&mut h);
    // The root, cell 0, is a cube of the tesseract, and the net is drawn with it at one
    // w: its 3-flat's normal is the mesh's w axis.
    let mesh = h.state().mesh().clone();
    let ws: Vec<f32> = mesh.cells()[0]
        .iter()
        .flat_map(|&f| mesh.faces()[f as usize].clone())
        .map(|v| mesh.vertices()[v as usize].w)
        .collect();
    assert!(ws.iter().all(|w| (w - ws[0]).abs() < 1e-5), "{ws:?}");
    let normal = glam::DVec4::W;
    let facing = |h: &egui_kittest::Harness<'_, hyperarc::app::ViewerApp>| {
        let n = h.state().state().orientation().rotate(normal).normalize();
        n.w.abs()
    };
    assert!(facing(&h) < 0.99, "tilted: {}", facing(&h));
    h.get_by_label_contains("Lay it flat shows it as it is");
    let undo_before = h.state().state().orientation();
    h.get_by_label("Lay it flat").click_accesskit();
    h.run();
    assert!(
        (facing(&h) - 1.0).abs() < 1e-9,
        "faces the eye: {}",
        facing(&h)
    );
    assert!(
        h.state()
            .status()
            .starts_with("Laying the net flat: its 3-space turns"),
        "{}",
        h.state().status()
    );
    assert!(
        h.query_by_label_contains("Lay it flat shows it as it is")
            .is_none()
    );
    use egui_kittest::kittest::NodeT as _;
    assert!(h.get_by_label("Lay it flat").accesskit_node().is_disabled());
    // Ctrl+Z turns back.
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    h.run();
    assert!(
        h.state()
            .state()
            .orientation()
            .approx_eq(&undo_before, 1e-9)
    );
}
