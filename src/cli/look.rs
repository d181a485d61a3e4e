//! The look flags that `render` and `animate` share: lighting, back-cell culling with a
//! threshold, the 4D-depth window and the colouring. Each value outside its range is an
//! error naming the flag.

use crate::scene::{LightingMode, Style, limits};

/// What the faces are coloured by.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ColorBy {
    /// The cell's type (its Wythoffian cell).
    Type,
    /// The cell's 4D normal after the turn.
    Normal,
    /// 4D depth, w after the turn, through the palette.
    W,
    /// The Hopf fibre: where the Hopf map sends each point on S².
    Hopf,
    /// The orbit under the symmetry group: faces, edges and vertices (faces by their kind
    /// of polygon where the group is unknown); cells of one type so neighbours differ.
    Orbit,
}

/// The shared look flags.
#[derive(Debug, Default, clap::Args)]
pub struct LookArgs {
    /// A style preset to start from, scaled to the mesh (the other flags then apply).
    #[arg(long, value_parser = super::number::named::<crate::scene::StylePreset>())]
    pub style: Option<crate::scene::StylePreset>,
    /// Lighting: 4d (each cell's faces by its 4D normal), 3d (projected triangles by their
    /// 3D normals), both, or none.
    #[arg(long, value_parser = super::number::named::<LightingMode>())]
    pub lighting: Option<LightingMode>,
    /// The direction toward the light in the 4D view frame, w x y z (normalised).
    #[arg(value_parser = super::number::f32_arg, long, num_args = 4, value_names = ["W", "X", "Y", "Z"], allow_negative_numbers = true)]
    pub light: Option<Vec<f32>>,
    /// Specular strength against the 4D eye, 0..1.
    #[arg(value_parser = super::number::f32_arg, long)]
    pub specular: Option<f32>,
    /// Hide cells facing away from the 4D eye, keeping those whose normal makes more than
    /// this cosine (−1..1) with the direction to the eye.
    #[arg(value_parser = super::number::f32_arg, long, value_name = "T", allow_negative_numbers = true)]
    pub cull: Option<f32>,
    /// Draw only what lies between these w values after the turn (unit circumradius).
    #[arg(value_parser = super::number::f32_arg, long, num_args = 2, value_names = ["A", "B"], allow_negative_numbers = true)]
    pub w_range: Option<Vec<f32>>,
    /// Colour by cell type, 4D normal, w, or Hopf fibre.
    #[arg(long, value_enum)]
    pub color_by: Option<ColorBy>,
}

impl LookArgs {
    /// Applies the flags to `style`, refusing values out of range.
    pub fn apply(&self, style: &mut Style) -> anyhow::Result<()> {
        let ranged = |flag: &str, v: f32, r| limits::check(flag, v, r).map_err(anyhow::Error::msg);
        if let Some(m) = self.lighting {
            style.lighting.mode = m;
        }
        if let Some(s) = self.specular {
            style.lighting.specular = ranged("--specular", s, &limits::UNIT)?;
        }
        if let Some(l) = &self.light {
            let [w, x, y, z] = <[f32; 4]>::try_from(l.as_slice())
                .map_err(|_| anyhow::anyhow!("--light takes 4 numbers (w x y z)"))?;
            style.lighting.light = [x, y, z, w];
            style.lighting.validate("--").map_err(anyhow::Error::msg)?;
        }
        if let Some(t) = self.cull {
            style.cells.cull_threshold = ranged("--cull", t, &limits::COSINE)?;
            style.cells.cull_back = true;
        }
        if let Some(r) = &self.w_range {
            let [a, b] = <[f32; 2]>::try_from(r.as_slice())
                .map_err(|_| anyhow::anyhow!("--w-range takes 2 numbers (from to)"))?;
            ranged("--w-range start", a, &limits::W_RANGE)?;
            ranged("--w-range end", b, &limits::W_RANGE)?;
            if a >= b {
                anyhow::bail!("--w-range {a} {b} is empty: the first must be below the second");
            }
            style.w_range = [a, b];
        }
        if let Some(c) = self.color_by {
            style.cells.color_by_type = c == ColorBy::Type;
            style.cells.color_by_normal = c == ColorBy::Normal;
            style.color_by_hopf = c == ColorBy::Hopf;
            style.color_by_orbit = c == ColorBy::Orbit;
            style.color_by_w = matches!(c, ColorBy::W | ColorBy::Type);
        }
        Ok(())
    }
}
