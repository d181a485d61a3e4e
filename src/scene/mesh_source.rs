//! Where the open mesh comes from: a built-in name, a Coxeter diagram, a product or a file.
//! The kind is decided once, when the user names it, so a path is never parsed again as a
//! name and a non-UTF-8 path opens as it is.

use std::fmt;
use std::path::{Path, PathBuf};

/// Where a mesh comes from.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum MeshSource {
    /// A built-in name (`tesseract`, `120-cell`, a Bowers name).
    Builtin(String),
    /// A Coxeter diagram or Schläfli symbol (`x5o3o3o`, `{5/2,5,3}`).
    Diagram(String),
    /// A product with arguments (`duoprism:5,6`).
    Product(String),
    /// A mesh file.
    File(PathBuf),
}

impl Default for MeshSource {
    fn default() -> Self {
        Self::Builtin("tesseract".into())
    }
}

impl MeshSource {
    /// What typed text names, by its form alone (the caller checks the disk for a path
    /// without a separator or extension): a diagram, a product, a file path, else a name.
    #[must_use]
    pub fn typed(text: &str) -> Self {
        let text = text.trim();
        if crate::mesh::looks_like_diagram(text) {
            Self::Diagram(text.to_owned())
        } else if crate::mesh::looks_like_product(text) {
            Self::Product(text.to_owned())
        } else if crate::mesh::looks_like_file(text) {
            Self::File(PathBuf::from(text))
        } else {
            Self::Builtin(text.to_owned())
        }
    }

    /// The file, for a file source.
    #[must_use]
    pub fn path(&self) -> Option<&Path> {
        match self {
            Self::File(p) => Some(p),
            _ => None,
        }
    }

    /// The text a built-in source is built from (a name, diagram or product).
    #[must_use]
    pub fn builtin_text(&self) -> Option<&str> {
        match self {
            Self::Builtin(t) | Self::Diagram(t) | Self::Product(t) => Some(t),
            Self::File(_) => None,
        }
    }
}

/// The text the user would type for it (a path shown lossily where it is not UTF-8).
impl fmt::Display for MeshSource {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Builtin(t) | Self::Diagram(t) | Self::Product(t) => f.write_str(t),
            Self::File(p) => write!(f, "{}", p.display()),
        }
    }
}

/// Saved as the typed text for built-in sources (what older settings hold) and as
/// `{"file": path}` for files, so a file named like a diagram stays a file.
#[derive(serde::Serialize, serde::Deserialize)]
#[serde(untagged)]
enum Saved {
    Text(String),
    File { file: String },
}

impl serde::Serialize for MeshSource {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            Self::File(p) => Saved::File {
                // A path that is not UTF-8 is kept exactly while the viewer runs; the
                // settings file, which is JSON, holds it lossily.
                file: p.to_string_lossy().into_owned(),
            },
            other => Saved::Text(other.to_string()),
        }
        .serialize(s)
    }
}

impl<'de> serde::Deserialize<'de> for MeshSource {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        Ok(match Saved::deserialize(d)? {
            Saved::Text(t) => Self::typed(&t),
            Saved::File { file } => Self::File(PathBuf::from(file)),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn typed_text_is_sorted_by_its_form() {
        assert_eq!(
            MeshSource::typed("120-cell"),
            MeshSource::Builtin("120-cell".into())
        );
        assert_eq!(
            MeshSource::typed(" x5/2o5o3o "),
            MeshSource::Diagram("x5/2o5o3o".into())
        );
        assert_eq!(
            MeshSource::typed("duoprism:5/2,3"),
            MeshSource::Product("duoprism:5/2,3".into())
        );
        assert_eq!(
            MeshSource::typed("shapes/a.off"),
            MeshSource::File(PathBuf::from("shapes/a.off"))
        );
    }

    #[test]
    fn saved_sources_come_back_and_old_strings_still_read() {
        let file = MeshSource::File(PathBuf::from("x5o3o3o"));
        let json = serde_json::to_string(&file).expect("saved");
        assert_eq!(json, r#"{"file":"x5o3o3o"}"#);
        assert_eq!(
            serde_json::from_str::<MeshSource>(&json).expect("read"),
            file
        );
        let old: MeshSource = serde_json::from_str(r#""/home/a/b.off""#).expect("old");
        assert_eq!(old, MeshSource::File(PathBuf::from("/home/a/b.off")));
        let name: MeshSource = serde_json::from_str(r#""24-cell""#).expect("name");
        assert_eq!(name, MeshSource::Builtin("24-cell".into()));
    }
}
