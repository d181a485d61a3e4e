// The benchmarks' baselines: wgpu's 1-px LineList transformed on the GPU, and lines from
// positions the CPU rotated and projected. Not used by the viewer. Follows `common.wgsl`.

struct LineOut {
    @builtin(position) position: vec4<f32>,
    @location(0) color: vec4<f32>,
}

// wgpu's 1-px LineList, transformed on the GPU like the quads.
@vertex
fn vs_line(@location(0) v4: vec4<f32>) -> LineOut {
    var out: LineOut;
    let v = world4_from_model4(v4);
    out.position = clip_from_world4(v);
    if v.w > w_limit() {
        out.position = culled();
    }
    out.color = shade(v.w, frame.edge_color);
    return out;
}

// The CPU-transform baseline: positions arrive already rotated and projected to 3D.
@vertex
fn vs_line_view3(@location(0) v3: vec4<f32>) -> LineOut {
    var out: LineOut;
    out.position = frame.clip_from_view3 * vec4<f32>(v3.xyz, 1.0);
    out.color = shade(v3.w, frame.edge_color);
    return out;
}

@fragment
fn fs_line(in: LineOut) -> @location(0) vec4<f32> {
    return in.color;
}
