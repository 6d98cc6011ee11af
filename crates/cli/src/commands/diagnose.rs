//! `epicyclic diagnose`: verdict (healthy, sun crack, ring crack), crack
//! depth with an interval and the evidence for a measured or simulated
//! signal file, or for one gauge of a run folder of `epicyclic run`
//! (`--input runs/X --gauge-tooth K`: the run's gearbox and speed are used
//! unless given), with a calibration made for the gearbox (the embedded one
//! of the preset when none is given). A signal at another rate than the
//! calibration's is resampled to it, band-limited, and the summary says so.

use super::Global;
use super::common::{GearboxSource, JsonOutput, OutDir, naming_flags};
use super::kurtogram::{InputArgs, print_summary};
use anyhow::{Context, anyhow};
use clap::Args as ClapArgs;
use epicyclic::diagnosis::{diagnose_signal, embedded_calibration, read_calibration};
use epicyclic_report::diagnosis::write_diagnosis;

/// Options of `epicyclic diagnose`.
#[derive(Debug, ClapArgs)]
pub struct DiagnoseArgs {
    #[command(flatten)]
    input: InputArgs,
    #[command(flatten)]
    source: GearboxSource,
    /// Sun input speed during the recording, r/min (required for a signal
    /// file; a run folder's own speed by default).
    #[arg(long, allow_negative_numbers = true)]
    speed_rpm: Option<f64>,
    /// Calibration file (`epicyclic calibrate`); default: the preset's embedded one.
    #[arg(long)]
    calibration: Option<std::path::PathBuf>,
    #[command(flatten)]
    out: OutDir,
    #[command(flatten)]
    output: JsonOutput,
}

/// Runs the command.
pub fn run(args: DiagnoseArgs, global: &Global) -> anyhow::Result<()> {
    if let Some(out) = &args.out.out {
        global.check_run_folder(out)?;
    }
    let run = args.input.run_gauge()?;
    let gauge_tooth = run
        .as_ref()
        .map_or(args.input.gauge_tooth.unwrap_or(1), |r| r.gauge_tooth);
    let explicit_gearbox = args.source.preset.is_some() || args.source.config.is_some();
    let config = match &run {
        Some(run) if !explicit_gearbox => run.config.healthy(),
        _ => args.source.load()?,
    };
    let speed_rpm = args.speed_rpm.or_else(|| {
        run.as_ref()
            .and_then(|r| r.config.operating.as_ref())
            .map(|o| o.input_speed_rpm)
    });
    let calibration = match (&args.calibration, &args.source.preset, &args.source.config) {
        (Some(path), _, _) => read_calibration(path)?,
        (None, _, Some(path)) => {
            return Err(anyhow!(
                "no calibration for the gearbox of {}: run `epicyclic calibrate --config {}` and pass the file with --calibration",
                path.display(),
                path.display()
            ));
        }
        (None, preset, None) => {
            let name = preset.as_deref().unwrap_or("wind-testbench");
            embedded_calibration(name).ok_or_else(|| {
                anyhow!(
                    "preset '{name}' has no embedded calibration: run `epicyclic calibrate --preset {name}` and pass the file with --calibration"
                )
            })??
        }
    };
    let input = match run {
        Some(run) => run.input,
        None => args.input.load()?,
    };
    let announce = || {
        if !global.quiet {
            eprintln!(
                "simulating the model-based sun-crack test's templates for this gearbox and \
                 speed (one healthy run, one per crack class and calibrated depth)…"
            );
        }
    };
    let (result, summary) = diagnose_signal(
        &config,
        &calibration,
        &input.samples,
        input.sampling_rate_hz,
        speed_rpm,
        gauge_tooth,
        &announce,
    )
    .map_err(|e| {
        naming_flags(
            e,
            &vec![
                ("--speed-rpm", "speed_rpm"),
                ("--gauge-tooth", "gauge_tooth"),
            ],
        )
    })
    .with_context(|| format!("diagnosis of {}", args.input.input.display()))?;
    if !global.quiet {
        if let Some(from_hz) = summary.resampled_from_hz {
            eprintln!(
                "resampled the signal from {from_hz} Hz to the calibration's {} Hz (band-limited)",
                summary.sampling_rate_hz
            );
        }
        for warning in &summary.warnings {
            eprintln!("warning: {warning}");
        }
    }
    if let Some(out) = &args.out.out {
        write_diagnosis(out, &result, &summary, &calibration)?;
    }
    print_summary(serde_json::to_value(&summary)?, args.output.json, || {
        format!(
            "verdict: {} (depth {:.2} mm, interval {:.2}–{:.2} mm); {}",
            summary.verdict,
            summary.depth_mm,
            summary.depth_interval_mm[0],
            summary.depth_interval_mm[1],
            summary.evidence.reason
        )
    })
}
