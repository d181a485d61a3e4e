//! OOGL keywords: the object type with its prefix and suffix letters, in the union of
//! Geomview's and Meshview's grammars, e.g. `CCDDOFFCC`, `4uvMESH`, `UZMESHCC`, `nSKEL`,
//! `S4DOT`, `SCLINE_STRIP`.

/// The object type.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Base {
    /// A rectangular grid mesh.
    Mesh,
    /// Polygons.
    Off,
    /// Polylines with shared vertices.
    Skel,
    /// Meshview's dots.
    Dot,
    /// Meshview's segments.
    Line,
    /// Meshview's one open curve.
    LineStrip,
    /// Meshview's one closed curve.
    LineLoop,
    /// Geomview's polylines.
    Vect,
    /// A list of objects.
    List,
    /// Meshview's keyframes of one object.
    Frames,
}

/// How many coordinates a vertex has and what they mean.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dim {
    /// Three (the default, or `3`).
    Three,
    /// Only z, with x and y the grid position (`Z`, meshes only).
    ZOnly,
    /// The leading `4`: 4D in Meshview, homogeneous 3D in Geomview.
    Four,
    /// `nX`: the dimension follows the keyword; with `4` also, one homogeneous extra.
    N {
        /// `4n`: the last coordinate divides the others.
        homogeneous: bool,
    },
}

/// A parsed keyword.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Keyword {
    /// The object type.
    pub base: Base,
    /// Vertex coordinates.
    pub dim: Dim,
    /// `ST`: two texture numbers per vertex (OFF).
    pub st: bool,
    /// `U`: three texture numbers per vertex (MESH).
    pub u_tex: bool,
    /// `C` prefixes: RGBA colours per vertex (front, back).
    pub vertex_colors: usize,
    /// `N`: a normal per vertex.
    pub normals: bool,
    /// `D` prefixes: RGBA colours per face (Meshview OFF).
    pub face_colors: usize,
    /// `u`: the mesh wraps in u.
    pub wrap_u: bool,
    /// `v`: the mesh wraps in v.
    pub wrap_v: bool,
    /// `S`: a size (DOT, LINE).
    pub size: bool,
    /// `C` suffixes: RGBA object colours (front, back).
    pub object_colors: usize,
}

const BASES: [(&str, Base); 10] = [
    ("LINE_STRIP", Base::LineStrip),
    ("LINE_LOOP", Base::LineLoop),
    ("FRAMES", Base::Frames),
    ("MESH", Base::Mesh),
    ("SKEL", Base::Skel),
    ("VECT", Base::Vect),
    ("LIST", Base::List),
    ("LINE", Base::Line),
    ("OFF", Base::Off),
    ("DOT", Base::Dot),
];

/// Reads `tok` as a keyword, or `None` when it is not one.
#[must_use]
pub fn parse_keyword(tok: &str) -> Option<Keyword> {
    let (pos, name, base) = BASES
        .iter()
        .find_map(|&(name, base)| tok.find(name).map(|p| (p, name, base)))?;
    let (prefix, suffix) = (&tok[..pos], &tok[pos + name.len()..]);
    if !suffix.chars().all(|c| c == 'C') || suffix.len() > 2 {
        return None;
    }
    let mut k = Keyword {
        base,
        dim: Dim::Three,
        st: false,
        u_tex: false,
        vertex_colors: 0,
        normals: false,
        face_colors: 0,
        wrap_u: false,
        wrap_v: false,
        size: false,
        object_colors: suffix.len(),
    };
    let (mut four, mut n, mut z) = (false, false, false);
    let mut chars = prefix.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            'S' if chars.peek() == Some(&'T') => {
                chars.next();
                k.st = true;
            }
            'S' => k.size = true,
            'U' => k.u_tex = true,
            'C' => k.vertex_colors += 1,
            'N' => k.normals = true,
            'Z' => z = true,
            'D' => k.face_colors += 1,
            '3' => {}
            '4' => four = true,
            'u' => k.wrap_u = true,
            'v' => k.wrap_v = true,
            'n' => n = true,
            _ => return None,
        }
    }
    if k.vertex_colors > 2 || k.face_colors > 2 || (z && (four || n)) {
        return None;
    }
    k.dim = match (z, four, n) {
        (true, ..) => Dim::ZOnly,
        (_, four, true) => Dim::N { homogeneous: four },
        (_, true, false) => Dim::Four,
        _ => Dim::Three,
    };
    if matches!(base, Base::List | Base::Frames) && tok != name {
        return None;
    }
    Some(k)
}
