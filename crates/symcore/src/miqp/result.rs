//! Results of the MIQP solver: status, solution, bound, gap and statistics.

use serde::{Serialize, Serializer};

/// How the search ended. Limits are statuses, not errors.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
#[non_exhaustive]
pub enum MiqpStatus {
    /// The incumbent is proven optimal within the gap tolerances.
    Optimal,
    /// The search finished with an incumbent but some node could not be resolved
    /// (numerical trouble), so optimality is not proven: `bound` and `gap` say how far.
    Feasible,
    /// Proven: no feasible assignment exists.
    Infeasible,
    /// The time limit stopped the search (incumbent, if any, with the proven bound).
    TimeLimit,
    /// The node limit stopped the search (incumbent, if any, with the proven bound).
    NodeLimit,
    /// Proven: no assignment has an objective below the
    /// [`cutoff`](super::MiqpOptions::cutoff) (within the gap tolerance). The result is the
    /// best found, if any (at or above the cutoff), and `bound` is proven.
    Pruned,
    /// The search finished without an incumbent, but some node could not be resolved
    /// (numerical trouble), so infeasibility is not proven either.
    Unknown,
}

impl MiqpStatus {
    /// The snake_case name used in JSON.
    pub fn name(self) -> &'static str {
        match self {
            MiqpStatus::Optimal => "optimal",
            MiqpStatus::Feasible => "feasible",
            MiqpStatus::Infeasible => "infeasible",
            MiqpStatus::TimeLimit => "time_limit",
            MiqpStatus::NodeLimit => "node_limit",
            MiqpStatus::Pruned => "pruned",
            MiqpStatus::Unknown => "unknown",
        }
    }
}

/// Per-node statistics (recorded with [`MiqpOptions::record_nodes`](super::MiqpOptions)).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct NodeStat {
    /// Node id (creation order).
    pub id: u64,
    /// Parent id (`None` at the root).
    pub parent: Option<u64>,
    /// Depth.
    pub depth: u32,
    /// The node's bound (`null`/∞ when infeasible).
    pub bound: f64,
    /// `branched` (the node was split), `closed` (its bound reached the incumbent or the
    /// cutoff), `leaf` (no free binary could improve its value), `blocks` (it was solved
    /// as independent blocks) or `stopped` (a limit ended the search there).
    pub outcome: &'static str,
    /// Incumbent objective after the node (`+∞` = none).
    pub incumbent: f64,
    /// Global lower bound after the node.
    pub global_bound: f64,
    /// Milliseconds since the start of the solve.
    pub time_ms: f64,
}

fn bits<S: Serializer>(z: &[bool], s: S) -> Result<S::Ok, S::Error> {
    s.collect_seq(z.iter().map(|&b| u8::from(b)))
}

/// The result of a branch-and-bound solve.
///
/// `objective` is `+∞` (JSON `null`) without an incumbent; `gap` is
/// `(objective − bound) / max(|objective|, 1)` (0 when optimal, `+∞` without incumbent).
#[derive(Clone, Debug, Serialize)]
pub struct MiqpResult {
    /// How the search ended.
    pub status: MiqpStatus,
    /// Objective of the incumbent (constant included).
    pub objective: f64,
    /// Proven lower bound on the optimum.
    pub bound: f64,
    /// Relative gap `(objective − bound) / max(|objective|, 1)`.
    pub gap: f64,
    /// The incumbent's continuous variables (empty without incumbent).
    pub x: Vec<f64>,
    /// The incumbent's binaries as 0/1 (empty without incumbent).
    #[serde(serialize_with = "bits")]
    pub z: Vec<bool>,
    /// Nodes solved.
    pub nodes: u64,
    /// Wall time in milliseconds.
    pub time_ms: f64,
    /// Nodes whose relaxation was unresolved (numerical trouble).
    #[serde(skip_serializing_if = "is_zero")]
    pub unresolved_nodes: u64,
    /// Per-node statistics (empty unless requested).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub node_stats: Vec<NodeStat>,
}

fn is_zero(v: &u64) -> bool {
    *v == 0
}

impl MiqpResult {
    /// Whether an incumbent exists.
    pub fn has_solution(&self) -> bool {
        !self.z.is_empty() || self.objective.is_finite()
    }
}

/// The relative gap used in results: `(objective − bound) / max(|objective|, 1)`, clamped at 0.
pub fn relative_gap(objective: f64, bound: f64) -> f64 {
    if !objective.is_finite() {
        return f64::INFINITY;
    }
    if bound == f64::NEG_INFINITY {
        return f64::INFINITY;
    }
    ((objective - bound) / objective.abs().max(1.0)).max(0.0)
}
