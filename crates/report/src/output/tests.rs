use super::*;
use epicyclic_signal::read::{Column, read_npy_bytes, read_npy_row};

/// A description of an array of `axes` dimensions for the tests.
fn info(name: &str, axes: usize) -> ArrayInfo {
    let dimensions: Vec<String> = (0..axes).map(|k| format!("axis_{k}")).collect();
    let names: Vec<&str> = dimensions.iter().map(String::as_str).collect();
    ArrayInfo::new(name, "1", format!("test array {name}")).dimensions(&names)
}

/// The bytes of `name` in the run folder `dir`.
fn bytes_of(dir: &tempfile::TempDir, name: &str) -> Vec<u8> {
    std::fs::read(dir.path().join(name)).unwrap()
}

/// The header dictionary of a `.npy` version 1.0 file (NumPy's
/// `numpy.lib.format`: magic, version, little-endian u16 length, text) and
/// the data after it.
fn npy_parts(bytes: &[u8]) -> (String, &[u8]) {
    assert_eq!(&bytes[..8], b"\x93NUMPY\x01\x00");
    let length = u16::from_le_bytes([bytes[8], bytes[9]]) as usize;
    let header = String::from_utf8(bytes[10..10 + length].to_vec()).unwrap();
    (header, &bytes[10 + length..])
}

fn temp_dir() -> tempfile::TempDir {
    tempfile::tempdir().expect("temporary directory")
}

#[test]
fn npy_files_read_back_with_an_independent_reader() {
    let dir = temp_dir();
    let mut out = OutputDir::create(dir.path()).unwrap();
    let matrix: Vec<f64> = (0..6).map(|i| i as f64 * 0.5 - 1.0).collect();
    out.write_array(info("matrix", 2), &[2, 3], &matrix)
        .unwrap();
    out.write_array(info("vector", 1), &[4], &[1.0, -2.0, 3.5, f64::MAX])
        .unwrap();
    out.finish(&serde_json::json!({})).unwrap();

    // read by the signal crate's .npy reader, written independently of
    // this encoder
    let bytes = bytes_of(&dir, "matrix.npy");
    assert!(npy_parts(&bytes).0.contains("'shape': (2, 3)"));
    assert_eq!(read_npy_row(&bytes, 1, "matrix").unwrap(), matrix[3..]);
    let column = read_npy_bytes(&bytes, &Column::Index(2), "matrix").unwrap();
    assert_eq!(column.samples, vec![matrix[2], matrix[5]]);
    let bytes = bytes_of(&dir, "vector.npy");
    let read = read_npy_bytes(&bytes, &Column::First, "vector").unwrap();
    assert_eq!(read.samples, vec![1.0, -2.0, 3.5, f64::MAX]);
}

#[test]
fn complex_npy_reads_back_as_complex128() {
    let dir = temp_dir();
    let mut out = OutputDir::create(dir.path()).unwrap();
    out.write_complex_array(info("band", 1), &[2], &[1.0, 2.0, -3.0, 0.25])
        .unwrap();
    out.finish(&serde_json::json!({})).unwrap();
    let bytes = bytes_of(&dir, "band.npy");
    let (header, data) = npy_parts(&bytes);
    assert!(
        header.contains("'descr': '<c16'") && header.contains("'shape': (2,)"),
        "{header}"
    );
    let values: Vec<f64> = data
        .chunks_exact(8)
        .map(|b| f64::from_le_bytes(b.try_into().unwrap()))
        .collect();
    assert_eq!(values, vec![1.0, 2.0, -3.0, 0.25], "(re, im) pairs");
}

#[test]
fn finish_writes_results_h5_with_every_array_and_summary_last() {
    let dir = temp_dir();
    let mut out = OutputDir::create(dir.path()).unwrap();
    out.write_array(info("a", 1), &[3], &[1.0, 2.0, 3.0])
        .unwrap();
    out.write_array(info("b", 2), &[2, 2], &[4.0, 5.0, 6.0, 7.0])
        .unwrap();
    out.finish(&serde_json::json!({"answer_m": 42.0})).unwrap();

    let h5 = hdf5_pure::File::open(dir.path().join("results.h5")).unwrap();
    assert_eq!(h5.dataset("b").unwrap().shape().unwrap(), vec![2, 2]);
    assert_eq!(
        h5.dataset("a").unwrap().read_f64().unwrap(),
        vec![1.0, 2.0, 3.0]
    );
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("summary.json")).unwrap())
            .unwrap();
    assert_eq!(summary["answer_m"], 42.0);
    let leftovers: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().contains("partial"))
        .collect();
    assert!(leftovers.is_empty(), "temporary files left behind");
}

#[test]
fn shape_mismatch_and_bad_names_are_errors() {
    let dir = temp_dir();
    let mut out = OutputDir::create(dir.path()).unwrap();
    let err = out.write_array(info("x", 2), &[2, 2], &[1.0]).unwrap_err();
    assert!(err.to_string().contains("needs 4 values, got 1"), "{err}");
    let err = out.write_bytes("../escape", b"").unwrap_err();
    assert!(matches!(err, Error::BadName(_)));
    out.write_array(info("y", 1), &[1], &[1.0]).unwrap();
    let err = out.write_array(info("y", 1), &[1], &[2.0]).unwrap_err();
    assert!(matches!(err, Error::DuplicateArray(_)), "{err}");
    let err = out
        .write_complex_array(info("y", 1), &[1], &[2.0, 0.0])
        .unwrap_err();
    assert!(matches!(err, Error::DuplicateArray(_)), "{err}");
}

/// Names and contents of the files in `folder`, sorted.
fn contents(folder: &std::path::Path) -> Vec<(String, Vec<u8>)> {
    let mut files: Vec<(String, Vec<u8>)> = std::fs::read_dir(folder)
        .unwrap()
        .map(|e| {
            let e = e.unwrap();
            (
                e.file_name().to_string_lossy().to_string(),
                std::fs::read(e.path()).unwrap(),
            )
        })
        .collect();
    files.sort();
    files
}

/// Writes a complete run folder at `root` with `arrays` arrays named
/// `prefix_k` and a summary naming the run.
fn complete_run(root: &std::path::Path, prefix: &str, arrays: usize) {
    let mut out = OutputDir::create(root).unwrap();
    for k in 0..arrays {
        out.write_array(info(&format!("{prefix}_{k}"), 1), &[2], &[k as f64, 1.0])
            .unwrap();
    }
    out.finish(&serde_json::json!({ "run": prefix })).unwrap();
}

#[test]
fn a_second_run_into_a_folder_replaces_it_whole() {
    // defect: the files of a first run that the second does not write
    // stayed beside the second's results
    let dir = temp_dir();
    let root = dir.path().join("run");
    complete_run(&root, "first", 3);
    complete_run(&root, "second", 1);
    let names: Vec<String> = contents(&root).into_iter().map(|(n, _)| n).collect();
    assert_eq!(
        names,
        ["results.h5", "second_0.npy", "summary.json"],
        "nothing of the first run is left"
    );
    let siblings: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
    assert_eq!(siblings.len(), 1, "no staging or replaced folder is left");
}

#[test]
fn an_interrupted_run_leaves_the_previous_folder_as_it_was() {
    // defect: a run stopped half way left new arrays beside the old summary
    let dir = temp_dir();
    let root = dir.path().join("run");
    complete_run(&root, "first", 2);
    let before = contents(&root);
    let mut out = OutputDir::create(&root).unwrap();
    out.write_array(info("second_0", 1), &[1], &[7.0]).unwrap();
    // the process dies here: nothing runs after, not even the destructor
    std::mem::forget(out);
    assert_eq!(contents(&root), before);
    // the next run cleans the stale staging folder up and completes
    complete_run(&root, "third", 1);
    let siblings: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
    assert_eq!(siblings.len(), 1);
}

#[test]
fn a_folder_is_the_previous_complete_run_or_absent_wherever_a_run_stops() {
    // 200 random cases: an optional previous run, then a run that stops
    // (dies without cleanup, fails and is dropped, or completes) after a
    // random number of arrays; the folder must then be exactly the previous
    // run, absent (no previous run and none completed), or the new complete
    // run — never a mix.
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(22);
    for case in 0..200 {
        let dir = temp_dir();
        let root = dir.path().join("run");
        let previous = rng.random_bool(0.7).then(|| {
            complete_run(&root, "old", rng.random_range(1..5));
            contents(&root)
        });
        let arrays = rng.random_range(0..6);
        let stop_after = rng.random_range(0..=arrays);
        let ending = rng.random_range(0..3);
        let mut out = OutputDir::create(&root).unwrap();
        for k in 0..stop_after {
            out.write_array(info(&format!("new_{k}"), 1), &[1], &[k as f64])
                .unwrap();
        }
        let completed = match ending {
            0 => {
                std::mem::forget(out);
                false
            }
            1 => {
                drop(out);
                false
            }
            _ => {
                out.finish(&serde_json::json!({ "run": "new" })).unwrap();
                true
            }
        };
        let now = root.exists().then(|| contents(&root));
        if completed {
            let names: Vec<String> = now.unwrap().into_iter().map(|(n, _)| n).collect();
            assert!(
                names.iter().all(|n| !n.starts_with("old_")),
                "case {case}: {names:?}"
            );
            assert!(names.contains(&"summary.json".to_string()), "case {case}");
        } else {
            assert_eq!(now, previous, "case {case}: the folder changed");
        }
    }
}

#[test]
fn every_dataset_carries_units_description_dimensions_and_sampling() {
    // defect: results.h5 had no attributes at all
    let dir = temp_dir();
    let mut out = OutputDir::create(dir.path()).unwrap();
    let time = ArrayInfo::new("time_s", "s", "sample instants")
        .dimensions(&["time"])
        .sampled(4.0, "time_s");
    out.write_array(time, &[3], &[0.0, 0.25, 0.5]).unwrap();
    let force = ArrayInfo::new("force_n", "N", "mesh force of each planet")
        .dimensions(&["planet", "time"])
        .sampled(4.0, "time_s");
    out.write_array(force, &[2, 3], &[1.0; 6]).unwrap();
    out.finish(&serde_json::json!({})).unwrap();

    let h5 = hdf5_pure::File::open(dir.path().join("results.h5")).unwrap();
    let attrs = h5.dataset("force_n").unwrap().attrs().unwrap();
    let text = |key: &str| match &attrs[key] {
        hdf5_pure::AttrValue::String(s) => s.clone(),
        other => panic!("{key}: {other:?}"),
    };
    assert_eq!(text("units"), "N");
    assert_eq!(text("description"), "mesh force of each planet");
    assert_eq!(text("dimensions"), "planet,time");
    assert_eq!(text("time_axis"), "time_s");
    assert!(matches!(attrs["sampling_rate_hz"], hdf5_pure::AttrValue::F64(r) if r == 4.0));
}

#[test]
fn integers_stay_integers_and_complex_is_one_element_type_in_both_files() {
    // defects: tooth numbers were stored as float64; a complex array was
    // complex128 in .npy but a real (n, 2) array in HDF5
    let dir = temp_dir();
    let mut out = OutputDir::create(dir.path()).unwrap();
    out.write_integer_array(info("gauge_teeth", 1), &[3], &[1, 50, 100])
        .unwrap();
    out.write_complex_array(info("band", 1), &[2], &[1.0, 2.0, -3.0, 0.25])
        .unwrap();
    out.finish(&serde_json::json!({})).unwrap();

    let bytes = bytes_of(&dir, "gauge_teeth.npy");
    assert!(npy_parts(&bytes).0.contains("'descr': '<i8'"));
    let read = read_npy_bytes(&bytes, &Column::First, "gauge_teeth").unwrap();
    assert_eq!(read.samples, vec![1.0, 50.0, 100.0]);
    let h5 = hdf5_pure::File::open(dir.path().join("results.h5")).unwrap();
    let teeth = h5.dataset("gauge_teeth").unwrap();
    assert_eq!(teeth.dtype().unwrap(), hdf5_pure::DType::I64);
    assert_eq!(teeth.read_i64().unwrap(), vec![1, 50, 100]);
    let band = h5.dataset("band").unwrap();
    assert_eq!(
        band.shape().unwrap(),
        vec![2],
        "one element per complex value"
    );
    assert_eq!(
        band.dtype().unwrap(),
        hdf5_pure::DType::Compound(vec![
            ("r".to_string(), hdf5_pure::DType::F64),
            ("i".to_string(), hdf5_pure::DType::F64),
        ])
    );
    let raw = band.read_raw().unwrap();
    let values: Vec<f64> = raw
        .chunks_exact(8)
        .map(|b| f64::from_le_bytes(b.try_into().unwrap()))
        .collect();
    assert_eq!(values, vec![1.0, 2.0, -3.0, 0.25]);
}

/// CRC-32 of zlib (reflected polynomial 0xEDB88320, initial and final
/// value 0xFFFFFFFF), bit by bit: the definition, independent of the
/// table-driven implementation the manifest uses.
fn crc32_bitwise(bytes: &[u8]) -> u32 {
    let mut crc = 0xFFFF_FFFFu32;
    for &byte in bytes {
        crc ^= u32::from(byte);
        for _ in 0..8 {
            let mask = (crc & 1).wrapping_neg();
            crc = (crc >> 1) ^ (0xEDB8_8320 & mask);
        }
    }
    !crc
}

#[test]
fn the_manifest_lists_every_file_with_its_size_checksum_and_array_description() {
    // the check value of CRC-32/ISO-HDLC (Greg Cook's CRC catalogue)
    assert_eq!(crc32_bitwise(b"123456789"), 0xCBF4_3926);
    let dir = temp_dir();
    let mut out = OutputDir::create(dir.path()).unwrap();
    out.write_config_echo("[operating]\n").unwrap();
    out.write_array(
        ArrayInfo::new("strain", "1", "root strain")
            .dimensions(&["gauge", "time"])
            .sampled(8192.0, "time_s"),
        &[1, 2],
        &[1e-6, 2e-6],
    )
    .unwrap();
    out.finish(&serde_json::json!({ "duration_s": 1.0 }))
        .unwrap();

    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("summary.json")).unwrap())
            .unwrap();
    assert_eq!(summary["duration_s"], 1.0, "the summary's own keys stay");
    let files = summary["files"].as_array().unwrap();
    let paths: Vec<&str> = files.iter().map(|f| f["path"].as_str().unwrap()).collect();
    assert_eq!(paths, ["config.toml", "results.h5", "strain.npy"]);
    for entry in files {
        let bytes = std::fs::read(dir.path().join(entry["path"].as_str().unwrap())).unwrap();
        assert_eq!(entry["size_bytes"], bytes.len());
        assert_eq!(
            entry["crc32"].as_str().unwrap(),
            format!("{:08x}", crc32_bitwise(&bytes))
        );
    }
    let strain = &files[2]["array"];
    assert_eq!(strain["shape"], serde_json::json!([1, 2]));
    assert_eq!(strain["dtype"], "float64");
    assert_eq!(strain["units"], "1");
    assert_eq!(strain["sampling"]["sampling_rate_hz"], 8192.0);
}

#[test]
fn a_description_that_does_not_fit_its_array_is_refused() {
    let dir = temp_dir();
    let mut out = OutputDir::create(dir.path()).unwrap();
    let too_few = ArrayInfo::new("a", "m", "a length").dimensions(&["gauge"]);
    let err = out.write_array(too_few, &[2, 2], &[0.0; 4]).unwrap_err();
    assert!(err.to_string().contains("names 1 dimensions"), "{err}");
    let no_time = ArrayInfo::new("b", "m", "a length")
        .dimensions(&["gauge"])
        .sampled(10.0, "time_s");
    let err = out.write_array(no_time, &[2], &[0.0; 2]).unwrap_err();
    assert!(
        err.to_string().contains("without a 'time' dimension"),
        "{err}"
    );
    let bad_rate = ArrayInfo::new("c", "m", "a length")
        .dimensions(&["time"])
        .sampled(f64::NAN, "time_s");
    let err = out.write_array(bad_rate, &[2], &[0.0; 2]).unwrap_err();
    assert!(err.to_string().contains("sampling_rate_hz = NaN"), "{err}");
    let undescribed = ArrayInfo::new("d", "m", " ").dimensions(&["time"]);
    let err = out.write_array(undescribed, &[2], &[0.0; 2]).unwrap_err();
    assert!(err.to_string().contains("has no description"), "{err}");
}
