//! Shared by the command-line integration tests: runs the built binary.

use std::process::{Command, Output};

/// Runs `epicyclic ARGS…` (the binary built for these tests) and returns
/// its exit status, stdout and stderr.
pub fn epicyclic(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_epicyclic"))
        .args(args)
        .output()
        .expect("the epicyclic binary runs")
}

/// The JSON object a successful command printed on stdout; fails the test
/// with the command's stderr if it did not succeed or printed no JSON.
pub fn json_of(output: &Output) -> serde_json::Value {
    assert!(
        output.status.success(),
        "command failed: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    serde_json::from_slice(&output.stdout).expect("one JSON object on stdout")
}

/// Checks that the run folder `folder` describes itself: every dataset of
/// `results.h5` has `units`, a `description` and one dimension name per
/// axis; every signal (a dataset with `sampling_rate_hz`) names a time axis
/// that exists, is as long as the signal's `time` dimension and is spaced
/// by one over the rate; and the manifest of `summary.json` lists every
/// other file of the folder with its size and every dataset with its shape.
pub fn assert_self_describing(folder: &std::path::Path) {
    use hdf5_pure::AttrValue;
    let h5 = hdf5_pure::File::open(folder.join("results.h5")).expect("results.h5 opens");
    let summary: serde_json::Value =
        serde_json::from_slice(&std::fs::read(folder.join("summary.json")).unwrap()).unwrap();
    let files = summary["files"]
        .as_array()
        .expect("a manifest in summary.json");
    let mut on_disk: Vec<String> = std::fs::read_dir(folder)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n != "summary.json")
        .collect();
    on_disk.sort();
    let listed: Vec<&str> = files.iter().map(|f| f["path"].as_str().unwrap()).collect();
    assert_eq!(listed, on_disk, "the manifest lists every file");
    for entry in files {
        let size = std::fs::metadata(folder.join(entry["path"].as_str().unwrap()))
            .unwrap()
            .len();
        assert_eq!(entry["size_bytes"], size, "{entry}");
    }
    let names = h5.root().datasets().unwrap();
    assert!(!names.is_empty(), "results.h5 holds the arrays");
    for name in &names {
        let dataset = h5.dataset(name).unwrap();
        let shape = dataset.shape().unwrap();
        let attrs = dataset.attrs().unwrap();
        let text = |key: &str| match attrs.get(key) {
            Some(AttrValue::String(s)) => s.clone(),
            other => panic!("{name}: attribute {key} is {other:?}"),
        };
        text("units");
        assert!(!text("description").trim().is_empty(), "{name}");
        let dimensions: Vec<String> = text("dimensions").split(',').map(String::from).collect();
        assert_eq!(
            dimensions.len(),
            shape.len(),
            "{name}: {dimensions:?} for {shape:?}"
        );
        let entry = files
            .iter()
            .find(|f| f["path"] == format!("{name}.npy"))
            .unwrap_or_else(|| panic!("{name}.npy is in the manifest"));
        assert_eq!(entry["array"]["shape"], serde_json::json!(shape), "{name}");
        if let Some(AttrValue::F64(rate_hz)) = attrs.get("sampling_rate_hz") {
            let axis = text("time_axis");
            let time = h5.dataset(&axis).unwrap().read_f64().unwrap();
            let along = dimensions.iter().position(|d| d == "time").unwrap();
            assert_eq!(time.len() as u64, shape[along], "{name}: time axis {axis}");
            let step = (time[time.len() - 1] - time[0]) / (time.len() - 1) as f64;
            assert!(
                (step * rate_hz - 1.0).abs() < 1e-9,
                "{name}: step {step} s at {rate_hz} Hz"
            );
        }
    }
}
