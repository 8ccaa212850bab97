//! A small exact MIQP solver in pure Rust: one branch-and-bound over binaries, driving a
//! node relaxation, and the reference relaxation on a dense active-set convex QP.
//!
//! minimize ½xᵀHx + gᵀx + cᵀz + constant over x ∈ ℝⁿ, z ∈ {0,1}ᵐ subject to bounds on x,
//! linear constraints in x, indicator constraints z_k = 1 ⇒ aᵀx (=|≤) b, linear constraints
//! in z (Σz ≤ 1 sets, ...), and mixed constraints aᵀx + dᵀz (=|≤) b.
//!
//! | file | what it is for |
//! |---|---|
//! | `search` | [`solve_with`]: the branch-and-bound (best-first with dives, reduced-cost fixing, independent blocks, cutoff, limits) |
//! | `relaxation` | the [`Relaxation`] trait the search drives: an undoable node state, its value and bound |
//! | `dense` | [`DenseRelaxation`]: the reference relaxation on the dense QP, and [`Problem::solve`] |
//! | `propagate` | propagation of the binaries' linear constraints |
//! | `qp` | the dense convex QP (Goldfarb–Idnani dual active set + proximal outer loop for semidefinite H) |
//! | `problem` | the problem data, a by-value builder and `validate()` |
//! | `options` | options with documented defaults and `validate()` |
//! | `result` | status, solution, bound, gap, statistics |
//! | `random` | seeded random instances for benchmarks and measurements |
//! | [`json`] | the problem JSON format of `sym miqp` |
//!
//! Any problem-specific relaxation (a closed form, a cheaper bound) implements [`Relaxation`]
//! and is solved by the same search: the symmetrization's pair relaxation is one.
//!
//! Statuses (optimal, infeasible, limits, cutoff) live in results; errors ([`MiqpError`]) are
//! for bad data and options only.

mod dense;
mod error;
pub mod json;
mod linalg;
mod options;
mod problem;
mod propagate;
mod qp;
mod random;
mod relaxation;
mod result;
mod search;
#[cfg(test)]
mod testutil;

pub use dense::DenseRelaxation;
pub use error::MiqpError;
pub use options::{BranchRule, MiqpOptions, NodeSelection, QpOptions};
pub use problem::{BinaryLinear, Indicator, LinearConstraint, MixedConstraint, Problem, Sense};
pub use qp::{ConstraintId, KktResiduals, Qp, QpSolution, QpSolver, QpStatus, Row, WarmStart};
pub use random::{RandomSpec, random_problem};
pub use relaxation::{Block, Incumbent, NodeBound, Relaxation};
pub use result::{MiqpResult, MiqpStatus, NodeStat, relative_gap};
pub use search::{OPEN_WORDS_CAP, solve_with};
