//! On-disk cache of the expensive stage results of a run, so that a second
//! `epicyclic run` that changes only what a stage does not read skips it:
//! the lumped dynamics (the ring–planet mesh forces; reused when only the
//! gauges, ring model, transient method or noise change) and the ring's
//! lowest modes (reused when only the gauges, speed, torque, duration,
//! method or a sun or planet crack change).
//!
//! One file per stage and key, `<stage>-<version>-<key>.bin`, in the cache
//! folder: the key is the hash of the configuration sections the stage
//! reads ([`super::cache::key_of`]); the version of this crate is part of
//! the name, so a release never reads a file of another release (every
//! change of the numerics comes with a new version). A file holds its
//! numbers as exact little-endian IEEE-754 bits (a hit gives the same bits
//! as a fresh computation) after an 8-byte tag of its kind, and is written
//! to a temporary name and renamed, so an interrupted write never leaves a
//! readable partial file; a file that does not decode exactly is a miss.

use super::forces::RingMeshForces;
use crate::atomic_file::write_atomic;
use crate::error::Error;
use epicyclic_ring::eigen::EigenPairs;
use std::path::{Path, PathBuf};

/// A stage result the disk cache can hold.
pub trait CacheRecord: Sized {
    /// File-name prefix of the stage.
    const STAGE: &'static str;
    /// First bytes of a file of this kind.
    const MAGIC: &'static [u8; 8];
    /// The numbers after the tag, as little-endian 8-byte words.
    fn words(&self) -> Vec<[u8; 8]>;
    /// The record from the words after the tag, `None` unless they are
    /// exactly one record.
    fn from_words(words: &[[u8; 8]]) -> Option<Self>;
}

fn count_word(n: usize) -> [u8; 8] {
    (n as u64).to_le_bytes()
}

fn count_of(word: &[u8; 8]) -> Option<usize> {
    usize::try_from(u64::from_le_bytes(*word)).ok()
}

/// Rows of `columns` f64 each, read from `words` (their count must match).
fn rows_of(words: &[[u8; 8]], rows: usize, columns: usize) -> Option<Vec<Vec<f64>>> {
    if words.len() != rows.checked_mul(columns)? {
        return None;
    }
    Some(
        words
            .chunks(columns.max(1))
            .take(rows)
            .map(|row| row.iter().map(|w| f64::from_le_bytes(*w)).collect())
            .collect(),
    )
}

impl CacheRecord for RingMeshForces {
    const STAGE: &'static str = "dynamics";
    const MAGIC: &'static [u8; 8] = b"EPCFRC01";

    fn words(&self) -> Vec<[u8; 8]> {
        let samples = self.force_n.first().map_or(0, Vec::len);
        let mut words = vec![
            self.start_time_s.to_le_bytes(),
            self.time_step_s.to_le_bytes(),
            count_word(self.force_n.len()),
            count_word(samples),
        ];
        words.extend(self.force_n.iter().flatten().map(|v| v.to_le_bytes()));
        words
    }

    fn from_words(words: &[[u8; 8]]) -> Option<Self> {
        let [start, step, planets, samples, data @ ..] = words else {
            return None;
        };
        Some(RingMeshForces {
            start_time_s: f64::from_le_bytes(*start),
            time_step_s: f64::from_le_bytes(*step),
            force_n: rows_of(data, count_of(planets)?, count_of(samples)?)?,
        })
    }
}

impl CacheRecord for EigenPairs {
    const STAGE: &'static str = "modes";
    const MAGIC: &'static [u8; 8] = b"EPCMOD01";

    fn words(&self) -> Vec<[u8; 8]> {
        let length = self.vectors.first().map_or(0, Vec::len);
        let mut words = vec![
            count_word(self.eigenvalues.len()),
            count_word(length),
            count_word(self.steps),
        ];
        words.extend(self.eigenvalues.iter().map(|v| v.to_le_bytes()));
        words.extend(self.vectors.iter().flatten().map(|v| v.to_le_bytes()));
        words
    }

    fn from_words(words: &[[u8; 8]]) -> Option<Self> {
        let [modes, length, steps, data @ ..] = words else {
            return None;
        };
        let modes = count_of(modes)?;
        let eigenvalues = data.get(..modes)?;
        Some(EigenPairs {
            eigenvalues: eigenvalues.iter().map(|w| f64::from_le_bytes(*w)).collect(),
            vectors: rows_of(&data[modes..], modes, count_of(length)?)?,
            steps: count_of(steps)?,
        })
    }
}

/// A folder of cached stage results.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DiskCache {
    folder: PathBuf,
}

impl DiskCache {
    /// A cache in `folder` (created on the first store).
    pub fn new(folder: impl Into<PathBuf>) -> Self {
        DiskCache {
            folder: folder.into(),
        }
    }

    /// The default cache folder of a run folder `out`: `.epicyclic-cache`
    /// beside it (in its parent folder).
    pub fn beside(out: &Path) -> Self {
        let parent = out
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or_else(|| Path::new("."));
        DiskCache::new(parent.join(".epicyclic-cache"))
    }

    /// The cache folder.
    pub fn folder(&self) -> &Path {
        &self.folder
    }

    fn file<T: CacheRecord>(&self, key: u64) -> PathBuf {
        self.folder.join(format!(
            "{}-{}-{key:016x}.bin",
            T::STAGE,
            env!("CARGO_PKG_VERSION")
        ))
    }

    /// The record stored under `key`, or `None` when there is none (or the
    /// file is not one complete record of its kind).
    pub fn load<T: CacheRecord>(&self, key: u64) -> Option<T> {
        let bytes = std::fs::read(self.file::<T>(key)).ok()?;
        let body = bytes.strip_prefix(T::MAGIC.as_slice())?;
        if body.len() % 8 != 0 {
            return None;
        }
        let words: Vec<[u8; 8]> = body
            .chunks_exact(8)
            .map(|c| c.try_into().unwrap_or([0; 8]))
            .collect();
        T::from_words(&words)
    }

    /// Stores `record` under `key`.
    pub fn store<T: CacheRecord>(&self, key: u64, record: &T) -> Result<(), Error> {
        std::fs::create_dir_all(&self.folder).map_err(|source| Error::Write {
            path: self.folder.clone(),
            source,
        })?;
        let words = record.words();
        let mut bytes = Vec::with_capacity(8 + 8 * words.len());
        bytes.extend_from_slice(T::MAGIC);
        bytes.extend(words.iter().flatten());
        write_atomic(&self.file::<T>(key), &bytes)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Stores `record` under key 7 and checks that it comes back equal,
    /// that another key misses and that a truncated or retagged file is no
    /// hit.
    fn round_trip<T: CacheRecord + PartialEq + std::fmt::Debug + Clone>(record: T) {
        let dir = tempfile::tempdir().unwrap();
        let cache = DiskCache::new(dir.path().join("cache"));
        assert_eq!(cache.load::<T>(7), None);
        cache.store(7, &record).unwrap();
        assert_eq!(cache.load::<T>(7), Some(record.clone()));
        assert_eq!(cache.load::<T>(8), None);
        let full = std::fs::read(cache.file::<T>(7)).unwrap();
        std::fs::write(cache.file::<T>(9), &full[..full.len() - 8]).unwrap();
        assert_eq!(cache.load::<T>(9), None, "a truncated file is not a hit");
        let mut retagged = full.clone();
        retagged[7] ^= 1;
        std::fs::write(cache.file::<T>(10), &retagged).unwrap();
        assert_eq!(
            cache.load::<T>(10),
            None,
            "a file of another kind is not a hit"
        );
    }

    #[test]
    fn stored_forces_come_back_bit_for_bit_and_partial_files_are_ignored() {
        round_trip(RingMeshForces {
            start_time_s: 0.05,
            time_step_s: 1.0 / 3.0,
            force_n: vec![
                vec![1.0e3 / 7.0, -0.0, 2.5],
                vec![f64::MIN_POSITIVE, 3.0, 1e-300],
            ],
        });
    }

    #[test]
    fn stored_modes_come_back_bit_for_bit_and_partial_files_are_ignored() {
        round_trip(EigenPairs {
            eigenvalues: vec![-1e-9, 4.0e6 / 3.0],
            vectors: vec![vec![0.1, -0.2, 1.0 / 7.0], vec![5e-324, 0.0, -3.5]],
            steps: 27,
        });
    }
}
