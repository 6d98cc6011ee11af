//! The basis of block shift-invert Lanczos: the M-orthonormal Lanczos vectors
//! Q and their mass products P = M Q as the columns of two column-major n × k
//! blocks, and the block Gram–Schmidt steps that extend it (Grimes, Lewis &
//! Simon 1994, SIAM J. Matrix Anal. Appl. 15:228).
//!
//! A new block W = A Q_j first has the block three-term recurrence
//! subtracted (W ← W − Q_j A_j − Q_{j−1} B_jᵀ, where the large cancellation
//! happens). It is then orthogonalised against the whole basis by classical
//! block Gram–Schmidt in the M-inner product, as dense matrix products
//! (C = Pᵀ W, W ← W − Q C), and M-orthonormalised among itself by Cholesky
//! QR of its Gram matrix ([`crate::cholesky_qr`]). Both are done a second
//! time, never a third ("twice is enough": Giraud, Langou, Rozložník & van
//! den Eshof 2005, Numer. Math. 101:87; for blocks, Barlow & Smoktunowicz
//! 2013, Numer. Math. 123:395), the Cholesky QR always, the pass against the
//! basis only when the first may have left more than round-off along it: when
//! it removed more than 1 − 1/√2 of some column's M-norm (the
//! Daniel–Gragg–Kaufman–Stewart 1976 criterion, Math. Comp. 30:772) or the
//! block is so ill-conditioned that normalising it magnifies what is left by
//! more than `ONE_PASS_CONDITION` (8). A block too close to dependent for its
//! Gram matrix (an invariant subspace) is M-orthonormalised column by column
//! by modified Gram–Schmidt instead, where a dependent column is replaced by
//! a fresh random vector orthogonal to the basis, with a zero diagonal entry
//! of B.

use crate::block_sparse::BlockSparseMatrix;
use crate::cholesky_qr::cholesky_qr_step;
use crate::linalg::{dense_product, dense_transpose_product};
use crate::sparse::dot;
use std::ops::Range;

/// Largest condition number of a block (columns scaled to unit M-norm) for
/// which one pass against the basis is kept: normalising the block can
/// magnify the round-off it leaves along the basis by this factor.
const ONE_PASS_CONDITION: f64 = 8.0;

/// Deterministic pseudo-random vector in [−1, 1]ⁿ (a fixed linear congruential sequence).
pub fn random_vector(n: usize, seed: u64) -> Vec<f64> {
    let mut state = seed
        .wrapping_mul(6_364_136_223_846_793_005)
        .wrapping_add(1_442_695_040_888_963_407);
    (0..n)
        .map(|_| {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            ((state >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        })
        .collect()
}

/// The coefficients of one extension of the basis by a block W = Q_new B
/// + Q C.
#[derive(Debug, Clone, PartialEq)]
pub struct BlockExtension {
    /// C: W's components along the vectors stored before, column-major
    /// (those vectors × b).
    pub coefficients: Vec<f64>,
    /// B, column-major (appended vectors × b; upper triangular unless a
    /// column was replaced).
    pub below: Vec<f64>,
}

/// Lanczos vectors and their mass products, column-major.
pub struct LanczosBasis {
    n: usize,
    q: Vec<f64>,
    p: Vec<f64>,
    seed: u64,
}

impl LanczosBasis {
    /// An empty basis of vectors of length `n`, with room for `columns` vectors;
    /// replacement vectors are drawn from seeds after `seed`.
    pub fn with_capacity(n: usize, columns: usize, seed: u64) -> Self {
        LanczosBasis {
            n,
            q: Vec::with_capacity(n * columns),
            p: Vec::with_capacity(n * columns),
            seed,
        }
    }

    /// Number of stored vectors.
    pub fn vector_count(&self) -> usize {
        self.q.len() / self.n
    }

    /// The first `k` Lanczos vectors as a column-major n × k block.
    pub fn vectors(&self, k: usize) -> &[f64] {
        &self.q[..k * self.n]
    }

    /// Mass products of the `count` vectors from `start` on, column-major.
    pub fn mass_products(&self, start: usize, count: usize) -> &[f64] {
        &self.p[start * self.n..(start + count) * self.n]
    }

    /// The block three-term recurrence W ← W − Q_j A_j − Q_{j−1} B_jᵀ for
    /// W = A Q_j, with A_j = P_jᵀ W: `block` is the column range of Q_j and
    /// `previous` the column range of Q_{j−1} with B_j (column-major, rows of
    /// Q_j × columns of Q_{j−1}). Returns A_j (column-major).
    pub fn subtract_recurrence(
        &self,
        w: &mut [f64],
        block: Range<usize>,
        previous: Option<(Range<usize>, &[f64])>,
    ) -> Vec<f64> {
        let n = self.n;
        let b = block.len();
        let q_block = &self.q[block.start * n..block.end * n];
        let diagonal = dense_transpose_product(&self.p[block.start * n..block.end * n], n, b, w, b);
        dense_product(q_block, n, b, &diagonal, b, -1.0, w);
        if let Some((range, below)) = previous {
            let c = range.len();
            let transposed: Vec<f64> = (0..b)
                .flat_map(|col| (0..c).map(move |row| below[row * b + col]))
                .collect();
            dense_product(
                &self.q[range.start * n..range.end * n],
                n,
                c,
                &transposed,
                b,
                -1.0,
                w,
            );
        }
        diagonal
    }

    /// Orthogonalises the column-major n × b block `w` against the basis and
    /// M-orthonormalises it, appending the result, so that the given block
    /// is Q C + Q_new B (see the module documentation). A column whose M-norm
    /// falls to `deflation_norm` or below is dependent and replaced. Once
    /// the basis spans the whole space nothing more is appended.
    pub fn extend(
        &mut self,
        mass: &BlockSparseMatrix<'_>,
        w: &mut [f64],
        b: usize,
        deflation_norm: f64,
    ) -> BlockExtension {
        let (n, k) = (self.n, self.vector_count());
        let mut coefficients = self.project_out(w, b);
        let mut mw = vec![0.0; n * b];
        mass.apply(w, &mut mw);
        let mut second_pass = (0..b).any(|c| {
            let column = n * c..n * (c + 1);
            let norm = dot(&w[column.clone()], &mw[column]).max(0.0).sqrt();
            let removed = &coefficients[k * c..k * (c + 1)];
            norm < dot(removed, removed).sqrt()
        });
        // The given block minus Q C is always the current `w` times `factor`.
        let mut factor: Vec<f64> = (0..b * b)
            .map(|i| if i % (b + 1) == 0 { 1.0 } else { 0.0 })
            .collect();
        let first = (k + b <= n)
            .then(|| cholesky_qr_step(w, &mut mw, n, b, deflation_norm))
            .flatten();
        if let Some(first) = &first {
            factor.clone_from(&first.r);
            second_pass |= first.condition > ONE_PASS_CONDITION;
        }
        if second_pass {
            let second = self.project_out(w, b);
            dense_product(&second, k, b, &factor, b, 1.0, &mut coefficients);
            mass.apply(w, &mut mw);
        }
        let below = match first.and_then(|_| cholesky_qr_step(w, &mut mw, n, b, 0.0)) {
            Some(last) => {
                self.q.extend_from_slice(w);
                self.p.extend_from_slice(&mw);
                let mut below = vec![0.0; b * b];
                dense_product(&last.r, b, b, &factor, b, 1.0, &mut below);
                below
            }
            None => {
                let by_columns = self.append_by_columns(mass, w, &mut mw, b, deflation_norm);
                let rows = by_columns.len() / b.max(1);
                let mut below = vec![0.0; rows * b];
                dense_product(&by_columns, rows, b, &factor, b, 1.0, &mut below);
                below
            }
        };
        BlockExtension {
            coefficients,
            below,
        }
    }

    /// One classical Gram–Schmidt pass of the n × b block `w` against the
    /// whole basis in the M-inner product: W ← W − Q C with C = Pᵀ W
    /// (returned, column-major k × b).
    fn project_out(&self, w: &mut [f64], b: usize) -> Vec<f64> {
        let (n, k) = (self.n, self.vector_count());
        let coefficients = dense_transpose_product(&self.p, n, k, w, b);
        dense_product(&self.q, n, k, &coefficients, b, -1.0, w);
        coefficients
    }

    /// Classical Gram–Schmidt of one vector against the whole basis with the
    /// DGKS second pass, keeping `mw` = M w up to date. Returns the
    /// coefficients against every stored vector and ‖w‖_M.
    fn orthogonalise_vector(&self, w: &mut [f64], mw: &mut [f64]) -> (Vec<f64>, f64) {
        let (n, k) = (self.n, self.vector_count());
        let mut total = vec![0.0; k];
        let mut norm = 0.0;
        for pass in 0..2 {
            let c = dense_transpose_product(&self.p, n, k, w, 1);
            dense_product(&self.q, n, k, &c, 1, -1.0, w);
            dense_product(&self.p, n, k, &c, 1, -1.0, mw);
            total.iter_mut().zip(&c).for_each(|(t, v)| *t += v);
            norm = dot(w, mw).max(0.0).sqrt();
            if pass == 0 && norm >= dot(&c, &c).sqrt() {
                break;
            }
        }
        (total, norm)
    }

    fn push(&mut self, w: &[f64], mw: &[f64], norm: f64) {
        self.q.extend(w.iter().map(|v| v / norm));
        self.p.extend(mw.iter().map(|v| v / norm));
    }

    /// M-orthonormalises the columns of the n × b block `w` (already
    /// orthogonal to the basis; `mw` = M w) by modified Gram–Schmidt and
    /// appends them, so that W = Q_new B. A column whose M-norm falls to
    /// `deflation_norm` or below is dependent: it is replaced by a random
    /// vector orthogonal to the basis, with B's diagonal entry zero. Once the
    /// basis spans the whole space nothing more is appended. Returns B, column-major
    /// (rows = appended vectors, b columns).
    fn append_by_columns(
        &mut self,
        mass: &BlockSparseMatrix<'_>,
        w: &mut [f64],
        mw: &mut [f64],
        b: usize,
        deflation_norm: f64,
    ) -> Vec<f64> {
        let n = self.n;
        let first = self.vector_count();
        let mut r = vec![0.0; b * b];
        let mut appended = 0;
        for i in 0..b {
            let wi = &mut w[n * i..n * (i + 1)];
            let mwi = &mut mw[n * i..n * (i + 1)];
            let before = dot(wi, mwi).max(0.0).sqrt();
            for l in 0..appended {
                let ql = &self.q[(first + l) * n..(first + l + 1) * n];
                let pl = &self.p[(first + l) * n..(first + l + 1) * n];
                let c = dot(pl, wi);
                wi.iter_mut().zip(ql).for_each(|(x, q)| *x -= c * q);
                mwi.iter_mut().zip(pl).for_each(|(x, p)| *x -= c * p);
                r[i * b + l] += c;
            }
            if self.vector_count() == n {
                continue;
            }
            let mut norm = dot(wi, mwi).max(0.0).sqrt();
            if appended > 0 && norm < before * std::f64::consts::FRAC_1_SQRT_2 {
                let (c, repaired) = self.orthogonalise_vector(wi, mwi);
                (0..appended).for_each(|l| r[i * b + l] += c[first + l]);
                norm = repaired;
            }
            if norm > deflation_norm {
                r[i * b + appended] = norm;
                self.push(wi, mwi, norm);
            } else {
                self.seed += 1;
                let mut fresh = random_vector(n, self.seed);
                let mut mass_fresh = vec![0.0; n];
                mass.apply(&fresh, &mut mass_fresh);
                let (_, fresh_norm) = self.orthogonalise_vector(&mut fresh, &mut mass_fresh);
                self.push(&fresh, &mass_fresh, fresh_norm);
            }
            appended += 1;
        }
        (0..b)
            .flat_map(|i| r[i * b..i * b + appended].to_vec())
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sparse::CscMatrix;

    /// M = diag(1, 2, …, n).
    fn diagonal_mass(n: usize) -> CscMatrix {
        let mut m = CscMatrix::from_pattern(n, (0..n).map(|i| (i, i)).collect());
        for (i, v) in m.values.iter_mut().enumerate() {
            *v = (i + 1) as f64;
        }
        m
    }

    /// Largest |Qᵀ M Q − I| over the basis and largest |M Q − P|.
    fn basis_errors(basis: &LanczosBasis, mass: &CscMatrix) -> (f64, f64) {
        let (n, k) = (basis.n, basis.vector_count());
        let q = basis.vectors(k);
        let p = basis.mass_products(0, k);
        let mut orthonormality = 0.0f64;
        let mut products = 0.0f64;
        for i in 0..k {
            let qi = &q[i * n..(i + 1) * n];
            for j in 0..k {
                let qj = &q[j * n..(j + 1) * n];
                let mij: f64 = (0..n).map(|r| qi[r] * mass.values[r] * qj[r]).sum();
                orthonormality = orthonormality.max((mij - if i == j { 1.0 } else { 0.0 }).abs());
            }
            for r in 0..n {
                products = products.max((p[i * n + r] - mass.values[r] * qi[r]).abs());
            }
        }
        (orthonormality, products)
    }

    /// A block that lies almost in the span of the basis (one pass leaves
    /// too much along it) and whose own columns are almost dependent
    /// (condition ≈ 10³, beyond one pass): after the extension the basis is
    /// M-orthonormal to 1e-14 and the block is Q C + Q_new B to 1e-13.
    #[test]
    fn extension_by_a_nearly_dependent_block_stays_orthonormal() {
        let (n, b) = (400, 4);
        let mass_matrix = diagonal_mass(n);
        let mass = BlockSparseMatrix::new(&mass_matrix).unwrap();
        let mut basis = LanczosBasis::with_capacity(n, 2 * b, 9);
        let mut start: Vec<f64> = (1..=b as u64).flat_map(|s| random_vector(n, s)).collect();
        basis.extend(&mass, &mut start, b, 0.0);
        assert_eq!(basis.vector_count(), b);
        let shared = random_vector(n, 7);
        let block: Vec<f64> = (0..n * b)
            .map(|k| {
                let (r, c) = (k % n, k / n);
                let along: f64 = (0..b)
                    .map(|j| basis.q[j * n + r] * (1 + j + c) as f64)
                    .sum();
                along + 1e-5 * (shared[r] + 1e-3 * random_vector(n, 20 + c as u64)[r])
            })
            .collect();
        let mut w = block.clone();
        let extension = basis.extend(&mass, &mut w, b, 0.0);
        assert_eq!(basis.vector_count(), 2 * b);
        let (orthonormality, products) = basis_errors(&basis, &mass_matrix);
        assert!(orthonormality < 1e-14, "{orthonormality}");
        assert!(products < 1e-12, "{products}");
        let q = basis.vectors(2 * b);
        let scale = block.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for c in 0..b {
            for r in 0..n {
                let old: f64 = (0..b)
                    .map(|j| q[j * n + r] * extension.coefficients[c * b + j])
                    .sum();
                let new: f64 = (0..b)
                    .map(|j| q[(b + j) * n + r] * extension.below[c * b + j])
                    .sum();
                assert!(
                    (old + new - block[c * n + r]).abs() < 1e-13 * scale,
                    "({r}, {c})"
                );
            }
        }
    }
}
