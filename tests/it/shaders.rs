//! Every shader validates with naga (the version wgpu uses), and every GPU struct's Rust
//! layout equals naga's layout of its WGSL mirror, so drift fails CI.

use hyperarc::render::{
    BASELINE_WGSL, BLIT_WGSL, COMMON_WGSL, FRAME_UNIFORM_SIZE, FrameFlags, FrameUniform,
    RETINA_BINS_WGSL, RETINA_WGSL, SCENE_WGSL, UI_WGSL, UiUniform, UiVertex,
};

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

/// The shader sources the renderer builds, each the common part followed by its own.
const SOURCES: [(&str, &str); 6] = [
    ("scene", SCENE_WGSL),
    ("retina", RETINA_WGSL),
    ("retina bins", RETINA_BINS_WGSL),
    ("baseline", BASELINE_WGSL),
    ("blit", BLIT_WGSL),
    ("ui", UI_WGSL),
];

#[test]
fn every_shader_validates() {
    for (name, source) in SOURCES {
        parse_and_validate(name, source);
    }
}

#[test]
fn the_sources_are_assembled_and_every_file_is_used() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/shaders");
    // How the sources are put together: each is the common part and its own, or stands
    // alone (the blit, the panels' shader). Not a byte comparison with the files, which
    // `include_str!` already is.
    assert!(SCENE_WGSL.starts_with(COMMON_WGSL) && SCENE_WGSL.len() > COMMON_WGSL.len());
    assert!(BASELINE_WGSL.starts_with(COMMON_WGSL) && BASELINE_WGSL.len() > COMMON_WGSL.len());
    assert!(RETINA_WGSL.starts_with(COMMON_WGSL) && RETINA_WGSL.len() > COMMON_WGSL.len());
    assert!(
        RETINA_BINS_WGSL.starts_with(SCENE_WGSL) && RETINA_BINS_WGSL.len() > SCENE_WGSL.len(),
        "the binning builds on the scene's shader"
    );
    assert!(!BLIT_WGSL.contains("struct Frame"), "the blit stands alone");
    assert!(
        !UI_WGSL.contains("struct Frame"),
        "the panels' shader stands alone"
    );
    let mut files: Vec<String> = std::fs::read_dir(dir)
        .expect("shaders/")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".wgsl"))
        .collect();
    files.sort();
    assert_eq!(
        files,
        [
            "baseline.wgsl",
            "blit.wgsl",
            "common.wgsl",
            "retina_bins.wgsl",
            "retina_composite.wgsl",
            "scene.wgsl",
            "ui.wgsl"
        ]
    );
}

/// The scalar kind a member is made of (a scalar, or a vector, matrix or array of it).
fn scalar_kind(module: &naga::Module, ty: naga::Handle<naga::Type>) -> naga::ScalarKind {
    match &module.types[ty].inner {
        naga::TypeInner::Scalar(s)
        | naga::TypeInner::Vector { scalar: s, .. }
        | naga::TypeInner::Matrix { scalar: s, .. } => s.kind,
        naga::TypeInner::Array { base, .. } => scalar_kind(module, *base),
        other => panic!("unexpected member type {other:?}"),
    }
}

/// (name, offset, size, scalar kind) of each member of the WGSL struct `name`, and its
/// total size.
#[allow(clippy::type_complexity)]
fn wgsl_struct(
    module: &naga::Module,
    name: &str,
) -> (Vec<(String, u32, u32, naga::ScalarKind)>, u32) {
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
                scalar_kind(module, m.ty),
            )
        })
        .collect();
    (fields, layouter[handle].size)
}

/// naga's members (name, offset, size, scalar kind) equal the Rust struct's, in order.
fn assert_members(
    wgsl: &[(String, u32, u32, naga::ScalarKind)],
    rust: &[(&str, usize, usize, naga::ScalarKind)],
) {
    assert_eq!(wgsl.len(), rust.len(), "member count");
    for ((wname, woff, wsize, wkind), (rname, roff, rsize, rkind)) in wgsl.iter().zip(rust) {
        assert_eq!(wname, rname, "member order");
        assert_eq!(*woff as usize, *roff, "offset of {rname}");
        assert_eq!(*wsize as usize, *rsize, "size of {rname}");
        assert_eq!(wkind, rkind, "scalar type of {rname}");
    }
}

/// The scalar a Rust field is made of, for comparing with naga's member types.
trait ScalarOf {
    const KIND: naga::ScalarKind;
}
impl ScalarOf for f32 {
    const KIND: naga::ScalarKind = naga::ScalarKind::Float;
}
impl ScalarOf for u32 {
    const KIND: naga::ScalarKind = naga::ScalarKind::Uint;
}
impl<T: ScalarOf, const N: usize> ScalarOf for [T; N] {
    const KIND: naga::ScalarKind = T::KIND;
}

/// A field's size and scalar kind, from an accessor (`|f| &f.p`).
fn field<T: ScalarOf>(_: impl Fn(&FrameUniform) -> &T) -> (usize, naga::ScalarKind) {
    (std::mem::size_of::<T>(), T::KIND)
}

macro_rules! fields {
    ($($name:ident),* $(,)?) => {
        [$((
            stringify!($name),
            std::mem::offset_of!(FrameUniform, $name),
            field(|f| &f.$name),
        )),*]
    };
}

#[test]
fn frame_uniform_matches_wgsl_frame() {
    // The blit has no uniform (it reads only its picture), and the panels' shader its own.
    for (name, source) in SOURCES
        .into_iter()
        .filter(|(n, _)| !matches!(*n, "blit" | "ui"))
    {
        let (module, _) = parse_and_validate(name, source);
        let (wgsl, size) = wgsl_struct(&module, "Frame");
        assert_eq!(size as usize, FRAME_UNIFORM_SIZE, "{name}");
        assert_eq!(size as usize, std::mem::size_of::<FrameUniform>(), "{name}");
        let rust = fields![
            p,
            q,
            clip_from_view3,
            palette,
            edge_color,
            face_color,
            point_color,
            eye3,
            light4,
            viewport_px,
            pixels_per_point,
            k,
            eye_margin,
            mesh_scale,
            depth_cue,
            edge_width,
            vertex_size,
            face_opacity,
            cell_shrink,
            flags,
            hidden_types,
            slice_offset,
            specular,
            cull_threshold,
            w_min,
            w_max,
            curvature,
            edge_segments,
            face_grid,
            retina_start,
            retina_step,
            retina_layers,
            retina_axis,
            retina_mode,
            pad0,
            pad1,
            pad2,
        ];
        let rust = rust.map(|(name, offset, (size, kind))| (name, offset, size, kind));
        assert_members(&wgsl, &rust);
    }
}

#[test]
fn frame_flags_match_the_wgsl_constants() {
    let (module, _) = parse_and_validate("scene", SCENE_WGSL);
    let constant = |name: &str| -> u32 {
        let c = module
            .constants
            .iter()
            .find(|(_, c)| c.name.as_deref() == Some(name))
            .unwrap_or_else(|| panic!("{name} in the shader"))
            .1;
        match module.global_expressions[c.init] {
            naga::Expression::Literal(naga::Literal::U32(v)) => v,
            ref other => panic!("{name} = {other:?}"),
        }
    };
    assert_eq!(constant("FLAG_COLOR_BY_W"), FrameFlags::COLOR_BY_W);
    assert_eq!(constant("FLAG_CULL_BACK"), FrameFlags::CULL_BACK);
    assert_eq!(constant("FLAG_COLOR_BY_TYPE"), FrameFlags::COLOR_BY_TYPE);
    assert_eq!(
        constant("FLAG_SLICE_BY_NORMAL"),
        FrameFlags::SLICE_BY_NORMAL
    );
    assert_eq!(constant("FLAG_LIGHT_4D"), FrameFlags::LIGHT_4D);
    assert_eq!(constant("FLAG_LIGHT_3D"), FrameFlags::LIGHT_3D);
    assert_eq!(
        constant("FLAG_COLOR_BY_NORMAL"),
        FrameFlags::COLOR_BY_NORMAL
    );
    assert_eq!(constant("FLAG_COLOR_BY_HOPF"), FrameFlags::COLOR_BY_HOPF);
}

/// Every vertex entry point reads its named record field by field: input `i` (an argument
/// or a member of an input struct) is at location `i`, a `vec4<f32>`, named as the Rust
/// record's field `i` (the records are `[f32; 4]` fields by construction, and the pipelines
/// take their attribute counts from this same table).
#[test]
fn vertex_inputs_match_the_vertex_records() {
    use hyperarc::render::ENTRY_RECORDS;
    let scene = parse_and_validate("scene", SCENE_WGSL).0;
    let baseline = parse_and_validate("baseline", BASELINE_WGSL).0;
    for (entry, fields) in ENTRY_RECORDS {
        let (module, ep) = [&scene, &baseline]
            .into_iter()
            .find_map(|m| {
                m.entry_points
                    .iter()
                    .find(|e| e.name == entry)
                    .map(|e| (m, e))
            })
            .unwrap_or_else(|| panic!("no entry point {entry}"));
        let is_vec4 = |ty: naga::Handle<naga::Type>| {
            matches!(
                module.types[ty].inner,
                naga::TypeInner::Vector {
                    size: naga::VectorSize::Quad,
                    scalar: naga::Scalar::F32
                }
            )
        };
        let location = |b: &Option<naga::Binding>| match b {
            Some(naga::Binding::Location { location, .. }) => Some(*location),
            _ => None,
        };
        // (location, name, vec4) of each located input, from arguments and struct members.
        let mut inputs: Vec<(u32, String, bool)> = Vec::new();
        for a in &ep.function.arguments {
            match &module.types[a.ty].inner {
                naga::TypeInner::Struct { members, .. } if a.binding.is_none() => {
                    for m in members {
                        if let Some(l) = location(&m.binding) {
                            inputs.push((l, m.name.clone().unwrap_or_default(), is_vec4(m.ty)));
                        }
                    }
                }
                _ => {
                    if let Some(l) = location(&a.binding) {
                        inputs.push((l, a.name.clone().unwrap_or_default(), is_vec4(a.ty)));
                    }
                }
            }
        }
        inputs.sort();
        let want: Vec<(u32, String, bool)> = fields
            .iter()
            .enumerate()
            .map(|(i, f)| (i as u32, (*f).to_owned(), true))
            .collect();
        assert_eq!(inputs, want, "{entry}");
    }
}

#[test]
fn ui_uniform_matches_wgsl_ui() {
    let (module, _) = parse_and_validate("ui", UI_WGSL);
    let (wgsl, size) = wgsl_struct(&module, "Ui");
    assert_eq!(size as usize, std::mem::size_of::<UiUniform>());
    let float = naga::ScalarKind::Float;
    let rust = [
        (
            "screen_points",
            std::mem::offset_of!(UiUniform, screen_points),
            8,
            float,
        ),
        ("pad", std::mem::offset_of!(UiUniform, pad), 8, float),
        ("fill", std::mem::offset_of!(UiUniform, fill), 16, float),
    ];
    assert_members(&wgsl, &rust);
}

/// `vs_ui` takes a vec2 position, a vec2 texture coordinate and a u32 colour at locations
/// 0, 1 and 2, and [`UiVertex`] holds them at offsets 0, 8 and 16 of 20 bytes, as the
/// pipeline's `Float32x2, Float32x2, Uint32` attributes read them.
#[test]
fn ui_vertex_matches_vs_ui() {
    let (module, _) = parse_and_validate("ui", UI_WGSL);
    let ep = module
        .entry_points
        .iter()
        .find(|e| e.name == "vs_ui")
        .expect("vs_ui");
    let inputs: Vec<(u32, String)> = ep
        .function
        .arguments
        .iter()
        .map(|a| {
            let Some(naga::Binding::Location { location, .. }) = a.binding else {
                panic!("unlocated input {:?}", a.name)
            };
            let ty = match &module.types[a.ty].inner {
                naga::TypeInner::Vector {
                    size: naga::VectorSize::Bi,
                    scalar: naga::Scalar::F32,
                } => "vec2<f32>",
                naga::TypeInner::Scalar(naga::Scalar::U32) => "u32",
                other => panic!("unexpected input {other:?}"),
            };
            (location, ty.to_owned())
        })
        .collect();
    assert_eq!(
        inputs,
        [
            (0, "vec2<f32>".to_owned()),
            (1, "vec2<f32>".to_owned()),
            (2, "u32".to_owned())
        ]
    );
    assert_eq!(std::mem::offset_of!(UiVertex, pos), 0);
    assert_eq!(std::mem::offset_of!(UiVertex, uv), 8);
    assert_eq!(std::mem::offset_of!(UiVertex, color), 16);
    assert_eq!(std::mem::size_of::<UiVertex>(), 20);
}
