//! OFF files with 4D vertices: Stella4D's and Miratope's `4OFF` (vertices, faces, cells),
//! written and read; Geomview's `nOFF` with N = 4, read.
//!
//! Geomview's own `4OFF` keyword means *homogeneous 3D*, not 4D: a `4OFF` file is read as
//! Stella's 4D format only when its count line has the four counts V F E C that Stella
//! writes. With three counts the same keyword could be Geomview's homogeneous 3D or a 4D
//! file from another program, and the reader refuses and says so rather than guess.
//!
//! Parsing is pure text → [`Mesh4`]; every error names the line and what was expected.

use std::fmt::Write as _;

use glam::Vec4;

use super::{Mesh4, MeshError};

/// Why an OFF text could not be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}", self.describe())]
pub struct OffError {
    /// 1-based line number (0 for the whole file).
    pub line: usize,
    /// What was wrong or expected there.
    pub message: String,
}

/// The largest count a header may promise. Beyond this the file is refused before anything
/// is allocated.
pub const MAX_ELEMENTS: usize = 50_000_000;

/// The file's non-empty lines as tokens, with line numbers. The OOGL tokeniser does the
/// splitting (comments, `appearance` blocks, Meshview's run-together numbers), so OFF and
/// OOGL files read their text one way.
struct Lines<'a> {
    tokens: super::oogl::Tokens<'a>,
}

impl<'a> Lines<'a> {
    fn new(text: &'a str) -> Result<Self, OffError> {
        let tokens = super::oogl::Tokens::new("", text).map_err(|e| err(e.line, e.message))?;
        Ok(Self { tokens })
    }

    /// At most how many lines of tokens follow.
    fn remaining(&self) -> usize {
        self.tokens.lines_left()
    }

    fn next(&mut self, expected: &str) -> Result<(usize, Vec<&'a str>), OffError> {
        if let Some(l) = self.tokens.next_line() {
            return Ok(l);
        }
        if let Some(e) = self.tokens.take_error() {
            return Err(err(e.line, e.message));
        }
        Err(OffError {
            line: self.tokens.line(),
            message: format!("the file ends early: expected {expected}"),
        })
    }

    /// Whether any token is left; an error the text ends with comes out here.
    fn at_end(&mut self) -> Result<bool, OffError> {
        if self.tokens.peek().is_some() {
            return Ok(false);
        }
        match self.tokens.take_error() {
            Some(e) => Err(err(e.line, e.message)),
            None => Ok(true),
        }
    }
}

impl OffError {
    /// "line N: …", or the message alone for the whole file (line 0).
    fn describe(&self) -> String {
        if self.line == 0 {
            self.message.clone()
        } else {
            format!("line {}: {}", self.line, self.message)
        }
    }
}

fn err(line: usize, message: impl Into<String>) -> OffError {
    OffError {
        line,
        message: message.into(),
    }
}

/// An optional colour after a face's or cell's indices: 3 or 4 numbers, by the one colour
/// rule of [`super::oogl::color_from`].
fn trailing_color(line: usize, extra: &[&str]) -> Result<Option<[f32; 4]>, OffError> {
    if extra.len() != 3 && extra.len() != 4 {
        return Ok(None);
    }
    let c = extra
        .iter()
        .map(|tok| {
            tok.parse::<f32>()
                .map_err(|_| err(line, format!("expected a colour component, found {tok:?}")))
        })
        .collect::<Result<Vec<f32>, _>>()?;
    super::oogl::color_from(&c)
        .map(Some)
        .map_err(|why| err(line, why))
}

fn count(line: usize, tok: &str, what: &str) -> Result<usize, OffError> {
    let n: usize = tok
        .parse()
        .map_err(|_| err(line, format!("expected the {what} count, found {tok:?}")))?;
    if n > MAX_ELEMENTS {
        return Err(err(
            line,
            format!("the header promises {n} {what}; more than {MAX_ELEMENTS} is refused"),
        ));
    }
    Ok(n)
}

fn coordinate(line: usize, tok: &str) -> Result<f32, OffError> {
    let x: f32 = tok
        .parse()
        .map_err(|_| err(line, format!("expected a number, found {tok:?}")))?;
    if !x.is_finite() {
        return Err(err(line, super::oogl::non_finite("a coordinate", tok)));
    }
    Ok(x)
}

fn index_list(line: usize, toks: &[&str], bound: usize, what: &str) -> Result<Vec<u32>, OffError> {
    let n = count(line, toks[0], &format!("{what} size"))?;
    if toks.len() < n + 1 {
        return Err(err(
            line,
            format!("the {what} says {n} entries but lists {}", toks.len() - 1),
        ));
    }
    toks[1..=n]
        .iter()
        .map(|t| {
            let i: u32 = t
                .parse()
                .map_err(|_| err(line, format!("expected an index, found {t:?}")))?;
            if i as usize >= bound {
                return Err(err(
                    line,
                    format!("index {i} is out of range (there are {bound})"),
                ));
            }
            Ok(i)
        })
        .collect()
}

/// Which reading a file gets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OffKind {
    /// Stella4D / Miratope `4OFF`: V F E C, faces then cells.
    Stella4,
    /// Geomview `nOFF` with dimension 4: V F E, faces.
    GeomviewN4,
}

/// Reads a 4D OFF text: Stella's `4OFF` or Geomview's `nOFF` with N = 4.
pub fn parse_off4(text: &str, name: &str) -> Result<(Mesh4, OffKind), OffError> {
    if text.trim().is_empty() {
        return Err(err(0, "the file is empty"));
    }
    if let Some(i) = text
        .lines()
        .position(|l| l.chars().any(|c| c.is_control() && !c.is_whitespace()))
    {
        return Err(err(
            i + 1,
            "the file holds binary data (a control character); only text OFF is read",
        ));
    }
    let mut lines = Lines::new(text)?;
    let (hl, header) = lines.next("a header")?;
    let keyword = header[0];
    let mut rest: Vec<&str> = header[1..].to_vec();
    let kind = match keyword {
        "4OFF" => OffKind::Stella4,
        "nOFF" => {
            let dim_tok = match rest.first() {
                Some(t) => *t,
                None => {
                    let (l, t) = lines.next("the dimension after nOFF")?;
                    if t.len() != 1 {
                        return Err(err(l, "expected the dimension alone after nOFF"));
                    }
                    t[0]
                }
            };
            if !rest.is_empty() {
                rest.remove(0);
            }
            let dim: usize = dim_tok
                .parse()
                .map_err(|_| err(hl, format!("expected the dimension, found {dim_tok:?}")))?;
            if dim != 4 {
                return Err(err(
                    hl,
                    format!("this is a {dim}-dimensional nOFF file; Hyperarc reads N = 4"),
                ));
            }
            OffKind::GeomviewN4
        }
        k if k.ends_with("OFF") => {
            return Err(err(
                hl,
                format!("{k} is not a 4D OFF format; expected 4OFF (Stella4D) or nOFF with N = 4"),
            ));
        }
        k => {
            return Err(err(
                hl,
                format!("expected the keyword 4OFF or nOFF, found {k:?}"),
            ));
        }
    };
    let (cl, counts) = if rest.is_empty() {
        lines.next("the count line")?
    } else {
        (hl, rest)
    };
    let want = if kind == OffKind::Stella4 { 4 } else { 3 };
    if counts.len() != want {
        if kind == OffKind::Stella4 && counts.len() == 3 {
            return Err(err(
                cl,
                "4OFF with three counts (V F E) is ambiguous: in Geomview it means homogeneous 3D, \
                 in Stella4D 4D needs four counts (V F E C). Not guessing; convert it to nOFF with N = 4 \
                 or add the cell count",
            ));
        }
        return Err(err(
            cl,
            format!("expected {want} counts, found {}", counts.len()),
        ));
    }
    let nv = count(cl, counts[0], "vertex")?;
    let nf = count(cl, counts[1], "face")?;
    let ne = count(cl, counts[2], "edge")?;
    let nc = if kind == OffKind::Stella4 {
        count(cl, counts[3], "cell")?
    } else {
        0
    };
    // Every element takes a line: a header promising more than the file holds is refused
    // before anything is allocated.
    if nv + nf + nc > lines.remaining() {
        return Err(err(
            cl,
            format!(
                "the file is truncated or its counts are wrong: the header promises {} elements but only {} more lines follow",
                nv + nf + nc,
                lines.remaining()
            ),
        ));
    }
    let mut vertices = Vec::with_capacity(nv);
    for i in 0..nv {
        let (l, t) = lines.next(&format!("vertex {i}"))?;
        if t.len() != 4 {
            return Err(err(
                l,
                format!(
                    "vertex {i} has {} numbers; a 4D OFF vertex has exactly 4 coordinates",
                    t.len()
                ),
            ));
        }
        vertices.push(Vec4::new(
            coordinate(l, t[0])?,
            coordinate(l, t[1])?,
            coordinate(l, t[2])?,
            coordinate(l, t[3])?,
        ));
    }
    let mut faces = Vec::with_capacity(nf);
    let mut colors = Vec::new();
    for i in 0..nf {
        let (l, t) = lines.next(&format!("face {i}"))?;
        let f = index_list(l, &t, nv, "face")?;
        if f.len() < 3 {
            return Err(err(
                l,
                format!(
                    "face {i} has {} vert{}; a face needs at least 3",
                    f.len(),
                    if f.len() == 1 { "ex" } else { "ices" }
                ),
            ));
        }
        if let Some(c) = trailing_color(l, &t[f.len() + 1..])? {
            colors.push((i, c));
        }
        faces.push(f);
    }
    let mut cells = Vec::with_capacity(nc);
    let mut cell_colors = Vec::new();
    for i in 0..nc {
        let (l, t) = lines.next(&format!("cell {i}"))?;
        let c = index_list(l, &t, nf, "cell")?;
        check_cell(l, i, &c, &faces)?;
        if let Some(col) = trailing_color(l, &t[c.len() + 1..])? {
            cell_colors.push((i, col));
        }
        cells.push(c);
    }
    if !lines.at_end()? {
        let (l, _) = lines.next("nothing")?;
        return Err(err(
            l,
            "more lines than the header's counts; the counts disagree with the content",
        ));
    }
    let edges = edges_of(&faces);
    // Some writers put 0 for the edge count; any other number must be right.
    if ne != 0 && ne != edges.len() {
        return Err(err(
            cl,
            format!(
                "the header says {ne} edges but the faces have {}",
                edges.len()
            ),
        ));
    }
    let mut mesh =
        Mesh4::new(name, vertices, edges, faces, cells).map_err(|e| err(0, e.to_string()))?;
    if !colors.is_empty() {
        // Faces without a colour of their own get white.
        let mut all = vec![[1.0; 4]; mesh.faces().len()];
        for (i, c) in colors {
            all[i] = c;
        }
        mesh = mesh.with_face_colors(all)?;
    }
    if !cell_colors.is_empty() {
        let mut all = vec![[1.0; 4]; mesh.cells().len()];
        for (i, c) in cell_colors {
            all[i] = c;
        }
        mesh = mesh.with_cell_colors(all)?;
    }
    if text
        .lines()
        .any(|l| l.trim_end() == super::off_types::SELF_INTERSECTING)
    {
        mesh = mesh.marked_self_intersecting();
    }
    if let Some((types, names)) = super::off_types::read_cell_types(text, mesh.cells().len())? {
        super::off_types::check_cell_types(&mesh, &types, &names)?;
        mesh = mesh.with_cell_types(types, names)?;
    }
    Ok((mesh, kind))
}

/// A cell is a closed polyhedron: at least 4 faces, none twice, and every edge of its
/// faces in exactly two of them.
fn check_cell(line: usize, i: usize, cell: &[u32], faces: &[Vec<u32>]) -> Result<(), OffError> {
    if cell.len() < 4 {
        let n = cell.len();
        return Err(err(
            line,
            format!(
                "cell {i} has {n} face{}; a cell (a polyhedron) has at least 4",
                if n == 1 { "" } else { "s" }
            ),
        ));
    }
    let mut seen = std::collections::HashSet::new();
    if let Some(f) = cell.iter().find(|f| !seen.insert(**f)) {
        return Err(err(line, format!("cell {i} lists face {f} twice")));
    }
    let mut uses: std::collections::HashMap<(u32, u32), u32> = std::collections::HashMap::new();
    for &f in cell {
        for [a, b] in super::face_edges(&faces[f as usize]) {
            *uses.entry((a.min(b), a.max(b))).or_insert(0) += 1;
        }
    }
    let mut open: Vec<_> = uses.into_iter().filter(|&(_, n)| n != 2).collect();
    open.sort_unstable();
    if let Some(&((a, b), n)) = open.first() {
        return Err(err(
            line,
            format!(
                "cell {i} does not close: its edge {a}–{b} is on {n} of its faces, not 2 \
                 (every edge of a cell's faces joins exactly two of them)"
            ),
        ));
    }
    Ok(())
}

/// The edges of a face list: each consecutive pair, once.
fn edges_of(faces: &[Vec<u32>]) -> Vec<[u32; 2]> {
    let mut seen = std::collections::HashSet::new();
    let mut edges = Vec::new();
    for f in faces {
        for [a, b] in super::face_edges(f) {
            if a != b && seen.insert((a.min(b), a.max(b))) {
                edges.push([a, b]);
            }
        }
    }
    edges
}

/// Writes Stella4D's `4OFF`: vertices, faces, cells.
#[must_use]
pub fn write_4off(mesh: &Mesh4) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "4OFF\n# {}\n# Vertices Faces Edges Cells", mesh.name());
    let _ = writeln!(
        out,
        "{} {} {} {}",
        mesh.vertices().len(),
        mesh.faces().len(),
        mesh.edges().len(),
        mesh.cells().len()
    );
    if mesh.self_intersecting() {
        let _ = writeln!(out, "{}", super::off_types::SELF_INTERSECTING);
    }
    let _ = writeln!(out, "\n# Vertices");
    for v in mesh.vertices() {
        let _ = writeln!(out, "{} {} {} {}", v.x, v.y, v.z, v.w);
    }
    let _ = writeln!(out, "\n# Faces");
    for (i, f) in mesh.faces().iter().enumerate() {
        let idx: Vec<String> = f.iter().map(u32::to_string).collect();
        let _ = write!(out, "{} {}", f.len(), idx.join(" "));
        if let Some([r, g, b, a]) = mesh.face_colors().get(i) {
            let _ = write!(out, " {r} {g} {b} {a}");
        }
        out.push('\n');
    }
    let _ = writeln!(out, "\n# Cells");
    out.push_str(&super::off_types::cell_type_comments(mesh));
    for (i, c) in mesh.cells().iter().enumerate() {
        let idx: Vec<String> = c.iter().map(u32::to_string).collect();
        let _ = write!(out, "{} {}", c.len(), idx.join(" "));
        if let Some([r, g, b, a]) = mesh.cell_colors().get(i) {
            let _ = write!(out, " {r} {g} {b} {a}");
        }
        out.push('\n');
    }
    out
}

impl From<MeshError> for OffError {
    fn from(e: MeshError) -> Self {
        err(0, e.to_string())
    }
}
