//! The `[dynamics]` section of the configuration: the parameters of the
//! lumped translational–torsional model (Lin & Parker 1999) that the gear
//! geometry does not give — masses, inertias `I/r²`, bearing and support
//! stiffnesses, damping — the contact law and the time grid. For a purely
//! lumped configuration (no `[gearbox]`) the `[dynamics.lumped]` table gives
//! the geometry and the constant mesh stiffness explicitly.
//!
//! The defaults are the documented engineering values of the
//! `wind-testbench` preset (steel gears, 30 mm face width).

use super::problem::{Checks, Problem};
use serde::{Deserialize, Serialize};

/// How the mesh springs transmit force.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ContactConfig {
    /// Springs also act in tension (Lin & Parker's linear model).
    Linear,
    /// Force only in compression; back-flank contact after `backlash_um`.
    Unilateral,
}

/// Explicit lumped geometry and constant mesh stiffness (`[dynamics.lumped]`),
/// for configurations without gear geometry such as `lin-parker-1999`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LumpedGeometryConfig {
    /// Number of equally spaced planets, 1 to 32 (as `gearbox.planets`).
    pub planets: u32,
    /// Sun–planet operating pressure angle, degrees.
    pub sun_pressure_angle_deg: f64,
    /// Ring–planet operating pressure angle, degrees.
    pub ring_pressure_angle_deg: f64,
    /// Sun base radius, mm (converts torque to force).
    pub sun_base_radius_mm: f64,
    /// Ring base radius, mm.
    pub ring_base_radius_mm: f64,
    /// Carrier radius (centre distance), mm.
    pub carrier_radius_mm: f64,
    /// Constant sun–planet mesh stiffness, N/m.
    pub sun_planet_mesh_n_per_m: f64,
    /// Constant ring–planet mesh stiffness, N/m.
    pub ring_planet_mesh_n_per_m: f64,
}

fn default_carrier_mass_kg() -> f64 {
    8.0
}
fn default_carrier_inertia_over_radius_sq_kg() -> f64 {
    6.3
}
fn default_ring_mass_kg() -> f64 {
    10.0
}
fn default_ring_inertia_over_radius_sq_kg() -> f64 {
    12.5
}
fn default_sun_mass_kg() -> f64 {
    2.94
}
fn default_sun_inertia_over_radius_sq_kg() -> f64 {
    1.66
}
fn default_planet_mass_kg() -> f64 {
    4.85
}
fn default_planet_inertia_over_radius_sq_kg() -> f64 {
    2.75
}
fn default_carrier_bearing_n_per_m() -> f64 {
    5e8
}
fn default_ring_support_n_per_m() -> f64 {
    1e9
}
fn default_sun_bearing_n_per_m() -> f64 {
    1e8
}
fn default_planet_bearing_n_per_m() -> f64 {
    5e8
}
fn default_carrier_torsional_n_per_m() -> f64 {
    1e7
}
fn default_ring_torsional_n_per_m() -> f64 {
    1e9
}
fn default_mesh_damping_ratio() -> f64 {
    0.05
}
fn default_support_damping_ratio() -> f64 {
    0.02
}
fn default_contact() -> ContactConfig {
    ContactConfig::Unilateral
}
fn default_steps_per_mesh_period() -> usize {
    960
}
fn default_settle_time_s() -> f64 {
    0.05
}
fn default_output_stride() -> usize {
    20
}

/// Lumped-parameter dynamics: masses, inertias `I/r²`, bearing and support
/// stiffnesses, torsional supports, damping, gyroscopic switch, contact law,
/// time grid (Lin & Parker 1999, J. Vib. Acoust. 121:316). Torsional
/// stiffnesses are given on `u = rθ`, i.e. `k_θ / r²` in N/m.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DynamicsConfig {
    /// Carrier mass, kg.
    #[serde(default = "default_carrier_mass_kg")]
    pub carrier_mass_kg: f64,
    /// Carrier `I/r²` with `r` the carrier radius, kg.
    #[serde(default = "default_carrier_inertia_over_radius_sq_kg")]
    pub carrier_inertia_over_radius_sq_kg: f64,
    /// Ring mass, kg.
    #[serde(default = "default_ring_mass_kg")]
    pub ring_mass_kg: f64,
    /// Ring `I/r_b²`, kg.
    #[serde(default = "default_ring_inertia_over_radius_sq_kg")]
    pub ring_inertia_over_radius_sq_kg: f64,
    /// Sun mass, kg.
    #[serde(default = "default_sun_mass_kg")]
    pub sun_mass_kg: f64,
    /// Sun `I/r_b²`, kg.
    #[serde(default = "default_sun_inertia_over_radius_sq_kg")]
    pub sun_inertia_over_radius_sq_kg: f64,
    /// Mass of each planet, kg.
    #[serde(default = "default_planet_mass_kg")]
    pub planet_mass_kg: f64,
    /// `I/r_b²` of each planet, kg.
    #[serde(default = "default_planet_inertia_over_radius_sq_kg")]
    pub planet_inertia_over_radius_sq_kg: f64,
    /// Carrier bearing stiffness (x and y), N/m.
    #[serde(default = "default_carrier_bearing_n_per_m")]
    pub carrier_bearing_n_per_m: f64,
    /// Ring translational support stiffness (x and y), N/m.
    #[serde(default = "default_ring_support_n_per_m")]
    pub ring_support_n_per_m: f64,
    /// Sun bearing stiffness (x and y), N/m.
    #[serde(default = "default_sun_bearing_n_per_m")]
    pub sun_bearing_n_per_m: f64,
    /// Planet bearing stiffness (radial and tangential), N/m.
    #[serde(default = "default_planet_bearing_n_per_m")]
    pub planet_bearing_n_per_m: f64,
    /// Carrier torsional support (output shaft) `k_θ/r_c²`, N/m.
    #[serde(default = "default_carrier_torsional_n_per_m")]
    pub carrier_torsional_n_per_m: f64,
    /// Ring torsional support `k_θ/r_b²`, N/m.
    #[serde(default = "default_ring_torsional_n_per_m")]
    pub ring_torsional_n_per_m: f64,
    /// Sun torsional support (input shaft) `k_θ/r_b²`, N/m; 0 = torque-driven.
    #[serde(default)]
    pub sun_torsional_n_per_m: f64,
    /// Viscous damping ratio of each mesh, in [0, 1).
    #[serde(default = "default_mesh_damping_ratio")]
    pub mesh_damping_ratio: f64,
    /// Viscous damping ratio of each support and bearing, in [0, 1).
    #[serde(default = "default_support_damping_ratio")]
    pub support_damping_ratio: f64,
    /// Include the gyroscopic and centripetal terms of the rotating carrier.
    #[serde(default)]
    pub gyroscopic: bool,
    /// Mesh contact law: `linear` or `unilateral`.
    #[serde(default = "default_contact")]
    pub contact: ContactConfig,
    /// Backlash along the line of action for the back flanks, µm; absent =
    /// the back flanks never touch.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub backlash_um: Option<f64>,
    /// Time step, s; absent = mesh period / `steps_per_mesh_period`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub time_step_s: Option<f64>,
    /// Newmark steps per mesh period when `time_step_s` is absent (≥ 20).
    #[serde(default = "default_steps_per_mesh_period")]
    pub steps_per_mesh_period: usize,
    /// Simulated time before the output, over which the stiffness
    /// fluctuation is ramped in, s.
    #[serde(default = "default_settle_time_s")]
    pub settle_time_s: f64,
    /// Keep every n-th step in the output arrays (≥ 1).
    #[serde(default = "default_output_stride")]
    pub output_stride: usize,
    /// Explicit lumped geometry and mesh stiffness (configurations without
    /// `[gearbox]`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lumped: Option<LumpedGeometryConfig>,
}

impl Default for DynamicsConfig {
    fn default() -> Self {
        Self {
            carrier_mass_kg: default_carrier_mass_kg(),
            carrier_inertia_over_radius_sq_kg: default_carrier_inertia_over_radius_sq_kg(),
            ring_mass_kg: default_ring_mass_kg(),
            ring_inertia_over_radius_sq_kg: default_ring_inertia_over_radius_sq_kg(),
            sun_mass_kg: default_sun_mass_kg(),
            sun_inertia_over_radius_sq_kg: default_sun_inertia_over_radius_sq_kg(),
            planet_mass_kg: default_planet_mass_kg(),
            planet_inertia_over_radius_sq_kg: default_planet_inertia_over_radius_sq_kg(),
            carrier_bearing_n_per_m: default_carrier_bearing_n_per_m(),
            ring_support_n_per_m: default_ring_support_n_per_m(),
            sun_bearing_n_per_m: default_sun_bearing_n_per_m(),
            planet_bearing_n_per_m: default_planet_bearing_n_per_m(),
            carrier_torsional_n_per_m: default_carrier_torsional_n_per_m(),
            ring_torsional_n_per_m: default_ring_torsional_n_per_m(),
            sun_torsional_n_per_m: 0.0,
            mesh_damping_ratio: default_mesh_damping_ratio(),
            support_damping_ratio: default_support_damping_ratio(),
            gyroscopic: false,
            contact: default_contact(),
            backlash_um: None,
            time_step_s: None,
            steps_per_mesh_period: default_steps_per_mesh_period(),
            settle_time_s: default_settle_time_s(),
            output_stride: default_output_stride(),
            lumped: None,
        }
    }
}

impl DynamicsConfig {
    /// Appends every problem of this section (each naming its field path,
    /// e.g. `dynamics.sun_mass_kg`, its value and the allowed range) to `problems`.
    pub fn check(&self, has_gearbox: bool, problems: &mut Vec<Problem>) {
        let mut checks = Checks::new("dynamics", problems);
        for (field, value) in [
            ("carrier_mass_kg", self.carrier_mass_kg),
            (
                "carrier_inertia_over_radius_sq_kg",
                self.carrier_inertia_over_radius_sq_kg,
            ),
            ("ring_mass_kg", self.ring_mass_kg),
            (
                "ring_inertia_over_radius_sq_kg",
                self.ring_inertia_over_radius_sq_kg,
            ),
            ("sun_mass_kg", self.sun_mass_kg),
            (
                "sun_inertia_over_radius_sq_kg",
                self.sun_inertia_over_radius_sq_kg,
            ),
            ("planet_mass_kg", self.planet_mass_kg),
            (
                "planet_inertia_over_radius_sq_kg",
                self.planet_inertia_over_radius_sq_kg,
            ),
        ] {
            checks.positive(field, value, "kg");
        }
        for (field, value) in [
            ("carrier_bearing_n_per_m", self.carrier_bearing_n_per_m),
            ("ring_support_n_per_m", self.ring_support_n_per_m),
            ("sun_bearing_n_per_m", self.sun_bearing_n_per_m),
            ("planet_bearing_n_per_m", self.planet_bearing_n_per_m),
            ("carrier_torsional_n_per_m", self.carrier_torsional_n_per_m),
            ("ring_torsional_n_per_m", self.ring_torsional_n_per_m),
            ("sun_torsional_n_per_m", self.sun_torsional_n_per_m),
        ] {
            checks.non_negative(field, value, "N/m");
        }
        checks.fraction_below_one("mesh_damping_ratio", self.mesh_damping_ratio);
        checks.fraction_below_one("support_damping_ratio", self.support_damping_ratio);
        if let Some(backlash) = self.backlash_um {
            checks.non_negative("backlash_um", backlash, "µm");
        }
        if let Some(step) = self.time_step_s {
            checks.positive("time_step_s", step, "s");
        }
        checks.count(
            "steps_per_mesh_period",
            self.steps_per_mesh_period,
            20,
            1_000_000,
        );
        checks.non_negative("settle_time_s", self.settle_time_s, "s");
        checks.count("output_stride", self.output_stride, 1, 1_000_000);
        match &self.lumped {
            Some(lumped) => lumped.check(checks.problems()),
            None if !has_gearbox => checks.fail(
                "lumped",
                "absent",
                "a configuration without [gearbox] needs [dynamics.lumped] (planets, pressure \
                 angles, base radii, carrier radius, mesh stiffnesses)",
            ),
            None => {}
        }
    }
}

impl LumpedGeometryConfig {
    fn check(&self, problems: &mut Vec<Problem>) {
        let mut checks = Checks::new("dynamics.lumped", problems);
        // the same range as gearbox.planets: the model holds one planet
        // per count, so a slip of digits must not reach it
        checks.count("planets", self.planets as usize, 1, 32);
        for (field, value) in [
            ("sun_pressure_angle_deg", self.sun_pressure_angle_deg),
            ("ring_pressure_angle_deg", self.ring_pressure_angle_deg),
        ] {
            if !(value.is_finite() && value > 0.0 && value < 90.0) {
                checks.fail(field, format!("{value}°"), "must be in (0, 90)");
            }
        }
        for (field, value) in [
            ("sun_base_radius_mm", self.sun_base_radius_mm),
            ("ring_base_radius_mm", self.ring_base_radius_mm),
            ("carrier_radius_mm", self.carrier_radius_mm),
        ] {
            checks.positive(field, value, "mm");
        }
        for (field, value) in [
            ("sun_planet_mesh_n_per_m", self.sun_planet_mesh_n_per_m),
            ("ring_planet_mesh_n_per_m", self.ring_planet_mesh_n_per_m),
        ] {
            checks.non_negative(field, value, "N/m");
        }
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn bad_values_are_named_with_their_value_and_range() {
        let mut config = crate::config::load(&crate::config::ConfigSource::Preset(
            "wind-testbench".to_string(),
        ))
        .unwrap();
        config.dynamics.sun_mass_kg = -2.0;
        config.dynamics.planet_bearing_n_per_m = -1.0;
        config.dynamics.mesh_damping_ratio = 1.5;
        let problems: Vec<String> = config.problems().iter().map(|p| p.to_string()).collect();
        assert!(
            problems
                .iter()
                .any(|p| p.starts_with("dynamics.sun_mass_kg = -2 kg")),
            "{problems:?}"
        );
        assert!(
            problems
                .iter()
                .any(|p| p.starts_with("dynamics.planet_bearing_n_per_m = -1 N/m"))
        );
        assert!(
            problems
                .iter()
                .any(|p| p.starts_with("dynamics.mesh_damping_ratio = 1.5"))
        );
    }

    #[test]
    fn a_lumped_configuration_needs_its_lumped_table() {
        let mut config = crate::config::load(&crate::config::ConfigSource::Preset(
            "lin-parker-1999".to_string(),
        ))
        .unwrap();
        assert!(config.dynamics.lumped.is_some());
        config.dynamics.lumped = None;
        let problems = config.problems();
        assert!(
            problems.iter().any(|p| p.field == "dynamics.lumped"),
            "{problems:?}"
        );
    }
}
