//! Helpers shared by the integration tests: reading the reference vectors.
#![allow(dead_code)]

use glam::{DMat4, DQuat, DVec4};
use serde_json::Value;

/// The reference vectors from an independent numpy implementation (tests/data/README.md).
pub fn vectors() -> Value {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/vectors.json"
    ))
    .expect("tests/data/vectors.json is committed");
    serde_json::from_str(&text).expect("vectors.json parses")
}

/// Every case of one kind, as its `xyzw` block (our storage: real part last) plus the
/// whole case for the per-case fields.
pub fn cases(v: &Value, kind: &str) -> Vec<(Value, Value)> {
    let all: Vec<_> = v["cases"]
        .as_array()
        .expect("cases")
        .iter()
        .filter(|c| c["kind"] == kind)
        .map(|c| (c["xyzw"].clone(), c.clone()))
        .collect();
    assert!(!all.is_empty(), "no cases of kind {kind}");
    all
}

pub fn f(v: &Value) -> f64 {
    v.as_f64().expect("number")
}

pub fn arr<const N: usize>(v: &Value) -> [f64; N] {
    let a = v.as_array().expect("array");
    assert_eq!(a.len(), N);
    std::array::from_fn(|i| f(&a[i]))
}

/// A quaternion stored (x, y, z, w).
pub fn quat(v: &Value) -> DQuat {
    DQuat::from_array(arr::<4>(v))
}

pub fn vec4(v: &Value) -> DVec4 {
    DVec4::from_array(arr::<4>(v))
}

/// A 4×4 matrix stored row-major.
pub fn mat4(v: &Value) -> DMat4 {
    let rows = v.as_array().expect("rows");
    let r: [[f64; 4]; 4] = std::array::from_fn(|i| arr::<4>(&rows[i]));
    DMat4::from_cols_array_2d(&r).transpose()
}

pub fn sensitivity(case: &Value) -> f64 {
    case["sensitivity"].as_f64().unwrap_or(1.0)
}

/// atol = base × sensitivity, at least the case's tolerance_hint.
pub fn tol(case: &Value, base: f64) -> f64 {
    (base * sensitivity(case)).max(case["tolerance_hint"].as_f64().unwrap_or(0.0))
}

pub fn mat_dist(a: &DMat4, b: &DMat4) -> f64 {
    (0..4)
        .map(|c| (a.col(c) - b.col(c)).abs().max_element())
        .fold(0.0, f64::max)
}

pub fn quat_dist(a: DQuat, b: DQuat) -> f64 {
    (DVec4::from(a) - DVec4::from(b)).abs().max_element()
}

/// Distance between two pairs up to ONE joint sign.
pub fn pair_dist(p: DQuat, q: DQuat, p2: DQuat, q2: DQuat) -> f64 {
    let same = quat_dist(p, p2).max(quat_dist(q, q2));
    let flip = quat_dist(p, -p2).max(quat_dist(q, -q2));
    same.min(flip)
}
pub mod approx;
pub mod golden;
pub mod gpu;
pub mod polytope;
pub mod screen;
pub mod ui;
pub mod xvfb;
pub mod xwd;

/// Sends `sig` (`libc::SIGTERM`, …) to `child`, without depending on a `kill` program.
pub fn signal(child: &std::process::Child, sig: i32) {
    let pid = i32::try_from(child.id()).expect("a pid");
    // SAFETY: a signal to our own child, whose pid is reserved until it is waited for.
    let sent = unsafe { libc::kill(pid, sig) };
    assert_eq!(sent, 0, "kill({pid}, {sig})");
}
