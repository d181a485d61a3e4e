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

use super::AtomicFile;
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
    /// Frames: write into a folder that already holds files (else that is refused).
    pub force: bool,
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
    if let Some(s) = anim.slice {
        scene.slice = s;
    }
    if let Some(n) = anim.net {
        scene.net = n;
    }
    // Keys with a fold show the net.
    scene.net.shown |= anim.keyframes.iter().any(|k| k.net_fold.is_some());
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

/// A frame sink: PNG folder, GIF or ffmpeg pipe. The GIF and MP4 go to a uniquely named
/// temporary file beside the target ([`AtomicFile`]), renamed over it only when complete.
enum Sink {
    /// The folder, and its lock (held until the sink is dropped).
    Frames(PathBuf, #[allow(dead_code)] FolderLock),
    Gif(
        image::codecs::gif::GifEncoder<Latched>,
        AtomicFile,
        Latch,
        f64,
    ),
    Mp4(std::process::Child, AtomicFile),
}

/// The first write error of a [`Latched`] writer, kept for after it was dropped.
type Latch = std::sync::Arc<std::sync::Mutex<Option<std::io::Error>>>;

/// A buffered file writer that remembers its first error, even one that happens when it
/// is flushed on drop: the GIF encoder writes its trailer and drops its writer in its own
/// drop, where errors (a full disk) would otherwise vanish.
struct Latched {
    inner: std::io::BufWriter<std::fs::File>,
    latch: Latch,
}

impl Latched {
    fn keep<T>(&self, r: std::io::Result<T>) -> std::io::Result<T> {
        if let Err(e) = &r
            && let Ok(mut slot) = self.latch.lock()
            && slot.is_none()
        {
            *slot = Some(std::io::Error::new(e.kind(), e.to_string()));
        }
        r
    }
}

impl Write for Latched {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        let r = self.inner.write(buf);
        self.keep(r)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        let r = self.inner.flush();
        self.keep(r)
    }
}

impl Drop for Latched {
    fn drop(&mut self) {
        let r = self.inner.flush();
        let _ = self.keep(r);
    }
}

/// The lock file an export holds in its frames folder, so two exports never mix.
const FRAMES_LOCK: &str = ".hyperarc-export.lock";

/// A frames folder held by this export: its lock file (holding our process id) is made
/// with `O_EXCL` and removed when the export ends, however it ends.
struct FolderLock(PathBuf);

impl FolderLock {
    fn take(dir: &Path) -> anyhow::Result<Self> {
        let path = dir.join(FRAMES_LOCK);
        for _ in 0..2 {
            super::cleanup::register(&path);
            match std::fs::OpenOptions::new()
                .write(true)
                .create_new(true)
                .open(&path)
            {
                Ok(mut f) => {
                    let _ = write!(f, "{}", std::process::id());
                    return Ok(Self(path));
                }
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                    super::cleanup::unregister(&path);
                    let holder = std::fs::read_to_string(&path).unwrap_or_default();
                    let alive = match holder.trim().parse::<u32>() {
                        Ok(pid) => Path::new(&format!("/proc/{pid}")).exists(),
                        // Made but not yet written by the export that made it: held, unless
                        // it has been so for a while (its export died first).
                        Err(_) => std::fs::metadata(&path)
                            .and_then(|m| m.modified())
                            .ok()
                            .and_then(|t| t.elapsed().ok())
                            .is_none_or(|age| age < std::time::Duration::from_secs(10)),
                    };
                    if alive {
                        let who = match holder.trim() {
                            "" => "another export".to_owned(),
                            pid => format!("another export (process {pid})"),
                        };
                        anyhow::bail!(
                            "{who} is writing frames into {}; wait for it to end or choose \
                             another folder",
                            dir.display()
                        );
                    }
                    // Left by an export that was killed: take it over.
                    let _ = std::fs::remove_file(&path);
                }
                Err(e) => {
                    super::cleanup::unregister(&path);
                    return Err(e).with_context(|| format!("cannot lock {}", dir.display()));
                }
            }
        }
        anyhow::bail!(
            "cannot lock {}: its lock file keeps coming back",
            dir.display()
        )
    }
}

impl Drop for FolderLock {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.0);
        super::cleanup::unregister(&self.0);
    }
}

/// Refuses a frames folder that is a file, or that holds files already (unless `force`):
/// older frames mixed into a new set would make a wrong movie.
fn check_frames_folder(dir: &Path, force: bool) -> anyhow::Result<()> {
    if let Some(kind) = super::atomic::not_regular(dir).filter(|_| !dir.is_dir()) {
        anyhow::bail!("{} is {kind}, not a folder for frames", dir.display());
    }
    if dir.is_file() {
        anyhow::bail!("{} is a file, not a folder for frames", dir.display());
    }
    if dir.is_dir() && !force {
        let count = std::fs::read_dir(dir)
            .with_context(|| format!("cannot list {}", dir.display()))?
            .flatten()
            .filter(|e| e.file_name() != FRAMES_LOCK)
            .count();
        if count > 0 {
            anyhow::bail!(
                "the folder {} already holds {count} entries; new frames would mix with them. \
                 Choose an empty or new folder, or pass --force to write over them",
                dir.display()
            );
        }
    }
    Ok(())
}

/// GIF frame delays are whole hundredths of a second, at most 65 535.
const GIF_FPS: std::ops::RangeInclusive<f64> = (100.0 / 65_535.0)..=100.0;

/// Refuses a frame rate a GIF cannot play: its delays are whole hundredths of a second
/// (so at most 100 fps) and at most 655.35 s.
fn check_gif_fps(fps: f64) -> anyhow::Result<()> {
    if !GIF_FPS.contains(&fps) {
        anyhow::bail!(
            "a GIF plays 0.00153 to 100 fps (its frame delays are whole hundredths of a second, \
             at most 655 s), got {}; export PNG frames or an MP4 for {}",
            crate::scene::limits::shown_number(fps),
            if fps > 100.0 {
                "higher rates"
            } else {
                "slower ones"
            }
        );
    }
    Ok(())
}

/// Frame `i`'s delay in hundredths of a second: the rounding remainder is carried, so the
/// first `n` frames last `round(100 n / fps)` in all, within 1 cs of `n / fps`.
#[must_use]
pub fn gif_delay_cs(i: usize, fps: f64) -> u32 {
    let at = |k: usize| (100.0 * k as f64 / fps).round();
    (at(i + 1) - at(i)).clamp(1.0, 65_535.0) as u32
}

impl Sink {
    fn open(opts: &ExportOptions) -> anyhow::Result<Self> {
        let [w, h] = opts.size;
        Ok(match &opts.target {
            ExportTarget::Frames(dir) => {
                check_frames_folder(dir, opts.force)?;
                std::fs::create_dir_all(dir)
                    .with_context(|| format!("cannot make the folder {}", dir.display()))?;
                // Locked, then checked again: two exports started at once both saw an
                // empty folder, but only one holds the lock.
                let lock = FolderLock::take(dir)?;
                check_frames_folder(dir, opts.force)?;
                Self::Frames(dir.clone(), lock)
            }
            ExportTarget::Gif(path) => {
                check_gif_fps(opts.fps)?;
                // Written beside the target and renamed at the end, like every save.
                let file = AtomicFile::create(path)?;
                let latch = Latch::default();
                let writer = Latched {
                    inner: std::io::BufWriter::new(file.handle()?),
                    latch: latch.clone(),
                };
                let mut enc = image::codecs::gif::GifEncoder::new_with_speed(writer, 10);
                enc.set_repeat(image::codecs::gif::Repeat::Infinite)
                    .context("GIF encoding failed")?;
                Self::Gif(enc, file, latch, opts.fps)
            }
            ExportTarget::Mp4(path) => {
                if !ffmpeg_available() {
                    anyhow::bail!(
                        "MP4 export needs ffmpeg, which is not installed (not found on PATH). \
                         Install it (e.g. `apt-get install ffmpeg`), or export PNG frames \
                         (--out) or a GIF (--gif) instead"
                    );
                }
                let file = AtomicFile::create(path)?;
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
                    .arg(file.temp_path())
                    .stdin(Stdio::piped())
                    .stdout(Stdio::null())
                    .spawn()
                    .context("cannot start ffmpeg")?;
                Self::Mp4(child, file)
            }
        })
    }

    fn push(&mut self, index: usize, size: [u32; 2], rgba: Vec<u8>) -> anyhow::Result<()> {
        match self {
            Self::Frames(dir, _) => {
                super::save_png(&dir.join(format!("frame_{index:05}.png")), size, &rgba)
            }
            Self::Gif(enc, _, _, fps) => {
                let img = image::RgbaImage::from_raw(size[0], size[1], rgba)
                    .context("frame has the wrong size")?;
                let delay = image::Delay::from_numer_denom_ms(gif_delay_cs(index, *fps) * 10, 1);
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
            Self::Frames(..) => Ok(()),
            Self::Gif(enc, file, latch, _) => {
                // Dropping the encoder writes the GIF trailer and flushes the file; a write
                // error then (a full disk) is in the latch.
                drop(enc);
                if let Some(e) = latch.lock().ok().and_then(|mut l| l.take()) {
                    return Err(e)
                        .with_context(|| format!("cannot write {}", file.dest().display()));
                }
                // An unfinished export is not written: dropping the file removes it.
                if completed { file.commit() } else { Ok(()) }
            }
            Self::Mp4(mut child, file) => {
                drop(child.stdin.take());
                let status = child.wait().context("ffmpeg did not finish")?;
                if completed && status.success() {
                    file.commit()
                } else if completed {
                    anyhow::bail!("ffmpeg failed ({status})")
                } else {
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
    if anim.keyframes.is_empty() {
        anyhow::bail!("the animation has no keyframes");
    }
    let player = Player::new(anim)?;
    let times = anim.sample_times(opts.fps)?;
    // The net is rebuilt only when the fold moves; a still net is uploaded once.
    let net = if scene.net.shown {
        Some(crate::mesh::net::Net::new(mesh, &scene.net.options())?)
    } else {
        None
    };
    let mut shown_fold = None;
    let mut renderer = HeadlessRender::new(scene.style.msaa, mesh)?;
    let target = renderer
        .target(opts.size)
        .with_context(|| format!("bad frame size {}×{}", opts.size[0], opts.size[1]))?;
    let mut sink = Sink::open(opts)?;
    let mut done = 0;
    let mut completed = true;
    for (i, &t) in times.iter().enumerate() {
        let f = player.frame(t);
        if let Some(net) = &net {
            let fold = f.net_fold.unwrap_or(scene.net.fold);
            if shown_fold != Some(fold) {
                renderer.set_mesh(&net.mesh(f64::from(fold))?)?;
                shown_fold = Some(fold);
            }
        }
        // The animation drives projection and camera; the scene gives the style.
        let view = crate::scene::ViewSettings {
            projection: f.projection,
            camera: f.camera,
            style: scene.style.clone(),
            slice: crate::scene::SliceSettings {
                offset: f.slice_offset.unwrap_or(scene.slice.offset),
                ..scene.slice
            },
            net: crate::scene::NetSettings {
                fold: f.net_fold.unwrap_or(scene.net.fold),
                ..scene.net
            },
            retina: scene.retina,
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
