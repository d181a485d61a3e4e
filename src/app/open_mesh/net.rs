//! The open mesh's net: made again when the mesh, the root or the tree changes, what its
//! search found, and the net mesh the view shows.

use std::sync::Arc;

use super::OpenMesh;

/// The open mesh's net, built once per source, root and tree.
#[derive(Debug)]
pub(super) struct NetCache {
    /// The mesh it was made from: [`OpenMesh`]'s count of meshes opened then.
    pub(super) source: u64,
    /// Which net this is, counted over the session: the shown mesh is made again for a
    /// new one, even when its root, tree and fold equal the last one's.
    pub(super) build: u64,
    pub(super) root: Option<u32>,
    pub(super) seed: u64,
    pub(super) built: Result<Arc<crate::mesh::net::Net>, String>,
}

impl OpenMesh {
    /// The net to show, when the settings show one and it could be made.
    pub(super) fn shown_net(&self) -> Option<Arc<crate::mesh::net::Net>> {
        if !self.net_view.shown {
            return None;
        }
        // Never the last mesh's net: a mesh opened with the net unfolded showed the old
        // mesh's net until the fold moved.
        let net = self.net.as_ref().filter(|n| n.source == self.opened)?;
        net.built.as_ref().ok().cloned()
    }

    /// The facts of a picked element `e` of the shown mesh. A cell of a shown net is
    /// described as the open mesh's cell of the same index (the net keeps the cells'
    /// order): its card named the net's copy, centred where the unfolding put it, with no
    /// neighbours.
    #[must_use]
    pub fn facts_of(&self, e: crate::scene::pick::Element) -> String {
        use crate::scene::pick::Element;
        let describe = crate::scene::pick_facts::describe;
        match e {
            Element::Cell(c) if self.shown_net().is_some() && c < self.source.cells().len() => {
                describe(&self.source, e)
                    .map(|f| format!("{f}; shown in its net"))
                    .unwrap_or_default()
            }
            _ => describe(&self.shown, e).unwrap_or_default(),
        }
    }

    /// Follows the net settings: the net is made again when the mesh, the root or the
    /// tree changed. Returns what the search found, or why there is no net (and then
    /// turns the net off).
    pub fn follow_net(
        &mut self,
        settings: &mut crate::scene::NetSettings,
    ) -> Option<crate::state::Message> {
        let was_shown = self.net_view.shown;
        self.net_view = *settings;
        if !settings.shown {
            // Said, so the status bar no longer names the net that is gone.
            return was_shown.then(|| {
                crate::state::Message::info(format!(
                    "The net is off: {} is shown whole.",
                    self.source.name()
                ))
            });
        }
        let source = self.opened;
        let fresh = self.net.as_ref().is_some_and(|n| {
            n.source == source && n.root == settings.root && n.seed == settings.seed
        });
        if fresh {
            return None;
        }
        let mut options = settings.options();
        // A few tries for the biggest forms, so the window never waits long.
        if self.source.cells().len() > 1000 {
            options.tries = 4;
        }
        let built = crate::mesh::net::Net::new(&self.source, &options).map(Arc::new);
        let said = match &built {
            Ok(n) if n.search().overlaps.unwrap_or(0) > 0 => crate::state::Message::warning(
                format!("Net of {}: {}.", self.source.name(), n.search().describe()),
            ),
            Ok(n) => crate::state::Message::info(format!(
                "Net of {}, from cell {}: {}.",
                self.source.name(),
                n.root(),
                n.search().describe()
            )),
            Err(e) => {
                settings.shown = false;
                self.net_view.shown = false;
                // Often the net left on from the last mesh (a surface has no cells, an
                // implicit shape may have a flat one): a warning in the status bar that
                // says the switch is off, no toast over the view.
                crate::state::Message::warning(format!("No net: {e}. Show the net is off."))
            }
        };
        self.net_builds += 1;
        self.net = Some(NetCache {
            source,
            build: self.net_builds,
            root: settings.root,
            seed: settings.seed,
            built: built.map_err(|e| e.to_string()),
        });
        Some(said)
    }

    /// Follows the cells the user hid or highlighted (drawn from the next refresh).
    pub fn follow_marks(&mut self, marks: &crate::scene::CellMarks) {
        if self.marks != *marks {
            self.marks.clone_from(marks);
        }
    }

    /// Colours the shown mesh by orbit, or not, at the next refresh.
    pub fn follow_orbit_colors(&mut self, on: bool) {
        self.orbit_colors = on;
    }

    /// What colouring by orbit did to the shown mesh (`None` while it is off).
    #[must_use]
    pub fn orbit_summary(&self) -> Option<crate::mesh::OrbitSummary> {
        self.orbit_summary
    }

    /// The line to tell the user, once, when colouring by orbit was turned on or the mesh
    /// it colours changed.
    pub fn take_orbit_line(&mut self) -> Option<String> {
        // Compared as numbers each frame; worded only when it changed.
        if self.orbit_summary == self.orbit_said {
            return None;
        }
        self.orbit_said = self.orbit_summary;
        self.orbit_said.map(|s| s.describe())
    }

    /// The outward normal of the shown net's root 3-flat, where the flat net lies, in the
    /// shown mesh's coordinates.
    #[must_use]
    pub fn net_root_normal(&self) -> Option<glam::DVec4> {
        self.shown_net().map(|n| n.shown_root_normal())
    }

    /// Whether the net made for the open mesh has overlapping cells.
    #[must_use]
    pub fn net_overlaps(&self) -> bool {
        self.net
            .as_ref()
            .filter(|n| n.source == self.opened)
            .and_then(|n| n.built.as_ref().ok())
            .is_some_and(|n| n.search().overlaps.unwrap_or(0) > 0)
    }

    /// The cells that overlap in the open mesh's flat net, if it has one.
    #[must_use]
    pub fn overlapping_cells(&self) -> Option<Vec<usize>> {
        let net = self.net.as_ref().filter(|n| n.source == self.opened)?;
        net.built.as_ref().ok().map(|n| n.overlapping_cells())
    }

    /// What the net's search found, or why there is no net, for the Net section.
    #[must_use]
    pub fn net_status(&self) -> Option<String> {
        let n = self.net.as_ref().filter(|n| n.source == self.opened)?;
        Some(match &n.built {
            Ok(net) => format!("Root cell {}: {}.", net.root(), net.search().describe()),
            Err(e) => format!("No net: {e}."),
        })
    }
}
