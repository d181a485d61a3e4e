//! The 4D Arcball: Shoemake's Arcball carried to S³ (Hanson, ch. 29).
//!
//! A frame is a pair of points (a_L, a_R) on S³. The press picks the start frame, the
//! pointer the current frame (b_L, b_R), and the orientation during the drag is
//! (b_L ā_L · p₀, b_R ā_R · q₀), with (p₀, q₀) the orientation at the press. It depends
//! only on the press point and the current point, never on the path between them.

use glam::{DQuat, DVec2, DVec4};

use crate::math::{Plane, Rot4};

/// How the pointer's disc point X gives the two frame points.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum ArcballMode {
    /// Shoemake's 3D arcball on xyz (a_L = a_R = sphere point); fixes w.
    Rot3,
    /// 4D: a = (x, y, 0) + w·√(1 − |X|²), a_L = a, a_R = ā: the doubled simple rotation
    /// in span(a, b). Dragging right from the centre turns w toward x.
    Rot4,
    /// As [`Self::Rot4`] with the pointer's vertical axis driving z: reaches xw and zw.
    Rot4Depth,
    /// Only p moves, through the 3D sphere point: v ↦ p v.
    LeftIsoclinic,
    /// Only q moves: v ↦ v q̄.
    RightIsoclinic,
    /// Two discs side by side: the left drives p, the right drives q, each like 3D.
    TwoBall,
}

impl ArcballMode {
    /// Every mode, for toolbars.
    pub const ALL: [Self; 6] = [
        Self::Rot3,
        Self::Rot4,
        Self::Rot4Depth,
        Self::LeftIsoclinic,
        Self::RightIsoclinic,
        Self::TwoBall,
    ];

    /// The name in the status bar and toolbar.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Rot3 => "3D (xyz)",
            Self::Rot4 => "4D (xw, yw)",
            Self::Rot4Depth => "4D depth (xw, zw)",
            Self::LeftIsoclinic => "left-isoclinic (p)",
            Self::RightIsoclinic => "right-isoclinic (q)",
            Self::TwoBall => "two-ball (p | q)",
        }
    }
}

/// The arcball's disc on the view, in pixels with y down.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ball {
    /// Centre of the disc.
    pub center: DVec2,
    /// Radius in pixels.
    pub radius: f64,
}

impl Ball {
    /// The two discs of the two-ball mode: the left and right halves of this ball's
    /// square, each of half the radius.
    #[must_use]
    pub fn halves(&self) -> [Self; 2] {
        let r = self.radius / 2.0;
        [
            Self {
                center: self.center - DVec2::new(r, 0.0),
                radius: r,
            },
            Self {
                center: self.center + DVec2::new(r, 0.0),
                radius: r,
            },
        ]
    }
}

/// X = (x, y) / radius with y up, clamped to the unit disc. A zero or non-finite radius
/// or position gives the centre, so no pointer position can produce NaN.
#[must_use]
pub fn ball_point(ball: &Ball, pointer: DVec2) -> DVec2 {
    if !(ball.radius.is_finite()
        && ball.radius > 0.0
        && pointer.is_finite()
        && ball.center.is_finite())
    {
        return DVec2::ZERO;
    }
    let d = pointer - ball.center;
    let x = DVec2::new(d.x, -d.y) / ball.radius;
    let len = x.length();
    if !len.is_finite() {
        return DVec2::ZERO;
    }
    if len > 1.0 { x / len } else { x }
}

/// Shoemake's sphere point (X, √(1 − |X|²)) as a pure quaternion.
fn sphere3(x: DVec2) -> DQuat {
    let z = (1.0 - x.length_squared()).max(0.0).sqrt();
    DQuat::from_xyzw(x.x, x.y, z, 0.0)
}

/// The 4D point (x, y, 0) + w·√(1 − |X|²), w the real part; `depth` puts y into z.
fn sphere4(x: DVec2, depth: bool) -> DQuat {
    let w = (1.0 - x.length_squared()).max(0.0).sqrt();
    if depth {
        DQuat::from_xyzw(x.x, 0.0, x.y, w)
    } else {
        DQuat::from_xyzw(x.x, x.y, 0.0, w)
    }
}

/// Shoemake's constraint: the point on the great circle perpendicular to `axis`
/// (pure unit quaternions), flipped to the front hemisphere.
fn constrain_to_axis(v: DQuat, axis: DQuat) -> DQuat {
    let v4 = DVec4::from(v);
    let a4 = DVec4::from(axis);
    let p = v4 - a4 * v4.dot(a4);
    let mut p = p
        .try_normalize()
        .unwrap_or_else(|| DVec4::from(any_perpendicular(axis)));
    if p.z < 0.0 {
        p = -p;
    }
    DQuat::from_vec4(p)
}

fn any_perpendicular(axis: DQuat) -> DQuat {
    let v = axis.xyz().any_orthonormal_vector();
    DQuat::from_xyzw(v.x, v.y, v.z, 0.0)
}

/// The coordinate plane nearest the plane of a and b: the largest component of the
/// bivector a ∧ b. `None` when a and b are parallel (no rotation yet).
fn nearest_plane(a: DVec4, b: DVec4) -> Option<Plane> {
    let mut best = (1e-12, None);
    for plane in Plane::ALL {
        let (i, j) = plane.axes();
        let c = (a[i] * b[j] - a[j] * b[i]).abs();
        if c > best.0 {
            best = (c, Some(plane));
        }
    }
    best.1
}

/// a and b projected into `plane` and normalised (None if a projection vanishes).
fn project_to_plane(v: DVec4, plane: Plane) -> Option<DVec4> {
    let (i, j) = plane.axes();
    let mut p = DVec4::ZERO;
    p[i] = v[i];
    p[j] = v[j];
    p.try_normalize()
}

/// One drag: the press, its orientation and mode. Build it at the press, ask it for the
/// orientation at each pointer position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArcballDrag {
    /// The orientation at the press.
    pub start: Rot4,
    /// The mode chosen at the press.
    pub mode: ArcballMode,
    /// The ball (for two-ball, the whole square of both discs).
    pub ball: Ball,
    /// The pointer at the press, pixels.
    pub press: DVec2,
    /// For two-ball: whether the press was in the right disc (drives q).
    right_half: bool,
}

impl ArcballDrag {
    /// Starts a drag at `press` with orientation `start`.
    #[must_use]
    pub fn new(start: Rot4, mode: ArcballMode, ball: Ball, press: DVec2) -> Self {
        let right_half = press.x >= ball.center.x;
        Self {
            start,
            mode,
            ball,
            press,
            right_half,
        }
    }

    /// The ball the drag's points are measured on.
    #[must_use]
    pub fn active_ball(&self) -> Ball {
        if self.mode == ArcballMode::TwoBall {
            self.ball.halves()[usize::from(self.right_half)]
        } else {
            self.ball
        }
    }

    /// The disc points of the press and of `current`.
    #[must_use]
    pub fn disc_points(&self, current: DVec2) -> (DVec2, DVec2) {
        let ball = self.active_ball();
        (ball_point(&ball, self.press), ball_point(&ball, current))
    }

    /// The drag's own rotation D, so that the orientation is D ∘ start. With
    /// `constrained`, it is snapped: 4D and 3D modes to the nearest coordinate plane,
    /// isoclinic and two-ball modes to the nearest of Shoemake's axes x, y, z.
    pub fn delta(&self, current: DVec2, constrained: bool) -> Rot4 {
        let (xa, xb) = self.disc_points(current);
        if xa == xb {
            // The same point: no rotation at all, exactly (b ā would be |a|² = 1 ± ulp).
            return Rot4::IDENTITY;
        }
        let frames = match self.mode {
            ArcballMode::Rot3 => {
                let (a, b) = (sphere3(xa), sphere3(xb));
                if constrained {
                    plane_constrained(a, b)
                } else {
                    Some(doubled_pair(a, b, a, b))
                }
            }
            ArcballMode::Rot4 | ArcballMode::Rot4Depth => {
                let depth = self.mode == ArcballMode::Rot4Depth;
                let (a, b) = (sphere4(xa, depth), sphere4(xb, depth));
                if constrained {
                    plane_constrained(a, b)
                } else {
                    Some(doubled_pair(a, b, a.conjugate(), b.conjugate()))
                }
            }
            ArcballMode::LeftIsoclinic | ArcballMode::RightIsoclinic | ArcballMode::TwoBall => {
                let (mut a, mut b) = (sphere3(xa), sphere3(xb));
                if constrained {
                    let axis = nearest_axis(a, b);
                    (a, b) = (constrain_to_axis(a, axis), constrain_to_axis(b, axis));
                }
                let moves_q = match self.mode {
                    ArcballMode::RightIsoclinic => true,
                    ArcballMode::TwoBall => self.right_half,
                    _ => false,
                };
                let one = DQuat::IDENTITY;
                Some(if moves_q {
                    doubled_pair(one, one, a, b)
                } else {
                    doubled_pair(a, b, one, one)
                })
            }
        };
        frames.unwrap_or(Rot4::IDENTITY)
    }

    /// The orientation with the pointer at `current`: D ∘ start.
    pub fn orientation(&self, current: DVec2, constrained: bool) -> Rot4 {
        self.delta(current, constrained) * self.start
    }
}

/// (b_L ā_L, b_R ā_R) as a rotation.
fn doubled_pair(a_l: DQuat, b_l: DQuat, a_r: DQuat, b_r: DQuat) -> Rot4 {
    Rot4::from_pair(b_l * a_l.conjugate(), b_r * a_r.conjugate()).unwrap_or(Rot4::IDENTITY)
}

/// The doubled simple rotation of a and b, both first projected into the coordinate plane
/// nearest their own.
fn plane_constrained(a: DQuat, b: DQuat) -> Option<Rot4> {
    let (a4, b4) = (DVec4::from(a), DVec4::from(b));
    let plane = nearest_plane(a4, b4)?;
    let (pa, pb) = (project_to_plane(a4, plane)?, project_to_plane(b4, plane)?);
    crate::math::arcball_doubled(pa, pb).ok()
}

/// The axis among x, y, z whose constrained points are nearest the unconstrained ones.
fn nearest_axis(a: DQuat, b: DQuat) -> DQuat {
    let axes = [
        DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0),
        DQuat::from_xyzw(0.0, 1.0, 0.0, 0.0),
        DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0),
    ];
    let score = |axis: DQuat| {
        DVec4::from(constrain_to_axis(a, axis)).dot(DVec4::from(a))
            + DVec4::from(constrain_to_axis(b, axis)).dot(DVec4::from(b))
    };
    axes.into_iter()
        .max_by(|x, y| score(*x).total_cmp(&score(*y)))
        .unwrap_or(axes[2])
}
