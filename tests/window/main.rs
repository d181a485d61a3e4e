//! The real window under a private Xvfb: tests that time what a user sees and types,
//! kept apart from the in-process tests so their clocks do not share the two cores with
//! them.

#[path = "../common/mod.rs"]
mod common;

mod window_autosave;
mod window_bench;
mod window_devices;
mod window_gl;
