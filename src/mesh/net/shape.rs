//! A net as something to look at: the whole unfolding at fold t as a [`Mesh4`] whose
//! flat net lies in the 3-space w = const (so the 3D camera sees it undistorted), and
//! the flat net's cells as 3D solids for the overlap check and for 3D files.

use glam::{DMat4, DVec3, DVec4, Vec4};

use super::geometry::{Rigid, plane_rotation};
use super::overlap::Solid;
use super::{Net, NetError};
use crate::mesh::{Mesh4, face_edges};

/// The edges of the faces cells turn about: a warm gold that reads on every palette.
const HINGE_COLOR: [f32; 4] = [1.0, 0.78, 0.2, 1.0];

/// One cell of the flat net in its 3-space: corners, and faces as cycles of them.
#[derive(Clone, Debug, PartialEq)]
pub struct FlatCell {
    /// The cell's index in the mesh.
    pub cell: usize,
    /// Its type (0 when the mesh has none).
    pub cell_type: u32,
    /// Its corners, in the order of [`Net::cell_ids`], centred on the whole net.
    pub points: Vec<DVec3>,
    /// Its faces, as indices into `points`.
    pub faces: Vec<Vec<usize>>,
}

/// The turn that takes the root's normal onto +w: the flat net then lies in w = const.
fn to_w(normal: DVec4) -> DMat4 {
    let cos = normal.dot(DVec4::W).clamp(-1.0, 1.0);
    let rest = DVec4::W - cos * normal;
    if rest.length() > 1e-12 {
        plane_rotation(normal, rest.normalize(), cos.acos())
    } else if cos > 0.0 {
        DMat4::IDENTITY
    } else {
        plane_rotation(normal, DVec4::X, std::f64::consts::PI)
    }
}

impl Net {
    /// Each cell's faces as cycles of indices into its row of ids.
    fn local_faces(&self, cell: usize) -> Vec<Vec<usize>> {
        let ids = &self.geometry[cell].ids;
        self.cells[cell]
            .iter()
            .map(|&f| {
                self.faces[f as usize]
                    .iter()
                    .map(|v| ids.binary_search(v).unwrap_or(0))
                    .collect()
            })
            .collect()
    }

    /// The frame the net is shown in: the root's normal turned onto +w, then the flat
    /// net's middle moved onto the w axis by the fraction `t` (so t = 0 is the polychoron
    /// about its own centre, and t = 1 the net about its own).
    fn shown_frame(&self, t: f64) -> Rigid {
        let m = to_w(self.geometry[self.root].normal);
        let flat = super::motions(&self.tree, &self.hinges, 1.0);
        let (mut lo, mut hi) = (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY));
        for (g, motion) in self.geometry.iter().zip(&flat) {
            for &v in &g.ids {
                let p = (m * motion.apply(self.vertices[v as usize])).truncate();
                lo = lo.min(p);
                hi = hi.max(p);
            }
        }
        let middle = ((lo + hi) * 0.5).extend(0.0);
        Rigid { m, o: -middle * t }
    }

    /// The unit normal of the root cell's 3-flat, away from the mesh's centre, in the
    /// coordinates of [`Self::mesh`] (whose frame turns it onto +w): the flat net lies in
    /// that 3-flat, so it shows undistorted where this points at the 4D eye.
    #[must_use]
    pub fn shown_root_normal(&self) -> DVec4 {
        // The frame's turn alone: its move of the net's middle changes no direction, and
        // finding that middle visits every vertex (this runs every frame of the window).
        let normal = self.geometry[self.root].normal;
        to_w(normal) * normal
    }

    /// The unfolding at fold `t` as a mesh: each cell with its own copies of its
    /// vertices, its faces and edges, its type; the hinges' edges in gold.
    pub fn mesh(&self, t: f64) -> Result<Mesh4, NetError> {
        let motions = self.motions(t)?;
        let frame = self.shown_frame(t);
        let hinge_faces: Vec<Option<usize>> = self.hinge_faces();
        // A face is a hinge in the child that turns about it and in the parent it joins.
        let mut hinge_in = vec![Vec::new(); self.cells.len()];
        for (child, face) in hinge_faces.iter().enumerate() {
            if let (Some(face), Some((parent, _))) = (face, self.tree.parent[child]) {
                hinge_in[child].push(*face);
                hinge_in[parent].push(*face);
            }
        }
        let mut vertices = Vec::new();
        let mut faces = Vec::new();
        let mut edges = Vec::new();
        let mut edge_colors = Vec::new();
        let mut cells = Vec::new();
        let mut normals = Vec::new();
        for (c, g) in self.geometry.iter().enumerate() {
            let base = vertices.len() as u32;
            let motion = frame.after(&motions[c]);
            let n = motion.m * g.normal;
            normals.push(Vec4::new(n.x as f32, n.y as f32, n.z as f32, n.w as f32));
            vertices.extend(g.ids.iter().map(|&v| {
                let p = motion.apply(self.vertices[v as usize]);
                Vec4::new(p.x as f32, p.y as f32, p.z as f32, p.w as f32)
            }));
            let mut seen = std::collections::BTreeMap::new();
            let mut cell = Vec::new();
            for (&f, local) in self.cells[c].iter().zip(self.local_faces(c)) {
                let face: Vec<u32> = local.iter().map(|&i| base + i as u32).collect();
                let hinge = hinge_in[c].contains(&(f as usize));
                for [a, b] in face_edges(&face) {
                    let key = [a.min(b), a.max(b)];
                    let slot = *seen.entry(key).or_insert_with(|| {
                        edges.push(key);
                        edge_colors.push([0.0; 4]);
                        edges.len() - 1
                    });
                    if hinge {
                        edge_colors[slot] = HINGE_COLOR;
                    }
                }
                cell.push(faces.len() as u32);
                faces.push(face);
            }
            cells.push(cell);
        }
        let mesh = Mesh4::new(
            format!("net of {}", self.name),
            vertices,
            edges,
            faces,
            cells,
        )
        .and_then(|m| m.with_edge_colors(edge_colors))
        .and_then(|m| m.with_cell_normals(normals))
        .and_then(|m| {
            if self.type_names.is_empty() {
                Ok(m)
            } else {
                m.with_cell_types(self.cell_types.clone(), self.type_names.clone())
            }
        })
        .map_err(NetError::Mesh)?;
        Ok(if self.star {
            mesh.marked_self_intersecting()
        } else {
            mesh
        })
    }

    /// The flat net's cells in its own 3-space, centred on the net, in the mesh's units.
    #[must_use]
    pub fn flat_cells(&self) -> Vec<FlatCell> {
        let flat = super::motions(&self.tree, &self.hinges, 1.0);
        let frame = self.shown_frame(1.0);
        self.geometry
            .iter()
            .enumerate()
            .map(|(c, g)| {
                let motion = frame.after(&flat[c]);
                FlatCell {
                    cell: c,
                    cell_type: self.cell_types[c],
                    points: g
                        .ids
                        .iter()
                        .map(|&v| motion.apply(self.vertices[v as usize]).truncate())
                        .collect(),
                    faces: self.local_faces(c),
                }
            })
            .collect()
    }
}

/// The cells moved by `motions` (the flat net's), as solids in the root's 3-space.
pub(super) fn solids(net: &Net, motions: &[Rigid]) -> Vec<Solid> {
    let m = to_w(net.geometry[net.root].normal);
    net.geometry
        .iter()
        .enumerate()
        .map(|(c, g)| {
            let points = g
                .ids
                .iter()
                .map(|&v| (m * motions[c].apply(net.vertices[v as usize])).truncate())
                .collect();
            Solid::new(points, &net.local_faces(c))
        })
        .collect()
}
