//! Whether two cells of a flat net overlap: their interiors meet in 3D. Each cell is taken
//! as the convex hull of its vertices, and two hulls are apart when some axis separates
//! their shadows (the separating-axis theorem: the candidates are both cells' face normals
//! and the cross products of their edge directions). Cells that only touch, at a face, an
//! edge or a vertex, do not overlap.

use glam::DVec3;

/// A cell of the flat net, ready for separating-axis tests.
#[derive(Clone, Debug)]
pub struct Solid {
    points: Vec<DVec3>,
    normals: Vec<DVec3>,
    edges: Vec<DVec3>,
    centre: DVec3,
    radius: f64,
}

/// Adds `v`'s direction to `list` unless it is (anti)parallel to one already there.
fn push_direction(list: &mut Vec<DVec3>, v: DVec3) {
    let Some(u) = v.try_normalize() else {
        return;
    };
    if list.iter().all(|w| w.dot(u).abs() < 1.0 - 1e-9) {
        list.push(u);
    }
}

impl Solid {
    /// The cell with corners `points` and faces given as cycles of indices into them.
    #[must_use]
    pub fn new(points: Vec<DVec3>, faces: &[Vec<usize>]) -> Self {
        let mut normals = Vec::new();
        let mut edges = Vec::new();
        for face in faces {
            let corner = |k: usize| points[face[k % face.len()]];
            // The face's normal from its largest corner triangle (faces may be slightly
            // irregular after many turns).
            let mut best = DVec3::ZERO;
            for k in 1..face.len().saturating_sub(1) {
                let n = (corner(k) - corner(0)).cross(corner(k + 1) - corner(0));
                if n.length_squared() > best.length_squared() {
                    best = n;
                }
            }
            push_direction(&mut normals, best);
            for k in 0..face.len() {
                push_direction(&mut edges, corner(k + 1) - corner(k));
            }
        }
        let centre = points.iter().copied().sum::<DVec3>() / points.len().max(1) as f64;
        let radius = points
            .iter()
            .map(|p| p.distance(centre))
            .fold(0.0, f64::max);
        Self {
            points,
            normals,
            edges,
            centre,
            radius,
        }
    }

    fn shadow(&self, axis: DVec3) -> (f64, f64) {
        self.points
            .iter()
            .map(|p| p.dot(axis))
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
                (lo.min(x), hi.max(x))
            })
    }

    /// Whether the two cells' interiors meet by more than `tolerance` (a length).
    #[must_use]
    pub fn overlaps(&self, other: &Self, tolerance: f64) -> bool {
        if self.centre.distance(other.centre) >= self.radius + other.radius - tolerance {
            return false;
        }
        let apart = |axis: DVec3| {
            let (a0, a1) = self.shadow(axis);
            let (b0, b1) = other.shadow(axis);
            a1 <= b0 + tolerance || b1 <= a0 + tolerance
        };
        if self.normals.iter().chain(&other.normals).any(|&n| apart(n)) {
            return false;
        }
        for &e in &self.edges {
            for &f in &other.edges {
                if let Some(axis) = e.cross(f).try_normalize()
                    && apart(axis)
                {
                    return false;
                }
            }
        }
        true
    }
}

/// Every overlapping pair (i < j) among `solids`, at most `limit` of them.
#[must_use]
pub fn overlapping_pairs(solids: &[Solid], tolerance: f64, limit: usize) -> Vec<(usize, usize)> {
    // Sorted by the bounding spheres' lowest x, so only spheres whose x-ranges meet are
    // compared: a net is spread out, and most pairs are far apart.
    let mut order: Vec<usize> = (0..solids.len()).collect();
    let lo = |i: usize| solids[i].centre.x - solids[i].radius;
    order.sort_by(|&a, &b| lo(a).total_cmp(&lo(b)));
    let mut out = Vec::new();
    for (k, &i) in order.iter().enumerate() {
        let hi = solids[i].centre.x + solids[i].radius;
        for &j in &order[k + 1..] {
            if lo(j) >= hi - tolerance {
                break;
            }
            if solids[i].overlaps(&solids[j], tolerance) {
                out.push((i.min(j), i.max(j)));
                if out.len() >= limit {
                    return out;
                }
            }
        }
    }
    out.sort_unstable();
    out
}
