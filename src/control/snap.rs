//! The axis-aligned orientation nearest a rotation.

use glam::{DMat4, DVec4};

use crate::math::Rot4;

/// The nearest of the 192 axis-aligned orientations (signed permutation matrices with
/// determinant +1), by the largest trace of Pᵀ M: each of the 24 permutations takes the
/// signs of M's entries, and where that gives a reflection the weakest entry's sign flips.
pub fn nearest_axis_aligned(rot: &Rot4) -> Rot4 {
    let m = rot.to_mat4();
    let entry = |row: usize, col: usize| m.col(col)[row];
    let mut best: Option<(f64, [usize; 4], [f64; 4])> = None;
    for perm in permutations() {
        let mut signs = [1.0; 4];
        let mut score = 0.0;
        for col in 0..4 {
            let e = entry(perm[col], col);
            signs[col] = if e < 0.0 { -1.0 } else { 1.0 };
            score += e.abs();
        }
        if parity(&perm) * signs.iter().product::<f64>() < 0.0 {
            let weakest = (0..4)
                .min_by(|&a, &b| entry(perm[a], a).abs().total_cmp(&entry(perm[b], b).abs()))
                .unwrap_or(0);
            signs[weakest] = -signs[weakest];
            score -= 2.0 * entry(perm[weakest], weakest).abs();
        }
        if best.is_none_or(|(s, _, _)| score > s) {
            best = Some((score, perm, signs));
        }
    }
    let Some((_, perm, signs)) = best else {
        return Rot4::IDENTITY;
    };
    let cols: [DVec4; 4] = std::array::from_fn(|col| {
        let mut c = DVec4::ZERO;
        c[perm[col]] = signs[col];
        c
    });
    Rot4::from_mat4(DMat4::from_cols(cols[0], cols[1], cols[2], cols[3])).unwrap_or_default()
}

fn permutations() -> Vec<[usize; 4]> {
    let mut out = Vec::with_capacity(24);
    for a in 0..4 {
        for b in 0..4 {
            for c in 0..4 {
                for d in 0..4 {
                    let p = [a, b, c, d];
                    if (0..4).all(|i| p.contains(&i)) {
                        out.push(p);
                    }
                }
            }
        }
    }
    out
}

fn parity(p: &[usize; 4]) -> f64 {
    let mut inversions = 0;
    for i in 0..4 {
        for j in i + 1..4 {
            if p[i] > p[j] {
                inversions += 1;
            }
        }
    }
    if inversions % 2 == 0 { 1.0 } else { -1.0 }
}
