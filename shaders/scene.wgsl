// The Hyperarc scene shader: rotates 4D geometry by the double quaternion (p, q),
// v' = p v q̄, projects 4D → 3D → clip, and draws edges as anti-aliased screen-space quads,
// vertices as round sprites and faces as order-independent translucent triangles.
//
// Quaternions and 4-vectors are (x, y, z, w) with w the real part, as in glam.
// `Frame` mirrors `render::uniform::FrameUniform`; a test checks the two layouts agree.

struct Frame {
    // The rotation: unit quaternions p and q.
    p: vec4<f32>,
    q: vec4<f32>,
    // 3D camera: view3 → clip.
    clip_from_view3: mat4x4<f32>,
    // x: k = 1 / (eye's w), 0 for orthographic; y: margin kept from the eye (1 − k w ≥ y);
    // z: mesh scale to unit circumradius; w: depth-cue strength 0..1.
    proj4: vec4<f32>,
    // x, y: target size in physical pixels; z: pixels per point; w: unused.
    viewport: vec4<f32>,
    // x: edge width (points); y: vertex diameter (points); z: face opacity;
    // w: 1 to colour by 4D depth, 0 for flat colours.
    style: vec4<f32>,
    edge_color: vec4<f32>,
    face_color: vec4<f32>,
    point_color: vec4<f32>,
    // The 4D-depth palette: 8 evenly spaced colours from far (w = −1) to near (w = +1).
    palette: array<vec4<f32>, 8>,
}

@group(0) @binding(0) var<uniform> frame: Frame;

fn qmul(a: vec4<f32>, b: vec4<f32>) -> vec4<f32> {
    return vec4<f32>(a.w * b.xyz + b.w * a.xyz + cross(a.xyz, b.xyz), a.w * b.w - dot(a.xyz, b.xyz));
}

// world4 (rotated) from model4: p v q̄, after scaling the mesh to unit circumradius.
fn world4_from_model4(v: vec4<f32>) -> vec4<f32> {
    let q_conj = vec4<f32>(-frame.q.xyz, frame.q.w);
    return qmul(qmul(frame.p, v * frame.proj4.z), q_conj);
}

// The largest w the projection may see: beyond it a point is at or behind the 4D eye.
fn w_limit() -> f32 {
    let k = frame.proj4.x;
    if k <= 0.0 {
        return 3.0e38;
    }
    return (1.0 - frame.proj4.y) / k;
}

// view3 from world4: the blended projection x·1/(1 − k w). k = 0 is orthographic, k = 1/d
// perspective from an eye at w = d, k = 1 stereographic from the pole (0, 0, 0, 1).
fn view3_from_world4(v: vec4<f32>) -> vec3<f32> {
    return v.xyz / (1.0 - frame.proj4.x * v.w);
}

fn clip_from_world4(v: vec4<f32>) -> vec4<f32> {
    return frame.clip_from_view3 * vec4<f32>(view3_from_world4(v), 1.0);
}

// The colour of a point at 4D depth w (unit circumradius: w in [−1, 1]).
fn shade(w: f32, base: vec4<f32>) -> vec4<f32> {
    let t = clamp(0.5 * (w + 1.0), 0.0, 1.0);
    var rgb = base.rgb;
    if frame.style.w > 0.5 {
        let x = t * 7.0;
        let i = min(u32(x), 6u);
        rgb = mix(frame.palette[i].rgb, frame.palette[i + 1u].rgb, x - f32(i));
    }
    // Depth cue: the far side (w = −1) fades by the cue strength.
    let fade = 1.0 - frame.proj4.w * (1.0 - t);
    return vec4<f32>(rgb * fade, base.a);
}

// A vertex outside every clip volume: the primitive it belongs to is dropped.
fn culled() -> vec4<f32> {
    return vec4<f32>(0.0, 0.0, -2.0, 1.0);
}

// Corner `vi` (0..4) of a quad drawn as a 4-vertex triangle strip: x is the end (0 or 1),
// y the side (0 or 1). A strip runs the vertex shader 4 times per quad, not 6.
fn quad_corner(vi: u32) -> vec2<f32> {
    return vec2<f32>(f32(vi >> 1u), f32(vi & 1u));
}

fn pixels_from_clip(c: vec4<f32>) -> vec2<f32> {
    return c.xy / c.w * 0.5 * frame.viewport.xy;
}

// ---------------------------------------------------------------- edges

struct EdgeOut {
    @builtin(position) position: vec4<f32>,
    @location(0) color: vec4<f32>,
    // Signed distance from the centre line, in pixels.
    @location(1) across: f32,
    @location(2) @interpolate(flat) half_width: f32,
}

@vertex
fn vs_edge(@builtin(vertex_index) vi: u32, @location(0) a4: vec4<f32>, @location(1) b4: vec4<f32>) -> EdgeOut {
    var out: EdgeOut;
    var a = world4_from_model4(a4);
    var b = world4_from_model4(b4);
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
    let half_width = 0.5 * frame.style.x * frame.viewport.z;
    // Half a pixel of fringe outside the core: the coverage ramp reaches 0 there.
    let outer = half_width + 0.5;
    let side = corner.y * 2.0 - 1.0;
    let end = corner.x;
    let offset = normal * side * outer + dir * (end * 2.0 - 1.0) * half_width;
    let c = mix(ca, cb, end);
    let w4 = mix(a.w, b.w, end);
    out.position = vec4<f32>(c.xy + offset * 2.0 / frame.viewport.xy * c.w, c.z, c.w);
    out.color = shade(w4, frame.edge_color);
    out.across = side * outer;
    out.half_width = half_width;
    return out;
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
    let radius = 0.5 * frame.style.y * frame.viewport.z;
    let local = (quad_corner(vi) * 2.0 - 1.0) * (radius + 0.5);
    out.position = vec4<f32>(c.xy + local * 2.0 / frame.viewport.xy * c.w, c.z, c.w);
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

// One instance per triangle, so a triangle that reaches the 4D eye is dropped whole
// rather than drawn inverted.
@vertex
fn vs_face(@builtin(vertex_index) vi: u32, @location(0) a4: vec4<f32>, @location(1) b4: vec4<f32>, @location(2) c4: vec4<f32>) -> FaceOut {
    var out: FaceOut;
    let a = world4_from_model4(a4);
    let b = world4_from_model4(b4);
    let c = world4_from_model4(c4);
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
    out.color = shade(v.w, frame.face_color);
    out.color.a = frame.style.z;
    return out;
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

// ---------------------------------------------------------------- benchmark baselines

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
