//! The library panel's plain state: the forms, what is known of each so far, and the
//! filter being typed. Facts are made a few at a time, so opening the library never
//! stalls a frame.

use crate::mesh::LibraryEntry;

/// What the library shows of a form once it is built.
#[derive(Clone, Debug, PartialEq)]
pub struct LibraryFacts {
    /// Vertices, edges, faces and cells.
    pub counts: [usize; 4],
    /// Its cell types, as "n × name", joined.
    pub cells: String,
    /// Its density, for a star polytope whose density is known.
    pub star_density: Option<u32>,
    /// Its edges in a general view, as segments in a −1..1 square (y up).
    pub thumbnail: Vec<[f32; 4]>,
}

/// The library's forms and facts.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LibraryView {
    /// Every form, in family order.
    pub entries: Vec<LibraryEntry>,
    /// Each form's facts, or why it could not be built; `None` until made.
    pub facts: Vec<Option<Result<LibraryFacts, String>>>,
    /// Only forms matching this are listed.
    pub filter: String,
}

impl LibraryView {
    /// The whole library, nothing built yet.
    #[must_use]
    pub fn new() -> Self {
        let entries = crate::mesh::library();
        let facts = vec![None; entries.len()];
        Self {
            entries,
            facts,
            filter: String::new(),
        }
    }

    /// Builds the facts of up to `budget` listed forms that lack them; true while some
    /// listed form still does.
    pub fn fill(&mut self, budget: usize) -> bool {
        let mut made = 0;
        for (e, f) in self.entries.iter().zip(self.facts.iter_mut()) {
            if f.is_some() || !crate::mesh::library_matches(e, &self.filter) {
                continue;
            }
            if made == budget {
                return true;
            }
            *f = Some(facts_of(&e.name));
            made += 1;
        }
        false
    }
}

fn facts_of(name: &str) -> Result<LibraryFacts, String> {
    let m = crate::mesh::builtin(name).map_err(|e| e.to_string())?;
    let cells = m
        .cell_type_names()
        .iter()
        .enumerate()
        .map(|(t, n)| {
            let count = (0..m.cells().len())
                .filter(|&c| m.cell_type(c) as usize == t)
                .count();
            format!("{count} × {n}")
        })
        .collect::<Vec<_>>()
        .join(", ");
    Ok(LibraryFacts {
        counts: [
            m.vertices().len(),
            m.edges().len(),
            m.faces().len(),
            m.cells().len(),
        ],
        cells,
        thumbnail: crate::scene::thumbnail::thumbnail(&m),
        star_density: crate::mesh::diagram_of(name)
            .filter(crate::mesh::Diagram::is_star)
            .and_then(|d| crate::mesh::density(&d)),
    })
}
