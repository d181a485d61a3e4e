//! The viewer's editable state: the scene plus the controls that produce its orientation.
//! Plain serde data, persisted between runs through eframe's storage.

use crate::math::{Plane, Rot4};
use crate::scene::{Orientation, Scene};

/// Constant-velocity auto-rotation, one speed per coordinate plane.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct AutoRotate {
    /// Spinning now.
    pub on: bool,
    /// Degrees per second in xy, xz, xw, yz, yw, zw.
    pub speeds_deg_per_s: [f32; 6],
}

impl Default for AutoRotate {
    fn default() -> Self {
        // Off on a first start: the view moves only when the user acts.
        Self {
            on: false,
            speeds_deg_per_s: [0.0, 0.0, 12.0, 0.0, 7.0, 0.0],
        }
    }
}

/// Everything the window shows and edits.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct ViewerState {
    /// The scene; its orientation is kept equal to [`Self::orientation`].
    pub scene: Scene,
    /// Slider angles in degrees for xy, xz, xw, yz, yw, zw.
    pub plane_angles_deg: [f64; 6],
    /// The orientation the sliders act on (identity unless a scene file set one).
    pub base: Orientation,
    /// Auto-rotation.
    pub auto_rotate: AutoRotate,
    /// The path in the scene file field.
    pub scene_path: String,
}

impl Default for ViewerState {
    fn default() -> Self {
        Self {
            scene: Scene::default(),
            plane_angles_deg: [0.0; 6],
            base: Orientation::default(),
            auto_rotate: AutoRotate::default(),
            scene_path: "scene.json".into(),
        }
    }
}

impl ViewerState {
    /// The orientation: the six plane rotations, xy first and zw last, after the base.
    pub fn orientation(&self) -> Rot4 {
        let base = self.base.rot().unwrap_or(Rot4::IDENTITY);
        Plane::ALL
            .iter()
            .zip(self.plane_angles_deg)
            .fold(base, |acc, (&plane, deg)| {
                Rot4::from_plane_angle(plane, deg.to_radians()).map_or(acc, |r| r * acc)
            })
    }

    /// Advances auto-rotation by `dt` seconds. Angles wrap into (−180°, 180°].
    pub fn advance(&mut self, dt: f64) {
        if !self.auto_rotate.on {
            return;
        }
        for (angle, speed) in self
            .plane_angles_deg
            .iter_mut()
            .zip(self.auto_rotate.speeds_deg_per_s)
        {
            *angle = wrap_deg(*angle + f64::from(speed) * dt);
        }
    }

    /// Takes a loaded scene: its orientation becomes the base, the sliders return to 0.
    pub fn load_scene(&mut self, scene: Scene) {
        self.base = scene.orientation;
        self.plane_angles_deg = [0.0; 6];
        self.scene = scene;
        self.sync_scene();
    }

    /// Writes the current orientation into the scene (for saving and the readout).
    pub fn sync_scene(&mut self) {
        self.scene.orientation = self.orientation().into();
    }

    /// The state with every number in range, for state restored from storage.
    #[must_use]
    pub fn sanitized(mut self) -> Self {
        self.scene = self.scene.sanitized();
        for a in &mut self.plane_angles_deg {
            *a = if a.is_finite() { wrap_deg(*a) } else { 0.0 };
        }
        for s in &mut self.auto_rotate.speeds_deg_per_s {
            *s = if s.is_finite() {
                s.clamp(-360.0, 360.0)
            } else {
                0.0
            };
        }
        if self.base.rot().is_err() {
            self.base = Orientation::default();
        }
        self.sync_scene();
        self
    }
}

fn wrap_deg(a: f64) -> f64 {
    let w = (a + 180.0).rem_euclid(360.0) - 180.0;
    if w == -180.0 { 180.0 } else { w }
}
