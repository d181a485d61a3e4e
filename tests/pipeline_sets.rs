//! The frame's flags are the shaders' pipeline constant: a renderer keeps a pipeline set for
//! each value it draws, picks the set by the flags of the frame it draws, and keeps a
//! bounded number of sets, whose pipelines are built as they are first drawn with.

mod common;

use hyperarc::math::{Plane, Rot4};
use hyperarc::mesh;
use hyperarc::render::{FrameFlags, FrameUniform, HeadlessRender, Layers};
use hyperarc::scene::Scene;

const SIZE: [u32; 2] = [160, 120];

fn generic() -> Rot4 {
    let p = |plane, deg: f64| Rot4::from_plane_angle(plane, deg.to_radians()).expect("finite");
    p(Plane::Xw, 25.0) * p(Plane::Yz, 35.0) * p(Plane::Zw, 15.0)
}

/// Switching between styles whose flags differ draws, each time, the bytes a renderer that
/// only ever drew that style draws.
#[test]
fn each_frame_is_drawn_with_the_pipelines_of_its_flags() {
    let tess = mesh::tesseract();
    if common::gpu::gpu_or_skip("each_frame_is_drawn_with_the_pipelines_of_its_flags").is_none() {
        return;
    }
    let scene = Scene::default();
    let frame = FrameUniform::new(&scene.view(), &generic(), SIZE, 1.0, tess.circumradius());
    assert_ne!(
        frame.flags & FrameFlags::COLOR_BY_W,
        0,
        "the default colours by w"
    );
    let with = |flags| FrameUniform { flags, ..frame };
    let frames = [
        with(frame.flags),
        with(frame.flags & !FrameFlags::COLOR_BY_W),
        // (Coloured by w, the Hopf colour would not show.)
        with((frame.flags & !FrameFlags::COLOR_BY_W) | FrameFlags::COLOR_BY_HOPF),
    ];
    let layers = Layers::from_style(&scene.style);
    let bg = scene.style.background;
    let draw = |r: &HeadlessRender, f: &FrameUniform| {
        let target = r.target(SIZE).expect("target");
        target
            .render(&r.gpu, &r.renderer, f, layers, bg)
            .expect("render")
    };
    let alone: Vec<Vec<u8>> = frames
        .iter()
        .map(|f| draw(&HeadlessRender::new(true, &tess).expect("renderer"), f))
        .collect();
    // The three styles look different, so drawing one with another's pipelines would show.
    for (a, b) in [(0, 1), (0, 2), (1, 2)] {
        assert!(alone[a] != alone[b], "styles {a} and {b} look alike");
    }
    let shared = HeadlessRender::new(true, &tess).expect("renderer");
    for round in 0..2 {
        for (i, f) in frames.iter().enumerate() {
            assert!(draw(&shared, f) == alone[i], "round {round}, style {i}");
        }
    }
    let flags: Vec<u32> = frames.iter().map(|f| f.flags).collect();
    assert_eq!(
        shared.renderer.pipeline_sets(),
        flags,
        "one set each, reused"
    );
    // Drawing the first again makes it the most recently used.
    draw(&shared, &frames[0]);
    assert_eq!(
        shared.renderer.pipeline_sets(),
        [flags[1], flags[2], flags[0]]
    );
}

/// Past eight values of the flags the least recently drawn set goes, and drawing its
/// flags again builds it anew, drawing the same bytes.
#[test]
fn the_renderer_keeps_at_most_eight_sets() {
    let tess = mesh::tesseract();
    if common::gpu::gpu_or_skip("the_renderer_keeps_at_most_eight_sets").is_none() {
        return;
    }
    let scene = Scene::default();
    let frame = FrameUniform::new(&scene.view(), &generic(), SIZE, 1.0, tess.circumradius());
    let layers = Layers::from_style(&scene.style);
    let bg = scene.style.background;
    let r = HeadlessRender::new(true, &tess).expect("renderer");
    let target = r.target(SIZE).expect("target");
    let draw = |flags: u32| {
        let f = FrameUniform { flags, ..frame };
        target
            .render(&r.gpu, &r.renderer, &f, layers, bg)
            .expect("render")
    };
    let first = draw(0);
    for flags in 1..9 {
        draw(flags);
    }
    assert_eq!(r.renderer.pipeline_sets(), (1..9).collect::<Vec<u32>>());
    assert!(draw(0) == first, "rebuilt, the set draws as before");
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
    let tess = mesh::tesseract();
    if common::gpu::gpu_or_skip("a_style_builds_only_the_pipelines_it_draws").is_none() {
        return;
    }
    let scene = Scene::default();
    let r = HeadlessRender::new(true, &tess).expect("renderer");
    assert_eq!(
        r.renderer.pipelines_built(),
        0,
        "none before the first frame"
    );
    r.render(&scene.view(), &generic(), SIZE).expect("render");
    assert_eq!(r.renderer.pipelines_built(), 4);
    r.render(&scene.view(), &generic(), SIZE).expect("render");
    assert_eq!(r.renderer.pipelines_built(), 4);
}
