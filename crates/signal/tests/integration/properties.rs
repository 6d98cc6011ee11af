//! Property tests: Lempel–Ziv limits, readers fed random bytes, and typed
//! errors (never panics) on degenerate signals.

use epicyclic_signal::error::SignalError;
use epicyclic_signal::indicators::StatisticalIndicators;
use epicyclic_signal::lempel_ziv::{lempel_ziv, lz76_count, normalised_complexity};
use epicyclic_signal::read::{Column, Format, rate_from_times, read_bytes, read_npy_row};
use epicyclic_signal::{FastKurtogram, KurtogramOptions};
use proptest::prelude::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A `.npy` version 1.0 file (NumPy's `numpy.lib.format`): the magic, the
/// header dictionary with `descr`, `fortran_order` and `shape` (the text
/// given, unchecked), then `payload`.
fn npy_file(descr: &str, fortran: bool, shape: &str, payload: &[u8]) -> Vec<u8> {
    let order = if fortran { "True" } else { "False" };
    let header = format!("{{'descr': '{descr}', 'fortran_order': {order}, 'shape': {shape}, }}\n");
    let mut bytes = b"\x93NUMPY\x01\x00".to_vec();
    bytes.extend_from_slice(&(header.len() as u16).to_le_bytes());
    bytes.extend_from_slice(header.as_bytes());
    bytes.extend_from_slice(payload);
    bytes
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn periodic_sequences_have_vanishing_normalised_complexity(
        pattern in proptest::collection::vec(0u8..2, 1..12)
    ) {
        let n = 20_000;
        let sequence: Vec<u8> = (0..n).map(|i| pattern[i % pattern.len()]).collect();
        let c = normalised_complexity(lz76_count(&sequence), n, 2).unwrap();
        prop_assert!(c < 0.02, "normalised complexity {c}");
    }

}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(16))]

    #[test]
    fn coin_flips_have_normalised_complexity_near_one(seed in any::<u64>()) {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let n = 20_000;
        let sequence: Vec<u8> = (0..n).map(|_| u8::from(rng.random::<bool>())).collect();
        let c = normalised_complexity(lz76_count(&sequence), n, 2).unwrap();
        prop_assert!((c - 1.0).abs() < 0.1, "normalised complexity {c}");
    }

    #[test]
    fn count_is_at_most_the_length_and_grows_by_at_most_one(
        sequence in proptest::collection::vec(0u8..3, 1..200)
    ) {
        let full = lz76_count(&sequence);
        let shorter = lz76_count(&sequence[..sequence.len() - 1]);
        prop_assert!(full <= sequence.len());
        prop_assert!(full >= shorter && full <= shorter + 1);
    }

    #[test]
    fn readers_never_panic_on_random_bytes(bytes in proptest::collection::vec(any::<u8>(), 0..600)) {
        for format in [Format::Npy, Format::Csv, Format::Wav] {
            let _ = read_bytes(&bytes, format, &Column::First, "random");
            let _ = read_bytes(&bytes, format, &Column::Index(3), "random");
        }
    }

    #[test]
    fn wav_reader_never_panics_on_corrupted_files(
        edits in proptest::collection::vec((0usize..64, any::<u8>()), 1..6)
    ) {
        let mut bytes = small_wav();
        for (position, value) in edits {
            bytes[position] = value;
        }
        let _ = read_bytes(&bytes, Format::Wav, &Column::First, "corrupted");
    }

    #[test]
    fn readers_never_panic_on_corrupted_npy_headers(
        shape in "[0-9, ()L]{0,24}",
        descr in "[<>|=]?[a-z][0-9]{1,2}",
        tail in proptest::collection::vec(any::<u8>(), 0..64),
    ) {
        let bytes = npy_file(&descr, false, &shape, &tail);
        let _ = read_bytes(&bytes, Format::Npy, &Column::First, "corrupted");
    }

    #[test]
    fn kurtogram_never_panics(samples in proptest::collection::vec(-1e6f64..1e6, 0..2000), nlevel in 0usize..5) {
        if let Ok(plan) = FastKurtogram::new(KurtogramOptions { nlevel, ..KurtogramOptions::default() })
            && let Ok(k) = plan.compute(&samples, 1000.0) {
                prop_assert!(k.matrix.iter().all(|v| v.is_finite() && *v >= 0.0));
                prop_assert!(k.optimum.kmax.is_finite());
            }
    }
}

fn small_wav() -> Vec<u8> {
    let spec = hound::WavSpec {
        channels: 2,
        sample_rate: 8000,
        bits_per_sample: 16,
        sample_format: hound::SampleFormat::Int,
    };
    let mut cursor = std::io::Cursor::new(Vec::new());
    {
        let mut writer = hound::WavWriter::new(&mut cursor, spec).unwrap();
        for v in [100i16, 16384, -200, -16384, 7, 8, 9, 10, 11, 12] {
            writer.write_sample(v).unwrap();
        }
        writer.finalize().unwrap();
    }
    cursor.into_inner()
}

fn kurtogram_error(samples: &[f64], fs: f64, nlevel: usize) -> SignalError {
    let plan = FastKurtogram::new(KurtogramOptions {
        nlevel,
        ..KurtogramOptions::default()
    })
    .unwrap();
    plan.compute(samples, fs).unwrap_err()
}

#[test]
fn degenerate_signals_give_typed_errors_naming_the_problem() {
    let ramp: Vec<f64> = (0..4096).map(|i| (i as f64 * 0.1).sin()).collect();
    assert!(matches!(
        kurtogram_error(&[], 1.0, 2),
        SignalError::Empty { .. }
    ));
    assert!(matches!(
        kurtogram_error(&vec![2.5; 4096], 1.0, 2),
        SignalError::Constant { value, .. } if value == 2.5
    ));
    let mut with_nan = ramp.clone();
    with_nan[17] = f64::NAN;
    assert!(matches!(
        kurtogram_error(&with_nan, 1.0, 2),
        SignalError::NonFinite { index: 17, .. }
    ));
    let mut with_inf = ramp.clone();
    with_inf[5] = f64::INFINITY;
    assert!(matches!(
        kurtogram_error(&with_inf, 1.0, 2),
        SignalError::NonFinite { index: 5, .. }
    ));
    let short = kurtogram_error(&ramp, 1.0, 6);
    assert!(matches!(short, SignalError::TooShort { length: 4096, .. }));
    assert!(short.to_string().contains("nlevel = 6"), "{short}");
    for fs in [0.0, -100.0, f64::NAN] {
        let error = kurtogram_error(&ramp, fs, 2);
        assert!(error.to_string().contains("sampling_rate_hz"), "{error}");
    }
    assert!(
        FastKurtogram::new(KurtogramOptions {
            nlevel: 0,
            ..KurtogramOptions::default()
        })
        .is_err()
    );
    let plan = FastKurtogram::new(KurtogramOptions {
        nlevel: 2,
        ..KurtogramOptions::default()
    })
    .unwrap();
    let mut band = plan.band_at(3, 0, 1.0).unwrap();
    band.index = usize::MAX;
    assert!(plan.band_envelope(&ramp, 1.0, &band).is_err());
    band.row = 99;
    assert!(plan.band_envelope(&ramp, 1.0, &band).is_err());
    assert!(lempel_ziv(&[], 2).is_err());
    assert!(StatisticalIndicators::compute(&[f64::NAN, 1.0]).is_err());
}

#[test]
fn readers_parse_each_format() {
    // .npy int16, 2-D, second column.
    let payload: Vec<u8> = [1i16, -2, 3, -4, 5, -6]
        .iter()
        .flat_map(|v| v.to_le_bytes())
        .collect();
    let npy = npy_file("<i2", false, "(3, 2)", &payload);
    let column = read_bytes(&npy, Format::Npy, &Column::Index(1), "npy").unwrap();
    assert_eq!(column.samples, vec![-2.0, -4.0, -6.0]);
    assert!(read_bytes(&npy, Format::Npy, &Column::Index(2), "npy").is_err());

    // CSV with a time column giving the sampling rate.
    let csv = "time,accel\n0.000,1.5\n0.001,-2\n0.002,3.25\n";
    let signal = read_bytes(
        csv.as_bytes(),
        Format::Csv,
        &Column::Name("accel".into()),
        "csv",
    )
    .unwrap();
    assert_eq!(signal.samples, vec![1.5, -2.0, 3.25]);
    assert!((signal.sampling_rate_hz.unwrap() - 1000.0).abs() < 1e-9);
    let first = read_bytes(csv.as_bytes(), Format::Csv, &Column::First, "csv").unwrap();
    assert_eq!(first.samples, signal.samples);
    let error = read_bytes(
        csv.as_bytes(),
        Format::Csv,
        &Column::Name("x".into()),
        "csv",
    )
    .unwrap_err();
    assert!(error.to_string().contains("accel"), "{error}");
    let plain = read_bytes(b"1\n2\n3\n", Format::Csv, &Column::Index(0), "csv").unwrap();
    assert_eq!(plain.samples, vec![1.0, 2.0, 3.0]);
    assert_eq!(plain.sampling_rate_hz, None);
    // the rate of a run folder's instants: one over their uniform spacing
    let instants: Vec<f64> = (0..5).map(|k| k as f64 / 8750.0).collect();
    assert!((rate_from_times(&instants, "time_s").unwrap() - 8750.0).abs() < 1e-6);
    for bad in [&[0.0][..], &[0.0, 0.1, 0.3], &[0.2, 0.1]] {
        assert!(rate_from_times(bad, "time_s").is_err(), "{bad:?}");
    }

    // WAV, 16-bit stereo, second channel.
    let wav = read_bytes(&small_wav(), Format::Wav, &Column::Index(1), "wav").unwrap();
    assert_eq!(wav.samples[..2], [0.5, -0.5]);
    assert_eq!(wav.sampling_rate_hz, Some(8000.0));
}

/// A 2-D array with more columns than rows (a run folder's `strain.npy`,
/// gauges × samples) is refused unless a column is named: read as rows =
/// samples it would be a few samples of the wrong thing (0.3.0 analysed a
/// 3 × 2000 array as 3 samples without a word).
#[test]
fn a_wide_array_is_refused_unless_a_column_is_named() {
    let (rows, columns) = (3usize, 2000usize);
    let payload: Vec<u8> = (0..rows * columns)
        .flat_map(|k| (k as f64).to_le_bytes())
        .collect();
    let bytes = npy_file("<f8", false, &format!("({rows}, {columns})"), &payload);
    let err = read_bytes(&bytes, Format::Npy, &Column::First, "strain.npy").unwrap_err();
    assert!(err.to_string().contains("more columns than rows"), "{err}");
    let named = read_bytes(&bytes, Format::Npy, &Column::Index(5), "strain.npy").unwrap();
    assert_eq!(named.samples, vec![5.0, 2005.0, 4005.0]);
}

/// A row of a channels × samples array (a run folder's `strain.npy`) in C
/// and in Fortran order, a 1-D array as its one row, and a row the array
/// does not have.
#[test]
fn a_row_of_a_channels_by_samples_array_is_read_in_either_order() {
    // the 2 × 3 matrix [[0, 1, 2], [10, 11, 12]]
    let words =
        |values: &[f64]| -> Vec<u8> { values.iter().flat_map(|v| v.to_le_bytes()).collect() };
    let c_order = npy_file(
        "<f8",
        false,
        "(2, 3)",
        &words(&[0.0, 1.0, 2.0, 10.0, 11.0, 12.0]),
    );
    let fortran = npy_file(
        "<f8",
        true,
        "(2, 3)",
        &words(&[0.0, 10.0, 1.0, 11.0, 2.0, 12.0]),
    );
    for bytes in [&c_order, &fortran] {
        assert_eq!(read_npy_row(bytes, 1, "m").unwrap(), vec![10.0, 11.0, 12.0]);
        assert_eq!(read_npy_row(bytes, 0, "m").unwrap(), vec![0.0, 1.0, 2.0]);
        let err = read_npy_row(bytes, 2, "m").unwrap_err();
        assert!(err.to_string().contains("the array has 2 rows"), "{err}");
    }
    let vector = npy_file("<f8", false, "(3,)", &words(&[4.0, 5.0, 6.0]));
    assert_eq!(read_npy_row(&vector, 0, "v").unwrap(), vec![4.0, 5.0, 6.0]);
    assert!(read_npy_row(&vector, 1, "v").is_err());
}
