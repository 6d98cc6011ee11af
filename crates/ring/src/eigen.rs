//! Lowest eigenpairs of K x = λ M x by block shift-invert Lanczos in the
//! M-inner product with full reorthogonalisation (Grimes, Lewis & Simon 1994,
//! "A shifted block Lanczos algorithm for solving sparse symmetric generalized
//! eigenproblems", SIAM J. Matrix Anal. Appl. 15:228; Ericsson & Ruhe 1980,
//! "The spectral transformation Lanczos method", Math. Comp. 35:1251).
//!
//! The operator is A = (K − σM)⁻¹ M with σ < 0, so K − σM is positive definite
//! even with rigid-body modes; its eigenvalues θ = 1/(λ − σ) are largest for
//! the lowest λ. Each step applies A to a block of b Lanczos vectors Q_j by
//! one multi-right-hand-side sparse Cholesky solve of their stored mass
//! products (the right-hand sides split between the threads), subtracts the
//! block three-term recurrence, orthogonalises the result against all
//! previous Lanczos vectors and M-orthonormalises it into the next block,
//! W = Q_{j+1} B_{j+1}, by block Gram–Schmidt and Cholesky QR in dense
//! matrix–matrix products ([`crate::lanczos_basis`]), with the mass
//! products of the whole block in one pass over M
//! ([`crate::block_sparse`]). Convergence is checked from the first
//! `steps_per_mode × count` (at least count + 20) Lanczos vectors on, then
//! after every max(b, count/10) more, and the iteration stops as soon as all
//! wanted pairs have converged. The Ritz
//! values θ of the block tridiagonal T = Qᵀ M A Q give λ = σ + 1/θ; a Ritz
//! pair (θ, s) has the residual ‖A x − θ x‖_M = ‖B_{j+1} s_j‖ with s_j the
//! part of s on the last block.

use crate::block_sparse::BlockSparseMatrix;
use crate::block_tridiagonal::BlockTridiagonal;
use crate::error::RingError;
use crate::lanczos_basis::{LanczosBasis, random_vector};
use crate::linalg::{SparseCholesky, dense_product_columns, dense_symmetric_eigen};
use crate::sparse::{CscMatrix, dot};

/// Largest accepted Lanczos block size.
pub const MAX_BLOCK_SIZE: usize = 64;

/// Options of the Lanczos iteration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LanczosOptions {
    /// Shift σ in rad²/s² (negative); `None` picks −10⁻⁶·max(diag K)/max(diag M).
    pub shift_rad2_s2: Option<f64>,
    /// Lanczos vectors per wanted mode before the first convergence check.
    pub steps_per_mode: usize,
    /// Relative residual ‖A x − θ x‖_M / θ below which a Ritz pair is converged.
    pub tolerance: f64,
    /// Lanczos vectors per block (1 = the single-vector method), 1 to [`MAX_BLOCK_SIZE`].
    pub block_size: usize,
}

impl Default for LanczosOptions {
    fn default() -> Self {
        LanczosOptions {
            shift_rad2_s2: None,
            steps_per_mode: 1,
            tolerance: 1e-8,
            block_size: 6,
        }
    }
}

/// Mass-normalised eigenpairs, ascending in eigenvalue.
#[derive(Debug, Clone, PartialEq)]
pub struct EigenPairs {
    /// Eigenvalues λ = ω² in rad²/s² (rigid-body modes ≈ 0, may be slightly negative by round-off).
    pub eigenvalues: Vec<f64>,
    /// Eigenvectors on the free DOFs, each with xᵀ M x = 1.
    pub vectors: Vec<Vec<f64>>,
    /// Lanczos vectors in the final projection (block steps × block size).
    pub steps: usize,
}
impl EigenPairs {
    /// Natural frequencies f = √max(λ, 0)/(2π) in Hz.
    pub fn frequencies_hz(&self) -> Vec<f64> {
        self.eigenvalues
            .iter()
            .map(|l| l.max(0.0).sqrt() / (2.0 * std::f64::consts::PI))
            .collect()
    }
}

/// The `count` lowest eigenpairs of K x = λ M x (K, M symmetric, M positive
/// definite, K positive semi-definite) by block shift-invert Lanczos.
pub fn lowest_modes(
    stiffness: &CscMatrix,
    mass: &CscMatrix,
    count: usize,
    options: &LanczosOptions,
) -> Result<EigenPairs, RingError> {
    let n = stiffness.n;
    if count == 0 || count > n {
        return Err(RingError::InvalidCount {
            field: "modes",
            value: count,
            allowed: format!("must be between 1 and the number of free DOFs ({n})"),
        });
    }
    if options.steps_per_mode == 0 {
        return Err(RingError::InvalidCount {
            field: "lanczos.steps_per_mode",
            value: 0,
            allowed: "must be at least 1".to_string(),
        });
    }
    if options.block_size == 0 || options.block_size > MAX_BLOCK_SIZE {
        return Err(RingError::InvalidCount {
            field: "lanczos.block_size",
            value: options.block_size,
            allowed: format!("must be between 1 and {MAX_BLOCK_SIZE}"),
        });
    }
    let shift = match options.shift_rad2_s2 {
        Some(s) if s < 0.0 && s.is_finite() => s,
        Some(s) => {
            return Err(RingError::InvalidValue {
                field: "lanczos.shift_rad2_s2",
                value: s,
                allowed: "must be finite and < 0".to_string(),
            });
        }
        None => {
            let kmax = stiffness.diagonal().into_iter().fold(0.0, f64::max);
            let mmax = mass.diagonal().into_iter().fold(0.0, f64::max);
            -1e-6 * kmax / mmax
        }
    };
    let chol = SparseCholesky::factor_combination(stiffness, 1.0, mass, -shift, "K - shift*M")?;

    let mass = BlockSparseMatrix::new(mass)?;

    let b = options.block_size.min(n);
    let cap = n.min((10 * count).max(count + 60));
    let mut target = n.min((options.steps_per_mode * count).max(count + 20));
    let increment = b.max(count / 10);
    let columns = (3 * count).max(target).min(cap) + 2 * b;
    let mut basis = LanczosBasis::with_capacity(n, columns, b as u64);

    // Q_0: the M-orthonormalised A R of a random block R.
    let mut w: Vec<f64> = (1..=b as u64)
        .flat_map(|seed| random_vector(n, seed))
        .collect();
    let mut mw = vec![0.0; n * b];
    mass.apply(&w, &mut mw);
    chol.solve_in_place(&mut mw);
    w.copy_from_slice(&mw);
    mass.apply(&w, &mut mw);
    let start_norm = (0..b)
        .map(|c| dot(&w[c * n..(c + 1) * n], &mw[c * n..(c + 1) * n]))
        .fold(0.0f64, f64::max)
        .sqrt();
    basis.extend(&mass, &mut w, b, 1e-12 * start_norm);

    let mut t = BlockTridiagonal::default();
    let mut scale = 0.0f64;
    loop {
        while t.order() < target && basis.vector_count() > t.order() {
            let start = t.order();
            let size = basis.vector_count() - start;
            w.clear();
            w.extend_from_slice(basis.mass_products(start, size));
            chol.solve_in_place(&mut w);
            let previous = t
                .starts
                .last()
                .map(|&s| (s..start, t.below[t.below.len() - 1].as_slice()));
            let local = basis.subtract_recurrence(&mut w, start..start + size, previous);
            for col in 0..size {
                scale = scale.max(local[col * size + col].abs());
            }
            let k = basis.vector_count();
            let extension = basis.extend(&mass, &mut w, size, 1e-12 * scale);
            let c = &extension.coefficients;
            let mut diagonal = vec![0.0; size * size];
            for col in 0..size {
                for row in 0..size {
                    let (upper, lower) = (col * size + row, row * size + col);
                    diagonal[upper] = 0.5
                        * (local[upper]
                            + local[lower]
                            + c[col * k + start + row]
                            + c[row * k + start + col]);
                }
            }
            t.push(size, diagonal, extension.below);
        }
        let m = t.order();
        let (theta, s) = dense_symmetric_eigen(m, &t.dense())?;
        let worst = (0..count)
            .map(|k| {
                let idx = m - 1 - k;
                t.residual_norm(&s[idx * m..(idx + 1) * m]) / theta[idx].abs()
            })
            .fold(0.0f64, f64::max);
        if worst <= options.tolerance || basis.vector_count() == m {
            // Ritz vectors X = Q_m S_wanted, one dense product.
            let mut wanted = Vec::with_capacity(m * count);
            for k in 0..count {
                let idx = m - 1 - k;
                wanted.extend_from_slice(&s[idx * m..idx * m + m]);
            }
            let vectors = dense_product_columns(basis.vectors(m), n, m, &wanted, count);
            let eigenvalues = (0..count).map(|k| shift + 1.0 / theta[m - 1 - k]).collect();
            return Ok(EigenPairs {
                eigenvalues,
                vectors,
                steps: m,
            });
        }
        if target >= cap {
            return Err(RingError::LanczosNotConverged {
                wanted: count,
                steps: m,
                residual: worst,
            });
        }
        target = cap.min(m + increment);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::dense_generalized_eigenvalues;
    use crate::mesh::PlainRingSpec;
    use crate::model::RingModel;
    use crate::support::{SupportKind, SupportSpec};
    use epicyclic_gear::Material;

    /// Steel ring (R = 0.369 m, t = 0.048 m, b = 0.05 m) on spring supports
    /// at `angles_deg`.
    fn ring(around: usize, through: usize, angles_deg: &[f64]) -> RingModel {
        let mesh = PlainRingSpec {
            inner_radius_m: 0.345,
            outer_radius_m: 0.393,
            circumferential_elements: around,
            radial_elements: through,
        }
        .mesh()
        .unwrap();
        let spec = SupportSpec {
            angles_rad: angles_deg.iter().map(|a| a.to_radians()).collect(),
            contact_arc_m: 0.0,
            kind: SupportKind::Springs {
                radial_stiffness_n_per_m: 5e8,
                tangential_stiffness_n_per_m: 5e8,
            },
        };
        RingModel::new(mesh, Material::STEEL, 0.05, 0.393, Some(&spec), &[]).unwrap()
    }

    /// Eight evenly spaced supports (degenerate mode pairs).
    const EVEN_8: [f64; 8] = [0.0, 45.0, 90.0, 135.0, 180.0, 225.0, 270.0, 315.0];

    fn with_block(block_size: usize) -> LanczosOptions {
        LanczosOptions {
            block_size,
            ..LanczosOptions::default()
        }
    }

    /// Largest |xᵢᵀ M xⱼ − δᵢⱼ| over all pairs of vectors.
    fn m_orthonormality_error(mass: &CscMatrix, vectors: &[Vec<f64>]) -> f64 {
        let mut mx = vec![0.0; mass.n];
        let mut worst = 0.0f64;
        for (i, xi) in vectors.iter().enumerate() {
            mass.mul_vec(xi, &mut mx);
            for (j, xj) in vectors.iter().enumerate() {
                let expected = if i == j { 1.0 } else { 0.0 };
                worst = worst.max((dot(xj, &mx) - expected).abs());
            }
        }
        worst
    }

    /// Largest relative difference between two lists of eigenvalues.
    fn relative_difference(a: &[f64], b: &[f64]) -> f64 {
        a.iter()
            .zip(b)
            .map(|(x, y)| ((x - y) / y).abs())
            .fold(0.0f64, f64::max)
    }

    /// The block method (b = 4 and the default) against the single-vector
    /// method (b = 1, a second method), and the single-vector method against
    /// itself run with more steps and a tighter tolerance: 50 frequencies of
    /// a ring on 8 irregularly spaced supports (no degenerate pairs) agree to
    /// 1e-9 relative and all vectors are M-orthonormal to 1e-10.
    #[test]
    fn block_and_single_vector_lanczos_agree_on_50_modes() {
        let model = ring(
            96,
            2,
            &[0.0, 37.0, 101.0, 130.0, 178.0, 222.0, 259.0, 320.0],
        );
        let (k, m) = (&model.system.stiffness, &model.system.mass);
        let frequencies = |options: &LanczosOptions| {
            let pairs = lowest_modes(k, m, 50, options).unwrap();
            let orthonormality = m_orthonormality_error(m, &pairs.vectors);
            assert!(orthonormality < 1e-10, "{options:?}: {orthonormality}");
            (pairs.frequencies_hz(), pairs.steps)
        };
        let (single, single_steps) = frequencies(&with_block(1));
        let (reference, reference_steps) = frequencies(&LanczosOptions {
            steps_per_mode: 3,
            tolerance: 1e-12,
            ..with_block(1)
        });
        let difference = relative_difference(&single, &reference);
        println!(
            "b = 1: {single_steps} Lanczos vectors, {difference:.2e} from the {reference_steps}-vector reference"
        );
        assert!(difference < 1e-9, "b = 1 vs reference: {difference}");
        for b in [4, LanczosOptions::default().block_size] {
            let (block, steps) = frequencies(&with_block(b));
            let difference = relative_difference(&block, &single);
            println!("b = {b}: {steps} Lanczos vectors, {difference:.2e} from b = 1");
            assert!(
                difference < 1e-9,
                "b = {b}: frequencies differ by {difference}"
            );
        }
    }

    /// Eight evenly spaced supports leave most mode pairs exactly degenerate;
    /// the default block method finds both copies of each pair: its 50
    /// eigenvalues match faer's dense generalized solver to 1e-9 relative.
    #[test]
    fn block_lanczos_resolves_degenerate_pairs_like_the_dense_solver() {
        let model = ring(96, 2, &EVEN_8);
        let (k, m) = (&model.system.stiffness, &model.system.mass);
        let dense = dense_generalized_eigenvalues(k, m).unwrap();
        let pairs = lowest_modes(k, m, 50, &LanczosOptions::default()).unwrap();
        let difference = relative_difference(&pairs.eigenvalues, &dense[..50]);
        println!(
            "{} DOF, {} Lanczos vectors: largest relative eigenvalue difference from the dense solver {difference:.2e}",
            k.n, pairs.steps
        );
        assert!(difference < 1e-9, "{difference}");
        assert!(m_orthonormality_error(m, &pairs.vectors) < 1e-10);
    }

    /// A free ring (three rigid-body modes) with block sizes that do not
    /// divide the number of DOFs, asking for every mode: the basis fills the
    /// whole space and the eigenvalues are those of the dense solver.
    #[test]
    fn whole_spectrum_of_a_free_ring_matches_dense_solver() {
        let mesh = PlainRingSpec {
            inner_radius_m: 0.345,
            outer_radius_m: 0.393,
            circumferential_elements: 8,
            radial_elements: 1,
        }
        .mesh()
        .unwrap();
        let model = RingModel::new(mesh, Material::STEEL, 0.05, 0.393, None, &[]).unwrap();
        let (k, m) = (&model.system.stiffness, &model.system.mass);
        let n = k.n;
        let dense = dense_generalized_eigenvalues(k, m).unwrap();
        let scale = dense[n - 1];
        for b in [3, 7] {
            assert_ne!(n % b, 0);
            let pairs = lowest_modes(k, m, n, &with_block(b)).unwrap();
            for (i, (l, d)) in pairs.eigenvalues.iter().zip(&dense).enumerate() {
                assert!(
                    (l - d).abs() < 1e-9 * scale,
                    "b = {b}, mode {i}: {l} vs {d}"
                );
            }
            assert!(
                pairs.eigenvalues[..3]
                    .iter()
                    .all(|l| l.abs() < 1e-9 * scale)
            );
            assert!(m_orthonormality_error(m, &pairs.vectors) < 1e-9);
        }
    }

    /// K = diag(1, 1, 1, 2, 2, 2, …), M = I: each eigenvalue has multiplicity
    /// three, so a Krylov space of block size 1 or 2 from one start block
    /// becomes invariant and the iteration must continue from fresh vectors
    /// (deflation) to find every copy.
    #[test]
    fn multiplicity_beyond_block_size_is_found_through_deflation() {
        let n = 60;
        let diagonal = |values: &dyn Fn(usize) -> f64| {
            let mut a = CscMatrix::from_pattern(n, (0..n).map(|i| (i, i)).collect());
            for i in 0..n {
                a.values[i] = values(i);
            }
            a
        };
        let k = diagonal(&|i| (1 + i / 3) as f64);
        let m = diagonal(&|_| 1.0);
        for b in [1, 2] {
            let pairs = lowest_modes(
                &k,
                &m,
                12,
                &LanczosOptions {
                    shift_rad2_s2: Some(-0.5),
                    ..with_block(b)
                },
            )
            .unwrap();
            for (i, l) in pairs.eigenvalues.iter().enumerate() {
                let exact = (1 + i / 3) as f64;
                assert!((l - exact).abs() < 1e-10, "b = {b}, mode {i}: {l}");
            }
            assert!(m_orthonormality_error(&m, &pairs.vectors) < 1e-10);
        }
    }

    #[test]
    fn bad_block_size_is_a_typed_error() {
        let model = ring(16, 1, &EVEN_8);
        let (k, m) = (&model.system.stiffness, &model.system.mass);
        for b in [0, MAX_BLOCK_SIZE + 1] {
            let err = lowest_modes(k, m, 4, &with_block(b)).unwrap_err();
            assert!(err.to_string().contains("lanczos.block_size"), "{err}");
        }
    }
}
