//! The named implicit shapes (Tesserxel's classic 4D solids), each a formula in its sizes:
//! `implicit: tiger` or `implicit: tiger(1.2, 0.8, 0.3)`.

use crate::mesh::MeshError;

/// A named shape: its sizes (name and default) and its formula F(x, y, z, w) in them.
pub struct Shape {
    /// What the user types.
    pub name: &'static str,
    /// Its sizes, in the order typed, with their defaults.
    pub sizes: &'static [(&'static str, f64)],
    /// The default domain's half side at the default sizes (the shape and a margin).
    half: f64,
    formula: fn(&[f64]) -> String,
}

/// The shapes.
pub const SHAPES: [Shape; 6] = [
    Shape {
        name: "glome",
        sizes: &[("radius", 1.0)],
        half: 1.3,
        formula: |s| format!("x^2 + y^2 + z^2 + w^2 - {}", s[0] * s[0]),
    },
    Shape {
        name: "spheritorus",
        sizes: &[("sphere radius", 1.0), ("tube radius", 0.4)],
        half: 1.6,
        formula: |s| {
            format!(
                "(sqrt(x^2 + y^2 + z^2) - {})^2 + w^2 - {}",
                s[0],
                s[1] * s[1]
            )
        },
    },
    Shape {
        name: "torisphere",
        sizes: &[("circle radius", 1.0), ("tube radius", 0.4)],
        half: 1.6,
        formula: |s| {
            format!(
                "(sqrt(x^2 + y^2) - {})^2 + z^2 + w^2 - {}",
                s[0],
                s[1] * s[1]
            )
        },
    },
    Shape {
        name: "tiger",
        sizes: &[("xy radius", 1.0), ("zw radius", 1.0), ("tube radius", 0.4)],
        half: 1.6,
        formula: |s| {
            format!(
                "(sqrt(x^2 + y^2) - {})^2 + (sqrt(z^2 + w^2) - {})^2 - {}",
                s[0],
                s[1],
                s[2] * s[2]
            )
        },
    },
    Shape {
        name: "ditorus",
        sizes: &[
            ("major radius", 1.0),
            ("middle radius", 0.5),
            ("minor radius", 0.2),
        ],
        half: 1.7,
        formula: |s| {
            format!(
                "(sqrt((sqrt(x^2 + y^2) - {})^2 + z^2) - {})^2 + w^2 - {}",
                s[0],
                s[1],
                s[2] * s[2]
            )
        },
    },
    // The product of two discs: the larger of the two squared distances over its radius
    // squared, with max(a, b) written (a + b + |a − b|) / 2. Its ridge is the flat torus.
    Shape {
        name: "duocylinder",
        sizes: &[("xy radius", 1.0), ("zw radius", 1.0)],
        half: 1.3,
        formula: |s| {
            let (a, b) = (
                format!("(x^2 + y^2) / {} - 1", s[0] * s[0]),
                format!("(z^2 + w^2) / {} - 1", s[1] * s[1]),
            );
            format!("(({a}) + ({b}) + abs(({a}) - ({b}))) / 2")
        },
    },
];

impl Shape {
    /// F in these sizes.
    #[must_use]
    pub fn formula(&self, sizes: &[f64]) -> String {
        (self.formula)(sizes)
    }

    /// The default domain's half side for these sizes: the default's, grown as the most
    /// grown size is.
    #[must_use]
    pub fn half_side(&self, sizes: &[f64]) -> f64 {
        let grown = self
            .sizes
            .iter()
            .zip(sizes)
            .map(|((_, d), s)| s / d)
            .fold(1.0, f64::max);
        self.half * grown
    }
}

/// `NAME` or `NAME(a, b, …)`: the shape and its sizes (the defaults where not given), or
/// `None` where `text` names no shape (a formula).
pub fn shape(text: &str) -> Result<Option<(&'static Shape, Vec<f64>)>, MeshError> {
    let text = text.trim();
    let (name, args) = match text.split_once('(') {
        Some((n, rest)) => (n.trim(), Some(rest)),
        None => (text, None),
    };
    let Some(shape) = SHAPES.iter().find(|s| s.name.eq_ignore_ascii_case(name)) else {
        return Ok(None);
    };
    let mut sizes: Vec<f64> = shape.sizes.iter().map(|&(_, d)| d).collect();
    let Some(args) = args else {
        return Ok(Some((shape, sizes)));
    };
    let usage = || {
        let names: Vec<&str> = shape.sizes.iter().map(|&(n, _)| n).collect();
        format!("{}({})", shape.name, names.join(", "))
    };
    let inner = args.trim_end().strip_suffix(')').ok_or_else(|| {
        MeshError::BadParameters(format!("{text:?}: the sizes end with ')': {}", usage()))
    })?;
    let given: Vec<&str> = inner.split(',').map(str::trim).collect();
    if given.len() > sizes.len() {
        return Err(MeshError::BadParameters(format!(
            "{} takes at most {} sizes: {}",
            shape.name,
            sizes.len(),
            usage()
        )));
    }
    for (slot, g) in sizes.iter_mut().zip(&given) {
        *slot = g
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite() && *v > 0.0 && *v <= 1e6)
            .ok_or_else(|| {
                MeshError::BadParameters(format!(
                    "{}: a size is a number above 0 and at most 1e6, not {g:?} ({})",
                    shape.name,
                    usage()
                ))
            })?;
    }
    Ok(Some((shape, sizes)))
}
