//! The detection flow of the seed paper's Fig. 23 on a user's signal with a
//! calibration made for the gearbox (`epicyclic diagnose`): verdict, depth
//! with an interval, and the evidence.

use super::calibrate::sensor_fingerprint;
use super::cases::SensorSettings;
use super::sun_templates::model_sun_test;
use crate::config::Config;
use crate::error::Error;
use crate::pipeline::Pipeline;
use crate::sensor::sampling::ANTI_ALIAS_PASS_FRACTION;
use epicyclic_diagnosis::calibration::{CalibratedDiagnosis, Calibration};
use epicyclic_diagnosis::sun_template::SunTemplateEvidence;
use epicyclic_diagnosis::{Condition, require_speed_rpm};
use epicyclic_signal::harmonic_comb::best_comb_scale;
use epicyclic_signal::resample::resample_band_limited;
use serde::Serialize;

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
    /// Sampling rate of the analysis (the calibration's), Hz.
    pub sampling_rate_hz: f64,
    /// The signal's own rate when it was resampled (band-limited) to the
    /// calibration's, Hz.
    pub resampled_from_hz: Option<f64>,
    /// What looked inconsistent in the input (a declared rate or speed
    /// that the signal's own lines contradict); empty when nothing did.
    pub warnings: Vec<String>,
    /// Length of the signal, s.
    pub duration_s: f64,
    /// The evidence.
    pub evidence: EvidenceSummary,
}

/// Harmonics of the planet-pass frequency in the rate-consistency check.
const CONSISTENCY_HARMONICS: usize = 60;

/// Scale error of the planet-pass comb above which the declared rate or
/// speed is reported as inconsistent (0.5 %, a few bins at the highest
/// harmonic of a record of the calibration's shortest length).
const CONSISTENCY_TOLERANCE: f64 = 5e-3;

/// A warning when the planet-pass comb of `signal` (at `sampling_rate_hz`)
/// sits at another scale than `planet_pass_hz` predicts
/// ([`best_comb_scale`]): a ring-gear signal is dominated by the planets
/// passing the sensor, so a wrong declared rate or speed shows as every
/// line moved by one factor.
fn rate_consistency_warning(
    signal: &[f64],
    sampling_rate_hz: f64,
    planet_pass_hz: f64,
    speed_rpm: f64,
) -> Result<Option<String>, Error> {
    let harmonics = CONSISTENCY_HARMONICS
        .min((0.4 * sampling_rate_hz / planet_pass_hz).floor() as usize)
        .max(1);
    let fit = best_comb_scale(
        signal,
        sampling_rate_hz,
        planet_pass_hz,
        harmonics,
        (0.8, 1.25),
    )?;
    let off = (fit.scale - 1.0).abs() > CONSISTENCY_TOLERANCE && fit.gain_over_nominal > 1.5;
    Ok(off.then(|| {
        format!(
            "the planet-pass lines of the signal sit at {:.4} times the frequencies that \
             {speed_rpm} r/min and {sampling_rate_hz} Hz predict (their harmonic sum is {:.1} \
             times larger there): check the sampling rate (true rate ≈ {:.1} Hz?) and the speed",
            fit.scale,
            fit.gain_over_nominal,
            sampling_rate_hz / fit.scale
        )
    }))
}

/// Diagnoses `signal` (sampled at `sampling_rate_hz`, sun at `speed_rpm`,
/// gauge at the root of ring tooth `gauge_tooth`) on `config`'s gearbox
/// with `calibration`, including the model-based sun-crack test, whose
/// templates are simulated here for the gearbox at this speed
/// ([`super::sun_templates::model_sun_test`]). A signal at another rate
/// than the calibration's is first resampled to it, band-limited
/// ([`resample_band_limited`], with the anti-alias pass band of the
/// simulated sensor), and the summary says so; a signal whose planet-pass
/// lines contradict the declared rate and speed gets a warning. A missing
/// speed, a gauge tooth outside 1 to Z_r, a calibration for another
/// gearbox or sensor, or too short a signal is an error saying what to do,
/// found before anything is simulated; `before_simulating` is called once
/// those checks have passed, when the template simulations start.
pub fn diagnose_signal(
    config: &Config,
    calibration: &Calibration,
    signal: &[f64],
    sampling_rate_hz: f64,
    speed_rpm: Option<f64>,
    gauge_tooth: usize,
    before_simulating: &dyn Fn(),
) -> Result<(CalibratedDiagnosis, DiagnoseSummary), Error> {
    let speed_rpm = require_speed_rpm("speed_rpm", speed_rpm)?;
    let ring_teeth = config.gearbox("the diagnosis")?.ring.teeth as usize;
    if !(1..=ring_teeth).contains(&gauge_tooth) {
        return Err(Error::invalid(
            "gauge_tooth",
            gauge_tooth,
            format!("a ring tooth from 1 to {ring_teeth} (Z_r)"),
        ));
    }
    let calibration_rate_hz = calibration.fingerprint.sensor.sampling_rate_hz;
    let rates_differ = (sampling_rate_hz - calibration_rate_hz).abs()
        > 1e-9 * calibration_rate_hz.abs().max(sampling_rate_hz.abs());
    let resampled;
    let (signal, resampled_from_hz) = if rates_differ {
        resampled = resample_band_limited(
            signal,
            sampling_rate_hz,
            calibration_rate_hz,
            ANTI_ALIAS_PASS_FRACTION,
        )
        .map_err(|e| Error::invalid("sampling_rate_hz", sampling_rate_hz, e.to_string()))?;
        (resampled.as_slice(), Some(sampling_rate_hz))
    } else {
        (signal, None)
    };
    let sampling_rate_hz = calibration_rate_hz;
    let fingerprint = sensor_fingerprint(config, gauge_tooth, sampling_rate_hz)?;
    // the flow without the model-based test first: a signal it refuses
    // (too short, another gearbox or sensor) is refused before anything is
    // simulated
    let plain = calibration.diagnose(signal, &fingerprint, speed_rpm)?;
    let warnings: Vec<String> = rate_consistency_warning(
        signal,
        sampling_rate_hz,
        plain.diagnosis.evidence.analysis.planet_pass_hz,
        speed_rpm,
    )?
    .into_iter()
    .collect();
    before_simulating();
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
        resampled_from_hz,
        warnings,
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

#[cfg(test)]
mod tests {
    use super::*;

    /// Two seconds of a ring root-strain-like record at `rate_hz`: a
    /// pulse each time one of the four planets passes (8.75 Hz at 600 r/min
    /// on the wind-testbench train) with the mesh ripple at 25 times that.
    fn planet_passes(rate_hz: f64) -> Vec<f64> {
        let pass_hz = 8.75;
        (0..(2.0 * rate_hz) as usize)
            .map(|n| {
                let t = n as f64 / rate_hz;
                let phase = (t * pass_hz).fract() - 0.5;
                let pulse = (-(phase / 0.04).powi(2)).exp();
                let ripple = 0.05 * (2.0 * std::f64::consts::PI * 25.0 * pass_hz * t).cos();
                1e-5 * (pulse + ripple)
            })
            .collect()
    }

    #[test]
    fn a_declared_rate_the_planet_passes_contradict_is_warned_about() {
        // defect: a signal recorded at 8750 Hz and declared 8192 Hz was
        // diagnosed with no word about the rate
        let recorded = planet_passes(8750.0);
        let warning = rate_consistency_warning(&recorded, 8192.0, 8.75, 600.0)
            .unwrap()
            .expect("a warning");
        assert!(warning.contains("check the sampling rate"), "{warning}");
        let scale: f64 = warning
            .split(" times")
            .next()
            .and_then(|head| head.rsplit(' ').next())
            .and_then(|s| s.parse().ok())
            .unwrap();
        assert!((scale - 8192.0 / 8750.0).abs() < 1e-3, "{warning}");
        assert_eq!(
            rate_consistency_warning(&recorded, 8750.0, 8.75, 600.0).unwrap(),
            None
        );
    }
}
