//! Default wind-testbench ring (Z = 100, m = 4.5 mm, 20 mm rim, 8 supports,
//! mesh refinement 2, 86 400 free DOFs): mesh, assemble, factor and extract
//! 50 modes; and the 50-mode extraction alone (factor + Lanczos) on the
//! assembled model with the default block and with single vectors (every
//! block size the default was chosen from with `EPICYCLIC_BLOCK_SWEEP=1`).

#[path = "../tests/support/wind_testbench.rs"]
mod wind_testbench;

use criterion::{Criterion, criterion_group, criterion_main};
use epicyclic_ring::eigen::{LanczosOptions, lowest_modes};
use epicyclic_ring::mesh::MeshDensity;
use std::hint::black_box;
use wind_testbench::wind_testbench_model;

fn wind_testbench_modes() -> usize {
    let model = wind_testbench_model(MeshDensity::default());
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
    let model = wind_testbench_model(MeshDensity::default());
    let (k, m) = (&model.system.stiffness, &model.system.mass);
    let default = LanczosOptions::default();
    // the default block and single vectors; the whole sweep the default was
    // chosen from with EPICYCLIC_BLOCK_SWEEP=1
    let sizes: &[usize] = if std::env::var_os("EPICYCLIC_BLOCK_SWEEP").is_some() {
        &[1, 2, 4, 6, 8, 10, 12, 16, 24]
    } else {
        &[default.block_size, 1]
    };
    for &block_size in sizes {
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
