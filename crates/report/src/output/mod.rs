//! Run folders as transactions: every artifact of a run goes into a hidden
//! staging folder beside the target (`.NAME.staging-PID`), and only
//! [`OutputDir::finish`], once everything is written, puts it in place of
//! the target in one rename (a previous folder of that name is moved aside
//! first and removed after). An interrupted or failed run therefore leaves
//! the previous folder as it was (or no folder) and never a mix of two
//! runs; a run folder that exists is always complete.
//!
//! A run folder holds `summary.json`, one `.npy` per array, the same arrays
//! gathered in `results.h5` (each dataset with its units, description,
//! dimension names and, for a signal, sampling rate and time axis:
//! [`ArrayInfo`]), a `config.toml` echo and the figures (PNG + SVG).
//! `summary.json` ends with a manifest of every other file ([`manifest`]).
//! Whether an existing folder may be replaced is the caller's decision
//! (the command line refuses it without `--overwrite`).

mod array_info;
mod atomic;
mod hdf5;
pub mod manifest;
mod npy;

pub use array_info::{ArrayInfo, Sampling};
pub use atomic::write_atomic;

use crate::error::Error;
use serde::Serialize;
use std::path::{Path, PathBuf};

/// Element data of an array kept for `results.h5`.
#[derive(Debug, Clone)]
enum ArrayData {
    Real(Vec<f64>),
    Integer(Vec<i64>),
    Complex(Vec<f64>),
}

impl ArrayData {
    /// NumPy's name of the element type, as in the manifest.
    fn dtype(&self) -> &'static str {
        match self {
            ArrayData::Real(_) => "float64",
            ArrayData::Integer(_) => "int64",
            ArrayData::Complex(_) => "complex128",
        }
    }

    /// The element type as a `.npy` header names it (little-endian).
    fn npy_descr(&self) -> &'static str {
        match self {
            ArrayData::Real(_) => "<f8",
            ArrayData::Integer(_) => "<i8",
            ArrayData::Complex(_) => "<c16",
        }
    }

    /// The elements as little-endian bytes in C order (a complex value as
    /// its real then its imaginary part).
    fn le_bytes(&self) -> Vec<u8> {
        match self {
            ArrayData::Real(values) | ArrayData::Complex(values) => {
                values.iter().flat_map(|v| v.to_le_bytes()).collect()
            }
            ArrayData::Integer(values) => values.iter().flat_map(|v| v.to_le_bytes()).collect(),
        }
    }
}

#[derive(Debug, Clone)]
struct StoredArray {
    info: ArrayInfo,
    shape: Vec<usize>,
    data: ArrayData,
}

/// One run's output directory, staged until [`OutputDir::finish`].
#[derive(Debug)]
pub struct OutputDir {
    root: PathBuf,
    staging: PathBuf,
    arrays: Vec<StoredArray>,
    finished: bool,
}

/// The folder `root` lives in and its own name.
fn parent_and_name(root: &Path) -> Result<(PathBuf, String), Error> {
    let name = root
        .file_name()
        .and_then(|n| n.to_str())
        .filter(|n| !n.is_empty())
        .ok_or_else(|| Error::BadName(root.display().to_string()))?
        .to_string();
    let parent = root
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .map_or_else(|| PathBuf::from("."), Path::to_path_buf);
    Ok((parent, name))
}

impl OutputDir {
    /// Starts a run folder that will become `root`: creates its parents
    /// and a fresh staging folder beside it (stale staging folders of
    /// `root` from interrupted runs are removed).
    pub fn create(root: impl AsRef<Path>) -> Result<Self, Error> {
        let root = root.as_ref().to_path_buf();
        let (parent, name) = parent_and_name(&root)?;
        let io = |path: &Path| {
            let path = path.to_path_buf();
            move |source| Error::Io { path, source }
        };
        std::fs::create_dir_all(&parent).map_err(io(&root))?;
        let stale = format!(".{name}.staging-");
        for entry in std::fs::read_dir(&parent).map_err(io(&parent))?.flatten() {
            if entry.file_name().to_string_lossy().starts_with(&stale) {
                let _ = std::fs::remove_dir_all(entry.path());
            }
        }
        let staging = parent.join(format!(".{name}.staging-{}", std::process::id()));
        std::fs::create_dir_all(&staging).map_err(io(&staging))?;
        Ok(Self {
            root,
            staging,
            arrays: Vec::new(),
            finished: false,
        })
    }

    /// The folder the run becomes when finished.
    pub fn path(&self) -> &Path {
        &self.root
    }

    /// Full path of an artifact in the (staged) run folder.
    pub fn file(&self, name: &str) -> Result<PathBuf, Error> {
        check_name(name)?;
        Ok(self.staging.join(name))
    }

    /// Writes raw bytes atomically under `name`.
    pub fn write_bytes(&self, name: &str, bytes: &[u8]) -> Result<PathBuf, Error> {
        let path = self.file(name)?;
        write_atomic(&path, bytes)?;
        Ok(path)
    }

    /// Writes a value as pretty-printed JSON under `name`.
    pub fn write_json<T: Serialize>(&self, name: &str, value: &T) -> Result<PathBuf, Error> {
        let text = serde_json::to_string_pretty(value).map_err(|e| Error::Encode {
            name: name.to_string(),
            message: e.to_string(),
        })?;
        self.write_bytes(name, format!("{text}\n").as_bytes())
    }

    /// Writes a real `f64` array (row-major, C order) described by `info`
    /// as `NAME.npy` and keeps it for `results.h5`.
    pub fn write_array(
        &mut self,
        info: ArrayInfo,
        shape: &[usize],
        data: &[f64],
    ) -> Result<PathBuf, Error> {
        check_shape(&info.name, shape, data.len())?;
        self.store(info, shape, ArrayData::Real(data.to_vec()))
    }

    /// Writes an integer array (tooth numbers, nodal diameters, counts)
    /// described by `info` as `NAME.npy` (`int64`) and keeps it for
    /// `results.h5`.
    pub fn write_integer_array(
        &mut self,
        info: ArrayInfo,
        shape: &[usize],
        data: &[i64],
    ) -> Result<PathBuf, Error> {
        check_shape(&info.name, shape, data.len())?;
        self.store(info, shape, ArrayData::Integer(data.to_vec()))
    }

    /// Writes a complex array given as interleaved (re, im) pairs as
    /// `NAME.npy` (`complex128`); in `results.h5` it is a compound of two
    /// `float64` fields `r` and `i`, which h5py reads as `complex128`.
    pub fn write_complex_array(
        &mut self,
        info: ArrayInfo,
        shape: &[usize],
        interleaved: &[f64],
    ) -> Result<PathBuf, Error> {
        let expected = 2 * shape.iter().product::<usize>();
        if interleaved.len() != expected {
            return Err(Error::Shape {
                name: info.name.clone(),
                shape: shape.to_vec(),
                expected,
                actual: interleaved.len(),
            });
        }
        self.store(info, shape, ArrayData::Complex(interleaved.to_vec()))
    }

    /// Checks `info` against `shape`, writes `NAME.npy` and keeps the array
    /// for `results.h5`.
    fn store(
        &mut self,
        info: ArrayInfo,
        shape: &[usize],
        data: ArrayData,
    ) -> Result<PathBuf, Error> {
        check_name(&info.name)?;
        self.check_new(&info.name)?;
        info.check(shape)?;
        let npy_bytes = npy::encode(data.npy_descr(), shape, &data.le_bytes());
        let path = self.write_bytes(&format!("{}.npy", info.name), &npy_bytes)?;
        self.arrays.push(StoredArray {
            info,
            shape: shape.to_vec(),
            data,
        });
        Ok(path)
    }

    /// An error if an array of this name was written already: two arrays
    /// of one name would overwrite one `.npy` and duplicate an HDF5 dataset.
    fn check_new(&self, name: &str) -> Result<(), Error> {
        if self.arrays.iter().any(|a| a.info.name == name) {
            return Err(Error::DuplicateArray(name.to_string()));
        }
        Ok(())
    }

    /// Writes the resolved configuration as `config.toml`.
    pub fn write_config_echo(&self, toml_text: &str) -> Result<PathBuf, Error> {
        self.write_bytes("config.toml", toml_text.as_bytes())
    }

    /// Writes `results.h5` with every array written so far and
    /// `summary.json` (the summary's keys, then `files`: the manifest of
    /// every other file of the folder), then puts the staged folder in place
    /// of the target (a previous folder of that name is moved aside and
    /// removed); returns the path of `summary.json` in the target.
    pub fn finish<T: Serialize>(mut self, summary: &T) -> Result<PathBuf, Error> {
        if !self.arrays.is_empty() {
            let bytes = hdf5::encode(&self.arrays)?;
            self.write_bytes("results.h5", &bytes)?;
        }
        let files = manifest::list(&self.staging, &self.arrays)?;
        self.write_json("summary.json", &manifest::WithManifest { summary, files })?;
        let (parent, name) = parent_and_name(&self.root)?;
        let io = |path: &Path, source| Error::Io {
            path: path.to_path_buf(),
            source,
        };
        let replaced = parent.join(format!(".{name}.replaced-{}", std::process::id()));
        let had_previous = self.root.exists();
        if had_previous {
            std::fs::rename(&self.root, &replaced).map_err(|e| io(&self.root, e))?;
        }
        if let Err(e) = std::fs::rename(&self.staging, &self.root) {
            if had_previous {
                let _ = std::fs::rename(&replaced, &self.root);
            }
            return Err(io(&self.root, e));
        }
        self.finished = true;
        if had_previous {
            let _ = std::fs::remove_dir_all(&replaced);
        }
        Ok(self.root.join("summary.json"))
    }
}

impl Drop for OutputDir {
    /// A run folder that was not finished (an error on the way) leaves no
    /// staging folder behind.
    fn drop(&mut self) {
        if !self.finished {
            let _ = std::fs::remove_dir_all(&self.staging);
        }
    }
}

fn check_name(name: &str) -> Result<(), Error> {
    let ok = !name.is_empty()
        && !name.starts_with('.')
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.'));
    if ok {
        Ok(())
    } else {
        Err(Error::BadName(name.to_string()))
    }
}

fn check_shape(name: &str, shape: &[usize], actual: usize) -> Result<(), Error> {
    let expected: usize = shape.iter().product();
    if expected == actual {
        Ok(())
    } else {
        Err(Error::Shape {
            name: name.to_string(),
            shape: shape.to_vec(),
            expected,
            actual,
        })
    }
}

#[cfg(test)]
mod tests;
