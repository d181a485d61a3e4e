//! What a picked element's card and the status bar say of it: its kind and index, then
//! its facts (where it is, its size, its neighbours), in the mesh's own coordinates.

use glam::Vec4;

use super::pick::{Element, PickError, centre, face_cells, face_vertices};
use crate::mesh::Mesh4;

/// A 4-vector as the card shows it, each component named (the CLI's quaternions put the
/// real part first, so a bare tuple was ambiguous), three decimals each, with no "-0.000":
/// a component that rounds to zero is written 0.000 whatever its sign.
fn coordinates(v: Vec4) -> String {
    let c = |x: f32| if x.abs() < 5e-4 { 0.0 } else { x };
    format!(
        "(x {:.3}, y {:.3}, z {:.3}, w {:.3})",
        c(v.x),
        c(v.y),
        c(v.z),
        c(v.w)
    )
}

/// What a sentence says of the element: its kind and index, then its facts.
pub fn describe(mesh: &Mesh4, e: Element) -> Result<String, PickError> {
    let c = centre(mesh, e)?;
    let at = coordinates(c);
    Ok(match e {
        Element::Vertex(i) => {
            let degree = mesh
                .edges()
                .iter()
                .filter(|[a, b]| *a as usize == i || *b as usize == i)
                .count();
            format!("vertex {i} at {at}, on {degree} edges")
        }
        Element::Edge(i) => {
            let [a, b] = mesh.edges()[i];
            let v = mesh.vertices();
            let length = (v[a as usize] - v[b as usize]).length();
            format!("edge {i} from vertex {a} to {b}, length {length:.4}, centre {at}")
        }
        Element::Face(i) => {
            let n = face_vertices(mesh, i).len();
            let cells = face_cells(mesh).get(i).cloned().unwrap_or_default();
            let of = match cells.as_slice() {
                [] => String::new(),
                [a] => format!(", of cell {a}"),
                [a, b, ..] => format!(", between cells {a} and {b}"),
            };
            format!("face {i}, a {n}-gon{of}, centre {at}")
        }
        Element::Cell(i) => {
            let frames = mesh.cell_frames();
            let n = frames.get(i).map_or(Vec4::ZERO, |f| f.1);
            let t = mesh.cell_type(i) as usize;
            let type_name = mesh
                .cell_type_names()
                .get(t)
                .map_or_else(|| format!("cell of type {t}"), Clone::clone);
            let faces = mesh.cells()[i].len();
            let per_face = face_cells(mesh);
            let mut neighbours: Vec<usize> = mesh.cells()[i]
                .iter()
                .filter_map(|&f| per_face.get(f as usize))
                .flatten()
                .copied()
                .filter(|&c| c != i)
                .collect();
            neighbours.sort_unstable();
            neighbours.dedup();
            format!(
                "cell {i}, a {type_name} ({faces} faces), centre {at}, normal {}, {} neighbours",
                coordinates(n),
                neighbours.len()
            )
        }
    })
}
