//! Suffix array by induced sorting, SA-IS (Nong, Zhang & Chan 2011, "Two
//! efficient algorithms for linear time suffix array construction", IEEE
//! Trans. Computers 60:1471): O(n) time for a text of `n` symbols over an
//! integer alphabet of at most `n` symbols.
//!
//! The text is read as ending with a sentinel smaller than every symbol
//! (never stored). A suffix is S-type when it is smaller than the suffix
//! after it, L-type when larger; the last one is L-type (it is larger than
//! the sentinel). An S-type suffix right after an L-type one is an LMS
//! (leftmost S) suffix. Induced sorting seeds the LMS suffixes at the ends
//! of their first-symbol buckets; a left-to-right scan then puts each L-type
//! suffix `j − 1` at the head of its bucket when suffix `j` is met, and a
//! right-to-left scan puts each S-type suffix `j − 1` at the tail of its
//! bucket. Seeded in any order this sorts the LMS substrings (from one LMS
//! position to the next, both included); naming them by rank gives a text
//! of at most n/2 symbols whose suffix array, built recursively, orders the
//! LMS suffixes, and one more induced sorting seeded in that order sorts
//! every suffix. Each level costs O(n) and halves the text, O(n) in all.

use super::unsigned::Unsigned;

/// Start positions of the suffixes of `text` in increasing lexicographic
/// order (a suffix comes before every longer one it is a prefix of). Every
/// symbol must be below `alphabet_size`, and `text.len()` below `I::MAX`.
pub(crate) fn suffix_array<S: Unsigned, I: Unsigned>(text: &[S], alphabet_size: usize) -> Vec<I> {
    let n = text.len();
    if n < 2 {
        return (0..n).map(I::from_usize).collect();
    }
    let types = SuffixTypes::of(text);
    let buckets = Buckets::of(text, alphabet_size);

    // Sort and name the LMS substrings.
    let mut sa = vec![I::MAX; n];
    buckets.seed(text, &mut sa, types.lms_positions());
    buckets.induce(text, &types, &mut sa);
    let (names, name_count) = lms_substring_names(text, &types, sa);

    // Order the LMS suffixes: by their names when all differ, else by the
    // suffix array of the reduced text.
    let mut lms_order: Vec<I> = if name_count == names.len() {
        let mut order = vec![I::MAX; names.len()];
        for (k, name) in names.iter().enumerate() {
            order[name.to_usize()] = I::from_usize(k);
        }
        order
    } else {
        suffix_array::<I, I>(&names, name_count)
    };
    let mut lms_positions = names;
    for (slot, position) in lms_positions.iter_mut().zip(types.lms_positions()) {
        *slot = I::from_usize(position);
    }
    for entry in lms_order.iter_mut() {
        *entry = lms_positions[entry.to_usize()];
    }
    drop(lms_positions);

    // Sort every suffix from the sorted LMS suffixes.
    let mut sa = vec![I::MAX; n];
    buckets.seed(text, &mut sa, lms_order.iter().map(|p| p.to_usize()));
    drop(lms_order);
    buckets.induce(text, &types, &mut sa);
    sa
}

/// Whether each suffix is S-type (`true`) or L-type.
struct SuffixTypes(Vec<bool>);

impl SuffixTypes {
    fn of<S: Unsigned>(text: &[S]) -> Self {
        let n = text.len();
        let mut is_s = vec![false; n];
        for i in (0..n.saturating_sub(1)).rev() {
            is_s[i] = text[i] < text[i + 1] || (text[i] == text[i + 1] && is_s[i + 1]);
        }
        Self(is_s)
    }

    #[inline]
    fn is_s(&self, i: usize) -> bool {
        self.0[i]
    }

    /// Whether `i` (below the text length) starts an LMS suffix.
    #[inline]
    fn is_lms(&self, i: usize) -> bool {
        i > 0 && self.0[i] && !self.0[i - 1]
    }

    /// The LMS positions in increasing order.
    fn lms_positions(&self) -> impl DoubleEndedIterator<Item = usize> + '_ {
        (1..self.0.len()).filter(|&i| self.is_lms(i))
    }
}

/// The bucket of each symbol in the suffix array: the range of the suffixes
/// that start with it.
struct Buckets {
    starts: Vec<usize>,
    ends: Vec<usize>,
}

impl Buckets {
    fn of<S: Unsigned>(text: &[S], alphabet_size: usize) -> Self {
        let mut ends = vec![0; alphabet_size];
        for symbol in text {
            ends[symbol.to_usize()] += 1;
        }
        let mut total = 0;
        for end in ends.iter_mut() {
            total += *end;
            *end = total;
        }
        let starts = std::iter::once(0)
            .chain(ends.iter().copied())
            .take(alphabet_size)
            .collect();
        Self { starts, ends }
    }

    /// Puts `positions` at the ends of their buckets, the last one given
    /// last in its bucket; `sa` holds only empty slots before.
    fn seed<S: Unsigned, I: Unsigned>(
        &self,
        text: &[S],
        sa: &mut [I],
        positions: impl DoubleEndedIterator<Item = usize>,
    ) {
        let mut tails = self.ends.clone();
        for position in positions.rev() {
            let bucket = text[position].to_usize();
            tails[bucket] -= 1;
            sa[tails[bucket]] = I::from_usize(position);
        }
    }

    /// Induced sorting from the LMS suffixes seeded in `sa`: the L-type
    /// suffixes left to right (first the last suffix, which follows the
    /// sentinel), then every S-type suffix right to left.
    fn induce<S: Unsigned, I: Unsigned>(&self, text: &[S], types: &SuffixTypes, sa: &mut [I]) {
        let n = text.len();
        let mut heads = self.starts.clone();
        let last = text[n - 1].to_usize();
        sa[heads[last]] = I::from_usize(n - 1);
        heads[last] += 1;
        for r in 0..n {
            let entry = sa[r];
            if entry != I::MAX && entry.to_usize() > 0 {
                let j = entry.to_usize() - 1;
                if !types.is_s(j) {
                    let bucket = text[j].to_usize();
                    sa[heads[bucket]] = I::from_usize(j);
                    heads[bucket] += 1;
                }
            }
        }
        let mut tails = self.ends.clone();
        for r in (0..n).rev() {
            let entry = sa[r];
            if entry != I::MAX && entry.to_usize() > 0 {
                let j = entry.to_usize() - 1;
                if types.is_s(j) {
                    let bucket = text[j].to_usize();
                    tails[bucket] -= 1;
                    sa[tails[bucket]] = I::from_usize(j);
                }
            }
        }
    }
}

/// The reduced text, from `sa` sorted by LMS substrings: for each LMS
/// position in text order, the rank of its LMS substring among the distinct
/// ones; and the number of distinct ones. `sa` is reused for the names.
fn lms_substring_names<S: Unsigned, I: Unsigned>(
    text: &[S],
    types: &SuffixTypes,
    mut sa: Vec<I>,
) -> (Vec<I>, usize) {
    let n = text.len();
    let mut lms_count = 0;
    for r in 0..n {
        let position = sa[r];
        if types.is_lms(position.to_usize()) {
            sa[lms_count] = position;
            lms_count += 1;
        }
    }
    // LMS positions are at least two apart: position / 2 is a distinct slot
    // for each, after the first `lms_count <= n / 2` entries.
    let (sorted, slots) = sa.split_at_mut(lms_count);
    slots.fill(I::MAX);
    let mut name_count = 0;
    let mut previous = None;
    for position in sorted.iter().map(|p| p.to_usize()) {
        if previous.is_none_or(|p| !equal_lms_substrings(text, types, p, position)) {
            name_count += 1;
        }
        slots[position / 2] = I::from_usize(name_count - 1);
        previous = Some(position);
    }
    let mut names = Vec::with_capacity(lms_count);
    names.extend(slots.iter().copied().filter(|&name| name != I::MAX));
    (names, name_count)
}

/// Whether the LMS substrings at the LMS positions `a` and `b` are equal in
/// symbols and in types; the one that ends at the sentinel equals no other.
fn equal_lms_substrings<S: Unsigned>(text: &[S], types: &SuffixTypes, a: usize, b: usize) -> bool {
    let n = text.len();
    let mut k = 0;
    loop {
        let (x, y) = (a + k, b + k);
        if x == n || y == n || text[x] != text[y] || types.is_s(x) != types.is_s(y) {
            return false;
        }
        if k > 0 && types.is_lms(x) {
            return true;
        }
        k += 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// The suffix array by sorting the suffixes with the slice order.
    fn by_comparison<S: Unsigned>(text: &[S]) -> Vec<usize> {
        let mut order: Vec<usize> = (0..text.len()).collect();
        order.sort_by(|&a, &b| text[a..].cmp(&text[b..]));
        order
    }

    fn sorted<S: Unsigned, I: Unsigned>(text: &[S], alphabet_size: usize) -> Vec<usize> {
        suffix_array::<S, I>(text, alphabet_size)
            .into_iter()
            .map(Unsigned::to_usize)
            .collect()
    }

    #[test]
    fn degenerate_texts_are_sorted() {
        let cases: [&[u8]; 8] = [
            &[],
            &[3],
            &[1, 0],
            &[0, 1],
            &[2; 40],
            &[1, 0, 1, 0, 1, 0, 1],
            &[5, 4, 3, 2, 1, 0],
            b"mississippi",
        ];
        for text in cases {
            assert_eq!(
                sorted::<u8, u32>(text, 256),
                by_comparison(text),
                "{text:?}"
            );
            assert_eq!(
                sorted::<u8, u64>(text, 256),
                by_comparison(text),
                "{text:?}"
            );
        }
    }

    #[test]
    fn every_short_binary_text_is_sorted() {
        for n in 1..=12 {
            for bits in 0u32..1 << n {
                let text: Vec<u8> = (0..n).map(|i| ((bits >> i) & 1) as u8).collect();
                assert_eq!(
                    sorted::<u8, u32>(&text, 2),
                    by_comparison(&text),
                    "{text:?}"
                );
            }
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(200))]

        #[test]
        fn random_texts_are_sorted(
            alphabet_size in 1u8..6,
            raw in proptest::collection::vec(any::<u8>(), 1..600),
        ) {
            let text: Vec<u8> = raw.iter().map(|&s| s % alphabet_size).collect();
            prop_assert_eq!(sorted::<u8, u32>(&text, alphabet_size.into()), by_comparison(&text));
            let wide: Vec<u32> = text.iter().map(|&s| u32::from(s) * 300).collect();
            let wide_alphabet = 300 * usize::from(alphabet_size);
            prop_assert_eq!(sorted::<u32, u64>(&wide, wide_alphabet), by_comparison(&wide));
        }

        #[test]
        fn repetitive_texts_are_sorted(
            pattern in proptest::collection::vec(0u8..3, 1..8),
            repeats in 1usize..80,
            flips in proptest::collection::vec(any::<usize>(), 0..3),
        ) {
            let mut text: Vec<u8> = pattern.iter().copied().cycle().take(pattern.len() * repeats).collect();
            let n = text.len();
            for flip in flips {
                text[flip % n] = (text[flip % n] + 1) % 3;
            }
            prop_assert_eq!(sorted::<u8, u32>(&text, 3), by_comparison(&text));
        }
    }
}
