//! Writing files atomically, and never through anything but a regular file: the bytes go
//! into a uniquely named temporary file in the destination's folder, are flushed to disk,
//! and only then renamed over the destination. A failure or a drop before the rename
//! removes the temporary file and leaves the destination as it was.

use std::fs::{File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use anyhow::Context;

/// What kind of thing a path is, in words, when it is not a regular file.
fn kind_of(meta: &std::fs::Metadata) -> &'static str {
    use std::os::unix::fs::FileTypeExt;
    let t = meta.file_type();
    if t.is_dir() {
        "a directory"
    } else if t.is_fifo() {
        "a FIFO (named pipe)"
    } else if t.is_socket() {
        "a socket"
    } else if t.is_char_device() {
        "a character device"
    } else if t.is_block_device() {
        "a block device"
    } else {
        "not a regular file"
    }
}

/// The kind of a path that exists but is not a regular file, in words.
pub(crate) fn not_regular(path: &Path) -> Option<&'static str> {
    std::fs::metadata(path)
        .ok()
        .filter(|m| !m.is_file())
        .map(|m| kind_of(&m))
}

/// Refuses a destination that exists and is not a regular file (a device, a FIFO, a
/// socket, a directory), or whose folder does not exist.
pub fn check_destination(dest: &Path) -> anyhow::Result<()> {
    if let Some(kind) = not_regular(dest) {
        anyhow::bail!(
            "{} is {kind}; Hyperarc writes only regular files and leaves it alone",
            dest.display()
        );
    }
    let dir = folder_of(dest);
    if !dir.is_dir() {
        anyhow::bail!(
            "cannot write {}: the folder {} does not exist",
            dest.display(),
            dir.display()
        );
    }
    Ok(())
}

fn folder_of(dest: &Path) -> PathBuf {
    match dest.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// A file being written atomically (see the module docs).
#[derive(Debug)]
pub struct AtomicFile {
    dest: PathBuf,
    tmp: PathBuf,
    file: Option<File>,
}

impl AtomicFile {
    /// Starts writing `dest`: checks it, and creates a new temporary file beside it. A
    /// symbolic link is written through: its target is replaced (atomically, in the
    /// target's folder) and the link stays a link.
    pub fn create(dest: &Path) -> anyhow::Result<Self> {
        static NEXT: AtomicU64 = AtomicU64::new(0);
        let dest = &resolve_links(dest)?;
        check_destination(dest)?;
        let name = dest
            .file_name()
            .with_context(|| format!("{} is not a file path", dest.display()))?
            .to_string_lossy()
            .into_owned();
        let dir = folder_of(dest);
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.subsec_nanos());
        let mut last = None;
        for _ in 0..64 {
            let n = NEXT.fetch_add(1, Ordering::Relaxed);
            let tmp = dir.join(format!(".{name}.{}-{n}-{nanos:x}.tmp", std::process::id()));
            // Registered before it exists, so an interrupt never leaves it behind.
            super::cleanup::register(&tmp);
            match OpenOptions::new().write(true).create_new(true).open(&tmp) {
                Ok(file) => {
                    return Ok(Self {
                        dest: dest.to_path_buf(),
                        tmp,
                        file: Some(file),
                    });
                }
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                    super::cleanup::unregister(&tmp);
                    last = Some(e);
                }
                Err(e) => {
                    super::cleanup::unregister(&tmp);
                    return Err(e).with_context(|| format!("cannot write {}", dest.display()));
                }
            }
        }
        Err(last.unwrap_or_else(|| std::io::Error::other("no free temporary name")))
            .with_context(|| format!("cannot write {}", dest.display()))
    }

    /// The destination.
    #[must_use]
    pub fn dest(&self) -> &Path {
        &self.dest
    }

    /// The temporary file's path, for a program that writes it itself (ffmpeg).
    #[must_use]
    pub fn temp_path(&self) -> &Path {
        &self.tmp
    }

    /// A second handle on the temporary file, for a writer that must own one.
    pub fn handle(&self) -> anyhow::Result<File> {
        self.file
            .as_ref()
            .context("the file is already closed")?
            .try_clone()
            .with_context(|| format!("cannot write {}", self.dest.display()))
    }

    /// Flushes the temporary file to disk and renames it over the destination.
    pub fn commit(mut self) -> anyhow::Result<()> {
        let dest = self.dest.clone();
        let result = (|| -> anyhow::Result<()> {
            // Whatever wrote the file (this handle or another program), sync what is there.
            let file = match self.file.take() {
                Some(f) => f,
                None => File::open(&self.tmp)?,
            };
            file.sync_all()?;
            drop(file);
            // The destination may have become a device or a folder meanwhile.
            check_destination(&dest)?;
            std::fs::rename(&self.tmp, &dest)?;
            super::cleanup::unregister(&self.tmp);
            if let Ok(dir) = File::open(folder_of(&dest)) {
                let _ = dir.sync_all();
            }
            Ok(())
        })();
        result.with_context(|| format!("cannot write {}", dest.display()))
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        match &mut self.file {
            Some(f) => f.write(buf),
            None => Err(std::io::Error::other("the file is already closed")),
        }
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.file.as_mut().map_or(Ok(()), Write::flush)
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        // Committed files were renamed away; anything still here is a leftover.
        drop(self.file.take());
        let _ = std::fs::remove_file(&self.tmp);
        super::cleanup::unregister(&self.tmp);
    }
}

/// The file a path finally names, following symbolic links (a dangling one names the
/// file it would create); more than 40 hops is a loop.
fn resolve_links(path: &Path) -> anyhow::Result<PathBuf> {
    let mut p = path.to_path_buf();
    for _ in 0..40 {
        match std::fs::symlink_metadata(&p) {
            Ok(m) if m.file_type().is_symlink() => {
                let target = std::fs::read_link(&p)
                    .with_context(|| format!("cannot read the link {}", p.display()))?;
                p = if target.is_relative() {
                    folder_of(&p).join(target)
                } else {
                    target
                };
            }
            _ => return Ok(p),
        }
    }
    anyhow::bail!(
        "cannot write {}: its symbolic links loop (more than 40 hops)",
        path.display()
    )
}

/// Writes two files as one: both are complete on disk before either is renamed, and when
/// the second rename fails the first destination gets its old file back, so the pair is
/// never mixed (an OBJ and its MTL).
pub fn commit_pair(first: AtomicFile, second: AtomicFile) -> anyhow::Result<()> {
    for f in [&first, &second] {
        if let Some(file) = &f.file {
            file.sync_all()
                .with_context(|| format!("cannot write {}", f.dest.display()))?;
        }
    }
    // The first destination's old file, kept under a temporary name until the second
    // rename is done (a hard link: nothing is copied).
    let first_dest = first.dest.clone();
    let backup = first.tmp.with_extension("old");
    super::cleanup::register(&backup);
    let old = first_dest.is_file();
    // A hard link where the file system has them, else a copy.
    let kept = old
        && (std::fs::hard_link(&first_dest, &backup).is_ok()
            || std::fs::copy(&first_dest, &backup).is_ok());
    if old && !kept {
        super::cleanup::unregister(&backup);
        anyhow::bail!(
            "cannot write {}: no copy of the old file could be kept to write the pair safely",
            first_dest.display()
        );
    }
    let drop_backup = || {
        let _ = std::fs::remove_file(&backup);
        super::cleanup::unregister(&backup);
    };
    if let Err(e) = first.commit() {
        drop_backup();
        return Err(e);
    }
    if let Err(e) = second.commit() {
        if kept {
            let _ = std::fs::rename(&backup, &first_dest);
        } else {
            // There was no old file: the new one alone would be half a pair.
            let _ = std::fs::remove_file(&first_dest);
        }
        drop_backup();
        return Err(e);
    }
    drop_backup();
    Ok(())
}

/// Writes `bytes` to `path` atomically (see the module docs).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> anyhow::Result<()> {
    let mut f = AtomicFile::create(path)?;
    f.write_all(bytes)
        .with_context(|| format!("cannot write {}", path.display()))?;
    f.commit()
}
