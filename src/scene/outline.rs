//! The element under the pointer as the lines that outline it on screen, for the hover
//! highlight: a vertex as its point, an edge as its polyline (curved as the projection
//! draws it), a face as its sides, a cell as the sides of all its faces (shrunk as solid
//! cells are drawn). Pure: pixels from the same projection and camera as `pick`.

use glam::{Vec2, Vec4};

use super::ViewSettings;
use super::pick::{self, Element};
use crate::math::Rot4;
use crate::mesh::Mesh4;

/// Steps of a curved side: enough for a smooth arc at the sizes a highlight is seen.
const CURVED_STEPS: u32 = 12;

/// The polylines (pixels of a `size` picture, x right, y down) outlining `e`; a vertex is a
/// one-point polyline. `curvature` is the projection's bend of sides (0: straight chords),
/// as the renderer uses it for this mesh. A part at or behind the 4D eye or the camera
/// breaks its polyline; a bad element gives none.
#[must_use]
pub fn outline(
    mesh: &Mesh4,
    rot: &Rot4,
    view: &ViewSettings,
    size: [u32; 2],
    e: Element,
    curvature: f32,
) -> Vec<Vec<Vec2>> {
    if pick::check(mesh, e).is_err() {
        return Vec::new();
    }
    let size_v = Vec2::new(size[0].max(1) as f32, size[1].max(1) as f32);
    let clip = view.camera.clip_from_view3(size_v.x / size_v.y);
    let scale = 1.0 / mesh.circumradius().max(f32::MIN_POSITIVE);
    let world = |i: u32| rot.rotate_f32(mesh.vertices()[i as usize] * scale);
    let to_px = |w: Vec4| {
        let p = view.projection.view3_from_world4(w)?;
        let c = super::curve::pixels_from_view3(&clip, size_v, p)?;
        Some(Vec2::new(size_v.x * 0.5 + c.x, size_v.y * 0.5 - c.y))
    };
    // A solid cell is drawn shrunk toward its centroid: its outline is too.
    let shrink = match e {
        Element::Cell(_) if view.style.solid => view.style.cells.shrink,
        _ => 1.0,
    };
    let centroid = pick::centre(mesh, e).map_or(Vec4::ZERO, |c| rot.rotate_f32(c * scale));
    let placed = |w: Vec4| centroid + (w - centroid) * shrink;
    let sides: Vec<[u32; 2]> = match e {
        Element::Vertex(i) => {
            return to_px(world(i as u32))
                .map(|p| vec![vec![p]])
                .unwrap_or_default();
        }
        Element::Edge(i) => vec![mesh.edges()[i]],
        Element::Face(i) => crate::mesh::face_edges(&mesh.faces()[i]).collect(),
        Element::Cell(i) => {
            let mut sides: Vec<[u32; 2]> = mesh.cells()[i]
                .iter()
                .flat_map(|&f| crate::mesh::face_edges(&mesh.faces()[f as usize]))
                .map(|[a, b]| [a.min(b), a.max(b)])
                .collect();
            sides.sort_unstable();
            sides.dedup();
            sides
        }
    };
    let steps = if curvature > 0.0 { CURVED_STEPS } else { 1 };
    let mut lines = Vec::new();
    for [a, b] in sides {
        let mut line = Vec::new();
        for w in super::curve::edge_polyline(world(a), world(b), steps, curvature) {
            match to_px(placed(w)) {
                Some(p) => line.push(p),
                None if line.len() > 1 => lines.push(std::mem::take(&mut line)),
                None => line.clear(),
            }
        }
        if line.len() > 1 {
            lines.push(line);
        }
    }
    lines
}
