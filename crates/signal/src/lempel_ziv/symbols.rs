//! Symbols of a real signal for the Lempel–Ziv complexity: binary by a
//! threshold (the median or the mean), or `levels` equiprobable levels from
//! the empirical quantiles.

use crate::error::{SignalError, check_finite};

/// Threshold used to turn a real signal into symbols.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Threshold {
    /// The median (equiprobable symbols; the usual choice).
    #[default]
    Median,
    /// The mean.
    Mean,
}

fn median(samples: &[f64]) -> f64 {
    let mut sorted = samples.to_vec();
    sorted.sort_by(f64::total_cmp);
    let n = sorted.len();
    if n % 2 == 1 {
        sorted[n / 2]
    } else {
        0.5 * (sorted[n / 2 - 1] + sorted[n / 2])
    }
}

/// Binary symbols: 1 where the sample is above the threshold, else 0.
pub fn binarise(samples: &[f64], threshold: Threshold) -> Result<Vec<u8>, SignalError> {
    check_finite("samples", samples, 1)?;
    let level = match threshold {
        Threshold::Median => median(samples),
        Threshold::Mean => samples.iter().sum::<f64>() / samples.len() as f64,
    };
    Ok(samples.iter().map(|&x| u8::from(x > level)).collect())
}

/// `levels` symbols 0…levels − 1 from equiprobable bins: the thresholds are
/// the empirical quantiles j/levels, j = 1…levels − 1 (levels = 2 is the
/// median binarisation).
pub fn symbolise(samples: &[f64], levels: usize) -> Result<Vec<u8>, SignalError> {
    check_finite("samples", samples, 1)?;
    if !(2..=255).contains(&levels) {
        return Err(SignalError::out_of_range(
            "levels",
            levels,
            "2 <= levels <= 255",
        ));
    }
    if levels == 2 {
        return binarise(samples, Threshold::Median);
    }
    let mut sorted = samples.to_vec();
    sorted.sort_by(f64::total_cmp);
    let n = sorted.len();
    let thresholds: Vec<f64> = (1..levels)
        .map(|j| sorted[((j * n) / levels).min(n - 1)])
        .collect();
    Ok(samples
        .iter()
        .map(|&x| thresholds.iter().filter(|&&t| x >= t).count() as u8)
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn symbolisation() {
        let x = [3.0, 1.0, 4.0, 1.0, 5.0, 20.0, 2.0, 6.0];
        assert_eq!(
            binarise(&x, Threshold::Median).unwrap(),
            vec![0, 0, 1, 0, 1, 1, 0, 1]
        );
        assert_eq!(
            binarise(&x, Threshold::Mean).unwrap(),
            vec![0, 0, 0, 0, 0, 1, 0, 1]
        );
        let four = symbolise(&(0..8).map(f64::from).collect::<Vec<_>>(), 4).unwrap();
        assert_eq!(four, vec![0, 0, 1, 1, 2, 2, 3, 3]);
        assert!(symbolise(&x, 1).is_err());
        assert!(binarise(&[f64::NAN], Threshold::Mean).is_err());
    }
}
