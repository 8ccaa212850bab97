//! Typed errors of the MIQP solver: bad problem data or settings.
//!
//! Solver outcomes (infeasible, unbounded, limits) are *statuses*, never errors.

use thiserror::Error;

/// The problem or the settings are unusable as given. Each variant says what and where.
#[derive(Clone, Debug, PartialEq, Error)]
#[non_exhaustive]
pub enum MiqpError {
    /// A vector or matrix has the wrong length.
    #[error("{what}: length {found}, expected {expected}")]
    DimensionMismatch {
        /// Which datum (e.g. `h`, `g`, `linear[3].a`).
        what: String,
        /// Required length.
        expected: usize,
        /// Length given.
        found: usize,
    },
    /// A number is NaN or infinite where a finite value is required.
    #[error("{what}[{index}] is not finite")]
    NonFinite {
        /// Which datum.
        what: String,
        /// Position within it (row-major for matrices).
        index: usize,
    },
    /// An index refers to a variable that does not exist.
    #[error("{what}: index {index} out of range (must be < {limit})")]
    BadIndex {
        /// Which datum.
        what: String,
        /// The index given.
        index: usize,
        /// The number of variables of that kind.
        limit: usize,
    },
    /// `h` is not symmetric.
    #[error("h is not symmetric: h[{row}][{col}] = {a} but h[{col}][{row}] = {b}")]
    NotSymmetric {
        /// Row.
        row: usize,
        /// Column.
        col: usize,
        /// `h[row][col]`.
        a: f64,
        /// `h[col][row]`.
        b: f64,
    },
    /// `h` is not positive semidefinite (a Cholesky pivot of `h + δI` went negative).
    #[error(
        "h is not positive semidefinite (pivot {pivot} = {value:e} after a shift of {shift:e})"
    )]
    NotPsd {
        /// Index of the failing pivot.
        pivot: usize,
        /// The pivot value.
        value: f64,
        /// The diagonal shift δ used to tolerate round-off.
        shift: f64,
    },
    /// A lower bound exceeds the upper bound.
    #[error("variable x[{index}]: lower bound {lower} > upper bound {upper}")]
    CrossedBounds {
        /// Variable index.
        index: usize,
        /// Lower bound.
        lower: f64,
        /// Upper bound.
        upper: f64,
    },
    /// The problem text is not well-formed (JSON syntax, wrong types, unknown fields).
    #[error("malformed problem: {0}")]
    Parse(String),
    /// A setting has an absurd value.
    #[error(transparent)]
    Option(#[from] crate::error::OptionError),
}

impl From<MiqpError> for crate::Error {
    fn from(e: MiqpError) -> Self {
        match e {
            MiqpError::Option(o) => crate::Error::Option(o),
            other => crate::Error::Miqp(other),
        }
    }
}
