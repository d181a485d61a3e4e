//! Nets: for the regular polychora and several uniform ones, the tree spans the cells and
//! joins only cells that share a face, every cell stays congruent at every fold, parent
//! and child keep their shared vertices together, t = 0 is the polychoron, and at t = 1
//! every vertex lies in the root's 3-flat and no cell pokes into another. The flat
//! coordinates, the root's 3-flat and the inside tests are all computed here, from the
//! mesh, not by the net code.

use glam::{DVec3, DVec4};
use hyperarc::mesh::net::{Net, NetError, NetOptions, TreeKind};
use hyperarc::mesh::{self, Mesh4};

const FORMS: [&str; 10] = [
    "5-cell",
    "tesseract",
    "16-cell",
    "24-cell",
    "120-cell",
    "600-cell",
    "x3x3o3o",
    "x4o3o3x",
    "o4x3x3o",
    "duoprism:5,7",
];

const FOLDS: [f64; 5] = [0.0, 0.25, 0.5, 0.9, 1.0];

fn build(name: &str) -> Mesh4 {
    mesh::builtin(name).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn net(m: &Mesh4, options: &NetOptions) -> Net {
    Net::new(m, options).unwrap_or_else(|e| panic!("{}: {e}", m.name()))
}

/// Each cell's distinct vertex ids, sorted, from the mesh.
fn cell_ids(m: &Mesh4, c: usize) -> Vec<u32> {
    let mut ids: Vec<u32> = m.cells()[c]
        .iter()
        .flat_map(|&f| m.faces()[f as usize].iter().copied())
        .collect();
    ids.sort_unstable();
    ids.dedup();
    ids
}

/// The faces of cell `c` as sorted vertex sets.
fn face_sets(m: &Mesh4, c: usize) -> Vec<Vec<u32>> {
    m.cells()[c]
        .iter()
        .map(|&f| {
            let mut s = m.faces()[f as usize].clone();
            s.sort_unstable();
            s
        })
        .collect()
}

fn original(m: &Mesh4, c: usize) -> Vec<DVec4> {
    cell_ids(m, c)
        .iter()
        .map(|&v| m.vertices()[v as usize].as_dvec4())
        .collect()
}

#[test]
fn the_tree_spans_the_cells_and_joins_only_cells_that_share_a_face() {
    for name in FORMS {
        let m = build(name);
        let n = net(&m, &NetOptions::default());
        let tree = n.tree();
        assert_eq!(tree.len(), m.cells().len() - 1, "{name}: a spanning tree");
        let mut reached = vec![false; m.cells().len()];
        reached[n.root()] = true;
        for [parent, child] in &tree {
            assert!(
                reached[*parent],
                "{name}: parent {parent} comes before child {child}"
            );
            assert!(!reached[*child], "{name}: cell {child} joined twice");
            reached[*child] = true;
            let shared = face_sets(&m, *parent)
                .iter()
                .filter(|f| face_sets(&m, *child).contains(f))
                .count();
            assert!(
                shared >= 1,
                "{name}: cells {parent} and {child} share no face"
            );
        }
        assert!(
            reached.iter().all(|r| *r),
            "{name}: every cell is in the tree"
        );
    }
}

#[test]
fn every_cell_stays_congruent_and_joined_to_its_parent_at_every_fold() {
    for name in FORMS {
        let m = build(name);
        let n = net(&m, &NetOptions::default());
        let ids: Vec<Vec<u32>> = (0..m.cells().len()).map(|c| cell_ids(&m, c)).collect();
        let scale = f64::from(m.circumradius());
        for t in FOLDS {
            let rows = n.cell_vertices(t).expect("a fold in range");
            for (c, row) in rows.iter().enumerate() {
                assert_eq!(
                    n.cell_ids()[c],
                    ids[c].as_slice(),
                    "{name}: rows are the ids"
                );
                let before = original(&m, c);
                for i in 0..row.len() {
                    for j in i + 1..row.len() {
                        let d0 = before[i].distance(before[j]);
                        let d = row[i].distance(row[j]);
                        assert!(
                            (d - d0).abs() < 1e-5 * scale,
                            "{name} t={t}: cell {c} changed shape ({d0} → {d})"
                        );
                    }
                }
            }
            for [p, c] in n.tree() {
                let mut together = 0;
                for (i, v) in ids[c].iter().enumerate() {
                    if let Ok(j) = ids[p].binary_search(v) {
                        together += 1;
                        assert!(
                            rows[c][i].distance(rows[p][j]) < 1e-5 * scale,
                            "{name} t={t}: cells {p} and {c} come apart at vertex {v}"
                        );
                    }
                }
                assert!(together >= 3, "{name}: a whole face is shared");
            }
        }
    }
}

#[test]
fn fold_zero_is_the_polychoron_exactly() {
    for name in FORMS {
        let m = build(name);
        let n = net(&m, &NetOptions::default());
        for (c, row) in n
            .cell_vertices(0.0)
            .expect("0 is a fold")
            .iter()
            .enumerate()
        {
            assert_eq!(row, &original(&m, c), "{name}: cell {c} at t = 0");
        }
    }
}

/// An orthonormal basis of the root cell's 3-flat and its normal, from the mesh's own
/// vertices (Gram–Schmidt here, not the net's).
fn root_flat(m: &Mesh4, root: usize) -> (DVec4, [DVec4; 3], DVec4) {
    let pts = original(m, root);
    let o = pts[0];
    let mut basis: Vec<DVec4> = Vec::new();
    for p in &pts[1..] {
        let mut r = *p - o;
        for e in &basis {
            r -= r.dot(*e) * *e;
        }
        if r.length() > 1e-6 && basis.len() < 3 {
            basis.push(r.normalize());
        }
    }
    let mut normal = DVec4::ZERO;
    for mut a in [DVec4::X, DVec4::Y, DVec4::Z, DVec4::W] {
        for e in &basis {
            a -= a.dot(*e) * *e;
        }
        if a.length() > normal.length() {
            normal = a;
        }
    }
    (o, [basis[0], basis[1], basis[2]], normal.normalize())
}

/// The flat net's cells in 3D coordinates of the root's 3-flat.
fn flat(m: &Mesh4, n: &Net) -> Vec<Vec<DVec3>> {
    let (o, [e1, e2, e3], normal) = root_flat(m, n.root());
    let scale = f64::from(m.circumradius());
    n.cell_vertices(1.0)
        .expect("1 is a fold")
        .iter()
        .map(|row| {
            row.iter()
                .map(|v| {
                    let d = *v - o;
                    assert!(
                        d.dot(normal).abs() < 1e-5 * scale,
                        "{v} is off the root's 3-flat"
                    );
                    DVec3::new(d.dot(e1), d.dot(e2), d.dot(e3))
                })
                .collect()
        })
        .collect()
}

/// Whether `p` is inside cell `c` (all its face planes) by more than `margin`.
fn inside(m: &Mesh4, cells: &[Vec<DVec3>], c: usize, p: DVec3, margin: f64) -> bool {
    let ids = cell_ids(m, c);
    let pts = &cells[c];
    let centre = pts.iter().copied().sum::<DVec3>() / pts.len() as f64;
    face_sets(m, c).iter().all(|f| {
        let at = |v: u32| pts[ids.binary_search(&v).expect("a vertex of the cell")];
        let (a, b, d) = (at(f[0]), at(f[1]), at(f[2]));
        let mut normal = (b - a).cross(d - a).normalize();
        if normal.dot(centre - a) < 0.0 {
            normal = -normal;
        }
        (p - a).dot(normal) > margin
    })
}

/// Points well inside each cell: its centroid and its corners pulled a fifth of the way in.
fn samples(cell: &[DVec3]) -> Vec<DVec3> {
    let centre = cell.iter().copied().sum::<DVec3>() / cell.len() as f64;
    std::iter::once(centre)
        .chain(cell.iter().map(|p| centre + (*p - centre) * 0.8))
        .collect()
}

/// Pairs (i, j) where a sample point of i lies inside j.
fn poking(m: &Mesh4, cells: &[Vec<DVec3>]) -> Vec<(usize, usize)> {
    let margin = 1e-6 * f64::from(m.circumradius());
    let mut out = Vec::new();
    for i in 0..cells.len() {
        for j in 0..cells.len() {
            if i != j
                && samples(&cells[i])
                    .iter()
                    .any(|&p| inside(m, cells, j, p, margin))
            {
                out.push((i, j));
            }
        }
    }
    out
}

#[test]
fn the_flat_net_lies_in_the_roots_flat_and_no_cell_pokes_into_another() {
    for name in FORMS {
        let m = build(name);
        let n = net(&m, &NetOptions::default());
        assert_eq!(
            n.search().overlaps,
            Some(0),
            "{name}: {}",
            n.search().describe()
        );
        let cells = flat(&m, &n);
        assert_eq!(poking(&m, &cells), Vec::new(), "{name}");
    }
}

#[test]
fn every_root_gives_a_net_in_that_roots_flat() {
    let m = build("24-cell");
    for root in [0, 5, 23] {
        let n = net(
            &m,
            &NetOptions {
                root: Some(root),
                ..NetOptions::default()
            },
        );
        assert_eq!(n.root(), root);
        // `flat` asserts every vertex is in the root's 3-flat.
        let cells = flat(&m, &n);
        assert_eq!(poking(&m, &cells), Vec::new(), "root {root}");
    }
}

#[test]
fn an_overlapping_tree_is_found_out_and_a_better_one_is_searched_for() {
    // Random tree 2 of the omnitruncated 5-cell folds two cells into each other.
    let m = build("x3x3x3x");
    let one = NetOptions {
        seed: 2,
        tries: 1,
        ..NetOptions::default()
    };
    let bad = net(&m, &one);
    assert_eq!(bad.search().tree, TreeKind::Random(2));
    let reported = bad.search().overlaps.expect("convex cells are checked");
    assert!(reported > 0, "{}", bad.search().describe());
    assert!(
        !poking(&m, &flat(&m, &bad)).is_empty(),
        "the overlap is real"
    );
    assert!(
        bad.search()
            .describe()
            .contains("no overlap-free net found in 1 try")
    );
    // Given more tries, the search goes on to a tree whose net is clean.
    let n = net(
        &m,
        &NetOptions {
            seed: 2,
            tries: 20,
            ..NetOptions::default()
        },
    );
    assert_eq!(n.search().overlaps, Some(0));
    assert!(n.search().tries > 1);
    assert_eq!(poking(&m, &flat(&m, &n)), Vec::new());
}

#[test]
fn bad_values_fail_with_a_message_naming_the_range() {
    let m = build("tesseract");
    let n = net(&m, &NetOptions::default());
    for t in [-0.1, 1.5, f64::NAN] {
        let e = n.cell_vertices(t).expect_err("out of range");
        assert!(
            e.to_string()
                .contains("0 (the polychoron) to 1 (the flat net)"),
            "{e}"
        );
    }
    let e = Net::new(
        &m,
        &NetOptions {
            root: Some(8),
            ..NetOptions::default()
        },
    )
    .expect_err("no cell 8");
    assert_eq!(
        e,
        NetError::RootOutOfRange {
            root: 8,
            count: 8,
            name: m.name().into()
        }
    );
    assert!(e.to_string().contains("cells 0 to 7"), "{e}");
    let e = Net::new(
        &m,
        &NetOptions {
            tries: 0,
            ..NetOptions::default()
        },
    )
    .expect_err("0 tries");
    assert!(e.to_string().contains("1 to 10000"), "{e}");
    let torus = build("clifford-torus:16,16");
    let e = Net::new(&torus, &NetOptions::default()).expect_err("no cells");
    assert!(e.to_string().contains("has no cells"), "{e}");
}

/// Golden images, which a person has looked at: the tesseract unfolding (t = 0, ½, 1:
/// the Dalí cross) and the flat 120-cell net, each drawn as `render --view net` draws it.
#[test]
fn net_golden_images() {
    use hyperarc::math::Rot4;
    use hyperarc::scene::{NetSettings, net::shown_mesh};
    let mut g = crate::common::golden::Goldens::default();
    let rot = Rot4::IDENTITY;
    for (name, form, fold) in [
        ("net-tesseract-0", "tesseract", 0.0),
        ("net-tesseract-half", "tesseract", 0.5),
        ("net-tesseract-1", "tesseract", 1.0),
        ("net-120-cell-1", "120-cell", 1.0),
    ] {
        let source = build(form);
        let settings = NetSettings {
            shown: true,
            fold,
            ..NetSettings::default()
        };
        let m = shown_mesh(&source, &settings)
            .expect("a net")
            .expect("shown");
        let Some(r) = crate::common::gpu::gpu_or_skip("net_golden_images")
            .map(|_| hyperarc::render::HeadlessRender::new(true, &m).expect("renderer"))
        else {
            return;
        };
        let scene = crate::common::golden::preset_scene(&m, &rot);
        let img = r.render(&scene.view(), &rot, [320, 200]).expect("render");
        g.check(name, &img, [320, 200]);
    }
    g.finish();
}

#[test]
fn the_fold_is_a_keyframe_channel_straight_between_two_keys() {
    use hyperarc::anim::{Animation, Interpolation, Keyframe, Player};
    use hyperarc::math::Rot4;
    let mut a = Keyframe::new(0.0, Rot4::IDENTITY);
    a.net_fold = Some(0.0);
    let mut b = Keyframe::new(4.0, Rot4::IDENTITY);
    b.net_fold = Some(1.0);
    let anim = Animation::new(Interpolation::Slerp, vec![a, b.clone()]);
    let player = Player::new(&anim).expect("valid");
    for (t, want) in [(0.0, 0.0), (1.0, 0.25), (2.0, 0.5), (4.0, 1.0)] {
        let got = player.frame(t).net_fold.expect("keys set a fold");
        assert!((got - want).abs() < 1e-6, "t = {t}: {got}");
    }
    // It survives the file, and a fold out of range is refused with its name.
    let text = anim.to_json().expect("JSON");
    assert!(text.contains("\"net_fold\": 1.0"), "{text}");
    b.net_fold = Some(1.5);
    let bad = Animation::new(
        Interpolation::Slerp,
        vec![Keyframe::new(0.0, Rot4::IDENTITY), b],
    );
    let text = bad.to_json().expect("JSON");
    let e = Animation::from_json(&text)
        .expect_err("1.5 is no fold")
        .to_string();
    assert!(
        e.contains("keyframe 1: net_fold 1.5 is outside its range 0..=1"),
        "{e}"
    );
}

/// The overlap count stops at its limit, and says so.
#[test]
fn an_overlap_count_at_its_limit_says_at_least() {
    use hyperarc::mesh::net::{Search, TreeKind};
    let said = |n| {
        Search {
            tries: 4,
            tree: TreeKind::Random(1),
            overlaps: Some(n),
        }
        .describe()
    };
    assert!(
        said(10_000).ends_with("(at least 10000 pairs of cells)"),
        "{}",
        said(10_000)
    );
    assert!(said(3).ends_with("(3 pairs of cells)"), "{}", said(3));
    assert!(said(1).ends_with("(1 pair of cells)"), "{}", said(1));
}

/// The turn that lays a net flat: its root's normal onto the eye's axis, +w or −w,
/// whichever is nearer, by the shortest turn.
#[test]
fn lay_flat_turns_the_roots_normal_onto_the_nearer_end_of_the_w_axis() {
    use hyperarc::math::{Plane, Rot4};
    use hyperarc::scene::net::lay_flat;
    let id = Rot4::IDENTITY;
    let (_, angle) = lay_flat(DVec4::W, &id).expect("turn");
    assert!(angle.abs() < 1e-12, "already flat: {angle}");
    // A normal turned 30° from +w toward x: back by 30°.
    let tilted = Rot4::from_plane_angle(Plane::Xw, 30f64.to_radians()).expect("plane");
    let (turn, angle) = lay_flat(DVec4::W, &tilted).expect("turn");
    assert!((angle - 30.0).abs() < 1e-9, "{angle}");
    let n = (turn * tilted).rotate(DVec4::W);
    assert!((n - DVec4::W).length() < 1e-12, "{n}");
    // 120° from +w is 60° from −w: onto −w, by 60°.
    let far = Rot4::from_plane_angle(Plane::Xw, 120f64.to_radians()).expect("plane");
    let (turn, angle) = lay_flat(DVec4::W, &far).expect("turn");
    assert!((angle - 60.0).abs() < 1e-9, "{angle}");
    let n = (turn * far).rotate(DVec4::W);
    assert!((n + DVec4::W).length() < 1e-12, "{n}");
    assert!(lay_flat(DVec4::ZERO, &id).is_err());
}

/// The shown net's root normal is the mesh's w axis: every vertex of the flat net, as
/// drawn, has one w (the root's 3-flat), and the normal points to the side away from the
/// mesh's centre (which the frame puts at w = 0 for the polychoron, t = 0).
#[test]
fn the_shown_roots_normal_is_the_w_axis_of_the_drawn_net() {
    for name in ["tesseract", "24-cell", "x3x3o3o", "duoprism:5,7"] {
        let m = build(name);
        for root in [0, 1] {
            let n = net(
                &m,
                &NetOptions {
                    root: Some(root),
                    ..NetOptions::default()
                },
            );
            let normal = n.shown_root_normal();
            assert!(
                (normal - DVec4::W).length() < 1e-9,
                "{name} root {root}: {normal}"
            );
            let flat = n.mesh(1.0).expect("mesh");
            let ws: Vec<f32> = flat.vertices().iter().map(|v| v.w).collect();
            let (lo, hi) = ws
                .iter()
                .fold((f32::MAX, f32::MIN), |(a, b), &w| (a.min(w), b.max(w)));
            assert!(
                hi - lo < 1e-4 * hi.abs().max(1.0),
                "{name} root {root}: w in {lo}..{hi}"
            );
            assert!(lo > 0.0, "{name} root {root}: on the +w side, {lo}");
        }
    }
}
