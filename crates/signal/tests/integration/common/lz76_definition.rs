//! The LZ76 parsing (Lempel & Ziv 1976, IEEE Trans. Inf. Theory 22:75)
//! transcribed from its definition, to check the quadratic reference count
//! of Kaspar & Schuster on short sequences.

/// Number of phrases of the LZ76 parsing from its definition: the phrase
/// that starts at `start` is the shortest word `symbols[start..start + l]`
/// that is not a factor of `symbols[..start + l - 1]` (so the earlier
/// occurrence may overlap the phrase), or what is left at the end. O(n³)
/// or worse: short sequences only.
pub fn count_by_definition<T: PartialEq>(symbols: &[T]) -> usize {
    let n = symbols.len();
    let (mut count, mut start) = (0, 0);
    while start < n {
        count += 1;
        let mut length = 1;
        while start + length <= n
            && symbols[..start + length - 1]
                .windows(length)
                .any(|window| window == &symbols[start..start + length])
        {
            length += 1;
        }
        start += length;
    }
    count
}
