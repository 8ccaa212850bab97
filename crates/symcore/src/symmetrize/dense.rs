//! The generic path (`--qp dense`): one axis's MIQP solved by the general branch-and-bound of
//! [`crate::miqp`] with the dense active-set QP as node relaxation, knowing nothing of the
//! component structure. Slow (a dense QP of `2·vertices` variables per node and a weak
//! bound), but independent of [`super::oracle`]: tests check both give the same optimum.
//!
//! The model: variables `(x_0, y_0, x_1, y_1, …)`, `H = 2·diag(w)` for both coordinates,
//! `g = −2·w·x0`, constant `Σ w (x0² + y0²) + λ·P`; binary `z_p` with cost `−λ`; per edge,
//! `Σ z ≤ 1` over its candidates (propagated by the search). At a node, the QP keeps the
//! matches of the pairs fixed to one (`x_a + x_b = 0`, `y_a − y_b = 0`) and the H/V
//! constraints; free pairs are dropped, and their best possible tolerance saving is bounded
//! by `λ · min(free open pairs, ⌊alive edges / 2⌋)` (a pair uses two unused edges).

use super::hypotheses::Problem;
use super::solve::{Solution, SolveLimits, SolveStatus};
use crate::miqp::qp::{QpSolver, QpStatus, Row, WarmStart};
use crate::miqp::{
    BinaryLinear, BinaryModel, BranchHint, Candidate, Fixing, MiqpStatus, NodeBound, NodeOutcome,
    NodeView, QpSettings, Relaxation, Sense, Settings as MiqpSettings, solve_with,
};

/// The dense-QP node relaxation of one axis's problem.
struct DenseRelax<'a> {
    pr: &'a Problem,
    qp: QpSolver,
    constant: f64,
    /// Constraint rows of each candidate's two matches (4 rows of length 2n).
    cand_rows: Vec<Vec<Vec<f64>>>,
    hv_rows: Vec<Vec<f64>>,
}

impl<'a> DenseRelax<'a> {
    fn new(pr: &'a Problem) -> Option<Self> {
        let n = pr.vertex_count();
        let dim = 2 * n;
        let mut h = vec![0.0; dim * dim];
        let mut g = vec![0.0; dim];
        let mut constant = pr.lambda * pr.candidates.len() as f64;
        for v in 0..n {
            let w = pr.w[v];
            h[(2 * v) * dim + 2 * v] = 2.0 * w;
            h[(2 * v + 1) * dim + 2 * v + 1] = 2.0 * w;
            g[2 * v] = -2.0 * w * pr.x0[v];
            g[2 * v + 1] = -2.0 * w * pr.y0[v];
            constant += w * (pr.x0[v] * pr.x0[v] + pr.y0[v] * pr.y0[v]);
        }
        let qp = QpSolver::new(dim, &h, &g, &QpSettings::default()).ok()?;
        let row = |pairs: &[(usize, f64)]| {
            let mut r = vec![0.0; dim];
            for &(i, c) in pairs {
                r[i] += c;
            }
            r
        };
        let cand_rows = pr
            .candidates
            .iter()
            .map(|c| {
                c.matches
                    .iter()
                    .flat_map(|&(a, b)| {
                        [
                            row(&[(2 * a, 1.0), (2 * b, 1.0)]),
                            row(&[(2 * a + 1, 1.0), (2 * b + 1, -1.0)]),
                        ]
                    })
                    .collect()
            })
            .collect();
        let hv_rows = pr
            .hv_x
            .iter()
            .map(|&(s, t)| row(&[(2 * s, 1.0), (2 * t, -1.0)]))
            .chain(
                pr.hv_y
                    .iter()
                    .map(|&(s, t)| row(&[(2 * s + 1, 1.0), (2 * t + 1, -1.0)])),
            )
            .collect();
        Some(Self {
            pr,
            qp,
            constant,
            cand_rows,
            hv_rows,
        })
    }
}

impl Relaxation for DenseRelax<'_> {
    type State = WarmStart;

    fn solve_node(
        &mut self,
        node: &NodeView<'_>,
        parent: Option<&WarmStart>,
    ) -> NodeOutcome<WarmStart> {
        let pr = self.pr;
        let ones: Vec<usize> = (0..pr.candidates.len())
            .filter(|&p| node.fixings[p] == Fixing::One)
            .collect();
        let mut rows: Vec<Row<'_>> = self
            .hv_rows
            .iter()
            .map(|a| Row {
                a,
                sense: Sense::Eq,
                b: 0.0,
            })
            .collect();
        for &p in &ones {
            rows.extend(self.cand_rows[p].iter().map(|a| Row {
                a,
                sense: Sense::Eq,
                b: 0.0,
            }));
        }
        // Warm starts would name rows by position, which changes with the fixings.
        let _ = parent;
        let sol = match self.qp.solve(&rows, &[], &[], None) {
            Ok(s) if s.status == QpStatus::Optimal => s,
            Ok(s) if s.status == QpStatus::Infeasible => return NodeOutcome::Infeasible,
            _ => return NodeOutcome::Unresolved,
        };
        // Value of the node's own selection (free pairs at zero).
        let value = sol.objective + self.constant - pr.lambda * ones.len() as f64;
        let mut used = vec![false; pr.edge_count()];
        for &p in &ones {
            for e in pr.candidates[p].edges {
                used[e] = true;
            }
        }
        let mut alive = vec![false; pr.edge_count()];
        let mut free_open = 0usize;
        let mut first_free = None;
        for (p, c) in pr.candidates.iter().enumerate() {
            if node.fixings[p] == Fixing::Free && !used[c.edges[0]] && !used[c.edges[1]] {
                free_open += 1;
                first_free.get_or_insert(p);
                alive[c.edges[0]] = true;
                alive[c.edges[1]] = true;
            }
        }
        let alive_edges = alive.iter().filter(|&&a| a).count();
        let saving = pr.lambda * free_open.min(alive_edges / 2) as f64;
        let z: Vec<bool> = node.fixings.iter().map(|&f| f == Fixing::One).collect();
        let mut b = NodeBound::new(value - saving);
        b.solution = Some(Candidate {
            z,
            x: sol.x,
            objective: value,
        });
        b.branch = first_free.map(|var| BranchHint {
            var,
            one_first: true,
        });
        NodeOutcome::Bounded(b)
    }
}

/// Solves one axis's problem with the dense-QP branch-and-bound (same [`Solution`] as
/// [`super::solve::solve`]). Returns `None` when the dense QP cannot even be set up.
pub fn solve_dense(pr: &Problem, limits: &SolveLimits) -> Option<Solution> {
    let mut relax = DenseRelax::new(pr)?;
    let k = pr.candidates.len();
    let constraints = pr
        .edge_candidates()
        .into_iter()
        .filter(|c| c.len() > 1)
        .map(BinaryLinear::at_most_one)
        .collect();
    let model = BinaryModel {
        m: k,
        c: vec![-pr.lambda; k],
        constraints,
    };
    let settings = MiqpSettings {
        gap_abs: limits.abs_gap,
        gap_rel: limits.rel_gap,
        node_limit: Some(limits.node_limit),
        deadline: Some(limits.deadline),
        ..MiqpSettings::default()
    };
    let res = solve_with(&model, &mut relax, &settings, None).ok()?;
    if !res.has_solution() || res.x.len() != 2 * pr.vertex_count() {
        return None;
    }
    let selected: Vec<usize> = (0..k).filter(|&p| res.z[p]).collect();
    let x: Vec<f64> = res.x.iter().step_by(2).copied().collect();
    let y: Vec<f64> = res.x.iter().skip(1).step_by(2).copied().collect();
    let deformation = res.objective - pr.lambda * (k - selected.len()) as f64;
    let status = match res.status {
        MiqpStatus::Optimal => SolveStatus::Optimal,
        MiqpStatus::TimeLimit => SolveStatus::TimeLimit,
        MiqpStatus::NodeLimit => SolveStatus::NodeLimit,
        _ => SolveStatus::Feasible,
    };
    Some(Solution {
        selected,
        objective: res.objective,
        deformation,
        bound: res.bound.min(res.objective),
        status,
        nodes: res.nodes,
        x,
        y,
    })
}
