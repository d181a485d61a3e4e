// The Hyperarc shaders' common part: the per-frame uniform `Frame` and the helpers every
// pipeline shares. Each shader source is this file followed by its own (see
// `render::shaders`): `scene.wgsl` for the viewer, `baseline.wgsl` for the benchmarks.
//
// Quaternions and 4-vectors are (x, y, z, w) with w the real part, as in glam.
// `Frame` mirrors `render::uniform::FrameUniform` field by field; a test checks the names,
// offsets, sizes and scalar types against naga's layout.

// Bits of `Frame.flags`.
const FLAG_COLOR_BY_W: u32 = 1u;
const FLAG_CULL_BACK: u32 = 2u;
const FLAG_COLOR_BY_TYPE: u32 = 4u;
// Slice faces coloured by the cell's 4D normal instead of its type or file colour.
const FLAG_SLICE_BY_NORMAL: u32 = 8u;
// Cell faces lit by the cells' 4D normals; projected triangles lit by their 3D normals.
const FLAG_LIGHT_4D: u32 = 16u;
const FLAG_LIGHT_3D: u32 = 32u;
// Cells coloured by their 4D normal after the turn; points by their Hopf fibre.
const FLAG_COLOR_BY_NORMAL: u32 = 64u;
const FLAG_COLOR_BY_HOPF: u32 = 128u;
// Curves whose points come this near the 4D eye's limit in w take every subdivision they
// may: there the picture stretches fast. Mirrored in `scene::curve::NEAR_EYE_W`.
const NEAR_EYE_W: f32 = 0.2;
// Faces fade to nothing over this last stretch of w before the eye's limit; a triangle
// fainter than FADE_CULL at every corner is not drawn.
const FACE_FADE_W: f32 = 0.5;
const FADE_CULL: f32 = 0.02;
// The lighting constants, mirrored in `scene::lighting`.
const AMBIENT: f32 = 0.25;
const SHININESS: f32 = 24.0;

struct Frame {
    // The rotation: unit quaternions p and q.
    p: vec4<f32>,
    q: vec4<f32>,
    // 3D camera: view3 → clip.
    clip_from_view3: mat4x4<f32>,
    // The 4D-depth palette: 8 evenly spaced colours from far (w = −1) to near (w = +1).
    palette: array<vec4<f32>, 8>,
    // Flat colours with alpha.
    edge_color: vec4<f32>,
    face_color: vec4<f32>,
    point_color: vec4<f32>,
    // The 3D camera's position in view3 (xyz); w: 1 perspective, 0 orthographic (then xyz
    // is only the direction toward the camera).
    eye3: vec4<f32>,
    // The unit direction toward the light in the 4D view frame (after the turn).
    light4: vec4<f32>,
    // The target's size in physical pixels, and physical pixels per logical point.
    viewport_px: vec2<f32>,
    pixels_per_point: f32,
    // The projection x·1/(1 − k w): k = 0 orthographic, 1/d perspective, 1 stereographic.
    k: f32,
    // The margin kept from the 4D eye: a point is drawn only where 1 − k w ≥ eye_margin.
    eye_margin: f32,
    // Scales the mesh to unit circumradius.
    mesh_scale: f32,
    // Depth-cue strength 0..1: how far the far side (w = −1) fades.
    depth_cue: f32,
    // Edge width and vertex diameter, in points.
    edge_width: f32,
    vertex_size: f32,
    face_opacity: f32,
    // Each cell scaled toward its centroid by this (1 = no shrink).
    cell_shrink: f32,
    // FLAG_* bits. The shaders read them as the pipeline constant FLAGS.
    flags: u32,
    // Bit t set hides cells of type t.
    hidden_types: u32,
    // The slice: the hyperplane w = slice_offset after the turn (unit circumradius).
    slice_offset: f32,
    // The specular highlight's strength against the 4D eye, 0..1.
    specular: f32,
    // Back-cell culling keeps cells whose outward normal makes more than this cosine with
    // the direction to the 4D eye (0: all that face it at all).
    cull_threshold: f32,
    // The 4D-depth window: only what lies in w_min ≤ w ≤ w_max after the turn is drawn.
    w_min: f32,
    w_max: f32,
    // How far edges bend from chords toward great-circle arcs, 0..1 (0 unless the mesh
    // lies on a sphere), and how finely: segments an edge and the face grid, at most.
    curvature: f32,
    edge_segments: u32,
    face_grid: u32,
    // The retina: layer i is the plane a·r = retina_start + (i + ½) retina_step in view3,
    // with a = retina_axis.xyz; retina_axis.w is each layer's opacity; retina_mode 1 keeps
    // only the cells' boundaries.
    retina_start: f32,
    retina_step: f32,
    retina_layers: u32,
    retina_axis: vec4<f32>,
    retina_mode: u32,
    // Padding to the struct's 16-byte alignment, mirrored in Rust.
    pad0: u32,
    pad1: u32,
    pad2: u32,
}

@group(0) @binding(0) var<uniform> frame: Frame;

// The frame's FLAG_* bits as the pipeline was built for them (`render::PipelineSets` builds
// a set of pipelines for each value of `Frame.flags` it draws). A pipeline constant rather
// than the uniform's field, so each pipeline's branches are settled when it is compiled:
// llvmpipe runs both sides of every branch, and Mesa 22's lavapipe cuts the ones the uniform
// steers by inlining it and recompiling the shader each time the pipeline is bound.
override FLAGS: u32 = 0u;

fn has_flag(bit: u32) -> bool {
    return (FLAGS & bit) != 0u;
}

fn qmul(a: vec4<f32>, b: vec4<f32>) -> vec4<f32> {
    return vec4<f32>(a.w * b.xyz + b.w * a.xyz + cross(a.xyz, b.xyz), a.w * b.w - dot(a.xyz, b.xyz));
}

// The frame's rotation of a 4-vector: p v q̄ (q̄ = q⁻¹ for a unit q).
fn rotate4(v: vec4<f32>) -> vec4<f32> {
    let q_conj = vec4<f32>(-frame.q.xyz, frame.q.w);
    return qmul(qmul(frame.p, v), q_conj);
}

// world4 (rotated) from model4: the rotation after scaling the mesh to unit circumradius.
fn world4_from_model4(v: vec4<f32>) -> vec4<f32> {
    return rotate4(v * frame.mesh_scale);
}

// Choices steered by the frame's fields alone are `select`s, not branches, in every shader:
// Mesa 22's lavapipe would inline the fields that steer a branch and recompile the shader
// each time its pipeline is bound (see FLAGS).

// The largest w the projection may see: beyond it a point is at or behind the 4D eye.
fn w_limit() -> f32 {
    return select((1.0 - frame.eye_margin) / max(frame.k, 1.0e-30), 3.0e38, frame.k <= 0.0);
}

// 1, falling to 0 over the last FACE_FADE_W of w before the eye's limit (1 everywhere
// when there is no eye). The twin of `scene::curve::eye_fade`.
fn eye_fade(w: f32) -> f32 {
    let lim = w_limit();
    return select(1.0 - smoothstep(lim - FACE_FADE_W, lim, w), 1.0, frame.k <= 0.0);
}

// view3 from world4: the blended projection x·1/(1 − k w). k = 0 is orthographic, k = 1/d
// perspective from an eye at w = d, k = 1 stereographic from the pole (0, 0, 0, 1).
fn view3_from_world4(v: vec4<f32>) -> vec3<f32> {
    return v.xyz / (1.0 - frame.k * v.w);
}

fn clip_from_world4(v: vec4<f32>) -> vec4<f32> {
    return frame.clip_from_view3 * vec4<f32>(view3_from_world4(v), 1.0);
}

// The point at t (0..1) of the edge a–b (world4): on the ray of the great-circle arc's
// point at angle t·Ω, at a radius from the chord's (curvature 0) to the arc's (1). The
// twin of `scene::curve::edge_point`.
fn edge_point(a: vec4<f32>, b: vec4<f32>, t: f32) -> vec4<f32> {
    let la = length(a);
    let lb = length(b);
    let chord = mix(a, b, t);
    if la <= 0.0 || lb <= 0.0 {
        return chord;
    }
    let o = acos(clamp(dot(a, b) / (la * lb), -1.0, 1.0));
    let s = sin(o);
    if o < 1.0e-4 || s < 1.0e-4 {
        return chord;
    }
    let dir = (a / la * sin((1.0 - t) * o) + b / lb * sin(t * o)) / s;
    let r_arc = la + (lb - la) * t;
    let r_chord = r_arc * cos(0.5 * o) / cos(o * (t - 0.5));
    return dir * (r_chord + (r_arc - r_chord) * frame.curvature);
}

// The point of the face triangle a, b, c at barycentric (u, v) (weights 1 − u − v, u, v),
// pushed from the flat triangle toward the sphere. The twin of `scene::curve::face_point`.
fn face_point(a: vec4<f32>, b: vec4<f32>, c: vec4<f32>, uv: vec2<f32>) -> vec4<f32> {
    let w = 1.0 - uv.x - uv.y;
    let p = a * w + b * uv.x + c * uv.y;
    let r = length(a) * w + length(b) * uv.x + length(c) * uv.y;
    let lp = length(p);
    if lp <= 0.0 {
        return p;
    }
    return p * (1.0 + (r / lp - 1.0) * frame.curvature);
}

// Segments for a curve whose middle stands `sagitta_px` off its chord: n segments of an
// arc stand about sagitta/n² off it, kept under a quarter pixel. The twin of
// `scene::curve::segments_for_sagitta`.
fn segments_for_sagitta(sagitta_px: f32, most: u32) -> u32 {
    if !(sagitta_px > 0.0) {
        return 1u;
    }
    let n = ceil(2.0 * sqrt(sagitta_px));
    if n >= f32(most) {
        return most;
    }
    return max(u32(n), 1u);
}

// Pixels from the picture's centre of a clip point (y up).
fn pixels_from_clip(c: vec4<f32>) -> vec2<f32> {
    return c.xy / c.w * 0.5 * frame.viewport_px;
}

// How many of its `most` subdivisions a curve needs, from its ends and middle (world4):
// by how far the middle stands off the chord on screen. Near the 4D eye or behind the
// camera, where the screen says nothing useful, all of them.
fn subdivisions_needed(a: vec4<f32>, b: vec4<f32>, mid: vec4<f32>, flat_mid: vec4<f32>, most: u32) -> u32 {
    return select(subdivisions_on_screen(a, b, mid, flat_mid, most), 1u, most <= 1u);
}

// `subdivisions_needed` for a curve that may take more than one.
fn subdivisions_on_screen(a: vec4<f32>, b: vec4<f32>, mid: vec4<f32>, flat_mid: vec4<f32>, most: u32) -> u32 {
    if max(max(a.w, b.w), mid.w) > w_limit() - NEAR_EYE_W {
        return most;
    }
    let cm = clip_from_world4(mid);
    let cf = clip_from_world4(flat_mid);
    if min(cm.w, cf.w) <= 0.0 {
        return most;
    }
    return segments_for_sagitta(length(pixels_from_clip(cm) - pixels_from_clip(cf)), most);
}

// The colour of a point at 4D depth w (unit circumradius: w in [−1, 1]).
fn shade(w: f32, base: vec4<f32>) -> vec4<f32> {
    let t = clamp(0.5 * (w + 1.0), 0.0, 1.0);
    var rgb = base.rgb;
    if has_flag(FLAG_COLOR_BY_W) {
        if has_flag(FLAG_COLOR_BY_TYPE) {
            // Cells coloured by type keep their hue; 4D depth sets the brightness.
            rgb = base.rgb * (0.35 + 0.65 * t);
        } else {
            let x = t * 7.0;
            let i = min(u32(x), 6u);
            rgb = mix(frame.palette[i].rgb, frame.palette[i + 1u].rgb, x - f32(i));
        }
    }
    // Depth cue: the far side (w = −1) fades by the cue strength.
    let fade = 1.0 - frame.depth_cue * (1.0 - t);
    return vec4<f32>(rgb * fade, base.a);
}

// Outside the 4D-depth window: the fragment is not drawn.
fn outside_w(w: f32) -> bool {
    return w < frame.w_min || w > frame.w_max;
}

// The colour of a model point's Hopf fibre: the point on S² that the Hopf map v ↦ v i v̄
// sends it to, as RGB. Points that a rotation turning only q moves (v ↦ v e^{-iθ}) keep
// their colour, so each great-circle fibre has one.
fn hopf_color(v4: vec4<f32>) -> vec3<f32> {
    let u = normalize(v4);
    let i = vec4<f32>(1.0, 0.0, 0.0, 0.0);
    let u_conj = vec4<f32>(-u.xyz, u.w);
    let h = qmul(qmul(u, i), u_conj).xyz;
    return 0.5 + 0.5 * h;
}

// A vertex outside every clip volume: the primitive it belongs to is dropped.
fn culled() -> vec4<f32> {
    return vec4<f32>(0.0, 0.0, -2.0, 1.0);
}
