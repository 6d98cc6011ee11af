//! The simulated templates of the model-based sun-crack test
//! ([`epicyclic_diagnosis::sun_template`]) for a gearbox at one speed: the
//! healthy strain at the gauge, the strain with the deepest calibrated sun
//! crack on one tooth of every crack class, and class-0 cracks of the other
//! calibrated depths for the amplitude-versus-depth curve, each over one
//! sun-fault cycle.

use super::CalibrateError;
use crate::config::Config;
use crate::pipeline::Pipeline;
use crate::sensor_signal::{SensorSettings, case_config, clean_strain_of};
use epicyclic_diagnosis::calibration::{Calibration, CalibrationCase};
use epicyclic_diagnosis::sun_template::{SunCrackTemplates, SunTemplateEvidence};
use epicyclic_diagnosis::{BaseFrequencies, Condition, PlanetaryTrain};

/// Templates for `base`'s gearbox (the train `train`) at `speed_rpm`, with
/// the sensor of `sensor` (its rate, gauge and crack angle; its duration is
/// replaced by one fault cycle and a planet pass), for the calibrated crack
/// `depths_m` (the deepest makes the templates).
pub fn simulate_sun_crack_templates(
    pipeline: &mut Pipeline,
    base: &Config,
    train: &PlanetaryTrain,
    speed_rpm: f64,
    sensor: &SensorSettings,
    depths_m: &[f64],
) -> Result<SunCrackTemplates, CalibrateError> {
    let deepest = depths_m
        .iter()
        .copied()
        .filter(|d| d.is_finite() && *d > 0.0)
        .fold(0.0, f64::max);
    if deepest <= 0.0 {
        return Err(CalibrateError::Invalid {
            field: "crack_depths_m",
            value: format!("{depths_m:?}"),
            allowed: "at least one calibrated crack depth > 0 m".to_string(),
        });
    }
    let base_hz = BaseFrequencies::new(train, &train.speeds_fixed_ring(speed_rpm)?);
    let cycle_passes = train.sun_fault_cycle_planet_passes() as usize;
    let settings = SensorSettings {
        duration_s: (2.0 * cycle_passes as f64 + 1.0) / base_hz.planet_pass_hz,
        snr_db: None,
        ..*sensor
    };
    let case = |class, depth_m| CalibrationCase {
        class,
        depth_m,
        speed_rpm,
        seed: 0,
    };
    let mut strain_with_crack_on =
        |tooth: usize, depth_m: f64| -> Result<Vec<f64>, CalibrateError> {
            let mut config = case_config(base, &case(Condition::SunCrack, depth_m), &settings)?;
            if let Some(crack) = config.stiffness.crack.as_mut() {
                crack.tooth = tooth;
            }
            Ok(clean_strain_of(pipeline, &config, &settings)?)
        };
    let classes = train.sun_crack_classes() as usize;
    let cracked = (0..classes)
        .map(|tooth| strain_with_crack_on(tooth, deepest))
        .collect::<Result<Vec<_>, _>>()?;
    let graded = depths_m
        .iter()
        .filter(|&&d| d > 0.0 && d < deepest)
        .map(|&d| Ok((d, strain_with_crack_on(0, d)?)))
        .collect::<Result<Vec<_>, CalibrateError>>()?;
    let healthy = clean_strain_of(
        pipeline,
        &case_config(base, &case(Condition::Healthy, 0.0), &settings)?,
        &settings,
    )?;
    Ok(SunCrackTemplates::from_simulation(
        &healthy,
        &cracked,
        &graded,
        deepest,
        sensor.sampling_rate_hz,
        base_hz.planet_pass_hz,
        cycle_passes,
        train.planets as usize,
    )?)
}

/// The model-based sun-crack test of `signal` (sampled at
/// `sensor.sampling_rate_hz`, gauge and crack angle of `sensor`) at
/// `speed_rpm`: the templates simulated for `config`'s gearbox at the
/// calibration's crack depths, then the test at the calibration's
/// false-alarm probability.
pub fn model_sun_test(
    pipeline: &mut Pipeline,
    config: &Config,
    calibration: &Calibration,
    speed_rpm: f64,
    sensor: &SensorSettings,
    signal: &[f64],
) -> Result<SunTemplateEvidence, CalibrateError> {
    let train = calibration.fingerprint.train;
    let templates = simulate_sun_crack_templates(
        pipeline,
        config,
        &train,
        speed_rpm,
        sensor,
        &calibration.crack_depths_m,
    )?;
    let base_hz = BaseFrequencies::new(&train, &train.speeds_fixed_ring(speed_rpm)?);
    Ok(templates.evidence(
        signal,
        sensor.sampling_rate_hz,
        base_hz.planet_pass_hz,
        calibration.thresholds.sun_template_false_alarm,
    )?)
}
