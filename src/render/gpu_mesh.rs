//! A mesh's GPU buffers, uploaded once per mesh whatever its size.

use wgpu::util::DeviceExt;

use crate::mesh::Mesh4;

/// The vertex buffers of one mesh: edge instances (both ends), vertex positions, triangle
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
    pub(crate) line_indices: wgpu::Buffer,
    /// The mesh's circumradius, for the uniform's scale.
    pub circumradius: f32,
    /// Bytes uploaded for this mesh.
    pub bytes: u64,
}

impl GpuMesh {
    /// Uploads `mesh`.
    #[must_use]
    pub fn upload(device: &wgpu::Device, key: u64, mesh: &Mesh4) -> Self {
        let vs = mesh.vertices();
        let edge_data: Vec<[f32; 8]> = mesh
            .edges()
            .iter()
            .map(|&[a, b]| {
                let (a, b) = (vs[a as usize].to_array(), vs[b as usize].to_array());
                [a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]]
            })
            .collect();
        let tri_data: Vec<[f32; 12]> = mesh
            .triangles()
            .iter()
            .map(|t| {
                let mut out = [0.0; 12];
                for (k, &i) in t.iter().enumerate() {
                    out[4 * k..4 * k + 4].copy_from_slice(&vs[i as usize].to_array());
                }
                out
            })
            .collect();
        let point_data: Vec<[f32; 4]> = vs.iter().map(|v| v.to_array()).collect();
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
        let bytes = (std::mem::size_of_val(edge_data.as_slice())
            + std::mem::size_of_val(tri_data.as_slice())
            + std::mem::size_of_val(point_data.as_slice())
            + std::mem::size_of_val(line_data.as_slice())) as u64;
        Self {
            key,
            bytes,
            edges: buffer(
                "edges",
                bytemuck::cast_slice(&edge_data),
                wgpu::BufferUsages::VERTEX,
            ),
            edge_count: edge_data.len() as u32,
            points: buffer(
                "points",
                bytemuck::cast_slice(&point_data),
                wgpu::BufferUsages::VERTEX,
            ),
            point_count: point_data.len() as u32,
            triangles: buffer(
                "triangles",
                bytemuck::cast_slice(&tri_data),
                wgpu::BufferUsages::VERTEX,
            ),
            triangle_count: tri_data.len() as u32,
            line_indices: buffer(
                "line indices",
                bytemuck::cast_slice(&line_data),
                wgpu::BufferUsages::INDEX,
            ),
            circumradius: mesh.circumradius(),
        }
    }
}
