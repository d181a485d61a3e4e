// The retina's binning (after common.wgsl and scene.wgsl): a compute pass turns every
// cell tetrahedron into world4 once per frame and lists it under each layer its image
// crosses, and writes each layer's indirect draw; the layers then draw only the
// tetrahedra they cut (about 2 of 32 layers each), not all of them.

struct CellTri {
    a4: vec4<f32>,
    b4: vec4<f32>,
    c4: vec4<f32>,
    centroid4: vec4<f32>,
    normal4: vec4<f32>,
    info: vec4<f32>,
    color: vec4<f32>,
}

// A layer's indirect draw: 6 vertices from 6·layer (the layer), one instance per listed
// tetrahedron.
struct DrawArgs {
    vertex_count: u32,
    instance_count: atomic<u32>,
    first_vertex: u32,
    first_instance: u32,
}

// The compute pass's bindings (bindings 0..4 of group 1)...
@group(1) @binding(0) var<storage, read> cell_tris: array<CellTri>;
@group(1) @binding(1) var<storage, read_write> corners: array<vec4<f32>>;
@group(1) @binding(2) var<storage, read_write> lists: array<u32>;
@group(1) @binding(3) var<storage, read_write> draws: array<DrawArgs>;
// ...and the draws' own, read-only (a vertex stage may not write storage).
@group(1) @binding(4) var<storage, read> drawn_tris: array<CellTri>;
@group(1) @binding(5) var<storage, read> drawn_corners: array<vec4<f32>>;
@group(1) @binding(6) var<storage, read> drawn_lists: array<u32>;

@compute @workgroup_size(64)
fn cs_retina_reset(@builtin(global_invocation_id) id: vec3<u32>) {
    let layer = id.x;
    if layer < frame.retina_layers && layer < arrayLength(&draws) {
        draws[layer].vertex_count = 6u;
        atomicStore(&draws[layer].instance_count, 0u);
        draws[layer].first_vertex = 6u * layer;
        draws[layer].first_instance = 0u;
    }
}

@compute @workgroup_size(64)
fn cs_retina_bin(@builtin(global_invocation_id) id: vec3<u32>) {
    let n = arrayLength(&cell_tris);
    let t = id.x;
    if t >= n {
        return;
    }
    let tri = cell_tris[t];
    let v = array<vec4<f32>, 4>(
        world4_from_model4(tri.centroid4),
        world4_from_model4(tri.a4),
        world4_from_model4(tri.b4),
        world4_from_model4(tri.c4),
    );
    var lo = 3.0e38;
    var hi = -3.0e38;
    for (var i = 0u; i < 4u; i++) {
        corners[4u * t + i] = v[i];
        let d = dot(frame.retina_axis.xyz, view3_from_world4(v[i]));
        lo = min(lo, d);
        hi = max(hi, d);
    }
    let kind = u32(max(tri.info.x, 0.0));
    let hidden = (frame.hidden_types & (1u << min(kind, 31u))) != 0u || tri.info.z > 0.5;
    if hidden || frame.retina_step <= 0.0 {
        return;
    }
    // Layer i's plane is at start + (i + ½) step: the ones strictly inside (lo, hi).
    let first = max(i32(ceil((lo - frame.retina_start) / frame.retina_step - 0.5)), 0);
    let last = min(i32(floor((hi - frame.retina_start) / frame.retina_step - 0.5)), i32(frame.retina_layers) - 1);
    for (var layer = first; layer <= last; layer++) {
        let slot = atomicAdd(&draws[layer].instance_count, 1u);
        lists[u32(layer) * n + slot] = t;
    }
}

@vertex
fn vs_retina_binned(
    @builtin(vertex_index) vi: u32,
    @builtin(instance_index) inst: u32,
) -> RetinaOut {
    let layer = vi / 6u;
    let n = arrayLength(&drawn_tris);
    let t = drawn_lists[layer * n + inst];
    let tri = drawn_tris[t];
    let v = array<vec4<f32>, 4>(
        drawn_corners[4u * t],
        drawn_corners[4u * t + 1u],
        drawn_corners[4u * t + 2u],
        drawn_corners[4u * t + 3u],
    );
    return retina_corner(layer, vi % 6u, v, tri.normal4, tri.info, tri.color);
}
