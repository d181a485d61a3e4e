//! Pointing at the object: which vertex, edge, face or cell of a mesh is drawn under a
//! pixel, by the scene's own projection and camera (the CPU twin of the picture), what it
//! is, and where its centre lies, for the turn that brings it to the 4D eye.
//!
//! Elements are numbered as `mesh export`'s 4OFF writes them: vertices, faces and cells in
//! file order, edges in the mesh's edge order (each edge once, as `Mesh4::edges`).

use glam::{Mat4, Vec2, Vec3, Vec4};

use crate::math::Rot4;
use crate::mesh::Mesh4;

use super::ViewSettings;

/// One element of a mesh.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Element {
    /// A vertex, by index.
    Vertex(usize),
    /// An edge, by index.
    Edge(usize),
    /// A face (polygon), by index.
    Face(usize),
    /// A cell (polyhedron), by index.
    Cell(usize),
}

impl Element {
    /// "vertex", "edge", "face" or "cell".
    #[must_use]
    pub fn kind(&self) -> &'static str {
        match self {
            Self::Vertex(_) => "vertex",
            Self::Edge(_) => "edge",
            Self::Face(_) => "face",
            Self::Cell(_) => "cell",
        }
    }

    /// Its index among its kind.
    #[must_use]
    pub fn index(&self) -> usize {
        match *self {
            Self::Vertex(i) | Self::Edge(i) | Self::Face(i) | Self::Cell(i) => i,
        }
    }
}

/// Why an element cannot be named or turned to.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum PickError {
    /// The index is past the mesh's elements of that kind.
    #[error("{kind} {index} does not exist: the mesh has {count} {kind}s (0 to {last})", last = count.saturating_sub(1))]
    NoSuch {
        /// vertex, edge, face or cell.
        kind: &'static str,
        /// The index asked for.
        index: usize,
        /// How many there are.
        count: usize,
    },
    /// The element's centre is the origin, so it has no direction to turn to the eye.
    #[error("the {0}'s centre is the centre of the object: it has no direction to turn to the eye")]
    AtCentre(&'static str),
}

/// Checks that `e` exists in `mesh`.
pub fn check(mesh: &Mesh4, e: Element) -> Result<(), PickError> {
    let count = match e {
        Element::Vertex(_) => mesh.vertices().len(),
        Element::Edge(_) => mesh.edges().len(),
        Element::Face(_) => mesh.faces().len(),
        Element::Cell(_) => mesh.cells().len(),
    };
    if e.index() < count {
        Ok(())
    } else {
        Err(PickError::NoSuch {
            kind: e.kind(),
            index: e.index(),
            count,
        })
    }
}

/// The distinct vertices of face `f`'s polygon.
pub(super) fn face_vertices(mesh: &Mesh4, f: usize) -> &[u32] {
    mesh.faces().get(f).map_or(&[], Vec::as_slice)
}

/// The distinct vertex indices of cell `c`.
pub(super) fn cell_vertices(mesh: &Mesh4, c: usize) -> Vec<u32> {
    let mut ids: Vec<u32> = mesh
        .cells()
        .get(c)
        .into_iter()
        .flatten()
        .flat_map(|&f| face_vertices(mesh, f as usize).iter().copied())
        .collect();
    ids.sort_unstable();
    ids.dedup();
    ids
}

fn mean(mesh: &Mesh4, ids: &[u32]) -> Vec4 {
    let v = mesh.vertices();
    ids.iter()
        .filter_map(|&i| v.get(i as usize))
        .copied()
        .sum::<Vec4>()
        / ids.len().max(1) as f32
}

/// The element's centre in the mesh's own coordinates: the vertex, the edge's midpoint,
/// the mean of a face's or a cell's vertices.
pub fn centre(mesh: &Mesh4, e: Element) -> Result<Vec4, PickError> {
    check(mesh, e)?;
    Ok(match e {
        Element::Vertex(i) => mesh.vertices()[i],
        Element::Edge(i) => {
            let [a, b] = mesh.edges()[i];
            mean(mesh, &[a, b])
        }
        Element::Face(i) => mean(mesh, face_vertices(mesh, i)),
        Element::Cell(i) => mean(mesh, &cell_vertices(mesh, i)),
    })
}

/// The shortest turn, applied after `rot`, that brings the element's centre onto the +w
/// axis (toward the perspective eye), and its angle in degrees: a simple rotation in the
/// plane of the rotated centre and +w.
pub fn turn_to_eye(mesh: &Mesh4, e: Element, rot: &Rot4) -> Result<(Rot4, f64), PickError> {
    let c = centre(mesh, e)?;
    let world = rot.rotate(c.as_dvec4());
    if world.length() < 1e-9 * f64::from(mesh.circumradius().max(1e-30)) {
        return Err(PickError::AtCentre(e.kind()));
    }
    let (turn, angle) =
        Rot4::turn_onto(world, glam::DVec4::W).map_err(|_| PickError::AtCentre(e.kind()))?;
    Ok((turn, angle.to_degrees()))
}

/// The cells each face belongs to.
pub(super) fn face_cells(mesh: &Mesh4) -> Vec<Vec<usize>> {
    let mut out = vec![Vec::new(); mesh.faces().len()];
    for (c, cell) in mesh.cells().iter().enumerate() {
        for &f in cell {
            if let Some(list) = out.get_mut(f as usize) {
                list.push(c);
            }
        }
    }
    out
}

/// A vertex as the picture has it: its pixel (x right, y down) and its depth (smaller is
/// nearer), or `None` behind the 4D or the 3D eye.
fn screen_point(view: &ViewSettings, clip: &Mat4, size: Vec2, world: Vec4) -> Option<(Vec2, f32)> {
    let p: Vec3 = view.projection.view3_from_world4(world)?;
    let c = *clip * p.extend(1.0);
    if c.w <= 0.0 {
        return None;
    }
    let ndc = Vec2::new(c.x, c.y) / c.w;
    Some((
        Vec2::new((ndc.x + 1.0) * 0.5 * size.x, (1.0 - ndc.y) * 0.5 * size.y),
        c.z / c.w,
    ))
}

/// The distance from `p` to the segment `a`–`b`, and where along it (0 to 1).
fn segment_distance(p: Vec2, a: Vec2, b: Vec2) -> (f32, f32) {
    let d = b - a;
    let t = if d.length_squared() > 0.0 {
        ((p - a).dot(d) / d.length_squared()).clamp(0.0, 1.0)
    } else {
        0.0
    };
    ((a + d * t - p).length(), t)
}

/// Barycentric weights of `p` in triangle `a b c`, when it is inside.
fn inside(p: Vec2, a: Vec2, b: Vec2, c: Vec2) -> Option<[f32; 3]> {
    let area = (b - a).perp_dot(c - a);
    if area.abs() < 1e-12 {
        return None;
    }
    let wa = (b - p).perp_dot(c - p) / area;
    let wb = (c - p).perp_dot(a - p) / area;
    let wc = 1.0 - wa - wb;
    (wa >= 0.0 && wb >= 0.0 && wc >= 0.0).then_some([wa, wb, wc])
}

/// The element drawn under pixel `at` (x right, y down, in the picture's pixels) of a
/// `size` picture of `mesh` seen as `view` at `rot`, with `ppp` pixels per point (line
/// widths and dots are in points): the nearest vertex within reach when vertices are drawn,
/// else the nearest edge within reach when edges are, else the front-most face under the
/// pixel, named by its front cell when the mesh has cells. Edges are taken straight (a
/// curved edge's chord). `None` over the background.
#[must_use]
pub fn pick(
    mesh: &Mesh4,
    rot: &Rot4,
    view: &ViewSettings,
    size: [u32; 2],
    ppp: f32,
    at: Vec2,
) -> Option<Element> {
    let (screen, clip, size_v, scale) = screen_points(mesh, rot, view, size);
    let style = &view.style;
    // What only cells hidden by hand hold is not drawn (`render` leaves it out of the
    // plain layers), so it is not there to point at.
    let drawn = crate::mesh::shown_elements(mesh);
    let drawn_vertex = |i: usize| drawn.is_none_or(|s| s.vertices.get(i) != Some(&false));
    let drawn_edge = |i: usize| drawn.is_none_or(|s| s.edges.get(i) != Some(&false));
    let ppp = if ppp.is_finite() && ppp > 0.0 {
        ppp
    } else {
        1.0
    };
    // Hidden cells (one by one, by type, or culled as facing away from the 4D eye, as
    // the shader culls them) are not there to point at.
    let frames = if style.cells.cull_back {
        mesh.cell_frames()
    } else {
        Vec::new()
    };
    let k = view.projection.k();
    let culled = |c: usize| {
        frames.get(c).is_some_and(|&(centre, normal)| {
            let cosine = super::cull::eye_cosine(rot, centre, normal, scale, k);
            super::cull::faces_away(cosine, style.cells.cull_threshold)
        })
    };
    let hidden = |c: usize| {
        mesh.cell_mark(c) & crate::mesh::CELL_HIDDEN != 0
            || style.cells.hidden_types & 1u32.checked_shl(mesh.cell_type(c)).unwrap_or(0) != 0
            || culled(c)
    };
    let cells = face_cells(mesh);
    let shown = |f: usize| {
        mesh.cells().is_empty()
            || cells
                .get(f)
                .is_some_and(|cs| cs.iter().any(|&c| !hidden(c)))
    };
    // Solid cells are opaque: a vertex or an edge behind the front face at its own pixel
    // is not seen, so not picked (a click on a solid cube named an edge behind it).
    let opaque = style.solid && style.faces && !mesh.cells().is_empty();
    let seen = |p: Vec2, z: f32| {
        !opaque || front_face(mesh, &screen, p, &shown).is_none_or(|(_, d)| z <= d + SEEN_DEPTH)
    };
    if style.vertices {
        let reach = (0.5 * style.vertex_size * ppp + 3.0).max(6.0);
        let nearest = screen
            .iter()
            .enumerate()
            .filter(|&(i, _)| drawn_vertex(i))
            .filter_map(|(i, s)| s.map(|(p, z)| (i, p, (p - at).length(), z)))
            // Within reach first: a test against every face for each of a big mesh's
            // vertices would stall each hover.
            .filter(|&(_, p, d, z)| d <= reach && seen(p, z))
            .map(|(i, _, d, z)| (i, d, z))
            .min_by(|a, b| a.1.total_cmp(&b.1).then(a.2.total_cmp(&b.2)));
        if let Some((i, _, _)) = nearest {
            return Some(Element::Vertex(i));
        }
    }
    if style.edges {
        let reach = (0.5 * style.edge_width * ppp + 3.0).max(4.0);
        let nearest = mesh
            .edges()
            .iter()
            .enumerate()
            .filter(|&(i, _)| drawn_edge(i))
            .filter_map(|(i, &[a, b])| {
                let (pa, za) = screen.get(a as usize).copied().flatten()?;
                let (pb, zb) = screen.get(b as usize).copied().flatten()?;
                let (d, t) = segment_distance(at, pa, pb);
                let z = za + (zb - za) * t;
                (d <= reach && seen(pa + (pb - pa) * t, z)).then_some((i, d, z))
            })
            .min_by(|a, b| a.1.total_cmp(&b.1).then(a.2.total_cmp(&b.2)));
        if let Some((i, _, _)) = nearest {
            return Some(Element::Edge(i));
        }
    }
    let (front, _) = front_face(mesh, &screen, at, &shown)?;
    if mesh.cells().is_empty() {
        return Some(Element::Face(front));
    }
    // Of the face's cells, the one whose centre is nearer the camera is in front.
    let depth_of = |c: usize| {
        let centre = mean(mesh, &cell_vertices(mesh, c));
        screen_point(view, &clip, size_v, rot.rotate_f32(centre * scale)).map_or(f32::MAX, |s| s.1)
    };
    cells
        .get(front)
        .into_iter()
        .flatten()
        .copied()
        .filter(|&c| !hidden(c))
        .min_by(|&a, &b| depth_of(a).total_cmp(&depth_of(b)))
        .map_or(Some(Element::Face(front)), |c| Some(Element::Cell(c)))
}

/// The face whose projection covers pixel `at` nearest the camera, of the mesh's faces
/// but those only cells hidden by hand hold (as the plain faces are uploaded): the twin of
/// the GPU's id pass (`render::pick_ids`), which the tests hold it to. Unlike the pass it ignores the depth window (`w_range`), and it fans
/// each face from its first corner (a star polygon's triangles differ).
#[must_use]
pub fn front_face_at(
    mesh: &Mesh4,
    rot: &Rot4,
    view: &ViewSettings,
    size: [u32; 2],
    at: Vec2,
) -> Option<usize> {
    let shown = crate::mesh::shown_elements(mesh).map(|s| &s.faces);
    let kept = |f: usize| shown.is_none_or(|s| s.get(f) != Some(&false));
    front_face(mesh, &screen_points(mesh, rot, view, size).0, at, &kept).map(|(f, _)| f)
}

/// Each vertex as the picture has it ([`screen_point`]): its pixel and depth, if seen.
type ScreenPoints = Vec<Option<(Vec2, f32)>>;

/// Every vertex as a `size` picture has it ([`screen_point`]), with the picture's clip
/// matrix, size and the mesh's scale to unit circumradius.
fn screen_points(
    mesh: &Mesh4,
    rot: &Rot4,
    view: &ViewSettings,
    size: [u32; 2],
) -> (ScreenPoints, Mat4, Vec2, f32) {
    let size_v = Vec2::new(size[0].max(1) as f32, size[1].max(1) as f32);
    let clip = view.camera.clip_from_view3(size_v.x / size_v.y);
    let scale = 1.0 / mesh.circumradius().max(f32::MIN_POSITIVE);
    let screen = mesh
        .vertices()
        .iter()
        .map(|&v| screen_point(view, &clip, size_v, rot.rotate_f32(v * scale)))
        .collect();
    (screen, clip, size_v, scale)
}

/// How far behind the front face (in the picture's depth, 0 to 1) a vertex or an edge may
/// lie and still be seen: a face's own corners and sides lie on it, up to rounding.
const SEEN_DEPTH: f32 = 1e-4;

/// The face whose projection covers `at` nearest the camera, and its depth there.
fn front_face(
    mesh: &Mesh4,
    screen: &[Option<(Vec2, f32)>],
    at: Vec2,
    shown: &dyn Fn(usize) -> bool,
) -> Option<(usize, f32)> {
    let mut best: Option<(usize, f32)> = None;
    for (f, face) in mesh.faces().iter().enumerate() {
        if !shown(f) {
            continue;
        }
        let pts: Option<Vec<(Vec2, f32)>> = face
            .iter()
            .map(|&i| screen.get(i as usize).copied().flatten())
            .collect();
        let Some(pts) = pts else { continue };
        let Some(&(a, za)) = pts.first() else {
            continue;
        };
        for w in pts.windows(2).skip(1) {
            let [(b, zb), (c, zc)] = [w[0], w[1]];
            if let Some([wa, wb, wc]) = inside(at, a, b, c) {
                let z = wa * za + wb * zb + wc * zc;
                if best.is_none_or(|(_, bz)| z < bz) {
                    best = Some((f, z));
                }
            }
        }
    }
    best
}
