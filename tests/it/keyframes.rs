//! The keyframe model: interpolation through the keys at their times, continuity at the
//! keys (C¹ squad and Catmull–Rom, C² B-spline), constant-speed SLERP, the joint sign
//! rule, holds and easing, sampling, and the animation file's round trip and errors.

use glam::{DQuat, DVec3};
use hyperarc::anim::{
    Animation, Interpolation, Keyframe, PairCurve, Player, bspline_cumulative_basis, ease,
};
use hyperarc::math::{Plane, Rot4};
use hyperarc::scene::{Camera3, Projection4};

/// Keys with moderate, generic steps (no symmetry that could hide a swapped factor).
fn keys() -> Vec<Rot4> {
    let mut r = Rot4::IDENTITY;
    let mut out = vec![r];
    for (i, (plane, deg)) in [
        (Plane::Xw, 40.0),
        (Plane::Yz, -35.0),
        (Plane::Xy, 50.0),
        (Plane::Zw, 30.0),
        (Plane::Yw, -45.0),
    ]
    .into_iter()
    .enumerate()
    {
        let step = Rot4::from_plane_angle(plane, f64::to_radians(deg)).expect("plane")
            * Rot4::from_plane_angle(Plane::Xz, 0.1 * i as f64).expect("plane");
        r = step * r;
        out.push(r);
    }
    out
}

fn anim(method: Interpolation, times: &[f64]) -> Animation {
    Animation::new(
        method,
        keys()
            .into_iter()
            .zip(times)
            .map(|(r, &t)| Keyframe::new(t, r))
            .collect(),
    )
}

const UNIFORM: [f64; 6] = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0];
const UNEVEN: [f64; 6] = [0.0, 0.4, 2.0, 2.5, 4.5, 5.0];

/// The curve as an 8-vector (p, q): continuous along one aligned curve.
fn v8(r: Rot4) -> [f64; 8] {
    let (p, q) = (r.p(), r.q());
    [p.w, p.x, p.y, p.z, q.w, q.x, q.y, q.z]
}

fn dist8(a: [f64; 8], b: [f64; 8]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt()
}

fn diff(a: [f64; 8], b: [f64; 8], h: f64) -> [f64; 8] {
    std::array::from_fn(|i| (a[i] - b[i]) / h)
}

#[test]
fn interpolating_methods_pass_through_every_key_at_its_time() {
    for times in [UNIFORM, UNEVEN] {
        for method in Interpolation::ALL.into_iter().filter(|m| m.interpolates()) {
            let player = Player::new(&anim(method, &times)).expect("valid");
            for (k, t) in keys().iter().zip(times) {
                assert!(
                    player.orientation(t).approx_eq(k, 1e-12),
                    "{method:?} misses the key at {t} s"
                );
            }
        }
    }
}

#[test]
fn b_spline_starts_and_ends_on_the_keys_and_approximates_between() {
    let player = Player::new(&anim(Interpolation::BSpline, &UNIFORM)).expect("valid");
    let k = keys();
    assert!(player.orientation(0.0).approx_eq(&k[0], 1e-12));
    assert!(player.orientation(5.0).approx_eq(&k[5], 1e-12));
    assert!(!player.orientation(2.0).approx_eq(&k[2], 1e-3));
}

/// Where all keys turn about one axis in each factor the factors commute, and the
/// Kim–Kim–Shin cumulative form must equal the scalar cubic B-spline of the angles.
#[test]
fn b_spline_equals_the_scalar_b_spline_when_keys_share_an_axis() {
    let angles = [0.0, 0.3, 1.1, 0.7, 1.6, 2.0];
    let ax_p = DVec3::new(1.0, 2.0, 2.0) / 3.0;
    let ax_q = DVec3::new(0.0, 0.6, 0.8);
    let ks: Vec<Rot4> = angles
        .iter()
        .map(|&a| {
            Rot4::from_pair(
                DQuat::from_axis_angle(ax_p, a),
                DQuat::from_axis_angle(ax_q, -0.5 * a),
            )
            .expect("unit")
        })
        .collect();
    let curve = PairCurve::new(&ks, &[]);
    // Reflected phantom controls: θ₋₁ = 2θ₀ − θ₁ and likewise at the far end.
    let n = angles.len();
    let mut c = vec![2.0 * angles[0] - angles[1]];
    c.extend_from_slice(&angles);
    c.push(2.0 * angles[n - 1] - angles[n - 2]);
    for i in 0..n - 1 {
        for s in [0.0f64, 0.2, 0.5, 0.9, 1.0] {
            // The ordinary uniform cubic B-spline basis, written out independently.
            let b = [
                (1.0 - s).powi(3) / 6.0,
                (3.0 * s.powi(3) - 6.0 * s * s + 4.0) / 6.0,
                (-3.0 * s.powi(3) + 3.0 * s * s + 3.0 * s + 1.0) / 6.0,
                s.powi(3) / 6.0,
            ];
            let theta: f64 = (0..4).map(|k| b[k] * c[i + k]).sum();
            let want = Rot4::from_pair(
                DQuat::from_axis_angle(ax_p, theta),
                DQuat::from_axis_angle(ax_q, -0.5 * theta),
            )
            .expect("unit");
            let got = curve.at(Interpolation::BSpline, i, s);
            assert!(got.approx_eq(&want, 1e-12), "segment {i} s={s}");
        }
    }
    // The cumulative basis is the running sum of that basis.
    for s in [0.0f64, 0.3, 1.0] {
        let b = bspline_cumulative_basis(s);
        assert!((b[2] - s.powi(3) / 6.0).abs() < 1e-15);
        assert!((b[0] - (1.0 - (1.0 - s).powi(3) / 6.0)).abs() < 1e-15);
    }
}

/// One-sided derivatives left and right of every inner key.
fn jump_in_velocity(player: &Player, t: f64, h: f64) -> f64 {
    let at = |t: f64| v8(player.orientation(t));
    dist8(diff(at(t + h), at(t), h), diff(at(t), at(t - h), h))
}

fn jump_in_acceleration(player: &Player, t: f64, h: f64) -> f64 {
    let at = |t: f64| v8(player.orientation(t));
    let second = |a: [f64; 8], b: [f64; 8], c: [f64; 8]| -> [f64; 8] {
        std::array::from_fn(|i| (a[i] - 2.0 * b[i] + c[i]) / (h * h))
    };
    dist8(
        second(at(t + 2.0 * h), at(t + h), at(t)),
        second(at(t), at(t - h), at(t - 2.0 * h)),
    )
}

#[test]
fn squad_and_catmull_rom_are_c1_at_the_keys_and_slerp_is_not() {
    let h = 1e-6;
    for method in [Interpolation::Squad, Interpolation::CatmullRom] {
        let player = Player::new(&anim(method, &UNIFORM)).expect("valid");
        for t in &UNIFORM[1..5] {
            let jump = jump_in_velocity(&player, *t, h);
            assert!(jump < 1e-4, "{method:?} kinks by {jump} at {t} s");
        }
    }
    // Catmull–Rom keeps C¹ in time with uneven key times, because its knots are the times.
    let player = Player::new(&anim(Interpolation::CatmullRom, &UNEVEN)).expect("valid");
    for t in &UNEVEN[1..5] {
        let jump = jump_in_velocity(&player, *t, h);
        assert!(jump < 1e-4, "uneven Catmull–Rom kinks by {jump} at {t} s");
    }
    // The test can tell: piecewise slerp has corners.
    let player = Player::new(&anim(Interpolation::Slerp, &UNIFORM)).expect("valid");
    assert!(jump_in_velocity(&player, 2.0, h) > 0.1);
}

#[test]
fn b_spline_is_c2_at_the_joins_and_catmull_rom_is_not() {
    let h = 1e-4;
    let player = Player::new(&anim(Interpolation::BSpline, &UNIFORM)).expect("valid");
    for t in &UNIFORM[1..5] {
        let jump = jump_in_acceleration(&player, *t, h);
        assert!(
            jump < 1e-2,
            "B-spline acceleration jumps by {jump} at {t} s"
        );
        assert!(jump_in_velocity(&player, *t, 1e-6) < 1e-4);
    }
    let player = Player::new(&anim(Interpolation::CatmullRom, &UNIFORM)).expect("valid");
    let worst = UNIFORM[1..5]
        .iter()
        .map(|t| jump_in_acceleration(&player, *t, h))
        .fold(0.0, f64::max);
    assert!(worst > 0.1, "Catmull–Rom should not be C² ({worst})");
}

#[test]
fn slerp_has_constant_angular_velocity_within_a_segment() {
    let player = Player::new(&anim(Interpolation::Slerp, &UNEVEN)).expect("valid");
    let angle = |a: DQuat, b: DQuat| a.dot(b).abs().min(1.0).acos();
    for seg in 0..5 {
        let (t0, t1) = (UNEVEN[seg], UNEVEN[seg + 1]);
        let steps: Vec<(f64, f64)> = (0..20)
            .map(|k| {
                let ta = t0 + (t1 - t0) * k as f64 / 20.0;
                let tb = t0 + (t1 - t0) * (k + 1) as f64 / 20.0;
                let (a, b) = (player.orientation(ta), player.orientation(tb));
                (angle(a.p(), b.p()), angle(a.q(), b.q()))
            })
            .collect();
        for s in &steps {
            assert!((s.0 - steps[0].0).abs() < 1e-9 && (s.1 - steps[0].1).abs() < 1e-9);
        }
    }
}

#[test]
fn the_joint_sign_rule_ignores_keys_given_as_minus_p_minus_q() {
    let ks = keys();
    for method in Interpolation::ALL {
        let plain = Player::new(&anim(method, &UNEVEN)).expect("valid");
        let mut flipped = anim(method, &UNEVEN);
        for k in flipped.keyframes.iter_mut().skip(1).step_by(2) {
            let r = k.rot().expect("rot");
            k.orientation.p = (-r.p()).into();
            k.orientation.q = (-r.q()).into();
        }
        let flipped = Player::new(&flipped).expect("valid");
        for i in 0..=50 {
            let t = 5.0 * f64::from(i) / 50.0;
            let (a, b) = (plain.orientation(t), flipped.orientation(t));
            let m = (a.to_mat4() - b.to_mat4()).abs().to_cols_array();
            assert!(m.iter().all(|x| *x < 1e-12), "{method:?} at {t} s");
        }
    }
    // Flipping one factor alone is a different rotation (−R), and the curve goes there.
    let mut one = anim(Interpolation::Slerp, &UNIFORM);
    let r = ks[2];
    one.keyframes[2].orientation.p = (-r.p()).into();
    let player = Player::new(&one).expect("valid");
    let minus_r = -r.to_mat4();
    let got = player.orientation(2.0).to_mat4();
    assert!(
        (got - minus_r)
            .abs()
            .to_cols_array()
            .iter()
            .all(|x| *x < 1e-12)
    );
}

#[test]
fn holds_keep_the_key_and_easing_arrives_at_rest() {
    let mut a = anim(Interpolation::CatmullRom, &[0.0, 1.0, 3.0, 4.0, 5.0, 6.0]);
    a.keyframes[1].hold = 1.0;
    a.keyframes[1].ease_out = 1.0;
    a.keyframes[2].ease_in = 1.0;
    let player = Player::new(&a).expect("valid");
    let k1 = keys()[1];
    for t in [1.0, 1.25, 1.5, 1.99, 2.0] {
        assert!(player.orientation(t).approx_eq(&k1, 1e-12), "hold at {t}");
    }
    assert!(player.orientation(3.0).approx_eq(&keys()[2], 1e-12));
    // Full easing: the speed tends to zero at both ends of the eased segment.
    let speed =
        |t: f64, h: f64| dist8(v8(player.orientation(t + h)), v8(player.orientation(t))) / h;
    let mid = speed(2.5, 1e-4);
    assert!(speed(2.0, 1e-4) < 1e-3 * mid && speed(3.0 - 1e-4, 1e-4) < 1e-3 * mid);
    // The ease curve itself: ends fixed, monotonic, slopes 1 − ease.
    for (eo, ei) in [(0.0, 0.0), (1.0, 1.0), (0.3, 0.8), (1.0, 0.0)] {
        assert_eq!(ease(0.0, eo, ei), 0.0);
        assert!((ease(1.0, eo, ei) - 1.0).abs() < 1e-15);
        let mut last = 0.0;
        for k in 1..=100 {
            let v = ease(f64::from(k) / 100.0, eo, ei);
            assert!(v >= last);
            last = v;
        }
        let h = 1e-7;
        assert!((ease(h, eo, ei) / h - (1.0 - eo)).abs() < 1e-6);
        assert!(((1.0 - ease(1.0 - h, eo, ei)) / h - (1.0 - ei)).abs() < 1e-6);
    }
    assert_eq!(ease(0.37, 0.0, 0.0), 0.37);
}

#[test]
fn projection_and_camera_blend_between_keys() {
    let mut a = anim(Interpolation::Slerp, &UNIFORM);
    a.keyframes[0].projection = Some(Projection4 {
        blend: 0.0,
        eye_distance: 3.0,
    });
    a.keyframes[1].projection = Some(Projection4 {
        blend: 1.0,
        eye_distance: 5.0,
    });
    a.keyframes[1].camera = Some(Camera3 {
        yaw_deg: 90.0,
        ..Camera3::default()
    });
    let player = Player::new(&a).expect("valid");
    let f = player.frame(0.5);
    assert_eq!(f.projection.blend, 0.5);
    assert_eq!(f.projection.eye_distance, 4.0);
    let base = Camera3::default().yaw_deg;
    assert_eq!(f.camera.yaw_deg, base + (90.0 - base) * 0.5);
}

#[test]
fn samples_run_from_the_first_key_to_the_last_inclusive() {
    let a = anim(Interpolation::Slerp, &[0.5, 1.0, 1.5, 2.0, 2.5, 3.0]);
    let t = a.sample_times(4.0).expect("times");
    assert_eq!(t.len(), 11);
    assert_eq!(t[0], 0.5);
    assert_eq!(*t.last().expect("last"), 3.0);
    let t = a.sample_times(3.0).expect("times");
    assert_eq!(*t.last().expect("last"), 3.0);
    assert!(t.windows(2).all(|w| w[1] > w[0]));
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY, 5000.0] {
        assert!(a.sample_times(bad).is_err(), "fps {bad}");
    }
}

#[test]
fn the_file_round_trip_is_exact() {
    let mut a = anim(Interpolation::Squad, &UNEVEN);
    a.keyframes[2].label = Some("turn \"w\"".into());
    a.keyframes[2].hold = 0.25;
    a.keyframes[3].ease_in = 0.5;
    a.keyframes[3].interpolation = Some(Interpolation::Slerp);
    a.keyframes[4].camera = Some(Camera3::default());
    a.mesh = Some("24-cell".into());
    let text = a.to_json().expect("json");
    let back = Animation::from_json(&text).expect("parse");
    assert_eq!(back, a);
    assert_eq!(back.to_json().expect("json"), text);
}

#[test]
fn the_documented_file_shape_reads() {
    let text = r#"{"version": 1, "interpolation": "catmull-rom", "keyframes": [
        {"time": 0, "p": {"w": 1, "x": 0, "y": 0, "z": 0}, "q": {"w": 1, "x": 0, "y": 0, "z": 0}},
        {"time": 2, "p": {"w": 0, "x": 1, "y": 0, "z": 0}, "q": {"w": 1, "x": 0, "y": 0, "z": 0}}]}"#;
    let a = Animation::from_json(text).expect("parse");
    assert_eq!(a.interpolation, Interpolation::CatmullRom);
    assert_eq!(a.keyframes.len(), 2);
    for name in ["slerp", "squad", "catmull-rom", "b-spline", "bezier"] {
        let t = text.replace("catmull-rom", name);
        assert_eq!(
            Animation::from_json(&t).expect(name).interpolation.name(),
            name
        );
    }
}

#[test]
fn bad_files_give_clear_errors() {
    let good = anim(Interpolation::Slerp, &UNIFORM)
        .to_json()
        .expect("json");
    let cases: Vec<(String, &str)> = vec![
        (good[..good.len() / 2].to_owned(), "EOF"),
        (String::new(), "EOF"),
        (good.replace("\"version\": 1", "\"version\": 7"), "newer"),
        (good.replace("\"slerp\"", "\"wobble\""), "unknown variant"),
        (good.replace("\"time\": 3.0", "\"time\": 0.5"), "too soon"),
        (good.replace("\"time\": 3.0", "\"time\": 1e999"), "number"),
        ("[1, 2]".into(), "not a valid animation file"),
        (
            good.replacen("\"w\": 1.0", "\"w\": 0.0", 1)
                .replacen("\"w\": 1.0", "\"w\": 0.0", 1),
            "keyframe 0",
        ),
    ];
    for (text, want) in cases {
        let err = Animation::from_json(&text).expect_err(want).to_string();
        assert!(err.contains(want), "{want:?} not in {err:?}");
    }
    let mut a = anim(Interpolation::Slerp, &UNIFORM);
    a.keyframes[1].hold = 1.5;
    assert!(a.validate().is_err());
    a.keyframes[1].hold = 0.0;
    a.keyframes[1].ease_in = 2.0;
    assert!(a.validate().is_err());
    a.keyframes[1].ease_in = 0.0;
    a.keyframes[1].interpolation = Some(Interpolation::BSpline);
    assert!(a.validate().is_err());
}
