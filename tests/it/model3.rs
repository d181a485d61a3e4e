//! The projected model as a file: closed shells (every edge of every triangle shared by
//! exactly two, wound opposite ways, enclosing a positive volume), bounds that match the
//! projection's, and OBJ, STL and glTF files that their own parsers read back.

use std::collections::HashMap;

use glam::Vec3;
use hyperarc::math::{Plane, Rot4};
use hyperarc::mesh;
use hyperarc::scene::curve::{self, ProjectedModel};
use hyperarc::scene::model3::{self, Model3, ModelError, ModelOptions};
use hyperarc::scene::{Projection4, ProjectionKind};

const OPTS: ModelOptions = ModelOptions {
    tube_radius: 0.02,
    sphere_radius: 0.05,
    edge_color: [0.9, 0.6, 0.1],
    vertex_color: [0.2, 0.4, 1.0],
};

fn projected(name: &str, kind: ProjectionKind) -> ProjectedModel {
    let m = mesh::builtin(name).expect("mesh");
    let rot = Rot4::from_plane_angle(Plane::Xw, 0.35).expect("finite");
    curve::projected_model(&m, &rot, &Projection4::default().with_kind(kind), 12)
}

/// Every undirected edge is used by exactly two triangles, once each way, and each
/// connected shell encloses a positive volume (wound outward).
fn assert_closed(m: &Model3) {
    let mut uses: HashMap<(u32, u32), i32> = HashMap::new();
    for t in &m.triangles {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            *uses.entry((a.min(b), a.max(b))).or_default() += if a < b { 1 } else { -1 };
            assert_ne!(a, b, "a degenerate triangle");
        }
    }
    let mut count: HashMap<(u32, u32), u32> = HashMap::new();
    for t in &m.triangles {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            *count.entry((a.min(b), a.max(b))).or_default() += 1;
        }
    }
    assert!(
        count.values().all(|&c| c == 2),
        "an edge not shared by exactly two triangles"
    );
    assert!(
        uses.values().all(|&s| s == 0),
        "a shell wound inconsistently"
    );
    // Shells by union-find over shared vertices, and each one's signed volume.
    let mut parent: Vec<u32> = (0..m.positions.len() as u32).collect();
    fn find(p: &mut [u32], mut x: u32) -> u32 {
        while p[x as usize] != x {
            p[x as usize] = p[p[x as usize] as usize];
            x = p[x as usize];
        }
        x
    }
    for t in &m.triangles {
        let r = find(&mut parent, t[0]);
        for &v in &t[1..] {
            let s = find(&mut parent, v);
            parent[s as usize] = r;
        }
    }
    let mut volume: HashMap<u32, f64> = HashMap::new();
    for t in &m.triangles {
        let [a, b, c] = t.map(|i| m.positions[i as usize].as_dvec3());
        *volume.entry(find(&mut parent, t[0])).or_default() += a.dot(b.cross(c)) / 6.0;
    }
    assert!(volume.len() > 10, "many shells");
    assert!(
        volume.values().all(|&v| v > 0.0),
        "every shell wound outward"
    );
}

#[test]
fn every_shell_is_closed_and_the_bounds_match_the_projection() {
    for kind in [ProjectionKind::Perspective, ProjectionKind::Stereographic] {
        let p = projected("24-cell", kind);
        let m = model3::model3(&p, &OPTS).expect("model");
        assert_closed(&m);
        let pts: Vec<Vec3> = p
            .edges
            .iter()
            .flatten()
            .flatten()
            .copied()
            .chain(p.vertices.iter().flatten().copied())
            .collect();
        let fold =
            |f: fn(Vec3, Vec3) -> Vec3, v: &[Vec3]| v.iter().copied().reduce(f).expect("points");
        let (plo, phi) = (fold(Vec3::min, &pts), fold(Vec3::max, &pts));
        let (mlo, mhi) = (fold(Vec3::min, &m.positions), fold(Vec3::max, &m.positions));
        let r = OPTS.sphere_radius.max(OPTS.tube_radius) + 1e-5;
        for k in 0..3 {
            assert!(
                mlo[k] <= plo[k] + 1e-5 && mlo[k] >= plo[k] - r,
                "{kind:?} low {k}"
            );
            assert!(
                mhi[k] >= phi[k] - 1e-5 && mhi[k] <= phi[k] + r,
                "{kind:?} high {k}"
            );
        }
        assert_eq!(m.parts.len(), 2);
        assert_eq!(m.parts[1].triangles.end, m.triangles.len());
    }
}

#[test]
fn the_files_load_in_their_own_parsers() {
    let m =
        model3::model3(&projected("5-cell", ProjectionKind::Stereographic), &OPTS).expect("model");
    let dir = std::env::temp_dir().join(format!("hyperarc-model3-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    // STL: stl_io reads it back and finds every edge joined.
    let stl = dir.join("m.stl");
    hyperarc::files::write_model(&stl, &m).expect("stl");
    let mut f = std::fs::File::open(&stl).expect("open");
    let read = stl_io::read_stl(&mut f).expect("parse");
    assert_eq!(read.faces.len(), m.triangles.len());
    read.validate().expect("closed");
    // OBJ and its MTL: tobj reads both, with the colours.
    let obj = dir.join("m.obj");
    let written = hyperarc::files::write_model(&obj, &m).expect("obj");
    assert_eq!(written, vec![obj.clone(), dir.join("m.mtl")]);
    let (models, materials) = tobj::load_obj(&obj, &tobj::GPU_LOAD_OPTIONS).expect("parse");
    let materials = materials.expect("mtl");
    assert_eq!(models.len(), 2);
    let tris: usize = models.iter().map(|x| x.mesh.indices.len() / 3).sum();
    assert_eq!(tris, m.triangles.len());
    let edges = materials.iter().find(|x| x.name == "edges").expect("edges");
    assert_eq!(edges.diffuse, Some(OPTS.edge_color));
    // GLB: the gltf crate reads the container and validates the JSON.
    let glb = dir.join("m.glb");
    hyperarc::files::write_model(&glb, &m).expect("glb");
    let bytes = std::fs::read(&glb).expect("read");
    let g = gltf::Gltf::from_slice(&bytes).expect("valid glTF");
    let mesh = g.meshes().next().expect("a mesh");
    assert_eq!(mesh.primitives().count(), 2);
    let colours: Vec<[f32; 4]> = g
        .materials()
        .map(|x| x.pbr_metallic_roughness().base_color_factor())
        .collect();
    assert_eq!(colours[1], [0.2, 0.4, 1.0, 1.0]);
    let count: usize = mesh
        .primitives()
        .map(|p| p.indices().expect("indexed").count())
        .sum();
    assert_eq!(count, 3 * m.triangles.len());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_radii_unknown_formats_and_empty_models_are_refused() {
    let p = projected("tesseract", ProjectionKind::Perspective);
    let bad = ModelOptions {
        tube_radius: 0.0,
        ..OPTS
    };
    assert_eq!(
        model3::model3(&p, &bad),
        Err(ModelError::Radius {
            what: "tube",
            value: 0.0
        })
    );
    let nan = ModelOptions {
        sphere_radius: f32::NAN,
        ..OPTS
    };
    assert!(model3::model3(&p, &nan).is_err());
    let empty = ProjectedModel {
        vertices: vec![None],
        edges: vec![Vec::new()],
    };
    assert_eq!(model3::model3(&empty, &OPTS), Err(ModelError::Empty));
    let m = model3::model3(&p, &OPTS).expect("model");
    let e = hyperarc::files::write_model(std::path::Path::new("/tmp/x.ply"), &m)
        .expect_err("unknown format");
    assert!(
        e.to_string().contains(".obj (with .mtl), .stl or .glb"),
        "{e}"
    );
}
