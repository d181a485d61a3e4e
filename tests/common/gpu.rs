//! Getting a GPU in tests: fail when HYPERARC_REQUIRE_GPU=1 (CI), skip loudly otherwise.

use hyperarc::render::Gpu;

/// The headless GPU, or `None` after a loud skip line when none exists and
/// HYPERARC_REQUIRE_GPU is not 1.
pub fn gpu_or_skip(test: &str) -> Option<Gpu> {
    match Gpu::headless() {
        Ok(gpu) => {
            eprintln!("{test}: rendering on {}", gpu.describe());
            Some(gpu)
        }
        Err(e) if std::env::var("HYPERARC_REQUIRE_GPU").as_deref() == Ok("1") => {
            panic!("{test}: HYPERARC_REQUIRE_GPU=1 but {e}")
        }
        Err(e) => {
            eprintln!(
                "\n!!!!! SKIPPED {test}: no GPU adapter ({e}). Set HYPERARC_REQUIRE_GPU=1 to make this a failure. !!!!!\n"
            );
            None
        }
    }
}
