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

use super::error::MiqpError;
use super::problem::{Problem, Sense};
use super::qp::{ConstraintId, QpSolver, QpStatus, Row, WarmStart};
use super::settings::QpSettings;

/// A stable name of a QP row across nodes (the row order changes with the fixings).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum RowTag {
    /// `problem.linear[i]`.
    Linear(usize),
    /// `problem.indicators[i]` (present when its binary is fixed to 1).
    Indicator(usize),
    /// The `≤` side of `problem.mixed[i]`.
    MixedLe(usize),
    /// The `≥` side of an equality `problem.mixed[i]` (written as `≤` with negated data).
    MixedGe(usize),
    /// `problem.mixed[i]` as an equality (all of its free binaries have d = 0).
    MixedEq(usize),
    /// Lower bound of `x[i]`.
    Lower(usize),
    /// Upper bound of `x[i]`.
    Upper(usize),
}

/// Tolerance for accepting a completed solution as feasible (max violation).
const COMPLETION_TOL: f64 = 1e-7;

/// The reference relaxation: the dense QP with the indicators of binaries fixed to 1
/// enforced (those of free and zero binaries dropped), plus a bound on the free binaries'
/// linear term.
///
/// # Why the bound is valid
/// Every completion of the node has an x that satisfies the problem's linear constraints,
/// the indicators of the binaries fixed to 1 and the mixed constraints, whose z-part is
/// replaced by its range over the free binaries (so the constraint is only relaxed). Hence
/// its x-part is at least the QP optimum. Its z-part is Σ_{fixed 1} c_k plus the free
/// binaries' Σ c_k z_k, which is ≥ Σ over the free binaries with c_k < 0 of c_k z_k. Those are
/// split into disjoint groups: each one joins at most one packing constraint
/// Σ a_i z_i ≤ b (`le`, or the ≤ half of an `eq`) in which its coefficient is positive, with
/// the residual capacity r = b − Σ_{fixed 1} a_i − Σ_{free, a_i < 0} a_i. Any feasible
/// completion satisfies Σ_{group} a_i z_i ≤ r, so the group's sum is at least the
/// minimum of the fractional knapsack LP min Σ c_i z_i, Σ a_i z_i ≤ r, z ∈ [0, 1] (greedy by
/// c_i/a_i; with unit coefficients the r most negative costs). Binaries in no such
/// constraint count with c_k. Summing the valid group bounds gives a valid bound.
///
/// The QP is warm-started from the parent's active set ([`Relaxation::State`] = the active
/// rows by stable [`RowTag`]) and reuses one factorization of H for every node.
#[derive(Clone, Debug)]
pub struct DenseRelaxation<'p> {
    problem: &'p Problem,
    solver: QpSolver,
    /// For each binary with c < 0, the packing constraints where its coefficient is > 0.
    packing_of: Vec<Vec<usize>>,
    /// QP solves done (statistics).
    pub qp_solves: u64,
    /// Active-set iterations spent (statistics).
    pub qp_iterations: u64,
}

impl<'p> DenseRelaxation<'p> {
    /// Validates the problem and factors H once.
    ///
    /// # Errors
    /// Any [`Problem::validate`] error, or bad QP settings.
    pub fn new(problem: &'p Problem, qp: &QpSettings) -> Result<Self, MiqpError> {
        problem.validate()?;
        let solver = QpSolver::new(problem.n, &problem.h, &problem.g, qp)?;
        let mut packing_of = vec![Vec::new(); problem.m];
        for (ci, c) in problem.binary_linear.iter().enumerate() {
            for (i, &k) in c.z.iter().enumerate() {
                if c.coef_at(i) > 0.0 && problem.c[k] < 0.0 && packing_of[k].last() != Some(&ci) {
                    packing_of[k].push(ci);
                }
            }
        }
        Ok(Self {
            problem,
            solver,
            packing_of,
            qp_solves: 0,
            qp_iterations: 0,
        })
    }

    /// The binaries' part of the problem, for [`solve_with`](super::solve_with).
    pub fn binary_model(&self) -> BinaryModel {
        self.problem.binary_model()
    }

    /// The node's QP rows with their stable tags.
    fn rows(&self, fix: &[Fixing]) -> (Vec<Row<'p>>, Vec<RowTag>) {
        let p = self.problem;
        let mut rows = Vec::new();
        let mut tags = Vec::new();
        for (i, c) in p.linear.iter().enumerate() {
            rows.push(Row {
                a: &c.a,
                sense: c.sense,
                b: c.b,
            });
            tags.push(RowTag::Linear(i));
        }
        for (i, ind) in p.indicators.iter().enumerate() {
            if fix.get(ind.z) == Some(&Fixing::One) {
                rows.push(Row {
                    a: &ind.a,
                    sense: ind.sense,
                    b: ind.b,
                });
                tags.push(RowTag::Indicator(i));
            }
        }
        (rows, tags)
    }

    /// Mixed constraints at a node as owned rows (data are shifted, so they cannot borrow).
    fn mixed_rows(&self, fix: &[Fixing]) -> Vec<(Vec<f64>, Sense, f64, RowTag)> {
        let mut out = Vec::new();
        for (i, c) in self.problem.mixed.iter().enumerate() {
            let (mut fixed, mut lo, mut hi) = (0.0, 0.0, 0.0);
            for (k, &d) in c.d.iter().enumerate() {
                match fix.get(k).copied().unwrap_or(Fixing::Zero) {
                    Fixing::One => fixed += d,
                    Fixing::Zero => {}
                    Fixing::Free => {
                        lo += d.min(0.0);
                        hi += d.max(0.0);
                    }
                }
            }
            let b = c.b - fixed;
            match c.sense {
                Sense::Le => out.push((c.a.clone(), Sense::Le, b - lo, RowTag::MixedLe(i))),
                Sense::Eq if lo == hi => out.push((c.a.clone(), Sense::Eq, b, RowTag::MixedEq(i))),
                Sense::Eq => {
                    out.push((c.a.clone(), Sense::Le, b - lo, RowTag::MixedLe(i)));
                    let neg: Vec<f64> = c.a.iter().map(|v| -v).collect();
                    out.push((neg, Sense::Le, -(b - hi), RowTag::MixedGe(i)));
                }
            }
        }
        out
    }

    /// Lower bound on Σ_{free} c_k z_k over the binary constraints (see the type docs).
    fn free_cost_bound(&self, fix: &[Fixing]) -> f64 {
        let p = self.problem;
        let mut total = 0.0;
        // Residual capacities of the packing constraints, computed lazily.
        let mut cap: Vec<Option<f64>> = vec![None; p.binary_linear.len()];
        let mut capacity = |ci: usize| -> f64 {
            if let Some(v) = cap[ci] {
                return v;
            }
            let c = &p.binary_linear[ci];
            let mut r = c.b;
            for (i, &k) in c.z.iter().enumerate() {
                let a = c.coef_at(i);
                match fix.get(k).copied().unwrap_or(Fixing::Zero) {
                    Fixing::One => r -= a,
                    Fixing::Free if a < 0.0 => r -= a,
                    _ => {}
                }
            }
            cap[ci] = Some(r);
            r
        };
        // group[ci] = members (k, a_k) assigned to packing constraint ci.
        let mut groups: Vec<(usize, Vec<(usize, f64)>)> = Vec::new();
        let mut group_of: Vec<Option<usize>> = vec![None; p.binary_linear.len()];
        for (k, f) in fix.iter().enumerate() {
            let ck = p.c[k];
            if *f != Fixing::Free || ck >= 0.0 {
                continue;
            }
            // The packing constraint that limits k the most: least capacity per unit of a_k.
            let mut best: Option<(usize, f64, f64)> = None;
            for &ci in &self.packing_of[k] {
                let c = &p.binary_linear[ci];
                let Some(pos) = c.z.iter().position(|&q| q == k) else {
                    continue;
                };
                let a = c.coef_at(pos);
                let ratio = capacity(ci) / a;
                if best.is_none_or(|(_, r, _)| ratio < r) {
                    best = Some((ci, ratio, a));
                }
            }
            match best {
                Some((ci, _, a)) => {
                    let gi = *group_of[ci].get_or_insert_with(|| {
                        groups.push((ci, Vec::new()));
                        groups.len() - 1
                    });
                    groups[gi].1.push((k, a));
                }
                None => total += ck,
            }
        }
        for (ci, mut members) in groups {
            let r = capacity(ci);
            if r <= 0.0 {
                continue; // nothing of this group fits: its sum is ≥ 0 ... and ≤ 0, i.e. 0
            }
            let unit = members.iter().all(|&(_, a)| a == 1.0);
            if unit {
                let take = (r + 1e-9).floor() as usize;
                members.sort_by(|x, y| p.c[x.0].total_cmp(&p.c[y.0]).then(x.0.cmp(&y.0)));
                total += members.iter().take(take).map(|&(k, _)| p.c[k]).sum::<f64>();
            } else {
                members.sort_by(|x, y| {
                    (p.c[x.0] / x.1)
                        .total_cmp(&(p.c[y.0] / y.1))
                        .then(x.0.cmp(&y.0))
                });
                let mut left = r;
                for (k, a) in members {
                    if left <= 0.0 {
                        break;
                    }
                    let frac = (left / a).min(1.0);
                    total += frac * p.c[k];
                    left -= frac * a;
                }
            }
        }
        total
    }

    /// Per binary: the largest violation, at x, of its indicators (rows scaled to unit norm),
    /// for free binaries; 0 for fixed ones. Used as the "most fractional" branching score.
    fn indicator_violations(&self, fix: &[Fixing], x: &[f64]) -> Vec<f64> {
        let mut v = vec![0.0f64; self.problem.m];
        for ind in &self.problem.indicators {
            if fix.get(ind.z) != Some(&Fixing::Free) {
                continue;
            }
            let norm = ind.a.iter().map(|a| a * a).sum::<f64>().sqrt().max(1e-300);
            let lhs: f64 = ind.a.iter().zip(x).map(|(a, b)| a * b).sum();
            let viol = match ind.sense {
                Sense::Eq => (lhs - ind.b).abs(),
                Sense::Le => (lhs - ind.b).max(0.0),
            } / norm;
            v[ind.z] = v[ind.z].max(viol);
        }
        v
    }

    /// Completes (fixed ones, free → 0, then free binaries with c < 0 whose constraints
    /// hold at x, most negative first) and returns it if feasible.
    fn complete_at(&self, fix: &[Fixing], x: &[f64], qp_obj: f64) -> Option<Candidate> {
        let p = self.problem;
        let mut z: Vec<bool> = fix.iter().map(|&f| f == Fixing::One).collect();
        if p.max_violation(x, &z) > COMPLETION_TOL {
            return None;
        }
        let mut free: Vec<usize> = (0..p.m)
            .filter(|&k| fix[k] == Fixing::Free && p.c[k] < 0.0)
            .collect();
        free.sort_by(|&a, &b| p.c[a].total_cmp(&p.c[b]).then(a.cmp(&b)));
        for k in free {
            z[k] = true;
            if p.max_violation(x, &z) > COMPLETION_TOL {
                z[k] = false;
            }
        }
        let zc: f64 = (0..p.m).filter(|&k| z[k]).map(|k| p.c[k]).sum();
        Some(Candidate {
            objective: qp_obj + zc + p.constant,
            z,
            x: x.to_vec(),
        })
    }
}

impl Relaxation for DenseRelaxation<'_> {
    type State = Vec<RowTag>;

    fn solve_node(
        &mut self,
        node: &NodeView<'_>,
        parent: Option<&Self::State>,
    ) -> NodeOutcome<Self::State> {
        let p = self.problem;
        if node.fixings.len() != p.m {
            return NodeOutcome::Unresolved;
        }
        let (mut rows, mut tags) = self.rows(node.fixings);
        let mixed = self.mixed_rows(node.fixings);
        for (a, sense, b, tag) in &mixed {
            rows.push(Row {
                a,
                sense: *sense,
                b: *b,
            });
            tags.push(*tag);
        }
        let warm = parent.map(|active| {
            let mut order: Vec<(RowTag, usize)> =
                tags.iter().enumerate().map(|(i, t)| (*t, i)).collect();
            order.sort_unstable();
            WarmStart {
                active: active
                    .iter()
                    .filter_map(|t| match t {
                        RowTag::Lower(i) => Some(ConstraintId::Lower(*i)),
                        RowTag::Upper(i) => Some(ConstraintId::Upper(*i)),
                        t => order
                            .binary_search_by(|(q, _)| q.cmp(t))
                            .ok()
                            .map(|pos| ConstraintId::Row(order[pos].1)),
                    })
                    .collect(),
                x: None,
            }
        });
        let Ok(sol) = self.solver.solve(&rows, &p.lower, &p.upper, warm.as_ref()) else {
            return NodeOutcome::Unresolved;
        };
        self.qp_solves += 1;
        self.qp_iterations += sol.iterations as u64;
        match sol.status {
            QpStatus::Optimal => {}
            QpStatus::Infeasible => return NodeOutcome::Infeasible,
            // An unbounded relaxation gives no bound; iteration limits and round-off give
            // none we can trust. The search keeps the parent's bound.
            _ => return NodeOutcome::Unresolved,
        }
        let fixed_cost: f64 = (0..p.m)
            .filter(|&k| node.fixings[k] == Fixing::One)
            .map(|k| p.c[k])
            .sum();
        let bound = sol.objective + p.constant + fixed_cost + self.free_cost_bound(node.fixings);
        let mut out = NodeBound::new(bound);
        out.solution = self.complete_at(node.fixings, &sol.x, sol.objective);
        // Branch on the most valuable free binary (c < 0) the completion could not take
        // (its indicators fail at x): that is where the relaxation and the completion disagree.
        let mut hint: Option<(usize, f64)> = None;
        for k in 0..p.m {
            if node.fixings[k] != Fixing::Free || p.c[k] >= 0.0 {
                continue;
            }
            let taken = out.solution.as_ref().is_some_and(|s| s.z[k]);
            if taken {
                continue;
            }
            if hint.is_none_or(|(_, c)| p.c[k] < c) {
                hint = Some((k, p.c[k]));
            }
        }
        out.branch = hint.map(|(var, _)| BranchHint {
            var,
            one_first: true,
        });
        out.scores = self.indicator_violations(node.fixings, &sol.x);
        out.state = Some(
            sol.active
                .iter()
                .filter_map(|id| match id {
                    ConstraintId::Row(i) => tags.get(*i).copied(),
                    ConstraintId::Lower(i) => Some(RowTag::Lower(*i)),
                    ConstraintId::Upper(i) => Some(RowTag::Upper(*i)),
                })
                .collect(),
        );
        NodeOutcome::Bounded(out)
    }
}

impl Problem {
    /// The binaries' costs and constraints as the search sees them.
    pub fn binary_model(&self) -> BinaryModel {
        BinaryModel {
            m: self.m,
            c: self.c.clone(),
            constraints: self.binary_linear.clone(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::miqp::testutil::Rng;
    use crate::miqp::{MiqpStatus, Settings};

    /// A problem with x trivial (n = 1, H = 1) and random binary constraints: the node
    /// bound minus the QP part is the free-cost bound.
    fn binary_problem(rng: &mut Rng, m: usize) -> Problem {
        let mut p = Problem::new(1, m).h(vec![1.0]).c(rng.vec(m, -2.0, 0.5));
        for _ in 0..1 + rng.below(3) {
            let z: Vec<usize> = (0..m).filter(|_| rng.unit() < 0.5).collect();
            let (coef, b) = match rng.below(3) {
                0 => (Vec::new(), 1.0),
                1 => (Vec::new(), 2.0),
                _ => (
                    z.iter().map(|_| rng.range(-0.5, 1.0)).collect(),
                    rng.range(0.2, 1.5),
                ),
            };
            let sense = if rng.unit() < 0.2 {
                Sense::Eq
            } else {
                Sense::Le
            };
            p.binary_linear.push(BinaryLinear { z, coef, sense, b });
        }
        p
    }

    #[test]
    fn free_cost_bound_is_valid_against_enumeration() {
        let mut rng = Rng(41);
        let mut tight = 0;
        for _ in 0..400 {
            let m = 1 + rng.below(7);
            let p = binary_problem(&mut rng, m);
            let relax = DenseRelaxation::new(&p, &QpSettings::default()).unwrap();
            let fix: Vec<Fixing> = (0..m)
                .map(|_| match rng.below(4) {
                    0 => Fixing::Zero,
                    1 => Fixing::One,
                    _ => Fixing::Free,
                })
                .collect();
            let bound = relax.free_cost_bound(&fix);
            let mut best = f64::INFINITY;
            for mask in 0u32..(1 << m) {
                let z: Vec<bool> = (0..m).map(|k| mask >> k & 1 == 1).collect();
                if (0..m).any(|k| fix[k].is_fixed() && Fixing::from_bool(z[k]) != fix[k]) {
                    continue;
                }
                if p.max_violation(&[0.0], &z) > 1e-9 {
                    continue;
                }
                let free: f64 = (0..m)
                    .filter(|&k| z[k] && fix[k] == Fixing::Free)
                    .map(|k| p.c[k])
                    .sum();
                best = best.min(free);
            }
            assert!(bound <= best + 1e-12, "bound {bound} above optimum {best}");
            if (bound - best).abs() < 1e-12 {
                tight += 1;
            }
        }
        assert!(tight > 100, "the bound is valid but never tight: {tight}");
    }

    fn view(fixings: &[Fixing]) -> NodeView<'_> {
        NodeView {
            id: 1,
            depth: 1,
            fixings,
            parent_bound: f64::NEG_INFINITY,
            branched: None,
            cutoff: f64::INFINITY,
        }
    }

    #[test]
    fn warm_state_gives_the_cold_answer() {
        let mut rng = Rng(5);
        for _ in 0..50 {
            let p = crate::miqp::random::random_problem(
                &crate::miqp::random::RandomSpec::new(4, 6),
                rng.next_u64(),
            );
            let mut relax = DenseRelaxation::new(&p, &QpSettings::default()).unwrap();
            let root = vec![Fixing::Free; 6];
            let NodeOutcome::Bounded(r) = relax.solve_node(&view(&root), None) else {
                panic!("root is bounded");
            };
            let mut child = root.clone();
            child[rng.below(6)] = Fixing::One;
            let cold = relax.solve_node(&view(&child), None);
            let warm = relax.solve_node(&view(&child), r.state.as_ref());
            match (cold, warm) {
                (NodeOutcome::Bounded(a), NodeOutcome::Bounded(b)) => {
                    assert!((a.bound - b.bound).abs() <= 1e-9 * a.bound.abs().max(1.0));
                }
                (NodeOutcome::Infeasible, NodeOutcome::Infeasible) => {}
                (a, b) => panic!("cold {a:?} vs warm {b:?}"),
            }
        }
    }

    #[test]
    fn unbounded_relaxation_is_not_reported_optimal() {
        // minimize −x with x free: unbounded; the search must not claim a result.
        let p = Problem::new(1, 1).g(vec![-1.0]).c(vec![-1.0]);
        let r = p.solve(&Settings::default()).unwrap();
        assert!(
            matches!(r.status, MiqpStatus::Unknown | MiqpStatus::Feasible),
            "{r:?}"
        );
        assert_eq!(r.bound, f64::NEG_INFINITY);
    }
}
