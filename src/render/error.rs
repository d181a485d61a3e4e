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
    Device(wgpu::RequestDeviceError),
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
    /// A mesh layer larger than the device's largest buffer.
    #[error(
        "the mesh is too large for this GPU: its {layer} need {} MiB, and one buffer holds at most {} MiB",
        bytes >> 20,
        limit >> 20
    )]
    MeshTooLarge {
        /// Which layer.
        layer: &'static str,
        /// Its bytes.
        bytes: u64,
        /// The device's largest buffer.
        limit: u64,
    },
    /// The GPU ran out of memory or refused an allocation.
    #[error("the GPU could not make the {what}: {message}")]
    Gpu {
        /// What was being made.
        what: String,
        /// wgpu's message.
        message: String,
    },
    /// A requested image with more pixels than one render may have.
    #[error(
        "an image of {width}×{height} has {} million pixels; one render has at most {} million \
         (8192×8192)",
        u64::from(*width) * u64::from(*height) / 1_000_000,
        max / 1_000_000
    )]
    TooManyPixels {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
        /// The most pixels.
        max: u64,
    },
    /// Reading the rendered image back from the GPU failed.
    #[error("reading the image back from the GPU failed: {0}")]
    Readback(String),
}

// Not `#[from]`: that would also make it the cause, and a chain printer would say it twice.
impl From<wgpu::RequestDeviceError> for RenderError {
    fn from(e: wgpu::RequestDeviceError) -> Self {
        Self::Device(e)
    }
}
