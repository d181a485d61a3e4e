//! Reading a mesh file's text whatever its format: the one place that tells Stella4D's and
//! Miratope's 4OFF (with cells), Geomview's nOFF and the OOGL family apart.

use super::off::{OffError, parse_off4};
use super::oogl::{Base, Dim, OoglError, OoglMesh, Reading, Resolve, first_keyword, parse_oogl};

/// Why a mesh file could not be read.
#[derive(Debug, thiserror::Error)]
pub enum ReadError {
    /// A malformed 4OFF or nOFF file.
    // Not named `source`: thiserror would make it the error's cause as well, and a chain
    // printer (anyhow's `{:#}`) would then print it twice.
    #[error("{file}: {problem}")]
    Off {
        /// The file.
        file: String,
        /// What was wrong.
        problem: OffError,
    },
    /// A malformed OOGL file (the error names the file and line).
    #[error(transparent)]
    Oogl(#[from] OoglError),
}

/// Reads the mesh file `file` (its path, also what `resolve` resolves references from)
/// whose text is `text`. The mesh is named after the file's stem. `reading` forces how an
/// OOGL leading `4` is read; `None` takes the likelier reading and reports ambiguity.
pub fn read(
    text: &str,
    file: &str,
    reading: Option<Reading>,
    resolve: &mut Resolve<'_>,
) -> Result<OoglMesh, ReadError> {
    let stem = std::path::Path::new(file)
        .file_stem()
        .map_or_else(|| file.to_owned(), |s| s.to_string_lossy().into_owned());
    let keyword = first_keyword(text);
    let off = keyword.filter(|k| k.base == Base::Off);
    let stella = off.is_some_and(|k| k.dim == Dim::Four && counts_on_line(text) == 4);
    let n_off = off.is_some_and(|k| matches!(k.dim, Dim::N { homogeneous: false }));
    let as_off = |text: &str| {
        parse_off4(text, &stem).map(|(mesh, kind)| OoglMesh {
            mesh,
            notes: vec![format!("read as {kind:?} OFF")],
            reading: None,
            ambiguous: false,
        })
    };
    // Geomview's nOFF 4 reads as OFF with cells when it has them; else as OOGL, whose
    // reader is not line-based. When the OOGL reading leaves data unread (a vertex line
    // of 5 numbers shifts everything after it), the OFF reader's error is the one to give.
    let mut off_error = None;
    if n_off {
        match as_off(text) {
            Ok(m) => return Ok(m),
            Err(e) => off_error = Some(e),
        }
    }
    if stella {
        // Stella4D/Miratope 4OFF: V F E C on the counts line.
        return as_off(text).map_err(|problem| ReadError::Off {
            file: file.to_owned(),
            problem,
        });
    }
    let read = parse_oogl(file, text, reading, resolve);
    let mut read = match (read, off_error) {
        (Ok(r), Some(problem)) if r.notes.iter().any(|n| n.contains("was not read")) => {
            return Err(ReadError::Off {
                file: file.to_owned(),
                problem,
            });
        }
        (Err(_), Some(problem)) => {
            return Err(ReadError::Off {
                file: file.to_owned(),
                problem,
            });
        }
        (r, _) => r?,
    };
    read.mesh = read.mesh.renamed(&stem);
    Ok(read)
}

/// How many numbers the first line after the keyword holds (the counts of an OFF).
fn counts_on_line(text: &str) -> usize {
    let mut lines = text
        .lines()
        .map(|l| l.split('#').next().unwrap_or("").trim())
        .filter(|l| !l.is_empty() && !l.starts_with("appearance"));
    let _keyword = lines.next();
    lines.next().map_or(0, |l| l.split_whitespace().count())
}
