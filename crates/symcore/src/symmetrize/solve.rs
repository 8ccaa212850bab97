//! Exact solution of one axis's MIQP (Eq. 8) by depth-first branch-and-bound over the
//! candidate pairs, with the closed-form node energies and bounds of [`super::oracle`].
//!
//! Search: at a node the bound is computed; the node is closed when the bound reaches the
//! incumbent (minus the gap tolerance) or when no open pair can still gain (then the bound
//! *is* the node's own selection value). Otherwise the open pair with the largest regret
//! (optimistic gain over its edges' best alternatives, see
//! [`NodeBound::branch`](super::oracle::NodeBound::branch)) is branched on, `z = 1` first (a
//! greedy dive, so good incumbents come early), then
//! `z = 0` in the same frame. A greedy-by-marginal-gain start with 1-swap local search gives
//! the first incumbent.

use super::hypotheses::Problem;
use super::oracle::{CandState, Oracle};
use crate::clock::Deadline;
use serde::Serialize;

/// How a solve ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SolveStatus {
    /// Proven optimal within the gap tolerances.
    Optimal,
    /// A feasible selection with a gap (not used by the exact search; kept for callers).
    Feasible,
    /// The time limit stopped the search; the result is the best found, with a bound.
    TimeLimit,
    /// The node limit stopped the search; the result is the best found, with a bound.
    NodeLimit,
    /// The search proved that no selection has an Eq. 8 value below
    /// [`SolveLimits::cutoff`] (within the gap tolerance): the result is the best found (at
    /// or above the cutoff) and the bound is proven.
    Pruned,
}

/// Limits and tolerances of one solve.
#[derive(Clone, Copy, Debug)]
pub struct SolveLimits {
    /// Stop after this many nodes (deterministic).
    pub node_limit: u64,
    /// Wall-clock limit shared with the caller.
    pub deadline: Deadline,
    /// Absolute gap at which a node is closed.
    pub abs_gap: f64,
    /// Relative gap at which a node is closed.
    pub rel_gap: f64,
    /// Objective cutoff (default +∞: off): only selections with an Eq. 8 value below it are
    /// wanted, so it is the initial incumbent value when the start heuristic finds nothing
    /// better; a search that finds nothing below it ends [`SolveStatus::Pruned`]. The sweep
    /// derives it from the best key found at another angle.
    pub cutoff: f64,
}

impl Default for SolveLimits {
    fn default() -> Self {
        Self {
            node_limit: 10_000_000,
            deadline: Deadline::unlimited(),
            abs_gap: 1e-9,
            rel_gap: 1e-10,
            cutoff: f64::INFINITY,
        }
    }
}

/// The optimum (or best found) of one axis.
#[derive(Clone, Debug)]
pub struct Solution {
    /// Selected candidate ids (ascending).
    pub selected: Vec<usize>,
    /// Eq. 8 value.
    pub objective: f64,
    /// Deformation energy `E_d`.
    pub deformation: f64,
    /// Proven lower bound on the optimum.
    pub bound: f64,
    /// Status.
    pub status: SolveStatus,
    /// Branch-and-bound nodes.
    pub nodes: u64,
    /// Optimal frame x of every vertex for `selected`.
    pub x: Vec<f64>,
    /// Optimal frame y of every vertex for `selected`.
    pub y: Vec<f64>,
}

struct Search<'a> {
    o: Oracle<'a>,
    limits: SolveLimits,
    nodes: u64,
    inc_val: f64,
    inc_sel: Vec<usize>,
    open_bound: f64,
    stop: Option<SolveStatus>,
}

impl Search<'_> {
    fn tol(&self) -> f64 {
        self.limits
            .abs_gap
            .max(self.limits.rel_gap * self.inc_val.abs())
    }

    fn offer(&mut self) {
        let v = self.o.value();
        if v < self.inc_val {
            self.inc_val = v;
            self.inc_sel = self.o.selection();
        }
    }

    fn node(&mut self) {
        let mut zeroed = Vec::new();
        loop {
            self.nodes += 1;
            let nb = self.o.bound();
            self.offer();
            if nb.bound >= self.inc_val - self.tol() {
                break;
            }
            let Some(p) = nb.branch else { break };
            if self.nodes >= self.limits.node_limit {
                self.stop.get_or_insert(SolveStatus::NodeLimit);
            } else if self.nodes & 63 == 0 && self.limits.deadline.expired() {
                self.stop.get_or_insert(SolveStatus::TimeLimit);
            }
            if self.stop.is_some() {
                self.open_bound = self.open_bound.min(nb.bound);
                break;
            }
            let mark = self.o.mark();
            self.o.select(p);
            self.node();
            self.o.deselect(p, mark);
            if self.stop.is_some() {
                self.open_bound = self.open_bound.min(nb.bound);
                break;
            }
            self.o.state[p] = CandState::Zero;
            zeroed.push(p);
        }
        for p in zeroed {
            self.o.state[p] = CandState::Free;
        }
    }
}

/// Greedy by exact marginal gain `λ − ΔE_d`, then 1-swap local search (add one pair,
/// dropping the selected pairs it conflicts with, if that lowers Eq. 8), on `o` in place.
pub fn greedy(o: &mut Oracle<'_>, max_rounds: usize) {
    let lambda = o.problem.lambda;
    let k = o.problem.candidates.len();
    loop {
        let mut best: Option<(f64, usize)> = None;
        for p in 0..k {
            if !o.is_open(p) {
                continue;
            }
            let gain = lambda - o.marginal(p);
            if gain > 1e-12 && best.is_none_or(|(g, _)| gain > g) {
                best = Some((gain, p));
            }
        }
        match best {
            Some((_, p)) => o.select(p),
            None => break,
        }
    }
    // Local search: try each unselected candidate with its conflicts removed, then refill.
    for _ in 0..max_rounds {
        let base = o.value();
        let mut improved = false;
        for p in 0..k {
            if o.state[p] != CandState::Free {
                continue;
            }
            let c = o.problem.candidates[p];
            let sel = o.selection();
            let conflicts: Vec<usize> = sel
                .iter()
                .copied()
                .filter(|&q| {
                    let d = o.problem.candidates[q].edges;
                    d.iter().any(|e| c.edges.contains(e))
                })
                .collect();
            if conflicts.is_empty() {
                continue;
            }
            let keep: Vec<usize> = sel.into_iter().filter(|q| !conflicts.contains(q)).collect();
            let mut trial = Oracle::new(o.problem);
            for &q in &keep {
                trial.select(q);
            }
            trial.select(p);
            // Refill greedily.
            loop {
                let mut best: Option<(f64, usize)> = None;
                for q in 0..k {
                    if !trial.is_open(q) {
                        continue;
                    }
                    let gain = lambda - trial.marginal(q);
                    if gain > 1e-12 && best.is_none_or(|(g, _)| gain > g) {
                        best = Some((gain, q));
                    }
                }
                match best {
                    Some((_, q)) => trial.select(q),
                    None => break,
                }
            }
            if trial.value() < base - 1e-9 * base.abs().max(1.0) {
                *o = trial;
                improved = true;
                break;
            }
        }
        if !improved {
            break;
        }
    }
}

/// Solves one axis's problem to proven optimality (or until a limit).
///
/// # Examples
/// ```
/// use glam::DVec2;
/// use symcore::symmetrize::hypotheses::{build_problem, RingLayout};
/// use symcore::symmetrize::solve::{solve, SolveLimits, SolveStatus};
/// use symcore::shape::Shape;
/// // A slightly uneven rectangle straddling the axis x = 0.
/// let s = Shape::polygon(vec![
///     DVec2::new(-1.0, -1.0), DVec2::new(1.1, -1.0), DVec2::new(1.0, 1.0), DVec2::new(-1.0, 1.0),
/// ]);
/// let pts: Vec<DVec2> = s.vertices().collect();
/// let pr = build_problem(&RingLayout::of(&s), &pts, 300.0, None);
/// let sol = solve(&pr, &SolveLimits::default());
/// assert_eq!(sol.status, SolveStatus::Optimal);
/// // The bottom and top edges pair with themselves? No: pairs join two different edges, so the
/// // left and right sides pair up and the horizontal edges pair with each other.
/// assert!(sol.selected.len() >= 1);
/// assert!(sol.bound <= sol.objective + 1e-9);
/// ```
pub fn solve(problem: &Problem, limits: &SolveLimits) -> Solution {
    let mut start = Oracle::new(problem);
    // Local search re-solves from scratch per trial: only worth it on small problems.
    let rounds = if problem.candidates.len() <= 200 {
        3
    } else {
        0
    };
    greedy(&mut start, rounds);
    let inc_sel = start.selection();
    let inc_val = start.value();
    let mut s = Search {
        o: Oracle::new(problem),
        limits: *limits,
        nodes: 0,
        inc_val: inc_val.min(limits.cutoff),
        inc_sel,
        open_bound: f64::INFINITY,
        stop: None,
    };
    s.node();
    let mut fin = Oracle::new(problem);
    for &p in &s.inc_sel {
        fin.select(p);
    }
    let (x, y) = fin.positions();
    let deformation = fin.energy();
    let objective = fin.value();
    // Nothing below the cutoff: every closed node's bound is at least `cutoff − tol`.
    let cut = s.inc_val >= limits.cutoff;
    let floor = if cut {
        (limits.cutoff - s.tol()).min(objective)
    } else {
        objective
    };
    let (bound, status) = match s.stop {
        None if cut => (floor, SolveStatus::Pruned),
        None => (objective, SolveStatus::Optimal),
        Some(st) => (s.open_bound.min(floor), st),
    };
    Solution {
        selected: s.inc_sel,
        objective,
        deformation,
        bound,
        status,
        nodes: s.nodes,
        x,
        y,
    }
}
