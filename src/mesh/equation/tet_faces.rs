//! A complex of tetrahedra's triangles and edges, each once, with each cell's four faces:
//! counting sorts by least corner, linear where one sort of millions of triangles (or a
//! hash map of them) was most of an implicit object's build.

use rayon::prelude::*;

/// A counting sort: the items `visit` gives (bucket, value), grouped by bucket and sorted
/// within it; `start[b]..start[b + 1]` is bucket b's range. Linear, where one sort of
/// millions of items would be most of the build.
fn bucketed<T: Ord + Copy + Default + Send>(
    buckets: usize,
    visit: impl Fn(&mut dyn FnMut(u32, T)),
) -> (Vec<usize>, Vec<T>) {
    let mut start = vec![0usize; buckets + 1];
    visit(&mut |b, _| start[b as usize + 1] += 1);
    for b in 0..buckets {
        start[b + 1] += start[b];
    }
    let mut items = vec![T::default(); start[buckets]];
    let mut next = start.clone();
    visit(&mut |b, v| {
        items[next[b as usize]] = v;
        next[b as usize] += 1;
    });
    let mut rest = items.as_mut_slice();
    let mut groups = Vec::with_capacity(buckets);
    for b in 0..buckets {
        let (group, tail) = rest.split_at_mut(start[b + 1] - start[b]);
        groups.push(group);
        rest = tail;
    }
    groups.into_par_iter().for_each(|g| g.sort_unstable());
    (start, items)
}

/// The tetrahedra's triangles, each once (sorted corners), and each cell's four faces
/// (four numbers a cell, in one list).
pub(super) fn merge_faces(vertex_count: usize, tets: &[[u32; 4]]) -> (Vec<[u32; 3]>, Vec<u32>) {
    // Each triangle, by its least corner, with the cell slot (cell × 4 + the corner it
    // leaves out) it bounds.
    let (start, sides) = bucketed(vertex_count, |put| {
        for (c, t) in tets.iter().enumerate() {
            for skip in 0..4 {
                let mut tri = [0u32; 3];
                for (slot, i) in (0..4).filter(|&i| i != skip).enumerate() {
                    tri[slot] = t[i];
                }
                tri.sort_unstable();
                put(tri[0], (tri[1], tri[2], (c * 4 + skip) as u32));
            }
        }
    });
    let mut faces = Vec::new();
    let mut slot_face = vec![0u32; sides.len()];
    for a in 0..vertex_count {
        let group = &sides[start[a]..start[a + 1]];
        for (k, &(b, c, slot)) in group.iter().enumerate() {
            if k == 0 || (group[k - 1].0, group[k - 1].1) != (b, c) {
                faces.push([a as u32, b, c]);
            }
            slot_face[slot as usize] = (faces.len() - 1) as u32;
        }
    }
    (faces, slot_face)
}

/// The triangles' sides, each once.
pub(super) fn face_edges(vertex_count: usize, faces: &[[u32; 3]]) -> Vec<[u32; 2]> {
    let (start, ends) = bucketed(vertex_count, |put| {
        for f in faces {
            put(f[0], f[1]);
            put(f[0], f[2]);
            put(f[1], f[2]);
        }
    });
    let mut edges = Vec::new();
    for a in 0..vertex_count {
        let group = &ends[start[a]..start[a + 1]];
        for (k, &b) in group.iter().enumerate() {
            if k == 0 || group[k - 1] != b {
                edges.push([a as u32, b]);
            }
        }
    }
    edges
}
