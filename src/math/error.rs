//! The one error type of the math core.

/// Why a math-core constructor refused its arguments.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MathError {
    /// A quaternion or vector with all components zero has no direction.
    #[error("the {what} is zero, so it has no direction to normalise")]
    Zero {
        /// Which argument was zero.
        what: &'static str,
    },
    /// NaN or an infinity among the inputs.
    #[error("the {what} contains NaN or an infinite value")]
    NonFinite {
        /// Which argument was not finite.
        what: &'static str,
    },
    /// A matrix with negative determinant: a reflection, not a rotation.
    #[error("the matrix is a reflection (determinant {det:.6}), not a rotation")]
    Reflection {
        /// The determinant found.
        det: f64,
    },
    /// A matrix with (near) zero determinant.
    #[error("the matrix is singular (determinant {det:.3e}), not a rotation")]
    Singular {
        /// The determinant found.
        det: f64,
    },
    /// A matrix too far from orthogonal to be read as a rotation.
    #[error(
        "the matrix is not orthogonal: the largest entry of MᵀM − I is {error:.3e} \
         (at most {tolerance:.0e} is repaired to the nearest rotation)"
    )]
    NotOrthogonal {
        /// max |MᵀM − I|.
        error: f64,
        /// The largest error that is still repaired.
        tolerance: f64,
    },
    /// A plane name that is none of the six.
    #[error("unknown plane {0:?}: use one of xy, xz, xw, yz, yw, zw")]
    UnknownPlane(String),
}
