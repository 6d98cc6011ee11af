//! Resampling of a uniformly sampled signal at other instants.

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

#[cfg(test)]
mod tests {
    use super::*;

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
