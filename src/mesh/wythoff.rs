//! Wythoff's construction: the uniform polychoron of a ringed Coxeter–Dynkin diagram, built
//! from its reflection group, not from a table of coordinates.
//!
//! 1. The simple roots n_i come from the Cholesky factor of the Gram matrix
//!    G_ij = −cos(π / m_ij), so the mirrors meet at the diagram's angles.
//! 2. The seed vertex v₀ lies on every unringed mirror and at distance 1 from every ringed
//!    one (so every edge has length 2).
//! 3. The whole group W is enumerated as the orbit of a generic point (one with no
//!    stabiliser), by breadth-first search over right multiplication by the simple
//!    reflections: its Cayley graph. Each element g is a matrix, and g·R_i is a known
//!    neighbour.
//! 4. Vertices are g v₀; edges {g v₀, g R_i v₀} for ringed i; faces the orbits of v₀ under
//!    the dihedral cosets g⟨R_i, R_j⟩ walked in cyclic order; cells the orbits under the
//!    rank-3 cosets g W_k (node k removed), each a Wythoffian polyhedron with its faces.

use std::collections::HashMap;

use glam::{DMat4, DVec4, Vec4};

use super::coxeter::Diagram;
use super::{Mesh4, MeshError};

fn reflection(n: DVec4) -> DMat4 {
    let col = |k: usize| {
        let mut e = DVec4::ZERO;
        e[k] = 1.0;
        e - n * (2.0 * n[k])
    };
    DMat4::from_cols(col(0), col(1), col(2), col(3))
}

/// `labels` numbered 0, 1, … in order of first appearance.
fn renumbered(labels: Vec<u32>) -> Vec<u32> {
    let mut seen: Vec<u32> = Vec::new();
    labels
        .into_iter()
        .map(|l| match seen.iter().position(|&s| s == l) {
            Some(i) => i as u32,
            None => {
                seen.push(l);
                seen.len() as u32 - 1
            }
        })
        .collect()
}

/// The point with n_i · v = b_i (forward substitution: the roots are lower triangular).
pub(super) fn solve_lower(roots: &[[f64; 4]; 4], b: [f64; 4]) -> DVec4 {
    let mut v = [0.0; 4];
    for i in 0..4 {
        let s: f64 = (0..i).map(|k| roots[i][k] * v[k]).sum();
        v[i] = (b[i] - s) / roots[i][i];
    }
    DVec4::from_array(v)
}

fn key(v: DVec4) -> [i64; 4] {
    v.to_array().map(|c| (c * 1e6).round() as i64)
}

/// The reflection group of a diagram, as its Cayley graph.
struct Group {
    elements: Vec<DMat4>,
    /// `next[g][i]` is the index of g·R_i.
    next: Vec<[u32; 4]>,
}

/// The largest group built here (H4) has 14400 elements; anything bigger is a bug.
const MAX_ORDER: usize = 14_400;

/// Mirrors at star angles can generate an infinite (dense) group: `x5/2o4o3o` mixes H4's
/// angles with B4's.
fn infinite(diagram: &Diagram) -> MeshError {
    MeshError::BadDiagram {
        text: diagram.to_text(),
        why: format!(
            "its mirrors generate an infinite group (more than {MAX_ORDER} elements, the \
             order of H4, the largest finite one), so there is no polytope"
        ),
    }
}

fn group(diagram: &Diagram, roots: &[[f64; 4]; 4]) -> Result<Group, MeshError> {
    let mirrors: Vec<DMat4> = roots
        .iter()
        .map(|r| reflection(DVec4::from_array(*r)))
        .collect();
    // Far from every mirror of the group, whatever the diagram: the Schwarz simplex of a
    // star diagram is crossed by mirrors not in the diagram, so no round numbers.
    let generic = solve_lower(roots, [1.0, 1.137, 1.291, 1.413]);
    let mut elements = vec![DMat4::IDENTITY];
    let mut next = Vec::new();
    let mut index: HashMap<[i64; 4], u32> = HashMap::from([(key(generic), 0)]);
    let mut head = 0;
    while head < elements.len() {
        let g = elements[head];
        let mut row = [0u32; 4];
        for (i, r) in mirrors.iter().enumerate() {
            let h = g * *r;
            let k = key(h * generic);
            row[i] = match index.get(&k) {
                Some(&j) => j,
                None => {
                    if elements.len() >= MAX_ORDER {
                        return Err(infinite(diagram));
                    }
                    let j = elements.len() as u32;
                    elements.push(h);
                    index.insert(k, j);
                    j
                }
            };
        }
        next.push(row);
        head += 1;
    }
    Ok(Group { elements, next })
}

/// Whether a vertex cycle visits a vertex twice (a doubled polygon such as {10/2}).
fn has_repeat(cycle: &[u32]) -> bool {
    let mut sorted = cycle.to_vec();
    sorted.sort_unstable();
    sorted.windows(2).any(|w| w[0] == w[1])
}

/// A face's key: its cycle from its least vertex, in the direction of the lesser
/// neighbour. A pentagon and a pentagram on the same five vertices are two faces.
fn canonical_cycle(cycle: &[u32]) -> Vec<u32> {
    let n = cycle.len();
    let start = (0..n).min_by_key(|&k| cycle[k]).unwrap_or(0);
    let forward = cycle[(start + 1) % n] <= cycle[(start + n - 1) % n];
    (0..n)
        .map(|k| {
            let at = if forward { start + k } else { start + n - k };
            cycle[at % n]
        })
        .collect()
}

fn degenerate(diagram: &Diagram, i: usize, j: usize) -> MeshError {
    MeshError::BadDiagram {
        text: diagram.to_text(),
        why: format!(
            "the faces of nodes {} and {} (mark {}) are doubled polygons whose corners \
             coincide in pairs (as x5/2x is {{10/2}}, a pentagon traced twice), so the \
             figure is not a uniform polytope",
            i + 1,
            j + 1,
            diagram.mark(i, j).to_text()
        ),
    }
}

/// Vertices that coincide beyond the seed's own mirrors make a degenerate figure: the
/// number of vertices must be the group's order over that of the unringed mirrors'
/// subgroup (the seed's stabiliser).
fn check_vertices_distinct(diagram: &Diagram, w: &Group, vertices: usize) -> Result<(), MeshError> {
    let unringed: Vec<usize> = (0..4).filter(|&i| !diagram.ringed[i]).collect();
    let mut seen = vec![false; w.elements.len()];
    let mut stack = vec![0usize];
    seen[0] = true;
    let mut order = 1;
    while let Some(e) = stack.pop() {
        for &i in &unringed {
            let nb = w.next[e][i] as usize;
            if !seen[nb] {
                seen[nb] = true;
                order += 1;
                stack.push(nb);
            }
        }
    }
    if vertices * order == w.elements.len() {
        Ok(())
    } else {
        Err(MeshError::BadDiagram {
            text: diagram.to_text(),
            why: format!(
                "its vertices coincide in groups ({vertices} distinct points where a uniform \
                 polytope has {}), so the figure is degenerate, not a uniform polytope",
                w.elements.len() / order
            ),
        })
    }
}

/// The uniform polychoron of `diagram`.
pub fn wythoff(diagram: &Diagram) -> Result<Mesh4, MeshError> {
    let roots = diagram
        .gram_cholesky()
        .ok_or_else(|| MeshError::BadDiagram {
            text: diagram.to_text(),
            why: "its group is infinite".into(),
        })?;
    let b = diagram.ringed.map(|r| if r { 1.0 } else { 0.0 });
    let v0 = solve_lower(&roots, b);
    let w = group(diagram, &roots)?;
    let n = w.elements.len();

    // Vertices, and the vertex of each group element.
    let mut vertex_of = Vec::with_capacity(n);
    let mut vertices: Vec<Vec4> = Vec::new();
    let mut lookup: HashMap<[i64; 4], u32> = HashMap::new();
    for g in &w.elements {
        let v = *g * v0;
        let id = *lookup.entry(key(v)).or_insert_with(|| {
            vertices.push(v.as_vec4());
            vertices.len() as u32 - 1
        });
        vertex_of.push(id);
    }

    check_vertices_distinct(diagram, &w, vertices.len())?;

    let mut edges = Vec::new();
    // Each edge's orbit under W: the ringed mirror that made it (an edge {g v₀, g R_i v₀}
    // lies in the orbit of {v₀, R_i v₀}).
    let mut edge_orbits = Vec::new();
    let mut seen_edges = std::collections::HashSet::new();
    for g in 0..n {
        for i in (0..4).filter(|&i| diagram.ringed[i]) {
            let (a, b) = (vertex_of[g], vertex_of[w.next[g][i] as usize]);
            if a != b && seen_edges.insert((a.min(b), a.max(b))) {
                edges.push([a, b]);
                edge_orbits.push(i as u32);
            }
        }
    }

    // Faces: one per dihedral coset g⟨R_i, R_j⟩ whose orbit of v₀ is a polygon.
    let pairs: Vec<(usize, usize)> = (0..4)
        .flat_map(|i| (i + 1..4).map(move |j| (i, j)))
        .collect();
    let mut faces: Vec<Vec<u32>> = Vec::new();
    let mut face_ids: HashMap<Vec<u32>, u32> = HashMap::new();
    let mut face_orbits: Vec<u32> = Vec::new();
    // face_at[pair][g]: the face of the coset containing g, if it is a polygon.
    let mut face_at = vec![vec![u32::MAX; n]; pairs.len()];
    for (p, &(i, j)) in pairs.iter().enumerate() {
        for g in 0..n {
            if face_at[p][g] != u32::MAX {
                continue;
            }
            let mut coset = Vec::with_capacity(10);
            let mut cycle: Vec<u32> = Vec::with_capacity(10);
            let mut e = g;
            for step in 0..2 * diagram.m(i, j) {
                coset.push(e);
                let v = vertex_of[e];
                if cycle.last() != Some(&v) {
                    cycle.push(v);
                }
                e = w.next[e][if step % 2 == 0 { i } else { j }] as usize;
            }
            if cycle.len() > 1 && cycle.first() == cycle.last() {
                cycle.pop();
            }
            if has_repeat(&cycle) {
                return Err(degenerate(diagram, i, j));
            }
            let id = if cycle.len() >= 3 {
                *face_ids.entry(canonical_cycle(&cycle)).or_insert_with(|| {
                    faces.push(cycle);
                    // Its orbit: the pair of mirrors whose coset made it.
                    face_orbits.push(p as u32);
                    faces.len() as u32 - 1
                })
            } else {
                u32::MAX - 1
            };
            for e in coset {
                face_at[p][e] = id;
            }
        }
    }

    // Cells: one per coset g W_k of a rank-3 subgroup whose diagram is a polyhedron.
    let mut cells = Vec::new();
    let mut cell_types = Vec::new();
    let mut type_names = Vec::new();
    for k in (0..4).filter(|&k| diagram.cell_exists(k)) {
        // Cells of the same sub-diagram are one type (D4's three leaves give the same).
        let name = diagram.sub_diagram(k);
        let t = match type_names.iter().position(|n| *n == name) {
            Some(i) => i as u32,
            None => {
                type_names.push(name);
                type_names.len() as u32 - 1
            }
        };
        let gens: Vec<usize> = (0..4).filter(|&i| i != k).collect();
        let sub_pairs: Vec<usize> = pairs
            .iter()
            .enumerate()
            .filter(|(_, (i, j))| *i != k && *j != k)
            .map(|(p, _)| p)
            .collect();
        let mut done = vec![false; n];
        for g in 0..n {
            if done[g] {
                continue;
            }
            let mut stack = vec![g];
            done[g] = true;
            let mut cell_faces = Vec::new();
            while let Some(e) = stack.pop() {
                for &p in &sub_pairs {
                    let f = face_at[p][e];
                    if f < u32::MAX - 1 {
                        cell_faces.push(f);
                    }
                }
                for &i in &gens {
                    let nb = w.next[e][i] as usize;
                    if !done[nb] {
                        done[nb] = true;
                        stack.push(nb);
                    }
                }
            }
            cell_faces.sort_unstable();
            cell_faces.dedup();
            cells.push(cell_faces);
            cell_types.push(t);
        }
    }
    let orbits = super::Orbits {
        faces: renumbered(face_orbits),
        edges: renumbered(edge_orbits),
        // W moves v₀ to every vertex.
        vertices: vec![0; vertices.len()],
    };
    let mesh = Mesh4::new(diagram.to_text(), vertices, edges, faces, cells)?
        .with_cell_types(cell_types, type_names)?
        .with_orbits(orbits)?;
    Ok(if diagram.is_star() {
        mesh.marked_self_intersecting()
    } else {
        mesh
    })
}
