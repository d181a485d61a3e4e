//! Synthetic meshes of any size, for benchmarks.

use glam::Vec4;

use super::{Mesh4, MeshError};

/// `edge_count` short edges scattered over the unit 3-sphere, fixed by `seed` so runs are
/// comparable. Each edge is as long as the edges of a real mesh of that many edges would
/// be, (2π² / E)^⅓ (the 3-sphere's volume shared among them), so the pixels drawn per
/// edge, and so the fill cost, are realistic. No faces or cells.
pub fn random_edges(edge_count: usize, seed: u64) -> Result<Mesh4, MeshError> {
    let mut state = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 40) as f32 / (1u64 << 24) as f32 * 2.0 - 1.0
    };
    let mut unit = move || {
        let v = Vec4::new(next(), next(), next(), next());
        v.try_normalize().unwrap_or(Vec4::W)
    };
    let length = (2.0 * std::f32::consts::PI.powi(2) / edge_count.max(1) as f32).cbrt();
    let mut vertices = Vec::with_capacity(edge_count * 2);
    let mut edges = Vec::with_capacity(edge_count);
    for i in 0..edge_count as u32 {
        let a = unit();
        let b = (a + unit() * length).try_normalize().unwrap_or(a);
        vertices.extend([a, b]);
        edges.push([2 * i, 2 * i + 1]);
    }
    Mesh4::new(
        format!("random {edge_count} edges"),
        vertices,
        edges,
        Vec::new(),
        Vec::new(),
    )
}
