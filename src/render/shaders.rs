//! The WGSL sources. WGSL has no includes, so each source is `shaders/common.wgsl` (the
//! `Frame` uniform and the shared helpers) followed by its own part.

/// The common part: `Frame` (mirrors [`super::FrameUniform`]) and the shared helpers.
pub const COMMON_WGSL: &str = include_str!("../../shaders/common.wgsl");

/// The viewer's shader: edges, cells, vertices and faces.
pub const SCENE_WGSL: &str = concat!(
    include_str!("../../shaders/common.wgsl"),
    include_str!("../../shaders/scene.wgsl")
);

/// The benchmarks' baselines: 1-px lines, GPU- and CPU-transformed.
pub const BASELINE_WGSL: &str = concat!(
    include_str!("../../shaders/common.wgsl"),
    include_str!("../../shaders/baseline.wgsl")
);

/// The retina's compositing of its layers.
pub const RETINA_WGSL: &str = concat!(
    include_str!("../../shaders/common.wgsl"),
    include_str!("../../shaders/retina_composite.wgsl")
);

/// The retina's binning: the viewer's shader and the compute pass and vertex stage that
/// draw each layer from its own list of tetrahedra.
pub const RETINA_BINS_WGSL: &str = concat!(
    include_str!("../../shaders/common.wgsl"),
    include_str!("../../shaders/scene.wgsl"),
    include_str!("../../shaders/retina_bins.wgsl")
);

/// The window's blit of the 3D view's texture (standalone: no common part).
pub const BLIT_WGSL: &str = include_str!("../../shaders/blit.wgsl");

/// The window's panels on a software rasteriser (standalone: no common part).
pub const UI_WGSL: &str = include_str!("../../shaders/ui.wgsl");
