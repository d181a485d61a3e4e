//! The math core against every applicable case of tests/data/vectors.json, an
//! independent numpy implementation. We store (x, y, z, w), so each case's `xyzw` block
//! is fed in. Base tolerance is the file's float64 one, 1e-12 (×10 for arcball and
//! matrix_to_pair), times each case's sensitivity.

use crate::assert_approx_eq;
use crate::common;

use common::*;
use glam::{DMat3, DVec4};
use hyperarc::math::{Plane, Rot4, RotationKind, arcball_doubled, arcball_simple, slerp};

const BASE: f64 = 1e-12;

fn rot(b: &serde_json::Value, p: &str, q: &str) -> Rot4 {
    Rot4::from_pair(quat(&b[p]), quat(&b[q])).expect("unit pair")
}

#[test]
fn r4_matrices_and_angles() {
    let v = vectors();
    for (b, case) in cases(&v, "R4") {
        let r = rot(&b, "p", "q");
        assert_approx_eq!(
            r.to_mat4(),
            mat4(&b["R"]),
            tol(&case, BASE),
            "{}",
            case["id"]
        );
        if let Some(angles) = case.get("rotation_angles") {
            let want = arr::<2>(angles);
            assert_approx_eq!(r.decompose().angles, want, 1e-9, "{}: angles", case["id"]);
        }
    }
}

#[test]
fn rotate_points() {
    let v = vectors();
    for (b, case) in cases(&v, "rotate") {
        let r = rot(&b, "p", "q");
        let x = vec4(&b["v"]);
        assert_approx_eq!(
            r.rotate(x),
            vec4(&b["Rv"]),
            tol(&case, BASE) * x.length().max(1.0),
            "{}",
            case["id"]
        );
    }
}

#[test]
fn r3_embeds_as_q_q() {
    let v = vectors();
    for (b, case) in cases(&v, "R3") {
        let q = quat(&b["q"]);
        let r = Rot4::from_rot3(q).expect("unit");
        assert_approx_eq!(
            r.to_mat4(),
            mat4(&b["R4_qq"]),
            tol(&case, BASE),
            "{}",
            case["id"]
        );
        // The xyz block is the ordinary 3D rotation, as glam computes it too.
        let rows = b["R3"].as_array().expect("R3");
        let r3: [[f64; 3]; 3] = std::array::from_fn(|i| arr::<3>(&rows[i]));
        let want = DMat3::from_cols_array_2d(&r3).transpose();
        let glam3 = DMat3::from_quat(q);
        for c in 0..3 {
            assert_approx_eq!(glam3.col(c), want.col(c), 1e-12, "{}", case["id"]);
            let col4 = r.rotate(DVec4::from((DMat3::IDENTITY.col(c), 0.0)));
            assert_approx_eq!(col4.truncate(), want.col(c), 1e-12);
            assert!(col4.w.abs() < 1e-15, "(q, q) keeps w = 0");
        }
    }
}

#[test]
fn slerp_samples() {
    let v = vectors();
    for (b, case) in cases(&v, "slerp") {
        let shortest = case["shortest"].as_bool().expect("shortest");
        let (q0, q1) = (quat(&b["q0"]), quat(&b["q1"]));
        for s in b["samples"].as_array().expect("samples") {
            let t = f(&s["t"]);
            let got = slerp(q0, q1, t, shortest);
            let d = quat_dist(got, quat(&s["q"]));
            assert!(d <= tol(&case, BASE), "{} t={t}: off by {d:e}", case["id"]);
        }
    }
}

#[test]
fn pair_slerp_samples_with_one_joint_sign() {
    let v = vectors();
    for (b, case) in cases(&v, "pair_slerp") {
        let r0 = rot(&b, "p0", "q0");
        let r1 = rot(&b, "p1", "q1");
        for s in b["samples"].as_array().expect("samples") {
            let t = f(&s["t"]);
            let got = r0.slerp(r1, t);
            let d = pair_dist(got.p(), got.q(), quat(&s["p"]), quat(&s["q"]));
            assert!(
                d <= tol(&case, BASE),
                "{} t={t}: pair off by {d:e}",
                case["id"]
            );
            let dm = mat_dist(&got.to_mat4(), &mat4(&s["R"]));
            assert!(
                dm <= tol(&case, BASE) * 2.0,
                "{} t={t}: matrix off by {dm:e}",
                case["id"]
            );
        }
    }
}

#[test]
fn matrix_to_pair() {
    let v = vectors();
    for (b, case) in cases(&v, "matrix_to_pair") {
        let m = mat4(&b["R"]);
        let r = Rot4::from_mat4(m).unwrap_or_else(|e| panic!("{}: {e}", case["id"]));
        let d = pair_dist(r.p(), r.q(), quat(&b["p"]), quat(&b["q"]));
        assert!(
            d <= tol(&case, BASE * 10.0),
            "{}: pair off by {d:e}",
            case["id"]
        );
    }
}

#[test]
fn special_rotations() {
    let v = vectors();
    for (b, case) in cases(&v, "special") {
        let id = case["id"].as_str().expect("id");
        let label = case["label"].as_str().expect("label");
        let r = rot(&b, "p", "q");
        assert!(mat_dist(&r.to_mat4(), &mat4(&b["R"])) <= BASE, "{id}");
        if let Some(plane) = case["plane"].as_str() {
            let plane: Plane = plane.parse().expect("plane name");
            let angle = f(&case["angle_deg"]).to_radians();
            let built = Rot4::from_plane_angle(plane, angle).expect("finite");
            assert!(built.approx_eq(&r, 1e-12), "{id}: plane constructor");
            assert!(mat_dist(&built.to_mat4(), &mat4(&b["R"])) <= 1e-12, "{id}");
        }
        if let Some(angles) = case.get("rotation_angles") {
            let want = arr::<2>(angles);
            let got = r.decompose().angles;
            assert!(
                (got[0] - want[0]).abs() < 1e-9 && (got[1] - want[1]).abs() < 1e-9,
                "{id}"
            );
        }
        let want_kind = if label.starts_with("identity") || label.contains("gives +I") {
            RotationKind::Identity
        } else if label.contains("-I") {
            RotationKind::CentralInversion
        } else if label.starts_with("simple") || label.starts_with("3D embedding") {
            RotationKind::Simple
        } else if label.starts_with("left-isoclinic") {
            RotationKind::LeftIsoclinic
        } else if label.starts_with("right-isoclinic") {
            RotationKind::RightIsoclinic
        } else if label.starts_with("double") {
            RotationKind::Double
        } else {
            panic!("{id}: unclassified label {label}")
        };
        assert_eq!(r.kind(), want_kind, "{id}: {label}");
    }
}

#[test]
fn arcball_maps() {
    let v = vectors();
    for (b, case) in cases(&v, "arcball") {
        let id = &case["id"];
        let (a, bb) = (vec4(&b["a"]), vec4(&b["b"]));
        for (name, got) in [
            ("simple", arcball_simple(a, bb).expect("unit")),
            ("doubled", arcball_doubled(a, bb).expect("unit")),
        ] {
            let want = &b[name];
            let t = tol(&case, BASE * 10.0);
            let d = pair_dist(got.p(), got.q(), quat(&want["p"]), quat(&want["q"]));
            assert!(d <= t, "{id} {name}: pair off by {d:e}");
            assert!(
                mat_dist(&got.to_mat4(), &mat4(&want["R"])) <= t,
                "{id} {name}"
            );
            let ra = (got.rotate(a) - vec4(&want["R_a"])).abs().max_element();
            assert!(ra <= t, "{id} {name}: R a off by {ra:e}");
        }
    }
}
