//! Colour by orbit, as Stella does: the faces, edges and vertices of a mesh grouped by the
//! orbit each lies in under the symmetry group, where the maker knows the group (Wythoff's
//! construction: a face's orbit is the pair of mirrors whose dihedral coset made it, an
//! edge's the ringed mirror, and the vertices are one orbit). Where the group is unknown,
//! faces fall back to their type (their number of sides) and edges and vertices keep the
//! style's colour, as do a single edge or vertex orbit (nothing to tell apart). With a
//! single face orbit and a single type of cell (the 120-cell's dodecahedra), the cells are
//! coloured so that no two neighbours share a colour, and each face takes its first cell's
//! colour: one orbit would otherwise paint the solid one colour.

use super::Mesh4;
use super::mesh4::cell_type_color;

/// The orbit of each face, edge and vertex, numbered from 0 in order of appearance.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Orbits {
    /// Per face.
    pub faces: Vec<u32>,
    /// Per edge.
    pub edges: Vec<u32>,
    /// Per vertex.
    pub vertices: Vec<u32>,
}

impl Orbits {
    /// The number of distinct values in `of` (0 when empty).
    #[must_use]
    pub fn count(of: &[u32]) -> usize {
        of.iter().max().map_or(0, |&m| m as usize + 1)
    }
}

/// What colouring by orbit did to a mesh, for the status bar.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OrbitSummary {
    /// Face orbits (or face types, where the symmetry is unknown).
    pub faces: usize,
    /// Edge orbits; 0 where the symmetry is unknown.
    pub edges: usize,
    /// Vertex orbits; 0 where the symmetry is unknown.
    pub vertices: usize,
    /// Whether the symmetry group is known (else faces are grouped by their sides).
    pub known: bool,
    /// Colours given to the cells so that neighbours differ (0: cells keep their face
    /// colours, there being several face orbits or several cell types).
    pub cell_colors: usize,
}

impl OrbitSummary {
    /// One line for the status bar.
    #[must_use]
    pub fn describe(&self) -> String {
        let plural =
            |n: usize, one: &str, many: &str| format!("{n} {}", if n == 1 { one } else { many });
        let mut line = if self.known {
            format!(
                "coloured by orbit: {}, {}, {}",
                plural(self.faces, "face orbit", "face orbits"),
                plural(self.edges, "edge orbit", "edge orbits"),
                plural(self.vertices, "vertex orbit", "vertex orbits"),
            )
        } else {
            format!(
                "coloured by face type ({}; the symmetry is not known, so edges and \
                 vertices keep their colour)",
                plural(self.faces, "kind of polygon", "kinds of polygon"),
            )
        };
        if self.cell_colors > 0 {
            line.push_str(&format!(
                "; cells in {} colours, no two neighbours alike",
                self.cell_colors
            ));
        }
        line
    }
}

impl Mesh4 {
    /// The same mesh with the orbits its maker knows. Each list is empty or has one entry
    /// per element.
    pub fn with_orbits(mut self, orbits: Orbits) -> Result<Self, super::MeshError> {
        let check = |what: &str, got: usize, want: usize| {
            if got == 0 || got == want {
                Ok(())
            } else {
                Err(super::MeshError::BadParameters(format!(
                    "{got} {what} orbits for {want} {what}s"
                )))
            }
        };
        check("face", orbits.faces.len(), self.faces().len())?;
        check("edge", orbits.edges.len(), self.edges().len())?;
        check("vertex", orbits.vertices.len(), self.vertices().len())?;
        self.set_orbits(Some(orbits));
        Ok(self)
    }

    /// The face orbits: the known ones, else faces grouped by their number of sides.
    #[must_use]
    pub fn face_orbits(&self) -> Vec<u32> {
        if let Some(o) = self.orbits().filter(|o| !o.faces.is_empty()) {
            return o.faces.clone();
        }
        let mut sides: Vec<usize> = self.faces().iter().map(Vec::len).collect();
        let mut kinds = sides.clone();
        kinds.sort_unstable();
        kinds.dedup();
        for s in &mut sides {
            *s = kinds.partition_point(|&k| k < *s);
        }
        sides.into_iter().map(|k| k as u32).collect()
    }

    /// The same mesh coloured by orbit (see the module's doc), with what was done.
    #[must_use]
    pub fn orbit_colored(self) -> (Self, OrbitSummary) {
        let faces = self.face_orbits();
        let known = self.orbits().cloned().unwrap_or_default();
        let color = |o: &u32| {
            let [r, g, b] = cell_type_color(*o);
            [r, g, b, 1.0]
        };
        let face_orbits = Orbits::count(&faces);
        let cell_types = self
            .cell_type_names()
            .len()
            .max(usize::from(!self.cells().is_empty()));
        let neighbours_apart = face_orbits <= 1 && cell_types <= 1 && !self.cells().is_empty();
        let cell_colors = if neighbours_apart {
            neighbour_colouring(&self)
        } else {
            Vec::new()
        };
        let summary = OrbitSummary {
            faces: face_orbits,
            edges: Orbits::count(&known.edges),
            vertices: Orbits::count(&known.vertices),
            known: self.orbits().is_some(),
            cell_colors: Orbits::count(&cell_colors),
        };
        let mut mesh = self;
        let paint = |of: &[u32]| of.iter().map(color).collect::<Vec<_>>();
        // One face orbit: a face drawn once (not per cell) takes its first cell's colour,
        // so the cells stay apart in every style (a star polychoron's crossing cells).
        let faces = if cell_colors.is_empty() {
            faces
        } else {
            first_cell_of_faces(&mesh)
                .into_iter()
                .zip(faces)
                .map(|(c, f)| c.map_or(f, |c| cell_colors[c]))
                .collect()
        };
        // One entry per element, or empty (the style's colour): as `with_*_colors` ask.
        mesh.set_element_colors(
            paint(&faces),
            paint(several(&known.edges)),
            paint(several(&known.vertices)),
            // Cells take their faces' colours unless they are coloured apart.
            paint(&cell_colors),
        );
        (mesh, summary)
    }
}

/// `orbits` when they are two or more; one orbit has nothing to tell apart, and keeps
/// the style's colour.
fn several(orbits: &[u32]) -> &[u32] {
    if Orbits::count(orbits) >= 2 {
        orbits
    } else {
        &[]
    }
}

/// For each face, the first cell it bounds, if any.
fn first_cell_of_faces(mesh: &Mesh4) -> Vec<Option<usize>> {
    let mut first = vec![None; mesh.faces().len()];
    for (c, faces) in mesh.cells().iter().enumerate() {
        for &f in faces {
            if let Some(slot @ None) = first.get_mut(f as usize) {
                *slot = Some(c);
            }
        }
    }
    first
}

/// A colour per cell such that two cells sharing a face differ: greedy, in the order of a
/// breadth-first walk from cell 0, each taking the least colour its coloured neighbours
/// lack.
fn neighbour_colouring(mesh: &Mesh4) -> Vec<u32> {
    let cells = mesh.cells();
    // Every cell of each face (two in a polytope; a file's mesh may give more).
    let mut of_face: Vec<Vec<usize>> = vec![Vec::new(); mesh.faces().len()];
    for (c, faces) in cells.iter().enumerate() {
        for &f in faces {
            if let Some(slot) = of_face.get_mut(f as usize) {
                slot.push(c);
            }
        }
    }
    let neighbours: Vec<Vec<usize>> = cells
        .iter()
        .enumerate()
        .map(|(c, faces)| {
            faces
                .iter()
                .filter_map(|&f| of_face.get(f as usize))
                .flatten()
                .copied()
                .filter(|&other| other != c)
                .collect()
        })
        .collect();
    let mut colour = vec![u32::MAX; cells.len()];
    let mut queue = std::collections::VecDeque::new();
    for start in 0..cells.len() {
        if colour[start] != u32::MAX {
            continue;
        }
        colour[start] = 0;
        queue.push_back(start);
        while let Some(c) = queue.pop_front() {
            for &n in &neighbours[c] {
                if colour[n] == u32::MAX {
                    let taken: Vec<u32> = neighbours[n].iter().map(|&m| colour[m]).collect();
                    colour[n] = (0..).find(|k| !taken.contains(k)).unwrap_or(0);
                    queue.push_back(n);
                }
            }
        }
    }
    colour
}
