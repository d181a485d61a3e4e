//! The invariant planes and angles of a rotation, and its kind.
//!
//! Write p = cos a + u sin a and q = cos b + w sin b (a, b ∈ [0, π], u, w unit pure).
//! Pick a unit v with v w v⁻¹ = u; then u v = v w and p v q̄ = v cos(a−b) + (u v)
//! sin(a−b), so span(v, u v) turns by a − b. Likewise v′ with v′ w v′⁻¹ = −u spans a plane
//! turned by a + b. The two planes are absolutely perpendicular. Angles are folded into
//! [0, π] by reversing the plane's basis, so each basis turns by +angle from its first
//! vector toward its second.

use glam::{DQuat, DVec3, DVec4};
use std::f64::consts::{PI, TAU};

use super::Rot4;
use super::quat::angle_axis_half;

/// What sort of rotation it is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum RotationKind {
    /// Both angles zero.
    Identity,
    /// One angle zero: a rotation in a single plane, fixing the other pointwise.
    Simple,
    /// Equal angles, v ↦ p v: every point turns by the same angle.
    LeftIsoclinic,
    /// Equal angles, v ↦ v q̄.
    RightIsoclinic,
    /// Two different nonzero angles.
    Double,
    /// Both angles π: v ↦ −v.
    CentralInversion,
}

impl RotationKind {
    /// The name used in the CLI's JSON and the readout.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Identity => "identity",
            Self::Simple => "simple",
            Self::LeftIsoclinic => "left-isoclinic",
            Self::RightIsoclinic => "right-isoclinic",
            Self::Double => "double",
            Self::CentralInversion => "central-inversion",
        }
    }
}

/// Angles within this many radians count as equal (or as 0 or π) when classifying.
pub const KIND_TOLERANCE: f64 = 1e-7;

/// A rotation split into its two absolutely perpendicular invariant planes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Decomposition {
    /// The rotation angles α ≥ β ≥ 0 (radians, at most π).
    pub angles: [f64; 2],
    /// An orthonormal basis (e₁, e₂) of each plane, in the order of `angles`; the
    /// rotation turns e₁ toward e₂ by the plane's angle.
    pub planes: [[DVec4; 2]; 2],
    /// The classification.
    pub kind: RotationKind,
}

impl Rot4 {
    /// The invariant planes, angles and kind of this rotation.
    #[must_use]
    pub fn decompose(&self) -> Decomposition {
        let (a, u) = angle_axis_half(self.p());
        let (b, w) = angle_axis_half(self.q());
        // A real factor (±1) has no axis; any axis then gives valid planes, and sharing
        // the other factor's axis keeps them simple.
        let (u, w) = match (u, w) {
            (Some(u), Some(w)) => (u, w),
            (Some(u), None) => (u, u),
            (None, Some(w)) => (w, w),
            (None, None) => (DVec3::X, DVec3::X),
        };
        let u_q = DQuat::from_xyzw(u.x, u.y, u.z, 0.0);
        let plane = |v: DQuat, angle: f64| {
            let basis = [DVec4::from(v), DVec4::from(u_q * v)];
            fold(angle, basis)
        };
        let minus = plane(DQuat::from_rotation_arc(w, u), a - b);
        let plus = plane(DQuat::from_rotation_arc(w, -u), a + b);
        let (first, second) = if plus.0 >= minus.0 {
            (plus, minus)
        } else {
            (minus, plus)
        };
        let angles = [first.0, second.0];
        let kind = classify(angles, a, b);
        Decomposition {
            angles,
            planes: [first.1, second.1],
            kind,
        }
    }

    /// The rotation's kind (see [`RotationKind`]).
    #[must_use]
    pub fn kind(&self) -> RotationKind {
        self.decompose().kind
    }
}

/// Brings `angle` into [0, π], reversing the basis where the turn was negative.
fn fold(angle: f64, [e1, e2]: [DVec4; 2]) -> (f64, [DVec4; 2]) {
    let wrapped = angle - TAU * (angle / TAU).round();
    if wrapped < 0.0 {
        (-wrapped, [e2, e1])
    } else {
        (wrapped, [e1, e2])
    }
}

/// `a` and `b` are the half-angles of p and q: a factor is real (±1) when its half-angle
/// is 0 or π, and then the rotation is isoclinic on the other side.
fn classify([alpha, beta]: [f64; 2], a: f64, b: f64) -> RotationKind {
    let tol = KIND_TOLERANCE;
    let is_real = |h: f64| h < tol || PI - h < tol;
    if alpha < tol {
        RotationKind::Identity
    } else if PI - beta < tol {
        RotationKind::CentralInversion
    } else if is_real(b) {
        RotationKind::LeftIsoclinic
    } else if is_real(a) {
        RotationKind::RightIsoclinic
    } else if beta < tol {
        RotationKind::Simple
    } else {
        RotationKind::Double
    }
}
