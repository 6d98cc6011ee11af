//! The LZ76 phrase count of Kaspar & Schuster (1987, Phys. Rev. A 36:842)
//! from the longest previous factors, in O(n) time.
//!
//! Kaspar & Schuster (Fig. 1) grow the phrase that starts at `i` by
//! matching it against the text from every earlier start `j < i`, the match
//! being allowed to run past `i` into the phrase itself; the phrase is the
//! longest such match plus the one symbol that ends it, and a match that
//! reaches the end of the text is the last, incomplete phrase. The longest
//! match is the longest previous factor `LPF[i]` (Crochemore & Ilie 2008),
//! so the phrases start at 0 and at `i + LPF[i] + 1` after each start `i`
//! (the Lempel–Ziv factorisation of Crochemore & Ilie, from the same array,
//! stops its factors before that extra symbol). The factors come from the
//! suffix array (SA-IS, Nong, Zhang & Chan 2011) and its LCP array (Kasai
//! et al. 2001), each O(n).
//!
//! Memory: the text and three arrays of `n` positions (4 bytes each below
//! 2³² − 1 symbols, else 8): 13 bytes a symbol for byte symbols.

use super::lcp::lcp_array;
use super::lpf::longest_previous_factors;
use super::suffix_array::suffix_array;
use super::unsigned::Unsigned;

/// Number of phrases of the LZ76 parsing of `text` (Kaspar & Schuster
/// 1987), the last one counted even when incomplete: 0 for an empty text, 1
/// for a single symbol.
pub(crate) fn phrase_count<S: Unsigned>(text: &[S]) -> usize {
    let n = text.len();
    if n < 2 {
        return n;
    }
    if n < u32::MAX as usize {
        phrase_count_with::<S, u32>(text)
    } else {
        phrase_count_with::<S, u64>(text)
    }
}

/// [`phrase_count`] with positions stored as `I` (`text.len()` below
/// `I::MAX`).
fn phrase_count_with<S: Unsigned, I: Unsigned>(text: &[S]) -> usize {
    let alphabet_size = text.iter().max().map_or(0, |&max| max.to_usize() + 1);
    let mut sa = suffix_array::<S, I>(text, alphabet_size);
    let mut lpf = vec![I::from_usize(0); text.len()];
    let mut lcp = lcp_array(text, &sa, &mut lpf);
    longest_previous_factors(&mut sa, &mut lcp, &mut lpf);
    drop((sa, lcp));
    let (mut count, mut start) = (0, 0);
    while start < text.len() {
        count += 1;
        start += lpf[start].to_usize() + 1;
    }
    count
}
