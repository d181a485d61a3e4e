//! Enums typed by name, on the command line and in messages, without a CLI library in the
//! data layer: each lists its names once ([`Named::NAMES`]) and gets `FromStr` and
//! `Display` from them; the CLI builds its parsers on that list.

/// An enum with one name for each value, as users type it.
pub trait Named: Sized + Copy + PartialEq + 'static {
    /// Every value with its name, in the order help lists them.
    const NAMES: &'static [(&'static str, Self)];

    /// The name of `self`.
    #[must_use]
    fn name(self) -> &'static str {
        Self::NAMES
            .iter()
            .find(|(_, v)| *v == self)
            .map_or("?", |(n, _)| n)
    }

    /// The value named `text` (any case), or a message listing the names.
    fn from_name(text: &str) -> Result<Self, String> {
        Self::NAMES
            .iter()
            .find(|(n, _)| n.eq_ignore_ascii_case(text.trim()))
            .map(|(_, v)| *v)
            .ok_or_else(|| {
                let names: Vec<&str> = Self::NAMES.iter().map(|(n, _)| *n).collect();
                format!("{text:?} is not one of {}", names.join(", "))
            })
    }
}

/// `FromStr` and `Display` for a [`Named`] enum, by its names.
macro_rules! named_enum {
    ($ty:ty, [$(($name:literal, $value:expr)),+ $(,)?]) => {
        impl $crate::scene::Named for $ty {
            const NAMES: &'static [(&'static str, Self)] = &[$(($name, $value)),+];
        }

        impl std::str::FromStr for $ty {
            type Err = String;

            fn from_str(s: &str) -> Result<Self, String> {
                <Self as $crate::scene::Named>::from_name(s)
            }
        }

        impl std::fmt::Display for $ty {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str($crate::scene::Named::name(*self))
            }
        }
    };
}
pub(crate) use named_enum;
