//! Pointing in the slice view: the section face under a pixel names its cell. The CPU
//! twin of what the slice view draws: the section (`mesh::section`) seen through the 3D
//! camera, each cell's face drawn when it faces the camera, the nearest one kept.

use glam::{Vec2, Vec3};

use super::ViewSettings;
use super::pick::Element;
use crate::math::Rot4;
use crate::mesh::Mesh4;

/// The cell whose section face is drawn at pixel `at` of a `size` slice picture (x right,
/// y down), or `None` over the background. Hidden cells (by mark or type) are not drawn,
/// so they are not picked; a mesh without cells has no section faces to pick.
#[must_use]
pub fn pick_slice(
    mesh: &Mesh4,
    rot: &Rot4,
    view: &ViewSettings,
    size: [u32; 2],
    at: Vec2,
) -> Option<Element> {
    let section = crate::mesh::section(mesh, rot, f64::from(view.slice.offset)).ok()?;
    let size_v = Vec2::new(size[0].max(1) as f32, size[1].max(1) as f32);
    let clip = view.camera.clip_from_view3(size_v.x / size_v.y);
    let eye = view.camera.eye();
    let style = &view.style;
    let hidden = |c: usize| {
        mesh.cell_mark(c) & crate::mesh::CELL_HIDDEN != 0
            || style.cells.hidden_types & 1u32.checked_shl(mesh.cell_type(c)).unwrap_or(0) != 0
    };
    let point = |i: u32| section.vertices[i as usize].as_vec3();
    let to_px = |p: Vec3| {
        let c = super::curve::pixels_from_view3(&clip, size_v, p)?;
        Some(Vec2::new(size_v.x * 0.5 + c.x, size_v.y * 0.5 - c.y))
    };
    let mut best: Option<(f32, usize)> = None;
    for face in section.faces.iter().filter(|f| !hidden(f.cell)) {
        let corners: Vec<Vec3> = face.vertices.iter().map(|&i| point(i)).collect();
        let centre = corners.iter().copied().sum::<Vec3>() / corners.len().max(1) as f32;
        // As the shader's `faces_camera`: toward the eye (orthographic: its direction).
        let to_eye = if view.camera.orthographic {
            eye
        } else {
            eye - centre
        };
        if face.normal.as_vec3().dot(to_eye) <= 0.0 {
            continue;
        }
        let Some(polygon) = corners
            .iter()
            .map(|&p| to_px(p))
            .collect::<Option<Vec<_>>>()
        else {
            continue;
        };
        let depth = (eye - centre).length();
        if inside(&polygon, at) && best.is_none_or(|(d, _)| depth < d) {
            best = Some((depth, face.cell));
        }
    }
    best.map(|(_, c)| Element::Cell(c))
}

/// Whether `p` is inside the polygon (even-odd rule, either winding).
fn inside(polygon: &[Vec2], p: Vec2) -> bool {
    let mut odd = false;
    for (k, &a) in polygon.iter().enumerate() {
        let b = polygon[(k + 1) % polygon.len()];
        if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x) {
            odd = !odd;
        }
    }
    odd
}
