//! Animation export: every frame of an animation rendered offscreen and written as
//! numbered PNGs, one animated GIF, or an MP4 through ffmpeg. Shared by `hyperarc animate`
//! and the window's export dialog.
//!
//! The output is deterministic: frame times come from the frame index alone, and every
//! encoder here is deterministic, so the same file gives the same bytes on one machine.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use anyhow::Context;

use crate::anim::{Animation, Player};
use crate::mesh::Mesh4;
use crate::render::HeadlessRender;
use crate::scene::Scene;

/// Where the frames go.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ExportTarget {
    /// Numbered PNGs `frame_00000.png`, … in a folder (made if missing).
    Frames(PathBuf),
    /// One animated GIF, looping.
    Gif(PathBuf),
    /// One H.264 MP4 by ffmpeg.
    Mp4(PathBuf),
}

impl ExportTarget {
    /// The path written.
    #[must_use]
    pub fn path(&self) -> &Path {
        match self {
            Self::Frames(p) | Self::Gif(p) | Self::Mp4(p) => p,
        }
    }
}

/// How to export.
#[derive(Clone, Debug, PartialEq)]
pub struct ExportOptions {
    /// Frames per second.
    pub fps: f64,
    /// Width and height in pixels.
    pub size: [u32; 2],
    /// Where.
    pub target: ExportTarget,
}

/// What an export did.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ExportSummary {
    /// Frames written.
    pub frames: usize,
    /// False when the progress callback asked to stop.
    pub completed: bool,
}

/// The scene an animation is seen in: its own mesh and style over `base`.
#[must_use]
pub fn animation_scene(anim: &Animation, base: &Scene) -> Scene {
    let mut scene = base.clone();
    if let Some(m) = &anim.mesh {
        scene.mesh.clone_from(m);
    }
    if let Some(s) = &anim.style {
        scene.style = s.clone();
    }
    scene
}

/// Is ffmpeg on the PATH?
#[must_use]
pub fn ffmpeg_available() -> bool {
    Command::new("ffmpeg")
        .arg("-version")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

/// A frame sink: PNG folder, GIF or ffmpeg pipe.
enum Sink {
    Frames(PathBuf),
    Gif(
        image::codecs::gif::GifEncoder<std::io::BufWriter<std::fs::File>>,
        PathBuf,
        PathBuf,
        u32,
    ),
    Mp4(std::process::Child, PathBuf, PathBuf),
}

impl Sink {
    fn open(opts: &ExportOptions) -> anyhow::Result<Self> {
        let [w, h] = opts.size;
        Ok(match &opts.target {
            ExportTarget::Frames(dir) => {
                std::fs::create_dir_all(dir)
                    .with_context(|| format!("cannot make the folder {}", dir.display()))?;
                Self::Frames(dir.clone())
            }
            ExportTarget::Gif(path) => {
                // GIF delays are in hundredths of a second.
                let delay_cs = (100.0 / opts.fps).round().max(1.0) as u32;
                // Written beside the target and renamed at the end, like every save.
                let tmp = path.with_extension("partial.gif");
                let file = std::fs::File::create(&tmp)
                    .with_context(|| format!("cannot write {}", tmp.display()))?;
                let mut enc = image::codecs::gif::GifEncoder::new_with_speed(
                    std::io::BufWriter::new(file),
                    10,
                );
                enc.set_repeat(image::codecs::gif::Repeat::Infinite)
                    .context("GIF encoding failed")?;
                Self::Gif(enc, tmp, path.clone(), delay_cs)
            }
            ExportTarget::Mp4(path) => {
                if !ffmpeg_available() {
                    anyhow::bail!(
                        "MP4 export needs ffmpeg, which is not installed (not found on PATH). \
                         Install it (e.g. `apt-get install ffmpeg`), or export PNG frames \
                         (--out) or a GIF (--gif) instead"
                    );
                }
                let tmp = path.with_extension("partial.mp4");
                let child = Command::new("ffmpeg")
                    .args([
                        "-y",
                        "-loglevel",
                        "error",
                        "-f",
                        "rawvideo",
                        "-pix_fmt",
                        "rgba",
                    ])
                    .args(["-s", &format!("{w}x{h}"), "-r", &opts.fps.to_string()])
                    .args(["-i", "-", "-c:v", "libx264", "-pix_fmt", "yuv420p"])
                    // yuv420p needs even sizes.
                    .args(["-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-f", "mp4"])
                    .arg(&tmp)
                    .stdin(Stdio::piped())
                    .stdout(Stdio::null())
                    .spawn()
                    .context("cannot start ffmpeg")?;
                Self::Mp4(child, tmp, path.clone())
            }
        })
    }

    fn push(&mut self, index: usize, size: [u32; 2], rgba: Vec<u8>) -> anyhow::Result<()> {
        match self {
            Self::Frames(dir) => {
                super::save_png(&dir.join(format!("frame_{index:05}.png")), size, &rgba)
            }
            Self::Gif(enc, _, _, delay_cs) => {
                let img = image::RgbaImage::from_raw(size[0], size[1], rgba)
                    .context("frame has the wrong size")?;
                let delay = image::Delay::from_numer_denom_ms(*delay_cs * 10, 1);
                enc.encode_frame(image::Frame::from_parts(img, 0, 0, delay))
                    .context("GIF encoding failed")
            }
            Self::Mp4(child, ..) => child
                .stdin
                .as_mut()
                .context("ffmpeg closed its input")?
                .write_all(&rgba)
                .context("ffmpeg stopped taking frames"),
        }
    }

    fn finish(self, completed: bool) -> anyhow::Result<()> {
        match self {
            Self::Frames(_) => Ok(()),
            Self::Gif(enc, tmp, path, _) => {
                // Dropping the encoder writes the GIF trailer and flushes the file.
                drop(enc);
                if completed {
                    std::fs::rename(&tmp, &path)
                        .with_context(|| format!("cannot write {}", path.display()))
                } else {
                    let _ = std::fs::remove_file(&tmp);
                    Ok(())
                }
            }
            Self::Mp4(mut child, tmp, path) => {
                drop(child.stdin.take());
                let status = child.wait().context("ffmpeg did not finish")?;
                if completed && status.success() {
                    std::fs::rename(&tmp, &path)
                        .with_context(|| format!("cannot write {}", path.display()))?;
                    Ok(())
                } else {
                    let _ = std::fs::remove_file(&tmp);
                    if completed {
                        anyhow::bail!("ffmpeg failed ({status})");
                    }
                    Ok(())
                }
            }
        }
    }
}

/// Renders every frame of `anim` (at `opts.fps`, first key to end inclusive) with `mesh`
/// in `scene` and writes them. `progress(done, total)` is called after each frame; when it
/// returns false the export stops, and a GIF or MP4 is not written at all (PNG frames
/// already written stay).
pub fn export_animation(
    anim: &Animation,
    mesh: &Mesh4,
    scene: &Scene,
    opts: &ExportOptions,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> anyhow::Result<ExportSummary> {
    let [w, h] = opts.size;
    if !(1..=8192).contains(&w) || !(1..=8192).contains(&h) {
        anyhow::bail!("the frame size must be 1 to 8192 pixels each way, got {w}×{h}");
    }
    if anim.keyframes.is_empty() {
        anyhow::bail!("the animation has no keyframes");
    }
    let player = Player::new(anim)?;
    let times = anim.sample_times(opts.fps)?;
    let renderer = HeadlessRender::new(scene.style.msaa, mesh)?;
    let target = renderer.target(opts.size)?;
    let mut sink = Sink::open(opts)?;
    let mut done = 0;
    let mut completed = true;
    for (i, &t) in times.iter().enumerate() {
        let f = player.frame(t);
        // The animation drives projection and camera; the scene gives the style.
        let view = crate::scene::ViewSettings {
            projection: f.projection,
            camera: f.camera,
            style: scene.style.clone(),
        };
        let rgba = renderer
            .render_on(&target, &view, &f.orientation)
            .context("rendering failed")?;
        if let Err(e) = sink.push(i, opts.size, rgba) {
            let _ = sink.finish(false);
            return Err(e);
        }
        done += 1;
        if !progress(done, times.len()) {
            completed = false;
            break;
        }
    }
    sink.finish(completed)?;
    Ok(ExportSummary {
        frames: done,
        completed,
    })
}
