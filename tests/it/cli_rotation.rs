//! `hyperarc rotation` through the built binary: known rotations, and every bad input
//! exits non-zero with a message instead of a panic.

use crate::common;

use std::process::{Command, Output};

use serde_json::Value;

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_hyperarc"))
        .arg("rotation")
        .args(args)
        .output()
        .expect("the binary runs")
}

fn json(args: &[&str]) -> Value {
    let out = run(&[args, &["--json"]].concat());
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).expect("utf-8");
    assert_eq!(
        text.trim().lines().count(),
        1,
        "exactly one JSON object on one line"
    );
    serde_json::from_str(&text).expect("valid JSON")
}

fn quat_wxyz(v: &Value) -> [f64; 4] {
    ["w", "x", "y", "z"].map(|k| v[k].as_f64().expect("number"))
}

fn matrix(v: &Value) -> [[f64; 4]; 4] {
    std::array::from_fn(|i| common::arr::<4>(&v["matrix"][i]))
}

fn close(a: &[f64], b: &[f64], tol: f64) -> bool {
    a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol)
}

/// Pairs equal up to one joint sign.
fn same_pair(p: [f64; 4], q: [f64; 4], p2: [f64; 4], q2: [f64; 4]) -> bool {
    let neg = |a: [f64; 4]| a.map(|x| -x);
    (close(&p, &p2, 1e-9) && close(&q, &q2, 1e-9))
        || (close(&p, &neg(p2), 1e-9) && close(&q, &neg(q2), 1e-9))
}

/// The reference case with this id, `wxyz` block (real part first, like the CLI).
fn reference(id: &str) -> Value {
    let v = common::vectors();
    v["cases"]
        .as_array()
        .expect("cases")
        .iter()
        .find(|c| c["id"] == id)
        .expect("case")["wxyz"]
        .clone()
}

/// The reference stores matrices in (w, x, y, z); the CLI prints (x, y, z, w).
fn wxyz_matrix_to_xyzw(m: &Value) -> [[f64; 4]; 4] {
    let perm = [1, 2, 3, 0];
    std::array::from_fn(|i| std::array::from_fn(|j| m[perm[i]][perm[j]].as_f64().expect("number")))
}

#[test]
fn plane_rotation_matches_reference() {
    for (id, plane, angle) in [
        ("special-013", "xw", "90"),
        ("special-006", "xy", "30"),
        ("special-027", "zw", "-90"),
    ] {
        let out = json(&["--plane", plane, "--angle", angle]);
        let want = reference(id);
        let wp = common::arr::<4>(&want["p"]);
        let wq = common::arr::<4>(&want["q"]);
        assert!(
            same_pair(quat_wxyz(&out["p"]), quat_wxyz(&out["q"]), wp, wq),
            "{id}: {out}"
        );
        let wm = wxyz_matrix_to_xyzw(&want["R"]);
        let got = matrix(&out);
        for i in 0..4 {
            assert!(
                close(&got[i], &wm[i], 1e-12),
                "{id} row {i}: {:?} vs {:?}",
                got[i],
                wm[i]
            );
        }
        assert_eq!(out["kind"], "simple");
        let a: f64 = angle.parse::<f64>().expect("angle").abs().to_radians();
        assert!(close(&common::arr::<2>(&out["angles"]), &[a, 0.0], 1e-12));
    }
}

#[test]
fn quaternion_input_left_isoclinic() {
    // p = ½(1 − i + j − k) = cos 60° + u sin 60°, q = 1: v ↦ p v, both angles 60°.
    let out = json(&[
        "--p", "0.5", "-0.5", "0.5", "-0.5", "--q", "1", "0", "0", "0",
    ]);
    assert_eq!(out["kind"], "left-isoclinic");
    let third = std::f64::consts::FRAC_PI_3;
    assert!(close(
        &common::arr::<2>(&out["angles"]),
        &[third, third],
        1e-12
    ));
    // Left multiplication matrix L(p) in (w, x, y, z) (Hanson; controls.md §3), then
    // permuted to (x, y, z, w).
    let [p0, p1, p2, p3] = [0.5, -0.5, 0.5, -0.5];
    let l = [
        [p0, -p1, -p2, -p3],
        [p1, p0, -p3, p2],
        [p2, p3, p0, -p1],
        [p3, -p2, p1, p0],
    ];
    let perm = [1, 2, 3, 0];
    let got = matrix(&out);
    for i in 0..4 {
        let want: Vec<f64> = (0..4).map(|j| l[perm[i]][perm[j]]).collect();
        assert!(close(&got[i], &want, 1e-12), "row {i}");
    }
    // The planes are an orthonormal basis of R⁴.
    let planes = &out["planes"];
    let basis: Vec<[f64; 4]> = (0..2)
        .flat_map(|i| (0..2).map(move |j| (i, j)))
        .map(|(i, j)| common::arr::<4>(&planes[i][j]))
        .collect();
    for (i, a) in basis.iter().enumerate() {
        for (j, b) in basis.iter().enumerate() {
            let dot: f64 = a.iter().zip(b).map(|(x, y)| x * y).sum();
            assert!((dot - if i == j { 1.0 } else { 0.0 }).abs() < 1e-12);
        }
    }
}

#[test]
fn unnormalised_quaternions_are_normalised() {
    let out = json(&["--p", "2", "0", "0", "0", "--q", "0", "0", "0", "-3"]);
    assert_eq!(quat_wxyz(&out["p"]), [1.0, 0.0, 0.0, 0.0]);
    assert_eq!(quat_wxyz(&out["q"]), [0.0, 0.0, 0.0, -1.0]);
    assert_eq!(out["kind"], "right-isoclinic");
}

#[test]
fn matrix_input_recovers_the_pair() {
    // 90° in xy: x → y, y → −x (special-005).
    let out = json(&[
        "--matrix", "0", "-1", "0", "0", "1", "0", "0", "0", "0", "0", "1", "0", "0", "0", "0", "1",
    ]);
    let want = reference("special-005");
    assert!(same_pair(
        quat_wxyz(&out["p"]),
        quat_wxyz(&out["q"]),
        common::arr::<4>(&want["p"]),
        common::arr::<4>(&want["q"])
    ));
    assert_eq!(out["kind"], "simple");
    // −I is the central inversion.
    let out = json(&[
        "--matrix", "-1", "0", "0", "0", "0", "-1", "0", "0", "0", "0", "-1", "0", "0", "0", "0",
        "-1",
    ]);
    assert_eq!(out["kind"], "central-inversion");
}

#[test]
fn composed_planes_and_radians() {
    let out = json(&[
        "--plane", "xy", "--angle", "90", "--plane", "zw", "--angle", "45",
    ]);
    assert_eq!(out["kind"], "double");
    let (a, b) = (std::f64::consts::FRAC_PI_2, std::f64::consts::FRAC_PI_4);
    assert!(close(&common::arr::<2>(&out["angles"]), &[a, b], 1e-12));
    let rad = json(&[
        "--plane",
        "xy",
        "--angle",
        "1.5707963267948966",
        "--radians",
        "--plane",
        "zw",
        "--angle",
        "0.7853981633974483",
    ]);
    assert!(close(&common::arr::<2>(&rad["angles"]), &[a, b], 1e-12));
}

#[test]
fn text_output_is_readable() {
    let out = run(&["--plane", "xw", "--angle", "30"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).expect("utf-8");
    assert!(text.contains("kind: simple"), "{text}");
    assert!(text.contains("30.000000 deg"), "{text}");
    assert!(!text.contains("-0.000000"), "{text}");
}

#[test]
fn bad_input_fails_with_a_message() {
    let reflection = [
        "--matrix", "1", "0", "0", "0", "0", "1", "0", "0", "0", "0", "1", "0", "0", "0", "0", "-1",
    ];
    let singular = [
        "--matrix", "1", "0", "0", "0", "0", "1", "0", "0", "0", "0", "1", "0", "0", "0", "0", "0",
    ];
    let scaled = [
        "--matrix", "2", "0", "0", "0", "0", "2", "0", "0", "0", "0", "2", "0", "0", "0", "0", "2",
    ];
    let nan_matrix = [
        "--matrix", "NaN", "0", "0", "0", "0", "1", "0", "0", "0", "0", "1", "0", "0", "0", "0",
        "1",
    ];
    let cases: Vec<(&str, Vec<&str>, &str)> = vec![
        (
            "three numbers for p",
            vec!["--p", "1", "2", "3", "--q", "1", "0", "0", "0"],
            "4",
        ),
        (
            "zero p",
            vec!["--p", "0", "0", "0", "0", "--q", "1", "0", "0", "0"],
            "zero",
        ),
        (
            "NaN q",
            vec!["--p", "1", "0", "0", "0", "--q", "NaN", "0", "0", "0"],
            "NaN",
        ),
        (
            "infinite p",
            vec!["--p", "inf", "0", "0", "0", "--q", "1", "0", "0", "0"],
            "infinite",
        ),
        ("p without q", vec!["--p", "1", "0", "0", "0"], "--q"),
        (
            "unknown plane",
            vec!["--plane", "xq", "--angle", "3"],
            "unknown plane",
        ),
        ("angle missing", vec!["--plane", "xy"], "angle"),
        (
            "NaN angle",
            vec!["--plane", "xy", "--angle", "NaN"],
            "angle",
        ),
        (
            "15 matrix numbers",
            vec![
                "--matrix", "1", "0", "0", "0", "0", "1", "0", "0", "0", "0", "1", "0", "0", "0",
                "0",
            ],
            "16",
        ),
        ("reflection", reflection.to_vec(), "reflection"),
        ("singular", singular.to_vec(), "singular"),
        ("scaled", scaled.to_vec(), "not orthogonal"),
        ("NaN matrix", nan_matrix.to_vec(), "NaN"),
        ("nothing", vec![], "give a rotation"),
        (
            "two inputs",
            vec![
                "--plane", "xy", "--angle", "3", "--p", "1", "0", "0", "0", "--q", "1", "0", "0",
                "0",
            ],
            "only one",
        ),
        (
            "not a number",
            vec!["--plane", "xy", "--angle", "ten"],
            "invalid",
        ),
    ];
    for (what, args, needle) in cases {
        let out = run(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{what}: should fail");
        assert!(!err.contains("panicked"), "{what}: panicked: {err}");
        assert!(
            err.contains(needle),
            "{what}: message {err:?} should mention {needle:?}"
        );
        assert!(out.stdout.is_empty(), "{what}: printed to stdout");
    }
}
