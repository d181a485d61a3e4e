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
                        bad(
                            l,
                            format!(
                                "cell type {word:?} is not one of the {} types named above (0 to {})",
                                names.len(),
                                names.len().saturating_sub(1)
                            ),
                        )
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
