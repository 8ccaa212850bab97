//! The reference relaxation on the dense QP: [`DenseRelaxation`], which knows nothing of a
//! problem's structure beyond its [`Problem`] data.

use super::error::MiqpError;
use super::options::MiqpOptions;
use super::options::QpOptions;
use super::problem::{Problem, Sense};
use super::propagate::{Fixing, Propagator};
use super::qp::{ConstraintId, QpSolver, QpStatus, Row, WarmStart};
use super::relaxation::{NodeBound, Relaxation};
use super::result::MiqpResult;
use super::search::solve_with;

/// A stable name of a QP row across nodes (the row order changes with the fixings).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
enum RowTag {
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

/// Tolerance for accepting a node's own selection as feasible (max violation).
const COMPLETION_TOL: f64 = 1e-7;

/// The reference relaxation of a [`Problem`]: the dense QP with the indicators of binaries
/// fixed to 1 enforced (those of free and zero binaries dropped), plus a bound on the free
/// binaries' linear term. The binaries' linear constraints are propagated at every change
/// (fixing `z_k = 1` in a `Σz ≤ 1` set fixes the others to 0), so an open binary is one that
/// is free after propagation.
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
/// One factorization of H serves every node; each QP is warm-started from the active set of
/// the previous one (by stable row names, as the row order changes with the fixings).
///
/// # Examples
/// ```
/// use symcore::miqp::{solve_with, DenseRelaxation, MiqpOptions, MiqpStatus, Problem, Sense};
/// // minimize (x − 1)² − 0.6 z₀ − 0.9 z₁, z₀ = 1 ⇒ x = 0.5, z₁ = 1 ⇒ x = 0, z₀ + z₁ ≤ 1.
/// let p = Problem::new(1, 2)
///     .h(vec![2.0]).g(vec![-2.0]).constant(1.0).c(vec![-0.6, -0.9])
///     .indicator(0, vec![1.0], Sense::Eq, 0.5)
///     .indicator(1, vec![1.0], Sense::Eq, 0.0)
///     .at_most_one(vec![0, 1]);
/// let options = MiqpOptions::default();
/// let mut relax = DenseRelaxation::new(&p, &options.qp).unwrap();
/// let r = solve_with(&mut relax, &options, None).unwrap();
/// assert_eq!(r.status, MiqpStatus::Optimal);
/// assert_eq!(r.z, vec![true, false]);
/// assert!((r.objective + 0.35).abs() < 1e-12);
/// ```
#[derive(Clone, Debug)]
pub struct DenseRelaxation<'p> {
    problem: &'p Problem,
    solver: QpSolver,
    prop: Propagator,
    /// For each binary with c < 0, the packing constraints where its coefficient is > 0.
    packing_of: Vec<Vec<usize>>,
    /// Whether a binary appears with a non-zero coefficient in a mixed constraint (fixing it
    /// to one may then relax a constraint).
    in_mixed: Vec<bool>,
    /// The node: each binary's fixing, the fixings in the order made (root propagation
    /// first), and whether propagation found the fixings inconsistent.
    fix: Vec<Fixing>,
    trail: Vec<usize>,
    conflict: bool,
    /// Bumped at every change of the fixings; each QP of a node is solved once: the
    /// relaxation's (mixed constraints relaxed over the free binaries) and, when the problem
    /// has mixed constraints, the node value's (free binaries at zero).
    version: u64,
    node: Option<(u64, NodeQp)>,
    node_value: Option<(u64, NodeQp)>,
    /// The last optimal active set (warm start of the next solve).
    warm: Vec<RowTag>,
    scores: Vec<f64>,
    /// QP solves done (statistics).
    pub qp_solves: u64,
    /// Active-set iterations spent (statistics).
    pub qp_iterations: u64,
}

/// The QP of one node.
#[derive(Clone, Debug)]
enum NodeQp {
    Optimal { x: Vec<f64>, objective: f64 },
    Infeasible,
    Unresolved,
}

impl<'p> DenseRelaxation<'p> {
    /// Validates the problem, factors H once and propagates the binary constraints at the
    /// root.
    ///
    /// # Errors
    /// Any [`Problem::validate`] error, or bad QP options.
    pub fn new(problem: &'p Problem, qp: &QpOptions) -> Result<Self, MiqpError> {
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
        let mut in_mixed = vec![false; problem.m];
        for c in &problem.mixed {
            for (k, &d) in c.d.iter().enumerate() {
                if d != 0.0
                    && let Some(f) = in_mixed.get_mut(k)
                {
                    *f = true;
                }
            }
        }
        let prop = Propagator::new(problem.m, &problem.binary_linear);
        let mut fix = vec![Fixing::Free; problem.m];
        let mut trail = Vec::new();
        let conflict = !prop.propagate_all(&mut fix, &mut trail);
        Ok(Self {
            problem,
            solver,
            prop,
            packing_of,
            in_mixed,
            fix,
            trail,
            conflict,
            version: 0,
            node: None,
            node_value: None,
            warm: Vec::new(),
            scores: Vec::new(),
            qp_solves: 0,
            qp_iterations: 0,
        })
    }

    /// Fixes `var` to `value` and propagates.
    fn set(&mut self, var: usize, value: Fixing) {
        self.version += 1;
        match self.fix.get(var) {
            Some(Fixing::Free) => {}
            // Already so by propagation (a node restored in another order): nothing to do.
            Some(&f) if f == value => return,
            _ => {
                self.conflict = true;
                return;
            }
        }
        self.fix[var] = value;
        self.trail.push(var);
        let mut fixed = Vec::new();
        if !self.prop.propagate(&mut self.fix, &[var], &mut fixed) {
            self.conflict = true;
        }
        self.trail.extend(fixed);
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

    /// Solves the current node's relaxation QP (once per node).
    fn solve_node(&mut self) -> &NodeQp {
        if self.node.as_ref().is_none_or(|(v, _)| *v != self.version) {
            let qp = if self.conflict {
                NodeQp::Infeasible
            } else {
                let fix = self.fix.clone();
                self.solve_qp(&fix)
            };
            self.node = Some((self.version, qp));
        }
        match &self.node {
            Some((_, qp)) => qp,
            None => &NodeQp::Unresolved,
        }
    }

    /// The QP of the current fixings with every free binary at zero (once per node): the
    /// relaxation's own QP unless mixed constraints make the two differ.
    fn solve_value(&mut self) -> &NodeQp {
        if self.problem.mixed.is_empty() {
            return self.solve_node();
        }
        if self
            .node_value
            .as_ref()
            .is_none_or(|(v, _)| *v != self.version)
        {
            let qp = if self.conflict {
                NodeQp::Infeasible
            } else {
                let fix: Vec<Fixing> = self
                    .fix
                    .iter()
                    .map(|&f| if f == Fixing::Free { Fixing::Zero } else { f })
                    .collect();
                self.solve_qp(&fix)
            };
            self.node_value = Some((self.version, qp));
        }
        match &self.node_value {
            Some((_, qp)) => qp,
            None => &NodeQp::Unresolved,
        }
    }

    fn solve_qp(&mut self, fix: &[Fixing]) -> NodeQp {
        let p = self.problem;
        let (mut rows, mut tags) = self.rows(fix);
        let mixed = self.mixed_rows(fix);
        for (a, sense, b, tag) in &mixed {
            rows.push(Row {
                a,
                sense: *sense,
                b: *b,
            });
            tags.push(*tag);
        }
        let mut order: Vec<(RowTag, usize)> =
            tags.iter().enumerate().map(|(i, t)| (*t, i)).collect();
        order.sort_unstable();
        let warm = WarmStart {
            active: self
                .warm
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
        };
        let Ok(sol) = self.solver.solve(&rows, &p.lower, &p.upper, Some(&warm)) else {
            return NodeQp::Unresolved;
        };
        self.qp_solves += 1;
        self.qp_iterations += sol.iterations as u64;
        match sol.status {
            QpStatus::Optimal => {
                self.warm = sol
                    .active
                    .iter()
                    .filter_map(|id| match id {
                        ConstraintId::Row(i) => tags.get(*i).copied(),
                        ConstraintId::Lower(i) => Some(RowTag::Lower(*i)),
                        ConstraintId::Upper(i) => Some(RowTag::Upper(*i)),
                    })
                    .collect();
                NodeQp::Optimal {
                    x: sol.x,
                    objective: sol.objective,
                }
            }
            QpStatus::Infeasible => NodeQp::Infeasible,
            // An unbounded relaxation gives no bound; iteration limits and round-off give
            // none we can trust.
            _ => NodeQp::Unresolved,
        }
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
}

impl Relaxation for DenseRelaxation<'_> {
    type Mark = (usize, bool);

    fn binaries(&self) -> usize {
        self.problem.m
    }

    fn mark(&self) -> (usize, bool) {
        (self.trail.len(), self.conflict)
    }

    fn undo(&mut self, mark: (usize, bool)) {
        while self.trail.len() > mark.0 {
            if let Some(k) = self.trail.pop() {
                self.fix[k] = Fixing::Free;
            }
        }
        self.conflict = mark.1;
        self.version += 1;
    }

    fn select(&mut self, var: usize) {
        self.set(var, Fixing::One);
    }

    fn exclude(&mut self, var: usize) {
        self.set(var, Fixing::Zero);
    }

    fn is_open(&self, var: usize) -> bool {
        !self.conflict && self.fix.get(var) == Some(&Fixing::Free)
    }

    fn ones(&self) -> Vec<usize> {
        (0..self.problem.m)
            .filter(|&k| self.fix[k] == Fixing::One)
            .collect()
    }

    fn value(&mut self) -> f64 {
        let p = self.problem;
        let ones: Vec<bool> = self.fix.iter().map(|&f| f == Fixing::One).collect();
        if !self.prop.satisfied(&ones) {
            return f64::INFINITY;
        }
        let NodeQp::Optimal { x, objective } = self.solve_value() else {
            return f64::INFINITY;
        };
        let objective = *objective;
        if p.max_violation(x, &ones) > COMPLETION_TOL {
            return f64::INFINITY;
        }
        let zc: f64 = (0..p.m).filter(|&k| ones[k]).map(|k| p.c[k]).sum();
        objective + zc + p.constant
    }

    fn bound(&mut self, cands: &[usize], _cutoff: f64) -> NodeBound {
        let p = self.problem;
        // Free binaries outside `cands` stay at zero.
        let mut fix = self.fix.clone();
        let mut in_cands = vec![false; p.m];
        for &k in cands {
            if let Some(f) = in_cands.get_mut(k) {
                *f = true;
            }
        }
        for k in 0..p.m {
            if fix[k] == Fixing::Free && !in_cands[k] {
                fix[k] = Fixing::Zero;
            }
        }
        let free: Vec<usize> = (0..p.m).filter(|&k| fix[k] == Fixing::Free).collect();
        // Most negative cost first, ties by index: the binary that moves the bound most.
        let hint = free
            .iter()
            .copied()
            .min_by(|&a, &b| p.c[a].total_cmp(&p.c[b]).then(a.cmp(&b)));
        let value = self.value();
        let (x, objective) = match self.solve_node() {
            NodeQp::Optimal { x, objective } => (x.clone(), *objective),
            NodeQp::Infeasible => return NodeBound::infeasible(),
            NodeQp::Unresolved => return NodeBound::unresolved(hint),
        };
        let fixed_cost: f64 = (0..p.m)
            .filter(|&k| fix[k] == Fixing::One)
            .map(|k| p.c[k])
            .sum();
        let bound = objective + p.constant + fixed_cost + self.free_cost_bound(&fix);
        self.scores = self.indicator_violations(&fix, &x);
        // No free binary can improve a feasible value when none has a negative cost or
        // relaxes a mixed constraint: selecting one only adds constraints and cost.
        let can_improve = free.iter().any(|&k| p.c[k] < 0.0 || self.in_mixed[k]);
        let branch = if value.is_finite() && !can_improve {
            None
        } else {
            hint
        };
        NodeBound::new(bound, branch)
    }

    fn scores(&self) -> &[f64] {
        &self.scores
    }

    fn cost(&self, var: usize) -> f64 {
        self.problem.c.get(var).copied().unwrap_or(0.0)
    }

    fn solution(&mut self) -> Vec<f64> {
        match self.solve_value() {
            NodeQp::Optimal { x, .. } => x.clone(),
            _ => Vec::new(),
        }
    }
}

impl Problem {
    /// Solves the MIQP with the reference dense-QP relaxation.
    ///
    /// # Examples
    /// Two binaries, each switching on a constraint that pulls x away from its target 1;
    /// at most one may be on.
    /// ```
    /// use symcore::miqp::{MiqpOptions, MiqpStatus, Problem, Sense};
    /// // minimize (x − 1)² − 0.6 z₀ − 0.9 z₁ = x² − 2x + 1 − …,
    /// // z₀ = 1 ⇒ x = 0.5, z₁ = 1 ⇒ x = 0, z₀ + z₁ ≤ 1.
    /// let p = Problem::new(1, 2)
    ///     .h(vec![2.0])
    ///     .g(vec![-2.0])
    ///     .constant(1.0)
    ///     .c(vec![-0.6, -0.9])
    ///     .indicator(0, vec![1.0], Sense::Eq, 0.5)
    ///     .indicator(1, vec![1.0], Sense::Eq, 0.0)
    ///     .at_most_one(vec![0, 1]);
    /// let r = p.solve(&MiqpOptions::default()).unwrap();
    /// assert_eq!(r.status, MiqpStatus::Optimal);
    /// // z₀ = 1: 0.25 − 0.6 = −0.35 beats z₁ = 1: 1 − 0.9 = 0.1 and nothing: 0.
    /// assert_eq!(r.z, vec![true, false]);
    /// assert!((r.objective + 0.35).abs() < 1e-12);
    /// assert!((r.x[0] - 0.5).abs() < 1e-12);
    /// assert!(r.gap <= 1e-9);
    /// ```
    ///
    /// # Errors
    /// Invalid problem data or options ([`MiqpError`]); infeasibility and limits are statuses.
    pub fn solve(&self, options: &MiqpOptions) -> Result<MiqpResult, MiqpError> {
        self.solve_from(options, None)
    }

    /// Like [`Self::solve`], trying the binaries `start` first as an incumbent.
    ///
    /// # Errors
    /// As [`Self::solve`], plus a `start` of the wrong length.
    pub fn solve_from(
        &self,
        options: &MiqpOptions,
        start: Option<&[bool]>,
    ) -> Result<MiqpResult, MiqpError> {
        options.validate()?;
        let mut relax = DenseRelaxation::new(self, &options.qp)?;
        solve_with(&mut relax, options, start)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::miqp::problem::BinaryLinear;
    use crate::miqp::testutil::Rng;
    use crate::miqp::{MiqpOptions, MiqpStatus};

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
            let relax = DenseRelaxation::new(&p, &QpOptions::default()).unwrap();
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
                let agrees = |k: usize| match fix[k] {
                    Fixing::Free => true,
                    Fixing::One => z[k],
                    Fixing::Zero => !z[k],
                };
                if !(0..m).all(agrees) || p.max_violation(&[0.0], &z) > 1e-9 {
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

    #[test]
    fn warm_start_gives_the_cold_answer() {
        let mut rng = Rng(5);
        for _ in 0..50 {
            let p = crate::miqp::random::random_problem(
                &crate::miqp::random::RandomSpec::new(4, 6),
                rng.next_u64(),
            );
            let mut relax = DenseRelaxation::new(&p, &QpOptions::default()).unwrap();
            let all: Vec<usize> = (0..6).collect();
            let root = relax.mark();
            let _ = relax.bound(&all, f64::INFINITY);
            let k = rng.below(6);
            if !relax.is_open(k) {
                continue;
            }
            relax.select(k);
            let warm = relax.bound(&all, f64::INFINITY);
            relax.undo(root);
            let mut cold = DenseRelaxation::new(&p, &QpOptions::default()).unwrap();
            cold.select(k);
            let cold = cold.bound(&all, f64::INFINITY);
            assert_eq!(warm.resolved, cold.resolved);
            if warm.bound.is_finite() || cold.bound.is_finite() {
                assert!(
                    (warm.bound - cold.bound).abs() <= 1e-9 * cold.bound.abs().max(1.0),
                    "warm {} vs cold {}",
                    warm.bound,
                    cold.bound
                );
            } else {
                assert_eq!(warm.bound, cold.bound);
            }
        }
    }

    #[test]
    fn unbounded_relaxation_is_not_reported_optimal() {
        // minimize −x with x free: unbounded; the search must not claim a result.
        let p = Problem::new(1, 1).g(vec![-1.0]).c(vec![-1.0]);
        let r = p.solve(&MiqpOptions::default()).unwrap();
        assert!(
            matches!(r.status, MiqpStatus::Unknown | MiqpStatus::Feasible),
            "{r:?}"
        );
        assert_eq!(r.bound, f64::NEG_INFINITY);
    }
}
