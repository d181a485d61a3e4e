//! The Meshview and Geomview readers on small files written for the tests (one per format
//! and error case) and on Geomview's own files, copied with their licence: exact counts,
//! coordinates, colours, parts, frames, readings, and errors that name file and line.

use glam::Vec4;
use hyperarc::files::{LoadedMesh, load_mesh_with};
use hyperarc::mesh::{Mesh4, Reading};

fn path(name: &str) -> String {
    format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"))
}

fn load(name: &str) -> LoadedMesh {
    load_mesh_with(&path(name), None).unwrap_or_else(|e| panic!("{name}: {e:#}"))
}

fn error(name: &str) -> String {
    format!("{:#}", load_mesh_with(&path(name), None).expect_err(name))
}

fn counts(l: &LoadedMesh) -> (usize, usize, usize) {
    let m = &l.mesh;
    (m.vertices().len(), m.edges().len(), m.faces().len())
}

#[test]
fn wrapped_4mesh_is_a_torus_and_appearance_blocks_are_skipped() {
    let l = load("oogl/torus-grid.4mesh");
    // 3 × 4 grid wrapped in u and v: 12 vertices, 12 + 12 edges, 12 quads; χ = 0.
    assert_eq!(counts(&l), (12, 24, 12));
    assert_eq!(l.mesh.vertices()[4], Vec4::new(-0.5, 0.866, 0.0, 1.0));
    // The quad at (u, v) = (2, 3) wraps to (0, 0).
    assert!(l.mesh.faces().contains(&vec![11, 9, 0, 2]));
    assert_eq!(l.reading, Some(Reading::FourD));
    assert!(!l.ambiguous, "w varies, so only the 4D reading makes sense");
}

#[test]
fn vertex_colours_become_face_colours() {
    let l = load("oogl/colored.4mesh");
    assert_eq!(counts(&l), (4, 4, 1));
    // The mean of red, green, blue and white.
    assert_eq!(l.mesh.face_colors(), &[[0.5, 0.5, 0.5, 1.0]]);
}

#[test]
fn z_only_mesh_takes_x_and_y_from_the_grid() {
    let l = load("oogl/zonly.mesh");
    assert_eq!(counts(&l), (4, 4, 1));
    assert_eq!(l.mesh.vertices()[1], Vec4::new(1.0, 0.0, 0.25, 0.0));
    assert_eq!(l.mesh.vertices()[2], Vec4::new(0.0, 1.0, 0.75, 0.0));
    assert!(l.notes.iter().any(|n| n.contains("w = 0")));
}

#[test]
fn meshview_4off_with_three_counts_is_4d_with_face_colours() {
    let l = load("oogl/meshview.4off");
    assert_eq!(counts(&l), (5, 6, 2));
    assert_eq!(l.mesh.vertices()[4], Vec4::new(0.5, 0.5, 0.5, -1.0));
    assert_eq!(
        l.mesh.face_colors(),
        &[[1.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0, 1.0]],
        "the front colours"
    );
}

#[test]
fn constant_w_is_ambiguous_and_the_other_reading_divides() {
    let l = load("oogl/homogeneous.off");
    assert!(l.ambiguous);
    assert_eq!(l.reading, Some(Reading::FourD));
    assert_eq!(l.mesh.vertices()[0], Vec4::new(2.0, 0.0, 0.0, 2.0));
    let h = load_mesh_with(&path("oogl/homogeneous.off"), Some(Reading::Homogeneous3D))
        .expect("homogeneous");
    assert_eq!(h.reading, Some(Reading::Homogeneous3D));
    assert!(!h.ambiguous);
    assert_eq!(h.mesh.vertices()[0], Vec4::new(1.0, 0.0, 0.0, 0.0));
    assert_eq!(h.mesh.vertices()[3], Vec4::new(1.0, 1.0, 1.0, 0.0));
    // Geomview's face colour as 0..255 integers.
    assert_eq!(h.mesh.face_colors()[0], [1.0, 128.0 / 255.0, 0.0, 1.0]);
}

#[test]
fn skeletons_polylines_and_homogeneous_and_higher_dimensions() {
    let l = load("oogl/square.skel");
    // 0-1-2-3-0 closes the square; the one-vertex polyline is a point.
    assert_eq!(counts(&l), (5, 4, 0));
    // The polyline's colour (RGB, alpha 1) is each of its edges' colour.
    assert_eq!(l.mesh.edge_colors(), &[[1.0, 0.0, 0.0, 1.0]; 4]);
    let axes = load("geomview/4daxes");
    assert_eq!(axes.mesh.edge_colors()[0], [1.0, 0.0, 0.0, 1.0], "x is red");
    assert_eq!(
        axes.mesh.edge_colors()[1],
        [0.0, 1.0, 0.0, 1.0],
        "y is green"
    );
    let h = load("oogl/homogeneous.skel");
    assert_eq!(h.mesh.vertices()[0], Vec4::new(1.0, 2.0, 3.0, 4.0));
    assert_eq!(h.mesh.vertices()[1], Vec4::new(1.0, 1.0, 1.0, 1.0));
    let f = load("oogl/five.skel");
    assert_eq!(f.mesh.vertices()[0], Vec4::new(1.0, 2.0, 3.0, 4.0));
    assert!(f.notes.iter().any(|n| n.contains("first four")));
}

#[test]
fn dots_lines_and_vect() {
    let d = load("oogl/dots.dot");
    assert_eq!(counts(&d), (3, 0, 0));
    assert_eq!(d.mesh.vertices()[1], Vec4::new(1.0, 0.0, 0.0, 1.0));
    let l = load("oogl/loop.line");
    assert_eq!(counts(&l), (4, 4, 0), "a closed loop of four");
    // Per-vertex colours: each edge the mean of its ends (red and green here).
    assert_eq!(l.mesh.edge_colors()[0], [0.5, 0.5, 0.0, 1.0]);
    let v = load("oogl/vect.vect");
    // A 3-vertex open polyline (2 edges) and a closed 2-vertex one (1 edge).
    assert_eq!(counts(&v), (5, 3, 0));
}

#[test]
fn lists_keep_their_parts() {
    let l = load("oogl/inline.list");
    let names: Vec<&str> = l.mesh.parts().iter().map(|p| p.name.as_str()).collect();
    assert_eq!(names, ["part 1", "part 2", "square.skel"]);
    assert_eq!(counts(&l), (4 + 2 + 5, 4 + 1 + 4, 1));
    let parts = l.mesh.parts();
    assert_eq!(parts[2].vertices, 6..11);
    // Uncoloured parts get distinct colours of their own.
    assert!(parts[0].color.is_some() && parts[0].color != parts[1].color);
    // Hiding the square leaves the others.
    let shown = l.mesh.with_visible_parts(&[true, true, false]);
    assert_eq!(shown.edges().len(), 5);

    let m = load("oogl/meshview.list");
    let names: Vec<&str> = m.mesh.parts().iter().map(|p| p.name.as_str()).collect();
    assert_eq!(names, ["colored.4mesh", "part.4mesh"]);
    // The sub-folder path is relative to the list file.
    assert_eq!(m.mesh.vertices()[4], Vec4::new(0.0, 0.0, 1.0, 0.0));
    // The coloured part keeps its object colour.
    assert_eq!(m.mesh.parts()[0].color, Some([0.2, 0.4, 0.6, 1.0]));
}

#[test]
fn a_list_that_includes_itself_is_an_error_not_a_hang() {
    let e = error("oogl/self.list");
    assert!(e.contains("includes itself"), "{e}");
    assert!(e.contains("self.list"), "{e}");
    let e = error("oogl/loop-a.list");
    assert!(
        e.contains("includes itself") && e.contains("loop-b.list"),
        "{e}"
    );
    let e = error("oogl/missing.list");
    assert!(e.contains("nowhere/absent.4mesh"), "the path tried: {e}");
    assert!(e.contains("line 3"), "{e}");
}

#[test]
fn frames_morph_between_keyframes() {
    let l = load("oogl/morph.frm");
    let m = &l.mesh;
    assert_eq!(m.frames().len(), 3);
    assert_eq!(counts(&l), (4, 4, 1));
    assert_eq!(m.at_frame(0.5).vertices()[3], Vec4::new(1.5, 1.5, 0.0, 0.0));
    assert_eq!(m.at_frame(1.5).vertices()[3], Vec4::new(2.0, 2.0, 0.0, 0.5));
    assert_eq!(m.at_frame(9.0).vertices()[3], Vec4::new(2.0, 2.0, 0.0, 1.0));
    let e = error("oogl/bad-frames.frm");
    assert!(
        e.contains("frame 2 has 5 vertices but frame 1 has 4"),
        "{e}"
    );
}

#[test]
fn geomview_polychora_skeletons_have_their_counts() {
    for (file, v, e) in [
        ("geomview/simplex.skel", 5, 10),
        ("geomview/hypercube.skel", 16, 32),
        ("geomview/orthoplex.skel", 8, 24),
        ("geomview/octaplex.skel", 24, 96),
        ("geomview/dodecaplex.skel", 600, 1200),
        ("geomview/tetraplex.skel", 120, 720),
    ] {
        let l = load(file);
        assert_eq!(counts(&l), (v, e, 0), "{file}");
        // Every edge of a regular polytope has the same length.
        let len = |[a, b]: [u32; 2]| {
            (l.mesh.vertices()[a as usize] - l.mesh.vertices()[b as usize]).length()
        };
        let first = len(l.mesh.edges()[0]);
        assert!(
            l.mesh
                .edges()
                .iter()
                .all(|&e| (len(e) - first).abs() < 1e-3 * first),
            "{file}: unequal edges"
        );
    }
}

#[test]
fn geomview_meshes_and_lists() {
    let f = load("geomview/flattorus");
    assert_eq!(counts(&f), (1600, 3120, 1521));
    // The flat torus lies on the Clifford torus: |x, y| = |z, w| = 1.
    for v in f.mesh.vertices() {
        assert!((v.x.hypot(v.y) - 1.0).abs() < 1e-4 && (v.z.hypot(v.w) - 1.0).abs() < 1e-4);
    }
    let t = load("geomview/demo/tesseract");
    // 96 thin 4MESH squares and a 4VECT of its 16 vertices.
    assert_eq!(t.mesh.parts().len(), 97);
    // Geomview's nMESH 5 is five real coordinates (its docs: only 4nMESH is homogeneous).
    let c = load("geomview/4cube");
    assert!(c.notes.iter().any(|n| n.contains("first four")));
    let p = load("geomview/pluker23col.4d");
    assert_eq!(counts(&p).2, 60 * 20);
    assert!(!p.mesh.face_colors().is_empty());
}

#[test]
fn malformed_files_name_the_file_the_line_and_what_was_expected() {
    let dir = std::env::temp_dir().join(format!("hyperarc-oogl-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let cases: &[(&str, &str, &str)] = &[
        (
            "trunc.4mesh",
            "4MESH\n2 2\n0 0 0 0\n1 0 0 0\n",
            "ends early",
        ),
        ("word.4mesh", "4MESH\n2 2\n0 0 0 zero\n", "line 3"),
        (
            "nan.4mesh",
            "4MESH\n1 2\n0 0 0 NaN\n0 0 0 0\n",
            "not a finite number",
        ),
        ("huge.4mesh", "4MESH\n100000 100000\n", "too large"),
        (
            "range.skel",
            "nSKEL 4\n2 1\n0 0 0 0\n1 1 1 1\n2 0 7\n",
            "refers to vertex 7",
        ),
        ("dim.skel", "nSKEL 0\n1 0\n", "dimension 0"),
        ("hom0.skel", "4nSKEL 4\n1 0\n1 2 3 4 0\n", "infinity"),
        (
            "brace.off",
            "appearance { shading smooth\nOFF\n",
            "never closed",
        ),
        ("nokey.off", "HELLO\n1 2 3\n", "expected an OOGL keyword"),
        ("empty.4mesh", "# nothing\n", "empty"),
        ("frames0.frm", "FRAMES\n0\n", "no frames"),
        (
            "vect.vect",
            "VECT\n1 3 0\n2\n0\n0 0 0\n1 1 1\n",
            "header says 3",
        ),
    ];
    for (name, text, want) in cases {
        let p = dir.join(name);
        std::fs::write(&p, text).expect("write");
        let e = format!(
            "{:#}",
            load_mesh_with(p.to_str().expect("utf-8"), None).expect_err(name)
        );
        assert!(e.contains(want), "{name}: {e:?} lacks {want:?}");
        assert!(e.contains(name), "{name}: {e:?} lacks the file name");
    }
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(1500))]
    /// Mutated and truncated files never panic: they read or give an error.
    #[test]
    fn mutated_files_never_panic(
        which in 0usize..8,
        cut in 0.0f64..1.0,
        edits in proptest::collection::vec((0.0f64..1.0, 0u8..12), 0..6),
    ) {
        let files = [
            "oogl/torus-grid.4mesh", "oogl/colored.4mesh", "oogl/meshview.4off",
            "oogl/square.skel", "oogl/inline.list", "oogl/morph.frm", "oogl/vect.vect",
            "oogl/zonly.mesh",
        ];
        let text = std::fs::read_to_string(path(files[which])).expect("read");
        let mut bytes: Vec<u8> = text.into_bytes();
        let alphabet = b"0-1.e{}<#\n 9";
        for (at, c) in edits {
            if !bytes.is_empty() {
                let i = ((bytes.len() - 1) as f64 * at) as usize;
                bytes[i] = alphabet[c as usize];
            }
        }
        bytes.truncate((bytes.len() as f64 * cut) as usize + 1);
        let text = String::from_utf8_lossy(&bytes);
        let mut resolve = |r: &str, _: &str| -> Result<(String, String), String> {
            if r == "square.skel" {
                Ok(("square".into(), "nSKEL 4\n1 0\n0 0 0 0\n".into()))
            } else {
                Err(format!("cannot read {r}"))
            }
        };
        if let Ok(read) = hyperarc::mesh::parse_oogl("fuzz", &text, None, &mut resolve) {
            // Whatever is accepted is a valid mesh: it rebuilds through the validating
            // constructor unchanged, and its vertices and faces survive a 4OFF round trip.
            let m = &read.mesh;
            let rebuilt = Mesh4::new(m.name(), m.vertices().to_vec(), m.edges().to_vec(), m.faces().to_vec(), m.cells().to_vec())
                .map_err(|e| proptest::test_runner::TestCaseError::fail(format!("accepted an invalid mesh: {e}")))?;
            proptest::prop_assert_eq!(rebuilt.edges(), m.edges());
            if !m.faces().is_empty() {
                let (back, _) = hyperarc::mesh::parse_off4(&hyperarc::mesh::write_4off(&faces_only(m)), "fuzz")
                    .map_err(|e| proptest::test_runner::TestCaseError::fail(format!("accepted, but its 4OFF does not read back: {e}")))?;
                proptest::prop_assert_eq!(back.vertices(), m.vertices());
                proptest::prop_assert_eq!(back.faces(), m.faces());
            }
        }
    }
}

#[test]
fn meshview_suffixes_settle_the_reading() {
    // The same constant-w square: ambiguous as `.off`, plainly 4D as Meshview's `.4mesh`.
    let dir = std::env::temp_dir().join(format!("hyperarc-suffix-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let text = "4MESH\n2 2\n0 0 0 1\n1 0 0 1\n0 1 0 1\n1 1 0 1\n";
    for (name, ambiguous) in [
        ("plane.4mesh", false),
        ("plane.mesh", true),
        ("plane", true),
    ] {
        let p = dir.join(name);
        std::fs::write(&p, text).expect("write");
        let l = load_mesh_with(p.to_str().expect("utf-8"), None).expect(name);
        assert_eq!(l.ambiguous, ambiguous, "{name}");
        assert_eq!(l.reading, Some(Reading::FourD));
    }
}

/// The mesh's vertices and faces alone, with the edges the faces give (what 4OFF keeps).
fn faces_only(m: &Mesh4) -> Mesh4 {
    let mut seen = std::collections::HashSet::new();
    let edges: Vec<[u32; 2]> = m
        .faces()
        .iter()
        .flat_map(|f| hyperarc::mesh::face_edges(f))
        .filter(|&[a, b]| a != b && seen.insert((a.min(b), a.max(b))))
        .collect();
    Mesh4::new(
        m.name(),
        m.vertices().to_vec(),
        edges,
        m.faces().to_vec(),
        Vec::new(),
    )
    .expect("faces of a valid mesh")
}

#[test]
fn mesh_files_are_told_by_their_header() {
    use hyperarc::mesh::looks_like_mesh_header as mesh;
    for head in [
        "4OFF\n16 24 32\n",
        "# Geomview\n\nSKEL\n3 1\n",
        "{ LIST { < a.off } }",
        "nOFF 4\n",
        "5OFF\n",
        "CNMESH\n2 2\n",
        "appearance {shading smooth +keepcolor}\nLIST\nC4MESH\n",
    ] {
        assert!(mesh(head), "{head:?} is a mesh header");
    }
    for head in [
        "",
        "hello, not a mesh",
        "OFFICE memo",
        "# only a comment\n",
        "{\"version\": 1}",
    ] {
        assert!(!mesh(head), "{head:?} is not");
    }
    // Every one of the Geomview samples without an extension reads as a mesh.
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/geomview");
    let mut seen = 0;
    for e in std::fs::read_dir(&dir).expect("samples").flatten() {
        let p = e.path();
        let name = p.file_name().and_then(|n| n.to_str()).unwrap_or("");
        if p.extension().is_none() && p.is_file() && name != "COPYING" {
            let head = hyperarc::files::file_head(&p, 256).expect("readable");
            assert!(mesh(&head), "{} starts {head:?}", p.display());
            seen += 1;
        }
    }
    assert!(seen >= 5, "{seen} samples without an extension");
}
