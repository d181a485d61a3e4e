//! The ten Schläfli–Hess regular star polychora, by name, Bowers's short name and
//! Schläfli symbol, with their densities; and the reading of Schläfli symbols such as
//! `{5/2,5,3}` as the linear diagram `x5/2o5o3o`.

use super::names::NamedMesh;
use super::{Diagram, MeshError};

/// A regular star polychoron: its name, aliases (Bowers's short name and Schläfli symbol),
/// diagram and density (how many times its cells wind round the centre).
#[derive(Clone, Copy, Debug)]
pub struct StarPolychoron {
    /// Its name and diagram, as the other named meshes have.
    pub mesh: NamedMesh,
    /// The density, from Coxeter's *Regular Polytopes*, table IV.
    pub density: u32,
}

const fn star(
    name: &'static str,
    aliases: &'static [&'static str],
    diagram: &'static str,
    density: u32,
) -> StarPolychoron {
    StarPolychoron {
        mesh: NamedMesh {
            name,
            aliases,
            diagram,
        },
        density,
    }
}

/// The ten, in the order of Coxeter's table.
pub const STAR_POLYCHORA: [StarPolychoron; 10] = [
    star(
        "icosahedral-120-cell",
        &["fix", "{3,5,5/2}"],
        "x3o5o5/2o",
        4,
    ),
    star(
        "small-stellated-120-cell",
        &["sishi", "{5/2,5,3}"],
        "x5/2o5o3o",
        4,
    ),
    star("great-120-cell", &["gohi", "{5,5/2,5}"], "x5o5/2o5o", 6),
    star("grand-120-cell", &["gahi", "{5,3,5/2}"], "x5o3o5/2o", 20),
    star(
        "great-stellated-120-cell",
        &["gishi", "{5/2,3,5}"],
        "x5/2o3o5o",
        20,
    ),
    star(
        "grand-stellated-120-cell",
        &["gashi", "{5/2,5,5/2}"],
        "x5/2o5o5/2o",
        66,
    ),
    star(
        "great-grand-120-cell",
        &["gaghi", "{5,5/2,3}"],
        "x5o5/2o3o",
        76,
    ),
    star(
        "great-icosahedral-120-cell",
        &["gofix", "{3,5/2,5}"],
        "x3o5/2o5o",
        76,
    ),
    star("grand-600-cell", &["gax", "{3,3,5/2}"], "x3o3o5/2o", 191),
    star(
        "great-grand-stellated-120-cell",
        &["gogishi", "{5/2,3,3}"],
        "x5/2o3o3o",
        191,
    ),
];

/// The star polychoron `lower` (lower case, spaces removed) names, by its name or an alias.
#[must_use]
pub fn star_polychoron(lower: &str) -> Option<&'static StarPolychoron> {
    STAR_POLYCHORA
        .iter()
        .find(|s| s.mesh.name == lower || s.mesh.aliases.contains(&lower))
}

/// The density of the polytope of `diagram`, where it is known: 1 for a convex
/// (non-star) diagram, the table's value for a regular star polychoron in either
/// direction, `None` for the other star forms.
#[must_use]
pub fn density(diagram: &Diagram) -> Option<u32> {
    if !diagram.is_star() {
        return Some(1);
    }
    STAR_POLYCHORA.iter().find_map(|s| {
        let d = Diagram::parse(s.mesh.diagram).ok()?;
        diagram.same_polytope(&d).then_some(s.density)
    })
}

/// Reads a Schläfli symbol `{p,q,r}` (any of them may be a star mark such as `5/2`) as
/// the diagram text `xpoqoro`; `None` when `compact` (spaces removed) is not in braces.
pub fn schlafli_diagram(compact: &str) -> Option<Result<String, MeshError>> {
    let inner = compact.strip_prefix('{')?;
    let bad = |why: &str| MeshError::BadDiagram {
        text: compact.to_owned(),
        why: why.to_owned(),
    };
    let Some(inner) = inner.strip_suffix('}') else {
        return Some(Err(bad("a Schläfli symbol ends with }, as in {5/2,5,3}")));
    };
    let marks: Vec<&str> = inner.split(',').collect();
    if marks.len() != 3 {
        return Some(Err(bad(
            "a 4D Schläfli symbol has three entries, as in {4,3,3} or {5/2,5,3}",
        )));
    }
    let well_formed = |m: &str| {
        let mut parts = m.split('/');
        let digit =
            |p: Option<&str>| p.is_some_and(|p| p.len() == 1 && p.as_bytes()[0].is_ascii_digit());
        let p = parts.next();
        let q = parts.next();
        digit(p) && (q.is_none() || digit(q)) && parts.next().is_none()
    };
    if let Some(m) = marks.iter().find(|m| !well_formed(m)) {
        return Some(Err(bad(&format!(
            "{m:?} is not a mark: use 3, 4, 5 or a star mark such as 5/2"
        ))));
    }
    Some(Ok(format!("x{}o{}o{}o", marks[0], marks[1], marks[2])))
}
