//! `hyperarc slice` through the binary: the counts as JSON, an empty section said plainly,
//! the section written as closed OFF, OBJ and STL models, and bad input refused.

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
    serde_json::from_slice(&o.stdout).expect("JSON")
}

#[test]
fn counts_as_json() {
    let cube = json(&["slice", "--mesh", "tesseract", "--offset", "0", "--json"]);
    assert_eq!(cube["vertices"], 8);
    assert_eq!(cube["edges"], 12);
    assert_eq!(cube["faces"], 6);
    assert_eq!(cube["empty"], false);
    let none = json(&["slice", "--mesh", "tesseract", "--offset", "2", "--json"]);
    assert_eq!(
        (none["vertices"].as_u64(), none["faces"].as_u64()),
        (Some(0), Some(0))
    );
    assert_eq!(none["empty"], true);
    let o = run(&["slice", "--mesh", "tesseract", "--offset", "2"]);
    assert!(o.status.success());
    assert!(String::from_utf8_lossy(&o.stdout).contains("misses"));
}

/// Each undirected edge of the faces in exactly two faces, and V − E + F = 2.
fn closed(faces: &[Vec<usize>], vertices: usize) {
    let mut uses: HashMap<(usize, usize), usize> = HashMap::new();
    for f in faces {
        for k in 0..f.len() {
            let (a, b) = (f[k], f[(k + 1) % f.len()]);
            *uses.entry((a.min(b), a.max(b))).or_default() += 1;
        }
    }
    assert!(uses.values().all(|&n| n == 2), "every edge in two faces");
    assert_eq!(
        vertices as i64 - uses.len() as i64 + faces.len() as i64,
        2,
        "Euler"
    );
}

#[test]
fn the_section_as_closed_off_obj_and_stl() {
    let dir = std::env::temp_dir().join(format!("hyperarc-cli-slice-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let args = [
        "slice", "--mesh", "24-cell", "--plane", "xw", "--angle", "30", "--plane", "yz", "--angle",
        "20", "--offset", "0.2",
    ];
    let counts = json(&[&args[..], &["--json"]].concat());
    let (v, f) = (
        counts["vertices"].as_u64().expect("v") as usize,
        counts["faces"].as_u64().expect("f") as usize,
    );
    // OFF: the counts line, then vertices and faces (with colours).
    let off = dir.join("s.off");
    assert!(
        run(&[&args[..], &["-o", off.to_str().expect("utf-8")]].concat())
            .status
            .success()
    );
    let text = std::fs::read_to_string(&off).expect("off");
    let lines: Vec<&str> = text.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!(lines[0], "OFF");
    let header: Vec<usize> = lines[1]
        .split_whitespace()
        .map(|t| t.parse().expect("count"))
        .collect();
    assert_eq!(&header[..2], &[v, f]);
    let faces: Vec<Vec<usize>> = lines[2 + v..2 + v + f]
        .iter()
        .map(|l| {
            let t: Vec<&str> = l.split_whitespace().collect();
            let n: usize = t[0].parse().expect("n");
            assert_eq!(t.len(), 1 + n + 4, "indices and an RGBA colour");
            t[1..=n].iter().map(|x| x.parse().expect("index")).collect()
        })
        .collect();
    closed(&faces, v);
    // OBJ: 1-based faces over the same vertices.
    let obj = dir.join("s.obj");
    assert!(
        run(&[&args[..], &["-o", obj.to_str().expect("utf-8")]].concat())
            .status
            .success()
    );
    let text = std::fs::read_to_string(&obj).expect("obj");
    assert_eq!(text.lines().filter(|l| l.starts_with("v ")).count(), v);
    let faces: Vec<Vec<usize>> = text
        .lines()
        .filter_map(|l| l.strip_prefix("f "))
        .map(|l| {
            l.split_whitespace()
                .map(|x| x.parse::<usize>().expect("index") - 1)
                .collect()
        })
        .collect();
    assert_eq!(faces.len(), f);
    closed(&faces, v);
    // STL: triangles whose edges, matched by position, each lie in two triangles.
    let stl = dir.join("s.stl");
    assert!(
        run(&[&args[..], &["-o", stl.to_str().expect("utf-8")]].concat())
            .status
            .success()
    );
    let text = std::fs::read_to_string(&stl).expect("stl");
    let verts: Vec<String> = text
        .lines()
        .filter_map(|l| l.trim().strip_prefix("vertex "))
        .map(|s| {
            s.split_whitespace()
                .map(|x| format!("{:.5}", x.parse::<f64>().expect("num")))
                .collect::<Vec<_>>()
                .join(" ")
        })
        .collect();
    assert_eq!(verts.len() % 3, 0);
    let mut ids: HashMap<String, usize> = HashMap::new();
    let tris: Vec<Vec<usize>> = verts
        .chunks(3)
        .map(|t| {
            t.iter()
                .map(|p| {
                    let n = ids.len();
                    *ids.entry(p.clone()).or_insert(n)
                })
                .collect()
        })
        .collect();
    closed(&tris, ids.len());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_input_is_refused() {
    let dir = std::env::temp_dir().join(format!("hyperarc-cli-slice-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let ply = dir.join("s.ply");
    let none = dir.join("none.stl");
    for (args, needle) in [
        (vec!["slice", "--offset", "NaN"], "not a finite number"),
        (vec!["slice", "--offset", "inf"], "not a finite number"),
        (
            vec![
                "slice", "--offset", "0", "--p", "0", "0", "0", "0", "--q", "1", "0", "0", "0",
            ],
            "quaternion",
        ),
        (
            vec!["slice", "--offset", "0", "-o", ply.to_str().expect("utf-8")],
            ".off, .obj or .stl",
        ),
        (
            vec![
                "slice",
                "--offset",
                "3",
                "-o",
                none.to_str().expect("utf-8"),
            ],
            "no faces",
        ),
        (
            vec!["slice", "--mesh", "no-such", "--offset", "0"],
            "unknown mesh",
        ),
    ] {
        let o = run(&args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
    }
    assert!(!ply.exists() && !none.exists());
    let _ = std::fs::remove_dir_all(&dir);
}
