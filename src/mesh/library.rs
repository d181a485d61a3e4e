//! The library of built-in forms, family by family, for browsing: every ringing of the
//! linear diagrams, the D4 forms, the snub and the grand antiprism, the ten regular star
//! polychora, the prisms and some duoprisms. Names only; a form is built when it is shown
//! or opened.

use super::names::{BOWERS_NAMES, GRAND_ANTIPRISM, NAMED_MESHES, SNUB_24_CELL};

/// One form of the library.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LibraryEntry {
    /// Its family: "regular", "A4", "B4", "D4", "F4", "H4", "snub", "non-Wythoffian",
    /// "star", "prisms", "duoprisms".
    pub family: &'static str,
    /// What opens it: a name or a diagram.
    pub name: String,
    /// Its diagram, where it has one.
    pub diagram: Option<String>,
    /// Other names that open it: Bowers's short name, a Schläfli symbol.
    pub aliases: Vec<&'static str>,
    /// Its English name ("rectified 600-cell"), where it has one beside its name.
    pub english: Option<String>,
}

fn entry(family: &'static str, name: impl Into<String>, diagram: Option<String>) -> LibraryEntry {
    let name = name.into();
    let mut aliases: Vec<&'static str> = Vec::new();
    if let Some(m) = super::named_mesh(&name) {
        aliases.extend(m.aliases);
    }
    if let Some(s) = super::star::star_polychoron(&name) {
        aliases.extend(s.mesh.aliases);
    }
    if let Some(d) = &diagram {
        aliases.extend(
            BOWERS_NAMES
                .iter()
                .filter(|(_, bd)| bd == d)
                .map(|(short, _)| *short),
        );
    }
    for names in [&SNUB_24_CELL[..], &GRAND_ANTIPRISM[..]] {
        if names[0] == name {
            aliases.extend(
                names[1..]
                    .iter()
                    .filter(|a| diagram.as_deref() != Some(**a)),
            );
        }
    }
    LibraryEntry {
        family,
        name,
        diagram,
        aliases,
        english: None,
    }
}

/// The regular polychoron a family's first node makes and the one its last node makes
/// (its dual), in the names ringings are called by.
fn family_bases(family: &str) -> Option<(&'static str, &'static str)> {
    Some(match family {
        "A4" => ("5-cell", "5-cell"),
        "B4" => ("tesseract", "16-cell"),
        "F4" => ("24-cell", "24-cell"),
        "H4" => ("120-cell", "600-cell"),
        _ => return None,
    })
}

/// The English name of a ringing (`mask`, node 0 the lowest bit) of a linear family:
/// Coxeter's and Johnson's operations on the first node's polychoron `p` or its dual `d`
/// (for the self-dual 5-cell and 24-cell, `d` is `p`).
fn ringing_name(family: &str, mask: u32) -> Option<String> {
    // Reversed, a self-dual family's diagram is the same, so its ringings' names are.
    let (p, d) = family_bases(family)?;
    Some(match mask {
        0b0001 => p.to_owned(),
        0b1000 => d.to_owned(),
        0b0010 => format!("rectified {p}"),
        0b0100 => format!("rectified {d}"),
        0b0011 => format!("truncated {p}"),
        0b1100 => format!("truncated {d}"),
        0b0101 => format!("cantellated {p}"),
        0b1010 => format!("cantellated {d}"),
        0b1001 => format!("runcinated {p}"),
        0b0110 => format!("bitruncated {p}"),
        0b0111 => format!("cantitruncated {p}"),
        0b1110 => format!("cantitruncated {d}"),
        0b1011 => format!("runcitruncated {p}"),
        0b1101 => format!("runcitruncated {d}"),
        0b1111 => format!("omnitruncated {p}"),
        _ => return None,
    })
}

/// Every ringing (1 to 15 as bits) of a linear diagram with branch labels `b`.
fn ringings(family: &'static str, b: [char; 3]) -> impl Iterator<Item = LibraryEntry> {
    (1u32..16).map(move |mask| {
        let node = |i: u32| if mask >> i & 1 == 1 { 'x' } else { 'o' };
        let d = format!(
            "{}{}{}{}{}{}{}",
            node(0),
            b[0],
            node(1),
            b[1],
            node(2),
            b[2],
            node(3)
        );
        let mut e = entry(family, d.clone(), Some(d));
        e.english = ringing_name(family, mask);
        e
    })
}

/// The whole library, in family order.
#[must_use]
pub fn library() -> Vec<LibraryEntry> {
    let mut out: Vec<LibraryEntry> = NAMED_MESHES
        .iter()
        .take(6)
        .map(|m| entry("regular", m.name, Some(m.diagram.to_owned())))
        .collect();
    out.extend(ringings("A4", ['3', '3', '3']));
    out.extend(ringings("B4", ['4', '3', '3']));
    for d in [
        "x3o3o *b3o",
        "o3x3o *b3o",
        "x3x3o *b3o",
        "x3o3x *b3o",
        "x3x3x *b3o",
        "x3o3x *b3x",
        "x3x3x *b3x",
    ] {
        out.push(entry("D4", d, Some(d.to_owned())));
    }
    out.extend(ringings("F4", ['3', '4', '3']));
    out.extend(ringings("H4", ['5', '3', '3']));
    out.push(entry("snub", "snub-24-cell", Some("s3s4o3o".to_owned())));
    out.push(entry("non-Wythoffian", "grand-antiprism", None));
    out.extend(
        super::star::STAR_POLYCHORA
            .iter()
            .map(|s| entry("star", s.mesh.name, Some(s.mesh.diagram.to_owned()))),
    );
    out.extend(
        NAMED_MESHES
            .iter()
            .skip(6)
            .map(|m| entry("prisms", m.name, Some(m.diagram.to_owned()))),
    );
    for (p, q) in [
        (3, 3),
        (3, 4),
        (4, 5),
        (5, 5),
        (5, 7),
        (6, 8),
        (8, 8),
        (10, 10),
    ] {
        out.push(entry("duoprisms", format!("duoprism:{p},{q}"), None));
    }
    out
}

/// Whether `entry` matches the typed `filter`, in any case: held in its name, an alias,
/// its diagram or its family, or every typed word the start of a word of its names
/// ("rect 600" finds the rectified 600-cell; "great grand stellated" its star form).
#[must_use]
pub fn matches(entry: &LibraryEntry, filter: &str) -> bool {
    let f = filter.trim().to_lowercase();
    f.is_empty()
        || words_match(entry, &f)
        || entry.name.to_lowercase().contains(&f)
        || entry.aliases.iter().any(|a| a.contains(&f))
        || entry.family.to_lowercase().contains(&f)
        || entry
            .diagram
            .as_ref()
            .is_some_and(|d| d.to_lowercase().contains(&f))
}

/// Every word of `filter` (lower case) starts a word of the entry's names, English
/// name and aliases, words split at spaces, hyphens and commas.
fn words_match(entry: &LibraryEntry, filter: &str) -> bool {
    let text = format!(
        "{} {} {}",
        entry.name,
        entry.english.as_deref().unwrap_or(""),
        entry.aliases.join(" ")
    )
    .to_lowercase();
    let words: Vec<&str> = text
        .split(|c: char| c.is_whitespace() || c == '-' || c == ',' || c == '(' || c == ')')
        .filter(|w| !w.is_empty())
        .collect();
    filter
        .split(|c: char| c.is_whitespace() || c == '-')
        .filter(|w| !w.is_empty())
        .all(|typed| words.iter().any(|w| w.starts_with(typed)))
}
