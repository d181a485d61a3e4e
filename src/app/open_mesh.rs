//! The open mesh: loading it by name or path, the file's view (parts, frames, reading),
//! and the shown mesh derived from it (hidden parts removed, at the FRAMES position), each
//! derived mesh keyed so the renderer uploads it once.

use std::collections::HashMap;
use std::sync::Arc;

use crate::mesh::{self, Mesh4, Reading};
use crate::state::{MeshFileView, ViewerState};

mod net;
use net::NetCache;

/// Sub-steps per FRAMES keyframe: the morph is drawn from this many meshes per keyframe
/// interval, each uploaded once and then reused from the renderer's cache.
const FRAME_STEPS: f32 = 8.0;

/// Steps of the net's fold from 0 to 1: the fold is drawn from this many meshes, each
/// made and uploaded when first shown (a still net uploads nothing).
const FOLD_STEPS: f64 = 240.0;

/// Which derived mesh is shown: the visible parts and the morph's sub-step, or the net's
/// root, tree and fold step.
#[derive(Clone, Debug, Default, PartialEq, Eq, Hash)]
struct DerivedKey {
    visible: Vec<bool>,
    step: i64,
    /// The net's build (see [`NetCache::build`]), root, tree and fold step.
    net: Option<(u64, Option<u32>, u64, i64)>,
    marks: crate::scene::CellMarks,
    orbit_colors: bool,
}

/// The open mesh and what is derived from it.
#[derive(Debug)]
pub struct OpenMesh {
    /// The mesh drawn: the source with hidden parts removed, at the shown frame.
    shown: Arc<Mesh4>,
    /// The mesh as loaded.
    source: Arc<Mesh4>,
    /// Where the source came from.
    source_of: crate::scene::MeshSource,
    /// The file's parts, frames, notes and reading (public for tests).
    pub file_view: MeshFileView,
    /// The reading of a leading `4` the user chose, if any.
    pub forced_reading: Option<Reading>,
    /// Renderer keys of the derived meshes, so going back to one uploads nothing.
    derived_keys: HashMap<DerivedKey, u64>,
    shown_key: DerivedKey,
    next_key: u64,
    /// The renderer's key of the shown mesh.
    key: u64,
    /// The window's GPU's largest buffer, to refuse a mesh it cannot hold before opening it.
    pub gpu_buffer_limit: Option<u64>,
    /// Whether the shown mesh (by key) lies on a sphere: worked out once per mesh.
    on_sphere: Option<(u64, bool)>,
    /// A big object being built on a worker: its source, the result to come, and when it
    /// was asked for. The open mesh stays until it arrives.
    pending: Option<Pending>,
    /// The net, when one was asked for.
    net: Option<NetCache>,
    /// Meshes opened so far: the net names the one it was made from by this count.
    opened: u64,
    /// Nets made so far: a new net, even of equal settings, is a new derived mesh.
    net_builds: u64,
    /// The net settings followed.
    net_view: crate::scene::NetSettings,
    /// The cells the user hid or highlighted.
    marks: crate::scene::CellMarks,
    /// Colour the shown mesh by orbit, and what that did.
    orbit_colors: bool,
    orbit_summary: Option<crate::mesh::OrbitSummary>,
    /// The last line said of it.
    orbit_said: Option<crate::mesh::OrbitSummary>,
}

/// A build running on a worker thread.
#[derive(Debug)]
struct Pending {
    source: crate::scene::MeshSource,
    result: std::sync::mpsc::Receiver<anyhow::Result<crate::files::LoadedMesh>>,
    started: std::time::Instant,
    /// How far the worker is, in thousandths, and the percentage last said.
    progress: Arc<std::sync::atomic::AtomicU32>,
    said: u32,
}

impl Default for OpenMesh {
    fn default() -> Self {
        let tesseract = Arc::new(mesh::tesseract());
        Self {
            shown: Arc::clone(&tesseract),
            source: tesseract,
            source_of: crate::scene::MeshSource::default(),
            file_view: MeshFileView::default(),
            forced_reading: None,
            derived_keys: HashMap::new(),
            shown_key: DerivedKey::default(),
            next_key: 2,
            key: 1,
            gpu_buffer_limit: None,
            on_sphere: None,
            pending: None,
            net: None,
            opened: 0,
            net_builds: 0,
            net_view: crate::scene::NetSettings::default(),
            marks: crate::scene::CellMarks::default(),
            orbit_colors: false,
            orbit_summary: None,
            orbit_said: None,
        }
    }
}

impl OpenMesh {
    /// The mesh drawn.
    #[must_use]
    pub fn shown(&self) -> &Arc<Mesh4> {
        &self.shown
    }

    /// The renderer's key of the mesh drawn.
    #[must_use]
    pub fn key(&self) -> u64 {
        self.key
    }

    /// Whether the shown mesh's vertices lie on a sphere (its edges curve in
    /// stereographic), worked out once per mesh rather than every frame.
    pub fn shown_on_sphere(&mut self) -> bool {
        match self.on_sphere {
            Some((key, on)) if key == self.key => on,
            _ => {
                let on = self
                    .shown
                    .on_sphere(crate::scene::curve::ON_SPHERE_TOLERANCE);
                self.on_sphere = Some((self.key, on));
                on
            }
        }
    }

    /// Which mesh is open (not which is derived from it): changes when another loads.
    #[must_use]
    pub fn source_id(&self) -> usize {
        Arc::as_ptr(&self.source) as usize
    }

    /// The open mesh's cells (before any net), for the Net section.
    #[must_use]
    pub fn source_cells(&self) -> usize {
        self.source.cells().len()
    }

    /// Where the open mesh came from.
    #[must_use]
    pub fn source(&self) -> &crate::scene::MeshSource {
        &self.source_of
    }

    /// Reads the same source again on the next [`Self::load`] (after a reading change).
    pub fn reload(&mut self) {
        self.source_of = crate::scene::MeshSource::Builtin(String::new());
    }

    /// Loads `state.mesh` if it is not what is open. `restyle` lets a surface from a file
    /// switch the style to faces (off while the saved state is restored: the style is the
    /// user's then). Returns what the status bar should say. A failed load keeps the open
    /// mesh and puts its name back into the state.
    pub fn load(
        &mut self,
        state: &mut ViewerState,
        restyle: bool,
    ) -> Option<crate::state::Message> {
        if self.source_of == state.mesh {
            self.pending = None;
            return None;
        }
        if let Some(p) = &mut self.pending
            && p.source == state.mesh
        {
            let result = match p.result.try_recv() {
                Ok(result) => result,
                Err(std::sync::mpsc::TryRecvError::Empty) => {
                    // Said again only when the percentage moves, in the same log line.
                    let percent = p.progress.load(std::sync::atomic::Ordering::Relaxed) / 10;
                    if percent == p.said {
                        return None;
                    }
                    p.said = percent;
                    return Some(crate::state::Message::progress(format!(
                        "Building {}… {percent} %",
                        crate::mesh::shown_name(p.source.builtin_text().unwrap_or_default())
                    )));
                }
                Err(std::sync::mpsc::TryRecvError::Disconnected) => {
                    Err(anyhow::anyhow!("the worker building it stopped"))
                }
            };
            let started = p.started;
            self.pending = None;
            return Some(self.take_loaded(state, restyle, result, started));
        }
        let started = std::time::Instant::now();
        // A big typed object is built on a worker, so the window does not stall; the
        // open mesh stays drawn until it is there.
        if let Some(text) = state.mesh.builtin_text()
            && crate::mesh::equation::is_large(text)
        {
            let (tx, rx) = std::sync::mpsc::channel();
            let source = state.mesh.clone();
            let progress = Arc::new(std::sync::atomic::AtomicU32::new(0));
            let (worker, reached) = (text.to_owned(), Arc::clone(&progress));
            let spawned = std::thread::Builder::new()
                .name("mesh builder".into())
                .spawn(move || {
                    // An equation needs no file: built here, saying how far it is.
                    let tell = |f: f32| {
                        let thousandths = (f.clamp(0.0, 1.0) * 1000.0) as u32;
                        // Slabs finish on several threads, not in order: never backward.
                        reached.fetch_max(thousandths, std::sync::atomic::Ordering::Relaxed);
                    };
                    let built = crate::mesh::equation::build_with_progress(&worker, &tell)
                        .map(|mesh| crate::files::LoadedMesh {
                            mesh,
                            notes: Vec::new(),
                            reading: None,
                            ambiguous: false,
                        })
                        .map_err(anyhow::Error::from);
                    let _ = tx.send(built);
                });
            if spawned.is_ok() {
                self.pending = Some(Pending {
                    source,
                    result: rx,
                    started,
                    progress,
                    said: 0,
                });
                return Some(crate::state::Message::info(format!(
                    "Building {}…",
                    crate::mesh::shown_name(text)
                )));
            }
        }
        let result = crate::files::load_source(&state.mesh, self.forced_reading);
        Some(self.take_loaded(state, restyle, result, started))
    }

    /// True while a big object is being built on a worker (the app keeps polling).
    #[must_use]
    pub fn building(&self) -> bool {
        self.pending.is_some()
    }

    /// Takes the result of loading `state.mesh`, begun at `started`: the new mesh, or the
    /// open one kept and the state's source put back. Returns what the status bar says.
    fn take_loaded(
        &mut self,
        state: &mut ViewerState,
        restyle: bool,
        result: anyhow::Result<crate::files::LoadedMesh>,
        started: std::time::Instant,
    ) -> crate::state::Message {
        let status: Option<crate::state::Message>;
        // A note about the look or the GPU's limits, said after what was opened.
        let mut note: Option<String> = None;
        let mut cells_dropped = false;
        match result {
            Ok(loaded) => {
                let m = loaded.mesh;
                let took = started.elapsed().as_secs_f64() * 1000.0;
                let budget = crate::render::MeshBudget::of(&m);
                let plan = self.gpu_buffer_limit.map(|max| (max, budget.plan(max)));
                if let Some((_, Err(e))) = &plan {
                    state.mesh.clone_from(&self.source_of);
                    return crate::state::Message::error(format!("Not opened: {e}"));
                }
                if let Some((max, Ok(p))) = &plan
                    && !p.cells
                    && !m.cells().is_empty()
                {
                    note = Some(budget.cells_note(*max));
                    cells_dropped = true;
                }
                let is_file = state.mesh.path().is_some();
                // Surfaces from files (Meshview's, Geomview's) read best as translucent
                // faces and thin grid lines: the surface preset, which keeps the user's
                // style aside until a polytope comes back. Big meshes scale the defaults.
                let surface = is_file && m.faces().len() >= 100 && m.cells().is_empty();
                if restyle {
                    state.adapt_to_mesh(
                        crate::scene::MeshSize::of(&self.source),
                        crate::scene::MeshSize::of(&m),
                        surface,
                    );
                    if surface {
                        note = Some(
                            "Surface look (the Style preset): your own style is kept for the next \
                             polytope."
                                .into(),
                        );
                    }
                }
                self.file_view = MeshFileView {
                    parts: m
                        .parts()
                        .iter()
                        .map(|p| (p.name.clone(), p.color))
                        .collect(),
                    visible: vec![true; m.parts().len()],
                    notes: loaded.notes,
                    reading: loaded.reading,
                    ambiguous: loaded.ambiguous,
                    frames: m.frames().len(),
                    ..MeshFileView::default()
                };
                self.source = Arc::new(m);
                self.opened += 1;
                self.derived_keys.clear();
                self.shown_key = DerivedKey {
                    visible: Vec::new(),
                    step: -1,
                    net: None,
                    marks: crate::scene::CellMarks::default(),
                    orbit_colors: false,
                };
                self.source_of.clone_from(&state.mesh);
                if let Some(path) = self.source_of.path()
                    && path.is_file()
                {
                    state.remember_recent(path);
                }
                self.refresh();
                let opened = format!(
                    "Opened {}: {} in {took:.0} ms.",
                    self.source.name(),
                    counts(&self.source)
                );
                // A note about the look or the GPU's limits comes after what was opened; the
                // cells left out for the GPU's limits make it a warning.
                status = Some(match (note.take(), cells_dropped) {
                    (Some(note), true) => {
                        crate::state::Message::warning(format!("{opened} {note}"))
                    }
                    (Some(note), false) => crate::state::Message::info(format!("{opened} {note}")),
                    (None, _) => crate::state::Message::info(opened),
                });
            }
            Err(e) => {
                status = Some(crate::state::Message::error(format!("Not opened: {e:#}")));
                state.mesh.clone_from(&self.source_of);
            }
        }
        status.unwrap_or_default()
    }

    /// Rebuilds the shown mesh when part visibility or the frame changed.
    pub fn refresh(&mut self) {
        let v = &self.file_view;
        let step = if v.frames > 1 {
            (v.frame * FRAME_STEPS).round() as i64
        } else {
            0
        };
        let net = self.shown_net();
        let fold_step = (f64::from(self.net_view.fold) * FOLD_STEPS).round() as i64;
        let build = self.net.as_ref().map_or(0, |n| n.build);
        let want = DerivedKey {
            visible: v.visible.clone(),
            step,
            net: net
                .as_ref()
                .map(|_| (build, self.net_view.root, self.net_view.seed, fold_step)),
            marks: self.marks.clone(),
            orbit_colors: self.orbit_colors,
        };
        if want == self.shown_key {
            return;
        }
        let net_mesh = net.and_then(|n| n.mesh(fold_step as f64 / FOLD_STEPS).ok());
        let mut m = if let Some(m) = net_mesh {
            m
        } else if v.frames > 1 {
            self.source.at_frame(step as f32 / FRAME_STEPS)
        } else {
            (*self.source).clone()
        };
        if want.net.is_none() && v.visible.iter().any(|s| !s) {
            m = m.with_visible_parts(&v.visible);
        }
        if self.marks.any() {
            m = m.with_cell_marks(&self.marks.hidden, &self.marks.highlighted);
        }
        self.orbit_summary = None;
        if self.orbit_colors {
            let (colored, summary) = m.orbit_colored();
            m = colored;
            self.orbit_summary = Some(summary);
        }
        let key = *self.derived_keys.entry(want.clone()).or_insert_with(|| {
            self.next_key += 1;
            self.next_key
        });
        self.shown = Arc::new(m);
        self.key = key;
        self.shown_key = want;
    }

    /// Advances a FRAMES morph by `dt`: on its own, or following the timeline's
    /// `playhead`. True while it plays on its own.
    pub fn advance_frames(&mut self, dt: f64, playhead: f64) -> bool {
        let v = &mut self.file_view;
        if v.frames < 2 {
            return false;
        }
        let span = (v.frames - 1) as f32;
        if v.follow_timeline {
            v.frame = (playhead as f32 * v.frame_fps).rem_euclid(span);
        } else if v.frame_playing {
            v.frame = (v.frame + dt as f32 * v.frame_fps).rem_euclid(span);
        }
        v.frame = v.frame.clamp(0.0, span);
        v.frame_playing
    }
}

/// "V vertices, E edges, F faces, C cells": the status bar's and the open message's words.
pub fn counts(mesh: &Mesh4) -> String {
    format!(
        "{} vertices, {} edges, {} faces, {} cells",
        mesh.vertices().len(),
        mesh.edges().len(),
        mesh.faces().len(),
        mesh.cells().len()
    )
}
