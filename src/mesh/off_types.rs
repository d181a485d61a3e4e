//! Cell types in a 4OFF file. Stella4D's format has no field for them, so Hyperarc writes
//! them as comments that other readers skip: a name for each type, then each cell's type
//! in cell order.
//!
//! ```text
//! # cell-type 0 x5/2o5o
//! # cell-type 1 x2o3x
//! # cell-types 0 0 1 1 1 …
//! ```

use std::fmt::Write as _;

use super::Mesh4;
use super::off::OffError;

const TYPE: &str = "# cell-type ";
const TYPES: &str = "# cell-types ";
/// Marks a star polytope, whose cells pass through one another.
pub const SELF_INTERSECTING: &str = "# self-intersecting";
/// Cell types per `# cell-types` line, so no line grows without bound.
const PER_LINE: usize = 40;

/// The comment lines naming `mesh`'s cell types and each cell's type; empty when the
/// mesh has none.
#[must_use]
pub fn cell_type_comments(mesh: &Mesh4) -> String {
    let mut out = String::new();
    if mesh.cell_type_names().is_empty() {
        return out;
    }
    for (t, name) in mesh.cell_type_names().iter().enumerate() {
        let _ = writeln!(out, "{TYPE}{t} {}", name.replace(['\n', '\r'], " "));
    }
    let types: Vec<u32> = (0..mesh.cells().len()).map(|c| mesh.cell_type(c)).collect();
    for chunk in types.chunks(PER_LINE) {
        let list: Vec<String> = chunk.iter().map(u32::to_string).collect();
        let _ = writeln!(out, "{TYPES}{}", list.join(" "));
    }
    out
}

/// Checks named cell types against the geometry: each name must be one Hyperarc knows
/// (see [`super::cell_shape`]) and every cell of the type must have its shape.
pub fn check_cell_types(mesh: &Mesh4, types: &[u32], names: &[String]) -> Result<(), OffError> {
    let promises: Vec<_> = names
        .iter()
        .enumerate()
        .map(|(t, name)| {
            super::cell_shape::promised(name).ok_or_else(|| {
                bad(
                    0,
                    format!(
                        "cell type {t} is named {name:?}, which is no cell name Hyperarc knows (a \
                         rank-3 diagram such as x3x3o, a Platonic solid, or an n-gonal prism or \
                         antiprism)"
                    ),
                )
            })
        })
        .collect::<Result<_, _>>()?;
    for (c, &t) in types.iter().enumerate() {
        let faces = mesh.cells()[c]
            .iter()
            .map(|&f| mesh.faces()[f as usize].as_slice());
        let shape = super::cell_shape::CellShape::of(faces);
        let promise: &super::cell_shape::Promise = &promises[t as usize];
        if !promise.kept_by(&shape) {
            return Err(bad(
                0,
                format!(
                    "cell {c} is typed {t} ({}), which has {promise}, but the cell has {shape}",
                    names[t as usize]
                ),
            ));
        }
    }
    Ok(())
}

/// Each cell's type, and the types' names.
pub type CellTypes = (Vec<u32>, Vec<String>);

fn bad(line: usize, message: String) -> OffError {
    OffError { line, message }
}

/// The cell types written by [`cell_type_comments`], checked against the `cells` the
/// file has; `None` when it has no such comments.
pub fn read_cell_types(text: &str, cells: usize) -> Result<Option<CellTypes>, OffError> {
    let mut names: Vec<String> = Vec::new();
    let mut types: Vec<u32> = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let l = i + 1;
        if let Some(rest) = line.strip_prefix(TYPE) {
            let (t, name) = rest.trim().split_once(' ').unwrap_or((rest.trim(), ""));
            if t.parse::<usize>().ok() != Some(names.len()) {
                return Err(bad(
                    l,
                    format!(
                        "cell type {t:?}: the types are numbered 0, 1, … in order, so {} was \
                         expected",
                        names.len()
                    ),
                ));
            }
            names.push(name.trim().to_owned());
        } else if let Some(rest) = line.strip_prefix(TYPES) {
            for word in rest.split_whitespace() {
                let t = word
                    .parse::<u32>()
                    .ok()
                    .filter(|&t| (t as usize) < names.len())
                    .ok_or_else(|| {
                        let named = match names.len() {
                            0 => "no cell type is named above it (# cell-type 0 NAME)".to_owned(),
                            1 => "only type 0 is named above it".to_owned(),
                            n => format!("the types named above it are 0 to {}", n - 1),
                        };
                        bad(l, format!("cell type {word:?} is not named: {named}"))
                    })?;
                if types.len() == cells {
                    return Err(bad(l, format!("more cell types than the {cells} cells")));
                }
                types.push(t);
            }
        }
    }
    if names.is_empty() && types.is_empty() {
        return Ok(None);
    }
    if types.len() != cells {
        return Err(bad(
            0,
            format!(
                "the file gives {} cell types for {cells} cells",
                types.len()
            ),
        ));
    }
    Ok(Some((types, names)))
}
