//! What an array of a run folder holds: the attributes its `results.h5`
//! dataset carries and its entry in the manifest of `summary.json`.
//!
//! Units are written as UDUNITS strings (`"s"`, `"Hz"`, `"N/m"`, `"m/s^2"`,
//! `"1"` for a plain ratio), the convention of the CF metadata conventions
//! that xarray and netCDF readers understand.

use crate::error::Error;
use serde::Serialize;

/// How a signal was sampled: its rate and the dataset holding its sample
/// instants.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sampling {
    /// Samples per second along the time dimension, Hz.
    pub sampling_rate_hz: f64,
    /// Name of the dataset of the sample instants (in s).
    pub time_axis: String,
}

/// Name, units, meaning and axes of one array of a run folder.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ArrayInfo {
    /// Dataset name in `results.h5`, and the `.npy` file stem.
    pub name: String,
    /// Units of the values (UDUNITS; `"1"` for a ratio, `""` for labels
    /// such as tooth numbers).
    pub units: String,
    /// What the values are, in a sentence.
    pub description: String,
    /// Name of each dimension, outermost first (e.g. `["gauge", "time"]`).
    pub dimensions: Vec<String>,
    /// For a signal: its sampling rate and time axis.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sampling: Option<Sampling>,
}

impl ArrayInfo {
    /// An array named `name` in `units` (UDUNITS), described by
    /// `description`, with dimensions named `dimensions` (outermost first).
    pub fn new(name: impl Into<String>, units: &str, description: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            units: units.to_string(),
            description: description.into(),
            dimensions: Vec::new(),
            sampling: None,
        }
    }

    /// Names the dimensions, outermost first.
    pub fn dimensions(mut self, names: &[&str]) -> Self {
        self.dimensions = names.iter().map(|n| n.to_string()).collect();
        self
    }

    /// Marks the array as a signal sampled at `sampling_rate_hz` along its
    /// `time` dimension, whose instants are the dataset `time_axis`.
    pub fn sampled(mut self, sampling_rate_hz: f64, time_axis: &str) -> Self {
        self.sampling = Some(Sampling {
            sampling_rate_hz,
            time_axis: time_axis.to_string(),
        });
        self
    }

    /// An error unless the description and the dimension names fit `shape`
    /// (one name per axis; a signal has a `time` dimension and a finite
    /// positive rate).
    pub(super) fn check(&self, shape: &[usize]) -> Result<(), Error> {
        let fault = |message: String| {
            Err(Error::ArrayInfo {
                name: self.name.clone(),
                message,
            })
        };
        if self.description.trim().is_empty() {
            return fault("has no description".to_string());
        }
        if self.dimensions.len() != shape.len() {
            return fault(format!(
                "names {} dimensions {:?} for a shape of {} axes {shape:?}",
                self.dimensions.len(),
                self.dimensions,
                shape.len()
            ));
        }
        if let Some(sampling) = &self.sampling {
            if !(sampling.sampling_rate_hz.is_finite() && sampling.sampling_rate_hz > 0.0) {
                return fault(format!(
                    "sampling_rate_hz = {} is not a finite rate > 0",
                    sampling.sampling_rate_hz
                ));
            }
            if !self.dimensions.iter().any(|d| d == "time") {
                return fault("is a signal without a 'time' dimension".to_string());
            }
        }
        Ok(())
    }
}
