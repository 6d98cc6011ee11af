//! `epicyclic run` end to end on the seed paper's gearbox: run folder,
//! summary keys, figures, and typed errors for bad input.

use crate::common;

use common::{epicyclic, json_of};
use std::path::Path;

#[test]
fn short_run_writes_the_run_folder_and_summary() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let output = epicyclic(&[
        "run",
        "--duration-s",
        "0.03",
        "--gauges",
        "1,2,25",
        "--json",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    let summary = json_of(&output);
    let gauges = summary["gauges"].as_array().unwrap();
    assert_eq!(gauges.len(), 3);
    assert_eq!(gauges[2]["tooth"], 25);
    for g in gauges {
        for key in [
            "max_tensile_microstrain",
            "max_compressive_microstrain",
            "rms_microstrain",
        ] {
            assert!(g[key].as_f64().unwrap().is_finite(), "{key}");
        }
    }
    for key in ["stiffness", "dynamics", "ring_modes", "response", "total"] {
        assert!(
            summary["timing_s"][key].as_f64().unwrap() >= 0.0,
            "timing_s.{key}"
        );
    }
    for file in [
        "summary.json",
        "time_s.npy",
        "strain.npy",
        "results.h5",
        "config.toml",
        "root_strain_tooth_1.png",
        "root_strain_tooth_1.svg",
        "teeth_1_25_strain.png",
    ] {
        assert!(Path::new(&out).join(file).exists(), "{file} missing");
    }
    common::assert_self_describing(&out);
}

#[test]
fn bad_input_names_the_field_and_leaves_no_summary() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("bad");
    let cases: [(&[&str], &str); 6] = [
        (&["run", "--gauges", "101"], "--gauges (sets sensor.gauges)"),
        (&["run", "--gauges", "0"], "--gauges (sets sensor.gauges)"),
        (
            &["run", "--duration-s", "0.001"],
            "--duration-s (sets operating.duration_s)",
        ),
        (&["run", "--method", "fast"], "--method"),
        (
            &["run", "--crack", "ring:tooth=0,depth_mm=2"],
            "--crack (sets crack.tooth)",
        ),
        (
            &["run", "--crack", "ring:tooth=2,depth_mm=2,side=up"],
            "--crack (sets crack.side)",
        ),
    ];
    for (args, field) in cases {
        let mut args = args.to_vec();
        args.extend(["--out", out.to_str().unwrap()]);
        let output = epicyclic(&args);
        assert!(!output.status.success(), "{args:?} should fail");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(stderr.contains(field), "{args:?}: {stderr}");
        assert!(
            !out.join("summary.json").exists(),
            "{args:?} left a summary"
        );
    }
}

#[test]
fn a_second_run_with_other_gauges_reuses_the_dynamics_from_disk() {
    let dir = tempfile::tempdir().unwrap();
    let run = |gauges: &str, name: &str| {
        json_of(&epicyclic(&[
            "run",
            "--duration-s",
            "0.01",
            "--gauges",
            gauges,
            "--json",
            "--quiet",
            "--out",
            dir.path().join(name).to_str().unwrap(),
        ]))
    };
    let first = run("1", "first");
    assert_eq!(first["dynamics_source"], "computed");
    assert!(first["timing_s"]["dynamics"].as_f64().unwrap() > 0.0);
    assert!(dir.path().join(".epicyclic-cache").is_dir());
    let second = run("1,50", "second");
    assert_eq!(second["dynamics_source"], "disk-cache");
    assert_eq!(second["timing_s"]["dynamics"], 0.0);
    // the dynamics is the same bits; the ring side is rebuilt for the other
    // gauge list, whose block solves round differently in the last digits
    let strain = |run: &serde_json::Value| {
        run["gauges"][0]["max_tensile_microstrain"]
            .as_f64()
            .unwrap()
    };
    let (a, b) = (strain(&first), strain(&second));
    assert!((a - b).abs() <= 1e-12 * a.abs(), "{a} vs {b}");
    // the ring modes are kept beside the dynamics
    let cached: Vec<String> = std::fs::read_dir(dir.path().join(".epicyclic-cache"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert!(cached.iter().any(|n| n.starts_with("modes-")), "{cached:?}");
    // one gauge is "1 gauge" (defect: "1 gauges")
    let text = epicyclic(&[
        "run",
        "--duration-s",
        "0.01",
        "--gauges",
        "2",
        "--quiet",
        "--out",
        dir.path().join("third").to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&text.stdout);
    assert!(stdout.starts_with("1 gauge; largest"), "{stdout}");
}
