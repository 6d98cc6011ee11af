//! `epicyclic ring-modes` and `epicyclic ring-static`: JSON keys, run-folder
//! artifacts and bad-input errors.

use crate::common;

use common::{epicyclic, json_of};

/// code_aster SDLS109 free thick ring through the CLI: rigid-body modes at
/// ≈ 0 Hz, then the n = 2 pair at the 3D reference 210.55 Hz within 1 %.
#[test]
fn ring_modes_plain_free_ring_json() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("modes");
    let output = epicyclic(&[
        "ring-modes",
        "--plain-ring",
        "0.345,0.393,0.05",
        "--material",
        "185e9,0.3,7800",
        "--supports",
        "0",
        "--modes",
        "8",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    let summary = json_of(&output);
    assert!(summary["dof"].as_u64().unwrap() > 1000);
    let modes = summary["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 8);
    let f: Vec<f64> = modes
        .iter()
        .map(|m| m["frequency_hz"].as_f64().unwrap())
        .collect();
    assert!(f.windows(2).all(|w| w[1] >= w[0]));
    assert!(f[..3].iter().all(|&x| x < 1.0), "rigid-body modes: {f:?}");
    assert_eq!(modes[3]["nodal_diameters"].as_u64(), Some(2));
    assert!(
        (f[3] - 210.55).abs() < 0.01 * 210.55,
        "n = 2 at {} Hz",
        f[3]
    );
    for file in [
        "summary.json",
        "frequencies_hz.npy",
        "nodal_diameters.npy",
        "mode_shapes.vtu",
        "results.h5",
    ] {
        assert!(out.join(file).exists(), "missing {file}");
    }
    assert!(
        !out.join("stiffness.mtx").exists(),
        "matrices only with --export-matrices"
    );
    common::assert_self_describing(&out);
}

/// The entries of a Matrix Market coordinate file as (row, column, value),
/// with its order and declared entry count; fails on anything else.
fn matrix_market_entries(path: &std::path::Path) -> (usize, usize, Vec<(usize, usize, f64)>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text
        .lines()
        .filter(|l| !l.starts_with('%') || l.starts_with("%%"));
    assert_eq!(
        lines.next(),
        Some("%%MatrixMarket matrix coordinate real symmetric")
    );
    let size: Vec<usize> = lines
        .next()
        .unwrap()
        .split_whitespace()
        .map(|t| t.parse().unwrap())
        .collect();
    assert_eq!(size.len(), 3);
    assert_eq!(size[0], size[1], "square");
    let entries = lines
        .map(|line| {
            let fields: Vec<&str> = line.split_whitespace().collect();
            assert_eq!(fields.len(), 3, "{line}");
            (
                fields[0].parse().unwrap(),
                fields[1].parse().unwrap(),
                fields[2].parse().unwrap(),
            )
        })
        .collect();
    (size[0], size[2], entries)
}

/// `--export-matrices` writes K and M of the supported ring on its free
/// DOFs (the order is the summary's `dof`): lower triangles on one pattern,
/// positive diagonals, listed in the manifest.
#[test]
fn ring_modes_export_matrices_writes_matrix_market_files() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("modes");
    let summary = json_of(&epicyclic(&[
        "ring-modes",
        "--plain-ring",
        "0.15375,0.17375,0.05",
        "--supports",
        "8",
        "--modes",
        "4",
        "--export-matrices",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]));
    let dof = summary["dof"].as_u64().unwrap() as usize;
    let (n_k, declared_k, k) = matrix_market_entries(&out.join("stiffness.mtx"));
    let (n_m, declared_m, m) = matrix_market_entries(&out.join("mass.mtx"));
    assert_eq!((n_k, n_m), (dof, dof));
    assert_eq!((k.len(), m.len()), (declared_k, declared_m));
    let pattern = |entries: &[(usize, usize, f64)]| -> Vec<(usize, usize)> {
        entries.iter().map(|&(r, c, _)| (r, c)).collect()
    };
    assert_eq!(pattern(&k), pattern(&m), "K and M share one pattern");
    assert!(k.iter().all(|&(r, c, _)| c <= r && r <= dof && c >= 1));
    for entries in [&k, &m] {
        let diagonal = entries.iter().filter(|&&(r, c, v)| r == c && v > 0.0);
        assert_eq!(diagonal.count(), dof, "a positive diagonal entry per DOF");
    }
    common::assert_self_describing(&out);
}

/// The flags of the ring model set its configuration keys: the support
/// stiffness changes the frequencies of a plain ring on eight supports
/// (the rigid-body modes become support modes, whose frequency scales as
/// √k), and a bad value names the flag.
#[test]
fn ring_modes_support_stiffness_flag_sets_the_supports() {
    let dir = tempfile::tempdir().unwrap();
    let frequencies = |stiffness: &str| -> Vec<f64> {
        let out = dir.path().join(stiffness);
        let summary = json_of(&epicyclic(&[
            "ring-modes",
            "--plain-ring",
            "0.15375,0.17375,1.0",
            "--material",
            "206e9,0.3,7850",
            "--supports",
            "8",
            "--support-stiffness-n-per-m",
            stiffness,
            "--modes",
            "6",
            "--out",
            out.to_str().unwrap(),
            "--json",
        ]));
        summary["modes"]
            .as_array()
            .unwrap()
            .iter()
            .map(|m| m["frequency_hz"].as_f64().unwrap())
            .collect()
    };
    let (stiff, soft) = (frequencies("2e9"), frequencies("2e7"));
    assert!(
        stiff.iter().zip(&soft).all(|(s, w)| s > w),
        "2e9 N/m {stiff:?} vs 2e7 N/m {soft:?}"
    );
    // the lowest (support) mode of a rigid ring on springs: f ∝ √k, so a
    // hundredfold stiffness raises it by close to ten (less: the ring bends)
    let ratio = stiff[0] / soft[0];
    assert!(ratio > 3.0 && ratio <= 10.0 + 1e-9, "{ratio}");
    let output = epicyclic(&[
        "ring-modes",
        "--plain-ring",
        "0.15375,0.17375,1.0",
        "--support-stiffness-n-per-m",
        "-1",
    ]);
    assert!(!output.status.success());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.contains("--support-stiffness-n-per-m"), "{stderr}");
}

#[test]
fn ring_modes_rejects_zero_modes_and_bad_triples() {
    let output = epicyclic(&[
        "ring-modes",
        "--plain-ring",
        "0.345,0.393,0.05",
        "--modes",
        "0",
    ]);
    assert!(!output.status.success());
    assert!(String::from_utf8_lossy(&output.stderr).contains("modes"));
    let output = epicyclic(&["ring-modes", "--plain-ring", "0.345,0.393"]);
    assert!(!output.status.success());
    assert!(String::from_utf8_lossy(&output.stderr).contains("--plain-ring"));
    let output = epicyclic(&["ring-modes", "--plain-ring", "0.4,0.3,0.05", "--modes", "4"]);
    assert!(!output.status.success());
    assert!(String::from_utf8_lossy(&output.stderr).contains("outer_radius_m"));
}

#[test]
fn ring_static_writes_gauges_vtk_and_figure() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("static");
    let output = epicyclic(&[
        "ring-static",
        "--preset",
        "wind-testbench",
        "--tooth",
        "5",
        "--force-n",
        "2000",
        "--at",
        "pitch",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    let summary = json_of(&output);
    assert_eq!(summary["gauges"].as_array().unwrap().len(), 100);
    assert!(summary["tooth_deflection_um"].as_f64().unwrap() > 0.0);
    assert!(summary["max_tensile_microstrain"].as_f64().unwrap() > 0.0);
    for file in [
        "summary.json",
        "displacement.npy",
        "gauge_microstrain.npy",
        "ring_static.vtu",
        "deformed_mesh.png",
        "deformed_mesh.svg",
    ] {
        assert!(out.join(file).exists(), "missing {file}");
    }
    common::assert_self_describing(&out);
    // ring teeth are numbered 1 to 100 as in the seed paper
    assert_eq!(summary["load"]["tooth"], 5);
    assert_eq!(summary["gauges"][0]["tooth"], 1);
    assert_eq!(summary["gauges"][99]["tooth"], 100);
    for tooth in ["0", "101"] {
        let bad = epicyclic(&[
            "ring-static",
            "--tooth",
            tooth,
            "--out",
            dir.path().join("bad").to_str().unwrap(),
        ]);
        assert!(!bad.status.success(), "--tooth {tooth}");
        let stderr = String::from_utf8_lossy(&bad.stderr);
        assert!(
            stderr.contains("tooth") && stderr.contains("1 to 100"),
            "{stderr}"
        );
    }
}
