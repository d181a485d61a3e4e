//! Colour by orbit: the orbits Wythoff's construction knows against the polytopes' known
//! counts (the omnitruncated 120-cell's 1440 decagons, 4800 hexagons and 10 800 squares),
//! faces by their polygon where the symmetry is unknown, a single-type polytope's cells
//! coloured apart from their neighbours, and the colours reaching the picture.

use std::collections::HashMap;

use hyperarc::math::{Plane, Rot4};
use hyperarc::mesh::{self, Mesh4};
use hyperarc::render::HeadlessRender;
use hyperarc::scene::{MeshSize, Scene, StylePreset};

use crate::common;

/// The sizes of the orbits in `of`, smallest first.
fn orbit_sizes(of: &[u32]) -> Vec<usize> {
    let mut count: HashMap<u32, usize> = HashMap::new();
    for &o in of {
        *count.entry(o).or_default() += 1;
    }
    let mut sizes: Vec<usize> = count.into_values().collect();
    sizes.sort_unstable();
    sizes
}

#[test]
fn the_omnitruncated_120_cell_has_the_orbits_of_its_group() {
    let m = mesh::builtin("x5x3x3x").expect("x5x3x3x");
    let o = m.orbits().expect("Wythoff's construction knows its orbits");
    // 14 400 group elements: a face from mirrors i, j of order m is one of 14 400 / 2m.
    assert_eq!(
        orbit_sizes(&o.faces),
        [1440, 2400, 2400, 3600, 3600, 3600],
        "decagons, two orbits of hexagons, three of squares"
    );
    assert_eq!(
        orbit_sizes(&o.edges),
        [7200; 4],
        "one orbit per ringed mirror"
    );
    assert_eq!(
        orbit_sizes(&o.vertices),
        [14_400],
        "the group moves v0 to every vertex"
    );
    // Faces of one orbit are congruent: the same number of sides.
    let mut sides: HashMap<u32, usize> = HashMap::new();
    for (f, &orbit) in m.faces().iter().zip(&o.faces) {
        let n = *sides.entry(orbit).or_insert(f.len());
        assert_eq!(n, f.len(), "orbit {orbit} mixes polygons");
    }
}

#[test]
fn the_truncated_tesseract_has_two_edge_orbits() {
    let m = mesh::builtin("x4x3o3o").expect("truncated tesseract");
    let o = m.orbits().expect("known");
    // 16 tetrahedra's 96 triangle edges, and what is left of the tesseract's 32 edges.
    assert_eq!(orbit_sizes(&o.edges), [32, 96]);
    assert_eq!(orbit_sizes(&o.faces), [24, 64], "octagons and triangles");
    let (colored, summary) = m.clone().orbit_colored();
    assert!(summary.known);
    assert_eq!((summary.faces, summary.edges, summary.vertices), (2, 2, 1));
    assert_eq!(
        summary.cell_colors, 0,
        "two cell types: no neighbour colouring"
    );
    // Two edge orbits, two edge colours; one vertex orbit keeps the style's colour.
    let distinct = |c: &[[f32; 4]]| {
        let mut v: Vec<[u32; 4]> = c.iter().map(|x| x.map(f32::to_bits)).collect();
        v.sort_unstable();
        v.dedup();
        v.len()
    };
    assert_eq!(distinct(colored.edge_colors()), 2);
    assert_eq!(distinct(colored.face_colors()), 2);
    assert!(colored.vertex_colors().is_empty());
    let line = summary.describe();
    assert!(
        line.contains("2 face orbits, 2 edge orbits, 1 vertex orbit"),
        "{line}"
    );
}

#[test]
fn without_a_known_group_faces_go_by_their_polygon() {
    let m = mesh::builtin("duoprism:3,5").expect("duoprism");
    assert!(m.orbits().is_none(), "a product does not say its group");
    let faces = m.face_orbits();
    let mut by_sides: HashMap<usize, Vec<u32>> = HashMap::new();
    for (f, &o) in m.faces().iter().zip(&faces) {
        by_sides.entry(f.len()).or_default().push(o);
    }
    // 3 pentagons, 5 triangles, 15 squares: three kinds, each one value.
    assert_eq!(by_sides.len(), 3);
    assert_eq!(by_sides[&3].len(), 5);
    assert_eq!(by_sides[&4].len(), 15);
    assert_eq!(by_sides[&5].len(), 3);
    for (sides, orbits) in &by_sides {
        assert!(orbits.iter().all(|&o| o == orbits[0]), "{sides}-gons split");
    }
    let (colored, summary) = m.orbit_colored();
    assert!(!summary.known);
    assert!(
        colored.edge_colors().is_empty(),
        "edges keep the style's colour"
    );
    assert!(
        summary.describe().contains("3 kinds of polygon"),
        "{}",
        summary.describe()
    );
}

/// Pairs of cells sharing a face, worked out here from the cells' face lists.
fn neighbour_pairs(m: &Mesh4) -> Vec<(usize, usize)> {
    let mut cells_of: HashMap<u32, Vec<usize>> = HashMap::new();
    for (c, faces) in m.cells().iter().enumerate() {
        for &f in faces {
            cells_of.entry(f).or_default().push(c);
        }
    }
    cells_of
        .into_values()
        .filter(|c| c.len() == 2)
        .map(|c| (c[0], c[1]))
        .collect()
}

#[test]
fn one_type_of_cell_is_coloured_so_that_no_neighbours_match() {
    for name in ["120-cell", "tesseract", "24-cell", "600-cell"] {
        let m = mesh::builtin(name).expect(name);
        let pairs = neighbour_pairs(&m);
        let cells = m.cells().len();
        assert_eq!(
            pairs.len(),
            cells * m.cells()[0].len() / 2,
            "{name}: faces in two cells"
        );
        let (colored, summary) = m.orbit_colored();
        let colors = colored.cell_colors();
        assert_eq!(colors.len(), cells, "{name}");
        for (a, b) in pairs {
            assert_ne!(colors[a], colors[b], "{name}: neighbours {a} and {b} alike");
        }
        assert!(
            (2..=13).contains(&summary.cell_colors),
            "{name}: {} colours",
            summary.cell_colors
        );
    }
}

/// The hues (in 30° bins) that cover at least `min` pixels of a picture, ignoring grey.
fn hues(rgba: &[u8], min: usize) -> usize {
    let mut bins = [0usize; 12];
    for p in rgba.chunks(4) {
        let [r, g, b] = [p[0], p[1], p[2]].map(|c| f32::from(c) / 255.0);
        let (hi, lo) = (r.max(g).max(b), r.min(g).min(b));
        if hi - lo < 0.15 {
            continue;
        }
        let d = hi - lo;
        let h = if hi == r {
            ((g - b) / d).rem_euclid(6.0)
        } else if hi == g {
            (b - r) / d + 2.0
        } else {
            (r - g) / d + 4.0
        };
        bins[((h * 2.0) as usize).min(11)] += 1;
    }
    bins.iter().filter(|&&n| n >= min).count()
}

#[test]
fn the_solid_120_cell_is_no_longer_one_orange() {
    if common::gpu::gpu_or_skip("the_solid_120_cell_is_no_longer_one_orange").is_none() {
        return;
    }
    let m = mesh::builtin("120-cell").expect("120-cell");
    let size = [320, 240];
    let mut scene = Scene {
        style: StylePreset::Solid.style_for(MeshSize::of(&m)),
        ..Scene::default()
    };
    let rot = Rot4::from_plane_angle(Plane::Xw, 0.4).expect("finite");
    let plain = HeadlessRender::new(false, &m)
        .expect("renderer")
        .render(&scene.view(), &rot, size)
        .expect("render");
    scene.style.cells.color_by_type = false;
    scene.style.color_by_orbit = true;
    let (colored, _) = m.orbit_colored();
    let orbit = HeadlessRender::new(false, &colored)
        .expect("renderer")
        .render(&scene.view(), &rot, size)
        .expect("render");
    let min = 300;
    assert!(
        hues(&plain, min) <= 1,
        "one type: one hue ({})",
        hues(&plain, min)
    );
    assert!(
        hues(&orbit, min) >= 4,
        "coloured apart: {} hues",
        hues(&orbit, min)
    );
}
