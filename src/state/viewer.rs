//! The viewer's editable state: the mesh, the view settings and the pose that is the one
//! orientation. Plain serde data, persisted between runs through eframe's storage.

use crate::control::ArcballMode;
use crate::math::{Plane, Rot4, quat_pow};
use crate::scene::{MeshSize, Orientation, Scene, Style, StylePreset, ViewSettings};

/// How auto-rotate spins.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum AutoMode {
    /// A constant angular velocity in each coordinate plane.
    #[default]
    Planes,
    /// Spinning in the current rotation's own invariant planes.
    Invariant,
}

/// Which pointer controller turns the object.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Controller {
    /// The 4D Arcball: the result depends only on the press and the current point.
    #[default]
    Arcball,
    /// Hanson's rolling ball: composes per pointer event.
    RollingBall,
}

/// The part of the state that undo and bookmarks restore: where the object is turned to.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(from = "PoseFile")]
pub struct Pose {
    /// The orientation.
    pub base: Orientation,
}

/// A pose as files hold it: builds before the plane controls became nudges also kept six
/// slider angles, composed before the base; they are folded in when read.
#[derive(serde::Deserialize)]
struct PoseFile {
    #[serde(default)]
    plane_angles_deg: [f64; 6],
    base: Orientation,
}

impl From<PoseFile> for Pose {
    fn from(f: PoseFile) -> Self {
        Self {
            base: fold_slider_angles(f.plane_angles_deg, f.base),
        }
    }
}

/// `sliders ∘ base`, as the old sliders composed it: xy first, zw last. Angles that are not
/// finite, or a base that is not a rotation, count as zero and the identity.
fn fold_slider_angles(angles_deg: [f64; 6], base: Orientation) -> Orientation {
    let sliders = Plane::ALL
        .iter()
        .zip(angles_deg)
        .fold(Rot4::IDENTITY, |acc, (&plane, deg)| {
            Rot4::from_plane_angle(plane, deg.to_radians()).map_or(acc, |r| r * acc)
        });
    (sliders * base.rot().unwrap_or(Rot4::IDENTITY)).into()
}

/// A named orientation.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Bookmark {
    /// Its name.
    pub name: String,
    /// The pose.
    pub pose: Pose,
}

/// Pointer and keyboard control settings.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct ControlSettings {
    /// Arcball or rolling ball.
    pub controller: Controller,
    /// The arcball mode of a plain drag.
    pub default_mode: ArcballMode,
    /// The ball's radius as a fraction of half the view's smaller side.
    pub ball_radius: f32,
    /// Keep spinning after a rolling-ball release.
    pub momentum: bool,
    /// Degrees per key press.
    pub key_step_deg: f32,
    /// Arcball drags turn the 4D light instead of the object.
    pub turn_light: bool,
    /// The space mouse's (and later the gamepad's) mapping to plane rates.
    pub device: crate::control::DeviceSettings,
}

impl Default for ControlSettings {
    fn default() -> Self {
        Self {
            controller: Controller::Arcball,
            default_mode: ArcballMode::Rot3,
            ball_radius: 0.9,
            // Off: a flick that keeps spinning surprised newcomers and made drags hard to
            // teach with.
            momentum: false,
            key_step_deg: 5.0,
            turn_light: false,
            device: crate::control::DeviceSettings::default(),
        }
    }
}

/// How the window draws and what it reports about itself.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct DisplaySettings {
    /// Draw a cheaper preview while the view moves and frames run over budget.
    pub preview: bool,
    /// Show frame rate, mesh counts and the adapter in the status bar (F3).
    pub stats: bool,
    /// The side panel is shown (Tab hides both panels).
    pub side_panel: bool,
    /// The timeline is shown.
    pub timeline: bool,
    /// A stereo pair in the view: off, anaglyph, side by side or cross-eye.
    pub stereo: crate::scene::stereo::StereoMode,
    /// The angle between the eyes at the origin, degrees.
    pub eye_angle_deg: f32,
    /// The first start's hint on the view (how to turn in 4D) was dismissed.
    pub hint_dismissed: bool,
}

impl Default for DisplaySettings {
    fn default() -> Self {
        Self {
            preview: true,
            stats: false,
            side_panel: true,
            timeline: true,
            stereo: crate::scene::stereo::StereoMode::Off,
            eye_angle_deg: crate::scene::stereo::DEFAULT_EYE_ANGLE_DEG,
            hint_dismissed: false,
        }
    }
}

/// Constant-velocity auto-rotation, one speed per coordinate plane.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct AutoRotate {
    /// Spinning now.
    pub on: bool,
    /// Degrees per second in xy, xz, xw, yz, yw, zw.
    pub speeds_deg_per_s: [f32; 6],
    /// Per-plane speeds, or the rotation's own planes.
    pub mode: AutoMode,
    /// Degrees per second of the larger angle, in [`AutoMode::Invariant`].
    pub invariant_speed_deg_per_s: f32,
}

impl Default for AutoRotate {
    fn default() -> Self {
        // Off on a first start: the view moves only when the user acts.
        Self {
            on: false,
            speeds_deg_per_s: [0.0, 0.0, 12.0, 0.0, 7.0, 0.0],
            mode: AutoMode::Planes,
            invariant_speed_deg_per_s: 15.0,
        }
    }
}

/// Everything the window shows and edits.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct ViewerState {
    /// The mesh: a built-in name, diagram, product or file.
    pub mesh: crate::scene::MeshSource,
    /// Projection, camera and style.
    pub view: ViewSettings,
    /// The orientation: every control (drags, keys, the plane nudges, auto-rotate) turns
    /// this one value.
    pub base: Orientation,
    /// Auto-rotation.
    pub auto_rotate: AutoRotate,
    /// The path in the scene file field.
    pub scene_path: String,
    /// Pointer and key controls.
    pub controls: ControlSettings,
    /// Preview while moving, and the stats overlay.
    pub display: DisplaySettings,
    /// Named orientations.
    pub bookmarks: Vec<Bookmark>,
    /// Mesh files opened lately, newest first.
    #[serde(with = "lossy_paths")]
    pub recent: Vec<std::path::PathBuf>,
    /// The keyframes being authored.
    pub animation: crate::anim::Animation,
    /// The path in the animation file field.
    pub animation_path: String,
    /// Where the timeline's playhead is, in seconds: kept, so that after a restart the
    /// playhead is where it was, with the orientation it showed.
    pub playhead_s: f64,
    /// The style preset in use (its style, as edited, is `view.style`).
    pub preset: StylePreset,
    /// The user's style under each other preset they have used, kept for switching back.
    pub kept_styles: Vec<(StylePreset, Style)>,
    /// The preset in use before a surface file switched to the surface look.
    pub preset_before_surface: Option<StylePreset>,
    /// The preset was chosen for the mesh (solid for a big polytope), not by the user.
    pub preset_auto: bool,
    /// Settings saved by a build that kept a whole scene here (read, never written).
    #[serde(rename = "scene", skip_serializing)]
    legacy_scene: Option<Scene>,
    /// Slider angles saved by a build whose sliders composed before the base (read, folded
    /// into it by [`Self::sanitized`], never written).
    #[serde(rename = "plane_angles_deg", skip_serializing)]
    legacy_plane_angles_deg: Option<[f64; 6]>,
}

impl Default for ViewerState {
    fn default() -> Self {
        Self {
            mesh: crate::scene::MeshSource::typed(&Scene::default().mesh),
            view: ViewSettings::default(),
            base: Orientation::default(),
            auto_rotate: AutoRotate::default(),
            scene_path: "scene.json".into(),
            controls: ControlSettings::default(),
            display: DisplaySettings::default(),
            bookmarks: Vec::new(),
            recent: Vec::new(),
            animation: crate::anim::Animation::default(),
            animation_path: "animation.json".into(),
            playhead_s: 0.0,
            preset: StylePreset::Translucent,
            kept_styles: Vec::new(),
            preset_before_surface: None,
            preset_auto: false,
            legacy_scene: None,
            legacy_plane_angles_deg: None,
        }
    }
}

/// A first start's turn, degrees in each plane of [`Plane::ALL`] at once (one generator:
/// the nudges then read exactly these): 25° in xw and 15° in yw, so the tesseract opens as
/// a 4D object (its far cell off-centre inside the near one) rather than a cube in a cube.
pub const FIRST_START_TURN_DEG: [f64; 6] = [0.0, 0.0, 25.0, 0.0, 15.0, 0.0];

impl ViewerState {
    /// The state of a first start (no settings saved yet): the defaults, the object
    /// turned by [`FIRST_START_TURN_DEG`]. Home still goes back to the identity.
    #[must_use]
    pub fn first_start() -> Self {
        let mut state = Self::default();
        if let Ok(r) = Rot4::from_plane_rates(FIRST_START_TURN_DEG.map(f64::to_radians)) {
            state.set_orientation(r);
        }
        state
    }

    /// The orientation.
    pub fn orientation(&self) -> Rot4 {
        self.base.rot().unwrap_or(Rot4::IDENTITY)
    }

    /// Makes the orientation `target`.
    pub fn set_orientation(&mut self, target: Rot4) {
        self.base = target.into();
    }

    /// Turns the object by `r` in world coordinates: orientation ← r ∘ orientation.
    pub fn turn(&mut self, r: Rot4) {
        let t = r * self.orientation();
        self.set_orientation(t);
    }

    /// Puts `path` first in the recent files (at most 8, no repeats).
    pub fn remember_recent(&mut self, path: &std::path::Path) {
        self.recent.retain(|p| p != path);
        self.recent.insert(0, path.to_path_buf());
        self.recent.truncate(8);
    }

    /// What undo restores.
    #[must_use]
    pub fn pose(&self) -> Pose {
        Pose { base: self.base }
    }

    /// Restores a pose exactly.
    pub fn set_pose(&mut self, pose: Pose) {
        self.base = pose.base;
    }

    /// Advances auto-rotation by `dt` seconds.
    pub fn advance(&mut self, dt: f64) {
        if !self.auto_rotate.on || !dt.is_finite() {
            return;
        }
        match self.auto_rotate.mode {
            AutoMode::Planes => {
                // One angular velocity, all planes at once, in world coordinates.
                let rates = self
                    .auto_rotate
                    .speeds_deg_per_s
                    .map(|s| f64::from(s).to_radians() * dt);
                if let Ok(step) = Rot4::from_plane_rates(rates) {
                    self.turn(step);
                }
            }
            AutoMode::Invariant => {
                let t = self.orientation();
                let alpha = t.decompose().angles[0];
                if alpha > 1e-6 {
                    // A power of the rotation itself: it has the same invariant planes, and
                    // the larger angle grows at the set speed.
                    let s = f64::from(self.auto_rotate.invariant_speed_deg_per_s).to_radians() * dt
                        / alpha;
                    if let Ok(step) = Rot4::from_pair(quat_pow(t.p(), s), quat_pow(t.q(), s)) {
                        self.turn(step);
                    }
                }
            }
        }
    }

    /// Switches the style preset: the style as it is now is kept under the current preset,
    /// and the new preset's kept style comes back (or its defaults for a mesh of `size`).
    /// No edit is ever lost by switching. The cells hidden and highlighted by hand are the
    /// object's, not the look's: they come along (a hidden cell came back in Solid).
    pub fn switch_preset(&mut self, to: StylePreset, size: MeshSize) {
        if to == self.preset {
            return;
        }
        self.preset_auto = false;
        let current = std::mem::take(&mut self.view.style);
        let marks = current.marks.clone();
        self.kept_styles.retain(|(p, _)| *p != self.preset);
        self.kept_styles.push((self.preset, current));
        self.view.style = match self.kept_styles.iter().position(|(p, _)| *p == to) {
            Some(i) => self.kept_styles.remove(i).1,
            None => to.style_for(size),
        };
        self.view.style.marks = marks;
        self.preset = to;
    }

    /// A new mesh: a style still at its preset's defaults for the old mesh takes the
    /// defaults for the new one (fewer dots and thinner edges on big meshes); an edited
    /// style stays. A surface file switches to the surface look, and the next polytope
    /// back to the preset before it.
    pub fn adapt_to_mesh(&mut self, old: MeshSize, new: MeshSize, surface: bool) {
        if surface && self.preset != StylePreset::Surface {
            self.preset_before_surface = Some(self.preset);
            self.switch_preset(StylePreset::Surface, new);
            return;
        }
        if !surface
            && self.preset == StylePreset::Surface
            && let Some(before) = self.preset_before_surface.take()
        {
            self.switch_preset(before, new);
            return;
        }
        // Marked cells are not an edit of the look: with a cell highlighted the style
        // stopped following the mesh, and a big surface came with 7-px dots on each vertex.
        let unmarked = Style {
            marks: crate::scene::CellMarks::default(),
            ..self.view.style.clone()
        };
        let unedited = unmarked == self.preset.style_for(old);
        let wanted = StylePreset::default_for(new);
        // An untouched default preset follows the mesh: solid for a big polytope, and back.
        if unedited
            && wanted != self.preset
            && (self.preset == StylePreset::Translucent || self.preset_auto)
        {
            self.switch_preset(wanted, new);
            self.preset_auto = wanted != StylePreset::Translucent;
            return;
        }
        if unedited {
            let marks = std::mem::take(&mut self.view.style.marks);
            self.view.style = Style {
                marks,
                ..self.preset.style_for(new)
            };
        }
    }

    /// Takes a loaded scene, orientation included.
    pub fn load_scene(&mut self, scene: Scene) {
        self.base = scene.orientation;
        self.view = scene.view();
        self.mesh = crate::scene::MeshSource::typed(&scene.mesh);
    }

    /// The scene as a file holds it: the only place the orientation is written out.
    #[must_use]
    pub fn scene(&self) -> Scene {
        Scene::new(&self.mesh.to_string(), self.orientation(), &self.view)
    }

    /// The state with every number in range, for state restored from storage.
    #[must_use]
    pub fn sanitized(mut self) -> Self {
        // The pose fields kept their names; only the mesh and view moved out of `scene`.
        if let Some(old) = self.legacy_scene.take() {
            self.view = old.view();
            self.mesh = crate::scene::MeshSource::typed(&old.mesh);
        }
        self.view = self.view.sanitized();
        let eye = &mut self.display.eye_angle_deg;
        let range = crate::scene::stereo::EYE_ANGLE_DEG;
        *eye = if eye.is_finite() {
            eye.clamp(*range.start(), *range.end())
        } else {
            crate::scene::stereo::DEFAULT_EYE_ANGLE_DEG
        };
        if let Some(angles) = self.legacy_plane_angles_deg.take() {
            self.base = fold_slider_angles(angles, self.base);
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
        if self.animation.validate().is_err() {
            self.animation = crate::anim::Animation::default();
        }
        // On the animation's span; none, or a bad number, is the start.
        let (start, end) = (self.animation.start(), self.animation.end());
        self.playhead_s = if self.playhead_s.is_finite() && !self.animation.keyframes.is_empty() {
            self.playhead_s.clamp(start, end.max(start))
        } else {
            0.0
        };
        self
    }
}

/// Paths saved as text: a path that is not UTF-8 is kept exactly while the viewer runs and
/// lossily in the JSON settings, rather than failing the whole save.
mod lossy_paths {
    use std::path::PathBuf;

    pub fn serialize<S: serde::Serializer>(paths: &[PathBuf], s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(paths.iter().map(|p| p.to_string_lossy()))
    }

    pub fn deserialize<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Vec<PathBuf>, D::Error> {
        <Vec<PathBuf> as serde::Deserialize>::deserialize(d)
    }
}
