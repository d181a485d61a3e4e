//! Hyperarc: an interactive 4D viewer built on double-quaternion rotations.
//!
//! See the README's code map for how the modules fit together.

pub mod anim;
pub mod app;
pub mod cli;
pub mod control;
pub mod files;
pub mod math;
pub mod mesh;
pub mod render;
pub mod scene;
pub mod state;
pub mod ui;
