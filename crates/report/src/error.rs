//! The one error type of the report crate.

use std::path::PathBuf;

/// Failure to create or write a run folder (names the path that failed),
/// or of the computation whose results it holds.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A file or directory operation failed.
    #[error("cannot write '{path}'")]
    Io {
        /// The path being written.
        path: PathBuf,
        /// The underlying operating-system error.
        source: std::io::Error,
    },
    /// An array's data length does not match its shape.
    #[error("array '{name}': shape {shape:?} needs {expected} values, got {actual}")]
    Shape {
        /// Array name.
        name: String,
        /// Requested shape.
        shape: Vec<usize>,
        /// Product of the shape.
        expected: usize,
        /// Number of values given.
        actual: usize,
    },
    /// An array's description that does not fit its data.
    #[error("array '{name}' {message}")]
    ArrayInfo {
        /// Array name.
        name: String,
        /// What does not fit.
        message: String,
    },
    /// A second array of a name already written in this run folder.
    #[error("array '{0}' is written twice in one run folder")]
    DuplicateArray(String),
    /// An array or file name that is not a plain file name.
    #[error("'{0}' is not a valid artifact name: use letters, digits, '_', '-' and '.' only")]
    BadName(String),
    /// Serialising JSON or HDF5 content failed.
    #[error("cannot encode '{name}': {message}")]
    Encode {
        /// The artifact being encoded.
        name: String,
        /// What the encoder reported.
        message: String,
    },
    /// Drawing a figure failed.
    #[error("cannot draw figure '{name}': {message}")]
    Figure {
        /// The figure's file stem.
        name: String,
        /// What the plotting backend reported.
        message: String,
    },
    /// The computation whose results are written.
    #[error(transparent)]
    Engine(#[from] epicyclic::Error),
}
