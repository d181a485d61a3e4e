//! Synthetic meshes of any size, for benchmarks.

use glam::Vec4;

use super::{Mesh4, MeshError};

/// `edge_count` edges between `edge_count / 2 + 2` pseudo-random points on the unit
/// 3-sphere, fixed by `seed` so benchmark runs are comparable. No faces or cells.
pub fn random_edges(edge_count: usize, seed: u64) -> Result<Mesh4, MeshError> {
    let mut state = seed | 1;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    let n = edge_count / 2 + 2;
    let vertices: Vec<Vec4> = (0..n)
        .map(|_| {
            let v = Vec4::from_array(std::array::from_fn(|_| {
                (next() >> 40) as f32 / (1u64 << 24) as f32 * 2.0 - 1.0
            }));
            v.try_normalize().unwrap_or(Vec4::W)
        })
        .collect();
    let nn = n as u64;
    let edges = (0..edge_count)
        .map(|_| {
            let a = (next() % nn) as u32;
            let b = ((u64::from(a) + 1 + next() % (nn - 1)) % nn) as u32;
            [a, b]
        })
        .collect();
    Mesh4::new(
        format!("random {edge_count} edges"),
        vertices,
        edges,
        Vec::new(),
        Vec::new(),
    )
}
