//! `epicyclic diagnose`: the detection flow of the seed paper's Fig. 23 on a
//! user's signal with a calibration made for the gearbox — verdict, depth
//! with an interval, the evidence, and the figures (kurtogram, envelope
//! spectrum with the fault lines marked, index-versus-depth curve with the
//! signal placed on it).

use super::calibrate::sun_templates::model_sun_test;
use super::calibrate::{CalibrateError, sensor_fingerprint};
use crate::config::Config;
use crate::output::OutputDir;
use crate::pipeline::Pipeline;
use crate::plot::{Heatmap, HighlightedCells, LineChart, Series, VerticalMarker, save_figure};
use crate::sensor_signal::SensorSettings;
use epicyclic_diagnosis::calibration::{CalibratedDiagnosis, Calibration, IndexCurve};
use epicyclic_diagnosis::sun_template::SunTemplateEvidence;
use epicyclic_diagnosis::{Condition, LineKind, require_speed_rpm};
use serde::Serialize;
use std::path::{Path, PathBuf};

/// Embedded calibration files, by preset name (each produced by the
/// command in the README's diagnosis section).
const EMBEDDED: &[(&str, &str)] = &[(
    "wind-testbench",
    include_str!("../../assets/calibration/wind-testbench.json"),
)];

/// The embedded calibration of preset `name`, if there is one.
pub fn embedded_calibration(name: &str) -> Option<Result<Calibration, CalibrateError>> {
    EMBEDDED
        .iter()
        .find(|(preset, _)| *preset == name)
        .map(|(_, text)| Calibration::from_json(text).map_err(CalibrateError::from))
}

/// One sun-fault line of the evidence.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LineEvidence {
    /// Label of the line.
    pub label: String,
    /// Nominal frequency, Hz.
    pub frequency_hz: f64,
    /// Line over local noise floor, dB.
    pub snr_db: f64,
    /// Whether it counts in the statistic.
    pub usable: bool,
}

/// The numbers a verdict was decided on, with units in the key names.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EvidenceSummary {
    /// The decision in words.
    pub reason: String,
    /// The model-based sun-crack test (templates simulated for the gearbox
    /// at this speed): its statistic, threshold, best crack class and
    /// amplitude.
    pub sun_template: Option<SunTemplateEvidence>,
    /// Sun-fault line statistic, dB.
    pub sun_line_snr_db: f64,
    /// Its threshold, dB.
    pub sun_line_threshold_db: f64,
    /// Normalised Lempel–Ziv complexity.
    pub lempel_ziv_normalised: f64,
    /// Over the healthy baseline.
    pub lempel_ziv_ratio: f64,
    /// RMS of the signal, in the signal's units.
    pub rms_signal_units: f64,
    /// RMS over the healthy baseline.
    pub rms_ratio: f64,
    /// Mean over the healthy baseline.
    pub mean_ratio: f64,
    /// Ring-crack index (`rms` or `mean`).
    pub ring_index: String,
    /// Its ratio to the healthy baseline.
    pub ring_ratio: f64,
    /// Ring-crack threshold of that ratio.
    pub ring_threshold_ratio: f64,
    /// Peak-to-peak over the healthy baseline.
    pub peak_to_peak_ratio: f64,
    /// Centre of the kurtogram's optimal band, Hz.
    pub kurtogram_center_frequency_hz: f64,
    /// Its bandwidth, Hz.
    pub kurtogram_bandwidth_hz: f64,
    /// Its spectral kurtosis.
    pub kurtogram_kmax: f64,
    /// Sun-fault frequency f_gs, Hz.
    pub sun_fault_hz: f64,
    /// Planet-pass frequency, Hz.
    pub planet_pass_hz: f64,
    /// Mesh frequency, Hz.
    pub mesh_hz: f64,
    /// Every sun-fault line examined.
    pub sun_lines: Vec<LineEvidence>,
}

/// `summary.json` and `--json` of a diagnosis.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DiagnoseSummary {
    /// `healthy`, `sun_crack` or `ring_crack`.
    pub verdict: Condition,
    /// Estimated crack depth, mm (0 for healthy).
    pub depth_mm: f64,
    /// Interval of the depth, mm.
    pub depth_interval_mm: [f64; 2],
    /// False when the index is beyond the calibrated curve.
    pub depth_within_calibrated_range: bool,
    /// Sun input speed, r/min.
    pub speed_rpm: f64,
    /// Sampling rate, Hz.
    pub sampling_rate_hz: f64,
    /// Length of the signal, s.
    pub duration_s: f64,
    /// The evidence.
    pub evidence: EvidenceSummary,
}

/// Diagnoses `signal` (sampled at `sampling_rate_hz`, sun at `speed_rpm`,
/// gauge at the root of ring tooth `gauge_tooth`) on `config`'s gearbox
/// with `calibration`, including the model-based sun-crack test, whose
/// templates are simulated here for the gearbox at this speed
/// ([`super::calibrate::sun_templates::model_sun_test`]). A missing speed, a
/// calibration for another gearbox or sensor, or too short a signal is an
/// error saying what to do.
pub fn diagnose_signal(
    config: &Config,
    calibration: &Calibration,
    signal: &[f64],
    sampling_rate_hz: f64,
    speed_rpm: Option<f64>,
    gauge_tooth: usize,
) -> Result<(CalibratedDiagnosis, DiagnoseSummary), CalibrateError> {
    let speed_rpm = require_speed_rpm("speed_rpm", speed_rpm)?;
    let fingerprint = sensor_fingerprint(config, gauge_tooth, sampling_rate_hz)?;
    // the flow without the model-based test first: a signal it refuses
    // (too short, another gearbox or rate) is refused before anything is
    // simulated
    let plain = calibration.diagnose(signal, &fingerprint, speed_rpm)?;
    let sensor = SensorSettings {
        sampling_rate_hz,
        gauge_tooth,
        ..SensorSettings::default()
    };
    let sun_test = model_sun_test(
        &mut Pipeline::default(),
        config,
        calibration,
        speed_rpm,
        &sensor,
        signal,
    )?;
    let result = calibration.with_sun_test(plain, &sun_test)?;
    let e = &result.diagnosis.evidence;
    let a = &e.analysis;
    let summary = DiagnoseSummary {
        verdict: result.verdict,
        depth_mm: result.depth_m * 1e3,
        depth_interval_mm: result.depth_interval_m.map(|d| d * 1e3),
        depth_within_calibrated_range: result.depth_within_calibrated_range,
        speed_rpm,
        sampling_rate_hz,
        duration_s: a.duration_s,
        evidence: EvidenceSummary {
            reason: e.reason.clone(),
            sun_template: e.sun_template.clone(),
            sun_line_snr_db: e.sun_line_snr_db,
            sun_line_threshold_db: e.thresholds.sun_line_snr_db,
            lempel_ziv_normalised: a.lempel_ziv,
            lempel_ziv_ratio: e.lempel_ziv_ratio,
            rms_signal_units: a.rms,
            rms_ratio: e.rms_ratio,
            mean_ratio: e.mean_ratio,
            ring_index: e.thresholds.ring_index.ratio_name().to_string(),
            ring_ratio: e.ring_ratio,
            ring_threshold_ratio: e.thresholds.ring_ratio,
            peak_to_peak_ratio: e.peak_to_peak_ratio,
            kurtogram_center_frequency_hz: a.kurtogram.center_frequency_hz,
            kurtogram_bandwidth_hz: a.kurtogram.bandwidth_hz,
            kurtogram_kmax: a.kurtogram.kmax,
            sun_fault_hz: a.sun_fault_hz,
            planet_pass_hz: a.planet_pass_hz,
            mesh_hz: a.mesh_hz,
            sun_lines: a
                .sun_lines
                .lines
                .iter()
                .map(|l| LineEvidence {
                    label: l.label.clone(),
                    frequency_hz: l.frequency_hz,
                    snr_db: l.snr_db,
                    usable: l.usable,
                })
                .collect(),
        },
    };
    Ok((result, summary))
}

fn kurtogram_figure(result: &CalibratedDiagnosis) -> Heatmap {
    let f = &result.diagnosis.figures;
    let k = &result.diagnosis.evidence.analysis.kurtogram;
    let fs = result.diagnosis.evidence.analysis.sampling_rate_hz;
    let band_columns =
        ((k.bandwidth_hz / (0.5 * fs)) * f.kurtogram_columns as f64).round() as usize;
    Heatmap {
        title: format!(
            "Fast kurtogram: Kmax = {:.2} at fc = {:.1} Hz, bw = {:.1} Hz (bands >= {:.1} Hz)",
            k.kmax, k.center_frequency_hz, k.bandwidth_hz, k.min_bandwidth_hz
        ),
        x_label: "frequency (Hz)".into(),
        y_label: "level k".into(),
        value_label: "spectral kurtosis".into(),
        x_range: (0.0, 0.5 * fs),
        row_labels: f
            .kurtogram_levels
            .iter()
            .map(|l| format!("{l:.1}"))
            .collect(),
        columns: f.kurtogram_columns,
        values: f.kurtogram_matrix.clone(),
        highlight: Some(HighlightedCells {
            row: k.row,
            first_column: k.column,
            end_column: (k.column + band_columns.max(1)).min(f.kurtogram_columns),
            label: "chosen band".into(),
        }),
    }
}

fn envelope_figure(result: &CalibratedDiagnosis) -> LineChart {
    let f = &result.diagnosis.figures;
    let a = &result.diagnosis.evidence.analysis;
    let top_hz = (a.sun_fault_hz * 5.0).max(2.5 * a.planet_pass_hz);
    let keep: Vec<usize> = (0..f.envelope_frequencies_hz.len())
        .filter(|&i| f.envelope_frequencies_hz[i] <= top_hz)
        .collect();
    let markers = f
        .marked_lines
        .iter()
        .filter(|l| {
            l.frequency_hz <= top_hz && matches!(l.kind, LineKind::SunFault | LineKind::PlanetPass)
        })
        .map(|l| VerticalMarker {
            x: l.frequency_hz,
            label: l.label.clone(),
        })
        .collect();
    LineChart {
        title: format!(
            "Squared-envelope spectrum of the {:.0} Hz band at {:.0} Hz (sun-fault lines {:.1} dB)",
            a.kurtogram.bandwidth_hz, a.kurtogram.center_frequency_hz, a.sun_lines.statistic_db
        ),
        x_label: "frequency (Hz)".into(),
        y_label: "magnitude (unit-variance signal)".into(),
        series: vec![Series {
            label: "envelope spectrum".into(),
            x: keep.iter().map(|&i| f.envelope_frequencies_hz[i]).collect(),
            y: keep.iter().map(|&i| f.envelope_spectrum[i]).collect(),
        }],
        markers,
        x_range: Some((0.0, top_hz)),
        ..LineChart::default()
    }
}

fn curve_series(curve: &IndexCurve) -> Vec<Series> {
    let depths: Vec<f64> = curve.points.iter().map(|p| p.depth_m * 1e3).collect();
    vec![
        Series {
            label: "calibration mean".into(),
            x: depths.clone(),
            y: curve.points.iter().map(|p| p.mean).collect(),
        },
        Series {
            label: "5th percentile".into(),
            x: depths.clone(),
            y: curve.points.iter().map(|p| p.low).collect(),
        },
        Series {
            label: "95th percentile".into(),
            x: depths,
            y: curve.points.iter().map(|p| p.high).collect(),
        },
    ]
}

fn curve_figure(result: &CalibratedDiagnosis, calibration: &Calibration) -> LineChart {
    let e = &result.diagnosis.evidence;
    let (curve, value, name) = match (&calibration.sun_lempel_ziv, result.verdict) {
        (Some(curve), Condition::SunCrack | Condition::Healthy) => {
            (curve, e.analysis.lempel_ziv, "lempel_ziv")
        }
        _ => (
            &calibration.ring_curve,
            e.ring_ratio,
            e.thresholds.ring_index.ratio_name(),
        ),
    };
    let mut series = curve_series(curve);
    let depth_mm = result.depth_m * 1e3;
    series.push(Series {
        label: format!("this signal ({value:.4})"),
        x: vec![depth_mm, depth_mm],
        y: vec![value, value],
    });
    LineChart {
        title: format!(
            "{name} vs crack depth: this signal at {depth_mm:.2} mm ({:.2}–{:.2} mm)",
            result.depth_interval_m[0] * 1e3,
            result.depth_interval_m[1] * 1e3
        ),
        x_label: "crack depth (mm)".into(),
        y_label: name.into(),
        series,
        markers: vec![VerticalMarker {
            x: depth_mm,
            label: "estimate".into(),
        }],
        ..LineChart::default()
    }
}

/// Writes the run folder of a diagnosis into `out`: `envelope_spectrum.npy`,
/// `envelope_frequencies_hz.npy`, `kurtogram.npy`, the figures
/// `kurtogram`, `envelope_spectrum`, `index_vs_depth` and `summary.json`.
pub fn write_diagnosis(
    out: &Path,
    result: &CalibratedDiagnosis,
    summary: &DiagnoseSummary,
    calibration: &Calibration,
) -> Result<PathBuf, CalibrateError> {
    let mut dir = OutputDir::create(out)?;
    let f = &result.diagnosis.figures;
    dir.write_array(
        "envelope_frequencies_hz",
        &[f.envelope_frequencies_hz.len()],
        &f.envelope_frequencies_hz,
    )?;
    dir.write_array(
        "envelope_spectrum",
        &[f.envelope_spectrum.len()],
        &f.envelope_spectrum,
    )?;
    dir.write_array(
        "kurtogram",
        &[f.kurtogram_rows, f.kurtogram_columns],
        &f.kurtogram_matrix,
    )?;
    dir.write_json("evidence.json", &result.diagnosis.evidence)?;
    save_figure(&dir, "kurtogram", &kurtogram_figure(result))?;
    save_figure(&dir, "envelope_spectrum", &envelope_figure(result))?;
    save_figure(&dir, "index_vs_depth", &curve_figure(result, calibration))?;
    Ok(dir.finish(summary)?)
}
