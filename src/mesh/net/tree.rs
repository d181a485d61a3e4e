//! Spanning trees of the cell-adjacency graph: cells are joined only where they share a
//! face. Three kinds: breadth-first from the root, steepest (each cell hangs from the
//! neighbour that climbs most steeply toward the root), and random (Prim's algorithm with
//! seeded random weights).

use std::collections::{BTreeMap, BinaryHeap, VecDeque};

use glam::DVec4;

/// Each cell's neighbours: (neighbour, shared face), in face order.
pub type Adjacency = Vec<Vec<(usize, usize)>>;

/// The cells' neighbours across shared faces. Faces are matched by their vertex sets, so
/// a file that lists a face once per cell still joins the two cells.
#[must_use]
pub fn adjacency(faces: &[Vec<u32>], cells: &[Vec<u32>]) -> Adjacency {
    let mut by_face: BTreeMap<Vec<u32>, Vec<(usize, usize)>> = BTreeMap::new();
    for (c, cell) in cells.iter().enumerate() {
        for &f in cell {
            let mut key = faces[f as usize].clone();
            key.sort_unstable();
            key.dedup();
            by_face.entry(key).or_default().push((c, f as usize));
        }
    }
    let mut adj = vec![Vec::new(); cells.len()];
    for sharing in by_face.values() {
        // A face of exactly two cells is a hinge; more (a branching file) joins each pair.
        for (i, &(a, f)) in sharing.iter().enumerate() {
            for &(b, _) in &sharing[i + 1..] {
                if a != b {
                    adj[a].push((b, f));
                    adj[b].push((a, f));
                }
            }
        }
    }
    adj
}

/// A spanning tree: each cell's parent and the face they share (`None` at the root), and
/// the cells in an order where every parent comes before its children.
#[derive(Clone, Debug, PartialEq)]
pub struct Tree {
    /// Per cell: (parent, shared face), or `None` for the root.
    pub parent: Vec<Option<(usize, usize)>>,
    /// Parents before children, the root first.
    pub order: Vec<usize>,
}

impl Tree {
    fn from_parents(root: usize, parent: Vec<Option<(usize, usize)>>) -> Option<Self> {
        let n = parent.len();
        let mut children = vec![Vec::new(); n];
        for (c, p) in parent.iter().enumerate() {
            if let Some((p, _)) = p {
                children[*p].push(c);
            }
        }
        let mut order = Vec::with_capacity(n);
        let mut queue = VecDeque::from([root]);
        while let Some(c) = queue.pop_front() {
            order.push(c);
            queue.extend(children[c].iter().copied());
        }
        // A cycle or a cell cut off leaves cells unreached: not a spanning tree.
        (order.len() == n && parent[root].is_none()).then_some(Self { parent, order })
    }
}

/// The breadth-first tree from `root`; `None` if some cell cannot be reached.
#[must_use]
pub fn breadth_first(adj: &Adjacency, root: usize) -> Option<Tree> {
    let mut parent = vec![None; adj.len()];
    let mut seen = vec![false; adj.len()];
    seen[root] = true;
    let mut queue = VecDeque::from([root]);
    while let Some(c) = queue.pop_front() {
        for &(n, f) in &adj[c] {
            if !seen[n] {
                seen[n] = true;
                parent[n] = Some((c, f));
                queue.push_back(n);
            }
        }
    }
    Tree::from_parents(root, parent)
}

/// The steepest tree: each cell hangs from the neighbour whose centroid climbs most
/// steeply along the root's normal (the ridge analogue of steepest-edge unfolding).
/// `None` when some cell has no higher neighbour.
#[must_use]
pub fn steepest(adj: &Adjacency, root: usize, centroids: &[DVec4], up: DVec4) -> Option<Tree> {
    let height = |c: usize| centroids[c].dot(up);
    let parent = (0..adj.len())
        .map(|c| {
            if c == root {
                return Ok(None);
            }
            adj[c]
                .iter()
                .filter(|&&(n, _)| height(n) > height(c) + 1e-12)
                .map(|&(n, f)| {
                    let d = centroids[n] - centroids[c];
                    (n, f, d.dot(up) / d.length())
                })
                .max_by(|a, b| a.2.total_cmp(&b.2))
                .map(|(n, f, _)| Some((n, f)))
                .ok_or(())
        })
        .collect::<Result<Vec<_>, ()>>()
        .ok()?;
    Tree::from_parents(root, parent)
}

/// A random spanning tree from `root`: Prim's algorithm over weights drawn from `seed`.
#[must_use]
pub fn random(adj: &Adjacency, root: usize, seed: u64) -> Option<Tree> {
    let mut rng = SplitMix(seed);
    let mut parent = vec![None; adj.len()];
    let mut inside = vec![false; adj.len()];
    // Max-heap on the weight: (weight, from, to, face).
    let mut heap = BinaryHeap::new();
    let grow = |c: usize, heap: &mut BinaryHeap<(u64, usize, usize, usize)>, rng: &mut SplitMix| {
        for &(n, f) in &adj[c] {
            heap.push((rng.next(), c, n, f));
        }
    };
    inside[root] = true;
    grow(root, &mut heap, &mut rng);
    while let Some((_, from, to, face)) = heap.pop() {
        if inside[to] {
            continue;
        }
        inside[to] = true;
        parent[to] = Some((from, face));
        grow(to, &mut heap, &mut rng);
    }
    Tree::from_parents(root, parent)
}

/// SplitMix64 (Steele, Lea and Flood 2014): a tiny, well-known generator, enough for
/// drawing trees reproducibly from a seed.
struct SplitMix(u64);

impl SplitMix {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
}

/// How many separate pieces the cells form (1: every cell can be reached from every other).
#[must_use]
pub fn pieces(adj: &Adjacency) -> usize {
    let mut seen = vec![false; adj.len()];
    let mut count = 0;
    for start in 0..adj.len() {
        if seen[start] {
            continue;
        }
        count += 1;
        seen[start] = true;
        let mut stack = vec![start];
        while let Some(c) = stack.pop() {
            for &(n, _) in &adj[c] {
                if !seen[n] {
                    seen[n] = true;
                    stack.push(n);
                }
            }
        }
    }
    count
}
