//! The wgpu renderer. Owns every wgpu object; knows nothing of egui widgets.
//!
//! [`SceneRenderer`] draws a scene into any render pass: the window's, through an egui
//! paint callback (`app::view`), or an [`Offscreen`] target (headless CLI, tests,
//! benchmarks). Per frame only the [`FrameUniform`] is written; a mesh's buffers
//! ([`GpuMesh`]) are uploaded once. [`UiPainter`] draws plain 2D UI meshes with one
//! texture sample a pixel: the window's panels on a software rasteriser (`app::panel_paint`).

mod baseline;
mod blit;
mod budget;
mod cell_runs;
mod error;
mod gold_records;
mod gpu;
mod gpu_mesh;
mod guard;
mod headless;
mod offscreen;
mod pick_ids;
mod pipeline;
mod pipeline_sets;
mod readback;
mod retina;
mod retina_bins;
mod retina_targets;
mod scene_pipelines;
mod scene_renderer;
mod shaders;
mod texture;
mod texture_binding;
mod ui_damage;
mod ui_layer;
mod ui_painter;
mod ui_pipeline;
mod uniform;
mod vertex;

pub use baseline::BaselineRenderer;
pub use blit::{Blit, BlitMask};
pub use budget::{MeshBudget, MeshPlan};
pub use error::RenderError;
pub use gpu::Gpu;
pub use gpu_mesh::GpuMesh;
pub use headless::{HeadlessRender, render_scene_rgba};
pub use offscreen::{
    MAX_IMAGE_PIXELS, OFFSCREEN_DEPTH, OFFSCREEN_FORMAT, Offscreen, sample_count_for, srgb_views,
};
pub use pick_ids::{ID_FORMAT, IdKind, IdReadback, PickIds};
pub use readback::read_texture_rgba8;
pub use retina::Retina;
pub use retina_targets::RetinaTargets;
pub use scene_renderer::{
    GHOST_SLOTS, Layers, SECOND_EYE_SLOT, SLICE_SLOT, SceneRenderer, UploadCounters, slot_offset,
};
pub use shaders::{
    BASELINE_WGSL, BLIT_WGSL, COMMON_WGSL, RETINA_BINS_WGSL, RETINA_WGSL, SCENE_WGSL, UI_WGSL,
};
pub use texture::texture_2d;
pub use ui_layer::UiLayerFrame;
pub use ui_painter::{UiDraw, UiPainter, UiSampling, UiTexels, UiUniform, UiVertex, UiWrap};
pub use uniform::{FRAME_UNIFORM_SIZE, FrameFlags, FrameUniform};
pub use vertex::{
    CellEdge, CellTriangle, ENTRY_RECORDS, EdgeVertex, FaceTriangle, PointVertex, View3Vertex,
};
