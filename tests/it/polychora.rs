//! Wythoff's construction: exact element counts of the regular polychora and the
//! omnitruncated 120-cell, Euler's V − E + F − C = 0 for every ringing of A4, B4, F4 and
//! H4, and the geometry of the result (equal edges, planar faces, vertices on a sphere).

use crate::common;

use hyperarc::mesh::{self, Diagram, Mesh4, wythoff};

fn counts(m: &Mesh4) -> (usize, usize, usize, usize) {
    (
        m.vertices().len(),
        m.edges().len(),
        m.faces().len(),
        m.cells().len(),
    )
}

/// Euler's V − E + F − C = 0, and the geometry of `common::polytope`: edges all of
/// length 2, one circumsphere, flat faces closed by edges, every cell closed.
fn assert_uniform(text: &str, m: &Mesh4) {
    let (v, e, f, c) = counts(m);
    assert_eq!(
        v as i64 - e as i64 + f as i64 - c as i64,
        0,
        "{text}: Euler ({v}, {e}, {f}, {c})"
    );
    common::polytope::assert_geometry(text, m);
}

#[test]
fn the_six_regular_polychora() {
    for (name, want) in [
        ("5-cell", (5, 10, 10, 5)),
        ("tesseract", (16, 32, 24, 8)),
        ("16-cell", (8, 24, 32, 16)),
        ("24-cell", (24, 96, 96, 24)),
        ("120-cell", (600, 1200, 720, 120)),
        ("600-cell", (120, 720, 1200, 600)),
    ] {
        let m = mesh::builtin(name).expect("builtin");
        assert_eq!(counts(&m), want, "{name}");
    }
    // The Wythoff tesseract agrees with the hand-built one.
    assert_eq!(
        counts(&wythoff(&Diagram::parse("x4o3o3o").expect("diagram")).expect("mesh")),
        (16, 32, 24, 8)
    );
}

#[test]
fn omnitruncated_120_cell() {
    let m = mesh::builtin("x5x3x3x").expect("diagram");
    assert_eq!(counts(&m), (14400, 28800, 17040, 2640));
}

#[test]
fn every_ringing_of_a4_b4_f4_h4_satisfies_euler_and_is_uniform() {
    let mut built = 0;
    for branches in ["333", "433", "343", "533"] {
        for mask in 1u32..16 {
            let node = |i: u32| if mask >> i & 1 == 1 { 'x' } else { 'o' };
            let b: Vec<char> = branches.chars().collect();
            let text = format!(
                "{}{}{}{}{}{}{}",
                node(0),
                b[0],
                node(1),
                b[1],
                node(2),
                b[2],
                node(3)
            );
            let m = mesh::builtin(&text).unwrap_or_else(|e| panic!("{text}: {e}"));
            assert_uniform(&text, &m);
            built += 1;
        }
    }
    assert_eq!(built, 60);
}

#[test]
fn bad_diagrams_are_errors() {
    for bad in [
        "x4o3o", "x6o3o3o", "o3o3o3o", "x3q3o3o", "x5o3o5o", "x4o4o3o", "",
    ] {
        assert!(mesh::builtin(bad).is_err(), "{bad:?} should be refused");
    }
}

#[test]
fn duoprisms_and_platonic_prisms() {
    for (p, q) in [(3, 3), (5, 7), (4, 4), (3, 12)] {
        let m = mesh::builtin(&format!("duoprism:{p},{q}")).expect("duoprism");
        assert_eq!(
            counts(&m),
            (p * q, 2 * p * q, p + q + p * q, p + q),
            "{p},{q}"
        );
        for &[a, b] in m.edges() {
            let len = (m.vertices()[a as usize] - m.vertices()[b as usize]).length();
            assert!((len - 1.0).abs() < 1e-5, "uniform: edge {len}");
        }
    }
    for (name, want) in [
        ("tetrahedral-prism", (8, 16, 14, 6)),
        ("cubic-prism", (16, 32, 24, 8)),
        ("octahedral-prism", (12, 30, 28, 10)),
        ("dodecahedral-prism", (40, 80, 54, 14)),
        ("icosahedral-prism", (24, 72, 70, 22)),
    ] {
        assert_eq!(counts(&mesh::builtin(name).expect("prism")), want, "{name}");
    }
    for bad in [
        "duoprism:2,5",
        "duoprism:5",
        "duoprism:a,b",
        "duoprism:100000,100000",
        "torus-knot:0,3",
        "hopf:spiral,3",
    ] {
        assert!(mesh::builtin(bad).is_err(), "{bad}");
    }
}

#[test]
fn surfaces_on_the_three_sphere() {
    let t = mesh::builtin("clifford-torus:12,20").expect("torus");
    assert_eq!(counts(&t), (240, 480, 240, 0));
    for v in t.vertices() {
        assert!((v.length() - 1.0).abs() < 1e-6);
        // The Clifford torus: |(x, y)| = |(z, w)| = 1/√2.
        assert!((v.truncate().truncate().length() - std::f32::consts::FRAC_1_SQRT_2).abs() < 1e-6);
    }
    let k = mesh::builtin("torus-knot:2,3").expect("knot");
    assert!(k.vertices().iter().all(|v| {
        (glam::Vec2::new(v.z, v.w).length() - std::f32::consts::FRAC_1_SQRT_2).abs() < 1e-6
    }));
    assert_eq!(k.edges().len(), k.vertices().len(), "a closed loop");
    // Each Hopf fibre is a great circle whose points all map to one base point.
    let h = mesh::hopf_fibration(
        mesh::HopfBase::Latitude {
            latitude: 0.3,
            count: 5,
        },
        40,
    )
    .expect("hopf");
    assert_eq!(counts(&h), (200, 200, 0, 0));
    for fibre in h.vertices().chunks(40) {
        let hopf = |v: &glam::Vec4| {
            let q = glam::Quat::from_xyzw(v.x, v.y, v.z, v.w);
            q * glam::Vec3::X
        };
        let base = hopf(&fibre[0]);
        assert!(
            (base.z - 0.3f32.sin()).abs() < 1e-5,
            "over the circle of latitude"
        );
        for v in fibre {
            assert!((v.length() - 1.0).abs() < 1e-5);
            assert!(
                (hopf(v) - base).length() < 1e-5,
                "one fibre, one base point"
            );
        }
    }
}

/// Every ringing of the branched D4 diagram, in the virtual-node notation, against the
/// published counts of the forms it repeats from B4 and F4 (each is uniform, and named).
#[test]
fn every_ringing_of_d4_has_the_published_counts() {
    for (text, want, name) in [
        ("x3o3o *b3o", (8, 24, 32, 16), "16-cell"),
        ("o3x3o *b3o", (24, 96, 96, 24), "24-cell"),
        ("x3x3o *b3o", (48, 120, 96, 24), "truncated 16-cell"),
        ("x3o3x *b3o", (32, 96, 88, 24), "rectified tesseract"),
        ("x3x3x *b3o", (96, 192, 120, 24), "bitruncated tesseract"),
        ("x3o3x *b3x", (96, 288, 240, 48), "rectified 24-cell"),
        ("x3x3x *b3x", (192, 384, 240, 48), "truncated 24-cell"),
        // The same forms with the leaves written in another order.
        ("o3o3x *b3o", (8, 24, 32, 16), "16-cell"),
        ("o3x3o *b3x", (48, 120, 96, 24), "truncated 16-cell"),
    ] {
        let m = mesh::builtin(text).unwrap_or_else(|e| panic!("{text}: {e}"));
        assert_eq!(counts(&m), want, "{text}");
        assert_uniform(text, &m);
        let d = Diagram::parse(text).expect("diagram");
        let alias = d.d4_form().unwrap_or_else(|| panic!("{text} is a D4 form"));
        assert!(alias.starts_with(name), "{text}: {alias}");
        let (back, _) = mesh::parse_off4(&mesh::write_4off(&m), text).expect("4OFF round trip");
        assert_eq!(counts(&back), want, "{text} through 4OFF");
        // Cells of one shape are one type: D4's three leaves give the same sub-diagram.
        let names = m.cell_type_names();
        let unique: std::collections::HashSet<&String> = names.iter().collect();
        assert_eq!(unique.len(), names.len(), "{text}: {names:?}");
    }
    // A linear diagram is not a D4 form; bad virtual nodes and loops are refused.
    assert_eq!(Diagram::parse("x4o3o3o").expect("B4").d4_form(), None);
    for bad in [
        "x3o3o *e3o",
        "x3o3o3o3*a",
        "x3o3o *b3o3o",
        "x3o3o *",
        "x3o3o *b",
    ] {
        assert!(mesh::builtin(bad).is_err(), "{bad} is refused");
    }
}

/// The grand antiprism, which Wythoff's construction does not give: the published counts
/// (100, 500, 720 = 700 triangles + 20 pentagons, 320 = 300 tetrahedra + 20 pentagonal
/// antiprisms), uniform and closed, by name and by Bowers's short name, through 4OFF.
#[test]
fn the_grand_antiprism() {
    let m = mesh::builtin("grand-antiprism").expect("builtin");
    assert_eq!(counts(&m), (100, 500, 720, 320));
    assert_uniform("grand-antiprism", &m);
    let sides = |n: usize| m.faces().iter().filter(|f| f.len() == n).count();
    assert_eq!((sides(3), sides(5)), (700, 20));
    let of_type = |t: u32| {
        (0..m.cells().len())
            .filter(|&c| m.cell_type(c) == t)
            .count()
    };
    assert_eq!(m.cell_type_names(), ["pentagonal antiprism", "tetrahedron"]);
    assert_eq!((of_type(0), of_type(1)), (20, 300));
    // An antiprism: 10 vertices, 2 pentagons and 10 triangles.
    let antiprism = (0..m.cells().len())
        .find(|&c| m.cell_type(c) == 0)
        .expect("one");
    let faces: Vec<usize> = m.cells()[antiprism]
        .iter()
        .map(|&f| m.faces()[f as usize].len())
        .collect();
    assert_eq!(faces.iter().filter(|&&n| n == 5).count(), 2);
    assert_eq!(faces.iter().filter(|&&n| n == 3).count(), 10);
    assert_eq!(
        counts(&mesh::builtin("gap").expect("alias")),
        (100, 500, 720, 320)
    );
    let (back, _) = mesh::parse_off4(&mesh::write_4off(&m), "gap").expect("4OFF");
    assert_eq!(counts(&back), (100, 500, 720, 320));
}

/// The snub 24-cell, the alternated truncated 24-cell: the published counts (96, 432, 480,
/// 144 = 24 icosahedra + 120 tetrahedra), uniform and closed, by its name, its diagram
/// either way round and Bowers's short name; other alternations are refused by name.
#[test]
fn the_snub_24_cell() {
    for name in ["snub-24-cell", "s3s4o3o", "o3o4s3s", "sadi", "S3S4O3O"] {
        let m = mesh::builtin(name).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(counts(&m), (96, 432, 480, 144), "{name}");
    }
    let m = mesh::builtin("snub-24-cell").expect("builtin");
    assert_uniform("snub-24-cell", &m);
    assert!(
        m.faces().iter().all(|f| f.len() == 3),
        "every face a triangle"
    );
    let of_type = |t: u32| {
        (0..m.cells().len())
            .filter(|&c| m.cell_type(c) == t)
            .count()
    };
    assert_eq!(m.cell_type_names(), ["icosahedron", "tetrahedron"]);
    assert_eq!((of_type(0), of_type(1)), (24, 120));
    assert!(
        (0..m.cells().len())
            .all(|c| m.cells()[c].len() == if m.cell_type(c) == 0 { 20 } else { 4 })
    );
    // A word that merely starts with s is an unknown name, not an alternation.
    let e = mesh::builtin("solidus").expect_err("unknown");
    assert!(e.to_string().contains("unknown mesh"), "{e}");
    // Other alternations are refused with the reason, naming the diagram. The omnisnub
    // 5-cell and 24-cell are the published non-uniform ones: no seed equalises their
    // edges.
    for (d, why) in [
        ("s3s3s3s", "its edges are not all equal"),
        ("s3s4s3s", "its edges are not all equal"),
        ("s3o3o3o", "odd branch 3"),
        ("o3s4s3o", "odd branch 3"),
        ("s3s4x3o", "only a 2 may join them"),
        // Found by the property test below (it panicked once): a lone s node.
        ("s2o3x*b3o", "joined to no other node"),
        ("s2o3o3x", "joined to no other node"),
        // The icosahedral prism and the half cubic prism as alternations: equal edges are
        // possible, but they are not built this way.
        ("s3s3s2x", "only s3s4o3o, the snub 24-cell, is built"),
        ("s4s3s2x", "only s3s4o3o, the snub 24-cell, is built"),
    ] {
        let e = mesh::builtin(d).expect_err(d).to_string();
        assert!(e.contains(d) && e.contains(why), "{d}: {e}");
    }
}

/// The alternation check against what is known: the snub 24-cell's diagram has a seed
/// with equal edges, and at that seed its two edge classes (the snub triangles' and the
/// ones across the removed vertices) agree; the omnisnub 5-cell's best seed leaves them
/// unequal.
#[test]
fn the_alternation_check_finds_the_snub_seed() {
    let d = Diagram::parse("x3x4o3o").expect("x3x4o3o");
    let snub = [true, true, false, false];
    let mesh::Alternation::Uniform(b) = mesh::check_alternation(&d, snub, "s3s4o3o").expect("ok")
    else {
        panic!("s3s4o3o is uniform");
    };
    // Gosset's snub 24-cell divides the truncated 24-cell's edges in the golden ratio:
    // the seed's distances from the two ringed mirrors are 1 : φ.
    let phi = (1.0 + 5f64.sqrt()) / 2.0;
    assert!((b[1] / b[0] - phi).abs() < 1e-6, "{b:?}");
    // Its classes: |v0 − R1 R2 v0| and 4 b2 cos(π/4). Recomputed here from the roots.
    let roots = d.gram_cholesky().expect("finite");
    let n = |i: usize| glam::DVec4::from_array(roots[i]);
    let mut v = [0.0; 4];
    for i in 0..4 {
        let s: f64 = (0..i).map(|k| roots[i][k] * v[k]).sum();
        v[i] = (b[i] - s) / roots[i][i];
    }
    let v0 = glam::DVec4::from_array(v);
    let refl = |n: glam::DVec4, x: glam::DVec4| x - n * (2.0 * n.dot(x));
    let snub_edge = (v0 - refl(n(0), refl(n(1), v0))).length();
    let across = 4.0 * b[1] * std::f64::consts::FRAC_PI_4.cos();
    assert!(
        (snub_edge / across - 1.0).abs() < 1e-6,
        "{snub_edge} {across}"
    );
    let d5 = Diagram::parse("x3x3x3x").expect("x3x3x3x");
    match mesh::check_alternation(&d5, [true; 4], "s3s3s3s").expect("ok") {
        mesh::Alternation::UnequalEdges { shortest, longest } => {
            assert!(shortest < 0.99 && longest > 1.01, "{shortest} {longest}");
        }
        other => panic!("s3s3s3s is not uniform: {other:?}"),
    }
}

/// The library lists every family, and every form in it builds.
#[test]
fn the_library_lists_every_family_and_every_form_builds() {
    let lib = mesh::library();
    let count = |f: &str| lib.iter().filter(|e| e.family == f).count();
    assert_eq!(
        [
            count("regular"),
            count("A4"),
            count("B4"),
            count("D4"),
            count("F4"),
            count("H4")
        ],
        [6, 15, 15, 7, 15, 15]
    );
    assert_eq!(
        (
            count("snub"),
            count("non-Wythoffian"),
            count("star"),
            count("prisms")
        ),
        (1, 1, 10, 5)
    );
    for e in &lib {
        let m = mesh::builtin(&e.name).unwrap_or_else(|err| panic!("{}: {err}", e.name));
        if e.family == "star" {
            continue; // Their counts are checked in tests/star_polychora.rs.
        }
        let (v, ed, f, c) = counts(&m);
        assert_eq!(
            v as i64 - ed as i64 + f as i64 - c as i64,
            0,
            "{}: Euler",
            e.name
        );
    }
    let d4: Vec<_> = lib
        .iter()
        .filter(|e| mesh::library_matches(e, "*B3"))
        .collect();
    assert_eq!(d4.len(), 7, "the filter finds the D4 forms, in any case");
}

/// Bowers's short names open the forms they name, with the published counts, and none
/// shadows another name.
#[test]
fn bowers_short_names() {
    for (short, want) in [
        ("tat", (64, 128, 88, 24)),
        ("rico", (96, 288, 240, 48)),
        ("sidpith", (64, 192, 208, 80)),
        ("gidpixhi", (14400, 28800, 17040, 2640)),
        ("hex", (8, 24, 32, 16)),
        ("tes", (16, 32, 24, 8)),
        ("rap", (10, 30, 30, 10)),
    ] {
        assert_eq!(
            counts(&mesh::builtin(short).expect("name")),
            want,
            "{short}"
        );
    }
    for (short, diagram) in mesh::BOWERS_NAMES {
        assert_eq!(
            counts(&mesh::builtin(short).expect("short")),
            counts(&mesh::builtin(diagram).expect("diagram")),
            "{short}"
        );
        assert!(
            mesh::named_mesh(short).is_none(),
            "{short} shadows a named mesh"
        );
    }
}

/// The library's thumbnails: one segment an edge (spread out past the cap), every end in
/// the −1..1 square, the farthest exactly on it, and each end the image of its vertex.
#[test]
fn thumbnails_draw_the_edges_in_a_unit_square() {
    use hyperarc::scene::Projection4;
    use hyperarc::scene::thumbnail::{MAX_SEGMENTS, thumbnail, thumbnail_rotation};
    let pen = mesh::builtin("5-cell").expect("5-cell");
    let t = thumbnail(&pen);
    assert_eq!(t.len(), 10);
    let reach = t.iter().flatten().map(|c| c.abs()).fold(0.0f32, f32::max);
    assert!((reach - 1.0).abs() < 1e-6, "{reach}");
    // Edge 0's first end, projected by hand: rotate, perspective, drop z, scale.
    let rot = thumbnail_rotation();
    let s = 1.0 / pen.circumradius();
    let ends: Vec<glam::Vec2> = pen
        .vertices()
        .iter()
        .map(|&v| {
            let p = Projection4::default()
                .view3_from_world4(rot.rotate_f32(v * s))
                .expect("in front");
            glam::Vec2::new(p.x, p.y)
        })
        .collect();
    let far = ends
        .iter()
        .map(|e| e.abs().max_element())
        .fold(0.0f32, f32::max);
    let [a, _] = pen.edges()[0];
    let want = ends[a as usize] / far;
    assert!((t[0][0] - want.x).abs() < 1e-6 && (t[0][1] - want.y).abs() < 1e-6);
    let big = thumbnail(&mesh::builtin("x5x3x3x").expect("big"));
    assert!(
        big.len() <= MAX_SEGMENTS && big.len() > MAX_SEGMENTS / 2,
        "{}",
        big.len()
    );
    assert!(big.iter().flatten().all(|c| c.abs() <= 1.0 + 1e-6));
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(3000))]
    /// Any text in the diagrams' alphabet (nodes, marks, star marks, virtual nodes,
    /// Schläfli braces) is checked and built without a panic: a mesh or an error that
    /// names the text.
    #[test]
    fn diagram_like_text_never_panics(
        nodes in proptest::collection::vec(proptest::sample::select(vec!["x", "o", "s"]), 4),
        marks in proptest::collection::vec(proptest::sample::select(vec![
            "2", "3", "4", "5", "5/2", "5/3", "3/2", "4/3", "5/4", "6", "5/5", "/", "",
        ]), 3),
        virtual_node in proptest::sample::select(vec!["", "", "*a", "*b", "*c", "*e"]),
        junk in proptest::sample::select(vec!["", "", "", "x", "{", "}", ",", "3"]),
        schlafli in proptest::bool::ANY,
    ) {
        // Mostly well-formed diagrams (4 nodes, 3 marks, maybe a virtual node), some
        // with a stray token; or the same marks as a Schläfli symbol.
        let text = if schlafli {
            format!("{{{},{},{}}}{junk}", marks[0], marks[1], marks[2])
        } else {
            format!(
                "{}{}{}{}{}{virtual_node}{}{}{junk}",
                nodes[0], marks[0], nodes[1], marks[1], nodes[2], marks[2], nodes[3]
            )
        };
        let checked = mesh::check_name(&text);
        let built = mesh::builtin(&text);
        // What the check refuses is never built; what it passes builds, or is refused
        // by building alone (a group found infinite, vertices that coincide).
        if checked.is_err() {
            proptest::prop_assert!(built.is_err(), "{text:?}");
        } else if let Err(e) = &built {
            proptest::prop_assert!(
                matches!(e, mesh::MeshError::BadDiagram { .. }),
                "{text:?}: {e}"
            );
        }
        if let Err(e) = built {
            proptest::prop_assert!(!e.to_string().is_empty());
        }
    }
}

/// The tesseract's half forms, alternated at the 4 end, are the D4 forms (and the cube
/// prism's are prisms over A3's): each has the
/// counts of the B4 form it repeats (the demitesseract is the 16-cell, the cantic
/// tesseract the truncated 16-cell, the runcic the rectified tesseract, the runcicantic
/// the bitruncated tesseract), either way round, under the name typed.
#[test]
fn half_forms_of_the_tesseract_are_its_d4_forms() {
    for (half, twin) in [
        ("s4o3o3o", "16-cell"),
        ("s4o3x3o", "thex"),
        ("s4o3o3x", "rit"),
        ("s4o3x3x", "tah"),
        ("o3o3o4s", "16-cell"),
        ("x3x3o4s", "tah"),
        // The cube's half forms over a segment: prisms over the tetrahedron and the
        // truncated tetrahedron.
        ("s4o3o2x", "tetrahedral-prism"),
        ("s4o3x2x", "x3x3o2x"),
        ("x2o3o4s", "tetrahedral-prism"),
    ] {
        let m = mesh::builtin(half).expect(half);
        assert_eq!(
            counts(&m),
            counts(&mesh::builtin(twin).expect(twin)),
            "{half}"
        );
        assert_eq!(m.name(), half);
        assert_uniform(half, &m);
        let d = mesh::diagram_of(half).expect("a diagram");
        assert_eq!(
            d.d4_form().is_some(),
            half.contains('3') && !half.contains('2'),
            "{half}"
        );
    }
}

/// The library finds forms by their English names, by word starts, and names them.
#[test]
fn the_library_finds_forms_by_english_name_and_word_start() {
    let lib = mesh::library();
    let find = |f: &str| -> Vec<String> {
        lib.iter()
            .filter(|e| mesh::library_matches(e, f))
            .map(|e| e.name.clone())
            .collect()
    };
    let rox = lib.iter().find(|e| e.name == "o5o3x3o").expect("rox");
    assert_eq!(rox.english.as_deref(), Some("rectified 600-cell"));
    assert!(rox.aliases.contains(&"rox"), "{:?}", rox.aliases);
    assert_eq!(find("rectified 600-cell"), ["o5o3x3o"]);
    assert_eq!(find("rect 600"), ["o5o3x3o"]);
    assert_eq!(find("truncated tesseract"), ["x4x3o3o"]);
    // The 24-cell is self-dual: its diagram read backwards is the same form.
    assert_eq!(find("cantellated 24-cell"), ["x3o4x3o", "o3x4o3x"]);
    assert_eq!(find("omnitruncated 120"), ["x5x3x3x"]);
    assert_eq!(
        find("great grand stellated 120-cell"),
        ["great-grand-stellated-120-cell"]
    );
    // "rect" and "trunc" find whole families of forms (they found nothing before).
    assert!(find("rect").len() >= 8, "{:?}", find("rect"));
    assert_eq!(find("trunc").len(), 8, "{:?}", find("trunc"));
    assert!(find("no such form").is_empty());
}
