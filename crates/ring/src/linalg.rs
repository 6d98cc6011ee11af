//! Every call into faer (pinned at 0.24.4) lives here: sparse Cholesky
//! factorisation and solves, products of tall dense blocks, dense Cholesky
//! factors and triangular solves of small blocks, and dense self-adjoint
//! eigen decompositions.

use crate::error::RingError;
use crate::lower_triangle::LowerTriangle;
use crate::row_chunks::row_chunks;
use crate::sparse::CscMatrix;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::matmul::matmul;
use faer::linalg::triangular_solve::solve_lower_triangular_in_place;
use faer::reborrow::{Reborrow, ReborrowMut};
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::linalg::cholesky::{
    CholeskySymbolicParams, LltRef, SymbolicCholesky, SymmetricOrdering,
    factorize_symbolic_cholesky,
};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Accum, Conj, Mat, MatMut, MatRef, Par, Side};
use rayon::prelude::*;
use std::sync::Arc;

/// Sparse LLᵀ factorisation (faer, AMD fill-reducing ordering, supernodal) of
/// a symmetric positive definite matrix, from its lower triangle with 32-bit
/// indices ([`LowerTriangle`]). The supernodal form is forced: its dense
/// supernode blocks make solves with several right-hand sides much cheaper
/// per vector than the column-by-column simplicial form.
#[derive(Debug, Clone)]
pub struct SparseCholesky {
    n: usize,
    symbolic: Arc<SymbolicCholesky<u32>>,
    values: Vec<f64>,
}

impl SparseCholesky {
    /// Factors `a` (its lower triangle is read). `name` names the matrix in errors.
    pub fn factor(a: &CscMatrix, name: &'static str) -> Result<Self, RingError> {
        Self::factor_lower(&LowerTriangle::of(a, 1.0, None)?, name)
    }

    /// Factors αA + βB (their lower triangles are read, the patterns may
    /// differ), without forming the combination in full: a shift-invert
    /// operator K − σM, or the effective stiffness of an implicit time step.
    /// `name` names the matrix in errors.
    pub fn factor_combination(
        a: &CscMatrix,
        alpha: f64,
        b: &CscMatrix,
        beta: f64,
        name: &'static str,
    ) -> Result<Self, RingError> {
        Self::factor_lower(&LowerTriangle::of(a, alpha, Some((b, beta)))?, name)
    }

    fn factor_lower(lower: &LowerTriangle, name: &'static str) -> Result<Self, RingError> {
        let n = lower.n;
        let pattern =
            SymbolicSparseColMatRef::new_checked(n, n, &lower.col_ptr, None, &lower.row_idx);
        let params = CholeskySymbolicParams {
            supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SUPERNODAL,
            ..Default::default()
        };
        let symbolic =
            factorize_symbolic_cholesky(pattern, Side::Lower, SymmetricOrdering::Amd, params)
                .map_err(|_| RingError::Factorisation { matrix: name })?;
        let par = Par::rayon(0);
        let mut values = vec![0.0; symbolic.len_val()];
        let mut scratch =
            MemBuffer::new(symbolic.factorize_numeric_llt_scratch::<f64>(par, Default::default()));
        symbolic
            .factorize_numeric_llt(
                &mut values,
                SparseColMatRef::new(pattern, &lower.values),
                Side::Lower,
                Default::default(),
                par,
                MemStack::new(&mut scratch),
                Default::default(),
            )
            .map_err(|_| RingError::Factorisation { matrix: name })?;
        Ok(SparseCholesky {
            n,
            symbolic: Arc::new(symbolic),
            values,
        })
    }

    /// Order of the factored matrix.
    pub fn order(&self) -> usize {
        self.n
    }

    /// Overwrites `rhs` (length n·k, column-major, k right-hand sides) with
    /// A⁻¹ rhs. Several right-hand sides are split into one group per
    /// thread, each group solved in one sequential pass over the factor, the
    /// groups in parallel: faer's supernodal solve goes through the
    /// supernodes one after the other, so its own parallel mode can only
    /// split the small dense products inside each supernode. A single
    /// right-hand side (a time step of the direct integration) is solved in
    /// one pass with that parallel mode.
    pub fn solve_in_place(&self, rhs: &mut [f64]) {
        let n = self.n.max(1);
        let k = rhs.len() / n;
        let threads = rayon::current_num_threads();
        if k < 2 || threads < 2 {
            return self.solve_pass(rhs, Par::rayon(0));
        }
        let per_thread = k.div_ceil(threads);
        rhs.par_chunks_mut(per_thread * n)
            .for_each(|group| self.solve_pass(group, Par::Seq));
    }

    /// All right-hand sides of `rhs` (column-major) in one pass over the
    /// factor, with parallelism `par` inside it.
    fn solve_pass(&self, rhs: &mut [f64], par: Par) {
        let k = rhs.len() / self.n.max(1);
        let mut scratch = MemBuffer::new(self.symbolic.solve_in_place_scratch::<f64>(k, par));
        LltRef::new(&self.symbolic, &self.values).solve_in_place_with_conj(
            Conj::No,
            MatMut::from_column_major_slice_mut(rhs, self.n, k),
            par,
            MemStack::new(&mut scratch),
        );
    }
}

/// Rows of the tall blocks handled by one parallel work item in
/// [`dense_transpose_product`], [`dense_product`],
/// [`dense_product_columns`] and [`solve_right_lower_transposed`].
const ROWS_PER_CHUNK: usize = 2048;

/// Qᵀ X for a column-major n × k block Q and an n × c block X: the
/// column-major k × c result. The long inner dimension n is cut into row
/// chunks whose small products (faer dense products) run in parallel and are
/// summed in chunk order, so the result does not depend on the thread count.
pub fn dense_transpose_product(q: &[f64], n: usize, k: usize, x: &[f64], c: usize) -> Vec<f64> {
    let q = MatRef::from_column_major_slice(q, n, k);
    let x = MatRef::from_column_major_slice(x, n, c);
    let parts: Vec<Vec<f64>> = (0..n.div_ceil(ROWS_PER_CHUNK))
        .into_par_iter()
        .map(|chunk| {
            let start = chunk * ROWS_PER_CHUNK;
            let rows = ROWS_PER_CHUNK.min(n - start);
            let mut part = vec![0.0; k * c];
            matmul(
                MatMut::from_column_major_slice_mut(&mut part, k, c),
                Accum::Replace,
                q.subrows(start, rows).transpose(),
                x.subrows(start, rows),
                1.0,
                Par::Seq,
            );
            part
        })
        .collect();
    let mut out = vec![0.0; k * c];
    for part in &parts {
        out.iter_mut().zip(part).for_each(|(o, p)| *o += p);
    }
    out
}

/// Y ← Y + a·Q S for a column-major n × k block Q, a k × c block S and an
/// n × c block Y: row chunks of Q and Y are multiplied in parallel, each by
/// one sequential faer dense product. On two cores this is as fast as faer's
/// own parallel product of such tall, thin blocks or faster (8.5 against
/// 8.8 ms for 86 400 × 132 by 132 × 6, 20 against 24 ms by 132 × 50), and
/// every row of the result is formed the same way whatever the number of
/// threads.
pub fn dense_product(q: &[f64], n: usize, k: usize, s: &[f64], c: usize, a: f64, y: &mut [f64]) {
    let s = MatRef::from_column_major_slice(s, k, c);
    MatMut::from_column_major_slice_mut(y, n, c)
        .par_row_chunks_mut(ROWS_PER_CHUNK)
        .zip(MatRef::from_column_major_slice(q, n, k).par_row_chunks(ROWS_PER_CHUNK))
        .for_each(|(y, q)| matmul(y, Accum::Add, q, s, a, Par::Seq));
}

/// The c columns of Q S for a column-major n × k block Q and a k × c block
/// S, each as a vector of its own: row chunks are multiplied in parallel,
/// each by one sequential faer dense product into a buffer of its thread,
/// and copied into the vectors, so that no n × c intermediate is formed.
pub fn dense_product_columns(q: &[f64], n: usize, k: usize, s: &[f64], c: usize) -> Vec<Vec<f64>> {
    let mut columns: Vec<Vec<f64>> = (0..c).map(|_| vec![0.0; n]).collect();
    let q = MatRef::from_column_major_slice(q, n, k);
    let s = MatRef::from_column_major_slice(s, k, c);
    row_chunks(columns.iter_mut().map(Vec::as_mut_slice), n, ROWS_PER_CHUNK)
        .into_par_iter()
        .enumerate()
        .for_each_init(
            || Mat::<f64>::zeros(ROWS_PER_CHUNK, c),
            |part, (chunk, mut pieces)| {
                let rows = pieces.first().map_or(0, |piece| piece.len());
                let mut part = part.as_mut().subrows_mut(0, rows);
                let q = q.subrows(chunk * ROWS_PER_CHUNK, rows);
                matmul(part.rb_mut(), Accum::Replace, q, s, 1.0, Par::Seq);
                for (j, piece) in pieces.iter_mut().enumerate() {
                    piece
                        .iter_mut()
                        .zip(part.rb().col(j).iter())
                        .for_each(|(y, v)| *y = *v);
                }
            },
        );
    columns
}

/// The lower triangular Cholesky factor L (column-major, G = L Lᵀ) of the
/// symmetric b × b matrix `g` given column-major (its lower triangle is
/// read; faer's dense LLᵀ), or `None` when `g` is not numerically positive
/// definite.
pub fn dense_cholesky(b: usize, g: &[f64]) -> Option<Vec<f64>> {
    let llt = Mat::from_fn(b, b, |i, j| g[j * b + i])
        .llt(Side::Lower)
        .ok()?;
    let l = llt.L();
    Some((0..b * b).map(|k| l[(k % b, k / b)]).collect())
}

/// W ← W L⁻ᵀ for a column-major n × b block W and a lower triangular b × b
/// matrix L (column-major; with R = Lᵀ this is W R⁻¹): every row chunk of W
/// is a set of independent right-hand sides of L Xᵀ = Wᵀ, solved in
/// parallel by faer's triangular solve.
pub fn solve_right_lower_transposed(w: &mut [f64], n: usize, b: usize, l: &[f64]) {
    let l = MatRef::from_column_major_slice(l, b, b);
    MatMut::from_column_major_slice_mut(w, n, b)
        .par_row_chunks_mut(ROWS_PER_CHUNK)
        .for_each(|rows| solve_lower_triangular_in_place(l, rows.transpose_mut(), Par::Seq));
}

/// The power of two nearest above the largest |entry| (1 for a zero matrix):
/// dividing by it is exact and brings the entries to [−1, 1].
fn power_of_two_scale(a: &[f64]) -> f64 {
    let largest = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    if largest > 0.0 && largest.is_finite() {
        2f64.powi(largest.log2().ceil() as i32)
    } else {
        1.0
    }
}

/// Eigenvalues (ascending) and eigenvectors (column-major n×n) of a dense
/// symmetric matrix given column-major (faer's self-adjoint eigen solver).
/// The matrix is scaled exactly to entries of order one first: on matrices
/// with tiny entries (the Lanczos projections here are of order 10⁻⁸ with
/// couplings down to 10⁻³⁰) the unscaled solver was seen to misplace one
/// copy of a double eigenvalue by 10⁻⁷ relative.
pub fn dense_symmetric_eigen(n: usize, a: &[f64]) -> Result<(Vec<f64>, Vec<f64>), RingError> {
    let scale = power_of_two_scale(a);
    let mat = Mat::from_fn(n, n, |i, j| a[j * n + i] / scale);
    let evd = mat
        .self_adjoint_eigen(Side::Lower)
        .map_err(|_| RingError::DenseEigen)?;
    let values = (0..n).map(|i| evd.S()[i] * scale).collect();
    let u = evd.U();
    let mut vectors = vec![0.0; n * n];
    for j in 0..n {
        for i in 0..n {
            vectors[j * n + i] = u[(i, j)];
        }
    }
    Ok((values, vectors))
}

/// Eigenvalues λ (ascending) of the dense generalized problem K x = λ M x with
/// M positive definite: the eigenvalues of L⁻¹ K L⁻ᵀ with M = L Lᵀ.
pub fn dense_generalized_eigenvalues(k: &CscMatrix, m: &CscMatrix) -> Result<Vec<f64>, RingError> {
    let n = k.n;
    let kd = k.to_dense();
    let md = m.to_dense();
    let mmat = Mat::from_fn(n, n, |i, j| md[j * n + i]);
    let llt = mmat
        .llt(Side::Lower)
        .map_err(|_| RingError::Factorisation {
            matrix: "dense mass",
        })?;
    let l = llt.L();
    let mut x = Mat::from_fn(n, n, |i, j| kd[j * n + i]);
    solve_lower_triangular_in_place(l, x.as_mut(), Par::Seq);
    let mut y = x.transpose().to_owned();
    solve_lower_triangular_in_place(l, y.as_mut(), Par::Seq);
    let sym: Vec<f64> = (0..n * n)
        .map(|k| 0.5 * (y[(k % n, k / n)] + y[(k / n, k % n)]))
        .collect();
    dense_symmetric_eigen(n, &sym).map(|(values, _)| values)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn laplacian(n: usize) -> CscMatrix {
        let mut pattern = Vec::new();
        for i in 0..n {
            pattern.push((i, i));
            if i + 1 < n {
                pattern.push((i + 1, i));
                pattern.push((i, i + 1));
            }
        }
        let mut a = CscMatrix::from_pattern(n, pattern);
        for i in 0..n {
            let p = a.position(i, i).unwrap();
            a.values[p] = 2.0;
            if i + 1 < n {
                let p = a.position(i + 1, i).unwrap();
                a.values[p] = -1.0;
                let p = a.position(i, i + 1).unwrap();
                a.values[p] = -1.0;
            }
        }
        a
    }

    /// The columns of Q S over several row chunks are those of the
    /// product accumulated into one block and of the sums written out.
    #[test]
    fn product_columns_match_the_block_product() {
        let (n, k, c) = (5000, 7, 3);
        let q: Vec<f64> = (0..n * k)
            .map(|i| ((i * 31 + 7) % 17) as f64 - 8.0)
            .collect();
        let s: Vec<f64> = (0..k * c)
            .map(|i| ((i * 5 + 1) % 9) as f64 * 0.25)
            .collect();
        let columns = dense_product_columns(&q, n, k, &s, c);
        let mut block = vec![0.0; n * c];
        dense_product(&q, n, k, &s, c, 1.0, &mut block);
        for (j, column) in columns.iter().enumerate() {
            for (i, value) in column.iter().enumerate() {
                let exact: f64 = (0..k).map(|l| q[l * n + i] * s[j * k + l]).sum();
                assert!((value - block[j * n + i]).abs() < 1e-12 * exact.abs().max(1.0));
                assert!(
                    (value - exact).abs() < 1e-12 * exact.abs().max(1.0),
                    "({i}, {j})"
                );
            }
        }
    }

    #[test]
    fn cholesky_solve_recovers_rhs() {
        let a = laplacian(50);
        let chol = SparseCholesky::factor(&a, "laplacian").unwrap();
        let x: Vec<f64> = (0..50).map(|i| (i as f64 * 0.3).sin()).collect();
        let mut b = vec![0.0; 50];
        a.mul_vec(&x, &mut b);
        chol.solve_in_place(&mut b);
        for (u, v) in b.iter().zip(x.iter()) {
            assert!((u - v).abs() < 1e-10);
        }
    }

    #[test]
    fn dense_eigen_of_laplacian_matches_closed_form() {
        // eigenvalues of tridiag(-1, 2, -1): 2 − 2 cos(kπ/(n+1))
        let n = 12;
        let a = laplacian(n);
        let (vals, _) = dense_symmetric_eigen(n, &a.to_dense()).unwrap();
        for (k, v) in vals.iter().enumerate() {
            let exact = 2.0 - 2.0 * ((k + 1) as f64 * std::f64::consts::PI / (n + 1) as f64).cos();
            assert!((v - exact).abs() < 1e-12);
        }
    }

    /// A symmetric tridiagonal matrix of the Lanczos kind at a tiny scale
    /// (n = 300): diagonal 10⁻⁸/(1, 1, 2, 2, 3, 3, …) with couplings 10⁻²⁸
    /// between the two copies of each value and 10⁻¹⁴ between neighbours.
    /// Its eigenvalues are 10⁻⁸ times those of the same matrix at order one,
    /// to 1e-12 relative (faer 0.24.4 alone misses by up to 7e-6 here).
    #[test]
    fn dense_eigen_is_scale_invariant_on_tiny_matrices() {
        let n = 300;
        let build = |unit: f64| {
            let mut a = vec![0.0; n * n];
            for i in 0..n {
                a[i * n + i] = unit / (1 + i / 2) as f64;
                if i + 1 < n {
                    let coupling = if i % 2 == 0 { 1e-20 } else { 1e-6 } * unit;
                    a[i * n + i + 1] = coupling;
                    a[(i + 1) * n + i] = coupling;
                }
            }
            a
        };
        let (tiny, _) = dense_symmetric_eigen(n, &build(1e-8)).unwrap();
        let (unit, _) = dense_symmetric_eigen(n, &build(1.0)).unwrap();
        for (t, u) in tiny.iter().zip(&unit) {
            assert!((t / 1e-8 - u).abs() < 1e-12 * u.abs(), "{t} vs {u}");
        }
    }

    #[test]
    fn indefinite_matrix_is_a_typed_error() {
        let mut a = laplacian(4);
        let p = a.position(0, 0).unwrap();
        a.values[p] = -5.0;
        assert!(matches!(
            SparseCholesky::factor(&a, "test"),
            Err(RingError::Factorisation { matrix: "test" })
        ));
    }
}
