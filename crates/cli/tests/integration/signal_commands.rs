//! End-to-end checks of `epicyclic kurtogram`, `envelope` and `indicators`
//! on the reference files of `testdata/`.

use crate::common;

use common::{epicyclic, json_of};
use std::path::PathBuf;

fn testdata(relative: &str) -> String {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../testdata")
        .join(relative);
    assert!(path.is_file(), "missing test data file: {}", path.display());
    path.display().to_string()
}

#[test]
fn kurtogram_reports_the_matlab_optimum_and_writes_its_run_folder() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let signal = testdata("kurtogram/voie1_signal.npy");
    let output = epicyclic(&[
        "kurtogram",
        "--input",
        &signal,
        "--fs",
        "100",
        "--nlevel",
        "8",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    let summary = json_of(&output);
    assert!((summary["kmax"].as_f64().unwrap() - 4.5230).abs() < 5e-5);
    assert_eq!(summary["level"].as_f64(), Some(6.0));
    assert_eq!(summary["center_frequency_hz"].as_f64(), Some(1.953125));
    assert_eq!(summary["bandwidth_hz"].as_f64(), Some(0.78125));
    assert_eq!(summary["row"].as_u64(), Some(11));
    assert_eq!(summary["column"].as_u64(), Some(24));
    for file in [
        "kurtogram.npy",
        "kurtogram_levels.npy",
        "kurtogram_frequencies_hz.npy",
        "kurtogram.png",
        "kurtogram.svg",
        "results.h5",
        "summary.json",
    ] {
        assert!(out.join(file).is_file(), "{file} missing");
    }
    common::assert_self_describing(&out);
    // The matrix file is 16 x 768 float64 (header + 98 304 bytes).
    let bytes = std::fs::read(out.join("kurtogram.npy")).unwrap();
    assert!(String::from_utf8_lossy(&bytes[..128]).contains("(16, 768)"));
}

#[test]
fn envelope_finds_the_outer_race_fault_of_a_real_bearing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("env");
    let signal = testdata("mfpt/OuterRaceFault_1_2s_f32.npy");
    let output = epicyclic(&[
        "envelope",
        "--input",
        &signal,
        "--fs",
        "97656",
        "--nlevel",
        "8",
        "--mark",
        "81.125,162.25",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    let summary = json_of(&output);
    let peaks: Vec<f64> = summary["peaks_hz"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert!(
        (peaks[0] - 81.125).abs() < 1.5,
        "strongest line {}",
        peaks[0]
    );
    assert!(out.join("squared_envelope_spectrum.png").is_file());
    assert!(out.join("band_envelope.npy").is_file());
    common::assert_self_describing(&out);
    let svg = std::fs::read_to_string(out.join("squared_envelope_spectrum.svg")).unwrap();
    assert!(svg.contains("81.125 Hz"), "fault marker label missing");
}

#[test]
fn envelope_of_a_chosen_band_matches_the_optimal_one() {
    let signal = testdata("kurtogram/voie1_signal.npy");
    let manual = json_of(&epicyclic(&[
        "envelope", "--input", &signal, "--fs", "100", "--nlevel", "8", "--fc", "1.95", "--bw",
        "0.8", "--json",
    ]));
    let auto = json_of(&epicyclic(&[
        "envelope", "--input", &signal, "--fs", "100", "--nlevel", "8", "--json",
    ]));
    assert_eq!(manual["center_frequency_hz"], auto["center_frequency_hz"]);
    assert_eq!(manual["peaks_hz"], auto["peaks_hz"]);
}

#[test]
fn indicators_report_every_indicator() {
    let signal = testdata("kurtogram/voie1_signal.npy");
    let summary = json_of(&epicyclic(&["indicators", "--input", &signal, "--json"]));
    for key in [
        "rms",
        "peak",
        "peak_to_peak",
        "crest_factor",
        "kurtosis",
        "skewness",
        "shape_factor",
        "impulse_factor",
        "fm4",
        "m6a",
        "m8a",
        "lempel_ziv",
        "lempel_ziv_count",
    ] {
        assert!(summary[key].is_number(), "{key} missing");
    }
    // FM4 of the mean-removed record equals its kurtosis (same formula).
    let fm4 = summary["fm4"].as_f64().unwrap();
    let kurtosis = summary["kurtosis"].as_f64().unwrap();
    assert!((fm4 - kurtosis).abs() < 1e-9 * kurtosis);
    let lz = summary["lempel_ziv"].as_f64().unwrap();
    assert!(lz > 0.0 && lz < 1.5);
}

#[test]
fn bad_input_gives_a_clear_error() {
    let signal = testdata("kurtogram/voie1_signal.npy");
    let no_rate = epicyclic(&["kurtogram", "--input", &signal]);
    assert!(!no_rate.status.success());
    assert!(String::from_utf8_lossy(&no_rate.stderr).contains("--fs"));
    let too_deep = epicyclic(&[
        "kurtogram",
        "--input",
        &signal,
        "--fs",
        "100",
        "--nlevel",
        "12",
    ]);
    assert!(!too_deep.status.success());
    assert!(String::from_utf8_lossy(&too_deep.stderr).contains("nlevel = 12"));
    let negative = epicyclic(&["kurtogram", "--input", &signal, "--fs=-5"]);
    assert!(String::from_utf8_lossy(&negative.stderr).contains("sampling_rate_hz"));
    let missing = epicyclic(&["indicators", "--input", "no/such/file.npy"]);
    assert!(!missing.status.success());
    assert!(String::from_utf8_lossy(&missing.stderr).contains("no/such/file.npy"));
}
