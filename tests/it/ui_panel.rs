//! The side panel at a first start: its sections in the order of use, only Mesh and
//! Rotation open, and Devices only when a device is there.

use crate::common;

use egui_kittest::kittest::{NodeT as _, Queryable};

/// A gamepad that is plugged in and does nothing.
#[derive(Debug)]
struct OnePad;

impl hyperarc::control::PadSource for OnePad {
    fn poll(&mut self) -> Vec<(usize, hyperarc::control::PadEvent)> {
        Vec::new()
    }
    fn pads(&self) -> Vec<String> {
        vec!["Quiet Pad".to_owned()]
    }
}

const ORDER: [&str; 10] = [
    "Mesh",
    "Rotation",
    "Projection 4D to 3D",
    "Style",
    "Slice",
    "Readout",
    "Bookmarks",
    "Camera",
    "Display",
    "Scene file",
];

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
    for (i, title) in ORDER.iter().enumerate() {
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
    h.state_mut().set_pad_source(Box::new(OnePad));
    h.run();
    let (_, open) = header(&h, "Devices");
    assert!(open, "a pad plugged in: its section shows, open");
    h.get_by_label_contains("gamepads: Quiet Pad");
}
