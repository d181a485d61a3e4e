//! The per-frame uniform: the only data the CPU sends each frame.
//!
//! Mirrors `struct Frame` in `shaders/scene.wgsl`; `tests/shaders.rs` checks the size and
//! every member offset against naga's layout of the shader.

use bytemuck::{Pod, Zeroable};

use crate::math::Rot4;
use crate::scene::{EYE_MARGIN, SliceColor, ViewSettings};

/// The frame uniform: named fields, every one a scalar, vector or matrix of `f32` or `u32`,
/// laid out as WGSL lays out the uniform struct (vec4 members first, then the scalars, then
/// explicit padding to 16 bytes).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct FrameUniform {
    /// Left quaternion p (x, y, z, w).
    pub p: [f32; 4],
    /// Right quaternion q (x, y, z, w).
    pub q: [f32; 4],
    /// clip from view3, column-major.
    pub clip_from_view3: [[f32; 4]; 4],
    /// The 4D-depth palette, 8 stops from w = −1 to w = +1 (RGBA).
    pub palette: [[f32; 4]; 8],
    /// Flat edge colour, alpha.
    pub edge_color: [f32; 4],
    /// Flat face colour, alpha.
    pub face_color: [f32; 4],
    /// Flat vertex colour, alpha.
    pub point_color: [f32; 4],
    /// The 3D camera's position in view3 (xyz); w: 1 perspective, 0 orthographic (xyz
    /// then only points toward the camera).
    pub eye3: [f32; 4],
    /// The unit direction toward the light in the 4D view frame, (x, y, z, w).
    pub light4: [f32; 4],
    /// Target width and height in physical pixels.
    pub viewport_px: [f32; 2],
    /// Physical pixels per logical point.
    pub pixels_per_point: f32,
    /// k in x·1/(1 − k w): 0 orthographic, 1/d perspective, 1 stereographic.
    pub k: f32,
    /// The margin kept from the 4D eye (1 − k w ≥ margin).
    pub eye_margin: f32,
    /// Scale of the mesh to unit circumradius.
    pub mesh_scale: f32,
    /// Depth-cue strength, 0..1.
    pub depth_cue: f32,
    /// Edge width, points.
    pub edge_width: f32,
    /// Vertex diameter, points.
    pub vertex_size: f32,
    /// Face opacity, 0..1.
    pub face_opacity: f32,
    /// Cell shrink toward the centroid (1 = none).
    pub cell_shrink: f32,
    /// [`FrameFlags`] bits.
    pub flags: u32,
    /// Bit t hides cell type t.
    pub hidden_types: u32,
    /// The slice's hyperplane w = slice_offset (unit circumradius).
    pub slice_offset: f32,
    /// The specular highlight's strength, 0..1.
    pub specular: f32,
    /// Back-cell culling keeps cells whose normal makes more than this cosine with the
    /// direction to the 4D eye.
    pub cull_threshold: f32,
    /// The 4D-depth window's least w.
    pub w_min: f32,
    /// The 4D-depth window's greatest w.
    pub w_max: f32,
    /// How far edges bend from chords toward great-circle arcs, 0..1
    /// ([`crate::scene::curve::curvature`]); 0 unless the mesh lies on a sphere.
    pub curvature: f32,
    /// Segments an edge may have at most (1: straight).
    pub edge_segments: u32,
    /// A face triangle is an n × n grid of small ones, n at most this (1: flat).
    pub face_grid: u32,
    /// The retina's first layer plane: a·r = retina_start + ½ retina_step in view3.
    pub retina_start: f32,
    /// The retina's layer spacing, in view3 units.
    pub retina_step: f32,
    /// The retina's layer count.
    pub retina_layers: u32,
    /// The retina's slicing axis a in view3 (xyz, unit), and each layer's opacity (w).
    pub retina_axis: [f32; 4],
    /// 0: the retina's cells filled; 1: only their boundaries.
    pub retina_mode: u32,
    /// Padding to 16 bytes, as WGSL rounds the struct.
    pub pad0: u32,
    /// Padding.
    pub pad1: u32,
    /// Padding.
    pub pad2: u32,
}

/// Bits of [`FrameUniform::flags`], mirrored by the `FLAG_*` constants in the WGSL.
#[derive(Clone, Copy, Debug)]
pub struct FrameFlags;

impl FrameFlags {
    /// Colour by 4D depth through the palette (else the flat or file colours).
    pub const COLOR_BY_W: u32 = 1;
    /// Hide cells facing away from the 4D eye.
    pub const CULL_BACK: u32 = 2;
    /// Colour cells by type.
    pub const COLOR_BY_TYPE: u32 = 4;
    /// Colour slice faces by the cell's 4D normal.
    pub const SLICE_BY_NORMAL: u32 = 8;
    /// Light cell faces by the cells' 4D normals.
    pub const LIGHT_4D: u32 = 16;
    /// Light projected triangles by their 3D normals.
    pub const LIGHT_3D: u32 = 32;
    /// Colour cells by their 4D normal.
    pub const COLOR_BY_NORMAL: u32 = 64;
    /// Colour by Hopf fibre.
    pub const COLOR_BY_HOPF: u32 = 128;
}

/// How far the GPU's slice moves toward the centre from the asked offset.
pub const SLICE_NUDGE: f32 = 1e-5;

/// The size of [`FrameUniform`] in bytes.
pub const FRAME_UNIFORM_SIZE: usize = std::mem::size_of::<FrameUniform>();

const _: () = assert!(FRAME_UNIFORM_SIZE == 432);

impl FrameUniform {
    /// The uniform for `view` with the mesh turned to `rot`, on a target of
    /// `size_px` physical pixels at `pixels_per_point`, for a mesh whose circumradius is
    /// `circumradius`.
    #[must_use]
    pub fn new(
        view: &ViewSettings,
        rot: &Rot4,
        size_px: [u32; 2],
        pixels_per_point: f32,
        circumradius: f32,
    ) -> Self {
        let (p, q) = rot.to_f32();
        let style = &view.style;
        let [w, h] = size_px.map(|s| s.max(1) as f32);
        let ppp = if pixels_per_point.is_finite() && pixels_per_point > 0.0 {
            pixels_per_point
        } else {
            1.0
        };
        let scale = if circumradius > 0.0 && circumradius.is_finite() {
            1.0 / circumradius
        } else {
            1.0
        };
        let rgba = |c: [f32; 3]| [c[0], c[1], c[2], 1.0];
        let stops = style.palette.stops();
        let flag = |on: bool, bit: u32| if on { bit } else { 0 };
        Self {
            p: p.to_array(),
            q: q.to_array(),
            clip_from_view3: view.camera.clip_from_view3(w / h).to_cols_array_2d(),
            palette: std::array::from_fn(|i| rgba(stops[i])),
            edge_color: rgba(style.edge_color),
            face_color: rgba(style.face_color),
            point_color: rgba(style.vertex_color),
            eye3: {
                let e = view.camera.eye();
                [
                    e.x,
                    e.y,
                    e.z,
                    if view.camera.orthographic { 0.0 } else { 1.0 },
                ]
            },
            light4: style
                .lighting
                .direction()
                .unwrap_or(glam::Vec4::W)
                .to_array(),
            viewport_px: [w, h],
            pixels_per_point: ppp,
            k: view.projection.k(),
            eye_margin: EYE_MARGIN,
            mesh_scale: scale,
            depth_cue: style.depth_cue,
            edge_width: style.edge_width,
            vertex_size: style.vertex_size,
            face_opacity: style.face_opacity,
            cell_shrink: style.cells.shrink,
            flags: flag(style.color_by_w, FrameFlags::COLOR_BY_W)
                | flag(style.cells.cull_back, FrameFlags::CULL_BACK)
                | flag(style.cells.color_by_type, FrameFlags::COLOR_BY_TYPE)
                | flag(
                    view.slice.color == SliceColor::Normal,
                    FrameFlags::SLICE_BY_NORMAL,
                )
                | flag(style.lighting.mode.four_d(), FrameFlags::LIGHT_4D)
                | flag(style.lighting.mode.three_d(), FrameFlags::LIGHT_3D)
                | flag(style.cells.color_by_normal, FrameFlags::COLOR_BY_NORMAL)
                | flag(style.color_by_hopf, FrameFlags::COLOR_BY_HOPF),
            hidden_types: style.cells.hidden_types,
            // A hair toward the centre: a hyperplane exactly through a boundary cell (the
            // tesseract at h = ±½) then cuts just inside it, as the CPU section includes it.
            slice_offset: view.slice.offset - SLICE_NUDGE * view.slice.offset.signum(),
            specular: style.lighting.specular,
            cull_threshold: style.cells.cull_threshold,
            w_min: style.w_range[0],
            w_max: style.w_range[1],
            curvature: if style.curved {
                crate::scene::curve::curvature(&view.projection)
            } else {
                0.0
            },
            // Straight until the renderer, which knows the mesh, subdivides.
            edge_segments: 1,
            face_grid: 1,
            // No retina until `render::retina` sets its layers.
            retina_start: 0.0,
            retina_step: 0.0,
            retina_layers: 0,
            retina_axis: [0.0, 0.0, 1.0, 1.0],
            retina_mode: 0,
            pad0: 0,
            pad1: 0,
            pad2: 0,
        }
    }

    /// This frame cutting the retina into `layering`'s layers; `boundaries` keeps only
    /// where one seen cell meets another.
    #[must_use]
    pub fn with_retina(
        mut self,
        layering: &crate::scene::retina::Layering,
        boundaries: bool,
    ) -> Self {
        self.retina_start = layering.start;
        self.retina_step = layering.step;
        self.retina_layers = layering.count;
        let a = layering.axis;
        self.retina_axis = [a.x, a.y, a.z, layering.opacity()];
        self.retina_mode = u32::from(boundaries);
        self
    }

    /// This frame as a ghost: thin, flat, translucent edges, so a neighbouring keyframe
    /// shows where the object was or will be without hiding it.
    #[must_use]
    pub fn ghost(mut self) -> Self {
        self.edge_width = self.edge_width.min(1.5);
        self.flags &= !FrameFlags::COLOR_BY_W;
        self.edge_color = [0.7, 0.78, 0.95, 0.4];
        self
    }
}
