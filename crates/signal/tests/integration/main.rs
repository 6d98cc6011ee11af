//! The integration tests of `signal`, one module per subject, built as one
//! test binary (one link of the dependencies instead of one per file).

mod common;
mod kurtogram_matlab;
mod lempel_ziv;
mod mfpt_bearings;
mod properties;
