//! The net settings: whether the projection shows the polychoron unfolded into its net,
//! how far (the fold, a keyframe channel like the slice offset), from which root cell and
//! which tree.

use std::ops::RangeInclusive;

/// The fold: 0 the polychoron, 1 the flat net.
pub const FOLD: RangeInclusive<f32> = 0.0..=1.0;

/// The net settings.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct NetSettings {
    /// Show the net instead of the polychoron (a mode of the projection and the slice).
    pub shown: bool,
    /// How far the cells are unfolded: 0 folded, 1 flat.
    pub fold: f32,
    /// The root cell, which stays in place (cell 0 when `None`).
    pub root: Option<u32>,
    /// Which tree: 0 the search's first choice; S > 0 the random trees from S on.
    pub seed: u64,
}

impl NetSettings {
    /// The fold in its range, or a message naming it.
    pub fn validate(&self, prefix: &str) -> Result<(), String> {
        super::limits::check(&format!("{prefix}fold"), self.fold, &FOLD).map(|_| ())
    }

    /// The fold forced into range (NaN → 0).
    #[must_use]
    pub fn sanitized(self) -> Self {
        Self {
            fold: super::limits::clamp(self.fold, &FOLD, 0.0),
            ..self
        }
    }

    /// The net's options for `mesh::net`.
    #[must_use]
    pub fn options(&self) -> crate::mesh::net::NetOptions {
        crate::mesh::net::NetOptions {
            root: self.root.map(|r| r as usize),
            seed: self.seed,
            ..crate::mesh::net::NetOptions::default()
        }
    }
}

/// What the projection draws for `mesh` under `net`: the net at its fold when shown,
/// else the mesh itself.
pub fn shown_mesh(
    mesh: &crate::mesh::Mesh4,
    net: &NetSettings,
) -> Result<Option<crate::mesh::Mesh4>, crate::mesh::net::NetError> {
    if !net.shown {
        return Ok(None);
    }
    let unfolded = crate::mesh::net::Net::new(mesh, &net.options())?;
    unfolded.mesh(f64::from(net.fold)).map(Some)
}

/// The shortest turn that lays a net flat in the view's 3-space, after `rot`: it takes the
/// normal of the net's root 3-flat, `normal` in the shown mesh's coordinates, onto the 4D
/// eye's axis (+w, or −w when that is nearer: either way the net lies at one w, which a
/// perspective from the eye only scales). Also returns the angle turned, degrees: how far
/// the net is tilted from the view's 3-space. Fails on a zero or non-finite normal.
pub fn lay_flat(
    normal: glam::DVec4,
    rot: &crate::math::Rot4,
) -> Result<(crate::math::Rot4, f64), crate::math::MathError> {
    let world = rot.rotate(normal);
    let axis = if world.w < 0.0 {
        -glam::DVec4::W
    } else {
        glam::DVec4::W
    };
    crate::math::Rot4::turn_onto(world, axis).map(|(turn, angle)| (turn, angle.to_degrees()))
}
