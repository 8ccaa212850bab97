//! The branch-and-bound search over the binaries.
//!
//! Best-bound node selection with depth-first dives (by default), propagation of the
//! binaries' linear constraints at every node (so relaxations need not), a start incumbent
//! from the user or a greedy heuristic, pruning by absolute and relative gap, and a
//! deterministic node limit next to the time limit. All choices break ties by index or by
//! node creation order, so a run is reproducible.
//!
//! Per node the driver does O(m) work (copying the fixings array of the children, picking
//! the branching variable) plus the propagation of the constraints that contain a newly
//! fixed binary; it never builds anything quadratic in m.

use super::error::MiqpError;
use super::problem::{BinaryLinear, Sense};
use super::relaxation::{BinaryModel, Candidate, Fixing, NodeOutcome, NodeView, Relaxation};
use super::result::{MiqpResult, MiqpStatus, NodeStat, relative_gap};
use super::settings::{BranchRule, NodeSelection, Settings};
use crate::clock::Deadline;
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// Slack on binary-constraint right-hand sides: coefficients are user floats, and a
/// constraint like Σ 0.1·z ≤ 0.3 must accept three ones despite round-off.
const BINARY_FEAS_TOL: f64 = 1e-9;

/// A node waiting to be solved.
struct OpenNode<S> {
    id: u64,
    parent: Option<u64>,
    depth: u32,
    bound: f64,
    fixings: Vec<Fixing>,
    branched: Option<(usize, Fixing)>,
    state: Option<S>,
}

/// Heap entry: lowest bound first, then lowest id (creation order).
struct HeapKey {
    bound: f64,
    id: u64,
    slot: usize,
}

impl PartialEq for HeapKey {
    fn eq(&self, o: &Self) -> bool {
        self.cmp(o) == Ordering::Equal
    }
}
impl Eq for HeapKey {}
impl PartialOrd for HeapKey {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for HeapKey {
    fn cmp(&self, o: &Self) -> Ordering {
        // BinaryHeap is a max-heap: reverse so the smallest (bound, id) comes out first.
        o.bound.total_cmp(&self.bound).then(o.id.cmp(&self.id))
    }
}

/// Constraint propagation over the binaries' linear constraints.
struct Propagator<'a> {
    cons: &'a [BinaryLinear],
    /// For each binary, the constraints that contain it.
    of_var: Vec<Vec<usize>>,
}

impl<'a> Propagator<'a> {
    fn new(m: usize, cons: &'a [BinaryLinear]) -> Self {
        let mut of_var = vec![Vec::new(); m];
        for (ci, c) in cons.iter().enumerate() {
            for &k in &c.z {
                if let Some(list) = of_var.get_mut(k)
                    && list.last() != Some(&ci)
                {
                    list.push(ci);
                }
            }
        }
        Self { cons, of_var }
    }

    /// Propagates the constraints touched by `changed` (and then by what they fix) to a
    /// fixpoint. Returns false when some constraint cannot be satisfied.
    fn propagate(&self, fix: &mut [Fixing], changed: &[usize]) -> bool {
        let mut queue: Vec<usize> = Vec::new();
        let mut queued = Vec::new();
        for &k in changed {
            if let Some(list) = self.of_var.get(k) {
                queue.extend_from_slice(list);
            }
        }
        queue.sort_unstable();
        queue.dedup();
        queue.reverse();
        queued.extend(queue.iter().copied());
        while let Some(ci) = queue.pop() {
            if let Some(p) = queued.iter().position(|&q| q == ci) {
                queued.swap_remove(p);
            }
            let Some(c) = self.cons.get(ci) else { continue };
            let mut newly = Vec::new();
            if !propagate_one(c, fix, &mut newly) {
                return false;
            }
            for k in newly {
                for &cj in &self.of_var[k] {
                    if cj != ci && !queued.contains(&cj) {
                        queued.push(cj);
                        queue.push(cj);
                    }
                }
            }
        }
        true
    }

    /// Propagates every constraint (at the root).
    fn propagate_all(&self, fix: &mut [Fixing]) -> bool {
        let all: Vec<usize> = (0..fix.len()).collect();
        // Constraints without members still need a check (e.g. 0 ≤ -1).
        for c in self.cons {
            if c.z.is_empty() && !propagate_one(c, fix, &mut Vec::new()) {
                return false;
            }
        }
        self.propagate(fix, &all)
    }

    /// Whether a complete assignment satisfies every constraint.
    fn satisfied(&self, z: &[bool]) -> bool {
        self.cons.iter().all(|c| {
            let lhs: f64 =
                c.z.iter()
                    .enumerate()
                    .map(|(i, &k)| {
                        if z.get(k).copied().unwrap_or(false) {
                            c.coef_at(i)
                        } else {
                            0.0
                        }
                    })
                    .sum();
            match c.sense {
                Sense::Le => lhs <= c.b + BINARY_FEAS_TOL,
                Sense::Eq => (lhs - c.b).abs() <= BINARY_FEAS_TOL,
            }
        })
    }
}

/// Bound propagation on one constraint; pushes newly fixed binaries to `newly`.
fn propagate_one(c: &BinaryLinear, fix: &mut [Fixing], newly: &mut Vec<usize>) -> bool {
    // lhs ranges over [lo, hi] given the current fixings.
    let (mut lo, mut hi) = (0.0, 0.0);
    for (i, &k) in c.z.iter().enumerate() {
        let a = c.coef_at(i);
        match fix.get(k).copied().unwrap_or(Fixing::Zero) {
            Fixing::One => {
                lo += a;
                hi += a;
            }
            Fixing::Zero => {}
            Fixing::Free => {
                if a < 0.0 {
                    lo += a;
                } else {
                    hi += a;
                }
            }
        }
    }
    let tol = BINARY_FEAS_TOL;
    if lo > c.b + tol {
        return false;
    }
    let eq = c.sense == Sense::Eq;
    if eq && hi < c.b - tol {
        return false;
    }
    for (i, &k) in c.z.iter().enumerate() {
        if fix.get(k).copied() != Some(Fixing::Free) {
            continue;
        }
        let a = c.coef_at(i);
        // Setting k against its contribution to `lo` raises lo by |a|: forbidden if > b.
        let forced = if lo + a.abs() > c.b + tol {
            Some(if a > 0.0 { Fixing::Zero } else { Fixing::One })
        } else if eq && hi - a.abs() < c.b - tol {
            Some(if a > 0.0 { Fixing::One } else { Fixing::Zero })
        } else {
            None
        };
        if let Some(f) = forced
            && a != 0.0
        {
            fix[k] = f;
            // Keep lo/hi current for the remaining members.
            if a > 0.0 {
                if f == Fixing::One {
                    lo += a;
                } else {
                    hi -= a;
                }
            } else if f == Fixing::One {
                hi += a;
            } else {
                lo -= a;
            }
            newly.push(k);
        }
    }
    if lo > c.b + tol || (eq && hi < c.b - tol) {
        return false;
    }
    true
}

/// Pseudocost bookkeeping: average bound gain per branching direction.
struct Pseudo {
    up_sum: Vec<f64>,
    up_n: Vec<u32>,
    down_sum: Vec<f64>,
    down_n: Vec<u32>,
}

impl Pseudo {
    fn new(m: usize) -> Self {
        Self {
            up_sum: vec![0.0; m],
            up_n: vec![0; m],
            down_sum: vec![0.0; m],
            down_n: vec![0; m],
        }
    }

    fn record(&mut self, var: usize, fix: Fixing, gain: f64) {
        if !gain.is_finite() || var >= self.up_sum.len() {
            return;
        }
        let g = gain.max(0.0);
        if fix == Fixing::One {
            self.up_sum[var] += g;
            self.up_n[var] += 1;
        } else {
            self.down_sum[var] += g;
            self.down_n[var] += 1;
        }
    }

    fn score(&self, var: usize, c: f64) -> f64 {
        let est = c.abs();
        let up = if self.up_n[var] > 0 {
            self.up_sum[var] / f64::from(self.up_n[var])
        } else {
            est
        };
        let down = if self.down_n[var] > 0 {
            self.down_sum[var] / f64::from(self.down_n[var])
        } else {
            est
        };
        up.max(1e-12) * down.max(1e-12)
    }
}

/// The incumbent and the cutoff it implies.
struct Incumbent {
    best: Option<Candidate>,
}

impl Incumbent {
    fn value(&self) -> f64 {
        self.best.as_ref().map_or(f64::INFINITY, |c| c.objective)
    }

    fn cutoff(&self, s: &Settings) -> f64 {
        let v = self.value();
        if v.is_finite() {
            v - s.gap_abs.max(s.gap_rel * v.abs())
        } else {
            f64::INFINITY
        }
    }

    /// Takes `cand` if it is valid and strictly better (ties keep the earlier one).
    fn offer(&mut self, cand: Candidate, m: usize, prop: &Propagator<'_>) -> bool {
        if cand.z.len() != m || !cand.objective.is_finite() || !prop.satisfied(&cand.z) {
            return false;
        }
        if cand.objective < self.value() {
            self.best = Some(cand);
            true
        } else {
            false
        }
    }
}

/// Solves the MIQP given by `model` (binaries) and `relax` (node bounds) by branch and bound.
///
/// `start` is an optional full assignment of the binaries to try as the first incumbent
/// (evaluated with [`Relaxation::complete`]; ignored when infeasible).
///
/// # Errors
/// [`MiqpError`] for an inconsistent `model`, a `start` of the wrong length, or bad settings.
/// Infeasibility and limits are statuses in the result.
pub fn solve_with<R: Relaxation>(
    model: &BinaryModel,
    relax: &mut R,
    settings: &Settings,
    start: Option<&[bool]>,
) -> Result<MiqpResult, MiqpError> {
    model.validate()?;
    settings.validate()?;
    if let Some(z) = start
        && z.len() != model.m
    {
        return Err(MiqpError::DimensionMismatch {
            what: "start".into(),
            expected: model.m,
            found: z.len(),
        });
    }
    let clock = Deadline::new(settings.time_limit_s);
    let expired = || clock.expired() || settings.deadline.is_some_and(|d| d.expired());
    let m = model.m;
    let prop = Propagator::new(m, &model.constraints);
    let mut inc = Incumbent { best: None };
    let mut stats: Vec<NodeStat> = Vec::new();

    let mut root_fix = vec![Fixing::Free; m];
    let root_ok = prop.propagate_all(&mut root_fix);

    // Start incumbents: the user's, then the greedy improvement.
    if root_ok {
        if let Some(z) = start
            && let Some(c) = relax.complete(z)
        {
            inc.offer(c, m, &prop);
        }
        if settings.greedy_start {
            greedy(model, relax, settings, &prop, &root_fix, &mut inc, &expired);
        }
    }

    let mut nodes: u64 = 0;
    let mut unresolved: u64 = 0;
    let mut lost_bound = f64::INFINITY; // min bound over nodes we could not resolve
    let mut pseudo = Pseudo::new(m);
    let mut slots: Vec<Option<OpenNode<R::State>>> = Vec::new();
    let mut free_slots: Vec<usize> = Vec::new();
    let mut heap: BinaryHeap<HeapKey> = BinaryHeap::new();
    let mut stack: Vec<usize> = Vec::new(); // depth-first order
    let mut next_id: u64 = 1;
    let mut dive: Option<OpenNode<R::State>> = None;
    let mut stop: Option<MiqpStatus> = None;

    let store = |node: OpenNode<R::State>,
                 slots: &mut Vec<Option<OpenNode<R::State>>>,
                 free_slots: &mut Vec<usize>,
                 heap: &mut BinaryHeap<HeapKey>,
                 stack: &mut Vec<usize>| {
        let (bound, id) = (node.bound, node.id);
        let slot = match free_slots.pop() {
            Some(s) => {
                slots[s] = Some(node);
                s
            }
            None => {
                slots.push(Some(node));
                slots.len() - 1
            }
        };
        if settings.node_selection == NodeSelection::DepthFirst {
            stack.push(slot);
        } else {
            heap.push(HeapKey { bound, id, slot });
        }
    };

    if root_ok {
        dive = Some(OpenNode {
            id: 0,
            parent: None,
            depth: 0,
            bound: f64::NEG_INFINITY,
            fixings: root_fix,
            branched: None,
            state: None,
        });
    }

    loop {
        let node = match dive.take() {
            Some(n) => n,
            None => {
                let slot = if settings.node_selection == NodeSelection::DepthFirst {
                    stack.pop()
                } else {
                    heap.pop().map(|k| k.slot)
                };
                let Some(slot) = slot else { break };
                let Some(n) = slots.get_mut(slot).and_then(Option::take) else {
                    continue;
                };
                free_slots.push(slot);
                n
            }
        };
        if node.bound >= inc.cutoff(settings) {
            continue; // pruned by a newer incumbent
        }
        if settings.node_limit.is_some_and(|l| nodes >= l) {
            stop = Some(MiqpStatus::NodeLimit);
        } else if expired() {
            stop = Some(MiqpStatus::TimeLimit);
        }
        if stop.is_some() {
            store(node, &mut slots, &mut free_slots, &mut heap, &mut stack);
            break;
        }
        nodes += 1;
        let view = NodeView {
            id: node.id,
            depth: node.depth,
            fixings: &node.fixings,
            parent_bound: node.bound,
            branched: node.branched,
            cutoff: inc.cutoff(settings),
        };
        // The parent's state is passed by reference; children get the new state.
        let outcome = relax.solve_node(&view, node.state.as_ref());
        let mut record = |outcome: &'static str, bound: f64, inc: &Incumbent| {
            if settings.record_nodes {
                stats.push(NodeStat {
                    id: node.id,
                    parent: node.parent,
                    depth: node.depth,
                    bound,
                    outcome,
                    incumbent: inc.value(),
                    global_bound: f64::NAN,
                    time_ms: clock.elapsed_ms(),
                });
            }
        };
        let mut node_unresolved = false;
        let (bound, mut fixings, hint, scores, state, leaf_known) = match outcome {
            NodeOutcome::Infeasible => {
                if let Some((v, f)) = node.branched {
                    pseudo.record(v, f, inc.value() - node.bound);
                }
                record("infeasible", f64::INFINITY, &inc);
                continue;
            }
            NodeOutcome::Unresolved => {
                unresolved += 1;
                node_unresolved = true;
                record("unresolved", node.bound, &inc);
                (node.bound, node.fixings, None, Vec::new(), None, false)
            }
            NodeOutcome::Bounded(b) => {
                // A returned solution that matches the node's fixings everywhere settles a leaf.
                let leaf_known = b.solution.as_ref().is_some_and(|c| {
                    c.z.len() == m
                        && node
                            .fixings
                            .iter()
                            .zip(&c.z)
                            .all(|(f, &v)| *f == Fixing::from_bool(v))
                });
                if let Some(c) = b.solution {
                    inc.offer(c, m, &prop);
                }
                let bound = if b.bound.is_nan() {
                    node.bound
                } else {
                    b.bound.max(node.bound)
                };
                if let Some((v, f)) = node.branched
                    && node.bound.is_finite()
                {
                    pseudo.record(v, f, bound - node.bound);
                }
                let mut fixings = node.fixings;
                let mut changed = Vec::new();
                let mut conflict = false;
                for (k, val) in b.fixings {
                    let f = Fixing::from_bool(val);
                    match fixings.get(k).copied() {
                        Some(Fixing::Free) => {
                            fixings[k] = f;
                            changed.push(k);
                        }
                        Some(old) if old != f => conflict = true,
                        _ => {}
                    }
                }
                if conflict || !prop.propagate(&mut fixings, &changed) {
                    record("infeasible", f64::INFINITY, &inc);
                    continue;
                }
                let pruned = bound >= inc.cutoff(settings);
                record(if pruned { "pruned" } else { "bounded" }, bound, &inc);
                if pruned {
                    continue;
                }
                (bound, fixings, b.branch, b.scores, b.state, leaf_known)
            }
        };
        // Branch.
        let Some((var, one_first)) =
            pick_branch(settings.branching, model, &fixings, hint, &scores, &pseudo)
        else {
            // Every binary fixed: the completion is determined.
            if leaf_known {
                continue;
            }
            let z: Vec<bool> = fixings.iter().map(|&f| f == Fixing::One).collect();
            match relax.complete(&z) {
                Some(c) => {
                    inc.offer(c, m, &prop);
                }
                // A leaf whose relaxation was unresolved and that cannot be completed: we
                // do not know whether it is infeasible, so its bound stays in the answer.
                None if node_unresolved => {
                    lost_bound = lost_bound.min(bound);
                }
                None => {}
            }
            continue;
        };
        let order = if one_first {
            [Fixing::One, Fixing::Zero]
        } else {
            [Fixing::Zero, Fixing::One]
        };
        let mut children = Vec::with_capacity(2);
        for f in order {
            let mut fx = fixings.clone();
            fx[var] = f;
            if !prop.propagate(&mut fx, &[var]) {
                continue;
            }
            children.push(OpenNode {
                id: next_id,
                parent: Some(node.id),
                depth: node.depth + 1,
                bound,
                fixings: fx,
                branched: Some((var, f)),
                state: state.clone(),
            });
            next_id += 1;
        }
        fixings.clear();
        let mut it = children.into_iter();
        if settings.node_selection == NodeSelection::BestBoundDive {
            dive = it.next();
            for c in it {
                store(c, &mut slots, &mut free_slots, &mut heap, &mut stack);
            }
        } else {
            // Depth first pops the last pushed: push the preferred child last.
            let mut v: Vec<_> = it.collect();
            if settings.node_selection == NodeSelection::DepthFirst {
                v.reverse();
            }
            for c in v {
                store(c, &mut slots, &mut free_slots, &mut heap, &mut stack);
            }
        }
    }

    // The proven bound: the incumbent, open nodes, and nodes we could not resolve.
    let mut bound = inc.value().min(lost_bound);
    for n in slots.iter().flatten() {
        bound = bound.min(n.bound);
    }
    if let Some(n) = &dive {
        bound = bound.min(n.bound);
    }
    let has = inc.best.is_some();
    let status = match stop {
        Some(s) => s,
        // +∞ = no unresolved leaf; −∞ (an unbounded relaxation) is unresolved too.
        None if lost_bound < f64::INFINITY => {
            if has {
                MiqpStatus::Feasible
            } else {
                MiqpStatus::Unknown
            }
        }
        None if has => MiqpStatus::Optimal,
        None => MiqpStatus::Infeasible,
    };
    let (objective, x, z) = match inc.best {
        Some(c) => (c.objective, c.x, c.z),
        None => (f64::INFINITY, Vec::new(), Vec::new()),
    };
    if status == MiqpStatus::Optimal {
        // Pruning within tolerance: the bound may be slightly below the incumbent.
        bound = bound.min(objective);
    }
    let mut node_stats = stats;
    // Global bound per node is only known at the end for pruned trees; report the final one.
    for s in &mut node_stats {
        s.global_bound = bound;
    }
    Ok(MiqpResult {
        status,
        objective,
        bound,
        gap: relative_gap(objective, bound),
        x,
        z,
        nodes,
        time_ms: clock.elapsed_ms(),
        unresolved_nodes: unresolved,
        node_stats,
    })
}

impl super::problem::Problem {
    /// Solves the MIQP with the reference dense-QP relaxation.
    ///
    /// # Examples
    /// Two binaries, each switching on a constraint that pulls x away from its target 1;
    /// at most one may be on.
    /// ```
    /// use symcore::miqp::{MiqpStatus, Problem, Sense, Settings};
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
    /// let r = p.solve(&Settings::default()).unwrap();
    /// assert_eq!(r.status, MiqpStatus::Optimal);
    /// // z₀ = 1: 0.25 − 0.6 = −0.35 beats z₁ = 1: 1 − 0.9 = 0.1 and nothing: 0.
    /// assert_eq!(r.z, vec![true, false]);
    /// assert!((r.objective + 0.35).abs() < 1e-12);
    /// assert!((r.x[0] - 0.5).abs() < 1e-12);
    /// assert!(r.gap <= 1e-9);
    /// ```
    ///
    /// # Errors
    /// Invalid problem data or settings ([`MiqpError`]); infeasibility and limits are statuses.
    pub fn solve(&self, settings: &Settings) -> Result<MiqpResult, MiqpError> {
        self.solve_from(settings, None)
    }

    /// Like [`Self::solve`], trying the binaries `start` first as an incumbent.
    ///
    /// # Errors
    /// As [`Self::solve`], plus a `start` of the wrong length.
    pub fn solve_from(
        &self,
        settings: &Settings,
        start: Option<&[bool]>,
    ) -> Result<MiqpResult, MiqpError> {
        settings.validate()?;
        let mut relax = super::relaxation::DenseRelaxation::new(self, &settings.qp)?;
        let model = self.binary_model();
        solve_with(&model, &mut relax, settings, start)
    }
}

/// The branching variable and whether to explore `z = 1` first; `None` if all are fixed.
fn pick_branch(
    rule: BranchRule,
    model: &BinaryModel,
    fix: &[Fixing],
    hint: Option<super::BranchHint>,
    scores: &[f64],
    pseudo: &Pseudo,
) -> Option<(usize, bool)> {
    let free = || {
        fix.iter()
            .enumerate()
            .filter(|(_, f)| **f == Fixing::Free)
            .map(|(k, _)| k)
    };
    free().next()?;
    let c = |k: usize| model.c.get(k).copied().unwrap_or(0.0);
    // Argmax of a score over free binaries, ties by lowest index.
    let argmax = |score: &dyn Fn(usize) -> f64| -> Option<usize> {
        let mut best: Option<(usize, f64)> = None;
        for k in free() {
            let s = score(k);
            if best.is_none_or(|(_, b)| s > b) {
                best = Some((k, s));
            }
        }
        best.map(|(k, _)| k)
    };
    let promising = || argmax(&|k| -c(k)).map(|k| (k, c(k) < 0.0));
    match rule {
        BranchRule::Oracle => {
            if let Some(h) = hint
                && fix.get(h.var) == Some(&Fixing::Free)
            {
                return Some((h.var, h.one_first));
            }
            if scores.len() == fix.len()
                && let Some(k) = argmax(&|k| {
                    let s = scores[k];
                    if s.is_nan() { f64::NEG_INFINITY } else { s }
                })
            {
                return Some((k, c(k) < 0.0));
            }
            promising()
        }
        BranchRule::MostPromising => promising(),
        BranchRule::MostFractional => {
            if scores.len() == fix.len()
                && let Some(k) = argmax(&|k| {
                    let s = scores[k];
                    if s.is_nan() { f64::NEG_INFINITY } else { s }
                })
                && scores[k] > 0.0
            {
                return Some((k, c(k) < 0.0));
            }
            promising()
        }
        BranchRule::Pseudocost => argmax(&|k| pseudo.score(k, c(k))).map(|k| (k, c(k) < 0.0)),
        BranchRule::FirstFree => free().next().map(|k| (k, c(k) < 0.0)),
    }
}

/// Greedy start: from the current incumbent (or all zeros), set binaries to 1 one at a time,
/// most negative cost first, keeping each change that improves the objective.
fn greedy<R: Relaxation>(
    model: &BinaryModel,
    relax: &mut R,
    settings: &Settings,
    prop: &Propagator<'_>,
    root_fix: &[Fixing],
    inc: &mut Incumbent,
    expired: &dyn Fn() -> bool,
) {
    let m = model.m;
    let mut evals = 0usize;
    let mut z: Vec<bool> = match &inc.best {
        Some(c) => c.z.clone(),
        None => root_fix.iter().map(|&f| f == Fixing::One).collect(),
    };
    let mut current = inc.value();
    if !current.is_finite() && prop.satisfied(&z) {
        evals += 1;
        if let Some(c) = relax.complete(&z) {
            current = c.objective;
            inc.offer(c, m, prop);
        }
    }
    if !current.is_finite() {
        return; // no feasible starting point for the greedy walk
    }
    let mut order: Vec<usize> = (0..m)
        .filter(|&k| model.c[k] < 0.0 && !z[k] && root_fix[k] == Fixing::Free)
        .collect();
    order.sort_by(|&a, &b| model.c[a].total_cmp(&model.c[b]).then(a.cmp(&b)));
    for k in order {
        if evals >= settings.greedy_max_evals || expired() {
            break;
        }
        z[k] = true;
        if !prop.satisfied(&z) {
            z[k] = false;
            continue;
        }
        evals += 1;
        match relax.complete(&z) {
            Some(c) if c.objective < current => {
                current = c.objective;
                inc.offer(c, m, prop);
            }
            _ => z[k] = false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::miqp::relaxation::NodeBound;

    /// A pure-binary oracle: objective cᵀz + q·(number of ones)², bound ignores constraints.
    struct Toy {
        c: Vec<f64>,
        q: f64,
    }

    impl Relaxation for Toy {
        type State = ();
        fn solve_node(&mut self, node: &NodeView<'_>, _: Option<&()>) -> NodeOutcome<()> {
            let ones = node.fixings.iter().filter(|f| **f == Fixing::One).count() as f64;
            let mut b = self.q * ones * ones;
            let mut all = true;
            for (k, f) in node.fixings.iter().enumerate() {
                match f {
                    Fixing::One => b += self.c[k],
                    Fixing::Free => {
                        all = false;
                        b += self.c[k].min(0.0);
                    }
                    Fixing::Zero => {}
                }
            }
            let mut nb = NodeBound::new(b);
            if all {
                nb.solution = Some(Candidate {
                    z: node.fixings.iter().map(|f| *f == Fixing::One).collect(),
                    x: Vec::new(),
                    objective: b,
                });
            }
            NodeOutcome::Bounded(nb)
        }
    }

    fn lcg(s: &mut u64) -> f64 {
        *s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((*s >> 11) as f64) / ((1u64 << 53) as f64)
    }

    #[test]
    fn toy_oracle_matches_enumeration() {
        for seed in 0..200u64 {
            let mut s = seed + 1;
            let m = 1 + (seed as usize % 9);
            let c: Vec<f64> = (0..m).map(|_| lcg(&mut s) * 4.0 - 3.0).collect();
            let q = lcg(&mut s) * 0.5;
            let mut cons = Vec::new();
            for _ in 0..(seed % 4) {
                let z: Vec<usize> = (0..m).filter(|_| lcg(&mut s) < 0.5).collect();
                let sense = if lcg(&mut s) < 0.2 {
                    Sense::Eq
                } else {
                    Sense::Le
                };
                cons.push(BinaryLinear {
                    z,
                    coef: Vec::new(),
                    sense,
                    b: 1.0,
                });
            }
            let model = BinaryModel {
                m,
                c: c.clone(),
                constraints: cons,
            };
            let prop = Propagator::new(m, &model.constraints);
            let mut best = f64::INFINITY;
            for mask in 0u32..(1 << m) {
                let z: Vec<bool> = (0..m).map(|k| mask >> k & 1 == 1).collect();
                if prop.satisfied(&z) {
                    let ones = z.iter().filter(|&&b| b).count() as f64;
                    let v: f64 = q * ones * ones
                        + z.iter()
                            .zip(&c)
                            .map(|(&b, c)| if b { *c } else { 0.0 })
                            .sum::<f64>();
                    best = best.min(v);
                }
            }
            for rule in [
                BranchRule::Oracle,
                BranchRule::Pseudocost,
                BranchRule::FirstFree,
            ] {
                for sel in [
                    NodeSelection::BestBoundDive,
                    NodeSelection::BestBound,
                    NodeSelection::DepthFirst,
                ] {
                    let st = Settings {
                        branching: rule,
                        node_selection: sel,
                        ..Settings::default()
                    };
                    let r = solve_with(&model, &mut Toy { c: c.clone(), q }, &st, None).unwrap();
                    if best.is_finite() {
                        assert_eq!(r.status, MiqpStatus::Optimal, "seed {seed}");
                        assert!((r.objective - best).abs() < 1e-9, "seed {seed}");
                        assert!(prop.satisfied(&r.z));
                    } else {
                        assert_eq!(r.status, MiqpStatus::Infeasible, "seed {seed}");
                    }
                }
            }
        }
    }

    #[test]
    fn propagation_fixes_the_rest_of_an_at_most_one_set() {
        let cons = vec![BinaryLinear::at_most_one(vec![0, 1, 2])];
        let p = Propagator::new(4, &cons);
        let mut f = vec![Fixing::Free; 4];
        f[1] = Fixing::One;
        assert!(p.propagate(&mut f, &[1]));
        assert_eq!(
            f,
            vec![Fixing::Zero, Fixing::One, Fixing::Zero, Fixing::Free]
        );
        f[0] = Fixing::One;
        assert!(!p.propagate(&mut f, &[0]));
    }
}
