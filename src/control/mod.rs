//! Orientation control, free of any UI toolkit: the 4D Arcball, Hanson's rolling ball,
//! snapping to axis-aligned orientations, the 3D camera's orbit and zoom, and undo history. The UI feeds pointer positions
//! in (pixels, y down) and gets rotations back.
//!
//! Pure: no egui, no wgpu, no IO.

mod arcball;
mod camera;
mod device;
mod gamepad;
mod history;
mod rolling_ball;
mod snap;

pub use arcball::{ArcballDrag, ArcballMode, Ball, ball_point};
pub use camera::{POINTS_PER_NOTCH, ZOOM_SECONDS, ZOOM_STEP, ZoomGlide, orbit, zoomed};
pub use device::{Axes6, DeviceMode, DeviceSettings, device_step, moving, plane_rates};
pub use gamepad::{
    AxisTarget, ButtonBinding, PAD_AXES, PAD_BUTTONS, PadAction, PadAxis, PadButton, PadEvent,
    PadMapping, PadSource, PadState, Pads,
};
pub use history::History;
pub use rolling_ball::{Momentum, RollingMode, rolling_step};
pub use snap::nearest_axis_aligned;
