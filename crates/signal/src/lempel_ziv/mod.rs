//! Lempel–Ziv complexity (Lempel & Ziv 1976, IEEE Trans. Inf. Theory 22:75)
//! counted with the algorithm of Kaspar & Schuster (1987, Phys. Rev. A
//! 36:842), symbolisation of real signals, and the normalised complexity
//! `c·log_k(n)/n` that tends to 1 for an i.i.d. uniform sequence of `k`
//! symbols and to 0 for a periodic one.

mod symbols;

use crate::error::SignalError;
pub use symbols::{Threshold, binarise, symbolise};

/// Number of distinct phrases of the LZ76 parsing of `symbols` (Kaspar &
/// Schuster 1987, Fig. 1), counting the last phrase even when it is
/// incomplete. 0 for an empty sequence, 1 for a single symbol.
pub fn lz76_count<T: PartialEq>(symbols: &[T]) -> usize {
    let n = symbols.len();
    if n < 2 {
        return n;
    }
    let (mut complexity, mut prefix_end, mut start, mut length, mut longest) = (1, 1, 0, 1, 1);
    loop {
        if symbols[start + length - 1] == symbols[prefix_end + length - 1] {
            length += 1;
            if prefix_end + length > n {
                complexity += 1;
                break;
            }
        } else {
            longest = longest.max(length);
            start += 1;
            if start == prefix_end {
                complexity += 1;
                prefix_end += longest;
                if prefix_end + 1 > n {
                    break;
                }
                start = 0;
                length = 1;
                longest = 1;
            } else {
                length = 1;
            }
        }
    }
    complexity
}

/// Normalised complexity `c·log_k(n)/n` for an alphabet of `alphabet_size`
/// symbols (Lempel & Ziv 1976: `n/log_k(n)` bounds the count of a random
/// sequence).
pub fn normalised_complexity(
    count: usize,
    length: usize,
    alphabet_size: usize,
) -> Result<f64, SignalError> {
    if alphabet_size < 2 {
        return Err(SignalError::out_of_range(
            "alphabet_size",
            alphabet_size,
            "at least 2 symbols",
        ));
    }
    if length < 2 {
        return Err(SignalError::TooShort {
            field: "symbols".to_string(),
            length,
            requirement: "at least 2 symbols are needed".to_string(),
        });
    }
    let n = length as f64;
    Ok(count as f64 * n.ln() / (alphabet_size as f64).ln() / n)
}

/// LZ76 complexity of a real signal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LempelZiv {
    /// Raw phrase count.
    pub count: usize,
    /// `count·log_k(n)/n`.
    pub normalised: f64,
    /// Number of samples `n`.
    pub length: usize,
    /// Alphabet size `k`.
    pub alphabet_size: usize,
}

/// LZ76 complexity of `samples` after symbolisation into `levels` symbols
/// ([`binarise`] by the median when `levels = 2`, else [`symbolise`]).
pub fn lempel_ziv(samples: &[f64], levels: usize) -> Result<LempelZiv, SignalError> {
    let symbols = symbolise(samples, levels)?;
    let count = lz76_count(&symbols);
    Ok(LempelZiv {
        count,
        normalised: normalised_complexity(count, symbols.len(), levels)?,
        length: symbols.len(),
        alphabet_size: levels,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bits(text: &str) -> Vec<u8> {
        text.bytes().map(|b| b - b'0').collect()
    }

    #[test]
    fn classic_sequences_of_kaspar_and_schuster() {
        // Counts from Kaspar & Schuster (1987), Phys. Rev. A 36:842.
        assert_eq!(lz76_count(&bits("1001111011000010")), 6);
        assert_eq!(lz76_count(&bits("0001101001000101")), 6);
        assert_eq!(lz76_count(&bits("1010101010101010")), 3);
        assert_eq!(lz76_count(&bits("0000000000000000")), 2);
        assert_eq!(lz76_count::<u8>(&[]), 0);
        assert_eq!(lz76_count(&[1u8]), 1);
        assert_eq!(lz76_count(&[1u8, 0]), 2);
    }

    #[test]
    fn normalisation_needs_two_symbols_and_an_alphabet_of_two() {
        assert!(normalised_complexity(3, 1, 2).is_err());
        assert!(normalised_complexity(3, 10, 1).is_err());
        assert_eq!(normalised_complexity(4, 16, 2), Ok(1.0));
    }
}
