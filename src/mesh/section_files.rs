//! A section as a 3D model file: OFF (with the cells' colours), OBJ (for Blender) and
//! ASCII STL (for printing, every face fanned into triangles with its outward normal). The
//! text only; writing it is the `files` layer's.

use std::fmt::Write as _;

use super::{Section, SectionFace};

/// The colour a face is written with: its cell's, or its cell type's as the renderer
/// draws it.
fn face_rgba(f: &SectionFace) -> [f32; 4] {
    f.color.unwrap_or_else(|| {
        let [r, g, b] = super::cell_type_color(f.cell_type);
        [r, g, b, 1.0]
    })
}

/// Geomview/Stella OFF: `OFF`, counts, vertices, then faces with their colours.
#[must_use]
pub fn section_off(s: &Section) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "OFF\n# section at w = {}", s.offset);
    let _ = writeln!(
        out,
        "{} {} {}",
        s.vertices.len(),
        s.faces.len(),
        s.edges.len()
    );
    for p in &s.vertices {
        let _ = writeln!(out, "{} {} {}", p.x, p.y, p.z);
    }
    for f in &s.faces {
        let ids: Vec<String> = f.vertices.iter().map(u32::to_string).collect();
        let [r, g, b, a] = face_rgba(f);
        let _ = writeln!(
            out,
            "{} {} {r} {g} {b} {a}",
            f.vertices.len(),
            ids.join(" ")
        );
    }
    out
}

/// Wavefront OBJ: `v` lines, then `f` lines (1-based), one group per cell type.
#[must_use]
pub fn section_obj(s: &Section) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "# Hyperarc section at w = {}", s.offset);
    for p in &s.vertices {
        let _ = writeln!(out, "v {} {} {}", p.x, p.y, p.z);
    }
    let mut types: Vec<u32> = s.faces.iter().map(|f| f.cell_type).collect();
    types.sort_unstable();
    types.dedup();
    for t in types {
        let _ = writeln!(out, "g cell_type_{t}");
        for f in s.faces.iter().filter(|f| f.cell_type == t) {
            let ids: Vec<String> = f.vertices.iter().map(|i| (i + 1).to_string()).collect();
            let _ = writeln!(out, "f {}", ids.join(" "));
        }
    }
    out
}

/// ASCII STL: each face fanned into triangles, counter-clockwise about its outward normal.
#[must_use]
pub fn section_stl(s: &Section) -> String {
    let mut out = String::from("solid hyperarc_section\n");
    for f in &s.faces {
        let p = |i: u32| s.vertices[i as usize];
        let n = f.normal;
        for k in 1..f.vertices.len().saturating_sub(1) {
            let _ = writeln!(
                out,
                "  facet normal {} {} {}\n    outer loop",
                n.x, n.y, n.z
            );
            for v in [f.vertices[0], f.vertices[k], f.vertices[k + 1]] {
                let q = p(v);
                let _ = writeln!(out, "      vertex {} {} {}", q.x, q.y, q.z);
            }
            out.push_str("    endloop\n  endfacet\n");
        }
    }
    out.push_str("endsolid hyperarc_section\n");
    out
}
