//! The preview governor, driven by made-up frame times: when it steps the render scale
//! down, where its fit of the frame time sends it, when it undoes a step that did not
//! help, how soon it settles, and that a still view is always drawn in full. The expected
//! call numbers are worked out by hand from the rules in `scene::preview`: three judged
//! frames a step (their median), the first frame at a new step left out.

use hyperarc::scene::preview::{FRAME_BUDGET_S, PreviewGovernor, Quality};

pub(crate) const SLOW: f64 = 0.080;

/// Frames at a time that does not depend on the scale (the panels take it all).
pub(crate) fn run_flat(g: &mut PreviewGovernor, frames: usize, dt: f64) -> Vec<Quality> {
    (0..frames).map(|_| g.next(true, dt, true)).collect()
}

/// Frames whose time is `cost` of the scale the governor chose for the frame before.
fn run_cost(g: &mut PreviewGovernor, frames: usize, cost: impl Fn(f32) -> f64) -> Vec<f32> {
    run_cost_from(g, 1.0, frames, cost)
}

/// Frames as in [`run_cost`], the frame before drawn at `scale`.
pub(crate) fn run_cost_from(
    g: &mut PreviewGovernor,
    mut scale: f32,
    frames: usize,
    cost: impl Fn(f32) -> f64,
) -> Vec<f32> {
    (0..frames)
        .map(|_| {
            scale = g.next(true, cost(scale), true).scale;
            scale
        })
        .collect()
}

/// Frames as in [`run_cost`], each `1 + slower(frame number)` times its cost.
fn run_noisy(
    g: &mut PreviewGovernor,
    frames: usize,
    cost: impl Fn(f32) -> f64,
    mut slower: impl FnMut(usize) -> f64,
) -> Vec<f32> {
    let mut scale = 1.0;
    (0..frames)
        .map(|i| {
            scale = g.next(true, cost(scale) * (1.0 + slower(i)), true).scale;
            scale
        })
        .collect()
}

/// Where the scale changes: (call number from 1, new scale), starting from full.
pub(crate) fn changes(scales: &[f32]) -> Vec<(usize, f32)> {
    changes_from(1.0, scales)
}

/// Where the scale changes from `start`: (call number from 1, new scale).
pub(crate) fn changes_from(start: f32, scales: &[f32]) -> Vec<(usize, f32)> {
    let mut last = start;
    let mut out = Vec::new();
    for (i, s) in scales.iter().enumerate() {
        if *s != last {
            out.push((i + 1, *s));
            last = *s;
        }
    }
    out
}

pub(crate) fn scales(q: &[Quality]) -> Vec<f32> {
    q.iter().map(|q| q.scale).collect()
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
    let q = scales(&run_flat(&mut g, 300, SLOW));
    // Call 3: three frames judged, over budget: the lowest step on trial. Call 4 is its
    // first frame (not judged), 5-7 its three: as slow as before, so back to full. Its
    // steps are then left alone for 90 judged frames (the first at call 11), so the
    // retry comes at call 100 and fails at call 104; the next wait is twice as long
    // (180 judged frames from call 108): call 287, undone at call 291.
    assert_eq!(
        changes(&q),
        [
            (3, 0.5),
            (7, 1.0),
            (100, 0.5),
            (104, 1.0),
            (287, 0.5),
            (291, 1.0)
        ]
    );
}

/// A governor after one useless try of the lowest step and one failed retry (as in
/// `a_step_that_does_not_help_is_undone_and_tried_again_only_much_later`), all one motion
/// at a time the scale does not change.
fn after_a_failed_retry() -> PreviewGovernor {
    let mut g = PreviewGovernor::default();
    let q = run_flat(&mut g, 104, SLOW);
    assert_eq!(q.last(), Some(&Quality::FULL));
    g
}

#[test]
fn a_still_view_ends_the_backoff() {
    // One useless try and one failed retry: the next retry would wait 180 judged frames...
    let mut g = after_a_failed_retry();
    // ...but the view stops (the user changes the style, say) and moves again: its
    // first frame is a still one's (not judged), 2 to 4 fill the median, and the 90th
    // judged frame, call 93, tries the step again.
    assert_eq!(g.next(false, SLOW, true), Quality::FULL);
    let q = scales(&run_flat(&mut g, 130, SLOW));
    assert_eq!(changes(&q), [(93, 0.5), (97, 1.0)]);
}

#[test]
fn after_failed_retries_a_scene_that_turns_pixel_bound_still_finds_its_step() {
    // Geometry-bound frames first (the scale does not matter): one useless try, one
    // failed retry, so the wait has doubled. Then the scene turns pixel-bound: once the
    // wait is over (call 183 from here: 180 judged frames, the first at call 4), the
    // lowest step takes 27.5 ms against 80: kept. The fit puts 0.75 at 49.4 ms, over
    // the budget, so it stays there.
    let mut g = after_a_failed_retry();
    let pixel_bound = |scale: f32| 0.010 + 0.070 * f64::from(scale * scale);
    let q = run_cost(&mut g, 400, pixel_bound);
    assert_eq!(changes(&q), [(183, 0.5)]);
}

#[test]
fn scales_down_until_the_scene_fits_the_budget_and_settles_at_once() {
    // A frame of 20 ms of panels plus a scene of 60 ms at full scale, by pixel count.
    let cost = |scale: f32| 0.020 + 0.060 * f64::from(scale * scale);
    // 0.75 costs 53.75 ms, 0.5 costs 35 ms: only 0.5 is under the 41.7 ms budget.
    assert!(cost(0.5) < FRAME_BUDGET_S && cost(0.75) > FRAME_BUDGET_S);
    let mut g = PreviewGovernor::default();
    let q = run_cost(&mut g, 200, cost);
    // Straight to 0.5 at call 3 and kept at call 7: one change in 200 frames.
    assert_eq!(changes(&q), [(3, 0.5)]);
    // The next motion starts where this one ended.
    assert_eq!(g.next(false, 0.0, true), Quality::FULL);
    assert_eq!(g.next(true, f64::INFINITY, true).scale, 0.5);
    g.reset();
    assert_eq!(g.next(true, f64::INFINITY, true), Quality::FULL);
}

#[test]
fn the_fit_goes_to_the_largest_scale_within_budget_in_half_a_second() {
    // All of the frame by pixel count: full 70 ms (over 1.5 times the 41.7 ms budget),
    // 0.75 39.4 ms, 0.5 17.5 ms. Full scale judged at call 3, far over: the lowest step
    // on trial, judged at call 7. The line through 70 ms at full area and 17.5 ms at a
    // quarter puts 0.75 at 39.4 ms, within budget: chosen at call 7, and kept. The
    // frames until the choice, three at full scale and four at half, take 0.28 s.
    let cost = |scale: f32| 0.070 * f64::from(scale * scale);
    let mut g = PreviewGovernor::default();
    let q = run_cost(&mut g, 300, cost);
    assert_eq!(changes(&q), [(3, 0.5), (7, 0.75)]);
}

#[test]
fn a_small_overrun_tries_the_step_below_and_keeps_it_when_it_fits() {
    // 10 ms that no scale changes and 50 ms by pixel count: full 60 ms, 0.75 38.1 ms
    // (within the 41.7 ms budget), 0.5 22.5 ms.
    let cost = |scale: f32| 0.010 + 0.050 * f64::from(scale * scale);
    let mut g = PreviewGovernor::default();
    let q = run_cost(&mut g, 300, cost);
    // Full scale judged at call 3: 60 ms is under 1.5 times the budget, so the step just
    // below is tried, 0.75, not the lowest: its frames (the first left out, judged at
    // call 7) gain and fit, and it is kept. Full (60 ms, measured) is not tried again.
    // The frames until the choice, three at full scale and four at 0.75, take 0.33 s,
    // and half scale's blur is never shown.
    assert_eq!(changes(&q), [(3, 0.75)]);
}

#[test]
fn a_scene_that_gets_cheap_in_a_motion_steps_back_up() {
    // Settled at 0.5 (as above), then playback zooms out: a quarter of the cost. The
    // judged time at 0.5 falls to a quarter of its last measure, so the times known of
    // the other steps are scaled by as much, and the step above fits: up to full.
    let dear = |scale: f32| 0.020 + 0.060 * f64::from(scale * scale);
    let cheap = |scale: f32| 0.005 + 0.015 * f64::from(scale * scale);
    let mut g = PreviewGovernor::default();
    assert_eq!(run_cost(&mut g, 50, dear).last(), Some(&0.5));
    let mut scale = 0.5;
    let q: Vec<f32> = (0..50)
        .map(|_| {
            scale = g.next(true, cheap(scale), true).scale;
            scale
        })
        .collect();
    // The median turns cheap at call 2 (the newest of three frames is the middle one
    // once two are cheap): up to 0.75, whose first frame (call 3) is left out and whose
    // three judged frames step up again at call 6. Full scale then fits: it stays.
    assert_eq!(changes_from(0.5, &q), [(2, 0.75), (6, 1.0)]);
}

#[test]
fn a_step_the_fit_puts_over_budget_is_not_stepped_up_to() {
    // All of the frame is pixels: 80 ms full, 45 ms at 0.75, 20 ms at 0.5. At 0.5 the
    // frame is under half the budget, but the fit puts 0.75 at 45 ms: no step up, so
    // no round trip of four frames over budget, ever.
    let cost = |scale: f32| 0.080 * f64::from(scale * scale);
    let mut g = PreviewGovernor::default();
    let q = run_cost(&mut g, 500, cost);
    assert_eq!(changes(&q), [(3, 0.5)]);
}

#[test]
fn idle_gaps_are_not_slow_frames() {
    let mut g = PreviewGovernor::default();
    for _ in 0..30 {
        assert_eq!(g.next(true, 2.0, true), Quality::FULL, "a 2 s gap is idle");
    }
    let q = run_flat(&mut g, 3, SLOW);
    assert_eq!(scales(&q), [1.0, 1.0, 0.5]);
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
    let way_over = FRAME_BUDGET_S * 4.0;
    let mut g = PreviewGovernor::default();
    // The first slow frame is judged at once: the very next one is a preview. On trial,
    // the step settles (its first frame unjudged, then three) however slow. No gain:
    // undone at call 5, and slow frames do not step again onto the step found useless.
    let q = scales(&run_flat(&mut g, 30, way_over));
    assert_eq!(changes(&q), [(1, 0.5), (5, 1.0)]);
}

#[test]
fn three_times_the_budget_or_less_waits_for_the_median() {
    let mut g = PreviewGovernor::default();
    let q = run_flat(&mut g, 2, FRAME_BUDGET_S * 2.9);
    assert!(q.iter().all(|q| *q == Quality::FULL), "{q:?}");
}

#[test]
fn a_scene_near_the_budget_with_noisy_frames_does_not_go_up_and_down() {
    // 34 ms at full scale, 25 at 0.75, 19 at 0.5, each frame up to 30 % slower by a
    // fixed pattern: full scale's median of three is now under the 41.7 ms budget, now
    // over it (the 120-cell on GL did this). In 600 frames the scale may find its step
    // and be tried again after waits that double, but not swing with the noise.
    let base = |scale: f32| 0.014 + 0.020 * f64::from(scale * scale);
    let pattern = [0.0, 0.3, 0.1, 0.25, 0.3, 0.05, 0.2];
    assert!(base(1.0) * 1.3 > FRAME_BUDGET_S && base(1.0) < FRAME_BUDGET_S);
    let mut g = PreviewGovernor::default();
    let q = run_noisy(&mut g, 600, base, |i| pattern[i % pattern.len()]);
    let n = changes(&q).len();
    assert!(n <= 8, "{n} changes: {:?}", changes(&q));
}

#[test]
fn a_lone_slow_frames_gain_is_checked_against_a_median_of_the_step_it_left() {
    // A lone frame way over budget (a window's first draw) starts the trial, then an
    // all-pixel scene: 80 ms full, 45 ms at 0.75, 20 ms at 0.5. The lowest step beats the
    // lone frame (call 4, its first frame left out), which proves nothing: back to full
    // to measure it (call 4). Its median (call 8) and the lowest step's decide: the fit
    // puts 0.75 at 45 ms, over budget, so 0.5 (call 8). No further change.
    let cost = |scale: f32| 0.080 * f64::from(scale * scale);
    let mut g = PreviewGovernor::default();
    assert_eq!(g.next(true, 0.300, true).scale, 0.5);
    let q = run_cost_from(&mut g, 0.5, 500, cost);
    assert_eq!(changes_from(0.5, &q), [(4, 1.0), (8, 0.5)]);
}

#[test]
fn a_step_is_judged_against_the_slow_frame_not_an_earlier_quick_one() {
    // A window's first frames: one of 2 ms (nothing to draw yet), then the big mesh's
    // 300 ms, judged alone. Then 140 ms at full scale and 65 ms at half: the 140 ms
    // frames are way over budget too, but only one lone frame is judged a motion, so
    // the full scale's median decides with the half's (call 8): 0.75 fitted at 96 ms,
    // so half.
    let cost = |scale: f32| 0.040 + 0.100 * f64::from(scale * scale);
    let mut g = PreviewGovernor::default();
    assert_eq!(g.next(true, 0.002, true), Quality::FULL);
    assert_eq!(g.next(true, 0.300, true).scale, 0.5);
    let q = run_cost_from(&mut g, 0.5, 100, cost);
    assert_eq!(changes_from(0.5, &q), [(4, 1.0), (8, 0.5)]);
}

#[test]
fn a_step_only_a_lone_slow_frame_chose_is_undone_when_it_gains_nothing() {
    // A lone 300 ms frame, then 50 ms at any scale: the lowest step beats the lone frame
    // (call 4), full scale is measured again (call 8) and the lowest gains nothing
    // against it. That measure came just after the slow frame, so a proper trial
    // checks (calls 8 to 12): no gain, and full scale from call 12 on, the lowest step
    // left alone for 90 judged frames (the first at call 16).
    let mut g = PreviewGovernor::default();
    assert_eq!(g.next(true, 0.300, true).scale, 0.5);
    let q = scales(&run_flat(&mut g, 100, 0.050));
    assert_eq!(changes_from(0.5, &q), [(4, 1.0), (8, 0.5), (12, 1.0)]);
    // A motion that ends while a trial is still on starts the next one where the trial
    // came from.
    let mut g = PreviewGovernor::default();
    assert_eq!(run_flat(&mut g, 3, SLOW)[2].scale, 0.5);
    assert_eq!(g.next(false, 0.0, true), Quality::FULL);
    assert_eq!(g.next(true, f64::INFINITY, true), Quality::FULL);
}

#[test]
fn the_first_frame_at_a_new_step_is_not_judged() {
    let mut g = PreviewGovernor::default();
    assert_eq!(run_flat(&mut g, 1, FRAME_BUDGET_S * 4.0)[0].scale, 0.5);
    // The new form's first two frames compile shaders and make a target: 0.45 s each.
    // The first is left out, so the median of the next three is a quick frame's; were
    // both judged, the median would be 0.45 s and the step undone as useless, for 90
    // judged frames. The scene is all pixels (80 ms full, 20 ms at half): the lone
    // frame's gain is checked (call 2), and half scale kept (call 6).
    assert_eq!(scales(&run_flat(&mut g, 2, 0.45)), [0.5, 0.5]);
    let cost = |scale: f32| 0.080 * f64::from(scale * scale);
    let q = run_cost_from(&mut g, 0.5, 30, cost);
    assert_eq!(changes_from(0.5, &q), [(2, 1.0), (6, 0.5)]);
}

#[test]
fn the_fit_is_checked_by_measuring_the_step_it_chose() {
    // 68 ms full (over 1.5 times the budget), 50 ms at 0.75, 21.5 ms at 0.5: the lowest
    // step is tried (call 3), and the fit through full and half puts 0.75 at 40.9 ms
    // (call 7), but it measures 50 (call 11), so the step below, half, is tried from
    // there and kept. Known to be over budget now, 0.75 is not stepped up to again.
    let cost = |scale: f32| match scale {
        1.0 => 0.068,
        0.75 => 0.050,
        _ => 0.0215,
    };
    let mut g = PreviewGovernor::default();
    let q = run_cost(&mut g, 3000, cost);
    assert_eq!(changes(&q), [(3, 0.5), (7, 0.75), (11, 0.5)]);
}

#[test]
fn a_small_overrun_whose_step_below_is_still_over_goes_on_down() {
    // 54 ms full, 50 ms at 0.75, 21.5 ms at 0.5: a small overrun, so 0.75 is tried
    // (call 3). It gains on full, so it is kept at its judgement (call 7), but over
    // budget: the next judgement (call 8) tries half, which is kept. Known to be over
    // budget now, 0.75 is not stepped up to again.
    let cost = |scale: f32| match scale {
        1.0 => 0.054,
        0.75 => 0.050,
        _ => 0.0215,
    };
    let mut g = PreviewGovernor::default();
    let q = run_cost(&mut g, 3000, cost);
    assert_eq!(changes(&q), [(3, 0.75), (8, 0.5)]);
}

#[test]
fn a_retry_after_the_scene_changed_trusts_its_own_measures() {
    // Geometry-bound first (one useless try, one failed retry: 80 ms at any scale), then
    // 60 ms full, 38.1 ms at 0.75, 22.5 ms at 0.5. The retry (call 183) is a small
    // overrun, so it tries 0.75, which gains and fits; full's 60 ms, not a time scaled
    // from the old measures, keeps it from stepping up.
    let mut g = after_a_failed_retry();
    let cost = |scale: f32| 0.010 + 0.050 * f64::from(scale * scale);
    let q = run_cost(&mut g, 1000, cost);
    assert_eq!(changes(&q), [(183, 0.75)]);
}

#[test]
fn after_a_new_mesh_the_first_frame_time_is_not_judged() {
    // Settled at 0.5 on one mesh; a new mesh resets the governor mid-motion. The next
    // frame's time is the old mesh's (or the upload's): way over, but not judged.
    let mut g = PreviewGovernor::default();
    run_flat(&mut g, 20, SLOW);
    g.reset();
    assert_eq!(g.next(true, 0.300, true), Quality::FULL);
    assert_eq!(g.next(true, 0.030, true), Quality::FULL);
}

#[test]
fn one_slow_frame_at_a_measured_step_waits_for_the_median() {
    // 30 ms frames, measured in full, then one 200 ms hitch (the X server): no trial.
    let mut g = PreviewGovernor::default();
    let mut q = run_flat(&mut g, 10, 0.030);
    q.extend(run_flat(&mut g, 1, 0.200));
    q.extend(run_flat(&mut g, 50, 0.030));
    assert!(q.iter().all(|q| *q == Quality::FULL), "{:?}", scales(&q));
}

/// A fixed stream of numbers in [0, 1) (a linear congruential generator).
fn noise(seed: u64) -> impl FnMut() -> f64 {
    let mut x = seed;
    move || {
        x = x.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1);
        (x >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[test]
fn frame_time_noise_near_the_budget_does_not_send_the_scale_up_and_down() {
    // 36 ms full, 27 ms at 0.75, 21 ms at 0.5, each frame up to 40 % slower at random:
    // a median of three at full is over the 41.7 ms budget now and then, and one at
    // 0.75 may look quick enough to step up. Over 2000 frames (about a minute) the
    // scale may try a step up after waits that double, not every few frames: with the
    // margin and the block this makes 2 to 11 changes a seed, without them up to 47.
    let base = |scale: f32| 0.016 + 0.020 * f64::from(scale * scale);
    for seed in 1..=20 {
        let mut jitter = noise(seed);
        let mut g = PreviewGovernor::default();
        let q = run_noisy(&mut g, 2000, base, |_| 0.4 * jitter());
        let n = changes(&q).len();
        assert!(n <= 12, "seed {seed}: {n} changes: {:?}", changes(&q));
    }
}

#[test]
fn a_step_up_that_runs_over_budget_within_a_second_blocks_the_next() {
    // 80 ms in full, 16 ms at half: tried (call 3) and fitted to 0.75 at 36 ms (call 7).
    let mut g = PreviewGovernor::default();
    let mut q = scales(&run_flat(&mut g, 3, SLOW));
    q.extend(scales(&run_flat(&mut g, 4, 0.016)));
    assert_eq!(changes(&q), [(3, 0.5), (7, 0.75)]);
    // 0.75 holds at 30 ms for a while (its first judgement is fine), then the scene
    // turns dearer: 50 ms, over budget, half a second after the step up. The second
    // slow frame's median blocks the next step up. 0.75 has held, so half is tried only
    // once the median of nine frames is over budget too, at the fifth slow frame; half
    // is kept (16 ms: its first frame left out, the next three judged).
    let mut q = scales(&run_flat(&mut g, 10, 0.030));
    q.extend(scales(&run_flat(&mut g, 4, 0.050)));
    assert!(q.iter().all(|s| *s == 0.75), "{q:?}");
    q.extend(scales(&run_flat(&mut g, 1, 0.050)));
    assert_eq!(q.last(), Some(&0.5), "{q:?}");
    q.extend(scales(&run_flat(&mut g, 4, 0.016)));
    assert_eq!(q.last(), Some(&0.5), "{q:?}");
    // Then a cheaper stretch: 10 ms at half scales what is known of 0.75 down to
    // 31 ms, within the step-up margin. The failed step up blocks it for 90 judged
    // frames.
    let q = scales(&run_flat(&mut g, 60, 0.010));
    assert!(q.iter().all(|s| *s == 0.5), "{q:?}");
}

#[test]
fn a_held_step_waits_out_a_burst_of_slow_frames_but_not_a_lasting_rise() {
    // 32 ms a frame in full (the 120-cell on lavapipe), held from the first judgement;
    // then bursts of 50-60 ms frames (the X server, another program), never more than
    // four in any nine: two slow frames in three put the median of three over budget,
    // but full scale stays.
    let mut g = PreviewGovernor::default();
    let mut q = scales(&run_flat(&mut g, 20, 0.032));
    for t in [
        0.050, 0.055, 0.032, 0.032, 0.032, 0.060, 0.050, 0.032, 0.032, 0.032,
    ] {
        q.extend(scales(&run_flat(&mut g, 1, t)));
    }
    q.extend(scales(&run_flat(&mut g, 20, 0.032)));
    assert!(q.iter().all(|s| *s == 1.0), "{:?}", changes(&q));
    // A lasting rise to 50 ms: the step below is tried at the fifth slow frame, when
    // five of the last nine are slow.
    let q = scales(&run_flat(&mut g, 5, 0.050));
    assert_eq!(changes(&q), [(5, 0.75)]);
    // Far over budget (100 ms, a zoom into a dear style), a held step is left at the
    // second slow frame, its median of three.
    let mut g = PreviewGovernor::default();
    run_flat(&mut g, 20, 0.032);
    let q = scales(&run_flat(&mut g, 2, 0.100));
    assert_eq!(changes(&q), [(2, 0.5)]);
}

#[test]
fn a_step_below_that_seems_to_gain_nothing_lets_the_lowest_step_decide() {
    // 45 ms in full, a small overrun: 0.75 is tried (call 3), but its first frames come
    // at 44 ms (the machine's noise), no gain. Half is tried before anything is judged
    // useless (call 7): 30 ms, a gain, and the fit through 45 and 30 ms puts 0.75 at
    // 36.25 ms (call 11), where it now takes 36 ms and stays.
    let mut g = PreviewGovernor::default();
    let mut q = scales(&run_flat(&mut g, 3, 0.045));
    q.extend(scales(&run_flat(&mut g, 4, 0.044)));
    q.extend(scales(&run_flat(&mut g, 4, 0.030)));
    q.extend(scales(&run_flat(&mut g, 100, 0.036)));
    assert_eq!(changes(&q), [(3, 0.75), (7, 0.5), (11, 0.75)]);
}
