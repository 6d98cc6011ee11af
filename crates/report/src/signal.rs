//! The run folders of the signal analyses: the fast kurtogram
//! (`epicyclic kurtogram`) and the squared-envelope spectrum of one band
//! (`epicyclic envelope`), with their figures.

use crate::error::Error;
use crate::output::{ArrayInfo, OutputDir};
use crate::plot::{Heatmap, HighlightedCells, LineChart, Series, VerticalMarker, save_figure};
use epicyclic::signal_analysis::{EnvelopeAnalysis, KurtogramAnalysis};
use epicyclic_signal::Kurtogram;
use std::path::Path;

fn level_label(level: f64) -> String {
    if level.fract() == 0.0 {
        format!("{level:.0}")
    } else {
        format!("{level:.1}")
    }
}

fn kurtogram_figure(kurtogram: &Kurtogram) -> Heatmap {
    let optimum = kurtogram.optimum;
    let band_columns = kurtogram.columns()
        / epicyclic_signal::kurtogram::RowKind::of_row(optimum.band.row).band_count();
    Heatmap {
        title: format!(
            "Fast kurtogram: Kmax = {:.3} at level {}, fc = {:.4} Hz, bw = {:.4} Hz",
            optimum.kmax,
            level_label(optimum.band.level),
            optimum.band.center_frequency_hz,
            optimum.band.bandwidth_hz
        ),
        x_label: "frequency (Hz)".into(),
        y_label: "level k".into(),
        value_label: "spectral kurtosis".into(),
        x_range: (0.0, 0.5 * kurtogram.sampling_rate_hz),
        row_labels: kurtogram.levels.iter().map(|&l| level_label(l)).collect(),
        columns: kurtogram.columns(),
        values: kurtogram.matrix.clone(),
        highlight: Some(HighlightedCells {
            row: optimum.band.row,
            first_column: optimum.column,
            end_column: optimum.column + band_columns,
            label: "max".into(),
        }),
    }
}

/// Writes the fast-kurtogram matrix `kurtogram` (level × frequency) with
/// its axes `kurtogram_levels` and `kurtogram_frequencies_hz`.
pub(crate) fn write_kurtogram_arrays(
    dir: &mut OutputDir,
    matrix: &[f64],
    levels: &[f64],
    frequencies_hz: &[f64],
) -> Result<(), Error> {
    dir.write_array(
        ArrayInfo::new(
            "kurtogram",
            "1",
            "spectral kurtosis of each band of the fast kurtogram (Antoni 2007), \
             rows the levels of kurtogram_levels, columns the frequencies of kurtogram_frequencies_hz",
        )
        .dimensions(&["level", "frequency"]),
        &[levels.len(), frequencies_hz.len()],
        matrix,
    )?;
    dir.write_array(
        ArrayInfo::new(
            "kurtogram_levels",
            "1",
            "level k of each kurtogram row (k, k + log2(3) − 1 for the 1/3-binary rows)",
        )
        .dimensions(&["level"]),
        &[levels.len()],
        levels,
    )?;
    dir.write_array(
        ArrayInfo::new(
            "kurtogram_frequencies_hz",
            "Hz",
            "frequency of each kurtogram column, 0 to half the sampling rate",
        )
        .dimensions(&["frequency"]),
        &[frequencies_hz.len()],
        frequencies_hz,
    )?;
    Ok(())
}

/// Writes `kurtogram.npy` (the matrix), `kurtogram_levels.npy`,
/// `kurtogram_frequencies_hz.npy`, the figure `kurtogram.png/.svg` and
/// `summary.json` of `analysis` into `out`.
pub fn write_kurtogram(analysis: &KurtogramAnalysis, out: &Path) -> Result<(), Error> {
    let kurtogram = &analysis.kurtogram;
    let mut dir = OutputDir::create(out)?;
    write_kurtogram_arrays(
        &mut dir,
        &kurtogram.matrix,
        &kurtogram.levels,
        &kurtogram.frequencies_hz,
    )?;
    save_figure(&dir, "kurtogram", &kurtogram_figure(kurtogram))?;
    dir.finish(&analysis.summary)?;
    Ok(())
}

/// Writes `squared_envelope_spectrum.npy`, `..._frequencies_hz.npy`,
/// `band_envelope.npy` (complex), the figure (with the fault frequencies
/// `marks_hz` marked) and `summary.json` of `analysis` into `out`.
pub fn write_envelope(
    analysis: &EnvelopeAnalysis,
    marks_hz: &[f64],
    out: &Path,
) -> Result<(), Error> {
    let summary = &analysis.summary;
    let (frequencies, values) = analysis.spectrum.one_sided();
    let samples = &analysis.envelope.samples;
    let mut dir = OutputDir::create(out)?;
    dir.write_array(
        ArrayInfo::new(
            "squared_envelope_spectrum",
            "",
            "one-sided amplitude spectrum of the squared envelope of the band, \
             in the squared units of the signal",
        )
        .dimensions(&["frequency"]),
        &[values.len()],
        values,
    )?;
    dir.write_array(
        ArrayInfo::new(
            "squared_envelope_spectrum_frequencies_hz",
            "Hz",
            "frequency of each line of squared_envelope_spectrum",
        )
        .dimensions(&["frequency"]),
        &[frequencies.len()],
        frequencies,
    )?;
    let envelope_rate_hz = analysis.envelope.sampling_rate_hz;
    let interleaved: Vec<f64> = samples.iter().flat_map(|z| [z.re, z.im]).collect();
    dir.write_complex_array(
        ArrayInfo::new(
            "band_envelope",
            "",
            "complex envelope of the band (after decimation and transient trimming), \
             in the units of the signal",
        )
        .dimensions(&["time"])
        .sampled(envelope_rate_hz, "band_envelope_time_s"),
        &[samples.len()],
        &interleaved,
    )?;
    let envelope_time: Vec<f64> = (0..samples.len())
        .map(|k| k as f64 / envelope_rate_hz)
        .collect();
    dir.write_array(
        ArrayInfo::new(
            "band_envelope_time_s",
            "s",
            "instant of each band_envelope sample, from its first kept sample",
        )
        .dimensions(&["time"])
        .sampled(envelope_rate_hz, "band_envelope_time_s"),
        &[samples.len()],
        &envelope_time,
    )?;
    let highest_mark = marks_hz.iter().cloned().fold(0.0, f64::max);
    let x_max = (4.0 * highest_mark)
        .max(summary.peaks_hz.iter().cloned().fold(0.0, f64::max) * 1.2)
        .min(frequencies.last().copied().unwrap_or(1.0))
        .max(summary.resolution_hz * 4.0);
    let chart = LineChart {
        title: format!(
            "Squared-envelope spectrum, band fc = {:.2} Hz, bw = {:.2} Hz",
            summary.center_frequency_hz, summary.bandwidth_hz
        ),
        x_label: "frequency (Hz)".into(),
        y_label: "|SES|".into(),
        series: vec![Series {
            label: String::new(),
            x: frequencies.to_vec(),
            y: values.to_vec(),
        }],
        markers: marks_hz
            .iter()
            .map(|&x| VerticalMarker {
                x,
                label: format!("{x} Hz"),
            })
            .collect(),
        x_range: Some((0.0, x_max)),
        ..LineChart::default()
    };
    save_figure(&dir, "squared_envelope_spectrum", &chart)?;
    dir.finish(summary)?;
    Ok(())
}
