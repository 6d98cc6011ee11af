//! Reading a run folder of `epicyclic run` back as the input of an
//! analysis: the strain of one gauge (a row of `strain.npy`, gauges ×
//! samples), its sampling rate (from `time_s.npy`) and the configuration it
//! was simulated with (`config.toml`), so that a simulation goes straight
//! into `diagnose` without reshaping or resampling by hand.

use crate::config::{Config, ConfigSource, load};
use crate::error::Error;
use crate::signal_analysis::SignalInput;
use epicyclic_signal::read::{Column, rate_from_times, read_npy_bytes, read_npy_row};
use std::path::{Path, PathBuf};

/// One gauge's strain from a run folder, with the run's configuration.
#[derive(Debug, Clone)]
pub struct RunGaugeSignal {
    /// The strain (a ratio) and its sampling rate.
    pub input: SignalInput,
    /// The configuration the run was simulated with.
    pub config: Config,
    /// The ring tooth (1 to Z_r) of the gauge.
    pub gauge_tooth: usize,
}

/// Whether `path` is a run folder (a folder holding a `summary.json`, which
/// a run writes last).
pub fn is_run_folder(path: &Path) -> bool {
    path.is_dir() && path.join("summary.json").is_file()
}

fn read_file(folder: &Path, name: &str) -> Result<(PathBuf, Vec<u8>), Error> {
    let path = folder.join(name);
    let bytes = std::fs::read(&path).map_err(|source| Error::Io {
        path: path.clone(),
        source,
    })?;
    Ok((path, bytes))
}

/// The strain of the gauge at ring tooth `gauge_tooth` (the run's first
/// gauge when `None`) in the run folder `folder`, sampled at the rate its
/// `time_s.npy` gives, with the run's configuration. A folder that is not a
/// complete run, or a tooth the run did not gauge, is an error naming what
/// is there.
pub fn read_run_gauge(folder: &Path, gauge_tooth: Option<usize>) -> Result<RunGaugeSignal, Error> {
    if !is_run_folder(folder) {
        return Err(Error::invalid(
            "input",
            folder.display(),
            "a complete run folder of `epicyclic run` (one with a summary.json) or a signal file",
        ));
    }
    let config = load(&ConfigSource::File(folder.join("config.toml")))?;
    let (teeth_path, teeth_bytes) = read_file(folder, "gauge_teeth.npy")?;
    let teeth: Vec<usize> = read_npy_bytes(
        &teeth_bytes,
        &Column::First,
        &teeth_path.display().to_string(),
    )?
    .samples
    .iter()
    .map(|&t| t as usize)
    .collect();
    let gauge_tooth = gauge_tooth.or(teeth.first().copied()).unwrap_or(0);
    let row = teeth
        .iter()
        .position(|&t| t == gauge_tooth)
        .ok_or_else(|| {
            Error::invalid(
                "gauge_tooth",
                gauge_tooth,
                format!(
                    "a ring tooth the run in {} gauged: {}",
                    folder.display(),
                    teeth
                        .iter()
                        .map(|t| t.to_string())
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            )
        })?;
    let (time_path, time_bytes) = read_file(folder, "time_s.npy")?;
    let time = read_npy_bytes(
        &time_bytes,
        &Column::First,
        &time_path.display().to_string(),
    )?
    .samples;
    let sampling_rate_hz = rate_from_times(&time, &time_path.display().to_string())?;
    let (strain_path, strain_bytes) = read_file(folder, "strain.npy")?;
    let samples = read_npy_row(&strain_bytes, row, &strain_path.display().to_string())?;
    if samples.len() != time.len() {
        return Err(Error::invalid(
            "strain",
            format!("{} samples", samples.len()),
            format!(
                "as many samples as time_s.npy ({}) in {}",
                time.len(),
                folder.display()
            ),
        ));
    }
    Ok(RunGaugeSignal {
        input: SignalInput {
            samples,
            sampling_rate_hz,
        },
        config,
        gauge_tooth,
    })
}
