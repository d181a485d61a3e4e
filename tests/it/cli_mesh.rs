//! `hyperarc mesh info|export` and `render --mesh` with names, diagrams, products and files.

use crate::common;

use std::process::Command;

fn hyperarc(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_hyperarc"))
        .args(args)
        .output()
        .expect("runs")
}

fn info(mesh: &str) -> serde_json::Value {
    let o = hyperarc(&["mesh", "info", mesh, "--json"]);
    assert!(
        o.status.success(),
        "{mesh}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    serde_json::from_slice(&o.stdout).expect("one JSON object")
}

#[test]
fn info_counts_for_names_diagrams_products_and_files() {
    for (mesh, v, e, f, c) in [
        ("120-cell", 600, 1200, 720, 120),
        ("o5o3o3x", 120, 720, 1200, 600),
        ("x5x3x3x", 14400, 28800, 17040, 2640),
        ("duoprism:5,7", 35, 70, 47, 12),
    ] {
        let j = info(mesh);
        assert_eq!(
            [&j["vertices"], &j["edges"], &j["faces"], &j["cells"]],
            [v, e, f, c].map(serde_json::Value::from).each_ref(),
            "{mesh}"
        );
        assert_eq!(j["euler_characteristic"], 0);
    }
    // The committed samples were written by the exporter.
    let j = info(concat!(env!("CARGO_MANIFEST_DIR"), "/assets/24-cell.4off"));
    assert_eq!(
        (j["vertices"].as_u64(), j["cells"].as_u64()),
        (Some(24), Some(24))
    );
}

#[test]
fn export_writes_a_file_that_reads_back() {
    let out = std::env::temp_dir().join(format!("hyperarc-export-{}.4off", std::process::id()));
    let o = hyperarc(&[
        "mesh",
        "export",
        "x3x3o3o",
        "-o",
        out.to_str().expect("path"),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let j = info(out.to_str().expect("path"));
    assert_eq!(
        (
            j["vertices"].as_u64(),
            j["faces"].as_u64(),
            j["cells"].as_u64()
        ),
        (Some(20), Some(30), Some(10))
    );
}

#[test]
fn bad_meshes_fail_with_a_message() {
    let bad = std::env::temp_dir().join(format!("hyperarc-bad-{}.4off", std::process::id()));
    std::fs::write(&bad, "4OFF\n2 0 0 0\n1 2 3\n4 5 6 7\n").expect("write");
    for (mesh, needle) in [
        ("dodecahedron-ish", "unknown mesh"),
        ("x6o3o3o", "bad diagram"),
        ("duoprism:2,2", "at least 3"),
        ("/nonexistent/a.4off", "cannot read"),
        (bad.to_str().expect("path"), "line 3"),
    ] {
        let o = hyperarc(&["mesh", "info", mesh]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(
            !o.status.success() && err.contains(needle) && !err.contains("panicked"),
            "{mesh}: {err}"
        );
    }
}

#[test]
fn render_takes_the_same_names_and_files() {
    if common::gpu::gpu_or_skip("render_takes_the_same_names_and_files").is_none() {
        return;
    }
    for mesh in [
        "600-cell",
        "duoprism:4,9",
        concat!(env!("CARGO_MANIFEST_DIR"), "/assets/24-cell.4off"),
    ] {
        let out = std::env::temp_dir().join(format!(
            "hyperarc-mesh-render-{}-{}.png",
            std::process::id(),
            mesh.len()
        ));
        let o = hyperarc(&[
            "render",
            "--mesh",
            mesh,
            "--width",
            "160",
            "--height",
            "120",
            "-o",
            out.to_str().expect("path"),
        ]);
        assert!(
            o.status.success(),
            "{mesh}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        let img = image::open(&out).expect("png").to_rgba8();
        let bg = img.get_pixel(0, 0).0;
        assert!(
            img.pixels().filter(|p| p.0 != bg).count() > 500,
            "{mesh} is drawn"
        );
    }
}

#[test]
fn info_and_render_read_meshview_and_geomview_files() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/");
    let skel = info(&format!("{dir}geomview/dodecaplex.skel"));
    assert_eq!(
        (skel["vertices"].as_u64(), skel["edges"].as_u64()),
        (Some(600), Some(1200))
    );
    let list = info(&format!("{dir}oogl/inline.list"));
    assert_eq!(list["parts"].as_array().map(Vec::len), Some(3));
    let frames = info(&format!("{dir}oogl/morph.frm"));
    assert_eq!(frames["frames"].as_u64(), Some(3));
    let amb = info(&format!("{dir}oogl/homogeneous.off"));
    assert_eq!(amb["reading"].as_str(), Some("4d"));
    assert_eq!(amb["ambiguous"].as_bool(), Some(true));
    let o = hyperarc(&[
        "mesh",
        "info",
        &format!("{dir}oogl/homogeneous.off"),
        "--json",
        "--reading",
        "homogeneous",
    ]);
    let h: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
    assert_eq!(h["reading"].as_str(), Some("homogeneous"));
    assert!((h["circumradius"].as_f64().expect("r") - 3f64.sqrt()).abs() < 1e-6);
    // A missing file in a list names the path tried, and fails cleanly.
    let o = hyperarc(&["mesh", "info", &format!("{dir}oogl/missing.list")]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("nowhere/absent.4mesh"));
    if common::gpu::gpu_or_skip("info_and_render_read_meshview_and_geomview_files").is_none() {
        return;
    }
    let out = std::env::temp_dir().join(format!("hyperarc-flattorus-{}.png", std::process::id()));
    let o = hyperarc(&[
        "render",
        "--mesh",
        &format!("{dir}geomview/flattorus"),
        "--width",
        "160",
        "--height",
        "100",
        "-o",
        out.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(
        image::open(&out).expect("png").to_rgba8().dimensions(),
        (160, 100)
    );
}

/// `bench --library` times every form of the library: one row each, in library order, with
/// the form's own counts (timings are not checked).
#[test]
fn bench_library_has_a_row_for_every_form() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_hyperarc"))
        .args(["bench", "--library"])
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).expect("utf-8");
    let rows: Vec<&str> = text.lines().skip(2).collect();
    let lib = hyperarc::mesh::library();
    assert_eq!(rows.len(), lib.len(), "{text}");
    for (row, e) in rows.iter().zip(&lib) {
        let m = hyperarc::mesh::builtin(&e.name).expect("builds");
        let counts = format!(
            "| {} | {} | {}, {}, {}, {} |",
            e.family,
            e.name,
            m.vertices().len(),
            m.edges().len(),
            m.faces().len(),
            m.cells().len()
        );
        assert!(row.starts_with(&counts), "{row} vs {counts}");
        let ms: f64 = row
            .trim_end_matches(" |")
            .rsplit("| ")
            .next()
            .and_then(|t| t.parse().ok())
            .unwrap_or(-1.0);
        assert!(ms >= 0.0, "a time in {row}");
    }
}
