//! `epicyclic kurtogram`: fast kurtogram of a signal file; also the input
//! options and summary printing shared by the signal commands (`envelope`,
//! `indicators`).

use super::Global;
use super::common::naming_flags;
use anyhow::Context;
use clap::Args as ClapArgs;
use epicyclic::run_folder::{RunGaugeSignal, is_run_folder, read_run_gauge};
use epicyclic::signal_analysis::{
    Column, KurtogramSettings, SignalInput, kurtogram, load_signal, read_samples,
};
use epicyclic_report::signal::write_kurtogram;
use std::path::PathBuf;

/// Options of `epicyclic kurtogram`.
#[derive(Debug, ClapArgs)]
pub struct KurtogramArgs {
    #[command(flatten)]
    input: InputArgs,
    /// Number of decomposition levels (default: min(8, log2(N) − 7)).
    #[arg(long)]
    nlevel: Option<usize>,
    /// Subtract the signal mean first (the 2014 MATLAB behaviour).
    #[arg(long)]
    remove_mean: bool,
    /// Write the matrix, axes, figure and summary into this folder.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Print the summary as JSON on stdout.
    #[arg(long)]
    json: bool,
}

/// Runs the command.
pub fn run(args: KurtogramArgs, global: &Global) -> anyhow::Result<()> {
    if let Some(out) = &args.out {
        global.check_run_folder(out)?;
    }
    let input = args.input.load()?;
    let analysis = kurtogram(
        &input,
        KurtogramSettings {
            nlevel: args.nlevel,
            remove_mean: args.remove_mean,
        },
    )
    .with_context(|| format!("kurtogram of {}", args.input.input.display()))?;
    if let Some(out) = &args.out {
        write_kurtogram(&analysis, out)?;
    }
    let summary = &analysis.summary;
    print_summary(serde_json::to_value(summary)?, args.json, || {
        format!(
            "Kmax = {:.4} at level {:.3} (row {}, column {}): fc = {} Hz, bandwidth = {} Hz",
            summary.kmax,
            summary.level,
            summary.row,
            summary.column,
            summary.center_frequency_hz,
            summary.bandwidth_hz
        )
    })
}

/// Where the signal comes from.
#[derive(Debug, ClapArgs)]
pub struct InputArgs {
    /// Signal file: .npy (float64/32, int16/32; 1-D or 2-D), .csv or .wav;
    /// or a run folder of `epicyclic run` (one gauge's strain at the run's
    /// rate).
    #[arg(long)]
    pub input: PathBuf,
    /// Sampling rate, Hz (required unless the file or a STEM.json sidecar has one).
    #[arg(long, allow_negative_numbers = true)]
    pub fs: Option<f64>,
    /// Column of a 2-D .npy / CSV (index or header name) or WAV channel.
    #[arg(long)]
    pub column: Option<String>,
    /// 1-based ring tooth whose root space carries the gauge: for a run
    /// folder, which of its gauges to read (default: its first); for
    /// `diagnose` of a signal file, where the gauge sits (default 1).
    #[arg(long)]
    pub gauge_tooth: Option<usize>,
}

impl InputArgs {
    fn column(&self) -> Column {
        match &self.column {
            None => Column::First,
            Some(text) => text
                .parse::<usize>()
                .map(Column::Index)
                .unwrap_or_else(|_| Column::Name(text.clone())),
        }
    }

    /// The gauge of a run folder given as `--input`, with the run's
    /// configuration; `None` for a signal file.
    pub fn run_gauge(&self) -> anyhow::Result<Option<RunGaugeSignal>> {
        if !is_run_folder(&self.input) {
            return Ok(None);
        }
        if self.fs.is_some() || self.column.is_some() {
            return Err(anyhow::anyhow!(
                "--input {} is a run folder: its sampling rate comes from its time_s.npy and \
                 the gauge is chosen with --gauge-tooth; leave --fs and --column out",
                self.input.display()
            ));
        }
        read_run_gauge(&self.input, self.gauge_tooth)
            .map(Some)
            .map_err(|e| naming_flags(e, &vec![("--gauge-tooth", "gauge_tooth")]))
            .with_context(|| format!("reading the run folder {}", self.input.display()))
    }

    /// Loads the signal with its sampling rate (required): a signal file,
    /// or one gauge of a run folder.
    pub fn load(&self) -> anyhow::Result<SignalInput> {
        if let Some(run) = self.run_gauge()? {
            return Ok(run.input);
        }
        load_signal(&self.input, &self.column(), self.fs)
            .map_err(|e| naming_flags(e, &vec![("--fs", "sampling_rate_hz")]))
            .with_context(|| format!("reading {}", self.input.display()))
    }

    /// Loads the samples; the sampling rate only if known.
    pub fn load_samples(&self) -> anyhow::Result<(Vec<f64>, Option<f64>)> {
        if let Some(run) = self.run_gauge()? {
            return Ok((run.input.samples, Some(run.input.sampling_rate_hz)));
        }
        match load_signal(&self.input, &self.column(), self.fs) {
            Ok(input) => Ok((input.samples, Some(input.sampling_rate_hz))),
            Err(epicyclic::Error::Invalid { field, .. }) if field == "sampling_rate_hz" => {
                let loaded = read_samples(&self.input, &self.column())
                    .with_context(|| format!("reading {}", self.input.display()))?;
                Ok((loaded, None))
            }
            Err(error) => Err(error).with_context(|| format!("reading {}", self.input.display())),
        }
    }
}

/// Prints the results on stdout: `summary` as JSON (`json`), else the text
/// `describe` returns.
pub fn print_summary(
    summary: serde_json::Value,
    json: bool,
    describe: impl FnOnce() -> String,
) -> anyhow::Result<()> {
    if json {
        println!("{}", serde_json::to_string_pretty(&summary)?);
    } else {
        println!("{}", describe());
    }
    Ok(())
}
