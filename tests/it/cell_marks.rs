//! Cells the user marked (hidden, highlighted, or picked: its card shows it gold) in the
//! default translucent style: the picture keeps its look, less the faces, edges and vertex
//! dots that only hidden cells hold, and the highlighted cells drawn again in gold.

use crate::common;

use glam::{Vec2, Vec4};
use hyperarc::mesh::{self, Mesh4};
use hyperarc::scene::Scene;
use hyperarc::scene::pick::{self, Element};

// The picture's size: the one `pick::framed_scene` frames for.
use crate::pick::{H, W};

/// The tesseract's cell whose centre is `c` (an axis vector, ±1).
fn cell_at(m: &Mesh4, c: Vec4) -> u32 {
    (0..m.cells().len())
        .find(|&i| pick::centre(m, Element::Cell(i)).is_ok_and(|p| (p - c).length() < 1e-5))
        .and_then(|i| u32::try_from(i).ok())
        .unwrap_or_else(|| panic!("a cell centred at {c}"))
}

/// The four cells that meet at the vertex (1, 1, 1, 1): x = 1, y = 1, z = 1 and w = 1.
fn cells_at_the_far_corner(m: &Mesh4) -> Vec<u32> {
    [Vec4::X, Vec4::Y, Vec4::Z, Vec4::W]
        .map(|c| cell_at(m, c))
        .to_vec()
}

#[test]
fn a_dot_is_left_out_only_when_every_cell_holding_it_is_hidden() {
    let m = mesh::tesseract();
    assert_eq!(mesh::shown_vertices(&m), None, "nothing marked");
    let one = cell_at(&m, Vec4::X);
    assert_eq!(
        mesh::shown_vertices(&m.clone().with_cell_marks(&[], &[one])),
        None,
        "highlighting hides nothing"
    );
    // Each vertex lies in four cells (one per axis): hiding one leaves every vertex held.
    assert_eq!(
        mesh::shown_vertices(&m.clone().with_cell_marks(&[one], &[])),
        Some(vec![true; 16])
    );
    let far = cells_at_the_far_corner(&m);
    let shown = mesh::shown_vertices(&m.clone().with_cell_marks(&far, &[])).expect("hidden");
    let gone: Vec<Vec4> = m
        .vertices()
        .iter()
        .zip(&shown)
        .filter(|(_, s)| !**s)
        .map(|(v, _)| *v)
        .collect();
    assert_eq!(
        gone,
        vec![Vec4::ONE],
        "only the corner the four cells share"
    );
    let all: Vec<u32> = (0..8).collect();
    assert_eq!(
        mesh::shown_vertices(&m.clone().with_cell_marks(&all, &[])),
        Some(vec![false; 16])
    );
}

/// Keeps a picture in the temporary folder, to look at.
fn save(name: &str, img: &[u8]) {
    let _ = image::save_buffer(
        std::env::temp_dir().join(format!("hyperarc-cell-marks-{name}.png")),
        img,
        W,
        H,
        image::ExtendedColorType::Rgba8,
    );
}

/// Pixels that are brighter in red in `after` than in `before` and yellow there (the
/// highlight mixed into a translucent face is a pale gold: blue well below red).
fn turned_gold(before: &[u8], after: &[u8]) -> usize {
    before
        .chunks(4)
        .zip(after.chunks(4))
        .filter(|(b, a)| {
            a[0] > 180
                && u16::from(a[0]) > u16::from(b[0]) + 50
                && u16::from(a[2]) + 40 < u16::from(a[0])
        })
        .count()
}

/// Pixels that differ from the top-left one (the background).
fn drawn(img: &[u8]) -> usize {
    let bg = &img[..4];
    img.chunks(4).filter(|p| p != &bg).count()
}

#[test]
fn marked_cells_keep_the_vertex_dots_and_a_picked_cell_shows_gold() {
    let m = mesh::tesseract();
    let rot = crate::pick::generic();
    let mut scene = crate::pick::framed_scene(&m, &rot);
    assert!(
        scene.style.vertices && scene.style.faces && !scene.style.cells.active(),
        "the default style draws dots and faces, not cell by cell"
    );
    let Some(mut r) = common::gpu::gpu_or_skip("marked_cells_keep_the_vertex_dots")
        .map(|_| hyperarc::render::HeadlessRender::new(false, &m).expect("renderer"))
    else {
        return;
    };
    let mut draw = |scene: &Scene, hidden: &[u32], lit: &[u32]| {
        r.set_mesh(&m.clone().with_cell_marks(hidden, lit))
            .expect("upload");
        r.render(&scene.view(), &rot, [W, H]).expect("render")
    };
    // The picked cell's gold comes from the shown mesh alone: the style marks nothing.
    let front = match crate::pick::at_the_middle(&m, &rot, &scene) {
        Some(Element::Cell(c)) => u32::try_from(c).expect("small"),
        other => panic!("a cell at the middle: {other:?}"),
    };
    assert!(scene.style.marks.hidden.is_empty() && scene.style.marks.highlighted.is_empty());
    let plain = draw(&scene, &[], &[]);
    let lit = draw(&scene, &[], &[front]);
    save("plain", &plain);
    save("lit", &lit);
    let yellower = turned_gold(&plain, &lit);
    assert!(
        yellower > 1000,
        "the picked cell is drawn gold: {yellower} pixels turned yellow"
    );

    // The dots alone: one cell hidden leaves all sixteen; the four cells at (1, 1, 1, 1)
    // hidden take its dot away, and only it.
    scene.style.faces = false;
    scene.style.edges = false;
    let dots = draw(&scene, &[], &[]);
    let one_hidden = draw(&scene, &[cell_at(&m, Vec4::X)], &[]);
    let far_hidden = draw(&scene, &cells_at_the_far_corner(&m), &[]);
    save("dots", &dots);
    save("one-hidden", &one_hidden);
    save("far-hidden", &far_hidden);
    // The edges alone: one hidden cell leaves every edge (each lies in three cells) drawn
    // exactly as before, not once per cell; the four at (1, 1, 1, 1) take the corner's
    // four edges with them.
    let mut edges_only = scene.clone();
    edges_only.style.edges = true;
    let edges = draw(&edges_only, &[], &[]);
    let edges_one_hidden = draw(&edges_only, &[cell_at(&m, Vec4::X)], &[]);
    let edges_far_hidden = draw(&edges_only, &cells_at_the_far_corner(&m), &[]);
    save("edges-one-hidden", &edges_one_hidden);
    save("edges-far-hidden", &edges_far_hidden);
    assert_eq!(
        common::golden::differing_pixels(&edges, &edges_one_hidden),
        0,
        "one hidden cell keeps the look"
    );
    assert!(
        drawn(&edges_far_hidden) < drawn(&edges),
        "the corner's edges are gone: {} of {} pixels",
        drawn(&edges_far_hidden),
        drawn(&edges)
    );
    assert!(
        drawn(&dots) > 16 * 20,
        "the dots are drawn: {}",
        drawn(&dots)
    );
    assert_eq!(
        common::golden::differing_pixels(&dots, &one_hidden),
        0,
        "one hidden cell keeps every dot"
    );
    let lost = drawn(&dots) - drawn(&far_hidden).min(drawn(&dots));
    assert!(
        lost > 10 && lost < drawn(&dots) / 8,
        "one dot of sixteen gone: {lost} of {} pixels",
        drawn(&dots)
    );
}

#[test]
fn what_only_hidden_cells_hold_is_neither_drawn_nor_picked() {
    let m = mesh::tesseract();
    let far = cells_at_the_far_corner(&m);
    let marked = m.clone().with_cell_marks(&far, &[]);
    let rot = crate::pick::generic();
    let mut scene = crate::pick::framed_scene(&m, &rot);
    scene.style.vertex_size = 12.0;
    let view = scene.view();
    // The six faces between two of the four hidden cells, found here from the cells' lists.
    let only_hidden: Vec<usize> = (0..m.faces().len())
        .filter(|f| {
            let holders: Vec<u32> = (0..8u32)
                .filter(|&c| m.cells()[c as usize].contains(&(*f as u32)))
                .collect();
            holders.iter().all(|c| far.contains(c))
        })
        .collect();
    assert_eq!(only_hidden.len(), 6, "{only_hidden:?}");
    let corner = m
        .vertices()
        .iter()
        .position(|&v| v == Vec4::ONE)
        .expect("the corner");
    // The CPU pick over the whole picture: the corner's dot is named without the marks,
    // never with them.
    let names_corner = |mesh: &Mesh4| {
        (0..H)
            .step_by(2)
            .flat_map(|y| (0..W).step_by(2).map(move |x| (x, y)))
            .any(|(x, y)| {
                let at = Vec2::new(x as f32 + 0.5, y as f32 + 0.5);
                pick::pick(mesh, &rot, &view, [W, H], 1.0, at) == Some(Element::Vertex(corner))
            })
    };
    assert!(names_corner(&m), "the corner's dot is there to pick");
    assert!(
        !names_corner(&marked),
        "its cells hidden, the corner is not picked"
    );

    let Some(mut r) = common::gpu::gpu_or_skip("what_only_hidden_cells_hold_is_neither_drawn")
        .map(|_| hyperarc::render::HeadlessRender::new(false, &m).expect("renderer"))
    else {
        return;
    };
    r.set_mesh(&marked).expect("upload");
    let gpu = r.face_ids(&view, &rot, [W, H], [0, 0, W, H]).expect("ids");
    assert!(
        gpu.iter().flatten().all(|f| !only_hidden.contains(f)),
        "the GPU draws a face only hidden cells hold"
    );
    let pixels = crate::pick::scatter(3000, [W, H]);
    let wrong = pixels
        .iter()
        .filter(|&&(x, y)| {
            let at = Vec2::new(x as f32 + 0.5, y as f32 + 0.5);
            gpu[(y * W + x) as usize] != pick::front_face_at(&marked, &rot, &view, [W, H], at)
        })
        .count();
    assert!(
        wrong * 200 <= pixels.len(),
        "the GPU's ids and the twin disagree on {wrong} of {} pixels",
        pixels.len()
    );
}

/// In a stereographic view, whose edges bend, the highlighted cell's gold bends with
/// them: every gold pixel lies on the CPU twin's arcs of that cell's edges, none along
/// their straight chords, and gold runs the length of every arc.
#[test]
fn a_highlighted_cell_bends_with_the_curved_edges() {
    use hyperarc::scene::curve;
    let m = mesh::tesseract();
    let rot = crate::pick::generic();
    let mut scene = common::screen::stereographic_framed(&m, &rot, [W, H]);
    let style = &mut scene.style;
    assert!(style.curved, "curved by default");
    (style.faces, style.vertices, style.color_by_w) = (false, false, false);
    (style.depth_cue, style.edge_width) = (0.0, 2.0);
    style.edge_color = [0.2, 0.3, 0.9];
    let Some(mut r) = common::gpu::gpu_or_skip("a_highlighted_cell_bends_with_the_curved_edges")
        .map(|_| hyperarc::render::HeadlessRender::new(false, &m).expect("renderer"))
    else {
        return;
    };
    let cell = cell_at(&m, Vec4::X);
    let mut draw = |lit: &[u32]| {
        r.set_mesh(&m.clone().with_cell_marks(&[], lit))
            .expect("upload");
        r.render(&scene.view(), &rot, [W, H]).expect("render")
    };
    let plain = draw(&[]);
    let lit = draw(&[cell]);
    save("curved-plain", &plain);
    save("curved-lit", &lit);
    // The twin: the cell's edges, rotated onto the unit sphere (the shader's mesh scale),
    // sampled along their arcs.
    let world = |v: Vec4| rot.rotate_f32(v / m.circumradius());
    let to_image = |x: Vec4| {
        let (px, py) = common::screen::image_point(&scene, [W, H], x);
        Vec2::new(px, py)
    };
    let edges: Vec<(Vec4, Vec4)> = m.cells()[cell as usize]
        .iter()
        .flat_map(|&f| mesh::face_edges(&m.faces()[f as usize]))
        .map(|[a, b]| {
            (
                world(m.vertices()[a as usize]),
                world(m.vertices()[b as usize]),
            )
        })
        .collect();
    let arcs: Vec<Vec2> = edges
        .iter()
        .flat_map(|&(a, b)| (0..=256).map(move |i| (a, b, i as f32 / 256.0)))
        .map(|(a, b, t)| to_image(curve::edge_point(a, b, t, 1.0)))
        .collect();
    let bend = edges
        .iter()
        .map(|&(a, b)| {
            to_image(curve::edge_point(a, b, 0.5, 1.0)).distance(to_image(a.lerp(b, 0.5)))
        })
        .fold(0.0f32, f32::max);
    assert!(bend > 8.0, "some arc bends away from its chord: {bend} px");
    let gold: Vec<Vec2> = plain
        .chunks(4)
        .zip(lit.chunks(4))
        .enumerate()
        .filter(|(_, (b, a))| a[0] > 150 && u16::from(a[0]) > u16::from(b[0]) + 50 && a[2] < a[0])
        .map(|(i, _)| Vec2::new((i as u32 % W) as f32 + 0.5, (i as u32 / W) as f32 + 0.5))
        .collect();
    assert!(
        gold.len() > 200,
        "the cell is drawn gold: {} pixels",
        gold.len()
    );
    let off_arc = |p: &Vec2| arcs.iter().all(|q| q.distance(*p) > 3.0);
    let stray = gold.iter().filter(|p| off_arc(p)).count();
    assert_eq!(
        stray,
        0,
        "gold off the arcs (along the chords?): {stray} of {}",
        gold.len()
    );
    // And along every arc, gold near each sample away from the ends.
    for (k, &(a, b)) in edges.iter().enumerate() {
        for i in 4..=60 {
            let at = to_image(curve::edge_point(a, b, i as f32 / 64.0, 1.0));
            assert!(
                gold.iter().any(|g| g.distance(at) < 2.5),
                "edge {k}, t = {}: no gold at {at:?}",
                i as f32 / 64.0
            );
        }
    }
}

/// The highlighted cell's faces bend too: the gold covers what the same faces cover drawn
/// alone by the plain (curved) faces, not their flat triangles.
#[test]
fn a_highlighted_cells_faces_bend_with_the_curved_faces() {
    let m = mesh::tesseract();
    let rot = crate::pick::generic();
    let mut scene = common::screen::stereographic_framed(&m, &rot, [W, H]);
    let style = &mut scene.style;
    (style.edges, style.vertices, style.color_by_w) = (false, false, false);
    (style.depth_cue, style.face_opacity) = (0.0, 0.5);
    let Some(mut r) = common::gpu::gpu_or_skip("a_highlighted_cells_faces_bend")
        .map(|_| hyperarc::render::HeadlessRender::new(false, &m).expect("renderer"))
    else {
        return;
    };
    let cell = cell_at(&m, Vec4::X);
    // The cell's faces alone, on the same vertices (so the same sphere and scale).
    let faces: Vec<Vec<u32>> = m.cells()[cell as usize]
        .iter()
        .map(|&f| m.faces()[f as usize].clone())
        .collect();
    let alone = Mesh4::new(
        "one cube",
        m.vertices().to_vec(),
        Vec::new(),
        faces,
        Vec::new(),
    )
    .expect("mesh");
    let mut draw = |mesh: &Mesh4| {
        r.set_mesh(mesh).expect("upload");
        r.render(&scene.view(), &rot, [W, H]).expect("render")
    };
    let plain = draw(&m);
    let lit = draw(&m.clone().with_cell_marks(&[], &[cell]));
    let own = draw(&alone);
    save("curved-faces-lit", &lit);
    save("curved-faces-alone", &own);
    let changed = |a: &[u8], b: &[u8]| a.iter().zip(b).any(|(x, y)| x.abs_diff(*y) > 6);
    let bg = own[..4].to_vec();
    let gold: Vec<bool> = plain
        .chunks(4)
        .zip(lit.chunks(4))
        .map(|(b, a)| changed(a, b))
        .collect();
    let covered: Vec<bool> = own.chunks(4).map(|p| changed(p, &bg)).collect();
    let (g, c) = (
        gold.iter().filter(|&&x| x).count(),
        covered.iter().filter(|&&x| x).count(),
    );
    let apart = gold.iter().zip(&covered).filter(|(a, b)| a != b).count();
    assert!(c > 2000, "the cube's faces cover {c} pixels");
    assert!(
        apart * 50 < c,
        "gold {g} px and the curved faces {c} px differ in {apart} px"
    );
}

/// In the slice, a highlighted cell's section is striped, gold and dark: its colour alone
/// could be the sections' own orange.
#[test]
fn a_highlighted_section_is_striped() {
    let m = mesh::tesseract();
    let rot = crate::pick::generic();
    let mut scene = Scene::default();
    scene.slice.mode = hyperarc::scene::ViewMode::Slice;
    let Some(mut r) = common::gpu::gpu_or_skip("a_highlighted_section_is_striped")
        .map(|_| hyperarc::render::HeadlessRender::new(false, &m).expect("renderer"))
    else {
        return;
    };
    let all: Vec<u32> = (0..m.cells().len() as u32).collect();
    let mut draw = |lit: &[u32]| {
        r.set_mesh(&m.clone().with_cell_marks(&[], lit))
            .expect("upload");
        r.render(&scene.view(), &rot, [W, H]).expect("render")
    };
    let plain = draw(&[]);
    let lit = draw(&all);
    save("slice-plain", &plain);
    save("slice-lit", &lit);
    let bg = plain[..4].to_vec();
    let brightness = |p: &[u8]| f64::from(p[..3].iter().map(|&c| u32::from(c)).sum::<u32>());
    // Each section pixel against the same pixel unmarked: darker by half in the dark
    // stripes, about as bright (gold) in the others.
    let ratios: Vec<f64> = plain
        .chunks(4)
        .zip(lit.chunks(4))
        .filter(|(p, _)| *p != bg.as_slice() && brightness(p) > 60.0)
        .map(|(p, l)| brightness(l) / brightness(p))
        .collect();
    let share = |f: &dyn Fn(f64) -> bool| {
        ratios.iter().filter(|&&r| f(r)).count() as f64 / ratios.len().max(1) as f64
    };
    let (dark, gold) = (share(&|r| r < 0.6), share(&|r| r > 0.85));
    assert!(
        ratios.len() > 5000,
        "a section is drawn: {} px",
        ratios.len()
    );
    assert!(
        dark > 0.25 && gold > 0.25,
        "striped: {dark:.2} of the section dark, {gold:.2} gold"
    );
}
