//! Speeds of a 2K-H planetary train (sun, planets on a carrier, ring) from
//! the Willis equation, and the base frequencies a ring-mounted sensor sees.
//!
//! Willis (fundamental law of the epicyclic train, e.g. Müller 1982,
//! *Epicyclic Drive Trains*, §2): seen from the carrier the train is an
//! ordinary one, so `(n_s − n_c)/(n_r − n_c) = −Z_r/Z_s`, i.e.
//! `n_c = (Z_s·n_s + Z_r·n_r)/(Z_s + Z_r)`.

use crate::error::{DiagnosisError, check_positive};
use serde::{Deserialize, Serialize};

/// Tooth numbers and planet count of a 2K-H planetary train.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct PlanetaryTrain {
    /// Teeth of the sun, `Z_s`.
    pub sun_teeth: u32,
    /// Teeth of each planet, `Z_p`.
    pub planet_teeth: u32,
    /// Teeth of the (internal) ring, `Z_r`.
    pub ring_teeth: u32,
    /// Number of planets, `N`.
    pub planets: u32,
}

/// Rotational speeds of the three central members, r/min (same sign =
/// same sense).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TrainSpeeds {
    /// Sun speed `n_s`, r/min.
    pub sun_rpm: f64,
    /// Ring speed `n_r`, r/min.
    pub ring_rpm: f64,
    /// Carrier speed `n_c`, r/min.
    pub carrier_rpm: f64,
}

impl PlanetaryTrain {
    /// A train with the given tooth numbers; each gear needs at least 3
    /// teeth, the ring more teeth than the sun, and at least one planet.
    pub fn new(
        sun_teeth: u32,
        planet_teeth: u32,
        ring_teeth: u32,
        planets: u32,
    ) -> Result<Self, DiagnosisError> {
        for (field, teeth) in [
            ("sun_teeth", sun_teeth),
            ("planet_teeth", planet_teeth),
            ("ring_teeth", ring_teeth),
        ] {
            if teeth < 3 {
                return Err(DiagnosisError::out_of_range(
                    field,
                    teeth,
                    "at least 3 teeth",
                ));
            }
        }
        if ring_teeth <= sun_teeth {
            return Err(DiagnosisError::out_of_range(
                "ring_teeth",
                ring_teeth,
                format!("more teeth than the sun ({sun_teeth})"),
            ));
        }
        if planets == 0 {
            return Err(DiagnosisError::out_of_range(
                "planets",
                0,
                "at least 1 planet",
            ));
        }
        Ok(Self {
            sun_teeth,
            planet_teeth,
            ring_teeth,
            planets,
        })
    }

    /// Speeds with the sun driven at `sun_rpm` (> 0) and the ring at
    /// `ring_rpm` (0 for the usual fixed ring), carrier from Willis:
    /// `n_c = (Z_s·n_s + Z_r·n_r)/(Z_s + Z_r)`.
    pub fn speeds(&self, sun_rpm: f64, ring_rpm: f64) -> Result<TrainSpeeds, DiagnosisError> {
        check_positive("sun_speed_rpm", sun_rpm)?;
        if !ring_rpm.is_finite() {
            return Err(DiagnosisError::out_of_range(
                "ring_speed_rpm",
                ring_rpm,
                "a finite speed (0 for a fixed ring)",
            ));
        }
        let zs = f64::from(self.sun_teeth);
        let zr = f64::from(self.ring_teeth);
        let carrier_rpm = (zs * sun_rpm + zr * ring_rpm) / (zs + zr);
        if carrier_rpm == ring_rpm {
            return Err(DiagnosisError::out_of_range(
                "ring_speed_rpm",
                ring_rpm,
                "a speed different from the sun's (else nothing meshes)",
            ));
        }
        Ok(TrainSpeeds {
            sun_rpm,
            ring_rpm,
            carrier_rpm,
        })
    }

    /// Speeds with the ring fixed and the sun driven at `sun_rpm`.
    pub fn speeds_fixed_ring(&self, sun_rpm: f64) -> Result<TrainSpeeds, DiagnosisError> {
        self.speeds(sun_rpm, 0.0)
    }

    /// Planet passes in one sun-fault cycle at a ring sensor: the smallest
    /// time in which the sun turns a whole number of times relative to the
    /// ring and a whole number of planets pass the sensor, `b` of
    /// `f_s/f_pp = (Z_s + Z_r)/(N·Z_s) = a/b` in lowest terms (Willis; the
    /// seed paper's Eq. 9 cycle, 7 passes for wind-testbench). With equally
    /// spaced planets meshing in phase, the change a cracked sun tooth makes
    /// at the sensor repeats with it.
    pub fn sun_fault_cycle_planet_passes(&self) -> u32 {
        let passes = self.planets * self.sun_teeth;
        passes / gcd(self.sun_teeth + self.ring_teeth, passes)
    }

    /// Sun teeth whose cracks give different waveforms at a ring sensor:
    /// shifting a record by one planet pass moves the cracked tooth by
    /// `Z_s·a/b` teeth (mod Z_s) with the planets relabelled, so the cracks
    /// of one class are the same waveform `b` passes apart, and there are
    /// `Z_s/b` classes (teeth 0 … Z_s/b − 1 stand for them). Exact when the
    /// planets are equally spaced and mesh in phase (Z_s and Z_r multiples
    /// of N).
    pub fn sun_crack_classes(&self) -> u32 {
        (self.sun_teeth / self.sun_fault_cycle_planet_passes()).max(1)
    }
}

/// Base frequencies of a running train as seen by a sensor on the ring, Hz.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BaseFrequencies {
    /// Carrier rotation relative to the ring, `f_c = |n_c − n_r|/60`.
    pub carrier_hz: f64,
    /// Tooth-mesh frequency, `f_m = Z_r·f_c = Z_s·|n_s − n_c|/60`.
    pub mesh_hz: f64,
    /// Planet-pass frequency at a point of the ring, `N·f_c`.
    pub planet_pass_hz: f64,
    /// Sun rotation relative to the carrier, `f_gs = |n_s − n_c|/60 = f_m/Z_s`
    /// (seed paper, Eq. 7): a sun tooth meets the same planet once per period.
    pub sun_fault_hz: f64,
    /// Planet rotation relative to the carrier, `f_m/Z_p`: a planet tooth
    /// meets the ring (and, on its other flank, the sun) once per period.
    pub planet_fault_hz: f64,
    /// Sun rotation relative to the ring (the sensor), `|n_s − n_r|/60`:
    /// a sun tooth points at the sensor once per period.
    pub sun_at_sensor_hz: f64,
}

impl BaseFrequencies {
    /// Frequencies of `train` running at `speeds`.
    pub fn new(train: &PlanetaryTrain, speeds: &TrainSpeeds) -> Self {
        let carrier_hz = (speeds.carrier_rpm - speeds.ring_rpm).abs() / 60.0;
        let mesh_hz = f64::from(train.ring_teeth) * carrier_hz;
        Self {
            carrier_hz,
            mesh_hz,
            planet_pass_hz: f64::from(train.planets) * carrier_hz,
            sun_fault_hz: (speeds.sun_rpm - speeds.carrier_rpm).abs() / 60.0,
            planet_fault_hz: mesh_hz / f64::from(train.planet_teeth),
            sun_at_sensor_hz: (speeds.sun_rpm - speeds.ring_rpm).abs() / 60.0,
        }
    }
}

/// The sun input speed from an optional user value: missing, non-finite or
/// non-positive speeds are errors naming `field`.
pub fn require_speed_rpm(field: &str, speed_rpm: Option<f64>) -> Result<f64, DiagnosisError> {
    let speed = speed_rpm.ok_or_else(|| DiagnosisError::SpeedMissing {
        field: field.to_string(),
    })?;
    check_positive(field, speed)?;
    Ok(speed)
}

fn gcd(a: u32, b: u32) -> u32 {
    if b == 0 { a } else { gcd(b, a % b) }
}
