//! A mesh's GPU buffers, uploaded once per mesh whatever its size.

use wgpu::util::DeviceExt;

use super::MeshPlan;
use super::cell_runs::{CellRuns, DrawRuns};
use super::gold_records::GoldRecords;
use super::vertex::{CellEdge, CellTriangle, EdgeVertex, FaceTriangle, PointVertex};
use crate::mesh::Mesh4;

/// The vertex buffers of one mesh: edge instances (both ends, colour), vertex positions, triangle
/// instances (three corners) and the edge index list for the 1-px line baseline.
#[derive(Debug)]
pub struct GpuMesh {
    /// Identifies the uploaded mesh, so a frame with the same key uploads nothing.
    pub key: u64,
    pub(crate) edges: wgpu::Buffer,
    pub(crate) edge_count: u32,
    pub(crate) points: wgpu::Buffer,
    pub(crate) point_count: u32,
    pub(crate) triangles: wgpu::Buffer,
    pub(crate) triangle_count: u32,
    /// The face each triangle belongs to (CPU side: the GPU pick's ids name triangles).
    triangle_faces: Vec<u32>,
    pub(crate) line_indices: wgpu::Buffer,
    /// The benchmarks' 1-px lines: every vertex (the dots' buffer leaves out those only
    /// hidden cells hold, which the line indices would still name) and every edge.
    pub(crate) line_points: wgpu::Buffer,
    pub(crate) line_count: u32,
    /// Per cell, per triangle of its faces: three corners, the cell's centroid, normal
    /// and type (6 vec4).
    pub(crate) cell_triangles: wgpu::Buffer,
    pub(crate) cell_triangle_count: u32,
    /// Per cell, per edge of its faces: two ends, centroid, normal, type (5 vec4).
    pub(crate) cell_edges: wgpu::Buffer,
    pub(crate) cell_edge_count: u32,
    /// Where each cell's triangles and edges lie in the cell buffers, and what its culling
    /// needs: lets a frame leave out the cells the shader would hide.
    pub(crate) cell_runs: CellRuns,
    /// The mesh's circumradius, for the uniform's scale.
    pub circumradius: f32,
    /// Every vertex lies on the circumsphere: edges may be drawn as curved arcs.
    pub on_sphere: bool,
    /// The straight layers unrolled for drawing without instancing, where they fit.
    pub(crate) unrolled: Unrolled,
    /// Bytes uploaded for this mesh.
    pub bytes: u64,
    /// The cell layers were left out: they do not fit the device's buffers.
    pub cells_dropped: bool,
    /// The runs of the cells highlighted by the user (or picked): drawn again in gold over
    /// the plain layers where the style does not draw cell by cell.
    pub(crate) highlights: DrawRuns,
    /// The highlighted cells as plain records, for the views that bend (empty where the
    /// mesh is not on its sphere, or nothing is highlighted): see [`GoldRecords`].
    pub(crate) gold_edges: wgpu::Buffer,
    pub(crate) gold_edge_count: u32,
    pub(crate) gold_triangles: wgpu::Buffer,
    pub(crate) gold_triangle_count: u32,
}

impl GpuMesh {
    /// The face of the GPU pick's id `id` (a triangle's number plus one; 0, the
    /// background, and ids past the triangles name none).
    #[must_use]
    pub fn face_of_id(&self, id: u32) -> Option<usize> {
        let t = id.checked_sub(1)?;
        self.triangle_faces.get(t as usize).map(|&f| f as usize)
    }

    /// Uploads `mesh`, with its cell layers only when `plan` says they fit.
    #[must_use]
    pub fn upload(device: &wgpu::Device, key: u64, mesh: &Mesh4, plan: MeshPlan) -> Self {
        let vs = mesh.vertices();
        // The plain faces, edges and dots that only hidden cells hold are left out (the
        // cells' own layers hide them in the shader; the plain ones are drawn once each).
        // (Whether or not the cell layers fit: the CPU pick's twin leaves them out too.)
        let shown = crate::mesh::shown_elements(mesh);
        let kept = |list: fn(&crate::mesh::ShownElements) -> &Vec<bool>, i: usize| {
            shown.is_none_or(|s| list(s).get(i) != Some(&false))
        };
        // Edges: both ends and the edge's colour from the file (alpha 0: none).
        let edge_data: Vec<EdgeVertex> = mesh
            .edges()
            .iter()
            .enumerate()
            .filter(|(i, _)| kept(|s| &s.edges, *i))
            .map(|(i, &[a, b])| EdgeVertex {
                a4: vs[a as usize].to_array(),
                b4: vs[b as usize].to_array(),
                color: mesh.edge_colors().get(i).copied().unwrap_or([0.0; 4]),
            })
            .collect();
        // Faces: three corners, the face's colour from the file (alpha 0: none), and the
        // 4D normals of the (up to two) cells it bounds (zero: none), so 4D lighting can
        // shade each face once rather than once per cell.
        let face_color = |f: usize| mesh.face_colors().get(f).copied().unwrap_or([0.0; 4]);
        let normals = face_cell_normals(mesh);
        let tri_data: Vec<FaceTriangle> = mesh
            .faces()
            .iter()
            .enumerate()
            .filter(|(fi, _)| kept(|s| &s.faces, *fi))
            .flat_map(|(fi, _)| {
                let [n1, n2] = normals.get(fi).copied().unwrap_or([[0.0; 4]; 2]);
                mesh.face_triangles(fi)
                    .into_iter()
                    .map(move |[a, b, c]| FaceTriangle {
                        a4: a.to_array(),
                        b4: b.to_array(),
                        c4: c.to_array(),
                        color: face_color(fi),
                        n1,
                        n2,
                    })
            })
            .collect();
        // The face of each triangle, in upload order: the GPU pick's ids name triangles.
        let triangle_faces: Vec<u32> = (0..mesh.faces().len())
            .filter(|&f| kept(|s| &s.faces, f))
            .flat_map(|f| std::iter::repeat_n(f as u32, mesh.face_triangles(f).len()))
            .collect();
        let point_data: Vec<PointVertex> = vs
            .iter()
            .enumerate()
            .filter(|(i, _)| kept(|s| &s.vertices, *i))
            .map(|(_, v)| PointVertex { v4: v.to_array() })
            .collect();
        // Cells: each face once per cell it bounds, so each cell can shrink on its own.
        let mut cell_tri_data: Vec<CellTriangle> = Vec::new();
        let mut cell_edge_data: Vec<CellEdge> = Vec::new();
        let mut cell_runs = CellRuns::default();
        let cells = if plan.cells { mesh.cells() } else { &[] };
        let frames = if plan.cells {
            mesh.cell_frames()
        } else {
            Vec::new()
        };
        for (i, (cell, &(centroid, normal))) in cells.iter().zip(&frames).enumerate() {
            // The type in x, the cell's index in y (exact in f32 below 2²⁴ cells), for
            // the retina's cell ids,
            // and the user's marks: z hidden, w highlighted.
            let mark = mesh.cell_mark(i);
            let flag = |bit: u8| if mark & bit != 0 { 1.0 } else { 0.0 };
            let info = [
                mesh.cell_type(i) as f32,
                i as f32,
                flag(crate::mesh::CELL_HIDDEN),
                flag(crate::mesh::CELL_HIGHLIGHTED),
            ];
            let (c, n) = (centroid.to_array(), normal.to_array());
            let counts = [cell_tri_data.len(), cell_edge_data.len()];
            let mut seen = std::collections::HashSet::new();
            for &f in cell {
                let face = &mesh.faces()[f as usize];
                let color = mesh
                    .cell_colors()
                    .get(i)
                    .copied()
                    .unwrap_or_else(|| face_color(f as usize));
                for [a, b, t] in mesh.face_triangles(f as usize) {
                    cell_tri_data.push(CellTriangle {
                        a4: a.to_array(),
                        b4: b.to_array(),
                        c4: t.to_array(),
                        centroid4: c,
                        normal4: n,
                        info,
                        color,
                    });
                }
                for [a, b] in crate::mesh::face_edges(face) {
                    if seen.insert((a.min(b), a.max(b))) {
                        cell_edge_data.push(CellEdge {
                            a4: vs[a as usize].to_array(),
                            b4: vs[b as usize].to_array(),
                            centroid4: c,
                            normal4: n,
                            info,
                        });
                    }
                }
            }
            let added = |now: usize, before: usize| (now - before) as u32;
            cell_runs.push(
                (centroid, normal),
                mesh.cell_type(i),
                mark,
                [
                    added(cell_tri_data.len(), counts[0]),
                    added(cell_edge_data.len(), counts[1]),
                ],
            );
        }
        let line_data: Vec<u32> = mesh.edges().iter().flatten().copied().collect();
        let buffer = |label: &str, contents: &[u8], usage| {
            // wgpu refuses zero-sized vertex buffers in some backends; keep one element.
            let contents = if contents.is_empty() {
                &[0u8; 16][..]
            } else {
                contents
            };
            device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some(label),
                contents,
                usage,
            })
        };
        let on_sphere = mesh.on_sphere(crate::scene::curve::ON_SPHERE_TOLERANCE);
        // Only a mesh on its sphere is ever drawn curved, and the gold is drawn only with
        // the cell layers (its runs come from them; with them it is a part of their size,
        // so it fits what the budget let them have).
        let gold = if on_sphere && plan.cells {
            GoldRecords::of(mesh, &frames, face_color)
        } else {
            GoldRecords::default()
        };
        let bytes = (std::mem::size_of_val(edge_data.as_slice())
            + std::mem::size_of_val(tri_data.as_slice())
            + std::mem::size_of_val(point_data.as_slice())
            + std::mem::size_of_val(line_data.as_slice())
            + std::mem::size_of_val(cell_tri_data.as_slice())
            + std::mem::size_of_val(cell_edge_data.as_slice())
            + std::mem::size_of_val(gold.edges.as_slice())
            + std::mem::size_of_val(gold.triangles.as_slice())) as u64;
        let highlights = cell_runs.highlighted();
        let points = buffer(
            "points",
            bytemuck::cast_slice(&point_data),
            wgpu::BufferUsages::VERTEX,
        );
        let line_points = if point_data.len() == vs.len() {
            points.clone()
        } else {
            let every: Vec<PointVertex> = vs
                .iter()
                .map(|v| PointVertex { v4: v.to_array() })
                .collect();
            buffer(
                "line points",
                bytemuck::cast_slice(&every),
                wgpu::BufferUsages::VERTEX,
            )
        };
        let unrolled = Unrolled::upload(
            device,
            &edge_data,
            &tri_data,
            &point_data,
            (&cell_tri_data, &cell_edge_data),
        );
        Self {
            key,
            bytes: bytes + unrolled.bytes(),
            unrolled,
            edges: buffer(
                "edges",
                bytemuck::cast_slice(&edge_data),
                wgpu::BufferUsages::VERTEX,
            ),
            edge_count: edge_data.len() as u32,
            line_points,
            line_count: mesh.edges().len() as u32,
            points,
            point_count: point_data.len() as u32,
            triangles: buffer(
                "triangles",
                bytemuck::cast_slice(&tri_data),
                wgpu::BufferUsages::VERTEX,
            ),
            triangle_count: tri_data.len() as u32,
            triangle_faces,
            line_indices: buffer(
                "line indices",
                bytemuck::cast_slice(&line_data),
                wgpu::BufferUsages::INDEX,
            ),
            cell_triangles: buffer(
                "cell triangles",
                bytemuck::cast_slice(&cell_tri_data),
                // The retina's binning reads them as storage, where the device has it.
                if super::retina_bins::supported(device) {
                    wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::STORAGE
                } else {
                    wgpu::BufferUsages::VERTEX
                },
            ),
            cell_triangle_count: cell_tri_data.len() as u32,
            cell_edges: buffer(
                "cell edges",
                bytemuck::cast_slice(&cell_edge_data),
                wgpu::BufferUsages::VERTEX,
            ),
            cell_edge_count: cell_edge_data.len() as u32,
            cell_runs,
            circumradius: mesh.circumradius(),
            on_sphere,
            cells_dropped: !plan.cells && !mesh.cells().is_empty(),
            highlights,
            gold_edges: buffer(
                "gold edges",
                bytemuck::cast_slice(&gold.edges),
                wgpu::BufferUsages::VERTEX,
            ),
            gold_edge_count: gold.edges.len() as u32,
            gold_triangles: buffer(
                "gold triangles",
                bytemuck::cast_slice(&gold.triangles),
                wgpu::BufferUsages::VERTEX,
            ),
            gold_triangle_count: gold.triangles.len() as u32,
        }
    }
}

/// The largest unrolled buffer: beyond it a layer is drawn instanced (its records are
/// repeated for every corner, so it is 3 to 6 times its instanced buffer).
const UNROLL_MAX_BYTES: usize = 64 << 20;

/// Straight edges, flat face triangles, vertex sprites and the cells' faces and edges as
/// plain triangle lists: each
/// corner a vertex carrying its primitive's whole record, drawn as one instance. llvmpipe,
/// the software rasteriser many users have, runs its vertex pipeline once per instance,
/// so 3 to 6 vertices an instance cost far more than the vertices themselves (the
/// 120-cell's faces: 13.7 ms a frame instanced, 8.5 ms unrolled, at any picture size).
/// Curved edges and faces keep the instanced buffers (their vertex count varies).
#[derive(Debug)]
pub(crate) struct Unrolled {
    /// Six vertices an edge (two triangles of its quad).
    pub(crate) edges: Option<wgpu::Buffer>,
    /// Three vertices a face triangle.
    pub(crate) triangles: Option<wgpu::Buffer>,
    /// Six vertices a vertex sprite.
    pub(crate) points: Option<wgpu::Buffer>,
    /// Three vertices a triangle of a cell's face (the solid style and cells by type):
    /// the omnitruncated 120-cell's 100 000 instances a frame were most of its frame.
    pub(crate) cell_triangles: Option<wgpu::Buffer>,
    /// Four vertices an edge of a cell, drawn with [`Unrolled::quad_indices`].
    pub(crate) cell_edges: Option<wgpu::Buffer>,
    /// Six indices a quad, `4k + [0 1 2 2 1 3]`: its two triangles. llvmpipe shades a
    /// vertex that an indexed draw names again only once, so a quad costs four vertex
    /// shader runs, not six.
    pub(crate) quad_indices: Option<wgpu::Buffer>,
}

impl Unrolled {
    /// Unrolls the records that fit [`UNROLL_MAX_BYTES`].
    fn upload(
        device: &wgpu::Device,
        edges: &[EdgeVertex],
        triangles: &[FaceTriangle],
        points: &[PointVertex],
        (cell_triangles, cell_edges): (&[CellTriangle], &[CellEdge]),
    ) -> Self {
        let make = |label: &str, records: Option<Unroll<'_>>| {
            records.and_then(|r| r.upload(device, label))
        };
        Self {
            edges: make("edges unrolled", Unroll::of(edges, 6)),
            triangles: make("triangles unrolled", Unroll::of(triangles, 3)),
            points: make("points unrolled", Unroll::of(points, 6)),
            cell_triangles: make("cell triangles unrolled", Unroll::of(cell_triangles, 3)),
            cell_edges: make("cell edges unrolled", Unroll::of(cell_edges, 4)),
            quad_indices: (!cell_edges.is_empty())
                .then(|| quad_indices(cell_edges.len()))
                .flatten()
                .map(|indices| {
                    device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                        label: Some("quad indices"),
                        contents: bytemuck::cast_slice(&indices),
                        usage: wgpu::BufferUsages::INDEX,
                    })
                }),
        }
    }

    /// The bytes uploaded.
    fn bytes(&self) -> u64 {
        [
            &self.edges,
            &self.triangles,
            &self.points,
            &self.cell_triangles,
            &self.cell_edges,
            &self.quad_indices,
        ]
        .into_iter()
        .flatten()
        .map(wgpu::Buffer::size)
        .sum()
    }
}

/// Records to be uploaded each repeated `times` times, whose total fits
/// [`UNROLL_MAX_BYTES`] (counted before anything is allocated).
struct Unroll<'a> {
    bytes: &'a [u8],
    record: usize,
    times: usize,
    total: usize,
}

impl<'a> Unroll<'a> {
    /// `records`, each to be repeated `times` times, if there are any and they fit.
    fn of<T: bytemuck::Pod>(records: &'a [T], times: usize) -> Option<Self> {
        let record = std::mem::size_of::<T>();
        let total = records.len().checked_mul(times)?.checked_mul(record)?;
        (total > 0 && total <= UNROLL_MAX_BYTES && record > 0).then(|| Self {
            bytes: bytemuck::cast_slice(records),
            record,
            times,
            total,
        })
    }

    /// The records written, repeated, straight into a new vertex buffer's mapping: no
    /// second copy of tens of megabytes (the x5x3x3x's cells unroll to 63 MB) in between.
    fn upload(&self, device: &wgpu::Device, label: &str) -> Option<wgpu::Buffer> {
        let size = u64::try_from(self.total).ok()?;
        let buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size,
            usage: wgpu::BufferUsages::VERTEX,
            mapped_at_creation: true,
        });
        {
            // No mapping (a device already lost): the layer is drawn instanced instead.
            let mut view = buffer.slice(..).get_mapped_range_mut().ok()?;
            self.write_batches(|at, batch| {
                view.slice(at..at + batch.len()).copy_from_slice(batch);
            });
        }
        buffer.unmap();
        Some(buffer)
    }

    /// Calls `write(offset, bytes)` for successive batches of the repeated records, about
    /// 64 KiB each, which together cover the `total` bytes once, in order.
    fn write_batches(&self, mut write: impl FnMut(usize, &[u8])) {
        let per_batch = ((64 << 10) / (self.record * self.times)).max(1);
        let mut batch = Vec::with_capacity(per_batch * self.record * self.times);
        let mut at = 0;
        for records in self.bytes.chunks(per_batch * self.record) {
            batch.clear();
            for record in records.chunks_exact(self.record) {
                for _ in 0..self.times {
                    batch.extend_from_slice(record);
                }
            }
            write(at, &batch);
            at += batch.len();
        }
    }
}

/// The indices of `quads` quads of four vertices each, two triangles a quad (the strip's
/// corners 0 1 2 and 2 1 3), if they fit [`UNROLL_MAX_BYTES`].
fn quad_indices(quads: usize) -> Option<Vec<u32>> {
    let count = quads.checked_mul(6)?;
    if count.checked_mul(4)? > UNROLL_MAX_BYTES || quads.checked_mul(4)? > u32::MAX as usize {
        return None;
    }
    let mut out = Vec::with_capacity(count);
    for q in 0..quads as u32 {
        out.extend([0, 1, 2, 2, 1, 3].map(|c| 4 * q + c));
    }
    Some(out)
}

/// For each face, the outward 4D normals of the first two cells it bounds (zeros where
/// there are fewer): a polytope's ridge lies in exactly two cells.
fn face_cell_normals(mesh: &Mesh4) -> Vec<[[f32; 4]; 2]> {
    let mut out = vec![[[0.0; 4]; 2]; mesh.faces().len()];
    let mut seen = vec![0u8; mesh.faces().len()];
    if mesh.cells().is_empty() {
        return out;
    }
    for (cell, (_, normal)) in mesh.cells().iter().zip(mesh.cell_frames()) {
        for &f in cell {
            let f = f as usize;
            if let (Some(slot), Some(n)) = (out.get_mut(f), seen.get_mut(f))
                && *n < 2
            {
                slot[usize::from(*n)] = normal.to_array();
                *n += 1;
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quad_indices_draw_each_quad_as_two_triangles_of_its_own_four_vertices() {
        let indices = quad_indices(3).expect("three quads fit");
        assert_eq!(
            indices,
            [0, 1, 2, 2, 1, 3, 4, 5, 6, 6, 5, 7, 8, 9, 10, 10, 9, 11],
            "strip corners 0 1 2 and 2 1 3 of quads 0, 1 and 2"
        );
        assert_eq!(quad_indices(0), Some(Vec::new()));
    }

    #[test]
    fn quad_indices_past_the_unroll_cap_are_refused_before_allocating() {
        // 6 four-byte indices a quad: the cap holds UNROLL_MAX_BYTES / 24 quads.
        let most = UNROLL_MAX_BYTES / 24;
        assert!(quad_indices(most).is_some());
        assert_eq!(quad_indices(most + 1), None);
        assert_eq!(quad_indices(usize::MAX), None, "no overflow");
    }

    #[test]
    fn unrolled_records_repeat_each_record_in_place_or_are_refused_past_the_cap() {
        // 10 000 records of 8 bytes, 3 times each: 240 000 bytes, several batches.
        let records: Vec<[u32; 2]> = (0..10_000u32).map(|i| [i, i + 100_000]).collect();
        let unroll = Unroll::of(&records, 3).expect("small");
        assert_eq!(unroll.total, 240_000);
        let mut bytes = Vec::new();
        let mut batches = 0;
        unroll.write_batches(|at, batch| {
            assert_eq!(at, bytes.len(), "batches follow each other");
            bytes.extend_from_slice(batch);
            batches += 1;
        });
        assert!(batches > 1, "{batches}");
        let words: &[u32] = bytemuck::cast_slice(&bytes);
        assert_eq!(words.len(), 60_000);
        for (k, pair) in words.chunks(2).enumerate() {
            let i = (k / 3) as u32;
            assert_eq!(pair, [i, i + 100_000], "corner {k}");
        }
        assert!(Unroll::of(&records[..2], UNROLL_MAX_BYTES).is_none());
        assert!(
            Unroll::of(&records[..2], usize::MAX).is_none(),
            "no overflow"
        );
        assert!(
            Unroll::of::<[u32; 2]>(&[], 3).is_none(),
            "nothing to upload"
        );
    }
}
