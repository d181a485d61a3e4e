// The viewer's pipelines: edges as anti-aliased screen-space quads, cells shrunk, culled
// and coloured by type, vertices as round sprites, and faces as order-independent
// translucent triangles. Follows `common.wgsl`.

// The vertex inputs shared by several pipelines: one instance per triangle.

// A face triangle: three corners, the face's colour from its file (alpha 0: none), and
// the outward 4D normals of the two cells the face bounds (zero where it bounds fewer).
struct FaceTriangle {
    @location(0) a4: vec4<f32>,
    @location(1) b4: vec4<f32>,
    @location(2) c4: vec4<f32>,
    @location(3) color: vec4<f32>,
    @location(4) n1: vec4<f32>,
    @location(5) n2: vec4<f32>,
}

// A triangle of a cell's face: three corners, the cell's centroid, outward normal and type
// (info.x), the cell's index (info.y), the user's marks (info.z: hidden, info.w:
// highlighted), and its colour from the file (alpha 0: none).
struct CellTriangle {
    @location(0) a4: vec4<f32>,
    @location(1) b4: vec4<f32>,
    @location(2) c4: vec4<f32>,
    @location(3) centroid4: vec4<f32>,
    @location(4) normal4: vec4<f32>,
    @location(5) info: vec4<f32>,
    @location(6) color: vec4<f32>,
}

// Corner `vi` (0..4) of a quad drawn as a 4-vertex triangle strip: x is the end (0 or 1),
// y the side (0 or 1). A strip runs the vertex shader 4 times per quad, not 6.
fn quad_corner(vi: u32) -> vec2<f32> {
    return vec2<f32>(f32(vi >> 1u), f32(vi & 1u));
}

// Which strip corner (0..4) vertex `vi` of a quad drawn as a 6-vertex triangle list is:
// the triangles 0 1 2 and 2 1 3.
fn list_corner(vi: u32) -> u32 {
    var corners = array<u32, 6>(0u, 1u, 2u, 2u, 1u, 3u);
    return corners[vi % 6u];
}

// Set by the pipelines that draw straight edges and flat faces (the unrolled ones, and the
// instanced twins drawn when nothing is curved); the others draw arcs and grids, one piece
// where the frame asks for one. A pipeline constant for the same reason as FLAGS: each
// pipeline holds one of the two paths, not both.
override STRAIGHT: bool = false;

// ---------------------------------------------------------------- edges

struct EdgeOut {
    @builtin(position) position: vec4<f32>,
    @location(0) color: vec4<f32>,
    // Signed distance from the centre line, in pixels.
    @location(1) across: f32,
    @location(2) @interpolate(flat) half_width: f32,
    // 4D depth after the turn, for the depth window.
    @location(3) w4: f32,
}

// One corner of the screen-space quad of the segment a–b (already rotated into world4),
// coloured from `base` by 4D depth.
fn edge_quad(vi: u32, a_in: vec4<f32>, b_in: vec4<f32>, base: vec4<f32>) -> EdgeOut {
    return edge_quad_capped(vi, a_in, b_in, base, vec2<f32>(1.0, 1.0));
}

// How far past an inner joint of a curved edge's polyline each segment reaches, in pixels.
const JOINT_OVERLAP_PX: f32 = 0.5;

// `edge_quad`, with a square cap of half the width at each end whose `caps` entry is 1:
// the inner joints of a curved edge's polyline have none (only JOINT_OVERLAP_PX), so its
// segments barely overlap.
fn edge_quad_capped(vi: u32, a_in: vec4<f32>, b_in: vec4<f32>, base: vec4<f32>, caps: vec2<f32>) -> EdgeOut {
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
    return quad_from_clip_capped(vi, clip_from_world4(a), clip_from_world4(b), a.w, b.w, base, caps);
}

// The screen-space quad of the segment between clip points `ca_in` and `cb_in` (4D depths
// `wa` and `wb`, for colour), clipped at the camera's near plane.
fn quad_from_clip(vi: u32, ca_in: vec4<f32>, cb_in: vec4<f32>, wa: f32, wb: f32, base: vec4<f32>) -> EdgeOut {
    return quad_from_clip_capped(vi, ca_in, cb_in, wa, wb, base, vec2<f32>(1.0, 1.0));
}

fn quad_from_clip_capped(vi: u32, ca_in: vec4<f32>, cb_in: vec4<f32>, wa: f32, wb: f32, base: vec4<f32>, caps: vec2<f32>) -> EdgeOut {
    var out: EdgeOut;
    var ca = ca_in;
    var cb = cb_in;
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
    // A capped end reaches half the width past its point; an inner joint of a curved
    // edge only JOINT_OVERLAP_PX, so the wedge a bend opens on its outer side is closed
    // (it let a pixel of background through the line). The two segments then share a band
    // a pixel long, drawn twice: unseen on an opaque line, a faint bead on a translucent
    // one (ghosts); a miter join would avoid both.
    let reach = mix(JOINT_OVERLAP_PX, half_width, mix(caps.x, caps.y, end));
    let offset = normal * side * outer + dir * (end * 2.0 - 1.0) * reach;
    let c = mix(ca, cb, end);
    let w4 = mix(wa, wb, end);
    out.position = vec4<f32>(c.xy + offset * 2.0 / frame.viewport_px * c.w, c.z, c.w);
    out.color = shade(w4, base);
    out.across = side * outer;
    out.half_width = half_width;
    out.w4 = w4;
    return out;
}

// One instance per edge, 6 vertices a segment: straight, one segment; curved, up to
// `frame.edge_segments` along the arc, as many as its picture needs (the rest dropped).
// Straight edges may be drawn unrolled instead (6 vertices an edge, one instance), which
// `list_corner`'s modulo and the one segment allow.
@vertex
fn vs_edge(
    @builtin(vertex_index) vi: u32,
    @location(0) a4: vec4<f32>,
    @location(1) b4: vec4<f32>,
    @location(2) color: vec4<f32>,
) -> EdgeOut {
    var base = plain_color(color, frame.edge_color);
    if has_flag(FLAG_COLOR_BY_HOPF) {
        base = vec4<f32>(hopf_color(a4 + b4), base.a);
    }
    let a = world4_from_model4(a4);
    let b = world4_from_model4(b4);
    let corner = list_corner(vi);
    var out: EdgeOut;
    if STRAIGHT {
        out = edge_quad(corner, a, b, base);
    } else {
        let piece = polyline_piece(vi, subdivisions_needed(a, b, edge_point(a, b, 0.5), mix(a, b, 0.5), frame.edge_segments));
        if !piece.drawn {
            out.position = culled();
            return out;
        }
        out = edge_quad_capped(corner, edge_point(a, b, piece.t0), edge_point(a, b, piece.t1), base, piece.caps);
    }
    out.color = plain_highlighted(out.color, color.a);
    return out;
}

// A plain record's colour: its colour from the file (alpha > 0), else the flat one. The
// highlighted cells' records (the gold drawn over curved views, `render::gold_records`)
// have a negative alpha: −2 with their cell's colour from the file in rgb, −1 without.
fn plain_color(color: vec4<f32>, flat_color: vec4<f32>) -> vec4<f32> {
    return file_color(select(color, vec4<f32>(color.rgb, 1.0), color.a < -1.5), flat_color);
}

// A plain record's final colour: gold where its alpha marks a highlighted cell's record,
// as `highlighted` makes a cell record's.
fn plain_highlighted(color: vec4<f32>, record_alpha: f32) -> vec4<f32> {
    return highlighted(color, vec4<f32>(0.0, 0.0, 0.0, select(0.0, 1.0, record_alpha < 0.0)));
}

// The segment of an `n`-segment polyline that vertex `vi` draws, six vertices a segment:
// its ends' parameters (0..1 along the curve) and end caps (only at the curve's two
// ends, so the segments do not overlap); not drawn past the last segment.
struct PolylinePiece {
    t0: f32,
    t1: f32,
    caps: vec2<f32>,
    drawn: bool,
}

fn polyline_piece(vi: u32, n: u32) -> PolylinePiece {
    var out: PolylinePiece;
    let seg = vi / 6u;
    out.drawn = seg < n;
    out.caps = vec2<f32>(select(0.0, 1.0, seg == 0u), select(0.0, 1.0, seg + 1u == n));
    out.t0 = f32(seg) / f32(max(n, 1u));
    out.t1 = f32(seg + 1u) / f32(max(n, 1u));
    return out;
}

// ---------------------------------------------------------------- cells

// The colour of highlighted cells.
const HIGHLIGHT: vec3<f32> = vec3<f32>(1.0, 0.8, 0.25);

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
    cell.visible = (frame.hidden_types & (1u << min(t, 31u))) == 0u && info.z < 0.5;
    if has_flag(FLAG_CULL_BACK) {
        let n = rotate4(normal4);
        let to_eye = to_4d_eye(cell.centroid);
        let e = length(to_eye);
        cell.visible = cell.visible && e > 0.0 && dot(normalize(n), to_eye / e) > frame.cull_threshold;
    }
    cell.base = flat_color;
    if has_flag(FLAG_COLOR_BY_TYPE) {
        cell.base = vec4<f32>(type_color(t), flat_color.a);
    } else if has_flag(FLAG_COLOR_BY_NORMAL) {
        cell.base = vec4<f32>(0.5 + 0.5 * normalize(rotate4(normal4)).xyz, flat_color.a);
    } else if has_flag(FLAG_COLOR_BY_HOPF) {
        cell.base = vec4<f32>(hopf_color(centroid4), flat_color.a);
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
    // Unrolled, four vertices an edge indexed as two triangles; instanced, a four-vertex
    // strip: either way the corner is the index modulo 4.
    var out = edge_quad(vi % 4u, shrink(a4, cell), shrink(b4, cell), cell.base);
    out.color = highlighted(out.color, info);
    return out;
}

// A highlighted cell's colour: gold, whatever colours the others (the palette included).
fn highlighted(color: vec4<f32>, info: vec4<f32>) -> vec4<f32> {
    return select(color, vec4<f32>(mix(color.rgb, HIGHLIGHT, 0.75), max(color.a, 0.6)), info.w > 0.5);
}

@fragment
fn fs_edge(in: EdgeOut) -> @location(0) vec4<f32> {
    if outside_w(in.w4) {
        discard;
    }
    // Coverage of the pixel by a line of the given half width, with a 1 px ramp; lines
    // thinner than a pixel fade instead of aliasing.
    let coverage = clamp(in.half_width + 0.5 - abs(in.across), 0.0, 1.0) * min(2.0 * in.half_width, 1.0);
    return vec4<f32>(in.color.rgb, in.color.a * coverage * edge_eye_fade(in.w4));
}

// Toward the 4D eye an edge fades out rather than stopping in mid-air where it is
// clipped (the arcs of stereographic near the pole): over the last stretch before the
// clip, where the projection's denominator 1 − k w falls from 1.5 eye margins to one
// (magnified 13 to 20 times stereographically), off screen at most zooms. The twin of
// `scene::curve::edge_eye_fade`.
fn edge_eye_fade(w: f32) -> f32 {
    let m = frame.eye_margin;
    return select(smoothstep(m, 1.5 * m, 1.0 - frame.k * w), 1.0, frame.k <= 0.0);
}

// ---------------------------------------------------------------- vertices

struct PointOut {
    @builtin(position) position: vec4<f32>,
    @location(0) color: vec4<f32>,
    // Offset from the sprite's centre, in pixels.
    @location(1) local: vec2<f32>,
    @location(2) @interpolate(flat) radius: f32,
    @location(3) w4: f32,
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
    // Six vertices a sprite, two triangles of a list (instanced or unrolled).
    let local = (quad_corner(list_corner(vi)) * 2.0 - 1.0) * (radius + 0.5);
    out.position = vec4<f32>(c.xy + local * 2.0 / frame.viewport_px * c.w, c.z, c.w);
    var base = frame.point_color;
    if has_flag(FLAG_COLOR_BY_HOPF) {
        base = vec4<f32>(hopf_color(v4), base.a);
    }
    out.color = shade(v.w, base);
    out.local = local;
    out.radius = radius;
    out.w4 = v.w;
    return out;
}

@fragment
fn fs_point(in: PointOut) -> @location(0) vec4<f32> {
    if outside_w(in.w4) {
        discard;
    }
    let coverage = clamp(in.radius + 0.5 - length(in.local), 0.0, 1.0);
    return vec4<f32>(in.color.rgb, in.color.a * coverage);
}

// ---------------------------------------------------------------- faces

struct FaceOut {
    @builtin(position) position: vec4<f32>,
    @location(0) color: vec4<f32>,
    @location(1) w4: f32,
}

// Whether the triangle a, b, c (world4) is not drawn: past the eye, or faded to nothing at
// every corner (near the pole such a triangle is huge, and its invisible pixels would still
// cost their fill).
fn face_culled(a: vec4<f32>, b: vec4<f32>, c: vec4<f32>) -> bool {
    let lowest = min(a.w, min(b.w, c.w));
    return max(a.w, max(b.w, c.w)) > w_limit() || eye_fade(lowest) < FADE_CULL;
}

// Corner `vi` of the triangle a, b, c (rotated into world4), coloured from `base`. A
// triangle that reaches the 4D eye is dropped whole rather than drawn inverted.
fn face_corner(vi: u32, a: vec4<f32>, b: vec4<f32>, c: vec4<f32>, base: vec4<f32>) -> FaceOut {
    var out: FaceOut;
    if face_culled(a, b, c) {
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
    out.w4 = v.w;
    out.color = shade(v.w, base);
    if has_flag(FLAG_LIGHT_3D) {
        // The projected triangle's normal in view3, lit from the camera's side; both
        // sides alike. The twin of `scene::triangle_light`.
        let a3 = view3_from_world4(a);
        let n3 = cross(view3_from_world4(b) - a3, view3_from_world4(c) - a3);
        if length(n3) > 0.0 {
            let toward = normalize(frame.eye3.xyz);
            out.color = vec4<f32>(out.color.rgb * (0.35 + 0.65 * abs(dot(normalize(n3), toward))), out.color.a);
        }
    }
    // Faces fade out toward the 4D eye: near the stereographic pole a face is magnified
    // without bound and would flood the picture (edges stay: their arcs are the view).
    out.color.a = frame.face_opacity * eye_fade(v.w);
    return out;
}

// Corner `corner` (0..3) of small triangle `small` of a triangle cut into an n × n grid,
// as grid steps (i, r) (barycentric (u, v) = (i, r) / n): row r (from edge a–b toward c) holds n − r upward triangles and
// n − r − 1 downward ones between them, 2(n − r) − 1 in all.
fn grid_corner(small: u32, corner: u32, n: u32) -> vec2<u32> {
    var r = 0u;
    var first = 0u;
    loop {
        let in_row = 2u * (n - r) - 1u;
        if small < first + in_row || r + 1u >= n {
            break;
        }
        first += in_row;
        r += 1u;
    }
    let k = small - first;
    let i = k / 2u;
    var ij = vec2<u32>(i, r);
    if k % 2u == 0u {
        // Upward: (i, r), (i + 1, r), (i, r + 1).
        if corner == 1u {
            ij = vec2<u32>(i + 1u, r);
        } else if corner == 2u {
            ij = vec2<u32>(i, r + 1u);
        }
    } else {
        // Downward: (i + 1, r), (i + 1, r + 1), (i, r + 1).
        ij = vec2<u32>(i + 1u, r);
        if corner == 1u {
            ij = vec2<u32>(i + 1u, r + 1u);
        } else if corner == 2u {
            ij = vec2<u32>(i, r + 1u);
        }
    }
    return ij;
}

// The least power of two at or above `n`, within the largest power of two at most `most`.
// The grids are powers of two so that a coarser count divides a finer one: see
// `edge_grid`.
fn power_of_two_grid(n: u32, most: u32) -> u32 {
    let top = 1u << firstLeadingBit(max(most, 1u));
    if n <= 1u {
        return 1u;
    }
    return min(1u << min(firstLeadingBit(n - 1u) + 1u, 31u), top);
}

// Whether `p` comes before `q` in the order of their coordinates: the two triangles on an
// edge take its ends in this one order, so that they compute the same floats for it.
fn comes_before(p: vec4<f32>, q: vec4<f32>) -> bool {
    if p.x != q.x {
        return p.x < q.x;
    }
    if p.y != q.y {
        return p.y < q.y;
    }
    if p.z != q.z {
        return p.z < q.z;
    }
    return p.w < q.w;
}

// The point at `t` of the face edge lo–hi (ends in order), bent as `face_point` bends it.
fn face_edge_point(lo: vec4<f32>, hi: vec4<f32>, t: f32) -> vec4<f32> {
    return face_point(lo, hi, hi, vec2<f32>(t, 0.0));
}

// The grid count of the face edge lo–hi: what its own picture needs, a power of two. Both
// triangles on the edge find the same count, and take at least it.
fn edge_grid(lo: vec4<f32>, hi: vec4<f32>) -> u32 {
    let n = subdivisions_needed(lo, hi, face_edge_point(lo, hi, 0.5), (lo + hi) * 0.5, frame.face_grid);
    return power_of_two_grid(n, frame.face_grid);
}

// Where a grid point at `t` of the edge p–q (from p) goes on screen: the nearest knot of
// the edge's own polyline of `m` pieces (its `edge_grid`). A triangle whose grid is finer
// than the edge's collapses its extra points onto the knots (its small triangles there
// have no area), so both triangles on the edge draw it between the very same vertices, and
// the rasteriser's rules leave no crack and no doubled pixel between them (T-junctions, even
// on the line, did: specks of background along the diagonals).
fn clip_on_face_edge(p: vec4<f32>, q: vec4<f32>, t: f32, m: u32) -> vec4<f32> {
    var lo = p;
    var hi = q;
    var s = t;
    if comes_before(q, p) {
        lo = q;
        hi = p;
        s = 1.0 - t;
    }
    // Exact: t is a step of a power-of-two grid, m a power of two, and both triangles find
    // the same s (the ends in one order), so they round a point to the same knot.
    let pieces = f32(m);
    let knot = floor(s * pieces + 0.5);
    return clip_from_world4(face_edge_point(lo, hi, knot / pieces));
}

// `edge_grid` of the edge p–q, its ends put in order.
fn edge_grid_of(p: vec4<f32>, q: vec4<f32>) -> u32 {
    if comes_before(q, p) {
        return edge_grid(q, p);
    }
    return edge_grid(p, q);
}

// The grid count of the triangle a, b, c whose edges ab, bc, ca take `edges`: what its
// middle needs, and at least each edge's, a power of two, so every edge's count divides it.
fn triangle_grid(a: vec4<f32>, b: vec4<f32>, c: vec4<f32>, edges: vec3<u32>) -> u32 {
    let third = vec2<f32>(1.0 / 3.0, 1.0 / 3.0);
    let middle = subdivisions_needed(a, b, face_point(a, b, c, third), (a + b + c) / 3.0, frame.face_grid);
    let n = power_of_two_grid(middle, frame.face_grid);
    return max(n, max(edges.x, max(edges.y, edges.z)));
}

// The clip position of grid point `ij` of the triangle a, b, c cut n × n, its edges ab,
// bc, ca cut as `edges` says: on an edge of the triangle, that edge's own polyline
// (`clip_on_face_edge`); inside, its own point.
fn clip_of_grid_point(a: vec4<f32>, b: vec4<f32>, c: vec4<f32>, ij: vec2<u32>, n: u32, edges: vec3<u32>) -> vec4<f32> {
    let step = 1.0 / f32(n);
    if ij.y == 0u {
        return clip_on_face_edge(a, b, f32(ij.x) * step, edges.x);
    }
    if ij.x == 0u {
        return clip_on_face_edge(a, c, f32(ij.y) * step, edges.z);
    }
    if ij.x + ij.y == n {
        return clip_on_face_edge(b, c, f32(ij.y) * step, edges.y);
    }
    return clip_from_world4(face_point(a, b, c, vec2<f32>(ij) * step));
}

// One instance per triangle, or flat ones unrolled (each vertex carrying the triangle),
// so the whole triangle is at hand for the eye test. Curved,
// it is an n × n grid of small triangles on the sphere, n up to `frame.face_grid` as its
// picture needs, a power of two and at least each edge's own count (`triangle_grid`), its
// edge points on the edges' shared knots (3 vertices a small triangle; the rest dropped).
@vertex
fn vs_face(
    @builtin(vertex_index) vi: u32,
    tri: FaceTriangle,
) -> FaceOut {
    var base = plain_color(tri.color, frame.face_color);
    if has_flag(FLAG_COLOR_BY_HOPF) {
        base = vec4<f32>(hopf_color(tri.a4 + tri.b4 + tri.c4), base.a);
    }
    let a = world4_from_model4(tri.a4);
    let b = world4_from_model4(tri.b4);
    let c = world4_from_model4(tri.c4);
    var out: FaceOut;
    if STRAIGHT {
        // vi % 3: drawn unrolled, the vertex index counts on across triangles.
        out = face_corner(vi % 3u, a, b, c, base);
    } else {
        let edges = vec3<u32>(edge_grid_of(a, b), edge_grid_of(b, c), edge_grid_of(c, a));
        let n = triangle_grid(a, b, c, edges);
        let small = vi / 3u;
        if small >= n * n {
            out.position = culled();
            return out;
        }
        let step = 1.0 / f32(n);
        let p0 = face_point(a, b, c, vec2<f32>(grid_corner(small, 0u, n)) * step);
        let p1 = face_point(a, b, c, vec2<f32>(grid_corner(small, 1u, n)) * step);
        let p2 = face_point(a, b, c, vec2<f32>(grid_corner(small, 2u, n)) * step);
        out = face_corner(vi % 3u, p0, p1, p2, base);
        // The shading is the small triangle's own; where it sits on screen follows the
        // edges' polylines, which its neighbours share.
        if !face_culled(p0, p1, p2) {
            out.position = clip_of_grid_point(a, b, c, grid_corner(small, vi % 3u, n), n, edges);
        }
    }
    if has_flag(FLAG_LIGHT_4D) {
        // Drawn once, a face shared by two cells takes the mean of their two shadings: what
        // the two cells' faces would add up to, at the face's own opacity.
        let centre = world4_from_model4((tri.a4 + tri.b4 + tri.c4) / 3.0);
        let to_eye = to_4d_eye(centre);
        var sum = vec3<f32>(0.0);
        var count = 0.0;
        for (var k = 0u; k < 2u; k++) {
            var n = tri.n1;
            if k == 1u {
                n = tri.n2;
            }
            if dot(n, n) > 0.0 {
                sum += cell_light(normalize(rotate4(n)), to_eye, out.color.rgb);
                count += 1.0;
            }
        }
        if count > 0.0 {
            out.color = vec4<f32>(sum / count, out.color.a);
        }
    }
    return highlighted_face(out, tri.color.a < 0.0);
}

// The GPU's pick: the flat face triangles again, each writing its number plus one (0 is the
// background) into an id target, front-most by the depth test. Unrolled, the triangle is
// vi / 3; instanced, the instance (vi < 3). See `render::pick_ids`.
struct FaceIdOut {
    @builtin(position) position: vec4<f32>,
    @location(0) @interpolate(flat) id: u32,
    @location(1) w4: f32,
}

@vertex
fn vs_face_id(
    @builtin(vertex_index) vi: u32,
    @builtin(instance_index) ii: u32,
    tri: FaceTriangle,
) -> FaceIdOut {
    let a = world4_from_model4(tri.a4);
    let b = world4_from_model4(tri.b4);
    let c = world4_from_model4(tri.c4);
    let corner = face_corner(vi % 3u, a, b, c, vec4<f32>(1.0));
    var out: FaceIdOut;
    out.position = corner.position;
    out.w4 = corner.w4;
    out.id = vi / 3u + ii + 1u;
    return out;
}

// The cells' triangles as the solid and by-cell styles draw them (shrunk, hidden and
// culled cells left out), each writing its cell's index plus one.
@vertex
fn vs_cell_face_id(@builtin(vertex_index) vi: u32, tri: CellTriangle) -> FaceIdOut {
    var out: FaceIdOut;
    let cell = cell_of(tri.centroid4, tri.normal4, tri.info, vec4<f32>(1.0));
    if !cell.visible {
        out.position = culled();
        return out;
    }
    let corner = face_corner(vi % 3u, shrink(tri.a4, cell), shrink(tri.b4, cell), shrink(tri.c4, cell), cell.base);
    out.position = corner.position;
    out.w4 = corner.w4;
    out.id = u32(max(tri.info.y, 0.0)) + 1u;
    return out;
}

@fragment
fn fs_face_id(in: FaceIdOut) -> @location(0) u32 {
    if outside_w(in.w4) {
        discard;
    }
    return in.id;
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
    tri: CellTriangle,
) -> FaceOut {
    let cell = cell_of(tri.centroid4, tri.normal4, tri.info, file_color(tri.color, frame.face_color));
    if !cell.visible {
        var out: FaceOut;
        out.position = culled();
        return out;
    }
    // vi % 3: drawn unrolled, the vertex index counts on across triangles.
    var out = face_corner(vi % 3u, shrink(tri.a4, cell), shrink(tri.b4, cell), shrink(tri.c4, cell), cell.base);
    if has_flag(FLAG_LIGHT_4D) {
        let n = normalize(rotate4(tri.normal4));
        out.color = vec4<f32>(cell_light(n, to_4d_eye(cell.centroid), out.color.rgb), out.color.a);
    }
    return highlighted_face(out, tri.info.w > 0.5);
}

// A face corner of a highlighted cell (`lit`): gold, at least 0.6 opaque, and fading
// toward the 4D eye as every face does (`face_corner`), or it would flood the picture
// near the stereographic pole.
fn highlighted_face(out: FaceOut, lit: bool) -> FaceOut {
    var gold = out;
    gold.color = highlighted(out.color, vec4<f32>(0.0, 0.0, 0.0, select(0.0, 1.0, lit)));
    gold.color.a = select(out.color.a, max(frame.face_opacity, 0.6) * eye_fade(out.w4), lit);
    return gold;
}

// The direction from a point (world4) toward the 4D eye: at w = 1/k, or along +w for the
// orthographic projection.
fn to_4d_eye(p: vec4<f32>) -> vec4<f32> {
    let eye = vec4<f32>(0.0, 0.0, 0.0, 1.0 / max(frame.k, 1.0e-30));
    return select(vec4<f32>(0.0, 0.0, 0.0, 1.0), eye - p, frame.k > 0.0);
}

// A cell's colour lit by its unit 4D normal `n`: ambient plus diffuse against the 4D light,
// plus a specular highlight against the 4D eye. The twin of `scene::cell_light`.
fn cell_light(n: vec4<f32>, to_eye: vec4<f32>, rgb: vec3<f32>) -> vec3<f32> {
    let diffuse = max(dot(n, frame.light4), 0.0);
    var half = frame.light4;
    let e = length(to_eye);
    if e > 0.0 {
        half = frame.light4 + to_eye / e;
    }
    var highlight = 0.0;
    if length(half) > 0.0 {
        highlight = pow(max(dot(n, normalize(half)), 0.0), SHININESS) * frame.specular;
    }
    return rgb * (AMBIENT + (1.0 - AMBIENT) * diffuse) + vec3<f32>(highlight);
}

// Translucent faces blend in two order-independent passes: first the background is
// attenuated by every face's (1 − α) (a product), then every face's α·colour is added (a
// sum). Both commute, so no sorting is needed and the picture is the same from every side.
@fragment
fn fs_face_attenuate(in: FaceOut) -> @location(0) vec4<f32> {
    if outside_w(in.w4) {
        discard;
    }
    return vec4<f32>(0.0, 0.0, 0.0, in.color.a);
}

// The solid style: each cell's faces opaque, the depth buffer sorting them.
@fragment
fn fs_face_solid(in: FaceOut) -> @location(0) vec4<f32> {
    if outside_w(in.w4) {
        discard;
    }
    return vec4<f32>(in.color.rgb, 1.0);
}

@fragment
fn fs_face_add(in: FaceOut) -> @location(0) vec4<f32> {
    if outside_w(in.w4) {
        discard;
    }
    return vec4<f32>(in.color.rgb * in.color.a, in.color.a);
}


// ---------------------------------------------------------------- slices

// Where segment a–b (rotated into world4) crosses the hyperplane w = slice_offset.
fn cross_point(a: vec4<f32>, b: vec4<f32>) -> vec4<f32> {
    let t = (frame.slice_offset - a.w) / (b.w - a.w);
    return mix(a, b, t);
}

// The section of a triangle a, b, c (rotated into world4) by the hyperplane: the two
// points where its sides cross, as (first, second, found). A triangle touching the
// hyperplane only at a corner gives nothing.
struct Crossing {
    a: vec4<f32>,
    b: vec4<f32>,
    found: bool,
    // The radius the curved face has at a and at b (its corners' radii, interpolated as
    // `face_point` does): where a curved trace sits.
    ra: f32,
    rb: f32,
}

fn triangle_crossing(a: vec4<f32>, b: vec4<f32>, c: vec4<f32>) -> Crossing {
    var out: Crossing;
    let h = frame.slice_offset;
    let above = vec3<bool>(a.w > h, b.w > h, c.w > h);
    let n = u32(above.x) + u32(above.y) + u32(above.z);
    out.found = n == 1u || n == 2u;
    if !out.found {
        return out;
    }
    // The lone corner (the one on its own side) and the other two.
    var lone = a;
    var p = b;
    var q = c;
    if above.y != above.x && above.y != above.z {
        lone = b;
        p = c;
        q = a;
    } else if above.z != above.x && above.z != above.y {
        lone = c;
        p = a;
        q = b;
    }
    out.a = cross_point(lone, p);
    out.b = cross_point(lone, q);
    let h_lone = h - lone.w;
    out.ra = mix(length(lone), length(p), h_lone / (p.w - lone.w));
    out.rb = mix(length(lone), length(q), h_lone / (q.w - lone.w));
    return out;
}

// The point at `t` of a crossing on the face as it is drawn: the flat segment's point,
// pushed toward the sphere by the curvature as `face_point` pushes the face, so a curved
// trace stays on the curved faces.
fn trace_point(x: Crossing, t: f32) -> vec4<f32> {
    let p = mix(x.a, x.b, t);
    let r = mix(x.ra, x.rb, t);
    let lp = length(p);
    if lp <= 0.0 {
        return p;
    }
    return p * (1.0 + (r / lp - 1.0) * frame.curvature);
}

// A face triangle's crossing segment, drawn as a thick edge: in the slice view as a 3D
// segment of the hyperplane, or (trace) in the projection at w = h.
fn slice_edge(vi: u32, a4: vec4<f32>, b4: vec4<f32>, c4: vec4<f32>, in_view3: bool) -> EdgeOut {
    let x = triangle_crossing(world4_from_model4(a4), world4_from_model4(b4), world4_from_model4(c4));
    if !x.found {
        var out: EdgeOut;
        out.position = culled();
        return out;
    }
    if in_view3 {
        return view3_segment(vi, x, frame.edge_color);
    }
    // The trace stands out from the projection's own edges: one colour, not the palette,
    // and magenta, away from the solid cells' orange and the depth palette's blues,
    // greens and yellows. Six vertices a segment: curved, as many segments along the face
    // as its picture needs (up to the frame's edge segments), so it bends with the faces.
    let piece = polyline_piece(vi, subdivisions_needed(x.a, x.b, trace_point(x, 0.5), mix(x.a, x.b, 0.5), frame.edge_segments));
    if !piece.drawn {
        var culled_out: EdgeOut;
        culled_out.position = culled();
        return culled_out;
    }
    var out = edge_quad_capped(list_corner(vi), trace_point(x, piece.t0), trace_point(x, piece.t1), frame.edge_color, piece.caps);
    out.color = vec4<f32>(1.0, 0.2, 0.85, 1.0);
    return out;
}

// A crossing segment as a thick edge in the hyperplane's 3D space.
fn view3_segment(vi: u32, x: Crossing, base: vec4<f32>) -> EdgeOut {
    let ca = frame.clip_from_view3 * vec4<f32>(x.a.xyz, 1.0);
    let cb = frame.clip_from_view3 * vec4<f32>(x.b.xyz, 1.0);
    return quad_from_clip(vi, ca, cb, x.a.w, x.b.w, base);
}

// Whether a section face with outward normal `n3`, through `p`, faces the camera.
fn faces_camera(n3: vec3<f32>, p: vec3<f32>) -> bool {
    let to_eye = select(frame.eye3.xyz, frame.eye3.xyz - p, frame.eye3.w > 0.5);
    return dot(n3, to_eye) > 0.0;
}

// A cell's face triangle's crossing, drawn only when the cell's section face is toward
// the camera: the solid's hidden edges stay hidden without a depth buffer.
@vertex
fn vs_slice_cell_edge(
    @builtin(vertex_index) vi: u32,
    tri: CellTriangle,
) -> EdgeOut {
    let x = triangle_crossing(world4_from_model4(tri.a4), world4_from_model4(tri.b4), world4_from_model4(tri.c4));
    let t = u32(max(tri.info.x, 0.0));
    let hidden = (frame.hidden_types & (1u << min(t, 31u))) != 0u || tri.info.z > 0.5;
    if !x.found || hidden || !faces_camera(normalize(rotate4(tri.normal4).xyz), x.a.xyz) {
        var out: EdgeOut;
        out.position = culled();
        return out;
    }
    return view3_segment(vi, x, frame.edge_color);
}

@vertex
fn vs_slice_edge(
    @builtin(vertex_index) vi: u32,
    tri: FaceTriangle,
) -> EdgeOut {
    return slice_edge(vi, tri.a4, tri.b4, tri.c4, true);
}

@vertex
fn vs_slice_trace(
    @builtin(vertex_index) vi: u32,
    tri: FaceTriangle,
) -> EdgeOut {
    return slice_edge(vi, tri.a4, tri.b4, tri.c4, false);
}

struct SliceOut {
    @builtin(position) position: vec4<f32>,
    @location(0) color: vec4<f32>,
    // The point in view3, for a highlighted section's stripes.
    @location(1) p3: vec3<f32>,
}

// The light on slice faces: from the camera and a little above, in view3.
fn slice_light(n3: vec3<f32>) -> f32 {
    let toward = normalize(frame.eye3.xyz + 0.35 * length(frame.eye3.xyz) * vec3<f32>(0.0, 1.0, 0.0));
    return 0.3 + 0.7 * max(dot(n3, toward), 0.0);
}

// The section of the tetrahedron `v` (world4) by a hyperplane, given each corner's signed
// side `s` of it: a triangle when one corner is on its own side, a quadrilateral when two
// are (corners in order round the boundary), nothing (count 0) when it is not cut.
struct TetSection {
    poly: array<vec4<f32>, 4>,
    count: u32,
}

fn tet_section(v: array<vec4<f32>, 4>, s: array<f32, 4>) -> TetSection {
    var out: TetSection;
    out.count = 0u;
    var above: array<u32, 4>;
    var below: array<u32, 4>;
    var na = 0u;
    var nb = 0u;
    for (var i = 0u; i < 4u; i++) {
        if s[i] > 0.0 {
            above[na] = i;
            na++;
        } else {
            below[nb] = i;
            nb++;
        }
    }
    if na == 0u || nb == 0u {
        return out;
    }
    if na == 1u || nb == 1u {
        var lone = above[0];
        var others = below;
        if nb == 1u {
            lone = below[0];
            others = above;
        }
        for (var k = 0u; k < 3u; k++) {
            out.poly[k] = mix(v[lone], v[others[k]], s[lone] / (s[lone] - s[others[k]]));
        }
        out.count = 3u;
    } else {
        let a0 = above[0];
        let a1 = above[1];
        let b0 = below[0];
        let b1 = below[1];
        out.poly[0] = mix(v[a0], v[b0], s[a0] / (s[a0] - s[b0]));
        out.poly[1] = mix(v[a0], v[b1], s[a0] / (s[a0] - s[b1]));
        out.poly[2] = mix(v[a1], v[b1], s[a1] / (s[a1] - s[b1]));
        out.poly[3] = mix(v[a1], v[b0], s[a1] / (s[a1] - s[b0]));
        out.count = 4u;
    }
    return out;
}

// One corner (vi = 0..6: two triangles) of the section of the tetrahedron (centroid, a,
// b, c) of a cell by the hyperplane: a triangle when one corner is on its own side, a
// quadrilateral when two are. Only faces toward the camera are drawn: the section of a
// convex polytope is convex, so that is its whole visible surface, without depth sorting.
@vertex
fn vs_slice_face(
    @builtin(vertex_index) vi: u32,
    tri: CellTriangle,
) -> SliceOut {
    var out: SliceOut;
    out.position = culled();
    let h = frame.slice_offset;
    var v = array<vec4<f32>, 4>(
        world4_from_model4(tri.centroid4),
        world4_from_model4(tri.a4),
        world4_from_model4(tri.b4),
        world4_from_model4(tri.c4),
    );
    let section = tet_section(v, array<f32, 4>(v[0].w - h, v[1].w - h, v[2].w - h, v[3].w - h));
    if section.count == 0u {
        return out;
    }
    var poly = section.poly;
    let count = section.count;
    // Two triangles (0, 1, 2) and (0, 2, 3); the second only for a quadrilateral.
    if vi >= 3u && count == 3u {
        return out;
    }
    var corners = array<u32, 6>(0u, 1u, 2u, 0u, 2u, 3u);
    let corner = corners[min(vi, 5u)];
    let n3 = normalize(rotate4(tri.normal4).xyz);
    let p = poly[corner].xyz;
    if !faces_camera(n3, p) {
        return out;
    }
    let t = u32(max(tri.info.x, 0.0));
    if (frame.hidden_types & (1u << min(t, 31u))) != 0u || tri.info.z > 0.5 {
        return out;
    }
    out.position = frame.clip_from_view3 * vec4<f32>(p, 1.0);
    out.p3 = p;
    var base = tri.color.rgb;
    if has_flag(FLAG_SLICE_BY_NORMAL) {
        base = 0.5 + 0.5 * normalize(rotate4(tri.normal4)).xyz;
    } else if tri.color.a <= 0.0 {
        base = type_color(t);
    }
    if tri.info.w > 0.5 {
        base = mix(base, HIGHLIGHT, 0.7);
    }
    var lit = base * slice_light(n3);
    if has_flag(FLAG_LIGHT_4D) {
        // The same 4D light as the projection's: the cell's 4D normal against it.
        let n4 = normalize(rotate4(tri.normal4));
        lit = cell_light(n4, to_4d_eye(world4_from_model4(tri.centroid4)), lit);
    }
    // Alpha 2 marks a highlighted section for the fragments' stripes (the blend replaces,
    // so alpha is free).
    out.color = vec4<f32>(lit, select(1.0, 2.0, tri.info.w > 0.5));
    return out;
}

// A highlighted cell's section is striped, gold and dark: a cross-section is often
// orange or yellow itself (the first cell type's colour), where gold alone would not
// stand out. The stripes are parallel planes of view3, so they lie on the solid as a
// texture would: they turn at its edges, and each face shows them at its own slant.
// Their edges are smoothed over a pixel.
@fragment
fn fs_slice_face(in: SliceOut) -> @location(0) vec4<f32> {
    let d = dot(in.p3, SLICE_STRIPE_DIR) / (2.0 * SLICE_STRIPE_WIDTH);
    // A triangle wave, 0 at a gold stripe's middle, 1 at a dark one's.
    let wave = abs(fract(d) * 2.0 - 1.0);
    let aa = max(2.0 * fwidth(d), 1.0e-6);
    let dark = select(0.0, smoothstep(0.5 - aa, 0.5 + aa, wave), in.color.a > 1.5);
    return vec4<f32>(in.color.rgb * (1.0 - 0.6 * dark), 1.0);
}

// A highlighted section's stripes: their planes' normal in view3, and their width there
// (the object is scaled to a unit sphere).
const SLICE_STRIPE_DIR: vec3<f32> = vec3<f32>(0.5298, 0.7947, 0.2964);
const SLICE_STRIPE_WIDTH: f32 = 0.045;

// ---------------------------------------------------------------- the retina

// The 4D eye's retina is cut into layers along the 3D camera's axis a. Layer i is the
// plane a·r = c in view3; since r = v.xyz / (1 − k v.w), it is the image of the 4D
// hyperplane a·v.xyz + c k v.w = c. Each cell's tetrahedra are cut by that hyperplane, and
// the 4D depth test keeps, at each point of the layer, the cell nearest the 4D eye (the
// largest w): true 4D occlusion.

struct RetinaOut {
    @builtin(position) position: vec4<f32>,
    @location(0) color: vec4<f32>,
    @location(1) @interpolate(flat) cell: u32,
}

struct RetinaTexel {
    @location(0) color: vec4<f32>,
    @location(1) cell: u32,
}

// The side of layer plane c that the world4 point v is on (the sign), and how far.
fn retina_side(v: vec4<f32>, c: f32) -> f32 {
    return dot(frame.retina_axis.xyz, v.xyz) + c * frame.k * v.w - c;
}

// Corner `corner_index` (0..6: two triangles) of the section of the tetrahedron `v`
// (world4: centroid, a, b, c) of a cell by layer `layer`'s hyperplane: a triangle or a
// quadrilateral. Its depth is the 4D depth, 0 at w = 1 (nearest the 4D eye) to 1 at
// w = −1. `info`, `normal4` and `file_color` are the cell's (as `CellTriangle`'s).
fn retina_corner(
    layer: u32,
    corner_index: u32,
    v: array<vec4<f32>, 4>,
    normal4: vec4<f32>,
    info: vec4<f32>,
    file_color: vec4<f32>,
) -> RetinaOut {
    var out: RetinaOut;
    out.position = culled();
    let t = u32(max(info.x, 0.0));
    let hidden = (frame.hidden_types & (1u << min(t, 31u))) != 0u || info.z > 0.5;
    if layer >= frame.retina_layers || hidden {
        return out;
    }
    let c = frame.retina_start + (f32(layer) + 0.5) * frame.retina_step;
    let section = tet_section(
        v,
        array<f32, 4>(retina_side(v[0], c), retina_side(v[1], c), retina_side(v[2], c), retina_side(v[3], c)),
    );
    if section.count == 0u {
        return out;
    }
    var poly = section.poly;
    let count = section.count;
    if corner_index >= 3u && count == 3u {
        return out;
    }
    var corners = array<u32, 6>(0u, 1u, 2u, 0u, 2u, 3u);
    let p4 = poly[corners[min(corner_index, 5u)]];
    if p4.w > w_limit() {
        return out;
    }
    let clip = frame.clip_from_view3 * vec4<f32>(view3_from_world4(p4), 1.0);
    let depth = clamp(0.5 - 0.5 * p4.w, 0.0, 1.0);
    out.position = vec4<f32>(clip.xy, depth * clip.w, clip.w);
    let n4 = normalize(rotate4(normal4));
    // By type when asked, else the file's colour, else the 4D normal: the retina shows
    // cells next to cells, and one colour for all of them would hide where they meet.
    var base = 0.5 + 0.5 * n4.xyz;
    if has_flag(FLAG_COLOR_BY_TYPE) {
        base = type_color(t);
    } else if file_color.a > 0.0 && !has_flag(FLAG_COLOR_BY_NORMAL) {
        base = file_color.rgb;
    }
    if info.w > 0.5 {
        base = mix(base, HIGHLIGHT, 0.7);
    }
    var lit = base;
    if has_flag(FLAG_LIGHT_4D) {
        lit = cell_light(n4, to_4d_eye(v[0]), base);
    }
    out.color = vec4<f32>(lit, 1.0);
    out.cell = u32(max(info.y, 0.0)) + 1u;
    return out;
}

// Every cell triangle's tetrahedron, in layer vi / 6 (the draw's vertex range picks the
// layer): the path for devices without compute binning.
@vertex
fn vs_retina(
    @builtin(vertex_index) vi: u32,
    tri: CellTriangle,
) -> RetinaOut {
    let v = array<vec4<f32>, 4>(
        world4_from_model4(tri.centroid4),
        world4_from_model4(tri.a4),
        world4_from_model4(tri.b4),
        world4_from_model4(tri.c4),
    );
    return retina_corner(vi / 6u, vi % 6u, v, tri.normal4, tri.info, tri.color);
}

@fragment
fn fs_retina(in: RetinaOut) -> RetinaTexel {
    var out: RetinaTexel;
    out.color = in.color;
    out.cell = in.cell;
    return out;
}
