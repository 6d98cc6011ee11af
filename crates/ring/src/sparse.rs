//! Compressed sparse column storage of the symmetric global matrices (both
//! triangles stored), with the sparsity pattern computed once from the element
//! connectivity and shared by K and M.

use rayon::prelude::*;

/// A square symmetric sparse matrix in compressed sparse column form with
/// sorted row indices.
#[derive(Debug, Clone, PartialEq)]
pub struct CscMatrix {
    /// Order of the matrix.
    pub n: usize,
    /// Column start offsets (length n + 1).
    pub col_ptr: Vec<usize>,
    /// Row index of each stored entry.
    pub row_idx: Vec<usize>,
    /// Value of each stored entry.
    pub values: Vec<f64>,
}

impl CscMatrix {
    /// An all-zero matrix with the pattern given by `(row, col)` pairs (duplicates allowed).
    pub fn from_pattern(n: usize, mut entries: Vec<(usize, usize)>) -> Self {
        entries.sort_unstable_by_key(|&(r, c)| (c, r));
        entries.dedup();
        let mut col_ptr = vec![0usize; n + 1];
        for &(_, c) in &entries {
            col_ptr[c + 1] += 1;
        }
        for c in 0..n {
            col_ptr[c + 1] += col_ptr[c];
        }
        let row_idx: Vec<usize> = entries.iter().map(|&(r, _)| r).collect();
        let values = vec![0.0; row_idx.len()];
        CscMatrix {
            n,
            col_ptr,
            row_idx,
            values,
        }
    }

    /// Position of entry (row, col) in `values`, if it is in the pattern.
    pub fn position(&self, row: usize, col: usize) -> Option<usize> {
        let range = self.col_ptr[col]..self.col_ptr[col + 1];
        self.row_idx[range.clone()]
            .binary_search(&row)
            .ok()
            .map(|k| range.start + k)
    }

    /// Value of entry (row, col) (zero outside the pattern).
    pub fn get(&self, row: usize, col: usize) -> f64 {
        self.position(row, col).map_or(0.0, |p| self.values[p])
    }

    /// y = A x for a symmetric A (both triangles stored, so column i is
    /// row i): each y_i is gathered from column i, rows in parallel.
    pub fn mul_vec(&self, x: &[f64], y: &mut [f64]) {
        y.par_chunks_mut(4096).enumerate().for_each(|(c, chunk)| {
            for (k, yi) in chunk.iter_mut().enumerate() {
                let i = c * 4096 + k;
                let range = self.col_ptr[i]..self.col_ptr[i + 1];
                *yi = self.row_idx[range.clone()]
                    .iter()
                    .zip(&self.values[range])
                    .map(|(&r, v)| v * x[r])
                    .sum();
            }
        });
    }

    /// The diagonal entries.
    pub fn diagonal(&self) -> Vec<f64> {
        (0..self.n).map(|i| self.get(i, i)).collect()
    }

    /// Dense column-major copy (for small verification problems).
    pub fn to_dense(&self) -> Vec<f64> {
        let mut d = vec![0.0; self.n * self.n];
        for c in 0..self.n {
            for p in self.col_ptr[c]..self.col_ptr[c + 1] {
                d[c * self.n + self.row_idx[p]] = self.values[p];
            }
        }
        d
    }
}

/// xᵀ y.
pub fn dot(x: &[f64], y: &[f64]) -> f64 {
    x.iter().zip(y.iter()).map(|(a, b)| a * b).sum()
}

/// `value` (an order or an entry count, named `field` in the error) as a
/// 32-bit index, which the blocked products and the factorisation store.
pub(crate) fn index_u32(value: usize, field: &'static str) -> Result<u32, crate::RingError> {
    u32::try_from(value).map_err(|_| crate::RingError::InvalidCount {
        field,
        value,
        allowed: format!("must be at most {} for 32-bit indices", u32::MAX),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pattern_matvec_matches_dense() {
        let mut a =
            CscMatrix::from_pattern(3, vec![(0, 0), (1, 0), (0, 1), (1, 1), (2, 2), (1, 1)]);
        for (r, c, v) in [
            (0, 0, 2.0),
            (1, 0, -1.0),
            (0, 1, -1.0),
            (1, 1, 3.0),
            (2, 2, 5.0),
        ] {
            let p = a.position(r, c).unwrap();
            a.values[p] += v;
        }
        let mut y = vec![0.0; 3];
        a.mul_vec(&[1.0, 2.0, 3.0], &mut y);
        assert_eq!(y, vec![0.0, 5.0, 15.0]);
        assert_eq!(a.position(2, 0), None);
    }
}
