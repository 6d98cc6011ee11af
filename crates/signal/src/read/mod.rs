//! Readers for measured signals: NumPy `.npy`, CSV and WAV. Each returns the
//! samples as `f64` and the sampling rate when the file carries one (WAV, or
//! a CSV time column). Malformed input of any kind is a
//! [`SignalError::Read`], never a panic.

mod csv_file;
mod npy;
mod wav;

pub use csv_file::read_csv_bytes;
pub use npy::{read_npy_bytes, read_npy_row};
pub use wav::read_wav_bytes;

use crate::error::SignalError;
use std::path::Path;

/// Which column (or WAV channel) of a 2-D source to read.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub enum Column {
    /// The first column (the only one of a 1-D array).
    #[default]
    First,
    /// By 0-based index.
    Index(usize),
    /// By header name (CSV only).
    Name(String),
}

/// A signal read from a file.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadedSignal {
    /// The samples.
    pub samples: Vec<f64>,
    /// Sampling rate from the file, Hz, when it has one.
    pub sampling_rate_hz: Option<f64>,
}

/// File formats understood by [`read_signal`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// NumPy `.npy` (`<f8`, `<f4`, `<i2`, `<i4`, `<i8`, big-endian too; 1-D or 2-D).
    Npy,
    /// Comma-separated values with an optional header row.
    Csv,
    /// RIFF WAV (integer PCM scaled to ±1, or 32-bit float).
    Wav,
}

impl Format {
    /// The format named by a file's extension (`npy`, `csv`/`txt`, `wav`).
    pub fn from_path(path: &Path) -> Result<Self, SignalError> {
        let extension = path
            .extension()
            .and_then(|e| e.to_str())
            .map(|e| e.to_ascii_lowercase());
        match extension.as_deref() {
            Some("npy") => Ok(Self::Npy),
            Some("csv") | Some("txt") => Ok(Self::Csv),
            Some("wav") => Ok(Self::Wav),
            other => Err(SignalError::out_of_range(
                "input extension",
                other.unwrap_or("(none)"),
                ".npy, .csv, .txt or .wav",
            )),
        }
    }
}

/// Parses `bytes` in `format`; `source` names the input in error messages.
pub fn read_bytes(
    bytes: &[u8],
    format: Format,
    column: &Column,
    source: &str,
) -> Result<LoadedSignal, SignalError> {
    match format {
        Format::Npy => read_npy_bytes(bytes, column, source),
        Format::Csv => read_csv_bytes(bytes, column, source),
        Format::Wav => read_wav_bytes(bytes, column, source),
    }
}

/// Reads a signal file, the format chosen by its extension.
pub fn read_signal(path: &Path, column: &Column) -> Result<LoadedSignal, SignalError> {
    let format = Format::from_path(path)?;
    let bytes = std::fs::read(path).map_err(|e| SignalError::Read {
        path: path.display().to_string(),
        message: e.to_string(),
    })?;
    read_bytes(&bytes, format, column, &path.display().to_string())
}

/// The sampling rate of the sample instants `times` (s): one over their
/// spacing, which must be uniform to one part in 10⁶ and positive (a CSV
/// time column, a run folder's `time_s.npy`); `source` names them in the
/// error.
pub fn rate_from_times(times: &[f64], source: &str) -> Result<f64, SignalError> {
    let n = times.len();
    if n < 2 {
        return Err(read_error(
            source,
            format!("{n} sample instants give no sampling rate; at least 2 are needed"),
        ));
    }
    let step = (times[n - 1] - times[0]) / (n - 1) as f64;
    let uniform = step.is_finite()
        && step > 0.0
        && times
            .windows(2)
            .all(|w| ((w[1] - w[0]) - step).abs() <= 1e-6 * step);
    if uniform {
        Ok(1.0 / step)
    } else {
        Err(read_error(
            source,
            "the sample instants are not uniformly increasing; give the sampling rate instead",
        ))
    }
}

fn read_error(source: &str, message: impl Into<String>) -> SignalError {
    SignalError::Read {
        path: source.to_string(),
        message: message.into(),
    }
}
