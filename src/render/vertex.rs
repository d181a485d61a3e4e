//! The vertex records of a mesh's GPU buffers, one named Pod struct each, mirrored field by
//! field in the WGSL vertex inputs (`@location(i)` is field `i`, a `vec4<f32>`); a test
//! checks every vertex entry point against its record through naga, as the uniform is.

/// A vertex record: `[f32; 4]` fields at locations 0, 1, … in order.
macro_rules! vertex_record {
    ($(#[$m:meta])* $name:ident { $($(#[$fm:meta])* $field:ident),+ $(,)? }) => {
        $(#[$m])*
        #[repr(C)]
        #[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
        pub struct $name {
            $($(#[$fm])* pub $field: [f32; 4],)+
        }

        impl $name {
            /// Its fields in order: the WGSL inputs at locations 0, 1, ….
            pub const FIELDS: &'static [&'static str] = &[$(stringify!($field)),+];
            /// One vec4 attribute a field.
            pub const ATTRIBUTES: u32 = Self::FIELDS.len() as u32;
        }
    };
}

vertex_record! {
    /// An edge: both ends and its colour from the file (alpha 0: none).
    EdgeVertex {
        /// One end.
        a4,
        /// The other end.
        b4,
        /// The file's colour.
        color,
    }
}

vertex_record! {
    /// A vertex's position (also the baselines' line vertices).
    PointVertex {
        /// The position.
        v4,
    }
}

vertex_record! {
    /// A vertex already turned and projected to the 3D view on the CPU, with its w: the
    /// benchmarks' CPU-transform baseline.
    View3Vertex {
        /// x, y, z in the 3D view, and w.
        v3,
    }
}

vertex_record! {
    /// A face triangle: three corners, the face's colour from the file (alpha 0: none),
    /// and the outward 4D normals of the (up to two) cells it bounds (zero: none).
    FaceTriangle {
        /// A corner.
        a4,
        /// A corner.
        b4,
        /// A corner.
        c4,
        /// The file's colour.
        color,
        /// The first cell's normal.
        n1,
        /// The second cell's normal.
        n2,
    }
}

vertex_record! {
    /// A triangle of a cell's face: three corners, the cell's centroid, outward normal and
    /// type (`info.x`), and its colour from the file (alpha 0: none).
    CellTriangle {
        /// A corner.
        a4,
        /// A corner.
        b4,
        /// A corner.
        c4,
        /// The cell's centroid.
        centroid4,
        /// The cell's outward normal.
        normal4,
        /// The cell's type in x.
        info,
        /// The file's colour.
        color,
    }
}

vertex_record! {
    /// An edge of a cell's face: both ends, the cell's centroid, outward normal and type.
    CellEdge {
        /// One end.
        a4,
        /// The other end.
        b4,
        /// The cell's centroid.
        centroid4,
        /// The cell's outward normal.
        normal4,
        /// The cell's type in x.
        info,
    }
}

/// Which record each vertex entry point of the shaders reads.
pub const ENTRY_RECORDS: [(&str, &[&str]); 14] = [
    ("vs_edge", EdgeVertex::FIELDS),
    ("vs_face_id", FaceTriangle::FIELDS),
    ("vs_cell_face_id", CellTriangle::FIELDS),
    ("vs_point", PointVertex::FIELDS),
    ("vs_face", FaceTriangle::FIELDS),
    ("vs_cell_face", CellTriangle::FIELDS),
    ("vs_cell_edge", CellEdge::FIELDS),
    ("vs_slice_face", CellTriangle::FIELDS),
    ("vs_retina", CellTriangle::FIELDS),
    ("vs_slice_cell_edge", CellTriangle::FIELDS),
    ("vs_slice_edge", FaceTriangle::FIELDS),
    ("vs_slice_trace", FaceTriangle::FIELDS),
    ("vs_line", PointVertex::FIELDS),
    ("vs_line_view3", View3Vertex::FIELDS),
];

/// The vec4 attributes entry point `vs` reads, from [`ENTRY_RECORDS`]; 0 for a name not
/// there (pipeline creation then fails validation, and the shader test names it).
#[must_use]
pub fn attributes_for(vs: &str) -> u32 {
    ENTRY_RECORDS
        .iter()
        .find(|(e, _)| *e == vs)
        .map_or(0, |(_, fields)| fields.len() as u32)
}
