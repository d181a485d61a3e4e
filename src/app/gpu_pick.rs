//! The window's GPU pick. A click in the projection asks the projection pane's paint
//! callback to draw the GPU's id pass (`render::pick_ids`) at the clicked pixel with the
//! frame's own uniform, right after the frame's picture, and to read it back without
//! waiting: the copy goes out with that frame, the buffer is mapped at the next frame and
//! read at the one after (lavapipe never stalls the window for it). The card comes at once
//! from the CPU twin (`scene::pick`). Where the picture is drawn cell by cell (solid, shrunk
//! or culled cells), the GPU reads the cell drawn there and has the last word: a click in
//! the gap between shrunk cells names what is seen through it, while the view has not
//! moved since the click. Otherwise it reads the front-most face, checked against the
//! twin's. Here: the pick's stages (shared with the callback) and the app's side, asking
//! at a click and following the answer.

use std::sync::atomic::{AtomicU8, Ordering};
use std::sync::{Arc, Mutex, PoisonError};

use super::view::ViewClick;
use crate::render::{IdKind, IdReadback, PickIds, SceneRenderer};
use crate::scene::pick::{self, Element};
use crate::state::Message;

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
                // Cells left out of the GPU's buffers (too big) are drawn as plain faces.
                let no_cells = renderer.mesh().is_none_or(|m| m.cell_triangle_count == 0);
                let kind = if no_cells { IdKind::Triangles } else { kind };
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

/// The CPU twin's answer at a click, kept until the GPU's comes.
#[derive(Clone, Copy, Debug)]
pub(super) struct TwinAnswer {
    /// What was asked of the GPU.
    kind: crate::render::IdKind,
    /// The twin's front-most face, or the cell it named.
    index: Option<usize>,
    /// A plain click (a Ctrl+click already turns what the twin named).
    plain: bool,
    /// The turn and camera the click saw: a view that moved since is not what the GPU's
    /// later frame drew, and its answer is then only recorded.
    seen: (crate::math::Rot4, crate::scene::Camera3),
}

/// What a click is on by the GPU's id pass and by the CPU twin: the front-most face, or
/// the cell drawn there where the picture is drawn cell by cell.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct GpuCheck {
    /// Faces or cells.
    pub kind: crate::render::IdKind,
    /// The GPU's (`None`: nothing drawn there).
    pub gpu: Option<usize>,
    /// The CPU twin's.
    pub twin: Option<usize>,
}

impl super::ViewerApp {
    /// Keeps frames coming while the GPU's pick is on its way (an idle window draws none),
    /// and checks its answer against the twin's when it comes: they agree but on a
    /// triangle's boundary, and the log says so when they do not.
    pub(super) fn follow_gpu_pick(&mut self, ctx: &egui::Context) {
        if self.window.gpu_pick.keep_waiting() {
            ctx.request_repaint();
        }
        let Some(answer) = self.window.gpu_pick.take() else {
            return;
        };
        let Some(asked) = self.pointing.twin.take() else {
            return;
        };
        let (kind, gpu, twin) = (answer.kind, answer.index, asked.index);
        if kind != asked.kind {
            // The GPU drew faces: the cells were left out of its buffers.
            return;
        }
        self.pointing.gpu_check = Some(GpuCheck { kind, gpu, twin });
        let still = asked.seen == (self.state.orientation(), self.state.view.camera);
        if gpu == twin || !still {
            return;
        }
        if kind == crate::render::IdKind::Triangles {
            log::info!("the GPU's pick names face {gpu:?} in front, the CPU twin {twin:?}");
            return;
        }
        // Drawn cell by cell, the picture has the last word: the twin takes the cells
        // unshrunk, so in the gap between two it names one the picture does not show there.
        if !asked.plain {
            return;
        }
        match gpu {
            Some(c) => {
                let facts = self.open.facts_of(Element::Cell(c));
                self.messages.say(Message::info(format!(
                    "{facts}. Ctrl+click brings it to the 4D eye."
                )));
                self.pointing.picked = Some((Element::Cell(c), facts));
            }
            None => {
                self.pointing.picked = None;
                self.messages.say(Message::info("Nothing is drawn there."));
            }
        }
    }

    /// Asks the GPU what the click's pixel shows, unless the twin named a vertex or an
    /// edge: the cell drawn there where the picture is drawn cell by cell, else the
    /// front-most face.
    pub(super) fn ask_gpu(&mut self, click: ViewClick, picked: Option<Element>) {
        if matches!(picked, Some(Element::Vertex(_) | Element::Edge(_))) {
            return;
        }
        let style = &self.state.view.style;
        let layers = crate::render::Layers::from_style(style);
        let mesh = self.open.shown();
        // As the picture: cell by cell where the style draws so (the plain faces leave out
        // the hidden cells' own).
        let by_cell = (layers.solid || layers.cells) && layers.faces && !mesh.cells().is_empty();
        let (kind, twin) = if by_cell {
            let cell = match picked {
                Some(Element::Cell(c)) => Some(c),
                _ => None,
            };
            (crate::render::IdKind::Cells, cell)
        } else {
            let rot = self.state.orientation();
            let face =
                pick::front_face_at(mesh, &rot, &self.state.view, click.size_px, click.at_px);
            (crate::render::IdKind::Triangles, face)
        };
        self.window.gpu_pick.ask(click.at_px, click.size_px, kind);
        self.pointing.twin = Some(TwinAnswer {
            kind,
            index: twin,
            plain: !click.command,
            seen: (self.state.orientation(), self.state.view.camera),
        });
    }
}
