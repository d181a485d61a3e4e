//! Tandem quaternion splines against the `spline4` cases of tests/data/vectors.json: the
//! joint sign alignment, squad controls, Catmull–Rom Bézier controls, and samples of
//! squad, the Catmull–Rom pyramid, the Catmull–Rom Bézier and keys-as-Bézier-controls.
//! Tolerance: the file's float64 base 1e-12 × 10 for splines.

use crate::common;

use common::*;
use hyperarc::anim::{
    Interpolation, align_keys, bezier_de_casteljau, catmull_rom_bezier_controls, pair_curve,
    squad_controls,
};
use hyperarc::math::Rot4;

const TOL: f64 = 1e-11;

fn keys(b: &serde_json::Value) -> Vec<Rot4> {
    b["keys"]
        .as_array()
        .expect("keys")
        .iter()
        .map(|k| Rot4::from_pair(quat(&k["p"]), quat(&k["q"])).expect("unit"))
        .collect()
}

#[test]
fn joint_alignment_and_controls() {
    let v = vectors();
    for (b, case) in cases(&v, "spline4") {
        let id = &case["id"];
        let aligned = align_keys(&keys(&b));
        for (got, want) in aligned
            .iter()
            .zip(b["aligned_keys"].as_array().expect("aligned"))
        {
            assert!(
                quat_dist(got.0, quat(&want["p"])) < TOL
                    && quat_dist(got.1, quat(&want["q"])) < TOL,
                "{id}: alignment"
            );
        }
        let ps: Vec<_> = aligned.iter().map(|k| k.0).collect();
        let qs: Vec<_> = aligned.iter().map(|k| k.1).collect();
        let (sp, sq) = (squad_controls(&ps), squad_controls(&qs));
        for (i, want) in b["squad_controls"]
            .as_array()
            .expect("controls")
            .iter()
            .enumerate()
        {
            assert!(
                quat_dist(sp[i], quat(&want["s_p"])) < TOL
                    && quat_dist(sq[i], quat(&want["s_q"])) < TOL,
                "{id}: squad control {i}"
            );
        }
        let (bp, bq) = (
            catmull_rom_bezier_controls(&ps, 1),
            catmull_rom_bezier_controls(&qs, 1),
        );
        for (i, want) in b["catmull_rom_bezier_controls_segment_1"]
            .as_array()
            .expect("controls")
            .iter()
            .enumerate()
        {
            assert!(
                quat_dist(bp[i], quat(&want["b_p"])) < TOL
                    && quat_dist(bq[i], quat(&want["b_q"])) < TOL,
                "{id}: CR Bézier control {i}"
            );
        }
        for s in b["bezier_keys_as_controls_samples"]
            .as_array()
            .expect("samples")
        {
            let t = f(&s["t"]);
            let (p, q) = (bezier_de_casteljau(&ps, t), bezier_de_casteljau(&qs, t));
            assert!(
                pair_dist(p, q, quat(&s["p"]), quat(&s["q"])) < TOL,
                "{id}: Bézier t={t}"
            );
        }
    }
}

#[test]
fn spline_samples() {
    let v = vectors();
    for (b, case) in cases(&v, "spline4") {
        let ks = keys(&b);
        for (field, method) in [
            ("squad_samples", Interpolation::Squad),
            ("catmull_rom_pyramid_samples", Interpolation::CatmullRom),
            ("catmull_rom_bezier_samples", Interpolation::Bezier),
        ] {
            for s in b[field].as_array().expect("samples") {
                let u = f(&s["u"]);
                let got = pair_curve(method, &ks, u);
                let d = pair_dist(got.p(), got.q(), quat(&s["p"]), quat(&s["q"]));
                assert!(d < TOL, "{} {field} u={u}: off by {d:e}", case["id"]);
                assert!(
                    mat_dist(&got.to_mat4(), &mat4(&s["R"])) < TOL,
                    "{} {field} u={u}: matrix",
                    case["id"]
                );
            }
        }
    }
}

#[test]
fn interpolating_methods_pass_through_every_key() {
    let v = vectors();
    for (b, _) in cases(&v, "spline4") {
        let ks = keys(&b);
        for method in [
            Interpolation::Slerp,
            Interpolation::Squad,
            Interpolation::CatmullRom,
            Interpolation::Bezier,
        ] {
            for (i, k) in ks.iter().enumerate() {
                assert!(
                    pair_curve(method, &ks, i as f64).approx_eq(k, 1e-12),
                    "{method:?} misses key {i}"
                );
            }
        }
    }
}
