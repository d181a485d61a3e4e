//! Path completion for the file browser's path box, as a shell completes on Tab: the
//! longest name that every entry starting with the typed prefix shares.

use std::path::PathBuf;

/// Entries read from one folder at most: a huge folder must not stall the window.
const MAX_ENTRIES: usize = 20_000;

/// `typed` completed against the folder it names: the folder part is kept and the last
/// part grows to what all matching entries share, with a `/` after a lone folder. `None`
/// when nothing matches or the folder cannot be read. Hidden entries match only a prefix
/// that starts with a dot.
#[must_use]
pub fn complete_path(typed: &str) -> Option<String> {
    let (dir, prefix) = split(typed);
    let mut matches: Vec<(String, bool)> = Vec::new();
    for e in std::fs::read_dir(&dir).ok()?.take(MAX_ENTRIES).flatten() {
        let name = e.file_name().to_string_lossy().into_owned();
        if name.starts_with(prefix) && (prefix.starts_with('.') || !name.starts_with('.')) {
            matches.push((name, e.file_type().is_ok_and(|t| t.is_dir())));
        }
    }
    let shared = common_prefix(matches.iter().map(|(n, _)| n.as_str()))?;
    let lone_dir = matches.len() == 1 && matches[0].1;
    // The typed folder part stays exactly as typed (relative, ~-free, whatever it was).
    let mut out = format!("{}{shared}", &typed[..typed.len() - prefix.len()]);
    if lone_dir {
        out.push('/');
    }
    Some(out)
}

/// The folder to list and the prefix of the last part: "src/ma" is ("src", "ma"), "src/"
/// is ("src", ""), and a bare "ma" is (".", "ma").
fn split(typed: &str) -> (PathBuf, &str) {
    match typed.rfind('/') {
        Some(0) => (PathBuf::from("/"), &typed[1..]),
        Some(i) => (PathBuf::from(&typed[..i]), &typed[i + 1..]),
        None => (PathBuf::from("."), typed),
    }
}

/// The longest prefix, on character boundaries, that all `names` share; `None` for none.
#[must_use]
pub fn common_prefix<'a>(mut names: impl Iterator<Item = &'a str>) -> Option<String> {
    let first = names.next()?;
    let mut len = first.len();
    for n in names {
        len = first
            .char_indices()
            .zip(n.chars())
            .take_while(|((_, a), b)| a == b)
            .last()
            .map_or(0, |((i, a), _)| i + a.len_utf8())
            .min(len);
    }
    Some(first[..len].to_owned())
}
