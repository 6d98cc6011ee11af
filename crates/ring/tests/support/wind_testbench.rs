//! The wind-testbench ring finite element model shared by the integration
//! tests and the benchmarks: Z = 100, m = 4.5 mm, addendum 0.8 m, 20 mm
//! rim, 30 mm face width, 8 evenly spaced spring supports of 1 GN/m.

use epicyclic_gear::{Gear, GearSpec, Material};
use epicyclic_ring::RingModel;
use epicyclic_ring::mesh::{MeshDensity, ToothedRingSpec};
use epicyclic_ring::support::{SupportKind, SupportSpec};

/// The wind-testbench ring meshed with `density`.
pub fn wind_testbench_model(density: MeshDensity) -> RingModel {
    let mut spec = GearSpec::internal(100, 4.5e-3, 20f64.to_radians(), 0.030);
    spec.addendum_coefficient = 0.8;
    let ring = ToothedRingSpec {
        gear: Gear::new(spec).expect("wind-testbench ring gear"),
        rim_thickness_m: 0.020,
        density,
        crack: None,
    }
    .mesh()
    .expect("ring mesh");
    let supports = SupportSpec::evenly_spaced(
        8,
        0.0,
        0.0,
        SupportKind::Springs {
            radial_stiffness_n_per_m: 1e9,
            tangential_stiffness_n_per_m: 1e9,
        },
    );
    RingModel::new(
        ring.mesh,
        Material::STEEL,
        0.030,
        ring.outer_radius_m,
        Some(&supports),
        &[],
    )
    .expect("ring model")
}
