//! File IO for the app layer and the CLI (the only layers that touch files): atomic
//! saves, PNG export, scene and animation files, animation export.

mod animate;

pub use animate::{
    ExportOptions, ExportSummary, ExportTarget, animation_scene, export_animation, ffmpeg_available,
};

use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::Context;

use crate::scene::Scene;

/// Writes `bytes` to `path` atomically: into a temporary file beside it, flushed to disk,
/// then renamed over the target. A failure leaves no partial file and the old file intact.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> anyhow::Result<()> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let name = path
        .file_name()
        .with_context(|| format!("{} is not a file path", path.display()))?;
    let tmp = dir.join(format!(
        ".{}.tmp-{}",
        name.to_string_lossy(),
        std::process::id()
    ));
    let result = (|| -> std::io::Result<()> {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if let Err(e) = result {
        let _ = std::fs::remove_file(&tmp);
        return Err(e).with_context(|| format!("cannot write {}", path.display()));
    }
    Ok(())
}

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

/// Reads and parses a scene file.
pub fn load_scene(path: &Path) -> anyhow::Result<Scene> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("cannot read scene file {}", path.display()))?;
    Scene::from_json(&text).with_context(|| format!("cannot open scene file {}", path.display()))
}

/// Saves a scene file atomically.
pub fn save_scene(path: &Path, scene: &Scene) -> anyhow::Result<()> {
    let json = scene.to_json().context("cannot encode the scene")?;
    write_atomic(path, json.as_bytes())
}

/// Reads and parses an animation file. A mesh path in it that does not exist as given
/// is looked up beside the animation file.
pub fn load_animation(path: &Path) -> anyhow::Result<crate::anim::Animation> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("cannot read animation file {}", path.display()))?;
    let mut anim = crate::anim::Animation::from_json(&text)
        .with_context(|| format!("cannot open animation file {}", path.display()))?;
    if let (Some(mesh), Some(dir)) = (&anim.mesh, path.parent()) {
        let beside = dir.join(mesh);
        if !Path::new(mesh).exists() && beside.is_file() {
            anim.mesh = Some(beside.display().to_string());
        }
    }
    Ok(anim)
}

/// Saves an animation file atomically.
pub fn save_animation(path: &Path, anim: &crate::anim::Animation) -> anyhow::Result<()> {
    let json = anim.to_json().context("cannot encode the animation")?;
    write_atomic(path, json.as_bytes())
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
    Path::new(name_or_path).is_file() || crate::mesh::has_mesh_extension(name_or_path)
}

/// [`load_mesh`] with the reading of a leading `4` forced (`None`: the likeliest) and
/// the reader's notes.
pub fn load_mesh_with(
    name_or_path: &str,
    reading: Option<crate::mesh::Reading>,
) -> anyhow::Result<LoadedMesh> {
    if !is_mesh_path(name_or_path) {
        return Ok(LoadedMesh {
            mesh: crate::mesh::builtin(name_or_path)?,
            notes: Vec::new(),
            reading: None,
            ambiguous: false,
        });
    }
    let path = Path::new(name_or_path);
    let text = read_text(path)?;
    let mut resolve = |reference: &str, from: &str| -> Result<(String, String), String> {
        let base = Path::new(from).parent().unwrap_or(Path::new("."));
        let candidate = base.join(reference);
        let text = read_text(&candidate).map_err(|e| format!("{e:#}"))?;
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

fn read_text(path: &Path) -> anyhow::Result<String> {
    let bytes = std::fs::read(path).with_context(|| format!("cannot read {}", path.display()))?;
    String::from_utf8(bytes)
        .map_err(|_| anyhow::anyhow!("{}: not a text file (binary data)", path.display()))
}
