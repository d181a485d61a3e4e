//! The scene: everything that decides a picture, as plain serde data shared by the window,
//! the headless renderer and scene files. Pure: no GPU, no IO.
//!
//! A scene file is this struct as JSON, versioned, with named fields and quaternions as
//! `{"w", "x", "y", "z"}`. Every field has a default, so older or hand-written files with
//! fewer fields still load.

mod camera;
mod palette;
mod projection;

pub use camera::Camera3;
pub use palette::Palette;
pub use projection::{EYE_MARGIN, Projection4, ProjectionKind};

use crate::math::{MathError, QuatWxyz, Rot4};

/// The scene file format version this build writes and reads.
pub const SCENE_VERSION: u32 = 1;

/// Why a scene could not be used.
#[derive(Debug, thiserror::Error)]
pub enum SceneError {
    /// A file from a newer Hyperarc.
    #[error("scene file version {found} is newer than this Hyperarc understands ({SCENE_VERSION})")]
    FutureVersion {
        /// The version in the file.
        found: u32,
    },
    /// Not valid JSON for a scene.
    #[error("not a valid scene file: {0}")]
    Parse(#[from] serde_json::Error),
    /// The orientation is not a rotation.
    #[error("the scene's orientation is not a rotation: {0}")]
    Orientation(#[from] MathError),
}

/// The `version` field of a JSON file (0 when absent), read before the rest so a newer
/// file is refused as newer rather than as malformed.
pub fn file_version(text: &str) -> Result<u32, serde_json::Error> {
    #[derive(serde::Deserialize)]
    struct VersionOnly {
        #[serde(default)]
        version: u32,
    }
    serde_json::from_str::<VersionOnly>(text).map(|v| v.version)
}

/// The orientation as written in files: the pair (p, q), v′ = p v q⁻¹.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Orientation {
    /// Left quaternion.
    pub p: QuatWxyz,
    /// Right quaternion.
    pub q: QuatWxyz,
}

impl Default for Orientation {
    fn default() -> Self {
        Self::from(Rot4::IDENTITY)
    }
}

impl From<Rot4> for Orientation {
    fn from(r: Rot4) -> Self {
        Self {
            p: r.p().into(),
            q: r.q().into(),
        }
    }
}

impl Orientation {
    /// The rotation, refusing zero or NaN quaternions.
    pub fn rot(&self) -> Result<Rot4, MathError> {
        Rot4::from_pair(self.p.into(), self.q.into())
    }
}

/// How the cells of a polychoron are drawn.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct CellStyle {
    /// Each cell scaled toward its centroid by this factor (1 = no shrink).
    pub shrink: f32,
    /// Hide the cells that face away from the 4D eye.
    pub cull_back: bool,
    /// Colour each cell by its type (for uniform polychora, its Wythoffian cell).
    pub color_by_type: bool,
    /// Bit t set hides cells of type t.
    pub hidden_types: u32,
}

impl Default for CellStyle {
    fn default() -> Self {
        Self {
            shrink: 1.0,
            cull_back: false,
            color_by_type: false,
            hidden_types: 0,
        }
    }
}

impl CellStyle {
    /// Whether any of this needs the mesh drawn cell by cell.
    #[must_use]
    pub fn active(&self) -> bool {
        self.shrink < 0.999 || self.cull_back || self.color_by_type || self.hidden_types != 0
    }
}

/// How the mesh is drawn.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct Style {
    /// Background colour (sRGB, 0..1).
    pub background: [f32; 3],
    /// Draw the edges.
    pub edges: bool,
    /// Edge width in logical pixels (points).
    pub edge_width: f32,
    /// Draw the vertices.
    pub vertices: bool,
    /// Vertex diameter in logical pixels.
    pub vertex_size: f32,
    /// Draw the faces, translucent.
    pub faces: bool,
    /// Face opacity, 0..1.
    pub face_opacity: f32,
    /// Colour by 4D depth (w after rotation) through the palette; else the flat colours.
    pub color_by_w: bool,
    /// The 4D-depth palette.
    pub palette: Palette,
    /// Depth-cue fading of the far side (w = −1), 0 (none) to 1 (black).
    pub depth_cue: f32,
    /// Flat edge colour (sRGB).
    pub edge_color: [f32; 3],
    /// Flat face colour (sRGB).
    pub face_color: [f32; 3],
    /// Flat vertex colour (sRGB).
    pub vertex_color: [f32; 3],
    /// 4× multisampling where the adapter supports it.
    pub msaa: bool,
    /// Cell shrink, culling, colouring and hiding.
    pub cells: CellStyle,
}

impl Default for Style {
    fn default() -> Self {
        Self {
            background: [0.06, 0.06, 0.08],
            edges: true,
            edge_width: 2.5,
            vertices: true,
            vertex_size: 7.0,
            faces: true,
            face_opacity: 0.12,
            color_by_w: true,
            palette: Palette::Viridis,
            depth_cue: 0.35,
            edge_color: [0.85, 0.9, 1.0],
            face_color: [0.4, 0.6, 1.0],
            vertex_color: [1.0, 0.85, 0.4],
            msaa: true,
            cells: CellStyle::default(),
        }
    }
}

impl Style {
    /// The same style with every number forced into its valid range (NaN → default), so
    /// hand-edited files and typed numbers cannot break a render.
    #[must_use]
    pub fn sanitized(mut self) -> Self {
        let d = Self::default();
        let fix =
            |v: f32, lo: f32, hi: f32, def: f32| if v.is_finite() { v.clamp(lo, hi) } else { def };
        let fix3 = |c: [f32; 3], def: [f32; 3]| {
            let mut out = c;
            for (o, dv) in out.iter_mut().zip(def) {
                *o = fix(*o, 0.0, 1.0, dv);
            }
            out
        };
        self.edge_width = fix(self.edge_width, 0.1, 50.0, d.edge_width);
        self.vertex_size = fix(self.vertex_size, 0.5, 100.0, d.vertex_size);
        self.face_opacity = fix(self.face_opacity, 0.0, 1.0, d.face_opacity);
        self.depth_cue = fix(self.depth_cue, 0.0, 1.0, d.depth_cue);
        self.cells.shrink = fix(self.cells.shrink, 0.05, 1.0, 1.0);
        self.background = fix3(self.background, d.background);
        self.edge_color = fix3(self.edge_color, d.edge_color);
        self.face_color = fix3(self.face_color, d.face_color);
        self.vertex_color = fix3(self.vertex_color, d.vertex_color);
        self
    }
}

/// What decides a picture besides the mesh and the orientation: the 4D projection, the 3D
/// camera and the style. The renderer takes these and one [`Rot4`], so the orientation has
/// a single source wherever a picture is drawn.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct ViewSettings {
    /// The 4D → 3D projection.
    pub projection: Projection4,
    /// The 3D camera.
    pub camera: Camera3,
    /// Drawing style.
    pub style: Style,
}

impl ViewSettings {
    /// Every number in range (see [`Style::sanitized`]).
    #[must_use]
    pub fn sanitized(self) -> Self {
        Self {
            projection: self.projection.sanitized(),
            camera: self.camera.sanitized(),
            style: self.style.sanitized(),
        }
    }
}

/// A whole scene.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct Scene {
    /// File format version ([`SCENE_VERSION`]).
    pub version: u32,
    /// The mesh: a built-in name such as "tesseract".
    pub mesh: String,
    /// The 4D orientation.
    pub orientation: Orientation,
    /// The 4D → 3D projection.
    pub projection: Projection4,
    /// The 3D camera.
    pub camera: Camera3,
    /// Drawing style.
    pub style: Style,
}

impl Default for Scene {
    fn default() -> Self {
        Self {
            version: SCENE_VERSION,
            mesh: "tesseract".into(),
            orientation: Orientation::default(),
            projection: Projection4::default(),
            camera: Camera3::default(),
            style: Style::default(),
        }
    }
}

impl Scene {
    /// Parses a scene file's text: refuses newer versions, bad JSON and non-rotations, and
    /// brings every number into range.
    pub fn from_json(text: &str) -> Result<Self, SceneError> {
        let found = file_version(text)?;
        if found > SCENE_VERSION {
            return Err(SceneError::FutureVersion { found });
        }
        let scene: Self = serde_json::from_str(text)?;
        let _checked = scene.orientation.rot()?;
        Ok(scene.sanitized())
    }

    /// A scene of `mesh` turned to `rot` and seen with `view`.
    #[must_use]
    pub fn new(mesh: &str, rot: Rot4, view: &ViewSettings) -> Self {
        Self {
            version: SCENE_VERSION,
            mesh: mesh.to_owned(),
            orientation: rot.into(),
            projection: view.projection,
            camera: view.camera,
            style: view.style.clone(),
        }
    }

    /// Its projection, camera and style.
    #[must_use]
    pub fn view(&self) -> ViewSettings {
        ViewSettings {
            projection: self.projection,
            camera: self.camera,
            style: self.style.clone(),
        }
    }

    /// The scene as pretty JSON.
    pub fn to_json(&self) -> Result<String, serde_json::Error> {
        serde_json::to_string_pretty(self)
    }

    /// Every number in range (see [`Style::sanitized`]).
    #[must_use]
    pub fn sanitized(mut self) -> Self {
        self.version = SCENE_VERSION;
        self.style = self.style.sanitized();
        self.projection = self.projection.sanitized();
        self.camera = self.camera.sanitized();
        self
    }
}
