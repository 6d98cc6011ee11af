//! The lower triangle of αA + βB for symmetric sparse A and B (both triangles
//! stored) in compressed sparse column form with 32-bit indices: the half of
//! the matrix a sparse Cholesky factorisation reads, in an index width that
//! halves the index memory of the factorisation's ordering and symbolic
//! analysis. A shifted matrix K − σM, or the effective stiffness of an
//! implicit time step, is formed this way without a full copy.

use crate::error::RingError;
use crate::sparse::{CscMatrix, index_u32};

/// A lower triangle (diagonal included) in compressed sparse column form
/// with sorted `u32` row indices.
#[derive(Debug, Clone, PartialEq)]
pub struct LowerTriangle {
    /// Order of the matrix.
    pub n: usize,
    /// Column start offsets (length n + 1).
    pub col_ptr: Vec<u32>,
    /// Row index (≥ the column) of each stored entry.
    pub row_idx: Vec<u32>,
    /// Value of each stored entry.
    pub values: Vec<f64>,
}

impl LowerTriangle {
    /// The lower triangle of α `a` + β `b` for `sum` = Some((b, β)), else of
    /// α `a`: per column, the sorted entries of the two patterns merged.
    /// Fails when the orders differ or when the order or the number of
    /// entries exceeds `u32::MAX`.
    pub fn of(
        a: &CscMatrix,
        alpha: f64,
        sum: Option<(&CscMatrix, f64)>,
    ) -> Result<Self, RingError> {
        let n = a.n;
        index_u32(n, "matrix order")?;
        if let Some((b, _)) = sum
            && b.n != n
        {
            return Err(RingError::InvalidCount {
                field: "matrix order",
                value: b.n,
                allowed: format!("must equal the order {n} of the matrix it is added to"),
            });
        }
        let lower = |m: &CscMatrix, c: usize| {
            let range = m.col_ptr[c]..m.col_ptr[c + 1];
            let first = m.row_idx[range.clone()].partition_point(|&r| r < c);
            range.start + first..range.end
        };
        let (b, beta) = sum.unwrap_or((a, 0.0));
        let capacity = a.values.len() / 2 + n;
        let mut col_ptr = Vec::with_capacity(n + 1);
        let mut row_idx = Vec::with_capacity(capacity);
        let mut values = Vec::with_capacity(capacity);
        col_ptr.push(0);
        for c in 0..n {
            let (mut p, end_a) = (lower(a, c).start, a.col_ptr[c + 1]);
            let (mut q, end_b) = match sum {
                Some(_) => (lower(b, c).start, b.col_ptr[c + 1]),
                None => (0, 0),
            };
            while p < end_a || q < end_b {
                let row_a = if p < end_a { a.row_idx[p] } else { usize::MAX };
                let row_b = if q < end_b { b.row_idx[q] } else { usize::MAX };
                let row = row_a.min(row_b);
                let mut value = 0.0;
                if row_a == row {
                    value += alpha * a.values[p];
                    p += 1;
                }
                if row_b == row {
                    value += beta * b.values[q];
                    q += 1;
                }
                // a row index is below the order, so it fits as well
                row_idx.push(row as u32);
                values.push(value);
            }
            let entries = row_idx.len();
            col_ptr.push(index_u32(entries, "matrix entries")?);
        }
        Ok(LowerTriangle {
            n,
            col_ptr,
            row_idx,
            values,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A symmetric matrix on `entries` (mirrored) with value f(row, col).
    fn symmetric(
        n: usize,
        entries: &[(usize, usize)],
        f: impl Fn(usize, usize) -> f64,
    ) -> CscMatrix {
        let pattern = entries
            .iter()
            .flat_map(|&(r, c)| [(r, c), (c, r)])
            .collect();
        let mut a = CscMatrix::from_pattern(n, pattern);
        for c in 0..n {
            for p in a.col_ptr[c]..a.col_ptr[c + 1] {
                a.values[p] = f(a.row_idx[p], c);
            }
        }
        a
    }

    /// The lower triangle of A + βB for two different patterns is, entry
    /// for entry, that of the dense sum, with rows sorted in every column.
    #[test]
    fn lower_triangle_of_a_sum_matches_the_dense_sum() {
        let n = 6;
        let a = symmetric(
            n,
            &[
                (0, 0),
                (1, 1),
                (2, 2),
                (3, 3),
                (4, 4),
                (5, 5),
                (3, 0),
                (5, 2),
            ],
            |r, c| 1.0 + (r + 2 * c) as f64,
        );
        let b = symmetric(
            n,
            &[(0, 0), (2, 2), (4, 1), (3, 0), (5, 5), (5, 4)],
            |r, c| 0.5 - (r * c) as f64,
        );
        let beta = -0.75;
        let lower = LowerTriangle::of(&a, 1.0, Some((&b, beta))).unwrap();
        let (da, db) = (a.to_dense(), b.to_dense());
        let mut seen = vec![0.0; n * n];
        for c in 0..n {
            let rows = &lower.row_idx[lower.col_ptr[c] as usize..lower.col_ptr[c + 1] as usize];
            assert!(rows.windows(2).all(|w| w[0] < w[1]) && rows.iter().all(|&r| r as usize >= c));
            for p in lower.col_ptr[c] as usize..lower.col_ptr[c + 1] as usize {
                seen[c * n + lower.row_idx[p] as usize] = lower.values[p];
            }
        }
        for c in 0..n {
            for r in c..n {
                assert_eq!(
                    seen[c * n + r],
                    da[c * n + r] + beta * db[c * n + r],
                    "({r}, {c})"
                );
            }
        }
        let alone = LowerTriangle::of(&a, 1.0, None).unwrap();
        assert_eq!(alone.values.len(), 8);
        assert_eq!(lower.values.len(), 10);
    }

    #[test]
    fn orders_must_agree() {
        let a = symmetric(3, &[(0, 0), (1, 1), (2, 2)], |_, _| 1.0);
        let b = symmetric(2, &[(0, 0), (1, 1)], |_, _| 1.0);
        assert!(LowerTriangle::of(&a, 1.0, Some((&b, 1.0))).is_err());
    }
}
