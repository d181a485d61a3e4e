//! The slice panel's readout: the section's vertex, edge and face counts, worked out on the
//! CPU (the picture itself is cut on the GPU). While the view turns it is refreshed at most
//! a few times a second, so a big mesh does not slow every frame.

use crate::math::Rot4;
use crate::mesh::Mesh4;

/// Seconds between recomputations while something changes.
const REFRESH_SECONDS: f64 = 0.2;

/// The last counts and what they were for.
#[derive(Debug, Default)]
pub struct SliceReadout {
    /// (mesh key, p, q, offset) the counts are of.
    key: Option<(u64, [f64; 8], f32)>,
    counts: Option<(usize, usize, usize)>,
    computed_at: f64,
}

impl SliceReadout {
    /// The counts for `mesh` (renderer key `mesh_key`) turned by `rot` and cut at
    /// `offset`, recomputed when they changed and [`REFRESH_SECONDS`] have passed since the
    /// last time (`now`, seconds). `None` until the first computation.
    pub fn counts(
        &mut self,
        mesh: &Mesh4,
        mesh_key: u64,
        rot: &Rot4,
        offset: f32,
        now: f64,
    ) -> Option<(usize, usize, usize)> {
        let (p, q) = (rot.p(), rot.q());
        let key = (mesh_key, [p.x, p.y, p.z, p.w, q.x, q.y, q.z, q.w], offset);
        let stale = self.key != Some(key);
        if stale && (self.counts.is_none() || now - self.computed_at >= REFRESH_SECONDS) {
            self.counts = crate::mesh::section(mesh, rot, f64::from(offset))
                .ok()
                .map(|s| (s.vertices.len(), s.edges.len(), s.faces.len()));
            self.key = Some(key);
            self.computed_at = now;
        }
        self.counts
    }
}
