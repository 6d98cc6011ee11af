//! Sparse symmetric matrices as Matrix Market coordinate files, the text
//! format described by the NIST Matrix Market (R. F. Boisvert, R. Pozo and
//! K. A. Remington, "The Matrix Market Exchange Formats: Initial Design",
//! NISTIR 5935, National Institute of Standards and Technology, 1996).
//!
//! A file is the banner `%%MatrixMarket matrix coordinate real symmetric`,
//! comment lines that start with `%`, the size line `rows columns entries`
//! and then one line `row column value` per stored entry, with 1-based
//! indices. A symmetric file holds the entries on and below the diagonal
//! only; a reader mirrors the others. Every stored entry of the pattern is
//! written, explicit zeros included, so the file has the sparsity pattern
//! of the matrix and not only its nonzero values. Values carry 17
//! significant digits, which is enough for every `f64` to read back to the
//! same bits (SciPy's `scipy.io.mmread`, MATLAB's `mmread`).

use crate::error::Error;
use crate::output::OutputDir;
use epicyclic_ring::sparse::CscMatrix;
use std::fmt::Write;
use std::path::PathBuf;

/// Writes the symmetric `matrix` (both triangles stored, as the ring's
/// [`CscMatrix`] holds them) as the Matrix Market coordinate file `name` of
/// `dir`, each line of `comment` as a `%` comment after the banner. Only
/// the lower triangle is read, the one a Cholesky factorisation of the
/// matrix reads: where an assembled upper triangle agrees with it to
/// round-off only, the file has the lower one's values.
pub fn write_symmetric(
    dir: &OutputDir,
    name: &str,
    matrix: &CscMatrix,
    comment: &str,
) -> Result<PathBuf, Error> {
    dir.write_bytes(name, symmetric_coordinate_text(matrix, comment).as_bytes())
}

/// The Matrix Market text of the lower triangle of `matrix`, column by
/// column and by row within a column (the order of the CSC storage).
fn symmetric_coordinate_text(matrix: &CscMatrix, comment: &str) -> String {
    let lower = |c: usize| {
        (matrix.col_ptr[c]..matrix.col_ptr[c + 1]).filter(move |&p| matrix.row_idx[p] >= c)
    };
    let entries: usize = (0..matrix.n).map(|c| lower(c).count()).sum();
    // about 35 characters a line: two indices and a 17-digit value
    let mut text = String::with_capacity(64 + comment.len() + 36 * entries);
    text.push_str("%%MatrixMarket matrix coordinate real symmetric\n");
    for line in comment.lines() {
        text.push_str("% ");
        text.push_str(line);
        text.push('\n');
    }
    // Writing into a String cannot fail.
    let _ = writeln!(text, "{} {} {entries}", matrix.n, matrix.n);
    for c in 0..matrix.n {
        for p in lower(c) {
            let _ = writeln!(
                text,
                "{} {} {:.16e}",
                matrix.row_idx[p] + 1,
                c + 1,
                matrix.values[p]
            );
        }
    }
    text
}

#[cfg(test)]
mod tests;
