//! The double-quaternion math core: 4D rotations as pairs of unit quaternions.
//!
//! Pure: no GPU, no UI, no file IO. Functions fail only on bad arguments, and then
//! return a [`MathError`].
//!
//! # Conventions
//! - A 4D point is a glam vector (x, y, z, w). Read as a quaternion it is
//!   w + x i + y j + z k: glam's `Quat` layout, real part w. So p = q rotates xyz and fixes
//!   w, and the 4D→3D projection looks along w.
//! - A rotation is v′ = p v q⁻¹ ([`Rot4`]). Composition is (p₁,q₁)∘(p₂,q₂) = (p₁p₂, q₁q₂),
//!   applying (p₂,q₂) first. (p,q) and (−p,−q) are one rotation; (−p,q) is −R, so pairs are
//!   only ever compared up to one joint sign ([`Rot4::approx_eq`]), never per factor.
//! - A rotation "in plane ab by +angle" turns axis a toward axis b ([`Plane`]).
//! - Matrices are glam `DMat4`/`Mat4` in (x, y, z, w) coordinates acting on column
//!   vectors: v′ = M v.
//! - Quaternions written for people (CLI, files) are real part first, as in Hanson's book:
//!   (w, x, y, z).
//!
//! State is kept in f64 because orientations accumulate thousands of small steps; the GPU
//! gets f32 copies ([`Rot4::to_f32`]).

mod arcball_maps;
mod decompose;
mod error;
mod interp;
mod matrix;
mod plane;
mod quat;
mod rot4;
mod turn_onto;
mod wire;

pub use arcball_maps::{arcball_doubled, arcball_simple};
pub use decompose::{Decomposition, KIND_TOLERANCE, RotationKind};
pub use error::MathError;
pub use interp::slerp;
pub use matrix::ORTHOGONALITY_TOLERANCE;
pub use plane::Plane;
pub use quat::{quat_exp, quat_log, quat_pow, unit_quat};
pub use rot4::Rot4;
pub use wire::QuatWxyz;
