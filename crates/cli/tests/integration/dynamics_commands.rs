//! `epicyclic modes` and `epicyclic dynamics`: the Lin & Parker (1999)
//! frequencies through the command line, the run folder and summary of a
//! cracked wind-testbench run, and bad-input errors.

use crate::common;

use common::{epicyclic, json_of};

/// Lin & Parker (1999), J. Vib. Acoust. 121:316, Table 2 (N = 4), Hz:
/// (frequency, class, multiplicity).
const TABLE_2: [(f64, &str, u64); 15] = [
    (0.0, "rigid", 1),
    (727.0, "translational", 2),
    (1091.0, "translational", 2),
    (1536.6, "rotational", 1),
    (1808.2, "planet", 1),
    (1892.8, "translational", 2),
    (1970.6, "rotational", 1),
    (2342.5, "translational", 2),
    (2625.7, "rotational", 1),
    (5963.8, "planet", 1),
    (6981.7, "planet", 1),
    (7189.9, "translational", 2),
    (7773.6, "rotational", 1),
    (10437.6, "translational", 2),
    (13071.1, "rotational", 1),
];

#[test]
fn modes_of_lin_parker_1999_match_table_2() {
    let output = epicyclic(&["modes", "--preset", "lin-parker-1999", "--json"]);
    let report = json_of(&output);
    let modes = report["modes"].as_array().expect("modes array");
    assert_eq!(modes.len(), TABLE_2.len(), "{report}");
    let total: u64 = modes
        .iter()
        .map(|m| m["multiplicity"].as_u64().unwrap())
        .sum();
    assert_eq!(total, 21);
    for (mode, (frequency, class, multiplicity)) in modes.iter().zip(TABLE_2) {
        assert_eq!(mode["class"], class, "{mode}");
        assert_eq!(mode["multiplicity"].as_u64(), Some(multiplicity), "{mode}");
        let got = mode["frequency_hz"].as_f64().unwrap();
        if frequency == 0.0 {
            assert_eq!(got, 0.0);
        } else {
            assert!(
                (got - frequency).abs() < 1e-3 * frequency,
                "{got} vs {frequency}"
            );
        }
    }
}

#[test]
fn dynamics_writes_forces_spectra_figures_and_summary() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let output = epicyclic(&[
        "dynamics",
        "--preset",
        "wind-testbench",
        "--crack",
        "sun:depth_mm=2.0,angle_deg=45",
        "--duration-s",
        "0.256",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    let summary = json_of(&output);
    let cases = summary["cases"].as_array().expect("cases");
    let names: Vec<&str> = cases.iter().map(|c| c["name"].as_str().unwrap()).collect();
    assert_eq!(names, ["healthy", "shallow_crack", "deep_crack"]);
    let static_force = summary["static_sun_planet_force_n"][0].as_f64().unwrap();
    // T_s / (N r_bs) = 500 / (4 · 0.0592) ≈ 2.1 kN
    assert!((static_force - 2111.5).abs() < 2.0, "{static_force}");
    let healthy = &cases[0];
    for planet in 0..4 {
        let mean = healthy["sun_planet_mean_force_n"][planet].as_f64().unwrap();
        assert!(
            (mean - static_force).abs() < 5e-3 * static_force,
            "planet {planet}: {mean}"
        );
    }
    let at_f_gs = |case: &serde_json::Value| case["sun_fault_harmonics_n"][0].as_f64().unwrap();
    assert!(
        at_f_gs(&cases[0]) < at_f_gs(&cases[1]) && at_f_gs(&cases[1]) < at_f_gs(&cases[2]),
        "f_gs lines: {} {} {}",
        at_f_gs(&cases[0]),
        at_f_gs(&cases[1]),
        at_f_gs(&cases[2])
    );
    assert!(!cases[2]["dominant_lines"].as_array().unwrap().is_empty());
    for file in [
        "summary.json",
        "results.h5",
        "config.toml",
        "time_s.npy",
        "deep_crack_mesh_force_n.npy",
        "healthy_displacement_m.npy",
        "healthy_transducer_acceleration_m_s2.npy",
        "shallow_crack_spectrum_amplitude_n.npy",
        "mesh_force.png",
        "mesh_force.svg",
        "mesh_force_spectrum.png",
    ] {
        assert!(out.join(file).is_file(), "missing {file}");
    }
    common::assert_self_describing(&out);
}

#[test]
fn bad_input_names_the_field_and_value() {
    let output = epicyclic(&[
        "dynamics",
        "--preset",
        "wind-testbench",
        "--duration-s",
        "-1",
    ]);
    assert!(!output.status.success());
    let message = String::from_utf8_lossy(&output.stderr);
    assert!(
        message.contains("--duration-s (sets operating.duration_s) = -1"),
        "{message}"
    );

    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bad.toml");
    std::fs::write(
        &path,
        "[dynamics]\nsun_mass_kg = -0.4\n\n[dynamics.lumped]\nplanets = 4\nsun_pressure_angle_deg = 24.6\nring_pressure_angle_deg = 24.6\nsun_base_radius_mm = 38.7\nring_base_radius_mm = 137.5\ncarrier_radius_mm = 88.4\nsun_planet_mesh_n_per_m = 5e8\nring_planet_mesh_n_per_m = 5e8\n",
    )
    .unwrap();
    let output = epicyclic(&["modes", "--config", path.to_str().unwrap()]);
    assert!(!output.status.success());
    let message = String::from_utf8_lossy(&output.stderr);
    assert!(
        message.contains("dynamics.sun_mass_kg = -0.4 kg"),
        "{message}"
    );

    // Lin & Parker's free sun and carrier cannot carry a static load
    let output = epicyclic(&["dynamics", "--preset", "lin-parker-1999"]);
    assert!(!output.status.success());
    assert!(String::from_utf8_lossy(&output.stderr).contains("torsional_support_n_per_m"));
}
