//! Objects typed as equations: parametric surfaces (the welded Clifford torus is closed),
//! curves, graphs of complex functions (poles left out), and clean refusals of bad
//! formulas. Every vertex is checked against its equation, computed here.

use glam::Vec4;
use hyperarc::mesh::{self, Mesh4};
use num_complex::Complex64;

fn build(text: &str) -> Mesh4 {
    mesh::builtin(text).unwrap_or_else(|e| panic!("{text}: {e}"))
}

/// How many faces hold each edge.
fn faces_per_edge(m: &Mesh4) -> std::collections::HashMap<[u32; 2], usize> {
    let mut count = std::collections::HashMap::new();
    for f in m.faces() {
        for i in 0..f.len() {
            let (a, b) = (f[i], f[(i + 1) % f.len()]);
            *count.entry([a.min(b), a.max(b)]).or_insert(0) += 1;
        }
    }
    count
}

#[test]
fn the_welded_clifford_torus_is_closed_with_euler_characteristic_zero() {
    let m =
        build("surface: u in [0, 2*pi], v in [0, 2*pi]; (cos(u), sin(u), cos(v), sin(v)) @ 40x40");
    assert_eq!(m.vertices().len(), 40 * 40, "the seams are welded");
    for v in m.vertices() {
        // f32 storage: 1e-6.
        assert!((v.x * v.x + v.y * v.y - 1.0).abs() < 1e-6, "{v}");
        assert!((v.z * v.z + v.w * v.w - 1.0).abs() < 1e-6, "{v}");
    }
    let per_edge = faces_per_edge(&m);
    assert!(
        per_edge.values().all(|&n| n == 2),
        "every edge in two faces"
    );
    assert_eq!(per_edge.len(), m.edges().len());
    let euler = m.vertices().len() as i64 - m.edges().len() as i64 + m.faces().len() as i64;
    assert_eq!(euler, 0);
}

#[test]
fn a_closed_curve_closes_and_lies_on_its_torus() {
    let m = build("curve: t in [0, 2*pi]; (cos(3*t), sin(3*t), cos(2*t), sin(2*t)) @ 120");
    assert_eq!(m.vertices().len(), 120, "the ends meet");
    assert_eq!(m.edges().len(), 120, "a closed loop");
    for v in m.vertices() {
        assert!((v.x.hypot(v.y) - 1.0).abs() < 1e-6 && (v.z.hypot(v.w) - 1.0).abs() < 1e-6);
    }
}

#[test]
fn a_complex_graph_satisfies_w_equals_f_of_z() {
    for (text, f) in [
        (
            "complex: z^2",
            (|z: Complex64| z * z) as fn(Complex64) -> Complex64,
        ),
        ("complex: exp(z) in 2 @ 30", |z: Complex64| z.exp()),
        ("complex: z^3 - 2*z + conj(z)", |z: Complex64| {
            z * z * z - 2.0 * z + z.conj()
        }),
    ] {
        let m = build(text);
        assert!(m.faces().len() > 500, "{text}");
        for v in m.vertices() {
            let z = Complex64::new(f64::from(v.x), f64::from(v.y));
            let w = f(z);
            let got = Complex64::new(f64::from(v.z), f64::from(v.w));
            assert!(
                (got - w).norm() <= 1e-5 * (1.0 + w.norm()),
                "{text}: {v} against {w}"
            );
        }
    }
}

#[test]
fn a_pole_leaves_a_hole_and_no_non_finite_vertex() {
    let m = build("complex: 1/z @ 40");
    assert!(m.vertices().iter().all(|v: &Vec4| v.is_finite()));
    let euler = m.vertices().len() as i64 - m.edges().len() as i64 + m.faces().len() as i64;
    assert_eq!(euler, 0, "a square with a hole: an annulus");
    let grid = build("complex: z @ 40");
    assert!(
        m.faces().len() < grid.faces().len(),
        "the cells by the pole are left out"
    );
}

#[test]
fn bad_formulas_are_refused_naming_what_is_wrong() {
    for (text, says) in [
        (
            "complex: z + foo(z)",
            "unknown function 'foo' at character 5 of it",
        ),
        ("complex: z + x", "unknown variable or function 'x'"),
        ("complex: (z + 1", "cannot read the formula"),
        (
            "surface: u in [1, 0], v in [0, 1]; (u, v, 0, 0)",
            "empty or reversed",
        ),
        (
            "surface: u in [0, 1], v in [0, 1]; (u, v, 0, 0) @ 5000x5000",
            "too large",
        ),
        ("surface: u in [0, 1], v in [0, 1]; (u, v, 0)", "needs 4"),
        ("curve: t in [0, 1]; (t, t, t, t) @ 0", "resolution of 0"),
        (
            "curve: t in [0, 1]; (t, t, t, t) @ 1000000000",
            "a curve of 1000000000 segments is too long: at most 999999 segments",
        ),
        // The count plus one would overflow: refused, not wrapped to an empty grid.
        (
            "curve: t in [0, 1]; (t, t, t, t) @ 18446744073709551615",
            "is too long",
        ),
    ] {
        let e = mesh::builtin(text).expect_err(text).to_string();
        assert!(e.contains(says), "{text}: {e}");
        assert!(mesh::check_name(text).is_err(), "the field refuses {text}");
    }
}

#[test]
fn typed_objects_round_trip_through_4off() {
    let m = build("complex: z^2 @ 20");
    let text = mesh::write_4off(&m);
    let (back, _) = mesh::parse_off4(&text, "z2").expect("reads back");
    assert_eq!(back.vertices().len(), m.vertices().len());
    assert_eq!(back.edges().len(), m.edges().len());
    assert_eq!(back.faces().len(), m.faces().len());
    for (a, b) in back.vertices().iter().zip(m.vertices()) {
        assert!((*a - *b).length() < 1e-5, "{a} {b}");
    }
}

#[test]
fn the_mesh_field_opens_a_typed_equation_and_refuses_a_bad_one() {
    let Some(mut h) = crate::common::ui::harness(
        "the_mesh_field_opens_a_typed_equation_and_refuses_a_bad_one",
        [1280.0, 800.0],
    ) else {
        return;
    };
    use egui_kittest::kittest::Queryable;
    let field = h.get_by_label("Diagram, product or file");
    field.focus();
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    h.get_by_label("Diagram, product or file")
        .type_text("complex: z^2 @ 16");
    h.run();
    h.get_by_label("valid");
    h.key_press(egui::Key::Enter);
    h.run();
    assert_eq!(
        h.state().mesh().vertices().len(),
        17 * 17,
        "{}",
        h.state().status()
    );
    // A bad one is refused as it is typed, naming the problem, and nothing changes.
    let field = h.get_by_label("Diagram, product or file");
    field.focus();
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    h.get_by_label("Diagram, product or file")
        .type_text("complex: z + foo(z)");
    h.run();
    h.get_by_label_contains("unknown function 'foo' at character 5 of it");
    assert_eq!(h.state().mesh().vertices().len(), 17 * 17);
}

#[test]
fn every_vertex_of_a_fermat_surface_satisfies_its_equation() {
    for n in [2u32, 3, 5] {
        let m = build(&format!("fermat:{n} @ 12"));
        assert_eq!(m.parts().len(), (n * n) as usize, "n² patches");
        for v in m.vertices() {
            let z1 = Complex64::new(f64::from(v.x), f64::from(v.y));
            let z2 = Complex64::new(f64::from(v.z), f64::from(v.w));
            let sum = z1.powu(n) + z2.powu(n);
            // The vertices are stored in f32: the sum is 1 to f32's precision.
            let scale = 1.0 + z1.norm().powi(n as i32) + z2.norm().powi(n as i32);
            assert!(
                (sum - 1.0).norm() < 1e-6 * scale,
                "fermat:{n}: {v} gives {sum}"
            );
        }
    }
    assert!(mesh::builtin("fermat:1").is_err() && mesh::builtin("fermat:x").is_err());
}

/// Euler's V − E + F of the slice w = `h` of a tetrahedral mesh, cut here: each
/// tetrahedron the hyperplane crosses gives a triangle or a quad, whose corners are the
/// crossed mesh edges (shared between cells) and whose sides are the crossed triangles.
fn section_euler(m: &Mesh4, h: f32) -> i64 {
    let v = m.vertices();
    let above = |i: u32| v[i as usize].w > h;
    let mut points = std::collections::BTreeSet::new();
    let mut sides = std::collections::BTreeSet::new();
    let mut polygons = 0i64;
    for cell in m.cells() {
        let mut ids: Vec<u32> = cell
            .iter()
            .flat_map(|&f| m.faces()[f as usize].clone())
            .collect();
        ids.sort_unstable();
        ids.dedup();
        let (up, down): (Vec<u32>, Vec<u32>) = ids.iter().partition(|&&i| above(i));
        if up.is_empty() || down.is_empty() {
            continue;
        }
        let edge = |a: u32, b: u32| (a.min(b), a.max(b));
        // The crossed edges in the cyclic order of the polygon they bound.
        let ring: Vec<(u32, u32)> = match (up.as_slice(), down.as_slice()) {
            ([a], [b, c, d]) | ([b, c, d], [a]) => vec![edge(*a, *b), edge(*a, *c), edge(*a, *d)],
            ([a, b], [c, d]) => vec![edge(*a, *c), edge(*a, *d), edge(*b, *d), edge(*b, *c)],
            _ => unreachable!("four vertices"),
        };
        polygons += 1;
        for k in 0..ring.len() {
            points.insert(ring[k]);
            let (p, q) = (ring[k], ring[(k + 1) % ring.len()]);
            sides.insert((p.min(q), p.max(q)));
        }
    }
    points.len() as i64 - sides.len() as i64 + polygons
}

#[test]
fn named_shapes_take_their_sizes_and_the_duocylinder_is_two_discs() {
    // The duocylinder: on it, the larger of |xy| − a and |zw| − b is 0.
    let (a, b) = (1.0f32, 0.5f32);
    let m = build("implicit: duocylinder(1, 0.5) @ 16");
    // The grid's step is 2.6 / 16; interpolating along a grid edge across the ridge cuts
    // the corner, by less than a step.
    let h = 2.6 / 16.0;
    for v in m.vertices() {
        let (p, q) = (v.x.hypot(v.y) - a, v.z.hypot(v.w) - b);
        assert!(p.max(q).abs() < h, "{v}: {p} {q}");
    }
    // Both discs reach their rims.
    let reach = |f: fn(&glam::Vec4) -> f32| m.vertices().iter().map(f).fold(0.0, f32::max);
    assert!((reach(|v| v.x.hypot(v.y)) - a).abs() < 0.02);
    assert!((reach(|v| v.z.hypot(v.w)) - b).abs() < 0.02);
    // A sized glome is a 3-sphere of that radius, in a domain grown to hold it.
    for v in build("implicit: glome(2) @ 8").vertices() {
        assert!((v.length() - 2.0).abs() < 0.12, "{v}");
    }
    for (text, says) in [
        ("implicit: glome(0)", "a size is a number above 0"),
        ("implicit: tiger(1, x)", "not \"x\""),
        ("implicit: tiger(1, 2, 3, 4)", "at most 3 sizes"),
        ("implicit: tiger(1", "end with ')'"),
        ("implicit: glome(inf)", "at most 1e6"),
    ] {
        let e = mesh::builtin(text).expect_err(text).to_string();
        assert!(e.contains(says), "{text}: {e}");
    }
}

#[test]
fn an_implicit_object_built_on_every_core_is_the_same_each_time() {
    // The slabs are marched and the triangles merged on several threads: the order of the
    // vertices, faces and cells must not depend on which thread finished first.
    let a = build("implicit: tiger @ 12");
    for _ in 0..3 {
        assert!(build("implicit: tiger @ 12") == a, "a second build differs");
    }
}

#[test]
fn the_implicit_glome_is_a_closed_3_manifold_whose_slice_is_a_sphere() {
    let m = build("implicit: glome @ 12");
    // Every triangle in exactly two tetrahedra.
    let mut uses = vec![0usize; m.faces().len()];
    for c in m.cells() {
        assert_eq!(c.len(), 4, "a tetrahedron");
        for &f in c {
            uses[f as usize] += 1;
        }
    }
    assert!(
        uses.iter().all(|&u| u == 2),
        "closed: every triangle in two cells"
    );
    assert!(m.faces().iter().all(|f| f.len() == 3));
    // On the unit 3-sphere, to the grid's linear interpolation (h = 2.6 / 12).
    for v in m.vertices() {
        assert!((v.length() - 1.0).abs() < 0.03, "{v}");
    }
    assert_eq!(section_euler(&m, 0.031), 2, "the slice of S³ is a sphere");
    let st = build("implicit: spheritorus @ 16");
    assert_eq!(
        section_euler(&st, 0.021),
        4,
        "the spheritorus's slice is two spheres"
    );
}

#[test]
fn implicit_objects_refuse_empty_domains_and_huge_grids() {
    for (text, says) in [
        ("implicit: glome @ 65", "out of range: 1 to 64"),
        (
            "implicit: x^2 + y^2 + z^2 + w^2 + 1 in [-1, 1]^4 @ 4",
            "does not cross",
        ),
        ("implicit: glome in [1, -1]^4", "empty or reversed"),
        (
            "implicit: x + q in [-1, 1]^4",
            "unknown variable or function 'q'",
        ),
    ] {
        let e = mesh::builtin(text).expect_err(text).to_string();
        assert!(e.contains(says), "{text}: {e}");
    }
}

#[test]
fn a_big_typed_object_is_built_off_the_window_thread() {
    let Some(mut h) = crate::common::ui::harness(
        "a_big_typed_object_is_built_off_the_window_thread",
        [1280.0, 800.0],
    ) else {
        return;
    };
    h.state_mut().open_target("implicit: glome @ 14");
    h.step();
    // The frame that asked for it is not the frame that builds it: the tesseract stays
    // drawn meanwhile, and the status bar says what is coming.
    assert_eq!(h.state().mesh().vertices().len(), 16);
    assert!(
        h.state().status().starts_with("Building implicit: glome"),
        "{}",
        h.state().status()
    );
    let start = std::time::Instant::now();
    let mut percents = Vec::new();
    while !h.state().status().starts_with("Opened") {
        assert!(start.elapsed().as_secs() < 120, "{}", h.state().status());
        std::thread::sleep(std::time::Duration::from_millis(20));
        h.step();
        // The status bar says how far the build is, as it goes.
        let said = h.state().status();
        if let Some(p) = said
            .strip_prefix("Building implicit: glome @ 14… ")
            .and_then(|rest| rest.strip_suffix(" %"))
        {
            percents.push(p.parse::<u32>().expect("a percentage"));
        }
    }
    assert!(!percents.is_empty(), "progress was said");
    assert!(
        percents.windows(2).all(|w| w[0] <= w[1]),
        "it only moves on: {percents:?}"
    );
    percents.dedup();
    assert!(percents.len() >= 2, "it moves as it goes: {percents:?}");
    assert!(percents.iter().all(|&p| p <= 100), "{percents:?}");
    let m = h.state().mesh();
    assert!(m.cells().len() > 10_000 && m.cells().iter().all(|c| c.len() == 4));
}

/// Golden images of typed objects, which a person has looked at: z², fermat:3 and the
/// tiger projected, and the glome's slice (a sphere).
#[test]
fn typed_objects_golden_images() {
    use hyperarc::math::{Plane, Rot4};
    use hyperarc::scene::ViewMode;
    let mut g = crate::common::golden::Goldens::default();
    let rot = Rot4::from_plane_angle(Plane::Xw, 0.5).expect("finite")
        * Rot4::from_plane_angle(Plane::Yz, 0.4).expect("finite");
    for (name, text, slice) in [
        ("equation-z2", "complex: z^2 @ 32", false),
        ("equation-fermat-3", "fermat:3 @ 12", false),
        ("equation-tiger", "implicit: tiger @ 10", false),
        ("equation-glome-slice", "implicit: glome @ 10", true),
    ] {
        let m = build(text);
        let Some(r) = crate::common::gpu::gpu_or_skip("typed_objects_golden_images")
            .map(|_| hyperarc::render::HeadlessRender::new(true, &m).expect("renderer"))
        else {
            return;
        };
        let mut scene = crate::common::golden::preset_scene(&m, &rot);
        if slice {
            scene.slice.mode = ViewMode::Slice;
            scene.slice.offset = 0.03;
        }
        let img = r.render(&scene.view(), &rot, [320, 200]).expect("render");
        g.check(name, &img, [320, 200]);
    }
    g.finish();
}

/// The glome typed by hand, on a grid whose points lie on it ((±1, 0, 0, 0) and the like,
/// where F = 0 exactly): no cell is flat, so its net unfolds, and every vertex stays on
/// the sphere to the grid's interpolation.
#[test]
fn a_grid_point_on_the_surface_leaves_no_flat_cell() {
    let m = build("implicit: x^2 + y^2 + z^2 + w^2 - 1 @ 12");
    // The grid does pass through the surface at (1, 0, 0, 0): vertices lie right by it,
    // a thousandth of a grid step (3/12) along the edges from it.
    let near = m
        .vertices()
        .iter()
        .filter(|v| v.distance(Vec4::X) < 1e-3)
        .count();
    assert!(
        near >= 2,
        "vertices by the grid point on the sphere: {near}"
    );
    for v in m.vertices() {
        assert!((v.length() - 1.0).abs() < 0.05, "{v}");
    }
    // Each cell's four corners span 3D, by far.
    for (i, c) in m.cells().iter().enumerate() {
        let mut ids: Vec<u32> = c
            .iter()
            .flat_map(|&f| m.faces()[f as usize].clone())
            .collect();
        ids.sort_unstable();
        ids.dedup();
        assert_eq!(ids.len(), 4, "cell {i}: a tetrahedron");
        let p: Vec<glam::DVec4> = ids
            .iter()
            .map(|&v| m.vertices()[v as usize].as_dvec4())
            .collect();
        let (a, b, c) = (p[1] - p[0], p[2] - p[0], p[3] - p[0]);
        // The 3-volume: the square root of the Gram determinant.
        let g = glam::DMat3::from_cols_array(&[
            a.dot(a),
            a.dot(b),
            a.dot(c),
            b.dot(a),
            b.dot(b),
            b.dot(c),
            c.dot(a),
            c.dot(b),
            c.dot(c),
        ]);
        assert!(
            g.determinant() > 1e-24,
            "cell {i} is flat: Gram {}",
            g.determinant()
        );
    }
    let net = hyperarc::mesh::net::Net::new(&m, &hyperarc::mesh::net::NetOptions::default());
    assert!(net.is_ok(), "{:?}", net.err());
}

/// Points of a typed surface too far out are left out, as poles are, and the rest is
/// drawn: the whole object used to be refused, naming a "vertex 1".
#[test]
fn points_too_far_out_are_left_out_as_poles_are() {
    // x = 1e12 at u = 1: the last column goes.
    let m = build("surface: u in [0, 1], v in [0, 1]; (u^40 * 1e12, v, u, v) @ 4x4");
    assert!(!m.vertices().is_empty());
    assert!(
        m.vertices().iter().all(|v| v.x.abs() <= 1e9),
        "nothing beyond 1e9"
    );
    // The columns u = 0 to 0.75 stay: 4 of 5, each of 5 points.
    assert_eq!(m.vertices().len(), 20);
    // All of it too far: refused, saying why.
    let e = mesh::builtin("surface: u in [0, 1], v in [0, 1]; (u*1e308 + 1e300, v, u, v) @ 4x4")
        .expect_err("too far")
        .to_string();
    assert!(
        e.contains("no finite point in its domain (coordinates within ±1e9)"),
        "{e}"
    );
}
