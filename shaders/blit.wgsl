// Shows a finished picture (the 3D view's texture) in the callback's viewport: one
// triangle over the viewport, sampled at mip 0 with no blending. egui's own image pass
// costs several times more per pixel on a software rasteriser.
// Standalone: it uses nothing of common.wgsl.

@group(0) @binding(0) var picture: texture_2d<f32>;
@group(0) @binding(1) var picture_sampler: sampler;

struct BlitOut {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
};

@vertex
fn vs_blit(@builtin(vertex_index) index: u32) -> BlitOut {
    // (0,0), (2,0), (0,2) in uv: a triangle whose inside covers the unit square.
    let uv = vec2<f32>(f32((index << 1u) & 2u), f32(index & 2u));
    var out: BlitOut;
    out.position = vec4<f32>(uv.x * 2.0 - 1.0, 1.0 - uv.y * 2.0, 0.0, 1.0);
    out.uv = uv;
    return out;
}

@fragment
fn fs_blit(in: BlitOut) -> @location(0) vec4<f32> {
    return textureSampleLevel(picture, picture_sampler, in.uv, 0.0);
}

// The picture's brightness (Rec. 709 luma) in every channel: an anaglyph's eye, drawn
// through a write mask (red for the left eye, green and blue for the right).
@fragment
fn fs_luma(in: BlitOut) -> @location(0) vec4<f32> {
    let c = textureSampleLevel(picture, picture_sampler, in.uv, 0.0);
    let y = dot(c.rgb, vec3<f32>(0.2126, 0.7152, 0.0722));
    return vec4<f32>(y, y, y, 1.0);
}

// The same two, for a picture only an sRGB texture could hold (an adapter without sRGB
// views, as GL's) shown in a plain target: sampling decoded it, so it is encoded again and
// the bytes come out as the scene's shaders wrote them.
fn encode_srgb(c: vec3<f32>) -> vec3<f32> {
    let low = c * 12.92;
    let high = 1.055 * pow(c, vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(high, low, c <= vec3<f32>(0.0031308));
}

@fragment
fn fs_blit_encoded(in: BlitOut) -> @location(0) vec4<f32> {
    let c = textureSampleLevel(picture, picture_sampler, in.uv, 0.0);
    return vec4<f32>(encode_srgb(c.rgb), c.a);
}

@fragment
fn fs_luma_encoded(in: BlitOut) -> @location(0) vec4<f32> {
    let c = encode_srgb(textureSampleLevel(picture, picture_sampler, in.uv, 0.0).rgb);
    let y = dot(c, vec3<f32>(0.2126, 0.7152, 0.0722));
    return vec4<f32>(y, y, y, 1.0);
}
