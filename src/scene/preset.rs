//! Style presets: translucent (the default), solid cells, wireframe, and the surface look
//! that Meshview and Geomview data read best in. Each preset's defaults scale with the
//! mesh: no vertex dots on thousands of vertices, thinner edges as the count grows, and
//! back-cell culling and 4D lighting for big polytopes, so they show their cells at once.
//! The user's edits are kept per preset by the viewer's state, so switching never
//! overwrites them.

use super::{LightingMode, Style};

/// A named starting point for the style.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum StylePreset {
    /// Translucent faces, edges and vertex dots, coloured by 4D depth.
    #[default]
    Translucent,
    /// Opaque shrunk cells with a depth test, lit in 4D and 3D, back cells culled.
    Solid,
    /// Edges only.
    Wire,
    /// For surfaces from files: translucent faces and thin grid lines, no dots.
    Surface,
}

super::names::named_enum!(
    StylePreset,
    [
        ("translucent", StylePreset::Translucent),
        ("solid", StylePreset::Solid),
        ("wire", StylePreset::Wire),
        ("surface", StylePreset::Surface)
    ]
);

/// The size of a mesh, as the presets scale to it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct MeshSize {
    /// Vertices.
    pub vertices: usize,
    /// Edges.
    pub edges: usize,
    /// Whether it has cells (a polytope).
    pub cells: bool,
}

impl MeshSize {
    /// The size of `mesh`.
    #[must_use]
    pub fn of(mesh: &crate::mesh::Mesh4) -> Self {
        Self {
            vertices: mesh.vertices().len(),
            edges: mesh.edges().len(),
            cells: !mesh.cells().is_empty(),
        }
    }
}

/// Above this many vertices a mesh is big: no dots, culling and lighting for polytopes.
pub const BIG_MESH_VERTICES: usize = 2000;

/// Above this many edges a mesh is big too.
pub const BIG_MESH_EDGES: usize = 3000;

impl MeshSize {
    /// Big: thousands of vertices or edges.
    #[must_use]
    pub fn is_big(self) -> bool {
        self.vertices > BIG_MESH_VERTICES || self.edges > BIG_MESH_EDGES
    }

    /// A big polytope: translucent it is a blob, solid its cells show.
    #[must_use]
    pub fn is_big_polytope(self) -> bool {
        self.cells && self.is_big()
    }
}

impl StylePreset {
    /// The presets a user picks from (the surface look comes with surface files).
    pub const CHOICES: [Self; 3] = [Self::Translucent, Self::Solid, Self::Wire];

    /// The menu name.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Translucent => "Translucent",
            Self::Solid => "Solid",
            Self::Wire => "Wire",
            Self::Surface => "Surface",
        }
    }

    /// The preset to start a mesh of `size` in: solid cells for a big polytope (the
    /// omnitruncated 120-cell, the rectified 600-cell), else translucent.
    #[must_use]
    pub fn default_for(size: MeshSize) -> Self {
        if size.is_big_polytope() {
            Self::Solid
        } else {
            Self::Translucent
        }
    }

    /// The preset's style for a mesh of `size`.
    #[must_use]
    pub fn style_for(self, size: MeshSize) -> Style {
        let big = size.is_big();
        let mut s = Style {
            // Thinner edges as they crowd: 2.5 px up to 3000 edges, then down to 1 px.
            edge_width: match size.edges {
                0..=3000 => 2.5,
                3001..=20_000 => 1.5,
                _ => 1.0,
            },
            vertices: !big,
            ..Style::default()
        };
        if big && size.cells {
            s.cells.cull_back = true;
            s.lighting.mode = LightingMode::FourD;
        }
        match self {
            Self::Translucent => {}
            Self::Solid => {
                s.solid = true;
                s.vertices = false;
                s.face_opacity = 1.0;
                s.color_by_w = false;
                s.cells.shrink = 0.8;
                s.cells.cull_back = true;
                s.cells.color_by_type = true;
                s.lighting.mode = LightingMode::Both;
                s.edge_width = s.edge_width.min(1.2);
            }
            Self::Wire => {
                s.faces = false;
                s.vertices = false;
            }
            Self::Surface => {
                s.vertices = false;
                s.edge_width = 1.2;
                s.faces = true;
                s.face_opacity = 0.3;
            }
        }
        s
    }
}
