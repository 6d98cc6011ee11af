//! Default wind-testbench ring (Z = 100, m = 4.5 mm, 20 mm rim, 8 supports,
//! mesh refinement 2, 86 400 free DOFs): mesh, assemble, factor and extract
//! 50 modes; and the 50-mode extraction alone (factor + Lanczos) on the
//! assembled model for each of the block sizes the default was chosen from
//! (1 = single vectors).

use criterion::{Criterion, criterion_group, criterion_main};
use epicyclic_gear::Material;
use epicyclic_gear::{Gear, GearSpec};
use epicyclic_ring::RingModel;
use epicyclic_ring::eigen::{LanczosOptions, lowest_modes};
use epicyclic_ring::mesh::{MeshDensity, ToothedRingSpec};
use epicyclic_ring::support::{SupportKind, SupportSpec};
use std::hint::black_box;

fn wind_testbench_model() -> RingModel {
    let mut spec = GearSpec::internal(100, 4.5e-3, 20f64.to_radians(), 0.030);
    spec.addendum_coefficient = 0.8;
    let gear = Gear::new(spec).expect("wind-testbench ring gear");
    let ring = ToothedRingSpec {
        gear,
        rim_thickness_m: 0.020,
        density: MeshDensity::default(),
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

fn wind_testbench_modes() -> usize {
    let model = wind_testbench_model();
    let modes = model
        .modes(50, &LanczosOptions::default())
        .expect("50 modes");
    model.dof_count() + modes.frequencies_hz.len()
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("ring");
    group.sample_size(10);
    group.bench_function("wind_testbench_mesh_assemble_factor_50_modes", |b| {
        b.iter(|| black_box(wind_testbench_modes()))
    });
    let model = wind_testbench_model();
    let (k, m) = (&model.system.stiffness, &model.system.mass);
    let default = LanczosOptions::default();
    for block_size in [1, 2, 4, 6, 8, 10, 12, 16, 24] {
        let options = LanczosOptions {
            block_size,
            ..default
        };
        group.bench_function(format!("wind_testbench_50_modes_block_{block_size}"), |b| {
            b.iter(|| black_box(lowest_modes(k, m, 50, &options).expect("50 modes").steps))
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
