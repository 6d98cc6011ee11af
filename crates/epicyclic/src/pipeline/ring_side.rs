//! The ring side of a run, built once per ring model, gauge list, mode
//! count, method, damping and loaded flank, and reused for any operating
//! point and load history: the toothed-ring mesh and finite element model of
//! the `[ring]` section (built by the same
//! [`crate::model::ring_finite_elements`] as `ring-modes` and `ring-static`,
//! with the seam of a ring `[crack]`), its lowest modes, the tooth-root
//! gauges of `[sensor]`, the loaded-flank load patterns, the factored
//! stiffness and the modal projection (with the static correction
//! coefficients for `modal-static`).
//!
//! Nothing here reads `[operating]`: the speed enters a run only through the
//! [`Kinematics`] handed to [`RingSide::contacts`] (where the planets are)
//! and the time grid, and the rotation sense only through the loaded flank
//! ([`crate::model::loaded_flank`]), which is part of what defines a setup.

use super::cache::key_of;
use super::disk_cache::DiskCache;
use crate::config::Config;
use crate::config::ring::DampingModel;
use crate::error::Error;
use crate::model::{RingContactGeometry, ring_finite_elements, ring_seam};
use crate::sensor::gauges::place_gauges;
use epicyclic_gear::{Kinematics, PlanetaryTrain};
use epicyclic_ring::RingModel;
use epicyclic_ring::eigen::{EigenPairs, LanczosOptions, lowest_modes};
use epicyclic_ring::flank_contacts::RingContact;
use epicyclic_ring::gauge::Gauge;
use epicyclic_ring::linalg::SparseCholesky;
use epicyclic_ring::mesh::{FlankSide, ToothedRingMesh};
use epicyclic_ring::moving_load::MovingLoadMap;
use epicyclic_ring::transient::{Damping, ModalTransient, TransientMethod};
use std::time::Instant;

/// What the ring's modes depend on: the finite element model (`[gearbox]`,
/// `[material]`, `[ring]`, a ring crack) and the mode count, not the
/// gauges, the loaded flank, the operating point or a sun or planet crack.
pub fn modes_key(config: &Config) -> u64 {
    key_of(&(
        "modes",
        &config.gearbox,
        &config.material,
        &config.ring,
        config.crack.as_ref().and_then(ring_seam),
    ))
}

/// Everything on the ring side of a run that does not depend on the loads.
#[derive(Debug, Clone)]
pub struct RingSide {
    /// The gear train (geometry, planet angles).
    pub train: PlanetaryTrain,
    /// Where the planets touch the loaded ring flanks.
    pub contact_geometry: RingContactGeometry,
    /// The meshed toothed ring.
    pub ring: ToothedRingMesh,
    /// Its finite element model.
    pub model: RingModel,
    /// The lowest modes.
    pub modes: EigenPairs,
    /// Ring tooth number (from 1) of each gauge.
    pub gauge_teeth: Vec<usize>,
    /// The gauges.
    pub gauges: Vec<Gauge>,
    /// Loaded-flank geometry and unit load patterns.
    pub load_map: MovingLoadMap,
    /// Sparse Cholesky factor of K.
    pub stiffness_factor: SparseCholesky,
    /// Modal projection (modal methods).
    pub projection: Option<ModalTransient>,
    /// Damping of the transient solution.
    pub damping: Damping,
    /// Method of the transient solution.
    pub method: TransientMethod,
    /// Wall time of mesh, assembly and modal extraction, s.
    pub build_time_s: f64,
}

impl RingSide {
    /// Builds the ring side for `config` with the planets loading
    /// `loaded_flank`: the `[ring]` model with the seam of a ring crack,
    /// `[gearbox]` for the train, the `[sensor]` gauges, and the `[ring]`
    /// modes, damping and method. The modes come from `modes_cache` when it
    /// holds them for this model ([`modes_key`]; exactly the bits a fresh
    /// solve gives) and are stored there after a solve.
    pub fn build(
        config: &Config,
        loaded_flank: FlankSide,
        modes_cache: Option<&DiskCache>,
    ) -> Result<Self, Error> {
        let started = Instant::now();
        let ring_config = &config.ring;
        let train = config.gearbox("the end-to-end run")?.train()?;
        let teeth = train.ring().teeth() as usize;
        let gauge_teeth = config.sensor.gauges.teeth(teeth);
        let built = ring_finite_elements(config)?;
        let (Some(ring), model) = (built.toothed, built.model) else {
            return Err(Error::invalid(
                "ring.plain_ring",
                "given",
                "a run loads the toothed ring: leave ring.plain_ring out",
            ));
        };
        let mode_count = ring_config.modes.min(model.dof_count());
        let key = modes_key(config);
        let cached = modes_cache
            .and_then(|cache| cache.load::<EigenPairs>(key))
            .filter(|modes| {
                modes.eigenvalues.len() == mode_count
                    && modes
                        .vectors
                        .iter()
                        .all(|v| v.len() == model.system.stiffness.n)
            });
        let modes = match cached {
            Some(modes) => modes,
            None => {
                let modes = lowest_modes(
                    &model.system.stiffness,
                    &model.system.mass,
                    mode_count,
                    &LanczosOptions::default(),
                )?;
                if let Some(cache) = modes_cache {
                    cache.store(key, &modes)?;
                }
                modes
            }
        };
        let gauges = place_gauges(&config.sensor, &ring, &model, &gauge_teeth)?;
        let load_map = MovingLoadMap::new(&ring, loaded_flank)?;
        let stiffness_factor = model.factor_stiffness()?;
        let omega = |i: usize| modes.eigenvalues[i].max(0.0).sqrt();
        let damping = match ring_config.damping_model {
            DampingModel::Modal => Damping::ModalRatio {
                ratio: ring_config.damping_ratio,
            },
            DampingModel::RayleighMatched => Damping::rayleigh_matching(
                ring_config.damping_ratio,
                omega(0),
                omega(mode_count - 1).max(1.01 * omega(0)),
            ),
        };
        let method = ring_config.method;
        let projection = match method {
            TransientMethod::Direct => None,
            TransientMethod::Modal | TransientMethod::ModalStatic => Some(ModalTransient::new(
                &model,
                &modes,
                mode_count,
                &gauges,
                load_map.patterns(),
                (method == TransientMethod::ModalStatic).then_some(&stiffness_factor),
            )?),
        };
        Ok(RingSide {
            contact_geometry: RingContactGeometry::new(&train, loaded_flank),
            train,
            ring,
            model,
            modes,
            gauge_teeth,
            gauges,
            load_map,
            stiffness_factor,
            projection,
            damping,
            method,
            build_time_s: started.elapsed().as_secs_f64(),
        })
    }

    /// The ring flanks in contact with `planet` at time `time_s` at the
    /// operating point of `kinematics`, in order of increasing ring roll.
    pub fn contacts(
        &self,
        kinematics: &Kinematics,
        planet: usize,
        time_s: f64,
    ) -> Vec<RingContact> {
        self.contact_geometry.contacts(kinematics, planet, time_s)
    }

    /// Natural frequency of retained mode `index`, Hz.
    pub fn mode_frequency_hz(&self, index: usize) -> f64 {
        self.modes.eigenvalues[index].max(0.0).sqrt() / (2.0 * std::f64::consts::PI)
    }
}
