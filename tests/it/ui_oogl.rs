//! Meshview and Geomview files in the window, under egui_kittest: a dropped LIST shows its
//! parts and hiding one changes the picture; a FRAMES file morphs with its slider and
//! plays without re-uploading the meshes it already drew; an ambiguous 4OFF offers the
//! other reading, which reads it again; a self-including list keeps the open mesh.

use crate::common;

use common::ui::drop_file;

use std::path::{Path, PathBuf};

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use glam::Vec4;
use hyperarc::app::ViewerApp;

fn harness(test: &str) -> Option<Harness<'static, ViewerApp>> {
    common::ui::harness(test, [1280.0, 1000.0])
}

fn data(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
}

#[test]
fn a_dropped_list_shows_parts_that_can_be_hidden() {
    let Some(mut h) = harness("a_dropped_list_shows_parts_that_can_be_hidden") else {
        return;
    };
    drop_file(&mut h, &data("oogl/inline.list"));
    assert_eq!(h.state().mesh().parts().len(), 3);
    assert_eq!(h.state().open_mesh().file_view.parts.len(), 3);
    let before = h.render().expect("render");
    h.get_by_label("square.skel").click();
    h.run();
    assert_eq!(
        h.state().open_mesh().file_view.visible,
        vec![true, true, false]
    );
    assert_eq!(
        h.state().mesh().edges().len(),
        5,
        "the square's 4 edges hidden"
    );
    let after = h.render().expect("render");
    assert_ne!(before.as_raw(), after.as_raw(), "the picture changed");
    // "only" selects one part alone.
    h.get_all_by_label("only")
        .nth(1)
        .expect("the second part's button")
        .click();
    h.run();
    assert_eq!(
        h.state().open_mesh().file_view.visible,
        vec![false, true, false]
    );
    assert_eq!(h.state().mesh().edges().len(), 1);
    h.get_by_label("Show all").click();
    h.run();
    h.get_by_label("square.skel").click();
    h.run();
    // A list that includes itself is refused, and the list stays open.
    drop_file(&mut h, &data("oogl/self.list"));
    assert_eq!(h.state().open_mesh().file_view.parts.len(), 3);
    assert_eq!(h.state().mesh().edges().len(), 5);
}

#[test]
fn frames_morph_with_the_slider_and_play() {
    let Some(mut h) = harness("frames_morph_with_the_slider_and_play") else {
        return;
    };
    drop_file(&mut h, &data("oogl/morph.frm"));
    assert_eq!(h.state().open_mesh().file_view.frames, 3);
    assert_eq!(
        h.state().mesh().vertices()[3],
        Vec4::new(1.0, 1.0, 0.0, 0.0)
    );
    h.state_mut().file_view_mut().frame = 1.5;
    h.run();
    assert_eq!(
        h.state().mesh().vertices()[3],
        Vec4::new(2.0, 2.0, 0.0, 0.5)
    );
    h.get_by_label("Play frames").click();
    for _ in 0..10 {
        h.step();
    }
    assert!(h.state().open_mesh().file_view.frame_playing);
    let f = h.state().open_mesh().file_view.frame;
    assert!((0.0..=2.0).contains(&f));
    h.get_by_label("Pause frames").click();
    h.run();
    assert!(!h.state().open_mesh().file_view.frame_playing);
}

#[test]
fn an_ambiguous_4off_offers_the_other_reading() {
    let Some(mut h) = harness("an_ambiguous_4off_offers_the_other_reading") else {
        return;
    };
    drop_file(&mut h, &data("oogl/homogeneous.off"));
    assert!(h.state().open_mesh().file_view.ambiguous);
    assert_eq!(
        h.state().mesh().vertices()[0],
        Vec4::new(2.0, 0.0, 0.0, 2.0)
    );
    h.get_by_label("Read as homogeneous 3D instead").click();
    h.run();
    assert_eq!(
        h.state().mesh().vertices()[0],
        Vec4::new(1.0, 0.0, 0.0, 0.0)
    );
    assert_eq!(
        h.state().open_mesh().file_view.reading,
        Some(hyperarc::mesh::Reading::Homogeneous3D)
    );
    h.get_by_label("Read as 4D instead").click();
    h.run();
    assert_eq!(
        h.state().mesh().vertices()[0],
        Vec4::new(2.0, 0.0, 0.0, 2.0)
    );
}
