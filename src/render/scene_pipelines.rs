//! The scene's render pipelines for one target format, sample count and value of the frame's
//! flags: the projection's layers, the solid cells and the slice view, all sharing the
//! frame's bind group layout.

use wgpu::PrimitiveTopology::{TriangleList, TriangleStrip};
use wgpu::VertexStepMode::{Instance, Vertex};

use super::pipeline::{DepthUse, LazyContext, LazyPipeline, Recipe};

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
/// of the frame's flags, each built the first time it is drawn with.
#[derive(Debug)]
pub struct Pipelines {
    /// The frame's flags they are for.
    pub flags: u32,
    pub solid_cell_faces: LazyPipeline,
    pub solid_cell_edges: LazyPipeline,
    pub slice_faces: LazyPipeline,
    pub slice_cell_edges: LazyPipeline,
    pub slice_edges: LazyPipeline,
    pub slice_trace: LazyPipeline,
    pub points: LazyPipeline,
    /// Edges and faces drawn one instance each, curved: each takes the segments or grid its
    /// picture needs.
    pub curved: InstancedLayers,
    /// Their twins with the arc code compiled out, for straight edges and flat faces too big
    /// to unroll.
    pub straight: InstancedLayers,
    /// Straight edges, flat faces and points again, reading unrolled vertex lists (see
    /// `gpu_mesh::Unrolled`).
    pub unrolled: UnrolledPipelines,
    pub cell_edges: LazyPipeline,
    pub cell_face_attenuate: LazyPipeline,
    pub cell_face_add: LazyPipeline,
}

/// The layers that may be curved, drawn one instance an edge or triangle.
#[derive(Debug)]
pub struct InstancedLayers {
    pub edge_quads: LazyPipeline,
    pub face_attenuate: LazyPipeline,
    pub face_add: LazyPipeline,
}

/// Straight edges, flat faces, vertex sprites and the cells' layers from unrolled vertex
/// lists.
#[derive(Debug)]
pub struct UnrolledPipelines {
    pub edge_quads: LazyPipeline,
    pub points: LazyPipeline,
    pub face_attenuate: LazyPipeline,
    pub face_add: LazyPipeline,
    pub solid_cell_faces: LazyPipeline,
    pub solid_cell_edges: LazyPipeline,
    pub cell_edges: LazyPipeline,
    pub cell_face_attenuate: LazyPipeline,
    pub cell_face_add: LazyPipeline,
}

/// The recipe of an instanced pipeline that ignores the depth buffer; the others change a
/// field or two.
const fn recipe(
    label: &'static str,
    vs: &'static str,
    fs: &'static str,
    topology: wgpu::PrimitiveTopology,
    blend: wgpu::BlendState,
) -> Recipe {
    Recipe {
        label,
        vs,
        fs,
        step: Instance,
        topology,
        blend,
        depth: DepthUse::Ignore,
        straight: false,
    }
}

/// Edges as six vertices a segment (a curved edge's segments are separate quads), and the
/// faces' two passes, straight or curved.
const fn instanced(straight: bool) -> [Recipe; 3] {
    let edges = recipe("edge quads", "vs_edge", "fs_edge", TriangleList, ALPHA_OVER);
    let attenuate = recipe(
        "faces ×(1−α)",
        "vs_face",
        "fs_face_attenuate",
        TriangleList,
        ATTENUATE,
    );
    let add = recipe("faces +α·c", "vs_face", "fs_face_add", TriangleList, ADD);
    [
        Recipe { straight, ..edges },
        Recipe {
            straight,
            ..attenuate
        },
        Recipe { straight, ..add },
    ]
}

/// The unrolled layers' recipe: straight, stepped per vertex.
const fn unrolled(
    label: &'static str,
    vs: &'static str,
    fs: &'static str,
    blend: wgpu::BlendState,
) -> Recipe {
    Recipe {
        step: Vertex,
        straight: true,
        ..recipe(label, vs, fs, TriangleList, blend)
    }
}

impl Pipelines {
    /// Names them all; each is built when first drawn with.
    #[must_use]
    pub fn build(lazy: &LazyContext) -> Self {
        let pipe = |r| lazy.pipeline(r);
        let layers = |straight| {
            let [edge_quads, face_attenuate, face_add] = instanced(straight).map(pipe);
            InstancedLayers {
                edge_quads,
                face_attenuate,
                face_add,
            }
        };
        let cell_face = |label, fs, blend| recipe(label, "vs_cell_face", fs, TriangleList, blend);
        let cell_edges = recipe(
            "cell edges",
            "vs_cell_edge",
            "fs_edge",
            TriangleStrip,
            ALPHA_OVER,
        );
        let slice_edge = |label, vs| recipe(label, vs, "fs_edge", TriangleStrip, ALPHA_OVER);
        Self {
            flags: lazy.flags(),
            solid_cell_faces: pipe(Recipe {
                depth: DepthUse::TestWrite,
                ..cell_face(
                    "solid cell faces",
                    "fs_face_solid",
                    wgpu::BlendState::REPLACE,
                )
            }),
            solid_cell_edges: pipe(Recipe {
                label: "solid cell edges",
                depth: DepthUse::Test,
                ..cell_edges
            }),
            slice_faces: pipe(recipe(
                "slice faces",
                "vs_slice_face",
                "fs_slice_face",
                TriangleList,
                wgpu::BlendState::REPLACE,
            )),
            slice_cell_edges: pipe(recipe(
                "slice cell edges",
                "vs_slice_cell_edge",
                "fs_edge",
                TriangleStrip,
                ALPHA_OVER,
            )),
            slice_edges: pipe(slice_edge("slice edges", "vs_slice_edge")),
            // A list: the trace is a polyline, six vertices a segment, when curved.
            slice_trace: pipe(recipe(
                "slice trace",
                "vs_slice_trace",
                "fs_edge",
                TriangleList,
                ALPHA_OVER,
            )),
            points: pipe(recipe(
                "points",
                "vs_point",
                "fs_point",
                TriangleList,
                ALPHA_OVER,
            )),
            curved: layers(false),
            straight: layers(true),
            unrolled: UnrolledPipelines {
                edge_quads: pipe(unrolled("edges unrolled", "vs_edge", "fs_edge", ALPHA_OVER)),
                points: pipe(unrolled(
                    "points unrolled",
                    "vs_point",
                    "fs_point",
                    ALPHA_OVER,
                )),
                face_attenuate: pipe(unrolled(
                    "faces unrolled ×(1−α)",
                    "vs_face",
                    "fs_face_attenuate",
                    ATTENUATE,
                )),
                face_add: pipe(unrolled(
                    "faces unrolled +α·c",
                    "vs_face",
                    "fs_face_add",
                    ADD,
                )),
                solid_cell_faces: pipe(Recipe {
                    depth: DepthUse::TestWrite,
                    ..unrolled(
                        "solid cell faces unrolled",
                        "vs_cell_face",
                        "fs_face_solid",
                        wgpu::BlendState::REPLACE,
                    )
                }),
                solid_cell_edges: pipe(Recipe {
                    depth: DepthUse::Test,
                    ..unrolled(
                        "solid cell edges unrolled",
                        "vs_cell_edge",
                        "fs_edge",
                        ALPHA_OVER,
                    )
                }),
                cell_edges: pipe(unrolled(
                    "cell edges unrolled",
                    "vs_cell_edge",
                    "fs_edge",
                    ALPHA_OVER,
                )),
                cell_face_attenuate: pipe(unrolled(
                    "cell faces unrolled ×(1−α)",
                    "vs_cell_face",
                    "fs_face_attenuate",
                    ATTENUATE,
                )),
                cell_face_add: pipe(unrolled(
                    "cell faces unrolled +α·c",
                    "vs_cell_face",
                    "fs_face_add",
                    ADD,
                )),
            },
            cell_edges: pipe(cell_edges),
            cell_face_attenuate: pipe(cell_face(
                "cell faces ×(1−α)",
                "fs_face_attenuate",
                ATTENUATE,
            )),
            cell_face_add: pipe(cell_face("cell faces +α·c", "fs_face_add", ADD)),
        }
    }

    /// How many of them have been built.
    #[must_use]
    pub fn built(&self) -> usize {
        self.all().iter().filter(|p| p.is_built()).count()
    }

    /// Builds every one of them now (a worker's warm-up before the view needs them).
    pub fn build_all(&self) {
        for p in self.all() {
            let _ = p.get();
        }
    }

    fn all(&self) -> [&LazyPipeline; 25] {
        let (c, s, u) = (&self.curved, &self.straight, &self.unrolled);
        [
            &self.solid_cell_faces,
            &self.solid_cell_edges,
            &self.slice_faces,
            &self.slice_cell_edges,
            &self.slice_edges,
            &self.slice_trace,
            &self.points,
            &c.edge_quads,
            &c.face_attenuate,
            &c.face_add,
            &s.edge_quads,
            &s.face_attenuate,
            &s.face_add,
            &u.edge_quads,
            &u.points,
            &u.face_attenuate,
            &u.face_add,
            &u.solid_cell_faces,
            &u.solid_cell_edges,
            &u.cell_edges,
            &u.cell_face_attenuate,
            &u.cell_face_add,
            &self.cell_edges,
            &self.cell_face_attenuate,
            &self.cell_face_add,
        ]
    }
}
