//! Resampling of a uniformly sampled signal at other instants: cubic
//! interpolation of a finely sampled history, band-limited (windowed-sinc)
//! interpolation at a fractional sample, and band-limited conversion of a
//! whole record from one sampling rate to another.

use crate::anti_alias::anti_alias_low_pass;
use crate::error::{SignalError, check_finite, check_sampling_rate};

/// Catmull–Rom interpolation of the uniformly sampled `values` (first sample
/// at `start_s`, step `step_s`) at the times `k/rate_hz`, `k = 0..count`
/// (cubic, exact for polynomials up to degree 2; the end samples are
/// repeated beyond the record).
pub fn resample_cubic(
    values: &[f64],
    start_s: f64,
    step_s: f64,
    rate_hz: f64,
    count: usize,
) -> Vec<f64> {
    let n = values.len();
    if n == 0 {
        return vec![0.0; count];
    }
    let at = |i: isize| values[i.clamp(0, n as isize - 1) as usize];
    (0..count)
        .map(|k| {
            let x = ((k as f64 / rate_hz - start_s) / step_s).max(0.0);
            let i = x.floor() as isize;
            let t = x - i as f64;
            let (p0, p1, p2, p3) = (at(i - 1), at(i), at(i + 1), at(i + 2));
            0.5 * (2.0 * p1
                + (p2 - p0) * t
                + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * t * t
                + (3.0 * (p1 - p2) + p3 - p0) * t * t * t)
        })
        .collect()
}

/// Half-width, in samples, of the windowed-sinc kernel of [`sinc_at`].
pub const SINC_HALF_WIDTH: isize = 24;

/// Band-limited interpolation of the uniformly sampled `values` at the
/// fractional sample `position`: the sinc kernel under a Blackman window
/// of ±[`SINC_HALF_WIDTH`] samples (flat to about 0.44 of the sampling rate,
/// where a cubic is not), its weights normalised to sum to one so that a
/// constant is kept exactly. A `periodic` sequence wraps around; otherwise
/// the end samples are repeated beyond the record.
pub fn sinc_at(values: &[f64], position: f64, periodic: bool) -> f64 {
    let n = values.len() as isize;
    if n == 0 {
        return 0.0;
    }
    let base = position.floor() as isize;
    let fraction = position - base as f64;
    let sine = (std::f64::consts::PI * fraction).sin();
    let width = SINC_HALF_WIDTH as f64;
    let (mut sum, mut weights) = (0.0, 0.0);
    for j in (base - SINC_HALF_WIDTH + 1)..=(base + SINC_HALF_WIDTH) {
        let x = position - j as f64;
        let sinc = if x.abs() < 1e-12 {
            1.0
        } else {
            let sign = if (base - j).rem_euclid(2) == 0 {
                1.0
            } else {
                -1.0
            };
            sign * sine / (std::f64::consts::PI * x)
        };
        let u = std::f64::consts::PI * x / width;
        let window = 0.42 + 0.5 * u.cos() + 0.08 * (2.0 * u).cos();
        let weight = sinc * window;
        let index = if periodic {
            j.rem_euclid(n)
        } else {
            j.clamp(0, n - 1)
        };
        sum += weight * values[index as usize];
        weights += weight;
    }
    sum / weights
}

/// `samples` (sampled at `from_hz`) converted to the rate `to_hz`,
/// band-limited: to a lower rate, the record is first low-passed with the
/// zero-phase anti-alias filter of [`anti_alias_low_pass`] (flat to
/// `pass_fraction · to_hz`, below −50 dB from `to_hz/2`), so that nothing
/// above the new Nyquist frequency folds into the band; then every output
/// instant `k/to_hz` inside the record is read by [`sinc_at`] (flat to
/// about 0.44 of the lower rate). To a higher rate the signal is already
/// band-limited and is only interpolated. Equal rates return the record
/// unchanged.
pub fn resample_band_limited(
    samples: &[f64],
    from_hz: f64,
    to_hz: f64,
    pass_fraction: f64,
) -> Result<Vec<f64>, SignalError> {
    check_sampling_rate(from_hz)?;
    check_sampling_rate(to_hz)?;
    check_finite("samples", samples, 2)?;
    if !(pass_fraction > 0.0 && pass_fraction < 0.5) {
        return Err(SignalError::out_of_range(
            "pass_fraction",
            pass_fraction,
            "a pass-band edge between 0 and 0.5 of the new rate",
        ));
    }
    if from_hz == to_hz {
        return Ok(samples.to_vec());
    }
    let filtered;
    let band_limited: &[f64] = if to_hz < from_hz {
        filtered = anti_alias_low_pass(samples, from_hz, pass_fraction * to_hz, 0.5 * to_hz)?;
        &filtered
    } else {
        samples
    };
    let ratio = from_hz / to_hz;
    let count = ((samples.len() - 1) as f64 / ratio).floor() as usize + 1;
    Ok((0..count)
        .map(|k| sinc_at(band_limited, k as f64 * ratio, false))
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two tones of unit amplitude at `f1`, `f2` Hz, read at `t` s.
    fn tones(t: f64, f1: f64, f2: f64) -> f64 {
        let w = 2.0 * std::f64::consts::PI;
        (w * f1 * t + 0.4).sin() + (w * f2 * t - 1.1).cos()
    }

    #[test]
    fn a_record_keeps_its_band_at_another_rate_and_loses_what_the_new_rate_cannot_hold() {
        // a strain record simulated at 8750 Hz read at the calibration's
        // 8192 Hz: tones inside 0.4 of the new rate come through at the
        // closed-form values, a tone above the new Nyquist frequency of
        // 4096 Hz (4.2 kHz, below the record's 4375 Hz) is removed
        let (from, to) = (8750.0, 8192.0);
        let record: Vec<f64> = (0..8750)
            .map(|k| tones(k as f64 / from, 218.75, 3000.0))
            .collect();
        let down = resample_band_limited(&record, from, to, 0.4).unwrap();
        // instants k/8192 up to the last one at 8749/8750 s
        assert_eq!(down.len(), 8192);
        let interior = 200..down.len() - 200;
        let worst = interior
            .clone()
            .map(|k| (down[k] - tones(k as f64 / to, 218.75, 3000.0)).abs())
            .fold(0.0, f64::max);
        assert!(worst < 5e-3, "in-band error {worst}");
        let alias: Vec<f64> = (0..8750)
            .map(|k| (2.0 * std::f64::consts::PI * 4200.0 * k as f64 / from).sin())
            .collect();
        let removed = resample_band_limited(&alias, from, to, 0.4).unwrap();
        let peak = removed[interior].iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(
            peak < 3.2e-3,
            "a 4.2 kHz tone folds in at {peak} (> −50 dB)"
        );
        // up to a higher rate the tones are only interpolated
        let up = resample_band_limited(&record, from, 10_000.0, 0.4).unwrap();
        let worst = (200..up.len() - 200)
            .map(|k| (up[k] - tones(k as f64 / 10_000.0, 218.75, 3000.0)).abs())
            .fold(0.0, f64::max);
        assert!(worst < 5e-3, "upsampled error {worst}");
        assert_eq!(
            resample_band_limited(&record, from, from, 0.4).unwrap(),
            record
        );
    }

    #[test]
    fn band_limited_resampling_refuses_rates_and_records_it_cannot_use() {
        let record = vec![0.0; 100];
        for (from, to, pass) in [(0.0, 10.0, 0.4), (10.0, f64::NAN, 0.4), (10.0, 5.0, 0.5)] {
            assert!(resample_band_limited(&record, from, to, pass).is_err());
        }
        assert!(resample_band_limited(&[1.0], 10.0, 5.0, 0.4).is_err());
        assert!(resample_band_limited(&[1.0, f64::NAN, 2.0], 10.0, 5.0, 0.4).is_err());
    }

    #[test]
    fn sinc_interpolation_keeps_tones_up_to_four_tenths_of_the_rate() {
        // a tone at 0.4 of the sampling rate, read between the samples
        let tone = |t: f64| (2.0 * std::f64::consts::PI * 0.4 * t + 0.3).sin();
        let values: Vec<f64> = (0..400).map(|k| tone(k as f64)).collect();
        for position in [150.25, 200.5, 251.9] {
            let sinc = sinc_at(&values, position, false);
            let cubic = resample_cubic(&values, 0.0, 1.0, 1.0 / position, 2)[1];
            assert!((sinc - tone(position)).abs() < 2e-3, "{position}: {sinc}");
            // the cubic is off by tens of per cent there
            assert!((cubic - tone(position)).abs() > 0.05, "{position}: {cubic}");
        }
        // a constant is kept exactly, periodic or not
        let flat = vec![2.5; 64];
        assert!((sinc_at(&flat, 10.37, false) - 2.5).abs() < 1e-12);
        assert!((sinc_at(&flat, 63.7, true) - 2.5).abs() < 1e-12);
        // a periodic sequence wraps around
        let ramp: Vec<f64> = (0..64)
            .map(|k| (2.0 * std::f64::consts::PI * k as f64 / 64.0).cos())
            .collect();
        assert!((sinc_at(&ramp, 64.0 + 3.5, true) - sinc_at(&ramp, 3.5, true)).abs() < 1e-12);
    }
}
