//! The section of a 4D mesh by the hyperplane w = h: the mesh is turned by (p, q) and
//! scaled to unit circumradius exactly as the renderer draws it, then cut.
//!
//! For a polytope (a mesh with cells) the section is a convex polyhedron: every edge that
//! crosses the hyperplane, or vertex that lies in it, gives a vertex; every crossing cell
//! gives a face, an ordered convex polygon labelled with the cell; the faces' sides are the
//! edges. Degenerate cuts come out right: coincident points merge (a cut through vertices),
//! a cell lying in the hyperplane gives its faces through its neighbours, and coplanar faces
//! merge into one. For surfaces and curves (no cells) the section is the set of segments
//! where faces cross, and the points where lone edges cross.
//!
//! A star polytope's cells pass through themselves, so their sections are no convex hulls:
//! they are cut as the renderer fills them, as cones from the cell's centre over its face
//! triangles (`section_star`).
//!
//! Computed in f64 from the mesh's f32 coordinates; points within [`SECTION_EPSILON`] of
//! each other, or of the hyperplane, count as one, or as on it.

use std::collections::HashMap;

use glam::{DVec3, DVec4};

use super::Mesh4;
use crate::math::Rot4;

/// Distance (unit circumradius) under which points merge and a vertex lies in the
/// hyperplane.
pub const SECTION_EPSILON: f64 = 1e-6;

/// One face of a section: a convex polygon of section vertices, counter-clockwise seen from
/// outside, and the 4D cell it came from.
#[derive(Clone, Debug, PartialEq)]
pub struct SectionFace {
    /// Indices into [`Section::vertices`].
    pub vertices: Vec<u32>,
    /// The cell of the mesh.
    pub cell: usize,
    /// The cell's type (see [`Mesh4::cell_type`]).
    pub cell_type: u32,
    /// The cell's colour from its file, if any.
    pub color: Option<[f32; 4]>,
    /// The face's outward unit normal in the section's 3D space.
    pub normal: DVec3,
}

/// The section of a mesh at one offset.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Section {
    /// The offset h: the hyperplane is w = h, in circumradii.
    pub offset: f64,
    /// The points, in the rotated, unit-scaled frame with w dropped.
    pub vertices: Vec<DVec3>,
    /// Segments between points: the faces' sides, or a surface's crossing curves.
    pub edges: Vec<[u32; 2]>,
    /// The faces (polytopes only).
    pub faces: Vec<SectionFace>,
    /// How far the mesh reaches along w after the turn: (least, greatest).
    pub w_range: (f64, f64),
}

impl Section {
    /// Nothing is cut.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.vertices.is_empty()
    }
}

/// Why a section cannot be computed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SectionError {
    /// The offset is NaN or infinite.
    #[error("the slice offset {0} is not a finite number")]
    Offset(f64),
}

/// Points, merged when closer than [`SECTION_EPSILON`] (a grid of that size, searched with
/// its neighbours).
#[derive(Default)]
pub(super) struct PointSet {
    pub(super) points: Vec<DVec3>,
    grid: HashMap<[i64; 3], Vec<u32>>,
}

impl PointSet {
    fn key(p: DVec3) -> [i64; 3] {
        let k = |x: f64| (x / SECTION_EPSILON).floor() as i64;
        [k(p.x), k(p.y), k(p.z)]
    }

    pub(super) fn insert(&mut self, p: DVec3) -> u32 {
        let [x, y, z] = Self::key(p);
        for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    if let Some(ids) = self.grid.get(&[x + dx, y + dy, z + dz]) {
                        for &i in ids {
                            if self.points[i as usize].distance(p) <= SECTION_EPSILON {
                                return i;
                            }
                        }
                    }
                }
            }
        }
        let i = self.points.len() as u32;
        self.points.push(p);
        self.grid.entry([x, y, z]).or_default().push(i);
        i
    }
}

/// The mesh's vertices turned by `rot` and scaled to unit circumradius, as the renderer
/// does (f64).
fn world4(mesh: &Mesh4, rot: &Rot4) -> Vec<DVec4> {
    let r = f64::from(mesh.circumradius());
    let scale = if r > 0.0 && r.is_finite() {
        1.0 / r
    } else {
        1.0
    };
    mesh.vertices()
        .iter()
        .map(|v| rot.rotate(v.as_dvec4() * scale))
        .collect()
}

/// The cutter: the turned vertices, their signed heights over the hyperplane, and the
/// crossing point of each edge, found once.
struct Cut<'a> {
    world: &'a [DVec4],
    height: Vec<f64>,
    points: PointSet,
    crossing: HashMap<(u32, u32), Option<u32>>,
}

impl Cut<'_> {
    fn on_plane(&self, v: u32) -> bool {
        self.height[v as usize].abs() <= SECTION_EPSILON
    }

    /// The section point on edge a–b: an end on the hyperplane, or the crossing.
    fn crossing(&mut self, a: u32, b: u32) -> Option<u32> {
        let key = (a.min(b), a.max(b));
        if let Some(&known) = self.crossing.get(&key) {
            return known;
        }
        let (da, db) = (self.height[a as usize], self.height[b as usize]);
        let (pa, pb) = (self.world[a as usize], self.world[b as usize]);
        let p = if self.on_plane(a) {
            Some(pa.truncate())
        } else if self.on_plane(b) {
            Some(pb.truncate())
        } else if da * db < 0.0 {
            let t = da / (da - db);
            Some((pa + (pb - pa) * t).truncate())
        } else {
            None
        };
        let id = p.map(|p| self.points.insert(p));
        self.crossing.insert(key, id);
        id
    }
}

/// The section of `mesh`, turned by `rot`, by the hyperplane w = `offset`.
pub fn section(mesh: &Mesh4, rot: &Rot4, offset: f64) -> Result<Section, SectionError> {
    if !offset.is_finite() {
        return Err(SectionError::Offset(offset));
    }
    let world = world4(mesh, rot);
    let w_range = world
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p.w), hi.max(p.w))
        });
    let mut cut = Cut {
        height: world.iter().map(|p| p.w - offset).collect(),
        world: &world,
        points: PointSet::default(),
        crossing: HashMap::new(),
    };
    let (edges, faces) = if mesh.cells().is_empty() {
        (surface_segments(mesh, &mut cut), Vec::new())
    } else if mesh.self_intersecting() {
        super::section_star::star_section(mesh, rot, offset, &mut cut.points)
    } else {
        let faces = merge_coplanar(polytope_faces(mesh, rot, &mut cut), &cut.points.points);
        (sides_of(&faces), faces)
    };
    Ok(Section {
        offset,
        vertices: cut.points.points,
        edges,
        faces,
        w_range: if world.is_empty() {
            (0.0, 0.0)
        } else {
            w_range
        },
    })
}

/// One face per crossing cell (cells in the hyperplane give theirs through their
/// neighbours), duplicates removed.
fn polytope_faces(mesh: &Mesh4, rot: &Rot4, cut: &mut Cut<'_>) -> Vec<SectionFace> {
    let frames = mesh.cell_frames();
    let mut faces = Vec::new();
    let mut seen = std::collections::HashSet::new();
    for (c, cell) in mesh.cells().iter().enumerate() {
        let mut corners: Vec<u32> = cell
            .iter()
            .flat_map(|&f| mesh.faces()[f as usize].iter().copied())
            .collect();
        corners.sort_unstable();
        corners.dedup();
        if corners.iter().all(|&v| cut.on_plane(v)) {
            continue;
        }
        let mut ids = Vec::new();
        for &f in cell {
            for [a, b] in super::face_edges(&mesh.faces()[f as usize]) {
                if let Some(i) = cut.crossing(a, b) {
                    ids.push(i);
                }
            }
        }
        ids.sort_unstable();
        ids.dedup();
        let normal = frames
            .get(c)
            .map_or(DVec3::Z, |(_, n)| rot.rotate(n.as_dvec4()).truncate());
        let Some(normal) = normal.try_normalize() else {
            continue;
        };
        let Some(ordered) = convex_polygon(&ids, &cut.points.points, normal) else {
            continue;
        };
        let mut key = ordered.clone();
        key.sort_unstable();
        if seen.insert(key) {
            faces.push(SectionFace {
                vertices: ordered,
                cell: c,
                cell_type: mesh.cell_type(c),
                color: mesh.cell_colors().get(c).copied(),
                normal,
            });
        }
    }
    faces
}

/// The points `ids` (in one plane with unit normal `normal`) as a convex polygon,
/// counter-clockwise about the normal; `None` when they do not span an area.
fn convex_polygon(ids: &[u32], points: &[DVec3], normal: DVec3) -> Option<Vec<u32>> {
    if ids.len() < 3 {
        return None;
    }
    let (u, mut v) = normal.any_orthonormal_pair();
    // Right-handed (u, v, normal), so counter-clockwise in (u, v) is about the normal.
    if u.cross(v).dot(normal) < 0.0 {
        v = -v;
    }
    let flat: Vec<(u32, glam::DVec2)> = ids
        .iter()
        .map(|&i| {
            let p = points[i as usize];
            (i, glam::DVec2::new(p.dot(u), p.dot(v)))
        })
        .collect();
    let hull = hull_2d(flat);
    (hull.len() >= 3).then_some(hull)
}

/// The convex hull of 2D points, counter-clockwise, collinear points dropped (Andrew's
/// monotone chain).
fn hull_2d(mut pts: Vec<(u32, glam::DVec2)>) -> Vec<u32> {
    pts.sort_by(|a, b| a.1.x.total_cmp(&b.1.x).then(a.1.y.total_cmp(&b.1.y)));
    let cross = |o: glam::DVec2, a: glam::DVec2, b: glam::DVec2| (a - o).perp_dot(b - o);
    let area_eps = SECTION_EPSILON * SECTION_EPSILON;
    let chain = |iter: &mut dyn Iterator<Item = (u32, glam::DVec2)>| {
        let mut out: Vec<(u32, glam::DVec2)> = Vec::new();
        for p in iter {
            while out.len() >= 2
                && cross(out[out.len() - 2].1, out[out.len() - 1].1, p.1) <= area_eps
            {
                out.pop();
            }
            out.push(p);
        }
        out
    };
    let mut lower = chain(&mut pts.iter().copied());
    let mut upper = chain(&mut pts.iter().rev().copied());
    lower.pop();
    upper.pop();
    lower.extend(upper);
    lower.into_iter().map(|(i, _)| i).collect()
}

/// Faces in one plane (same outward normal and distance from the origin) merged into their
/// convex hull: a cut that meets two cells in one plane gives one face.
fn merge_coplanar(faces: Vec<SectionFace>, points: &[DVec3]) -> Vec<SectionFace> {
    let mut out: Vec<SectionFace> = Vec::with_capacity(faces.len());
    for f in faces {
        let d = points[f.vertices[0] as usize].dot(f.normal);
        let same = out.iter().position(|g| {
            g.normal.distance(f.normal) <= 1e-6
                && (points[g.vertices[0] as usize].dot(g.normal) - d).abs() <= 1e-6
        });
        match same {
            Some(i) => {
                let mut ids = out[i].vertices.clone();
                ids.extend(&f.vertices);
                ids.sort_unstable();
                ids.dedup();
                if let Some(merged) = convex_polygon(&ids, points, out[i].normal) {
                    out[i].vertices = merged;
                }
            }
            None => out.push(f),
        }
    }
    out
}

/// The faces' sides, each once.
fn sides_of(faces: &[SectionFace]) -> Vec<[u32; 2]> {
    let mut seen = std::collections::HashSet::new();
    faces
        .iter()
        .flat_map(|f| super::face_edges(&f.vertices))
        .filter(|&[a, b]| a != b && seen.insert((a.min(b), a.max(b))))
        .collect()
}

/// A surface's or curve's section: the segment where each face crosses (its two crossing
/// points), and the points where edges of no face cross.
fn surface_segments(mesh: &Mesh4, cut: &mut Cut<'_>) -> Vec<[u32; 2]> {
    let mut segments = Vec::new();
    let mut seen = std::collections::HashSet::new();
    for face in mesh.faces() {
        let mut ids: Vec<u32> = super::face_edges(face)
            .filter_map(|[a, b]| cut.crossing(a, b))
            .collect();
        ids.sort_unstable();
        ids.dedup();
        if let [a, b] = ids[..]
            && seen.insert((a, b))
        {
            segments.push([a, b]);
        }
    }
    for &[a, b] in mesh.edges() {
        let _point = cut.crossing(a, b);
    }
    segments
}
