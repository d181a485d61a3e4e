//! Every shader validates with naga (the version wgpu uses), and every GPU struct's Rust
//! layout equals naga's layout of its WGSL mirror, so drift fails CI.

use hyperarc::render::{FRAME_UNIFORM_SIZE, FrameUniform, SCENE_WGSL};

fn parse_and_validate(name: &str, source: &str) -> (naga::Module, naga::valid::ModuleInfo) {
    let module = naga::front::wgsl::parse_str(source)
        .unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(source)));
    let info = naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::empty(),
    )
    .validate(&module)
    .unwrap_or_else(|e| panic!("{name}: {e:?}"));
    (module, info)
}

#[test]
fn every_shader_validates() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/shaders");
    let mut seen = 0;
    for entry in std::fs::read_dir(dir).expect("shaders/") {
        let path = entry.expect("entry").path();
        if path.extension().is_some_and(|e| e == "wgsl") {
            let source = std::fs::read_to_string(&path).expect("readable");
            parse_and_validate(&path.display().to_string(), &source);
            seen += 1;
        }
    }
    assert!(seen >= 1, "no shaders found");
}

#[test]
fn the_embedded_source_is_the_file() {
    let file = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/shaders/scene.wgsl"))
        .expect("readable");
    assert_eq!(file, SCENE_WGSL);
}

/// (name, offset, size) of each member of the WGSL struct `name`, and its total size.
fn wgsl_struct(module: &naga::Module, name: &str) -> (Vec<(String, u32, u32)>, u32) {
    let mut layouter = naga::proc::Layouter::default();
    layouter.update(module.to_ctx()).expect("layout");
    let (handle, ty) = module
        .types
        .iter()
        .find(|(_, t)| t.name.as_deref() == Some(name))
        .expect("struct in shader");
    let naga::TypeInner::Struct { members, .. } = &ty.inner else {
        panic!("{name} is not a struct")
    };
    let fields = members
        .iter()
        .map(|m| {
            (
                m.name.clone().unwrap_or_default(),
                m.offset,
                layouter[m.ty].size,
            )
        })
        .collect();
    (fields, layouter[handle].size)
}

#[test]
fn frame_uniform_matches_wgsl_frame() {
    let (module, _) = parse_and_validate("scene.wgsl", SCENE_WGSL);
    let (fields, size) = wgsl_struct(&module, "Frame");
    assert_eq!(size as usize, FRAME_UNIFORM_SIZE);
    assert_eq!(size as usize, std::mem::size_of::<FrameUniform>());
    let rust: [(&str, usize, usize); 12] = [
        ("p", std::mem::offset_of!(FrameUniform, p), 16),
        ("q", std::mem::offset_of!(FrameUniform, q), 16),
        (
            "clip_from_view3",
            std::mem::offset_of!(FrameUniform, clip_from_view3),
            64,
        ),
        ("proj4", std::mem::offset_of!(FrameUniform, proj4), 16),
        ("viewport", std::mem::offset_of!(FrameUniform, viewport), 16),
        ("style", std::mem::offset_of!(FrameUniform, style), 16),
        (
            "edge_color",
            std::mem::offset_of!(FrameUniform, edge_color),
            16,
        ),
        (
            "face_color",
            std::mem::offset_of!(FrameUniform, face_color),
            16,
        ),
        (
            "point_color",
            std::mem::offset_of!(FrameUniform, point_color),
            16,
        ),
        ("palette", std::mem::offset_of!(FrameUniform, palette), 128),
        ("cells", std::mem::offset_of!(FrameUniform, cells), 16),
        (
            "cell_mask",
            std::mem::offset_of!(FrameUniform, cell_mask),
            16,
        ),
    ];
    assert_eq!(fields.len(), rust.len(), "member count");
    for ((wname, woff, wsize), (rname, roff, rsize)) in fields.iter().zip(rust) {
        assert_eq!(wname, rname, "member order");
        assert_eq!(*woff as usize, roff, "offset of {rname}");
        assert_eq!(*wsize as usize, rsize, "size of {rname}");
    }
}

#[test]
fn vertex_inputs_match_the_buffer_layouts() {
    // Edge instances are two vec4 (32 bytes), faces four (corners and colour), points and lines one:
    // the entry points must take exactly that many vec4 inputs.
    let (module, _) = parse_and_validate("scene.wgsl", SCENE_WGSL);
    for (entry, want) in [
        ("vs_edge", 3),
        ("vs_face", 4),
        ("vs_point", 1),
        ("vs_line", 1),
        ("vs_line_view3", 1),
    ] {
        let ep = module
            .entry_points
            .iter()
            .find(|e| e.name == entry)
            .expect("entry point");
        let vec4_inputs = ep
            .function
            .arguments
            .iter()
            .filter(|a| matches!(a.binding, Some(naga::Binding::Location { .. })))
            .filter(|a| {
                matches!(
                    module.types[a.ty].inner,
                    naga::TypeInner::Vector {
                        size: naga::VectorSize::Quad,
                        scalar: naga::Scalar::F32
                    }
                )
            })
            .count();
        assert_eq!(vec4_inputs, want, "{entry}");
    }
}
