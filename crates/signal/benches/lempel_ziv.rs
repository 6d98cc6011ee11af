//! Criterion benchmarks of the LZ76 complexity of tones in noise: the whole
//! `lempel_ziv` (median binarisation and count) and the count alone of the
//! binarised signal, for 10⁶ and 10⁷ samples; and the count against the
//! quadratic algorithm of Kaspar & Schuster it replaced, for 10⁵ samples.

mod common;
#[path = "../tests/integration/common/kaspar_schuster.rs"]
mod kaspar_schuster;

use criterion::{Criterion, SamplingMode, criterion_group, criterion_main};
use epicyclic_signal::lempel_ziv::{Threshold, binarise, lempel_ziv, lz76_count};
use kaspar_schuster::kaspar_schuster_count;
use std::hint::black_box;
use std::time::Duration;

fn benches(c: &mut Criterion) {
    let mut group = c.benchmark_group("lempel_ziv");
    group
        .sample_size(10)
        .sampling_mode(SamplingMode::Flat)
        .measurement_time(Duration::from_secs(30));
    for (name, n) in [("1e6", 1_000_000), ("1e7", 10_000_000)] {
        let signal = common::tones_in_noise(n);
        group.bench_function(format!("lempel_ziv_{name}"), |b| {
            b.iter(|| lempel_ziv(black_box(&signal), 2).expect("finite signal"))
        });
        let symbols = binarise(&signal, Threshold::Median).expect("finite signal");
        group.bench_function(format!("lz76_count_{name}"), |b| {
            b.iter(|| lz76_count(black_box(&symbols)))
        });
    }
    let symbols =
        binarise(&common::tones_in_noise(100_000), Threshold::Median).expect("finite signal");
    group.bench_function("lz76_count_1e5", |b| {
        b.iter(|| lz76_count(black_box(&symbols)))
    });
    group.bench_function("kaspar_schuster_1e5", |b| {
        b.iter(|| kaspar_schuster_count(black_box(&symbols)))
    });
    group.finish();
}

criterion_group!(lempel_ziv_benches, benches);
criterion_main!(lempel_ziv_benches);
