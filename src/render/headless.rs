//! One-call headless rendering of a [`Scene`]: what `hyperarc render` and the golden-image
//! tests use.

use super::offscreen::{OFFSCREEN_FORMAT, Offscreen, sample_count_for};
use super::scene_renderer::{Layers, SceneRenderer};
use super::uniform::FrameUniform;
use super::{Gpu, RenderError};
use crate::math::Rot4;
use crate::mesh::Mesh4;
use crate::scene::{ViewMode, ViewSettings};

/// A GPU with a scene renderer and one uploaded mesh, reusable across many renders.
#[derive(Debug)]
pub struct HeadlessRender {
    /// The device.
    pub gpu: Gpu,
    /// The pipelines and the uploaded mesh.
    pub renderer: SceneRenderer,
    circumradius: f32,
    mesh_key: u64,
    /// The retina's pipelines, made when a retina is first drawn.
    retina: std::sync::OnceLock<super::Retina>,
    /// The GPU pick's pipelines, made at the first pick.
    pick_ids: std::sync::OnceLock<super::PickIds>,
}

impl HeadlessRender {
    /// Opens the GPU, builds the pipelines and uploads `mesh`.
    pub fn new(msaa: bool, mesh: &Mesh4) -> Result<Self, RenderError> {
        let gpu = Gpu::headless()?;
        let samples = sample_count_for(&gpu.adapter, OFFSCREEN_FORMAT, msaa);
        let renderer = SceneRenderer::new(&gpu.device, OFFSCREEN_FORMAT, samples);
        let mut this = Self {
            gpu,
            renderer,
            circumradius: 1.0,
            mesh_key: 0,
            retina: std::sync::OnceLock::new(),
            pick_ids: std::sync::OnceLock::new(),
        };
        this.set_mesh(mesh)?;
        Ok(this)
    }

    /// Replaces the uploaded mesh; a mesh too large for this GPU is an error, and the old
    /// one stays.
    pub fn set_mesh(&mut self, mesh: &Mesh4) -> Result<(), RenderError> {
        self.mesh_key += 1;
        self.renderer
            .set_mesh(&self.gpu.device, self.mesh_key, mesh)?;
        self.circumradius = mesh.circumradius();
        Ok(())
    }

    /// The front-most face under each pixel of `rect` (`[x, y, w, h]`) of a `size` picture
    /// of the mesh turned to `rot` and seen as `view` says, from the GPU's id pass
    /// (`render::pick_ids`: the flat faces, as the CPU's `scene::pick` takes them), row by
    /// row from the rect's top; `None` where no face is. Only the rect is drawn and read:
    /// one pixel for a click.
    pub fn face_ids(
        &self,
        view: &ViewSettings,
        rot: &Rot4,
        size: [u32; 2],
        rect: [u32; 4],
    ) -> Result<Vec<Option<usize>>, RenderError> {
        let raw = self.ids(view, rot, (size, rect), super::IdKind::Triangles)?;
        let mesh = self.renderer.mesh();
        Ok(raw
            .into_iter()
            .map(|id| mesh.and_then(|m| m.face_of_id(id)))
            .collect())
    }

    /// [`Self::face_ids`] for the cells as the by-cell styles draw them (shrunk, hidden and
    /// culled cells left out): the cell each pixel of `rect` shows, `None` where none is.
    pub fn cell_ids(
        &self,
        view: &ViewSettings,
        rot: &Rot4,
        size: [u32; 2],
        rect: [u32; 4],
    ) -> Result<Vec<Option<usize>>, RenderError> {
        let raw = self.ids(view, rot, (size, rect), super::IdKind::Cells)?;
        Ok(raw
            .into_iter()
            .map(|id| id.checked_sub(1).map(|c| c as usize))
            .collect())
    }

    /// The id pass's raw ids of `rect`, drawn with this view's frame uniform.
    fn ids(
        &self,
        view: &ViewSettings,
        rot: &Rot4,
        (size, rect): ([u32; 2], [u32; 4]),
        kind: super::IdKind,
    ) -> Result<Vec<u32>, RenderError> {
        let frame = FrameUniform::new(view, rot, size, 1.0, self.circumradius);
        self.renderer.prepare(&self.gpu.queue, &frame);
        let ids = self
            .pick_ids
            .get_or_init(|| super::PickIds::new(&self.gpu.device, &self.renderer));
        ids.read(
            &self.gpu.queue,
            &self.renderer,
            (frame.flags, kind),
            size,
            rect,
        )
    }

    /// What the user should know about the uploaded mesh: its cell layers left out.
    #[must_use]
    pub fn notes(&self) -> Vec<String> {
        match self.renderer.mesh() {
            Some(m) if m.cells_dropped => vec![
                "the mesh's cells do not fit this GPU's buffers: they are drawn without \
                 shrink, culling or per-type colour"
                    .into(),
            ],
            _ => Vec::new(),
        }
    }

    /// Renders the mesh turned to `rot` and seen as `view` says, into `size` pixels
    /// (RGBA8, rows top first).
    pub fn render(
        &self,
        view: &ViewSettings,
        rot: &Rot4,
        size: [u32; 2],
    ) -> Result<Vec<u8>, RenderError> {
        let target = self.target(size)?;
        self.render_on(&target, view, rot)
    }

    /// An offscreen target of `size` for [`Self::render_on`]: made once, reused for every
    /// frame of an animation.
    pub fn target(&self, size: [u32; 2]) -> Result<Offscreen, RenderError> {
        Offscreen::new(&self.gpu, size, self.renderer.sample_count())
    }

    /// A target of `size` that can also be shown, as the window's view uses
    /// ([`Offscreen::shown_on`]).
    pub fn shown_target(&self, size: [u32; 2]) -> Result<Offscreen, RenderError> {
        self.shown_target_as(size, super::srgb_views(&self.gpu.adapter))
    }

    /// [`Self::shown_target`] made as on an adapter with or without sRGB views (the GL
    /// backend has none), to check both kinds on one adapter.
    pub fn shown_target_as(
        &self,
        size: [u32; 2],
        srgb_views: bool,
    ) -> Result<Offscreen, RenderError> {
        Offscreen::shown_on(
            &self.gpu.device,
            size,
            self.renderer.sample_count(),
            srgb_views,
        )
    }

    /// Renders into `target` and reads it back (RGBA8, rows top first).
    pub fn render_on(
        &self,
        target: &Offscreen,
        view: &ViewSettings,
        rot: &Rot4,
    ) -> Result<Vec<u8>, RenderError> {
        let size = target.size();
        let [w, h] = size;
        let style = &view.style;
        let layers = Layers::from_style(style);
        let r = &self.renderer;
        let trace = view.slice.trace;
        let frame = |px: [u32; 2]| FrameUniform::new(view, rot, px, 1.0, self.circumradius);
        match view.slice.mode {
            ViewMode::Projection => {
                r.prepare(&self.gpu.queue, &frame(size));
                target.render_with(&self.gpu, style.background, |pass| {
                    r.paint(pass, layers);
                    if trace {
                        r.paint_trace(pass);
                    }
                })
            }
            ViewMode::Retina => {
                let layering = crate::scene::retina::Layering::facing(
                    &view.camera,
                    crate::scene::retina::unit_extent(&view.projection),
                    view.retina.layers,
                );
                self.render_retina_on(target, view, rot, &layering)
            }
            ViewMode::Slice => {
                r.prepare_slice(&self.gpu.queue, &frame(size));
                target.render_with(&self.gpu, style.background, |pass| r.paint_slice(pass))
            }
            ViewMode::Both => {
                // One pass, two viewports: the projection on the left, the slice on the right.
                let left = w / 2;
                let right = w - left;
                r.prepare(&self.gpu.queue, &frame([left.max(1), h]));
                r.prepare_slice(&self.gpu.queue, &frame([right.max(1), h]));
                target.render_with(&self.gpu, style.background, |pass| {
                    if left > 0 {
                        pass.set_viewport(0.0, 0.0, left as f32, h as f32, 0.0, 1.0);
                        r.paint(pass, layers);
                        if trace {
                            r.paint_trace(pass);
                        }
                    }
                    pass.set_viewport(left as f32, 0.0, right as f32, h as f32, 0.0, 1.0);
                    r.paint_slice(pass);
                })
            }
        }
    }
}

impl HeadlessRender {
    /// The retina drawn without compute binning, as on devices that lack it (for tests of
    /// that path); call before the first retina.
    #[must_use]
    pub fn without_retina_binning(self) -> Self {
        let retina = super::Retina::new(&self.gpu.device, &self.renderer).unbinned();
        let _ = self.retina.set(retina);
        self
    }

    fn retina(&self) -> &super::Retina {
        self.retina
            .get_or_init(|| super::Retina::new(&self.gpu.device, &self.renderer))
    }

    /// The frame for a retina of `layering`.
    fn retina_frame(
        &self,
        view: &ViewSettings,
        rot: &Rot4,
        size: [u32; 2],
        layering: &crate::scene::retina::Layering,
    ) -> FrameUniform {
        FrameUniform::new(view, rot, size, 1.0, self.circumradius)
            .with_retina(layering, view.retina.boundaries)
    }

    /// The retina of `layering` drawn into `target` with `view`'s camera, read back.
    pub fn render_retina_on(
        &self,
        target: &Offscreen,
        view: &ViewSettings,
        rot: &Rot4,
        layering: &crate::scene::retina::Layering,
    ) -> Result<Vec<u8>, RenderError> {
        let size = target.size();
        let frame = self.retina_frame(view, rot, size, layering);
        self.renderer.prepare(&self.gpu.queue, &frame);
        let retina = self.retina();
        let targets = retina.targets(size)?;
        let mut encoder = self.gpu.device.create_command_encoder(&Default::default());
        retina.encode_picture(
            &mut encoder,
            &self.renderer,
            &targets,
            &frame,
            target.resolve_texture(),
            view.style.background,
            0,
        );
        self.gpu.queue.submit([encoder.finish()]);
        super::read_texture_rgba8(&self.gpu.device, &self.gpu.queue, target.resolve_texture())
    }

    /// The cell ids the GPU's retina holds in a voxel grid: `layering`'s layers, each
    /// `grid` × `grid` texels over the square ±`extent` of the plane, looking down the
    /// axis (x right, y up). Each layer's ids, rows top first: the cell's index + 1, or 0.
    pub fn retina_cells(
        &self,
        view: &ViewSettings,
        rot: &Rot4,
        layering: &crate::scene::retina::Layering,
        grid: u32,
        extent: f32,
    ) -> Result<Vec<Vec<u32>>, RenderError> {
        let mut frame = self.retina_frame(view, rot, [grid, grid], layering);
        // Orthographic down the axis: x and y of the plane onto the grid.
        let (u, v) = layering.axis.any_orthonormal_pair();
        let (u, v) = if layering.axis == glam::Vec3::Z {
            (glam::Vec3::X, glam::Vec3::Y)
        } else {
            (u, v)
        };
        let s = 1.0 / extent.max(f32::MIN_POSITIVE);
        frame.clip_from_view3 = glam::Mat4::from_cols(
            glam::Vec4::new(u.x * s, v.x * s, 0.0, 0.0),
            glam::Vec4::new(u.y * s, v.y * s, 0.0, 0.0),
            glam::Vec4::new(u.z * s, v.z * s, 0.0, 0.0),
            glam::Vec4::new(0.0, 0.0, 0.5, 1.0),
        )
        .to_cols_array_2d();
        self.renderer.prepare(&self.gpu.queue, &frame);
        let retina = self.retina();
        let targets = retina.targets([grid, grid])?;
        let mut out = Vec::with_capacity(layering.count as usize);
        let mut encoder = self.gpu.device.create_command_encoder(&Default::default());
        let binned = retina.encode_binning(&mut encoder, &self.renderer, layering.count, 0);
        self.gpu.queue.submit([encoder.finish()]);
        for layer in 0..layering.count {
            let mut encoder = self.gpu.device.create_command_encoder(&Default::default());
            retina.encode_layer(
                &mut encoder,
                &self.renderer,
                &targets,
                layer,
                frame.flags,
                binned,
                0,
            );
            self.gpu.queue.submit([encoder.finish()]);
            let bytes = super::read_texture_rgba8(
                &self.gpu.device,
                &self.gpu.queue,
                targets.cell_texture(),
            )?;
            out.push(
                bytes
                    .chunks_exact(4)
                    .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
                    .collect(),
            );
        }
        Ok(out)
    }
}

/// Renders once with a fresh GPU.
pub fn render_scene_rgba(
    view: &ViewSettings,
    rot: &Rot4,
    mesh: &Mesh4,
    size: [u32; 2],
) -> Result<Vec<u8>, RenderError> {
    HeadlessRender::new(view.style.msaa, mesh)?.render(view, rot, size)
}
