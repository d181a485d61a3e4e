//! The frame's flags are the shaders' pipeline constant: a renderer keeps a pipeline set for
//! each value it draws, picks the set by the flags of the frame it draws, and keeps a
//! bounded number of sets, whose pipelines are built as they are first drawn with.

use crate::common;

use hyperarc::math::{Plane, Rot4};
use hyperarc::mesh;
use hyperarc::render::{FrameFlags, FrameUniform, HeadlessRender, Layers};
use hyperarc::scene::Scene;

const SIZE: [u32; 2] = [160, 120];

/// The tesseract in the default style, at a generic orientation.
struct Fixture {
    frame: FrameUniform,
    layers: Layers,
    background: [f32; 3],
}

impl Fixture {
    /// `None` after a loud skip where there is no GPU and none is required.
    fn new(test: &str) -> Option<Self> {
        common::gpu::gpu_or_skip(test)?;
        let scene = Scene::default();
        let p = |plane, deg: f64| Rot4::from_plane_angle(plane, deg.to_radians()).expect("finite");
        let rot = p(Plane::Xw, 25.0) * p(Plane::Yz, 35.0) * p(Plane::Zw, 15.0);
        let radius = mesh::tesseract().circumradius();
        Some(Self {
            frame: FrameUniform::new(&scene.view(), &rot, SIZE, 1.0, radius),
            layers: Layers::from_style(&scene.style),
            background: scene.style.background,
        })
    }

    fn renderer() -> HeadlessRender {
        HeadlessRender::new(true, &mesh::tesseract()).expect("renderer")
    }

    /// The frame drawn with these `flags` by `r`.
    fn draw(&self, r: &HeadlessRender, flags: u32) -> Vec<u8> {
        let frame = FrameUniform {
            flags,
            ..self.frame
        };
        let target = r.target(SIZE).expect("target");
        target
            .render(&r.gpu, &r.renderer, &frame, self.layers, self.background)
            .expect("render")
    }
}

/// Switching between styles whose flags differ draws, each time, the bytes a renderer that
/// only ever drew that style draws.
#[test]
fn each_frame_is_drawn_with_the_pipelines_of_its_flags() {
    let Some(fx) = Fixture::new("each_frame_is_drawn_with_the_pipelines_of_its_flags") else {
        return;
    };
    let default = fx.frame.flags;
    assert_ne!(
        default & FrameFlags::COLOR_BY_W,
        0,
        "the default colours by w"
    );
    let flags = [
        default,
        default & !FrameFlags::COLOR_BY_W,
        // (Coloured by w, the Hopf colour would not show.)
        (default & !FrameFlags::COLOR_BY_W) | FrameFlags::COLOR_BY_HOPF,
    ];
    let alone: Vec<Vec<u8>> = flags
        .iter()
        .map(|f| fx.draw(&Fixture::renderer(), *f))
        .collect();
    // The three styles look different, so drawing one with another's pipelines would show.
    for (a, b) in [(0, 1), (0, 2), (1, 2)] {
        assert!(alone[a] != alone[b], "styles {a} and {b} look alike");
    }
    let shared = Fixture::renderer();
    for round in 0..2 {
        for (i, f) in flags.iter().enumerate() {
            assert!(fx.draw(&shared, *f) == alone[i], "round {round}, style {i}");
        }
    }
    assert_eq!(
        shared.renderer.pipeline_sets(),
        flags,
        "one set each, reused"
    );
    // Drawing the first again makes it the most recently used.
    fx.draw(&shared, flags[0]);
    assert_eq!(
        shared.renderer.pipeline_sets(),
        [flags[1], flags[2], flags[0]]
    );
}

/// Past eight values of the flags the least recently drawn set goes, and drawing its
/// flags again builds it anew, drawing the same bytes.
#[test]
fn the_renderer_keeps_at_most_eight_sets() {
    let Some(fx) = Fixture::new("the_renderer_keeps_at_most_eight_sets") else {
        return;
    };
    let r = Fixture::renderer();
    let first = fx.draw(&r, 0);
    for flags in 1..9 {
        fx.draw(&r, flags);
    }
    assert_eq!(r.renderer.pipeline_sets(), (1..9).collect::<Vec<u32>>());
    assert!(fx.draw(&r, 0) == first, "rebuilt, the set draws as before");
    assert_eq!(
        r.renderer.pipeline_sets(),
        (2..9).chain([0]).collect::<Vec<u32>>()
    );
}

/// A set's pipelines are built as they are first drawn with: the default style of the
/// tesseract draws four (the faces' two passes, the edges and the vertex dots), and drawing
/// it again builds none.
#[test]
fn a_style_builds_only_the_pipelines_it_draws() {
    let Some(fx) = Fixture::new("a_style_builds_only_the_pipelines_it_draws") else {
        return;
    };
    let r = Fixture::renderer();
    let built = || r.renderer.pipelines_built();
    assert_eq!(built(), 0, "none before the first frame");
    fx.draw(&r, fx.frame.flags);
    assert_eq!(built(), 4);
    fx.draw(&r, fx.frame.flags);
    assert_eq!(built(), 4);
}
