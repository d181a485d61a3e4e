//! From a 4×4 matrix back to (p, q), by the associate-matrix factorisation.
//!
//! The 16 rotations R4(e_a, e_b) of the basis quaternions are orthogonal to each other
//! under the Frobenius product, with ⟨R4(e_a,e_b), R4(e_c,e_d)⟩ = 4 δ_ac δ_bd, and
//! A_ab = ¼⟨R4(e_a, e_b), M⟩ equals p_a q_b when M = R4(p, q). So rotations are exactly
//! the matrices whose associate A is a rank-one p qᵀ of unit vectors, and the nearest
//! rotation to any M (in the Frobenius norm) comes from the leading singular vectors of
//! A. No step divides by a component of p or q, so no rotation is a special case.

use glam::{DMat4, DQuat, DVec4};

use super::plane::axis_quat;
use super::{MathError, Rot4};

/// How far from orthogonal (max |MᵀM − I|) a matrix may be and still be repaired to the
/// nearest rotation. Generous enough for a matrix typed with three decimals.
pub const ORTHOGONALITY_TOLERANCE: f64 = 1e-2;

impl Rot4 {
    /// The rotation whose matrix is `m` (in (x, y, z, w) coordinates, v′ = M v), or the
    /// nearest rotation when `m` is slightly off orthogonal (see
    /// [`ORTHOGONALITY_TOLERANCE`]). NaN, a reflection, a singular matrix or one far from
    /// orthogonal is an error.
    pub fn from_mat4(m: DMat4) -> Result<Self, MathError> {
        if !m.is_finite() {
            return Err(MathError::NonFinite { what: "matrix" });
        }
        let det = m.determinant();
        if det.abs() < 1e-9 {
            return Err(MathError::Singular { det });
        }
        if det < 0.0 {
            return Err(MathError::Reflection { det });
        }
        let error = orthogonality_error(&m);
        if error > ORTHOGONALITY_TOLERANCE {
            return Err(MathError::NotOrthogonal {
                error,
                tolerance: ORTHOGONALITY_TOLERANCE,
            });
        }
        let a = associate(&m);
        let p = leading_left_singular_vector(&a);
        // Aᵀp = σ q for the best rank-one fit σ p qᵀ; its sign follows p's.
        let q = a.transpose() * p;
        Ok(Self::from_pair(DQuat::from_vec4(p), DQuat::from_vec4(q))?.canonical())
    }

    /// The nearest rotation's distance from `m`: how much [`Self::from_mat4`] repaired.
    #[must_use]
    pub fn repair_distance(&self, m: &DMat4) -> f64 {
        let r = self.to_mat4();
        (0..4)
            .map(|c| (r.col(c) - m.col(c)).abs().max_element())
            .fold(0.0, f64::max)
    }
}

/// max over entries of |MᵀM − I|.
pub(crate) fn orthogonality_error(m: &DMat4) -> f64 {
    let g = m.transpose() * *m - DMat4::IDENTITY;
    (0..4)
        .map(|c| g.col(c).abs().max_element())
        .fold(0.0, f64::max)
}

/// A with A_ab = ¼⟨R4(e_a, e_b), M⟩, rows indexed by p's components and columns by q's
/// (both in glam's x, y, z, w order).
fn associate(m: &DMat4) -> DMat4 {
    let mut cols = [DVec4::ZERO; 4];
    for (b, col) in cols.iter_mut().enumerate() {
        for a in 0..4 {
            let basis = Rot4::from_pair(axis_quat(a), axis_quat(b))
                .unwrap_or_default()
                .to_mat4();
            let dot: f64 = (0..4).map(|c| basis.col(c).dot(m.col(c))).sum();
            col[a] = dot / 4.0;
        }
    }
    DMat4::from_cols(cols[0], cols[1], cols[2], cols[3])
}

/// The unit leading eigenvector of A Aᵀ, by power iteration.
///
/// For the matrices accepted here A is within 1e-2 of rank one, so the ratio of the two
/// largest eigenvalues is below 1e-3 and each step gains three digits. Starting from A's
/// largest column keeps the start well inside the leading direction (that column is
/// σ p q_b with |q_b| ≥ ½).
fn leading_left_singular_vector(a: &DMat4) -> DVec4 {
    let aat = *a * a.transpose();
    let mut v = (0..4)
        .map(|c| a.col(c))
        .max_by(|x, y| x.length_squared().total_cmp(&y.length_squared()))
        .unwrap_or(DVec4::X);
    for _ in 0..32 {
        let next = aat * v;
        let len = next.length();
        if len == 0.0 {
            break;
        }
        let next = next / len;
        let done = (next - v).length() < 1e-17;
        v = next;
        if done {
            break;
        }
    }
    v.normalize()
}
