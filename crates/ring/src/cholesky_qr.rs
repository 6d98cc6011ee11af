//! Cholesky QR of a block of vectors in the M-inner product (Stathopoulos &
//! Wu 2002, "A block orthogonalization procedure with constant
//! synchronization requirements", SIAM J. Sci. Comput. 23:2165; done twice,
//! Yamamoto, Nakatsukasa, Yanagisawa & Fukaya 2015, "Roundoff error analysis
//! of the CholeskyQR2 algorithm", Electron. Trans. Numer. Anal. 44:306): the
//! Gram matrix G = Wᵀ M W = RᵀR of the n × b block W gives W = Q R with
//! Q = W R⁻¹ M-orthonormal, all in matrix–matrix products. The loss of
//! orthogonality of one step grows like ε κ², with κ the condition number
//! of W with its columns scaled to unit M-norm, which the step estimates.

use crate::linalg::{dense_cholesky, dense_transpose_product, solve_right_lower_transposed};

/// Smallest accepted ratio r_ii / ‖w_i‖_M, the sine of the angle between a
/// column and the span of the block's earlier columns: below it the block is
/// too close to dependent for its Gram matrix (condition number squared
/// beyond ≈ 10¹², relative error of R beyond ≈ 10⁻⁴) and is left to a
/// column-by-column method.
const MIN_SINE: f64 = 1e-6;

/// One Cholesky QR step of a block.
#[derive(Debug, Clone, PartialEq)]
pub struct CholeskyQrStep {
    /// The upper triangular factor R of W = Q R, column-major b × b.
    pub r: Vec<f64>,
    /// ‖R̃‖₁ ‖R̃⁻¹‖₁ for R̃ = R D⁻¹, D = diag(‖w_i‖_M): the 1-norm condition
    /// number of the column-scaled block, by which the step can magnify
    /// components the block had along other vectors.
    pub condition: f64,
}

/// Replaces the column-major n × b block W = `w` by W R⁻¹ and `mw` = M W by
/// M W R⁻¹, with RᵀR = Wᵀ M W. Returns `None`, leaving both untouched,
/// when the Gram matrix is not numerically positive definite or a column
/// would be normalised from an M-norm r_ii at most `floor` or below
/// `MIN_SINE` (10⁻⁶) of its own M-norm.
pub fn cholesky_qr_step(
    w: &mut [f64],
    mw: &mut [f64],
    n: usize,
    b: usize,
    floor: f64,
) -> Option<CholeskyQrStep> {
    let mut gram = dense_transpose_product(w, n, b, mw, b);
    for i in 0..b {
        for j in 0..i {
            let mean = 0.5 * (gram[j * b + i] + gram[i * b + j]);
            gram[j * b + i] = mean;
            gram[i * b + j] = mean;
        }
    }
    let l = dense_cholesky(b, &gram)?;
    let norms: Vec<f64> = (0..b).map(|i| gram[i * b + i].max(0.0).sqrt()).collect();
    let dependent = (0..b).any(|i| {
        let diagonal = l[i * b + i];
        !(diagonal > floor && diagonal >= MIN_SINE * norms[i])
    });
    if dependent {
        return None;
    }
    let r: Vec<f64> = (0..b * b).map(|k| l[(k % b) * b + k / b]).collect();
    let condition = scaled_condition(&r, &norms, b);
    solve_right_lower_transposed(w, n, b, &l);
    solve_right_lower_transposed(mw, n, b, &l);
    Some(CholeskyQrStep { r, condition })
}

/// ‖R̃‖₁ ‖R̃⁻¹‖₁ for R̃ = R D⁻¹, R upper triangular (column-major b × b)
/// with a positive diagonal, D = diag(`norms`); R̃⁻¹ by back substitution.
fn scaled_condition(r: &[f64], norms: &[f64], b: usize) -> f64 {
    let scaled: Vec<f64> = (0..b * b).map(|k| r[k] / norms[k / b]).collect();
    let mut inverse = vec![0.0; b * b];
    for c in 0..b {
        inverse[c * b + c] = 1.0 / scaled[c * b + c];
        for i in (0..c).rev() {
            let sum: f64 = (i + 1..=c)
                .map(|k| scaled[k * b + i] * inverse[c * b + k])
                .sum();
            inverse[c * b + i] = -sum / scaled[i * b + i];
        }
    }
    one_norm(&scaled, b) * one_norm(&inverse, b)
}

/// Largest column sum of |entries| of a column-major b × b matrix.
fn one_norm(a: &[f64], b: usize) -> f64 {
    a.chunks_exact(b.max(1))
        .map(|column| column.iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// M = diag(1, 2, …, n), and a block of b columns of growing mutual
    /// dependence.
    fn problem(n: usize, b: usize, closeness: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let mass: Vec<f64> = (1..=n).map(|i| i as f64).collect();
        let shared: Vec<f64> = (0..n).map(|i| (0.37 * i as f64).sin()).collect();
        let w: Vec<f64> = (0..n * b)
            .map(|k| {
                let (i, c) = (k % n, k / n);
                shared[i] + closeness * (0.11 * ((i + 1) * (c + 2)) as f64).cos()
            })
            .collect();
        let mw: Vec<f64> = w.iter().enumerate().map(|(k, v)| v * mass[k % n]).collect();
        (mass, w, mw)
    }

    fn m_gram(mass: &[f64], w: &[f64], n: usize, b: usize) -> Vec<f64> {
        let mut gram = vec![0.0; b * b];
        for i in 0..b {
            for j in 0..b {
                gram[j * b + i] = (0..n).map(|k| w[i * n + k] * mass[k] * w[j * n + k]).sum();
            }
        }
        gram
    }

    /// Two steps leave a block of condition ≈ 10⁴ M-orthonormal to 1e-14,
    /// keep `mw` = M W, and Q R₂ R₁ reproduces the block to 1e-12 relative.
    #[test]
    fn two_steps_orthonormalise_an_ill_conditioned_block() {
        let (n, b) = (3000, 5);
        let (mass, w0, mw0) = problem(n, b, 1e-3);
        let (mut w, mut mw) = (w0.clone(), mw0.clone());
        let first = cholesky_qr_step(&mut w, &mut mw, n, b, 0.0).unwrap();
        assert!(first.condition > 1e3, "{}", first.condition);
        let second = cholesky_qr_step(&mut w, &mut mw, n, b, 0.0).unwrap();
        assert!(second.condition < 1.0 + 1e-6, "{}", second.condition);
        let gram = m_gram(&mass, &w, n, b);
        for i in 0..b {
            for j in 0..b {
                let expected = if i == j { 1.0 } else { 0.0 };
                assert!((gram[j * b + i] - expected).abs() < 1e-14, "{i} {j}");
            }
        }
        for (k, v) in mw.iter().enumerate() {
            assert!((v - w[k] * mass[k % n]).abs() < 1e-12 * mass[k % n]);
        }
        let r: Vec<f64> = (0..b * b)
            .map(|k| {
                let (i, c) = (k % b, k / b);
                (0..b)
                    .map(|j| second.r[j * b + i] * first.r[c * b + j])
                    .sum()
            })
            .collect();
        let scale = w0.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for c in 0..b {
            for i in 0..n {
                let rebuilt: f64 = (0..=c).map(|k| w[k * n + i] * r[c * b + k]).sum();
                assert!((rebuilt - w0[c * n + i]).abs() < 1e-12 * scale);
            }
        }
    }

    /// A block with two equal columns is dependent: `None`, block untouched.
    #[test]
    fn dependent_block_is_refused() {
        let (n, b) = (200, 3);
        let (_, mut w, mut mw) = problem(n, b, 0.5);
        let copy = w[..n].to_vec();
        w[2 * n..].copy_from_slice(&copy);
        let copy = mw[..n].to_vec();
        mw[2 * n..].copy_from_slice(&copy);
        let (w0, mw0) = (w.clone(), mw.clone());
        assert!(cholesky_qr_step(&mut w, &mut mw, n, b, 0.0).is_none());
        assert_eq!((w, mw), (w0, mw0));
    }
}
