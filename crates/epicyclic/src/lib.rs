//! epicyclic: simulation and diagnosis of tooth-root crack faults in
//! planetary gearboxes, centred on the strain a sensor in a ring-gear tooth
//! root records — the engine.
//!
//! This crate turns a validated configuration ([`config`]) into model
//! objects ([`model`]) and results: the stages of the chain and the
//! end-to-end pipeline ([`pipeline`]: mesh stiffness → lumped dynamics →
//! ring-mesh forces → ring tooth-root strain), the simulated sensor
//! ([`sensor`]), the analysis of a signal ([`signal_analysis`]) and the
//! calibrated diagnosis ([`diagnosis`]). It has no terminal, plotting or
//! file-format dependencies: run folders and figures are written by
//! `epicyclic-report`, the command line is `epicyclic-cli`.
//!
//! # Quick start
//!
//! The root strain a gauge in ring tooth 1 records with a 2 mm crack on
//! the left fillet of that tooth, over 20 ms of the default preset:
//!
//! ```
//! use epicyclic::config::{ConfigSource, CrackConfig, GaugeSelection, load};
//! use epicyclic::pipeline::Pipeline;
//! use epicyclic_stiffness::CrackedGear;
//!
//! let mut config = load(&ConfigSource::default())?;
//! config.operating.as_mut().unwrap().duration_s = 0.02;
//! config.ring.modes = 20;
//! config.sensor.gauges = GaugeSelection::Teeth(vec![1]);
//! config.crack = Some(CrackConfig::new(CrackedGear::Ring, 2.0));
//! let outcome = Pipeline::default().run(&config, &|_, _| {})?;
//! let strain = &outcome.strain.strain[0];
//! let peak = strain.iter().fold(0.0_f64, |m, e| m.max(e.abs()));
//! assert!(peak > 1e-6 && peak < 1e-3, "peak root strain {peak}");
//! # Ok::<(), epicyclic::Error>(())
//! ```

pub mod atomic_file;
pub mod config;
pub mod diagnosis;
pub mod error;
pub mod info;
pub mod model;
pub mod pipeline;
pub mod run_folder;
pub mod sensor;
pub mod signal_analysis;

pub use error::Error;
