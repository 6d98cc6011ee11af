//! How well any detector could possibly tell a fault signal from the healthy
//! one at a given sensor noise: the matched-filter (Neyman–Pearson) bound.
//!
//! With the noise-free healthy signal `h` and fault signal `s = h + Δ`
//! sampled alike, and white Gaussian sensor noise of deviation `σ` added to
//! either, the two hypotheses are the Gaussians `N(h, σ² I)` and
//! `N(s, σ² I)`. Their likelihood ratio is monotone in the matched-filter
//! statistic `Δ·(x − h)/‖Δ‖`, which is `N(0, σ²)` under the healthy
//! hypothesis and `N(‖Δ‖, σ²)` under the fault, so every test has
//! (Neyman–Pearson lemma; e.g. Kay 1998, *Fundamentals of Statistical Signal
//! Processing* vol. II, §4.3):
//!
//! - power at false-alarm probability α at most `Q(Q⁻¹(α) − d)`, with the
//!   deflection `d = ‖Δ‖/σ` and `Q` the standard normal tail;
//! - `P_detect − P_false_alarm ≤ 2Φ(d/2) − 1 = 1 − 2Q(d/2)` (the total
//!   variation distance of the two Gaussians, reached at the midpoint
//!   threshold).
//!
//! A real detector knows neither the crack's phase nor the start of the
//! record and so does worse; the bound is what the physics and the noise
//! leave to be found.
//!
//! For a study with as many runs of each class (healthy and every fault
//! class) drawn at speeds from one distribution, the right verdicts on a
//! healthy run at speed v number `1 − Σ_c α_c(v)` (α_c the probability of
//! calling it class c), on a run of class c at most `P_c(v)`, so the
//! expected fraction of right verdicts is at most
//! `(1/C)[1 + Σ_c E(P_c − α_c)] ≤ 1 − (2/C) Σ_c E Q(d_c/2)` with `C` the
//! number of classes ([`balanced_accuracy_bound`]).

use crate::error::DiagnosisError;

/// Standard normal upper tail `Q(x) = P(Z > x) = erfc(x/√2)/2`.
pub fn normal_tail(x: f64) -> f64 {
    0.5 * libm::erfc(x / std::f64::consts::SQRT_2)
}

/// The `x` with `Q(x) = tail` for `0 < tail < 1` (bisection on
/// [`normal_tail`] to 1e-12).
pub fn normal_tail_inverse(tail: f64) -> Result<f64, DiagnosisError> {
    if !(tail > 0.0 && tail < 1.0) {
        return Err(DiagnosisError::out_of_range(
            "tail",
            tail,
            "a probability strictly between 0 and 1",
        ));
    }
    let (mut low, mut high) = (-40.0, 40.0);
    while high - low > 1e-12 {
        let middle = 0.5 * (low + high);
        if normal_tail(middle) > tail {
            low = middle;
        } else {
            high = middle;
        }
    }
    Ok(0.5 * (low + high))
}

/// Matched-filter deflection `d = ‖fault − healthy‖/σ` of two noise-free
/// signals sampled alike, for white Gaussian noise of deviation
/// `noise_sigma`.
pub fn matched_filter_deflection(
    fault: &[f64],
    healthy: &[f64],
    noise_sigma: f64,
) -> Result<f64, DiagnosisError> {
    if fault.len() != healthy.len() || fault.is_empty() {
        return Err(DiagnosisError::out_of_range(
            "healthy",
            format!("{} samples", healthy.len()),
            format!(
                "as many samples as the fault signal ({}), at least one",
                fault.len()
            ),
        ));
    }
    if !(noise_sigma.is_finite() && noise_sigma > 0.0) {
        return Err(DiagnosisError::out_of_range(
            "noise_sigma",
            noise_sigma,
            "a finite noise deviation > 0",
        ));
    }
    let energy: f64 = fault
        .iter()
        .zip(healthy)
        .map(|(s, h)| (s - h) * (s - h))
        .sum();
    if !energy.is_finite() {
        return Err(DiagnosisError::out_of_range(
            "fault",
            "a non-finite sample",
            "finite samples",
        ));
    }
    Ok(energy.sqrt() / noise_sigma)
}

/// The least `P_false_alarm + P_miss` of any test between the healthy and
/// the fault signal at deflection `d`: `2Q(d/2)` (module docs).
pub fn least_error_sum(deflection: f64) -> f64 {
    2.0 * normal_tail(0.5 * deflection)
}

/// Upper bound on the expected fraction of right verdicts of any detector
/// in a study with equal numbers of healthy runs and runs of each of
/// `classes − 1` fault classes: `1 − (2/C) Σ_c mean_c Q(d/2)`, where
/// `fault_deflections[c]` holds the deflections of class c's runs (module
/// docs). A class with no runs counts as perfectly separable.
pub fn balanced_accuracy_bound(fault_deflections: &[Vec<f64>]) -> f64 {
    let classes = (fault_deflections.len() + 1) as f64;
    let lost: f64 = fault_deflections
        .iter()
        .filter(|d| !d.is_empty())
        .map(|d| d.iter().map(|&x| normal_tail(0.5 * x)).sum::<f64>() / d.len() as f64)
        .sum();
    1.0 - 2.0 * lost / classes
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_normal_tail_matches_the_tables() {
        // Abramowitz & Stegun (1964) Table 26.1, 1 − P(x).
        for (x, q) in [
            (0.0, 0.5),
            (1.0, 0.158_655_253_931_457),
            (2.0, 0.022_750_131_948_179_2),
            (3.0, 1.349_898_031_630_09e-3),
            (5.0, 2.866_515_718_791_94e-7),
        ] {
            assert!((normal_tail(x) - q).abs() < 1e-12 * q.max(1e-3), "{x}");
            assert!((normal_tail(-x) - (1.0 - q)).abs() < 1e-12, "{x}");
            assert!((normal_tail_inverse(q).unwrap() - x).abs() < 1e-9, "{x}");
        }
    }

    #[test]
    fn the_bound_of_a_study_follows_its_deflections() {
        // indistinguishable faults: every fault run is a coin flip against
        // its healthy twin, so at most (1 + 0 + 0)/3 + the chance share
        assert!((balanced_accuracy_bound(&[vec![0.0], vec![0.0]]) - 1.0 / 3.0).abs() < 1e-15);
        assert!((balanced_accuracy_bound(&[vec![40.0], vec![40.0]]) - 1.0).abs() < 1e-15);
        let one = balanced_accuracy_bound(&[vec![2.0, 4.0], vec![]]);
        // Q(1), Q(2) from Abramowitz & Stegun (1964) Table 26.1
        let expected = 1.0 - (0.158_655_253_931_457 + 0.022_750_131_948_179_2) / 3.0;
        assert!((one - expected).abs() < 1e-13);
        assert!(matched_filter_deflection(&[1.0], &[1.0, 2.0], 1.0).is_err());
        assert!(normal_tail_inverse(0.0).is_err() && normal_tail_inverse(1.0).is_err());
        assert!(matched_filter_deflection(&[1.0], &[1.0], 0.0).is_err());
        assert!(matched_filter_deflection(&[f64::NAN], &[1.0], 1.0).is_err());
    }
}
