//! The 50 lowest modes of the wind-testbench toothed ring at mesh
//! refinement 1 (24 000 free DOFs) against the frequencies the previous
//! implementation of the block Lanczos eigensolver computed for the same
//! model (vector-by-vector Gram–Schmidt within each block, one sparse
//! product per vector, 64-bit indices throughout).

use crate::wind_testbench::wind_testbench_model;
use epicyclic_ring::eigen::{LanczosOptions, lowest_modes};
use epicyclic_ring::mesh::MeshDensity;

/// The 50 lowest natural frequencies in Hz of this model, from
/// `lowest_modes` with the default options at commit 9925387 (the last
/// before the blocked Gram–Schmidt and blocked mass products).
const PREVIOUS_FREQUENCIES_HZ: [f64; 50] = [
    1204.1900969113672,
    1403.316323914766,
    1403.31632391755,
    1898.990385757277,
    1899.6823575553599,
    2621.134432875626,
    2621.134432877014,
    3578.6465603036772,
    3886.4158440718265,
    4742.75860125671,
    4752.469400144895,
    4752.469400145356,
    4772.502427427346,
    4792.049036177918,
    4792.049036179099,
    4797.20254129094,
    4918.223968804544,
    5542.893413595359,
    5542.893413595412,
    7522.84960210094,
    7529.230495735679,
    7661.6730187194,
    7934.3837276264,
    7934.383727627187,
    8828.697207522213,
    8856.299688597936,
    8919.112232225465,
    8919.112232226305,
    9577.442302583728,
    10883.093440925228,
    10883.093440926752,
    11162.2264128842,
    11899.377622848302,
    11899.3776228489,
    13055.880018957041,
    13105.742901542155,
    13126.988639785392,
    14367.36225265571,
    14457.60005278602,
    14457.600052786942,
    15534.95420435474,
    16385.093421434507,
    16670.133103347925,
    16670.133103348293,
    17509.411567770527,
    17509.411567770967,
    18961.671598456076,
    18973.396559890723,
    19631.920795586757,
    19634.861011304976,
];

/// The frequencies agree with the previous implementation's to 1e-10
/// relative, every pair solves K x = λ M x to a relative residual
/// ‖K x − λ M x‖/‖λ M x‖ of 1e-6 (a check of its own, independent of any
/// earlier run; the solver's 1e-8 convergence test is on the shift-inverted
/// operator in the M-norm, and a wrong pair has a residual of order 1) and
/// the mode shapes are M-orthonormal to 1e-10.
#[test]
fn frequencies_match_the_previous_implementation() {
    let model = wind_testbench_model(MeshDensity {
        refinement: 1,
        ..MeshDensity::default()
    });
    let (k, m) = (&model.system.stiffness, &model.system.mass);
    assert_eq!(k.n, 24_000);
    let pairs = lowest_modes(k, m, 50, &LanczosOptions::default()).unwrap();
    let difference = pairs
        .frequencies_hz()
        .iter()
        .zip(PREVIOUS_FREQUENCIES_HZ)
        .map(|(f, previous)| ((f - previous) / previous).abs())
        .fold(0.0f64, f64::max);
    println!(
        "{} Lanczos vectors; largest relative frequency difference from the previous implementation {difference:.2e}",
        pairs.steps
    );
    assert!(difference < 1e-10, "{difference}");
    let (mut kx, mut mx) = (vec![0.0; k.n], vec![0.0; k.n]);
    let norm = |v: &[f64]| v.iter().map(|a| a * a).sum::<f64>().sqrt();
    for (i, xi) in pairs.vectors.iter().enumerate() {
        k.mul_vec(xi, &mut kx);
        m.mul_vec(xi, &mut mx);
        let lambda = pairs.eigenvalues[i];
        let residual: Vec<f64> = kx.iter().zip(&mx).map(|(a, b)| a - lambda * b).collect();
        let relative = norm(&residual) / (lambda.abs() * norm(&mx));
        assert!(relative < 1e-6, "mode {i}: residual {relative:.2e}");
        for (j, xj) in pairs.vectors.iter().enumerate() {
            let product: f64 = xj.iter().zip(&mx).map(|(a, b)| a * b).sum();
            let expected = if i == j { 1.0 } else { 0.0 };
            assert!((product - expected).abs() < 1e-10, "({i}, {j}): {product}");
        }
    }
}
