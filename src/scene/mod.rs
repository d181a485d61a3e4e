//! The scene: everything that decides a picture, as plain serde data shared by the window,
//! the headless renderer and scene files. Pure: no GPU, no IO.
//!
//! A scene file is this struct as JSON, versioned, with named fields and quaternions as
//! `{"w", "x", "y", "z"}`. Every field has a default, so older or hand-written files with
//! fewer fields still load.

mod camera;
pub mod cull;
pub mod curve;
pub mod framing;
mod lighting;
pub mod limits;
mod mesh_source;
pub mod model3;
mod names;
pub mod net;
pub mod outline;
mod palette;
pub mod pick;
pub mod pick_facts;
pub mod pick_slice;
mod preset;
pub mod preview;
mod preview_times;
mod projection;
pub mod retina;
mod slice;
pub mod stereo;
pub mod thumbnail;

pub use camera::Camera3;
pub use lighting::{AMBIENT, Lighting, LightingMode, SHININESS, cell_light, triangle_light};
pub use mesh_source::MeshSource;
pub use names::Named;
pub use net::NetSettings;
pub use palette::Palette;
pub use preset::{BIG_MESH_EDGES, BIG_MESH_VERTICES, MeshSize, StylePreset};
pub use projection::{EYE_MARGIN, Projection4, ProjectionKind};
pub use slice::{SliceColor, SliceSettings, ViewMode};

use crate::math::{MathError, QuatWxyz, Rot4};

/// The scene file format version this build writes and reads.
pub const SCENE_VERSION: u32 = 1;

/// Why a scene could not be used.
#[derive(Debug, thiserror::Error)]
pub enum SceneError {
    /// Not valid JSON for a scene (serde's message, which names the field and place).
    #[error("not a valid scene file: {}", plain_serde(.0))]
    Parse(serde_json::Error),
    /// Not a file of this kind at all.
    #[error("{0}")]
    Kind(String),
    /// The orientation is not a rotation.
    // No `#[from]`: that would also make it the cause, and a chain printer would say it
    // twice.
    #[error("the scene's orientation is not a rotation: {0}")]
    Orientation(MathError),
}

impl From<MathError> for SceneError {
    fn from(e: MathError) -> Self {
        Self::Orientation(e)
    }
}

/// serde's message with the names of our Rust types taken out ("expected struct
/// Orientation" becomes "expected an object"), so users read only what their file says.
#[must_use]
pub fn plain_serde(e: &serde_json::Error) -> String {
    let text = e.to_string();
    let mut out = String::with_capacity(text.len());
    let mut rest = text.as_str();
    while let Some(i) = rest.find("expected struct ") {
        out.push_str(&rest[..i]);
        out.push_str("expected an object");
        rest = rest[i + "expected struct ".len()..]
            .trim_start_matches(|c: char| c.is_alphanumeric() || c == '_');
    }
    out.push_str(rest);
    out
}

impl From<serde_json::Error> for SceneError {
    fn from(e: serde_json::Error) -> Self {
        Self::Parse(e)
    }
}

/// What a Hyperarc JSON file is, read before the rest, so a newer file is refused as newer
/// and a file of the other kind by its kind rather than as malformed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FileHeader {
    /// The `version` field; `None` when absent (then the current version is meant).
    pub version: Option<u32>,
    /// Whether it has `keyframes`, as an animation file does and a scene file does not.
    pub has_keyframes: bool,
}

/// Reads the [`FileHeader`] of a JSON text, refusing text that is not a JSON object and a
/// version that is not a whole number from 1 up to `current`. `what` names the file kind
/// in messages ("scene file").
pub fn file_header(text: &str, what: &str, current: u32) -> Result<FileHeader, SceneError> {
    let value: serde_json::Value = serde_json::from_str(text)?;
    let Some(object) = value.as_object() else {
        return Err(SceneError::Kind(format!(
            "not a valid {what}: it must be a JSON object {{…}}"
        )));
    };
    let version = match object.get("version") {
        None => None,
        Some(v) => match v.as_u64() {
            Some(n @ 1..) if n <= u64::from(current) => Some(n as u32),
            Some(n) if n > u64::from(current) => {
                return Err(SceneError::Kind(format!(
                    "{what} version {n} is newer than this Hyperarc understands ({current})"
                )));
            }
            _ => {
                return Err(SceneError::Kind(format!(
                    "{what} version {v} is not valid: versions are whole numbers from 1 to {current}"
                )));
            }
        },
    };
    Ok(FileHeader {
        version,
        has_keyframes: object.contains_key("keyframes"),
    })
}

/// The orientation as written in files: the pair (p, q), v′ = p v q⁻¹.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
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
#[serde(default, deny_unknown_fields)]
pub struct CellStyle {
    /// Each cell scaled toward its centroid by this factor (1 = no shrink).
    pub shrink: f32,
    /// Hide the cells that face away from the 4D eye.
    pub cull_back: bool,
    /// Colour each cell by its type (for uniform polychora, its Wythoffian cell).
    pub color_by_type: bool,
    /// Bit t set hides cells of type t.
    pub hidden_types: u32,
    /// With `cull_back`: keep only cells whose outward normal makes more than this cosine
    /// (−1..1) with the direction to the 4D eye; 0 keeps every cell that faces it at all.
    pub cull_threshold: f32,
    /// Colour each cell by its 4D normal after the turn, (x, y, z) as RGB.
    pub color_by_normal: bool,
}

impl Default for CellStyle {
    fn default() -> Self {
        Self {
            shrink: 1.0,
            cull_back: false,
            color_by_type: false,
            hidden_types: 0,
            cull_threshold: 0.0,
            color_by_normal: false,
        }
    }
}

impl CellStyle {
    /// Whether any of this needs the mesh drawn cell by cell.
    #[must_use]
    pub fn active(&self) -> bool {
        self.shrink < 0.999
            || self.cull_back
            || self.color_by_type
            || self.color_by_normal
            || self.hidden_types != 0
    }
}

/// Cells the user marked by index (as `mesh export` numbers them): hidden, or highlighted.
#[derive(Clone, Debug, Default, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CellMarks {
    /// Cells not drawn.
    pub hidden: Vec<u32>,
    /// Cells drawn in gold (several at once).
    pub highlighted: Vec<u32>,
}

impl CellMarks {
    /// Cells a list may name at most (more than any mesh Hyperarc draws has).
    pub const MAX: usize = 1_000_000;

    /// Whether any cell is marked.
    #[must_use]
    pub fn any(&self) -> bool {
        !self.hidden.is_empty() || !self.highlighted.is_empty()
    }

    /// Adds `cell` to `list` or takes it out; true when it is now in.
    pub fn toggle(list: &mut Vec<u32>, cell: u32) -> bool {
        if let Some(i) = list.iter().position(|&c| c == cell) {
            list.remove(i);
            false
        } else {
            list.push(cell);
            true
        }
    }
}

/// How the mesh is drawn.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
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
    /// Cells hidden or highlighted one by one.
    pub marks: CellMarks,
    /// 4D and 3D lighting.
    pub lighting: Lighting,
    /// The 4D-depth window: only what lies between these w values after the turn (unit
    /// circumradius, so −1..1 holds everything) is drawn.
    pub w_range: [f32; 2],
    /// Colour by Hopf fibre: each point by where the Hopf map v ↦ v i v̄ sends it on S².
    pub color_by_hopf: bool,
    /// Colour by orbit (as Stella does): faces, edges and vertices by their orbit under the
    /// symmetry group where the mesh knows it, faces by their kind of polygon where not;
    /// cells of one type so that neighbours differ. Shown when not coloured by 4D depth.
    pub color_by_orbit: bool,
    /// Draw the cells opaque, with a depth test (the solid style).
    pub solid: bool,
    /// In stereographic and blended projections, draw a mesh on a sphere with curved
    /// edges and faces (great-circle arcs); off, straight chords.
    pub curved: bool,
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
            marks: CellMarks::default(),
            lighting: Lighting::default(),
            w_range: [-limits::W_RANGE_END, limits::W_RANGE_END],
            color_by_hopf: false,
            color_by_orbit: false,
            solid: false,
            curved: true,
        }
    }
}

impl Style {
    /// Every number in its range (see [`limits`]), or a message naming the first that is
    /// not, as `prefix.field`.
    pub fn validate(&self, prefix: &str) -> Result<(), String> {
        use limits::{EDGE_WIDTH, SHRINK, UNIT, VERTEX_SIZE, check};
        check(&format!("{prefix}edge_width"), self.edge_width, &EDGE_WIDTH)?;
        check(
            &format!("{prefix}vertex_size"),
            self.vertex_size,
            &VERTEX_SIZE,
        )?;
        check(&format!("{prefix}face_opacity"), self.face_opacity, &UNIT)?;
        check(&format!("{prefix}depth_cue"), self.depth_cue, &UNIT)?;
        check(&format!("{prefix}cells.shrink"), self.cells.shrink, &SHRINK)?;
        for (list, what) in [
            (&self.marks.hidden, "hidden"),
            (&self.marks.highlighted, "highlighted"),
        ] {
            if list.len() > CellMarks::MAX {
                return Err(format!(
                    "{prefix}marks.{what} lists {} cells; at most {} are kept",
                    list.len(),
                    CellMarks::MAX
                ));
            }
        }
        check(
            &format!("{prefix}cells.cull_threshold"),
            self.cells.cull_threshold,
            &limits::COSINE,
        )?;
        for w in self.w_range {
            check(&format!("{prefix}w_range end"), w, &limits::W_RANGE)?;
        }
        if self.w_range[0] >= self.w_range[1] {
            return Err(format!(
                "{prefix}w_range {:?} is empty: the first end must be below the second",
                self.w_range
            ));
        }
        self.lighting.validate(&format!("{prefix}lighting."))?;
        for (name, c) in [
            ("background", self.background),
            ("edge_color", self.edge_color),
            ("face_color", self.face_color),
            ("vertex_color", self.vertex_color),
        ] {
            for v in c {
                check(&format!("{prefix}{name} component"), v, &UNIT)?;
            }
        }
        Ok(())
    }

    /// The same style with every number forced into its valid range (NaN → default), so
    /// hand-edited files and typed numbers cannot break a render.
    #[must_use]
    pub fn sanitized(mut self) -> Self {
        use limits::{EDGE_WIDTH, SHRINK, UNIT, VERTEX_SIZE, clamp};
        let d = Self::default();
        let fix3 = |c: [f32; 3], def: [f32; 3]| {
            let mut out = c;
            for (o, dv) in out.iter_mut().zip(def) {
                *o = clamp(*o, &UNIT, dv);
            }
            out
        };
        self.edge_width = clamp(self.edge_width, &EDGE_WIDTH, d.edge_width);
        self.vertex_size = clamp(self.vertex_size, &VERTEX_SIZE, d.vertex_size);
        self.face_opacity = clamp(self.face_opacity, &UNIT, d.face_opacity);
        self.depth_cue = clamp(self.depth_cue, &UNIT, d.depth_cue);
        self.cells.shrink = clamp(self.cells.shrink, &SHRINK, 1.0);
        self.cells.cull_threshold = clamp(self.cells.cull_threshold, &limits::COSINE, 0.0);
        let [a, b] = self.w_range.map(|w| clamp(w, &limits::W_RANGE, 0.0));
        self.w_range = if a < b { [a, b] } else { d.w_range };
        self.lighting = self.lighting.sanitized();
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
#[serde(default, deny_unknown_fields)]
pub struct ViewSettings {
    /// The 4D → 3D projection.
    pub projection: Projection4,
    /// The 3D camera.
    pub camera: Camera3,
    /// Drawing style.
    pub style: Style,
    /// The slice: view mode, offset, colouring, trace.
    pub slice: SliceSettings,
    /// The net: shown or not, its fold, root and tree.
    pub net: NetSettings,
    /// The retina view: its layers and look.
    pub retina: retina::RetinaSettings,
}

impl ViewSettings {
    /// Every number in its range, or a message naming the first that is not.
    pub fn validate(&self) -> Result<(), String> {
        self.projection.validate("projection.")?;
        self.camera.validate("camera.")?;
        self.slice.validate("slice.")?;
        self.net.validate("net.")?;
        self.retina.validate("retina.")?;
        self.style.validate("style.")
    }

    /// Every number in range (see [`Style::sanitized`]).
    #[must_use]
    pub fn sanitized(self) -> Self {
        Self {
            projection: self.projection.sanitized(),
            camera: self.camera.sanitized(),
            style: self.style.sanitized(),
            slice: self.slice.sanitized(),
            net: self.net.sanitized(),
            retina: self.retina.sanitized(),
        }
    }
}

/// A whole scene.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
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
    /// The slice settings.
    pub slice: SliceSettings,
    /// The net settings.
    pub net: NetSettings,
    /// The retina view's settings.
    pub retina: retina::RetinaSettings,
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
            slice: SliceSettings::default(),
            net: NetSettings::default(),
            retina: retina::RetinaSettings::default(),
        }
    }
}

impl Scene {
    /// Parses a scene file's text: refuses newer versions, bad JSON and non-rotations, and
    /// brings every number into range.
    pub fn from_json(text: &str) -> Result<Self, SceneError> {
        let header = file_header(text, "scene file", SCENE_VERSION)?;
        if header.has_keyframes {
            return Err(SceneError::Kind(
                "this is an animation file (it has keyframes), not a scene file: open it with \
                 `hyperarc animate` or `hyperarc keyframes sample`"
                    .into(),
            ));
        }
        let scene: Self = serde_json::from_str(text)?;
        let _checked = scene.orientation.rot()?;
        scene.view().validate().map_err(SceneError::Kind)?;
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
            net: view.net,
            retina: view.retina,
            style: view.style.clone(),
            slice: view.slice,
        }
    }

    /// Its projection, camera and style.
    #[must_use]
    pub fn view(&self) -> ViewSettings {
        ViewSettings {
            projection: self.projection,
            camera: self.camera,
            style: self.style.clone(),
            slice: self.slice,
            net: self.net,
            retina: self.retina,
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
        self.slice = self.slice.sanitized();
        self.net = self.net.sanitized();
        self.retina = self.retina.sanitized();
        self
    }
}
