//! Longest-common-prefix array of a suffix array in O(n) time (Kasai, Lee,
//! Arimura, Arikawa & Park 2001, "Linear-time longest-common-prefix
//! computation in suffix arrays and its applications", CPM 2001, LNCS
//! 2089:181).
//!
//! The suffixes are visited in text order. If the suffix at `i` shares `h`
//! symbols with the suffix ranked just before it, the suffix at `i + 1`
//! shares at least `h − 1` with the one ranked just before it (dropping the
//! first symbol of both keeps their order), so each comparison starts where
//! the previous one stopped but one: fewer than 2n symbol comparisons in all.

use super::unsigned::Unsigned;

/// `lcp[r]`: the length of the longest common prefix of the suffixes of
/// ranks `r − 1` and `r` in the suffix array `sa` of `text`, and `lcp[0] =
/// 0`. `rank` (as long as the text) is overwritten with the inverse of `sa`.
pub(crate) fn lcp_array<S: Unsigned, I: Unsigned>(text: &[S], sa: &[I], rank: &mut [I]) -> Vec<I> {
    let n = text.len();
    for (r, &position) in sa.iter().enumerate() {
        rank[position.to_usize()] = I::from_usize(r);
    }
    let mut lcp = vec![I::from_usize(0); n];
    let mut common = 0;
    for i in 0..n {
        let r = rank[i].to_usize();
        if r == 0 {
            common = 0;
            continue;
        }
        let before = sa[r - 1].to_usize();
        while i + common < n && before + common < n && text[i + common] == text[before + common] {
            common += 1;
        }
        lcp[r] = I::from_usize(common);
        common = common.saturating_sub(1);
    }
    lcp
}

#[cfg(test)]
mod tests {
    use super::super::suffix_array::suffix_array;
    use super::*;
    use proptest::prelude::*;

    fn common_prefix(a: &[u8], b: &[u8]) -> usize {
        a.iter().zip(b).take_while(|(x, y)| x == y).count()
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(200))]

        #[test]
        fn adjacent_suffixes_share_the_prefix_found(
            alphabet_size in 1u8..5,
            raw in proptest::collection::vec(any::<u8>(), 0..400),
        ) {
            let text: Vec<u8> = raw.iter().map(|&s| s % alphabet_size).collect();
            let sa = suffix_array::<u8, u32>(&text, alphabet_size.into());
            let mut rank = vec![0u32; text.len()];
            let lcp = lcp_array(&text, &sa, &mut rank);
            for r in 0..text.len() {
                prop_assert_eq!(rank[sa[r] as usize] as usize, r);
                let expected = if r == 0 {
                    0
                } else {
                    common_prefix(&text[sa[r - 1] as usize..], &text[sa[r] as usize..])
                };
                prop_assert_eq!(lcp[r] as usize, expected);
            }
        }
    }
}
