//! The run folder of a diagnosis (`epicyclic diagnose`): the envelope
//! spectrum and kurtogram it was decided on, the evidence, and the figures
//! (kurtogram, envelope spectrum with the fault lines marked,
//! index-versus-depth curve with the signal placed on it).

use crate::error::Error;
use crate::output::{ArrayInfo, OutputDir};
use crate::plot::{
    Heatmap, HighlightedCells, LineChart, PointMarker, Series, VerticalMarker, number_label,
    save_figure, with_operating_point,
};
use crate::signal::write_kurtogram_arrays;
use epicyclic::diagnosis::DiagnoseSummary;
use epicyclic_diagnosis::calibration::{CalibratedDiagnosis, Calibration, IndexCurve};
use epicyclic_diagnosis::{Condition, LineKind};
use std::path::{Path, PathBuf};

fn kurtogram_figure(result: &CalibratedDiagnosis, speed_rpm: Option<f64>) -> Heatmap {
    let f = &result.diagnosis.figures;
    let k = &result.diagnosis.evidence.analysis.kurtogram;
    let fs = result.diagnosis.evidence.analysis.sampling_rate_hz;
    let band_columns =
        ((k.bandwidth_hz / (0.5 * fs)) * f.kurtogram_columns as f64).round() as usize;
    Heatmap {
        title: with_operating_point(
            &format!(
                "Fast kurtogram: Kmax = {:.2} at fc = {:.1} Hz, bw = {:.1} Hz (bands >= {:.1} Hz)",
                k.kmax, k.center_frequency_hz, k.bandwidth_hz, k.min_bandwidth_hz
            ),
            speed_rpm,
            None,
        ),
        x_label: "frequency (Hz)".into(),
        y_label: "level k".into(),
        value_label: "spectral kurtosis".into(),
        x_range: (0.0, 0.5 * fs),
        row_labels: f
            .kurtogram_levels
            .iter()
            .map(|&l| number_label(l, 1))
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

fn envelope_figure(result: &CalibratedDiagnosis, speed_rpm: Option<f64>) -> LineChart {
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
        title: with_operating_point(
            &format!(
                "Squared-envelope spectrum of the {:.0} Hz band at {:.0} Hz (sun-fault lines {:.1} dB)",
                a.kurtogram.bandwidth_hz, a.kurtogram.center_frequency_hz, a.sun_lines.statistic_db
            ),
            speed_rpm,
            None,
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

fn curve_figure(
    result: &CalibratedDiagnosis,
    calibration: &Calibration,
    speed_rpm: Option<f64>,
) -> LineChart {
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
    curve_chart(
        curve,
        name,
        value,
        result.depth_m * 1e3,
        result.depth_interval_m.map(|d| d * 1e3),
        speed_rpm,
    )
}

/// The index-versus-depth figure of the index `name`: the calibration
/// `curve` with the signal's `value` marked at its estimated depth
/// `depth_mm` (interval `interval_mm`).
fn curve_chart(
    curve: &IndexCurve,
    name: &str,
    value: f64,
    depth_mm: f64,
    interval_mm: [f64; 2],
    speed_rpm: Option<f64>,
) -> LineChart {
    LineChart {
        title: with_operating_point(
            &format!(
                "{name} vs crack depth: this signal at {depth_mm:.2} mm ({:.2}–{:.2} mm)",
                interval_mm[0], interval_mm[1]
            ),
            speed_rpm,
            None,
        ),
        x_label: "crack depth (mm)".into(),
        y_label: name.into(),
        series: curve_series(curve),
        points: vec![PointMarker {
            x: depth_mm,
            y: value,
            label: format!("this signal ({value:.4})"),
        }],
        markers: vec![VerticalMarker {
            x: depth_mm,
            label: "estimate".into(),
        }],
        ..LineChart::default()
    }
}

/// Writes the run folder of a diagnosis into `out`: `envelope_spectrum.npy`,
/// `envelope_frequencies_hz.npy`, `kurtogram.npy` with its axes
/// `kurtogram_levels.npy` and `kurtogram_frequencies_hz.npy`, the figures
/// `kurtogram`, `envelope_spectrum`, `index_vs_depth` and `summary.json`.
pub fn write_diagnosis(
    out: &Path,
    result: &CalibratedDiagnosis,
    summary: &DiagnoseSummary,
    calibration: &Calibration,
) -> Result<PathBuf, Error> {
    let mut dir = OutputDir::create(out)?;
    let f = &result.diagnosis.figures;
    dir.write_array(
        ArrayInfo::new(
            "envelope_frequencies_hz",
            "Hz",
            "frequency of each line of envelope_spectrum",
        )
        .dimensions(&["frequency"]),
        &[f.envelope_frequencies_hz.len()],
        &f.envelope_frequencies_hz,
    )?;
    dir.write_array(
        ArrayInfo::new(
            "envelope_spectrum",
            "1",
            "one-sided squared-envelope spectrum of the kurtogram's band, \
             of the record scaled to unit standard deviation",
        )
        .dimensions(&["frequency"]),
        &[f.envelope_spectrum.len()],
        &f.envelope_spectrum,
    )?;
    write_kurtogram_arrays(
        &mut dir,
        &f.kurtogram_matrix,
        &f.kurtogram_levels,
        &f.kurtogram_frequencies_hz,
    )?;
    dir.write_json("evidence.json", &result.diagnosis.evidence)?;
    let speed_rpm = Some(summary.speed_rpm).filter(|s| s.is_finite() && *s > 0.0);
    save_figure(&dir, "kurtogram", &kurtogram_figure(result, speed_rpm))?;
    save_figure(
        &dir,
        "envelope_spectrum",
        &envelope_figure(result, speed_rpm),
    )?;
    save_figure(
        &dir,
        "index_vs_depth",
        &curve_figure(result, calibration, speed_rpm),
    )?;
    dir.finish(summary)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::svg_check::{circles, frame, inside, polylines, render, texts};
    use epicyclic_diagnosis::calibration::curve::{CurvePoint, Trend};

    #[test]
    fn index_vs_depth_marks_the_signal_with_a_visible_point() {
        let curve = IndexCurve {
            index: "lempel_ziv".into(),
            trend: Trend::Increasing,
            points: (0..5)
                .map(|k| {
                    let mean = 0.3 + 0.02 * k as f64;
                    CurvePoint {
                        depth_m: k as f64 * 1e-3,
                        mean,
                        low: mean - 0.01,
                        high: mean + 0.01,
                        values: vec![mean],
                    }
                })
                .collect(),
        };
        let chart = curve_chart(&curve, "lempel_ziv", 0.327, 1.37, [1.1, 1.6], Some(600.0));
        assert!(chart.title.contains("600 r/min"), "{}", chart.title);
        let (svg, _) = render(&chart);
        let plot = frame(&svg);
        // Nothing drawn for the data collapses to a point.
        for line in polylines(&svg) {
            let (x, y): (Vec<f64>, Vec<f64>) = line.points.iter().copied().unzip();
            let extent = |v: &[f64]| {
                v.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
                    - v.iter().cloned().fold(f64::INFINITY, f64::min)
            };
            assert!(extent(&x) + extent(&y) > 0.0, "zero-length line {line:?}");
        }
        let marks: Vec<_> = circles(&svg)
            .into_iter()
            .filter(|(c, r, fill)| *r >= 4.0 && fill != "none" && inside(*c, plot, 0.0))
            .collect();
        assert!(!marks.is_empty(), "no visible mark of the signal");
        // The mark sits at (1.37 mm, 0.327) on the axes' scale.
        let x_of = |mm: f64| plot.0 + (plot.2 - plot.0) * mm / 4.0;
        assert!(marks.iter().any(|(c, _, _)| (c.0 - x_of(1.37)).abs() < 2.0));
        assert!(
            texts(&svg)
                .iter()
                .any(|t| t.content == "this signal (0.3270)")
        );
    }
}
