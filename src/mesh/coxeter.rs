//! Coxeter–Dynkin diagrams in the linear notation of Stella4D, Miratope and the polytope
//! wikis: `x4o3o3o` is the tesseract. Nodes are `x` (ringed) or `o` (not); the numbers
//! between them are branch labels (3, 4, 5; 2 means the nodes are not joined).

use super::MeshError;

/// A linear Coxeter–Dynkin diagram of a rank-4 group with its ringed nodes.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Diagram {
    /// Which nodes are ringed.
    pub ringed: [bool; 4],
    /// The branch labels between node i and i + 1.
    pub branches: [u32; 3],
}

impl Diagram {
    /// Parses e.g. `x4o3o3o` or `o5o3o3x`. Spaces are ignored.
    pub fn parse(text: &str) -> Result<Self, MeshError> {
        let bad = |why: String| MeshError::BadDiagram {
            text: text.to_owned(),
            why,
        };
        let chars: Vec<char> = text.chars().filter(|c| !c.is_whitespace()).collect();
        if chars.len() != 7 {
            return Err(bad(
                "expected 4 nodes (x or o) and 3 branch labels, like x4o3o3o".into(),
            ));
        }
        let mut ringed = [false; 4];
        let mut branches = [0; 3];
        for (i, c) in chars.iter().enumerate() {
            if i % 2 == 0 {
                ringed[i / 2] = match c.to_ascii_lowercase() {
                    'x' => true,
                    'o' => false,
                    other => {
                        return Err(bad(format!(
                            "node {} is {other:?}; use x (ringed) or o",
                            i / 2 + 1
                        )));
                    }
                };
            } else {
                branches[i / 2] = match c.to_digit(10) {
                    Some(m @ 2..=5) => m,
                    _ => {
                        return Err(bad(format!(
                            "branch {} is {c:?}; use 2, 3, 4 or 5",
                            i / 2 + 1
                        )));
                    }
                };
            }
        }
        if !ringed.iter().any(|r| *r) {
            return Err(bad(
                "no node is ringed, so the polytope is a single point".into()
            ));
        }
        let d = Self { ringed, branches };
        if !d.is_finite_group() {
            return Err(bad(
                "that diagram's group is infinite (not a spherical 4D polytope)".into(),
            ));
        }
        if let Some(part) = d.unringed_part() {
            return Err(bad(format!(
                "node(s) {part} form a part of the diagram with no ringed node, so the figure \
                 is flat in that direction: a lower-dimensional polytope, not a 4D one"
            )));
        }
        Ok(d)
    }

    /// The Coxeter matrix entry m_ij.
    #[must_use]
    pub fn m(&self, i: usize, j: usize) -> u32 {
        match (i.min(j), i.max(j)) {
            (a, b) if a == b => 1,
            (a, b) if b == a + 1 => self.branches[a],
            _ => 2,
        }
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

    /// The diagram as text.
    #[must_use]
    pub fn to_text(&self) -> String {
        let n = |r: bool| if r { 'x' } else { 'o' };
        format!(
            "{}{}{}{}{}{}{}",
            n(self.ringed[0]),
            self.branches[0],
            n(self.ringed[1]),
            self.branches[1],
            n(self.ringed[2]),
            self.branches[2],
            n(self.ringed[3])
        )
    }

    /// The simple roots as the rows of the Cholesky factor of the Gram matrix, or `None` when
    /// the Gram matrix is not positive definite (an infinite group).
    #[must_use]
    pub fn gram_cholesky(&self) -> Option<[[f64; 4]; 4]> {
        let g = |i: usize, j: usize| {
            if i == j {
                1.0
            } else {
                -(std::f64::consts::PI / f64::from(self.m(i, j))).cos()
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

    /// The diagram with node `k` removed, e.g. x4o3o3o without node 3 is the cube x4o3o.
    #[must_use]
    pub fn sub_diagram(&self, k: usize) -> String {
        let nodes: Vec<usize> = (0..4).filter(|&i| i != k).collect();
        let mut out = String::new();
        for (n, &i) in nodes.iter().enumerate() {
            if n > 0 {
                out.push_str(&self.m(nodes[n - 1], i).to_string());
            }
            out.push(if self.ringed[i] { 'x' } else { 'o' });
        }
        out
    }
}
