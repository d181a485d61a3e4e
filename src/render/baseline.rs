//! The benchmarks' baselines, kept out of the viewer's renderer: wgpu's 1-px `LineList`
//! transformed on the GPU, and 1-px lines from positions the CPU rotated and projected
//! (uploaded every frame, as a CPU-side viewer does). They share the frame uniform and the
//! uploaded mesh of a [`SceneRenderer`].

use super::pipeline::{PipelineContext, PipelineSpec, layout_of, vec4_attributes};
use super::scene_renderer::SceneRenderer;
use super::shaders::BASELINE_WGSL;

/// The two baseline pipelines.
#[derive(Debug)]
pub struct BaselineRenderer {
    gpu_lines: wgpu::RenderPipeline,
    view3_lines: wgpu::RenderPipeline,
}

impl BaselineRenderer {
    /// Builds the pipelines for `renderer`'s targets and frames with these `flags`.
    #[must_use]
    pub fn new(device: &wgpu::Device, renderer: &SceneRenderer, flags: u32) -> Self {
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("baseline.wgsl"),
            source: wgpu::ShaderSource::Wgsl(BASELINE_WGSL.into()),
        });
        let ctx = PipelineContext {
            device,
            layout: renderer.pipeline_layout(),
            shader: &shader,
            format: renderer.format(),
            sample_count: renderer.sample_count(),
            depth: renderer.depth_format(),
            flags,
        };
        let lines = |label, vs| {
            let attributes = vec4_attributes(super::vertex::attributes_for(vs));
            ctx.build(PipelineSpec {
                label,
                vs,
                fs: "fs_line",
                buffer: layout_of(&attributes, wgpu::VertexStepMode::Vertex),
                topology: wgpu::PrimitiveTopology::LineList,
                blend: wgpu::BlendState::ALPHA_BLENDING,
                depth: super::pipeline::DepthUse::Ignore,
                straight: false,
            })
        };
        Self {
            gpu_lines: lines("edge lines", "vs_line"),
            view3_lines: lines("lines view3", "vs_line_view3"),
        }
    }

    /// The mesh's edges as 1-px lines, rotated and projected on the GPU.
    pub fn paint_gpu_lines(&self, pass: &mut wgpu::RenderPass<'_>, renderer: &SceneRenderer) {
        let Some(mesh) = renderer.mesh() else { return };
        renderer.bind_frame(pass);
        pass.set_pipeline(&self.gpu_lines);
        pass.set_vertex_buffer(0, mesh.line_points.slice(..));
        pass.set_index_buffer(mesh.line_indices.slice(..), wgpu::IndexFormat::Uint32);
        pass.draw_indexed(0..mesh.line_count * 2, 0, 0..1);
    }

    /// 1-px lines between `positions` the caller already rotated and projected (xyz, with
    /// w kept for colour), indexed by the mesh's edges.
    pub fn paint_view3_lines(
        &self,
        pass: &mut wgpu::RenderPass<'_>,
        renderer: &SceneRenderer,
        positions: &wgpu::Buffer,
        index_count: u32,
    ) {
        let Some(mesh) = renderer.mesh() else { return };
        renderer.bind_frame(pass);
        pass.set_pipeline(&self.view3_lines);
        pass.set_vertex_buffer(0, positions.slice(..));
        pass.set_index_buffer(mesh.line_indices.slice(..), wgpu::IndexFormat::Uint32);
        pass.draw_indexed(0..index_count, 0, 0..1);
    }
}
