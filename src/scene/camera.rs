//! The 3D camera that looks at the projected scene: orbit, zoom, perspective or
//! orthographic.

use glam::{Mat4, Vec3};

/// An orbit camera around the origin of view3 space.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Camera3 {
    /// Turn about the vertical axis, degrees.
    pub yaw_deg: f32,
    /// Tilt up or down, degrees, within ±89.
    pub pitch_deg: f32,
    /// Distance from the origin (unit circumradius scene).
    pub distance: f32,
    /// Vertical field of view, degrees (perspective).
    pub fov_deg: f32,
    /// Orthographic instead of perspective.
    pub orthographic: bool,
}

impl Default for Camera3 {
    fn default() -> Self {
        Self {
            yaw_deg: 30.0,
            pitch_deg: 20.0,
            distance: 4.0,
            fov_deg: 35.0,
            orthographic: false,
        }
    }
}

impl Camera3 {
    /// The camera's position in view3 space.
    #[must_use]
    pub fn eye(&self) -> Vec3 {
        let (yaw, pitch) = (self.yaw_deg.to_radians(), self.pitch_deg.to_radians());
        Vec3::new(
            yaw.sin() * pitch.cos(),
            pitch.sin(),
            yaw.cos() * pitch.cos(),
        ) * self.distance
    }

    /// clip from view3 for a target of this aspect ratio (width / height); z in 0..1 as
    /// wgpu wants.
    #[must_use]
    pub fn clip_from_view3(&self, aspect: f32) -> Mat4 {
        let aspect = if aspect.is_finite() && aspect > 0.0 {
            aspect
        } else {
            1.0
        };
        let view = glam::camera::rh::view::look_at_mat4(self.eye(), Vec3::ZERO, Vec3::Y);
        let far = self.distance + 100.0;
        let proj = if self.orthographic {
            // The same size at the origin as the perspective view.
            let h = self.distance * (self.fov_deg.to_radians() / 2.0).tan();
            glam::camera::rh::proj::directx::orthographic(-h * aspect, h * aspect, -h, h, 0.01, far)
        } else {
            glam::camera::rh::proj::directx::perspective(
                self.fov_deg.to_radians(),
                aspect,
                0.05,
                far,
            )
        };
        proj * view
    }

    /// Every number in its range, or a message naming the first that is not, as
    /// `prefix.field`.
    pub fn validate(&self, prefix: &str) -> Result<(), String> {
        use super::limits::{DISTANCE, FOV_DEG, PITCH_DEG, YAW_DEG, check};
        check(&format!("{prefix}yaw_deg"), self.yaw_deg, &YAW_DEG)?;
        check(&format!("{prefix}pitch_deg"), self.pitch_deg, &PITCH_DEG)?;
        check(&format!("{prefix}distance"), self.distance, &DISTANCE)?;
        check(&format!("{prefix}fov_deg"), self.fov_deg, &FOV_DEG)?;
        Ok(())
    }

    /// Values forced into range (NaN → default).
    #[must_use]
    pub fn sanitized(self) -> Self {
        use super::limits::{DISTANCE, FOV_DEG, PITCH_DEG};
        let d = Self::default();
        let fix = |v: f32, range: std::ops::RangeInclusive<f32>, def: f32| {
            super::limits::clamp(v, &range, def)
        };
        Self {
            yaw_deg: if self.yaw_deg.is_finite() {
                self.yaw_deg.rem_euclid(360.0)
            } else {
                d.yaw_deg
            },
            pitch_deg: fix(self.pitch_deg, PITCH_DEG, d.pitch_deg),
            distance: fix(self.distance, DISTANCE, d.distance),
            fov_deg: fix(self.fov_deg, FOV_DEG, d.fov_deg),
            orthographic: self.orthographic,
        }
    }
}
