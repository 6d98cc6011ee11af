//! Every simulation the report needs, each through the existing stages:
//! mesh stiffness tables (stiffness stage), the healthy / shallow / deep
//! sun-crack mesh forces (dynamics stage), and the root strain of every case
//! through one [`Pipeline`], so the healthy ring model is built once for the
//! healthy and sun-crack cases.

use super::cases::{
    CrackCase, DEEP_CRACK_MM, EXPERIMENT_PRESET, PRESET, ReproduceSettings, SHALLOW_CRACK_MM,
    case_config, preset_config,
};
use super::error::ReproduceError;
use epicyclic::config::Config;
use epicyclic::pipeline::dynamics::{DynamicsRun, compute as compute_dynamics};
use epicyclic::pipeline::stiffness::{StiffnessRun, compute as compute_stiffness};
use epicyclic::pipeline::{Pipeline, StageTimings, StrainRun};
use epicyclic_gear::{Frequencies, Kinematics, PlanetaryTrain};
use serde::Serialize;
use std::time::Instant;

/// Wall time of one step of the reproduction.
#[derive(Debug, Clone, Serialize)]
pub struct StepTiming {
    /// What was done.
    pub step: String,
    /// Wall time, s.
    pub seconds: f64,
    /// The pipeline's stage split for a root-strain case (zeros for cached stages).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stages: Option<StageTimings>,
}

impl StepTiming {
    /// The stiffness, dynamics, ring-modes and response times as table
    /// cells (s, two decimals), or dashes for a step that is not a pipeline run.
    pub fn stage_cells(&self) -> [String; 4] {
        self.stages
            .map_or(std::array::from_fn(|_| "—".to_string()), |s| {
                [s.stiffness, s.dynamics, s.ring_modes, s.response].map(|v| format!("{v:.2}"))
            })
    }
}

/// Root strain of one case.
#[derive(Debug, Clone)]
pub struct StrainCase {
    /// The crack of the case.
    pub case: CrackCase,
    /// Strain histories at the studied teeth.
    pub strain: StrainRun,
}

impl StrainCase {
    /// Strain history at 1-based ring tooth `tooth`, or an error naming the case.
    pub fn at_tooth(&self, tooth: usize) -> Result<&[f64], ReproduceError> {
        self.strain
            .gauge_teeth
            .iter()
            .position(|&t| t == tooth)
            .map(|g| self.strain.strain[g].as_slice())
            .ok_or_else(|| ReproduceError::Record {
                what: format!("root strain of case {:?}", self.case),
                problem: format!(
                    "no gauge at ring tooth {tooth} (gauged teeth {:?})",
                    self.strain.gauge_teeth
                ),
            })
    }

    /// Sampling rate of the strain history, Hz.
    pub fn sampling_rate_hz(&self) -> f64 {
        self.strain.sampling_rate_hz()
    }
}

/// What the simulations produced.
#[derive(Debug, Clone)]
pub struct Simulations {
    /// The 600 r/min configuration (healthy, with the report's run length).
    pub config: Config,
    /// The experimental-condition configuration.
    pub experiment_config: Config,
    /// The gear train.
    pub train: PlanetaryTrain,
    /// Characteristic frequencies at 600 r/min.
    pub frequencies: Frequencies,
    /// Stiffness tables with the shallow and the deep sun crack (each holds the healthy tables too).
    pub sun_stiffness: [StiffnessRun; 2],
    /// Stiffness tables with the shallow and the deep ring crack.
    pub ring_stiffness: [StiffnessRun; 2],
    /// Lumped dynamics: healthy, shallow and deep sun crack.
    pub dynamics: DynamicsRun,
    /// Root strain: healthy, sun shallow, sun deep, ring shallow, ring deep.
    pub strain: Vec<StrainCase>,
    /// Root strain at the experimental operating point (healthy).
    pub experiment: StrainCase,
    /// Free DOFs of the healthy ring model.
    pub ring_dof: usize,
    /// Ring modes retained.
    pub ring_modes: usize,
    /// Ring supports.
    pub ring_supports: usize,
    /// Ring rim thickness, m.
    pub ring_rim_thickness_m: f64,
    /// Wall time of each step.
    pub timings: Vec<StepTiming>,
}

/// The five 600 r/min cases in the order of [`Simulations::strain`].
pub const STRAIN_CASES: [CrackCase; 5] = [
    CrackCase::Healthy,
    CrackCase::Sun {
        depth_mm: SHALLOW_CRACK_MM,
    },
    CrackCase::Sun {
        depth_mm: DEEP_CRACK_MM,
    },
    CrackCase::Ring {
        depth_mm: SHALLOW_CRACK_MM,
    },
    CrackCase::Ring {
        depth_mm: DEEP_CRACK_MM,
    },
];

fn timed<T, E>(
    timings: &mut Vec<StepTiming>,
    step: String,
    work: impl FnOnce() -> Result<T, E>,
) -> Result<T, E> {
    let started = Instant::now();
    let value = work()?;
    timings.push(StepTiming {
        step,
        seconds: started.elapsed().as_secs_f64(),
        stages: None,
    });
    Ok(value)
}

/// The gear train of `config` and its kinematics at the operating point.
pub fn train_and_kinematics(
    config: &Config,
) -> Result<(PlanetaryTrain, Kinematics), epicyclic::Error> {
    let gearbox = config.gearbox("the reproduction")?;
    epicyclic::model::gear_train(gearbox, config.operating("the reproduction")?)
}

/// Sets the simulated time of `config` (which has an `[operating]` section).
fn set_duration_s(config: &mut Config, duration_s: f64) {
    if let Some(operating) = config.operating.as_mut() {
        operating.duration_s = duration_s;
    }
}

fn case_name(case: CrackCase) -> String {
    match case {
        CrackCase::Healthy => "healthy".to_string(),
        CrackCase::Sun { depth_mm } => format!("sun crack {depth_mm} mm"),
        CrackCase::Ring { depth_mm } => format!("ring crack {depth_mm} mm"),
    }
}

/// Runs every simulation of the report with `settings`; `announce` is told
/// each step before it starts, `progress(done, total)` follows each ring response.
pub fn simulate(
    settings: &ReproduceSettings,
    announce: &dyn Fn(&str),
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Simulations, ReproduceError> {
    let mut timings = Vec::new();
    let mut config = preset_config(PRESET, settings)?;
    let (train, kinematics) = train_and_kinematics(&config)?;
    let frequencies = kinematics.frequencies();
    set_duration_s(
        &mut config,
        settings.fault_cycles / frequencies.sun_fault_per_planet,
    );
    config.validate()?;

    announce("mesh stiffness tables");
    let mut stiffness = |case: CrackCase| -> Result<StiffnessRun, ReproduceError> {
        let c = case_config(&config, case)?;
        timed(
            &mut timings,
            format!("stiffness, {}", case_name(case)),
            || compute_stiffness(&c),
        )
        .map_err(ReproduceError::from)
    };
    let sun_stiffness = [stiffness(STRAIN_CASES[1])?, stiffness(STRAIN_CASES[2])?];
    let ring_stiffness = [stiffness(STRAIN_CASES[3])?, stiffness(STRAIN_CASES[4])?];

    announce("lumped dynamics, healthy / shallow / deep sun crack");
    let deep_sun = case_config(&config, STRAIN_CASES[2])?;
    let dynamics = timed(
        &mut timings,
        "dynamics, healthy + sun crack 2 and 4 mm".to_string(),
        || compute_dynamics(&deep_sun),
    )?;

    let mut pipeline = Pipeline::default();
    let mut run_case = |config: &Config, case: CrackCase, label: String| {
        announce(&format!("root strain, {label}"));
        let started = Instant::now();
        let outcome = pipeline.run(config, progress)?;
        timings.push(StepTiming {
            step: format!("root strain, {label}"),
            seconds: started.elapsed().as_secs_f64(),
            stages: Some(outcome.timings),
        });
        Ok::<_, ReproduceError>((
            StrainCase {
                case,
                strain: outcome.strain,
            },
            outcome.ring,
        ))
    };
    let mut strain = Vec::new();
    let mut ring_facts = None;
    for case in STRAIN_CASES {
        let (result, ring) = run_case(&case_config(&config, case)?, case, case_name(case))?;
        if case == CrackCase::Healthy {
            ring_facts = Some((ring.model.dof_count(), ring.modes.eigenvalues.len()));
        }
        strain.push(result);
    }
    let mut experiment_config = preset_config(EXPERIMENT_PRESET, settings)?;
    let (_, experiment_kinematics) = train_and_kinematics(&experiment_config)?;
    set_duration_s(
        &mut experiment_config,
        settings.experiment_planet_passes / experiment_kinematics.frequencies().planet_pass,
    );
    experiment_config.validate()?;
    let (experiment, _) = run_case(
        &experiment_config,
        CrackCase::Healthy,
        "experimental condition, healthy".to_string(),
    )?;
    let (ring_dof, ring_modes) = ring_facts.unwrap_or((0, 0));
    let ring_supports = config.ring.support_count;
    let ring_rim_thickness_m = config.ring.rim_thickness_mm * 1e-3;
    Ok(Simulations {
        config,
        experiment_config,
        train,
        frequencies,
        sun_stiffness,
        ring_stiffness,
        dynamics,
        strain,
        experiment,
        ring_dof,
        ring_modes,
        ring_supports,
        ring_rim_thickness_m,
        timings,
    })
}
