//! The integration tests of `epicyclic`, one module per subject, built as one
//! test binary (one link of the dependencies instead of one per file).

mod architecture;
mod committed_study;
mod common;
mod diagnosis_signal;
mod diagnosis_trends;
mod model_sun_test;
mod reader_fuzz;
mod sun_fault_cycle_at_the_gauge;
mod tooth_compliance_fe;
