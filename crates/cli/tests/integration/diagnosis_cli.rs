//! `epicyclic diagnose` end to end on measured-format files (CSV and
//! `.npy`) of simulated strain with the embedded wind-testbench
//! calibration, and its errors on bad input.

use crate::common;

use common::{epicyclic, json_of};
use epicyclic::config::{ConfigSource, load};
use epicyclic::diagnosis::calibrate::signal_duration_s;
use epicyclic::diagnosis::{SensorSettings, embedded_calibration, simulate_sensor_signal};
use epicyclic_diagnosis::Condition;
use epicyclic_diagnosis::calibration::CalibrationCase;
use epicyclic_report::{ArrayInfo, OutputDir};
use std::path::Path;

const SPEED_RPM: f64 = 900.0;

/// The sensor signal of a case on the wind-testbench preset at 20 dB.
fn simulated(class: Condition, depth_mm: f64, seed: u64) -> (Vec<f64>, f64) {
    let config = load(&ConfigSource::Preset("wind-testbench".to_string())).unwrap();
    let calibration = embedded_calibration("wind-testbench").unwrap().unwrap();
    let train = config.gearbox.as_ref().unwrap().teeth().unwrap();
    let duration_s = signal_duration_s(&train, SPEED_RPM, &calibration.settings, 1.1).unwrap();
    let case = CalibrationCase {
        class,
        depth_m: depth_mm * 1e-3,
        speed_rpm: SPEED_RPM,
        seed,
    };
    let settings = SensorSettings {
        sampling_rate_hz: calibration.fingerprint.sensor.sampling_rate_hz,
        snr_db: Some(20.0),
        duration_s,
        ..SensorSettings::default()
    };
    simulate_sensor_signal(&config, &case, &settings).unwrap()
}

fn write_csv(path: &Path, signal: &[f64]) {
    let mut text = String::from("strain\n");
    for v in signal {
        text.push_str(&format!("{v:e}\n"));
    }
    std::fs::write(path, text).unwrap();
}

/// `NAME.npy` in a run folder `folder` written by the report crate.
fn write_npy(folder: &Path, name: &str, signal: &[f64]) {
    let mut out = OutputDir::create(folder).unwrap();
    let info = ArrayInfo::new(name, "1", "a strain signal").dimensions(&["time"]);
    out.write_array(info, &[signal.len()], signal).unwrap();
    out.finish(&serde_json::json!({})).unwrap();
}

fn verdict(input: &Path, fs: f64) -> String {
    let fs = fs.to_string();
    let speed = SPEED_RPM.to_string();
    let out = epicyclic(&[
        "diagnose",
        "--input",
        input.to_str().unwrap(),
        "--fs",
        &fs,
        "--preset",
        "wind-testbench",
        "--speed-rpm",
        &speed,
        "--json",
    ]);
    let summary = json_of(&out);
    for key in ["depth_mm", "depth_interval_mm", "evidence"] {
        assert!(summary.get(key).is_some(), "{key} missing: {summary}");
    }
    summary["verdict"].as_str().unwrap().to_string()
}

#[test]
fn diagnose_reads_csv_and_npy_and_names_the_condition() {
    let dir = tempfile::tempdir().unwrap();
    let (healthy, fs) = simulated(Condition::Healthy, 0.0, 11);
    write_csv(&dir.path().join("healthy.csv"), &healthy);
    write_npy(&dir.path().join("npy"), "healthy", &healthy);
    assert_eq!(verdict(&dir.path().join("healthy.csv"), fs), "healthy");
    assert_eq!(verdict(&dir.path().join("npy/healthy.npy"), fs), "healthy");
    let (ring, fs) = simulated(Condition::RingCrack, 4.0, 12);
    write_csv(&dir.path().join("ring.csv"), &ring);
    assert_eq!(verdict(&dir.path().join("ring.csv"), fs), "ring_crack");
    // The run folder with the three figures.
    let out = dir.path().join("run");
    let speed = SPEED_RPM.to_string();
    let fs = fs.to_string();
    let status = epicyclic(&[
        "diagnose",
        "--input",
        dir.path().join("ring.csv").to_str().unwrap(),
        "--fs",
        &fs,
        "--speed-rpm",
        &speed,
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        status.status.success(),
        "{}",
        String::from_utf8_lossy(&status.stderr)
    );
    for figure in [
        "kurtogram.png",
        "envelope_spectrum.png",
        "index_vs_depth.png",
        "summary.json",
    ] {
        assert!(out.join(figure).is_file(), "{figure}");
    }
    common::assert_self_describing(&out);
}

fn failure(args: &[&str]) -> String {
    let out = epicyclic(args);
    assert!(!out.status.success(), "expected an error");
    String::from_utf8_lossy(&out.stderr).to_string()
}

#[test]
fn diagnose_explains_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let fs = 8192.0;
    let short: Vec<f64> = (0..(0.5 * fs) as usize)
        .map(|i| 1e-5 * (i as f64 * 0.3).sin())
        .collect();
    let path = dir.path().join("short.csv");
    write_csv(&path, &short);
    let input = path.to_str().unwrap();
    let message = failure(&[
        "diagnose",
        "--input",
        input,
        "--fs",
        "8192",
        "--speed-rpm",
        "600",
    ]);
    assert!(
        message.contains("too short") && message.contains("record a longer signal"),
        "{message}"
    );
    // refused before anything is simulated, so nothing announces a simulation
    assert!(!message.contains("simulating"), "{message}");
    let message = failure(&["diagnose", "--input", input, "--fs", "8192"]);
    assert!(
        message.contains("--speed-rpm (sets speed_rpm) is missing"),
        "{message}"
    );
    // A calibration made for a 30-tooth sun.
    let mut calibration: serde_json::Value = serde_json::from_str(
        &embedded_calibration("wind-testbench")
            .unwrap()
            .unwrap()
            .to_json()
            .unwrap(),
    )
    .unwrap();
    calibration["fingerprint"]["train"]["sun_teeth"] = serde_json::json!(30);
    calibration["fingerprint"]["train"]["ring_teeth"] = serde_json::json!(102);
    let other = dir.path().join("other.json");
    std::fs::write(&other, calibration.to_string()).unwrap();
    let message = failure(&[
        "diagnose",
        "--input",
        input,
        "--fs",
        "8192",
        "--speed-rpm",
        "600",
        "--calibration",
        other.to_str().unwrap(),
    ]);
    assert!(
        message.contains("another gearbox")
            && message.contains("sun_teeth")
            && message.contains("recalibrate"),
        "{message}"
    );
    // A gauge tooth outside 1 to Z_r is said to be that, not "another
    // gearbox" (defect: both read "calibration is for another gearbox").
    let message = failure(&[
        "diagnose",
        "--input",
        input,
        "--fs",
        "8192",
        "--speed-rpm",
        "600",
        "--gauge-tooth",
        "0",
    ]);
    assert!(
        message.contains("--gauge-tooth (sets gauge_tooth) = 0")
            && message.contains("a ring tooth from 1 to 100")
            && !message.contains("another gearbox"),
        "{message}"
    );
}

#[test]
fn sharded_calibration_merges_into_the_whole_sweep() {
    let dir = tempfile::tempdir().unwrap();
    let toml = epicyclic(&["preset", "wind-testbench"]);
    assert!(toml.status.success());
    let text = String::from_utf8_lossy(&toml.stdout)
        .replace("mesh_refinement = 2", "mesh_refinement = 1")
        .replace("modes = 50", "modes = 20");
    let config = dir.path().join("coarse.toml");
    std::fs::write(&config, text).unwrap();
    let config = config.to_str().unwrap();
    let sweep = ["--depths-mm", "0,4", "--speeds-rpm", "900", "--seeds", "2"];
    let mut parts = Vec::new();
    for shard in ["1/2", "2/2"] {
        let out = dir.path().join(format!("part-{}.json", &shard[..1]));
        let mut args = vec!["calibrate", "--config", config, "--shard", shard];
        args.extend(sweep);
        args.extend(["--out", out.to_str().unwrap()]);
        let status = epicyclic(&args);
        assert!(
            status.status.success(),
            "{}",
            String::from_utf8_lossy(&status.stderr)
        );
        parts.push(out);
    }
    let merged = dir.path().join("calibration.json");
    let mut args = vec!["calibrate", "merge"];
    args.extend(parts.iter().map(|p| p.to_str().unwrap()));
    args.extend(["--out", merged.to_str().unwrap()]);
    let status = epicyclic(&args);
    assert!(
        status.status.success(),
        "{}",
        String::from_utf8_lossy(&status.stderr)
    );
    let calibration: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&merged).unwrap()).unwrap();
    // 2 seeds × (healthy + sun + ring) at one speed.
    assert_eq!(calibration["runs"], 6);
    assert_eq!(calibration["thresholds"]["ring_index"], "mean");
    // One part alone is refused, naming the missing cases.
    let status = epicyclic(&[
        "calibrate",
        "merge",
        parts[0].to_str().unwrap(),
        "--out",
        merged.to_str().unwrap(),
    ]);
    assert!(!status.status.success());
    assert!(String::from_utf8_lossy(&status.stderr).contains("missing case"));
}

#[test]
fn a_run_folder_goes_straight_into_diagnose() {
    // defect: `run` wrote gauges × samples at 8750 Hz, the readers took
    // samples × columns and the calibration wants 8192 Hz, so a simulation
    // could not be diagnosed without reshaping and resampling by hand
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("cracked");
    let output = epicyclic(&[
        "run",
        "--crack",
        "ring:tooth=1,depth_mm=4",
        "--gauges",
        "1,2",
        "--duration-s",
        "2",
        "--quiet",
        "--out",
        run.to_str().unwrap(),
    ]);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let output = epicyclic(&[
        "diagnose",
        "--input",
        run.to_str().unwrap(),
        "--gauge-tooth",
        "1",
        "--json",
    ]);
    let summary = json_of(&output);
    assert_eq!(summary["verdict"], "ring_crack", "{summary}");
    let depth = summary["depth_mm"].as_f64().unwrap();
    assert!((3.0..=4.0).contains(&depth), "depth {depth} mm");
    assert_eq!(summary["resampled_from_hz"], 8750.0);
    assert_eq!(summary["sampling_rate_hz"], 8192.0);
    assert_eq!(summary["speed_rpm"], 600.0, "the run's own speed");
    assert_eq!(summary["warnings"], serde_json::json!([]));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        stderr.contains("resampled the signal from 8750 Hz"),
        "{stderr}"
    );
    // a tooth the run did not gauge, and a rate given for a run folder
    let message = failure(&[
        "diagnose",
        "--input",
        run.to_str().unwrap(),
        "--gauge-tooth",
        "3",
    ]);
    assert!(
        message.contains("--gauge-tooth") && message.contains("gauged: 1, 2"),
        "{message}"
    );
    let message = failure(&["diagnose", "--input", run.to_str().unwrap(), "--fs", "8192"]);
    assert!(message.contains("leave --fs and --column out"), "{message}");
    // every signal command reads a run folder the same way
    let indicators = json_of(&epicyclic(&[
        "indicators",
        "--input",
        run.to_str().unwrap(),
        "--gauge-tooth",
        "2",
        "--json",
    ]));
    assert_eq!(indicators["samples"], 17_501, "2 s at 8750 Hz");
    assert_eq!(indicators["sampling_rate_hz"], 8750.0);
}
