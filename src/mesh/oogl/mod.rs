//! Geomview's and Meshview's OOGL formats: `[U][C][C][N][Z][4][u][v][n]MESH[C][C]`,
//! `OFF` with 3, 4 or N coordinates and colours, `nSKEL`, `VECT`, Meshview's `DOT` and
//! `LINE`, `LIST` (inline objects, `{ < file }` or file names) and Meshview's `FRAMES`.
//!
//! Pure: referenced files are fetched through a callback the caller gives (the files
//! layer does the IO), so a `LIST` that includes itself is caught here, by its chain.
//!
//! How a leading `4` is read: Meshview means 4D; Geomview means homogeneous 3D (and its
//! N-D formats are `nOFF N`, `nMESH N`, `nSKEL N`, where per Geomview's documentation the
//! N coordinates are all real and only `4nX` adds a homogeneous divisor). Hyperarc reads a
//! `4` as 4D unless told otherwise, because that is what 4D data sets mean by it. A file is
//! ambiguous when every vertex's fourth coordinate is the same non-zero number and its name
//! lacks Meshview's 4D suffixes (`.4mesh`, `.4off`, …): then it could as well be
//! homogeneous 3D, and [`OoglMesh::ambiguous`] says so, so the UI can offer the other
//! reading (which it offers for any file with a leading `4`). With a 0 or varying fourth
//! coordinate the homogeneous reading is impossible or meaningless.

mod keyword;
mod objects;
mod tokens;

use std::collections::BTreeSet;

pub use keyword::{Base, Dim, Keyword, parse_keyword};
pub use objects::Piece;
pub use tokens::{Tokens, color_from, non_finite};

use super::{Mesh4, Part};

/// Why an OOGL file could not be read: the file, the line and what was expected.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{file}: {}{message}", if *line > 0 { format!("line {line}: ") } else { String::new() })]
pub struct OoglError {
    /// The file (or list entry) it happened in.
    pub file: String,
    /// 1-based line (0: the whole file).
    pub line: usize,
    /// What was wrong.
    pub message: String,
}

impl OoglError {
    /// An error in `file` at `line`.
    pub fn new(file: &str, line: usize, message: impl Into<String>) -> Self {
        Self {
            file: file.to_owned(),
            line,
            message: message.into(),
        }
    }
}

/// How to read a leading `4` in a keyword.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Reading {
    /// Four coordinates of 4D space (Meshview).
    FourD,
    /// Homogeneous 3D: x/w, y/w, z/w, placed at w = 0 in 4D (Geomview).
    Homogeneous3D,
}

impl Reading {
    /// The other one.
    #[must_use]
    pub fn other(self) -> Self {
        match self {
            Self::FourD => Self::Homogeneous3D,
            Self::Homogeneous3D => Self::FourD,
        }
    }

    /// For messages.
    #[must_use]
    pub fn describe(self) -> &'static str {
        match self {
            Self::FourD => "4D (Meshview's reading of the leading 4)",
            Self::Homogeneous3D => "homogeneous 3D (Geomview's reading of the leading 4)",
        }
    }
}

/// Fetches a referenced file: `(reference, from)` → `(id, text)`, where `from` is the id
/// of the file that names it and `id` identifies the file found (its path).
pub type Resolve<'a> = dyn FnMut(&str, &str) -> Result<(String, String), String> + 'a;

/// Parsing state shared down a tree of lists.
pub struct Ctx<'a> {
    reading: Option<Reading>,
    resolve: &'a mut Resolve<'a>,
    stack: Vec<String>,
    notes: BTreeSet<String>,
    four_seen: bool,
    /// A leading `4` was met in a file without a Meshview 4D suffix (`.4mesh`, `.4off`, …).
    four_unsuffixed: bool,
    /// (first fourth coordinate, all equal so far) under the 4D reading.
    w_const: Option<(f32, bool)>,
    /// How deep objects are nested now (`{ { … } }`, lists in lists).
    depth: usize,
    /// Objects read so far, included files' too: a list that includes another twice at
    /// every level grows exponentially, so the total is capped, not only the depth.
    objects: usize,
    /// Vertices read so far, included files' too.
    vertices: usize,
}

/// How deeply objects may nest.
pub const MAX_NESTING: usize = 64;

/// The most objects one file may amount to, its includes' included.
pub const MAX_OBJECTS: usize = 100_000;

/// The most vertices one file may amount to, its includes' included.
pub const MAX_TOTAL_VERTICES: usize = 20_000_000;

/// The first line holding a control character that is not white space (binary data).
fn binary_line(text: &str) -> Option<usize> {
    text.lines()
        .position(|l| l.chars().any(|c| c.is_control() && !c.is_whitespace()))
        .map(|i| i + 1)
}

impl Ctx<'_> {
    fn note(&mut self, s: String) {
        self.notes.insert(s);
    }

    fn track_w(&mut self, w: f32) {
        self.w_const = match self.w_const {
            None => Some((w, true)),
            Some((w0, same)) => Some((w0, same && w == w0)),
        };
    }
}

/// A file read: the mesh, what the reader noticed, and whether the other reading of a
/// leading `4` is plausible.
#[derive(Clone, Debug)]
pub struct OoglMesh {
    /// The mesh (parts for a LIST, frames for FRAMES).
    pub mesh: Mesh4,
    /// Things the user should know (dimension dropped, 3D placed at w = 0, …).
    pub notes: Vec<String>,
    /// The reading used for a leading `4`, when the file had one.
    pub reading: Option<Reading>,
    /// True when the other reading is as plausible (see the module docs).
    pub ambiguous: bool,
}

/// The keyword of an OOGL text (after comments and appearance blocks), if it has one.
#[must_use]
pub fn first_keyword(text: &str) -> Option<Keyword> {
    let mut t = Tokens::new("", text).ok()?;
    let mut i = 0;
    loop {
        let tok = t.peek_at(i)?;
        if tok == "{" {
            i += 1;
            continue;
        }
        return parse_keyword(tok);
    }
}

/// Reads an OOGL file named `file` (its id for `resolve`) with `text`. `reading` forces
/// how a leading `4` is read; `None` reads it as 4D and reports ambiguity.
pub fn parse_oogl(
    file: &str,
    text: &str,
    reading: Option<Reading>,
    resolve: &mut Resolve<'_>,
) -> Result<OoglMesh, OoglError> {
    if let Some(line) = binary_line(text) {
        return Err(OoglError::new(
            file,
            line,
            "the file holds binary data (a control character); only text OOGL files are read",
        ));
    }
    // The callback's lifetime is narrowed to this call.
    let mut resolve = |r: &str, f: &str| resolve(r, f);
    let mut ctx = Ctx {
        reading,
        resolve: &mut resolve,
        stack: vec![file.to_owned()],
        notes: BTreeSet::new(),
        four_seen: false,
        four_unsuffixed: false,
        w_const: None,
        depth: 0,
        objects: 0,
        vertices: 0,
    };
    let name = file.rsplit(['/', '\\']).next().unwrap_or(file).to_owned();
    let pieces = parse_text(file, text, &mut ctx, &name)?;
    let ambiguous = reading.is_none()
        && ctx.four_unsuffixed
        && matches!(ctx.w_const, Some((w, true)) if w != 0.0);
    if ambiguous {
        ctx.note(format!(
            "read as 4D; every vertex has w = {}, so it may be Geomview's homogeneous 3D",
            ctx.w_const.map_or(0.0, |w| w.0)
        ));
    }
    let reading = ctx.four_seen.then_some(reading.unwrap_or(Reading::FourD));
    let notes: Vec<String> = ctx.notes.into_iter().collect();
    let mesh = merge(&name, pieces).map_err(|e| OoglError::new(file, 0, e))?;
    Ok(OoglMesh {
        mesh,
        notes,
        reading,
        ambiguous,
    })
}

fn parse_text(
    file: &str,
    text: &str,
    ctx: &mut Ctx<'_>,
    name: &str,
) -> Result<Vec<Piece>, OoglError> {
    if let Some(line) = binary_line(text) {
        return Err(OoglError::new(
            file,
            line,
            "the file holds binary data (a control character); only text OOGL files are read",
        ));
    }
    let mut t = Tokens::new(file, text)?;
    if t.peek().is_none() {
        return Err(OoglError::new(file, 0, "the file is empty"));
    }
    let pieces = object(&mut t, ctx, name)?;
    if let Some(e) = t.take_error() {
        return Err(e);
    }
    // Meshview's own files sometimes carry data its reader skips (QMeshData's S3.orig): say
    // so, but read the object.
    if t.peek().is_some() {
        let line = t.line();
        ctx.note(format!(
            "{}: what follows the object from line {line} on was not read",
            file.rsplit(['/', '\\']).next().unwrap_or(file)
        ));
    }
    Ok(pieces)
}

/// One object: `{ … }`, `< file`, or a keyword and its data; nested at most
/// [`MAX_NESTING`] deep, and counted against [`MAX_OBJECTS`] and [`MAX_TOTAL_VERTICES`].
fn object(t: &mut Tokens<'_>, ctx: &mut Ctx<'_>, name: &str) -> Result<Vec<Piece>, OoglError> {
    if ctx.depth >= MAX_NESTING {
        return Err(t.error(format!("objects nested more than {MAX_NESTING} deep")));
    }
    ctx.depth += 1;
    let out = object_inner(t, ctx, name);
    ctx.depth -= 1;
    out
}

/// Counts a leaf object's pieces (not a list's, whose entries were counted each).
fn count_leaf(t: &Tokens<'_>, ctx: &mut Ctx<'_>, pieces: &[Piece]) -> Result<(), OoglError> {
    ctx.objects += pieces.len();
    ctx.vertices += pieces.iter().map(|p| p.vertices.len()).sum::<usize>();
    if ctx.objects > MAX_OBJECTS {
        return Err(t.error(format!(
            "the file and its includes amount to more than {MAX_OBJECTS} objects"
        )));
    }
    if ctx.vertices > MAX_TOTAL_VERTICES {
        return Err(t.error(format!(
            "the file and its includes amount to more than {MAX_TOTAL_VERTICES} vertices"
        )));
    }
    Ok(())
}

fn object_inner(
    t: &mut Tokens<'_>,
    ctx: &mut Ctx<'_>,
    name: &str,
) -> Result<Vec<Piece>, OoglError> {
    let (line, tok) = t.next("an object")?;
    match tok {
        "{" => {
            let out = object(t, ctx, name)?;
            match t.peek() {
                Some("}") => {
                    t.next("}")?;
                }
                _ => {
                    return Err(OoglError::new(
                        t.file(),
                        line,
                        format!("the {{ on line {line} is never closed with }}"),
                    ));
                }
            }
            Ok(out)
        }
        "<" => {
            let (_, r) = t.next("a file name after <")?;
            reference(t, ctx, r, line)
        }
        _ => {
            let k = parse_keyword(tok).ok_or_else(|| {
                OoglError::new(
                    t.file(),
                    line,
                    format!(
                        "expected an OOGL keyword (OFF, MESH, SKEL, VECT, LIST, FRAMES, …), \
                         found {tok:?}"
                    ),
                )
            })?;
            let mut pieces = match k.base {
                keyword::Base::Mesh => vec![objects::mesh(t, &k, ctx)?],
                keyword::Base::Off => vec![objects::off(t, &k, ctx)?],
                keyword::Base::Skel => vec![objects::skel(t, &k, ctx)?],
                keyword::Base::Vect => vec![objects::vect(t, &k, ctx)?],
                keyword::Base::Dot
                | keyword::Base::Line
                | keyword::Base::LineStrip
                | keyword::Base::LineLoop => vec![objects::dots_and_lines(t, &k, ctx)?],
                keyword::Base::List => list(t, ctx)?,
                keyword::Base::Frames => vec![frames(t, ctx, name)?],
            };
            if !matches!(k.base, keyword::Base::List | keyword::Base::Frames) {
                count_leaf(t, ctx, &pieces)?;
            }
            if pieces.len() == 1 && pieces[0].name.is_empty() {
                name.clone_into(&mut pieces[0].name);
            }
            Ok(pieces)
        }
    }
}

/// A referenced file, caught if it is already being read further up the chain.
fn reference(
    t: &Tokens<'_>,
    ctx: &mut Ctx<'_>,
    r: &str,
    line: usize,
) -> Result<Vec<Piece>, OoglError> {
    let from = t.file().to_owned();
    let (id, text) = (ctx.resolve)(r, &from).map_err(|e| OoglError::new(&from, line, e))?;
    if let Some(start) = ctx.stack.iter().position(|s| *s == id) {
        let chain: Vec<&str> = ctx.stack[start..].iter().map(String::as_str).collect();
        return Err(OoglError::new(
            &from,
            line,
            format!("the list includes itself: {} -> {id}", chain.join(" -> ")),
        ));
    }
    if ctx.stack.len() > 32 {
        return Err(OoglError::new(
            &from,
            line,
            "lists nested more than 32 deep",
        ));
    }
    ctx.stack.push(id.clone());
    let name = r.rsplit(['/', '\\']).next().unwrap_or(r).to_owned();
    let out = parse_text(&id, &text, ctx, &name);
    ctx.stack.pop();
    out
}

/// One entry of a LIST or FRAMES: an inline object, `{ … }`, `< file`, or a file name.
fn entry(t: &mut Tokens<'_>, ctx: &mut Ctx<'_>, index: usize) -> Result<Vec<Piece>, OoglError> {
    let tok = t.peek().unwrap_or("");
    if tok == "{" || tok == "<" || parse_keyword(tok).is_some() {
        object(t, ctx, &format!("part {}", index + 1))
    } else {
        let (line, r) = t.next("a list entry")?;
        reference(t, ctx, r, line)
    }
}

fn list(t: &mut Tokens<'_>, ctx: &mut Ctx<'_>) -> Result<Vec<Piece>, OoglError> {
    let mut out = Vec::new();
    let mut index = 0;
    while let Some(tok) = t.peek() {
        if tok == "}" {
            break;
        }
        out.extend(entry(t, ctx, index)?);
        index += 1;
    }
    Ok(out)
}

fn frames(t: &mut Tokens<'_>, ctx: &mut Ctx<'_>, name: &str) -> Result<Piece, OoglError> {
    let n = t.count("the number of frames")?;
    if n == 0 {
        return Err(t.error("FRAMES with no frames"));
    }
    let mut first: Option<Piece> = None;
    let mut frames = Vec::with_capacity(n.min(4096));
    for i in 0..n {
        let line = t.line();
        let pieces = entry(t, ctx, i)?;
        let merged = concat(pieces);
        match &first {
            None => {
                frames.push(merged.vertices.clone());
                first = Some(merged);
            }
            Some(f) if f.vertices.len() != merged.vertices.len() => {
                return Err(OoglError::new(
                    t.file(),
                    line,
                    format!(
                        "frame {} has {} vertices but frame 1 has {}: every frame must be the \
                         same object",
                        i + 1,
                        merged.vertices.len(),
                        f.vertices.len()
                    ),
                ));
            }
            Some(_) => frames.push(merged.vertices),
        }
    }
    if t.peek().is_some_and(|tok| tok != "}") {
        return Err(t.error(format!(
            "FRAMES says {n} frames, but more entries follow; correct the count"
        )));
    }
    let mut p = first.unwrap_or_default();
    p.name = name.to_owned();
    p.frames = frames;
    Ok(p)
}

/// Pieces joined into one (indices offset).
fn concat(pieces: Vec<Piece>) -> Piece {
    let mut out = Piece::default();
    for p in pieces {
        let off = out.vertices.len() as u32;
        out.vertices.extend(p.vertices);
        out.vertex_colors.extend(p.vertex_colors);
        out.edges
            .extend(p.edges.iter().map(|e| [e[0] + off, e[1] + off]));
        out.edge_colors
            .extend(p.edge_colors.into_iter().map(|ec| ec.or(p.color)));
        out.faces
            .extend(p.faces.iter().map(|f| f.iter().map(|v| v + off).collect()));
        let c = p.color;
        out.face_colors
            .extend(p.face_colors.into_iter().map(|fc| fc.or(c)));
        if out.color.is_none() {
            out.color = c;
        }
    }
    out
}

/// Distinct hues for parts that have no colour of their own.
const PART_HUES: [[f32; 4]; 8] = [
    [0.95, 0.55, 0.25, 1.0],
    [0.35, 0.65, 0.95, 1.0],
    [0.55, 0.85, 0.35, 1.0],
    [0.9, 0.4, 0.7, 1.0],
    [0.95, 0.85, 0.3, 1.0],
    [0.5, 0.45, 0.95, 1.0],
    [0.3, 0.85, 0.8, 1.0],
    [0.85, 0.3, 0.3, 1.0],
];

fn merge(name: &str, pieces: Vec<Piece>) -> Result<Mesh4, String> {
    let several = pieces.len() > 1;
    let frames = if pieces.len() == 1 {
        pieces[0].frames.clone()
    } else {
        Vec::new()
    };
    let mut parts = Vec::new();
    let (mut nv, mut ne, mut nf) = (0, 0, 0);
    let mut any_color = false;
    let mut colored = Vec::with_capacity(pieces.len());
    for (i, mut p) in pieces.into_iter().enumerate() {
        let base = p
            .color
            .or_else(|| several.then_some(PART_HUES[i % PART_HUES.len()]));
        // Vertex colours become face colours: the mean of the face's corners.
        for (f, fc) in p.faces.iter().zip(p.face_colors.iter_mut()) {
            if fc.is_none() {
                let cs: Vec<[f32; 4]> = f
                    .iter()
                    .filter_map(|&v| p.vertex_colors.get(v as usize).copied().flatten())
                    .collect();
                if !cs.is_empty() {
                    let k = cs.len() as f32;
                    *fc = Some(std::array::from_fn(|j| {
                        cs.iter().map(|c| c[j]).sum::<f32>() / k
                    }));
                }
            }
        }
        any_color |= base.is_some() || p.face_colors.iter().any(Option::is_some);
        parts.push(Part {
            name: if p.name.is_empty() {
                format!("part {}", i + 1)
            } else {
                p.name.clone()
            },
            color: base,
            vertices: nv..nv + p.vertices.len(),
            edges: ne..ne + p.edges.len(),
            faces: nf..nf + p.faces.len(),
        });
        nv += p.vertices.len();
        ne += p.edges.len();
        nf += p.faces.len();
        p.color = base;
        colored.push(p);
    }
    let all = concat(colored);
    let face_colors: Vec<[f32; 4]> = all
        .face_colors
        .iter()
        .map(|c| c.unwrap_or([0.6, 0.7, 0.9, 1.0]))
        .collect();
    let any_edge_color = all.edge_colors.iter().any(Option::is_some);
    let edge_colors: Vec<[f32; 4]> = all
        .edge_colors
        .iter()
        .map(|c| c.unwrap_or([0.0; 4]))
        .collect();
    let mut mesh = Mesh4::new(name, all.vertices, all.edges, all.faces, Vec::new())
        .map_err(|e| e.to_string())?;
    if any_color && !face_colors.is_empty() {
        mesh = mesh
            .with_face_colors(face_colors)
            .map_err(|e| e.to_string())?;
    }
    if any_edge_color {
        mesh = mesh
            .with_edge_colors(edge_colors)
            .map_err(|e| e.to_string())?;
    }
    if several {
        mesh = mesh.with_parts(parts).map_err(|e| e.to_string())?;
    }
    if frames.len() > 1 {
        mesh = mesh.with_frames(frames).map_err(|e| e.to_string())?;
    }
    Ok(mesh)
}
