//! Longest previous factor in O(n) time from the suffix and LCP arrays
//! (Crochemore & Ilie 2008, "Computing Longest Previous Factor in linear
//! time and applications", Inf. Process. Lett. 106:75).
//!
//! `LPF[i]` is the length of the longest word that starts at `i` and also
//! at some `j < i`; the two occurrences may overlap. The common prefix of
//! the suffix at `i` with an earlier suffix is at most its common prefix
//! with the nearest earlier suffixes in lexicographic order on either side:
//! the previous and the next smaller value of `i` in the suffix array (the
//! closest ranks before and after the rank of `i` holding a position below
//! `i`). The common prefix of the suffixes of ranks `p < q` being the
//! minimum of `lcp[p + 1..=q]`, one scan of the ranks with a stack finds
//! both neighbours and both common prefixes: the stack holds the ranks
//! whose next smaller value is not yet met, each one above its previous
//! smaller value, with its common prefix with it.

use super::unsigned::Unsigned;

/// Fills `lpf` (as long as the text) with the longest previous factor of
/// each position, from the suffix array `sa` and its LCP array `lcp`
/// (`lcp[0] = 0`). The stack is kept in the prefixes of `sa` and `lcp`
/// already scanned (it never holds more entries than ranks scanned), which
/// are overwritten.
pub(crate) fn longest_previous_factors<I: Unsigned>(sa: &mut [I], lcp: &mut [I], lpf: &mut [I]) {
    let n = sa.len();
    // The stack: positions sa[..depth], each with its common prefix with
    // the position under it in lcp[..depth] (0 for the bottom one).
    let mut depth = 0;
    for r in 0..=n {
        let incoming = sa.get(r).copied();
        // The common prefix of the suffix of rank r with the top of the
        // stack, which is rank r − 1 (0 past the last rank).
        let mut common = lcp.get(r).map_or(0, |l| l.to_usize());
        while depth > 0 && incoming.is_none_or(|position| sa[depth - 1] > position) {
            // Rank r is the next smaller value of the top, the entry under
            // it its previous smaller value.
            depth -= 1;
            let with_previous = lcp[depth].to_usize();
            lpf[sa[depth].to_usize()] = I::from_usize(with_previous.max(common));
            common = common.min(with_previous);
        }
        if let Some(position) = incoming {
            sa[depth] = position;
            lcp[depth] = I::from_usize(common);
            depth += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::lcp::lcp_array;
    use super::super::suffix_array::suffix_array;
    use super::*;
    use proptest::prelude::*;

    /// The longest previous factor by comparing with every earlier start.
    fn by_comparison(text: &[u8]) -> Vec<usize> {
        (0..text.len())
            .map(|i| {
                (0..i)
                    .map(|j| {
                        text[i..]
                            .iter()
                            .zip(&text[j..])
                            .take_while(|(a, b)| a == b)
                            .count()
                    })
                    .max()
                    .unwrap_or(0)
            })
            .collect()
    }

    fn from_arrays(text: &[u8], alphabet_size: usize) -> Vec<usize> {
        let mut sa = suffix_array::<u8, u32>(text, alphabet_size);
        let mut lpf = vec![0u32; text.len()];
        let mut lcp = lcp_array(text, &sa, &mut lpf);
        longest_previous_factors(&mut sa, &mut lcp, &mut lpf);
        lpf.into_iter().map(|l| l as usize).collect()
    }

    #[test]
    fn overlapping_and_degenerate_factors() {
        assert_eq!(from_arrays(&[], 1), Vec::<usize>::new());
        assert_eq!(from_arrays(&[0], 1), vec![0]);
        assert_eq!(from_arrays(&[0; 6], 1), vec![0, 5, 4, 3, 2, 1]);
        assert_eq!(from_arrays(&[0, 1, 0, 1, 0], 2), vec![0, 0, 3, 2, 1]);
        assert_eq!(from_arrays(&[2, 1, 0], 3), vec![0, 0, 0]);
        let abaababa = [0, 1, 0, 0, 1, 0, 1, 0];
        assert_eq!(from_arrays(&abaababa, 2), by_comparison(&abaababa));
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(200))]

        #[test]
        fn each_factor_is_the_longest_earlier_match(
            alphabet_size in 1u8..5,
            raw in proptest::collection::vec(any::<u8>(), 0..300),
        ) {
            let text: Vec<u8> = raw.iter().map(|&s| s % alphabet_size).collect();
            prop_assert_eq!(from_arrays(&text, alphabet_size.into()), by_comparison(&text));
        }
    }
}
