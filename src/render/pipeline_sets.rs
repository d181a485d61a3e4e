//! The scene's pipelines, one set for each value of the frame's flags a renderer draws.
//!
//! The flags are the shaders' `FLAGS` pipeline constant, so each pipeline's branches are
//! settled when it is compiled. llvmpipe runs both sides of every branch. Mesa 22's lavapipe
//! cuts the branches a uniform steers by inlining the uniform, but it compiles the shader
//! anew each time the pipeline is bound. While the 120-cell's curved style was dragged, more
//! than half of all CPU time went to that compiling.

use std::sync::{Arc, Mutex, PoisonError};

use super::pipeline::LazyContext;
use super::scene_pipelines::Pipelines;

/// Sets kept at most: a style's flags, its ghosts' and its slice's, and a few toggled back
/// and forth. The least recently used goes first.
const MOST_SETS: usize = 8;

/// Builds and keeps the pipeline sets of one renderer: one target format, sample count and
/// depth format.
#[derive(Debug)]
pub struct PipelineSets {
    /// What every set shares; each set takes it with its own flags.
    template: LazyContext,
    /// The sets built, the most recently used last.
    sets: Mutex<Vec<Arc<Pipelines>>>,
}

impl PipelineSets {
    /// Holds what building a set needs; builds none yet.
    #[must_use]
    pub fn new(template: LazyContext) -> Self {
        Self {
            template,
            sets: Mutex::new(Vec::new()),
        }
    }

    /// The sample count every set is built for.
    #[must_use]
    pub fn sample_count(&self) -> u32 {
        self.template.sample_count()
    }

    /// The set for frames with these `flags`, made now if it is not kept (its pipelines are
    /// built as they are first drawn with: tens of milliseconds each on a software
    /// rasteriser).
    #[must_use]
    pub fn for_flags(&self, flags: u32) -> Arc<Pipelines> {
        // A panic elsewhere cannot leave the list half-changed: every change is one push or
        // one remove.
        let mut sets = self.sets.lock().unwrap_or_else(PoisonError::into_inner);
        if let Some(i) = sets.iter().position(|set| set.flags == flags) {
            let set = sets.remove(i);
            sets.push(Arc::clone(&set));
            return set;
        }
        let set = Arc::new(Pipelines::build(&self.template.with_flags(flags)));
        if sets.len() >= MOST_SETS {
            sets.remove(0);
        }
        sets.push(Arc::clone(&set));
        set
    }

    /// Builds every pipeline of the set for `flags` now, so the frames that first draw
    /// with it wait for none (run on a worker: tens of milliseconds a pipeline on a
    /// software rasteriser).
    pub fn warm(&self, flags: u32) {
        self.for_flags(flags).build_all();
    }

    /// How many pipelines of the sets kept have been built.
    #[must_use]
    pub fn built(&self) -> usize {
        let sets = self.sets.lock().unwrap_or_else(PoisonError::into_inner);
        sets.iter().map(|set| set.built()).sum()
    }

    /// The flags of the sets kept, least recently used first.
    #[must_use]
    pub fn kept(&self) -> Vec<u32> {
        let sets = self.sets.lock().unwrap_or_else(PoisonError::into_inner);
        sets.iter().map(|set| set.flags).collect()
    }
}
