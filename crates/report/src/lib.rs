//! epicyclic-report: what the engine computes, written for people and for
//! other programs. Every command writes one run folder ([`output`]):
//! `summary.json` (written last, units in the key names), one `.npy` per
//! array, the same arrays in `results.h5`, a `config.toml` echo and the
//! figures as PNG and SVG ([`plot`]). One module per command writes its
//! folder from the engine's result.
//!
//! # Quick start
//!
//! ```
//! use epicyclic_report::{ArrayInfo, OutputDir};
//!
//! let folder = tempfile::tempdir()?;
//! let mut out = OutputDir::create(folder.path())?;
//! let time = ArrayInfo::new("time_s", "s", "sample instants")
//!     .dimensions(&["time"])
//!     .sampled(2.0, "time_s");
//! out.write_array(time, &[3], &[0.0, 0.5, 1.0])?;
//! out.finish(&serde_json::json!({ "duration_s": 1.0 }))?;
//! assert!(folder.path().join("time_s.npy").is_file());
//! assert!(folder.path().join("results.h5").is_file());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod diagnosis;
pub mod dynamics;
pub mod error;
pub mod info_text;
pub mod matrix_market;
pub mod output;
pub mod plot;
pub mod ring;
pub mod run;
pub mod signal;
pub mod stiffness;

pub use error::Error;
pub use output::{ArrayInfo, OutputDir};
