//! Solver settings with documented defaults and `validate()`.

use crate::clock::Deadline;
use crate::error::OptionError;
use serde::{Deserialize, Serialize};

/// How the branch-and-bound picks the binary to branch on.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BranchRule {
    /// The relaxation's [`BranchHint`](super::BranchHint) or scores when it gives them,
    /// else [`BranchRule::MostPromising`].
    #[default]
    Oracle,
    /// The free binary with the most negative cost c (ties: largest |c|, then lowest index):
    /// fixing it to 1 or 0 moves the bound the most.
    MostPromising,
    /// The analogue of "most fractional" for relaxations that have no z values: the free
    /// binary with the highest relaxation score ([`NodeBound::scores`](super::NodeBound);
    /// for [`DenseRelaxation`](super::DenseRelaxation) how far the relaxed x is from
    /// satisfying the binary's indicators), else [`BranchRule::MostPromising`].
    MostFractional,
    /// Pseudocosts: the free binary whose branching has raised the child bounds most on
    /// average so far (initialised from |c|), product rule over the two children.
    Pseudocost,
    /// The lowest-index free binary (a baseline for measurements).
    FirstFree,
}

/// Which open node to expand next.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NodeSelection {
    /// Best bound first, with depth-first dives: after branching, the preferred child is
    /// solved next (a dive) until it is pruned; then the best-bound open node is taken.
    #[default]
    BestBoundDive,
    /// Pure best bound (lowest bound first, ties by creation order).
    BestBound,
    /// Pure depth first (last created first).
    DepthFirst,
}

/// Settings of the dense active-set QP.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[non_exhaustive]
pub struct QpSettings {
    /// Maximum active-set iterations per solve (constraint additions + drops). Default 10 000.
    pub max_iter: usize,
    /// Primal feasibility tolerance (absolute, on scaled rows of unit norm). Default 1e-9.
    pub feas_tol: f64,
    /// Maximum proximal outer iterations when H is only semidefinite. Default 200.
    pub max_prox_iter: usize,
}

impl Default for QpSettings {
    fn default() -> Self {
        Self {
            max_iter: 10_000,
            feas_tol: 1e-9,
            max_prox_iter: 200,
        }
    }
}

impl QpSettings {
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

/// Branch-and-bound settings. Construct with `Settings::default()` and set fields.
#[derive(Clone, Debug)]
#[non_exhaustive]
pub struct Settings {
    /// Absolute gap tolerance: a node is pruned when its bound ≥ incumbent − `gap_abs`.
    /// Default 1e-9.
    pub gap_abs: f64,
    /// Relative gap tolerance: a node is pruned when its bound ≥ incumbent − `gap_rel`·|incumbent|.
    /// Default 1e-10.
    pub gap_rel: f64,
    /// Deterministic limit on the number of nodes solved (`None` = unlimited). Default `None`.
    pub node_limit: Option<u64>,
    /// Time limit in seconds from the start of the solve (`None` = unlimited). Default `None`.
    pub time_limit_s: Option<f64>,
    /// An externally started deadline (e.g. the whole symmetrize run); the earlier of this
    /// and `time_limit_s` applies. Default `None`.
    pub deadline: Option<Deadline>,
    /// Branching rule. Default [`BranchRule::Oracle`] (falls back to most promising).
    pub branching: BranchRule,
    /// Node selection. Default [`NodeSelection::BestBoundDive`].
    pub node_selection: NodeSelection,
    /// Greedy start heuristic: from all zeros, set binaries to 1 one at a time (most
    /// negative c first) while that improves the objective. Default `true`.
    pub greedy_start: bool,
    /// Cap on relaxation completions the greedy start may spend. Default 2 000.
    pub greedy_max_evals: usize,
    /// Record per-node statistics in the result. Default `false`.
    pub record_nodes: bool,
    /// Settings of the dense QP (reference relaxation). Default [`QpSettings::default`].
    pub qp: QpSettings,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            gap_abs: 1e-9,
            gap_rel: 1e-10,
            node_limit: None,
            time_limit_s: None,
            deadline: None,
            branching: BranchRule::default(),
            node_selection: NodeSelection::default(),
            greedy_start: true,
            greedy_max_evals: 2_000,
            record_nodes: false,
            qp: QpSettings::default(),
        }
    }
}

impl Settings {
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
            return Err(OptionError::new("time_limit", t, "must be finite and ≥ 0"));
        }
        self.qp.validate()
    }
}
