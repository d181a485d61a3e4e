//! The snub 24-cell, `s3s4o3o`: the alternated truncated 24-cell, built as the 600-cell
//! less the 24 vertices of an inscribed 24-cell (Gosset's construction). No two of those
//! are neighbours, so each leaves its icosahedral neighbourhood as an icosahedron cell;
//! the 600-cell's other tetrahedra stay. 96 vertices, 432 edges, 480 triangles, 144 cells
//! (24 icosahedra, 120 tetrahedra).

use std::collections::HashMap;

use glam::Vec4;

use super::{Mesh4, MeshError};

/// Builds the snub 24-cell at the 600-cell's size.
pub fn snub_24_cell() -> Result<Mesh4, MeshError> {
    let c = super::builtin("600-cell")?;
    let vs = c.vertices();
    let removed_set = inscribed_24_cell(vs).ok_or_else(|| {
        MeshError::BadParameters("no inscribed 24-cell found in the 600-cell (a bug)".into())
    })?;
    let mut removed = vec![false; vs.len()];
    for &r in &removed_set {
        removed[r as usize] = true;
    }
    let k = super::diminish::Kept::new(&c, removed);
    // Every kept triangle is a face; cells: the kept tetrahedra, and an icosahedron for
    // each removed vertex (the triangles of its neighbours).
    let mut faces = Vec::new();
    let mut face_of: HashMap<Vec<u32>, u32> = HashMap::new();
    let mut face_ids_of_vertex: HashMap<u32, Vec<u32>> = HashMap::new();
    for f in c.faces() {
        if f.iter().all(|&v| k.kept(v)) {
            let mut key = f.clone();
            key.sort_unstable();
            face_of.insert(key, faces.len() as u32);
            faces.push(k.renumber(f));
        }
    }
    let mut cells: Vec<Vec<u32>> = Vec::new();
    let mut types = Vec::new();
    for cell in c.cells() {
        let corners = super::diminish::corners(&c, cell);
        if corners.iter().all(|&v| k.kept(v)) {
            let fs = cell
                .iter()
                .filter_map(|&f| {
                    let mut key = c.faces()[f as usize].clone();
                    key.sort_unstable();
                    face_of.get(&key).copied()
                })
                .collect();
            cells.push(fs);
            types.push(1);
        } else if let Some(&r) = corners.iter().find(|&&v| !k.kept(v)) {
            // The tetrahedron's face opposite the removed vertex is the icosahedron's.
            let mut opposite: Vec<u32> = corners.iter().copied().filter(|&v| v != r).collect();
            opposite.sort_unstable();
            if let Some(&f) = face_of.get(&opposite) {
                face_ids_of_vertex.entry(r).or_default().push(f);
            }
        }
    }
    for r in removed_set {
        if let Some(fs) = face_ids_of_vertex.remove(&r) {
            cells.push(fs);
            types.push(0);
        }
    }
    Mesh4::new("snub-24-cell", k.vertices, k.edges, faces, cells)?
        .with_cell_types(types, vec!["icosahedron".into(), "tetrahedron".into()])
}

/// The 24 vertices of a 24-cell inscribed in the 600-cell, through vertex 0: vertices whose
/// every two make an angle of 60°, 90°, 120° or 180° (no 600-cell neighbours among them),
/// found by a small backtracking search.
fn inscribed_24_cell(vs: &[Vec4]) -> Option<Vec<u32>> {
    let r2 = vs[0].length_squared();
    let fits = |a: usize, b: usize| {
        let c = vs[a].dot(vs[b]) / r2;
        [-1.0, -0.5, 0.0, 0.5].iter().any(|t| (c - t).abs() < 1e-3)
    };
    let candidates: Vec<usize> = (1..vs.len()).filter(|&i| fits(0, i)).collect();
    let mut chosen = vec![0usize];
    fn grow(
        chosen: &mut Vec<usize>,
        candidates: &[usize],
        from: usize,
        fits: &dyn Fn(usize, usize) -> bool,
        steps: &mut u32,
    ) -> bool {
        if chosen.len() == 24 {
            return true;
        }
        *steps += 1;
        if *steps > 200_000 {
            return false;
        }
        for k in from..candidates.len() {
            let v = candidates[k];
            if chosen.iter().all(|&c| fits(c, v)) {
                chosen.push(v);
                if grow(chosen, candidates, k + 1, fits, steps) {
                    return true;
                }
                chosen.pop();
            }
        }
        false
    }
    let mut steps = 0;
    grow(&mut chosen, &candidates, 0, &fits, &mut steps)
        .then(|| chosen.into_iter().map(|i| i as u32).collect())
}
