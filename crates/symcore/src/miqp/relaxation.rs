//! The node relaxation: the trait the branch-and-bound ([`super::solve_with`]) drives.
//!
//! A relaxation owns the *state* of the search: which binaries are fixed to one
//! ([`Relaxation::select`]) or to zero ([`Relaxation::exclude`]), with an undo log
//! ([`Relaxation::mark`] / [`Relaxation::undo`]), so that a child node costs one change and
//! taking it back costs the same — no copy of a fixings array per node. On that state it
//! answers what the search asks:
//!
//! - [`Relaxation::value`]: the objective of the current fixings with every free binary at
//!   zero (`+∞` when that is infeasible) — the incumbent hook: every node offers its own value;
//! - [`Relaxation::bound`]: a valid lower bound on every completion of the current fixings,
//!   and the binary to branch on (`None` when no free binary can improve on
//!   [`Relaxation::value`], which closes the node);
//! - optionally [`Relaxation::reduced_cost`] (reduced-cost fixing),
//!   [`Relaxation::accepts`] and [`Relaxation::repairs`] (lazy constraints: checked on the
//!   incumbent candidates only, and cut by branching on the binaries that can repair them),
//!   [`Relaxation::blocks`] (independent subproblems, solved one by one),
//!   [`Relaxation::start`] (a start incumbent of its own) and [`Relaxation::scores`] /
//!   [`Relaxation::cost`] for the branching rules that do not use the relaxation's hint.
//!
//! The reference implementation on the dense QP is [`super::DenseRelaxation`]; the
//! symmetrization's closed-form pair relaxation implements the same trait.
//!
//! # Contract
//! - `bound(cands, cutoff)` bounds the completions that fix to one only binaries of `cands`
//!   (the others stay as they are, free ones at zero); the search passes every binary at the
//!   root and a block's binaries inside [`Relaxation::blocks`]. `cutoff` is a hint: a bound at
//!   or above it closes the node, so the relaxation may stop tightening there.
//! - An [`NodeBound::resolved`]`: false` answer (numerical trouble) makes the search keep the
//!   parent's bound for the node and never report a result as proven unless that node's
//!   subtree was closed by the parent's bound.
//! - `reduced_cost(p)`, after `bound`: a lower bound on how much more than that bound every
//!   completion that selects the open binary `p` costs (0 = unknown).
//! - `blocks(cands)`, after `bound`: the open binaries of `cands` in groups whose
//!   contributions add up (the objective of a completion is the node's value plus the sum over
//!   groups of what each group's selected binaries change), each with an upper bound on how
//!   much its group can lower the value (its *relief*). `None`: no such structure.
//! - Every method is deterministic: the same calls give the same answers.

use serde::Serialize;

/// A feasible assignment of the binaries and its objective.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Incumbent {
    /// The binaries fixed to one, ascending.
    pub ones: Vec<usize>,
    /// Its objective value (constant included).
    pub objective: f64,
}

/// What [`Relaxation::bound`] found at a node.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NodeBound {
    /// A valid lower bound on the objective of every completion (`+∞`: infeasible).
    pub bound: f64,
    /// The open binary to branch on (`z = 1` is explored first), or `None` when no free
    /// binary can improve on the node's [`Relaxation::value`].
    pub branch: Option<usize>,
    /// `false` when the relaxation could not decide (numerical trouble); `bound` is then
    /// `−∞`.
    pub resolved: bool,
}

impl NodeBound {
    /// A resolved bound.
    pub fn new(bound: f64, branch: Option<usize>) -> Self {
        Self {
            bound,
            branch,
            resolved: true,
        }
    }

    /// A node without feasible completion.
    pub fn infeasible() -> Self {
        Self::new(f64::INFINITY, None)
    }

    /// No bound (numerical trouble): the search keeps the parent's and branches on `branch`.
    pub fn unresolved(branch: Option<usize>) -> Self {
        Self {
            bound: f64::NEG_INFINITY,
            branch,
            resolved: false,
        }
    }
}

/// A group of open binaries whose contributions to the objective add up (see
/// [`Relaxation::blocks`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Block {
    /// Its binaries, ascending.
    pub vars: Vec<usize>,
    /// An upper bound on how much selecting binaries of this block can lower the node's
    /// value (`> 0`; blocks that cannot lower it are left out).
    pub relief: f64,
}

/// A node relaxation with an undoable search state (see the module docs).
pub trait Relaxation {
    /// An undo mark ([`Relaxation::mark`]).
    type Mark: Copy;

    /// Number of binaries.
    fn binaries(&self) -> usize;

    /// The current state, to [`Relaxation::undo`] to.
    fn mark(&self) -> Self::Mark;

    /// Takes back every [`Relaxation::select`] and [`Relaxation::exclude`] since `mark`.
    fn undo(&mut self, mark: Self::Mark);

    /// Fixes the open binary `var` to one.
    fn select(&mut self, var: usize);

    /// Fixes the open binary `var` to zero.
    fn exclude(&mut self, var: usize);

    /// Whether `var` is free and fixing it to one is compatible with the current fixings.
    fn is_open(&self, var: usize) -> bool;

    /// The binaries fixed to one, ascending.
    fn ones(&self) -> Vec<usize>;

    /// Objective of the current fixings with every free binary at zero (`+∞` when that is
    /// infeasible or cannot be evaluated).
    fn value(&mut self) -> f64;

    /// A valid lower bound on every completion that fixes to one only binaries of `cands`.
    fn bound(&mut self, cands: &[usize], cutoff: f64) -> NodeBound;

    /// After [`Relaxation::bound`]: how much more than the bound every completion that
    /// selects `var` costs at least (default 0: unknown, no reduced-cost fixing).
    fn reduced_cost(&self, var: usize) -> f64 {
        let _ = var;
        0.0
    }

    /// After [`Relaxation::bound`]: the open binaries of `cands` in independent blocks
    /// (default `None`: no block structure).
    fn blocks(&mut self, cands: &[usize]) -> Option<Vec<Block>> {
        let _ = cands;
        None
    }

    /// After [`Relaxation::bound`]: per binary a branching score, higher = branch earlier
    /// (for [`BranchRule::MostFractional`](super::BranchRule); default none).
    fn scores(&self) -> &[f64] {
        &[]
    }

    /// The objective coefficient of `var` alone, for the branching rules and the generic
    /// greedy start (default 0).
    fn cost(&self, var: usize) -> f64 {
        let _ = var;
        0.0
    }

    /// A start incumbent of the relaxation's own, evaluated from the root state and leaving
    /// it unchanged (default `None`: the search runs its generic greedy start).
    fn start(&mut self) -> Option<Incumbent> {
        None
    }

    /// The continuous variables of the best solution with the current fixings (default
    /// none).
    fn solution(&mut self) -> Vec<f64> {
        Vec::new()
    }

    /// Whether the relaxation has *lazy constraints*: constraints checked only on a node's
    /// own solution ([`Relaxation::accepts`]), not part of its bound (default false).
    fn lazy(&self) -> bool {
        false
    }

    /// With lazy constraints: whether the current node's own solution (the one
    /// [`Relaxation::value`] evaluates) satisfies them (default true).
    fn accepts(&mut self) -> bool {
        true
    }

    /// After [`Relaxation::accepts`] said no: the open binaries of `cands` of which every
    /// completion satisfying the lazy constraints selects at least one, most promising
    /// first; empty when no completion can satisfy them (default: every open binary of
    /// `cands`).
    fn repairs(&mut self, cands: &[usize]) -> Vec<usize> {
        cands.iter().copied().filter(|&p| self.is_open(p)).collect()
    }
}
