//! Parameters of the detection flow and the decision thresholds.

use crate::error::DiagnosisError;
use crate::frequencies::MapOptions;
use serde::{Deserialize, Serialize};

/// Which signal the Lempel–Ziv index is computed on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LempelZivSource {
    /// The raw signal (as the seed paper, Fig. 26).
    #[default]
    Signal,
    /// The magnitude of the complex envelope of the kurtogram's optimal band.
    BandEnvelope,
}

/// Which amplitude index grades a ring crack (its ratio to the healthy
/// baseline must fall below the threshold).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RingIndex {
    /// The RMS of the signal, mean included (seed paper, Fig. 27).
    #[default]
    Rms,
    /// The mean of the signal: for a root-space strain gauge the mean
    /// tooth-root strain, which a crack opening into the gauged root space
    /// relieves.
    Mean,
}

impl RingIndex {
    /// Name of the ratio, e.g. `"rms_ratio"`.
    pub fn ratio_name(self) -> &'static str {
        match self {
            Self::Rms => "rms_ratio",
            Self::Mean => "mean_ratio",
        }
    }
}

/// Which sun-fault lines the evidence statistic measures (see
/// [`crate::frequencies`] for the two families).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SunLineSet {
    /// The first `sun_harmonics` harmonics of `f_gs` (seed paper §6.3).
    #[default]
    FaultHarmonics,
    /// The sensor-window family `|k·f_s + j·N·f_c|` of the map.
    SensorPattern,
}

/// Analysis parameters of the detection flow. A calibration stores the
/// settings it was made with, and a diagnosis against it uses the same.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DetectionSettings {
    /// Fast-kurtogram levels (reduced to `log2(len) − 7` for short signals).
    pub nlevel: usize,
    /// Remove the signal mean before the kurtogram (a strain record carries
    /// the static load as an offset).
    pub remove_mean: bool,
    /// Lines the sun-fault statistic measures.
    pub sun_lines: SunLineSet,
    /// Number of `f_gs` harmonics in the sun-fault statistic (the paper sees
    /// 3–4) when `sun_lines` is [`SunLineSet::FaultHarmonics`].
    pub sun_harmonics: u32,
    /// Shortest signal, in periods of `f_gs`.
    pub min_fault_periods: f64,
    /// Relative uncertainty of the stated speed: a line is searched within
    /// `± max(speed_tolerance·f, 1 resolution cell)` of its nominal frequency.
    pub speed_tolerance: f64,
    /// A harmonic is used only if its search window stays this many
    /// resolution cells (1/T) away from every line of the healthy train
    /// (the Hann window's leakage is below −40 dB beyond 4 cells).
    pub leakage_guard_cells: f64,
    /// Fewest usable lines; a shorter signal is rejected.
    pub min_usable_harmonics: usize,
    /// Half-width of the noise-floor window, resolution cells (at least
    /// `f_gs`).
    pub noise_half_window_cells: f64,
    /// Fewest bins in a noise-floor window.
    pub min_noise_bins: usize,
    /// Alphabet size of the Lempel–Ziv symbolisation (2 = median
    /// binarisation).
    pub lempel_ziv_levels: usize,
    /// Signal the Lempel–Ziv index is computed on.
    pub lempel_ziv_source: LempelZivSource,
    /// Amplitude index of the ring-crack decision.
    #[serde(default)]
    pub ring_index: RingIndex,
    /// Accept a calibration in which no sun-crack depth separates (the
    /// sun-crack verdict is then off) instead of refusing it.
    #[serde(default)]
    pub allow_undetectable_sun: bool,
    /// Lines listed in the fault-frequency map.
    pub map: MapOptions,
}

impl Default for DetectionSettings {
    /// nlevel 7, mean removed, the first 4 harmonics of `f_gs`, ≥ 8 fault periods, 0.5 % speed
    /// tolerance, 4-cell leakage guard, ≥ 2 usable harmonics, 12-cell noise
    /// window with ≥ 8 bins, binary LZ of the raw signal.
    fn default() -> Self {
        Self {
            nlevel: 7,
            remove_mean: true,
            sun_lines: SunLineSet::FaultHarmonics,
            sun_harmonics: 4,
            min_fault_periods: 8.0,
            speed_tolerance: 0.005,
            leakage_guard_cells: 4.0,
            min_usable_harmonics: 2,
            noise_half_window_cells: 12.0,
            min_noise_bins: 8,
            lempel_ziv_levels: 2,
            lempel_ziv_source: LempelZivSource::Signal,
            ring_index: RingIndex::Rms,
            allow_undetectable_sun: false,
            map: MapOptions::default(),
        }
    }
}

impl DetectionSettings {
    /// Checks every field and returns the first one out of range.
    pub fn validate(&self) -> Result<(), DiagnosisError> {
        if !(1..=20).contains(&self.nlevel) {
            return Err(DiagnosisError::out_of_range(
                "nlevel",
                self.nlevel,
                "1..=20",
            ));
        }
        if !(1..=20).contains(&self.sun_harmonics) {
            return Err(DiagnosisError::out_of_range(
                "sun_harmonics",
                self.sun_harmonics,
                "1..=20",
            ));
        }
        if self.sun_harmonics > self.map.fault_harmonics {
            return Err(DiagnosisError::out_of_range(
                "sun_harmonics",
                self.sun_harmonics,
                format!("at most map.fault_harmonics = {}", self.map.fault_harmonics),
            ));
        }
        let positive = [
            ("min_fault_periods", self.min_fault_periods),
            ("leakage_guard_cells", self.leakage_guard_cells),
            ("noise_half_window_cells", self.noise_half_window_cells),
        ];
        for (field, value) in positive {
            if !(value.is_finite() && value > 0.0) {
                return Err(DiagnosisError::out_of_range(
                    field,
                    value,
                    "a finite value > 0",
                ));
            }
        }
        if !(self.speed_tolerance.is_finite() && (0.0..0.2).contains(&self.speed_tolerance)) {
            return Err(DiagnosisError::out_of_range(
                "speed_tolerance",
                self.speed_tolerance,
                "0 <= tolerance < 0.2",
            ));
        }
        if self.min_usable_harmonics == 0 {
            return Err(DiagnosisError::out_of_range(
                "min_usable_harmonics",
                0,
                "at least 1",
            ));
        }
        if self.min_noise_bins < 3 {
            return Err(DiagnosisError::out_of_range(
                "min_noise_bins",
                self.min_noise_bins,
                "at least 3",
            ));
        }
        if !(2..=255).contains(&self.lempel_ziv_levels) {
            return Err(DiagnosisError::out_of_range(
                "lempel_ziv_levels",
                self.lempel_ziv_levels,
                "2..=255",
            ));
        }
        Ok(())
    }
}

fn sun_detection_on() -> bool {
    true
}

/// Thresholds of the decision (from a calibration, or the uncalibrated
/// defaults).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DecisionThresholds {
    /// Whether the sun-crack verdict is on (off when the calibration found
    /// no detectable sun-crack depth).
    #[serde(default = "sun_detection_on")]
    pub sun_detection: bool,
    /// Sun crack when the sun-fault line statistic exceeds this, dB.
    pub sun_line_snr_db: f64,
    /// Amplitude index of the ring-crack decision.
    #[serde(default)]
    pub ring_index: RingIndex,
    /// Ring crack when the index over its baseline falls below this.
    pub ring_ratio: f64,
    /// Ring crack also when peak-to-peak / baseline peak-to-peak falls below
    /// this (none: the peak-to-peak ratio is reported but not used).
    pub ring_peak_to_peak_ratio: Option<f64>,
    /// False-alarm probability of the model-based sun-crack test
    /// ([`crate::sun_template`]) on a healthy signal.
    #[serde(default = "default_sun_template_false_alarm")]
    pub sun_template_false_alarm: f64,
}

fn default_sun_template_false_alarm() -> f64 {
    1e-3
}

impl Default for DecisionThresholds {
    /// Uncalibrated defaults: 10 dB (a line ten times its local noise
    /// floor, which white noise alone exceeds with probability ≈ 10⁻³ per
    /// bin), a 15 % RMS drop, peak-to-peak not used, a model-based sun test
    /// at 10⁻³ false alarms.
    fn default() -> Self {
        Self {
            sun_detection: true,
            sun_line_snr_db: 10.0,
            ring_index: RingIndex::Rms,
            ring_ratio: 0.85,
            ring_peak_to_peak_ratio: None,
            sun_template_false_alarm: default_sun_template_false_alarm(),
        }
    }
}

impl DecisionThresholds {
    /// Checks that the thresholds are finite and the ratios in (0, 1).
    pub fn validate(&self) -> Result<(), DiagnosisError> {
        if !self.sun_line_snr_db.is_finite() {
            return Err(DiagnosisError::out_of_range(
                "sun_line_snr_db",
                self.sun_line_snr_db,
                "a finite level in dB",
            ));
        }
        let ratios = [
            ("ring_ratio", Some(self.ring_ratio)),
            ("ring_peak_to_peak_ratio", self.ring_peak_to_peak_ratio),
        ];
        for (field, value) in ratios {
            if let Some(v) = value
                && !(v > 0.0 && v < 1.0)
            {
                return Err(DiagnosisError::out_of_range(field, v, "0 < ratio < 1"));
            }
        }
        let alpha = self.sun_template_false_alarm;
        if !(alpha > 0.0 && alpha < 1.0) {
            return Err(DiagnosisError::out_of_range(
                "sun_template_false_alarm",
                alpha,
                "a probability strictly between 0 and 1",
            ));
        }
        Ok(())
    }
}
