//! `--view` for `render` and `animate`: the scene's view modes and the net, which is a
//! mode of the projection (the mesh unfolded), with its fold, root and tree.

use crate::scene::{Scene, ViewMode};

/// What `--view` names.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ViewArg {
    /// The 4D → 3D projection.
    Projection,
    /// The section by w = h.
    Slice,
    /// Projection and slice side by side.
    Both,
    /// The projection of the net: the cells unfolded by --fold (0 folded, 1 flat).
    Net,
    /// The 4D eye's retina: each point shows the first cell its 4D ray meets, in --layers
    /// layers.
    Retina,
}

/// The retina's flags.
#[derive(Debug, Default, clap::Args)]
pub struct RetinaArgs {
    /// The retina's layers along the camera's axis (2 to 256; 32 by default).
    #[arg(long)]
    pub layers: Option<u32>,
    /// The retina shows only where one seen cell meets another (thin shells).
    #[arg(long)]
    pub retina_boundaries: bool,
}

impl RetinaArgs {
    /// Puts the flags into `scene`, refusing a layer count out of range.
    pub fn apply(&self, scene: &mut Scene) -> anyhow::Result<()> {
        if let Some(layers) = self.layers {
            let settings = crate::scene::retina::RetinaSettings {
                layers,
                ..scene.retina
            };
            settings.validate("--").map_err(anyhow::Error::msg)?;
            scene.retina = settings;
        }
        scene.retina.boundaries |= self.retina_boundaries;
        Ok(())
    }
}

/// The net's flags.
#[derive(Debug, Default, clap::Args)]
pub struct NetViewArgs {
    /// The net's fold, 0 (the polychoron) to 1 (the flat net); shows the net.
    #[arg(long, value_parser = super::number::f32_arg)]
    pub fold: Option<f32>,
    /// The net's root cell (cells in 4OFF order); shows the net.
    #[arg(long)]
    pub root: Option<u32>,
    /// The net's tree: 0 the search's first choice, S > 0 random trees from S; shows the
    /// net.
    #[arg(long)]
    pub net_seed: Option<u64>,
}

impl NetViewArgs {
    /// Puts the flags into `scene`, refusing a fold out of range.
    pub fn apply(&self, view: Option<ViewArg>, scene: &mut Scene) -> anyhow::Result<()> {
        match view {
            Some(ViewArg::Projection) => scene.slice.mode = ViewMode::Projection,
            Some(ViewArg::Slice) => scene.slice.mode = ViewMode::Slice,
            Some(ViewArg::Both) => scene.slice.mode = ViewMode::Both,
            Some(ViewArg::Retina) => scene.slice.mode = ViewMode::Retina,
            Some(ViewArg::Net) => {
                scene.slice.mode = ViewMode::Projection;
                scene.net.shown = true;
            }
            None => {}
        }
        if let Some(fold) = self.fold {
            crate::scene::limits::check("--fold", fold, &crate::scene::net::FOLD)
                .map_err(anyhow::Error::msg)?;
            scene.net.fold = fold;
            scene.net.shown = true;
        }
        if let Some(root) = self.root {
            scene.net.root = Some(root);
            scene.net.shown = true;
        }
        if let Some(seed) = self.net_seed {
            scene.net.seed = seed;
            scene.net.shown = true;
        }
        Ok(())
    }
}
