//! The computations of the chain, stage by stage, and the end-to-end
//! pipeline of `epicyclic run`: configuration → mesh stiffness
//! ([`stiffness`]) → lumped dynamics ([`dynamics`]) → ring-mesh forces
//! ([`forces`]) → ring tooth-root strain ([`strain`]), with per-stage
//! caching keyed on the configuration sections each stage reads
//! ([`cache`]; the dynamics and the ring modes also on disk, [`disk_cache`]; the ring side,
//! which no operating point changes, in a cache a sweep's pipelines share,
//! [`shared_cache`]).

pub mod cache;
pub mod disk_cache;
pub mod dynamics;
pub mod forces;
pub mod ring_analysis;
pub mod ring_side;
pub mod run;
pub mod shared_cache;
pub mod sharing;
pub mod stiffness;
pub mod strain;

pub use disk_cache::DiskCache;
pub use forces::RingMeshForces;
pub use ring_side::{RingSide, modes_key};
pub use run::{DynamicsSource, Pipeline, RingCache, RunOutcome, StageTimings};
pub use shared_cache::SharedCache;
pub use sharing::LoadSharing;
pub use stiffness::StiffnessModels;
pub use strain::{StrainRun, root_strain};

#[cfg(test)]
mod tests;
