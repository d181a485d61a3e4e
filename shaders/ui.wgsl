// The window's panels on a software rasteriser: egui's own meshes (positions in points,
// a texture coordinate, an sRGB colour with premultiplied alpha) drawn with one texture
// sample and no branch. egui-wgpu's shader branches on two uniforms (dithering and a
// manual four-tap filter); llvmpipe runs both sides of every branch for every pixel, and
// that cost most of the window's frame (BENCHMARKS.md). Standalone: it uses nothing of
// common.wgsl. The framebuffer is gamma-encoded (Rgba8Unorm or Bgra8Unorm), so colours are
// written as they come.

struct Ui {
    // The screen's size in points: positions arrive in points.
    screen_points: vec2<f32>,
    pad: vec2<f32>,
    // What the kept layer is cleared to where it is redrawn: egui's clear colour.
    fill: vec4<f32>,
};

@group(0) @binding(0) var<uniform> ui: Ui;
@group(1) @binding(0) var ui_texture: texture_2d<f32>;
@group(1) @binding(1) var ui_sampler: sampler;

struct UiOut {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
    @location(1) color: vec4<f32>,
};

// [u8; 4] in r, g, b, a order, read as a little-endian u32.
fn unpack_rgba8(c: u32) -> vec4<f32> {
    return vec4<f32>(
        f32(c & 255u),
        f32((c >> 8u) & 255u),
        f32((c >> 16u) & 255u),
        f32((c >> 24u) & 255u),
    ) / 255.0;
}

@vertex
fn vs_ui(
    @location(0) pos: vec2<f32>,
    @location(1) uv: vec2<f32>,
    @location(2) color: u32,
) -> UiOut {
    var out: UiOut;
    out.position = vec4<f32>(
        2.0 * pos.x / ui.screen_points.x - 1.0,
        1.0 - 2.0 * pos.y / ui.screen_points.y,
        0.0,
        1.0,
    );
    out.uv = uv;
    out.color = unpack_rgba8(color);
    return out;
}

@fragment
fn fs_ui(in: UiOut) -> @location(0) vec4<f32> {
    return in.color * textureSample(ui_texture, ui_sampler, in.uv);
}

// A run of shapes that sample only the atlas's white texel (panel fills, frames, lines:
// egui's untextured shapes), drawn without the sample: the same colour, and on llvmpipe
// the texture fetch was a sixth of the panels' frame.
@fragment
fn fs_ui_plain(in: UiOut) -> @location(0) vec4<f32> {
    return in.color;
}

// The kept layer (the panels under the 3D view, drawn again only where they changed):
// one triangle over the whole target, from its vertex index.
@vertex
fn vs_screen(@builtin(vertex_index) index: u32) -> @builtin(position) vec4<f32> {
    let uv = vec2<f32>(f32((index << 1u) & 2u), f32(index & 2u));
    return vec4<f32>(uv.x * 2.0 - 1.0, 1.0 - uv.y * 2.0, 0.0, 1.0);
}

// Clears the scissored part of the layer that is drawn again, to egui's clear colour.
@fragment
fn fs_fill() -> @location(0) vec4<f32> {
    return ui.fill;
}

// Copies the layer texel for texel: no filter, so the bytes come out as they were drawn.
@fragment
fn fs_copy(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    return textureLoad(ui_texture, vec2<i32>(position.xy), 0);
}
