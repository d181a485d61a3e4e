// The retina's layers composited back to front: each layer's colour over the picture with
// the layer's opacity (Frame.retina_axis.w), where a cell was seen (its id is not 0). In
// the boundaries mode only texels whose id differs from a neighbour's are kept: the cells'
// boundaries as thin shells in the volume.

// 1: only the cells' boundaries (a pipeline constant, not the uniform's mode: the filled
// view then reads one id a texel, not five).
override BOUNDARIES: u32 = 0u;

@group(1) @binding(0) var layer_color: texture_2d<f32>;
@group(1) @binding(1) var layer_cell: texture_2d<u32>;

@vertex
fn vs_composite(@builtin(vertex_index) vi: u32) -> @builtin(position) vec4<f32> {
    // One triangle over the whole target.
    let x = f32((vi << 1u) & 2u) * 2.0 - 1.0;
    let y = f32(vi & 2u) * 2.0 - 1.0;
    return vec4<f32>(x, y, 0.0, 1.0);
}

@fragment
fn fs_composite(@builtin(position) at: vec4<f32>) -> @location(0) vec4<f32> {
    let p = vec2<i32>(at.xy);
    let id = textureLoad(layer_cell, p, 0).x;
    if id == 0u {
        discard;
    }
    if BOUNDARIES == 1u {
        let last = vec2<i32>(textureDimensions(layer_cell)) - vec2<i32>(1, 1);
        var edge = false;
        for (var k = 0; k < 4; k++) {
            let d = select(vec2<i32>(0, 1 - 2 * (k & 1)), vec2<i32>(1 - 2 * (k & 1), 0), k < 2);
            let q = clamp(p + d, vec2<i32>(0, 0), last);
            edge = edge || textureLoad(layer_cell, q, 0).x != id;
        }
        if !edge {
            discard;
        }
    }
    let c = textureLoad(layer_color, p, 0);
    return vec4<f32>(c.rgb, frame.retina_axis.w);
}
