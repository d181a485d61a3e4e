//! `hyperarc net` through the binary: the tree and the cells as JSON (t = 0 is the mesh's
//! own coordinates, as `mesh export` writes them), the tesseract's flat net as the Dalí
//! cross in a closed STL, 3D OFF and OBJ, and bad values refused with the valid range.

use std::collections::HashMap;
use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_hyperarc"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn json(args: &[&str]) -> serde_json::Value {
    let o = run(args);
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    serde_json::from_slice(&o.stdout).expect("one JSON object")
}

fn refused(args: &[&str], says: &str) {
    let o = run(args);
    assert!(!o.status.success(), "{args:?} should fail");
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains(says), "{args:?}: {err}");
}

#[test]
fn the_json_has_the_tree_and_every_cells_rows() {
    let j = json(&["net", "--mesh", "tesseract", "--fold", "0", "--json"]);
    assert_eq!(j["root"], 0);
    assert_eq!(j["tree"].as_array().expect("tree").len(), 7);
    let cells = j["cells"].as_array().expect("cells");
    assert_eq!(cells.len(), 8);
    for c in cells {
        let ids = c["ids"].as_array().expect("ids");
        let rows = c["vertices"].as_array().expect("vertices");
        assert_eq!(ids.len(), 8, "a cube has 8 corners");
        assert_eq!(rows.len(), ids.len(), "one row per id");
        // Folded, the rows are the tesseract's own vertices (±1 in 4OFF).
        for r in rows {
            for x in r.as_array().expect("a row") {
                assert_eq!(x.as_f64().expect("a number").abs(), 1.0, "{r}");
            }
        }
    }
    // Unfolded, every vertex lies in the root's 3-flat x = −1, and the net spans the
    // Dalí cross's 3 × 3 × 4 edges (edge 2) in y, z and w.
    let flat = json(&["net", "--mesh", "tesseract", "--json"]);
    let rows: Vec<Vec<f64>> = flat["cells"]
        .as_array()
        .expect("cells")
        .iter()
        .flat_map(|c| c["vertices"].as_array().expect("rows").clone())
        .map(|r| {
            r.as_array()
                .expect("a row")
                .iter()
                .map(|x| x.as_f64().expect("x"))
                .collect()
        })
        .collect();
    assert!(
        rows.iter().all(|r| (r[0] + 1.0).abs() < 1e-9),
        "in the root's 3-flat"
    );
    let mut size: Vec<f64> = (1..4)
        .map(|i| {
            let (lo, hi) = rows
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), r| {
                    (lo.min(r[i]), hi.max(r[i]))
                });
            hi - lo
        })
        .collect();
    size.sort_by(f64::total_cmp);
    for (got, want) in size.iter().zip([6.0, 6.0, 8.0]) {
        assert!((got - want).abs() < 1e-9, "size {size:?}");
    }
}

/// The ASCII STL's triangles.
fn stl_triangles(text: &str) -> Vec<[[f64; 3]; 3]> {
    let vs: Vec<[f64; 3]> = text
        .lines()
        .filter_map(|l| l.trim().strip_prefix("vertex "))
        .map(|l| {
            let n: Vec<f64> = l
                .split_whitespace()
                .map(|x| x.parse().expect("a number"))
                .collect();
            [n[0], n[1], n[2]]
        })
        .collect();
    vs.chunks(3).map(|c| [c[0], c[1], c[2]]).collect()
}

#[test]
fn the_tesseracts_flat_net_is_the_dali_cross_as_a_closed_stl() {
    let dir = std::env::temp_dir().join(format!("hyperarc-net-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temp dir");
    let path = dir.join("dali.stl");
    let o = run(&[
        "net",
        "--mesh",
        "tesseract",
        "-o",
        path.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let tris = stl_triangles(&std::fs::read_to_string(&path).expect("the STL"));
    assert_eq!(tris.len(), 8 * 12, "8 cubes of 12 triangles");
    // Closed and wound consistently: every directed edge has its reverse.
    let key = |p: [f64; 3]| p.map(|x| (x * 1e6).round() as i64);
    let mut directed: HashMap<_, i32> = HashMap::new();
    for t in &tris {
        for k in 0..3 {
            let (a, b) = (key(t[k]), key(t[(k + 1) % 3]));
            *directed.entry((a, b)).or_default() += 1;
            *directed.entry((b, a)).or_default() -= 1;
        }
    }
    assert!(
        directed.values().all(|&n| n == 0),
        "every edge is met from both sides"
    );
    // The Dalí cross: a column of four cubes with four more round the second, edge 2.
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for p in tris.iter().flatten() {
        for i in 0..3 {
            lo[i] = lo[i].min(p[i]);
            hi[i] = hi[i].max(p[i]);
        }
    }
    let mut size: Vec<f64> = (0..3).map(|i| hi[i] - lo[i]).collect();
    size.sort_by(f64::total_cmp);
    for (got, want) in size.iter().zip([6.0, 6.0, 8.0]) {
        assert!((got - want).abs() < 1e-6, "size {size:?}");
    }
    // The volume is 8 cubes of 8: signed volumes of the outward triangles.
    let volume: f64 = tris
        .iter()
        .map(|[a, b, c]| {
            let cross = [
                b[1] * c[2] - b[2] * c[1],
                b[2] * c[0] - b[0] * c[2],
                b[0] * c[1] - b[1] * c[0],
            ];
            (a[0] * cross[0] + a[1] * cross[1] + a[2] * cross[2]) / 6.0
        })
        .sum();
    assert!((volume - 64.0).abs() < 1e-6, "volume {volume}, outward");

    let off = dir.join("dali.off");
    let o = run(&[
        "net",
        "--mesh",
        "tesseract",
        "-o",
        off.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success());
    let text = std::fs::read_to_string(&off).expect("the OFF");
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    assert_eq!(lines.next(), Some("OFF"));
    assert_eq!(lines.next(), Some("64 48 0"), "8 cubes' corners and faces");
    let obj = dir.join("dali.obj");
    let o = run(&[
        "net",
        "--mesh",
        "tesseract",
        "-o",
        obj.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success());
    let text = std::fs::read_to_string(&obj).expect("the OBJ");
    assert_eq!(text.lines().filter(|l| l.starts_with("o cell_")).count(), 8);
    assert_eq!(text.lines().filter(|l| l.starts_with("f ")).count(), 48);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_values_are_refused_with_the_range() {
    refused(
        &["net", "--fold", "2"],
        "the fold takes 0 (the polychoron) to 1 (the flat net), got 2",
    );
    refused(&["net", "--fold", "nan"], "");
    refused(
        &["net", "--root", "9"],
        "root cell 9 does not exist: tesseract has cells 0 to 7",
    );
    refused(&["net", "--tries", "0"], "tries 1 to 10000 trees");
    refused(
        &["net", "--mesh", "clifford-torus:8,8"],
        "has no cells, so it has no net",
    );
    refused(&["net", "-o", "net.png"], "name it .obj, .stl or .off");
}

#[test]
fn render_draws_the_net_and_refuses_a_bad_fold() {
    refused(
        &["render", "--view", "net", "--fold", "2", "-o", "x.png"],
        "--fold 2 is outside its range 0..=1",
    );
    refused(
        &[
            "render",
            "--mesh",
            "clifford-torus:8,8",
            "--view",
            "net",
            "-o",
            "x.png",
        ],
        "has no cells, so it has no net",
    );
}

#[test]
fn the_retina_and_the_nets_scene_fields_are_checked_too() {
    refused(
        &["render", "--view", "retina", "--layers", "1", "-o", "x.png"],
        "--layers 1 is outside its range 2..=256",
    );
    refused(
        &["retina", "--points", "nowhere.json", "--grid", "5"],
        "--grid 5 is outside its range 16..=2048",
    );
    let dir = std::env::temp_dir().join(format!("hyperarc-net-scene-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temp dir");
    for (name, text, says) in [
        (
            "fold.json",
            r#"{"version": 1, "net": {"shown": true, "fold": 2}}"#,
            "net.fold 2 is outside its range 0..=1",
        ),
        (
            "layers.json",
            r#"{"version": 1, "retina": {"layers": 9999}}"#,
            "retina.layers 9999 is outside its range 2..=256",
        ),
        (
            "marks.json",
            r#"{"version": 1, "style": {"marks": {"hidden": [-1]}}}"#,
            "not a valid scene file",
        ),
    ] {
        let path = dir.join(name);
        std::fs::write(&path, text).expect("write");
        let out = dir.join("out.png");
        refused(
            &[
                "render",
                "--scene",
                path.to_str().expect("utf-8"),
                "-o",
                out.to_str().expect("utf-8"),
            ],
            says,
        );
        assert!(!out.exists(), "{name}: nothing written");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
