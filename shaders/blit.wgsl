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
