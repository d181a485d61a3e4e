//! Nets: a polychoron's cells unfolded into one 3-flat, and every fold in between.
//!
//! A spanning tree of the cells (joined only where they share a face) is rooted at one
//! cell. Each child turns about its shared face (a 2-plane in 4D) into its parent's
//! 3-flat, beyond the face, and carries its own children along. At fold t every hinge is
//! at t times its whole angle: t = 0 is the polychoron, t = 1 the flat net, and the cells
//! stay congruent and joined all the way. The flat net is checked for cells that overlap,
//! and other trees are tried when the first one does.

mod files;
mod geometry;
mod overlap;
mod shape;
mod tree;

pub use files::{net_obj, net_off, net_stl};
pub use geometry::Rigid;
pub use shape::FlatCell;

use glam::DVec4;

use super::Mesh4;
use geometry::{CellGeometry, Hinge};
use tree::Tree;

/// Trees tried at most when none asked for.
pub const DEFAULT_TRIES: usize = 40;

/// Trees a search may try at most.
pub const MAX_TRIES: usize = 10_000;

/// Why a net cannot be made.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum NetError {
    /// The mesh has no cells to unfold.
    #[error(
        "{0} has no cells, so it has no net: nets unfold polychora (built-in forms, diagrams, \
         products, or 4OFF files that list cells)"
    )]
    NoCells(String),
    /// A root cell that does not exist.
    #[error("root cell {root} does not exist: {name} has cells 0 to {}", .count - 1)]
    RootOutOfRange {
        /// The cell asked for.
        root: usize,
        /// How many cells there are.
        count: usize,
        /// The mesh's name.
        name: String,
    },
    /// A fold outside [0, 1].
    #[error("the fold takes 0 (the polychoron) to 1 (the flat net), got {0}")]
    FoldOutOfRange(f64),
    /// A try count outside 1..=MAX_TRIES.
    #[error("the net search tries 1 to {MAX_TRIES} trees, got {0}")]
    TriesOutOfRange(usize),
    /// Cells not all joined through faces.
    #[error(
        "the cells form {0} separate pieces (cells join only where they share a face), so \
         one net cannot hold them"
    )]
    Pieces(usize),
    /// A cell whose vertices span less than 3D.
    #[error("cell {0} is flat (its vertices span less than 3D), so it cannot be unfolded")]
    FlatCell(usize),
    /// A cell whose vertices do not lie in one 3-flat.
    #[error(
        "cell {cell} is not flat: a vertex lies {off:.2e} circumradii off its 3-flat, so it \
         cannot be unfolded"
    )]
    BentCell {
        /// Which cell.
        cell: usize,
        /// The largest distance, in circumradii.
        off: f64,
    },
    /// A face whose two cells lie folded onto each other.
    #[error("the two cells at face {0} lie on each other, so no turn opens them")]
    Degenerate(usize),
    /// The net as a mesh could not be built.
    #[error("the net cannot be made a mesh: {0}")]
    Mesh(super::MeshError),
}

/// What to unfold from, and how hard to look for a net without overlaps.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct NetOptions {
    /// The root cell (cell 0 when `None`).
    pub root: Option<usize>,
    /// 0: the breadth-first tree first, then the steepest, then random trees 1, 2, ….
    /// S > 0: random trees S, S + 1, ….
    pub seed: u64,
    /// Trees tried at most before settling for the one with fewest overlaps.
    pub tries: usize,
}

impl Default for NetOptions {
    fn default() -> Self {
        Self {
            root: None,
            seed: 0,
            tries: DEFAULT_TRIES,
        }
    }
}

/// Which tree a net uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TreeKind {
    /// Breadth-first from the root.
    BreadthFirst,
    /// Each cell hangs from its steepest neighbour toward the root.
    Steepest,
    /// Prim's algorithm with random weights from this seed.
    Random(u64),
}

impl std::fmt::Display for TreeKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::BreadthFirst => f.write_str("breadth-first tree"),
            Self::Steepest => f.write_str("steepest tree"),
            Self::Random(s) => write!(f, "random tree {s}"),
        }
    }
}

/// What the search found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Search {
    /// Trees tried.
    pub tries: usize,
    /// The tree kept.
    pub tree: TreeKind,
    /// Overlapping cell pairs in its flat net (0: a true net); `None` when not checked
    /// (star cells, whose hulls say nothing).
    pub overlaps: Option<usize>,
}

impl Search {
    /// The search's result in words, for the status bar and the CLI.
    #[must_use]
    pub fn describe(&self) -> String {
        match self.overlaps {
            Some(0) => format!(
                "no cells overlap ({}, found in {} {})",
                self.tree,
                self.tries,
                if self.tries == 1 { "try" } else { "tries" }
            ),
            Some(n) => format!(
                "no overlap-free net found in {} {}; the {} has the fewest overlaps ({}{n} {} \
                 of cells)",
                self.tries,
                if self.tries == 1 { "try" } else { "tries" },
                self.tree,
                // The count stops at the limit: more says nothing new.
                if n >= OVERLAP_LIMIT { "at least " } else { "" },
                if n == 1 { "pair" } else { "pairs" }
            ),
            None => format!("{}; overlaps are not checked for star cells", self.tree),
        }
    }
}

/// A polychoron's unfolding: the tree, the hinges, and the search that chose them.
#[derive(Clone, Debug)]
pub struct Net {
    name: String,
    vertices: Vec<DVec4>,
    faces: Vec<Vec<u32>>,
    cells: Vec<Vec<u32>>,
    cell_types: Vec<u32>,
    type_names: Vec<String>,
    star: bool,
    scale: f64,
    geometry: Vec<CellGeometry>,
    tree: Tree,
    hinges: Vec<Option<Hinge>>,
    root: usize,
    search: Search,
}

/// Overlapping pairs counted at most per tree: more says nothing new.
const OVERLAP_LIMIT: usize = 10_000;

impl Net {
    /// Unfolds `mesh` from `options.root`, trying trees until one has no overlapping cells
    /// or `options.tries` have been tried.
    pub fn new(mesh: &Mesh4, options: &NetOptions) -> Result<Self, NetError> {
        let count = mesh.cells().len();
        if count == 0 {
            return Err(NetError::NoCells(mesh.name().to_owned()));
        }
        if !(1..=MAX_TRIES).contains(&options.tries) {
            return Err(NetError::TriesOutOfRange(options.tries));
        }
        let root = options.root.unwrap_or(0);
        if root >= count {
            return Err(NetError::RootOutOfRange {
                root,
                count,
                name: mesh.name().to_owned(),
            });
        }
        let vertices: Vec<DVec4> = mesh.vertices().iter().map(|v| v.as_dvec4()).collect();
        let scale = vertices
            .iter()
            .map(|v| v.length())
            .fold(0.0, f64::max)
            .max(1e-30);
        let geometry = geometry::cells(&vertices, mesh.faces(), mesh.cells(), scale)?;
        let adj = tree::adjacency(mesh.faces(), mesh.cells());
        let pieces = tree::pieces(&adj);
        if pieces > 1 {
            return Err(NetError::Pieces(pieces));
        }
        let mut net = Self {
            name: mesh.name().to_owned(),
            vertices,
            faces: mesh.faces().to_vec(),
            cells: mesh.cells().to_vec(),
            cell_types: (0..count).map(|c| mesh.cell_type(c)).collect(),
            type_names: mesh.cell_type_names().to_vec(),
            star: mesh.self_intersecting(),
            scale,
            geometry,
            tree: Tree {
                parent: Vec::new(),
                order: Vec::new(),
            },
            hinges: Vec::new(),
            root,
            search: Search {
                tries: 0,
                tree: TreeKind::BreadthFirst,
                overlaps: None,
            },
        };
        net.search_trees(&adj, options)?;
        Ok(net)
    }

    fn candidates(&self, options: &NetOptions) -> impl Iterator<Item = TreeKind> {
        let first: Vec<TreeKind> = if options.seed == 0 {
            vec![TreeKind::BreadthFirst, TreeKind::Steepest]
        } else {
            Vec::new()
        };
        let start = options.seed.max(1);
        first
            .into_iter()
            .chain((0..).map(move |k| TreeKind::Random(start.wrapping_add(k))))
    }

    fn search_trees(
        &mut self,
        adj: &tree::Adjacency,
        options: &NetOptions,
    ) -> Result<(), NetError> {
        let centroids: Vec<DVec4> = self.geometry.iter().map(|g| g.centroid).collect();
        let up = self.geometry[self.root].normal;
        let mut best: Option<(usize, Tree, Vec<Option<Hinge>>, TreeKind)> = None;
        let mut tries = 0;
        for kind in self.candidates(options) {
            if tries == options.tries {
                break;
            }
            let tree = match kind {
                TreeKind::BreadthFirst => tree::breadth_first(adj, self.root),
                TreeKind::Steepest => tree::steepest(adj, self.root, &centroids, up),
                TreeKind::Random(s) => tree::random(adj, self.root, s),
            };
            let Some(tree) = tree else { continue };
            tries += 1;
            let hinges = self.hinges_of(&tree)?;
            if self.star {
                best = Some((0, tree, hinges, kind));
                break;
            }
            let overlaps = self.count_overlaps(&tree, &hinges);
            if best.as_ref().is_none_or(|b| overlaps < b.0) {
                best = Some((overlaps, tree, hinges, kind));
            }
            if overlaps == 0 {
                break;
            }
        }
        // The breadth-first tree always exists for joined cells, so one was kept.
        let Some((overlaps, tree, hinges, kind)) = best else {
            return Err(NetError::Pieces(tree::pieces(adj)));
        };
        self.tree = tree;
        self.hinges = hinges;
        self.search = Search {
            tries,
            tree: kind,
            overlaps: (!self.star).then_some(overlaps),
        };
        Ok(())
    }

    fn hinges_of(&self, tree: &Tree) -> Result<Vec<Option<Hinge>>, NetError> {
        tree.parent
            .iter()
            .enumerate()
            .map(|(child, p)| {
                p.map(|(parent, face)| {
                    let pts: Vec<DVec4> = self.faces[face]
                        .iter()
                        .map(|&v| self.vertices[v as usize])
                        .collect();
                    geometry::hinge(face, &pts, &self.geometry[child], &self.geometry[parent])
                })
                .transpose()
            })
            .collect()
    }

    /// The cells of the kept tree's flat net that overlap another, sorted (at most those
    /// of [`OVERLAP_LIMIT`] pairs); none for star cells, whose overlaps are not checked.
    #[must_use]
    pub fn overlapping_cells(&self) -> Vec<usize> {
        if self.star {
            return Vec::new();
        }
        let motions = motions(&self.tree, &self.hinges, 1.0);
        let solids = shape::solids(self, &motions);
        let mut cells: Vec<usize> =
            overlap::overlapping_pairs(&solids, 1e-7 * self.scale, OVERLAP_LIMIT)
                .into_iter()
                .flat_map(|(a, b)| [a, b])
                .collect();
        cells.sort_unstable();
        cells.dedup();
        cells
    }

    fn count_overlaps(&self, tree: &Tree, hinges: &[Option<Hinge>]) -> usize {
        let motions = motions(tree, hinges, 1.0);
        let solids = shape::solids(self, &motions);
        overlap::overlapping_pairs(&solids, 1e-7 * self.scale, OVERLAP_LIMIT).len()
    }

    /// The root cell.
    #[must_use]
    pub fn root(&self) -> usize {
        self.root
    }

    /// The tree's joins, (parent, child), parents before children.
    #[must_use]
    pub fn tree(&self) -> Vec<[usize; 2]> {
        self.tree
            .order
            .iter()
            .filter_map(|&c| self.tree.parent[c].map(|(p, _)| [p, c]))
            .collect()
    }

    /// The face each child shares with its parent (`None` at the root).
    #[must_use]
    pub fn hinge_faces(&self) -> Vec<Option<usize>> {
        self.hinges.iter().map(|h| h.map(|h| h.face)).collect()
    }

    /// What the search found.
    #[must_use]
    pub fn search(&self) -> Search {
        self.search
    }

    /// Each cell's distinct vertex ids, sorted (the rows of [`Self::cell_vertices`]).
    #[must_use]
    pub fn cell_ids(&self) -> Vec<&[u32]> {
        self.geometry.iter().map(|g| g.ids.as_slice()).collect()
    }

    /// Each cell's motion at fold `t`.
    pub fn motions(&self, t: f64) -> Result<Vec<Rigid>, NetError> {
        check_fold(t)?;
        Ok(motions(&self.tree, &self.hinges, t))
    }

    /// Each cell's vertices at fold `t`, one row per id of [`Self::cell_ids`], in the
    /// mesh's own units and frame (the root never moves).
    pub fn cell_vertices(&self, t: f64) -> Result<Vec<Vec<DVec4>>, NetError> {
        let motions = self.motions(t)?;
        Ok(self
            .geometry
            .iter()
            .zip(&motions)
            .map(|(g, m)| {
                g.ids
                    .iter()
                    .map(|&v| m.apply(self.vertices[v as usize]))
                    .collect()
            })
            .collect())
    }

    /// The root cell's 3-flat: a point of it (the root's centroid) and its unit normal.
    #[must_use]
    pub fn root_flat(&self) -> (DVec4, DVec4) {
        let g = &self.geometry[self.root];
        (g.centroid, g.normal)
    }
}

/// Fails unless `t` is a fold in [0, 1].
pub fn check_fold(t: f64) -> Result<(), NetError> {
    if (0.0..=1.0).contains(&t) {
        Ok(())
    } else {
        Err(NetError::FoldOutOfRange(t))
    }
}

/// Each cell's motion at fold `t`: its own hinge's turn, then its parent's motion.
fn motions(tree: &Tree, hinges: &[Option<Hinge>], t: f64) -> Vec<Rigid> {
    let mut out = vec![Rigid::IDENTITY; tree.parent.len()];
    for &c in &tree.order {
        if let (Some((p, _)), Some(h)) = (tree.parent[c], hinges[c]) {
            out[c] = out[p].after(&h.at(t));
        }
    }
    out
}
