//! The linear-time LZ76 count against the quadratic algorithm of Kaspar &
//! Schuster (1987, Phys. Rev. A 36:842) it replaces, and that one against
//! the definition of the parsing: the examples of the paper, degenerate and
//! every short sequence, structured words, symbols of other types, the MFPT
//! records of `testdata/`, and random binary and multi-level sequences up
//! to 10⁴ symbols.

use crate::common;

use common::kaspar_schuster::kaspar_schuster_count;
use common::load_real;
use common::lz76_definition::count_by_definition;
use epicyclic_signal::lempel_ziv::{lempel_ziv, lz76_count, symbolise};
use proptest::prelude::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn bits(text: &str) -> Vec<u8> {
    text.bytes().map(|b| b - b'0').collect()
}

/// `n` random symbols 0…alphabet_size − 1 from `seed`.
fn random_symbols(seed: u64, alphabet_size: u8, n: usize) -> Vec<u8> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..n).map(|_| rng.random_range(0..alphabet_size)).collect()
}

fn assert_matches_the_quadratic_count(symbols: &[u8]) {
    assert_eq!(
        lz76_count(symbols),
        kaspar_schuster_count(symbols),
        "{} symbols starting {:?}",
        symbols.len(),
        &symbols[..symbols.len().min(40)]
    );
}

#[test]
fn classic_sequences_match_both_references() {
    // Counts given by Kaspar & Schuster (1987).
    for (text, count) in [
        ("1001111011000010", 6),
        ("0001101001000101", 6),
        ("1010101010101010", 3),
        ("0000000000000000", 2),
    ] {
        let symbols = bits(text);
        assert_eq!(lz76_count(&symbols), count, "{text}");
        assert_eq!(kaspar_schuster_count(&symbols), count, "{text}");
        assert_eq!(count_by_definition(&symbols), count, "{text}");
    }
}

#[test]
fn degenerate_sequences_match_the_quadratic_count() {
    assert_eq!(lz76_count::<u8>(&[]), 0);
    for symbol in [0u8, 1, 7, 255] {
        assert_eq!(lz76_count(&[symbol]), 1);
        assert_eq!(lz76_count(&[symbol, symbol]), 2);
    }
    for pair in [[0u8, 1], [1, 0], [3, 200]] {
        assert_eq!(lz76_count(&pair), 2);
    }
    for n in (1..300).chain([4_999, 10_000]) {
        // All equal: the first symbol, then one copy of it to the end.
        let constant = vec![4u8; n];
        assert_eq!(lz76_count(&constant), n.min(2));
        assert_matches_the_quadratic_count(&constant);
        // Alternating: 0, 1, then one copy of them to the end.
        let alternating: Vec<u8> = (0..n).map(|i| (i % 2) as u8).collect();
        assert_eq!(lz76_count(&alternating), n.min(3));
        assert_matches_the_quadratic_count(&alternating);
        // A cycle of three: 0, 1, 2, then the copy.
        let cycle: Vec<u8> = (0..n).map(|i| (i % 3) as u8).collect();
        assert_eq!(lz76_count(&cycle), n.min(4));
        assert_matches_the_quadratic_count(&cycle);
    }
    for (seed, period) in (0..40).zip((1..20).cycle()) {
        let pattern = random_symbols(seed, 2 + (seed % 5) as u8, period);
        for n in [period, 2 * period + 1, 1_000, 9_973] {
            let periodic: Vec<u8> = pattern.iter().copied().cycle().take(n).collect();
            assert_matches_the_quadratic_count(&periodic);
        }
    }
}

#[test]
fn every_short_sequence_matches_the_definition_and_the_quadratic_count() {
    for (alphabet_size, longest) in [(2u32, 14), (3, 9), (4, 7)] {
        for n in 1..=longest {
            for index in 0..alphabet_size.pow(n) {
                let symbols: Vec<u8> = (0..n)
                    .map(|k| (index / alphabet_size.pow(k) % alphabet_size) as u8)
                    .collect();
                let expected = count_by_definition(&symbols);
                assert_eq!(kaspar_schuster_count(&symbols), expected, "{symbols:?}");
                assert_eq!(lz76_count(&symbols), expected, "{symbols:?}");
            }
        }
    }
}

#[test]
fn structured_words_match_the_quadratic_count() {
    let n = 10_000;
    // Thue–Morse: the parity of the number of ones of the index.
    let thue_morse: Vec<u8> = (0..n).map(|i: usize| (i.count_ones() % 2) as u8).collect();
    assert_matches_the_quadratic_count(&thue_morse);
    // Fibonacci word: the fixed point of 0 → 01, 1 → 0.
    let mut fibonacci = vec![0u8];
    while fibonacci.len() < n {
        fibonacci = fibonacci
            .iter()
            .flat_map(|&s| if s == 0 { vec![0, 1] } else { vec![0] })
            .collect();
    }
    assert_matches_the_quadratic_count(&fibonacci[..n]);
    // The ruler sequence over three symbols, and runs of growing length.
    let ruler: Vec<u8> = (1..=n).map(|i| (i.trailing_zeros() % 3) as u8).collect();
    assert_matches_the_quadratic_count(&ruler);
    let runs: Vec<u8> = (0..150)
        .flat_map(|k| std::iter::repeat_n((k % 4) as u8, k))
        .collect();
    assert_matches_the_quadratic_count(&runs);
}

#[test]
fn symbols_of_other_types_match_the_quadratic_count() {
    let mut rng = ChaCha8Rng::seed_from_u64(1976);
    // More than 256 distinct symbols: codes wider than a byte.
    let levels: Vec<u16> = (0..5_000).map(|_| rng.random_range(0..700)).collect();
    assert_eq!(lz76_count(&levels), kaspar_schuster_count(&levels));
    let signed: Vec<i64> = levels.iter().map(|&l| i64::from(l % 5) - 2).collect();
    assert_eq!(lz76_count(&signed), kaspar_schuster_count(&signed));
    let words: Vec<String> = levels.iter().map(|l| format!("level {}", l % 6)).collect();
    assert_eq!(lz76_count(&words), kaspar_schuster_count(&words));
    // NaNs equal nothing, not even themselves.
    let reals: Vec<f64> = levels
        .iter()
        .map(|&l| {
            if l % 50 == 0 {
                f64::NAN
            } else {
                f64::from(l % 3)
            }
        })
        .collect();
    assert_eq!(lz76_count(&reals), kaspar_schuster_count(&reals));
    assert_eq!(lz76_count(&[f64::NAN; 3]), 3);
}

/// The MFPT records of `testdata/` with their counts for 2, 3 and 8
/// levels, as given by the quadratic count of Kaspar & Schuster (about ten
/// seconds a record and a level in the test profile, too slow to repeat
/// here in full).
const MFPT_COUNTS: [(&str, [(usize, usize); 3]); 3] = [
    (
        "mfpt/OuterRaceFault_1_2s_f32.npy",
        [(2, 10_986), (3, 17_173), (8, 31_425)],
    ),
    (
        "mfpt/InnerRaceFault_vload_2_2s_f32.npy",
        [(2, 5_652), (3, 8_721), (8, 15_649)],
    ),
    (
        "mfpt/baseline_1_2s_f32.npy",
        [(2, 10_362), (3, 16_337), (8, 30_592)],
    ),
];

#[test]
fn mfpt_records_match_the_quadratic_count() {
    for (record, counts) in MFPT_COUNTS {
        let signal = load_real(record);
        for (levels, count) in counts {
            let symbols = symbolise(&signal, levels).expect("finite record");
            assert_eq!(lz76_count(&symbols), count, "{record}, {levels} levels");
            let complexity = lempel_ziv(&signal, levels).expect("finite record");
            assert_eq!(complexity.count, count, "{record}, {levels} levels");
            // The first 2¹⁴ symbols against the quadratic count itself.
            let head = &symbols[..1 << 14];
            assert_eq!(
                lz76_count(head),
                kaspar_schuster_count(head),
                "{record}, {levels} levels, first 2^14 symbols"
            );
        }
    }
}

/// Where [`MFPT_COUNTS`] come from: the quadratic count on the whole
/// records (about 90 s in the test profile, so run on request:
/// `cargo test -p epicyclic-signal -- --ignored`).
#[test]
#[ignore]
fn mfpt_counts_are_those_of_the_quadratic_count_on_the_whole_records() {
    for (record, counts) in MFPT_COUNTS {
        let signal = load_real(record);
        for (levels, count) in counts {
            let symbols = symbolise(&signal, levels).expect("finite record");
            assert_eq!(
                kaspar_schuster_count(&symbols),
                count,
                "{record}, {levels} levels"
            );
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn random_binary_sequences_match_the_quadratic_count(
        seed in any::<u64>(),
        n in 1usize..=10_000,
    ) {
        let symbols = random_symbols(seed, 2, n);
        prop_assert_eq!(lz76_count(&symbols), kaspar_schuster_count(&symbols));
    }

    #[test]
    fn random_multilevel_sequences_match_the_quadratic_count(
        seed in any::<u64>(),
        alphabet_size in prop_oneof![3u8..=8, Just(255u8)],
        n in 1usize..=10_000,
    ) {
        let symbols = random_symbols(seed, alphabet_size, n);
        prop_assert_eq!(lz76_count(&symbols), kaspar_schuster_count(&symbols));
    }

    #[test]
    fn symbolised_random_signals_match_the_quadratic_count(
        seed in any::<u64>(),
        levels in 2usize..=8,
        n in 2usize..=10_000,
    ) {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let signal: Vec<f64> = (0..n)
            .map(|i| (0.05 * i as f64).sin() + rng.random::<f64>() - 0.5)
            .collect();
        let symbols = symbolise(&signal, levels).expect("finite signal");
        let complexity = lempel_ziv(&signal, levels).expect("finite signal");
        prop_assert_eq!(complexity.count, kaspar_schuster_count(&symbols));
    }

    #[test]
    fn near_periodic_sequences_match_the_quadratic_count(
        seed in any::<u64>(),
        alphabet_size in 2u8..=8,
        period in 1usize..40,
        n in 1usize..=10_000,
        changes in 0usize..20,
    ) {
        // A random pattern repeated, with a few symbols changed.
        let pattern = random_symbols(seed, alphabet_size, period);
        let mut symbols: Vec<u8> = pattern.iter().copied().cycle().take(n).collect();
        let mut rng = ChaCha8Rng::seed_from_u64(seed.wrapping_add(1));
        for _ in 0..changes {
            let at = rng.random_range(0..n);
            symbols[at] = rng.random_range(0..alphabet_size);
        }
        prop_assert_eq!(lz76_count(&symbols), kaspar_schuster_count(&symbols));
    }

    #[test]
    fn random_runs_match_the_quadratic_count(
        runs in proptest::collection::vec((0u8..8, 1usize..60), 1..300),
    ) {
        let symbols: Vec<u8> = runs
            .iter()
            .flat_map(|&(symbol, length)| std::iter::repeat_n(symbol, length))
            .collect();
        prop_assert_eq!(lz76_count(&symbols), kaspar_schuster_count(&symbols));
    }
}
