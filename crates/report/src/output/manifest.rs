//! The manifest at the end of `summary.json`: every other file of the run
//! folder with its size and CRC-32 (the checksum of zlib, PNG and gzip:
//! `zlib.crc32(data)` in Python, `crc32` on the command line), and for an
//! array its shape, element type, units and description, so that a folder
//! kept for years can be checked for missing or altered files.

use super::{ArrayInfo, StoredArray};
use crate::error::Error;
use serde::Serialize;
use std::path::Path;

/// One file of a run folder.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FileEntry {
    /// Path inside the run folder, `/`-separated.
    pub path: String,
    /// Size, bytes.
    pub size_bytes: u64,
    /// CRC-32 (IEEE 802.3 polynomial, as zlib) of the content, 8 hex digits.
    pub crc32: String,
    /// For a `.npy` array: what it holds.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub array: Option<ArrayEntry>,
}

/// What an array file holds.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ArrayEntry {
    /// Shape, outermost first.
    pub shape: Vec<usize>,
    /// NumPy element type (`float64`, `int64`, `complex128`).
    pub dtype: String,
    /// Units, description, dimension names and sampling.
    #[serde(flatten)]
    pub info: ArrayInfo,
}

/// Every file under `folder` (sorted by path) with its checksum, the
/// arrays described from `arrays`.
pub(super) fn list(folder: &Path, arrays: &[StoredArray]) -> Result<Vec<FileEntry>, Error> {
    let mut entries = Vec::new();
    collect(folder, "", arrays, &mut entries)?;
    entries.sort_by(|a, b| a.path.cmp(&b.path));
    Ok(entries)
}

fn collect(
    folder: &Path,
    prefix: &str,
    arrays: &[StoredArray],
    entries: &mut Vec<FileEntry>,
) -> Result<(), Error> {
    let io = |source| Error::Io {
        path: folder.to_path_buf(),
        source,
    };
    for entry in std::fs::read_dir(folder).map_err(io)? {
        let entry = entry.map_err(io)?;
        let name = entry.file_name().to_string_lossy().into_owned();
        let path = format!("{prefix}{name}");
        if entry.file_type().map_err(io)?.is_dir() {
            collect(&entry.path(), &format!("{path}/"), arrays, entries)?;
            continue;
        }
        let bytes = std::fs::read(entry.path()).map_err(|source| Error::Io {
            path: entry.path(),
            source,
        })?;
        let array = arrays
            .iter()
            .find(|a| prefix.is_empty() && format!("{}.npy", a.info.name) == name)
            .map(|a| ArrayEntry {
                shape: a.shape.clone(),
                dtype: a.data.dtype().to_string(),
                info: a.info.clone(),
            });
        entries.push(FileEntry {
            path,
            size_bytes: bytes.len() as u64,
            crc32: format!("{:08x}", crc32fast::hash(&bytes)),
            array,
        });
    }
    Ok(())
}

/// A summary followed by the manifest of its folder, `files` (the
/// summary's own keys first, in their order).
#[derive(Debug, Serialize)]
pub(super) struct WithManifest<'a, T: Serialize> {
    /// The command's summary (a struct or a JSON object).
    #[serde(flatten)]
    pub summary: &'a T,
    /// Every other file of the folder.
    pub files: Vec<FileEntry>,
}
