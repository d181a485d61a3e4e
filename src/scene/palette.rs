//! Palettes for colouring by 4D depth.
//!
//! Viridis and plasma are 8 evenly spaced sRGB stops of the matplotlib colour maps of those
//! names; rainbow is Meshview's hue sweep from blue to red. All run from far
//! (w = −1) to near the 4D eye (w = +1). The shader gets the same stops in its uniform, so
//! the legend in the UI and the picture agree by construction.

/// A 4D-depth palette.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Palette {
    /// Blue-violet to yellow; perceptually uniform, readable in greyscale and by most
    /// colour-blind viewers.
    #[default]
    Viridis,
    /// Deep blue through magenta to yellow.
    Plasma,
    /// Blue through cyan, green and yellow to red: Meshview's default rainbow, for pictures
    /// that match its figures (not perceptually uniform).
    Rainbow,
}

super::names::named_enum!(
    Palette,
    [
        ("viridis", Palette::Viridis),
        ("plasma", Palette::Plasma),
        ("rainbow", Palette::Rainbow)
    ]
);

impl Palette {
    /// All palettes, for menus.
    pub const ALL: [Self; 3] = [Self::Viridis, Self::Plasma, Self::Rainbow];

    /// The name shown in menus.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Viridis => "viridis",
            Self::Plasma => "plasma",
            Self::Rainbow => "rainbow",
        }
    }

    /// The 8 stops, sRGB 0..1.
    #[must_use]
    pub const fn stops(self) -> [[f32; 3]; 8] {
        match self {
            Self::Viridis => [
                [0.267, 0.005, 0.329],
                [0.275, 0.196, 0.494],
                [0.212, 0.361, 0.553],
                [0.153, 0.498, 0.557],
                [0.122, 0.631, 0.529],
                [0.290, 0.757, 0.427],
                [0.627, 0.855, 0.224],
                [0.993, 0.906, 0.144],
            ],
            Self::Plasma => [
                [0.050, 0.030, 0.528],
                [0.327, 0.008, 0.639],
                [0.545, 0.039, 0.647],
                [0.722, 0.196, 0.537],
                [0.859, 0.361, 0.408],
                [0.957, 0.533, 0.286],
                [0.996, 0.741, 0.165],
                [0.940, 0.975, 0.131],
            ],
            Self::Rainbow => [
                [0.000, 0.000, 1.000],
                [0.000, 0.571, 1.000],
                [0.000, 1.000, 0.857],
                [0.000, 1.000, 0.286],
                [0.286, 1.000, 0.000],
                [0.857, 1.000, 0.000],
                [1.000, 0.571, 0.000],
                [1.000, 0.000, 0.000],
            ],
        }
    }

    /// The colour at t in [0, 1], interpolated as the shader does.
    #[must_use]
    pub fn at(self, t: f32) -> [f32; 3] {
        let stops = self.stops();
        let x = t.clamp(0.0, 1.0) * 7.0;
        let i = (x as usize).min(6);
        let f = x - i as f32;
        std::array::from_fn(|c| stops[i][c] + (stops[i + 1][c] - stops[i][c]) * f)
    }
}
