//! The gearbox fingerprint a calibration is made for, so that a diagnosis
//! can refuse a calibration made for another gearbox, sensor or sampling
//! rate.

use crate::error::DiagnosisError;
use epicyclic_gear::TrainTeeth;
use serde::{Deserialize, Serialize};

/// Where and what the sensor measures.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SensorDescription {
    /// Measured quantity, e.g. `"ring tooth-root strain"`.
    pub quantity: String,
    /// Position, e.g. `"root of ring tooth 1, 20 mm rim, gauge on the fillet"`.
    pub location: String,
    /// Sampling rate of the calibration signals, Hz (the Lempel–Ziv index
    /// depends on it).
    pub sampling_rate_hz: f64,
}

/// The gearbox a calibration belongs to.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GearboxFingerprint {
    /// Tooth numbers and planet count.
    pub train: TrainTeeth,
    /// Module, m.
    pub module_m: f64,
    /// The sensor.
    pub sensor: SensorDescription,
}

fn mismatch(field: &str, calibration: impl ToString, actual: impl ToString) -> DiagnosisError {
    DiagnosisError::GearboxMismatch {
        field: field.to_string(),
        calibration: calibration.to_string(),
        actual: actual.to_string(),
    }
}

fn same(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs())
}

impl GearboxFingerprint {
    /// Checks that the fields are physically meaningful.
    pub fn validate(&self) -> Result<(), DiagnosisError> {
        let t = &self.train;
        t.validated()?;
        for (field, value) in [
            ("module_m", self.module_m),
            ("sensor.sampling_rate_hz", self.sensor.sampling_rate_hz),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(DiagnosisError::out_of_range(
                    field,
                    value,
                    "a finite value > 0",
                ));
            }
        }
        Ok(())
    }

    /// Checks that `actual` (the gearbox and sensor being diagnosed) is the
    /// one this fingerprint describes; the first differing field is named.
    pub fn check_matches(&self, actual: &GearboxFingerprint) -> Result<(), DiagnosisError> {
        let (c, a) = (&self.train, &actual.train);
        let counts = [
            ("sun_teeth", c.sun_teeth, a.sun_teeth),
            ("planet_teeth", c.planet_teeth, a.planet_teeth),
            ("ring_teeth", c.ring_teeth, a.ring_teeth),
            ("planets", c.planets, a.planets),
        ];
        if let Some((field, x, y)) = counts.into_iter().find(|(_, x, y)| x != y) {
            return Err(mismatch(field, x, y));
        }
        if !same(self.module_m, actual.module_m) {
            return Err(mismatch("module_m", self.module_m, actual.module_m));
        }
        for (field, calibration, here) in [
            (
                "sensor.quantity",
                &self.sensor.quantity,
                &actual.sensor.quantity,
            ),
            (
                "sensor.location",
                &self.sensor.location,
                &actual.sensor.location,
            ),
        ] {
            if calibration != here {
                return Err(DiagnosisError::SensorMismatch {
                    field: field.to_string(),
                    calibration: calibration.clone(),
                    actual: here.clone(),
                });
            }
        }
        if !same(self.sensor.sampling_rate_hz, actual.sensor.sampling_rate_hz) {
            return Err(DiagnosisError::SamplingRateMismatch {
                calibration_hz: self.sensor.sampling_rate_hz,
                actual_hz: actual.sensor.sampling_rate_hz,
            });
        }
        Ok(())
    }
}
