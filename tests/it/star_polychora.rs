//! The star polychora: the ten Schläfli–Hess regular ones against Coxeter's table (counts
//! and densities, *Regular Polytopes* table IV), by name, Bowers's short name, Schläfli
//! symbol and diagram; their geometry (equal edges, one circumsphere, faces closed cycles
//! of edges, closed cells); the diagrams refused; and a pentagram drawn as a star.

use crate::common;

use glam::Vec4;
use hyperarc::math::Rot4;
use hyperarc::mesh::{self, Diagram, Mesh4};
use hyperarc::render::HeadlessRender;
use hyperarc::scene::{Projection4, ProjectionKind, Scene};

/// Name, Bowers's name, Schläfli symbol, (V, E, F, C), density: Coxeter's table IV
/// (the same as the Wikipedia table of the Schläfli–Hess polychora).
type Counts = (usize, usize, usize, usize);

const TABLE: [(&str, &str, &str, Counts, u32); 10] = [
    (
        "icosahedral-120-cell",
        "fix",
        "{3,5,5/2}",
        (120, 720, 1200, 120),
        4,
    ),
    (
        "small-stellated-120-cell",
        "sishi",
        "{5/2,5,3}",
        (120, 1200, 720, 120),
        4,
    ),
    (
        "great-120-cell",
        "gohi",
        "{5,5/2,5}",
        (120, 720, 720, 120),
        6,
    ),
    (
        "grand-120-cell",
        "gahi",
        "{5,3,5/2}",
        (120, 720, 720, 120),
        20,
    ),
    (
        "great-stellated-120-cell",
        "gishi",
        "{5/2,3,5}",
        (120, 720, 720, 120),
        20,
    ),
    (
        "grand-stellated-120-cell",
        "gashi",
        "{5/2,5,5/2}",
        (120, 720, 720, 120),
        66,
    ),
    (
        "great-grand-120-cell",
        "gaghi",
        "{5,5/2,3}",
        (120, 1200, 720, 120),
        76,
    ),
    (
        "great-icosahedral-120-cell",
        "gofix",
        "{3,5/2,5}",
        (120, 720, 1200, 120),
        76,
    ),
    (
        "grand-600-cell",
        "gax",
        "{3,3,5/2}",
        (120, 720, 1200, 600),
        191,
    ),
    (
        "great-grand-stellated-120-cell",
        "gogishi",
        "{5/2,3,3}",
        (600, 1200, 720, 120),
        191,
    ),
];

fn counts(m: &Mesh4) -> Counts {
    (
        m.vertices().len(),
        m.edges().len(),
        m.faces().len(),
        m.cells().len(),
    )
}

#[test]
fn the_ten_regular_star_polychora_have_coxeters_counts_and_densities() {
    for (name, bowers, schlafli, want, density) in TABLE {
        let m = mesh::builtin(name).expect(name);
        assert_eq!(counts(&m), want, "{name}");
        assert_eq!(m.name(), name);
        common::polytope::assert_geometry(name, &m);
        // Every way of naming it builds the same polytope.
        for alias in [bowers, schlafli, &schlafli.replace(',', ", ")] {
            let a = mesh::builtin(alias).expect(alias);
            assert_eq!(a.name(), name, "{alias}");
            assert_eq!(counts(&a), want, "{alias}");
        }
        let d = mesh::diagram_of(name).expect("a diagram");
        assert!(d.is_star(), "{name}");
        assert_eq!(mesh::density(&d), Some(density), "{name}");
    }
}

#[test]
fn faces_and_cells_are_the_star_polygons_and_polyhedra_of_the_symbol() {
    // {5/2,5,3}: pentagram faces (winding twice round their centres), small stellated
    // dodecahedra for cells.
    let sishi = mesh::builtin("sishi").expect("sishi");
    assert!((0..sishi.faces().len()).all(|f| sishi.face_winding(f) == 2));
    assert_eq!(sishi.cell_type_names(), ["x5/2o5o"]);
    // A pentagram is cut into five triangles from its centre, not three from a corner.
    assert_eq!(sishi.face_triangle_count(0), 5);
    assert_eq!(sishi.triangle_count(), 720 * 5);
    // {5,5/2,5}: convex pentagons (the great dodecahedra's faces), three triangles each.
    let gohi = mesh::builtin("gohi").expect("gohi");
    assert!((0..gohi.faces().len()).all(|f| gohi.face_winding(f) == 1));
    assert_eq!(gohi.triangle_count(), 720 * 3);
    assert_eq!(gohi.cell_type_names(), ["x5o5/2o"]);
    // The convex polytopes are unchanged: the 120-cell's pentagons wind once.
    let hi = mesh::builtin("120-cell").expect("120-cell");
    assert_eq!(hi.triangle_count(), 720 * 3);
}

#[test]
fn a_uniform_star_form_the_construction_reaches() {
    // The small stellated 120-cell runcinated: x5/2o5o3x. Its cells are the four
    // sub-diagrams' polyhedra; the group (H4, 14400) over a vertex's stabiliser (the
    // two unringed mirrors, a dihedral group of order 10) is 1440 vertices.
    let m = mesh::builtin("x5/2o5o3x").expect("x5/2o5o3x");
    assert_eq!(m.vertices().len(), 1440);
    let mut names = m.cell_type_names().to_vec();
    names.sort();
    assert_eq!(names, ["o5o3x", "x2o3x", "x5/2o2x", "x5/2o5o"]);
    common::polytope::assert_geometry("x5/2o5o3x", &m);
    let d = Diagram::parse("x5/2o5o3x").expect("diagram");
    assert_eq!(mesh::density(&d), None, "no density is claimed for it");
}

#[test]
fn convex_symbols_and_diagrams_keep_their_names_and_density_one() {
    let t = mesh::builtin("{4,3,3}").expect("{4,3,3}");
    assert_eq!((t.name(), counts(&t)), ("tesseract", (16, 32, 24, 8)));
    let ex = mesh::builtin("{3, 3, 5}").expect("{3,3,5}");
    assert_eq!((ex.name(), counts(&ex).3), ("600-cell", 600));
    let d = Diagram::parse("x3o3o *b3o").expect("D4");
    assert_eq!(mesh::density(&d), Some(1));
    // A star mark's slash is not a path separator.
    assert!(!mesh::looks_like_file("x5/2o5o3o"));
    assert!(!mesh::looks_like_file("{5/2,5,3}"));
    assert!(mesh::looks_like_file("shapes/x5o3o3o.off"));
    assert!(mesh::looks_like_file("./x5"));
}

#[test]
fn diagrams_with_no_uniform_polytope_are_refused_with_the_reason() {
    for (text, why) in [
        // A truncated pentagram is a pentagon traced twice: its vertices coincide.
        ("x5/2x3o3o", "coincide"),
        // Star angles from H4 mixed with B4's generate no finite group.
        ("x5/2o4o3o", "infinite group"),
        ("x5/2o3o4o", "infinite group"),
        ("x5/0o3o3o", "q less than p"),
        ("x4/2o3o3o", "prime to it"),
        ("x5/o3o3o", "followed by a digit"),
        ("{5/2,5}", "three entries"),
        ("{5/2,5,3", "ends with }"),
        ("{5/2,x,3}", "not a mark"),
    ] {
        let err = mesh::builtin(text).expect_err(text).to_string();
        assert!(err.contains(why), "{text}: {err}");
        let shown: String = text.chars().filter(|c| !c.is_whitespace()).collect();
        assert!(err.contains(&shown), "{text}: the message names it: {err}");
    }
}

#[test]
fn star_forms_round_trip_through_4off_with_their_cell_types_and_mark() {
    for name in ["sishi", "gax", "gohi", "x5/2o5o3x"] {
        let m = mesh::builtin(name).expect(name);
        let text = mesh::write_4off(&m);
        let (back, _) = mesh::parse_off4(&text, name).expect("reads back");
        // The mark survives even where every face is convex (gohi's pentagons): its
        // sections are cut as the cones the renderer fills.
        assert!(back.self_intersecting(), "{name}");
        assert_eq!(counts(&back), counts(&m), "{name}");
        assert_eq!(back.faces(), m.faces(), "{name}: faces in order, as cycles");
        assert_eq!(back.cell_type_names(), m.cell_type_names(), "{name}");
        for c in 0..m.cells().len() {
            assert_eq!(back.cell_type(c), m.cell_type(c), "{name}: cell {c}");
        }
    }
}

const W: u32 = 240;
const H: u32 = 240;

fn lit(img: &[u8], (x, y): (f32, f32)) -> bool {
    let (x, y) = (x.round() as u32, y.round() as u32);
    let i = ((y * W + x) * 4) as usize;
    img[i..i + 3].iter().any(|&c| c > 60)
}

/// A pentagram face is filled as a star: its centre and tips are lit, the notches
/// between its tips (inside the convex hull, outside the star) are not. A fan from one
/// corner would fill them.
#[test]
fn a_pentagram_is_filled_as_a_star_not_as_its_hull() {
    let tip = |k: usize| {
        let a = std::f32::consts::FRAC_PI_2 + k as f32 * std::f32::consts::TAU / 5.0;
        Vec4::new(a.cos(), a.sin(), 0.0, 0.0)
    };
    let vertices: Vec<Vec4> = (0..5).map(tip).collect();
    let face = vec![0, 2, 4, 1, 3];
    let m =
        Mesh4::new("pentagram", vertices, Vec::new(), vec![face], Vec::new()).expect("pentagram");
    assert_eq!(m.face_winding(0), 2);
    let test = "a_pentagram_is_filled_as_a_star_not_as_its_hull";
    if common::gpu::gpu_or_skip(test).is_none() {
        return;
    }
    let r = HeadlessRender::new(false, &m).expect("renderer");
    let mut scene = Scene {
        projection: Projection4::default().with_kind(ProjectionKind::Orthographic),
        ..Scene::default()
    };
    scene.camera.yaw_deg = 0.0;
    scene.camera.pitch_deg = 0.0;
    scene.style.edges = false;
    scene.style.vertices = false;
    scene.style.face_opacity = 1.0;
    scene.style.depth_cue = 0.0;
    let img = r
        .render(&scene.view(), &Rot4::IDENTITY, [W, H])
        .expect("render");
    let _ = image::save_buffer(
        std::env::temp_dir().join("hyperarc-pentagram.png"),
        &img,
        W,
        H,
        image::ExtendedColorType::Rgba8,
    );
    let to_image = |x: Vec4| common::screen::image_point(&scene, [W, H], x);
    assert!(lit(&img, to_image(Vec4::ZERO)), "the centre is filled");
    for k in 0..5 {
        assert!(lit(&img, to_image(tip(k) * 0.8)), "tip {k} is filled");
        // Halfway between two tips, at 0.6 of their radius: inside the hull (whose side
        // is at 0.81 there), outside the star (whose inner corner is at 0.38).
        let notch = (tip(k) + tip((k + 1) % 5)).normalize() * 0.6;
        assert!(!lit(&img, to_image(notch)), "notch {k} is empty");
    }
}
