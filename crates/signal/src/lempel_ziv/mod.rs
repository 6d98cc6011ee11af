//! Lempel–Ziv complexity (Lempel & Ziv 1976, IEEE Trans. Inf. Theory 22:75):
//! the phrase count of the LZ76 parsing as defined by Kaspar & Schuster
//! (1987, Phys. Rev. A 36:842), symbolisation of real signals, and the
//! normalised complexity `c·log_k(n)/n` that tends to 1 for an i.i.d. uniform
//! sequence of `k` symbols and to 0 for a periodic one.
//!
//! The count is exactly that of the algorithm of Kaspar & Schuster (their
//! Fig. 1), in O(n) time instead of its O(n²) worst case: suffix array by
//! induced sorting (SA-IS, Nong, Zhang & Chan 2011), LCP array (Kasai et
//! al. 2001), longest previous factors from the previous and next smaller
//! values (Crochemore & Ilie 2008), then one walk over the phrases.

mod codes;
mod lcp;
mod lpf;
mod phrases;
mod suffix_array;
mod symbols;
mod unsigned;

use crate::error::SignalError;
pub use symbols::{Threshold, binarise, symbolise};

/// Number of phrases of the LZ76 parsing of `symbols` (Lempel & Ziv 1976)
/// as counted by Kaspar & Schuster (1987, Fig. 1): each phrase is the
/// shortest word, starting where the previous one ends, that does not also
/// start at an earlier position (that earlier occurrence may overlap the
/// phrase), and the last phrase counts even when incomplete. 0 for an empty
/// sequence, 1 for a single symbol.
///
/// Computed from the longest previous factors (Crochemore & Ilie 2008,
/// Inf. Process. Lett. 106:75) of the suffix array (Nong, Zhang & Chan
/// 2011, IEEE Trans. Computers 60:1471) and its LCP array (Kasai et al.
/// 2001, CPM, LNCS 2089:181), O(n) once the symbols are coded as integers.
/// Symbols are compared with `==` only, which must be an equivalence on the
/// values present (a value unequal to itself, like a NaN, matches nothing);
/// coding them costs O(n·σ) for σ distinct symbols, so the whole count is
/// linear for a bounded alphabet such as the at most 255 levels of
/// [`symbolise`]. Memory besides the input: 16 bytes a symbol (the codes
/// and three arrays of positions; 32 bytes from 2³² − 1 symbols on).
pub fn lz76_count<T: PartialEq>(symbols: &[T]) -> usize {
    if symbols.len() < u32::MAX as usize {
        phrases::phrase_count(&codes::dense_codes::<T, u32>(symbols))
    } else {
        phrases::phrase_count(&codes::dense_codes::<T, u64>(symbols))
    }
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
/// ([`binarise`] by the median when `levels = 2`, else [`symbolise`]): the
/// count of [`lz76_count`] (Kaspar & Schuster 1987) of the symbols, in O(n)
/// time and 12 bytes a symbol besides the symbols (the symbolisation itself
/// sorts a copy of the samples).
pub fn lempel_ziv(samples: &[f64], levels: usize) -> Result<LempelZiv, SignalError> {
    let symbols = symbolise(samples, levels)?;
    let count = phrases::phrase_count(&symbols);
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

    #[test]
    fn normalisation_needs_two_symbols_and_an_alphabet_of_two() {
        assert!(normalised_complexity(3, 1, 2).is_err());
        assert!(normalised_complexity(3, 10, 1).is_err());
        assert_eq!(normalised_complexity(4, 16, 2), Ok(1.0));
    }
}
