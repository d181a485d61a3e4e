//! Whether an alternated (`s`) diagram gives a uniform polytope, and if not, why.
//!
//! Alternation keeps the vertices g·v₀ of the even elements g, where a reflection in an
//! `s` node counts odd and any other even. That parity exists only when every branch
//! between an `s` node and another node has an even label: (R_i R_j)^m = 1 must stay
//! even.
//!
//! The alternated polytope's edges come in classes, one for each kind of face through a
//! removed vertex:
//! - each pair of `s` nodes i, j: v₀ to R_i R_j v₀;
//! - each `s` node a with an `o` node k on an even branch m ≥ 4: v₀ to R_a R_k R_a v₀, of
//!   length 4·b_a·cos(π/m);
//! - each `x` node: v₀ to R_x v₀, of length 2·b_x.
//!
//! Here b is the seed's distance from each ringed mirror, free but for scale. The figure
//! is uniform when some b makes every class the same length; this module searches for
//! it.

use glam::DVec4;

use super::{Diagram, MeshError};

/// What the search found for an alternated diagram.
#[derive(Clone, Debug, PartialEq)]
pub enum Alternation {
    /// Some seed gives equal edges: a uniform polytope, with the seed's mirror distances.
    Uniform([f64; 4]),
    /// No seed does: the closest the edges come, as the shortest and the longest class
    /// over their mean.
    UnequalEdges {
        /// The shortest edge class over the mean.
        shortest: f64,
        /// The longest over the mean.
        longest: f64,
    },
}

fn bad(text: &str, why: String) -> MeshError {
    MeshError::BadDiagram {
        text: text.to_owned(),
        why,
    }
}

/// The reflection of `v` in the mirror with unit normal `n`.
fn reflect(n: DVec4, v: DVec4) -> DVec4 {
    v - n * (2.0 * n.dot(v))
}

/// One edge class's length for the seed distances `b`.
#[derive(Clone, Copy, Debug)]
enum Class {
    /// Two `s` nodes.
    Pair(usize, usize),
    /// An `s` node and an `o` node on an even branch: 4·b_a·cos(angle).
    Across(usize, f64),
    /// An `x` node: 2·b_x.
    Ringed(usize),
}

/// The edge classes of `d` with `s` nodes `snub`, after checking the parity exists.
fn classes(d: &Diagram, snub: [bool; 4], text: &str) -> Result<Vec<Class>, MeshError> {
    // A single s node joined to nothing: half the vertices of a prism's segment is one
    // end, so the alternation is one copy of the base. (Several such nodes alternate
    // together: s2s2s2s is the 16-cell.)
    let lone = (0..4).find(|&i| snub[i] && (0..4).all(|j| j == i || d.m(i, j) == 2));
    if let Some(lone) = lone.filter(|_| snub.iter().filter(|s| **s).count() == 1) {
        return Err(bad(
            text,
            format!(
                "node {} (s) is joined to no other node: alternating a segment leaves one of \
                 its ends, so the figure is flat, not a 4D polytope",
                lone + 1
            ),
        ));
    }
    let mut out = Vec::new();
    for i in 0..4 {
        for j in i + 1..4 {
            let m = d.mark(i, j);
            if snub[i] && snub[j] {
                out.push(Class::Pair(i, j));
                continue;
            }
            if snub[i] == snub[j] {
                continue;
            }
            let (a, k) = if snub[i] { (i, j) } else { (j, i) };
            if m.p % 2 == 1 {
                return Err(bad(
                    text,
                    format!(
                        "it cannot be alternated: node {} (s) and node {} are joined by an odd \
                         branch {}, so its vertices do not fall into two alternate halves",
                        a + 1,
                        k + 1,
                        m.to_text()
                    ),
                ));
            }
            if m.p == 2 {
                continue;
            }
            if d.ringed[k] {
                return Err(bad(
                    text,
                    format!(
                        "an s node and an x node joined by a branch {} are not built; only a 2 \
                         may join them, as in s3s3s2x",
                        m.to_text()
                    ),
                ));
            }
            out.push(Class::Across(a, m.angle()));
        }
    }
    for (k, &s) in snub.iter().enumerate() {
        if d.ringed[k] && !s {
            out.push(Class::Ringed(k));
        }
    }
    Ok(out)
}

fn lengths(roots: &[[f64; 4]; 4], classes: &[Class], b: [f64; 4]) -> Vec<f64> {
    // The seed: on the unringed mirrors, at distances b from the others.
    let v0 = super::wythoff::solve_lower(roots, b);
    let n = |i: usize| DVec4::from_array(roots[i]);
    classes
        .iter()
        .map(|c| match *c {
            Class::Pair(i, j) => (v0 - reflect(n(i), reflect(n(j), v0))).length(),
            Class::Across(a, angle) => 4.0 * b[a] * angle.cos().abs(),
            Class::Ringed(k) => 2.0 * b[k],
        })
        .collect()
}

/// The spread of the classes' lengths: Σ (L/mean − 1)², 0 when all are equal.
fn spread(ls: &[f64]) -> f64 {
    let mean = ls.iter().sum::<f64>() / ls.len().max(1) as f64;
    if !(mean.is_finite() && mean > 0.0) {
        return f64::INFINITY;
    }
    ls.iter().map(|l| (l / mean - 1.0).powi(2)).sum()
}

/// Nelder–Mead over the logarithms of the free distances (so they stay positive), from
/// one start; returns the best point and its value.
fn minimise(f: &dyn Fn(&[f64]) -> f64, start: Vec<f64>) -> (Vec<f64>, f64) {
    let n = start.len();
    let mut simplex: Vec<(Vec<f64>, f64)> = (0..=n)
        .map(|k| {
            let mut p = start.clone();
            if k > 0 {
                p[k - 1] += 0.5;
            }
            let v = f(&p);
            (p, v)
        })
        .collect();
    for _ in 0..4000 {
        simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
        if simplex[n].1 - simplex[0].1 < 1e-28 {
            break;
        }
        let centroid: Vec<f64> = (0..n)
            .map(|d| simplex[..n].iter().map(|(p, _)| p[d]).sum::<f64>() / n as f64)
            .collect();
        let towards = |t: f64| -> Vec<f64> {
            (0..n)
                .map(|d| centroid[d] + t * (simplex[n].0[d] - centroid[d]))
                .collect()
        };
        let r = towards(-1.0);
        let fr = f(&r);
        if fr < simplex[0].1 {
            let e = towards(-2.0);
            let fe = f(&e);
            simplex[n] = if fe < fr { (e, fe) } else { (r, fr) };
        } else if fr < simplex[n - 1].1 {
            simplex[n] = (r, fr);
        } else {
            let c = towards(0.5);
            let fc = f(&c);
            if fc < simplex[n].1 {
                simplex[n] = (c, fc);
            } else {
                let best = simplex[0].0.clone();
                for s in simplex.iter_mut().skip(1) {
                    s.0 = (0..n).map(|d| best[d] + 0.5 * (s.0[d] - best[d])).collect();
                    s.1 = f(&s.0);
                }
            }
        }
    }
    simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
    simplex.swap_remove(0)
}

/// Below this spread the edges count as equal (lengths agree to about 1e-7).
const EQUAL: f64 = 1e-14;

/// Whether alternating the `s` nodes `snub` of `d` (its ringed nodes are the `s` and `x`
/// ones) gives a uniform polytope; an error when it cannot be alternated at all.
pub fn check(d: &Diagram, snub: [bool; 4], text: &str) -> Result<Alternation, MeshError> {
    let roots = d
        .gram_cholesky()
        .ok_or_else(|| bad(text, "its group is infinite".into()))?;
    let classes = classes(d, snub, text)?;
    let free: Vec<usize> = (0..4).filter(|&i| d.ringed[i]).collect();
    if free.is_empty() {
        return Err(bad(text, "no node is ringed or alternated".into()));
    }
    let at = |t: &[f64]| {
        let mut b = [0.0; 4];
        b[free[0]] = 1.0;
        for (k, &i) in free.iter().enumerate().skip(1) {
            b[i] = t[k - 1].clamp(-30.0, 30.0).exp();
        }
        b
    };
    if classes.is_empty() {
        return Err(bad(text, "alternating it leaves no edges".into()));
    }
    let dims = free.len().saturating_sub(1);
    if classes.len() == 1 || dims == 0 {
        let unit = vec![0.0; dims];
        let ls = lengths(&roots, &classes, at(&unit));
        return Ok(if spread(&ls) < EQUAL {
            Alternation::Uniform(at(&unit))
        } else {
            unequal(&ls)
        });
    }
    let f = |t: &[f64]| spread(&lengths(&roots, &classes, at(t)));
    // Several starts: the surface can have more than one valley.
    let starts = [0.0, 0.7, -0.7, 1.5, -1.5];
    let (best, value) = starts
        .iter()
        .map(|&s| minimise(&f, vec![s; dims]))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap_or((vec![0.0; dims], f64::INFINITY));
    let b = at(&best);
    Ok(if value < EQUAL {
        Alternation::Uniform(b)
    } else {
        unequal(&lengths(&roots, &classes, b))
    })
}

fn unequal(ls: &[f64]) -> Alternation {
    let mean = ls.iter().sum::<f64>() / ls.len().max(1) as f64;
    Alternation::UnequalEdges {
        shortest: ls.iter().copied().fold(f64::INFINITY, f64::min) / mean,
        longest: ls.iter().copied().fold(0.0, f64::max) / mean,
    }
}
