//! The grand antiprism (Conway and Guy, 1965), one of the two convex uniform polychora
//! that Wythoff's construction does not give: the 600-cell less the twenty vertices of two
//! completely orthogonal great decagons. Each removed vertex's icosahedral neighbourhood,
//! less its two neighbours on the decagon, is a pentagonal antiprism; the 600-cell's
//! tetrahedra that keep all their vertices stay. 100 vertices, 500 edges, 720 faces (700
//! triangles, 20 pentagons), 320 cells (300 tetrahedra, 20 antiprisms).

use std::collections::{BTreeSet, HashMap};

use glam::Vec4;

use super::{Mesh4, MeshError};

/// Builds the grand antiprism at the 600-cell's size.
pub fn grand_antiprism() -> Result<Mesh4, MeshError> {
    let c = super::builtin("600-cell")?;
    let vs = c.vertices();
    let n = vs.len();
    let mut near: Vec<BTreeSet<u32>> = vec![BTreeSet::new(); n];
    for &[a, b] in c.edges() {
        near[a as usize].insert(b);
        near[b as usize].insert(a);
    }
    let (ring_a, ring_b) = orthogonal_decagons(vs, &near).ok_or_else(|| {
        MeshError::BadParameters("no two orthogonal decagons found in the 600-cell (a bug)".into())
    })?;
    let mut removed = vec![false; n];
    for &r in ring_a.iter().chain(&ring_b) {
        removed[r as usize] = true;
    }
    let kept = super::diminish::Kept::new(&c, removed);
    // Faces: the 600-cell's triangles that keep their corners, then the pentagons.
    let mut faces: Vec<Vec<u32>> = Vec::new();
    let mut face_of: HashMap<Vec<u32>, u32> = HashMap::new();
    let mut add_face = |f: Vec<u32>, faces: &mut Vec<Vec<u32>>| -> u32 {
        let mut key = f.clone();
        key.sort_unstable();
        *face_of.entry(key).or_insert_with(|| {
            faces.push(f);
            faces.len() as u32 - 1
        })
    };
    let mut cells: Vec<Vec<u32>> = Vec::new();
    let mut types: Vec<u32> = Vec::new();
    for cell in c.cells() {
        if super::diminish::corners(&c, cell)
            .iter()
            .all(|&v| kept.kept(v))
        {
            let fs = cell
                .iter()
                .map(|&f| add_face(kept.renumber(&c.faces()[f as usize]), &mut faces))
                .collect();
            cells.push(fs);
            types.push(1);
        }
    }
    for ring in [&ring_a, &ring_b] {
        for (k, &r) in ring.iter().enumerate() {
            let (prev, next) = (ring[(k + 9) % 10], ring[(k + 1) % 10]);
            let mut fs = Vec::new();
            let mut around = BTreeSet::new();
            for side in [prev, next] {
                let pentagon = cycle(&near, near[r as usize].intersection(&near[side as usize]));
                around.extend(pentagon.iter().copied());
                fs.push(add_face(kept.renumber(&pentagon), &mut faces));
            }
            // The lateral triangles: every three mutually adjacent vertices of the ten.
            let ten: Vec<u32> = around.iter().copied().collect();
            for (i, &a) in ten.iter().enumerate() {
                for (j, &b) in ten.iter().enumerate().skip(i + 1) {
                    for &t in &ten[j + 1..] {
                        let adj = |x: u32, y: u32| near[x as usize].contains(&y);
                        if adj(a, b) && adj(b, t) && adj(a, t) {
                            let f = kept.renumber(&[a, b, t]);
                            fs.push(add_face(f, &mut faces));
                        }
                    }
                }
            }
            cells.push(fs);
            types.push(0);
        }
    }
    Mesh4::new("grand-antiprism", kept.vertices, kept.edges, faces, cells)?.with_cell_types(
        types,
        vec!["pentagonal antiprism".into(), "tetrahedron".into()],
    )
}

/// The five vertices `set` (a pentagon of the 600-cell's edges) in cyclic order.
fn cycle<'a>(near: &[BTreeSet<u32>], set: impl Iterator<Item = &'a u32>) -> Vec<u32> {
    let set: Vec<u32> = set.copied().collect();
    let mut order = Vec::with_capacity(set.len());
    let Some(&first) = set.first() else {
        return order;
    };
    order.push(first);
    while order.len() < set.len() {
        let last = order[order.len() - 1];
        match set
            .iter()
            .find(|v| !order.contains(v) && near[last as usize].contains(v))
        {
            Some(&v) => order.push(v),
            None => break,
        }
    }
    order
}

/// Two great decagons of the 600-cell's vertices in completely orthogonal planes: one
/// through vertex 0 and a neighbour, and the vertices orthogonal to all of it.
fn orthogonal_decagons(vs: &[Vec4], near: &[BTreeSet<u32>]) -> Option<(Vec<u32>, Vec<u32>)> {
    let r2 = vs[0].length_squared();
    let v1 = *near[0].iter().next()?;
    // On a great decagon each vertex is 2 cos 36° times the last less the one before.
    let step = 2.0 * 36f32.to_radians().cos();
    let mut ring = vec![0u32, v1];
    while ring.len() < 10 {
        let (a, b) = (ring[ring.len() - 2], ring[ring.len() - 1]);
        let want = vs[b as usize] * step - vs[a as usize];
        let next = (0..vs.len() as u32).min_by(|&x, &y| {
            let dx = vs[x as usize].distance_squared(want);
            let dy = vs[y as usize].distance_squared(want);
            dx.total_cmp(&dy)
        })?;
        ring.push(next);
    }
    let (p, q) = (vs[0], vs[v1 as usize]);
    let other: Vec<u32> = (0..vs.len() as u32)
        .filter(|&i| {
            let v = vs[i as usize];
            v.dot(p).abs() < 1e-3 * r2 && v.dot(q).abs() < 1e-3 * r2
        })
        .collect();
    if other.len() != 10 {
        return None;
    }
    // Put the second ring in order too, by walking its edges.
    let ordered = cycle(near, other.iter());
    (ordered.len() == 10).then_some((ring, ordered))
}
