//! The geometry a net is made of: each cell's vertices and 3-flat, the hinge between two
//! cells that share a face, and the rigid motions that turn a child about its hinge.

use glam::{DMat4, DVec4};

use super::NetError;

/// A rigid motion of 4D space: `v ↦ m v + o`, with `m` a rotation.
#[derive(Clone, Copy, Debug, PartialEq)]
#[must_use]
pub struct Rigid {
    /// The rotation part.
    pub m: DMat4,
    /// The translation part.
    pub o: DVec4,
}

impl Rigid {
    /// The motion that moves nothing.
    pub const IDENTITY: Self = Self {
        m: DMat4::IDENTITY,
        o: DVec4::ZERO,
    };

    /// Where this motion takes `v`.
    #[must_use]
    pub fn apply(&self, v: DVec4) -> DVec4 {
        self.m * v + self.o
    }

    /// `self` after `inner`: first `inner`, then `self`.
    pub fn after(&self, inner: &Self) -> Self {
        Self {
            m: self.m * inner.m,
            o: self.m * inner.o + self.o,
        }
    }
}

/// The rotation by `angle` in the plane of the orthonormal pair (a, b), turning a toward
/// b; every direction orthogonal to both stays.
pub fn plane_rotation(a: DVec4, b: DVec4, angle: f64) -> DMat4 {
    let (s, c) = angle.sin_cos();
    let outer = |x: DVec4, y: DVec4| DMat4::from_cols(x * y.x, x * y.y, x * y.z, x * y.w);
    // R = I + (cos − 1)(a aᵀ + b bᵀ) + sin (b aᵀ − a bᵀ).
    DMat4::IDENTITY + (outer(a, a) + outer(b, b)) * (c - 1.0) + (outer(b, a) - outer(a, b)) * s
}

/// Orthonormal directions spanned by `points` (Gram–Schmidt, taking the largest remaining
/// difference each time so near-degenerate choices never decide), at most `max` of them,
/// and the largest distance of a point from the flat they span through `points[0]`.
pub fn span(points: &[DVec4], max: usize) -> (Vec<DVec4>, f64) {
    let Some(&origin) = points.first() else {
        return (Vec::new(), 0.0);
    };
    let mut basis: Vec<DVec4> = Vec::new();
    let residual = |p: DVec4, basis: &[DVec4]| {
        let mut r = p - origin;
        for e in basis {
            r -= r.dot(*e) * *e;
        }
        r
    };
    loop {
        let best = points
            .iter()
            .map(|&p| residual(p, &basis))
            .max_by(|a, b| a.length_squared().total_cmp(&b.length_squared()))
            .unwrap_or(DVec4::ZERO);
        if basis.len() == max || best.length() < 1e-9 {
            return (basis, best.length());
        }
        basis.push(best.normalize());
    }
}

/// One cell: its vertex ids (sorted) and their positions, its centroid, and its 3-flat's
/// unit normal.
#[derive(Clone, Debug)]
pub struct CellGeometry {
    /// The cell's distinct vertex ids, sorted.
    pub ids: Vec<u32>,
    /// The mean of its vertices.
    pub centroid: DVec4,
    /// The unit normal of its 3-flat, pointing away from the mesh's centre.
    pub normal: DVec4,
}

/// Every cell's geometry; fails on a cell that is not a flat 3D solid.
pub fn cells(
    vertices: &[DVec4],
    faces: &[Vec<u32>],
    cells: &[Vec<u32>],
    scale: f64,
) -> Result<Vec<CellGeometry>, NetError> {
    let centre = vertices.iter().copied().sum::<DVec4>() / vertices.len().max(1) as f64;
    cells
        .iter()
        .enumerate()
        .map(|(i, cell)| {
            let mut ids: Vec<u32> = cell
                .iter()
                .flat_map(|&f| faces[f as usize].iter().copied())
                .collect();
            ids.sort_unstable();
            ids.dedup();
            let pts: Vec<DVec4> = ids.iter().map(|&v| vertices[v as usize]).collect();
            let (basis, off) = span(&pts, 3);
            if basis.len() < 3 {
                return Err(NetError::FlatCell(i));
            }
            if off > 1e-5 * scale {
                return Err(NetError::BentCell {
                    cell: i,
                    off: off / scale,
                });
            }
            let centroid = pts.iter().copied().sum::<DVec4>() / pts.len() as f64;
            let mut normal = normal_to(&basis);
            if normal.dot(centroid - centre) < 0.0 {
                normal = -normal;
            }
            Ok(CellGeometry {
                ids,
                centroid,
                normal,
            })
        })
        .collect()
}

/// The unit vector orthogonal to three orthonormal directions.
fn normal_to(basis: &[DVec4]) -> DVec4 {
    [DVec4::X, DVec4::Y, DVec4::Z, DVec4::W]
        .into_iter()
        .map(|mut a| {
            for e in basis {
                a -= a.dot(*e) * *e;
            }
            a
        })
        .max_by(|a, b| a.length_squared().total_cmp(&b.length_squared()))
        .unwrap_or(DVec4::W)
        .normalize()
}

/// The hinge a child cell turns about to lie in its parent's 3-flat, beyond their shared
/// face: the face's centroid, the plane of the turn, and the whole angle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hinge {
    /// The shared face's index in the mesh.
    pub face: usize,
    /// A point of the face (its centroid): the turn fixes the face's plane through it.
    pub pivot: DVec4,
    /// The turn's plane: from the child's direction away from the face...
    pub a: DVec4,
    /// ...toward the parent's direction away from the face, reversed.
    pub b: DVec4,
    /// The whole turn, in radians: π minus the dihedral angle at the face.
    pub angle: f64,
}

impl Hinge {
    /// The child's motion at fold `t` ∈ [0, 1] (0: folded, as in the polychoron; 1: flat).
    pub fn at(&self, t: f64) -> Rigid {
        let m = plane_rotation(self.a, self.b, self.angle * t);
        Rigid {
            m,
            o: self.pivot - m * self.pivot,
        }
    }
}

/// The hinge between `child` and `parent` about the face with vertices `face`.
pub fn hinge(
    face_index: usize,
    face: &[DVec4],
    child: &CellGeometry,
    parent: &CellGeometry,
) -> Result<Hinge, NetError> {
    let pivot = face.iter().copied().sum::<DVec4>() / face.len().max(1) as f64;
    let (plane, _) = span(face, 2);
    let away = |c: DVec4| {
        let mut d = c - pivot;
        for e in &plane {
            d -= d.dot(*e) * *e;
        }
        d.try_normalize()
    };
    let (Some(a), Some(up)) = (away(child.centroid), away(parent.centroid)) else {
        return Err(NetError::Degenerate(face_index));
    };
    // The child ends pointing away from the parent: its direction a turns onto −up.
    let target = -up;
    let cos = a.dot(target).clamp(-1.0, 1.0);
    let rest = target - cos * a;
    if rest.length() < 1e-12 {
        if cos > 0.0 {
            // Already flat: the two cells continue each other's 3-flat.
            return Ok(Hinge {
                face: face_index,
                pivot,
                a,
                b: DVec4::ZERO,
                angle: 0.0,
            });
        }
        // The child lies folded onto its parent: no plane says which way to open.
        return Err(NetError::Degenerate(face_index));
    }
    Ok(Hinge {
        face: face_index,
        pivot,
        a,
        b: rest.normalize(),
        angle: cos.acos(),
    })
}
