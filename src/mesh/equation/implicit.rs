//! Implicit hypersurfaces F(x, y, z, w) = 0 as closed 3-manifolds of tetrahedra, by
//! marching simplices: each grid cube is cut into Kuhn's 24 pentatopes, each pentatope
//! that F changes sign across is cut by the surface in a tetrahedron or a triangular
//! prism, and each prism into three tetrahedra by the rule that every quad is split along
//! the diagonal through its least vertex (Dompierre et al. 1999), so neighbouring
//! pentatopes agree and every triangle lies in exactly two cells.
//!
//! The work runs on every core (rayon): F is sampled slab by slab, the slabs are marched
//! apart, each surface vertex named by its grid edge so that no slab needs another's
//! numbering, and the names are then numbered, and the triangles merged, by parallel sorts.

use std::sync::atomic::{AtomicBool, AtomicU16, AtomicUsize, Ordering};

use glam::Vec4;
use rayon::prelude::*;

use super::Formula;
use super::expr::C;
use super::tet_faces::{face_edges, merge_faces};
use crate::mesh::{Mesh4, MeshError};

/// The finest grid an implicit object may sample: 64⁴ cubes (65⁴ samples, 71 MB).
pub const MAX_GRID: usize = 64;

/// The most tetrahedra an implicit object may have. The 3-sphere on a 32⁴ grid has about
/// 2,000,000; each cell costs the window some 300 bytes, so more would exhaust memory
/// rather than show anything. Counted while marching, before the mesh is made.
pub const MAX_CELLS: usize = 2_500_000;

/// Samples `f` on an `n`⁴ grid over [lo, hi]⁴ and builds the manifold F = 0.
pub fn implicit(
    name: &str,
    f: &Formula,
    domain: [f64; 2],
    n: usize,
    progress: &(dyn Fn(f32) + Sync),
) -> Result<Mesh4, MeshError> {
    implicit_capped(name, f, domain, n, MAX_CELLS, progress)
}

fn implicit_capped(
    name: &str,
    f: &Formula,
    [lo, hi]: [f64; 2],
    n: usize,
    max_cells: usize,
    progress: &(dyn Fn(f32) + Sync),
) -> Result<Mesh4, MeshError> {
    if n == 0 || n > MAX_GRID {
        return Err(MeshError::BadParameters(format!(
            "an implicit grid of {n}⁴ is out of range: 1 to {MAX_GRID} cubes a side"
        )));
    }
    let grid = Grid::new(lo, hi, n);
    let value = grid.sample(f, progress);
    let keys = march(&grid, &value, max_cells, progress)?;
    if keys.is_empty() {
        return Err(MeshError::BadParameters(format!(
            "{name}: F = 0 does not cross the domain (F has one sign on every grid point)"
        )));
    }
    progress(0.7);
    let (vertices, tets) = number_vertices(&grid, &value, &keys);
    drop(keys);
    progress(0.8);
    let (triangles, cell_faces) = merge_faces(vertices.len(), &tets);
    drop(tets);
    progress(0.9);
    // The sides' counting sort runs on one core while the other makes the lists.
    let (edges, (faces, cells)) = rayon::join(
        || face_edges(vertices.len(), &triangles),
        || {
            (
                triangles.par_iter().map(|t| t.to_vec()).collect(),
                cell_faces.par_chunks(4).map(<[u32]>::to_vec).collect(),
            )
        },
    );
    Mesh4::new(name, vertices, edges, faces, cells)
}

/// How near a surface vertex may come to either end of its grid edge, as a fraction of
/// the edge: far below what shows (a thousandth of a grid step), far above what makes a
/// cell flat to the nets' test (1e-9).
const EDGE_T_MARGIN: f64 = 1e-3;

/// The sample lattice: (n + 1)⁴ points, x fastest.
struct Grid {
    lo: f64,
    step: f64,
    n: usize,
    side: usize,
    /// The index step along each axis.
    stride: [usize; 4],
}

impl Grid {
    fn new(lo: f64, hi: f64, n: usize) -> Self {
        let side = n + 1;
        Self {
            lo,
            step: (hi - lo) / n as f64,
            n,
            side,
            stride: [1, side, side * side, side * side * side],
        }
    }

    fn point(&self, g: usize) -> [f64; 4] {
        let s = self.side;
        [g % s, g / s % s, g / s / s % s, g / s / s / s].map(|i| self.lo + self.step * i as f64)
    }

    /// The index step of a set of axes (bit a: axis a).
    fn offset(&self, mask: u64) -> usize {
        (0..4)
            .filter(|a| mask >> a & 1 == 1)
            .map(|a| self.stride[a])
            .sum()
    }

    /// F at every grid point; out of F's domain counts as outside.
    fn sample(&self, f: &Formula, progress: &(dyn Fn(f32) + Sync)) -> Vec<f32> {
        let slab = self.stride[3];
        let mut value = vec![0f32; slab * self.side];
        let done = AtomicUsize::new(0);
        value
            .par_chunks_mut(slab)
            .enumerate()
            .for_each(|(l, chunk)| {
                for (i, slot) in chunk.iter_mut().enumerate() {
                    let p = self.point(l * slab + i);
                    let v = f.eval(&p.map(|c| C::new(c, 0.0)));
                    *slot = if v.re.is_finite() {
                        v.re as f32
                    } else {
                        f32::MAX
                    };
                }
                // Sampling F is about a fifth of the work.
                let d = done.fetch_add(1, Ordering::Relaxed) + 1;
                progress(0.2 * d as f32 / self.side as f32);
            });
        value
    }
}

/// A surface vertex's name: the grid edge it lies on, as its lower end's index (times 16)
/// and the axes the edge steps along (a Kuhn edge steps +1 along each). Every pentatope
/// that meets the edge names it alike, and the names order the vertices the same way
/// everywhere, which the prisms' split needs.
type Key = u64;

/// The tetrahedra of F = 0, their corners named by grid edge, slab by slab on every core.
/// Fails once more than `max_cells` are found, without making the rest.
fn march(
    grid: &Grid,
    value: &[f32],
    max_cells: usize,
    progress: &(dyn Fn(f32) + Sync),
) -> Result<Vec<[Key; 4]>, MeshError> {
    let (found, over, done) = (
        AtomicUsize::new(0),
        AtomicBool::new(false),
        AtomicUsize::new(0),
    );
    let perms = permutations();
    let corner: [usize; 16] = std::array::from_fn(|b| grid.offset(b as u64));
    let slabs: Vec<Vec<[Key; 4]>> = (0..grid.n)
        .into_par_iter()
        .map(|l| {
            let mut tets = Vec::new();
            for k in 0..grid.n {
                if over.load(Ordering::Relaxed) {
                    return tets;
                }
                for j in 0..grid.n {
                    for i in 0..grid.n {
                        let base = i + grid.stride[1] * j + grid.stride[2] * k + grid.stride[3] * l;
                        let inside = corner.iter().filter(|&&c| value[base + c] <= 0.0).count();
                        if inside == 0 || inside == 16 {
                            continue;
                        }
                        for perm in &perms {
                            cut_pentatope(grid, value, base, perm, &mut tets);
                        }
                    }
                }
            }
            if found.fetch_add(tets.len(), Ordering::Relaxed) + tets.len() > max_cells {
                over.store(true, Ordering::Relaxed);
            }
            let d = done.fetch_add(1, Ordering::Relaxed) + 1;
            progress(0.2 + 0.5 * d as f32 / grid.n as f32);
            tets
        })
        .collect();
    if over.load(Ordering::Relaxed) {
        return Err(MeshError::BadParameters(format!(
            "an implicit object of more than {max_cells} cells: F = 0 crosses too many of \
             the {}⁴ grid's cubes; use a coarser grid (@ N) or a smaller domain",
            grid.n
        )));
    }
    Ok(slabs.concat())
}

/// Cuts the pentatope from grid point `base` stepping along the axes in `perm`'s order.
fn cut_pentatope(
    grid: &Grid,
    value: &[f32],
    base: usize,
    perm: &[usize; 4],
    out: &mut Vec<[Key; 4]>,
) {
    // Its corners: grid index and the axes stepped from `base`.
    let mut at = [(base, 0u64); 5];
    for (s, &axis) in perm.iter().enumerate() {
        let (g, m) = at[s];
        at[s + 1] = (g + grid.stride[axis], m | 1 << axis);
    }
    // The edge between two corners, lower first (corners are in increasing order).
    let key = |a: usize, b: usize| {
        let (a, b) = (a.min(b), a.max(b));
        (at[a].0 as u64) << 4 | (at[b].1 ^ at[a].1)
    };
    let (mut outside, mut inside) = ([0usize; 5], [0usize; 5]);
    let (mut no, mut ni) = (0, 0);
    for (s, &(g, _)) in at.iter().enumerate() {
        if value[g] > 0.0 {
            outside[no] = s;
            no += 1;
        } else {
            inside[ni] = s;
            ni += 1;
        }
    }
    match (no, ni) {
        (0, _) | (_, 0) => {}
        (1, 4) | (4, 1) => {
            let (one, many) = if no == 1 {
                (outside[0], inside)
            } else {
                (inside[0], outside)
            };
            out.push(std::array::from_fn(|i| key(one, many[i])));
        }
        _ => {
            // Two on one side, three on the other: a prism, V0..V2 from the first of the
            // two, V3..V5 from the second, V(i+3) above V(i).
            let (two, three) = if no == 2 {
                (outside, inside)
            } else {
                (inside, outside)
            };
            let v: [Key; 6] = std::array::from_fn(|i| key(two[i / 3], three[i % 3]));
            prism(v, out);
        }
    }
}

/// Three tetrahedra of a prism, each quad split through its least vertex.
fn prism(v: [Key; 6], out: &mut Vec<[Key; 4]>) {
    // The prism's symmetry that brings its least vertex to position 0.
    let least = (0..6).min_by_key(|&i| v[i]).unwrap_or(0);
    let (k, flip) = (least % 3, least / 3);
    let w: [Key; 6] = std::array::from_fn(|j| v[(j % 3 + k) % 3 + 3 * ((j / 3) ^ flip)]);
    if w[1].min(w[5]) < w[2].min(w[4]) {
        out.push([w[0], w[1], w[2], w[5]]);
        out.push([w[0], w[1], w[5], w[4]]);
    } else {
        out.push([w[0], w[1], w[2], w[4]]);
        out.push([w[0], w[4], w[2], w[5]]);
    }
    out.push([w[0], w[4], w[5], w[3]]);
}

/// The vertices (each named grid edge once, where F = 0 on it by linear interpolation)
/// and the tetrahedra as vertex indices. The names are numbered in their own order
/// without a sort: each grid point keeps a bit for each of its 15 edges that carries a
/// vertex, and a vertex's number is the count of bits before its own.
fn number_vertices(grid: &Grid, value: &[f32], tets: &[[Key; 4]]) -> (Vec<Vec4>, Vec<[u32; 4]>) {
    let points = value.len();
    let marks: Vec<AtomicU16> = (0..points).map(|_| AtomicU16::new(0)).collect();
    tets.par_iter().flatten().for_each(|&key| {
        marks[(key >> 4) as usize].fetch_or(1 << (key & 15), Ordering::Relaxed);
    });
    let marks: Vec<u16> = marks.into_iter().map(AtomicU16::into_inner).collect();
    let mut first = Vec::with_capacity(points);
    let mut total = 0u32;
    for m in &marks {
        first.push(total);
        total += m.count_ones();
    }
    let vertices = marks
        .par_iter()
        .enumerate()
        .flat_map_iter(|(a, &m)| {
            (1..16u64).filter(move |&e| m >> e & 1 == 1).map(move |e| {
                let b = a + grid.offset(e);
                let (fa, fb) = (f64::from(value[a]), f64::from(value[b]));
                // Kept a little inside the edge: where F is zero at a grid point (the
                // typed glome x² + y² + z² + w² − 1 on a grid through (1, 0, 0, 0)), every
                // edge from it would put its vertex on that point, and the cells around
                // it would be flat. Its edges' vertices now spread along them.
                let t = (fa / (fa - fb)).clamp(EDGE_T_MARGIN, 1.0 - EDGE_T_MARGIN);
                let (pa, pb) = (grid.point(a), grid.point(b));
                let p: [f64; 4] = std::array::from_fn(|c| pa[c] + (pb[c] - pa[c]) * t);
                Vec4::new(p[0] as f32, p[1] as f32, p[2] as f32, p[3] as f32)
            })
        })
        .collect();
    let number = |key: &Key| {
        let (a, e) = ((key >> 4) as usize, key & 15);
        first[a] + (marks[a] & ((1u16 << e) - 1)).count_ones()
    };
    let tets = tets.par_iter().map(|t| t.each_ref().map(number)).collect();
    (vertices, tets)
}

/// The 24 orders of the four axes.
fn permutations() -> Vec<[usize; 4]> {
    let mut out = Vec::with_capacity(24);
    for a in 0..4 {
        for b in 0..4 {
            for c in 0..4 {
                for d in 0..4 {
                    if a != b && a != c && a != d && b != c && b != d && c != d {
                        out.push([a, b, c, d]);
                    }
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn more_cells_than_the_cap_are_refused_while_marching() {
        let f = Formula::parse("x^2 + y^2 + z^2 + w^2 - 1", &["x", "y", "z", "w"]).expect("parses");
        let made =
            implicit_capped("glome", &f, [-1.3, 1.3], 8, 1_000_000, &|_| {}).expect("builds");
        let cells = made.cells().len();
        let e = implicit_capped("glome", &f, [-1.3, 1.3], 8, cells - 1, &|_| {})
            .expect_err("over the cap")
            .to_string();
        assert!(e.contains(&format!("more than {}", cells - 1)), "{e}");
        assert!(implicit_capped("glome", &f, [-1.3, 1.3], 8, cells, &|_| {}).is_ok());
    }

    #[test]
    fn grids_out_of_range_are_refused_before_sampling() {
        let f = Formula::parse("x", &["x", "y", "z", "w"]).expect("parses");
        for n in [0, MAX_GRID + 1, usize::MAX] {
            let e = implicit("x", &f, [-1.0, 1.0], n, &|_| {})
                .expect_err("refused")
                .to_string();
            assert!(e.contains("1 to 64"), "{n}: {e}");
        }
    }
}
