//! LZ76 complexity of `n` samples of tones in noise (default 10⁷), to
//! measure the peak memory: `cargo build --release -p epicyclic-signal
//! --example lz76_peak_memory`, then `/usr/bin/time -v` on the binary with
//! `n` as its argument, and again with `signal-only` as a second argument
//! to subtract the memory of the signal itself.

#[path = "../benches/common/mod.rs"]
mod common;

use epicyclic_signal::lempel_ziv::lempel_ziv;
use std::time::Instant;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut arguments = std::env::args().skip(1);
    let n = match arguments.next() {
        Some(text) => text.parse::<usize>()?,
        None => 10_000_000,
    };
    let signal = common::tones_in_noise(n);
    if arguments.next().as_deref() == Some("signal-only") {
        println!("{} samples generated", signal.len());
        return Ok(());
    }
    let started = Instant::now();
    let complexity = lempel_ziv(&signal, 2)?;
    println!(
        "n = {n}: {} phrases, normalised {:.4}, in {:.3} s",
        complexity.count,
        complexity.normalised,
        started.elapsed().as_secs_f64()
    );
    Ok(())
}
