//! Response stage of `epicyclic run` on the `wind-testbench` default: 1 s of
//! simulated time, all 100 tooth roots, modal + static correction, under
//! the quasi-static planet loads shared by the pair stiffnesses (the ring
//! side is built once, outside the measurement; its build time is printed).

use criterion::{Criterion, criterion_group, criterion_main};
use epicyclic::config::{ConfigSource, load};
use epicyclic::model::loaded_flank;
use epicyclic::pipeline::forces::{constant_forces, quasi_static_force_n};
use epicyclic::pipeline::{LoadSharing, RingSide, StiffnessModels, root_strain};
use std::hint::black_box;

fn response(c: &mut Criterion) {
    let config = load(&ConfigSource::Preset("wind-testbench".to_string())).unwrap();
    let models = StiffnessModels::new(&config, None).unwrap();
    let kinematics = models.kinematics.clone();
    let setup = RingSide::build(&config, loaded_flank(&kinematics), None).unwrap();
    eprintln!(
        "ring side: {} DOF, {} gauges, built in {:.2} s",
        setup.model.dof_count(),
        setup.gauges.len(),
        setup.build_time_s
    );
    let sharing = LoadSharing::new(&models);
    let forces = constant_forces(
        quasi_static_force_n(&config).unwrap(),
        setup.train.planets(),
    );
    let mut group = c.benchmark_group("run_response");
    group.sample_size(10);
    group.bench_function("wind_testbench_1s_100_roots_modal_static", |b| {
        b.iter(|| {
            root_strain(
                black_box(&setup),
                &kinematics,
                &forces,
                &sharing,
                &config,
                &|_, _| {},
            )
            .unwrap()
        })
    });
    group.finish();
}

criterion_group!(benches, response);
criterion_main!(benches);
