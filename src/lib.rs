//! Hyperarc: an interactive 4D viewer built on double-quaternion rotations.
//!
//! See the README's code map for how the modules fit together.

pub mod cli;
pub mod math;
pub mod mesh;
pub mod render;
pub mod scene;
pub mod files;
pub mod app;
pub mod ui;
