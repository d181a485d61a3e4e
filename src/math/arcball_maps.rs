//! The two maps from a pair of unit 4-vectors (a, b) to a rotation, used by the 4D Arcball.

use glam::{DQuat, DVec4};

use super::{MathError, Rot4, quat_pow, unit_quat};

fn unit4(v: DVec4, what: &'static str) -> Result<DQuat, MathError> {
    unit_quat(DQuat::from_vec4(v), what)
}

/// The simple rotation in the plane span(a, b) taking a to b:
/// p = (b ā)^½, q = b̄ p a (= (b̄ a)^½).
///
/// Computing q from p keeps p a q̄ = b exact even for antipodal a, b, where the plane is
/// not unique and the square root picks one (through i).
pub fn arcball_simple(a: DVec4, b: DVec4) -> Result<Rot4, MathError> {
    let a = unit4(a, "arcball start point")?;
    let b = unit4(b, "arcball end point")?;
    let p = quat_pow(b * a.conjugate(), 0.5);
    let q = b.conjugate() * p * a;
    Rot4::from_pair(p, q)
}

/// Shoemake's doubled map carried to S³: (p, q) = (b ā, b̄ a), the rotation in the plane
/// span(a, b) by twice the angle from a to b. With a and b in w = 0 it is exactly the 3D
/// arcball on xyz.
pub fn arcball_doubled(a: DVec4, b: DVec4) -> Result<Rot4, MathError> {
    let a = unit4(a, "arcball start point")?;
    let b = unit4(b, "arcball end point")?;
    Rot4::from_pair(b * a.conjugate(), b.conjugate() * a)
}
