//! [`SceneRenderer`]: the long-lived pipelines, uniform and mesh buffers that draw a scene
//! into any render pass, the window's (egui paint callback) or an offscreen one.

use std::num::NonZeroU64;
use std::ops::Range;
use std::sync::atomic::{AtomicU32, AtomicU64, Ordering};
use std::sync::{Arc, Mutex};

use super::cell_runs::{DrawRuns, within};
use super::gpu_mesh::GpuMesh;
use super::guard::guarded;
use super::pipeline::{LazyContext, LazyPipeline, PipelineContext};
use super::pipeline_sets::PipelineSets;
use super::scene_pipelines::{InstancedLayers, Pipelines};
use super::shaders::SCENE_WGSL;
use super::uniform::{FRAME_UNIFORM_SIZE, FrameUniform};
use super::{MeshBudget, RenderError};
use crate::mesh::Mesh4;
use crate::scene::curve::Subdivision;

/// Which parts of the mesh to draw.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Layers {
    /// Translucent faces.
    pub faces: bool,
    /// Thick anti-aliased edges.
    pub edges: bool,
    /// Round vertex sprites.
    pub vertices: bool,
    /// The style draws faces and edges cell by cell (shrink, culling, per-type colour and
    /// hiding by type). Cells marked by the user need none of it: the plain layers leave
    /// the hidden ones out, and the highlighted ones are drawn again over them.
    pub cells: bool,
    /// Draw the cells opaque with a depth test (the solid style).
    pub solid: bool,
}

impl Layers {
    /// The layers a style asks for.
    #[must_use]
    pub fn from_style(style: &crate::scene::Style) -> Self {
        Self {
            faces: style.faces,
            edges: style.edges,
            vertices: style.vertices,
            cells: style.cells.active(),
            solid: style.solid,
        }
    }
}

/// Meshes kept on the GPU besides the one drawn.
const MESH_CACHE: usize = 96;

/// Bytes of cached meshes at most.
const MESH_CACHE_BYTES: u64 = 256 << 20;

/// How many ghost frames can be drawn beside the frame.
pub const GHOST_SLOTS: usize = 2;

/// The uniform slot of the slice view (after the frame and the ghosts), so one pass can
/// draw the projection and the slice side by side.
pub const SLICE_SLOT: usize = 1 + GHOST_SLOTS;

/// The uniform slot of a stereo pair's second eye: both eyes' frames are written before
/// either pass runs, so each needs its own.
pub const SECOND_EYE_SLOT: usize = SLICE_SLOT + 1;

/// Bytes between uniform slots: a multiple of every adapter's uniform offset alignment
/// (WebGPU allows at most 256) that holds a [`FrameUniform`].
const SLOT_STRIDE: u64 = 512;

const _: () =
    assert!(SLOT_STRIDE as usize >= FRAME_UNIFORM_SIZE && SLOT_STRIDE.is_multiple_of(256));

/// Uniform slots: the frame, the ghosts, the slice and the second eye.
const SLOTS: usize = SECOND_EYE_SLOT + 1;

/// The byte offset of uniform slot `slot`.
#[must_use]
pub fn slot_offset(slot: usize) -> u32 {
    (SLOT_STRIDE * slot.min(SLOTS - 1) as u64) as u32
}

/// Pipelines and buffers for drawing scenes into targets of one format and sample count.
#[derive(Debug)]
pub struct SceneRenderer {
    format: wgpu::TextureFormat,
    depth: Option<wgpu::TextureFormat>,
    uniform: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    bind_layout: wgpu::BindGroupLayout,
    layout: wgpu::PipelineLayout,
    /// Every pipeline, for one sample count, a set for each value of the frame's flags.
    /// (A renderer never switches sample counts: on lavapipe a second set alive beside the
    /// first recompiled shaders every frame, before the flags were pipeline constants.)
    pipes: Arc<PipelineSets>,
    /// The flags of the frame each uniform slot holds, which pick its pipeline set.
    slot_flags: [AtomicU32; SLOTS],
    /// Uploaded meshes, the one drawn last: switching back to a cached one (a FRAMES
    /// morph, an undo) uploads nothing.
    meshes: Vec<GpuMesh>,
    mesh: Option<GpuMesh>,
    uploads: UploadCounters,
    /// The subdivision the last prepared frame asked for (segments an edge, face grid),
    /// which the draws' vertex counts follow.
    subdivision: [AtomicU32; 2],
    /// The cell runs each uniform slot's frame draws, with the key of the mesh they were
    /// found for (a frame prepared for another mesh draws every cell).
    cell_runs: Mutex<[Option<(u64, DrawRuns)>; SLOTS]>,
}

/// What the renderer has sent to the GPU: lets tests prove that a frame uploads only the
/// uniform and a mesh is uploaded once.
#[derive(Debug, Default)]
pub struct UploadCounters {
    /// Mesh uploads so far.
    pub meshes: AtomicU64,
    /// Bytes of mesh buffers uploaded so far.
    pub mesh_bytes: AtomicU64,
    /// Bytes of per-frame uniform written so far.
    pub frame_bytes: AtomicU64,
}

impl SceneRenderer {
    /// Builds the pipelines for targets of `format` with `sample_count` samples (1 or 4).
    #[must_use]
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat, sample_count: u32) -> Self {
        Self::with_depth(device, format, sample_count, Some(super::OFFSCREEN_DEPTH))
    }

    /// As [`Self::new`], for a pass whose depth attachment has format `depth` (`None`:
    /// the pass has none, and solid cells are drawn without a depth test).
    #[must_use]
    pub fn with_depth(
        device: &wgpu::Device,
        format: wgpu::TextureFormat,
        sample_count: u32,
        depth: Option<wgpu::TextureFormat>,
    ) -> Self {
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("scene.wgsl"),
            source: wgpu::ShaderSource::Wgsl(SCENE_WGSL.into()),
        });
        let bind_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("frame"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    // Slot 0 is the frame; slots 1.. are ghost frames (see `GHOST_SLOTS`).
                    has_dynamic_offset: true,
                    min_binding_size: NonZeroU64::new(FRAME_UNIFORM_SIZE as u64),
                },
                count: None,
            }],
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("scene"),
            bind_group_layouts: &[Some(&bind_layout)],
            immediate_size: 0,
        });
        let uniform = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("frame uniform"),
            size: SLOT_STRIDE * (SECOND_EYE_SLOT as u64 + 1),
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("frame"),
            layout: &bind_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                    buffer: &uniform,
                    offset: 0,
                    size: NonZeroU64::new(FRAME_UNIFORM_SIZE as u64),
                }),
            }],
        });

        let pipes = Arc::new(PipelineSets::new(LazyContext::of(&PipelineContext {
            device,
            layout: &layout,
            shader: &shader,
            format,
            sample_count,
            depth,
            flags: 0,
        })));
        Self {
            format,
            depth,
            pipes,
            slot_flags: std::array::from_fn(|_| AtomicU32::new(0)),
            layout,
            uniform,
            bind_group,
            bind_layout,
            meshes: Vec::new(),
            mesh: None,
            uploads: UploadCounters::default(),
            subdivision: [AtomicU32::new(1), AtomicU32::new(1)],
            cell_runs: Mutex::new(std::array::from_fn(|_| None)),
        }
    }

    /// The target format the pipelines were built for.
    #[must_use]
    pub fn format(&self) -> wgpu::TextureFormat {
        self.format
    }

    /// The sample count the pipelines were built for.
    #[must_use]
    pub fn sample_count(&self) -> u32 {
        self.pipes.sample_count()
    }

    /// The flags of the pipeline sets kept, least recently used first (for tests).
    #[must_use]
    pub fn pipeline_sets(&self) -> Vec<u32> {
        self.pipes.kept()
    }

    /// Builds, on a worker thread, every pipeline that frames with these `flags` can
    /// draw with, so no frame waits for one: the view's own flags at start-up, before its
    /// first frame. A frame that needs one meanwhile waits only for that one.
    pub fn warm_up(&self, flags: Vec<u32>) {
        let pipes = Arc::clone(&self.pipes);
        let spawned = std::thread::Builder::new()
            .name("pipelines".into())
            .spawn(move || {
                for f in flags {
                    pipes.warm(f);
                }
            });
        // No thread: the pipelines are built as first drawn with, as without a warm-up.
        drop(spawned);
    }

    /// How many pipelines have been built so far, over all the sets kept (for tests).
    #[must_use]
    pub fn pipelines_built(&self) -> usize {
        self.pipes.built()
    }

    /// Notes that uniform `slot` now holds a frame with these `flags`.
    fn hold(&self, slot: usize, flags: u32) {
        self.slot_flags[slot].store(flags, Ordering::Relaxed);
    }

    /// Finds the cell runs `frame` draws in uniform `slot` (see [`DrawRuns`]).
    fn find_cell_runs(&self, slot: usize, frame: &FrameUniform) {
        let found = self
            .mesh
            .as_ref()
            .filter(|m| m.cell_triangle_count > 0 || m.cell_edge_count > 0)
            .map(|m| (m.key, m.cell_runs.runs(frame)));
        if let Ok(mut runs) = self.cell_runs.lock()
            && let Some(r) = runs.get_mut(slot)
        {
            *r = found;
        }
    }

    /// How many cell triangles and cell edges the frame last prepared by [`Self::prepare`]
    /// (slot 0) draws of the uploaded mesh: its cells' draws leave out those the shader
    /// certainly hides, but keep the few inside joined gaps. For tests.
    #[must_use]
    pub fn cell_elements_drawn(&self) -> [u32; 2] {
        let Some(mesh) = &self.mesh else {
            return [0, 0];
        };
        let runs = self.cell_runs_for(0, mesh);
        let total = |rs: &[Range<u32>]| rs.iter().map(|r| r.end - r.start).sum();
        [total(&runs.triangles), total(&runs.edges)]
    }

    /// The cell runs uniform `slot`'s frame draws of `mesh`: every cell unless they were
    /// found for this mesh.
    fn cell_runs_for(&self, slot: usize, mesh: &GpuMesh) -> DrawRuns {
        let found = self.cell_runs.lock().ok().and_then(|runs| {
            runs.get(slot)
                .and_then(|r| r.as_ref())
                .filter(|(key, _)| *key == mesh.key)
                .map(|(_, r)| r.clone())
        });
        found.unwrap_or_else(|| DrawRuns::every(mesh.cell_triangle_count, mesh.cell_edge_count))
    }

    /// The pipelines for the frame in uniform `slot`.
    fn pipes_for(&self, slot: usize) -> Arc<Pipelines> {
        self.pipes
            .for_flags(self.slot_flags[slot].load(Ordering::Relaxed))
    }

    /// Uploads `mesh` unless the mesh with this `key` is already on the GPU. Returns
    /// whether it uploaded; a mesh too large for the device's buffers, or one the GPU has
    /// no memory for, is an error and the mesh drawn stays as it was.
    pub fn set_mesh(
        &mut self,
        device: &wgpu::Device,
        key: u64,
        mesh: &Mesh4,
    ) -> Result<bool, RenderError> {
        if self.mesh.as_ref().is_some_and(|m| m.key == key) {
            return Ok(false);
        }
        if let Some(i) = self.meshes.iter().position(|m| m.key == key) {
            let cached = self.meshes.remove(i);
            if let Some(old) = self.mesh.replace(cached) {
                self.meshes.push(old);
            }
            return Ok(false);
        }
        let plan = MeshBudget::of(mesh).plan(device.limits().max_buffer_size)?;
        let gpu_mesh = guarded(device, "mesh buffers", || {
            GpuMesh::upload(device, key, mesh, plan)
        })?;
        self.uploads.meshes.fetch_add(1, Ordering::Relaxed);
        self.uploads
            .mesh_bytes
            .fetch_add(gpu_mesh.bytes, Ordering::Relaxed);
        if let Some(old) = self.mesh.replace(gpu_mesh) {
            self.meshes.push(old);
        }
        // Keep the cache small: at most MESH_CACHE meshes and MESH_CACHE_BYTES, oldest out.
        while self.meshes.len() > MESH_CACHE
            || self.meshes.iter().map(|m| m.bytes).sum::<u64>() > MESH_CACHE_BYTES
        {
            self.meshes.remove(0);
        }
        Ok(true)
    }

    /// What has been uploaded so far.
    #[must_use]
    pub fn uploads(&self) -> &UploadCounters {
        &self.uploads
    }

    /// The uploaded mesh, if any.
    #[must_use]
    pub fn mesh(&self) -> Option<&GpuMesh> {
        self.mesh.as_ref()
    }

    /// `frame` subdivided for the uploaded mesh: curved only where the mesh lies on a
    /// sphere and the projection bends chords, within the budgets.
    #[must_use]
    pub fn subdivided(&self, frame: &FrameUniform) -> FrameUniform {
        let sub = match &self.mesh {
            Some(m) => Subdivision::for_mesh(
                frame.curvature,
                m.on_sphere,
                m.edge_count as usize,
                m.triangle_count as usize,
            ),
            None => Subdivision::STRAIGHT,
        };
        FrameUniform {
            edge_segments: sub.edge_segments,
            face_grid: sub.face_grid,
            ..*frame
        }
    }

    /// The subdivision of the last frame prepared.
    pub fn subdivision(&self) -> Subdivision {
        Subdivision {
            edge_segments: self.subdivision[0].load(Ordering::Relaxed).max(1),
            face_grid: self.subdivision[1].load(Ordering::Relaxed).max(1),
        }
    }

    /// Writes this frame's uniform: the only per-frame upload.
    pub fn prepare(&self, queue: &wgpu::Queue, frame: &FrameUniform) {
        let frame = &self.subdivided(frame);
        self.hold(0, frame.flags);
        self.find_cell_runs(0, frame);
        self.subdivision[0].store(frame.edge_segments, Ordering::Relaxed);
        self.subdivision[1].store(frame.face_grid, Ordering::Relaxed);
        queue.write_buffer(&self.uniform, 0, bytemuck::bytes_of(frame));
        self.uploads
            .frame_bytes
            .fetch_add(FRAME_UNIFORM_SIZE as u64, Ordering::Relaxed);
    }

    /// Writes the uniforms of up to [`GHOST_SLOTS`] ghost frames (extra orientations drawn
    /// faintly, e.g. neighbouring keyframes). Only called while ghosts are shown.
    pub fn prepare_ghosts(&self, queue: &wgpu::Queue, ghosts: &[FrameUniform]) {
        for (i, g) in ghosts.iter().take(GHOST_SLOTS).enumerate() {
            let g = self.subdivided(g);
            self.hold(i + 1, g.flags);
            queue.write_buffer(
                &self.uniform,
                SLOT_STRIDE * (i as u64 + 1),
                bytemuck::bytes_of(&g),
            );
            self.uploads
                .frame_bytes
                .fetch_add(FRAME_UNIFORM_SIZE as u64, Ordering::Relaxed);
        }
    }

    /// Draws the edges of the first `count` ghost frames (call before [`Self::paint`], so
    /// the frame itself is drawn over them).
    pub fn paint_ghosts(&self, pass: &mut wgpu::RenderPass<'_>, count: usize) {
        let Some(mesh) = &self.mesh else { return };
        if mesh.edge_count == 0 {
            return;
        }
        for i in 0..count.min(GHOST_SLOTS) {
            let offset = (SLOT_STRIDE * (i as u64 + 1)) as u32;
            pass.set_bind_group(0, &self.bind_group, &[offset]);
            Self::draw_edges(&self.pipes_for(i + 1), pass, mesh, self.subdivision());
        }
    }

    /// Writes a stereo pair's second eye's uniform into [`SECOND_EYE_SLOT`].
    pub fn prepare_second_eye(&self, queue: &wgpu::Queue, frame: &FrameUniform) {
        let frame = self.subdivided(frame);
        self.hold(SECOND_EYE_SLOT, frame.flags);
        self.find_cell_runs(SECOND_EYE_SLOT, &frame);
        queue.write_buffer(
            &self.uniform,
            SLOT_STRIDE * SECOND_EYE_SLOT as u64,
            bytemuck::bytes_of(&frame),
        );
        self.uploads
            .frame_bytes
            .fetch_add(FRAME_UNIFORM_SIZE as u64, Ordering::Relaxed);
    }

    /// Draws the uploaded mesh as the second eye sees it (see [`Self::paint`]).
    pub fn paint_second_eye(&self, pass: &mut wgpu::RenderPass<'_>, layers: Layers) {
        self.paint_slot(pass, layers, SECOND_EYE_SLOT);
    }

    /// Draws the uploaded mesh: faces, then edges, then vertices on top.
    pub fn paint(&self, pass: &mut wgpu::RenderPass<'_>, layers: Layers) {
        self.paint_slot(pass, layers, 0);
    }

    fn paint_slot(&self, pass: &mut wgpu::RenderPass<'_>, layers: Layers, slot: usize) {
        let Some(mesh) = &self.mesh else { return };
        pass.set_bind_group(0, &self.bind_group, &[(SLOT_STRIDE * slot as u64) as u32]);
        let pipes = &self.pipes_for(slot);
        let runs = &self.cell_runs_for(slot, mesh);
        if layers.solid && mesh.cell_triangle_count > 0 {
            Self::paint_solid(pipes, pass, mesh, layers, runs);
            return;
        }
        let by_cell = layers.cells && mesh.cell_triangle_count > 0;
        let u = &pipes.unrolled;
        if by_cell && layers.faces {
            Self::draw_translucent_cell_faces(pipes, pass, mesh, &runs.triangles);
        }
        if by_cell && layers.edges {
            Self::draw_cell_edges(pass, mesh, (&pipes.cell_edges, &u.cell_edges), &runs.edges);
        }
        // Where the style does not draw cell by cell, the cells the user highlighted (or
        // picked) are drawn again in gold over the plain layers, faces before the edges so
        // the edges stay on top: the rest keeps its look (the hidden cells' own faces,
        // edges and dots were left out of the plain buffers).
        // Where the plain layers bend (curved), the gold is the highlighted cells' plain
        // records drawn by the same bending pipelines; straight, the cell pipelines' runs.
        let sub = self.subdivision();
        let gold = (!by_cell).then_some(&mesh.highlights);
        if layers.faces && mesh.triangle_count > 0 && !by_cell {
            Self::draw_faces(pipes, pass, mesh, sub);
        }
        // (No highlight, no draw: a pipeline is built when it is first drawn with.)
        if let Some(gold) = gold.filter(|g| layers.faces && !g.triangles.is_empty()) {
            if sub.face_grid > 1 && mesh.gold_triangle_count > 0 {
                Self::draw_curved_gold_faces(pipes, pass, mesh, sub.face_grid);
            } else {
                Self::draw_translucent_cell_faces(pipes, pass, mesh, &gold.triangles);
            }
        }
        if layers.edges && mesh.edge_count > 0 && !by_cell {
            Self::draw_edges(pipes, pass, mesh, sub);
        }
        if let Some(gold) = gold.filter(|g| layers.edges && !g.edges.is_empty()) {
            if sub.edge_segments > 1 && mesh.gold_edge_count > 0 {
                let curved = Self::instanced(pipes, sub.edge_segments);
                pass.set_pipeline(curved.edge_quads.get());
                pass.set_vertex_buffer(0, mesh.gold_edges.slice(..));
                pass.draw(0..6 * sub.edge_segments, 0..mesh.gold_edge_count);
            } else {
                let cell_edges = (&pipes.cell_edges, &u.cell_edges);
                Self::draw_cell_edges(pass, mesh, cell_edges, &gold.edges);
            }
        }
        // Vertices are not per cell: they would not sit on shrunk cells, nor follow the
        // cells the style culls or hides by type.
        if layers.vertices && mesh.point_count > 0 && !by_cell {
            if let Some(points) = &mesh.unrolled.points {
                pass.set_pipeline(pipes.unrolled.points.get());
                pass.set_vertex_buffer(0, points.slice(..));
                pass.draw(0..6 * mesh.point_count, 0..1);
            } else {
                pass.set_pipeline(pipes.points.get());
                pass.set_vertex_buffer(0, mesh.points.slice(..));
                pass.draw(0..6, 0..mesh.point_count);
            }
        }
    }

    /// The runs `runs` of the cells' faces, translucent: both passes.
    fn draw_translucent_cell_faces(
        pipes: &Pipelines,
        pass: &mut wgpu::RenderPass<'_>,
        mesh: &GpuMesh,
        runs: &[Range<u32>],
    ) {
        let u = &pipes.unrolled;
        let passes = [
            (&pipes.cell_face_attenuate, &u.cell_face_attenuate),
            (&pipes.cell_face_add, &u.cell_face_add),
        ];
        for (instanced, unrolled) in passes {
            Self::draw_cell_faces(pass, mesh, (instanced, unrolled), runs);
        }
    }

    /// The highlighted cells' faces as curved patches of `grid` rows, by the plain faces'
    /// pipelines (their records say they are gold): both passes.
    fn draw_curved_gold_faces(
        pipes: &Pipelines,
        pass: &mut wgpu::RenderPass<'_>,
        mesh: &GpuMesh,
        grid: u32,
    ) {
        pass.set_vertex_buffer(0, mesh.gold_triangles.slice(..));
        let curved = Self::instanced(pipes, grid);
        for pipeline in [&curved.face_attenuate, &curved.face_add] {
            pass.set_pipeline(pipeline.get());
            pass.draw(0..3 * grid * grid, 0..mesh.gold_triangle_count);
        }
    }

    /// The translucent faces' two passes: unrolled when flat and they fit, instanced
    /// otherwise (curved, each triangle takes the grid its picture needs).
    fn draw_faces(
        pipes: &Pipelines,
        pass: &mut wgpu::RenderPass<'_>,
        mesh: &GpuMesh,
        sub: Subdivision,
    ) {
        let unrolled = mesh
            .unrolled
            .triangles
            .as_ref()
            .filter(|_| sub.face_grid <= 1);
        if let Some(triangles) = unrolled {
            pass.set_vertex_buffer(0, triangles.slice(..));
            let unrolled = &pipes.unrolled;
            for pipeline in [&unrolled.face_attenuate, &unrolled.face_add] {
                pass.set_pipeline(pipeline.get());
                pass.draw(0..3 * mesh.triangle_count, 0..1);
            }
            return;
        }
        pass.set_vertex_buffer(0, mesh.triangles.slice(..));
        let instanced = Self::instanced(pipes, sub.face_grid);
        for pipeline in [&instanced.face_attenuate, &instanced.face_add] {
            pass.set_pipeline(pipeline.get());
            pass.draw(0..3 * sub.face_grid * sub.face_grid, 0..mesh.triangle_count);
        }
    }

    /// The instanced layers for `pieces` segments or grid rows: the straight twins for one.
    fn instanced(pipes: &Pipelines, pieces: u32) -> &InstancedLayers {
        if pieces <= 1 {
            &pipes.straight
        } else {
            &pipes.curved
        }
    }

    /// The edges: unrolled when straight and they fit, instanced otherwise.
    fn draw_edges(
        pipes: &Pipelines,
        pass: &mut wgpu::RenderPass<'_>,
        mesh: &GpuMesh,
        sub: Subdivision,
    ) {
        let unrolled = mesh
            .unrolled
            .edges
            .as_ref()
            .filter(|_| sub.edge_segments <= 1);
        if let Some(edges) = unrolled {
            pass.set_pipeline(pipes.unrolled.edge_quads.get());
            pass.set_vertex_buffer(0, edges.slice(..));
            pass.draw(0..6 * mesh.edge_count, 0..1);
            return;
        }
        pass.set_pipeline(Self::instanced(pipes, sub.edge_segments).edge_quads.get());
        pass.set_vertex_buffer(0, mesh.edges.slice(..));
        pass.draw(0..6 * sub.edge_segments, 0..mesh.edge_count);
    }

    /// The solid style: opaque cell faces with a depth test, then their edges tested
    /// against them (no vertex dots: they would not sit on shrunk cells).
    fn paint_solid(
        pipes: &Pipelines,
        pass: &mut wgpu::RenderPass<'_>,
        mesh: &GpuMesh,
        layers: Layers,
        runs: &DrawRuns,
    ) {
        let u = &pipes.unrolled;
        if layers.faces {
            let faces = (&pipes.solid_cell_faces, &u.solid_cell_faces);
            Self::draw_cell_faces(pass, mesh, faces, &runs.triangles);
        }
        if layers.edges {
            let edges = (&pipes.solid_cell_edges, &u.solid_cell_edges);
            Self::draw_cell_edges(pass, mesh, edges, &runs.edges);
        }
    }

    /// The runs `runs` of the cells' face triangles with one of their pipelines
    /// (instanced, unrolled): unrolled where they fit, else one instance a triangle.
    fn draw_cell_faces(
        pass: &mut wgpu::RenderPass<'_>,
        mesh: &GpuMesh,
        (instanced, unrolled): (&LazyPipeline, &LazyPipeline),
        runs: &[Range<u32>],
    ) {
        let runs = within(runs, mesh.cell_triangle_count);
        if let Some(triangles) = &mesh.unrolled.cell_triangles {
            pass.set_pipeline(unrolled.get());
            pass.set_vertex_buffer(0, triangles.slice(..));
            for r in runs {
                pass.draw(3 * r.start..3 * r.end, 0..1);
            }
        } else {
            pass.set_pipeline(instanced.get());
            pass.set_vertex_buffer(0, mesh.cell_triangles.slice(..));
            for r in runs {
                pass.draw(0..3, r);
            }
        }
    }

    /// The runs `runs` of the cells' edges with one of their pipelines (instanced,
    /// unrolled): unrolled indexed quads where they fit, else one four-vertex strip
    /// instance an edge.
    fn draw_cell_edges(
        pass: &mut wgpu::RenderPass<'_>,
        mesh: &GpuMesh,
        (instanced, unrolled): (&LazyPipeline, &LazyPipeline),
        runs: &[Range<u32>],
    ) {
        let runs = within(runs, mesh.cell_edge_count);
        if let (Some(edges), Some(indices)) =
            (&mesh.unrolled.cell_edges, &mesh.unrolled.quad_indices)
        {
            pass.set_pipeline(unrolled.get());
            pass.set_vertex_buffer(0, edges.slice(..));
            pass.set_index_buffer(indices.slice(..), wgpu::IndexFormat::Uint32);
            for r in runs {
                pass.draw_indexed(6 * r.start..6 * r.end, 0, 0..1);
            }
        } else {
            pass.set_pipeline(instanced.get());
            pass.set_vertex_buffer(0, mesh.cell_edges.slice(..));
            for r in runs {
                pass.draw(0..4, r);
            }
        }
    }

    /// The depth attachment format the pipelines were built for, if any.
    #[must_use]
    pub fn depth_format(&self) -> Option<wgpu::TextureFormat> {
        self.depth
    }

    /// Writes the slice view's uniform (its own viewport and camera) into [`SLICE_SLOT`].
    pub fn prepare_slice(&self, queue: &wgpu::Queue, frame: &FrameUniform) {
        self.hold(SLICE_SLOT, frame.flags);
        queue.write_buffer(
            &self.uniform,
            SLOT_STRIDE * SLICE_SLOT as u64,
            bytemuck::bytes_of(frame),
        );
        self.uploads
            .frame_bytes
            .fetch_add(FRAME_UNIFORM_SIZE as u64, Ordering::Relaxed);
    }

    /// Draws the section by the hyperplane from the uniform in [`SLICE_SLOT`]: solid lit
    /// faces toward the camera (polytopes), then the section's edges.
    pub fn paint_slice(&self, pass: &mut wgpu::RenderPass<'_>) {
        let Some(mesh) = &self.mesh else { return };
        let offset = (SLOT_STRIDE * SLICE_SLOT as u64) as u32;
        pass.set_bind_group(0, &self.bind_group, &[offset]);
        let pipes = self.pipes_for(SLICE_SLOT);
        if mesh.cell_triangle_count > 0 {
            pass.set_vertex_buffer(0, mesh.cell_triangles.slice(..));
            pass.set_pipeline(pipes.slice_faces.get());
            pass.draw(0..6, 0..mesh.cell_triangle_count);
            pass.set_pipeline(pipes.slice_cell_edges.get());
            pass.draw(0..4, 0..mesh.cell_triangle_count);
        } else if mesh.triangle_count > 0 {
            pass.set_vertex_buffer(0, mesh.triangles.slice(..));
            pass.set_pipeline(pipes.slice_edges.get());
            pass.draw(0..4, 0..mesh.triangle_count);
        }
    }

    /// Draws the hyperplane's trace, the section's outline, inside the projection (slot 0).
    pub fn paint_trace(&self, pass: &mut wgpu::RenderPass<'_>) {
        let Some(mesh) = &self.mesh else { return };
        if mesh.triangle_count == 0 {
            return;
        }
        pass.set_bind_group(0, &self.bind_group, &[0]);
        pass.set_vertex_buffer(0, mesh.triangles.slice(..));
        pass.set_pipeline(self.pipes_for(0).slice_trace.get());
        // As many segments as the edges take (one when straight); each drops the rest.
        let segments = self.subdivision().edge_segments.max(1);
        pass.draw(0..6 * segments, 0..mesh.triangle_count);
    }

    /// The frame's pipeline layout, for pipelines that share the uniform (benchmarks).
    #[must_use]
    pub fn pipeline_layout(&self) -> &wgpu::PipelineLayout {
        &self.layout
    }

    /// The frame uniform's buffer (slot 0 at offset 0), for passes of their own.
    #[must_use]
    pub fn frame_buffer(&self) -> &wgpu::Buffer {
        &self.uniform
    }

    /// The frame uniform's bind group layout (group 0 of every scene pipeline).
    #[must_use]
    pub fn frame_layout(&self) -> &wgpu::BindGroupLayout {
        &self.bind_layout
    }

    /// Binds slot 0 of the frame uniform (what [`Self::prepare`] wrote) to group 0.
    pub fn bind_frame(&self, pass: &mut wgpu::RenderPass<'_>) {
        pass.set_bind_group(0, &self.bind_group, &[0]);
    }

    /// Binds uniform slot `slot` (0: the frame, [`SECOND_EYE_SLOT`]: a stereo pair's
    /// second eye) to group 0.
    pub fn bind_frame_at(&self, pass: &mut wgpu::RenderPass<'_>, slot: usize) {
        pass.set_bind_group(0, &self.bind_group, &[slot_offset(slot)]);
    }
}
