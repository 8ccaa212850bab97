//! Exact solution of one axis's MIQP (Eq. 8) by branch-and-bound over the candidate pairs,
//! with the closed-form node energies and bounds of [`super::oracle`].
//!
//! Search: at a node the bound is computed; the node is closed when the bound reaches the
//! incumbent (minus the gap tolerance) or when no open pair can still gain (then the bound
//! *is* the node's own selection value). Otherwise the open pair with the largest regret
//! (optimistic gain over its edges' best alternatives, see
//! [`NodeBound::branch`](super::oracle::NodeBound::branch)) is branched on, `z = 1` first.
//! A greedy-by-marginal-gain start with 1-swap local search gives the first incumbent.
//!
//! Node order: best-first with depth-first dives. The open node of least bound (ties: the
//! one queued first, so the order is deterministic) is restored (its selected and excluded
//! pairs replayed on the root state) and searched depth-first until the dive has closed a
//! node and spent `DIVE_NODES` (64) nodes (the root's dive: `FIRST_DIVE_NODES`, 1000, so a
//! small search stays plain depth-first); then the dive's unexplored children are queued with
//! their parent's bound. So under a node or time limit the reported bound is the least bound
//! over the open nodes, not the root's. The queue is memory-bounded (past
//! `OPEN_WORDS_CAP` (2²³) stored ids, dives run to the end, i.e. plain depth-first search).
//! Independent groups (below) are searched depth-first (measured better than best-first).
//!
//! Two exact reductions per node (see [`super::oracle`]): pairs whose reduced cost shows they
//! cannot lead below the cutoff are excluded in the subtree (up to three rounds of fixing and
//! re-bounding), and when the open pairs split into independent groups, each group is solved
//! by its own search with the cutoff the others leave (their exact changes once solved, their
//! optimistic `−relief` before); a group with nothing below its cutoff closes the node.

use super::hypotheses::Problem;
use super::oracle::{CandState, Oracle};
use crate::clock::Deadline;
use serde::Serialize;
use std::cmp::Ordering;
use std::collections::BinaryHeap;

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

/// Rounds of reduced-cost fixing and re-bounding per node.
const FIX_ROUNDS: usize = 3;

/// Nodes of one depth-first dive, after its first closed node, before the search returns
/// to the open node of least bound.
const DIVE_NODES: u64 = 64;

/// Nodes of the root's dive, after its first closed node: a search this small stays plain
/// depth-first (best-first restarts cost nodes when the incumbent is found deep in the first
/// dive); larger searches turn best-first after it.
const FIRST_DIVE_NODES: u64 = 1000;

/// Memory cap of the open-node queue, in stored candidate ids: past it, dives run to the end.
const OPEN_WORDS_CAP: usize = 1 << 23;

/// An open node of the best-first queue: the candidates selected and excluded on its path,
/// and a lower bound on its completions (its parent's bound).
struct OpenNode {
    bound: f64,
    seq: u64,
    ones: Vec<u32>,
    zeros: Vec<u32>,
}

impl PartialEq for OpenNode {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for OpenNode {}
impl PartialOrd for OpenNode {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for OpenNode {
    /// Reversed, so that the max-heap pops the least bound, ties by the older node.
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .bound
            .total_cmp(&self.bound)
            .then(other.seq.cmp(&self.seq))
    }
}

struct Search<'a> {
    o: Oracle<'a>,
    limits: SolveLimits,
    nodes: u64,
    stop: Option<SolveStatus>,
    /// The candidates selected on the way from the root to the current node.
    path: Vec<usize>,
    /// The candidates excluded on the way from the root (in exclusion order).
    zlog: Vec<usize>,
    /// The current dive suspends (pushing its open nodes) once `nodes` reaches this and
    /// it has closed a node (`plunged`).
    dive_end: u64,
    plunged: bool,
    /// The open nodes of the nested best-first searches (the innermost last), each with the
    /// lengths of `path` and `zlog` at its root.
    levels: Vec<Level>,
    /// Candidate ids stored in all queues.
    open_words: usize,
    /// Set once the queues reached [`OPEN_WORDS_CAP`]: from then on dives never suspend.
    capped: bool,
    seq: u64,
}

/// The queue of one best-first search, relative to its root.
struct Level {
    heap: BinaryHeap<OpenNode>,
    path0: usize,
    zlog0: usize,
}

/// What the search of one subproblem found.
struct Sub {
    /// The best completion below the cutoff: its Eq. 8 value (the other subproblems'
    /// candidates unselected) and the candidates it selects beyond the subproblem's root.
    best: Option<(f64, Vec<usize>)>,
    /// A lower bound on the subproblem's optimum, or on the cutoff (minus the tolerance)
    /// when the optimum is above it.
    lower: f64,
}

impl Search<'_> {
    fn tol(&self, cutoff: f64) -> f64 {
        self.limits.abs_gap.max(self.limits.rel_gap * cutoff.abs())
    }

    /// Whether the current dive is over.
    fn suspended(&self) -> bool {
        self.plunged && self.stop.is_none() && self.nodes >= self.dive_end
    }

    /// Queues the current state, with `extra` also selected, as an open node of bound
    /// `bound` of the innermost best-first search.
    fn push_open(&mut self, bound: f64, extra: Option<usize>) {
        let lv = self
            .levels
            .last_mut()
            .expect("a dive runs inside a best-first search");
        let mut ones: Vec<u32> = self.path[lv.path0..].iter().map(|&p| p as u32).collect();
        ones.extend(extra.map(|p| p as u32));
        let zeros: Vec<u32> = self.zlog[lv.zlog0..].iter().map(|&p| p as u32).collect();
        self.open_words += ones.len() + zeros.len() + 4;
        if self.open_words > OPEN_WORDS_CAP {
            self.capped = true;
        }
        self.seq += 1;
        lv.heap.push(OpenNode {
            bound,
            seq: self.seq,
            ones,
            zeros,
        });
    }

    /// Best-first search of the completions of the current state that select only
    /// candidates of `cands`, for one with Eq. 8 value below `cutoff`: the open node of least
    /// bound (ties: the older) is restored and searched depth-first by a dive of
    /// [`DIVE_NODES`] nodes after its first closed node; the dive's unexplored children are
    /// queued with their parent's bound. Under a limit, the lower bound is the least over
    /// the open nodes.
    fn best_first(&mut self, cands: &[usize], mut cutoff: f64, floor: f64) -> Sub {
        let saved = (self.dive_end, self.plunged);
        self.levels.push(Level {
            heap: BinaryHeap::new(),
            path0: self.path.len(),
            zlog0: self.zlog.len(),
        });
        self.open_words += 4;
        self.levels.last_mut().unwrap().heap.push(OpenNode {
            bound: floor,
            seq: 0,
            ones: Vec::new(),
            zeros: Vec::new(),
        });
        let (path0, zlog0) = (self.path.len(), self.zlog.len());
        let mut best: Option<(f64, Vec<usize>)> = None;
        let mut lower = f64::INFINITY;
        let mut marks: Vec<(usize, (usize, usize))> = Vec::new();
        while let Some(node) = self.levels.last_mut().unwrap().heap.pop() {
            if node.bound >= cutoff - self.tol(cutoff) {
                // This and every other open node are closed by the cutoff.
                break;
            }
            if self.stop.is_some() || self.nodes >= self.limits.node_limit {
                // Stopped with this node still open.
                self.stop.get_or_insert(SolveStatus::NodeLimit);
                lower = lower.min(node.bound);
                self.levels.last_mut().unwrap().heap.push(node);
                break;
            }
            self.open_words -= node.ones.len() + node.zeros.len() + 4;
            for &p in &node.ones {
                let p = p as usize;
                marks.push((p, self.o.mark()));
                self.o.select(p);
                self.path.push(p);
            }
            for &p in &node.zeros {
                let p = p as usize;
                self.o.state[p] = CandState::Zero;
                self.zlog.push(p);
            }
            let open: Vec<usize> = cands
                .iter()
                .copied()
                .filter(|&p| self.o.is_open(p))
                .collect();
            self.plunged = false;
            // Independent groups (nested searches) are searched depth-first: measured better.
            self.dive_end = if self.capped || self.levels.len() > 1 {
                u64::MAX
            } else if node.seq == 0 {
                self.nodes.saturating_add(FIRST_DIVE_NODES)
            } else {
                self.nodes.saturating_add(DIVE_NODES)
            };
            let sub = self.search(open, cutoff, node.bound);
            for p in self.zlog.drain(zlog0..) {
                self.o.state[p] = CandState::Free;
            }
            while let Some((p, m)) = marks.pop() {
                self.o.deselect(p, m);
            }
            self.path.truncate(path0);
            if let Some((v, sel)) = sub.best {
                cutoff = v;
                let mut full: Vec<usize> = node.ones.iter().map(|&p| p as usize).collect();
                full.extend(sel);
                best = Some((v, full));
            }
            if self.stop.is_some() {
                lower = lower.min(sub.lower.max(node.bound));
                break;
            }
        }
        let lv = self.levels.pop().unwrap();
        for n in lv.heap.iter() {
            self.open_words -= n.ones.len() + n.zeros.len() + 4;
            if self.stop.is_some() {
                lower = lower.min(n.bound);
            }
        }
        (self.dive_end, self.plunged) = saved;
        let tol = self.tol(cutoff);
        Sub {
            best,
            lower: lower.min(cutoff - tol),
        }
    }

    /// Depth-first search of the completions of the current state that select only
    /// candidates of `cands`, for one with Eq. 8 value below `cutoff`.
    fn search(&mut self, mut cands: Vec<usize>, mut cutoff: f64, mut floor: f64) -> Sub {
        let entry = self.path.len();
        let first_node = self.nodes + 1;
        // This node's own bound: its descendants' bounds may be weaker (the LP is skipped
        // where it cannot prune), and the larger of two valid bounds is valid.
        let mut own = f64::NEG_INFINITY;
        let zstart = self.zlog.len();
        let mut best: Option<(f64, Vec<usize>)> = None;
        let mut lower = f64::INFINITY;
        loop {
            self.nodes += 1;
            let mut nb = self.o.bound_on(&cands, cutoff - self.tol(cutoff));
            // Bounds are valid for every descendant; a child's own may be weaker.
            floor = floor.max(nb.bound);
            if self.nodes == first_node {
                own = nb.bound;
            }
            let v = self.o.value();
            if v < cutoff {
                cutoff = v;
                best = Some((v, self.path[entry..].to_vec()));
            }
            let tol = self.tol(cutoff);
            if floor >= cutoff - tol {
                lower = lower.min(floor);
                break;
            }
            // Reduced-cost fixing: a candidate whose every completion costs at least the
            // cutoff is excluded below this node; with fewer alive edges the bound rises.
            let mut pruned = false;
            for _round in 0..FIX_ROUNDS {
                let mut fixed = false;
                for &p in &cands {
                    if self.o.state[p] == CandState::Free
                        && nb.bound + self.o.reduced_cost(p) >= cutoff - tol
                        && self.o.is_open(p)
                    {
                        self.o.state[p] = CandState::Zero;
                        self.zlog.push(p);
                        fixed = true;
                    }
                }
                if !fixed {
                    break;
                }
                nb = self.o.bound_on(&cands, cutoff - tol);
                floor = floor.max(nb.bound);
                if floor >= cutoff - tol {
                    pruned = true;
                    break;
                }
            }
            if pruned {
                lower = lower.min(floor);
                break;
            }
            if nb.branch.is_none() {
                lower = lower.min(floor);
                break;
            }
            if self.nodes >= self.limits.node_limit {
                self.stop.get_or_insert(SolveStatus::NodeLimit);
            } else if self.nodes & 63 == 0 && self.limits.deadline.expired() {
                self.stop.get_or_insert(SolveStatus::TimeLimit);
            }
            if self.stop.is_some() {
                lower = lower.min(floor);
                break;
            }
            // Independent subproblems (groups with no relief can only add energy: skipped).
            let groups: Vec<(Vec<usize>, f64)> = self
                .o
                .components(&cands)
                .into_iter()
                .filter(|g| g.1 > 0.0)
                .collect();
            if groups.len() > 1 {
                let (found, low) = self.decomposed(groups, v, cutoff, entry);
                lower = lower.min(low.max(floor));
                if let Some((val, sel)) = found {
                    cutoff = val;
                    best = Some((val, sel));
                }
                break;
            }
            cands = match groups.into_iter().next() {
                Some((g, _)) => g,
                None => Vec::new(),
            };
            let Some(p) = nb.branch.filter(|p| cands.contains(p)) else {
                lower = lower.min(floor);
                break;
            };
            if self.suspended() {
                // The dive is over: both children wait in the queue with this node's bound.
                self.push_open(floor, Some(p));
                self.o.state[p] = CandState::Zero;
                self.zlog.push(p);
                self.push_open(floor, None);
                lower = lower.min(floor);
                break;
            }
            let mark = self.o.mark();
            self.o.select(p);
            self.path.push(p);
            let sub = self.search(cands.clone(), cutoff, floor);
            self.path.pop();
            self.o.deselect(p, mark);
            lower = lower.min(sub.lower);
            if let Some((val, sel)) = sub.best {
                cutoff = val;
                let mut all = self.path[entry..].to_vec();
                all.push(p);
                all.extend(sel);
                best = Some((val, all));
            }
            if self.stop.is_some() {
                // The `z = 0` side of this node is unexplored: its bound covers it.
                lower = lower.min(floor);
                break;
            }
            self.o.state[p] = CandState::Zero;
            self.zlog.push(p);
            if self.suspended() {
                self.push_open(floor, None);
                lower = lower.min(floor);
                break;
            }
        }
        for p in self.zlog.drain(zstart..) {
            self.o.state[p] = CandState::Free;
        }
        // A node below closed (or the dive is suspended or stopped).
        self.plunged = true;
        let tol = self.tol(cutoff);
        Sub {
            best,
            lower: lower.max(own).min(cutoff - tol),
        }
    }

    /// Solves independent groups one by one (smallest first) from a node of value `base`:
    /// the optimum is `base` plus the sum of each group's best change. Group `g` is searched
    /// with the cutoff left by the others' exact changes (solved) or optimistic ones
    /// (`−relief`, not yet solved); when one finds nothing below it, neither can the node.
    /// Returns the best completion below `cutoff`, if any (its selection beyond `path[..entry]`),
    /// and a lower bound on the node.
    fn decomposed(
        &mut self,
        mut groups: Vec<(Vec<usize>, f64)>,
        base: f64,
        cutoff: f64,
        entry: usize,
    ) -> (Option<(f64, Vec<usize>)>, f64) {
        groups.sort_by_key(|g| g.0.len());
        let mut delta: Vec<f64> = groups.iter().map(|g| -g.1).collect();
        let mut sel = Vec::new();
        for (i, (cands, _)) in groups.iter().enumerate() {
            let others: f64 = delta
                .iter()
                .enumerate()
                .filter(|&(j, _)| j != i)
                .map(|(_, d)| d)
                .sum();
            let sub = self.best_first(cands, cutoff - others, f64::NEG_INFINITY);
            let low = others + sub.lower;
            match sub.best {
                Some((val, s)) if self.stop.is_none() => {
                    delta[i] = val - base;
                    sel.extend(s);
                }
                _ => {
                    // Nothing below the cutoff (or stopped): `sub.lower` bounds group `i`.
                    return (None, low);
                }
            }
        }
        let total = base + delta.iter().sum::<f64>();
        if total < cutoff {
            let mut all = self.path[entry..].to_vec();
            all.extend(sel);
            (Some((total, all)), total)
        } else {
            (None, total)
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
/// use symcore::Shape;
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
        stop: None,
        path: Vec::new(),
        zlog: Vec::new(),
        dive_end: u64::MAX,
        plunged: false,
        levels: Vec::new(),
        open_words: 0,
        capped: false,
        seq: 0,
    };
    let all: Vec<usize> = (0..problem.candidates.len()).collect();
    // The external cutoff (from another axis angle) acts as an incumbent nothing was found for.
    let root = s.best_first(&all, inc_val.min(limits.cutoff), f64::NEG_INFINITY);
    let found = root.best.is_some();
    let mut inc_sel = match root.best {
        Some((_, sel)) => sel,
        None => inc_sel,
    };
    inc_sel.sort_unstable();
    let mut fin = Oracle::new(problem);
    for &p in &inc_sel {
        fin.select(p);
    }
    let (x, y) = fin.positions();
    let deformation = fin.energy();
    let objective = fin.value();
    // Nothing below the cutoff: every closed node's bound is at least `cutoff − tol`.
    let cut = !found && inc_val >= limits.cutoff;
    let floor = if cut {
        (limits.cutoff - s.tol(limits.cutoff)).min(objective)
    } else {
        objective
    };
    let (bound, status) = match s.stop {
        None if cut => (floor, SolveStatus::Pruned),
        None => (objective, SolveStatus::Optimal),
        Some(st) => (root.lower.min(floor), st),
    };
    Solution {
        selected: inc_sel,
        objective,
        deformation,
        bound,
        status,
        nodes: s.nodes,
        x,
        y,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shape::{Ring, Shape};
    use crate::symmetrize::hypotheses::{RingLayout, build_problem};
    use glam::DVec2;

    /// Least Eq. 8 value over every feasible selection (brute force).
    fn brute(o: &mut Oracle<'_>, from: usize) -> f64 {
        let mut best = o.value();
        for p in from..o.problem.candidates.len() {
            if o.is_open(p) {
                let mark = o.mark();
                o.select(p);
                best = best.min(brute(o, p + 1));
                o.deselect(p, mark);
            }
        }
        best
    }

    /// A noisy ring of `n` vertices around `(0, cy)`.
    fn ring(n: usize, seed: f64, cy: f64) -> Ring {
        Ring::closed(
            (0..n)
                .map(|k| {
                    let a = std::f64::consts::TAU * k as f64 / n as f64;
                    let r = 10.0 * (1.0 + 0.15 * (seed * (k as f64 + 1.0)).sin());
                    DVec2::new(
                        r * a.cos() + (seed * 7.0 + k as f64).cos(),
                        cy + r * a.sin(),
                    )
                })
                .collect(),
        )
    }

    /// The search (independent groups, reduced-cost fixing, LP dual) reaches the brute-force
    /// optimum, on single rings and on two rings stacked far apart (two independent groups
    /// from the root); under a node limit its bound stays below the optimum and at or above
    /// the root's, and rises above it on some instances.
    #[test]
    fn solve_matches_brute_force() {
        let (mut cases, mut risen) = (0, 0);
        for (n, seed) in [(6, 0.3), (7, 1.7), (8, 2.9), (9, 4.1), (10, 5.3)] {
            for two in [false, true] {
                let mut rings = vec![ring(n, seed, 0.0)];
                if two {
                    rings.push(ring(5, seed + 1.0, 100.0));
                }
                let s = Shape::new(rings);
                let pts: Vec<DVec2> = s.vertices().collect();
                for lambda in [3.0, 30.0, 300.0] {
                    let pr = build_problem(&RingLayout::of(&s), &pts, lambda, None);
                    let opt = brute(&mut Oracle::new(&pr), 0);
                    let sol = solve(&pr, &SolveLimits::default());
                    let tol = 1e-9 * opt.abs().max(1.0);
                    assert_eq!(sol.status, SolveStatus::Optimal);
                    assert!(
                        (sol.objective - opt).abs() <= tol,
                        "n {n} two {two} λ {lambda}: {} vs {opt}",
                        sol.objective
                    );
                    let mut check = Oracle::new(&pr);
                    for &p in &sol.selected {
                        assert!(check.is_open(p));
                        check.select(p);
                    }
                    assert!((check.value() - sol.objective).abs() <= tol);
                    let mut root = f64::NEG_INFINITY;
                    for limit in [1, 2, 5, 10, 20] {
                        let lim = SolveLimits {
                            node_limit: limit,
                            ..SolveLimits::default()
                        };
                        let part = solve(&pr, &lim);
                        assert!(part.bound <= opt + tol, "limit {limit}: {}", part.bound);
                        assert!(part.objective >= opt - tol);
                        if limit == 1 {
                            root = part.bound;
                        } else if part.status == SolveStatus::NodeLimit {
                            // The least bound over the open nodes: never below the root's.
                            assert!(part.bound >= root - tol, "limit {limit}: {}", part.bound);
                            risen += usize::from(part.bound > root + tol);
                        }
                    }
                    cases += 1;
                }
            }
        }
        assert_eq!(cases, 30);
        // Under a node limit the reported bound rises above the root's (best-first order).
        assert!(risen > 0, "the bound never rose above the root's");
    }
}
