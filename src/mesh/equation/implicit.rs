//! Implicit hypersurfaces F(x, y, z, w) = 0 as closed 3-manifolds of tetrahedra, by
//! marching simplices: each grid cube is cut into Kuhn's 24 pentatopes, each pentatope
//! that F changes sign across is cut by the surface in a tetrahedron or a triangular
//! prism, and each prism into three tetrahedra by the rule that every quad is split along
//! the diagonal through its least vertex (Dompierre et al. 1999), so neighbouring
//! pentatopes agree and every triangle lies in exactly two cells.

use std::collections::HashMap;

use glam::Vec4;

use super::Formula;
use super::expr::C;
use crate::mesh::{Mesh4, MeshError};

/// The most grid points an implicit object may sample: 25⁴. A 24⁴ glome is about 900,000
/// tetrahedra and takes some seconds and a few hundred MB to build; more would hang the
/// window that typed it.
pub const MAX_GRID_POINTS: usize = 390_625;

/// The named shapes: their formula and their default domain's half side.
pub const PRESETS: [(&str, &str, f64); 5] = [
    ("glome", "x^2 + y^2 + z^2 + w^2 - 1", 1.3),
    (
        "spheritorus",
        "(sqrt(x^2 + y^2 + z^2) - 1)^2 + w^2 - 0.16",
        1.6,
    ),
    (
        "torisphere",
        "(sqrt(x^2 + y^2) - 1)^2 + z^2 + w^2 - 0.16",
        1.6,
    ),
    (
        "tiger",
        "(sqrt(x^2 + y^2) - 1)^2 + (sqrt(z^2 + w^2) - 1)^2 - 0.16",
        1.6,
    ),
    (
        "ditorus",
        "(sqrt((sqrt(x^2 + y^2) - 1)^2 + z^2) - 0.5)^2 + w^2 - 0.04",
        1.7,
    ),
];

/// Samples `f` on an `n`⁴ grid over [lo, hi]⁴ and builds the manifold F = 0.
pub fn implicit(
    name: &str,
    f: &Formula,
    [lo, hi]: [f64; 2],
    n: usize,
    progress: &dyn Fn(f32),
) -> Result<Mesh4, MeshError> {
    let points = (n + 1)
        .checked_pow(4)
        .filter(|&p| p <= MAX_GRID_POINTS)
        .ok_or_else(|| {
            MeshError::BadParameters(format!(
                "an implicit grid of {n}⁴ is too large: at most {MAX_GRID_POINTS} points (24⁴)"
            ))
        })?;
    let side = n + 1;
    let coord = |i: usize| lo + (hi - lo) * i as f64 / n as f64;
    let mut value = vec![0f32; points];
    for (idx, slot) in value.iter_mut().enumerate() {
        // Sampling F is a fifth of the work, marching the cubes the rest.
        if idx % (side * side * side) == 0 {
            progress(0.2 * idx as f32 / points as f32);
        }
        let [i, j, k, l] = [
            idx % side,
            idx / side % side,
            idx / side / side % side,
            idx / side / side / side,
        ];
        let v = f.eval(&[coord(i), coord(j), coord(k), coord(l)].map(|c| C::new(c, 0.0)));
        // Out of the function's domain: outside the object.
        *slot = if v.re.is_finite() {
            v.re as f32
        } else {
            f32::MAX
        };
    }
    let index = |p: [usize; 4]| p[0] + side * (p[1] + side * (p[2] + side * p[3]));
    let position = |g: usize| {
        let [i, j, k, l] = [
            g % side,
            g / side % side,
            g / side / side % side,
            g / side / side / side,
        ];
        [coord(i), coord(j), coord(k), coord(l)]
    };
    let mut builder = Builder::default();
    let perms = permutations();
    for l in 0..n {
        progress(0.2 + 0.75 * l as f32 / n as f32);
        for k in 0..n {
            for j in 0..n {
                for i in 0..n {
                    let base = [i, j, k, l];
                    let corners: Vec<usize> = (0..16)
                        .map(|b| {
                            index([
                                i + (b & 1),
                                j + (b >> 1 & 1),
                                k + (b >> 2 & 1),
                                l + (b >> 3 & 1),
                            ])
                        })
                        .collect();
                    let inside = corners.iter().filter(|&&c| value[c] <= 0.0).count();
                    if inside == 0 || inside == 16 {
                        continue;
                    }
                    for perm in &perms {
                        let mut p = base;
                        let mut simplex = [index(p); 5];
                        for (s, &axis) in perm.iter().enumerate() {
                            p[axis] += 1;
                            simplex[s + 1] = index(p);
                        }
                        builder.cut(&simplex, &value, &position);
                    }
                }
            }
        }
    }
    progress(0.95);
    builder.finish(name)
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

#[derive(Default)]
struct Builder {
    vertices: Vec<Vec4>,
    /// The vertex on each grid edge the surface crosses.
    on_edge: HashMap<(usize, usize), u32>,
    tets: Vec<[u32; 4]>,
}

impl Builder {
    /// The vertex where F = 0 on the grid edge a–b (F(a) > 0 ≥ F(b)).
    fn crossing(
        &mut self,
        a: usize,
        b: usize,
        value: &[f32],
        position: &impl Fn(usize) -> [f64; 4],
    ) -> u32 {
        let key = (a.min(b), a.max(b));
        if let Some(&v) = self.on_edge.get(&key) {
            return v;
        }
        let (fa, fb) = (f64::from(value[a]), f64::from(value[b]));
        let t = (fa / (fa - fb)).clamp(0.0, 1.0);
        let (pa, pb) = (position(a), position(b));
        let p: [f64; 4] = std::array::from_fn(|c| pa[c] + (pb[c] - pa[c]) * t);
        let id = self.vertices.len() as u32;
        self.vertices.push(Vec4::new(
            p[0] as f32,
            p[1] as f32,
            p[2] as f32,
            p[3] as f32,
        ));
        self.on_edge.insert(key, id);
        id
    }

    /// Cuts one pentatope (grid point indices) by F = 0.
    fn cut(&mut self, simplex: &[usize; 5], value: &[f32], position: &impl Fn(usize) -> [f64; 4]) {
        let (outside, inside): (Vec<usize>, Vec<usize>) =
            simplex.iter().partition(|&&g| value[g] > 0.0);
        match (outside.len(), inside.len()) {
            (0, _) | (_, 0) => {}
            (1, 4) | (4, 1) => {
                let (one, many) = if outside.len() == 1 {
                    (&outside, &inside)
                } else {
                    (&inside, &outside)
                };
                let t: Vec<u32> = many
                    .iter()
                    .map(|&m| self.edge_point(one[0], m, value, position))
                    .collect();
                self.tets.push([t[0], t[1], t[2], t[3]]);
            }
            _ => {
                // Two on one side, three on the other: a prism, V0..V2 from the first of
                // the two, V3..V5 from the second, V(i+3) above V(i).
                let (two, three) = if outside.len() == 2 {
                    (&outside, &inside)
                } else {
                    (&inside, &outside)
                };
                let mut v = [0u32; 6];
                for (i, &x) in three.iter().enumerate() {
                    v[i] = self.edge_point(two[0], x, value, position);
                    v[i + 3] = self.edge_point(two[1], x, value, position);
                }
                self.prism(v);
            }
        }
    }

    fn edge_point(
        &mut self,
        a: usize,
        b: usize,
        value: &[f32],
        position: &impl Fn(usize) -> [f64; 4],
    ) -> u32 {
        if value[a] > 0.0 {
            self.crossing(a, b, value, position)
        } else {
            self.crossing(b, a, value, position)
        }
    }

    /// Three tetrahedra of a prism, each quad split through its least vertex.
    fn prism(&mut self, v: [u32; 6]) {
        // The prism's symmetry that brings its least vertex to position 0.
        let least = (0..6).min_by_key(|&i| v[i]).unwrap_or(0);
        let (k, flip) = (least % 3, least / 3);
        let at = |j: usize| v[(j % 3 + k) % 3 + 3 * ((j / 3) ^ flip)];
        let w: [u32; 6] = std::array::from_fn(at);
        if w[1].min(w[5]) < w[2].min(w[4]) {
            self.tets.push([w[0], w[1], w[2], w[5]]);
            self.tets.push([w[0], w[1], w[5], w[4]]);
        } else {
            self.tets.push([w[0], w[1], w[2], w[4]]);
            self.tets.push([w[0], w[4], w[2], w[5]]);
        }
        self.tets.push([w[0], w[4], w[5], w[3]]);
    }

    /// The mesh: the tetrahedra as cells, their triangles as faces, once each.
    fn finish(self, name: &str) -> Result<Mesh4, MeshError> {
        if self.tets.is_empty() {
            return Err(MeshError::BadParameters(format!(
                "{name}: F = 0 does not cross the domain (F has one sign on every grid point)"
            )));
        }
        let mut face_of: HashMap<[u32; 3], u32> = HashMap::new();
        let mut faces: Vec<Vec<u32>> = Vec::new();
        let mut cells = Vec::with_capacity(self.tets.len());
        for t in &self.tets {
            let mut cell = Vec::with_capacity(4);
            for skip in 0..4 {
                let mut tri: Vec<u32> = (0..4).filter(|&i| i != skip).map(|i| t[i]).collect();
                tri.sort_unstable();
                let key = [tri[0], tri[1], tri[2]];
                let next = faces.len() as u32;
                let f = *face_of.entry(key).or_insert_with(|| {
                    faces.push(tri.clone());
                    next
                });
                cell.push(f);
            }
            cells.push(cell);
        }
        let mut edges: Vec<[u32; 2]> = faces
            .iter()
            .flat_map(|f| [[f[0], f[1]], [f[1], f[2]], [f[0], f[2]]])
            .collect();
        edges.sort_unstable();
        edges.dedup();
        Mesh4::new(name, self.vertices, edges, faces, cells)
    }
}
