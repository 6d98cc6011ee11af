//! Finite element model of a flexible ring gear (the seed paper's Section 4:
//! a flexible ring whose tooth-root strain shows both local tooth bending and
//! global rim bending between the supports).
//!
//! - [`mesh`]: mapped quadrilateral meshes — a plain annulus, the toothed ring
//!   built from one tooth-plus-rim sector rotated Z times, and the crack seam;
//! - [`element`]: the 8-node serendipity plane-stress quadrilateral;
//! - [`assembly`], [`support`]: global sparse K and M with supports;
//! - [`eigen`]: shift-invert Lanczos for the lowest modes, with its basis
//!   and block Gram–Schmidt in [`lanczos_basis`] (with the private modules
//!   `cholesky_qr` and `block_sparse` for its Cholesky QR and blocked mass
//!   products);
//! - [`gauge`], [`load`]: strain gauges as influence rows, consistent point loads;
//! - [`io::vtk`]: ParaView export;
//! - [`linalg`]: the only module that calls faer.

pub mod assembly;
mod block_sparse;
mod block_tridiagonal;
mod cholesky_qr;
pub mod eigen;
pub mod element;
pub mod error;
pub mod flank_contacts;
pub mod gauge;
pub mod io;
pub mod lanczos_basis;
pub mod linalg;
pub mod load;
mod lower_triangle;
pub mod mesh;
pub mod model;
pub mod moving_load;
pub mod nodal;
pub mod plane_stress;
mod row_chunks;
pub mod sparse;
pub mod support;
pub mod transient;

pub use error::RingError;
pub use model::{RingModel, RingModes};
