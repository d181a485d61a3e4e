//! The preview governor across motions: what full scale cost before a motion (timed on a
//! still frame) starts the next one at the lowest step, and what that time may not do
//! (stay as this motion's measure, keep a step without a gain beyond the motion, outlive
//! the switch). Call numbers worked out by hand from the rules in `scene::preview`, as in
//! `preview`.

use hyperarc::scene::preview::{FRAME_BUDGET_S, PreviewGovernor, Quality};

use super::preview::{SLOW, changes, run_cost_from, run_flat, scales};

/// The next motion's first quality after a still view whose frame in full took `still`
/// (the refined frame after the governor's motion, timed by the frame after it).
fn first_after_still(g: &PreviewGovernor, still: f64) -> f32 {
    let mut g = g.clone();
    g.still_frame(still);
    assert_eq!(g.next(false, 2.0, true), Quality::FULL);
    g.next(true, 2.0, true).scale
}

#[test]
fn a_motion_that_ended_in_full_well_over_budget_asks_to_time_a_still_frame() {
    // Two frames in full, fewer than a judgement (a window's opening glide), then still.
    // Only when both are over 1.25 budgets (52 ms) is a still frame asked, and once.
    // Their own times are not trusted: the next motion starts in full without one.
    for (times, asked) in [
        ([SLOW, SLOW], true),
        ([SLOW, FRAME_BUDGET_S * 1.2], false),
        ([FRAME_BUDGET_S * 0.9; 2], false),
    ] {
        let mut g = PreviewGovernor::default();
        for t in times {
            assert_eq!(g.next(true, t, true), Quality::FULL);
        }
        assert_eq!(g.next(false, SLOW, true), Quality::FULL);
        assert_eq!(g.take_still_timing(), asked, "{times:?}");
        assert!(!g.take_still_timing(), "asked twice");
        assert_eq!(g.next(false, 2.0, true), Quality::FULL);
        assert!(!g.take_still_timing(), "asked again");
        assert_eq!(first_after_still(&g, SLOW), 0.5, "timed in the still frame");
        assert_eq!(g.next(true, 2.0, true), Quality::FULL, "untimed");
    }
}

#[test]
fn the_still_frame_after_a_preview_tells_the_next_motion_what_full_scale_costs() {
    // A motion ended during its trial of half scale (call 3): the next starts where the
    // trial came from, in full, and nothing of this motion says what full scale costs.
    let mut g = PreviewGovernor::default();
    assert_eq!(changes(&scales(&run_flat(&mut g, 4, SLOW))), [(3, 0.5)]);
    assert_eq!(g.next(false, SLOW, true), Quality::FULL);
    assert_eq!(first_after_still(&g, SLOW), 0.5, "over budget");
    assert_eq!(first_after_still(&g, FRAME_BUDGET_S * 0.9), 1.0, "within");
    assert_eq!(
        first_after_still(&g, FRAME_BUDGET_S * 1.2),
        1.0,
        "less than a quarter over"
    );
    assert_eq!(first_after_still(&g, f64::NAN), 1.0, "drew nothing");
    assert_eq!(first_after_still(&g, 2.0), 1.0, "idle");
}

/// A governor whose next motion starts with a trial of half scale against 80 ms in full.
fn after_a_slow_still_frame() -> PreviewGovernor {
    let mut g = PreviewGovernor::default();
    assert_eq!(g.next(false, SLOW, true), Quality::FULL);
    g.still_frame(SLOW);
    g
}

/// The scales of a motion started on `g` (its first frame's time a still gap), then
/// `frames` more frames of `dt` each at any scale.
fn flat_motion(g: &mut PreviewGovernor, frames: usize, dt: f64) -> Vec<f32> {
    let mut q = vec![g.next(true, 2.0, true).scale];
    q.extend(scales(&run_flat(g, frames, dt)));
    q
}

#[test]
fn half_scale_no_faster_than_full_scale_was_before_the_motion_is_kept() {
    // Call 1 starts the trial, call 2 is its first frame (left out), calls 3-5 its
    // three at 78 ms: less than 5 % under the 80 ms before, no gain. A motion's own load
    // can make every step that slow; going back to full would be the stall the trial
    // avoids, so half scale stays, and is not stepped up from (78 ms).
    let mut g = after_a_slow_still_frame();
    let q = flat_motion(&mut g, 300, 0.078);
    assert_eq!(changes(&q), [(1, 0.5)]);
}

#[test]
fn a_stale_full_scale_time_from_before_the_motion_does_not_keep_full_scale_away() {
    // 80 ms in full before the motion, but the scene is now cheap (another style, say):
    // 8 ms + 12 ms x scale², 11 ms at half, 14.75 ms at 0.75, 20 ms in full. Call 1
    // starts the trial, calls 3-5 judge half: the fit through 80 and 11 ms puts 0.75 at
    // 24.75 ms, within budget (call 5). Calls 7-9 judge 0.75 at 14.75 ms, under half the
    // budget: full scale (call 9), which the 80 ms from before the motion, had it been
    // kept as this motion's measure, would block for the whole motion.
    let mut g = after_a_slow_still_frame();
    let cost = |s: f32| 0.008 + 0.012 * f64::from(s * s);
    let q = run_cost_from(&mut g, 1.0, 40, cost);
    assert_eq!(changes(&q), [(1, 0.5), (5, 0.75), (9, 1.0)]);
}

#[test]
fn frames_that_drew_nothing_are_not_judged_and_do_not_use_up_a_left_out_frame() {
    // Half scale on trial at call 3. Calls 4 and 5 drew nothing (NaN). Call 6 is the
    // first frame drawn at half: 300 ms of one-off costs, left out. Calls 7-9 at 79 ms
    // then judge it: no gain on 80 ms, back to full at call 9. Had a frame that drew
    // nothing used up the left-out frame, the 300 ms would count and judge at call 8.
    let mut g = PreviewGovernor::default();
    let mut q = scales(&run_flat(&mut g, 3, SLOW));
    q.extend(scales(&run_flat(&mut g, 2, f64::NAN)));
    q.extend(scales(&run_flat(&mut g, 1, 0.300)));
    q.extend(scales(&run_flat(&mut g, 3, 0.079)));
    assert_eq!(changes(&q), [(3, 0.5), (9, 1.0)]);
}

#[test]
fn a_lowest_step_kept_without_a_gain_is_left_when_the_motion_ends() {
    // Half scale kept at 78 ms against 80 before (no gain), then still. The next motion
    // starts where this one began, in full, and tries again only on a new still time.
    let mut g = after_a_slow_still_frame();
    let q = flat_motion(&mut g, 10, 0.078);
    assert_eq!(changes(&q), [(1, 0.5)]);
    assert_eq!(g.next(false, 0.078, true), Quality::FULL);
    assert_eq!(first_after_still(&g, SLOW), 0.5, "timed again");
    assert_eq!(g.next(false, 2.0, true), Quality::FULL);
    assert_eq!(g.next(true, 2.0, true).scale, 1.0, "untimed: in full");
}

#[test]
fn a_press_that_drew_nothing_does_not_put_off_the_first_judgement() {
    // Call 1 is the motion's first, and the still frame before it drew nothing (NaN):
    // it is left out as a still frame's time, and uses up nothing more. Calls 2-4 are
    // judged, over budget: half scale on trial at call 4. (Had the left-out frame waited
    // for a frame that drew, call 2 would be left out too, and the trial come at 5.)
    let mut g = PreviewGovernor::default();
    assert_eq!(g.next(false, 2.0, true), Quality::FULL);
    let mut q = vec![g.next(true, f64::NAN, true).scale];
    q.extend(scales(&run_flat(&mut g, 4, SLOW)));
    assert_eq!(changes(&q), [(4, 0.5)]);
}

#[test]
fn switching_the_preview_off_forgets_the_time_from_before() {
    let mut g = after_a_slow_still_frame();
    assert_eq!(g.next(true, 2.0, false), Quality::FULL, "switched off");
    assert_eq!(g.next(false, 2.0, true), Quality::FULL);
    assert_eq!(g.next(true, 2.0, true).scale, 1.0);
}

#[test]
fn after_a_start_at_half_scale_no_fitted_step_keeps_it_from_climbing() {
    // 80 ms in full before the motion, 20 ms a frame now at any scale. Calls 3-5 judge
    // half scale: the fit through 80 and 20 ms puts 0.75 at 45 ms, over budget, so half
    // stays (call 5). The fitted 45 ms is forgotten with the time from before: call 6's
    // median, 20 ms, under half the budget, steps up to 0.75; calls 8-10 judge it, and
    // call 10 steps up to full.
    let mut g = after_a_slow_still_frame();
    let q = flat_motion(&mut g, 20, 0.020);
    assert_eq!(changes(&q), [(1, 0.5), (6, 0.75), (10, 1.0)]);
}
