//! The one error type of the crate: every variant names the offending field,
//! the value it had and what is allowed or what to do.

use epicyclic_gear::GearError;
use epicyclic_signal::SignalError;

/// Invalid input to the fault-frequency map, the detection flow or the
/// calibration.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DiagnosisError {
    /// A scalar or list parameter out of its allowed range.
    #[error("{field} = {value} is not allowed; expected {allowed}")]
    OutOfRange {
        /// Name of the parameter.
        field: String,
        /// The value given.
        value: String,
        /// The allowed range.
        allowed: String,
    },
    /// The train's tooth numbers or kinematics.
    #[error("train: {0}")]
    Gear(#[from] GearError),
    /// The operating speed was not given.
    #[error(
        "{field} is missing: the fault frequencies depend on the operating speed; give the sun input speed in r/min (> 0)"
    )]
    SpeedMissing {
        /// Name of the missing parameter.
        field: String,
    },
    /// A signal too short for the detection flow.
    #[error(
        "signal: {duration_s:.4} s ({samples} samples) is too short; {reason} needs at least {required_s:.4} s ({required_samples} samples at this sampling rate): record a longer signal"
    )]
    SignalTooShort {
        /// Duration of the signal, s.
        duration_s: f64,
        /// Number of samples.
        samples: usize,
        /// Duration needed, s.
        required_s: f64,
        /// Samples needed at the signal's sampling rate.
        required_samples: usize,
        /// What needs that length.
        reason: String,
    },
    /// A calibration made for a different gearbox (tooth numbers, planets,
    /// module).
    #[error(
        "calibration is for another gearbox: {field} is {calibration} in the calibration but {actual} here; recalibrate for this gearbox or pass the calibration made for it"
    )]
    GearboxMismatch {
        /// The field that differs.
        field: String,
        /// Its value in the calibration.
        calibration: String,
        /// Its value for the gearbox being diagnosed.
        actual: String,
    },
    /// A calibration made for the same gearbox but another sensor (quantity
    /// or position).
    #[error(
        "calibration is for another sensor: {field} is '{calibration}' in the calibration but '{actual}' here; use the sensor the calibration was made for (diagnose: --gauge-tooth) or recalibrate for this one"
    )]
    SensorMismatch {
        /// The field that differs.
        field: String,
        /// Its value in the calibration.
        calibration: String,
        /// Its value for the signal being diagnosed.
        actual: String,
    },
    /// A signal at another sampling rate than the calibration's (the
    /// Lempel–Ziv index depends on it).
    #[error(
        "signal is sampled at {actual_hz} Hz but the calibration at {calibration_hz} Hz: resample the signal to {calibration_hz} Hz (epicyclic diagnose does it, band-limited)"
    )]
    SamplingRateMismatch {
        /// The calibration's rate, Hz.
        calibration_hz: f64,
        /// The signal's rate, Hz.
        actual_hz: f64,
    },
    /// An operating speed outside the range a calibration covers.
    #[error(
        "speed_rpm = {speed_rpm} is outside the calibrated range {min_rpm}..{max_rpm} r/min; recalibrate over a range that includes it"
    )]
    SpeedOutsideCalibration {
        /// The speed asked for, r/min.
        speed_rpm: f64,
        /// Lowest calibrated speed, r/min.
        min_rpm: f64,
        /// Highest calibrated speed, r/min.
        max_rpm: f64,
    },
    /// An index-versus-depth curve that is not strictly monotone, so depth
    /// cannot be estimated from it.
    #[error(
        "calibration curve {curve}: the mean index is {previous} at depth {previous_depth_m} m and {value} at depth {depth_m} m; it must be strictly {direction} with depth; extend the runs (more seeds) or drop the depths where the index saturates"
    )]
    NonMonotoneCurve {
        /// Name of the curve.
        curve: String,
        /// The shallower depth, m.
        previous_depth_m: f64,
        /// The mean index there.
        previous: f64,
        /// The deeper depth, m.
        depth_m: f64,
        /// The mean index there.
        value: f64,
        /// "increasing" or "decreasing".
        direction: String,
    },
    /// Calibration runs in which no crack depth separates from the healthy
    /// runs, so no threshold can be derived.
    #[error(
        "calibration for {class}: no crack depth separates from the healthy runs ({index}: healthy tail {healthy_tail}, deepest crack tail {deepest_tail}); add deeper cracks or lower the noise"
    )]
    NotSeparable {
        /// The fault class.
        class: String,
        /// The index used.
        index: String,
        /// The healthy-side percentile.
        healthy_tail: f64,
        /// The crack-side percentile at the deepest depth.
        deepest_tail: f64,
    },
    /// Calibration runs or parts that do not fit together.
    #[error("calibration {field}: {message}")]
    Calibration {
        /// What is inconsistent.
        field: String,
        /// What is wrong and what to do.
        message: String,
    },
    /// A calibration or part file that cannot be parsed.
    #[error("{what}: cannot parse JSON: {message}")]
    Json {
        /// What was being read.
        what: String,
        /// The parser's message.
        message: String,
    },
    /// An error of the signal-processing stage.
    #[error(transparent)]
    Signal(#[from] SignalError),
}

impl DiagnosisError {
    /// Shorthand for [`DiagnosisError::OutOfRange`].
    pub fn out_of_range(
        field: impl Into<String>,
        value: impl ToString,
        allowed: impl Into<String>,
    ) -> Self {
        Self::OutOfRange {
            field: field.into(),
            value: value.to_string(),
            allowed: allowed.into(),
        }
    }

    /// Shorthand for [`DiagnosisError::Calibration`].
    pub fn calibration(field: impl Into<String>, message: impl Into<String>) -> Self {
        Self::Calibration {
            field: field.into(),
            message: message.into(),
        }
    }
}

/// Checks that `value` is finite and strictly positive.
pub(crate) fn check_positive(field: &str, value: f64) -> Result<(), DiagnosisError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(DiagnosisError::out_of_range(
            field,
            value,
            "a finite value > 0",
        ))
    }
}
