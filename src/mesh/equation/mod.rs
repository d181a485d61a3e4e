//! Objects typed as equations, beside names, diagrams and products:
//!
//! - `surface: u in [A, B], v in [C, D]; (X, Y, Z, W) [@ NxM]`: a parametric surface, its
//!   seam welded where a periodic parameter meets itself;
//! - `curve: t in [A, B]; (X, Y, Z, W) [@ N]`: a parametric curve;
//! - `complex: F [in R] [@ N]`: the graph (Re z, Im z, Re F, Im F) of a complex function
//!   over |Re z|, |Im z| ≤ R, the grid cells at poles left out;
//! - `fermat:N [@ M]`: Hanson's Fermat surface z₁ⁿ + z₂ⁿ = 1 (`fermat`);
//! - `implicit: F in [A, B]^4 [@ N]`, or a named shape (`implicit: glome`): the closed
//!   3-manifold of tetrahedra where F(x, y, z, w) = 0 (`implicit`).
//!
//! Bounds are formulas too (`2*pi`). Sizes are checked before anything is allocated.

mod expr;
mod fermat;
mod implicit;
mod shapes;
mod tet_faces;

pub use expr::{ExprError, Formula};

use std::collections::HashMap;

use glam::Vec4;

use super::{Mesh4, MeshError};
use expr::C;

/// The most grid points an equation may make.
pub const MAX_POINTS: usize = 1_000_000;

/// Seam points this near each other are one vertex.
const WELD: f64 = 1e-9;

/// Grid cells of a complex graph whose value is larger than this are left out (a pole).
const HUGE: f64 = 1e3;

/// Does `text` start as an equation does?
#[must_use]
pub fn is_equation(text: &str) -> bool {
    let t = text.trim_start().to_ascii_lowercase();
    ["surface:", "curve:", "complex:", "fermat:", "implicit:"]
        .iter()
        .any(|p| t.starts_with(p))
}

fn bad(text: impl Into<String>) -> MeshError {
    MeshError::BadParameters(text.into())
}

fn from_expr(e: ExprError) -> MeshError {
    bad(e.to_string())
}

/// Grid samples (weighted by the work each costs) above which the window builds an object
/// on a worker rather than in the frame that asked for it.
const LARGE_WORK: usize = 300_000;

/// Whether `text` is an equation big enough to build off the window's thread: its grid,
/// as written or by default, and for implicit objects the 24 pentatopes a cube.
#[must_use]
pub fn is_large(text: &str) -> bool {
    if !is_equation(text) {
        return false;
    }
    let Some((kind, rest)) = text.trim().split_once(':') else {
        return false;
    };
    let Ok((_, res)) = resolution(rest) else {
        return false;
    };
    let res = res.unwrap_or_default();
    let first = res.first().copied();
    let work = match kind.trim().to_ascii_lowercase().as_str() {
        "surface" => {
            let n = first.unwrap_or(48);
            n.saturating_mul(res.get(1).copied().unwrap_or(n))
        }
        "curve" => first.unwrap_or(256),
        "complex" => first.unwrap_or(64).saturating_pow(2),
        "fermat" => first.unwrap_or(16).saturating_pow(2).saturating_mul(144),
        "implicit" => first.unwrap_or(10).saturating_pow(4).saturating_mul(24),
        _ => 0,
    };
    work > LARGE_WORK
}

/// Builds the object `text` describes.
pub fn build(text: &str) -> Result<Mesh4, MeshError> {
    build_with_progress(text, &|_| {})
}

/// [`build`], telling `progress` how far it is (0 to 1) as it goes: implicit grids, the
/// slow kind, say it slice by slice.
pub fn build_with_progress(
    text: &str,
    progress: &(dyn Fn(f32) + Sync),
) -> Result<Mesh4, MeshError> {
    let made = read(text, Some(progress))?.ok_or_else(|| bad("nothing was built"));
    progress(1.0);
    made
}

/// Checks `text` as [`build`] would, without making its grid (the mesh field checks each
/// keystroke).
pub fn check(text: &str) -> Result<(), MeshError> {
    read(text, None).map(drop)
}

/// Reads `text`, and builds it when `make` is given (its progress goes there).
fn read(text: &str, make: Option<&(dyn Fn(f32) + Sync)>) -> Result<Option<Mesh4>, MeshError> {
    let progress = make.unwrap_or(&|_| {});
    let make = make.is_some();
    let t = text.trim();
    let (kind, rest) = t
        .split_once(':')
        .ok_or_else(|| bad("an equation starts with surface:, curve: or complex:"))?;
    match kind.trim().to_ascii_lowercase().as_str() {
        "surface" => surface(t, rest, make),
        "curve" => curve(t, rest, make),
        "complex" => complex(t, rest, make),
        "fermat" => fermat_surface(rest, make),
        "implicit" => implicit_object(t, rest, make, progress),
        other => Err(bad(format!("unknown kind of equation {other:?}"))),
    }
}

/// A constant formula's real value (a bound: `2*pi`).
fn constant(text: &str) -> Result<f64, MeshError> {
    let v = Formula::parse(text.trim(), &[])
        .map_err(from_expr)?
        .eval(&[]);
    if v.re.is_finite() && v.im == 0.0 {
        Ok(v.re)
    } else {
        Err(bad(format!(
            "the bound {:?} is not a real number",
            text.trim()
        )))
    }
}

/// `name in [A, B]`: the parameter's name and range, which must not be empty or reversed.
fn domain(text: &str) -> Result<(String, f64, f64), MeshError> {
    let (name, range) = text.split_once(" in ").ok_or_else(|| {
        bad(format!(
            "a parameter reads `u in [A, B]`, not {:?}",
            text.trim()
        ))
    })?;
    let range = range.trim();
    let inner = range
        .strip_prefix('[')
        .and_then(|r| r.strip_suffix(']'))
        .ok_or_else(|| bad(format!("the range {range:?} reads [A, B]")))?;
    let (a, b) = inner
        .split_once(',')
        .ok_or_else(|| bad(format!("the range {range:?} reads [A, B]")))?;
    let (a, b) = (constant(a)?, constant(b)?);
    if a >= b {
        return Err(bad(format!(
            "the range of {} is empty or reversed ({a} to {b}): it needs A < B",
            name.trim()
        )));
    }
    Ok((name.trim().to_owned(), a, b))
}

/// Splits `text` at its top-level commas (not those inside brackets).
fn top_level(text: &str) -> Vec<&str> {
    let mut out = Vec::new();
    let (mut depth, mut start) = (0i32, 0);
    for (i, c) in text.char_indices() {
        match c {
            '(' | '[' => depth += 1,
            ')' | ']' => depth -= 1,
            ',' if depth == 0 => {
                out.push(&text[start..i]);
                start = i + 1;
            }
            _ => {}
        }
    }
    out.push(&text[start..]);
    out
}

/// `text @ RES`: the text and the resolution's numbers, if given.
fn resolution(text: &str) -> Result<(&str, Option<Vec<usize>>), MeshError> {
    let Some((body, res)) = text.rsplit_once('@') else {
        return Ok((text, None));
    };
    let numbers = res
        .trim()
        .split(['x', '×'])
        .map(|n| {
            n.trim()
                .parse::<usize>()
                .map_err(|_| bad(format!("the resolution {:?} reads N or NxM", res.trim())))
        })
        .collect::<Result<Vec<_>, _>>()?;
    if numbers.contains(&0) {
        return Err(bad("a resolution of 0 makes nothing: give 1 or more"));
    }
    Ok((body, Some(numbers)))
}

/// `(X, Y, Z, W)`: four formulas in `vars`.
fn point_formulas(text: &str, vars: &[&str]) -> Result<[Formula; 4], MeshError> {
    let t = text.trim();
    let inner = t
        .strip_prefix('(')
        .and_then(|r| r.strip_suffix(')'))
        .ok_or_else(|| bad(format!("the point reads (X, Y, Z, W), not {t:?}")))?;
    let parts = top_level(inner);
    let [x, y, z, w] = parts.as_slice() else {
        return Err(bad(format!(
            "the point has {} coordinates: a 4D point needs 4, (X, Y, Z, W)",
            parts.len()
        )));
    };
    let f = |s: &str| Formula::parse(s.trim(), vars).map_err(from_expr);
    Ok([f(x)?, f(y)?, f(z)?, f(w)?])
}

/// Refuses a grid of more than [`MAX_POINTS`] before it is made.
fn check_points(n: usize, m: usize) -> Result<(), MeshError> {
    match n
        .checked_add(1)
        .zip(m.checked_add(1))
        .and_then(|(a, b)| a.checked_mul(b))
    {
        Some(p) if p <= MAX_POINTS => Ok(()),
        // A curve is the grid with one row: named by its own count.
        _ if m == 0 => Err(bad(format!(
            "a curve of {n} segments is too long: at most {} segments",
            MAX_POINTS - 1
        ))),
        _ => Err(bad(format!(
            "a {n}×{m} grid is too large: at most {MAX_POINTS} points"
        ))),
    }
}

/// Welds points within [`WELD`]: the vertex index of each point.
#[derive(Default)]
struct Welder {
    vertices: Vec<Vec4>,
    keys: HashMap<[i64; 4], u32>,
}

/// The largest coordinate a typed point may have. Farther points are left out, as poles
/// are: the surface goes off toward infinity there. Beyond it the weld's keys would
/// saturate (distinct points would be welded), and a little farther the mesh's 32-bit
/// squares overflow, which refused the whole object naming a "vertex 1" the user never
/// saw.
const FARTHEST: f64 = 1e9;

impl Welder {
    fn add(&mut self, p: [f64; 4]) -> Option<u32> {
        if p.iter().any(|c| !c.is_finite() || c.abs() > FARTHEST) {
            return None;
        }
        let key = p.map(|c| (c / WELD).round() as i64);
        let next = u32::try_from(self.vertices.len()).ok()?;
        Some(*self.keys.entry(key).or_insert_with(|| {
            self.vertices.push(Vec4::new(
                p[0] as f32,
                p[1] as f32,
                p[2] as f32,
                p[3] as f32,
            ));
            next
        }))
    }
}

/// The edges of `faces`' boundaries, each once.
fn face_edges(faces: &[Vec<u32>]) -> Vec<[u32; 2]> {
    let mut edges: Vec<[u32; 2]> = faces
        .iter()
        .flat_map(|f| {
            (0..f.len()).map(move |i| {
                let (a, b) = (f[i], f[(i + 1) % f.len()]);
                [a.min(b), a.max(b)]
            })
        })
        .collect();
    edges.sort_unstable();
    edges.dedup();
    edges
}

/// A quad's distinct corners in order, or nothing when fewer than three are left (a pole).
fn polygon(corners: [Option<u32>; 4]) -> Option<Vec<u32>> {
    let mut f: Vec<u32> = Vec::with_capacity(4);
    for c in corners {
        let c = c?;
        if f.last() != Some(&c) {
            f.push(c);
        }
    }
    if f.len() > 1 && f.first() == f.last() {
        f.pop();
    }
    (f.len() >= 3).then_some(f)
}

fn surface(name: &str, rest: &str, make: bool) -> Result<Option<Mesh4>, MeshError> {
    let (params, point) = rest
        .split_once(';')
        .ok_or_else(|| bad("a surface reads `surface: u in [A, B], v in [C, D]; (X, Y, Z, W)`"))?;
    let (point, res) = resolution(point)?;
    let ranges = top_level(params);
    let [(u, u0, u1), (v, v0, v1)] = match ranges.as_slice() {
        [a, b] => [domain(a)?, domain(b)?],
        _ => {
            return Err(bad(
                "a surface has two parameters: u in [A, B], v in [C, D]",
            ));
        }
    };
    let (n, m) = match res.as_deref() {
        None => (48, 48),
        Some([n]) => (*n, *n),
        Some([n, m]) => (*n, *m),
        Some(_) => return Err(bad("a surface's resolution reads NxM")),
    };
    check_points(n, m)?;
    let f = point_formulas(point, &[u.as_str(), v.as_str()])?;
    if !make {
        return Ok(None);
    }
    let mut weld = Welder::default();
    let mut ids = Vec::with_capacity((n + 1) * (m + 1));
    for i in 0..=n {
        for j in 0..=m {
            let a = C::new(u0 + (u1 - u0) * i as f64 / n as f64, 0.0);
            let b = C::new(v0 + (v1 - v0) * j as f64 / m as f64, 0.0);
            let p = f.each_ref().map(|c| c.eval(&[a, b]).re);
            ids.push(weld.add(p));
        }
    }
    let at = |i: usize, j: usize| ids[i * (m + 1) + j];
    let mut faces = Vec::new();
    for i in 0..n {
        for j in 0..m {
            if let Some(face) = polygon([at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)]) {
                faces.push(face);
            }
        }
    }
    let edges = face_edges(&faces);
    finish(name, weld, edges, faces).map(Some)
}

fn curve(name: &str, rest: &str, make: bool) -> Result<Option<Mesh4>, MeshError> {
    let (param, point) = rest
        .split_once(';')
        .ok_or_else(|| bad("a curve reads `curve: t in [A, B]; (X, Y, Z, W)`"))?;
    let (point, res) = resolution(point)?;
    let (t, t0, t1) = domain(param)?;
    let n = match res.as_deref() {
        None => 256,
        Some([n]) => *n,
        Some(_) => return Err(bad("a curve's resolution reads N")),
    };
    check_points(n, 0)?;
    let f = point_formulas(point, &[t.as_str()])?;
    if !make {
        return Ok(None);
    }
    let mut weld = Welder::default();
    let ids: Vec<Option<u32>> = (0..=n)
        .map(|i| {
            let a = C::new(t0 + (t1 - t0) * i as f64 / n as f64, 0.0);
            weld.add(f.each_ref().map(|c| c.eval(&[a]).re))
        })
        .collect();
    let mut edges: Vec<[u32; 2]> = ids
        .windows(2)
        .filter_map(|w| match (w[0], w[1]) {
            (Some(a), Some(b)) if a != b => Some([a.min(b), a.max(b)]),
            _ => None,
        })
        .collect();
    edges.sort_unstable();
    edges.dedup();
    finish(name, weld, edges, Vec::new()).map(Some)
}

fn complex(name: &str, rest: &str, make: bool) -> Result<Option<Mesh4>, MeshError> {
    let (body, res) = resolution(rest)?;
    let (formula, radius) = match body.rsplit_once(" in ") {
        Some((f, r)) => (f, constant(r)?),
        None => (body, 1.5),
    };
    if !(radius > 0.0 && radius.is_finite()) {
        return Err(bad(format!(
            "the square's half side R = {radius} must be above 0"
        )));
    }
    let n = match res.as_deref() {
        None => 64,
        Some([n]) => *n,
        Some(_) => return Err(bad("a complex graph's resolution reads N")),
    };
    check_points(n, n)?;
    let f = Formula::parse(formula.trim(), &["z"]).map_err(from_expr)?;
    if !make {
        return Ok(None);
    }
    let mut weld = Welder::default();
    let mut ids = Vec::with_capacity((n + 1) * (n + 1));
    for i in 0..=n {
        for j in 0..=n {
            let z = C::new(
                -radius + 2.0 * radius * i as f64 / n as f64,
                -radius + 2.0 * radius * j as f64 / n as f64,
            );
            let w = f.eval(&[z]);
            // A pole: no vertex, so the grid cells around it are left out.
            let ok = w.re.is_finite() && w.im.is_finite() && w.norm() <= HUGE;
            ids.push(if ok {
                weld.add([z.re, z.im, w.re, w.im])
            } else {
                None
            });
        }
    }
    let at = |i: usize, j: usize| ids[i * (n + 1) + j];
    let mut faces = Vec::new();
    for i in 0..n {
        for j in 0..n {
            if let Some(face) = polygon([at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)]) {
                faces.push(face);
            }
        }
    }
    let edges = face_edges(&faces);
    finish(name, weld, edges, faces).map(Some)
}

/// `implicit: F in [A, B]^4 [@ N]` or `implicit: NAME[(SIZES)] [in …] [@ N]`: N⁴ grid
/// cubes (10 by default).
fn implicit_object(
    name: &str,
    rest: &str,
    make: bool,
    progress: &(dyn Fn(f32) + Sync),
) -> Result<Option<Mesh4>, MeshError> {
    let (body, res) = resolution(rest)?;
    let (formula, range) = match body.rsplit_once(" in ") {
        Some((f, r)) => (f.trim(), Some(r.trim())),
        None => (body.trim(), None),
    };
    let (formula, half) = match shapes::shape(formula)? {
        Some((shape, sizes)) => (shape.formula(&sizes), shape.half_side(&sizes)),
        None => (formula.to_owned(), 1.5),
    };
    let (lo, hi) = match range {
        None => (-half, half),
        Some(r) => {
            let inner = r
                .strip_suffix("^4")
                .ok_or_else(|| bad(format!("an implicit domain reads [A, B]^4, not {r:?}")))?;
            let (_, a, b) = domain(&format!("x in {}", inner.trim()))?;
            (a, b)
        }
    };
    // 10⁴ cubes make some 60,000 tetrahedra for the glome: what a software rasteriser
    // still turns.
    let n = match res.as_deref() {
        None => 10,
        Some([n]) => *n,
        Some(_) => return Err(bad("an implicit object's resolution reads N")),
    };
    if n == 0 || n > implicit::MAX_GRID {
        return Err(bad(format!(
            "an implicit grid of {n}⁴ is out of range: 1 to {} cubes a side",
            implicit::MAX_GRID
        )));
    }
    let f = Formula::parse(&formula, &["x", "y", "z", "w"]).map_err(from_expr)?;
    if !make {
        return Ok(None);
    }
    implicit::implicit(&super::shown_name(name), &f, [lo, hi], n, progress).map(Some)
}

/// `fermat:N [@ M]`: Hanson's Fermat surface, M × M a patch (16 by default).
fn fermat_surface(rest: &str, make: bool) -> Result<Option<Mesh4>, MeshError> {
    let (body, res) = resolution(rest)?;
    let n: u32 = body.trim().parse().map_err(|_| {
        bad(format!(
            "fermat:N takes a whole number N, not {:?}",
            body.trim()
        ))
    })?;
    let m = match res.as_deref() {
        None => 16,
        Some([m]) => *m,
        Some(_) => return Err(bad("a Fermat surface's resolution reads M")),
    };
    if !make {
        return (2..=fermat::MAX_N)
            .contains(&n)
            .then_some(None)
            .ok_or_else(|| bad(format!("fermat:{n}: n is 2 to {}", fermat::MAX_N)));
    }
    fermat::fermat(n, m).map(Some)
}

/// The mesh of the vertices the faces and edges use, renumbered compactly.
fn finish(
    name: &str,
    weld: Welder,
    edges: Vec<[u32; 2]>,
    faces: Vec<Vec<u32>>,
) -> Result<Mesh4, MeshError> {
    let mut used = vec![u32::MAX; weld.vertices.len()];
    let mut vertices = Vec::new();
    let mut keep = |i: u32| -> u32 {
        let slot = &mut used[i as usize];
        if *slot == u32::MAX {
            *slot = vertices.len() as u32;
            vertices.push(weld.vertices[i as usize]);
        }
        *slot
    };
    let faces: Vec<Vec<u32>> = faces
        .into_iter()
        .map(|f| f.into_iter().map(&mut keep).collect())
        .collect();
    let edges: Vec<[u32; 2]> = edges.into_iter().map(|[a, b]| [keep(a), keep(b)]).collect();
    if vertices.is_empty() {
        return Err(bad(format!(
            "{} has nothing to draw: no finite point in its domain (coordinates within \
             ±1e9), or none that makes an edge or a face",
            super::shown_name(name)
        )));
    }
    Mesh4::new(super::shown_name(name), vertices, edges, faces, Vec::new())
}
