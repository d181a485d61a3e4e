//! File IO for the app layer and the CLI (the only layers that touch files): atomic
//! saves, PNG export, scene and animation files, animation export.

mod animate;
mod atomic;
mod cleanup;
mod complete;
pub mod gamepad;
mod model3;
mod read;
pub mod spacenav;

pub use animate::{
    ExportOptions, ExportSummary, ExportTarget, animation_scene, export_animation,
    ffmpeg_available, gif_delay_cs,
};
pub use atomic::{AtomicFile, check_destination, write_atomic};
pub use cleanup::{interrupted, on_interrupt_close_with, on_interrupt_remove_temporaries};
pub use complete::{common_prefix, complete_path};
pub use model3::{model_glb, model_obj, model_stl, write_model};
pub use read::{MAX_DOCUMENT_BYTES, MAX_MESH_FILE_BYTES, decode, file_head, read_text};

use std::path::Path;

use anyhow::Context;

use crate::scene::Scene;

/// Encodes RGBA8 rows as PNG and saves them atomically.
pub fn save_png(path: &Path, size: [u32; 2], rgba: &[u8]) -> anyhow::Result<()> {
    let mut png = Vec::new();
    image::write_buffer_with_format(
        &mut std::io::Cursor::new(&mut png),
        rgba,
        size[0],
        size[1],
        image::ExtendedColorType::Rgba8,
        image::ImageFormat::Png,
    )
    .context("PNG encoding failed")?;
    write_atomic(path, &png)
}

/// Reads and parses a scene file. A relative mesh path in it is read from the scene
/// file's folder.
pub fn load_scene(path: &Path) -> anyhow::Result<Scene> {
    let text = read_text(path, "scene file", MAX_DOCUMENT_BYTES)?;
    let mut scene = Scene::from_json(&text)
        .with_context(|| format!("cannot open scene file {}", path.display()))?;
    scene.mesh = beside(path, &scene.mesh);
    Ok(scene)
}

/// Saves a scene file atomically.
pub fn save_scene(path: &Path, scene: &Scene) -> anyhow::Result<()> {
    let json = scene.to_json().context("cannot encode the scene")?;
    write_atomic(path, json.as_bytes())
}

/// Reads and parses an animation file. A relative mesh path in it is read from the
/// animation file's folder.
pub fn load_animation(path: &Path) -> anyhow::Result<crate::anim::Animation> {
    let text = read_text(path, "animation file", MAX_DOCUMENT_BYTES)?;
    let mut anim = crate::anim::Animation::from_json(&text)
        .with_context(|| format!("cannot open animation file {}", path.display()))?;
    anim.mesh = anim.mesh.map(|m| beside(path, &m));
    Ok(anim)
}

/// Saves an animation file atomically.
pub fn save_animation(path: &Path, anim: &crate::anim::Animation) -> anyhow::Result<()> {
    let json = anim.to_json().context("cannot encode the animation")?;
    write_atomic(path, json.as_bytes())
}

/// A mesh named in a document at `doc`: a relative file path is taken from the document's
/// folder (as a web page's links are), a built-in name stays as it is.
fn beside(doc: &Path, mesh: &str) -> String {
    let p = Path::new(mesh);
    match doc.parent() {
        Some(dir) if is_mesh_path(mesh) && p.is_relative() && !dir.as_os_str().is_empty() => {
            dir.join(p).display().to_string()
        }
        _ => mesh.to_owned(),
    }
}

/// A mesh read from a file, with what the reader noticed.
#[derive(Clone, Debug)]
pub struct LoadedMesh {
    /// The mesh.
    pub mesh: crate::mesh::Mesh4,
    /// What the user should know: the format, dropped dimensions, the reading used.
    pub notes: Vec<String>,
    /// How a leading `4` was read, when the file had one.
    pub reading: Option<crate::mesh::Reading>,
    /// The other reading is as plausible (offer it).
    pub ambiguous: bool,
}

/// A mesh by name or path: an existing file (or a name with a mesh file's extension) is
/// read as a mesh file, anything else is a built-in name or diagram.
pub fn load_mesh(name_or_path: &str) -> anyhow::Result<crate::mesh::Mesh4> {
    Ok(load_mesh_with(name_or_path, None)?.mesh)
}

/// Is this a file path (rather than a built-in name)?
#[must_use]
pub fn is_mesh_path(name_or_path: &str) -> bool {
    Path::new(name_or_path).exists() || crate::mesh::looks_like_file(name_or_path)
}

/// [`load_mesh`] with the reading of a leading `4` forced (`None`: the likeliest) and
/// the reader's notes.
pub fn load_mesh_with(
    name_or_path: &str,
    reading: Option<crate::mesh::Reading>,
) -> anyhow::Result<LoadedMesh> {
    load_source(&source_of(name_or_path), reading)
}

/// What command-line or typed text names: an existing file first, else by its form.
#[must_use]
pub fn source_of(name_or_path: &str) -> crate::scene::MeshSource {
    if Path::new(name_or_path).exists() {
        crate::scene::MeshSource::File(name_or_path.into())
    } else {
        crate::scene::MeshSource::typed(name_or_path)
    }
}

/// The mesh a source names, with the reader's notes for a file.
pub fn load_source(
    source: &crate::scene::MeshSource,
    reading: Option<crate::mesh::Reading>,
) -> anyhow::Result<LoadedMesh> {
    let Some(path) = source.path() else {
        return Ok(LoadedMesh {
            mesh: crate::mesh::builtin(source.builtin_text().unwrap_or_default())?,
            notes: Vec::new(),
            reading: None,
            ambiguous: false,
        });
    };
    let text = read_text(path, "mesh file", MAX_MESH_FILE_BYTES)?;
    let mut resolve = |reference: &str, from: &str| -> Result<(String, String), String> {
        let base = Path::new(from).parent().unwrap_or(Path::new("."));
        let candidate = base.join(reference);
        let text = read_text(&candidate, "mesh file", MAX_MESH_FILE_BYTES)
            .map_err(|e| format!("{e:#}"))?;
        let id = std::fs::canonicalize(&candidate).unwrap_or(candidate);
        Ok((id.display().to_string(), text))
    };
    let id = std::fs::canonicalize(path)
        .unwrap_or_else(|_| path.to_path_buf())
        .display()
        .to_string();
    let read = crate::mesh::read(&text, &id, reading, &mut resolve)?;
    Ok(LoadedMesh {
        mesh: read.mesh,
        notes: read.notes,
        reading: read.reading,
        ambiguous: read.ambiguous,
    })
}

/// Where exports go by default: `$XDG_PICTURES_DIR`, else `~/Pictures` when it exists,
/// else the home folder; `None` without a home (then paths stay relative to the working
/// folder).
#[must_use]
pub fn default_export_dir() -> Option<std::path::PathBuf> {
    let dir = |v: &str| {
        std::env::var_os(v)
            .map(std::path::PathBuf::from)
            .filter(|p| p.is_absolute() && p.is_dir())
    };
    dir("XDG_PICTURES_DIR").or_else(|| {
        let home = dir("HOME")?;
        let pictures = home.join("Pictures");
        Some(if pictures.is_dir() { pictures } else { home })
    })
}

/// Opens `folder` in the desktop's file manager, without waiting for it.
pub fn open_folder(folder: &Path) -> anyhow::Result<()> {
    let opener = if cfg!(target_os = "macos") {
        "open"
    } else if cfg!(windows) {
        "explorer"
    } else {
        "xdg-open"
    };
    std::process::Command::new(opener)
        .arg(folder)
        .stdin(std::process::Stdio::null())
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .map(drop)
        .map_err(|e| match e.kind() {
            // The folder is there: what is missing is the program that shows folders.
            std::io::ErrorKind::NotFound => anyhow::anyhow!(
                "no program to open folders ({opener} is not installed{}); the files are in {}",
                if opener == "xdg-open" {
                    ": install xdg-utils"
                } else {
                    ""
                },
                folder.display()
            ),
            _ => anyhow::anyhow!("could not run {opener} to show {}: {e}", folder.display()),
        })
}
