//! Keyframe animation of orientations: pure maths and data, no UI and no IO.
//!
//! Hanson's recipe (ch. 29): align the keys' signs jointly once, then run the same
//! quaternion spline on the list of p and on the list of q, with the same parameter.

mod evaluate;
mod keyframe;
mod spline;

pub use evaluate::{AnimFrame, MAX_FRAMES, Player, ease};
pub use keyframe::{ANIMATION_VERSION, AnimError, Animation, Keyframe, KeyframeFields, MIN_GAP};
pub use spline::{
    Interpolation, PairCurve, align_keys, bezier_de_casteljau, bspline_cumulative_basis,
    catmull_rom_bezier_controls, pair_curve, squad_controls,
};
