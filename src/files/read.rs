//! Reading text files safely: only regular files (a FIFO would block, a device never
//! ends), never more than a stated size, with a byte-order mark dropped and text that is
//! not UTF-8 read as Latin-1 (so one accented byte in a comment does not refuse a file).

use std::io::Read;
use std::path::Path;

use anyhow::Context;

/// The largest mesh file read (Geomview's and Meshview's files are kilobytes; x5x3x3x
/// as 4OFF is about 2 MB).
pub const MAX_MESH_FILE_BYTES: u64 = 256 << 20;

/// The largest scene or animation file read.
pub const MAX_DOCUMENT_BYTES: u64 = 16 << 20;

/// Reads `path` as text, refusing anything that is not a regular file or is larger than
/// `limit` bytes. `what` names the file's role in messages ("scene file").
pub fn read_text(path: &Path, what: &str, limit: u64) -> anyhow::Result<String> {
    let meta = std::fs::metadata(path)
        .with_context(|| format!("cannot read {what} {}", path.display()))?;
    if let Some(kind) = super::atomic::not_regular(path) {
        anyhow::bail!(
            "cannot read {what} {}: it is {kind}, and only regular files are read",
            path.display()
        );
    }
    if meta.len() > limit {
        anyhow::bail!(
            "cannot read {what} {}: it is {} bytes, over the limit of {} MiB",
            path.display(),
            meta.len(),
            limit >> 20
        );
    }
    let file = std::fs::File::open(path)
        .with_context(|| format!("cannot read {what} {}", path.display()))?;
    // Its size, known: growing a buffer by doubling would hold up to twice the file.
    let mut bytes = Vec::with_capacity(usize::try_from(meta.len().min(limit) + 1).unwrap_or(0));
    // A file that grows while it is read still stops at the limit.
    file.take(limit + 1)
        .read_to_end(&mut bytes)
        .with_context(|| format!("cannot read {what} {}", path.display()))?;
    if bytes.len() as u64 > limit {
        anyhow::bail!(
            "cannot read {what} {}: it grew past the limit of {} MiB",
            path.display(),
            limit >> 20
        );
    }
    Ok(decode_owned(bytes))
}

/// [`decode`] without a copy of UTF-8 text: the file's bytes become the string.
fn decode_owned(mut bytes: Vec<u8>) -> String {
    if bytes.starts_with(b"\xEF\xBB\xBF") {
        bytes.drain(..3);
    }
    match String::from_utf8(bytes) {
        Ok(s) => s,
        Err(e) => e.into_bytes().iter().map(|&b| char::from(b)).collect(),
    }
}

/// Text from bytes: UTF-8 (a leading byte-order mark dropped), else Latin-1, where every
/// byte is a character; binary content is for the parsers to refuse, by line.
#[must_use]
pub fn decode(bytes: &[u8]) -> String {
    let bytes = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    match std::str::from_utf8(bytes) {
        Ok(s) => s.to_owned(),
        Err(_) => bytes.iter().map(|&b| char::from(b)).collect(),
    }
}

/// The first bytes of a regular file, as text (lossy), for telling a mesh by its header;
/// `None` for anything that is not a readable regular file.
#[must_use]
pub fn file_head(path: &std::path::Path, bytes: usize) -> Option<String> {
    use std::io::Read as _;
    let meta = std::fs::metadata(path).ok()?;
    if !meta.is_file() {
        return None;
    }
    let mut buf = Vec::with_capacity(bytes.min(4096));
    std::fs::File::open(path)
        .ok()?
        .take(bytes as u64)
        .read_to_end(&mut buf)
        .ok()?;
    Some(String::from_utf8_lossy(&buf).into_owned())
}
