//! Errors of the renderer.

/// Why rendering could not start or finish.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// No GPU adapter, not even a software one.
    #[error(
        "no usable graphics adapter was found ({0}).\n\
         On a machine without a GPU install Mesa's software Vulkan driver \
         (Debian/Ubuntu: `apt-get install mesa-vulkan-drivers libvulkan1`), \
         or try OpenGL with `WGPU_BACKEND=gl`"
    )]
    NoAdapter(String),
    /// The adapter refused to give a device.
    #[error("the graphics adapter refused to create a device: {0}")]
    Device(#[from] wgpu::RequestDeviceError),
    /// A requested image size the adapter cannot hold.
    #[error(
        "an image of {width}×{height} is not possible here: each side must be 1 to {max} pixels"
    )]
    BadSize {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
        /// The adapter's largest 2D texture side.
        max: u32,
    },
    /// Reading the rendered image back from the GPU failed.
    #[error("reading the image back from the GPU failed: {0}")]
    Readback(String),
}
