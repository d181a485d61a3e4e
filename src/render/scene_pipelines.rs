//! The scene's render pipelines for one target format, sample count and value of the frame's
//! flags: the projection's layers, the solid cells and the slice view, all sharing the
//! frame's bind group layout.

use super::pipeline::{DepthUse, PipelineContext, PipelineSpec, layout_of, vec4_attributes};

const ALPHA_OVER: wgpu::BlendState = wgpu::BlendState::ALPHA_BLENDING;

const ATTENUATE: wgpu::BlendState = wgpu::BlendState {
    color: wgpu::BlendComponent {
        src_factor: wgpu::BlendFactor::Zero,
        dst_factor: wgpu::BlendFactor::OneMinusSrcAlpha,
        operation: wgpu::BlendOperation::Add,
    },
    alpha: KEEP_ALPHA,
};

const ADD: wgpu::BlendState = wgpu::BlendState {
    color: wgpu::BlendComponent {
        src_factor: wgpu::BlendFactor::One,
        dst_factor: wgpu::BlendFactor::One,
        operation: wgpu::BlendOperation::Add,
    },
    alpha: KEEP_ALPHA,
};

const KEEP_ALPHA: wgpu::BlendComponent = wgpu::BlendComponent {
    src_factor: wgpu::BlendFactor::Zero,
    dst_factor: wgpu::BlendFactor::One,
    operation: wgpu::BlendOperation::Add,
};

/// Every pipeline a [`super::SceneRenderer`] draws with, for one sample count and one value
/// of the frame's flags.
#[derive(Debug)]
pub struct Pipelines {
    /// The frame's flags they were built for.
    pub flags: u32,
    pub solid_cell_faces: wgpu::RenderPipeline,
    pub solid_cell_edges: wgpu::RenderPipeline,
    pub slice_faces: wgpu::RenderPipeline,
    pub slice_cell_edges: wgpu::RenderPipeline,
    pub slice_edges: wgpu::RenderPipeline,
    pub slice_trace: wgpu::RenderPipeline,
    pub points: wgpu::RenderPipeline,
    /// Edges and faces drawn one instance each, curved: each takes the segments or grid its
    /// picture needs.
    pub curved: InstancedLayers,
    /// Their twins with the arc code compiled out, for straight edges and flat faces too big
    /// to unroll.
    pub straight: InstancedLayers,
    /// Straight edges, flat faces and points again, reading unrolled vertex lists (see
    /// `gpu_mesh::Unrolled`).
    pub unrolled: UnrolledPipelines,
    pub cell_edges: wgpu::RenderPipeline,
    pub cell_face_attenuate: wgpu::RenderPipeline,
    pub cell_face_add: wgpu::RenderPipeline,
}

/// The layers that may be curved, drawn one instance an edge or triangle.
#[derive(Debug)]
pub struct InstancedLayers {
    pub edge_quads: wgpu::RenderPipeline,
    pub face_attenuate: wgpu::RenderPipeline,
    pub face_add: wgpu::RenderPipeline,
}

/// Straight edges, flat faces and vertex sprites from unrolled vertex lists.
#[derive(Debug)]
pub struct UnrolledPipelines {
    pub edge_quads: wgpu::RenderPipeline,
    pub points: wgpu::RenderPipeline,
    pub face_attenuate: wgpu::RenderPipeline,
    pub face_add: wgpu::RenderPipeline,
}

impl Pipelines {
    /// Builds them all (a few milliseconds each on a software rasteriser).
    #[must_use]
    pub fn build(ctx: &PipelineContext<'_>) -> Self {
        let (a1, a3, a5, a6, a7) = (
            vec4_attributes(1),
            vec4_attributes(3),
            vec4_attributes(5),
            vec4_attributes(6),
            vec4_attributes(7),
        );
        use wgpu::PrimitiveTopology::{TriangleList, TriangleStrip};
        use wgpu::VertexStepMode::{Instance, Vertex};
        let spec = |label, vs, fs, buffer, topology, blend| PipelineSpec {
            label,
            vs,
            fs,
            buffer,
            topology,
            blend,
            depth: DepthUse::Ignore,
            straight: false,
        };
        let instanced = |straight| {
            let built = |label, vs, fs, buffer, blend| {
                // Six vertices a segment: a curved edge's segments are separate quads.
                let spec = spec(label, vs, fs, buffer, TriangleList, blend);
                ctx.build(PipelineSpec { straight, ..spec })
            };
            InstancedLayers {
                edge_quads: built(
                    "edge quads",
                    "vs_edge",
                    "fs_edge",
                    layout_of(&a3, Instance),
                    ALPHA_OVER,
                ),
                face_attenuate: built(
                    "faces ×(1−α)",
                    "vs_face",
                    "fs_face_attenuate",
                    layout_of(&a6, Instance),
                    ATTENUATE,
                ),
                face_add: built(
                    "faces +α·c",
                    "vs_face",
                    "fs_face_add",
                    layout_of(&a6, Instance),
                    ADD,
                ),
            }
        };
        let points = ctx.build(spec(
            "points",
            "vs_point",
            "fs_point",
            layout_of(&a1, Instance),
            TriangleList,
            ALPHA_OVER,
        ));
        let unrolled = |label, vs, fs, attrs, blend| {
            let spec = spec(label, vs, fs, layout_of(attrs, Vertex), TriangleList, blend);
            ctx.build(PipelineSpec {
                straight: true,
                ..spec
            })
        };
        let unrolled = UnrolledPipelines {
            edge_quads: unrolled("edges unrolled", "vs_edge", "fs_edge", &a3, ALPHA_OVER),
            points: unrolled("points unrolled", "vs_point", "fs_point", &a1, ALPHA_OVER),
            face_attenuate: unrolled(
                "faces unrolled ×(1−α)",
                "vs_face",
                "fs_face_attenuate",
                &a6,
                ATTENUATE,
            ),
            face_add: unrolled("faces unrolled +α·c", "vs_face", "fs_face_add", &a6, ADD),
        };
        let cell_face = |label, fs, blend| {
            ctx.build(spec(
                label,
                "vs_cell_face",
                fs,
                layout_of(&a7, Instance),
                TriangleList,
                blend,
            ))
        };
        let cell_face_attenuate = cell_face("cell faces ×(1−α)", "fs_face_attenuate", ATTENUATE);
        let cell_face_add = cell_face("cell faces +α·c", "fs_face_add", ADD);
        let cell_edges = ctx.build(spec(
            "cell edges",
            "vs_cell_edge",
            "fs_edge",
            layout_of(&a5, Instance),
            TriangleStrip,
            ALPHA_OVER,
        ));
        let solid_cell_faces = ctx.build(PipelineSpec {
            depth: DepthUse::TestWrite,
            ..spec(
                "solid cell faces",
                "vs_cell_face",
                "fs_face_solid",
                layout_of(&a7, Instance),
                TriangleList,
                wgpu::BlendState::REPLACE,
            )
        });
        let solid_cell_edges = ctx.build(PipelineSpec {
            depth: DepthUse::Test,
            ..spec(
                "solid cell edges",
                "vs_cell_edge",
                "fs_edge",
                layout_of(&a5, Instance),
                TriangleStrip,
                ALPHA_OVER,
            )
        });
        let slice_faces = ctx.build(spec(
            "slice faces",
            "vs_slice_face",
            "fs_slice_face",
            layout_of(&a7, Instance),
            TriangleList,
            wgpu::BlendState::REPLACE,
        ));
        let slice_cell_edges = ctx.build(spec(
            "slice cell edges",
            "vs_slice_cell_edge",
            "fs_edge",
            layout_of(&a7, Instance),
            TriangleStrip,
            ALPHA_OVER,
        ));
        let slice_edge = |label, vs| {
            ctx.build(spec(
                label,
                vs,
                "fs_edge",
                layout_of(&a6, Instance),
                TriangleStrip,
                ALPHA_OVER,
            ))
        };
        let slice_edges = slice_edge("slice edges", "vs_slice_edge");
        let slice_trace = slice_edge("slice trace", "vs_slice_trace");
        Self {
            flags: ctx.flags,
            solid_cell_faces,
            solid_cell_edges,
            slice_faces,
            slice_cell_edges,
            slice_edges,
            slice_trace,
            points,
            curved: instanced(false),
            straight: instanced(true),
            unrolled,
            cell_edges,
            cell_face_attenuate,
            cell_face_add,
        }
    }
}
