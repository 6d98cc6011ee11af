//! One call from a configuration to root strain: stiffness → dynamics →
//! ring-mesh forces → ring strain, each stage cached on the configuration
//! sections it reads ([`super::cache`]), the dynamics also on disk
//! ([`super::disk_cache`]) when a cache folder is set. The ring side does
//! not depend on the operating point (only on the loaded flank, i.e. the
//! rotation sense), so one ring setup serves every speed and torque; its
//! cache ([`RingCache`]) can be shared by the pipelines of a sweep.

use super::cache::{StageCache, key_of};
use super::disk_cache::DiskCache;
use super::dynamics::simulate_configured;
use super::forces::RingMeshForces;
use super::ring_side::{RingSide, modes_key};
use super::shared_cache::SharedCache;
use super::sharing::LoadSharing;
use super::stiffness::StiffnessModels;
use super::strain::{StrainRun, root_strain, time_grid};
use crate::config::{Config, Member, SensorConfig};
use crate::error::Error;
use crate::model::loaded_flank;
use epicyclic_gear::Kinematics;
use epicyclic_ring::mesh::FlankSide;
use serde::Serialize;
use std::sync::Arc;
use std::time::Instant;

/// Wall time of each stage of one run, s (0 for a stage taken from the cache).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct StageTimings {
    /// Mesh-stiffness tables the dynamics reads.
    pub stiffness: f64,
    /// Lumped dynamics (modal and static analyses and the time integration).
    pub dynamics: f64,
    /// Ring mesh, assembly, modal extraction and projections.
    pub ring_modes: f64,
    /// Load sharing, load mapping and transient response.
    pub response: f64,
    /// Whole run.
    pub total: f64,
}

/// Where the dynamics result of a run came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum DynamicsSource {
    /// Simulated in this run.
    Computed,
    /// Taken from this pipeline's in-memory cache.
    MemoryCache,
    /// Read from the on-disk cache.
    DiskCache,
}

/// Ring sides by the configuration sections and loaded flank that define
/// them ([`Pipeline::ring_side`]), shareable between pipelines and threads.
pub type RingCache = SharedCache<RingSide>;

/// What one run produced.
#[derive(Debug, Clone)]
pub struct RunOutcome {
    /// Ring side used.
    pub ring: Arc<RingSide>,
    /// Kinematics of the run's operating point.
    pub kinematics: Kinematics,
    /// Ring–planet mesh forces used.
    pub forces: Arc<RingMeshForces>,
    /// Root strain histories.
    pub strain: StrainRun,
    /// Stage timings.
    pub timings: StageTimings,
    /// Where the dynamics came from.
    pub dynamics_source: DynamicsSource,
    /// The load sharing between the ring–planet pairs (the cracked train's
    /// when a crack is configured).
    pub sharing: Arc<LoadSharing>,
}

/// The pipeline with its stage caches (kept between runs of one process),
/// a ring cache that other pipelines may share, and an optional on-disk
/// cache of the dynamics.
#[derive(Debug, Default)]
pub struct Pipeline {
    forces: StageCache<RingMeshForces>,
    ring: RingCache,
    ring_hits: usize,
    sharing: StageCache<LoadSharing>,
    disk: Option<DiskCache>,
}

/// The configuration sections the dynamics (and the stiffness it needs) read.
fn dynamics_key(config: &Config) -> u64 {
    key_of(&(
        &config.gearbox,
        &config.operating,
        &config.material,
        &config.stiffness,
        &config.dynamics,
        &config.crack,
    ))
}

/// The sensor settings the ring side reads: where the gauges are and what
/// they measure, not their noise.
fn gauge_layout(sensor: &SensorConfig) -> SensorConfig {
    SensorConfig {
        noise_rms_microstrain: 0.0,
        noise_seed: 0,
        ..sensor.clone()
    }
}

/// What defines the ring side: what defines its modes ([`modes_key`]: the
/// finite element model, not `[operating]`, the crack only when it is in
/// the ring), the gauge layout and the loaded flank.
fn ring_key(config: &Config, flank: FlankSide) -> u64 {
    key_of(&(modes_key(config), gauge_layout(&config.sensor), flank))
}

/// The sections the pair stiffnesses of the load sharing read.
fn sharing_key(config: &Config) -> u64 {
    key_of(&(
        &config.gearbox,
        &config.operating,
        &config.material,
        &config.stiffness,
        &config.crack,
    ))
}

impl Pipeline {
    /// An empty pipeline that also keeps the dynamics in `cache` on disk.
    pub fn with_disk_cache(cache: DiskCache) -> Self {
        Pipeline {
            disk: Some(cache),
            ..Pipeline::default()
        }
    }

    /// An empty pipeline whose ring setups come from (and go to) `rings`,
    /// a cache other pipelines may hold too.
    pub fn with_ring_cache(rings: RingCache) -> Self {
        Pipeline {
            ring: rings,
            ..Pipeline::default()
        }
    }

    /// A handle to this pipeline's ring cache, for other pipelines to share.
    pub fn ring_cache(&self) -> RingCache {
        self.ring.clone()
    }

    /// Number of stage results this pipeline took from the in-memory caches
    /// so far (dynamics with its stiffness tables, ring).
    pub fn cache_hits(&self) -> (usize, usize) {
        (self.forces.hits, self.ring_hits)
    }

    /// Ring–planet mesh forces of `config` (the configured crack included)
    /// from the dynamics, the in-memory cache or the disk cache.
    fn mesh_forces(
        &mut self,
        config: &Config,
        timings: &mut StageTimings,
    ) -> Result<(Arc<RingMeshForces>, DynamicsSource), Error> {
        let key = dynamics_key(config);
        let hits = self.forces.hits;
        let disk = self.disk.clone();
        let mut source = DynamicsSource::Computed;
        let forces = self.forces.get_or_try(key, || {
            if let Some(forces) = disk.as_ref().and_then(|d| d.load(key)) {
                source = DynamicsSource::DiskCache;
                return Ok(forces);
            }
            let started = Instant::now();
            let (response, stiffness_time_s) = simulate_configured(config, config.duration_s())?;
            let planets = response.mesh_count / 2;
            let t = &response.time_s;
            let time_step_s = if t.len() > 1 { t[1] - t[0] } else { 1.0 };
            let forces = RingMeshForces {
                start_time_s: t.first().copied().unwrap_or(0.0),
                time_step_s,
                force_n: (0..planets)
                    .map(|p| response.mesh_force_history(planets + p))
                    .collect(),
            };
            timings.stiffness = stiffness_time_s;
            timings.dynamics = started.elapsed().as_secs_f64() - stiffness_time_s;
            if let Some(d) = &disk {
                d.store(key, &forces)?;
            }
            Ok::<_, Error>(forces)
        })?;
        if self.forces.hits > hits {
            source = DynamicsSource::MemoryCache;
        }
        Ok((forces, source))
    }

    /// The ring side of `config` with the flank loaded at the operating
    /// point of `kinematics`; built once per `[gearbox]`, `[material]`,
    /// `[ring]`, gauge layout, ring crack and loaded flank, whatever the
    /// speed and torque.
    pub fn ring_side(
        &mut self,
        config: &Config,
        kinematics: &Kinematics,
        timings: &mut StageTimings,
    ) -> Result<Arc<RingSide>, Error> {
        let flank = loaded_flank(kinematics);
        let disk = self.disk.clone();
        let (side, hit) = self.ring.get_or_try(ring_key(config, flank), || {
            let side = RingSide::build(config, flank, disk.as_ref())?;
            timings.ring_modes = side.build_time_s;
            Ok::<_, Error>(side)
        })?;
        self.ring_hits += usize::from(hit);
        Ok(side)
    }

    fn sharing(&mut self, config: &Config) -> Result<Arc<LoadSharing>, Error> {
        self.sharing.get_or_try(sharing_key(config), || {
            Ok(LoadSharing::new(&StiffnessModels::new(
                config,
                config.crack.as_ref(),
            )?))
        })
    }

    /// Runs `config` end to end; `progress(done, total)` reports the response stage.
    pub fn run(
        &mut self,
        config: &Config,
        progress: &(dyn Fn(usize, usize) + Sync),
    ) -> Result<RunOutcome, Error> {
        config.validate()?;
        let gearbox = config.gearbox("the end-to-end run")?;
        if gearbox.input_member == Member::Carrier {
            return Err(Error::invalid(
                "gearbox.input_member",
                "\"carrier\"",
                "the sun or the ring: the ring side loads the flank a driving sun or \
                 ring pushes, and a driving carrier (a speed increaser) pushes the \
                 other one",
            ));
        }
        let started = Instant::now();
        let mut timings = StageTimings::default();
        let kinematics =
            gearbox.kinematics(config.operating("the end-to-end run")?.input_speed_rpm)?;
        time_grid(&kinematics, config)?;
        let ring = self.ring_side(config, &kinematics, &mut timings)?;
        let sharing_started = Instant::now();
        let sharing = self.sharing(config)?;
        let sharing_s = sharing_started.elapsed().as_secs_f64();
        let (forces, dynamics_source) = self.mesh_forces(config, &mut timings)?;
        let response_started = Instant::now();
        let strain = root_strain(&ring, &kinematics, &forces, &sharing, config, progress)?;
        timings.response = sharing_s + response_started.elapsed().as_secs_f64();
        timings.total = started.elapsed().as_secs_f64();
        Ok(RunOutcome {
            ring,
            kinematics,
            forces,
            strain,
            timings,
            dynamics_source,
            sharing,
        })
    }
}
