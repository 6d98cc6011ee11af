//! Products Y = A X of a symmetric sparse matrix with a block of vectors:
//! all b vectors in one pass over the matrix (the sparse matrix – multiple
//! vector product of Im, Yelick & Vuduc 2004, "SPARSITY: optimization
//! framework for sparse matrix kernels", Int. J. High Perform. Comput. Appl.
//! 18:135), with 32-bit row indices, so that each matrix entry is read once
//! per block and costs 12 bytes instead of 16. The rows are cut into chunks
//! handled in parallel.

use crate::error::RingError;
use crate::row_chunks::row_chunks;
use crate::sparse::{CscMatrix, index_u32};
use rayon::prelude::*;
use std::ops::Range;

/// Rows handled by one parallel work item.
const ROWS_PER_CHUNK: usize = 4096;

/// Most vectors gathered together by one pass of the inner kernel (their
/// partial sums stay in registers).
const KERNEL_WIDTH: usize = 8;

/// A symmetric sparse matrix (both triangles stored) in compressed sparse
/// column form with `u32` row indices (its column offsets and values
/// borrowed from the [`CscMatrix`] it was made from), for products with
/// blocks of vectors.
#[derive(Debug, Clone, PartialEq)]
pub struct BlockSparseMatrix<'a> {
    n: usize,
    col_ptr: &'a [usize],
    row_idx: Vec<u32>,
    values: &'a [f64],
}

impl<'a> BlockSparseMatrix<'a> {
    /// The matrix `matrix` with 32-bit row indices. Fails when the order
    /// exceeds `u32::MAX`, which such indices cannot address.
    pub fn new(matrix: &'a CscMatrix) -> Result<Self, RingError> {
        index_u32(matrix.n, "matrix order")?;
        // every row index is below the order, so it fits as well
        let row_idx = matrix.row_idx.iter().map(|&r| r as u32).collect();
        Ok(BlockSparseMatrix {
            n: matrix.n,
            col_ptr: &matrix.col_ptr,
            row_idx,
            values: &matrix.values,
        })
    }

    /// Y = A X for column-major n × b blocks X = `x` and Y = `y` (b =
    /// `x.len() / n`). Since A is symmetric, row i of Y is gathered from
    /// column i of A, for up to eight vectors in one pass over its
    /// entries; each entry of Y is the sum over the column in stored order,
    /// as [`CscMatrix::mul_vec`] forms it.
    pub fn apply(&self, x: &[f64], y: &mut [f64]) {
        let n = self.n;
        if n == 0 {
            return;
        }
        let b = x.len() / n;
        row_chunks(y.chunks_exact_mut(n).take(b), n, ROWS_PER_CHUNK)
            .into_par_iter()
            .enumerate()
            .for_each(|(chunk, mut outputs)| {
                let start = chunk * ROWS_PER_CHUNK;
                let rows = start..start + outputs.first().map_or(0, |o| o.len());
                for first in (0..b).step_by(KERNEL_WIDTH) {
                    let width = KERNEL_WIDTH.min(b - first);
                    let inputs = &x[first * n..(first + width) * n];
                    let outputs = &mut outputs[first..first + width];
                    let rows = rows.clone();
                    match width {
                        1 => self.gather::<1>(rows, inputs, outputs),
                        2 => self.gather::<2>(rows, inputs, outputs),
                        3 => self.gather::<3>(rows, inputs, outputs),
                        4 => self.gather::<4>(rows, inputs, outputs),
                        5 => self.gather::<5>(rows, inputs, outputs),
                        6 => self.gather::<6>(rows, inputs, outputs),
                        7 => self.gather::<7>(rows, inputs, outputs),
                        _ => self.gather::<KERNEL_WIDTH>(rows, inputs, outputs),
                    }
                }
            });
    }

    /// `outputs[g][i − rows.start]` = column i of A · vector g of the W
    /// column-major vectors `inputs`, for i in `rows`.
    fn gather<const W: usize>(
        &self,
        rows: Range<usize>,
        inputs: &[f64],
        outputs: &mut [&mut [f64]],
    ) {
        let n = self.n;
        let vectors: [&[f64]; W] = std::array::from_fn(|g| &inputs[g * n..(g + 1) * n]);
        for (local, i) in rows.enumerate() {
            let entries = self.col_ptr[i]..self.col_ptr[i + 1];
            let mut sums = [0.0; W];
            for (&r, &v) in self.row_idx[entries.clone()]
                .iter()
                .zip(&self.values[entries])
            {
                let r = r as usize;
                for (sum, vector) in sums.iter_mut().zip(&vectors) {
                    *sum += v * vector[r];
                }
            }
            for (output, sum) in outputs.iter_mut().zip(sums) {
                output[local] = sum;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A symmetric n × n matrix with an irregular pattern.
    fn symmetric(n: usize) -> CscMatrix {
        let mut entries = Vec::new();
        for i in 0..n {
            entries.push((i, i));
            for j in [(i * 5 + 2) % n, (i + 3) % n] {
                entries.push((i, j));
                entries.push((j, i));
            }
        }
        let mut a = CscMatrix::from_pattern(n, entries);
        for c in 0..n {
            for p in a.col_ptr[c]..a.col_ptr[c + 1] {
                let r = a.row_idx[p];
                a.values[p] = 1.0 + ((r * c + r + c) % 7) as f64 + if r == c { 4.0 } else { 0.0 };
            }
        }
        a
    }

    fn block(n: usize, b: usize) -> Vec<f64> {
        (0..n * b)
            .map(|k| ((k * 37 + 11) % 23) as f64 / 7.0 - 1.5)
            .collect()
    }

    /// A X for 19 vectors (two full kernel passes and a partial one) of a
    /// 9 × 9 matrix agrees with the dense product.
    #[test]
    fn block_product_matches_the_dense_product() {
        let (n, b) = (9, 19);
        let a = symmetric(n);
        let x = block(n, b);
        let mut y = vec![f64::NAN; n * b];
        BlockSparseMatrix::new(&a).unwrap().apply(&x, &mut y);
        let dense = a.to_dense();
        for c in 0..b {
            for i in 0..n {
                let expected: f64 = (0..n).map(|j| dense[j * n + i] * x[c * n + j]).sum();
                assert!(
                    (y[c * n + i] - expected).abs() < 1e-12,
                    "row {i}, vector {c}"
                );
            }
        }
    }

    /// On 10 000 rows (three parallel chunks) every column of A X for 11
    /// vectors is bit for bit the single-vector product of
    /// [`CscMatrix::mul_vec`].
    #[test]
    fn block_product_equals_the_single_vector_product() {
        let (n, b) = (10_000, 11);
        let a = symmetric(n);
        let block_matrix = BlockSparseMatrix::new(&a).unwrap();
        let x = block(n, b);
        let mut y = vec![f64::NAN; n * b];
        block_matrix.apply(&x, &mut y);
        let mut single = vec![0.0; n];
        for c in 0..b {
            a.mul_vec(&x[c * n..(c + 1) * n], &mut single);
            assert_eq!(&y[c * n..(c + 1) * n], single.as_slice(), "vector {c}");
        }
    }
}
