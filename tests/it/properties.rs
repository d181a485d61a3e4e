//! Property tests of the exact identities of quaternion-pair rotations.

use glam::{DMat4, DQuat, DVec3, DVec4};
use hyperarc::math::{Plane, Rot4};
use proptest::prelude::*;

fn quat() -> impl Strategy<Value = DQuat> {
    // Uniform on S³ is not needed; any nonzero direction is.
    prop::array::uniform4(-1.0f64..1.0)
        .prop_filter("nonzero", |a| a.iter().map(|x| x * x).sum::<f64>() > 1e-3)
        .prop_map(|a| DQuat::from_array(a).normalize())
}

fn rot() -> impl Strategy<Value = Rot4> {
    (quat(), quat()).prop_map(|(p, q)| Rot4::from_pair(p, q).expect("unit"))
}

fn vec4() -> impl Strategy<Value = DVec4> {
    prop::array::uniform4(-10.0f64..10.0).prop_map(DVec4::from_array)
}

fn max_abs(m: DMat4) -> f64 {
    (0..4)
        .map(|c| m.col(c).abs().max_element())
        .fold(0.0, f64::max)
}

proptest! {
    #[test]
    fn orthogonal_with_unit_determinant(r in rot()) {
        let m = r.to_mat4();
        prop_assert!(max_abs(m.transpose() * m - DMat4::IDENTITY) < 1e-14);
        prop_assert!((m.determinant() - 1.0).abs() < 1e-13);
    }

    #[test]
    fn composition_is_a_homomorphism(a in rot(), b in rot(), v in vec4()) {
        prop_assert!(max_abs((a * b).to_mat4() - a.to_mat4() * b.to_mat4()) < 1e-14);
        let applied = a.rotate(b.rotate(v));
        prop_assert!(((a * b).rotate(v) - applied).abs().max_element() < 1e-13);
        prop_assert!(max_abs((a * a.inverse()).to_mat4() - DMat4::IDENTITY) < 1e-14);
    }

    #[test]
    fn joint_sign_is_the_same_rotation_and_one_sign_is_minus_r(p in quat(), q in quat()) {
        let r = Rot4::from_pair(p, q).expect("unit").to_mat4();
        let both = Rot4::from_pair(-p, -q).expect("unit").to_mat4();
        let left = Rot4::from_pair(-p, q).expect("unit").to_mat4();
        let right = Rot4::from_pair(p, -q).expect("unit").to_mat4();
        prop_assert_eq!(both, r);
        prop_assert_eq!(left, -r);
        prop_assert_eq!(right, -r);
    }

    #[test]
    fn q_q_fixes_w_and_is_the_3d_rotation(q in quat(), v in vec4()) {
        let r = Rot4::from_rot3(q).expect("unit");
        let out = r.rotate(v);
        prop_assert!((out.w - v.w).abs() < 1e-13);
        let want = q * v.truncate();
        prop_assert!((out.truncate() - want).abs().max_element() < 1e-13);
    }

    #[test]
    fn matrix_pair_matrix_round_trip(r in rot()) {
        let m = r.to_mat4();
        let back = Rot4::from_mat4(m).expect("a rotation");
        prop_assert!(back.approx_eq(&r, 1e-12), "{:?} vs {:?}", back, r);
        prop_assert!(max_abs(back.to_mat4() - m) < 1e-13);
    }

    #[test]
    fn nearest_rotation_of_a_noisy_matrix(r in rot(), noise in prop::array::uniform16(-1e-4f64..1e-4)) {
        let m = r.to_mat4() + DMat4::from_cols_array(&noise);
        let back = Rot4::from_mat4(m).expect("slightly off is repaired");
        // The nearest rotation is within the noise of the clean one.
        prop_assert!(max_abs(back.to_mat4() - r.to_mat4()) < 4e-4);
    }

    #[test]
    fn angles_and_planes_rebuild_the_matrix(r in rot()) {
        let d = r.decompose();
        prop_assert!(d.angles[0] >= d.angles[1] && d.angles[1] >= 0.0);
        prop_assert!(d.angles[0] <= std::f64::consts::PI + 1e-12);
        let mut m = DMat4::ZERO;
        let mut basis = Vec::new();
        for (angle, [e1, e2]) in d.angles.iter().zip(d.planes) {
            let (s, c) = angle.sin_cos();
            // e1 ↦ c e1 + s e2, e2 ↦ −s e1 + c e2.
            m += outer(e1 * c + e2 * s, e1) + outer(-e1 * s + e2 * c, e2);
            basis.extend([e1, e2]);
        }
        for (i, a) in basis.iter().enumerate() {
            for (j, b) in basis.iter().enumerate() {
                let want = if i == j { 1.0 } else { 0.0 };
                prop_assert!((a.dot(*b) - want).abs() < 1e-12, "planes not orthonormal");
            }
        }
        prop_assert!(max_abs(m - r.to_mat4()) < 1e-12);
    }

    #[test]
    fn plane_rotations_turn_a_toward_b(angle in -3.0f64..3.0, i in 0usize..6) {
        let plane = Plane::ALL[i];
        let (a, b) = plane.axes();
        let r = Rot4::from_plane_angle(plane, angle).expect("finite");
        let ea = DVec4::from_array(std::array::from_fn(|k| if k == a { 1.0 } else { 0.0 }));
        let eb = DVec4::from_array(std::array::from_fn(|k| if k == b { 1.0 } else { 0.0 }));
        let want = ea * angle.cos() + eb * angle.sin();
        prop_assert!((r.rotate(ea) - want).abs().max_element() < 1e-14);
    }

    /// A constant angular velocity: its matrix's derivative at 0 is the antisymmetric
    /// matrix with rate r in entry (b, a) for each plane ab (a turns toward b), one rate of
    /// a plane alone is that plane's rotation, and half the time twice over is the whole.
    #[test]
    fn plane_rates_are_one_generator(rates in prop::array::uniform6(-2.0f64..2.0), i in 0usize..6) {
        let h = 1e-5;
        let d = (Rot4::from_plane_rates(rates.map(|r| r * h)).expect("finite").to_mat4()
            - Rot4::from_plane_rates(rates.map(|r| -r * h)).expect("finite").to_mat4())
            * (0.5 / h);
        let mut want = DMat4::ZERO;
        for (plane, r) in Plane::ALL.iter().zip(rates) {
            let (a, b) = plane.axes();
            // Column a is the image of e_a: it moves toward e_b at rate r.
            *want.col_mut(a) += DVec4::from_array(std::array::from_fn(|k| if k == b { r } else { 0.0 }));
            *want.col_mut(b) -= DVec4::from_array(std::array::from_fn(|k| if k == a { r } else { 0.0 }));
        }
        prop_assert!(max_abs(d - want) < 1e-6, "{d:?} vs {want:?}");
        let whole = Rot4::from_plane_rates(rates).expect("finite");
        let half = Rot4::from_plane_rates(rates.map(|r| r / 2.0)).expect("finite");
        prop_assert!((half * half).approx_eq(&whole, 1e-12));
        let one: [f64; 6] = std::array::from_fn(|k| if k == i { rates[i] } else { 0.0 });
        let alone = Rot4::from_plane_angle(Plane::ALL[i], rates[i]).expect("finite");
        prop_assert!(Rot4::from_plane_rates(one).expect("finite").approx_eq(&alone, 1e-12));
    }

    #[test]
    fn plane_angles_undo_plane_rates(rates in prop::array::uniform6(-0.5f64..0.5), i in 0usize..6, angle in -3.1f64..3.1) {
        // Each side's angle stays under π/2 here, where the logarithm is unique.
        let back = Rot4::from_plane_rates(rates).expect("finite").plane_angles();
        for (k, (b, r)) in back.iter().zip(rates).enumerate() {
            prop_assert!((b - r).abs() < 1e-12, "plane {k}: {b} vs {r}");
        }
        // A simple turn reads as that turn in its plane alone, whichever sign (p, q) has.
        let simple = Rot4::from_plane_angle(Plane::ALL[i], angle).expect("finite");
        let negated = Rot4::from_pair(-simple.p(), -simple.q()).expect("unit");
        for r in [simple, negated] {
            let read = r.plane_angles();
            for (k, a) in read.iter().enumerate() {
                let want = if k == i { angle } else { 0.0 };
                prop_assert!((a - want).abs() < 1e-12, "plane {k}: {a} vs {want}");
            }
        }
    }

    #[test]
    fn isoclinic_turns_every_point_by_the_same_angle(axis in prop::array::uniform3(-1.0f64..1.0), angle in 0.01f64..3.0, v in vec4()) {
        let axis = DVec3::from_array(axis);
        prop_assume!(axis.length() > 1e-3 && v.length() > 1e-3);
        for r in [Rot4::left_isoclinic(axis, angle).expect("ok"), Rot4::right_isoclinic(axis, angle).expect("ok")] {
            let turned = r.rotate(v).dot(v) / v.length_squared();
            prop_assert!((turned - angle.cos()).abs() < 1e-12);
        }
    }
}

fn outer(a: DVec4, b: DVec4) -> DMat4 {
    DMat4::from_cols(a * b.x, a * b.y, a * b.z, a * b.w)
}

/// Composing 10⁷ small random rotations, renormalising as the app does (every
/// composition renormalises), keeps the factors unit within 1e-6 and R orthogonal
/// within 1e-5.
#[test]
fn drift_of_ten_million_small_steps() {
    // A fixed-seed xorshift: reproducible and free of dependencies.
    let mut state = 0x9E37_79B9_7F4A_7C15_u64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    let mut acc = Rot4::IDENTITY;
    for _ in 0..10_000_000 {
        let small =
            |n: &mut dyn FnMut() -> f64| DQuat::from_xyzw(1e-3 * n(), 1e-3 * n(), 1e-3 * n(), 1.0);
        let step = Rot4::from_pair(small(&mut next), small(&mut next)).expect("nonzero");
        acc = step * acc;
    }
    assert!((acc.p().length() - 1.0).abs() < 1e-6);
    assert!((acc.q().length() - 1.0).abs() < 1e-6);
    let m = acc.to_mat4();
    assert!(max_abs(m.transpose() * m - DMat4::IDENTITY) < 1e-5);
}
