//! The runs of cells a frame draws. Cells the shader would certainly hide (culled as facing
//! away from the 4D eye, hidden by type or by hand) are left out of the cell draws whole:
//! llvmpipe shades every vertex it is given, on one thread, and the omnitruncated
//! 120-cell's solid style spent half its frame on the vertices of cells it then culled.
//! The shader still decides every cell it is given: the CPU leaves out only cells beyond a
//! margin from its own test, so the picture is the same, only cheaper.

use std::ops::Range;

use glam::{DQuat, Vec4};

use super::uniform::{FrameFlags, FrameUniform};
use crate::math::Rot4;
use crate::scene::cull::eye_cosine;

/// How far below the cull threshold a cell's cosine must be for the CPU to leave it out:
/// the GPU computes it in f32 from the same unit quaternions, so their difference is far
/// smaller.
const MARGIN: f32 = 1e-3;

/// How far from 1 the frame's |p| and |q| may be for the CPU's test, which normalises
/// them, to stand for the shader's, which does not (a scaled pair moves every centroid).
const UNIT_TOLERANCE: f32 = 1e-4;

/// The most draws a run list may take: past it, runs are joined across ever larger gaps
/// (a draw costs little on a GPU, but tens of thousands would cost more than they save).
const MAX_RUNS: usize = 2048;

/// Culled elements (triangles or edges) between two drawn runs that are drawn anyway
/// (and culled by the shader) rather than starting another draw: a draw costs llvmpipe
/// about as much as a few dozen culled vertices.
const MERGE_GAP: u32 = 32;

/// What the CPU keeps of each cell to test it.
#[derive(Clone, Copy, Debug)]
struct CullCell {
    centre: Vec4,
    normal: Vec4,
    /// The bit of `Frame.hidden_types` that hides the cell, as the shader picks it.
    type_bit: u32,
    /// Hidden by hand (its record's `info.z`).
    hidden: bool,
    /// Highlighted by hand (its record's `info.w`).
    highlighted: bool,
}

/// The cells of an uploaded mesh, in upload order, with where each one's triangles and
/// edges start in the cell buffers.
#[derive(Clone, Debug, Default)]
pub(crate) struct CellRuns {
    cells: Vec<CullCell>,
    /// `cells.len() + 1` entries once there is a cell (none before): cell i's triangles
    /// are `triangle_starts[i]..triangle_starts[i + 1]`.
    triangle_starts: Vec<u32>,
    /// The same for the cells' edges.
    edge_starts: Vec<u32>,
    /// Some cell is hidden by hand (found once per mesh, not each frame).
    any_hidden: bool,
}

/// The ranges of cell triangles and cell edges (element indices) one frame draws.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct DrawRuns {
    /// Runs of cell triangles.
    pub triangles: Vec<Range<u32>>,
    /// Runs of cell edges.
    pub edges: Vec<Range<u32>>,
}

impl DrawRuns {
    /// Every one of `triangles` cell triangles and `edges` cell edges.
    #[must_use]
    pub fn every(triangles: u32, edges: u32) -> Self {
        Self {
            triangles: one_run(triangles),
            edges: one_run(edges),
        }
    }
}

impl CellRuns {
    /// Appends the next cell: its centroid and normal (model4), type, its marks by hand
    /// ([`crate::mesh::CELL_HIDDEN`], [`crate::mesh::CELL_HIGHLIGHTED`]), and how many
    /// triangles and edges it added to the buffers.
    pub(crate) fn push(&mut self, frame: (Vec4, Vec4), cell_type: u32, mark: u8, counts: [u32; 2]) {
        let hidden = mark & crate::mesh::CELL_HIDDEN != 0;
        let highlighted = mark & crate::mesh::CELL_HIGHLIGHTED != 0 && !hidden;
        let (centre, normal) = frame;
        if self.cells.is_empty() {
            self.triangle_starts.push(0);
            self.edge_starts.push(0);
        }
        let last = |v: &Vec<u32>| v.last().copied().unwrap_or(0);
        let t = last(&self.triangle_starts).saturating_add(counts[0]);
        let e = last(&self.edge_starts).saturating_add(counts[1]);
        self.triangle_starts.push(t);
        self.edge_starts.push(e);
        self.cells.push(CullCell {
            centre,
            normal,
            type_bit: 1u32 << cell_type.min(31),
            hidden,
            highlighted,
        });
        self.any_hidden |= hidden;
    }

    /// The runs of the highlighted cells (not hidden), whatever the frame.
    #[must_use]
    pub fn highlighted(&self) -> DrawRuns {
        let drawn: Vec<bool> = self.cells.iter().map(|c| c.highlighted).collect();
        if !drawn.contains(&true) {
            return DrawRuns::default();
        }
        // Joined only where they touch: a cell between two highlighted ones must not be
        // drawn again (a gap of culled cells costs nothing to draw, this would show).
        DrawRuns {
            triangles: joined_across(&self.triangle_starts, &drawn, 0),
            edges: joined_across(&self.edge_starts, &drawn, 0),
        }
    }

    /// The runs `frame` draws: every cell but those its shader certainly hides, in
    /// upload order, neighbouring runs joined across small gaps.
    #[must_use]
    pub fn runs(&self, frame: &FrameUniform) -> DrawRuns {
        let all = DrawRuns {
            triangles: whole(&self.triangle_starts),
            edges: whole(&self.edge_starts),
        };
        let cull = frame.flags & FrameFlags::CULL_BACK != 0;
        let any_hidden = frame.hidden_types != 0 || self.any_hidden;
        if !cull && !any_hidden {
            return all;
        }
        let quat = |v: [f32; 4]| DQuat::from_array(v.map(f64::from));
        let unit = |v: [f32; 4]| (Vec4::from_array(v).length() - 1.0).abs() <= UNIT_TOLERANCE;
        if cull && !(unit(frame.p) && unit(frame.q)) {
            return all;
        }
        let rot = if cull {
            match Rot4::from_pair(quat(frame.p), quat(frame.q)) {
                Ok(r) => Some(r),
                // Not a rotation: leave every cell to the shader.
                Err(_) => return all,
            }
        } else {
            None
        };
        let drawn: Vec<bool> = self
            .cells
            .iter()
            .map(|c| {
                let away = rot.is_some_and(|r| {
                    eye_cosine(&r, c.centre, c.normal, frame.mesh_scale, frame.k)
                        .is_some_and(|cos| cos < frame.cull_threshold - MARGIN)
                });
                !(c.hidden || frame.hidden_types & c.type_bit != 0 || away)
            })
            .collect();
        DrawRuns {
            triangles: joined(&self.triangle_starts, &drawn),
            edges: joined(&self.edge_starts, &drawn),
        }
    }
}

/// `runs` clamped to the `n` elements a buffer holds, empty ones left out: a draw past the
/// buffer's end is refused by wgpu, and a reversed range would not be a range.
pub(crate) fn within(runs: &[Range<u32>], n: u32) -> impl Iterator<Item = Range<u32>> + '_ {
    runs.iter()
        .map(move |r| r.start.min(n)..r.end.min(n))
        .filter(|r| r.start < r.end)
}

/// One run of every element, or none when there are none.
fn whole(starts: &[u32]) -> Vec<Range<u32>> {
    one_run(starts.last().copied().unwrap_or(0))
}

/// `0..n` as the only run, or no run when `n` is 0.
fn one_run(n: u32) -> Vec<Range<u32>> {
    (n > 0).then_some(0..n).into_iter().collect()
}

/// The element runs of the cells marked `drawn` (cell i holds `starts[i]..starts[i + 1]`),
/// runs at most [`MERGE_GAP`] elements apart joined, or more if that leaves over
/// [`MAX_RUNS`] runs.
fn joined(starts: &[u32], drawn: &[bool]) -> Vec<Range<u32>> {
    let mut gap = MERGE_GAP;
    loop {
        let runs = joined_across(starts, drawn, gap);
        if runs.len() <= MAX_RUNS || gap == u32::MAX {
            return runs;
        }
        gap = gap.saturating_mul(4);
    }
}

/// [`joined`] with runs at most `gap` elements apart joined.
fn joined_across(starts: &[u32], drawn: &[bool], gap: u32) -> Vec<Range<u32>> {
    let mut runs: Vec<Range<u32>> = Vec::new();
    for (i, _) in drawn.iter().enumerate().filter(|(_, d)| **d) {
        let (Some(&a), Some(&b)) = (starts.get(i), starts.get(i + 1)) else {
            continue;
        };
        if a == b {
            continue;
        }
        match runs.last_mut() {
            Some(last) if a <= last.end.saturating_add(gap) => last.end = b,
            _ => runs.push(a..b),
        }
    }
    runs
}

#[cfg(test)]
// A run list of one range is the common answer here, not a mistaken `(a..b).collect()`.
#[allow(clippy::single_range_in_vec_init)]
mod tests {
    use bytemuck::Zeroable;

    use super::*;

    #[test]
    fn the_highlighted_runs_skip_a_cell_between_two_highlighted_ones() {
        let lit = crate::mesh::CELL_HIGHLIGHTED;
        let mut runs = CellRuns::default();
        runs.push((Vec4::W, Vec4::W), 0, lit, [10, 4]);
        runs.push((Vec4::W, Vec4::W), 0, 0, [10, 4]);
        runs.push((Vec4::W, Vec4::W), 0, lit, [10, 4]);
        runs.push((Vec4::W, Vec4::W), 0, lit, [10, 4]);
        runs.push(
            (Vec4::W, Vec4::W),
            0,
            lit | crate::mesh::CELL_HIDDEN,
            [10, 4],
        );
        assert_eq!(
            runs.highlighted(),
            DrawRuns {
                triangles: vec![0..10, 20..40],
                edges: vec![0..4, 8..16],
            },
            "touching runs join; the plain cell between and the hidden one are left out"
        );
        assert_eq!(CellRuns::default().highlighted(), DrawRuns::default());
    }

    /// Two cells along ±w (normals ±w), then one along +x, 10 triangles and 4 edges each.
    fn three_cells() -> CellRuns {
        let mut runs = CellRuns::default();
        runs.push((Vec4::W * 0.5, Vec4::W), 0, 0, [10, 4]);
        runs.push((-Vec4::W * 0.5, -Vec4::W), 1, 0, [10, 4]);
        runs.push((Vec4::X * 0.5, Vec4::X), 2, 0, [10, 4]);
        runs
    }

    fn frame(flags: u32) -> FrameUniform {
        FrameUniform {
            p: [0.0, 0.0, 0.0, 1.0],
            q: [0.0, 0.0, 0.0, 1.0],
            mesh_scale: 1.0,
            k: 0.5,
            flags,
            ..FrameUniform::zeroed()
        }
    }

    #[test]
    fn without_culling_or_hiding_every_cell_is_one_run() {
        let want = DrawRuns {
            triangles: vec![0..30],
            edges: vec![0..12],
        };
        assert_eq!(three_cells().runs(&frame(0)), want);
        assert_eq!(
            CellRuns::default().runs(&frame(FrameFlags::CULL_BACK)),
            DrawRuns::default()
        );
    }

    #[test]
    fn culling_leaves_out_the_cells_facing_away() {
        // Eye at w = 2: the +w cell faces it; the −w cell faces away (cosine −1); the +x
        // cell at (0.5, 0, 0, 0) sees the eye at cosine −0.5/√4.25 ≈ −0.243: away.
        let f = FrameUniform {
            cull_threshold: 0.0,
            ..frame(FrameFlags::CULL_BACK)
        };
        let runs = three_cells().runs(&f);
        assert_eq!(runs.triangles, vec![0..10]);
        assert_eq!(runs.edges, vec![0..4]);
        // A threshold of −0.3 keeps the +x cell (−0.243 > −0.3); the gap of 10 between
        // the runs is below MERGE_GAP, so they join.
        let f = FrameUniform {
            cull_threshold: -0.3,
            ..f
        };
        assert_eq!(three_cells().runs(&f).triangles, vec![0..30]);
    }

    #[test]
    fn a_cell_near_the_threshold_is_left_to_the_shader() {
        // The +x cell's cosine is −0.2425; a threshold just above it (within the margin)
        // must not leave it out, one well above does.
        let cos = -0.5 / 4.25f32.sqrt();
        let at = |t: f32| {
            let f = FrameUniform {
                cull_threshold: t,
                ..frame(FrameFlags::CULL_BACK)
            };
            let mut one = CellRuns::default();
            one.push((Vec4::X * 0.5, Vec4::X), 0, 0, [3, 1]);
            one.runs(&f).triangles
        };
        assert_eq!(at(cos + 0.5 * MARGIN), vec![0..3]);
        assert_eq!(at(cos + 2.0 * MARGIN), Vec::<Range<u32>>::new());
    }

    #[test]
    fn hidden_types_and_hidden_cells_are_left_out() {
        let mut runs = CellRuns::default();
        for t in 0..3 {
            runs.push((Vec4::W, Vec4::W), t, 0, [100, 40]);
        }
        let f = FrameUniform {
            hidden_types: 0b010,
            ..frame(0)
        };
        assert_eq!(runs.runs(&f).triangles, vec![0..100, 200..300]);
        assert_eq!(runs.runs(&f).edges, vec![0..40, 80..120]);
        let mut by_hand = CellRuns::default();
        by_hand.push((Vec4::W, Vec4::W), 0, crate::mesh::CELL_HIDDEN, [100, 40]);
        by_hand.push((Vec4::W, Vec4::W), 0, 0, [100, 40]);
        assert_eq!(by_hand.runs(&frame(0)).triangles, vec![100..200]);
        assert_eq!(by_hand.runs(&frame(0)).edges, vec![40..80]);
        // Types past 31 share bit 31, as in the shader.
        let mut big = CellRuns::default();
        big.push((Vec4::W, Vec4::W), 40, 0, [5, 5]);
        let f = FrameUniform {
            hidden_types: 1 << 31,
            ..frame(0)
        };
        assert_eq!(big.runs(&f).triangles, Vec::<Range<u32>>::new());
    }

    #[test]
    fn a_gap_of_merge_gap_elements_joins_and_one_more_splits() {
        let with_gap = |gap: u32| {
            let mut runs = CellRuns::default();
            runs.push((Vec4::W, Vec4::W), 0, 0, [50, 1]);
            runs.push((Vec4::W, Vec4::W), 1, 0, [gap, 1]);
            runs.push((Vec4::W, Vec4::W), 0, 0, [50, 1]);
            let f = FrameUniform {
                hidden_types: 0b10,
                ..frame(0)
            };
            runs.runs(&f).triangles
        };
        assert_eq!(with_gap(32), vec![0..132]);
        assert_eq!(with_gap(33), vec![0..50, 83..133]);
    }

    #[test]
    fn the_frame_s_rotation_turns_cells_toward_the_eye() {
        // A quarter turn in the xw plane takes +x to +w and +w to −x: the +x cell now
        // faces the eye (at w = 2) head on; the +w one, at x = −0.5 with normal −x, sees
        // it at cosine −0.5/√4.25: culled. Through the uniform's own (x, y, z, w)
        // arrays, as the window writes them.
        let r = Rot4::from_plane_angle(crate::math::Plane::Xw, std::f64::consts::FRAC_PI_2)
            .expect("a finite angle");
        let (p, q) = r.to_f32();
        let f = FrameUniform {
            p: p.to_array(),
            q: q.to_array(),
            cull_threshold: 0.0,
            ..frame(FrameFlags::CULL_BACK)
        };
        let mut runs = CellRuns::default();
        runs.push((Vec4::W * 0.5, Vec4::W), 0, 0, [100, 40]);
        runs.push((Vec4::X * 0.5, Vec4::X), 0, 0, [100, 40]);
        assert_eq!(runs.runs(&f).triangles, vec![100..200]);
        // The opposite turn takes +x to −w (cosine −1) and +w to +x (cosine
        // −0.5/√4.25): both face away, nothing is drawn. A wrong component order or
        // direction would draw one of them.
        let (p, q) = r.inverse().to_f32();
        let f = FrameUniform {
            p: p.to_array(),
            q: q.to_array(),
            ..f
        };
        assert_eq!(runs.runs(&f).triangles, Vec::<Range<u32>>::new());
    }

    #[test]
    fn a_pair_that_is_not_unit_leaves_every_cell_to_the_shader() {
        // The shader scales every point by |p| |q|: the CPU, which normalises, cannot
        // stand for it. The −w cell would otherwise be left out.
        let f = FrameUniform {
            p: [0.0, 0.0, 0.0, 0.5],
            ..frame(FrameFlags::CULL_BACK)
        };
        assert_eq!(three_cells().runs(&f).triangles, vec![0..30]);
    }

    #[test]
    fn too_many_runs_are_joined_across_larger_gaps() {
        // Every other cell hidden by type, 40 elements each: 5 000 runs at the usual gap.
        let mut runs = CellRuns::default();
        for i in 0..10_000u32 {
            runs.push((Vec4::W, Vec4::W), i % 2, 0, [40, 40]);
        }
        let f = FrameUniform {
            hidden_types: 0b10,
            ..frame(0)
        };
        let r = runs.runs(&f).triangles;
        assert!(r.len() <= MAX_RUNS, "{}", r.len());
        // Still every drawn cell's elements, in order, and none past the end.
        for cell in (0..10_000u32).step_by(2) {
            let (a, b) = (40 * cell, 40 * cell + 40);
            assert!(
                r.iter().any(|run| run.start <= a && b <= run.end),
                "cell {cell}"
            );
        }
        assert!(r.windows(2).all(|w| w[0].end < w[1].start));
        assert!(r.last().is_some_and(|l| l.end <= 400_000));
    }

    #[test]
    fn runs_are_clamped_to_the_buffer() {
        // The last one is reversed on purpose: `within` must drop it, not draw it.
        let (a, b) = (70, 65);
        let runs = [0..10, 20..40, 50..60, a..b];
        assert_eq!(within(&runs, 30).collect::<Vec<_>>(), vec![0..10, 20..30]);
        assert_eq!(
            within(&runs, 100).collect::<Vec<_>>(),
            vec![0..10, 20..40, 50..60]
        );
    }

    #[test]
    fn a_frame_that_is_not_a_rotation_draws_every_cell() {
        let f = FrameUniform {
            p: [0.0; 4],
            ..frame(FrameFlags::CULL_BACK)
        };
        assert_eq!(three_cells().runs(&f).triangles, vec![0..30]);
    }
}
