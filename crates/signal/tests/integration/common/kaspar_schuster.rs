//! The reference of the linear-time LZ76 count: the quadratic algorithm of
//! Kaspar & Schuster (1987, Phys. Rev. A 36:842, Fig. 1), which the library
//! used before. Also compiled into the `lempel_ziv` benchmark, to time it.

/// Number of phrases of the LZ76 parsing of `symbols` by the algorithm of
/// Kaspar & Schuster (1987, Fig. 1), the last phrase counted even when
/// incomplete; O(n²) in the worst case. 0 for an empty sequence, 1 for a
/// single symbol.
pub fn kaspar_schuster_count<T: PartialEq>(symbols: &[T]) -> usize {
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
