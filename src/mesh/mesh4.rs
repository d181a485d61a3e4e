//! [`Mesh4`]: the general 4D mesh type every generator and file reader produces.

use glam::Vec4;

/// Why a mesh could not be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MeshError {
    /// An edge or face names a vertex that does not exist.
    #[error(
        "{what} {index} refers to vertex {vertex}, but there {}",
        if *count == 1 { "is only 1 vertex".to_owned() } else { format!("are only {count} vertices") }
    )]
    VertexOutOfRange {
        /// "edge" or "face".
        what: &'static str,
        /// Which edge or face.
        index: usize,
        /// The bad vertex index.
        vertex: u32,
        /// How many vertices there are.
        count: usize,
    },
    /// A cell names a face that does not exist.
    #[error("cell {index} refers to face {face}, but there are only {count} faces")]
    FaceOutOfRange {
        /// Which cell.
        index: usize,
        /// The bad face index.
        face: u32,
        /// How many faces there are.
        count: usize,
    },
    /// A face with fewer than three vertices.
    #[error("face {index} has {len} vertices; a face needs at least 3")]
    DegenerateFace {
        /// Which face.
        index: usize,
        /// Its vertex count.
        len: usize,
    },
    /// A face that lists one vertex twice.
    #[error("face {index} lists vertex {vertex} twice; a face's corners must differ")]
    RepeatedCorner {
        /// Which face.
        index: usize,
        /// The repeated vertex.
        vertex: u32,
    },
    /// Every vertex at the origin: there is no size to scale to.
    #[error("every vertex is at the origin (circumradius 0): there is nothing to draw")]
    ZeroSize,
    /// Every vertex at one point: the mesh has no extent.
    #[error(
        "all {0} vertices are the same point (circumradius 0 about it): the mesh has no extent"
    )]
    OnePoint(usize),
    /// A coordinate whose square overflows 32-bit floats, so no length can be measured.
    #[error(
        "vertex {index} has the coordinate {value:e}, whose square overflows 32-bit floats \
         (lengths are measured from squares): coordinates must be within ±1.8e19; scale the \
         mesh down"
    )]
    Overflow {
        /// Which vertex.
        index: usize,
        /// The coordinate.
        value: f32,
    },
    /// Coordinates so small that their squares underflow to 0.
    #[error(
        "the largest coordinate is {0:e}, whose square underflows 32-bit floats to 0 (lengths \
         are measured from squares): some coordinate must reach 1e-19; scale the mesh up"
    )]
    Underflow(f32),
    /// An edge from a vertex to itself.
    #[error("edge {index} joins vertex {vertex} to itself")]
    LoopEdge {
        /// Which edge.
        index: usize,
        /// The vertex.
        vertex: u32,
    },
    /// NaN or infinite coordinates.
    #[error("vertex {index} has a NaN or infinite coordinate")]
    NonFinite {
        /// Which vertex.
        index: usize,
    },
    /// More elements than 32-bit indices can address.
    #[error("too many vertices ({0}) for 32-bit indices")]
    TooLarge(usize),
    /// A built-in name that does not exist.
    #[error(
        "unknown mesh {shown:?}; built-in meshes: {names}, or a Coxeter-Dynkin diagram like x4o3o3o",
        shown = super::shown_name(.0),
        names = super::builtin_names().collect::<Vec<_>>().join(", ")
    )]
    UnknownName(String),
    /// Parameters a generator cannot use.
    #[error("{0}")]
    BadParameters(String),
    /// A diagram that cannot be read or has no polytope.
    #[error("bad diagram {shown:?}: {why}", shown = super::shown_name(text))]
    BadDiagram {
        /// The text given.
        text: String,
        /// What is wrong.
        why: String,
    },
}

fn checked_colors(colors: Vec<[f32; 4]>, n: usize, what: &str) -> Result<Vec<[f32; 4]>, MeshError> {
    if colors.len() != n {
        return Err(MeshError::BadParameters(format!(
            "{} {what} colours for {n} elements",
            colors.len()
        )));
    }
    if colors
        .iter()
        .flatten()
        .any(|c| !c.is_finite() || !(0.0..=1.0).contains(c))
    {
        return Err(MeshError::BadParameters(format!(
            "a {what} colour is not within 0..1"
        )));
    }
    Ok(colors)
}

/// The vector orthogonal to a, b and c (the 4D analogue of the cross product).
fn cross4(a: Vec4, b: Vec4, c: Vec4) -> Vec4 {
    let det3 = |r0: [f32; 3], r1: [f32; 3], r2: [f32; 3]| {
        r0[0] * (r1[1] * r2[2] - r1[2] * r2[1]) - r0[1] * (r1[0] * r2[2] - r1[2] * r2[0])
            + r0[2] * (r1[0] * r2[1] - r1[1] * r2[0])
    };
    let pick = |v: Vec4, skip: usize| {
        let a = v.to_array();
        let mut out = [0.0; 3];
        let mut k = 0;
        for (i, x) in a.iter().enumerate() {
            if i != skip {
                out[k] = *x;
                k += 1;
            }
        }
        out
    };
    Vec4::new(
        det3(pick(a, 0), pick(b, 0), pick(c, 0)),
        -det3(pick(a, 1), pick(b, 1), pick(c, 1)),
        det3(pick(a, 2), pick(b, 2), pick(c, 2)),
        -det3(pick(a, 3), pick(b, 3), pick(c, 3)),
    )
}

/// [`Mesh4::cell_mark`]'s bit of a hidden cell.
pub const CELL_HIDDEN: u8 = 1;

/// [`Mesh4::cell_mark`]'s bit of a highlighted cell.
pub const CELL_HIGHLIGHTED: u8 = 2;

/// A named piece of a mesh, as a `LIST` file's objects are: its own ranges of vertices,
/// edges and faces, and optionally its own colour.
#[derive(Clone, Debug, PartialEq)]
pub struct Part {
    /// The object's name (its file name, or "part k").
    pub name: String,
    /// Its colour, RGBA 0..1, when the file gives one.
    pub color: Option<[f32; 4]>,
    /// Its vertices.
    pub vertices: std::ops::Range<usize>,
    /// Its edges.
    pub edges: std::ops::Range<usize>,
    /// Its faces.
    pub faces: std::ops::Range<usize>,
}

/// A 4D mesh: vertices, edges (vertex pairs), polygonal faces (vertex cycles) and cells
/// (sets of faces). Every index is valid; build it with [`Mesh4::new`].
#[derive(Clone, Debug, PartialEq)]
pub struct Mesh4 {
    name: String,
    vertices: Vec<Vec4>,
    edges: Vec<[u32; 2]>,
    faces: Vec<Vec<u32>>,
    cells: Vec<Vec<u32>>,
    cell_types: Vec<u32>,
    type_names: Vec<String>,
    face_colors: Vec<[f32; 4]>,
    edge_colors: Vec<[f32; 4]>,
    vertex_colors: Vec<[f32; 4]>,
    cell_colors: Vec<[f32; 4]>,
    parts: Vec<Part>,
    frames: Vec<Vec<Vec4>>,
    /// Each cell's outward unit normal where the maker knows it better than the vertices
    /// say (a flat net's cells all share one 3-flat, so "away from the centre" cannot
    /// orient them); empty: worked out from the vertices.
    cell_normals: Vec<Vec4>,
    /// Per cell: bit 0 hidden, bit 1 highlighted, as the user marked them (empty: none).
    cell_marks: Vec<u8>,
    /// What the marks leave of the plain faces, edges and vertices (`None`: every one),
    /// found once as the marks are set: the renderer's upload and each hover's pick read it.
    shown: Option<std::sync::Arc<super::ShownElements>>,
    /// The orbits of its faces, edges and vertices under its symmetry group, where the
    /// maker knows them (Wythoff's construction).
    orbits: Option<Box<super::orbits::Orbits>>,
    /// Its faces or cells pass through one another (a star polytope): sections cut the
    /// cells as the cones from their centres that the renderer fills, not as convex hulls.
    self_intersecting: bool,
}

impl Mesh4 {
    /// Checks every index and coordinate, then builds the mesh.
    pub fn new(
        name: impl Into<String>,
        vertices: Vec<Vec4>,
        edges: Vec<[u32; 2]>,
        faces: Vec<Vec<u32>>,
        cells: Vec<Vec<u32>>,
    ) -> Result<Self, MeshError> {
        let n = vertices.len();
        if u32::try_from(n).is_err() {
            return Err(MeshError::TooLarge(n));
        }
        if let Some(index) = vertices.iter().position(|v| !v.is_finite()) {
            return Err(MeshError::NonFinite { index });
        }
        // The renderer scales by the circumradius: it must be a positive finite number.
        let radius = vertices.iter().map(|v| v.length()).fold(0.0, f32::max);
        if !radius.is_finite() {
            let (index, value) = vertices
                .iter()
                .enumerate()
                .flat_map(|(i, v)| v.to_array().map(|c| (i, c)))
                .find(|(_, c)| !(c * c).is_finite())
                .unwrap_or((0, f32::MAX));
            return Err(MeshError::Overflow { index, value });
        }
        if n > 0 && radius == 0.0 {
            let largest = vertices
                .iter()
                .map(|v| v.abs().max_element())
                .fold(0.0, f32::max);
            return Err(if largest > 0.0 {
                MeshError::Underflow(largest)
            } else {
                MeshError::ZeroSize
            });
        }
        if n > 1 && vertices.iter().all(|v| *v == vertices[0]) {
            return Err(MeshError::OnePoint(n));
        }
        let check = |what, index, vertex: u32| {
            if vertex as usize >= n {
                Err(MeshError::VertexOutOfRange {
                    what,
                    index,
                    vertex,
                    count: n,
                })
            } else {
                Ok(())
            }
        };
        for (i, &[a, b]) in edges.iter().enumerate() {
            check("edge", i, a)?;
            check("edge", i, b)?;
            if a == b {
                return Err(MeshError::LoopEdge {
                    index: i,
                    vertex: a,
                });
            }
        }
        for (i, face) in faces.iter().enumerate() {
            if face.len() < 3 {
                return Err(MeshError::DegenerateFace {
                    index: i,
                    len: face.len(),
                });
            }
            for (k, &v) in face.iter().enumerate() {
                check("face", i, v)?;
                if face[..k].contains(&v) {
                    return Err(MeshError::RepeatedCorner {
                        index: i,
                        vertex: v,
                    });
                }
            }
        }
        for (i, cell) in cells.iter().enumerate() {
            if let Some(&face) = cell.iter().find(|&&f| f as usize >= faces.len()) {
                return Err(MeshError::FaceOutOfRange {
                    index: i,
                    face,
                    count: faces.len(),
                });
            }
        }
        Ok(Self {
            name: name.into(),
            vertices,
            edges,
            faces,
            cells,
            cell_types: Vec::new(),
            type_names: Vec::new(),
            face_colors: Vec::new(),
            edge_colors: Vec::new(),
            vertex_colors: Vec::new(),
            cell_colors: Vec::new(),
            parts: Vec::new(),
            frames: Vec::new(),
            cell_normals: Vec::new(),
            cell_marks: Vec::new(),
            shown: None,
            orbits: None,
            self_intersecting: false,
        }
        .with_star_faces_marked())
    }

    /// Marks the mesh self-intersecting when a face is a star polygon, found once here so
    /// that asking costs nothing.
    fn with_star_faces_marked(mut self) -> Self {
        self.self_intersecting = (0..self.faces.len()).any(|f| self.face_winding(f) > 1);
        self
    }

    /// The same mesh made of named parts. The parts' ranges must lie inside the mesh.
    pub fn with_parts(mut self, parts: Vec<Part>) -> Result<Self, MeshError> {
        for (i, p) in parts.iter().enumerate() {
            if p.vertices.end > self.vertices.len()
                || p.edges.end > self.edges.len()
                || p.faces.end > self.faces.len()
            {
                return Err(MeshError::BadParameters(format!(
                    "part {i} ({}) reaches past the end of the mesh",
                    p.name
                )));
            }
        }
        self.parts = parts;
        Ok(self)
    }

    /// The parts (empty for a mesh of one piece).
    #[must_use]
    pub fn parts(&self) -> &[Part] {
        &self.parts
    }

    /// The same mesh with only the parts whose `visible` flag is set (all vertices kept,
    /// so frames still apply); parts past the end of `visible` stay.
    #[must_use]
    pub fn with_visible_parts(&self, visible: &[bool]) -> Self {
        let mut keep_edges = vec![true; self.edges.len()];
        let mut keep_faces = vec![true; self.faces.len()];
        for (p, _) in self.parts.iter().zip(visible).filter(|(_, v)| !**v) {
            keep_edges[p.edges.clone()].fill(false);
            keep_faces[p.faces.clone()].fill(false);
        }
        fn kept<T: Clone>(items: &[T], keep: &[bool]) -> Vec<T> {
            items
                .iter()
                .zip(keep)
                .filter(|(_, k)| **k)
                .map(|(x, _)| x.clone())
                .collect()
        }
        let mut out = self.clone();
        out.edges = kept(&self.edges, &keep_edges);
        out.faces = kept(&self.faces, &keep_faces);
        // Colour lists are empty or one per element; `kept` keeps an empty one empty.
        out.edge_colors = kept(&self.edge_colors, &keep_edges);
        out.face_colors = kept(&self.face_colors, &keep_faces);
        // Cells refer to faces by index; a part-filtered mesh has none (LIST files have
        // no cells), and the parts no longer match the new ranges.
        out.cells.clear();
        out.cell_normals.clear();
        out.cell_marks.clear();
        out.shown = None;
        out.cell_types.clear();
        out.cell_colors.clear();
        out.parts.clear();
        out
    }

    /// The same mesh with keyframes of its vertex positions (Meshview's FRAMES): each
    /// frame has one position per vertex. Frame 0 is the mesh's own vertices.
    pub fn with_frames(mut self, frames: Vec<Vec<Vec4>>) -> Result<Self, MeshError> {
        for (i, f) in frames.iter().enumerate() {
            if f.len() != self.vertices.len() {
                return Err(MeshError::BadParameters(format!(
                    "frame {} has {} vertices, but the first frame has {}: every frame \
                     must be the same object",
                    i + 1,
                    f.len(),
                    self.vertices.len()
                )));
            }
            if let Some(index) = f.iter().position(|v| !v.is_finite()) {
                return Err(MeshError::NonFinite { index });
            }
        }
        self.frames = frames;
        Ok(self)
    }

    /// The vertex keyframes (empty unless the mesh came from a FRAMES file).
    #[must_use]
    pub fn frames(&self) -> &[Vec<Vec4>] {
        &self.frames
    }

    /// The mesh at frame position `t` ∈ [0, frames − 1]: vertices interpolated linearly
    /// between the two nearest frames, as Meshview does.
    #[must_use]
    pub fn at_frame(&self, t: f32) -> Self {
        let n = self.frames.len();
        let mut out = self.clone();
        out.frames.clear();
        // The vertices move: the normals are worked out from them again.
        out.cell_normals.clear();
        if n == 0 {
            return out;
        }
        let t = if t.is_finite() {
            t.clamp(0.0, (n - 1) as f32)
        } else {
            0.0
        };
        let i = (t.floor() as usize).min(n - 1);
        let j = (i + 1).min(n - 1);
        let s = t - i as f32;
        out.vertices = self.frames[i]
            .iter()
            .zip(&self.frames[j])
            .map(|(a, b)| a.lerp(*b, s))
            .collect();
        out
    }

    /// The same mesh with a type for each cell (e.g. the Wythoffian cell it comes from)
    /// and a name for each type.
    pub fn with_cell_types(
        mut self,
        types: Vec<u32>,
        names: Vec<String>,
    ) -> Result<Self, MeshError> {
        if types.len() != self.cells.len() {
            return Err(MeshError::BadParameters(format!(
                "{} cell types for {} cells",
                types.len(),
                self.cells.len()
            )));
        }
        if let Some(&t) = types.iter().find(|&&t| t as usize >= names.len()) {
            return Err(MeshError::BadParameters(format!(
                "cell type {t} has no name"
            )));
        }
        self.cell_types = types;
        self.type_names = names;
        Ok(self)
    }

    /// The orbits its maker knew, if any.
    #[must_use]
    pub fn orbits(&self) -> Option<&super::orbits::Orbits> {
        self.orbits.as_deref()
    }

    /// Sets the orbits (checked by `with_orbits`).
    pub(super) fn set_orbits(&mut self, orbits: Option<super::orbits::Orbits>) {
        self.orbits = orbits.map(Box::new);
    }

    /// Sets every element's colours at once; each list has one entry per element or is
    /// empty (the caller makes them so: colouring by orbit).
    pub(super) fn set_element_colors(
        &mut self,
        faces: Vec<[f32; 4]>,
        edges: Vec<[f32; 4]>,
        vertices: Vec<[f32; 4]>,
        cells: Vec<[f32; 4]>,
    ) {
        let fits = |n: usize, want: usize| n == 0 || n == want;
        if fits(faces.len(), self.faces.len())
            && fits(edges.len(), self.edges.len())
            && fits(vertices.len(), self.vertices.len())
            && fits(cells.len(), self.cells.len())
        {
            self.face_colors = faces;
            self.edge_colors = edges;
            self.vertex_colors = vertices;
            self.cell_colors = cells;
        }
    }

    /// The same mesh with an RGBA colour (0..1) for every face, as files give them.
    pub fn with_face_colors(mut self, colors: Vec<[f32; 4]>) -> Result<Self, MeshError> {
        self.face_colors = checked_colors(colors, self.faces.len(), "face")?;
        Ok(self)
    }

    /// The same mesh with an RGBA colour (0..1) for every edge; alpha 0 means none (the
    /// style's edge colour).
    pub fn with_edge_colors(mut self, colors: Vec<[f32; 4]>) -> Result<Self, MeshError> {
        self.edge_colors = checked_colors(colors, self.edges.len(), "edge")?;
        Ok(self)
    }

    /// The edges' colours, if any (else empty).
    #[must_use]
    pub fn edge_colors(&self) -> &[[f32; 4]] {
        &self.edge_colors
    }

    /// The same mesh with an RGBA colour (0..1) for every vertex.
    pub fn with_vertex_colors(mut self, colors: Vec<[f32; 4]>) -> Result<Self, MeshError> {
        self.vertex_colors = checked_colors(colors, self.vertices.len(), "vertex")?;
        Ok(self)
    }

    /// The same mesh with an RGBA colour (0..1) for every cell.
    pub fn with_cell_colors(mut self, colors: Vec<[f32; 4]>) -> Result<Self, MeshError> {
        self.cell_colors = checked_colors(colors, self.cells.len(), "cell")?;
        Ok(self)
    }

    /// The vertices' colours, if any (else empty).
    #[must_use]
    pub fn vertex_colors(&self) -> &[[f32; 4]] {
        &self.vertex_colors
    }

    /// The cells' colours, if any (else empty).
    #[must_use]
    pub fn cell_colors(&self) -> &[[f32; 4]] {
        &self.cell_colors
    }

    /// The faces' colours, if the mesh came with them (else empty).
    #[must_use]
    pub fn face_colors(&self) -> &[[f32; 4]] {
        &self.face_colors
    }

    /// The type of cell `i` (0 when the mesh has no cell types).
    #[must_use]
    pub fn cell_type(&self, i: usize) -> u32 {
        self.cell_types.get(i).copied().unwrap_or(0)
    }

    /// The names of the cell types (empty when the mesh has none).
    #[must_use]
    pub fn cell_type_names(&self) -> &[String] {
        &self.type_names
    }

    /// The same mesh with cells `hidden` hidden and `highlighted` highlighted (indices past
    /// the cells are ignored: marks saved for another mesh mark nothing).
    #[must_use]
    pub fn with_cell_marks(mut self, hidden: &[u32], highlighted: &[u32]) -> Self {
        if hidden.is_empty() && highlighted.is_empty() {
            self.cell_marks.clear();
            self.shown = None;
            return self;
        }
        let mut marks = vec![0u8; self.cells.len()];
        for (list, bit) in [(hidden, CELL_HIDDEN), (highlighted, CELL_HIGHLIGHTED)] {
            for &c in list {
                if let Some(m) = marks.get_mut(c as usize) {
                    *m |= bit;
                }
            }
        }
        self.cell_marks = marks;
        self.shown = super::cell_marks::find_shown(&self).map(std::sync::Arc::new);
        self
    }

    /// What the cell marks leave of the plain faces, edges and vertices: `None` when no
    /// cell is hidden (see [`super::shown_elements`]).
    #[must_use]
    pub fn shown(&self) -> Option<&super::ShownElements> {
        self.shown.as_deref()
    }

    /// Cell `i`'s marks: [`CELL_HIDDEN`], [`CELL_HIGHLIGHTED`] (0: none).
    #[must_use]
    pub fn cell_mark(&self, i: usize) -> u8 {
        self.cell_marks.get(i).copied().unwrap_or(0)
    }

    /// The same mesh with each cell's outward unit normal given, not worked out from the
    /// vertices: one finite, non-zero vector per cell.
    pub fn with_cell_normals(mut self, normals: Vec<Vec4>) -> Result<Self, MeshError> {
        if normals.len() != self.cells.len() {
            return Err(MeshError::BadParameters(format!(
                "{} cell normals for {} cells",
                normals.len(),
                self.cells.len()
            )));
        }
        let Some(unit) = normals
            .iter()
            .map(|n| n.try_normalize())
            .collect::<Option<Vec<Vec4>>>()
        else {
            return Err(MeshError::BadParameters(
                "a cell normal is zero or not finite".into(),
            ));
        };
        self.cell_normals = unit;
        Ok(self)
    }

    /// Each cell's centroid (the mean of its distinct vertices) and outward unit normal
    /// (orthogonal to the cell's hyperplane, pointing away from the mesh's centre, unless
    /// the mesh was given its normals).
    #[must_use]
    pub fn cell_frames(&self) -> Vec<(Vec4, Vec4)> {
        let centre =
            self.vertices.iter().copied().sum::<Vec4>() / self.vertices.len().max(1) as f32;
        self.cells
            .iter()
            .enumerate()
            .map(|(k, cell)| {
                let mut ids: Vec<u32> = cell
                    .iter()
                    .flat_map(|&f| self.faces[f as usize].iter().copied())
                    .collect();
                ids.sort_unstable();
                ids.dedup();
                let pts: Vec<Vec4> = ids.iter().map(|&i| self.vertices[i as usize]).collect();
                let c = pts.iter().copied().sum::<Vec4>() / pts.len().max(1) as f32;
                let mut best = Vec4::ZERO;
                // The normal is the 4D cross product of three edges from the centroid; take
                // the largest of a few triples so near-degenerate picks do not decide it.
                let d: Vec<Vec4> = pts.iter().take(12).map(|p| *p - c).collect();
                for i in 0..d.len() {
                    for j in i + 1..d.len() {
                        for k in j + 1..d.len() {
                            let n = cross4(d[i], d[j], d[k]);
                            if n.length_squared() > best.length_squared() {
                                best = n;
                            }
                        }
                    }
                }
                let mut n = best
                    .try_normalize()
                    .unwrap_or_else(|| (c - centre).normalize_or(Vec4::W));
                if n.dot(c - centre) < 0.0 {
                    n = -n;
                }
                if let Some(given) = self.cell_normals.get(k) {
                    // The given normal says which side is out; the vertices say the 3-flat.
                    if n.dot(*given) < 0.0 {
                        n = -n;
                    }
                }
                (c, n)
            })
            .collect()
    }

    /// The mesh marked as a star polytope (faces or cells that pass through one another).
    #[must_use]
    pub fn marked_self_intersecting(mut self) -> Self {
        self.self_intersecting = true;
        self
    }

    /// Whether the mesh is a star polytope: marked so, or with a star polygon face.
    #[must_use]
    pub fn self_intersecting(&self) -> bool {
        self.self_intersecting
    }

    /// The same mesh under another name.
    #[must_use]
    pub fn renamed(mut self, name: &str) -> Self {
        name.clone_into(&mut self.name);
        self
    }

    /// The mesh's name, for the UI.
    #[must_use]
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The vertices.
    #[must_use]
    pub fn vertices(&self) -> &[Vec4] {
        &self.vertices
    }

    /// The edges, as vertex index pairs.
    #[must_use]
    pub fn edges(&self) -> &[[u32; 2]] {
        &self.edges
    }

    /// The faces, each a cycle of vertex indices.
    #[must_use]
    pub fn faces(&self) -> &[Vec<u32>] {
        &self.faces
    }

    /// The cells, each a list of face indices.
    #[must_use]
    pub fn cells(&self) -> &[Vec<u32>] {
        &self.cells
    }

    /// The largest distance of a vertex from the origin.
    #[must_use]
    pub fn circumradius(&self) -> f32 {
        self.vertices.iter().map(|v| v.length()).fold(0.0, f32::max)
    }

    /// Whether every vertex lies on the sphere of the circumradius about the origin,
    /// within `tolerance` of it (a fraction): true of every polytope, false of most
    /// surfaces and curves. Such meshes are drawn with curved edges in stereographic.
    #[must_use]
    pub fn on_sphere(&self, tolerance: f32) -> bool {
        let r = self.circumradius();
        r > 0.0
            && self
                .vertices
                .iter()
                .all(|v| v.length() >= r * (1.0 - tolerance))
    }

    /// The number of face triangles ([`Self::face_triangles`] over every face).
    #[must_use]
    pub fn triangle_count(&self) -> usize {
        (0..self.faces.len())
            .map(|f| self.face_triangle_count(f))
            .sum()
    }

    /// How many triangles [`Self::face_triangles`] cuts face `f` into.
    #[must_use]
    pub fn face_triangle_count(&self, f: usize) -> usize {
        let n = self.faces.get(f).map_or(0, Vec::len);
        if n >= 3 && self.face_winding(f) > 1 {
            n
        } else {
            n.saturating_sub(2)
        }
    }

    /// How many times face `f`'s sides wind round its centroid, in its own plane: 1 for a
    /// convex polygon, 2 for a pentagram {5/2}, 3 for a decagram {10/3}.
    #[must_use]
    pub fn face_winding(&self, f: usize) -> u32 {
        // Fewer than five corners cannot wind twice ({5/2} is the least star polygon).
        let Some(face) = self.faces.get(f).filter(|face| face.len() >= 5) else {
            return 1;
        };
        let corners: Vec<Vec4> = face.iter().map(|&i| self.vertices[i as usize]).collect();
        let c = corners.iter().copied().sum::<Vec4>() / corners.len() as f32;
        let u = (corners[0] - c).normalize_or_zero();
        let v1 = corners[1] - c;
        let w = (v1 - u * v1.dot(u)).normalize_or_zero();
        if u == Vec4::ZERO || w == Vec4::ZERO {
            return 1;
        }
        let angle = |p: Vec4| (p - c).dot(w).atan2((p - c).dot(u));
        let turn: f32 = (0..corners.len())
            .map(|k| {
                let d = angle(corners[(k + 1) % corners.len()]) - angle(corners[k]);
                // Each side turns by less than half a turn.
                (d + std::f32::consts::PI).rem_euclid(std::f32::consts::TAU) - std::f32::consts::PI
            })
            .sum();
        ((turn.abs() / std::f32::consts::TAU).round() as u32).max(1)
    }

    /// Face `f` cut into triangles, as their corners. A convex face is a fan from its first
    /// corner; a star polygon (which winds round its centre more than once) is a fan from
    /// its centroid, one triangle a side, so it is filled as the star it is and not as its
    /// convex hull.
    pub fn face_triangles(&self, f: usize) -> Vec<[Vec4; 3]> {
        let face = &self.faces[f];
        let at = |i: u32| self.vertices[i as usize];
        if face.len() >= 3 && self.face_winding(f) > 1 {
            let c = face.iter().map(|&i| at(i)).sum::<Vec4>() / face.len() as f32;
            crate::mesh::face_edges(face)
                .map(|[a, b]| [c, at(a), at(b)])
                .collect()
        } else {
            (1..face.len().saturating_sub(1))
                .map(|i| [at(face[0]), at(face[i]), at(face[i + 1])])
                .collect()
        }
    }
}

/// The sides of a face (a closed polygon of vertex indices): each corner with the next,
/// the last with the first. A face of n ≥ 2 corners has n sides; repeated corners and the
/// two directions of a shared side are for the caller to merge.
pub fn face_edges(face: &[u32]) -> impl Iterator<Item = [u32; 2]> + '_ {
    let n = face.len();
    (0..if n >= 2 { n } else { 0 }).map(move |k| [face[k], face[(k + 1) % n]])
}

/// The colour of cell type `t`: hues a golden-ratio turn apart, so any number of types stay
/// distinct and neighbouring types contrast; saturation 0.65, value 0.95. The CPU twin of
/// `type_color` in `shaders/scene.wgsl`.
#[must_use]
pub fn cell_type_color(t: u32) -> [f32; 3] {
    let h = (0.08 + t as f32 * 0.618_034).fract() * 6.0;
    let x = 1.0 - (h % 2.0 - 1.0).abs();
    let rgb = if h >= 5.0 {
        [1.0, 0.0, x]
    } else if h >= 4.0 {
        [x, 0.0, 1.0]
    } else if h >= 3.0 {
        [0.0, x, 1.0]
    } else if h >= 2.0 {
        [0.0, 1.0, x]
    } else if h >= 1.0 {
        [x, 1.0, 0.0]
    } else {
        [1.0, x, 0.0]
    };
    rgb.map(|c| (1.0 + (c - 1.0) * 0.65) * 0.95)
}
