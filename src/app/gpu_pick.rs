//! The window's GPU pick. A click in the projection asks the projection pane's paint
//! callback to draw the GPU's id pass (`render::pick_ids`) at the clicked pixel with the
//! frame's own uniform, right after the frame's picture, and to read it back without
//! waiting: the copy goes out with that frame, the buffer is mapped at the next frame and
//! read at the one after (lavapipe never stalls the window for it). The card comes at once
//! from the CPU twin (`scene::pick`). Where the picture is drawn cell by cell (solid, shrunk
//! or culled cells), the GPU reads the cell drawn there and has the last word: a click in
//! the gap between shrunk cells names what is seen through it. Otherwise it reads the
//! front-most face, checked against the twin's.

use std::sync::atomic::{AtomicU8, Ordering};
use std::sync::{Arc, Mutex, PoisonError};

use crate::render::{IdKind, IdReadback, PickIds, SceneRenderer};

/// Frames a mapping may take before the pick is given up (a lost device, say).
const MAX_MAPPING_FRAMES: u32 = 120;

/// The app's frames a pick may wait for the paint callback to carry it on: a frame that
/// draws no projection (another view came up, or a test harness that does not render)
/// carries nothing, and the window must not keep repainting for a pick no one carries.
const MAX_IDLE_FRAMES: u32 = 8;

/// Where one pick is.
#[derive(Debug, Default)]
enum Stage {
    /// Nothing asked.
    #[default]
    Idle,
    /// Asked at this pixel of a picture of this size (full scale), for faces or cells.
    Asked {
        at: glam::Vec2,
        size: [u32; 2],
        kind: IdKind,
    },
    /// The id pass and its copy were encoded into the frame.
    Copied(IdReadback, IdKind),
    /// The buffer is being mapped: 0 while pending, 1 mapped, 2 failed.
    Mapping(IdReadback, IdKind, Arc<AtomicU8>, u32),
    /// The GPU's answer at the pixel: the front-most face (`Triangles`) or the cell drawn
    /// there (`Cells`).
    Done(GpuAnswer),
}

/// What the GPU read at a click.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct GpuAnswer {
    /// Faces or cells.
    pub kind: IdKind,
    /// The front-most face, or the cell drawn; `None`: nothing there.
    pub index: Option<usize>,
}

/// One GPU pick at a time, shared by the app and the paint callback.
#[derive(Clone, Debug, Default)]
pub struct GpuPick {
    stage: Arc<Mutex<Stage>>,
    /// The app's frames since the callback last carried the pick on.
    idle_frames: Arc<std::sync::atomic::AtomicU32>,
}

impl GpuPick {
    fn stage(&self) -> std::sync::MutexGuard<'_, Stage> {
        self.stage.lock().unwrap_or_else(PoisonError::into_inner)
    }

    /// Asks for the front-most face (`Triangles`) or the cell drawn (`Cells`) at pixel
    /// `at` of the full-scale picture of `size`, dropping any pick still on its way.
    pub fn ask(&self, at: glam::Vec2, size: [u32; 2], kind: IdKind) {
        *self.stage() = Stage::Asked { at, size, kind };
        self.idle_frames.store(0, Ordering::Relaxed);
    }

    /// Counts one of the app's frames; true while the pick is on its way and still
    /// carried (the window should draw another frame), false once it is answered or
    /// given up.
    pub fn keep_waiting(&self) -> bool {
        if !self.pending() {
            return false;
        }
        if self.idle_frames.fetch_add(1, Ordering::Relaxed) >= MAX_IDLE_FRAMES {
            *self.stage() = Stage::Idle;
            return false;
        }
        true
    }

    /// Whether a pick is on its way (the window must keep drawing frames for it).
    #[must_use]
    pub fn pending(&self) -> bool {
        !matches!(*self.stage(), Stage::Idle | Stage::Done(_))
    }

    /// The GPU's answer, once, when it has come.
    pub fn take(&self) -> Option<GpuAnswer> {
        let mut stage = self.stage();
        if let Stage::Done(answer) = *stage {
            *stage = Stage::Idle;
            return Some(answer);
        }
        None
    }

    /// One step, from the projection pane's callback after it encoded its picture into
    /// `encoder` with `flags`, at `px` texture pixels.
    pub fn advance(
        &self,
        device: &wgpu::Device,
        encoder: &mut wgpu::CommandEncoder,
        ids: &PickIds,
        renderer: &SceneRenderer,
        (flags, px): (u32, [u32; 2]),
    ) {
        self.idle_frames.store(0, Ordering::Relaxed);
        let mut stage = self.stage();
        *stage = match std::mem::take(&mut *stage) {
            Stage::Asked { at, size, kind } => {
                // The preview may draw smaller: the same point of the picture.
                let scale = |i: usize| px[i] as f32 / size[i].max(1) as f32;
                let x = (at.x * scale(0)).floor().max(0.0) as u32;
                let y = (at.y * scale(1)).floor().max(0.0) as u32;
                match ids.encode(encoder, renderer, (flags, kind), px, [x, y, 1, 1]) {
                    Ok(readback) => Stage::Copied(readback, kind),
                    Err(e) => {
                        log::warn!("the GPU pick: {e}");
                        Stage::Idle
                    }
                }
            }
            // The copy was submitted with the last frame: the buffer may be mapped now.
            Stage::Copied(readback, kind) => {
                let state = Arc::new(AtomicU8::new(0));
                let set = Arc::clone(&state);
                readback
                    .buffer
                    .slice(..)
                    .map_async(wgpu::MapMode::Read, move |r| {
                        set.store(if r.is_ok() { 1 } else { 2 }, Ordering::Release);
                    });
                Stage::Mapping(readback, kind, state, 0)
            }
            Stage::Mapping(readback, kind, state, frames) => {
                // Never waits: only runs the callbacks of work already done.
                let _ = device.poll(wgpu::PollType::Poll);
                match state.load(Ordering::Acquire) {
                    1 => match readback.finish().ok().and_then(|v| v.first().copied()) {
                        Some(id) => Stage::Done(GpuAnswer {
                            kind,
                            index: match kind {
                                IdKind::Triangles => renderer.mesh().and_then(|m| m.face_of_id(id)),
                                IdKind::Cells => id.checked_sub(1).map(|c| c as usize),
                            },
                        }),
                        None => Stage::Idle,
                    },
                    0 if frames < MAX_MAPPING_FRAMES => {
                        Stage::Mapping(readback, kind, state, frames + 1)
                    }
                    _ => Stage::Idle,
                }
            }
            other => other,
        };
    }
}
