//! The slice settings: which view shows (the projection, the section by the hyperplane
//! w = h, or both side by side), the offset h, how the section's faces are coloured, and
//! whether the projection shows the hyperplane's trace.

/// Which view the picture shows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ViewMode {
    /// The 4D → 3D projection.
    #[default]
    Projection,
    /// The section by w = h, a solid in the hyperplane.
    Slice,
    /// Both, side by side: the projection left, the slice right.
    Both,
    /// The 4D eye's retina: the volume where each point shows the first cell its 4D ray
    /// meets, as layers composited in the 3D camera.
    Retina,
}

super::names::named_enum!(
    ViewMode,
    [
        ("projection", ViewMode::Projection),
        ("slice", ViewMode::Slice),
        ("both", ViewMode::Both),
        ("retina", ViewMode::Retina)
    ]
);

impl ViewMode {
    /// Every mode, in menu order.
    pub const ALL: [Self; 4] = [Self::Projection, Self::Slice, Self::Both, Self::Retina];

    /// The menu name.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Projection => "Projection",
            Self::Slice => "Slice",
            Self::Both => "Both",
            Self::Retina => "Retina",
        }
    }
}

/// How the section's faces are coloured.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SliceColor {
    /// By the cell they come from: its colour from the file, else its type's.
    #[default]
    Cell,
    /// By the cell's 4D normal after the turn, (x, y, z) as RGB.
    Normal,
}

/// The slice settings.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SliceSettings {
    /// Which view shows.
    pub mode: ViewMode,
    /// The hyperplane w = offset after the turn, in circumradii.
    pub offset: f32,
    /// How faces are coloured.
    pub color: SliceColor,
    /// Draw the hyperplane's trace (the section's outline) in the projection (off by
    /// default, so a plain projection is drawn as it always was).
    pub trace: bool,
}

impl Default for SliceSettings {
    fn default() -> Self {
        Self {
            mode: ViewMode::Projection,
            offset: 0.0,
            color: SliceColor::Cell,
            trace: false,
        }
    }
}

impl SliceSettings {
    /// Whether the hyperplane w = offset shows: as the slice, or as its trace in the
    /// projection. The retina sees the whole object, so no hyperplane cuts it there.
    #[must_use]
    pub fn shows_hyperplane(&self) -> bool {
        match self.mode {
            ViewMode::Slice | ViewMode::Both => true,
            ViewMode::Projection => self.trace,
            ViewMode::Retina => false,
        }
    }

    /// The offset in its range, or a message naming it.
    pub fn validate(&self, prefix: &str) -> Result<(), String> {
        super::limits::check(
            &format!("{prefix}offset"),
            self.offset,
            &super::limits::SLICE_OFFSET,
        )
        .map(|_| ())
    }

    /// The offset forced into range (NaN → 0).
    #[must_use]
    pub fn sanitized(self) -> Self {
        Self {
            offset: super::limits::clamp(self.offset, &super::limits::SLICE_OFFSET, 0.0),
            ..self
        }
    }
}
