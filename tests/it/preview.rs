//! The preview governor, driven by made-up frame times: when it steps the render scale
//! down, when it undoes a step that did not help, and that a still view is always drawn
//! in full.

use hyperarc::scene::preview::{FRAME_BUDGET_S, PreviewGovernor, Quality};

const SLOW: f64 = 0.080;

/// Frames at a time that does not depend on the scale (the panels take it all).
fn run_flat(g: &mut PreviewGovernor, frames: usize, dt: f64) -> Vec<Quality> {
    (0..frames).map(|_| g.next(true, dt, true)).collect()
}

#[test]
fn a_still_or_disabled_view_is_drawn_in_full() {
    let mut g = PreviewGovernor::default();
    for _ in 0..50 {
        assert_eq!(g.next(false, SLOW, true), Quality::FULL, "still");
        assert_eq!(g.next(true, SLOW, false), Quality::FULL, "switched off");
    }
    assert_eq!(g.step(), 0);
}

#[test]
fn a_fast_motion_stays_in_full() {
    let mut g = PreviewGovernor::default();
    let q = run_flat(&mut g, 100, FRAME_BUDGET_S * 0.9);
    assert!(q.iter().all(|q| *q == Quality::FULL));
}

#[test]
fn a_step_that_does_not_help_is_undone_and_tried_again_only_much_later() {
    let mut g = PreviewGovernor::default();
    let q = run_flat(&mut g, 6, SLOW);
    // Six frames settle the first judgement, which steps down on the sixth.
    assert_eq!(q[..5], [Quality::FULL; 5]);
    assert_eq!(q[5].scale, 0.75);
    // The first frame at 0.75 is not judged (it pays one-off costs), then six frames on
    // trial, as slow as before: back to full scale for good.
    let q = run_flat(&mut g, 7, SLOW);
    assert_eq!(
        q[..6].iter().map(|q| q.scale).collect::<Vec<_>>(),
        [0.75; 6]
    );
    assert_eq!(q[6], Quality::FULL);
    let q = run_flat(&mut g, 60, SLOW);
    assert!(q.iter().all(|q| *q == Quality::FULL), "{q:?}");
    // Frame times are noisy: after 90 more judged frames the step is tried again.
    let q = run_flat(&mut g, 40, SLOW);
    assert!(q.iter().any(|q| q.scale == 0.75), "retried: {q:?}");
    // That retry fails too (as slow as ever) and is undone within 7 frames of it...
    let q = run_flat(&mut g, 7, SLOW);
    assert_eq!(q.last(), Some(&Quality::FULL), "{q:?}");
    // ...and the next retry waits twice as long: none in the next 170 frames, one by 200.
    let q = run_flat(&mut g, 170, SLOW);
    assert!(q.iter().all(|q| *q == Quality::FULL), "{q:?}");
    let q = run_flat(&mut g, 30, SLOW);
    assert!(q.iter().any(|q| q.scale == 0.75), "retried again: {q:?}");
}

/// A governor after one useless try of 0.75 and one failed retry (as in
/// `a_step_that_does_not_help_is_undone_and_tried_again_only_much_later`), all one motion
/// at a time the scale does not change.
fn after_a_failed_retry() -> PreviewGovernor {
    let mut g = PreviewGovernor::default();
    for frames in [13, 100, 7] {
        run_flat(&mut g, frames, SLOW);
    }
    g
}

#[test]
fn a_still_view_ends_the_backoff() {
    // One useless try and one failed retry: the next retry would wait 180 frames...
    let mut g = after_a_failed_retry();
    // ...but the view stops (the user changes the style, say) and moves again: the
    // step is tried again after 90 judged frames, not 180.
    assert_eq!(g.next(false, SLOW, true), Quality::FULL);
    // (6 frames to settle, 90 judged, the step's own first frame: about 97.)
    let q = run_flat(&mut g, 130, SLOW);
    assert!(q.iter().any(|q| q.scale == 0.75), "retried: {q:?}");
}

#[test]
fn after_failed_retries_a_scene_that_turns_pixel_bound_still_finds_its_step() {
    // Geometry-bound frames first (the scale does not matter): one useless try, one
    // failed retry, so the wait has doubled. Then the scene turns pixel-bound: once the
    // wait is over, it steps down as far as it needs.
    let mut g = after_a_failed_retry();
    let pixel_bound = |scale: f32| 0.010 + 0.070 * f64::from(scale * scale);
    let mut q = Quality::FULL;
    let mut scales = Vec::new();
    for _ in 0..400 {
        q = g.next(true, pixel_bound(q.scale), true);
        scales.push(q.scale);
    }
    assert_eq!(q.scale, 0.5, "it found the step that fits: {scales:?}");
}

#[test]
fn scales_down_until_the_scene_fits_the_budget() {
    // A frame of 20 ms of panels plus a scene of 60 ms at full scale, by pixel count.
    let cost = |scale: f32| 0.020 + 0.060 * f64::from(scale * scale);
    let mut g = PreviewGovernor::default();
    let mut q = Quality::FULL;
    for _ in 0..200 {
        q = g.next(true, cost(q.scale), true);
    }
    // 0.75 costs 54 ms, 0.5 costs 35 ms: under the 41.7 ms budget.
    assert_eq!(q.scale, 0.5, "{q:?}");
    assert!(cost(0.5) < FRAME_BUDGET_S && cost(0.75) > FRAME_BUDGET_S);
    // The next motion starts where this one ended.
    assert_eq!(g.next(false, 0.0, true), Quality::FULL);
    assert_eq!(g.next(true, f64::INFINITY, true).scale, 0.5);
    g.reset();
    assert_eq!(g.next(true, f64::INFINITY, true), Quality::FULL);
}

#[test]
fn idle_gaps_are_not_slow_frames() {
    let mut g = PreviewGovernor::default();
    for _ in 0..30 {
        assert_eq!(g.next(true, 2.0, true), Quality::FULL, "a 2 s gap is idle");
    }
    let q = (0..6).map(|_| g.next(true, SLOW, true)).last();
    assert_eq!(q, Some(Quality { scale: 0.75 }));
}

#[test]
fn the_status_bar_names_what_the_preview_drops() {
    assert_eq!(Quality::FULL.describe(), "");
    let q = Quality { scale: 0.5 };
    assert_eq!(q.describe(), "preview (50 % scale)");
    assert!(q.is_preview() && !Quality::FULL.is_preview());
}

#[test]
fn a_frame_far_over_budget_steps_down_at_once_but_a_trial_still_settles() {
    let way_over = FRAME_BUDGET_S * 3.0;
    let mut g = PreviewGovernor::default();
    // The first slow frame is judged at once: the very next one is a preview.
    let q = run_flat(&mut g, 1, way_over);
    assert_eq!(q[0].scale, 0.75);
    // On trial, the step settles (its first frame unjudged, then six) however slow.
    let q = run_flat(&mut g, 6, way_over);
    assert!(q.iter().all(|q| q.scale == 0.75), "{q:?}");
    // No gain: undone, and a slow frame does not step again onto the step found useless.
    let q = run_flat(&mut g, 20, way_over);
    assert!(q.iter().all(|q| *q == Quality::FULL), "{q:?}");
}

#[test]
fn twice_the_budget_or_less_waits_for_the_settled_time() {
    let mut g = PreviewGovernor::default();
    let q = run_flat(&mut g, 5, FRAME_BUDGET_S * 1.9);
    assert!(q.iter().all(|q| *q == Quality::FULL), "{q:?}");
}

#[test]
fn the_first_frame_at_a_new_step_is_not_judged() {
    let mut g = PreviewGovernor::default();
    assert_eq!(run_flat(&mut g, 1, FRAME_BUDGET_S * 3.0)[0].scale, 0.75);
    // The new form's first frame compiles shaders and makes a target: a 0.45 s hitch.
    // Were it judged, the step would look useless and be undone.
    assert_eq!(g.next(true, 0.45, true).scale, 0.75);
    let q = run_flat(&mut g, 12, FRAME_BUDGET_S * 0.8);
    assert!(q.iter().all(|q| q.scale == 0.75), "kept: {q:?}");
}

#[test]
fn a_step_is_judged_against_the_slow_frame_not_an_earlier_quick_one() {
    // A window's first frames: one of 2 ms (nothing to draw yet), then the big mesh's
    // 300 ms. The step down to 0.75 halves the frame: it must be kept, though the
    // smoothed time of the two first frames was far below 300 ms.
    let mut g = PreviewGovernor::default();
    assert_eq!(g.next(true, 0.002, true), Quality::FULL);
    assert_eq!(g.next(true, 0.300, true).scale, 0.75);
    let q: Vec<Quality> = (0..12).map(|_| g.next(true, 0.130, true)).collect();
    assert!(q.iter().all(|q| q.scale < 1.0), "{q:?}");
}
