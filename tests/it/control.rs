//! The pure orientation controls: the 4D Arcball's properties, the rolling ball's
//! holonomy, snapping, momentum and undo history.

use crate::common;

use glam::{DMat4, DQuat, DVec2, DVec3, DVec4};
use hyperarc::control::{
    ArcballDrag, ArcballMode, Ball, History, Momentum, RollingMode, ball_point,
    nearest_axis_aligned, rolling_step,
};
use hyperarc::math::{Plane, Rot4, arcball_doubled};
use proptest::prelude::*;

const BALL: Ball = Ball {
    center: DVec2::new(400.0, 300.0),
    radius: 250.0,
};

fn max_abs(m: DMat4) -> f64 {
    (0..4)
        .map(|c| m.col(c).abs().max_element())
        .fold(0.0, f64::max)
}

fn rot() -> impl Strategy<Value = Rot4> {
    let q = prop::array::uniform4(-1.0f64..1.0)
        .prop_filter("nonzero", |a| a.iter().map(|x| x * x).sum::<f64>() > 1e-2);
    (q.clone(), q).prop_map(|(p, q)| {
        Rot4::from_pair(DQuat::from_array(p), DQuat::from_array(q)).expect("nonzero")
    })
}

fn pointer() -> impl Strategy<Value = DVec2> {
    (-100.0f64..900.0, -100.0f64..700.0).prop_map(|(x, y)| DVec2::new(x, y))
}

fn mode() -> impl Strategy<Value = ArcballMode> {
    prop::sample::select(ArcballMode::ALL.to_vec())
}

/// The point on the 4D ball as the issue defines it, computed here independently.
fn sphere4(x: DVec2, depth: bool) -> DVec4 {
    let w = (1.0 - x.length_squared()).max(0.0).sqrt();
    if depth {
        DVec4::new(x.x, 0.0, x.y, w)
    } else {
        DVec4::new(x.x, x.y, 0.0, w)
    }
}

proptest! {
    /// Path independence holds by construction: `ArcballDrag::orientation` takes `&self`,
    /// so a drag keeps no history and the pointer's path cannot reach the result. What is
    /// checked is its consequence: at every point of a path the drag equals a drag made
    /// afresh for that point, and back at the press it is the start, bit for bit.
    #[test]
    fn returning_to_the_press_point_restores_the_start_exactly(
        start in rot(), m in mode(), press in pointer(), path in prop::collection::vec(pointer(), 0..20), c in any::<bool>()
    ) {
        let drag = ArcballDrag::new(start, m, BALL, press);
        for p in &path {
            let fresh = ArcballDrag::new(start, m, BALL, press);
            prop_assert_eq!(drag.orientation(*p, c), fresh.orientation(*p, c));
        }
        prop_assert_eq!(drag.orientation(press, c), start);
        prop_assert_eq!(drag.delta(press, c), Rot4::IDENTITY);
    }

    /// The orientation is the drag's turn applied after the start, (delta(x) ∘ start), for
    /// every current point x, so it depends on the press and x alone.
    #[test]
    fn depends_only_on_press_and_current(start in rot(), m in mode(), press in pointer(), a in pointer(), b in pointer()) {
        let drag = ArcballDrag::new(start, m, BALL, press);
        for x in [a, b] {
            let got = drag.orientation(x, false);
            let want = drag.delta(x, false) * start;
            prop_assert!(got.approx_eq(&want, 1e-12), "{got:?} vs {want:?}");
        }
        // Two drags from the same press agree wherever the pointer is.
        let other = ArcballDrag::new(start, m, BALL, press);
        prop_assert_eq!(drag.orientation(b, false), other.orientation(b, false));
    }

    #[test]
    fn mode_3d_is_shoemakes_arcball_and_fixes_w(press in pointer(), cur in pointer(), v in prop::array::uniform4(-5.0f64..5.0)) {
        let d = ArcballDrag::new(Rot4::IDENTITY, ArcballMode::Rot3, BALL, press).delta(cur, false);
        let (xa, xb) = (ball_point(&BALL, press), ball_point(&BALL, cur));
        let lift = |x: DVec2| DVec3::new(x.x, x.y, (1.0 - x.length_squared()).max(0.0).sqrt());
        let (a, b) = (lift(xa), lift(xb));
        // Shoemake: rotation about a × b by twice the angle from a to b.
        let axis = a.cross(b);
        prop_assume!(axis.length() > 1e-6);
        let angle = 2.0 * axis.length().atan2(a.dot(b));
        let shoemake = DQuat::from_axis_angle(axis.normalize(), angle);
        let v = DVec4::from_array(v);
        let out = d.rotate(v);
        prop_assert!((out.w - v.w).abs() < 1e-12, "w changed");
        prop_assert!((out.truncate() - shoemake * v.truncate()).abs().max_element() < 1e-12);
    }

    #[test]
    fn mode_4d_is_the_doubled_map_and_leaves_the_unused_axis(press in pointer(), cur in pointer(), depth in any::<bool>()) {
        let m = if depth { ArcballMode::Rot4Depth } else { ArcballMode::Rot4 };
        let d = ArcballDrag::new(Rot4::IDENTITY, m, BALL, press).delta(cur, false);
        let (a, b) = (sphere4(ball_point(&BALL, press), depth), sphere4(ball_point(&BALL, cur), depth));
        let want = arcball_doubled(a, b).expect("unit points");
        prop_assert!(d.approx_eq(&want, 1e-12));
        // The axis the pointer cannot reach (z, or y in depth mode) stays put.
        let unused = if depth { DVec4::Y } else { DVec4::Z };
        prop_assert!((d.rotate(unused) - unused).abs().max_element() < 1e-12);
    }

    #[test]
    fn isoclinic_modes_move_one_factor(start in rot(), press in pointer(), cur in pointer()) {
        let l = ArcballDrag::new(start, ArcballMode::LeftIsoclinic, BALL, press).orientation(cur, false);
        prop_assert_eq!(l.q(), start.q());
        let r = ArcballDrag::new(start, ArcballMode::RightIsoclinic, BALL, press).orientation(cur, false);
        prop_assert_eq!(r.p(), start.p());
    }

    #[test]
    fn two_ball_left_drives_p_right_drives_q(start in rot(), dx in -100.0f64..100.0, dy in -100.0f64..100.0) {
        let [left, right] = BALL.halves();
        let l = ArcballDrag::new(start, ArcballMode::TwoBall, BALL, left.center).orientation(left.center + DVec2::new(dx, dy), false);
        prop_assert_eq!(l.q(), start.q());
        let r = ArcballDrag::new(start, ArcballMode::TwoBall, BALL, right.center).orientation(right.center + DVec2::new(dx, dy), false);
        prop_assert_eq!(r.p(), start.p());
    }

    #[test]
    fn constrained_drags_turn_in_one_coordinate_plane(m in mode(), press in pointer(), cur in pointer()) {
        let d = ArcballDrag::new(Rot4::IDENTITY, m, BALL, press).delta(cur, true);
        let dec = d.decompose();
        if matches!(m, ArcballMode::Rot3 | ArcballMode::Rot4 | ArcballMode::Rot4Depth) {
            // A simple rotation in a coordinate plane: it fixes two coordinate axes.
            prop_assert!(dec.angles[1] < 1e-9);
            let fixed = [DVec4::X, DVec4::Y, DVec4::Z, DVec4::W].iter().filter(|e| (d.rotate(**e) - **e).length() < 1e-9).count();
            prop_assert!(fixed >= 2, "fixes {fixed} axes");
        } else {
            // Isoclinic about a coordinate axis: the moving factor's vector part is on one axis.
            let f = if d.q() == DQuat::IDENTITY { d.p() } else { d.q() };
            let nonzero = [f.x, f.y, f.z].iter().filter(|c| c.abs() > 1e-9).count();
            prop_assert!(nonzero <= 1);
        }
    }

    #[test]
    fn no_pointer_position_gives_nan(m in mode(), press in pointer(), cur in pointer(), c in any::<bool>()) {
        for ball in [BALL, Ball { radius: 0.0, ..BALL }, Ball { radius: f64::NAN, ..BALL }] {
            for p in [cur, ball.center, DVec2::new(1e12, -1e12), DVec2::new(f64::NAN, 3.0), DVec2::new(f64::INFINITY, 0.0)] {
                let r = ArcballDrag::new(Rot4::IDENTITY, m, ball, press).orientation(p, c);
                prop_assert!(r.p().is_finite() && r.q().is_finite());
                prop_assert!((r.p().length() - 1.0).abs() < 1e-12);
            }
        }
    }
}

#[test]
fn dragging_right_from_the_centre_turns_w_toward_x() {
    let d = ArcballDrag::new(Rot4::IDENTITY, ArcballMode::Rot4, BALL, BALL.center)
        .delta(BALL.center + DVec2::new(50.0, 0.0), false);
    let w = d.rotate(DVec4::W);
    assert!(w.x > 0.1 && w.y.abs() < 1e-12 && w.z.abs() < 1e-12, "{w}");
    // Only planes containing w turn: y and z are fixed.
    assert!((d.rotate(DVec4::Y) - DVec4::Y).length() < 1e-12);
    assert!((d.rotate(DVec4::Z) - DVec4::Z).length() < 1e-12);
    // Vertical motion in depth mode turns w toward z.
    let dz = ArcballDrag::new(Rot4::IDENTITY, ArcballMode::Rot4Depth, BALL, BALL.center)
        .delta(BALL.center - DVec2::new(0.0, 50.0), false);
    assert!(dz.rotate(DVec4::W).z > 0.1);
}

#[test]
fn mode_4d_on_the_rim_equals_mode_3d() {
    // Both points on the rim have w = 0 (and z = 0 on the 3D sphere): the two maps agree.
    let (press, cur) = (
        BALL.center + DVec2::new(250.0, 0.0),
        BALL.center + DVec2::new(0.0, -250.0),
    );
    let d3 = ArcballDrag::new(Rot4::IDENTITY, ArcballMode::Rot3, BALL, press).delta(cur, false);
    let d4 = ArcballDrag::new(Rot4::IDENTITY, ArcballMode::Rot4, BALL, press).delta(cur, false);
    assert!(d3.approx_eq(&d4, 1e-12));
    // Beyond the rim clamps to the rim.
    let far = ArcballDrag::new(Rot4::IDENTITY, ArcballMode::Rot4, BALL, press)
        .delta(BALL.center + DVec2::new(0.0, -5000.0), false);
    assert!(far.approx_eq(&d4, 1e-12));
}

#[test]
fn u_u_rotates_only_xyz_and_u_ubar_only_planes_with_w() {
    let u = DQuat::from_xyzw(0.3, -0.5, 0.2, 0.7).normalize();
    let same = Rot4::from_pair(u, u).expect("unit");
    assert!((same.rotate(DVec4::W) - DVec4::W).length() < 1e-12);
    let conj = Rot4::from_pair(u, u.conjugate()).expect("unit");
    // v ↦ u v u is simple in span(w, axis of u): it fixes the plane orthogonal to both.
    let n = u.xyz().normalize();
    let (e1, e2) = (n.any_orthonormal_pair().0, n.any_orthonormal_pair().1);
    for e in [e1, e2] {
        let v = e.extend(0.0);
        assert!((conj.rotate(v) - v).length() < 1e-12);
    }
    assert!(conj.decompose().angles[1] < 1e-9, "simple");
}

#[test]
fn the_arcball_cases_of_the_reference_vectors() {
    // The drag's 4D mode is the doubled map; the reference cases check that map itself
    // (and the simple one) on their own a, b: see tests/vectors.rs. Here: a drag whose disc
    // points lift to a reference case's a and b reproduces the case's doubled pair.
    let v = common::vectors();
    let mut checked = 0;
    for (b, case) in common::cases(&v, "arcball") {
        let (a4, b4) = (common::vec4(&b["a"]), common::vec4(&b["b"]));
        // Only cases with z = 0 and w ≥ 0 lie on the 4D ball's image.
        if a4.z != 0.0 || b4.z != 0.0 || a4.w < 0.0 || b4.w < 0.0 {
            continue;
        }
        let px = |p: DVec4| BALL.center + DVec2::new(p.x, -p.y) * BALL.radius;
        let d =
            ArcballDrag::new(Rot4::IDENTITY, ArcballMode::Rot4, BALL, px(a4)).delta(px(b4), false);
        let want = &b["doubled"];
        let dist = common::pair_dist(
            d.p(),
            d.q(),
            common::quat(&want["p"]),
            common::quat(&want["q"]),
        );
        assert!(dist < 1e-9, "{}: {dist:e}", case["id"]);
        checked += 1;
    }
    assert!(checked >= 1, "at least the identity and axis cases apply");
}

#[test]
fn rolling_ball_small_loop_leaves_a_rotation_about_the_view_axis() {
    // Hanson (Gems III): a counter-clockwise loop of radius a on a ball of radius R leaves
    // a rotation of −π a²/R² about the view axis (clockwise), for small a.
    let (radius, a, steps) = (300.0, 20.0, 2000);
    let mut acc = Rot4::IDENTITY;
    let mut last = DVec2::new(a, 0.0);
    for i in 1..=steps {
        let t = std::f64::consts::TAU * f64::from(i) / f64::from(steps);
        // Counter-clockwise on screen (y down, so the y term is negated).
        let p = DVec2::new(a * t.cos(), -a * t.sin());
        acc = rolling_step(RollingMode::Rot3, p - last, radius) * acc;
        last = p;
    }
    let d = acc.decompose();
    let want = std::f64::consts::PI * a * a / (radius * radius);
    assert!(
        (d.angles[0] - want).abs() < 0.1 * want,
        "net angle {} vs {want}",
        d.angles[0]
    );
    // About the view axis z: x turns within the xy plane, clockwise (toward −y).
    let x = acc.rotate(DVec4::X);
    assert!(x.z.abs() < 0.05 * want && x.w.abs() < 1e-12);
    assert!(x.y < 0.0, "clockwise: {x}");
    // The 4D ball's loop in (dx, dy) leaves a rotation in xy as well, w untouched at the end.
    let mut acc4 = Rot4::IDENTITY;
    let mut last = DVec2::new(a, 0.0);
    for i in 1..=steps {
        let t = std::f64::consts::TAU * f64::from(i) / f64::from(steps);
        let p = DVec2::new(a * t.cos(), -a * t.sin());
        acc4 = rolling_step(RollingMode::Rot4, p - last, radius) * acc4;
        last = p;
    }
    let x4 = acc4.rotate(DVec4::X);
    assert!(x4.y.abs() > 0.5 * want && x4.z.abs() < 1e-9, "{x4}");
}

#[test]
fn rolling_ball_3d_fixes_w_and_4d_turns_w_toward_the_motion() {
    let r3 = rolling_step(RollingMode::Rot3, DVec2::new(30.0, 10.0), 200.0);
    assert!((r3.rotate(DVec4::W) - DVec4::W).length() < 1e-12);
    let r4 = rolling_step(RollingMode::Rot4, DVec2::new(30.0, 0.0), 200.0);
    let w = r4.rotate(DVec4::W);
    assert!((w.x - (30.0f64 / 200.0).atan().sin()).abs() < 1e-12, "{w}");
    assert_eq!(
        rolling_step(RollingMode::Rot4, DVec2::ZERO, 200.0),
        Rot4::IDENTITY
    );
    assert_eq!(
        rolling_step(RollingMode::Rot3, DVec2::new(5.0, 5.0), 0.0),
        Rot4::IDENTITY
    );
}

#[test]
fn a_million_drag_and_spin_steps_stay_normalised() {
    let mut acc = Rot4::IDENTITY;
    let mut state = 12345u64;
    let mut next = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    for i in 0..1_000_000 {
        let mode = [RollingMode::Rot3, RollingMode::Rot4, RollingMode::Rot4Depth][i % 3];
        acc = rolling_step(mode, DVec2::new(3.0 * next(), 3.0 * next()), 250.0) * acc;
    }
    let spin = Rot4::from_plane_angle(Plane::Xw, 0.003).expect("ok")
        * Rot4::from_plane_angle(Plane::Yz, 0.002).expect("ok");
    for _ in 0..1_000_000 {
        acc = spin * acc;
    }
    assert!((acc.p().length() - 1.0).abs() < 1e-12 && (acc.q().length() - 1.0).abs() < 1e-12);
    let m = acc.to_mat4();
    assert!(max_abs(m.transpose() * m - DMat4::IDENTITY) < 1e-12);
}

#[test]
fn momentum_decays_and_stops() {
    let step = rolling_step(RollingMode::Rot4, DVec2::new(8.0, 0.0), 250.0);
    let mut m = Momentum::from_step(step, 1.0 / 60.0);
    assert!(m.is_some());
    let mut frames = 0;
    while let Some(cur) = m {
        let (r, next) = cur.advance(1.0 / 60.0);
        assert!(r.p().is_finite());
        m = next;
        frames += 1;
        assert!(frames < 10_000, "momentum never stops");
    }
    assert!(frames > 10, "it spins for a while");
    assert!(Momentum::from_step(Rot4::IDENTITY, 1.0 / 60.0).is_none());
    assert!(Momentum::from_step(step, 0.0).is_none());
}

#[test]
fn snap_finds_the_axis_aligned_orientation() {
    // Slightly off a signed permutation: the snap is that permutation exactly.
    let target = Rot4::from_plane_angle(Plane::Xw, std::f64::consts::FRAC_PI_2).expect("ok")
        * Rot4::from_plane_angle(Plane::Yz, std::f64::consts::PI).expect("ok");
    let nudged = Rot4::from_plane_angle(Plane::Xy, 0.1).expect("ok")
        * Rot4::from_plane_angle(Plane::Zw, -0.15).expect("ok")
        * target;
    let snapped = nearest_axis_aligned(&nudged);
    assert!(snapped.approx_eq(&target, 1e-12), "{snapped:?}");
    // Every snap is a signed permutation with det +1.
    for deg in [10.0, 37.0, 80.0, 133.0] {
        let r = Rot4::left_isoclinic(DVec3::new(1.0, 2.0, 3.0), f64::to_radians(deg)).expect("ok");
        let m = nearest_axis_aligned(&r).to_mat4();
        assert!((m.determinant() - 1.0).abs() < 1e-12);
        for c in 0..4 {
            let col = m.col(c);
            assert!(col.abs().max_element() > 1.0 - 1e-12 && (col.length() - 1.0).abs() < 1e-12);
        }
    }
}

#[test]
fn undo_restores_exactly() {
    let mut h = History::new(3);
    let poses: Vec<Rot4> = (0..5)
        .map(|i| Rot4::from_plane_angle(Plane::Zw, f64::from(i) * 0.1).expect("ok"))
        .collect();
    let mut cur = poses[0];
    for p in &poses[1..] {
        h.record(cur);
        cur = *p;
    }
    assert_eq!(h.depth(), (3, 0), "bounded");
    cur = h.undo(cur).expect("undo");
    assert_eq!(cur, poses[3]);
    cur = h.undo(cur).expect("undo");
    assert_eq!(cur, poses[2]);
    cur = h.redo(cur).expect("redo");
    assert_eq!(cur, poses[3]);
    h.record(cur);
    assert_eq!(h.depth().1, 0, "a new change clears redo");
}
