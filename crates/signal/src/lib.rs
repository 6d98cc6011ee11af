//! Signal processing for fault detection in rotating machines, with no
//! machine knowledge: spectra and windows, FIR filters, the FFT Hilbert
//! transform and squared-envelope spectrum, the fast kurtogram (Antoni 2007)
//! and the STFT spectral kurtosis (Antoni 2006), Lempel–Ziv complexity,
//! condition indicators, and readers for `.npy`, CSV and WAV signals.
//!
//! Every function checks its input and returns a [`SignalError`] naming the
//! field, the value and what is allowed; none panics on user data.

pub mod anti_alias;
pub mod ar;
pub mod envelope;
pub mod error;
pub mod fir;
pub mod harmonic_comb;
pub mod hilbert;
pub mod indicators;
pub mod kurtogram;
pub mod lempel_ziv;
pub mod peaks;
pub mod read;
pub mod resample;
pub mod spectrum;
pub mod stft_kurtosis;

pub use error::SignalError;
pub use kurtogram::{FastKurtogram, Kurtogram, KurtogramBand, KurtogramOptions};
