//! 4OFF and nOFF: exact round trips through the exporter, every malformed-file case with
//! its line number, and a fuzz of mutated valid files that must never panic.

use hyperarc::mesh::{self, OffKind, parse_off4, write_4off};
use proptest::prelude::*;

#[test]
fn export_then_read_is_exact() {
    for name in [
        "5-cell",
        "tesseract",
        "24-cell",
        "120-cell",
        "duoprism:5,7",
        "x3x3o3o",
    ] {
        let m = mesh::builtin(name).expect("builtin");
        let text = write_4off(&m);
        let (back, kind) = parse_off4(&text, m.name()).expect("reads back");
        assert_eq!(kind, OffKind::Stella4);
        assert_eq!(
            back.vertices(),
            m.vertices(),
            "{name}: vertices bit for bit"
        );
        assert_eq!(back.faces(), m.faces(), "{name}");
        assert_eq!(back.cells(), m.cells(), "{name}");
        assert_eq!(
            back.edges().len(),
            m.edges().len(),
            "{name}: edges rebuilt from faces"
        );
    }
}

#[test]
fn geomview_noff_with_n_4() {
    // A square in the xw plane and a triangle, written as Geomview writes nOFF.
    let text = "nOFF\n4\n# a comment\n5 2 6\n0 0 0 0\n1 0 0 0\n1 0 0 1\n0 0 0 1\n0.5 1 0 0.5 # apex\n4 0 1 2 3\n3 0 1 4\n";
    let (m, kind) = parse_off4(text, "sample").expect("nOFF");
    assert_eq!(kind, OffKind::GeomviewN4);
    assert_eq!(
        (
            m.vertices().len(),
            m.faces().len(),
            m.edges().len(),
            m.cells().len()
        ),
        (5, 2, 6, 0)
    );
    assert_eq!(m.vertices()[2], glam::Vec4::new(1.0, 0.0, 0.0, 1.0));
    // The dimension may share the keyword's line.
    assert!(parse_off4("nOFF 4\n1 0 0\n1 2 3 4\n", "x").is_ok());
}

#[test]
fn every_bad_file_names_its_line() {
    let good = write_4off(&mesh::tesseract());
    let lines: Vec<&str> = good.lines().collect();
    let truncated = lines[..lines.len() - 3].join("\n");
    let cases: Vec<(&str, String, usize, &str)> = vec![
        ("empty", String::new(), 0, "empty"),
        ("binary", "4OFF\n\u{0}\u{1}\u{2}".into(), 0, "binary"),
        ("wrong keyword", "OFF\n3 1 3\n".into(), 1, "not a 4D OFF"),
        ("not OFF", "hello\n".into(), 1, "keyword"),
        (
            "ambiguous 4OFF",
            "4OFF\n1 0 0\n0 0 0 1\n".into(),
            2,
            "ambiguous",
        ),
        (
            "3D nOFF",
            "nOFF\n3\n1 0 0\n0 0 0\n".into(),
            1,
            "3-dimensional",
        ),
        ("truncated", truncated, 4, "truncated"),
        ("billions", "4OFF\n4000000000 1 1 1\n".into(), 2, "refused"),
        (
            "more promised than present",
            "4OFF\n100 0 0 0\n1 2 3 4\n".into(),
            2,
            "truncated",
        ),
        (
            "extra lines",
            "nOFF 4\n1 0 0\n1 2 3 4\n5 6 7 8\n".into(),
            4,
            "counts disagree",
        ),
        (
            "index out of range",
            "nOFF 4\n3 1 3\n0 0 0 0\n1 0 0 0\n0 1 0 0\n3 0 1 7\n".into(),
            6,
            "out of range",
        ),
        (
            "two-vertex face",
            "nOFF 4\n3 1 0\n0 0 0 0\n1 0 0 0\n0 1 0 0\n2 0 1\n".into(),
            6,
            "at least 3",
        ),
        // One message for OFF and OOGL alike.
        (
            "NaN",
            "nOFF 4\n1 0 0\n0 NaN 0 0\n".into(),
            3,
            "not a finite number",
        ),
        (
            "infinite",
            "nOFF 4\n1 0 0\n0 inf 0 0\n".into(),
            3,
            "not a finite number",
        ),
        (
            "word for a number",
            "nOFF 4\n1 0 0\n0 zero 0 0\n".into(),
            3,
            "expected a number",
        ),
        (
            "three coordinates",
            "nOFF 4\n1 0 0\n0 0 0\n".into(),
            3,
            "vertex 0 has 3 numbers; a 4D OFF vertex has exactly 4 coordinates",
        ),
        (
            "five coordinates",
            "nOFF 4\n1 0 0\n0 0 0 0 7\n".into(),
            3,
            "vertex 0 has 5 numbers; a 4D OFF vertex has exactly 4",
        ),
        (
            "a thousand coordinates",
            format!("nOFF 4\n1 0 0\n{}\n", vec!["0"; 1000].join(" ")),
            3,
            "vertex 0 has 1000 numbers",
        ),
        (
            "a cell of one face",
            "4OFF\n4 4 6 1\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n3 0 1 2\n3 0 1 3\n3 0 2 3\n3 1 2 3\n1 0\n".into(),
            11,
            "cell 0 has 1 face; a cell (a polyhedron) has at least 4",
        ),
        (
            "a repeated face",
            "4OFF\n4 4 6 1\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n3 0 1 2\n3 0 1 3\n3 0 2 3\n3 1 2 3\n4 0 1 2 2\n".into(),
            11,
            "cell 0 lists face 2 twice",
        ),
        (
            "a cell that does not close",
            "4OFF\n5 5 0 1\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n1 1 1 0\n3 0 1 2\n3 0 1 3\n3 0 2 3\n3 1 2 4\n3 0 1 4\n4 0 1 2 3\n".into(),
            13,
            "cell 0 does not close: its edge 1–3 is on 1 of its faces, not 2",
        ),
        (
            "short face",
            "nOFF 4\n3 1 0\n0 0 0 0\n1 0 0 0\n0 1 0 0\n4 0 1 2\n".into(),
            6,
            "lists 3",
        ),
        (
            "wrong edge count",
            "nOFF 4\n3 1 9\n0 0 0 0\n1 0 0 0\n0 1 0 0\n3 0 1 2\n".into(),
            2,
            "edges",
        ),
        (
            "cell index out of range",
            "4OFF\n3 1 3 1\n0 0 0 0\n1 0 0 0\n0 1 0 0\n3 0 1 2\n1 5\n".into(),
            7,
            "out of range",
        ),
    ];
    for (what, text, line, needle) in cases {
        let e = parse_off4(&text, "t")
            .err()
            .unwrap_or_else(|| panic!("{what}: accepted"));
        assert!(e.message.contains(needle), "{what}: {e}");
        if line > 0 {
            assert_eq!(e.line, line, "{what}: {e}");
        }
    }
}

fn mutate(text: &str, ops: &[(u8, usize, char)]) -> String {
    let mut chars: Vec<char> = text.chars().collect();
    for &(op, at, c) in ops {
        if chars.is_empty() {
            chars.push(c);
            continue;
        }
        let at = at % chars.len();
        match op % 4 {
            0 => chars[at] = c,
            1 => chars.insert(at, c),
            2 => {
                chars.remove(at);
            }
            _ => chars.truncate(at),
        }
    }
    chars.into_iter().collect()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]
    /// A fuzz over mutated valid files: never a panic, and whatever is accepted writes out
    /// and reads back as the same mesh.
    #[test]
    fn mutated_files_never_panic(ops in prop::collection::vec((any::<u8>(), any::<usize>(), prop::sample::select(vec!['0', '1', '9', '-', '.', ' ', '\n', '#', 'e', 'x', 'N', '\u{0}'])), 1..12)) {
        for base in [write_4off(&mesh::builtin("5-cell").expect("5-cell")), "nOFF 4\n3 1 3\n0 0 0 0\n1 0 0 0\n0 1 0 0\n3 0 1 2\n".to_owned()] {
            if let Ok((m, _)) = parse_off4(&mutate(&base, &ops), "fuzz") {
                let (back, _) = parse_off4(&write_4off(&m), "fuzz")
                    .map_err(|e| TestCaseError::fail(format!("accepted, but its 4OFF does not read back: {e}")))?;
                prop_assert_eq!(back.vertices(), m.vertices());
                prop_assert_eq!(back.edges(), m.edges());
                prop_assert_eq!(back.faces(), m.faces());
                prop_assert_eq!(back.cells(), m.cells());
                prop_assert_eq!(back.face_colors(), m.face_colors());
                prop_assert_eq!(back.cell_colors(), m.cell_colors());
            }
        }
    }
}

#[test]
fn face_colours_are_kept() {
    let text =
        "nOFF 4\n4 2 0\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n3 0 1 2 1 0 0\n3 0 2 3 0 255 0 255\n";
    let (m, _) = parse_off4(text, "coloured").expect("reads");
    assert_eq!(
        m.face_colors(),
        &[[1.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 1.0]]
    );
    let (plain, _) = parse_off4(
        "nOFF 4\n3 1 3\n0 0 0 0\n1 0 0 0\n0 1 0 0\n3 0 1 2\n",
        "plain",
    )
    .expect("reads");
    assert!(plain.face_colors().is_empty());
    // And they survive export.
    let (back, _) = parse_off4(&write_4off(&m), "again").expect("reads");
    assert_eq!(back.face_colors(), m.face_colors());
}

#[test]
fn cell_and_vertex_colours_are_validated_and_kept() {
    let text = "4OFF\n4 4 6 1\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n3 0 1 2\n3 0 1 3\n3 0 2 3\n3 1 2 3\n4 0 1 2 3 0.5 0.5 1\n";
    let (m, _) = parse_off4(text, "c").expect("reads");
    assert_eq!(m.cell_colors(), &[[0.5, 0.5, 1.0, 1.0]]);
    let (back, _) = parse_off4(&write_4off(&m), "again").expect("reads");
    assert_eq!(back.cell_colors(), m.cell_colors());
    assert!(
        parse_off4(
            "4OFF\n4 4 6 1\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n3 0 1 2\n3 0 1 3\n3 0 2 3\n3 1 2 3\n4 0 1 2 3 -1 0 0\n",
            "bad"
        )
        .is_err(),
        "negative colour"
    );
    let t = mesh::tesseract();
    assert!(
        t.clone()
            .with_vertex_colors(vec![[1.0, 0.0, 0.0, 1.0]; 16])
            .is_ok()
    );
    assert!(
        t.clone().with_vertex_colors(vec![[1.0; 4]; 3]).is_err(),
        "wrong count"
    );
    assert!(
        t.with_cell_colors(vec![[2.0, 0.0, 0.0, 1.0]; 8]).is_err(),
        "out of range"
    );
}

/// Cell types travel as comments other readers skip; ours reads them back and checks
/// them: a type out of range, a misnumbered name or a wrong count names the problem.
#[test]
fn cell_types_are_kept_as_comments_and_checked() {
    let m = mesh::builtin("x5o3o3x").expect("runcinated 120-cell");
    let text = write_4off(&m);
    assert_eq!(m.cell_type_names(), ["o3o3x", "x2o3x", "x5o2x", "x5o3o"]);
    assert!(text.contains("# cell-type 3 x5o3o\n"));
    let (back, _) = parse_off4(&text, "back").expect("reads");
    assert!(!back.self_intersecting(), "a convex form is not marked");
    assert_eq!(back.cell_type_names(), m.cell_type_names());
    let types = |m: &mesh::Mesh4| {
        (0..m.cells().len())
            .map(|c| m.cell_type(c))
            .collect::<Vec<_>>()
    };
    assert_eq!(types(&back), types(&m));
    // A file without the comments still reads, with no types.
    let bare: String = text
        .lines()
        .filter(|l| !l.starts_with("# cell-type"))
        .map(|l| format!("{l}\n"))
        .collect();
    assert!(
        parse_off4(&bare, "bare")
            .expect("reads")
            .0
            .cell_type_names()
            .is_empty()
    );
    let cell_line = "4 0 1 2 3\n";
    let base =
        "4OFF\n4 4 6 1\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n3 0 1 2\n3 0 1 3\n3 0 2 3\n3 1 2 3\n";
    for (comments, why) in [
        (
            "# cell-type 0 tetrahedron\n# cell-types 1\n",
            "cell type \"1\" is not named: only type 0 is named above it",
        ),
        ("# cell-types 0\n", "no cell type is named above it"),
        ("# cell-type 1 a\n# cell-types 0\n", "0 was expected"),
        (
            "# cell-type 0 a\n# cell-types 0 0\n",
            "more cell types than the 1 cells",
        ),
        ("# cell-type 0 a\n", "0 cell types for 1 cells"),
        ("# cell-type 0 a\n# cell-types x\n", "\"x\" is not named"),
        // Names are checked against the geometry.
        (
            "# cell-type 0 banana\n# cell-types 0\n",
            "named \"banana\", which is no cell name Hyperarc knows",
        ),
        (
            "# cell-type 0 x5x3o\n# cell-types 0\n",
            "cell 0 is typed 0 (x5x3o), which has 60 vertices, 20 3-gons and 12 10-gons, but \
             the cell has 4 vertices, 4 3-gons",
        ),
        (
            "# cell-type 0 cube\n# cell-types 0\n",
            "which has 8 vertices, 6 4-gons",
        ),
    ] {
        let text = format!("{base}{comments}{cell_line}");
        let err = parse_off4(&text, "bad").expect_err(comments).to_string();
        assert!(err.contains(why), "{comments:?}: {err}");
    }
    for name in ["tetrahedron", "x3o3o", "o3o3x"] {
        let ok = format!("{base}# cell-type 0 {name}\n# cell-types 0\n{cell_line}");
        let (m, _) = parse_off4(&ok, "ok").expect("reads");
        assert_eq!(m.cell_type_names(), [name]);
    }
}

/// `m` written as `format` and read back through the one reader every file goes through,
/// or the export's refusal.
fn through(m: &mesh::Mesh4, format: mesh::MeshFormat) -> Result<mesh::Mesh4, String> {
    let text = format.write(m).map_err(|e| e.to_string())?;
    let file = match format {
        mesh::MeshFormat::Off4 => "back.4off",
        mesh::MeshFormat::Skel4 => "back.skel",
    };
    let mut no_includes =
        |_: &str, _: &str| -> Result<(String, String), String> { Err("no includes".into()) };
    let read = mesh::read(&text, file, None, &mut no_includes)
        .unwrap_or_else(|e| panic!("{} as {format:?} does not read back: {e}", m.name()));
    Ok(read.mesh)
}

/// Everything an export keeps, compared exactly (the writer prints floats in their
/// shortest round-trip form).
fn assert_same(a: &mesh::Mesh4, b: &mesh::Mesh4, what: &str) {
    assert_eq!(a.vertices(), b.vertices(), "{what}: vertices");
    assert_eq!(a.faces(), b.faces(), "{what}: faces");
    assert_eq!(a.cells(), b.cells(), "{what}: cells");
    let set = |m: &mesh::Mesh4| {
        m.edges()
            .iter()
            .map(|&[x, y]| (x.min(y), x.max(y)))
            .collect::<std::collections::BTreeSet<_>>()
    };
    assert_eq!(set(a), set(b), "{what}: edges");
    assert_eq!(a.face_colors(), b.face_colors(), "{what}: face colours");
    assert_eq!(a.cell_colors(), b.cell_colors(), "{what}: cell colours");
    assert_eq!(
        a.cell_type_names(),
        b.cell_type_names(),
        "{what}: cell types"
    );
}

/// Each mesh goes through each format: it reads back the same, or the export is refused
/// naming the format that holds it. At least one format holds every mesh.
fn round_trips_or_refuses(m: &mesh::Mesh4) {
    let mut held = 0;
    for format in [mesh::MeshFormat::Off4, mesh::MeshFormat::Skel4] {
        match through(m, format) {
            Ok(back) => {
                assert_same(m, &back, &format!("{} as {format:?}", m.name()));
                held += 1;
            }
            Err(e) => assert!(
                e.contains("export it as .skel") || e.contains("export it as .4off"),
                "{}: {e}",
                m.name()
            ),
        }
    }
    assert_eq!(held, 1, "{}: exactly one format holds it", m.name());
}

#[test]
fn every_built_in_mesh_exports_to_a_format_that_reads_back() {
    let names: Vec<&str> = mesh::builtin_names()
        .chain(mesh::BOWERS_NAMES.iter().map(|(n, _)| *n))
        .collect();
    for name in names {
        let m = mesh::builtin(name).unwrap_or_else(|e| panic!("{name}: {e}"));
        round_trips_or_refuses(&m);
    }
}

#[test]
fn edge_only_meshes_go_to_skel_and_4off_refuses_them_by_name() {
    let knot = mesh::builtin("torus-knot:2,3").expect("knot");
    let e = mesh::MeshFormat::Off4
        .write(&knot)
        .expect_err("4OFF cannot hold it");
    assert!(
        e.to_string()
            .contains("lie on no face, and 4OFF keeps only the edges of faces; export it as .skel"),
        "{e}"
    );
    let back = through(&knot, mesh::MeshFormat::Skel4).expect("SKEL holds it");
    assert_eq!(back.edges().len(), knot.edges().len());
    let cube = mesh::builtin("tesseract").expect("tesseract");
    let e = mesh::MeshFormat::Skel4
        .write(&cube)
        .expect_err("SKEL has no faces");
    assert!(
        e.to_string()
            .contains("it has 24 faces, and SKEL holds only edges"),
        "{e}"
    );
    for bad in ["x.stl", "x", "x.obj"] {
        let e = mesh::MeshFormat::from_path(std::path::Path::new(bad)).expect_err(bad);
        assert!(
            e.to_string().contains("names no 4D mesh format: use .4off"),
            "{e}"
        );
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// The mesh families, over their parameters.
    #[test]
    fn every_family_round_trips(kind in 0usize..5, a in 3u32..9, b in 3u32..9, ring in 1u8..16) {
        let name = match kind {
            0 => format!("duoprism:{a},{b}"),
            1 => format!("clifford-torus:{a},{b}"),
            2 => format!("torus-knot:{},{}", a, if (a + 1) % 2 == 0 { a + 2 } else { a + 1 }),
            3 => format!("hopf:grid,{}", a.min(5)),
            _ => {
                let n = |bit: u8| if ring & bit != 0 { 'x' } else { 'o' };
                let family = ["3o3o3", "4o3o3", "3o4o3", "5o3o3"][(a % 4) as usize];
                let marks: Vec<char> = family.chars().filter(|c| c.is_ascii_digit()).collect();
                format!("{}{}{}{}{}{}{}", n(1), marks[0], n(2), marks[1], n(4), marks[2], n(8))
            }
        };
        let m = match mesh::builtin(&name) {
            Ok(m) => m,
            // Some parameters are refused by the builder (with a message): nothing to export.
            Err(e) => { prop_assert!(!e.to_string().is_empty()); return Ok(()); }
        };
        round_trips_or_refuses(&m);
    }
}
