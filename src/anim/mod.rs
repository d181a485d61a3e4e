//! Keyframe interpolation of orientations: pure maths, no UI and no IO.
//!
//! Hanson's recipe (ch. 29): align the keys' signs jointly once, then run the same
//! quaternion spline on the list of p and on the list of q, with the same parameter.

mod spline;

pub use spline::{
    Interpolation, align_keys, bezier_de_casteljau, catmull_rom_bezier_controls, pair_curve,
    squad_controls,
};
