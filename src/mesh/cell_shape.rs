//! A cell's combinatorial shape (its vertex count and how many faces of each size), and
//! the shape a cell name promises: the names Hyperarc writes (rank-3 diagrams such as
//! `x3x3o` or `x5/2o5o`, the Platonic solids, `n-gonal prism` and `n-gonal antiprism`),
//! so a file's `# cell-type` names can be checked against its geometry.

use std::collections::BTreeMap;

/// A cell's vertex count and its faces counted by their sizes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CellShape {
    /// Distinct vertices of its faces.
    pub vertices: usize,
    /// Face size → how many faces have it.
    pub faces: BTreeMap<usize, usize>,
}

impl CellShape {
    /// The shape of a cell made of `faces` (each a vertex list).
    #[must_use]
    pub fn of<'a>(faces: impl IntoIterator<Item = &'a [u32]>) -> Self {
        let mut vertices = std::collections::BTreeSet::new();
        let mut sizes = BTreeMap::new();
        for f in faces {
            vertices.extend(f.iter().copied());
            *sizes.entry(f.len()).or_insert(0) += 1;
        }
        Self {
            vertices: vertices.len(),
            faces: sizes,
        }
    }
}

impl std::fmt::Display for CellShape {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let faces: Vec<String> = self
            .faces
            .iter()
            .map(|(sides, n)| format!("{n} {sides}-gon{}", if *n == 1 { "" } else { "s" }))
            .collect();
        write!(f, "{} vertices, {}", self.vertices, faces.join(" and "))
    }
}

/// What a name promises: the whole shape, or (for a star diagram, whose counts depend
/// on its density) the face sizes only.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Promise {
    /// Exactly this shape.
    Shape(CellShape),
    /// Faces of exactly these sizes.
    FaceSizes(Vec<usize>),
}

impl Promise {
    /// Whether `shape` keeps the promise.
    #[must_use]
    pub fn kept_by(&self, shape: &CellShape) -> bool {
        match self {
            Self::Shape(s) => s == shape,
            Self::FaceSizes(sizes) => shape.faces.keys().copied().eq(sizes.iter().copied()),
        }
    }
}

impl std::fmt::Display for Promise {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Shape(s) => write!(f, "{s}"),
            Self::FaceSizes(sizes) => {
                let s: Vec<String> = sizes.iter().map(|n| format!("{n}-gons")).collect();
                write!(f, "faces of {} only", s.join(" and "))
            }
        }
    }
}

fn shape(vertices: usize, faces: &[(usize, usize)]) -> Promise {
    let mut map = BTreeMap::new();
    for &(sides, n) in faces {
        *map.entry(sides).or_insert(0) += n;
    }
    Promise::Shape(CellShape {
        vertices,
        faces: map,
    })
}

/// The shape `name` promises; `None` for a name Hyperarc does not know.
#[must_use]
pub fn promised(name: &str) -> Option<Promise> {
    let n = name.trim();
    let platonic = match n {
        "tetrahedron" => Some(shape(4, &[(3, 4)])),
        "cube" | "hexahedron" => Some(shape(8, &[(4, 6)])),
        "octahedron" => Some(shape(6, &[(3, 8)])),
        "dodecahedron" => Some(shape(20, &[(5, 12)])),
        "icosahedron" => Some(shape(12, &[(3, 20)])),
        _ => None,
    };
    platonic
        .or_else(|| prism_like(n))
        .or_else(|| diagram_shape(n))
}

/// `n-gonal prism` / `n-gonal antiprism` (`n` in digits, or triangular … decagonal).
fn prism_like(name: &str) -> Option<Promise> {
    let (sides, kind) = name.split_once(' ')?;
    let words = [
        "triangular",
        "square",
        "pentagonal",
        "hexagonal",
        "heptagonal",
        "octagonal",
        "enneagonal",
        "decagonal",
    ];
    let p = match sides.strip_suffix("-gonal") {
        Some(d) => d.parse::<usize>().ok()?,
        None => words.iter().position(|w| *w == sides)? + 3,
    };
    if !(3..=1_000_000).contains(&p) {
        return None;
    }
    match kind {
        "prism" => Some(shape(2 * p, &[(p, 2), (4, p)])),
        "antiprism" => Some(shape(2 * p, &[(p, 2), (3, 2 * p)])),
        _ => None,
    }
}

/// A branch mark n/d.
#[derive(Clone, Copy)]
struct Mark {
    n: u32,
    d: u32,
}

/// A rank-3 linear diagram `aMbNc`: nodes `x`/`o`, marks `2`..`5` or `n/d`.
fn parse_diagram(name: &str) -> Option<([bool; 3], [Mark; 2])> {
    let mut nodes = Vec::new();
    let mut marks = Vec::new();
    let mut rest = name;
    loop {
        let (node, tail) = rest.split_at_checked(1)?;
        nodes.push(match node {
            "x" => true,
            "o" => false,
            _ => return None,
        });
        if tail.is_empty() {
            break;
        }
        let end = tail.find(['x', 'o']).unwrap_or(tail.len());
        let (mark, tail) = tail.split_at(end);
        let (n, d) = mark.split_once('/').unwrap_or((mark, "1"));
        let (n, d) = (n.parse::<u32>().ok()?, d.parse::<u32>().ok()?);
        if !(2..=1000).contains(&n) || d == 0 || d >= n {
            return None;
        }
        marks.push(Mark { n, d });
        rest = tail;
    }
    if nodes.len() != 3 || marks.len() != 2 || !nodes.iter().any(|&r| r) {
        return None;
    }
    Some(([nodes[0], nodes[1], nodes[2]], [marks[0], marks[1]]))
}

/// The shape of a rank-3 Wythoffian diagram, by Wythoff's rule: each pair of nodes with a
/// ringed one makes faces (an m-gon with one ringed, a 2m-gon with both; digons are no
/// faces), |G| / 2m of them, and there are |G| / |stabiliser| vertices.
fn diagram_shape(name: &str) -> Option<Promise> {
    let (ringed, marks) = parse_diagram(name)?;
    let pairs = [
        (0, 1, marks[0]),
        (1, 2, marks[1]),
        (0, 2, Mark { n: 2, d: 1 }),
    ];
    let sides = |i: usize, j: usize, m: Mark| -> Option<usize> {
        let k = usize::from(ringed[i]) + usize::from(ringed[j]);
        let s = m.n as usize * k;
        (k > 0 && s >= 3).then_some(s)
    };
    if marks.iter().any(|m| m.d > 1) {
        let mut sizes: Vec<usize> = pairs
            .iter()
            .filter_map(|&(i, j, m)| sides(i, j, m))
            .collect();
        sizes.sort_unstable();
        sizes.dedup();
        return Some(Promise::FaceSizes(sizes));
    }
    // |G| = 4 / (1/p + 1/q − 1/2) for [p, q]; only finite (spherical) groups.
    let (p, q) = (f64::from(marks[0].n), f64::from(marks[1].n));
    let inv = 1.0 / p + 1.0 / q - 0.5;
    if inv <= 1e-9 {
        return None;
    }
    let g = (4.0 / inv).round() as usize;
    let mut faces = Vec::new();
    for &(i, j, m) in &pairs {
        if let Some(s) = sides(i, j, m) {
            faces.push((s, g / (2 * m.n as usize)));
        }
    }
    let unringed: Vec<usize> = (0..3).filter(|&i| !ringed[i]).collect();
    let stabiliser = match unringed.as_slice() {
        [] => 1,
        [_] => 2,
        [i, j] => {
            let m = pairs
                .iter()
                .find(|&&(a, b, _)| (a, b) == (*i, *j))
                .map_or(2, |&(.., m)| m.n as usize);
            2 * m
        }
        _ => return None,
    };
    Some(shape(g / stabiliser, &faces))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn known_names_promise_their_textbook_shapes() {
        // Counts from any table of polyhedra.
        let want = [
            ("x3o3o", 4, vec![(3, 4)]),
            ("x4o3o", 8, vec![(4, 6)]),
            ("o4o3x", 6, vec![(3, 8)]),
            ("x3x3o", 12, vec![(3, 4), (6, 4)]),
            ("x5x3o", 60, vec![(3, 20), (10, 12)]),
            ("o5x3o", 30, vec![(3, 20), (5, 12)]),
            ("x4x3x", 48, vec![(4, 12), (6, 8), (8, 6)]),
            ("x3o2x", 6, vec![(3, 2), (4, 3)]),
            ("x2x2x", 8, vec![(4, 6)]),
            ("pentagonal antiprism", 10, vec![(3, 10), (5, 2)]),
            ("7-gonal prism", 14, vec![(4, 7), (7, 2)]),
            ("icosahedron", 12, vec![(3, 20)]),
        ];
        for (name, v, faces) in want {
            assert_eq!(promised(name), Some(shape(v, &faces)), "{name}");
        }
        assert_eq!(promised("x5/2o5o"), Some(Promise::FaceSizes(vec![5])));
        for unknown in ["banana", "x5x3", "x6o3o", "x3o3o3o", "", "7-gonal thing"] {
            assert_eq!(promised(unknown), None, "{unknown}");
        }
    }
}
