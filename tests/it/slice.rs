//! Sections of 4D meshes by the hyperplane w = h: exact counts of known sections (cell-
//! first, vertex-first, through vertices and containing a cell), random cuts of uniform
//! polychora against a convex hull computed here, independently, from the edge crossings,
//! and every section closed (each edge in two faces, V − E + F = 2).

use glam::{DVec3, DVec4};
use hyperarc::math::{Plane, Rot4, arcball_simple};
use hyperarc::mesh::{self, Mesh4, Section, section};

fn counts(s: &Section) -> (usize, usize, usize) {
    (s.vertices.len(), s.edges.len(), s.faces.len())
}

/// Each edge lies in exactly two faces, and V − E + F = 2.
fn assert_closed(s: &Section, what: &str) {
    let mut uses = std::collections::HashMap::new();
    for f in &s.faces {
        for [a, b] in mesh::face_edges(&f.vertices) {
            *uses.entry((a.min(b), a.max(b))).or_insert(0) += 1;
        }
    }
    assert_eq!(
        uses.len(),
        s.edges.len(),
        "{what}: edges are the faces' sides"
    );
    assert!(
        uses.values().all(|&n| n == 2),
        "{what}: an edge not in two faces"
    );
    let (v, e, f) = counts(s);
    assert_eq!(v as i64 - e as i64 + f as i64, 2, "{what}: Euler");
}

/// The rotation that takes the unit vector along `v` to +w.
fn to_w(v: DVec4) -> Rot4 {
    let r = arcball_simple(v.normalize(), DVec4::W).expect("unit");
    assert!((r.rotate(v.normalize()) - DVec4::W).length() < 1e-12);
    r
}

#[test]
fn the_tesseract_cell_first_is_a_cube_and_beyond_it_nothing() {
    let t = mesh::tesseract();
    for h in [0.0, 0.2, -0.49, 0.5, -0.5] {
        let s = section(&t, &Rot4::IDENTITY, h).expect("finite");
        assert_eq!(counts(&s), (8, 12, 6), "h = {h}");
        assert_closed(&s, &format!("cube at {h}"));
        // Every vertex at (±½, ±½, ±½): the cube of the unit-circumradius tesseract.
        for p in &s.vertices {
            assert!((p.abs() - DVec3::splat(0.5)).length() < 1e-12, "{p}");
        }
    }
    let beyond = section(&t, &Rot4::IDENTITY, 0.6).expect("finite");
    assert!(beyond.is_empty());
    assert_eq!(beyond.w_range, (-0.5, 0.5));
    assert!(section(&t, &Rot4::IDENTITY, f64::NAN).is_err());
    assert!(section(&t, &Rot4::IDENTITY, f64::INFINITY).is_err());
}

#[test]
fn the_tesseract_vertex_first_goes_tetrahedron_truncated_tetrahedron_octahedron() {
    let t = mesh::tesseract();
    let r = to_w(DVec4::ONE);
    for (h, want, name) in [
        (0.5, (4, 6, 4), "tetrahedron through four vertices"),
        (0.75, (4, 6, 4), "tetrahedron"),
        (0.25, (12, 18, 8), "truncated tetrahedron"),
        (0.0, (6, 12, 8), "octahedron through six vertices"),
        (-0.25, (12, 18, 8), "truncated tetrahedron below"),
    ] {
        let s = section(&t, &r, h).expect("finite");
        assert_eq!(counts(&s), want, "{name} at h = {h}");
        assert_closed(&s, name);
    }
    // The octahedron is regular: all 12 edges of one length.
    let s = section(&t, &r, 0.0).expect("finite");
    let len = |[a, b]: [u32; 2]| s.vertices[a as usize].distance(s.vertices[b as usize]);
    let first = len(s.edges[0]);
    assert!(s.edges.iter().all(|&e| (len(e) - first).abs() < 1e-9));
}

#[test]
fn the_24_cell_through_its_centre_is_a_cuboctahedron_cell_first_and_a_rhombic_dodecahedron_vertex_first()
 {
    let c = mesh::builtin("24-cell").expect("24-cell");
    // Cell-first: a cell's centre on the w axis (the standard orientation of the 24-cell
    // with vertices (±1, ±1, 0, 0) has one there): 12 vertices, 6 squares and 8 triangles.
    let cell_first = to_w(c.cell_frames()[0].0.as_dvec4());
    let s = section(&c, &cell_first, 0.0).expect("finite");
    assert_eq!(counts(&s), (12, 24, 14));
    assert_closed(&s, "cuboctahedron");
    let sides = |n: usize| s.faces.iter().filter(|f| f.vertices.len() == n).count();
    assert_eq!((sides(4), sides(3)), (6, 8));
    // Vertex-first, through six vertices: the dual, 14 vertices and 12 rhombi.
    let vertex_first = to_w(c.vertices()[0].as_dvec4());
    let s = section(&c, &vertex_first, 0.0).expect("finite");
    assert_eq!(counts(&s), (14, 24, 12));
    assert_closed(&s, "rhombic dodecahedron");
    assert!(s.faces.iter().all(|f| f.vertices.len() == 4));
}

#[test]
fn faces_are_ordered_counter_clockwise_about_their_outward_normals() {
    let t = mesh::builtin("600-cell").expect("600-cell");
    let r = generic();
    let s = section(&t, &r, 0.13).expect("finite");
    let centre = s.vertices.iter().copied().sum::<DVec3>() / s.vertices.len() as f64;
    for f in &s.faces {
        let p: Vec<DVec3> = f.vertices.iter().map(|&i| s.vertices[i as usize]).collect();
        let n = (p[1] - p[0]).cross(p[2] - p[0]);
        assert!(n.dot(f.normal) > 0.0, "counter-clockwise about the normal");
        assert!(
            f.normal.dot(p[0] - centre) > 0.0,
            "the normal points outward"
        );
    }
}

fn generic() -> Rot4 {
    let r = |p, deg: f64| Rot4::from_plane_angle(p, deg.to_radians()).expect("finite");
    r(Plane::Xw, 23.0)
        * r(Plane::Yz, 37.0)
        * r(Plane::Zw, 11.0)
        * r(Plane::Xy, 53.0)
        * r(Plane::Yw, 7.0)
}

/// (V, E, F) of the convex hull of `points`, by brute force, written here: a facet is a
/// plane through three points with every point on one side; vertices are the points on
/// three or more facets, edges the pairs of facets sharing two vertices.
fn hull_counts(points: &[DVec3]) -> (usize, usize, usize) {
    let eps = 1e-7;
    let mut planes: Vec<(DVec3, f64)> = Vec::new();
    let n = points.len();
    for i in 0..n {
        for j in i + 1..n {
            for k in j + 1..n {
                let normal = (points[j] - points[i]).cross(points[k] - points[i]);
                let Some(normal) = normal.try_normalize() else {
                    continue;
                };
                let d = normal.dot(points[i]);
                let side: Vec<f64> = points.iter().map(|p| normal.dot(*p) - d).collect();
                let (normal, d) = if side.iter().all(|&s| s <= eps) {
                    (normal, d)
                } else if side.iter().all(|&s| s >= -eps) {
                    (-normal, -d)
                } else {
                    continue;
                };
                if !planes
                    .iter()
                    .any(|(m, e)| (*m - normal).length() < 1e-6 && (e - d).abs() < 1e-6)
                {
                    planes.push((normal, d));
                }
            }
        }
    }
    let on = |p: DVec3, (m, d): (DVec3, f64)| (m.dot(p) - d).abs() <= 1e-6;
    let vertices: Vec<DVec3> = points
        .iter()
        .copied()
        .filter(|&p| planes.iter().filter(|&&pl| on(p, pl)).count() >= 3)
        .collect();
    let mut edges = 0;
    for a in 0..planes.len() {
        for b in a + 1..planes.len() {
            let shared = vertices
                .iter()
                .filter(|&&p| on(p, planes[a]) && on(p, planes[b]))
                .count();
            if shared >= 2 {
                edges += 1;
            }
        }
    }
    (vertices.len(), edges, planes.len())
}

/// The edge crossings of w = h, computed here from the turned, unit-scaled vertices.
fn crossings(m: &Mesh4, r: &Rot4, h: f64) -> Vec<DVec3> {
    let scale = 1.0 / f64::from(m.circumradius());
    let w: Vec<DVec4> = m
        .vertices()
        .iter()
        .map(|v| r.rotate(v.as_dvec4() * scale))
        .collect();
    m.edges()
        .iter()
        .filter_map(|&[a, b]| {
            let (pa, pb) = (w[a as usize], w[b as usize]);
            let (da, db) = (pa.w - h, pb.w - h);
            (da * db < 0.0).then(|| (pa + (pb - pa) * (da / (da - db))).truncate())
        })
        .collect()
}

#[test]
fn random_cuts_equal_the_convex_hull_of_the_edge_crossings() {
    let mut state = 0x2545_f491_4f6c_dd1d_u64;
    let mut random = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    for name in [
        "5-cell",
        "tesseract",
        "16-cell",
        "24-cell",
        "x3x3o3o",
        "x4o3x3o",
        "600-cell",
    ] {
        let m = mesh::builtin(name).expect("polychoron");
        for _ in 0..4 {
            let q = |r: &mut dyn FnMut() -> f64| {
                glam::DQuat::from_xyzw(r() - 0.5, r() - 0.5, r() - 0.5, r() - 0.5)
            };
            let rot = Rot4::from_pair(q(&mut random), q(&mut random)).expect("nonzero");
            let h = (random() - 0.5) * 1.2;
            let s = section(&m, &rot, h).expect("finite");
            let points = crossings(&m, &rot, h);
            if points.len() < 4 {
                assert!(
                    s.faces.is_empty(),
                    "{name}: no solid from {} points",
                    points.len()
                );
                continue;
            }
            assert_eq!(counts(&s), hull_counts(&points), "{name} at h = {h:.3}");
            assert_closed(&s, name);
        }
    }
}

#[test]
fn a_surface_is_cut_into_segments() {
    // The Clifford torus at w = 0 is two circles (x² + y² = ½, z = ±1/√2).
    let t = mesh::clifford_torus(24, 24).expect("torus");
    let s = section(&t, &Rot4::IDENTITY, 0.013).expect("finite");
    assert!(s.faces.is_empty());
    assert!(s.edges.len() >= 24, "{} segments", s.edges.len());
    for p in &s.vertices {
        let rxy = (p.x * p.x + p.y * p.y).sqrt();
        assert!((rxy - 0.5f64.sqrt()).abs() < 0.01, "{p}");
    }
}
