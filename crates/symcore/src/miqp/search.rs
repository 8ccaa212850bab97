//! The branch-and-bound search over the binaries, driving a [`Relaxation`].
//!
//! At a node the relaxation's bound is computed and the node's own value (free binaries at
//! zero) is offered as incumbent. The node is closed when the bound reaches the incumbent
//! (or the [`MiqpOptions::cutoff`]) minus the gap tolerance, or when the relaxation says no
//! free binary can improve on the node's value. Otherwise:
//! 1. **Reduced-cost fixing** ([`MiqpOptions::fixing_rounds`]): binaries whose every
//!    completion costs at least the cutoff are fixed to zero below the node, and the node is
//!    bounded again (a tighter bound once fewer binaries are alive).
//! 2. **Independent blocks** ([`MiqpOptions::blocks`]): when the open binaries split into
//!    blocks whose contributions add up ([`Relaxation::blocks`]), each block is searched on
//!    its own, smallest first, with the cutoff the others leave (their exact changes once
//!    solved, their optimistic relief before); a block with nothing below its cutoff closes
//!    the node.
//! 3. **Branching** on the binary the [`BranchRule`] picks, `z = 1` first.
//!
//! Node order ([`NodeSelection`]): by default best-first with depth-first dives. The open
//! node of least bound (ties: the one queued first) is restored — its fixings replayed on the
//! root state, which the relaxation's undo log makes cheap — and searched depth-first until
//! the dive has closed a node and spent its node budget; then the dive's unexplored children
//! are queued with their parent's bound. So under a node or time limit the reported bound is
//! the least over the open nodes, not the root's. The queue is memory-bounded: past
//! [`OPEN_WORDS_CAP`] stored binary ids, dives run to the end (plain depth-first search).
//!
//! A start incumbent comes from the relaxation ([`Relaxation::start`]) or, failing that, a
//! greedy walk; a user's start assignment is tried first. Every choice breaks ties by index
//! or queue order and the node limit counts nodes exactly, so a run is reproducible.

use super::error::MiqpError;
use super::options::{BranchRule, MiqpOptions, NodeSelection};
use super::relaxation::{Block, Incumbent, Relaxation};
use super::result::{MiqpResult, MiqpStatus, NodeStat, relative_gap};
use crate::clock::Deadline;
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// Memory cap of the open-node queue, in stored binary ids (64 MiB of `u32`): past it, dives
/// never suspend, so the queue stops growing.
pub const OPEN_WORDS_CAP: usize = 1 << 24;

/// Solves the MIQP whose binaries and node bounds `relax` provides, by branch and bound.
///
/// `start` is an optional assignment of the binaries (`start[k]` = z_k) to try first as the
/// incumbent (ignored when infeasible). The relaxation is left in its root state.
///
/// # Examples
/// A pure-binary relaxation: pick items of value `v_k` under "at most one of 0 and 1"; the
/// objective is `−Σ v_k z_k` and its bound the value minus every open item's value.
/// ```
/// use symcore::miqp::{solve_with, MiqpOptions, MiqpStatus, NodeBound, Relaxation};
/// struct Items { v: Vec<f64>, state: Vec<i8>, log: Vec<usize> }
/// impl Items {
///     fn open(&self, k: usize) -> bool {
///         self.state[k] == 0 && !(k < 2 && self.state[1 - k] == 1)
///     }
/// }
/// impl Relaxation for Items {
///     type Mark = usize;
///     fn binaries(&self) -> usize { self.v.len() }
///     fn mark(&self) -> usize { self.log.len() }
///     fn undo(&mut self, m: usize) {
///         while self.log.len() > m { let k = self.log.pop().unwrap(); self.state[k] = 0; }
///     }
///     fn select(&mut self, k: usize) { self.state[k] = 1; self.log.push(k); }
///     fn exclude(&mut self, k: usize) { self.state[k] = -1; self.log.push(k); }
///     fn is_open(&self, k: usize) -> bool { self.open(k) }
///     fn ones(&self) -> Vec<usize> { (0..self.v.len()).filter(|&k| self.state[k] == 1).collect() }
///     fn value(&mut self) -> f64 { -self.ones().iter().map(|&k| self.v[k]).sum::<f64>() }
///     fn bound(&mut self, cands: &[usize], _cutoff: f64) -> NodeBound {
///         let open: Vec<usize> = cands.iter().copied().filter(|&k| self.open(k)).collect();
///         let gain: f64 = open.iter().map(|&k| self.v[k]).sum();
///         NodeBound::new(self.value() - gain, open.first().copied())
///     }
/// }
/// let mut items = Items { v: vec![3.0, 2.0, 1.0], state: vec![0; 3], log: Vec::new() };
/// let r = solve_with(&mut items, &MiqpOptions::default(), None).unwrap();
/// assert_eq!(r.status, MiqpStatus::Optimal);
/// assert_eq!(r.z, vec![true, false, true]);
/// assert_eq!(r.objective, -4.0);
/// ```
///
/// # Errors
/// [`MiqpError`] for bad options or a `start` of the wrong length. Infeasibility, limits
/// and the cutoff are statuses in the result.
pub fn solve_with<R: Relaxation>(
    relax: &mut R,
    options: &MiqpOptions,
    start: Option<&[bool]>,
) -> Result<MiqpResult, MiqpError> {
    options.validate()?;
    let m = relax.binaries();
    if let Some(z) = start
        && z.len() != m
    {
        return Err(MiqpError::DimensionMismatch {
            what: "start".into(),
            expected: m,
            found: z.len(),
        });
    }
    let clock = Deadline::new(options.time_limit_s);
    let root = relax.mark();
    let mut s = Search {
        r: relax,
        o: options,
        clock,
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
        unresolved: 0,
        timed: options.time_limit_s.is_some()
            || options.deadline.is_some_and(|d| d.remaining_s().is_some()),
        lost: f64::INFINITY,
        pseudo: Pseudo::new(if options.branching == BranchRule::Pseudocost {
            m
        } else {
            0
        }),
        stats: Vec::new(),
        lazy: false,
        plain: 0,
    };
    s.lazy = s.r.lazy();
    // The start incumbent: the user's, then the relaxation's own or the greedy walk.
    let mut inc: Option<Incumbent> = start.and_then(|z| s.evaluate(z));
    // (The greedy start runs even under an expired clock: a limit still returns an answer.)
    let own = match s.r.start() {
        Some(c) => Some(c),
        None if options.greedy_start => s.greedy(),
        None => None,
    };
    // With lazy constraints a start must satisfy them; the all-zero assignment is the
    // fallback.
    let own = own.filter(|c| s.satisfies(&c.ones)).or_else(|| {
        if s.lazy {
            s.evaluate(&vec![false; m])
        } else {
            None
        }
    });
    if let Some(c) = own
        && c.objective.is_finite()
        && inc.as_ref().is_none_or(|i| c.objective < i.objective)
    {
        inc = Some(c);
    }
    let inc_val = inc.as_ref().map_or(f64::INFINITY, |i| i.objective);
    let cutoff = options.cutoff.unwrap_or(f64::INFINITY);
    let all: Vec<usize> = (0..m).collect();
    // The external cutoff acts as an incumbent nothing was found for.
    let top = s.best_first(&all, inc_val.min(cutoff), f64::NEG_INFINITY);
    let found = top.best.is_some();
    let ones = match top.best {
        Some((_, sel)) => Some(sel),
        None => inc.map(|i| i.ones),
    };
    // The incumbent evaluated once from the root state (the value found inside the search
    // may differ in the last bits, as its fixings were made in another order).
    s.r.undo(root);
    let (objective, x, z) = match &ones {
        Some(sel) => {
            s.fix_exactly(sel);
            let v = s.r.value();
            let x = s.r.solution();
            s.r.undo(root);
            let mut z = vec![false; m];
            for &p in sel {
                z[p] = true;
            }
            (v, x, z)
        }
        None => (f64::INFINITY, Vec::new(), Vec::new()),
    };
    // Nothing below the cutoff: every closed node's bound is at least `cutoff − tol`.
    let cut = !found && options.cutoff.is_some() && inc_val >= cutoff;
    let floor = if cut {
        (cutoff - options.tolerance(cutoff)).min(objective)
    } else {
        objective
    };
    let (mut bound, mut status) = match s.stop {
        None if cut => (floor, MiqpStatus::Pruned),
        None if ones.is_some() => (objective, MiqpStatus::Optimal),
        None => (f64::INFINITY, MiqpStatus::Infeasible),
        Some(st) => (top.lower.min(floor), st),
    };
    if s.lost < f64::INFINITY {
        // A node the relaxation could not resolve closed without a proof.
        bound = bound.min(s.lost);
        if matches!(status, MiqpStatus::Optimal | MiqpStatus::Infeasible) {
            status = if ones.is_some() {
                MiqpStatus::Feasible
            } else {
                MiqpStatus::Unknown
            };
        }
    }
    let mut node_stats = std::mem::take(&mut s.stats);
    for n in &mut node_stats {
        n.global_bound = bound;
    }
    Ok(MiqpResult {
        status,
        objective,
        bound,
        gap: relative_gap(objective, bound),
        x,
        z,
        nodes: s.nodes,
        time_ms: s.clock.elapsed_ms(),
        unresolved_nodes: s.unresolved,
        node_stats,
    })
}

/// An open node of the best-first queue: the binaries selected and excluded on its path
/// (relative to its queue's root), and a lower bound on its completions (its parent's).
struct OpenNode {
    bound: f64,
    seq: u64,
    ones: Vec<u32>,
    zeros: Vec<u32>,
    parent: u64,
    depth: u32,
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

/// The queue of one best-first search, relative to its root.
struct Level {
    heap: BinaryHeap<OpenNode>,
    path0: usize,
    zlog0: usize,
}

/// What the search of one subproblem found.
struct Sub {
    /// The best completion below the cutoff: its value and every binary it fixes to one.
    best: Option<(f64, Vec<usize>)>,
    /// A lower bound on the subproblem's optimum, or on the cutoff (minus the tolerance)
    /// when the optimum is above it.
    lower: f64,
}

/// Where a node sits in the tree, for statistics and pseudocosts.
#[derive(Clone, Copy)]
struct NodeInfo {
    parent: u64,
    depth: u32,
    /// The branching that made the node and its parent's bound.
    branched: Option<(usize, bool, f64)>,
}

struct Search<'a, R: Relaxation> {
    r: &'a mut R,
    o: &'a MiqpOptions,
    clock: Deadline,
    nodes: u64,
    stop: Option<MiqpStatus>,
    /// The binaries selected on the way from the root to the current node.
    path: Vec<usize>,
    /// The binaries excluded on the way from the root (in exclusion order).
    zlog: Vec<usize>,
    /// The current dive suspends (pushing its open nodes) once `nodes` reaches this and
    /// it has closed a node (`plunged`).
    dive_end: u64,
    plunged: bool,
    /// The open nodes of the nested best-first searches (the innermost last).
    levels: Vec<Level>,
    /// Binary ids stored in all queues.
    open_words: usize,
    /// Set once the queues reached [`OPEN_WORDS_CAP`]: from then on dives never suspend.
    capped: bool,
    seq: u64,
    unresolved: u64,
    /// Whether a time limit applies (else the clock is never read).
    timed: bool,
    /// Least bound of a node closed while its relaxation was unresolved.
    lost: f64,
    pseudo: Pseudo,
    stats: Vec<NodeStat>,
    /// Whether lazy constraints are checked (off inside independent blocks, whose union is
    /// checked instead), and how many enclosing nodes search without blocks (their
    /// decomposition's answer failed a lazy constraint).
    lazy: bool,
    plain: u32,
}

impl<R: Relaxation> Search<'_, R> {
    fn tol(&self, cutoff: f64) -> f64 {
        self.o.tolerance(cutoff)
    }

    fn expired(&self) -> bool {
        self.timed && (self.clock.expired() || self.o.deadline.is_some_and(|d| d.expired()))
    }

    /// Whether the current dive is over.
    fn suspended(&self) -> bool {
        self.stop.is_none()
            && self.nodes >= self.dive_end
            && (self.plunged || self.o.node_selection == NodeSelection::BestBound)
    }

    /// Fixes exactly the binaries `ones` to one and every other to zero (the caller undoes
    /// it); false when that assignment is not reachable (a binary of `ones` is not open, or
    /// propagation forces another one).
    fn fix_exactly(&mut self, ones: &[usize]) -> bool {
        for &p in ones {
            // (A binary the relaxation's propagation already fixed to one is not open.)
            if self.r.is_open(p) {
                self.r.select(p);
            }
        }
        for k in 0..self.r.binaries() {
            if self.r.is_open(k) {
                self.r.exclude(k);
            }
        }
        self.r.ones() == ones
    }

    /// Whether the assignment with exactly `ones` satisfies the lazy constraints (true
    /// without them).
    fn satisfies(&mut self, ones: &[usize]) -> bool {
        if !self.lazy {
            return true;
        }
        let m0 = self.r.mark();
        let ok = self.fix_exactly(ones) && self.r.value().is_finite() && self.r.accepts();
        self.r.undo(m0);
        ok
    }

    /// The value of fixing exactly the ones of `z` (`None` if that is not feasible or fails
    /// a lazy constraint).
    fn evaluate(&mut self, z: &[bool]) -> Option<Incumbent> {
        let m0 = self.r.mark();
        let want: Vec<usize> = (0..z.len()).filter(|&k| z[k]).collect();
        let v = if self.fix_exactly(&want) && (!self.lazy || self.r.accepts()) {
            self.r.value()
        } else {
            f64::INFINITY
        };
        self.r.undo(m0);
        v.is_finite().then_some(Incumbent {
            ones: want,
            objective: v,
        })
    }

    /// Greedy start: from the root, fix binaries to one, most negative cost first, keeping
    /// each that lowers the value.
    fn greedy(&mut self) -> Option<Incumbent> {
        let m0 = self.r.mark();
        let mut current = self.r.value();
        if !current.is_finite() {
            return None;
        }
        let m = self.r.binaries();
        let mut order: Vec<usize> = (0..m)
            .filter(|&k| self.r.cost(k) < 0.0 && self.r.is_open(k))
            .collect();
        order.sort_by(|&a, &b| self.r.cost(a).total_cmp(&self.r.cost(b)).then(a.cmp(&b)));
        let mut evals = 0usize;
        for k in order {
            if evals >= self.o.greedy_max_evals || self.expired() {
                break;
            }
            if !self.r.is_open(k) {
                continue;
            }
            let mk = self.r.mark();
            self.r.select(k);
            evals += 1;
            let v = self.r.value();
            if v < current {
                current = v;
            } else {
                self.r.undo(mk);
            }
        }
        let ones = self.r.ones();
        self.r.undo(m0);
        Some(Incumbent {
            ones,
            objective: current,
        })
    }

    /// Queues the current state, with `extra` also selected, as an open node of bound
    /// `bound` of the innermost best-first search.
    fn push_open(&mut self, bound: f64, extra: Option<usize>, info: NodeInfo) {
        let Some(lv) = self.levels.last_mut() else {
            return;
        };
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
            parent: info.parent,
            depth: info.depth + 1,
        });
    }

    /// Best-first search of the completions of the current state that select only binaries
    /// of `cands`, for one with a value below `cutoff` (see the module docs). Under a limit,
    /// the lower bound is the least over the open nodes.
    fn best_first(&mut self, cands: &[usize], mut cutoff: f64, floor: f64) -> Sub {
        let saved = (self.dive_end, self.plunged);
        self.levels.push(Level {
            heap: BinaryHeap::new(),
            path0: self.path.len(),
            zlog0: self.zlog.len(),
        });
        self.open_words += 4;
        let parent = self.nodes;
        if let Some(lv) = self.levels.last_mut() {
            lv.heap.push(OpenNode {
                bound: floor,
                seq: 0,
                ones: Vec::new(),
                zeros: Vec::new(),
                parent,
                depth: 0,
            });
        }
        let (path0, zlog0) = (self.path.len(), self.zlog.len());
        let mut best: Option<(f64, Vec<usize>)> = None;
        let mut lower = f64::INFINITY;
        while let Some(node) = self.levels.last_mut().and_then(|lv| lv.heap.pop()) {
            if node.bound >= cutoff - self.tol(cutoff) {
                // This and every other open node are closed by the cutoff.
                break;
            }
            if self.stop.is_some() || self.o.node_limit.is_some_and(|l| self.nodes >= l) {
                // Stopped with this node still open.
                self.stop.get_or_insert(MiqpStatus::NodeLimit);
                lower = lower.min(node.bound);
                if let Some(lv) = self.levels.last_mut() {
                    lv.heap.push(node);
                }
                break;
            }
            self.open_words -= node.ones.len() + node.zeros.len() + 4;
            let mark = self.r.mark();
            for &p in &node.ones {
                self.r.select(p as usize);
                self.path.push(p as usize);
            }
            for &p in &node.zeros {
                self.r.exclude(p as usize);
                self.zlog.push(p as usize);
            }
            let open: Vec<usize> = cands
                .iter()
                .copied()
                .filter(|&p| self.r.is_open(p))
                .collect();
            self.plunged = false;
            self.dive_end = self.dive_budget(node.seq == 0);
            let info = NodeInfo {
                parent: node.parent,
                depth: node.depth,
                branched: None,
            };
            let sub = self.search(open, cutoff, node.bound, info);
            self.zlog.truncate(zlog0);
            self.path.truncate(path0);
            self.r.undo(mark);
            if let Some((v, sel)) = sub.best {
                cutoff = v;
                best = Some((v, sel));
            }
            if self.stop.is_some() {
                lower = lower.min(sub.lower.max(node.bound));
                break;
            }
        }
        if let Some(lv) = self.levels.pop() {
            for n in lv.heap.iter() {
                self.open_words -= n.ones.len() + n.zeros.len() + 4;
                if self.stop.is_some() {
                    lower = lower.min(n.bound);
                }
            }
        }
        (self.dive_end, self.plunged) = saved;
        let tol = self.tol(cutoff);
        Sub {
            best,
            lower: lower.min(cutoff - tol),
        }
    }

    /// The node count at which a dive from a restored node suspends.
    fn dive_budget(&self, root: bool) -> u64 {
        // Independent blocks (nested searches) are searched depth-first: measured better.
        if self.capped || self.levels.len() > 1 {
            return u64::MAX;
        }
        match self.o.node_selection {
            NodeSelection::DepthFirst => u64::MAX,
            NodeSelection::BestBound => self.nodes,
            NodeSelection::Dives {
                dive_nodes,
                first_dive_nodes,
            } => self
                .nodes
                .saturating_add(if root { first_dive_nodes } else { dive_nodes }),
        }
    }

    /// Depth-first search of the completions of the current state that select only
    /// binaries of `cands`, for one with a value below `cutoff`.
    fn search(
        &mut self,
        mut cands: Vec<usize>,
        mut cutoff: f64,
        mut floor: f64,
        info: NodeInfo,
    ) -> Sub {
        let entry = self.r.mark();
        let first_node = self.nodes + 1;
        // This node's own bound: its descendants' bounds may be weaker (a relaxation may
        // skip work where it cannot prune), and the larger of two valid bounds is valid.
        let mut own = f64::NEG_INFINITY;
        let zstart = self.zlog.len();
        let mut best: Option<(f64, Vec<usize>)> = None;
        let mut lower = f64::INFINITY;
        let mut info = info;
        let mut plain_here = false;
        loop {
            // Limits are checked before every node, so the node limit is exact.
            if self.o.node_limit.is_some_and(|l| self.nodes >= l) {
                self.stop.get_or_insert(MiqpStatus::NodeLimit);
            } else if self.expired() {
                self.stop.get_or_insert(MiqpStatus::TimeLimit);
            }
            if self.stop.is_some() {
                lower = lower.min(floor);
                break;
            }
            self.nodes += 1;
            let id = self.nodes;
            let mut nb = self.r.bound(&cands, cutoff - self.tol(cutoff));
            if !nb.resolved {
                self.unresolved += 1;
            }
            if let Some((var, one, parent_floor)) = info.branched
                && self.o.branching == BranchRule::Pseudocost
            {
                self.pseudo.record(var, one, nb.bound - parent_floor);
            }
            // Bounds are valid for every descendant; a child's own may be weaker.
            floor = floor.max(nb.bound);
            if self.nodes == first_node {
                own = nb.bound;
            }
            let v = self.r.value();
            // A node's own solution below the cutoff is the new incumbent, unless it fails a
            // lazy constraint: then it is *rejected*, and the node must branch on a binary
            // that can repair it (none: no completion can, and the node closes).
            let mut rejected = false;
            if v < cutoff {
                if self.lazy && !self.r.accepts() {
                    rejected = true;
                } else {
                    cutoff = v;
                    best = Some((v, self.r.ones()));
                }
            }
            let tol = self.tol(cutoff);
            if floor >= cutoff - tol {
                lower = lower.min(floor);
                self.record(id, info, floor, "closed", cutoff);
                break;
            }
            // Reduced-cost fixing: a binary whose every completion costs at least the
            // cutoff is excluded below this node; with fewer alive binaries the bound rises.
            let mut pruned = false;
            for _round in 0..self.o.fixing_rounds {
                let mut fixed = false;
                for &p in &cands {
                    if self.r.is_open(p) && nb.bound + self.r.reduced_cost(p) >= cutoff - tol {
                        self.r.exclude(p);
                        self.zlog.push(p);
                        fixed = true;
                    }
                }
                if !fixed {
                    break;
                }
                nb = self.r.bound(&cands, cutoff - tol);
                if !nb.resolved {
                    self.unresolved += 1;
                }
                floor = floor.max(nb.bound);
                if floor >= cutoff - tol {
                    pruned = true;
                    break;
                }
            }
            if pruned {
                lower = lower.min(floor);
                self.record(id, info, floor, "closed", cutoff);
                break;
            }
            let repairs = if rejected {
                let r = self.r.repairs(&cands);
                // Every completion that satisfies the lazy constraints selects one of the
                // repairs, so it costs at least the bound plus the cheapest repair's reduced
                // cost (no repair: no completion can, and the node closes).
                let dearer = r
                    .iter()
                    .map(|&p| self.r.reduced_cost(p))
                    .fold(f64::INFINITY, f64::min);
                floor = floor.max(nb.bound + dearer);
                if floor >= cutoff - tol {
                    lower = lower.min(floor.min(cutoff - tol));
                    self.record(id, info, floor, "closed", cutoff);
                    break;
                }
                r
            } else {
                Vec::new()
            };
            if nb.branch.is_none() && !rejected {
                lower = lower.min(floor);
                if !nb.resolved {
                    self.lost = self.lost.min(floor);
                }
                self.record(id, info, floor, "leaf", cutoff);
                break;
            }
            // (Checked again before branching, so a limit stops right after the node.)
            if self.o.node_limit.is_some_and(|l| self.nodes >= l) {
                self.stop.get_or_insert(MiqpStatus::NodeLimit);
            } else if self.expired() {
                self.stop.get_or_insert(MiqpStatus::TimeLimit);
            }
            if self.stop.is_some() {
                lower = lower.min(floor);
                self.record(id, info, floor, "stopped", cutoff);
                break;
            }
            // Independent subproblems (blocks without relief can only add to the value and
            // are skipped).
            // (Not for a rejected node: a block without relief may hold its repair.)
            if self.o.blocks
                && !rejected
                && self.plain == 0
                && let Some(mut blocks) = self.r.blocks(&cands)
            {
                blocks.retain(|b| b.relief > 0.0);
                if blocks.len() > 1 {
                    self.record(id, info, floor, "blocks", cutoff);
                    // The blocks are solved without the lazy constraints (they couple the
                    // blocks); their union is checked, and if it fails, this node is searched
                    // again without blocks.
                    let lazy = std::mem::replace(&mut self.lazy, false);
                    let (found, low) = self.decomposed(blocks, v, cutoff);
                    self.lazy = lazy;
                    let accepted = match &found {
                        Some((_, sel)) => self.satisfies(sel),
                        None => true,
                    };
                    if accepted || self.stop.is_some() {
                        lower = lower.min(low.max(floor));
                        if let Some((val, sel)) = found.filter(|_| accepted) {
                            cutoff = val;
                            best = Some((val, sel));
                        }
                        break;
                    }
                    // (Measured: branching on a binary of the failed union that takes part in
                    // the violation, with blocks below, costs 4× the nodes on Great_bell.)
                    self.plain += 1;
                    plain_here = true;
                } else {
                    cands = match blocks.into_iter().next() {
                        Some(b) => b.vars,
                        None => Vec::new(),
                    };
                }
            }
            let pick = if rejected && nb.branch.is_none() {
                repairs.first().copied()
            } else {
                self.pick(&cands, nb.branch)
            };
            let Some(p) = pick else {
                lower = lower.min(floor);
                self.record(id, info, floor, "leaf", cutoff);
                break;
            };
            self.record(id, info, floor, "branched", cutoff);
            let here = NodeInfo {
                parent: id,
                depth: info.depth,
                branched: None,
            };
            if self.suspended() {
                // The dive is over: both children wait in the queue with this node's bound.
                self.push_open(floor, Some(p), here);
                self.r.exclude(p);
                self.zlog.push(p);
                self.push_open(floor, None, here);
                lower = lower.min(floor);
                break;
            }
            let mark = self.r.mark();
            self.r.select(p);
            self.path.push(p);
            let child = NodeInfo {
                parent: id,
                depth: info.depth + 1,
                branched: Some((p, true, floor)),
            };
            let sub = self.search(cands.clone(), cutoff, floor, child);
            self.path.pop();
            self.r.undo(mark);
            lower = lower.min(sub.lower);
            if let Some((val, sel)) = sub.best {
                cutoff = val;
                best = Some((val, sel));
            }
            if self.stop.is_some() {
                // The `z = 0` side of this node is unexplored: its bound covers it.
                lower = lower.min(floor);
                break;
            }
            self.r.exclude(p);
            self.zlog.push(p);
            info = NodeInfo {
                parent: id,
                depth: info.depth + 1,
                branched: Some((p, false, floor)),
            };
            if self.suspended() {
                self.push_open(floor, None, here);
                lower = lower.min(floor);
                break;
            }
        }
        if plain_here {
            self.plain -= 1;
        }
        self.zlog.truncate(zstart);
        self.r.undo(entry);
        // A node below closed (or the dive is suspended or stopped).
        self.plunged = true;
        let tol = self.tol(cutoff);
        Sub {
            best,
            lower: lower.max(own).min(cutoff - tol),
        }
    }

    /// The binary to branch on among the open ones of `cands` (`hint`: the relaxation's).
    fn pick(&self, cands: &[usize], hint: Option<usize>) -> Option<usize> {
        let hinted = hint.filter(|p| cands.contains(p));
        let argmax = |score: &dyn Fn(usize) -> f64| -> Option<usize> {
            let mut best: Option<(usize, f64)> = None;
            for &k in cands {
                if !self.r.is_open(k) {
                    continue;
                }
                let s = score(k);
                let s = if s.is_nan() { f64::NEG_INFINITY } else { s };
                if best.is_none_or(|(b, bs)| s > bs || (s == bs && k < b)) {
                    best = Some((k, s));
                }
            }
            best.map(|(k, _)| k)
        };
        match self.o.branching {
            BranchRule::Hint => hinted,
            _ if hinted.is_none() => None,
            BranchRule::MostPromising => argmax(&|k| -self.r.cost(k)),
            BranchRule::MostFractional => {
                let s = self.r.scores();
                if s.len() == self.r.binaries() {
                    argmax(&|k| s[k]).filter(|&k| s[k] > 0.0).or(hinted)
                } else {
                    hinted
                }
            }
            BranchRule::Pseudocost => argmax(&|k| self.pseudo.score(k, self.r.cost(k))),
            BranchRule::FirstOpen => cands.iter().copied().filter(|&k| self.r.is_open(k)).min(),
        }
    }

    /// Solves independent blocks one by one (smallest first) from a node of value `base`:
    /// the optimum is `base` plus the sum of each block's best change. Block `g` is searched
    /// with the cutoff left by the others' exact changes (solved) or optimistic ones
    /// (`−relief`, not yet solved); when one finds nothing below it, neither can the node.
    /// Returns the best completion below `cutoff`, if any, and a lower bound on the node.
    fn decomposed(
        &mut self,
        mut groups: Vec<Block>,
        base: f64,
        cutoff: f64,
    ) -> (Option<(f64, Vec<usize>)>, f64) {
        groups.sort_by_key(|g| g.vars.len());
        let mut delta: Vec<f64> = groups.iter().map(|g| -g.relief).collect();
        let mut sel: Vec<usize> = Vec::new();
        for (i, Block { vars: cands, .. }) in groups.iter().enumerate() {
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
                    // Nothing below the cutoff (or stopped): `sub.lower` bounds block `i`.
                    return (None, low);
                }
            }
        }
        let total = base + delta.iter().sum::<f64>();
        if total < cutoff {
            // Each block's best holds the node's own ones too.
            sel.sort_unstable();
            sel.dedup();
            (Some((total, sel)), total)
        } else {
            (None, total)
        }
    }

    #[inline]
    fn record(&mut self, id: u64, info: NodeInfo, bound: f64, outcome: &'static str, inc: f64) {
        if self.o.record_nodes {
            self.stats.push(NodeStat {
                id,
                parent: (id > 1).then_some(info.parent),
                depth: info.depth,
                bound,
                outcome,
                incumbent: inc,
                global_bound: f64::NAN,
                time_ms: self.clock.elapsed_ms(),
            });
        }
    }
}

/// Pseudocost bookkeeping: average bound gain per branching direction.
struct Pseudo {
    up: Vec<(f64, u32)>,
    down: Vec<(f64, u32)>,
}

impl Pseudo {
    fn new(m: usize) -> Self {
        Self {
            up: vec![(0.0, 0); m],
            down: vec![(0.0, 0); m],
        }
    }

    fn record(&mut self, var: usize, one: bool, gain: f64) {
        let side = if one { &mut self.up } else { &mut self.down };
        if let Some(e) = side.get_mut(var)
            && gain.is_finite()
        {
            e.0 += gain.max(0.0);
            e.1 += 1;
        }
    }

    fn score(&self, var: usize, cost: f64) -> f64 {
        let mean = |e: Option<&(f64, u32)>| match e {
            Some(&(s, n)) if n > 0 => s / f64::from(n),
            _ => cost.abs(),
        };
        mean(self.up.get(var)).max(1e-12) * mean(self.down.get(var)).max(1e-12)
    }
}
