//! Coxeter–Dynkin diagrams in the notation of Stella4D, Miratope and the polytope wikis:
//! `x4o3o3o` is the tesseract. Nodes are `x` (ringed) or `o` (not); the numbers between
//! them are branch labels (3, 4, 5; 2 means the nodes are not joined), or the rational
//! marks of the star polytopes (`5/2`, `5/3`, `3/2`, `4/3`, `5/4`: mirrors at π·q/p, so
//! `x5/2o5o3o` is the small stellated 120-cell). A virtual node
//! `*a` … `*d` makes the next branch start from that earlier node instead of the last, so
//! branched diagrams are written too: `x3o3o *b3o` is D4, its fourth node joined to the
//! second. A branch label followed by `*a` … closes a loop back to that node.

use super::MeshError;

/// A rank-4 Coxeter–Dynkin diagram with its ringed nodes.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Diagram {
    /// Which nodes are ringed.
    pub ringed: [bool; 4],
    /// The Coxeter matrix: branch marks p/q between every two nodes (2/1: not joined).
    matrix: [[Mark; 4]; 4],
    /// The text as parsed (spaces removed), which names the diagram.
    text: String,
}

/// A branch mark p/q: the two mirrors meet at the angle π·q/p. A whole label m is m/1;
/// a star mark has q > 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Mark {
    /// The numerator: the two mirrors generate a dihedral group of order 2p.
    pub p: u32,
    /// The denominator, prime to p and less than it.
    pub q: u32,
}

impl Mark {
    const UNJOINED: Self = Self { p: 2, q: 1 };

    /// The mark as written: `3`, `5/2`.
    #[must_use]
    pub fn to_text(self) -> String {
        if self.q == 1 {
            self.p.to_string()
        } else {
            format!("{}/{}", self.p, self.q)
        }
    }

    /// The angle between the two mirrors, π·q/p.
    #[must_use]
    pub fn angle(self) -> f64 {
        std::f64::consts::PI * f64::from(self.q) / f64::from(self.p)
    }
}

/// Reads a mark's denominator after its `/`: p/q with 1 ≤ q < p and q prime to p.
fn denominator(p: u32, c: Option<char>) -> Result<u32, String> {
    let q = c.and_then(|c| c.to_digit(10)).ok_or_else(|| {
        format!("a / in a branch mark must be followed by a digit, as in 5/2 (after {p}/)")
    })?;
    let coprime = (2..=q).all(|d| !(p.is_multiple_of(d) && q.is_multiple_of(d)));
    if q == 0 || q >= p || !coprime {
        return Err(format!(
            "branch mark {p}/{q}: use a fraction p/q with q less than p and prime to it: \
             3/2, 4/3, 5/2, 5/3 or 5/4"
        ));
    }
    Ok(q)
}

/// Reads the node a virtual-node letter names: `a` is the first.
fn virtual_node(c: Option<char>, nodes: usize) -> Result<usize, String> {
    match c.map(|c| c.to_ascii_lowercase()) {
        Some(l @ 'a'..='d') if ((l as u8 - b'a') as usize) < nodes => Ok((l as u8 - b'a') as usize),
        Some(l) => Err(format!(
            "*{l} names no earlier node: use *a to *{} for the nodes so far",
            (b'a' + nodes.saturating_sub(1) as u8) as char
        )),
        None => Err("a * must be followed by a node letter, a to d".into()),
    }
}

impl Diagram {
    /// Parses e.g. `x4o3o3o`, `o5o3o3x` or the branched `x3o3o *b3o`. Spaces are ignored.
    pub fn parse(text: &str) -> Result<Self, MeshError> {
        let bad = |why: String| MeshError::BadDiagram {
            text: text.to_owned(),
            why,
        };
        let chars: Vec<char> = text.chars().filter(|c| !c.is_whitespace()).collect();
        let mut ringed: Vec<bool> = Vec::new();
        let mut matrix = [[Mark::UNJOINED; 4]; 4];
        // The node the next branch starts from, and a label waiting for its node.
        let (mut from, mut label): (Option<usize>, Option<Mark>) = (None, None);
        // A jump to a virtual node (`*b`) that no branch has followed yet.
        let mut jump: Option<char> = None;
        let dangling = |l: char| {
            bad(format!(
                "*{l} starts no branch: a virtual node is followed by a branch label and a node, \
                 as in x3o3o *b3o"
            ))
        };
        let mut i = 0;
        while i < chars.len() {
            let c = chars[i];
            match c.to_ascii_lowercase() {
                'x' | 'o' => {
                    let node = ringed.len();
                    if node == 4 {
                        return Err(bad("more than 4 nodes: a 4D polytope has 4".into()));
                    }
                    match (from, label.take()) {
                        (Some(f), Some(m)) => (matrix[f][node], matrix[node][f]) = (m, m),
                        (Some(_), None) => {
                            return Err(bad(format!(
                                "node {} follows another with no branch label between",
                                node + 1
                            )));
                        }
                        _ => {}
                    }
                    ringed.push(c.eq_ignore_ascii_case(&'x'));
                    from = Some(node);
                }
                '*' => {
                    i += 1;
                    let target = virtual_node(chars.get(i).copied(), ringed.len()).map_err(&bad)?;
                    match (from, label.take()) {
                        // A label then *a closes a loop to node a.
                        (Some(f), Some(m)) => (matrix[f][target], matrix[target][f]) = (m, m),
                        _ => {
                            if let Some(l) = jump {
                                return Err(dangling(l));
                            }
                            jump = chars.get(i).map(char::to_ascii_lowercase);
                            from = Some(target);
                        }
                    }
                }
                d => {
                    let m = match d.to_digit(10) {
                        Some(m @ 2..=5) => m,
                        Some(_) => {
                            return Err(bad(format!("branch label {c:?}; use 2, 3, 4 or 5")));
                        }
                        None => {
                            return Err(bad(format!(
                                "{c:?} is not a node (x or o), a branch label (2 to 5) or a \
                                 virtual node (*a to *d)"
                            )));
                        }
                    };
                    let q = if chars.get(i + 1) == Some(&'/') {
                        i += 2;
                        denominator(m, chars.get(i).copied()).map_err(&bad)?
                    } else {
                        1
                    };
                    let mark = Mark { p: m, q };
                    if from.is_none() || label.is_some() {
                        return Err(bad(format!(
                            "branch label {} is not between two nodes",
                            mark.to_text()
                        )));
                    }
                    label = Some(mark);
                    jump = None;
                }
            }
            i += 1;
        }
        if let Some(l) = jump {
            return Err(dangling(l));
        }
        if ringed.len() != 4 || label.is_some() {
            return Err(bad(
                "expected 4 nodes (x or o) joined by branch labels, like x4o3o3o or x3o3o *b3o"
                    .into(),
            ));
        }
        let ringed = [ringed[0], ringed[1], ringed[2], ringed[3]];
        if !ringed.iter().any(|r| *r) {
            return Err(bad(
                "no node is ringed, so the polytope is a single point".into()
            ));
        }
        let d = Self {
            ringed,
            matrix,
            text: chars.iter().map(char::to_ascii_lowercase).collect(),
        };
        if !d.is_finite_group() {
            return Err(bad(if d.is_star() {
                "its mirrors cannot meet at those angles on the 3-sphere (the Gram matrix is \
                 not positive definite), so there is no 4D polytope"
                    .into()
            } else {
                "that diagram's group is infinite (not a spherical 4D polytope)".into()
            }));
        }
        if let Some(part) = d.unringed_part() {
            return Err(bad(format!(
                "node(s) {part} form a part of the diagram with no ringed node, so the figure \
                 is flat in that direction: a lower-dimensional polytope, not a 4D one"
            )));
        }
        Ok(d)
    }

    /// For a D4 diagram (one node joined by 3s to the three others, which are not joined
    /// to one another), the B4 or F4 form it repeats, by how many of the three leaves and
    /// whether the centre are ringed; `None` for any other diagram.
    #[must_use]
    pub fn d4_form(&self) -> Option<&'static str> {
        if self.is_star() {
            return None;
        }
        let centre = (0..4).find(|&c| (0..4).filter(|&o| o != c).all(|o| self.m(c, o) == 3))?;
        let leaves: Vec<usize> = (0..4).filter(|&o| o != centre).collect();
        let apart = leaves
            .iter()
            .all(|&a| leaves.iter().all(|&b| a == b || self.m(a, b) == 2));
        if !apart {
            return None;
        }
        let ringed_leaves = leaves.iter().filter(|&&l| self.ringed[l]).count();
        Some(match (ringed_leaves, self.ringed[centre]) {
            (1, false) => "16-cell (the demitesseract)",
            (0, true) => "24-cell (the rectified demitesseract)",
            (1, true) => "truncated 16-cell (the cantic tesseract)",
            (2, false) => "rectified tesseract (the runcic tesseract)",
            (2, true) => "bitruncated tesseract (the runcicantic tesseract)",
            (3, false) => "rectified 24-cell (the cantellated 16-cell)",
            (3, true) => "truncated 24-cell (the cantitruncated 16-cell)",
            _ => return None,
        })
    }

    /// The numerator of the Coxeter matrix entry m_ij: the two mirrors generate a dihedral
    /// group of order 2·m_ij.
    #[must_use]
    pub fn m(&self, i: usize, j: usize) -> u32 {
        self.mark(i, j).p
    }

    /// The branch mark between nodes i and j (1/1 on the diagonal).
    #[must_use]
    pub fn mark(&self, i: usize, j: usize) -> Mark {
        if i == j {
            Mark { p: 1, q: 1 }
        } else {
            self.matrix[i.min(3)][j.min(3)]
        }
    }

    /// Whether any branch has a star mark (p/q with q > 1): the polytope self-intersects.
    #[must_use]
    pub fn is_star(&self) -> bool {
        self.matrix.iter().flatten().any(|m| m.q > 1)
    }

    /// The finite linear rank-4 groups: A4 (3,3,3), B4 (4,3,3), F4 (3,4,3), H4 (5,3,3),
    /// reducible ones with a 2, and their mirror images.
    fn is_finite_group(&self) -> bool {
        // Positive definiteness of the Gram matrix decides it.
        self.gram_cholesky().is_some()
    }

    /// The connected parts of the diagram restricted to `nodes` (joined where m ≥ 3): each
    /// node's part is named by its first node; nodes not in `nodes` get `usize::MAX`.
    fn parts_of(&self, nodes: &[usize]) -> [usize; 4] {
        let mut part = [usize::MAX; 4];
        for &start in nodes {
            if part[start] != usize::MAX {
                continue;
            }
            let mut stack = vec![start];
            part[start] = start;
            while let Some(a) = stack.pop() {
                for &b in nodes {
                    if part[b] == usize::MAX && self.m(a, b) >= 3 {
                        part[b] = start;
                        stack.push(b);
                    }
                }
            }
        }
        part
    }

    /// The first part of `nodes` that holds no ringed node, as its nodes.
    fn unringed_part_of(&self, nodes: &[usize]) -> Option<Vec<usize>> {
        let part = self.parts_of(nodes);
        nodes
            .iter()
            .copied()
            .filter(|&root| part[root] == root)
            .find(|&root| !nodes.iter().any(|&i| part[i] == root && self.ringed[i]))
            .map(|root| nodes.iter().copied().filter(|&i| part[i] == root).collect())
    }

    /// The nodes (1-based, listed) of a connected part of the diagram with no ringed node,
    /// if there is one. Wythoff's construction gives a 4D polytope only when every part
    /// holds a ringed node; `x3o3o2o` is a tetrahedron, `x2o2o2o` a segment.
    fn unringed_part(&self) -> Option<String> {
        self.unringed_part_of(&[0, 1, 2, 3]).map(|nodes| {
            nodes
                .iter()
                .map(|i| (i + 1).to_string())
                .collect::<Vec<_>>()
                .join(", ")
        })
    }

    /// Whether `other` is the same diagram with its nodes numbered otherwise (so the same
    /// polytope): `x5/2o5o3o` and `o3o5o5/2x`.
    #[must_use]
    pub fn same_polytope(&self, other: &Self) -> bool {
        let mut perm = [0, 1, 2, 3];
        let same = |p: &[usize; 4]| {
            (0..4).all(|i| {
                self.ringed[i] == other.ringed[p[i]]
                    && (0..4).all(|j| self.mark(i, j) == other.mark(p[i], p[j]))
            })
        };
        // Heap's algorithm over the 24 orderings.
        let mut c = [0usize; 4];
        if same(&perm) {
            return true;
        }
        let mut i = 1;
        while i < 4 {
            if c[i] < i {
                perm.swap(if i % 2 == 0 { 0 } else { c[i] }, i);
                if same(&perm) {
                    return true;
                }
                c[i] += 1;
                i = 1;
            } else {
                c[i] = 0;
                i += 1;
            }
        }
        false
    }

    /// The diagram as text, as it was written (spaces removed).
    #[must_use]
    pub fn to_text(&self) -> String {
        self.text.clone()
    }

    /// The simple roots as the rows of the Cholesky factor of the Gram matrix, or `None` when
    /// the Gram matrix is not positive definite (an infinite group).
    #[must_use]
    pub fn gram_cholesky(&self) -> Option<[[f64; 4]; 4]> {
        let g = |i: usize, j: usize| {
            if i == j {
                1.0
            } else {
                -self.mark(i, j).angle().cos()
            }
        };
        let mut l = [[0.0; 4]; 4];
        for i in 0..4 {
            for j in 0..=i {
                let s: f64 = (0..j).map(|k| l[i][k] * l[j][k]).sum();
                if i == j {
                    let pivot = g(i, i) - s;
                    if pivot <= 1e-9 {
                        return None;
                    }
                    l[i][j] = pivot.sqrt();
                } else {
                    l[i][j] = (g(i, j) - s) / l[j][j];
                }
            }
        }
        Some(l)
    }

    /// Whether removing node `k` leaves a 3D polyhedron: every connected part of the rest of
    /// the diagram must hold a ringed node.
    #[must_use]
    pub fn cell_exists(&self, k: usize) -> bool {
        let nodes: Vec<usize> = (0..4).filter(|&i| i != k).collect();
        self.unringed_part_of(&nodes).is_none()
    }

    /// The diagram with node `k` removed, e.g. x4o3o3o without node 3 is the cube x4o3o,
    /// written as a line: its three nodes in the order that joins them (a 2 where two are
    /// not joined).
    #[must_use]
    pub fn sub_diagram(&self, k: usize) -> String {
        let nodes: Vec<usize> = (0..4).filter(|&i| i != k).collect();
        let (a, b, c) = (nodes[0], nodes[1], nodes[2]);
        // A rank-3 diagram is a path (or has a 2 somewhere): put the node joined to both
        // others, if one is, in the middle.
        let order = [[a, b, c], [b, a, c], [a, c, b]]
            .into_iter()
            .find(|o| self.m(o[0], o[2]) == 2)
            .unwrap_or([a, b, c]);
        let mut out = String::new();
        for (n, &i) in order.iter().enumerate() {
            if n > 0 {
                out.push_str(&self.mark(order[n - 1], i).to_text());
            }
            out.push(if self.ringed[i] { 'x' } else { 'o' });
        }
        out
    }
}
