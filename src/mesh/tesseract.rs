//! The tesseract (8-cell, hypercube) {4,3,3}: vertices (±1, ±1, ±1, ±1).

use glam::Vec4;

use super::Mesh4;

/// The tesseract with edge length 2: 16 vertices, 32 edges, 24 squares, 8 cubes.
///
/// Vertex i has coordinate k equal to +1 where bit k of i is set, −1 elsewhere. Edges join
/// vertices differing in one bit; a square fixes two coordinates; a cube fixes one.
#[must_use]
pub fn tesseract() -> Mesh4 {
    let vertices: Vec<Vec4> = (0..16u32)
        .map(|i| {
            Vec4::from_array(std::array::from_fn(|k| {
                if i >> k & 1 == 1 { 1.0 } else { -1.0 }
            }))
        })
        .collect();
    let mut edges = Vec::new();
    for i in 0..16u32 {
        for k in 0..4 {
            let j = i ^ (1 << k);
            if i < j {
                edges.push([i, j]);
            }
        }
    }
    // A square: free axes a < b, the other two bits fixed at `base`; its corners in cyclic
    // order are base, base+a, base+a+b, base+b.
    let mut faces = Vec::new();
    let mut face_axes = Vec::new();
    for a in 0..4 {
        for b in a + 1..4 {
            let free = (1u32 << a) | (1 << b);
            for base in (0..16u32).filter(|i| i & free == 0) {
                faces.push(vec![base, base | 1 << a, base | free, base | 1 << b]);
                face_axes.push((free, base));
            }
        }
    }
    // A cube: axis k fixed at 0 or 1; its faces are the squares lying in that hyperplane.
    let mut cells = Vec::new();
    for k in 0..4 {
        for side in [0u32, 1 << k] {
            let cell: Vec<u32> = face_axes
                .iter()
                .enumerate()
                .filter(|(_, (free, base))| free & (1 << k) == 0 && base & (1 << k) == side)
                .map(|(i, _)| i as u32)
                .collect();
            cells.push(cell);
        }
    }
    // Every index above is in range by construction.
    // The hyperoctahedral group moves any square, edge or vertex to any other.
    let orbits = super::Orbits {
        faces: vec![0; faces.len()],
        edges: vec![0; edges.len()],
        vertices: vec![0; vertices.len()],
    };
    // One type, named as the Wythoff forms name theirs, so its cards say "a cube".
    let types = vec![0; cells.len()];
    Mesh4::new("tesseract", vertices, edges, faces, cells)
        .and_then(|m| m.with_orbits(orbits))
        .and_then(|m| m.with_cell_types(types, vec!["cube".to_owned()]))
        .unwrap_or_else(|e| unreachable!("tesseract: {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_and_euler() {
        let t = tesseract();
        let (v, e, f, c) = (
            t.vertices().len(),
            t.edges().len(),
            t.faces().len(),
            t.cells().len(),
        );
        assert_eq!((v, e, f, c), (16, 32, 24, 8));
        assert_eq!(v as i64 - e as i64 + f as i64 - c as i64, 0);
        assert!(t.cells().iter().all(|cell| cell.len() == 6));
    }

    #[test]
    fn edges_have_length_two_and_faces_are_squares() {
        let t = tesseract();
        let vs = t.vertices();
        for &[a, b] in t.edges() {
            assert_eq!((vs[a as usize] - vs[b as usize]).length(), 2.0);
        }
        for f in t.faces() {
            for [a, b] in crate::mesh::face_edges(f) {
                let (a, b) = (vs[a as usize], vs[b as usize]);
                assert_eq!((a - b).length(), 2.0, "consecutive corners share an edge");
            }
        }
    }
}
