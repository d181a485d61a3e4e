//! The per-frame uniform: the only data the CPU sends each frame.
//!
//! Mirrors `struct Frame` in `shaders/scene.wgsl`; `tests/shaders.rs` checks the size and
//! every member offset against naga's layout of the shader.

use bytemuck::{Pod, Zeroable};

use crate::math::Rot4;
use crate::scene::{EYE_MARGIN, Scene};

/// The frame uniform, 352 bytes, every member a vec4 (or four), so there is no implicit
/// padding to get wrong.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct FrameUniform {
    /// Left quaternion p (x, y, z, w).
    pub p: [f32; 4],
    /// Right quaternion q (x, y, z, w).
    pub q: [f32; 4],
    /// clip from view3, column-major.
    pub clip_from_view3: [[f32; 4]; 4],
    /// k, eye margin, mesh scale, depth-cue strength.
    pub proj4: [f32; 4],
    /// Target width and height in physical pixels, pixels per point, unused.
    pub viewport: [f32; 4],
    /// Edge width and vertex size (points), face opacity, colour-by-w flag.
    pub style: [f32; 4],
    /// Flat edge colour, alpha.
    pub edge_color: [f32; 4],
    /// Flat face colour, alpha.
    pub face_color: [f32; 4],
    /// Flat vertex colour, alpha.
    pub point_color: [f32; 4],
    /// The 4D-depth palette, 8 stops.
    pub palette: [[f32; 4]; 8],
    /// Cell shrink, back-cell culling flag, colour-by-type flag, unused.
    pub cells: [f32; 4],
    /// Bit t hides cell type t; unused ×3.
    pub cell_mask: [u32; 4],
}

/// The size of [`FrameUniform`] in bytes.
pub const FRAME_UNIFORM_SIZE: usize = std::mem::size_of::<FrameUniform>();

const _: () = assert!(FRAME_UNIFORM_SIZE == 352);

impl FrameUniform {
    /// The uniform for `scene` seen with orientation `rot`, on a target of
    /// `size_px` physical pixels at `pixels_per_point`, for a mesh whose circumradius is
    /// `circumradius`.
    #[must_use]
    pub fn new(
        scene: &Scene,
        rot: &Rot4,
        size_px: [u32; 2],
        pixels_per_point: f32,
        circumradius: f32,
    ) -> Self {
        let (p, q) = rot.to_f32();
        let style = &scene.style;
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
        Self {
            p: p.to_array(),
            q: q.to_array(),
            clip_from_view3: scene.camera.clip_from_view3(w / h).to_cols_array_2d(),
            proj4: [scene.projection.k(), EYE_MARGIN, scale, style.depth_cue],
            viewport: [w, h, ppp, 0.0],
            style: [
                style.edge_width,
                style.vertex_size,
                style.face_opacity,
                if style.color_by_w { 1.0 } else { 0.0 },
            ],
            edge_color: rgba(style.edge_color),
            face_color: rgba(style.face_color),
            point_color: rgba(style.vertex_color),
            palette: std::array::from_fn(|i| rgba(stops[i])),
            cells: [
                style.cells.shrink,
                f32::from(u8::from(style.cells.cull_back)),
                f32::from(u8::from(style.cells.color_by_type)),
                0.0,
            ],
            cell_mask: [style.cells.hidden_types, 0, 0, 0],
        }
    }

    /// This frame as a ghost: thin, flat, translucent edges, so a neighbouring keyframe
    /// shows where the object was or will be without hiding it.
    #[must_use]
    pub fn ghost(mut self) -> Self {
        self.style[0] = self.style[0].min(1.5);
        self.style[3] = 0.0;
        self.edge_color = [0.7, 0.78, 0.95, 0.4];
        self
    }
}
