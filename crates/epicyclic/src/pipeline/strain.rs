//! Ring tooth-root strain under the moving planet loads: the planets roll
//! round the ring at the carrier speed relative to the ring, each pushing on
//! the one or two ring flanks in contact (see
//! [`epicyclic_ring::moving_load`]) with its ring–planet mesh force; the
//! load history is solved by the configured transient method and optional
//! white sensor noise is added.
//!
//! Load sharing between the pairs in contact: in proportion to the pair
//! stiffnesses ([`super::sharing`]).

use super::forces::RingMeshForces;
use super::ring_side::RingSide;
use super::sharing::LoadSharing;
use crate::config::Config;
use crate::error::Error;
use crate::model::carrier_relative_to_ring_rad_s;
use crate::sensor::noise::add_white_noise;
use epicyclic_gear::Kinematics;
use epicyclic_ring::transient::{
    DirectNewmark, GeneralizedAlpha, InitialCondition, LoadHistory, TransientMethod,
};

/// Strain histories at the gauges.
#[derive(Debug, Clone, PartialEq)]
pub struct StrainRun {
    /// Sample times, s.
    pub time_s: Vec<f64>,
    /// `strain[gauge][k]`, dimensionless.
    pub strain: Vec<Vec<f64>>,
    /// 1-based tooth number of each gauge.
    pub gauge_teeth: Vec<usize>,
    /// Mesh period, s.
    pub mesh_period_s: f64,
    /// Planet-pass period at a ring point, s.
    pub planet_pass_period_s: f64,
}

impl StrainRun {
    /// Sampling rate of the strain history, Hz (one over its time step; 0
    /// for fewer than two samples).
    pub fn sampling_rate_hz(&self) -> f64 {
        match self.time_s.as_slice() {
            [t0, t1, ..] if t1 > t0 => 1.0 / (t1 - t0),
            _ => 0.0,
        }
    }
}

/// Largest memory the response of one run may take (the strain histories
/// and the load history), bytes: a run that would need more is refused
/// before anything is built, rather than aborting on an allocation.
pub const MAX_RESPONSE_BYTES: f64 = 4.0 * 1024.0 * 1024.0 * 1024.0;

/// Bytes of the response per time sample: 8 per gauge for the strain and,
/// for the load history, up to two flanks in contact per planet, each
/// spread over a few load patterns of 16 bytes.
fn response_bytes_per_sample(gauges: usize, planets: usize) -> f64 {
    (8 * gauges + 64 * planets) as f64
}

/// Mesh period and the time step of the strain history of `config`
/// (`ring.steps_per_mesh_period` steps per mesh period), after checking
/// that `operating.duration_s` covers at least one mesh period and that
/// the response fits in [`MAX_RESPONSE_BYTES`].
pub fn time_grid(kinematics: &Kinematics, config: &Config) -> Result<(f64, f64), Error> {
    let mesh_hz = kinematics.frequencies().mesh;
    if !(mesh_hz.is_finite() && mesh_hz > 0.0) {
        return Err(Error::invalid(
            "operating.input_speed_rpm",
            format!("{mesh_hz} Hz mesh frequency"),
            "the carrier must turn relative to the ring",
        ));
    }
    let mesh_period_s = 1.0 / mesh_hz;
    let duration_s = config.duration_s();
    if duration_s.is_nan() || duration_s < mesh_period_s {
        return Err(Error::invalid(
            "operating.duration_s",
            format!("{duration_s} s"),
            format!("must be at least one mesh period ({mesh_period_s:.6} s)"),
        ));
    }
    let time_step_s = mesh_period_s / config.ring.steps_per_mesh_period as f64;
    let gearbox = config.gearbox("the end-to-end run")?;
    let gauges = config
        .sensor
        .gauges
        .teeth(gearbox.ring.teeth as usize)
        .len();
    let samples = (duration_s / time_step_s).floor() + 1.0;
    let bytes = samples * response_bytes_per_sample(gauges, gearbox.planets as usize);
    if bytes > MAX_RESPONSE_BYTES {
        return Err(Error::invalid(
            "operating.duration_s",
            format!("{duration_s} s"),
            format!(
                "{samples:.0} response samples × {gauges} gauges need about {:.1} GiB, more \
                 than the {:.0} GiB a run may take: shorten the run, gauge fewer teeth \
                 (sensor.gauges) or take fewer steps per mesh period \
                 (ring.steps_per_mesh_period)",
                bytes / 1024f64.powi(3),
                MAX_RESPONSE_BYTES / 1024f64.powi(3)
            ),
        ));
    }
    Ok((mesh_period_s, time_step_s))
}

/// The pattern amplitudes of the planet loads at t_n = n·Δt over
/// `duration_s`, the planets placed by `kinematics`, each planet's force
/// split over its pairs by `sharing`.
pub fn load_history(
    setup: &RingSide,
    kinematics: &Kinematics,
    forces: &RingMeshForces,
    sharing: &LoadSharing,
    duration_s: f64,
    time_step_s: f64,
) -> Result<LoadHistory, Error> {
    let planets = setup.train.planets();
    if forces.force_n.len() != planets {
        return Err(Error::invalid(
            "ring mesh forces",
            format!("{} planets", forces.force_n.len()),
            format!("one force history per planet ({planets})"),
        ));
    }
    let instants = (duration_s / time_step_s).floor() as usize + 1;
    let mut amplitudes = Vec::with_capacity(instants);
    for n in 0..instants {
        // planet positions on the absolute time of the force histories, so
        // the mesh phase of a cracked tooth and the planet position agree
        let absolute_s = forces.start_time_s + n as f64 * time_step_s;
        let mut step = Vec::new();
        for p in 0..planets {
            let contacts = setup.contacts(kinematics, p, absolute_s);
            let force = forces.at(p, absolute_s);
            for c in sharing.shares(p, absolute_s, &contacts) {
                setup.load_map.add_contact_force(
                    &setup.ring,
                    c.contact.tooth,
                    c.contact.ring_roll_m,
                    c.share * force,
                    &mut step,
                )?;
            }
        }
        amplitudes.push(step);
    }
    Ok(LoadHistory {
        time_step_s,
        pattern_count: setup.load_map.patterns().len(),
        amplitudes,
    })
}

/// Root strain at every gauge of `setup` at the operating point of
/// `kinematics` under `forces` shared by `sharing`, over
/// `operating.duration_s` with the `[ring]` transient settings and the
/// `[sensor]` noise of `config`. `progress(done, total)` reports the
/// response stage.
pub fn root_strain(
    setup: &RingSide,
    kinematics: &Kinematics,
    forces: &RingMeshForces,
    sharing: &LoadSharing,
    config: &Config,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<StrainRun, Error> {
    let (mesh_period_s, time_step_s) = time_grid(kinematics, config)?;
    let history = load_history(
        setup,
        kinematics,
        forces,
        sharing,
        config.duration_s(),
        time_step_s,
    )?;
    let initial = InitialCondition::StaticEquilibrium;
    let scheme = GeneralizedAlpha::from_spectral_radius(config.ring.spectral_radius_at_infinity)?;
    let mut strain = match (&setup.projection, setup.method) {
        (Some(projection), TransientMethod::Modal | TransientMethod::ModalStatic) => {
            projection.solve(&history, &setup.damping, scheme, initial, progress)?
        }
        _ => DirectNewmark::new(&setup.model, &setup.damping, time_step_s, scheme)?.solve(
            &setup.model,
            &setup.gauges,
            setup.load_map.patterns(),
            &history,
            initial,
            progress,
        )?,
    };
    let sensor = &config.sensor;
    if sensor.noise_rms_microstrain > 0.0 {
        let rows = strain.strain.iter_mut().map(Vec::as_mut_slice);
        add_white_noise(rows, sensor.noise_rms_microstrain * 1e-6, sensor.noise_seed).ok_or_else(
            || {
                Error::invalid(
                    "sensor.noise_rms_microstrain",
                    sensor.noise_rms_microstrain,
                    "must be finite and >= 0",
                )
            },
        )?;
    }
    let planets = setup.train.planets() as f64;
    let relative_speed = carrier_relative_to_ring_rad_s(kinematics).abs();
    Ok(StrainRun {
        time_s: strain.time_s,
        strain: strain.strain,
        gauge_teeth: setup.gauge_teeth.clone(),
        mesh_period_s,
        planet_pass_period_s: 2.0 * std::f64::consts::PI / (planets * relative_speed),
    })
}
