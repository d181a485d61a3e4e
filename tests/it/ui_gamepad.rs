//! A gamepad in the window, through an injected event source (gilrs cannot be faked):
//! the default mapping's left stick turns xw alone and as one undo step, the view stands
//! still when the stick is let go, A adds a key, B undoes, Start plays, a shoulder held
//! turns xy, a remapped stick drives the plane it is mapped to, and an unplugged pad
//! releases what it held.

use crate::common;

use std::collections::VecDeque;
use std::sync::{Arc, Mutex};

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use hyperarc::app::ViewerApp;
use hyperarc::control::{AxisTarget, PadAxis, PadButton, PadEvent, PadSource};
use hyperarc::math::Rot4;

/// Events the test queues, read by the app as a pad's.
#[derive(Debug, Clone, Default)]
struct Script(Arc<Mutex<VecDeque<(usize, PadEvent)>>>);

impl Script {
    fn push(&self, e: PadEvent) {
        self.0.lock().expect("lock").push_back((7, e));
    }
}

impl PadSource for Script {
    fn poll(&mut self) -> Vec<(usize, PadEvent)> {
        self.0.lock().expect("lock").drain(..).collect()
    }
    fn pads(&self) -> Vec<String> {
        vec!["Scripted Pad".to_owned()]
    }
}

fn harness(test: &str) -> Option<(Harness<'static, ViewerApp>, Script)> {
    let mut h = common::ui::harness(test, [1280.0, 800.0])?;
    let script = Script::default();
    h.state_mut().set_pad_source(Box::new(script.clone()));
    h.step();
    Some((h, script))
}

fn orientation(h: &Harness<'_, ViewerApp>) -> Rot4 {
    h.state().state().orientation()
}

/// The planes a rotation moves: the entries of R − I off the diagonal, largest first.
fn moved(r: &Rot4) -> Vec<(usize, usize)> {
    let m = r.to_mat4();
    let mut out = Vec::new();
    for i in 0..4 {
        for j in i + 1..4 {
            if m.col(j)[i].abs() > 1e-9 || m.col(i)[j].abs() > 1e-9 {
                out.push((i, j));
            }
        }
    }
    out
}

#[test]
fn the_left_stick_turns_xw_as_one_undo_step_and_stops_when_let_go() {
    let Some((mut h, pad)) = harness("the_left_stick_turns_xw") else {
        return;
    };
    h.get_by_label_contains("gamepads: Scripted Pad");
    let depth = h.state().controls().history.depth().0;
    pad.push(PadEvent::Axis(PadAxis::LeftStickX, 1.0));
    for _ in 0..10 {
        h.step();
    }
    let turned = orientation(&h);
    assert_eq!(moved(&turned), [(0, 3)], "only xw moves");
    // +x toward +w: the matrix takes x to a vector with positive w.
    assert!(turned.to_mat4().col(0)[3] > 0.05, "{turned:?}");
    assert_eq!(
        h.state().controls().history.depth().0,
        depth + 1,
        "one undo step"
    );
    // Let go: the next frame stands still, and so do the ones after.
    pad.push(PadEvent::Axis(PadAxis::LeftStickX, 0.0));
    h.step();
    let still = orientation(&h);
    for _ in 0..10 {
        h.step();
    }
    assert_eq!(orientation(&h), still, "still once the stick is let go");
    // Inside the dead zone nothing moves.
    pad.push(PadEvent::Axis(PadAxis::LeftStickY, 0.05));
    for _ in 0..5 {
        h.step();
    }
    assert_eq!(orientation(&h), still, "a stick at rest drifts a little");
    // B undoes the whole push.
    pad.push(PadEvent::Button(PadButton::East, true));
    pad.push(PadEvent::Button(PadButton::East, false));
    h.step();
    assert_eq!(orientation(&h), Rot4::IDENTITY, "B undoes");
}

#[test]
fn a_adds_a_key_start_plays_and_a_shoulder_turns_xy() {
    let Some((mut h, pad)) = harness("a_adds_a_key_start_plays") else {
        return;
    };
    let keys = h.state().state().animation.keyframes.len();
    pad.push(PadEvent::Button(PadButton::South, true));
    h.step();
    // Held down, it adds no more.
    h.step();
    pad.push(PadEvent::Button(PadButton::South, false));
    h.step();
    assert_eq!(
        h.state().state().animation.keyframes.len(),
        keys + 1,
        "A adds one key"
    );
    pad.push(PadEvent::Button(PadButton::RightShoulder, true));
    for _ in 0..5 {
        h.step();
    }
    pad.push(PadEvent::Button(PadButton::RightShoulder, false));
    h.step();
    let r = orientation(&h);
    assert_eq!(moved(&r), [(0, 1)], "the right shoulder turns xy only");
    // Two keys, then Start plays.
    pad.push(PadEvent::Button(PadButton::South, true));
    pad.push(PadEvent::Button(PadButton::South, false));
    h.step();
    assert!(!h.state().timeline().view.playing);
    pad.push(PadEvent::Button(PadButton::Start, true));
    pad.push(PadEvent::Button(PadButton::Start, false));
    h.step();
    assert!(h.state().timeline().view.playing, "Start plays");
    // Turning while playing pauses, as a drag does.
    pad.push(PadEvent::Axis(PadAxis::RightStickX, 1.0));
    h.step();
    h.step();
    assert!(!h.state().timeline().view.playing, "a turn pauses playback");
}

#[test]
fn a_remapped_stick_drives_its_new_plane_and_unplugging_releases_it() {
    let Some((mut h, pad)) = harness("a_remapped_stick_drives_its_new_plane") else {
        return;
    };
    // Left stick x onto −tz, which turns zw.
    h.state_mut().state_mut().controls.device.pad.axes[0] = Some(AxisTarget {
        axis: 2,
        negative: true,
    });
    pad.push(PadEvent::Axis(PadAxis::LeftStickX, 1.0));
    for _ in 0..5 {
        h.step();
    }
    let r = orientation(&h);
    assert_eq!(moved(&r), [(2, 3)], "now it turns zw");
    assert!(r.to_mat4().col(2)[3] < -0.01, "negatively: z toward −w");
    // Unplugged while held: it lets go.
    pad.push(PadEvent::Disconnected);
    h.step();
    let still = orientation(&h);
    for _ in 0..5 {
        h.step();
    }
    assert_eq!(orientation(&h), still, "an unplugged pad pushes nothing");
}
