//! 4D lighting: a light direction fixed in the 4D view frame (after the turn), shading
//! each cell's faces by the cell's 4D normal (Hanson and Heng's "illuminating the fourth
//! dimension"; a polytope's cells are flat, so one normal a cell), optionally with a
//! specular term against the 4D eye, and optionally with 3D shading of the projected
//! triangles. The functions here are the CPU twin of `cell_light` in `shaders/scene.wgsl`.

use glam::{Vec3, Vec4};

/// Which shading the faces get.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LightingMode {
    /// Flat colours (as before lighting existed).
    #[default]
    None,
    /// By each cell's 4D normal against the 4D light.
    #[serde(rename = "4d")]
    FourD,
    /// By each projected triangle's 3D normal against a light at the camera.
    #[serde(rename = "3d")]
    ThreeD,
    /// Both, multiplied: depth in both senses shows.
    Both,
}

super::names::named_enum!(
    LightingMode,
    [
        ("none", LightingMode::None),
        ("4d", LightingMode::FourD),
        ("3d", LightingMode::ThreeD)
    ]
);

impl LightingMode {
    /// Every mode, in menu order.
    pub const ALL: [Self; 4] = [Self::None, Self::FourD, Self::ThreeD, Self::Both];

    /// The menu name.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::None => "none",
            Self::FourD => "4D",
            Self::ThreeD => "3D",
            Self::Both => "4D and 3D",
        }
    }

    /// Uses the cells' 4D normals.
    #[must_use]
    pub fn four_d(self) -> bool {
        matches!(self, Self::FourD | Self::Both)
    }

    /// Uses the projected triangles' 3D normals.
    #[must_use]
    pub fn three_d(self) -> bool {
        matches!(self, Self::ThreeD | Self::Both)
    }
}

/// The light.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Lighting {
    /// Which shading.
    pub mode: LightingMode,
    /// The direction toward the light in the 4D view frame, (x, y, z, w); normalised when
    /// used. The default comes mostly from +w, the 4D eye's side, so the cells facing the
    /// eye are bright.
    pub light: [f32; 4],
    /// Strength of the specular highlight against the 4D eye, 0..1.
    pub specular: f32,
}

impl Default for Lighting {
    fn default() -> Self {
        Self {
            mode: LightingMode::None,
            light: [0.35, 0.5, 0.3, 0.73],
            specular: 0.25,
        }
    }
}

/// The light a face gets from ambient light alone.
pub const AMBIENT: f32 = 0.25;

/// The specular exponent.
pub const SHININESS: f32 = 24.0;

impl Lighting {
    /// The unit light direction, or `None` for a zero or non-finite one.
    #[must_use]
    pub fn direction(&self) -> Option<Vec4> {
        let v = Vec4::from_array(self.light);
        v.is_finite().then(|| v.try_normalize()).flatten()
    }

    /// The light direction usable, the specular strength in 0..1, or a message.
    pub fn validate(&self, prefix: &str) -> Result<(), String> {
        if self.direction().is_none() {
            return Err(format!(
                "{prefix}light {:?} is not a direction: give four finite numbers, not all zero",
                self.light
            ));
        }
        super::limits::check(
            &format!("{prefix}specular"),
            self.specular,
            &super::limits::UNIT,
        )
        .map(|_| ())
    }

    /// Usable values (a bad light direction → the default).
    #[must_use]
    pub fn sanitized(self) -> Self {
        let d = Self::default();
        Self {
            light: if self.direction().is_some() {
                self.light
            } else {
                d.light
            },
            specular: super::limits::clamp(self.specular, &super::limits::UNIT, d.specular),
            ..self
        }
    }
}

/// The 4D factor a cell's faces are multiplied by, and the specular light added: `normal`
/// is the cell's unit outward normal after the turn, `to_eye` the direction toward the 4D
/// eye from the cell, `light` the unit light direction.
#[must_use]
pub fn cell_light(normal: Vec4, to_eye: Vec4, light: Vec4, specular: f32) -> (f32, f32) {
    let diffuse = normal.dot(light).max(0.0);
    let half = (light + to_eye.normalize_or_zero()).normalize_or_zero();
    let highlight = normal.dot(half).max(0.0).powf(SHININESS) * specular;
    (AMBIENT + (1.0 - AMBIENT) * diffuse, highlight)
}

/// The 3D factor of a projected triangle with unit normal `normal3` lit from `toward`
/// (the camera's side); both sides of a face are lit alike.
#[must_use]
pub fn triangle_light(normal3: Vec3, toward: Vec3) -> f32 {
    0.35 + 0.65 * normal3.dot(toward.normalize_or_zero()).abs()
}
