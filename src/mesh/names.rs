//! The one table of built-in mesh names (with aliases), the products that take numbers
//! (`duoprism:5,7`), and the one list of mesh-file extensions. Both the mesh panel's
//! live check and the builder read them.

use super::{Diagram, HopfBase, Mesh4, MeshError};

/// A built-in mesh known by name.
#[derive(Clone, Copy, Debug)]
pub struct NamedMesh {
    /// Its name.
    pub name: &'static str,
    /// Other names for it.
    pub aliases: &'static [&'static str],
    /// Its Coxeter–Dynkin diagram.
    pub diagram: &'static str,
}

/// The six convex regular polychora and the prisms over the Platonic solids.
pub const NAMED_MESHES: [NamedMesh; 11] = [
    named("5-cell", &["simplex", "pentachoron", "pen"], "x3o3o3o"),
    named("tesseract", &["8-cell", "hypercube", "tes"], "x4o3o3o"),
    named("16-cell", &["hex"], "o4o3o3x"),
    named("24-cell", &["ico"], "x3o4o3o"),
    named("120-cell", &["hi"], "x5o3o3o"),
    named("600-cell", &["ex"], "o5o3o3x"),
    named("tetrahedral-prism", &[], "x3o3o2x"),
    named("cubic-prism", &[], "x4o3o2x"),
    named("octahedral-prism", &[], "o4o3x2x"),
    named("dodecahedral-prism", &[], "x5o3o2x"),
    named("icosahedral-prism", &[], "o5o3x2x"),
];

const fn named(
    name: &'static str,
    aliases: &'static [&'static str],
    diagram: &'static str,
) -> NamedMesh {
    NamedMesh {
        name,
        aliases,
        diagram,
    }
}

/// An example of each product, as the panel and the CLI list them.
pub const PRODUCT_EXAMPLES: [&str; 5] = [
    "duoprism:5,7",
    "clifford-torus:32,32",
    "hopf:latitude,12",
    "hopf:grid,4",
    "torus-knot:2,3",
];

/// Every built-in name to offer: the named meshes, then an example of each product.
pub fn builtin_names() -> impl Iterator<Item = &'static str> {
    NAMED_MESHES
        .iter()
        .map(|m| m.name)
        .chain([GRAND_ANTIPRISM[0], SNUB_24_CELL[0]])
        .chain(super::star::STAR_POLYCHORA.iter().map(|s| s.mesh.name))
        .chain(PRODUCT_EXAMPLES)
}

/// Bowers's short names of Wythoffian forms, with their diagrams: only the ones in wide
/// use and unambiguous (the regular ones are aliases of the named meshes).
pub const BOWERS_NAMES: [(&str, &str); 19] = [
    ("rap", "o3x3o3o"),
    ("tip", "x3x3o3o"),
    ("deca", "o3x3x3o"),
    ("spid", "x3o3o3x"),
    ("gippid", "x3x3x3x"),
    ("rit", "o4x3o3o"),
    ("tat", "x4x3o3o"),
    ("thex", "o4o3x3x"),
    ("tah", "o4x3x3o"),
    ("sidpith", "x4o3o3x"),
    ("gidpith", "x4x3x3x"),
    ("rico", "o3x4o3o"),
    ("tico", "x3x4o3o"),
    ("rahi", "o5x3o3o"),
    ("rox", "o5o3x3o"),
    ("thi", "x5x3o3o"),
    ("tex", "o5o3x3x"),
    ("sidpixhi", "x5o3o3x"),
    ("gidpixhi", "x5x3x3x"),
];

/// The snub 24-cell's name, its diagram (both ways round) and Bowers's short name.
pub const SNUB_24_CELL: [&str; 4] = ["snub-24-cell", "s3s4o3o", "o3o4s3s", "sadi"];

/// The grand antiprism's name and Bowers's short name.
pub const GRAND_ANTIPRISM: [&str; 2] = ["grand-antiprism", "gap"];

/// The named mesh `lower` (lower case) names, by its name or an alias.
#[must_use]
pub fn named_mesh(lower: &str) -> Option<&'static NamedMesh> {
    NAMED_MESHES
        .iter()
        .find(|m| m.name == lower || m.aliases.contains(&lower))
}

/// Extensions of the mesh files Hyperarc reads: Stella/Miratope and Geomview OFF, and
/// Meshview's and Geomview's OOGL family. Geomview's files often have none, so a file is
/// never refused for lacking one.
pub const MESH_EXTENSIONS: [&str; 17] = [
    "off", "4off", "3off", "noff", "mesh", "4mesh", "3mesh", "meshc", "skel", "list", "lst", "frm",
    "dot", "4dot", "line", "vect", "4d",
];

/// Does `name` end in one of [`MESH_EXTENSIONS`]?
#[must_use]
pub fn has_mesh_extension(name: &str) -> bool {
    std::path::Path::new(name)
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| MESH_EXTENSIONS.iter().any(|m| e.eq_ignore_ascii_case(m)))
}

/// Does the start of a file read as a mesh file: its first word, past `#` comments,
/// opening `{` and an OOGL `appearance { … }` block, an OOGL or nOFF keyword (`4OFF`,
/// `nOFF`, `SKEL`, `LIST`, `C4MESH`…)? For Geomview's files, which often have no extension.
#[must_use]
pub fn looks_like_mesh_header(head: &str) -> bool {
    let text: String = head
        .lines()
        .map(|l| l.split('#').next().unwrap_or(""))
        .collect::<Vec<_>>()
        .join(" ")
        .replace('{', " { ")
        .replace('}', " } ");
    let mut words = text.split_whitespace();
    while let Some(w) = words.next() {
        match w {
            "{" => {}
            "appearance" => {
                // Skip its block: `appearance { … }`, braces balanced.
                let mut depth = 0_u32;
                for inner in words.by_ref() {
                    match inner {
                        "{" => depth += 1,
                        "}" if depth <= 1 => break,
                        "}" => depth -= 1,
                        _ => {}
                    }
                }
            }
            _ => {
                return super::oogl::parse_keyword(w).is_some()
                    || w.strip_suffix("OFF")
                        .is_some_and(|n| n == "n" || n.parse::<u32>().is_ok());
            }
        }
    }
    false
}

/// Does typed text look like a file path rather than a built-in name? (A path separator or
/// a mesh extension; whether it exists is for the caller to find out.)
#[must_use]
pub fn looks_like_file(text: &str) -> bool {
    !looks_like_diagram(text)
        && !looks_like_product(text)
        && (text.contains('/') || text.contains('\\') || has_mesh_extension(text))
}

/// Does typed text read as a diagram (`x5/2o5o3o`) or a Schläfli symbol (`{5/2,5,3}`),
/// whose star marks hold a `/` that is no path separator?
#[must_use]
pub fn looks_like_diagram(text: &str) -> bool {
    let compact: String = text
        .chars()
        .filter(|c| !c.is_whitespace())
        .map(|c| c.to_ascii_lowercase())
        .collect();
    let schlafli = compact.starts_with('{')
        && compact.ends_with('}')
        && compact.chars().all(|c| "{}0123456789/,".contains(c));
    let diagram = compact.starts_with(['x', 'o', 's'])
        && compact.chars().all(|c| "xos0123456789/.*abcd".contains(c));
    schlafli || diagram
}

/// Does typed text start as a product does (`duoprism:5/2,3`), whose arguments may hold
/// a `/` that is no path separator?
#[must_use]
pub fn looks_like_product(text: &str) -> bool {
    let lower = text.trim().to_ascii_lowercase();
    ["duoprism:", "clifford-torus:", "hopf:", "torus-knot:"]
        .iter()
        .any(|p| lower.starts_with(p))
        || super::equation::is_equation(text)
}

/// How much of a typed name messages echo: enough to recognise it, never a whole pasted
/// file.
const SHOWN_CHARS: usize = 60;

/// `text` as messages show it: cut to its first characters when it is long.
#[must_use]
pub fn shown_name(text: &str) -> String {
    if text.chars().count() <= SHOWN_CHARS {
        text.to_owned()
    } else {
        let head: String = text.chars().take(SHOWN_CHARS).collect();
        format!("{head}… ({} characters)", text.chars().count())
    }
}

/// A product with its numbers, parsed but not built.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Product {
    Duoprism(usize, usize),
    CliffordTorus(usize, usize),
    TorusKnot(u32, u32),
    Hopf(HopfBase),
}

/// `name:a,b` → (name, [a, b]).
fn parameters(text: &str) -> Option<(&str, Vec<&str>)> {
    let (name, args) = text.split_once(':')?;
    Some((name.trim(), args.split(',').map(str::trim).collect()))
}

fn numbers<T: std::str::FromStr, const N: usize>(
    name: &str,
    args: &[&str],
) -> Result<[T; N], MeshError> {
    if args.len() != N {
        return Err(MeshError::BadParameters(format!(
            "{name} takes {N} numbers after the colon, got {}",
            args.len()
        )));
    }
    let parsed: Vec<T> = args
        .iter()
        .map(|a| {
            a.parse::<T>().map_err(|_| {
                MeshError::BadParameters(format!("{name}: {a:?} is not a whole number"))
            })
        })
        .collect::<Result<_, _>>()?;
    parsed
        .try_into()
        .map_err(|_| MeshError::BadParameters(format!("{name} takes {N} numbers")))
}

impl Product {
    /// Parses `name:args` (lower case); `None` when the text has no colon.
    pub(super) fn parse(lower: &str) -> Option<Result<Self, MeshError>> {
        let (name, args) = parameters(lower)?;
        Some(match name {
            "duoprism" => numbers(name, &args).map(|[p, q]| Self::Duoprism(p, q)),
            "clifford-torus" | "flat-torus" => {
                numbers(name, &args).map(|[u, v]| Self::CliffordTorus(u, v))
            }
            "torus-knot" => numbers(name, &args).and_then(|[p, q]| {
                if gcd(p, q) == 1 {
                    Ok(Self::TorusKnot(p, q))
                } else {
                    // Not coprime: the curve closes after 1/gcd of the way and would be
                    // traced gcd times (a torus link, not a knot).
                    Err(MeshError::BadParameters(format!(
                        "torus-knot:{p},{q}: p and q must be coprime (they share the factor {}); \
                         a (p, q) torus knot needs gcd(p, q) = 1, e.g. 2,3 or 3,5",
                        gcd(p, q)
                    )))
                }
            }),
            "hopf" => match args.split_first() {
                Some((&"latitude", rest)) => numbers(name, rest).map(|[count]| {
                    Self::Hopf(HopfBase::Latitude {
                        latitude: 0.5,
                        count,
                    })
                }),
                Some((&"grid", rest)) => {
                    numbers(name, rest).map(|[n]| Self::Hopf(HopfBase::Grid { n }))
                }
                _ => Err(MeshError::BadParameters(
                    "hopf takes latitude,N or grid,N".into(),
                )),
            },
            _ => Err(MeshError::UnknownName(lower.to_owned())),
        })
    }

    /// Builds it.
    pub(super) fn build(self) -> Result<Mesh4, MeshError> {
        match self {
            Self::Duoprism(p, q) => super::duoprism(p, q),
            Self::CliffordTorus(u, v) => super::clifford_torus(u, v),
            Self::TorusKnot(p, q) => {
                let segments = 64usize.saturating_mul(p as usize + q as usize);
                super::torus_knot(p, q, segments)
            }
            Self::Hopf(base) => super::hopf_fibration(base, 96),
        }
    }
}

/// The greatest common divisor.
fn gcd(a: u32, b: u32) -> u32 {
    if b == 0 { a } else { gcd(b, a % b) }
}

/// What a built-in name stands for, checked but not built.
pub(super) enum Builtin {
    Named(&'static NamedMesh),
    Product(Product),
    Diagram(Diagram),
    /// The grand antiprism (not Wythoffian).
    GrandAntiprism,
    /// The snub 24-cell (an alternation).
    Snub24Cell,
    /// A half form of the tesseract's family (`s4o3o3o`), built as the D4 diagram it is,
    /// under the name it was given.
    HalfForm(Diagram, String),
    /// An object typed as an equation (`surface:`, `curve:`, `complex:`), as typed.
    Equation(String),
}

impl Builtin {
    /// Resolves a name, alias, product, diagram or Schläfli symbol; an unknown name is an
    /// error naming it.
    pub(super) fn parse(name: &str) -> Result<Self, MeshError> {
        if super::equation::is_equation(name) {
            // Checked by building it, so live validation names a bad formula.
            return super::equation::check(name).map(|()| Self::Equation(name.trim().to_owned()));
        }
        let lower = name.trim().to_ascii_lowercase();
        let compact: String = lower.chars().filter(|c| !c.is_whitespace()).collect();
        if let Some(s) = super::star::star_polychoron(&compact) {
            return Ok(Self::Named(&s.mesh));
        }
        if let Some(text) = super::star::schlafli_diagram(&compact) {
            let text = text?;
            let d = Diagram::parse(&text)?;
            let named = NAMED_MESHES
                .iter()
                .chain(super::star::STAR_POLYCHORA.iter().map(|s| &s.mesh))
                .find(|m| Diagram::parse(m.diagram).is_ok_and(|n| n.same_polytope(&d)));
            return Ok(named.map_or(Self::Diagram(d), Self::Named));
        }
        if let Some(product) = Product::parse(&lower) {
            return product.map(Self::Product).map_err(|e| match e {
                MeshError::UnknownName(_) => MeshError::UnknownName(name.to_owned()),
                other => other,
            });
        }
        if let Some(m) = named_mesh(&lower) {
            return Ok(Self::Named(m));
        }
        if let Some((_, d)) = BOWERS_NAMES.iter().find(|(n, _)| *n == lower) {
            return Diagram::parse(d).map(Self::Diagram);
        }
        if GRAND_ANTIPRISM.contains(&lower.as_str()) {
            return Ok(Self::GrandAntiprism);
        }
        if SNUB_24_CELL.contains(&compact.as_str()) {
            return Ok(Self::Snub24Cell);
        }
        let diagram_like = compact.chars().all(|c| "xos2345/*abcd".contains(c));
        if diagram_like && compact.contains('s') && compact.len() >= 7 {
            if let Some(d4) = half_form(&compact) {
                return Diagram::parse(&d4).map(|d| Self::HalfForm(d, compact));
            }
            return Err(refuse_alternation(&compact));
        }
        if lower.starts_with(['x', 'o']) && lower.len() >= 7 {
            return Diagram::parse(&lower).map(Self::Diagram);
        }
        Err(MeshError::UnknownName(name.to_owned()))
    }
}

/// Why an alternated diagram other than the snub 24-cell's is not built: it cannot be
/// alternated, its edges cannot all be equal, or (uniform after all) it is not built yet.
fn refuse_alternation(compact: &str) -> MeshError {
    let as_ringed = compact.replace('s', "x");
    let d = match Diagram::parse(&as_ringed) {
        Ok(d) => d,
        Err(MeshError::BadDiagram { why, .. }) => {
            return MeshError::BadDiagram {
                text: compact.to_owned(),
                why,
            };
        }
        Err(e) => return e,
    };
    let mut snub = [false; 4];
    let mut node = 0;
    let mut chars = compact.chars();
    while let Some(c) = chars.next() {
        match c {
            '*' => {
                chars.next();
            }
            'x' | 'o' | 's' if node < 4 => {
                snub[node] = c == 's';
                node += 1;
            }
            _ => {}
        }
    }
    let why = match super::alternation::check(&d, snub, compact) {
        Err(e) => return e,
        Ok(super::alternation::Alternation::UnequalEdges { shortest, longest }) => format!(
            "alternating it does not give a uniform polytope: its edges are not all equal. \
             Whatever the seed, the edge classes stay between {shortest:.3} and {longest:.3} \
             of their mean length"
        ),
        Ok(super::alternation::Alternation::Uniform(_)) => "alternating it can give equal \
             edges, but of the alternations only s3s4o3o, the snub 24-cell, is built so far"
            .to_owned(),
    };
    MeshError::BadDiagram {
        text: compact.to_owned(),
        why,
    }
}

/// The diagram of a half form `s4o3A3B` of B4 (or its mirror image `B3A3o4s`), A and
/// B each `x` or `o`. Alternating node 1 keeps the even subgroup, generated by R2, R3, R4
/// and R1 R2 R1: a D4 whose centre is node 3, whose leaves are nodes 2 and 4 and the new
/// mirror R1 R2 R1, and on whose new mirror alone of the three leaves' the seed is off
/// (so that leaf is ringed). So `s4o3o3o` is `x3o3o *b3o`, the 16-cell.
///
/// The cube's half forms over a segment, `s4o3A2B`, are prisms over A3's: the even
/// subgroup of B3 is A3, with node 3 between node 2 and the new mirror. So `s4o3o2x` is
/// `o3o3x2x`, the tetrahedral prism.
fn half_form(compact: &str) -> Option<String> {
    let c: Vec<char> = compact.chars().collect();
    let forward = |c: &[char]| -> Option<String> {
        match c {
            ['s', '4', 'o', '3', a @ ('x' | 'o'), '3', b @ ('x' | 'o')] => {
                Some(format!("x3{a}3{b} *b3o"))
            }
            ['s', '4', 'o', '3', a @ ('x' | 'o'), '2', b @ ('x' | 'o')] => {
                Some(format!("o3{a}3x2{b}"))
            }
            _ => None,
        }
    };
    let reversed: Vec<char> = c.iter().rev().copied().collect();
    forward(&c).or_else(|| forward(&reversed))
}
