//! The deciding half of the detection flow (seed paper, Fig. 23 and §6.3):
//! sun-fault lines present, or the model-based sun-crack test
//! ([`crate::sun_template`]) positive → sun crack, graded by the Lempel–Ziv
//! index against the healthy baseline (by the test's amplitude when it is
//! positive); else an RMS (or peak-to-peak) drop against
//! the baseline beyond the threshold → ring crack, graded by the RMS ratio;
//! else healthy.

use crate::analysis::{AnalysedSignal, Analysis, FigureData, analyse};
use crate::error::DiagnosisError;
use crate::frequencies::FaultFrequencyMap;
use crate::settings::{DecisionThresholds, DetectionSettings, RingIndex};
use crate::stats::mean;
use crate::sun_template::SunTemplateEvidence;
use serde::{Deserialize, Serialize};

/// The state of the gearbox a verdict names (and a calibration case's
/// class).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Condition {
    /// No crack found.
    Healthy,
    /// A sun-tooth root crack.
    SunCrack,
    /// A ring-tooth root crack.
    RingCrack,
}

impl std::fmt::Display for Condition {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::Healthy => "healthy",
            Self::SunCrack => "sun_crack",
            Self::RingCrack => "ring_crack",
        })
    }
}

/// Mean indices of healthy runs at the operating point, the reference of the
/// severity ratios.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HealthyBaseline {
    /// Mean RMS.
    pub rms: f64,
    /// Mean of the signal means.
    #[serde(default)]
    pub mean: f64,
    /// Mean peak-to-peak amplitude.
    pub peak_to_peak: f64,
    /// Mean normalised Lempel–Ziv complexity.
    pub lempel_ziv: f64,
    /// Mean sun-fault line statistic, dB.
    pub sun_line_snr_db: f64,
    /// Number of healthy runs averaged.
    pub runs: usize,
}

impl HealthyBaseline {
    /// The means over `analyses` of healthy signals (at least one; positive
    /// RMS and peak-to-peak).
    pub fn from_analyses(analyses: &[Analysis]) -> Result<Self, DiagnosisError> {
        let pick = |f: fn(&Analysis) -> f64| analyses.iter().map(f).collect::<Vec<_>>();
        Self::from_values(
            &pick(|a| a.rms),
            &pick(|a| a.mean),
            &pick(|a| a.peak_to_peak),
            &pick(|a| a.lempel_ziv),
            &pick(|a| a.sun_lines.statistic_db),
        )
    }

    /// The means of per-run values (all slices of the same, non-zero length).
    pub fn from_values(
        rms: &[f64],
        signal_mean: &[f64],
        peak_to_peak: &[f64],
        lempel_ziv: &[f64],
        sun_line_snr_db: &[f64],
    ) -> Result<Self, DiagnosisError> {
        let runs = rms.len();
        if runs == 0 {
            return Err(DiagnosisError::calibration(
                "healthy",
                "no healthy run: the baseline needs at least one",
            ));
        }
        if [
            signal_mean.len(),
            peak_to_peak.len(),
            lempel_ziv.len(),
            sun_line_snr_db.len(),
        ]
        .iter()
        .any(|&n| n != runs)
        {
            return Err(DiagnosisError::calibration(
                "healthy",
                "the index lists of the healthy runs differ in length",
            ));
        }
        let baseline = Self {
            rms: mean(rms).unwrap_or(0.0),
            mean: mean(signal_mean).unwrap_or(0.0),
            peak_to_peak: mean(peak_to_peak).unwrap_or(0.0),
            lempel_ziv: mean(lempel_ziv).unwrap_or(0.0),
            sun_line_snr_db: mean(sun_line_snr_db).unwrap_or(0.0),
            runs,
        };
        baseline.validate()?;
        Ok(baseline)
    }

    /// Checks that the means are finite, the mean strain a normal non-zero
    /// number (the mean ratio divides by it) and the RMS, peak-to-peak and
    /// LZ positive.
    pub fn validate(&self) -> Result<(), DiagnosisError> {
        if !(self.mean.is_finite() && self.mean.abs() >= f64::MIN_POSITIVE) {
            return Err(DiagnosisError::out_of_range(
                "baseline.mean",
                self.mean,
                "a finite value other than 0 (the mean ratio of a signal divides by it)",
            ));
        }
        for (field, value) in [
            ("baseline.rms", self.rms),
            ("baseline.peak_to_peak", self.peak_to_peak),
            ("baseline.lempel_ziv", self.lempel_ziv),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(DiagnosisError::out_of_range(
                    field,
                    value,
                    "a finite value > 0",
                ));
            }
        }
        if !self.sun_line_snr_db.is_finite() {
            return Err(DiagnosisError::out_of_range(
                "baseline.sun_line_snr_db",
                self.sun_line_snr_db,
                "a finite level in dB",
            ));
        }
        Ok(())
    }
}

/// Everything a verdict was decided on.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Evidence {
    /// The measured numbers (kurtogram optimum, per-harmonic SNRs, LZ, RMS,
    /// peak-to-peak).
    pub analysis: Analysis,
    /// The thresholds used.
    pub thresholds: DecisionThresholds,
    /// The healthy baseline used.
    pub baseline: HealthyBaseline,
    /// Sun-fault line statistic, dB.
    pub sun_line_snr_db: f64,
    /// Whether it exceeds its threshold.
    pub sun_fault_lines_present: bool,
    /// LZ / baseline LZ (sun-crack severity).
    pub lempel_ziv_ratio: f64,
    /// RMS / baseline RMS.
    pub rms_ratio: f64,
    /// Mean / baseline mean.
    pub mean_ratio: f64,
    /// The ratio of the ring-crack index of the thresholds (ring-crack
    /// severity).
    pub ring_ratio: f64,
    /// Peak-to-peak / baseline peak-to-peak.
    pub peak_to_peak_ratio: f64,
    /// Whether the RMS (or peak-to-peak) fell below its threshold.
    pub amplitude_drop: bool,
    /// The model-based sun-crack test, when it was run.
    #[serde(default)]
    pub sun_template: Option<SunTemplateEvidence>,
    /// The decision in words.
    pub reason: String,
}

/// A verdict with its evidence and figure data.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Diagnosis {
    /// `healthy`, `sun_crack` or `ring_crack`.
    pub verdict: Condition,
    /// The numbers behind it.
    pub evidence: Evidence,
    /// Kurtogram, envelope spectrum and marked lines.
    pub figures: FigureData,
}

/// Decides on an [`Analysis`] against a healthy `baseline` with
/// `thresholds`, and the model-based sun-crack test when given (Fig. 23 of
/// the seed paper made explicit; see the module documentation).
pub fn decide(
    analysis: &Analysis,
    baseline: &HealthyBaseline,
    thresholds: &DecisionThresholds,
    sun_template: Option<&SunTemplateEvidence>,
) -> Result<(Condition, Evidence), DiagnosisError> {
    baseline.validate()?;
    thresholds.validate()?;
    let snr = analysis.sun_lines.statistic_db;
    let sun_lines = thresholds.sun_detection && snr > thresholds.sun_line_snr_db;
    let rms_ratio = analysis.rms / baseline.rms;
    let mean_ratio = if baseline.mean != 0.0 {
        analysis.mean / baseline.mean
    } else {
        f64::NAN
    };
    let ring_ratio = match thresholds.ring_index {
        RingIndex::Rms => rms_ratio,
        RingIndex::Mean => mean_ratio,
    };
    let ring_name = thresholds.ring_index.ratio_name();
    let peak_to_peak_ratio = analysis.peak_to_peak / baseline.peak_to_peak;
    let rms_drop = ring_ratio < thresholds.ring_ratio;
    let p2p_drop = thresholds
        .ring_peak_to_peak_ratio
        .is_some_and(|t| peak_to_peak_ratio < t);
    let amplitude_drop = rms_drop || p2p_drop;
    let no_lines = if thresholds.sun_detection {
        format!(
            "no f_gs lines ({snr:.1} dB <= {:.1} dB)",
            thresholds.sun_line_snr_db
        )
    } else {
        format!(
            "sun-line verdict off: the calibration found no sun-crack depth the lines separate ({snr:.1} dB)"
        )
    };
    let no_sun = match sun_template {
        Some(t) => format!(
            "{no_lines}; model-based sun test z = {:.2} <= {:.2}",
            t.z, t.threshold_z
        ),
        None => no_lines.clone(),
    };
    let (verdict, reason) = if sun_lines {
        (
            Condition::SunCrack,
            format!(
                "f_gs harmonics stand {snr:.1} dB above the local noise floor (threshold {:.1} dB)",
                thresholds.sun_line_snr_db
            ),
        )
    } else if let Some(t) = sun_template.filter(|t| t.present) {
        (
            Condition::SunCrack,
            format!(
                "model-based sun test: the simulated sun-crack change of crack class {} \
                 (shifted {} planet passes) correlates at z = {:.2} > {:.2} ({} hypotheses, \
                 false alarms <= {:.0e}); amplitude {:.2} ± {:.2} of the template crack; \
                 {no_lines}",
                t.crack_class,
                t.pass_shift,
                t.z,
                t.threshold_z,
                t.hypotheses,
                thresholds.sun_template_false_alarm,
                t.amplitude,
                t.amplitude_std
            ),
        )
    } else if amplitude_drop {
        (
            Condition::RingCrack,
            format!(
                "{no_sun}; {ring_name} {ring_ratio:.3} (threshold {:.3}), peak-to-peak ratio {peak_to_peak_ratio:.3}",
                thresholds.ring_ratio
            ),
        )
    } else {
        (
            Condition::Healthy,
            format!(
                "{no_sun} and no amplitude drop ({ring_name} {ring_ratio:.3} >= {:.3})",
                thresholds.ring_ratio
            ),
        )
    };
    Ok((
        verdict,
        Evidence {
            analysis: analysis.clone(),
            thresholds: *thresholds,
            baseline: *baseline,
            sun_line_snr_db: snr,
            sun_fault_lines_present: sun_lines,
            lempel_ziv_ratio: analysis.lempel_ziv / baseline.lempel_ziv,
            rms_ratio,
            mean_ratio,
            ring_ratio,
            peak_to_peak_ratio,
            amplitude_drop,
            sun_template: sun_template.cloned(),
            reason,
        },
    ))
}

/// The whole flow: [`analyse`] then [`decide`] (without the model-based
/// sun test, which needs the simulator:
/// [`crate::calibration::Calibration::with_sun_test`]).
pub fn diagnose(
    signal: &[f64],
    sampling_rate_hz: f64,
    map: &FaultFrequencyMap,
    settings: &DetectionSettings,
    baseline: &HealthyBaseline,
    thresholds: &DecisionThresholds,
) -> Result<Diagnosis, DiagnosisError> {
    let AnalysedSignal { analysis, figures } = analyse(signal, sampling_rate_hz, map, settings)?;
    let (verdict, evidence) = decide(&analysis, baseline, thresholds, None)?;
    Ok(Diagnosis {
        verdict,
        evidence,
        figures,
    })
}
