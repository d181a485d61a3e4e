//! The 3D view's own render targets. Each pane is drawn offscreen, with its own MSAA and
//! render scale, into a texture that is then blitted into egui's pass. egui's pass over
//! the whole window needs no MSAA, and a moving view can be drawn smaller and scaled up
//! (the preview). The blit is our own one-texel shader: on a software rasteriser egui's
//! image shader costs several times more per pixel.

use std::sync::PoisonError;

use crate::render::{Blit, BlitMask, OFFSCREEN_FORMAT, Offscreen, RenderError, SceneRenderer};

/// Panes at most: the projection and the slice side by side.
pub const MAX_PANES: usize = 2;

/// Targets kept per pane: full scale and the preview's two scales, so a drag that starts
/// at the last drag's scale, and the still frame after it, make no texture.
const TARGETS_KEPT: usize = 3;

/// The renderer, the blit and the panes' targets, kept in egui's callback resources so
/// the paint callbacks can draw into them and show them.
pub struct WindowScene {
    /// Draws every pane.
    pub renderer: SceneRenderer,
    blit: Blit,
    /// Each pane's targets, the one drawn last at the end.
    panes: [Vec<PaneTarget>; MAX_PANES],
    /// Whether the adapter has sRGB views of plain textures (GL's lack them).
    srgb_views: bool,
    /// Why the view could not be drawn last (the app says it in the view itself), and
    /// how many pictures were drawn, shared with the app.
    report: ViewReport,
    /// The retina's pipelines and its layer targets, made when the retina is first shown.
    retina: Option<(crate::render::Retina, Option<crate::render::RetinaTargets>)>,
    /// The GPU pick asked by the app, and its pipelines, made at the first pick.
    gpu_pick: super::gpu_pick::GpuPick,
    pick_ids: Option<crate::render::PickIds>,
    /// What each pane's last texture was drawn from (`SceneCallback`'s key), or
    /// `None` when it is not known. egui-wgpu runs `prepare` before it has the frame's
    /// surface texture and drops the frame's passes when it gets none (a resize): a
    /// picture is `drawing` until the frame's pass shows it, and only then `drawn`.
    drawn: std::sync::Mutex<[Option<Vec<u8>>; MAX_PANES]>,
    drawing: std::sync::Mutex<[Option<Vec<u8>>; MAX_PANES]>,
}

/// What the paint callbacks tell the app: why the 3D view could not be drawn (`None`
/// while it is), and how many pane pictures they drew (a frame whose view did not change
/// shows the kept texture again and draws none).
#[derive(Clone, Default)]
pub struct ViewReport {
    reason: std::sync::Arc<std::sync::Mutex<Option<String>>>,
    pictures: std::sync::Arc<std::sync::atomic::AtomicU64>,
    /// Woken when the reason changes: an idle window would not draw it otherwise.
    ctx: Option<egui::Context>,
}

impl ViewReport {
    /// A slot that wakes `ctx` when the reason changes.
    #[must_use]
    pub fn new(ctx: egui::Context) -> Self {
        Self {
            reason: std::sync::Arc::default(),
            pictures: std::sync::Arc::default(),
            ctx: Some(ctx),
        }
    }

    /// Pane pictures drawn since the window opened.
    #[must_use]
    pub fn pictures(&self) -> u64 {
        self.pictures.load(std::sync::atomic::Ordering::Relaxed)
    }

    /// Counts a pane picture drawn.
    pub fn drew_picture(&self) {
        self.pictures
            .fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    }

    /// The reason the last frame's view was not drawn.
    #[must_use]
    pub fn reason(&self) -> Option<String> {
        self.reason.lock().ok().and_then(|r| r.clone())
    }

    /// Records why this frame's view could not be drawn (`None`: it was).
    pub fn set_failure(&self, reason: Option<String>) {
        let Ok(mut slot) = self.reason.lock() else {
            return;
        };
        if *slot != reason {
            *slot = reason;
            if let Some(ctx) = &self.ctx {
                ctx.request_repaint();
            }
        }
    }
}

/// One pane's target and the bind group the blit shows it with.
struct PaneTarget {
    target: Offscreen,
    picture: wgpu::BindGroup,
}

impl WindowScene {
    /// A renderer drawing with `sample_count` samples, and a blit into egui's pass of
    /// `target_format`.
    #[must_use]
    pub fn new(
        adapter: &wgpu::Adapter,
        device: &wgpu::Device,
        target_format: wgpu::TextureFormat,
        sample_count: u32,
        (report, gpu_pick): (ViewReport, super::gpu_pick::GpuPick),
    ) -> Self {
        let srgb_views = crate::render::srgb_views(adapter);
        Self {
            renderer: SceneRenderer::new(device, OFFSCREEN_FORMAT, sample_count),
            blit: Blit::new(device, target_format, srgb_views),
            panes: [Vec::new(), Vec::new()],
            srgb_views,
            report,
            retina: None,
            gpu_pick,
            pick_ids: None,
            drawn: std::sync::Mutex::default(),
            drawing: std::sync::Mutex::default(),
        }
    }

    /// Whether pane `index`'s texture holds the picture drawn from `key` (see
    /// [`Self::drew`]).
    #[must_use]
    pub fn holds(&self, index: usize, key: &[u8]) -> bool {
        let drawn = self.drawn.lock().unwrap_or_else(PoisonError::into_inner);
        drawn
            .get(index)
            .and_then(Option::as_deref)
            .is_some_and(|k| k == key)
    }

    /// Records that pane `index`'s texture is being drawn from `key` this frame: what it
    /// holds is unknown until the frame's pass shows it ([`Self::paint_pane`]).
    pub fn drawing_pane(&mut self, index: usize, key: Vec<u8>) {
        let drawn = self.drawn.get_mut().unwrap_or_else(PoisonError::into_inner);
        if let Some(slot) = drawn.get_mut(index) {
            *slot = None;
        }
        let drawing = self
            .drawing
            .get_mut()
            .unwrap_or_else(PoisonError::into_inner);
        if let Some(slot) = drawing.get_mut(index) {
            *slot = Some(key);
        }
    }

    /// Forgets what pane `index`'s texture holds.
    pub fn forget_pane(&mut self, index: usize) {
        for slots in [&mut self.drawn, &mut self.drawing] {
            let slots = slots.get_mut().unwrap_or_else(PoisonError::into_inner);
            if let Some(slot) = slots.get_mut(index) {
                *slot = None;
            }
        }
    }

    /// Advances the app's GPU pick, if one is asked or on its way, after the projection
    /// pane's picture was encoded with `flags` at `px` texture pixels.
    pub fn advance_pick(
        &mut self,
        device: &wgpu::Device,
        encoder: &mut wgpu::CommandEncoder,
        flags: u32,
        px: [u32; 2],
    ) {
        if !self.gpu_pick.pending() {
            return;
        }
        let ids = self
            .pick_ids
            .get_or_insert_with(|| crate::render::PickIds::new(device, &self.renderer));
        self.gpu_pick
            .advance(device, encoder, ids, &self.renderer, (flags, px));
    }

    /// Where the paint callbacks report to the app.
    #[must_use]
    pub fn report(&self) -> ViewReport {
        self.report.clone()
    }

    /// Makes pane `index`'s target `size` pixels with the renderer's sample count, or
    /// takes the one kept of that size. Returns the renderer and the target to draw into.
    pub fn prepare_pane(
        &mut self,
        device: &wgpu::Device,
        index: usize,
        size: [u32; 2],
    ) -> Result<(&mut SceneRenderer, &Offscreen), RenderError> {
        let sample_count = self.renderer.sample_count();
        let kept = &mut self.panes[index.min(MAX_PANES - 1)];
        let found = kept
            .iter()
            .position(|p| p.target.size() == size && p.target.sample_count() == sample_count);
        let pane = match found {
            Some(i) => kept.remove(i),
            None => {
                let target = Offscreen::shown_on(device, size, sample_count, self.srgb_views)?;
                let picture = self.blit.bind(device, &target);
                // Larger than every kept one: the window grew, and they are stale.
                let area = |s: [u32; 2]| u64::from(s[0]) * u64::from(s[1]);
                if kept.iter().all(|p| area(p.target.size()) < area(size)) {
                    kept.clear();
                }
                if kept.len() >= TARGETS_KEPT {
                    kept.remove(0);
                }
                PaneTarget { target, picture }
            }
        };
        kept.push(pane);
        match kept.last() {
            Some(pane) => Ok((&mut self.renderer, &pane.target)),
            None => Err(RenderError::BadSize {
                width: size[0],
                height: size[1],
                max: 0,
            }),
        }
    }

    /// Uploads `mesh` unless it is the one uploaded (by key).
    pub fn set_mesh(
        &mut self,
        device: &wgpu::Device,
        key: u64,
        mesh: &crate::mesh::Mesh4,
    ) -> Result<(), RenderError> {
        self.renderer.set_mesh(device, key, mesh).map(|_| ())
    }

    /// Draws the retina into pane `index`'s target of `size`: the frame's layers, back to
    /// front, over `background`.
    #[allow(clippy::too_many_arguments)] // One pane's draw: each is part of it.
    pub fn encode_retina(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        index: usize,
        size: [u32; 2],
        frame: &crate::render::FrameUniform,
        background: [f32; 3],
        second_eye: bool,
    ) -> Result<(), RenderError> {
        self.prepare_pane(device, index, size)?;
        // A stereo pair's eyes are both written before either is drawn: each its slot.
        let slot = if second_eye {
            self.renderer.prepare_second_eye(queue, frame);
            crate::render::SECOND_EYE_SLOT
        } else {
            self.renderer.prepare(queue, frame);
            0
        };
        let (retina, targets) = self
            .retina
            .get_or_insert_with(|| (crate::render::Retina::new(device, &self.renderer), None));
        if targets.as_ref().is_none_or(|t| t.size() != size) {
            *targets = Some(retina.targets(size)?);
        }
        let (Some(targets), Some(pane)) = (
            targets.as_ref(),
            self.panes[index.min(MAX_PANES - 1)].last(),
        ) else {
            return Ok(());
        };
        retina.encode_picture(
            encoder,
            &self.renderer,
            targets,
            frame,
            pane.target.resolve_texture(),
            background,
            slot,
        );
        Ok(())
    }

    /// Blits pane `index`'s picture (the one drawn last) over the pass's viewport, if it
    /// has one, into the channels `mask` names (an anaglyph's eyes share one viewport).
    pub fn paint_pane(&self, pass: &mut wgpu::RenderPass<'_>, index: usize, mask: BlitMask) {
        if let Some(pane) = self.panes.get(index).and_then(|kept| kept.last()) {
            self.blit.paint_masked(pass, &pane.picture, mask);
        }
        // The frame's pass runs: the picture drawn this frame is the one held.
        let shown = self
            .drawing
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .get_mut(index)
            .and_then(Option::take);
        if let Some(key) = shown {
            let mut drawn = self.drawn.lock().unwrap_or_else(PoisonError::into_inner);
            if let Some(slot) = drawn.get_mut(index) {
                *slot = Some(key);
            }
        }
    }
}
