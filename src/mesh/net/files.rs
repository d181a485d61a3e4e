//! The flat net as 3D files: OFF (3D OFF, one polygon per cell face), Wavefront OBJ (one
//! object per cell) and ASCII STL (every cell a closed solid, wound outward, for a 3D
//! printer). The coordinates are the mesh's own units, the net centred on the origin.

use std::fmt::Write as _;

use glam::DVec3;

use super::FlatCell;

/// The cell's faces as cycles wound outward: their normals point away from the cell's
/// centroid.
fn outward_faces(cell: &FlatCell) -> Vec<Vec<usize>> {
    let centre = cell.points.iter().copied().sum::<DVec3>() / cell.points.len().max(1) as f64;
    cell.faces
        .iter()
        .map(|face| {
            let p = |k: usize| cell.points[face[k]];
            let face_centre =
                face.iter().map(|&i| cell.points[i]).sum::<DVec3>() / face.len() as f64;
            let mut normal = DVec3::ZERO;
            for k in 1..face.len().saturating_sub(1) {
                normal += (p(k) - p(0)).cross(p(k + 1) - p(0));
            }
            let mut cycle = face.clone();
            if normal.dot(face_centre - centre) < 0.0 {
                cycle.reverse();
            }
            cycle
        })
        .collect()
}

/// The cell's faces as triangles wound outward, as corner indices into its points.
fn outward_triangles(cell: &FlatCell) -> Vec<[usize; 3]> {
    outward_faces(cell)
        .iter()
        .flat_map(|f| (1..f.len().saturating_sub(1)).map(move |k| [f[0], f[k], f[k + 1]]))
        .collect()
}

/// 3D OFF: every cell's corners, then every cell's faces as polygons.
#[must_use]
pub fn net_off(cells: &[FlatCell]) -> String {
    let vertices: usize = cells.iter().map(|c| c.points.len()).sum();
    let faces: usize = cells.iter().map(|c| c.faces.len()).sum();
    let mut out = format!(
        "OFF\n# Hyperarc: a flat net, {} cells\n{vertices} {faces} 0\n",
        cells.len()
    );
    for c in cells {
        for p in &c.points {
            let _ = writeln!(out, "{} {} {}", p.x, p.y, p.z);
        }
    }
    let mut base = 0;
    for c in cells {
        for face in &c.faces {
            let ids: Vec<String> = face.iter().map(|i| (base + i).to_string()).collect();
            let _ = writeln!(out, "{} {}", face.len(), ids.join(" "));
        }
        base += c.points.len();
    }
    out
}

/// Wavefront OBJ: one object per cell, its faces wound outward.
#[must_use]
pub fn net_obj(cells: &[FlatCell]) -> String {
    let mut out = format!("# Hyperarc: a flat net, {} cells\n", cells.len());
    let mut base = 1;
    for c in cells {
        let _ = writeln!(out, "o cell_{}", c.cell);
        for p in &c.points {
            let _ = writeln!(out, "v {} {} {}", p.x, p.y, p.z);
        }
        for face in outward_faces(c) {
            let ids: Vec<String> = face.iter().map(|i| (base + i).to_string()).collect();
            let _ = writeln!(out, "f {}", ids.join(" "));
        }
        base += c.points.len();
    }
    out
}

/// ASCII STL: every cell a closed solid wound outward.
#[must_use]
pub fn net_stl(cells: &[FlatCell]) -> String {
    let mut out = String::from("solid hyperarc_net\n");
    for c in cells {
        for [a, b, d] in outward_triangles(c) {
            let [p, q, r] = [a, b, d].map(|i| c.points[i]);
            let n = (q - p).cross(r - p).normalize_or_zero();
            let _ = writeln!(
                out,
                "  facet normal {} {} {}\n    outer loop",
                n.x, n.y, n.z
            );
            for v in [p, q, r] {
                let _ = writeln!(out, "      vertex {} {} {}", v.x, v.y, v.z);
            }
            out.push_str("    endloop\n  endfacet\n");
        }
    }
    out.push_str("endsolid hyperarc_net\n");
    out
}
