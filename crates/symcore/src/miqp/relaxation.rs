//! The node relaxation: the trait the branch-and-bound calls at every node, its plain-data
//! node description, and (in [`DenseRelaxation`]) the reference implementation on the dense QP.
//!
//! A problem-specific oracle (a closed form, a cheaper bound) implements [`Relaxation`] and is
//! handed to [`solve_with`](super::solve_with) together with a [`BinaryModel`] (costs and
//! linear constraints of the binaries, which the search propagates itself).
//!
//! # Contract
//! For a node (each binary [`Fixing::Free`], [`Fixing::Zero`] or [`Fixing::One`]),
//! [`Relaxation::solve_node`] returns either [`NodeOutcome::Infeasible`] (no completion of the
//! fixings is feasible), [`NodeOutcome::Bounded`] with a *valid lower bound* on the objective
//! (constant included) of every feasible completion, or [`NodeOutcome::Unresolved`] when it
//! cannot tell (numerical trouble): the search then keeps the parent's bound for that node,
//! still branches, and never reports the final result as proven optimal unless that node's
//! subtree was resolved.
//!
//! Optionally the outcome carries a feasible completed solution (to update the incumbent),
//! implied fixings (valid for every completion that could beat [`NodeView::cutoff`]), a
//! preferred branching variable and per-binary branching scores, and a warm-start
//! [`Relaxation::State`] that the children receive.

use super::problem::BinaryLinear;
use serde::{Deserialize, Serialize};

/// The value of one binary at a node.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
#[repr(u8)]
pub enum Fixing {
    /// Not fixed yet.
    #[default]
    Free,
    /// Fixed to 0.
    Zero,
    /// Fixed to 1.
    One,
}

impl Fixing {
    /// `Zero`/`One` from a bool.
    pub fn from_bool(b: bool) -> Self {
        if b { Fixing::One } else { Fixing::Zero }
    }

    /// Whether the binary is fixed (to either value).
    pub fn is_fixed(self) -> bool {
        self != Fixing::Free
    }
}

/// What the relaxation sees of a node: plain data, borrowed from the search.
#[derive(Clone, Copy, Debug)]
pub struct NodeView<'a> {
    /// Node number in creation order (0 = root); deterministic.
    pub id: u64,
    /// Depth (root = 0).
    pub depth: u32,
    /// The fixing of every binary (length m), after the search's own propagation.
    pub fixings: &'a [Fixing],
    /// The parent's bound (`-∞` at the root): a valid bound for this node too.
    pub parent_bound: f64,
    /// The branching decision that created this node (`None` at the root).
    pub branched: Option<(usize, Fixing)>,
    /// Completions at or above this objective cannot improve the incumbent by more than the
    /// gap tolerance (`+∞` without incumbent): use it for reduced-cost fixing or early exit.
    pub cutoff: f64,
}

/// A feasible completed solution.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Candidate {
    /// The binaries (length m).
    pub z: Vec<bool>,
    /// The continuous variables (length n; may be empty for oracles without x).
    pub x: Vec<f64>,
    /// Its objective value (constant included).
    pub objective: f64,
}

/// The relaxation's preferred branching decision.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BranchHint {
    /// The free binary to branch on.
    pub var: usize,
    /// Explore the `z = 1` child first (else `z = 0` first).
    pub one_first: bool,
}

/// A bounded node's result.
#[derive(Clone, Debug)]
pub struct NodeBound<S> {
    /// Valid lower bound on the objective of every feasible completion of the node.
    pub bound: f64,
    /// A feasible completion found on the way (updates the incumbent if better).
    pub solution: Option<Candidate>,
    /// Implied fixings `(binary, value)`: every completion that could beat the node's cutoff
    /// has them. The search applies and propagates them in the children.
    pub fixings: Vec<(usize, bool)>,
    /// Preferred branching variable (used with [`BranchRule::Oracle`](super::BranchRule)).
    pub branch: Option<BranchHint>,
    /// Optional branching scores (length m, higher = branch earlier; empty = none); used with
    /// [`BranchRule::Oracle`](super::BranchRule) when `branch` is `None`.
    pub scores: Vec<f64>,
    /// Warm-start state handed to the children (e.g. the QP's active set).
    pub state: Option<S>,
}

impl<S> NodeBound<S> {
    /// A bare bound, nothing else.
    pub fn new(bound: f64) -> Self {
        Self {
            bound,
            solution: None,
            fixings: Vec::new(),
            branch: None,
            scores: Vec::new(),
            state: None,
        }
    }
}

/// Outcome of one node relaxation.
#[derive(Clone, Debug)]
pub enum NodeOutcome<S> {
    /// No feasible completion exists.
    Infeasible,
    /// A valid lower bound (and optional extras).
    Bounded(NodeBound<S>),
    /// The relaxation could not decide (numerical trouble, iteration limit).
    Unresolved,
}

/// A node relaxation: a valid lower bound for every completion of a node's fixings.
///
/// The search calls [`Relaxation::solve_node`] once per node, passing the parent's
/// [`Relaxation::State`] for warm starts, and [`Relaxation::complete`] to evaluate full
/// assignments (the start heuristic and a user's start).
pub trait Relaxation {
    /// Warm-start data kept per open node and passed to its children (use `()` for none).
    type State: Clone;

    /// Bounds the node `node`; `parent` is the state returned at the parent (None at root).
    fn solve_node(
        &mut self,
        node: &NodeView<'_>,
        parent: Option<&Self::State>,
    ) -> NodeOutcome<Self::State>;

    /// The best solution with every binary fixed as in `z`, or `None` if that assignment is
    /// infeasible. The default solves a node with all binaries fixed and takes its solution.
    fn complete(&mut self, z: &[bool]) -> Option<Candidate> {
        let fixings: Vec<Fixing> = z.iter().map(|&b| Fixing::from_bool(b)).collect();
        let node = NodeView {
            id: u64::MAX,
            depth: 0,
            fixings: &fixings,
            parent_bound: f64::NEG_INFINITY,
            branched: None,
            cutoff: f64::INFINITY,
        };
        match self.solve_node(&node, None) {
            NodeOutcome::Bounded(b) => b.solution.filter(|s| s.z.as_slice() == z),
            _ => None,
        }
    }
}

/// The binaries as the search sees them: count, costs and linear constraints (which the
/// search propagates: fixing z_k = 1 in a Σz ≤ 1 set fixes the others to 0).
#[derive(Clone, Debug, PartialEq)]
pub struct BinaryModel {
    /// Number of binaries.
    pub m: usize,
    /// Objective cost of each binary (used by branching rules and the greedy start; the
    /// relaxation accounts for it in its bound).
    pub c: Vec<f64>,
    /// Linear constraints in z.
    pub constraints: Vec<BinaryLinear>,
}

impl BinaryModel {
    /// Checks lengths, indices and finiteness.
    ///
    /// # Errors
    /// The first problem found.
    pub fn validate(&self) -> Result<(), super::MiqpError> {
        if self.c.len() != self.m {
            return Err(super::MiqpError::DimensionMismatch {
                what: "c".into(),
                expected: self.m,
                found: self.c.len(),
            });
        }
        super::problem::check_finite("c", &self.c)?;
        for (i, c) in self.constraints.iter().enumerate() {
            super::problem::validate_binary_linear(i, c, self.m)?;
        }
        Ok(())
    }
}
