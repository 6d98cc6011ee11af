//! Where a line family really sits: the frequency scale that best aligns a
//! comb of harmonics `k · s · f₀` with the spectrum of a signal. A signal
//! whose sampling rate was declared wrong by a factor `r` has every line at
//! `r` times its true frequency, so the best scale `s` reads the rate error
//! (harmonic-sum pitch estimation, Schroeder 1968, "Period histogram and
//! product spectrum: new methods for fundamental-frequency measurement",
//! J. Acoust. Soc. Am. 43, 829–834: the sum of the spectrum at the
//! harmonics of a trial fundamental peaks at the true one).

use crate::error::{SignalError, check_finite, check_sampling_rate};
use crate::spectrum::{Window, amplitude_spectrum};

/// The best-aligned scale of a harmonic comb.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CombFit {
    /// Scale `s` of the nominal fundamental at which the harmonic sum is
    /// largest (1 when the lines sit where expected).
    pub scale: f64,
    /// Harmonic sum at `scale` over the harmonic sum at scale 1 (≥ 1).
    pub gain_over_nominal: f64,
}

/// The scale `s` in `scale_range` that maximises `Σ_k |X(k·s·f₀)|`,
/// `k = 1..=harmonics` below the Nyquist frequency, over the Hann-windowed
/// amplitude spectrum `X` of `samples` (each harmonic read as the largest
/// of the two bins around it), searched in steps that move the highest
/// harmonic by a quarter bin.
pub fn best_comb_scale(
    samples: &[f64],
    sampling_rate_hz: f64,
    fundamental_hz: f64,
    harmonics: usize,
    scale_range: (f64, f64),
) -> Result<CombFit, SignalError> {
    check_sampling_rate(sampling_rate_hz)?;
    check_finite("samples", samples, 16)?;
    let (low, high) = scale_range;
    if !(fundamental_hz.is_finite() && fundamental_hz > 0.0) {
        return Err(SignalError::out_of_range(
            "fundamental_hz",
            fundamental_hz,
            "a finite frequency > 0",
        ));
    }
    if !(low > 0.0 && low < 1.0 && high > 1.0 && high.is_finite()) || harmonics == 0 {
        return Err(SignalError::out_of_range(
            "scale_range",
            format!("({low}, {high}) with {harmonics} harmonics"),
            "0 < low < 1 < high and at least one harmonic",
        ));
    }
    let spectrum = amplitude_spectrum(samples, sampling_rate_hz, Window::Hann)?;
    let resolution_hz = sampling_rate_hz / samples.len() as f64;
    let bins = spectrum.values.len();
    let harmonic_sum = |scale: f64| -> f64 {
        (1..=harmonics)
            .map(|k| k as f64 * scale * fundamental_hz / resolution_hz)
            .take_while(|&bin| bin < (bins - 1) as f64)
            .map(|bin| {
                let below = bin.floor() as usize;
                spectrum.values[below].max(spectrum.values[below + 1])
            })
            .sum()
    };
    let highest_hz = harmonics as f64 * fundamental_hz;
    let step = 0.25 * resolution_hz / highest_hz.min(0.5 * sampling_rate_hz);
    let nominal = harmonic_sum(1.0);
    let steps = ((high - low) / step).ceil() as usize;
    let (scale, best) = (0..=steps)
        .map(|i| low + i as f64 * step)
        .map(|s| (s, harmonic_sum(s)))
        .fold((1.0, nominal), |best, candidate| {
            if candidate.1 > best.1 {
                candidate
            } else {
                best
            }
        });
    Ok(CombFit {
        scale,
        gain_over_nominal: if nominal > 0.0 { best / nominal } else { 1.0 },
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A planet-pass comb of 40 harmonics of `f0` with falling amplitudes
    /// plus a little noise, 5 s at `fs`.
    fn comb(f0: f64, fs: f64) -> Vec<f64> {
        let mut state = 7u64;
        (0..(5.0 * fs) as usize)
            .map(|n| {
                let t = n as f64 / fs;
                state = state.wrapping_mul(6364136223846793005).wrapping_add(1);
                let noise = ((state >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 0.1;
                (1..=40)
                    .map(|k| (2.0 * std::f64::consts::PI * k as f64 * f0 * t).cos() / k as f64)
                    .sum::<f64>()
                    + noise
            })
            .collect()
    }

    #[test]
    fn a_wrongly_declared_rate_moves_the_comb_by_the_rate_ratio() {
        // recorded at 8750 Hz, declared 8192 Hz: every line reads 8192/8750
        // of its frequency
        let recorded = comb(8.75, 8750.0);
        let fit = best_comb_scale(&recorded, 8192.0, 8.75, 40, (0.8, 1.25)).unwrap();
        assert!((fit.scale - 8192.0 / 8750.0).abs() < 1e-3, "{fit:?}");
        assert!(fit.gain_over_nominal > 2.0, "{fit:?}");
        // declared right, the comb sits where expected
        let fit = best_comb_scale(&recorded, 8750.0, 8.75, 40, (0.8, 1.25)).unwrap();
        assert!((fit.scale - 1.0).abs() < 1e-3, "{fit:?}");
        assert!(fit.gain_over_nominal < 1.05, "{fit:?}");
    }

    #[test]
    fn a_comb_fit_refuses_what_it_cannot_search() {
        let recorded = comb(8.75, 1000.0);
        for (f0, range, k) in [
            (0.0, (0.8, 1.25), 10),
            (8.75, (1.1, 1.25), 10),
            (8.75, (0.8, 1.25), 0),
        ] {
            assert!(best_comb_scale(&recorded, 1000.0, f0, k, range).is_err());
        }
    }
}
