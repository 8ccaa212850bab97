//! A small exact MIQP solver in pure Rust: a dense active-set convex QP and a
//! branch-and-bound over binaries with indicator constraints. It knows nothing about polygons.
//!
//! minimize ½xᵀHx + gᵀx + cᵀz + constant over x ∈ ℝⁿ, z ∈ {0,1}ᵐ subject to bounds on x,
//! linear constraints in x, indicator constraints z_k = 1 ⇒ aᵀx (=|≤) b, linear constraints
//! in z (Σz ≤ 1 sets, ...), and mixed constraints aᵀx + dᵀz (=|≤) b.
//!
//! | file | what it is for |
//! |---|---|
//! | [`problem`] | the problem data, a by-value builder and `validate()` |
//! | [`qp`] | the dense convex QP (Goldfarb–Idnani dual active set + proximal outer loop for semidefinite H) |
//! | [`relaxation`] | the node-relaxation trait and the reference dense-QP relaxation |
//! | [`bnb`] | the branch-and-bound search |
//! | [`settings`] | settings with documented defaults and `validate()` |
//! | [`result`] | status, solution, bound, gap, statistics |
//! | [`random`] | seeded random instances for benchmarks and measurements |
//! | [`json`] | the problem JSON format of `sym miqp` |
//!
//! Statuses (optimal, infeasible, limits) live in results; errors ([`MiqpError`]) are for
//! bad data and settings only.

pub mod bnb;
pub mod error;
pub mod json;
mod linalg;
pub mod problem;
pub mod qp;
pub mod random;
pub mod relaxation;
pub mod result;
pub mod settings;
#[cfg(test)]
mod testutil;

pub use bnb::solve_with;
pub use error::MiqpError;
pub use problem::{BinaryLinear, Indicator, LinearConstraint, MixedConstraint, Problem, Sense};
pub use relaxation::{
    BinaryModel, BranchHint, Candidate, DenseRelaxation, Fixing, NodeBound, NodeOutcome, NodeView,
    Relaxation, RowTag,
};
pub use result::{MiqpResult, MiqpStatus, NodeStat, relative_gap};
pub use settings::{BranchRule, NodeSelection, QpSettings, Settings};
