//! Allocating on the GPU without panicking: wgpu reports out-of-memory and validation
//! errors to a handler that panics by default; inside an error scope they come back as
//! values, and here as [`RenderError`]s naming what was being made.

use super::RenderError;

/// Runs `make` (which allocates on `device`) and returns its result, or the out-of-memory
/// or validation error it caused, named by `what`.
pub fn guarded<T>(
    device: &wgpu::Device,
    what: &str,
    make: impl FnOnce() -> T,
) -> Result<T, RenderError> {
    let memory = device.push_error_scope(wgpu::ErrorFilter::OutOfMemory);
    let validation = device.push_error_scope(wgpu::ErrorFilter::Validation);
    let value = make();
    let invalid = pollster::block_on(validation.pop());
    let oom = pollster::block_on(memory.pop());
    match oom.or(invalid) {
        None => Ok(value),
        Some(e) => Err(RenderError::Gpu {
            what: what.to_owned(),
            message: e.to_string(),
        }),
    }
}
