//! `epicyclic stiffness`: run folder, summary keys and bad-input errors.

use crate::common;

use common::{epicyclic, json_of};

#[test]
fn writes_tables_figures_and_the_summary_keys() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let output = epicyclic(&[
        "stiffness",
        "--preset",
        "wind-testbench",
        "--crack",
        "sun:depth_mm=1.5,angle_deg=45",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    let summary = json_of(&output);
    let number = |path: &str| {
        summary
            .pointer(path)
            .and_then(serde_json::Value::as_f64)
            .unwrap_or_else(|| panic!("summary has no number at {path}: {summary}"))
    };
    assert_eq!(number("/face_width_m"), 0.03);
    for mesh in ["sun_planet", "ring_planet"] {
        let (mean, min, max) = (
            number(&format!("/{mesh}/mean_n_per_m")),
            number(&format!("/{mesh}/min_n_per_m")),
            number(&format!("/{mesh}/max_n_per_m")),
        );
        assert!(
            min > 1e8 && min < mean && mean < max && max < 5e9,
            "{mesh}: {min} {mean} {max}"
        );
        assert!(
            number(&format!("/{mesh}/single_contact_mean_n_per_m"))
                < number(&format!("/{mesh}/double_contact_mean_n_per_m"))
        );
        let eps = number(&format!("/{mesh}/contact_ratio"));
        assert!(eps > 1.0 && eps < 2.0);
    }
    let drop = number("/crack/max_stiffness_drop_percent");
    assert!(drop > 0.0 && drop < 50.0, "drop {drop}");
    for file in [
        "summary.json",
        "results.h5",
        "config.toml",
        "time_s.npy",
        "sun_planet_stiffness_n_per_m.npy",
        "ring_planet_stiffness_n_per_m.npy",
        "sun_planet_stiffness_healthy_n_per_m.npy",
        "ring_planet_pair_stiffness_n_per_m.npy",
        "ring_planet_split_stiffness_n_per_m.npy",
        "ring_planet_split_ring_tooth.npy",
        "sun_planet_stiffness.png",
        "sun_planet_stiffness.svg",
        "ring_planet_stiffness.png",
    ] {
        assert!(out.join(file).is_file(), "missing {file}");
    }
    common::assert_self_describing(&out);
    // one pair's curve along the path of contact and the per-pair split of
    // the tables are different arrays (0.3.0 wrote both under one name:
    // the .npy of the curve was overwritten and results.h5 held the name twice)
    let curve = std::fs::metadata(out.join("ring_planet_pair_stiffness_n_per_m.npy")).unwrap();
    let split = std::fs::metadata(out.join("ring_planet_split_stiffness_n_per_m.npy")).unwrap();
    assert!(curve.len() < split.len(), "{} {}", curve.len(), split.len());

    // an existing run folder is refused without --overwrite, and replaced
    // whole with it: the healthy run has none of the cracked run's files
    let again = |extra: &[&str]| {
        let mut args = vec!["stiffness", "--out", out.to_str().unwrap()];
        args.extend_from_slice(extra);
        epicyclic(&args)
    };
    let refused = again(&[]);
    assert!(!refused.status.success());
    assert!(String::from_utf8_lossy(&refused.stderr).contains("--overwrite"));
    assert!(
        out.join("sun_planet_stiffness_healthy_n_per_m.npy")
            .is_file()
    );
    assert!(again(&["--overwrite"]).status.success());
    assert!(
        !out.join("sun_planet_stiffness_healthy_n_per_m.npy")
            .exists()
    );
}

#[test]
fn bad_cracks_give_errors_naming_the_field() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("bad");
    for (crack, expected) in [
        ("sun:depth_mm=1.5,angle_deg=95", "angle_deg"),
        ("sun:depth_mm=1.5,angle_deg=0", "angle_deg"),
        ("sun:depth_mm=1.5,tooth=29", "--crack (sets crack.tooth)"),
        ("sun:depth_mm=1.5,tooth=0", "crack.tooth"),
        ("ring:depth_mm=1,tooth=101", "crack.tooth"),
        ("planet:depth_mm=1,planet=5", "crack.planet"),
        ("ring:depth_mm=1,side=up", "crack.side"),
        ("sun:depth_mm=30,angle_deg=60", "depth_mm = 30"),
        ("ring:depth_mm=20,angle_deg=45", "crack.depth_mm) = 20"),
        ("moon:depth_mm=1", "--crack (sets crack.gear) = 'moon'"),
        ("sun:depth=1", "unknown key"),
        ("sun:depth_mm=abc", "must be a number"),
        ("sun", "a crack needs its depth"),
    ] {
        let output = epicyclic(&[
            "stiffness",
            "--crack",
            crack,
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(!output.status.success(), "{crack} was accepted");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(stderr.contains(expected), "{crack}: {stderr}");
    }
}

#[test]
fn config_file_crack_with_a_depth_profile_across_the_face() {
    let dir = tempfile::tempdir().unwrap();
    let preset = include_str!("../../../epicyclic/presets/wind-testbench.toml");
    let config = dir.path().join("cracked.toml");
    let text = format!(
        "{preset}\n[crack]\ngear = \"sun\"\ntooth = 3\nangle_deg = 40.0\ndepth_profile_mm = [0.0, 1.0, 2.0, 3.0]\n"
    );
    std::fs::write(&config, text).unwrap();
    let out = dir.path().join("run");
    let output = epicyclic(&[
        "stiffness",
        "--config",
        config.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    let summary = json_of(&output);
    assert_eq!(summary["crack"]["gear"], "sun");
    assert_eq!(summary["crack"]["tooth"], 3);
    assert_eq!(summary["crack"]["depth_mm"], 3.0);
    assert!(
        summary["crack"]["max_stiffness_drop_percent"]
            .as_f64()
            .unwrap()
            > 0.0
    );

    let typo = dir.path().join("typo.toml");
    std::fs::write(
        &typo,
        format!("{preset}\n[stiffness]\ncontact_position = 10\n"),
    )
    .unwrap();
    let output = epicyclic(&[
        "stiffness",
        "--config",
        typo.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!output.status.success());
    assert!(String::from_utf8_lossy(&output.stderr).contains("contact_position"));

    let too_long = dir.path().join("long.toml");
    std::fs::write(
        &too_long,
        format!("{preset}\n[stiffness]\nduration_s = 3000.0\n"),
    )
    .unwrap();
    let output = epicyclic(&[
        "stiffness",
        "--config",
        too_long.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!output.status.success());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        stderr.contains("stiffness.duration_s") && stderr.contains("operating.duration_s"),
        "{stderr}"
    );

    // a crack written for the 0.3 schema is refused with its new place
    let old = dir.path().join("old.toml");
    std::fs::write(
        &old,
        format!("{preset}\n[stiffness.crack]\ngear = \"sun\"\ntooth = 0\ndepth_mm = 1.0\n"),
    )
    .unwrap();
    let output = epicyclic(&[
        "stiffness",
        "--config",
        old.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!output.status.success());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        stderr.contains("stiffness.crack") && stderr.contains("moved to [crack]"),
        "{stderr}"
    );
}
