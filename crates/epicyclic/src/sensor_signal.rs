//! The simulated sensor signal of one diagnosis case: the configuration of a
//! case (class, crack depth, speed), its ring tooth-root strain from the
//! pipeline ([`crate::pipeline::Pipeline`]), resampled to the sensor's
//! sampling rate, with white sensor noise at a given SNR.
//!
//! **Noise.** The SNR is `10·log10(P_s/σ²)` with `P_s` the mean square of
//! the noise-free strain (mean included, the RMS the detection flow
//! measures) and σ the standard deviation of the added Gaussian white noise,
//! drawn by ChaCha8 from the case seed (deterministic). Because σ scales with
//! each signal's own RMS, the expected RMS ratio of two signals is the same
//! with and without noise.
//!
//! **Sampling.** The strain is computed on the pipeline's grid of
//! `steps_per_mesh_period` samples per mesh period, at least twice the
//! sensor rate. Like a data-acquisition system, the sensor first low-passes
//! it ([`epicyclic_signal::anti_alias::anti_alias_low_pass`]: flat to
//! [`ANTI_ALIAS_PASS_FRACTION`]·f_s, below −50 dB from f_s/2), so that the
//! ringing of the mesh at every contact change, which reaches well above
//! the sensor's Nyquist frequency, does not fold into the band; then it is
//! interpolated onto the sensor grid `k/f_s` by cubic Catmull–Rom
//! interpolation (exact for quadratics).

use crate::config::ring::RingCrackConfig;
use crate::config::run::GaugeSelection;
use crate::config::stiffness::{CrackConfig, CrackedGearConfig};
use crate::config::{Config, ConfigError};
use crate::noise::add_white_noise;
use crate::pipeline::{Pipeline, PipelineError};
use epicyclic_diagnosis::Condition;
use epicyclic_diagnosis::calibration::CalibrationCase;
use epicyclic_signal::anti_alias::anti_alias_low_pass;
use epicyclic_signal::resample::resample_cubic;

/// End of the anti-alias pass band as a fraction of the sensor rate (the
/// stop band starts at half the rate); 0.4 f_s is the usual pass band of a
/// data-acquisition channel.
pub const ANTI_ALIAS_PASS_FRACTION: f64 = 0.4;

/// How a case's sensor signal is simulated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SensorSettings {
    /// Sampling rate of the sensor, Hz.
    pub sampling_rate_hz: f64,
    /// 1-based ring tooth whose root-space centre carries the gauge; a ring
    /// crack is put on the fillet that opens into this root space.
    pub gauge_tooth: usize,
    /// Sensor noise, dB (`None`: no noise).
    pub snr_db: Option<f64>,
    /// Length of the signal, s.
    pub duration_s: f64,
    /// Crack angle to the tooth centreline, degrees.
    pub crack_angle_deg: f64,
}

impl Default for SensorSettings {
    /// 8192 Hz, gauge at the root of ring tooth 1, no noise, 2 s, 45° cracks.
    fn default() -> Self {
        Self {
            sampling_rate_hz: 8192.0,
            gauge_tooth: 1,
            snr_db: None,
            duration_s: 2.0,
            crack_angle_deg: 45.0,
        }
    }
}

/// Why a sensor signal could not be simulated.
#[derive(Debug, thiserror::Error)]
pub enum SensorSignalError {
    /// A setting or case value out of range.
    #[error("{field} = {value} is not allowed; expected {allowed}")]
    Invalid {
        /// The field.
        field: &'static str,
        /// Its value.
        value: String,
        /// What is allowed.
        allowed: String,
    },
    /// The base configuration lacks a section.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// The simulation itself.
    #[error(transparent)]
    Pipeline(#[from] PipelineError),
}

fn invalid(field: &'static str, value: impl ToString, allowed: &str) -> SensorSignalError {
    SensorSignalError::Invalid {
        field,
        value: value.to_string(),
        allowed: allowed.to_string(),
    }
}

impl SensorSettings {
    /// Checks every field.
    pub fn validate(&self) -> Result<(), SensorSignalError> {
        if !(self.sampling_rate_hz.is_finite() && self.sampling_rate_hz > 0.0) {
            return Err(invalid(
                "sampling_rate_hz",
                self.sampling_rate_hz,
                "a finite rate > 0 Hz",
            ));
        }
        if self.gauge_tooth == 0 {
            return Err(invalid("gauge_tooth", 0, "a 1-based ring tooth number"));
        }
        if let Some(snr) = self.snr_db
            && !snr.is_finite()
        {
            return Err(invalid("snr_db", snr, "a finite level in dB"));
        }
        if !(self.duration_s.is_finite() && self.duration_s > 0.0) {
            return Err(invalid(
                "duration_s",
                self.duration_s,
                "a finite value > 0 s",
            ));
        }
        if !(self.crack_angle_deg > 0.0 && self.crack_angle_deg < 90.0) {
            return Err(invalid(
                "crack_angle_deg",
                self.crack_angle_deg,
                "an angle in (0, 90) degrees",
            ));
        }
        Ok(())
    }
}

/// The configuration that simulates `case` on the gearbox of `base`: the
/// case's sun speed, its crack (sun: `[stiffness.crack]` on tooth 0; ring:
/// `[ring.crack]` on the left fillet of the gauged tooth — the loaded
/// flank's side for counter-clockwise planets — which opens into the gauged
/// root space after that tooth), one gauge, the signal duration, a
/// strain grid at least twice the sensor rate and no pipeline noise (the
/// noise is added by [`add_sensor_noise`]). This is the one place where a
/// case becomes a configuration.
pub fn case_config(
    base: &Config,
    case: &CalibrationCase,
    settings: &SensorSettings,
) -> Result<Config, SensorSignalError> {
    settings.validate()?;
    if !(case.speed_rpm.is_finite() && case.speed_rpm > 0.0) {
        return Err(invalid(
            "speed_rpm",
            case.speed_rpm,
            "a finite speed > 0 r/min",
        ));
    }
    if !(case.depth_m.is_finite() && case.depth_m >= 0.0) {
        return Err(invalid("depth_m", case.depth_m, "a finite depth >= 0 m"));
    }
    let mut config = base.clone();
    config.gearbox("a simulated sensor signal")?;
    let operating = config
        .operating
        .as_mut()
        .ok_or_else(|| invalid("operating", "missing", "an [operating] section"))?;
    operating.input_speed_rpm = case.speed_rpm;
    let crack_mm = case.depth_m * 1e3;
    let cracked = case.depth_m > 0.0;
    config.stiffness.crack =
        (cracked && case.class == Condition::SunCrack).then_some(CrackConfig {
            gear: CrackedGearConfig::Sun,
            tooth: 0,
            planet: 0,
            depth_mm: crack_mm,
            angle_deg: settings.crack_angle_deg,
            depth_profile_mm: None,
        });
    config.ring.crack = (cracked && case.class == Condition::RingCrack).then(|| RingCrackConfig {
        tooth: settings.gauge_tooth,
        side: "right".to_string(),
        fillet_position: 0.5,
        depth_mm: crack_mm,
        angle_deg: settings.crack_angle_deg,
    });
    config.run.gauges = GaugeSelection::Teeth(vec![settings.gauge_tooth]);
    config.run.duration_s = settings.duration_s;
    config.run.noise_rms_microstrain = 0.0;
    let (_, kinematics) =
        crate::stages::stiffness::gear_train(&config).map_err(PipelineError::from)?;
    let mesh_hz = kinematics.frequencies().mesh;
    let needed = (2.0 * settings.sampling_rate_hz / mesh_hz).ceil() as usize;
    config.run.steps_per_mesh_period = config.run.steps_per_mesh_period.max(needed);
    Ok(config)
}

/// Deviation of the sensor noise `snr_db` below the mean square of
/// `signal` (see the module documentation).
pub fn sensor_noise_sigma(signal: &[f64], snr_db: f64) -> f64 {
    let mean_square = signal.iter().map(|v| v * v).sum::<f64>() / signal.len().max(1) as f64;
    mean_square.sqrt() * 10f64.powf(-snr_db / 20.0)
}

/// Adds white Gaussian noise of deviation [`sensor_noise_sigma`] to
/// `signal`, drawn from `seed`.
pub fn add_sensor_noise(
    signal: &[f64],
    snr_db: f64,
    seed: u64,
) -> Result<Vec<f64>, SensorSignalError> {
    let sigma = sensor_noise_sigma(signal, snr_db);
    let mut noisy = signal.to_vec();
    add_white_noise([noisy.as_mut_slice()], sigma, seed)
        .ok_or_else(|| invalid("snr_db", snr_db, "a level giving a finite noise deviation"))?;
    Ok(noisy)
}

/// Noise-free strain of `case` at the gauge, anti-alias filtered and sampled
/// at the sensor rate (module docs), from
/// `pipeline` (whose ring cache serves every speed with the same ring crack).
pub fn simulate_clean_strain(
    pipeline: &mut Pipeline,
    base: &Config,
    case: &CalibrationCase,
    settings: &SensorSettings,
) -> Result<Vec<f64>, SensorSignalError> {
    clean_strain_of(pipeline, &case_config(base, case, settings)?, settings)
}

/// Noise-free strain at the gauge of a case's configuration (from
/// [`case_config`], possibly altered), anti-alias filtered and sampled at
/// the sensor rate of `settings`.
pub fn clean_strain_of(
    pipeline: &mut Pipeline,
    config: &Config,
    settings: &SensorSettings,
) -> Result<Vec<f64>, SensorSignalError> {
    let outcome = pipeline.run(config, &|_, _| {})?;
    let run = &outcome.strain;
    let strain = run
        .strain
        .first()
        .filter(|s| s.len() >= 2)
        .ok_or_else(|| invalid("run.gauges", "no strain history", "one gauge"))?;
    let start_s = run.time_s[0];
    let step_s = run.time_s[1] - run.time_s[0];
    let rate_hz = settings.sampling_rate_hz;
    let band_limited = anti_alias_low_pass(
        strain,
        1.0 / step_s,
        ANTI_ALIAS_PASS_FRACTION * rate_hz,
        0.5 * rate_hz,
    )
    .map_err(|e| invalid("sampling_rate_hz", rate_hz, &e.to_string()))?;
    let count = (settings.duration_s * rate_hz).floor() as usize;
    Ok(resample_cubic(
        &band_limited,
        start_s,
        step_s,
        rate_hz,
        count,
    ))
}

/// The sensor signal of `case` on the gearbox of `config`: noise-free strain
/// plus sensor noise at `settings.snr_db` seeded with `case.seed`; returns
/// the samples and the sampling rate, Hz.
pub fn simulate_sensor_signal(
    config: &Config,
    case: &CalibrationCase,
    settings: &SensorSettings,
) -> Result<(Vec<f64>, f64), SensorSignalError> {
    let mut pipeline = Pipeline::default();
    let clean = simulate_clean_strain(&mut pipeline, config, case, settings)?;
    let signal = match settings.snr_db {
        Some(snr) => add_sensor_noise(&clean, snr, case.seed)?,
        None => clean,
    };
    Ok((signal, settings.sampling_rate_hz))
}
