//! The projected model's files: OBJ with its MTL, binary STL (stl_io) and binary glTF
//! (the gltf crate's JSON and GLB container), written atomically.

use std::io::Write as _;
use std::path::Path;

use anyhow::Context;
use gltf::json;
use json::validation::Checked::Valid;
use json::validation::USize64;

use crate::scene::model3::Model3;

/// The model as OBJ text naming `mtl_file` for its materials, and that MTL text: one
/// object and material per part.
#[must_use]
pub fn model_obj(m: &Model3, mtl_file: &str) -> (String, String) {
    use std::fmt::Write as _;
    let mut obj = format!("# Hyperarc: the projected model\nmtllib {mtl_file}\n");
    for p in &m.positions {
        let _ = writeln!(obj, "v {} {} {}", p.x, p.y, p.z);
    }
    let mut mtl = String::from("# Hyperarc: the projected model's colours\n");
    for part in &m.parts {
        let _ = writeln!(obj, "o {0}\nusemtl {0}", part.name);
        for t in &m.triangles[part.triangles.clone()] {
            let _ = writeln!(obj, "f {} {} {}", t[0] + 1, t[1] + 1, t[2] + 1);
        }
        let [r, g, b] = part.color;
        let _ = writeln!(mtl, "newmtl {}\nKd {r} {g} {b}\nKa 0 0 0\nd 1\n", part.name);
    }
    (obj, mtl)
}

/// The model as binary STL.
pub fn model_stl(m: &Model3) -> anyhow::Result<Vec<u8>> {
    let tris: Vec<stl_io::Triangle> = m
        .triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| m.positions[i as usize]);
            let n = (b - a).cross(c - a).normalize_or_zero();
            stl_io::Triangle {
                normal: stl_io::Normal::new(n.to_array()),
                vertices: [a, b, c].map(|p| stl_io::Vertex::new(p.to_array())),
            }
        })
        .collect();
    let mut out = Vec::new();
    stl_io::write_stl(&mut out, tris.iter()).context("cannot encode the STL")?;
    Ok(out)
}

/// The model as binary glTF: one mesh, a primitive and a material per part.
pub fn model_glb(m: &Model3) -> anyhow::Result<Vec<u8>> {
    let mut root = json::Root::default();
    let positions: Vec<u8> = m
        .positions
        .iter()
        .flat_map(|p| p.to_array())
        .flat_map(f32::to_le_bytes)
        .collect();
    let indices: Vec<u8> = m
        .triangles
        .iter()
        .flatten()
        .flat_map(|i| i.to_le_bytes())
        .collect();
    let mut bin = positions.clone();
    bin.extend_from_slice(&indices);
    let buffer = root.push(json::Buffer {
        byte_length: USize64::from(bin.len()),
        extensions: None,
        extras: Default::default(),
        name: None,
        uri: None,
    });
    let view = |root: &mut json::Root, offset: usize, len: usize, target| {
        root.push(json::buffer::View {
            buffer,
            byte_length: USize64::from(len),
            byte_offset: Some(USize64::from(offset)),
            byte_stride: None,
            extensions: None,
            extras: Default::default(),
            name: None,
            target: Some(Valid(target)),
        })
    };
    let pos_view = view(
        &mut root,
        0,
        positions.len(),
        json::buffer::Target::ArrayBuffer,
    );
    let idx_view = view(
        &mut root,
        positions.len(),
        indices.len(),
        json::buffer::Target::ElementArrayBuffer,
    );
    let (lo, hi) = m.positions.iter().fold(
        (glam::Vec3::splat(f32::MAX), glam::Vec3::splat(f32::MIN)),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    );
    let accessor = |root: &mut json::Root, view, offset: usize, count: usize, kind, ty, bounds| {
        let (min, max) = match bounds {
            Some((lo, hi)) => (Some(lo), Some(hi)),
            None => (None, None),
        };
        root.push(json::Accessor {
            buffer_view: Some(view),
            byte_offset: Some(USize64::from(offset)),
            count: USize64::from(count),
            component_type: Valid(json::accessor::GenericComponentType(kind)),
            extensions: None,
            extras: Default::default(),
            type_: Valid(ty),
            min,
            max,
            name: None,
            normalized: false,
            sparse: None,
        })
    };
    let vec3 = |v: glam::Vec3| json::Value::from(v.to_array().to_vec());
    let position = accessor(
        &mut root,
        pos_view,
        0,
        m.positions.len(),
        json::accessor::ComponentType::F32,
        json::accessor::Type::Vec3,
        Some((vec3(lo), vec3(hi))),
    );
    let mut primitives = Vec::new();
    for part in &m.parts {
        let [r, g, b] = part.color;
        let material = root.push(json::Material {
            name: Some(part.name.to_owned()),
            pbr_metallic_roughness: json::material::PbrMetallicRoughness {
                base_color_factor: json::material::PbrBaseColorFactor([r, g, b, 1.0]),
                ..Default::default()
            },
            ..Default::default()
        });
        let idx = accessor(
            &mut root,
            idx_view,
            part.triangles.start * 12,
            part.triangles.len() * 3,
            json::accessor::ComponentType::U32,
            json::accessor::Type::Scalar,
            None,
        );
        primitives.push(json::mesh::Primitive {
            attributes: [(Valid(json::mesh::Semantic::Positions), position)].into(),
            extensions: None,
            extras: Default::default(),
            indices: Some(idx),
            material: Some(material),
            mode: Valid(json::mesh::Mode::Triangles),
            targets: None,
        });
    }
    let mesh = root.push(json::Mesh {
        extensions: None,
        extras: Default::default(),
        name: Some("hyperarc".into()),
        primitives,
        weights: None,
    });
    let node = root.push(json::Node {
        mesh: Some(mesh),
        ..Default::default()
    });
    let scene = root.push(json::Scene {
        extensions: None,
        extras: Default::default(),
        name: None,
        nodes: vec![node],
    });
    root.scene = Some(scene);
    let json_text = json::serialize::to_string(&root).context("cannot encode the glTF")?;
    while !bin.len().is_multiple_of(4) {
        bin.push(0);
    }
    let mut json_bytes = json_text.into_bytes();
    while !json_bytes.len().is_multiple_of(4) {
        json_bytes.push(b' ');
    }
    let length = 12 + 8 + json_bytes.len() + 8 + bin.len();
    let glb = gltf::binary::Glb {
        header: gltf::binary::Header {
            magic: *b"glTF",
            version: 2,
            length: u32::try_from(length).context("the model is over glTF's 4 GiB")?,
        },
        json: std::borrow::Cow::Owned(json_bytes),
        bin: Some(std::borrow::Cow::Owned(bin)),
    };
    glb.to_vec().context("cannot encode the GLB")
}

/// Writes `m` to `path` by its extension, `.obj` (with a `.mtl` beside it), `.stl` or
/// `.glb`, atomically; returns every path written.
pub fn write_model(path: &Path, m: &Model3) -> anyhow::Result<Vec<std::path::PathBuf>> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    match ext.as_deref() {
        Some("obj") => {
            // `mtllib` takes names separated by spaces and OBJ has no quoting: the MTL's
            // name has none.
            let stem = path
                .file_stem()
                .map_or_else(|| "model".into(), |n| n.to_string_lossy().into_owned());
            let mtl_name = format!("{}.mtl", stem.replace(char::is_whitespace, "_"));
            let mtl = path.with_file_name(&mtl_name);
            let (obj_text, mtl_text) = model_obj(m, &mtl_name);
            super::check_destination(&mtl)?;
            // Both are written in full before either replaces an old file.
            let mut obj_file = super::AtomicFile::create(path)?;
            let mut mtl_file = super::AtomicFile::create(&mtl)?;
            obj_file
                .write_all(obj_text.as_bytes())
                .with_context(|| format!("cannot write {}", path.display()))?;
            mtl_file
                .write_all(mtl_text.as_bytes())
                .with_context(|| format!("cannot write {}", mtl.display()))?;
            super::atomic::commit_pair(obj_file, mtl_file)?;
            Ok(vec![path.to_path_buf(), mtl])
        }
        Some("stl") => {
            super::write_atomic(path, &model_stl(m)?)?;
            Ok(vec![path.to_path_buf()])
        }
        Some("glb") => {
            super::write_atomic(path, &model_glb(m)?)?;
            Ok(vec![path.to_path_buf()])
        }
        _ => anyhow::bail!(
            "{}: the model is written as .obj (with .mtl), .stl or .glb; give one of those",
            path.display()
        ),
    }
}
