// The viewer's pipelines: edges as anti-aliased screen-space quads, cells shrunk, culled
// and coloured by type, vertices as round sprites, and faces as order-independent
// translucent triangles. Follows `common.wgsl`.

// Corner `vi` (0..4) of a quad drawn as a 4-vertex triangle strip: x is the end (0 or 1),
// y the side (0 or 1). A strip runs the vertex shader 4 times per quad, not 6.
fn quad_corner(vi: u32) -> vec2<f32> {
    return vec2<f32>(f32(vi >> 1u), f32(vi & 1u));
}

fn pixels_from_clip(c: vec4<f32>) -> vec2<f32> {
    return c.xy / c.w * 0.5 * frame.viewport_px;
}

// ---------------------------------------------------------------- edges

struct EdgeOut {
    @builtin(position) position: vec4<f32>,
    @location(0) color: vec4<f32>,
    // Signed distance from the centre line, in pixels.
    @location(1) across: f32,
    @location(2) @interpolate(flat) half_width: f32,
}

// One corner of the screen-space quad of the segment a–b (already rotated into world4),
// coloured from `base` by 4D depth.
fn edge_quad(vi: u32, a_in: vec4<f32>, b_in: vec4<f32>, base: vec4<f32>) -> EdgeOut {
    var out: EdgeOut;
    var a = a_in;
    var b = b_in;
    // Clip the segment in 4D at the eye, so nothing behind it is drawn inverted.
    let lim = w_limit();
    if a.w > lim && b.w > lim {
        out.position = culled();
        return out;
    }
    if a.w > lim {
        a = mix(b, a, (lim - b.w) / (a.w - b.w));
    }
    if b.w > lim {
        b = mix(a, b, (lim - a.w) / (b.w - a.w));
    }
    var ca = clip_from_world4(a);
    var cb = clip_from_world4(b);
    // Clip in 3D at the camera's near plane (z = 0), where the quad's screen maths breaks.
    if ca.z < 0.0 && cb.z < 0.0 {
        out.position = culled();
        return out;
    }
    if ca.z < 0.0 {
        ca = mix(cb, ca, cb.z / (cb.z - ca.z));
    }
    if cb.z < 0.0 {
        cb = mix(ca, cb, ca.z / (ca.z - cb.z));
    }
    let corner = quad_corner(vi);
    let along = pixels_from_clip(cb) - pixels_from_clip(ca);
    let len = length(along);
    var dir = vec2<f32>(1.0, 0.0);
    if len > 1.0e-4 {
        dir = along / len;
    }
    let normal = vec2<f32>(-dir.y, dir.x);
    let half_width = 0.5 * frame.edge_width * frame.pixels_per_point;
    // Half a pixel of fringe outside the core: the coverage ramp reaches 0 there.
    let outer = half_width + 0.5;
    let side = corner.y * 2.0 - 1.0;
    let end = corner.x;
    let offset = normal * side * outer + dir * (end * 2.0 - 1.0) * half_width;
    let c = mix(ca, cb, end);
    let w4 = mix(a.w, b.w, end);
    out.position = vec4<f32>(c.xy + offset * 2.0 / frame.viewport_px * c.w, c.z, c.w);
    out.color = shade(w4, base);
    out.across = side * outer;
    out.half_width = half_width;
    return out;
}

@vertex
fn vs_edge(
    @builtin(vertex_index) vi: u32,
    @location(0) a4: vec4<f32>,
    @location(1) b4: vec4<f32>,
    @location(2) color: vec4<f32>,
) -> EdgeOut {
    return edge_quad(vi, world4_from_model4(a4), world4_from_model4(b4), file_color(color, frame.edge_color));
}

// ---------------------------------------------------------------- cells

// A cell, rotated: its centroid and outward normal in world4, and whether it is drawn.
struct Cell {
    centroid: vec4<f32>,
    visible: bool,
    base: vec4<f32>,
}

// `info.x` is the cell type. A cell is hidden when its type is masked out, or when culling
// is on and it faces away from the 4D eye: its outward normal points away from the eye (at
// w = 1/k, or straight along +w for orthographic projection).
fn cell_of(centroid4: vec4<f32>, normal4: vec4<f32>, info: vec4<f32>, flat_color: vec4<f32>) -> Cell {
    var cell: Cell;
    cell.centroid = world4_from_model4(centroid4);
    let t = u32(max(info.x, 0.0));
    cell.visible = (frame.hidden_types & (1u << min(t, 31u))) == 0u;
    if has_flag(FLAG_CULL_BACK) {
        let n = rotate4(normal4);
        var to_eye = vec4<f32>(0.0, 0.0, 0.0, 1.0);
        if frame.k > 0.0 {
            to_eye = vec4<f32>(0.0, 0.0, 0.0, 1.0 / frame.k) - cell.centroid;
        }
        cell.visible = cell.visible && dot(n, to_eye) > 0.0;
    }
    cell.base = flat_color;
    if has_flag(FLAG_COLOR_BY_TYPE) {
        cell.base = vec4<f32>(type_color(t), flat_color.a);
    }
    return cell;
}

// A bright categorical colour for cell type t: hues a golden-ratio turn apart, so any
// number of types stay distinct and neighbouring types contrast.
fn type_color(t: u32) -> vec3<f32> {
    let h = fract(0.08 + f32(t) * 0.618034) * 6.0;
    let x = 1.0 - abs(h % 2.0 - 1.0);
    var rgb = vec3<f32>(1.0, x, 0.0);
    if h >= 5.0 {
        rgb = vec3<f32>(1.0, 0.0, x);
    } else if h >= 4.0 {
        rgb = vec3<f32>(x, 0.0, 1.0);
    } else if h >= 3.0 {
        rgb = vec3<f32>(0.0, x, 1.0);
    } else if h >= 2.0 {
        rgb = vec3<f32>(0.0, 1.0, x);
    } else if h >= 1.0 {
        rgb = vec3<f32>(x, 1.0, 0.0);
    }
    // Saturation 0.65, value 0.95.
    return mix(vec3<f32>(1.0), rgb, 0.65) * 0.95;
}

// A point of a cell, shrunk toward the cell's centroid (in world4: rotation is linear, so
// shrinking before or after it is the same).
fn shrink(v4: vec4<f32>, cell: Cell) -> vec4<f32> {
    let v = world4_from_model4(v4);
    return cell.centroid + (v - cell.centroid) * frame.cell_shrink;
}

@vertex
fn vs_cell_edge(
    @builtin(vertex_index) vi: u32,
    @location(0) a4: vec4<f32>,
    @location(1) b4: vec4<f32>,
    @location(2) centroid4: vec4<f32>,
    @location(3) normal4: vec4<f32>,
    @location(4) info: vec4<f32>,
) -> EdgeOut {
    let cell = cell_of(centroid4, normal4, info, frame.edge_color);
    if !cell.visible {
        var out: EdgeOut;
        out.position = culled();
        return out;
    }
    return edge_quad(vi, shrink(a4, cell), shrink(b4, cell), cell.base);
}

@fragment
fn fs_edge(in: EdgeOut) -> @location(0) vec4<f32> {
    // Coverage of the pixel by a line of the given half width, with a 1 px ramp; lines
    // thinner than a pixel fade instead of aliasing.
    let coverage = clamp(in.half_width + 0.5 - abs(in.across), 0.0, 1.0) * min(2.0 * in.half_width, 1.0);
    return vec4<f32>(in.color.rgb, in.color.a * coverage);
}

// ---------------------------------------------------------------- vertices

struct PointOut {
    @builtin(position) position: vec4<f32>,
    @location(0) color: vec4<f32>,
    // Offset from the sprite's centre, in pixels.
    @location(1) local: vec2<f32>,
    @location(2) @interpolate(flat) radius: f32,
}

@vertex
fn vs_point(@builtin(vertex_index) vi: u32, @location(0) v4: vec4<f32>) -> PointOut {
    var out: PointOut;
    let v = world4_from_model4(v4);
    let c = clip_from_world4(v);
    if v.w > w_limit() || c.z < 0.0 {
        out.position = culled();
        return out;
    }
    let radius = 0.5 * frame.vertex_size * frame.pixels_per_point;
    let local = (quad_corner(vi) * 2.0 - 1.0) * (radius + 0.5);
    out.position = vec4<f32>(c.xy + local * 2.0 / frame.viewport_px * c.w, c.z, c.w);
    out.color = shade(v.w, frame.point_color);
    out.local = local;
    out.radius = radius;
    return out;
}

@fragment
fn fs_point(in: PointOut) -> @location(0) vec4<f32> {
    let coverage = clamp(in.radius + 0.5 - length(in.local), 0.0, 1.0);
    return vec4<f32>(in.color.rgb, in.color.a * coverage);
}

// ---------------------------------------------------------------- faces

struct FaceOut {
    @builtin(position) position: vec4<f32>,
    @location(0) color: vec4<f32>,
}

// Corner `vi` of the triangle a, b, c (rotated into world4), coloured from `base`. A
// triangle that reaches the 4D eye is dropped whole rather than drawn inverted.
fn face_corner(vi: u32, a: vec4<f32>, b: vec4<f32>, c: vec4<f32>, base: vec4<f32>) -> FaceOut {
    var out: FaceOut;
    if max(a.w, max(b.w, c.w)) > w_limit() {
        out.position = culled();
        return out;
    }
    var v = a;
    if vi == 1u {
        v = b;
    } else if vi == 2u {
        v = c;
    }
    out.position = clip_from_world4(v);
    out.color = shade(v.w, base);
    out.color.a = frame.face_opacity;
    return out;
}

// One instance per triangle, so the whole triangle is at hand for the eye test.
@vertex
fn vs_face(
    @builtin(vertex_index) vi: u32,
    @location(0) a4: vec4<f32>,
    @location(1) b4: vec4<f32>,
    @location(2) c4: vec4<f32>,
    @location(3) color: vec4<f32>,
) -> FaceOut {
    let base = file_color(color, frame.face_color);
    return face_corner(vi, world4_from_model4(a4), world4_from_model4(b4), world4_from_model4(c4), base);
}

// A colour the mesh's file gave (alpha > 0), used in place of the flat colour when the
// picture is not coloured by 4D depth; alpha 0 means the element has none.
fn file_color(color: vec4<f32>, flat_color: vec4<f32>) -> vec4<f32> {
    if color.a > 0.0 && !has_flag(FLAG_COLOR_BY_W) {
        return vec4<f32>(color.rgb, flat_color.a);
    }
    return flat_color;
}

@vertex
fn vs_cell_face(
    @builtin(vertex_index) vi: u32,
    @location(0) a4: vec4<f32>,
    @location(1) b4: vec4<f32>,
    @location(2) c4: vec4<f32>,
    @location(3) centroid4: vec4<f32>,
    @location(4) normal4: vec4<f32>,
    @location(5) info: vec4<f32>,
    @location(6) color: vec4<f32>,
) -> FaceOut {
    let cell = cell_of(centroid4, normal4, info, file_color(color, frame.face_color));
    if !cell.visible {
        var out: FaceOut;
        out.position = culled();
        return out;
    }
    return face_corner(vi, shrink(a4, cell), shrink(b4, cell), shrink(c4, cell), cell.base);
}

// Translucent faces blend in two order-independent passes: first the background is
// attenuated by every face's (1 − α) (a product), then every face's α·colour is added (a
// sum). Both commute, so no sorting is needed and the picture is the same from every side.
@fragment
fn fs_face_attenuate(in: FaceOut) -> @location(0) vec4<f32> {
    return vec4<f32>(0.0, 0.0, 0.0, in.color.a);
}

@fragment
fn fs_face_add(in: FaceOut) -> @location(0) vec4<f32> {
    return vec4<f32>(in.color.rgb * in.color.a, in.color.a);
}

