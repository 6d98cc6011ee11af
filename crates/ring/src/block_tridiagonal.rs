//! The block tridiagonal projection T = Qᵀ M A Q of block Lanczos (Grimes,
//! Lewis & Simon 1994, SIAM J. Matrix Anal. Appl. 15:228, §2): its blocks,
//! its dense form and the residual norms of its Ritz pairs.

/// The block tridiagonal projection T = Qᵀ M A Q built step by step: the
/// diagonal blocks A_j = Q_jᵀ M A Q_j and the sub-diagonal blocks B_{j+1} of
/// A Q_j = Q_{j−1} B_jᵀ + Q_j A_j + Q_{j+1} B_{j+1}.
#[derive(Debug, Default)]
pub struct BlockTridiagonal {
    /// First row of each block.
    pub starts: Vec<usize>,
    /// Size of each block.
    pub sizes: Vec<usize>,
    /// A_j, column-major, symmetrised.
    pub diagonal: Vec<Vec<f64>>,
    /// B_{j+1}, column-major, size_{j+1} × size_j (the last one couples to
    /// the block not yet in T).
    pub below: Vec<Vec<f64>>,
}

impl BlockTridiagonal {
    /// Order of T (the Lanczos vectors in it).
    pub fn order(&self) -> usize {
        self.starts
            .last()
            .map_or(0, |s| s + self.sizes[self.sizes.len() - 1])
    }

    /// Appends the diagonal block A_j (size × size) and B_{j+1}.
    pub fn push(&mut self, size: usize, diagonal: Vec<f64>, below: Vec<f64>) {
        self.starts.push(self.order());
        self.sizes.push(size);
        self.diagonal.push(diagonal);
        self.below.push(below);
    }

    /// T as a dense column-major matrix.
    pub fn dense(&self) -> Vec<f64> {
        let m = self.order();
        let mut t = vec![0.0; m * m];
        for (j, (&start, &size)) in self.starts.iter().zip(&self.sizes).enumerate() {
            for c in 0..size {
                for r in 0..size {
                    t[(start + c) * m + start + r] = self.diagonal[j][c * size + r];
                }
            }
            if j + 1 < self.starts.len() {
                let next = self.starts[j + 1];
                let rows = self.sizes[j + 1];
                for c in 0..size {
                    for r in 0..rows {
                        let v = self.below[j][c * rows + r];
                        t[(start + c) * m + next + r] = v;
                        t[(next + r) * m + start + c] = v;
                    }
                }
            }
        }
        t
    }

    /// ‖B_last s_last‖ for a Ritz vector s of T: the M-norm of A x − θ x.
    pub fn residual_norm(&self, s: &[f64]) -> f64 {
        let j = self.starts.len() - 1;
        let (start, size) = (self.starts[j], self.sizes[j]);
        let below = &self.below[j];
        let rows = below.len() / size.max(1);
        (0..rows)
            .map(|r| {
                (0..size)
                    .map(|c| below[c * rows + r] * s[start + c])
                    .sum::<f64>()
                    .powi(2)
            })
            .sum::<f64>()
            .sqrt()
    }
}
