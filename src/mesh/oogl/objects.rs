//! The readers of single OOGL objects (MESH, OFF, SKEL, VECT, DOT, LINE) into pieces of
//! geometry with 4D vertices.

use std::collections::HashSet;

use glam::Vec4;

use super::keyword::{Base, Dim, Keyword};
use super::tokens::Tokens;
use super::{Ctx, OoglError, Reading};

/// One object's geometry: vertices, edges, polygons, colours.
#[derive(Clone, Debug, Default)]
pub struct Piece {
    /// Its name in a list.
    pub name: String,
    /// 4D vertices.
    pub vertices: Vec<Vec4>,
    /// Edges (deduplicated).
    pub edges: Vec<[u32; 2]>,
    /// A colour per edge, where the file gives one (a polyline's, or its ends' mean).
    pub edge_colors: Vec<Option<[f32; 4]>>,
    /// Polygons.
    pub faces: Vec<Vec<u32>>,
    /// A colour per face, where the file gives it.
    pub face_colors: Vec<Option<[f32; 4]>>,
    /// A colour per vertex, where the file gives it.
    pub vertex_colors: Vec<Option<[f32; 4]>>,
    /// The object's own colour.
    pub color: Option<[f32; 4]>,
    /// FRAMES: every frame's vertices (frame 0 included).
    pub frames: Vec<Vec<Vec4>>,
}

impl Piece {
    fn add_edge(&mut self, seen: &mut HashSet<(u32, u32)>, a: u32, b: u32) {
        self.add_colored_edge(seen, a, b, None);
    }

    /// Adds edge a–b once, coloured by `color`, or else by the mean of its ends' colours.
    fn add_colored_edge(
        &mut self,
        seen: &mut HashSet<(u32, u32)>,
        a: u32,
        b: u32,
        color: Option<[f32; 4]>,
    ) {
        if a != b && seen.insert((a.min(b), a.max(b))) {
            self.edges.push([a, b]);
            let end = |v: u32| self.vertex_colors.get(v as usize).copied().flatten();
            let mean = match (end(a), end(b)) {
                (Some(x), Some(y)) => Some(std::array::from_fn(|i| 0.5 * (x[i] + y[i]))),
                (x, y) => x.or(y),
            };
            self.edge_colors.push(color.or(mean));
        }
    }
}

/// How a vertex's coordinates are laid out.
#[derive(Clone, Copy, Debug)]
struct Layout {
    coords: usize,
    homogeneous: bool,
    /// The leading `4` read as 4D: tracked for the ambiguity check.
    four: bool,
}

fn layout(t: &mut Tokens<'_>, k: &Keyword, ctx: &mut Ctx<'_>) -> Result<Layout, OoglError> {
    if matches!(k.dim, Dim::Three | Dim::ZOnly) {
        ctx.note("3D data, placed at w = 0".into());
    }
    Ok(match k.dim {
        Dim::Three => Layout {
            coords: 3,
            homogeneous: false,
            four: false,
        },
        Dim::ZOnly => Layout {
            coords: 1,
            homogeneous: false,
            four: false,
        },
        Dim::Four => {
            let homogeneous = ctx.reading == Some(Reading::Homogeneous3D);
            ctx.four_seen = true;
            // Meshview's suffixes say 4D as plainly as its keyword does.
            let name = t.file().to_ascii_lowercase();
            if ![".4mesh", ".4off", ".4vect", ".meshc", ".4dot", ".4line"]
                .iter()
                .any(|s| name.ends_with(s))
            {
                ctx.four_unsuffixed = true;
            }
            Layout {
                coords: 4,
                homogeneous,
                four: !homogeneous,
            }
        }
        Dim::N { homogeneous } => {
            let line = t.line();
            let n = t.count("the dimension after the keyword")?;
            if !(1..=32).contains(&n) {
                return Err(OoglError::new(
                    t.file(),
                    line,
                    format!("dimension {n}: Hyperarc reads 1 to 32"),
                ));
            }
            if n > 4 {
                ctx.note(format!(
                    "{n}-dimensional data (Geomview's nX {n}: {n} coordinates, none of them \
                     homogeneous): showing the first four coordinates"
                ));
            } else if n < 4 {
                ctx.note(format!("{n}D data, placed at w = 0"));
            }
            Layout {
                coords: n + usize::from(homogeneous),
                homogeneous,
                four: false,
            }
        }
    })
}

/// Reads one vertex: coordinates, then normal, colours and texture as the keyword says.
fn vertex(
    t: &mut Tokens<'_>,
    k: &Keyword,
    lay: Layout,
    ctx: &mut Ctx<'_>,
    grid: (usize, usize),
) -> Result<(Vec4, Option<[f32; 4]>), OoglError> {
    let line = t.line();
    let mut c = t.numbers(lay.coords, "a vertex coordinate")?;
    if k.dim == Dim::ZOnly {
        c = vec![grid.0 as f32, grid.1 as f32, c[0]];
    }
    if lay.homogeneous {
        let d = c.pop().unwrap_or(1.0);
        if d == 0.0 {
            return Err(OoglError::new(
                t.file(),
                line,
                "a vertex at infinity (homogeneous divisor 0)",
            ));
        }
        for x in &mut c {
            *x /= d;
        }
    }
    let get = |i: usize| c.get(i).copied().unwrap_or(0.0);
    let v = Vec4::new(get(0), get(1), get(2), get(3));
    if lay.four {
        ctx.track_w(v.w);
    }
    if k.normals {
        let n = if lay.coords >= 4 { 4 } else { 3 };
        t.numbers(n, "a vertex normal")?;
    }
    let mut color = None;
    for i in 0..k.vertex_colors {
        let col = t.color("a vertex colour")?;
        if i == 0 {
            color = Some(col);
        }
    }
    if k.st {
        t.numbers(2, "texture coordinates")?;
    }
    if k.u_tex {
        t.numbers(3, "texture coordinates")?;
    }
    if !v.is_finite() {
        return Err(OoglError::new(t.file(), line, "a vertex is not finite"));
    }
    Ok((v, color))
}

fn object_colors(t: &mut Tokens<'_>, k: &Keyword) -> Result<Option<[f32; 4]>, OoglError> {
    let mut first = None;
    for i in 0..k.object_colors {
        let c = t.color("the object colour")?;
        if i == 0 {
            first = Some(c);
        }
    }
    Ok(first)
}

fn vertices(
    t: &mut Tokens<'_>,
    k: &Keyword,
    lay: Layout,
    ctx: &mut Ctx<'_>,
    n: usize,
    p: &mut Piece,
) -> Result<(), OoglError> {
    p.vertices.reserve(n.min(1 << 20));
    for _ in 0..n {
        let (v, c) = vertex(t, k, lay, ctx, (0, 0))?;
        p.vertices.push(v);
        p.vertex_colors.push(c);
    }
    Ok(())
}

/// `[U][C][C][N][Z][3|4][u][v][n]MESH[C][C]`: a grid of Nu × Nv vertices in v-major order;
/// faces are the grid's quads, edges its lines; `u`/`v` wrap.
pub fn mesh(t: &mut Tokens<'_>, k: &Keyword, ctx: &mut Ctx<'_>) -> Result<Piece, OoglError> {
    let mut p = Piece {
        color: object_colors(t, k)?,
        ..Piece::default()
    };
    let lay = layout(t, k, ctx)?;
    let (nu, nv) = (t.count("the mesh's Nu")?, t.count("the mesh's Nv")?);
    let total = nu
        .checked_mul(nv)
        .filter(|&n| n <= super::tokens::MAX_COUNT)
        .ok_or_else(|| t.error(format!("a {nu} × {nv} mesh is too large")))?;
    if total == 0 {
        return Err(t.error("the mesh has no vertices (Nu or Nv is 0)"));
    }
    for j in 0..nv {
        for i in 0..nu {
            let (v, c) = vertex(t, k, lay, ctx, (i, j))?;
            p.vertices.push(v);
            p.vertex_colors.push(c);
        }
    }
    let id = |i: usize, j: usize| (j % nv * nu + i % nu) as u32;
    let mut seen = HashSet::new();
    let (ui, vj) = (
        if k.wrap_u { nu } else { nu.saturating_sub(1) },
        if k.wrap_v { nv } else { nv.saturating_sub(1) },
    );
    for j in 0..nv {
        for i in 0..ui {
            p.add_edge(&mut seen, id(i, j), id(i + 1, j));
        }
    }
    for j in 0..vj {
        for i in 0..nu {
            p.add_edge(&mut seen, id(i, j), id(i, j + 1));
        }
    }
    for j in 0..vj {
        for i in 0..ui {
            let q = [id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)];
            // A wrapped 1- or 2-wide grid repeats corners; a quad needs three distinct.
            let distinct: HashSet<u32> = q.iter().copied().collect();
            if distinct.len() >= 3 {
                p.faces.push(q.to_vec());
                p.face_colors.push(None);
            }
        }
    }
    Ok(p)
}

/// `[ST][C][C][D][D][N][3|4][n]OFF[C][C]`: vertices, then polygons with optional colours
/// (Meshview's `D` prefixes, or Geomview's 3 or 4 numbers to the end of the line).
pub fn off(t: &mut Tokens<'_>, k: &Keyword, ctx: &mut Ctx<'_>) -> Result<Piece, OoglError> {
    let mut p = Piece {
        color: object_colors(t, k)?,
        ..Piece::default()
    };
    let lay = layout(t, k, ctx)?;
    let nvert = t.count("the vertex count")?;
    let nface = t.count("the face count")?;
    let _edges = t.count("the edge count")?;
    vertices(t, k, lay, ctx, nvert, &mut p)?;
    let mut seen = HashSet::new();
    for f in 0..nface {
        // Meshview's D colours and Geomview's trailing colour both end the face's line.
        let (idx, color) = index_list(t, nvert, &format!("face {f}"))?;
        for [a, b] in crate::mesh::face_edges(&idx) {
            p.add_edge(&mut seen, a, b);
        }
        if idx.len() >= 3 {
            p.faces.push(idx);
            p.face_colors.push(color);
        }
    }
    Ok(p)
}

/// `N v₀ … v_{N−1} [colour]`: a face's or polyline's vertex indices (each below `nvert`)
/// and the 3 or 4 colour numbers that may follow on the same line.
fn index_list(
    t: &mut Tokens<'_>,
    nvert: usize,
    what: &str,
) -> Result<(Vec<u32>, Option<[f32; 4]>), OoglError> {
    let line = t.line();
    let n = t.count(&format!("the vertex count of {what}"))?;
    let idx: Vec<u32> = (0..n)
        .map(|_| t.index(nvert, what))
        .collect::<Result<_, _>>()?;
    let nums: Vec<f32> = t
        .rest_of_line(line)
        .iter()
        .filter_map(|s| s.parse().ok())
        .collect();
    let color = if nums.len() >= 3 {
        let c = super::tokens::color_from(&nums[..nums.len().min(4)])
            .map_err(|why| OoglError::new(t.file(), line, format!("{what}: {why}")))?;
        Some(c)
    } else {
        None
    };
    Ok((idx, color))
}

/// `[C][4][n]SKEL`: vertices and polylines; a polyline of one vertex is a point.
pub fn skel(t: &mut Tokens<'_>, k: &Keyword, ctx: &mut Ctx<'_>) -> Result<Piece, OoglError> {
    let mut p = Piece::default();
    let lay = layout(t, k, ctx)?;
    let nvert = t.count("the vertex count")?;
    let nlines = t.count("the polyline count")?;
    vertices(t, k, lay, ctx, nvert, &mut p)?;
    let mut seen = HashSet::new();
    for l in 0..nlines {
        let (idx, color) = index_list(t, nvert, &format!("polyline {l}"))?;
        for w in idx.windows(2) {
            p.add_colored_edge(&mut seen, w[0], w[1], color);
        }
    }
    Ok(p)
}

/// `[C][4][n]VECT`: Geomview's polylines: counts, vertices, colours.
pub fn vect(t: &mut Tokens<'_>, k: &Keyword, ctx: &mut Ctx<'_>) -> Result<Piece, OoglError> {
    let mut p = Piece::default();
    let lay = layout(t, k, ctx)?;
    let nlines = t.count("the polyline count")?;
    let nvert = t.count("the vertex count")?;
    let ncolors = t.count("the colour count")?;
    let mut lens = Vec::with_capacity(nlines.min(1 << 20));
    for _ in 0..nlines {
        let (line, tok) = t.next("a polyline's vertex count")?;
        let n: i64 = tok.parse().map_err(|_| {
            OoglError::new(
                t.file(),
                line,
                format!("expected a vertex count, found {tok:?}"),
            )
        })?;
        lens.push(n);
    }
    let mut ncs = Vec::with_capacity(nlines.min(1 << 20));
    for _ in 0..nlines {
        ncs.push(t.count("a polyline's colour count")?);
    }
    let sum: u64 = lens.iter().map(|n| n.unsigned_abs()).sum();
    if sum != nvert as u64 {
        return Err(t.error(format!(
            "the polylines have {sum} vertices in all, but the header says {nvert}"
        )));
    }
    let plain = Keyword {
        vertex_colors: 0,
        ..*k
    };
    vertices(t, &plain, lay, ctx, nvert, &mut p)?;
    let colors: Vec<[f32; 4]> = (0..ncolors)
        .map(|_| t.color("a colour"))
        .collect::<Result<_, _>>()?;
    let mut seen = HashSet::new();
    let (mut at, mut next_color) = (0u32, 0usize);
    // Geomview: a polyline with no colour of its own takes the previous one's.
    let mut color = None;
    for (n, nc) in lens.into_iter().zip(ncs) {
        if nc > 0 {
            color = colors.get(next_color).copied();
            next_color += nc;
        }
        let len = n.unsigned_abs() as u32;
        for i in 1..len {
            p.add_colored_edge(&mut seen, at + i - 1, at + i, color);
        }
        if n < 0 && len > 2 {
            p.add_colored_edge(&mut seen, at + len - 1, at, color);
        }
        at += len;
    }
    Ok(p)
}

/// Meshview's `[S][C][3|4]DOT[C]` (points) and `LINE`, `LINE_STRIP`, `LINE_LOOP`.
pub fn dots_and_lines(
    t: &mut Tokens<'_>,
    k: &Keyword,
    ctx: &mut Ctx<'_>,
) -> Result<Piece, OoglError> {
    let mut p = Piece {
        color: object_colors(t, k)?,
        ..Piece::default()
    };
    if k.size {
        t.number("the size")?;
    }
    let lay = layout(t, k, ctx)?;
    let nvert = t.count("the vertex count")?;
    let nlines = if k.base == Base::Dot {
        0
    } else {
        t.count("the line count")?
    };
    vertices(t, k, lay, ctx, nvert, &mut p)?;
    let mut seen = HashSet::new();
    let n = nvert as u32;
    match k.base {
        Base::Line => {
            for l in 0..nlines {
                let what = format!("line {l}");
                let a = t.index(nvert, &what)?;
                let b = t.index(nvert, &what)?;
                p.add_edge(&mut seen, a, b);
            }
        }
        Base::LineStrip | Base::LineLoop => {
            for i in 1..n {
                p.add_edge(&mut seen, i - 1, i);
            }
            if k.base == Base::LineLoop && n > 2 {
                p.add_edge(&mut seen, n - 1, 0);
            }
        }
        _ => {}
    }
    Ok(p)
}
