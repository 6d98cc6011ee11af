//! The test signal of the Lempel–Ziv benchmark and of the
//! `lz76_peak_memory` example: tones in Gaussian noise.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::TAU;

/// `n` samples at 20 kHz of a gear-mesh-like vibration: a 420 Hz tone and
/// its second harmonic, a 17.5 Hz rotation tone, and Gaussian noise of
/// standard deviation 0.7 (Box–Muller, fixed seed).
pub fn tones_in_noise(n: usize) -> Vec<f64> {
    let mut rng = ChaCha8Rng::seed_from_u64(1987);
    (0..n)
        .map(|i| {
            let t = i as f64 / 20_000.0;
            let radius = (-2.0 * (1.0 - rng.random::<f64>()).ln()).sqrt();
            let noise = 0.7 * radius * (TAU * rng.random::<f64>()).cos();
            (TAU * 420.0 * t).sin()
                + 0.5 * (TAU * 840.0 * t + 0.3).sin()
                + 0.3 * (TAU * 17.5 * t).sin()
                + noise
        })
        .collect()
}
