//! The 4D → 3D projection: one continuous blend from orthographic through perspective to
//! stereographic.

/// The named points of the blend.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ProjectionKind {
    /// Drop w.
    Orthographic,
    /// From an eye on the w axis at distance d.
    Perspective,
    /// From the pole (0, 0, 0, 1) of the unit 3-sphere.
    Stereographic,
}

super::names::named_enum!(
    ProjectionKind,
    [
        ("orthographic", ProjectionKind::Orthographic),
        ("perspective", ProjectionKind::Perspective),
        ("stereographic", ProjectionKind::Stereographic)
    ]
);

/// The projection as a point on the blend, like ESVE's inversion slider.
///
/// Every mesh is scaled to unit circumradius, and a point goes to x·1/(1 − k w) with
/// k = `blend` / d on [0, 1] (orthographic → perspective) and k from 1/d up to 1 on [1, 2]
/// (the eye walks in from w = d to the pole w = 1, where the map is stereographic).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Projection4 {
    /// 0 orthographic, 1 perspective, 2 stereographic, continuous in between.
    pub blend: f32,
    /// The perspective eye's distance d along w, in circumradii (> 1).
    pub eye_distance: f32,
}

impl Default for Projection4 {
    fn default() -> Self {
        Self {
            blend: 1.0,
            eye_distance: 3.0,
        }
    }
}

/// How close (in 1 − k w) a point may come to the eye before it is clipped.
pub const EYE_MARGIN: f32 = 0.05;

impl Projection4 {
    /// The blend value of a named projection.
    #[must_use]
    pub fn with_kind(self, kind: ProjectionKind) -> Self {
        let blend = match kind {
            ProjectionKind::Orthographic => 0.0,
            ProjectionKind::Perspective => 1.0,
            ProjectionKind::Stereographic => 2.0,
        };
        Self { blend, ..self }
    }

    /// k in x·1/(1 − k w): 0 orthographic, 1/d perspective, 1 stereographic.
    #[must_use]
    pub fn k(&self) -> f32 {
        let inv_d = 1.0 / self.eye_distance;
        if self.blend <= 1.0 {
            self.blend * inv_d
        } else {
            inv_d + (1.0 - inv_d) * (self.blend - 1.0)
        }
    }

    /// The 3D point of an already rotated 4D point, or `None` where it is at or behind
    /// the eye; the CPU twin of the shader's `view3_from_world4`.
    #[must_use]
    pub fn view3_from_world4(&self, v: glam::Vec4) -> Option<glam::Vec3> {
        let denom = 1.0 - self.k() * v.w;
        (denom >= EYE_MARGIN).then(|| v.truncate() / denom)
    }

    /// Every number in its range, or a message naming the first that is not, as
    /// `prefix.field`.
    pub fn validate(&self, prefix: &str) -> Result<(), String> {
        use super::limits::{BLEND, EYE_DISTANCE, check};
        check(&format!("{prefix}blend"), self.blend, &BLEND)?;
        check(
            &format!("{prefix}eye_distance"),
            self.eye_distance,
            &EYE_DISTANCE,
        )?;
        Ok(())
    }

    /// Values forced into range (NaN → default).
    #[must_use]
    pub fn sanitized(self) -> Self {
        use super::limits::{BLEND, EYE_DISTANCE, clamp};
        let d = Self::default();
        Self {
            blend: clamp(self.blend, &BLEND, d.blend),
            eye_distance: clamp(self.eye_distance, &EYE_DISTANCE, d.eye_distance),
        }
    }
}
