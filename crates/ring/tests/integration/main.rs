//! The integration tests of `ring`, one module per subject, built as one
//! test binary (one link of the dependencies instead of one per file).

mod plain_ring;
mod toothed_mesh;
mod toothed_modes;
mod toothed_static;
#[path = "../support/wind_testbench.rs"]
mod wind_testbench;
