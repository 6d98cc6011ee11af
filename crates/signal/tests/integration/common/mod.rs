//! Shared helpers of the integration tests: locating and loading `testdata/`,
//! and the reference LZ76 counts ([`kaspar_schuster`], [`lz76_definition`]).

#![allow(dead_code)]

pub mod kaspar_schuster;
pub mod lz76_definition;

use epicyclic_signal::read::{Column, read_signal};
use num_complex::Complex64;
use std::path::PathBuf;

/// Path of a file under the workspace's `testdata/`; panics with the file's
/// name if it is missing (tests never skip silently).
pub fn testdata(relative: &str) -> PathBuf {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../testdata")
        .join(relative);
    assert!(path.is_file(), "missing test data file: {}", path.display());
    path
}

/// A real 1-D `.npy` file of `testdata/`.
pub fn load_real(relative: &str) -> Vec<f64> {
    read_signal(&testdata(relative), &Column::First)
        .unwrap_or_else(|e| panic!("{relative}: {e}"))
        .samples
}

/// A row-major real 2-D `.npy` file of `testdata/` as (rows, columns, data).
pub fn load_matrix(relative: &str) -> (usize, usize, Vec<f64>) {
    let path = testdata(relative);
    let columns: Vec<Vec<f64>> = (0..)
        .map_while(|c| {
            read_signal(&path, &Column::Index(c))
                .ok()
                .map(|s| s.samples)
        })
        .collect();
    let rows = columns[0].len();
    let mut data = vec![0.0; rows * columns.len()];
    for (c, column) in columns.iter().enumerate() {
        for (r, v) in column.iter().enumerate() {
            data[r * columns.len() + c] = *v;
        }
    }
    (rows, columns.len(), data)
}

/// A little-endian `complex128` 1-D `.npy` file of `testdata/`.
pub fn load_complex(relative: &str) -> Vec<Complex64> {
    let bytes = std::fs::read(testdata(relative)).expect("readable test data");
    assert_eq!(&bytes[..6], b"\x93NUMPY");
    let header_len = u16::from_le_bytes([bytes[8], bytes[9]]) as usize;
    let header = std::str::from_utf8(&bytes[10..10 + header_len]).expect("text header");
    assert!(header.contains("'<c16'"), "{relative} is not complex128");
    bytes[10 + header_len..]
        .chunks_exact(16)
        .map(|chunk| {
            let re = f64::from_le_bytes(chunk[..8].try_into().expect("8 bytes"));
            let im = f64::from_le_bytes(chunk[8..].try_into().expect("8 bytes"));
            Complex64::new(re, im)
        })
        .collect()
}
