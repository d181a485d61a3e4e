//! [`Rot4`]: a 4D rotation stored as its pair of unit quaternions (p, q).

use std::ops::Mul;

use glam::{DMat4, DQuat, DVec3, DVec4, Quat, Vec4};

use super::plane::axis_quat;
use super::{MathError, Plane, slerp, unit_quat};

/// A rotation of 4D space, v′ = p v q⁻¹, kept as the unit quaternions (p, q).
///
/// Both factors are unit quaternions at all times: every constructor normalises and every
/// operation renormalises, so accumulated state cannot drift off SO(4).
#[derive(Clone, Copy, Debug, PartialEq)]
#[must_use]
pub struct Rot4 {
    p: DQuat,
    q: DQuat,
}

impl Default for Rot4 {
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl Rot4 {
    /// The identity rotation (1, 1).
    pub const IDENTITY: Self = Self {
        p: DQuat::IDENTITY,
        q: DQuat::IDENTITY,
    };

    /// The rotation p v q⁻¹. Both quaternions are normalised; zero, NaN or infinite
    /// input is an error.
    pub fn from_pair(p: DQuat, q: DQuat) -> Result<Self, MathError> {
        Ok(Self {
            p: unit_quat(p, "quaternion p")?,
            q: unit_quat(q, "quaternion q")?,
        })
    }

    /// From quaternions written real part first, (w, x, y, z), as in Hanson's book.
    pub fn from_wxyz(p: [f64; 4], q: [f64; 4]) -> Result<Self, MathError> {
        let f = |a: [f64; 4]| DQuat::from_xyzw(a[1], a[2], a[3], a[0]);
        Self::from_pair(f(p), f(q))
    }

    /// The 3D rotation of xyz by the unit quaternion `r`, fixing w: (r, r).
    pub fn from_rot3(r: DQuat) -> Result<Self, MathError> {
        let r = unit_quat(r, "3D rotation quaternion")?;
        Ok(Self { p: r, q: r })
    }

    /// The simple rotation in `plane` by `angle` radians (axis a toward axis b):
    /// p = cos(t/2) + sin(t/2) e_b ē_a, q = cos(t/2) + sin(t/2) ē_b e_a.
    pub fn from_plane_angle(plane: Plane, angle: f64) -> Result<Self, MathError> {
        if !angle.is_finite() {
            return Err(MathError::NonFinite { what: "angle" });
        }
        let (a, b) = plane.axes();
        let (ea, eb) = (axis_quat(a), axis_quat(b));
        let (s, c) = (angle / 2.0).sin_cos();
        let p = DQuat::IDENTITY * c + eb * ea.conjugate() * s;
        let q = DQuat::IDENTITY * c + eb.conjugate() * ea * s;
        Self::from_pair(p, q)
    }

    /// Where a constant angular velocity takes the identity after unit time: `rates` are
    /// radians in xy, xz, xw, yz, yw, zw (the order of [`Plane::ALL`]), summed as one
    /// generator, so the planes turn at once rather than one after another. With one
    /// non-zero rate this is [`Self::from_plane_angle`].
    pub fn from_plane_rates(rates: [f64; 6]) -> Result<Self, MathError> {
        if rates.iter().any(|r| !r.is_finite()) {
            return Err(MathError::NonFinite {
                what: "angular velocity",
            });
        }
        // so(4) = su(2) + su(2): a plane's generator is a pure quaternion on each side,
        // linear in the angle, so the generators of the six planes simply add.
        let (mut left, mut right) = (DVec3::ZERO, DVec3::ZERO);
        for (&plane, rate) in Plane::ALL.iter().zip(rates) {
            let (a, b) = plane.axes();
            let (ea, eb) = (axis_quat(a), axis_quat(b));
            let l = eb * ea.conjugate();
            let r = eb.conjugate() * ea;
            left += DVec3::new(l.x, l.y, l.z) * (rate / 2.0);
            right += DVec3::new(r.x, r.y, r.z) * (rate / 2.0);
        }
        Self::from_pair(super::quat_exp(left), super::quat_exp(right))
    }

    /// The inverse of [`Self::from_plane_rates`]: the angles (radians, in the order of
    /// [`Plane::ALL`]) of the one constant angular velocity that takes the identity here in
    /// unit time, the shortest such (of (p, q) and (−p, −q), the pair nearer the identity).
    /// A simple rotation by θ in one plane (|θ| < π) gives θ there and 0 in the others:
    /// what the rotation panel shows as each plane's turn since Home.
    #[must_use]
    pub fn plane_angles(&self) -> [f64; 6] {
        let (p, q) = if self.p.w + self.q.w >= 0.0 {
            (self.p, self.q)
        } else {
            (-self.p, -self.q)
        };
        let (left, right) = (super::quat_log(p), super::quat_log(q));
        // The planes' generators (l, r) are orthogonal in R³ × R³, each of squared length
        // 2, and an angle enters each side halved: the angle is l·left + r·right.
        Plane::ALL.map(|plane| {
            let (a, b) = plane.axes();
            let (ea, eb) = (axis_quat(a), axis_quat(b));
            let (l, r) = (eb * ea.conjugate(), eb.conjugate() * ea);
            DVec3::new(l.x, l.y, l.z).dot(left) + DVec3::new(r.x, r.y, r.z).dot(right)
        })
    }

    /// The left-isoclinic rotation v ↦ p v with p = exp(axis·angle): every point turns by
    /// `angle` (radians), in both invariant planes.
    pub fn left_isoclinic(axis: DVec3, angle: f64) -> Result<Self, MathError> {
        Ok(Self {
            p: isoclinic_factor(axis, angle)?,
            q: DQuat::IDENTITY,
        })
    }

    /// The right-isoclinic rotation v ↦ v q̄ with q = exp(axis·angle).
    pub fn right_isoclinic(axis: DVec3, angle: f64) -> Result<Self, MathError> {
        Ok(Self {
            p: DQuat::IDENTITY,
            q: isoclinic_factor(axis, angle)?,
        })
    }

    /// The left factor p.
    #[must_use]
    pub fn p(&self) -> DQuat {
        self.p
    }

    /// The right factor q.
    #[must_use]
    pub fn q(&self) -> DQuat {
        self.q
    }

    /// p and q as f32, the form the GPU uniform takes.
    #[must_use]
    pub fn to_f32(&self) -> (Quat, Quat) {
        (self.p.as_quat(), self.q.as_quat())
    }

    /// Rotates a point: p v q̄.
    #[must_use]
    pub fn rotate(&self, v: DVec4) -> DVec4 {
        DVec4::from(self.p * DQuat::from_vec4(v) * self.q.conjugate())
    }

    /// Rotates an f32 point (computed in f64).
    #[must_use]
    pub fn rotate_f32(&self, v: Vec4) -> Vec4 {
        self.rotate(v.as_dvec4()).as_vec4()
    }

    /// The composition `self ∘ other`: `other` first, then `self`.
    pub fn compose(self, other: Self) -> Self {
        Self {
            p: renormalize(self.p * other.p),
            q: renormalize(self.q * other.q),
        }
    }

    /// The inverse rotation (p̄, q̄).
    pub fn inverse(self) -> Self {
        Self {
            p: self.p.conjugate(),
            q: self.q.conjugate(),
        }
    }

    /// −R = (−p, q).
    pub fn negated_matrix(self) -> Self {
        Self {
            p: -self.p,
            q: self.q,
        }
    }

    /// The same rotation with the joint sign chosen so that the first component of p
    /// (real part first: w, x, y, z) whose magnitude exceeds 1e-9 is positive.
    pub fn canonical(self) -> Self {
        let [x, y, z, w] = self.p.to_array();
        let lead = [w, x, y, z]
            .into_iter()
            .find(|c| c.abs() > 1e-9)
            .unwrap_or(1.0);
        if lead < 0.0 {
            Self {
                p: -self.p,
                q: -self.q,
            }
        } else {
            self
        }
    }

    /// The matrix of the rotation in (x, y, z, w) coordinates, v′ = M v.
    #[must_use]
    pub fn to_mat4(&self) -> DMat4 {
        DMat4::from_cols(
            self.rotate(DVec4::X),
            self.rotate(DVec4::Y),
            self.rotate(DVec4::Z),
            self.rotate(DVec4::W),
        )
    }

    /// The matrix in f32, for the CPU-side prediction of what the shader draws.
    #[must_use]
    pub fn to_mat4_f32(&self) -> glam::Mat4 {
        self.to_mat4().as_mat4()
    }

    /// Same rotation? Compares (p, q) against (p′, q′) and (−p′, −q′): the two pairs
    /// that give one rotation. Never compares the factors one by one.
    #[must_use]
    pub fn approx_eq(&self, other: &Self, tol: f64) -> bool {
        let d_same = (self.p - other.p).length().max((self.q - other.q).length());
        let d_flip = (self.p + other.p).length().max((self.q + other.q).length());
        d_same.min(d_flip) <= tol
    }

    /// The geodesic in SO(4) from `self` (t = 0) to `other` (t = 1).
    ///
    /// ONE joint sign choice: (p₁, q₁) becomes (−p₁, −q₁) iff p₀·p₁ + q₀·q₁ < 0; then p
    /// and q are slerped with the same t and no further flip, though one factor may then
    /// take an obtuse arc. Flipping each factor on its own would give a different,
    /// longer path.
    pub fn slerp(self, other: Self, t: f64) -> Self {
        let (mut p1, mut q1) = (other.p, other.q);
        if self.p.dot(p1) + self.q.dot(q1) < 0.0 {
            p1 = -p1;
            q1 = -q1;
        }
        Self {
            p: slerp(self.p, p1, t, false).normalize(),
            q: slerp(self.q, q1, t, false).normalize(),
        }
    }
}

impl Mul for Rot4 {
    type Output = Self;

    /// `a * b` is a ∘ b: b first, then a, like matrices.
    fn mul(self, rhs: Self) -> Self {
        self.compose(rhs)
    }
}

/// Normalises a product of unit quaternions, but leaves it bit for bit alone when it is
/// already unit to rounding: composing with an exact identity then changes nothing, so a
/// drag back to its start, or an undo, restores the orientation exactly.
fn renormalize(q: DQuat) -> DQuat {
    let n2 = q.length_squared();
    if (n2 - 1.0).abs() <= 4.0 * f64::EPSILON {
        q
    } else {
        q / n2.sqrt()
    }
}

fn unit_vec3(v: DVec3, what: &'static str) -> Result<DVec3, MathError> {
    if !v.is_finite() {
        return Err(MathError::NonFinite { what });
    }
    let len = v.length();
    if len == 0.0 {
        return Err(MathError::Zero { what });
    }
    Ok(v / len)
}

fn isoclinic_factor(axis: DVec3, angle: f64) -> Result<DQuat, MathError> {
    if !angle.is_finite() {
        return Err(MathError::NonFinite { what: "angle" });
    }
    let axis = unit_vec3(axis, "isoclinic axis")?;
    let (s, c) = angle.sin_cos();
    Ok(DQuat::from_xyzw(axis.x * s, axis.y * s, axis.z * s, c))
}
