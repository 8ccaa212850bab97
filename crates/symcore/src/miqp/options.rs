//! Options of the branch-and-bound and of the dense QP, with documented defaults and
//! `validate()`.

use crate::clock::Deadline;
use crate::error::OptionError;
use serde::{Deserialize, Serialize};

/// How the search picks the binary to branch on. Whatever the rule, a node whose
/// relaxation says no free binary can improve on its value is closed, and `z = 1` is
/// explored first.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BranchRule {
    /// The relaxation's own choice ([`NodeBound::branch`](super::NodeBound); for the
    /// symmetrization's pair relaxation the pair of largest regret, for
    /// [`DenseRelaxation`](super::DenseRelaxation) the free binary of most negative cost).
    #[default]
    Hint,
    /// The open binary with the most negative cost (ties: lowest index).
    MostPromising,
    /// The open binary with the highest relaxation score
    /// ([`Relaxation::scores`](super::Relaxation); for the dense QP how far the relaxed x is
    /// from satisfying the binary's indicators), else the hint.
    MostFractional,
    /// Pseudocosts: the open binary whose branchings have raised the child bounds most on
    /// average so far (initialised from |cost|), product rule over the two directions.
    Pseudocost,
    /// The lowest-index open binary (a baseline for measurements).
    FirstOpen,
}

/// Which open node to expand next.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum NodeSelection {
    /// Best-first with depth-first dives: the open node of least bound (ties: the one queued
    /// first) is restored and searched depth-first until the dive has closed a node and
    /// spent `dive_nodes` nodes (the root's dive: `first_dive_nodes`, so a small search stays
    /// depth-first); then the dive's unexplored children are queued with their parent's
    /// bound. Independent blocks are searched depth-first.
    Dives {
        /// Nodes of a dive after its first closed node.
        dive_nodes: u64,
        /// Nodes of the root's dive after its first closed node.
        first_dive_nodes: u64,
    },
    /// Pure best bound: every node's children are queued (lowest bound first, ties by
    /// queue order).
    BestBound,
    /// Pure depth first.
    DepthFirst,
}

impl Default for NodeSelection {
    fn default() -> Self {
        NodeSelection::Dives {
            dive_nodes: 64,
            first_dive_nodes: 1000,
        }
    }
}

/// Options of the dense active-set QP.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
#[non_exhaustive]
pub struct QpOptions {
    /// Maximum active-set iterations per solve (constraint additions + drops). Default 10 000.
    pub max_iter: usize,
    /// Primal feasibility tolerance (absolute, on scaled rows of unit norm). Default 1e-9.
    pub feas_tol: f64,
    /// Maximum proximal outer iterations when H is only semidefinite. Default 200.
    pub max_prox_iter: usize,
}

impl Default for QpOptions {
    fn default() -> Self {
        Self {
            max_iter: 10_000,
            feas_tol: 1e-9,
            max_prox_iter: 200,
        }
    }
}

impl QpOptions {
    /// Rejects absurd values.
    ///
    /// # Errors
    /// An [`OptionError`] naming the field.
    pub fn validate(&self) -> Result<(), OptionError> {
        if self.max_iter == 0 {
            return Err(OptionError::new("qp.max_iter", 0, "must be at least 1"));
        }
        if !(self.feas_tol.is_finite() && self.feas_tol > 0.0 && self.feas_tol < 1.0) {
            return Err(OptionError::new(
                "qp.feas_tol",
                self.feas_tol,
                "must be in (0, 1)",
            ));
        }
        if self.max_prox_iter == 0 {
            return Err(OptionError::new(
                "qp.max_prox_iter",
                0,
                "must be at least 1",
            ));
        }
        Ok(())
    }
}

/// Options of the branch-and-bound ([`super::solve_with`]).
///
/// # Examples
/// ```
/// use symcore::miqp::MiqpOptions;
/// let mut o = MiqpOptions::default();
/// o.node_limit = Some(10_000);
/// assert!(o.validate().is_ok());
/// o.gap_rel = 2.0;
/// assert_eq!(o.validate().unwrap_err().name, "gap_rel");
/// ```
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
#[non_exhaustive]
pub struct MiqpOptions {
    /// Absolute gap: a node is closed when its bound ≥ incumbent − max(`gap_abs`,
    /// `gap_rel`·|incumbent|). Default 1e-9.
    pub gap_abs: f64,
    /// Relative gap (see `gap_abs`). Default 1e-10.
    pub gap_rel: f64,
    /// Deterministic limit on the number of nodes (`None` = unlimited). Default `None`.
    pub node_limit: Option<u64>,
    /// Time limit in seconds from the start of the solve (`None` = unlimited). Default `None`.
    pub time_limit_s: Option<f64>,
    /// An externally started deadline (e.g. a whole symmetrize run); the earlier of this and
    /// `time_limit_s` applies. Default `None`.
    #[serde(skip)]
    pub deadline: Option<Deadline>,
    /// Only assignments with an objective below this are wanted (default `None`: off). It acts
    /// as an incumbent nothing was found for: a search that finds nothing below it ends
    /// [`MiqpStatus::Pruned`](super::MiqpStatus) with a proven bound. The symmetrization's
    /// sweep uses it to stop axis angles that cannot beat the best one.
    pub cutoff: Option<f64>,
    /// Branching rule. Default [`BranchRule::Hint`].
    pub branching: BranchRule,
    /// Node selection. Default [`NodeSelection::Dives`] of 64 nodes (the root's: 1000).
    pub node_selection: NodeSelection,
    /// Rounds of reduced-cost fixing and re-bounding per node (0 = off). Default 3.
    pub fixing_rounds: usize,
    /// Solve independent blocks ([`Relaxation::blocks`](super::Relaxation)) one by one.
    /// Default `true`.
    pub blocks: bool,
    /// Run a greedy start when the relaxation has no start incumbent of its own: from all
    /// zeros, fix binaries to one in order of most negative cost while that improves the
    /// value. Default `true`.
    pub greedy_start: bool,
    /// Cap on value evaluations the greedy start may spend. Default 2 000.
    pub greedy_max_evals: usize,
    /// Record per-node statistics in the result. Default `false`.
    pub record_nodes: bool,
    /// Options of the dense QP (for [`DenseRelaxation`](super::DenseRelaxation)).
    pub qp: QpOptions,
}

impl Default for MiqpOptions {
    fn default() -> Self {
        Self {
            gap_abs: 1e-9,
            gap_rel: 1e-10,
            node_limit: None,
            time_limit_s: None,
            deadline: None,
            cutoff: None,
            branching: BranchRule::default(),
            node_selection: NodeSelection::default(),
            fixing_rounds: 3,
            blocks: true,
            greedy_start: true,
            greedy_max_evals: 2_000,
            record_nodes: false,
            qp: QpOptions::default(),
        }
    }
}

impl MiqpOptions {
    /// Rejects absurd values.
    ///
    /// # Errors
    /// An [`OptionError`] naming the field.
    pub fn validate(&self) -> Result<(), OptionError> {
        if !(self.gap_abs.is_finite() && self.gap_abs >= 0.0) {
            return Err(OptionError::new(
                "gap_abs",
                self.gap_abs,
                "must be finite and ≥ 0",
            ));
        }
        if !(self.gap_rel.is_finite() && (0.0..1.0).contains(&self.gap_rel)) {
            return Err(OptionError::new(
                "gap_rel",
                self.gap_rel,
                "must be in [0, 1)",
            ));
        }
        if let Some(t) = self.time_limit_s
            && !(t.is_finite() && t >= 0.0)
        {
            return Err(OptionError::new(
                "time_limit_s",
                t,
                "must be finite and ≥ 0",
            ));
        }
        if let Some(c) = self.cutoff
            && c.is_nan()
        {
            return Err(OptionError::new("cutoff", c, "must not be NaN"));
        }
        self.qp.validate()
    }

    /// The gap tolerance at objective level `v`: `max(gap_abs, gap_rel·|v|)`.
    pub fn tolerance(&self, v: f64) -> f64 {
        self.gap_abs.max(self.gap_rel * v.abs())
    }
}
