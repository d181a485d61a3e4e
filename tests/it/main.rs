//! The integration tests that run inside one process, one module an area (each module's
//! `//!` says what it proves), linked once: 40 test binaries that each linked wgpu, egui
//! and eframe made CI spend most of its time linking. Tests that need a process of their
//! own are the other targets: `tests/window/` (the real window under Xvfb) and
//! `tests/hostile/` (the binary under deadlines and memory limits).

#[path = "../common/mod.rs"]
mod common;

mod cell_marks;
mod cli_animate;
mod cli_mesh;
mod cli_net;
mod cli_render;
mod cli_rotation;
mod cli_slice;
mod clutter;
mod control;
mod curved;
mod devices;
mod equations;
mod gpu_smoke;
mod keyframes;
mod lighting;
mod model3;
mod net;
mod off_files;
mod oogl_files;
mod orbits;
mod pick;
mod pipeline_sets;
mod polychora;
mod preview;
mod preview_still;
mod properties;
mod render;
mod render_slice;
mod retina;
mod shader_branches;
mod shaders;
mod slice;
mod slice_keys;
mod splines;
mod star_polychora;
mod stereo;
mod styles;
mod tidy;
mod ui_app;
mod ui_controls;
mod ui_defaults;
mod ui_equation;
mod ui_files;
mod ui_gamepad;
mod ui_help;
mod ui_layer;
mod ui_net;
mod ui_oogl;
mod ui_open;
mod ui_paint;
mod ui_panel;
mod ui_timeline;
mod ui_tooltips;
mod vectors;
