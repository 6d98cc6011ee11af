//! Dense integer codes for symbols that can only be compared with `==`.
//! The LZ76 parsing depends only on which symbols are equal, so any
//! one-to-one coding leaves the phrase count unchanged, and the suffix
//! array needs integer symbols.

use super::unsigned::Unsigned;

/// The symbols coded 0, 1, … in order of first appearance. Each symbol is looked up among the distinct ones met so far:
/// O(n·σ) time for σ distinct symbols. A symbol unequal to itself (a NaN)
/// gets a code of its own at each occurrence: it matches nothing, as in a
/// direct comparison. `symbols.len()` must be below `I::MAX`.
pub(crate) fn dense_codes<T: PartialEq, I: Unsigned>(symbols: &[T]) -> Vec<I> {
    let mut distinct: Vec<(&T, I)> = Vec::new();
    let mut code_count = 0;
    symbols
        .iter()
        .map(|symbol| {
            if let Some(&(_, code)) = distinct.iter().find(|(known, _)| *known == symbol) {
                return code;
            }
            let code = I::from_usize(code_count);
            code_count += 1;
            let matches_itself = PartialEq::eq(symbol, symbol);
            if matches_itself {
                distinct.push((symbol, code));
            }
            code
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_follow_first_appearance_and_nan_is_never_reused() {
        let codes: Vec<u32> = dense_codes(&['b', 'a', 'b', 'c', 'a']);
        assert_eq!(codes, vec![0, 1, 0, 2, 1]);
        let codes: Vec<u32> = dense_codes(&[1.0, f64::NAN, 1.0, f64::NAN]);
        assert_eq!(codes, vec![0, 1, 0, 2]);
        assert_eq!(dense_codes::<u8, u64>(&[]), Vec::<u64>::new());
    }
}
