//! Bipartite matchings shared by the engines, one algorithm per file:
//!
//! | file | what it is for |
//! |---|---|
//! | `kuhn` | [`perfect_matching`]: an unweighted perfect matching by augmenting paths (approximate detection's bijection repair) |
//! | `assignment` | [`SparseAssignment`]: a maximum-weight assignment with optimal dual potentials on sparse graphs (symmetrization's matching bound) |

mod assignment;
mod kuhn;

pub(crate) use assignment::SparseAssignment;
pub(crate) use kuhn::perfect_matching;
