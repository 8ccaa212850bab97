//! The closed-form pair relaxation of one axis's problem (Eq. 8): exact energies of fixed
//! selections in closed form, and a cheap valid lower bound on every completion of a partial
//! selection. It implements [`miqp::Relaxation`](crate::miqp::Relaxation), so one axis is
//! solved by miqp's branch-and-bound ([`crate::miqp::solve_with`]).
//!
//! # Closed form for fixed binaries
//! With the selected pairs fixed, the constraints are only `x_a = −x_b`, `y_a = y_b` (and the
//! optional H/V `x_s = x_t`, `y_s = y_t`), so the QP splits into connected components:
//! - **y**: a component's vertices share one `y`, the weighted mean of their `y0`;
//! - **x**: a component has sign labels `s_v = ±1` with `x_v = s_v·t`, and
//!   `t = Σ w s x0 / Σ w`; when the x-constraints form an odd cycle (a parity conflict), the
//!   only solution is `x = 0` on the whole component (pinned to the axis).
//!
//! A union-find with parity and an undo log ([`Dsu`](super::union_find::Dsu)) keeps the component sums
//! `(Σw, Σ w s x0, Σ w x0², conflict)` and the total energy, so adding a pair and taking it back
//! costs a few `find`s.
//!
//! # The bound
//! Let `F1` be the selected pairs and `V1` the vertices of non-trivial components (per
//! coordinate). For any completion `S = F1 ∪ T`:
//! 1. the energy on `V1` is at least `E(F1)`: those vertices still satisfy all of `F1`'s
//!    constraints, which involve no other vertex;
//! 2. a vertex `v ∉ V1` lies in at most `c_v` pairs of `T`, where `c_v` is the number of its
//!    incident edges that are *alive* (unused and with an open candidate), since every pair
//!    uses both endpoints of each of its two edges and each edge is in at most one pair. So
//!    `Σ_{v∉V1} w_v d_v² ≥ Σ_{p∈T} s'_p`, where `s'_p` is the least energy of `p`'s own
//!    constraints counting vertex `v ∉ V1` with weight `w_v / c_v` and `V1` vertices with 0.
//!    (In the code the points are the current components — "super-vertices" of weight `W`
//!    and count `c` of incident alive edges — and a pair claims `k·W/c` of a super-vertex that
//!    `k ∈ {1, 2}` of its own edges touch: each alive edge is in at most one pair of `T`, so
//!    the claims on a super-vertex never exceed `W`. `k = 2` happens for pairs of adjacent
//!    edges, whose shared vertex then counts with its full weight instead of half.)
//!
//! Hence `bound = E(F1) + λ(P − |F1|) − max_{T compatible} Σ_{p∈T} (λ − s'_p)`, and the max is a
//! maximum-weight matching on the polygon edges (pair = graph edge), bounded above by any
//! dual `y_e ≥ 0` with `y_i + y_j ≥ (λ − s'_p)⁺` for every open pair: we start from
//! `y_e = ½ max_{p∋e} (λ − s'_p)⁺` and tighten by coordinate descent; when that does not
//! reach the caller's cutoff, an optimal dual of the fractional matching LP replaces it (half
//! the maximum assignment on the bipartite double cover, solved on its positive-gain pairs
//! only by the sparse assignment of [`crate::matching`]). `brute_force`
//! tests check `bound ≤` the optimum of every completion on small instances
//! (`tests::bound_is_below_every_completion_by_brute_force`).
//!
//! # Incremental evaluation
//! A child node differs from its parent by one selected pair, a re-bound after fixing by a
//! few excluded pairs, so most `s'_p` are unchanged: each vertex keeps the inputs `s'_p`
//! reads of it (component root, parity, weight, mean, conflict flag and alive-edge count,
//! per coordinate) and when they last changed, and a pair's cached `s'_p` is reused while
//! none of its four vertices changed since it was computed (exact: the same inputs give the
//! same value). A re-bound after exclusions whose open pairs all keep their gains, and whose
//! excluded pairs all had positive reduced cost, reuses the last LP-optimal dual (still
//! feasible, and still optimal since no optimal LP solution uses such a pair).
//!
//! # Reduced costs and independent groups
//! The dual also bounds completions that select a given open pair `p`: they cost at least
//! `bound + y_{e₀} + y_{e₁} − (λ − s'_p)` ([`PairRelaxation::reduced_cost`]). And the open pairs fall
//! into groups that touch disjoint sets of components ([`PairRelaxation::components`]): the energy of
//! a completion is the sum of what each group's pairs add, so the search solves groups
//! separately (miqp's independent blocks, [`crate::miqp::Block`]).

use super::hypotheses::{PairCandidate, Problem};
use super::union_find::Dsu;
use crate::matching::SparseAssignment;
use crate::miqp::{Block, Incumbent, NodeBound, Relaxation};

/// State of a candidate pair during the search.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum PairState {
    /// Not decided.
    Free,
    /// Selected (`z = 1`).
    One,
    /// Excluded (`z = 0`).
    Zero,
}

/// The search state of one axis's problem: selected and excluded pairs, the two component
/// structures and scratch for bounds.
#[derive(Clone, Debug)]
pub(crate) struct PairRelaxation<'a> {
    /// The problem.
    pub(crate) problem: &'a Problem,
    dx: Dsu,
    dy: Dsu,
    /// Per candidate, its state.
    pub(crate) state: Vec<PairState>,
    /// Selected and excluded candidates in the order made (the undo log of the state).
    sel_log: Vec<usize>,
    zero_log: Vec<usize>,
    /// Per edge, whether a selected pair uses it.
    edge_used: Vec<bool>,
    /// Number of selected pairs.
    selected: usize,
    // scratch
    gain: Vec<f64>,
    dual: Vec<f64>,
    rx: Vec<(usize, bool)>,
    ry: Vec<usize>,
    cx: Vec<u32>,
    cy: Vec<u32>,
    top: Vec<(f64, usize, f64)>,
    /// Unclamped optimistic gain `λ − s'_p` of the last bound's open candidates.
    slack: Vec<f64>,
    /// Stamp of the last bound evaluation, and per edge / candidate the stamp it was last
    /// touched with (so a bound over a subset of candidates resets only what it uses).
    stamp: u32,
    e_stamp: Vec<u32>,
    g_stamp: Vec<u32>,
    v_stamp: Vec<u32>,
    /// Alive edges of the last bound evaluation.
    elist: Vec<usize>,
    /// Scratch union-find over super-vertex ids (`x` roots `r`, `y` roots `n + r`).
    cpar: Vec<u32>,
    /// Per edge, its index in `elist` (LP dual), and the LP's double-cover edges.
    eidx: Vec<u32>,
    wedges: Vec<(usize, usize, f64)>,
    lp: SparseAssignment,
    /// Per super-vertex id, its group while grouping (`u32::MAX`: none yet).
    cslot: Vec<u32>,
    /// Vertices touched by the last bound evaluation.
    vlist: Vec<usize>,
    /// Incremental standalone costs: per vertex the inputs `s'_p` reads of it ([`VKey`]) as
    /// of the last evaluation that touched it and the evaluation (`tick`) that last changed
    /// them; per candidate its cached `s'_p` and the evaluation that computed it. A cached
    /// `s'_p` is reused while none of its four vertices' keys changed since.
    vkey: Vec<VKey>,
    vtime: Vec<u64>,
    qcost: Vec<f64>,
    ctime: Vec<u64>,
    tick: u64,
    /// Per alive edge (index in `elist`), its open positive-gain pairs as `(other end's
    /// index, gain)` in CSR form (`adj[adj_start[i]..adj_start[i + 1]]`).
    adj_start: Vec<usize>,
    adj: Vec<(u32, f64)>,
    lps: LpScratch,
    /// Selections and take-backs so far (identifies the component structure), and of the
    /// last bound evaluation: this count, its candidates, and whether its dual was
    /// LP-optimal (see [`PairRelaxation::bound_on`] on re-bounding after fixing).
    moves: u64,
    last_moves: u64,
    last_cands: Vec<usize>,
    last_lp: bool,
    /// Evaluations that reused the last dual.
    reuses: u64,
}

/// Everything `s'_p` reads of one of its vertices: per coordinate the vertex's component
/// root, (in `x`) its parity, the component's weight, mean and conflict flag, and the
/// number of alive edges touching the component.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct VKey {
    xr: u32,
    xp: bool,
    xw: f64,
    xmu: f64,
    xc: bool,
    xn: u32,
    yr: u32,
    yw: f64,
    ymu: f64,
    yc: bool,
    yn: u32,
}

/// Reused buffers of the LP dual.
#[derive(Clone, Debug, Default)]
struct LpScratch {
    /// The LP's dual per alive edge (index in `elist`).
    y: Vec<f64>,
}

impl<'a> PairRelaxation<'a> {
    /// The root state (nothing selected; H/V constraints applied).
    pub(crate) fn new(problem: &'a Problem) -> Self {
        let n = problem.vertex_count();
        let mut dx = Dsu::with_bounds(&problem.w, &problem.x0, problem.coord_bound);
        let mut dy = Dsu::with_bounds(&problem.w, &problem.y0, problem.coord_bound);
        for &(s, t) in &problem.hv_x {
            dx.union(s, t, false);
        }
        for &(s, t) in &problem.hv_y {
            dy.union(s, t, false);
        }
        let m = problem.edge_count();
        let k = problem.candidates.len();
        Self {
            problem,
            dx,
            dy,
            state: vec![PairState::Free; k],
            sel_log: Vec::new(),
            zero_log: Vec::new(),
            edge_used: vec![false; m],
            selected: 0,
            gain: vec![0.0; k],
            dual: vec![0.0; m],
            rx: vec![(0, false); n],
            ry: vec![0; n],
            cx: vec![0; n],
            cy: vec![0; n],
            top: vec![(0.0, usize::MAX, 0.0); m],
            slack: vec![0.0; k],
            stamp: 0,
            e_stamp: vec![0; m],
            g_stamp: vec![0; k],
            v_stamp: vec![0; n],
            elist: Vec::new(),
            cpar: (0..2 * n as u32).collect(),
            cslot: vec![u32::MAX; 2 * n],
            eidx: vec![0; m],
            wedges: Vec::new(),
            lp: SparseAssignment::default(),
            vlist: Vec::new(),
            vkey: vec![VKey::default(); n],
            vtime: vec![0; n],
            qcost: vec![0.0; k],
            ctime: vec![0; k],
            tick: 0,
            adj_start: Vec::new(),
            adj: Vec::new(),
            lps: LpScratch::default(),
            moves: 0,
            last_moves: u64::MAX,
            last_cands: Vec::new(),
            last_lp: false,
            reuses: 0,
        }
    }

    /// Deformation energy `E_d` of the current selection (exact).
    pub(crate) fn energy(&self) -> f64 {
        self.dx.energy() + self.dy.energy()
    }

    /// Eq. 8 value of the current selection.
    pub(crate) fn value(&self) -> f64 {
        self.energy() + self.problem.lambda * (self.problem.candidates.len() - self.selected) as f64
    }

    /// Whether candidate `p` can still be selected (free and both edges unused).
    pub(crate) fn is_open(&self, p: usize) -> bool {
        self.state.get(p) == Some(&PairState::Free)
            && self.problem.candidates[p]
                .edges
                .iter()
                .all(|&e| !self.edge_used.get(e).copied().unwrap_or(true))
    }

    /// Undo marks of the two structures.
    pub(crate) fn mark(&self) -> (usize, usize) {
        (self.dx.mark(), self.dy.mark())
    }

    /// Selects candidate `p` (caller checks [`PairRelaxation::is_open`]); undo with [`PairRelaxation::deselect`].
    pub(crate) fn select(&mut self, p: usize) {
        let c = self.problem.candidates[p];
        for (a, b) in c.matches {
            self.dx.union(a, b, true);
            self.dy.union(a, b, false);
        }
        for e in c.edges {
            self.edge_used[e] = true;
        }
        self.state[p] = PairState::One;
        self.sel_log.push(p);
        self.selected += 1;
        self.moves += 1;
    }

    /// Takes back [`PairRelaxation::select`] of `p` done at `mark`.
    #[cfg(test)]
    pub(crate) fn deselect(&mut self, p: usize, mark: (usize, usize)) {
        self.dx.rollback(mark.0);
        self.dy.rollback(mark.1);
        let c = self.problem.candidates[p];
        for e in c.edges {
            self.edge_used[e] = false;
        }
        self.state[p] = PairState::Free;
        if let Some(i) = self.sel_log.iter().rposition(|&q| q == p) {
            self.sel_log.remove(i);
        }
        self.selected -= 1;
        self.moves += 1;
    }

    /// Energy increase if `p` were added now (exact), leaving the state unchanged (only the
    /// union-finds are touched, and rolled back).
    pub(crate) fn marginal(&mut self, p: usize) -> f64 {
        let before = self.energy();
        let (mx, my) = self.mark();
        for (a, b) in self.problem.candidates[p].matches {
            self.dx.union(a, b, true);
            self.dy.union(a, b, false);
        }
        let after = self.energy();
        self.dx.rollback(mx);
        self.dy.rollback(my);
        after - before
    }

    /// Optimal vertex positions of the current selection, `(x, y)`.
    pub(crate) fn positions(&self) -> (Vec<f64>, Vec<f64>) {
        (self.dx.solution(), self.dy.solution())
    }

    /// Selected candidate ids (ascending).
    pub(crate) fn selection(&self) -> Vec<usize> {
        (0..self.state.len())
            .filter(|&p| self.state[p] == PairState::One)
            .collect()
    }

    /// The lower bound of the module docs on every completion of the current selection.
    #[cfg(test)]
    pub(crate) fn bound(&mut self) -> NodeBound {
        let all: Vec<usize> = (0..self.problem.candidates.len()).collect();
        self.bound_on(&all, f64::INFINITY)
    }

    /// Whether candidate `p` is free and both its edges are unused.
    #[inline]
    fn open_now(&self, p: usize) -> bool {
        let c = &self.problem.candidates[p];
        self.state[p] == PairState::Free
            && !self.edge_used[c.edges[0]]
            && !self.edge_used[c.edges[1]]
    }

    /// [`PairRelaxation::bound`] over the completions that select only candidates of `cands` (the
    /// others stay unselected). The relief (the matching dual `Σ y_e`) is over the alive
    /// edges of `cands`; [`PairRelaxation::reduced_cost`] and [`PairRelaxation::components`] read this
    /// evaluation's scratch.
    ///
    /// The dual is first tightened by coordinate descent; unless that already puts the bound
    /// at or above `cutoff`, it is replaced by an optimal dual of the fractional matching LP
    /// (half the maximum assignment on the bipartite double cover of the alive edges:
    /// `y_e = (u_e + v_e) / 2` from the assignment's potentials, feasible because the double
    /// cover has both orientations of every pair and a zero-weight self-assignment per edge).
    pub(crate) fn bound_on(&mut self, cands: &[usize], cutoff: f64) -> NodeBound {
        let pr = self.problem;
        let lambda = pr.lambda;
        self.stamp = self.stamp.wrapping_add(1);
        if self.stamp == 0 {
            self.e_stamp.iter_mut().for_each(|s| *s = 0);
            self.g_stamp.iter_mut().for_each(|s| *s = 0);
            self.v_stamp.iter_mut().for_each(|s| *s = 0);
            self.stamp = 1;
        }
        let stamp = self.stamp;
        self.tick += 1;
        let tick = self.tick;
        self.vlist.clear();
        // Super-vertices of the vertices `cands` touch (counts reset).
        for &p in cands {
            for e in pr.candidates[p].edges {
                let (s, t) = pr.edge_vertices[e];
                for v in [s, t] {
                    if self.v_stamp[v] == stamp {
                        continue;
                    }
                    self.v_stamp[v] = stamp;
                    self.vlist.push(v);
                    self.rx[v] = self.dx.find(v);
                    self.ry[v] = self.dy.find(v).0;
                    self.cx[self.rx[v].0] = 0;
                    self.cy[self.ry[v]] = 0;
                }
            }
        }
        // Alive edges: unused and with an open candidate of `cands`; counted once each.
        self.elist.clear();
        for &p in cands {
            if !self.open_now(p) {
                continue;
            }
            for e in pr.candidates[p].edges {
                if self.e_stamp[e] == stamp {
                    continue;
                }
                self.e_stamp[e] = stamp;
                self.elist.push(e);
                let (s, t) = pr.edge_vertices[e];
                let (a, b) = (self.rx[s].0, self.rx[t].0);
                self.cx[a] += 1;
                if b != a {
                    self.cx[b] += 1;
                }
                let (a, b) = (self.ry[s], self.ry[t]);
                self.cy[a] += 1;
                if b != a {
                    self.cy[b] += 1;
                }
            }
        }
        // What changed since each vertex's last evaluation.
        for &v in &self.vlist {
            let ((xr, xp), yr) = (self.rx[v], self.ry[v]);
            let (xw, xmu, xc) = self.dx.root_info(xr);
            let (yw, ymu, yc) = self.dy.root_info(yr);
            let key = VKey {
                xr: xr as u32,
                xp,
                xw,
                xmu,
                xc,
                xn: self.cx[xr],
                yr: yr as u32,
                yw,
                ymu,
                yc,
                yn: self.cy[yr],
            };
            if key != self.vkey[v] {
                self.vkey[v] = key;
                self.vtime[v] = tick;
            }
        }
        // Re-bounding after fixing (same structure and candidates, only exclusions since):
        // when every open pair keeps its gain and every pair closed since had slack in the
        // last (LP-optimal) dual, that dual stays feasible, and optimal — the LP's optimal
        // primal never uses a pair with positive reduced cost, so removing such pairs leaves
        // the LP optimum unchanged — and the dual is reused instead of re-solved.
        let mut reuse =
            self.last_lp && self.moves == self.last_moves && self.last_cands.as_slice() == cands;
        let mut best: Option<(f64, usize)> = None;
        for &p in cands {
            self.g_stamp[p] = stamp;
            let (old_slack, old_gain) = (self.slack[p], self.gain[p]);
            if !self.open_now(p) {
                if reuse && old_slack != f64::NEG_INFINITY && old_gain > 0.0 {
                    let [e0, e1] = pr.candidates[p].edges;
                    // (Beyond round-off: a pair an optimal LP solution uses has slack ≈ 0.)
                    reuse &= self.dual[e0] + self.dual[e1] - old_gain > 1e-9 * lambda.max(1.0);
                }
                self.gain[p] = 0.0;
                self.slack[p] = f64::NEG_INFINITY;
                continue;
            }
            let c = &pr.candidates[p];
            let (e0, e1) = (pr.edge_vertices[c.edges[0]], pr.edge_vertices[c.edges[1]]);
            let changed = [e0.0, e0.1, e1.0, e1.1]
                .iter()
                .any(|&v| self.vtime[v] > self.ctime[p]);
            let s = if self.ctime[p] == 0 || changed {
                let s = self.quotient_cost(c);
                self.qcost[p] = s;
                self.ctime[p] = tick;
                s
            } else {
                self.qcost[p]
            };
            self.slack[p] = lambda - s;
            let g = (lambda - s).max(0.0);
            reuse &= old_slack != f64::NEG_INFINITY && g == old_gain;
            self.gain[p] = g;
            if g > 0.0 && best.is_none_or(|(bg, _)| g > bg) {
                best = Some((g, p));
            }
        }
        let relief = if reuse {
            self.reuses += 1;
            self.elist.iter().map(|&e| self.dual[e]).sum()
        } else {
            self.fresh_dual(cands, cutoff)
        };
        self.last_lp = reuse || self.value() - relief < cutoff;
        self.last_moves = self.moves;
        self.last_cands.clear();
        self.last_cands.extend_from_slice(cands);
        // Regret branching: the pair whose gain most exceeds the best alternatives of its two
        // edges (`top[e]` = best gain on `e`, its pair, second-best gain).
        for &e in &self.elist {
            self.top[e] = (0.0, usize::MAX, 0.0);
        }
        for &p in cands {
            let g = self.gain[p];
            if g <= 0.0 {
                continue;
            }
            for e in pr.candidates[p].edges {
                let t = &mut self.top[e];
                if g > t.0 {
                    *t = (g, p, t.0);
                } else if g > t.2 {
                    t.2 = g;
                }
            }
        }
        let top = &self.top;
        let mut pick: Option<(f64, usize)> = None;
        for &p in cands {
            let g = self.gain[p];
            if g <= 0.0 {
                continue;
            }
            let c = &pr.candidates[p];
            let alt = |e: usize| if top[e].1 == p { top[e].2 } else { top[e].0 };
            let score = 1.5 * g - alt(c.edges[0]) - alt(c.edges[1]);
            if pick.is_none_or(|(b, _)| score > b) {
                pick = Some((score, p));
            }
        }
        NodeBound::new(self.value() - relief, pick.or(best).map(|(_, p)| p))
    }

    /// The matching dual on the alive edges of the current evaluation from scratch:
    /// coordinate descent, then the LP unless that already reaches `cutoff`; returns its sum.
    fn fresh_dual(&mut self, cands: &[usize], cutoff: f64) -> f64 {
        let pr = self.problem;
        // The positive-gain pairs per alive edge (CSR over `elist` indices).
        let m = self.elist.len();
        for (i, &e) in self.elist.iter().enumerate() {
            self.eidx[e] = i as u32;
        }
        self.adj_start.clear();
        self.adj_start.resize(m + 2, 0);
        for &p in cands {
            if self.gain[p] > 0.0 {
                for e in pr.candidates[p].edges {
                    self.adj_start[self.eidx[e] as usize + 2] += 1;
                }
            }
        }
        for i in 0..m {
            self.adj_start[i + 2] += self.adj_start[i + 1];
        }
        self.adj.clear();
        self.adj.resize(self.adj_start[m + 1], (0, 0.0));
        for &p in cands {
            let g = self.gain[p];
            if g > 0.0 {
                let [a, b] = pr.candidates[p].edges.map(|e| self.eidx[e] as usize);
                self.adj[self.adj_start[a + 1]] = (b as u32, g);
                self.adj_start[a + 1] += 1;
                self.adj[self.adj_start[b + 1]] = (a as u32, g);
                self.adj_start[b + 1] += 1;
            }
        }
        self.adj_start.truncate(m + 1);
        // Dual of the matching: y_i + y_j ≥ g_p.
        for (i, &e) in self.elist.iter().enumerate() {
            let nb = &self.adj[self.adj_start[i]..self.adj_start[i + 1]];
            self.dual[e] = 0.5 * nb.iter().fold(0.0f64, |m, a| m.max(a.1));
        }
        for _sweep in 0..2 {
            for (i, &e) in self.elist.iter().enumerate() {
                let mut need: f64 = 0.0;
                for &(j, g) in &self.adj[self.adj_start[i]..self.adj_start[i + 1]] {
                    need = need.max(g - self.dual[self.elist[j as usize]]);
                }
                self.dual[e] = need;
            }
        }
        let mut relief: f64 = self.elist.iter().map(|&e| self.dual[e]).sum();
        // The LP whenever coordinate descent does not reach the cutoff: even when it cannot
        // prune, its optimal dual sharpens reduced-cost fixing and the groups' reliefs.
        if self.value() - relief < cutoff {
            relief = relief.min(self.lp_dual(cands));
        }
        relief
    }

    /// Replaces `dual` on the alive edges by an optimal dual of the fractional matching LP
    /// (made exactly feasible against round-off) when it is smaller, and returns its sum.
    fn lp_dual(&mut self, cands: &[usize]) -> f64 {
        let pr = self.problem;
        let m = self.elist.len();
        let old: f64 = self.elist.iter().map(|&e| self.dual[e]).sum();
        // One assignment over all alive edges: each search stays in its root's connected
        // component of the positive-gain pairs, so this is the per-component optimum.
        self.wedges.clear();
        for i in 0..m {
            for &(j, g) in &self.adj[self.adj_start[i]..self.adj_start[i + 1]] {
                self.wedges.push((i, j as usize, g));
            }
        }
        if self.wedges.is_empty() {
            return old;
        }
        self.lp.solve(m, &self.wedges);
        let (u, v) = (&self.lp.u, &self.lp.v);
        let y = &mut self.lps.y;
        y.clear();
        y.extend((0..m).map(|i| (0.5 * (u[i] + v[i])).max(0.0)));
        // Exact feasibility: raise one end of any pair the round-off left short.
        for &p in cands {
            let g = self.gain[p];
            if g > 0.0 {
                let [a, b] = pr.candidates[p].edges.map(|e| self.eidx[e] as usize);
                let short = g - y[a] - y[b];
                if short > 0.0 {
                    y[a] += short;
                }
            }
        }
        let sum: f64 = y.iter().sum();
        if sum < old {
            for (i, &e) in self.elist.iter().enumerate() {
                self.dual[e] = y[i];
            }
            sum
        } else {
            old
        }
    }

    /// After [`PairRelaxation::bound_on`]: a lower bound on how much more than that bound every
    /// completion selecting the open candidate `p` costs, `y_{e₀} + y_{e₁} − (λ − s'_p) ≥ 0`
    /// (the dual stays feasible for the matchings that avoid `p`'s edges, whose dual
    /// variables drop out). `+∞` for candidates that were not open.
    pub(crate) fn reduced_cost(&self, p: usize) -> f64 {
        let c = &self.problem.candidates[p];
        let s = self.slack[p];
        if s == f64::NEG_INFINITY {
            return f64::INFINITY;
        }
        (self.dual[c.edges[0]] + self.dual[c.edges[1]] - s).max(0.0)
    }

    /// After [`PairRelaxation::bound_on`]`(cands)`: the open candidates of `cands` (state
    /// [`PairState::Free`], both edges unused) grouped into independent subproblems, each
    /// with its relief (`Σ y_e` over its alive edges). Two candidates are in one group when
    /// they are linked by a chain of candidates sharing a super-vertex (a current component,
    /// in `x` or `y`), so the energy of a completion is the sum over groups of what each
    /// group's selected candidates add: the subproblems can be solved one by one. Groups
    /// and their members are in ascending order of their smallest candidate.
    pub(crate) fn components(&mut self, cands: &[usize]) -> Vec<Block> {
        let pr = self.problem;
        let n = pr.vertex_count();
        let ids = |o: &Self, p: usize| {
            let c = &pr.candidates[p];
            let (s0, t0) = pr.edge_vertices[c.edges[0]];
            let (s1, t1) = pr.edge_vertices[c.edges[1]];
            let mut out = [0usize; 8];
            for (k, v) in [s0, t0, s1, t1].into_iter().enumerate() {
                out[2 * k] = o.rx[v].0;
                out[2 * k + 1] = n + o.ry[v];
            }
            out
        };
        fn find(par: &mut [u32], mut v: usize) -> usize {
            while par[v] as usize != v {
                let g = par[par[v] as usize];
                par[v] = g;
                v = g as usize;
            }
            v
        }
        let open: Vec<usize> = cands
            .iter()
            .copied()
            .filter(|&p| self.open_now(p))
            .collect();
        for &p in &open {
            for id in ids(self, p) {
                self.cpar[id] = id as u32;
                self.cslot[id] = u32::MAX;
            }
        }
        for &p in &open {
            let l = ids(self, p);
            let r0 = find(&mut self.cpar, l[0]);
            for &id in &l[1..] {
                let r = find(&mut self.cpar, id);
                if r != r0 {
                    self.cpar[r] = r0 as u32;
                }
            }
        }
        // Group by root, in order of first appearance (deterministic).
        let mut groups: Vec<Block> = Vec::new();
        for &p in &open {
            let id0 = ids(self, p)[0];
            let r = find(&mut self.cpar, id0);
            if self.cslot[r] == u32::MAX {
                self.cslot[r] = groups.len() as u32;
                groups.push(Block {
                    vars: Vec::new(),
                    relief: 0.0,
                });
            }
            groups[self.cslot[r] as usize].vars.push(p);
        }
        for &e in &self.elist {
            let (s, _) = pr.edge_vertices[e];
            let r = find(&mut self.cpar, self.rx[s].0);
            if let Some(g) = groups.get_mut(self.cslot[r] as usize) {
                g.relief += self.dual[e];
            }
        }
        groups
    }

    /// `s''_p`: least energy increase of one pair's matches on the quotient problem whose
    /// points are the current components (weight `W / c`, position = the component's mean,
    /// pinned at 0 on a parity conflict), using `rx/ry/cx/cy` of the current node.
    fn quotient_cost(&self, cand: &PairCandidate) -> f64 {
        (0..2)
            .map(|coord| {
                self.quotient_fast(cand, coord)
                    .unwrap_or_else(|| self.quotient_general(cand, coord))
            })
            .sum()
    }

    /// [`PairRelaxation::quotient_cost`]'s part in one coordinate (`0`: x, `1`: y) when the pair's
    /// four vertices are in four distinct super-vertices (the common case), else `None`.
    fn quotient_fast(&self, cand: &PairCandidate, coord: usize) -> Option<f64> {
        let matches = &cand.matches;
        let mut total = 0.0;
        // Fast path: four distinct super-vertices, so each is touched by one of the
        // pair's edges (a claim of `W / c`) and the two matches are independent
        // two-point problems: `ω_a ω_b / (ω_a + ω_b) · (μ_a ∓ μ_b)²`, or `Σ ω μ²` of the
        // free ends when one is pinned at the axis.
        let info = |v: usize| {
            if coord == 0 {
                let (r, par) = self.rx[v];
                let (w, mu, pinned) = self.dx.root_info(r);
                (r, par, w, mu, pinned, self.cx[r])
            } else {
                let r = self.ry[v];
                let (w, mu, pinned) = self.dy.root_info(r);
                (r, false, w, mu, pinned, self.cy[r])
            }
        };
        let [(a, b), (c, d)] = *matches;
        let q = [info(a), info(b), info(c), info(d)];
        let distinct = (0..4).all(|i| (i + 1..4).all(|j| q[i].0 != q[j].0));
        if distinct {
            for (i, j) in [(0, 1), (2, 3)] {
                let (qa, qb) = (q[i], q[j]);
                let om = |x: (usize, bool, f64, f64, bool, u32)| {
                    if x.5 == 0 { 0.0 } else { x.2 / x.5 as f64 }
                };
                let (oa, ob) = (om(qa), om(qb));
                total += if qa.4 || qb.4 {
                    let free = |x: (usize, bool, f64, f64, bool, u32), o: f64| {
                        if x.4 { 0.0 } else { o * x.3 * x.3 }
                    };
                    free(qa, oa) + free(qb, ob)
                } else if oa + ob > 0.0 {
                    // x: `x_a = −x_b` (odd) unless the parities flip it; y: `y_a = y_b`.
                    let flip = coord == 0 && !(qa.1 ^ qb.1);
                    let dmu = if flip { qa.3 + qb.3 } else { qa.3 - qb.3 };
                    oa * ob / (oa + ob) * dmu * dmu
                } else {
                    0.0
                };
            }
            return Some(total);
        }
        None
    }

    /// [`PairRelaxation::quotient_cost`]'s part in one coordinate, in general: a local union-find
    /// with parity over the ≤ 4 super-vertices the pair's matches join.
    fn quotient_general(&self, cand: &PairCandidate, coord: usize) -> f64 {
        let matches = &cand.matches;
        let ends = cand.edges.map(|e| self.problem.edge_vertices[e]);
        let mut total = 0.0;
        // Local union-find over ≤ 4 super-vertices.
        let mut ids = [usize::MAX; 4];
        let mut n = 0usize;
        let mut local = [(0usize, 0usize, false); 2];
        for (k, &(a, b)) in matches.iter().enumerate() {
            let (ra, rb, odd) = if coord == 0 {
                let ((ra, pa), (rb, pb)) = (self.rx[a], self.rx[b]);
                (ra, rb, !(pa ^ pb))
            } else {
                (self.ry[a], self.ry[b], false)
            };
            let mut idx = |r: usize| {
                for (i, &u) in ids.iter().enumerate().take(n) {
                    if u == r {
                        return i;
                    }
                }
                ids[n] = r;
                n += 1;
                n - 1
            };
            local[k] = (idx(ra), idx(rb), odd);
        }
        let mut par = [0usize, 1, 2, 3];
        let mut podd = [false; 4];
        let mut conflict = [false; 4];
        let find = |par: &[usize; 4], podd: &[bool; 4], mut v: usize| {
            let mut p = false;
            while par[v] != v {
                p ^= podd[v];
                v = par[v];
            }
            (v, p)
        };
        for &(a, b, odd) in &local {
            let (ra, pa) = find(&par, &podd, a);
            let (rb, pb) = find(&par, &podd, b);
            if ra == rb {
                if (pa ^ pb) != odd {
                    conflict[ra] = true;
                }
            } else {
                par[rb] = ra;
                podd[rb] = pa ^ pb ^ odd;
                conflict[ra] |= conflict[rb];
            }
        }
        // (Σω, Σ ω s μ, Σ ω μ²) per local root; pinned super-vertices force 0.
        let mut agg = [(0.0f64, 0.0f64, 0.0f64); 4];
        for (i, &r) in ids.iter().enumerate().take(n) {
            let (lr, s) = find(&par, &podd, i);
            let (w, mu, pinned, cnt) = if coord == 0 {
                let (w, mu, c) = self.dx.root_info(r);
                (w, mu, c, self.cx[r])
            } else {
                let (w, mu, c) = self.dy.root_info(r);
                (w, mu, c, self.cy[r])
            };
            // How many of this pair's (alive) edges touch the super-vertex: the pair may
            // claim that many of its `cnt` shares.
            let root = |v: usize| {
                if coord == 0 { self.rx[v].0 } else { self.ry[v] }
            };
            let k = ends
                .iter()
                .filter(|&&(s, t)| root(s) == r || root(t) == r)
                .count();
            if pinned {
                conflict[lr] = true;
                continue;
            }
            let om = if cnt == 0 {
                0.0
            } else {
                w * k.min(cnt as usize) as f64 / cnt as f64
            };
            let sm = if s { -mu } else { mu };
            agg[lr].0 += om;
            agg[lr].1 += om * sm;
            agg[lr].2 += om * mu * mu;
        }
        for r in 0..n {
            if par[r] != r {
                continue;
            }
            let (w, s, ss) = agg[r];
            total += if conflict[r] {
                ss
            } else if w > 0.0 {
                (ss - s * s / w).max(0.0)
            } else {
                0.0
            };
        }
        total
    }
}

impl Relaxation for PairRelaxation<'_> {
    /// The two union-finds' undo marks and the lengths of the selection and exclusion logs.
    type Mark = (usize, usize, usize, usize);

    fn binaries(&self) -> usize {
        self.problem.candidates.len()
    }

    fn mark(&self) -> Self::Mark {
        (
            self.dx.mark(),
            self.dy.mark(),
            self.sel_log.len(),
            self.zero_log.len(),
        )
    }

    fn undo(&mut self, mark: Self::Mark) {
        while self.zero_log.len() > mark.3 {
            if let Some(p) = self.zero_log.pop() {
                self.state[p] = PairState::Free;
            }
        }
        while self.sel_log.len() > mark.2 {
            if let Some(p) = self.sel_log.pop() {
                for e in self.problem.candidates[p].edges {
                    self.edge_used[e] = false;
                }
                self.state[p] = PairState::Free;
                self.selected -= 1;
                self.moves += 1;
            }
        }
        self.dx.rollback(mark.0);
        self.dy.rollback(mark.1);
    }

    fn select(&mut self, var: usize) {
        PairRelaxation::select(self, var);
    }

    fn exclude(&mut self, var: usize) {
        self.state[var] = PairState::Zero;
        self.zero_log.push(var);
    }

    fn is_open(&self, var: usize) -> bool {
        PairRelaxation::is_open(self, var)
    }

    fn ones(&self) -> Vec<usize> {
        self.selection()
    }

    fn value(&mut self) -> f64 {
        PairRelaxation::value(self)
    }

    /// The matching bound of the module docs; the branching pair is the open one maximising
    /// `1.5·g_p − alt(e₀) − alt(e₁)` (a regret leaning to large gains; measured better than
    /// `g_p`, `1·`, `2·` and `3·g_p`), where `g_p = λ − s'_p` is its optimistic gain and
    /// `alt(e)` the best gain of another pair on edge `e`.
    fn bound(&mut self, cands: &[usize], cutoff: f64) -> NodeBound {
        self.bound_on(cands, cutoff)
    }

    fn reduced_cost(&self, var: usize) -> f64 {
        PairRelaxation::reduced_cost(self, var)
    }

    fn blocks(&mut self, cands: &[usize]) -> Option<Vec<Block>> {
        Some(self.components(cands))
    }

    fn cost(&self, _var: usize) -> f64 {
        -self.problem.lambda
    }

    /// Greedy by exact marginal gain, then 1-swap local search (on problems of at most 200
    /// candidates: it re-solves from scratch per trial).
    fn start(&mut self) -> Option<Incumbent> {
        let mut s = PairRelaxation::new(self.problem);
        let rounds = if self.problem.candidates.len() <= 200 {
            3
        } else {
            0
        };
        greedy(&mut s, rounds);
        Some(Incumbent {
            ones: s.selection(),
            objective: s.value(),
        })
    }

    /// The optimal positions, all `x` then all `y`.
    fn solution(&mut self) -> Vec<f64> {
        let (mut x, y) = self.positions();
        x.extend(y);
        x
    }
}

/// Greedy by exact marginal gain `λ − ΔE_d`, then 1-swap local search (add one pair,
/// dropping the selected pairs it conflicts with, if that lowers Eq. 8), on `o` in place.
fn greedy(o: &mut PairRelaxation<'_>, max_rounds: usize) {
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
            if o.state[p] != PairState::Free {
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
            let mut trial = PairRelaxation::new(o.problem);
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shape::Shape;
    use crate::symmetrize::hypotheses::{RingLayout, build_problem};
    use glam::DVec2;

    /// Least Eq. 8 value over every feasible completion of `o`'s current selection.
    fn best_completion(o: &mut PairRelaxation<'_>, from: usize) -> f64 {
        let mut best = o.value();
        for p in from..o.problem.candidates.len() {
            if o.is_open(p) {
                let mark = o.mark();
                o.select(p);
                best = best.min(best_completion(o, p + 1));
                o.deselect(p, mark);
            }
        }
        best
    }

    /// The problem of a wobbly `n`-gon (shape set by `seed`) at the Y axis.
    fn problem(n: usize, seed: f64, lambda: f64) -> Problem {
        let s = Shape::polygon(
            (0..n)
                .map(|k| {
                    let a = std::f64::consts::TAU * k as f64 / n as f64;
                    let r = 10.0 * (1.0 + 0.15 * (seed * (k as f64 + 1.0)).sin());
                    DVec2::new(r * a.cos() + (seed * 7.0 + k as f64).cos(), r * a.sin())
                })
                .collect(),
        );
        let pts: Vec<DVec2> = s.vertices().collect();
        build_problem(&RingLayout::of(&s), &pts, lambda, None)
    }

    /// The incremental standalone costs (cached per candidate, keyed by its vertices'
    /// inputs) give exactly the bound of a fresh oracle in the same state, along a walk of
    /// selections, exclusions and take-backs like the search's.
    #[test]
    fn incremental_bound_equals_a_fresh_evaluation() {
        let (mut steps, mut reused) = (0, 0);
        for (n, seed) in [(8, 0.7), (10, 2.3), (12, 3.1)] {
            let pr = problem(n, seed, 300.0);
            let k = pr.candidates.len();
            let mut o = PairRelaxation::new(&pr);
            let mut stack: Vec<(usize, (usize, usize))> = Vec::new();
            let mut rng = (seed * 1e6) as u64 | 1;
            let mut next = move || {
                rng ^= rng << 13;
                rng ^= rng >> 7;
                rng ^= rng << 17;
                rng
            };
            for _ in 0..200 {
                let r = next() % 10;
                let p = (next() % k as u64) as usize;
                if r < 4 && o.is_open(p) {
                    stack.push((p, o.mark()));
                    o.select(p);
                } else if r < 7 && o.state[p] == PairState::Free {
                    // Exclude `p` after a bound, as the search's fixing does.
                    o.bound();
                    o.state[p] = PairState::Zero;
                } else if r < 8 && o.state[p] == PairState::Zero {
                    o.state[p] = PairState::Free;
                } else if let Some((q, m)) = stack.pop() {
                    o.deselect(q, m);
                }
                let got = o.bound();
                reused = reused.max(o.reuses);
                let mut fresh = PairRelaxation::new(&pr);
                for &(q, _) in &stack {
                    fresh.select(q);
                }
                for q in 0..k {
                    if o.state[q] == PairState::Zero {
                        fresh.state[q] = PairState::Zero;
                    }
                }
                let want = fresh.bound();
                // A reused LP dual (re-bounding after exclusions) is optimal too: the bound
                // agrees up to round-off (its reduced costs may differ: another optimum).
                let tol = 1e-9 * want.bound.abs().max(1.0);
                assert!(
                    (got.bound - want.bound).abs() <= tol,
                    "n {n} step {steps}: {} vs {}",
                    got.bound,
                    want.bound
                );
                assert_eq!(got.branch, want.branch);
                steps += 1;
            }
        }
        assert_eq!(steps, 600);
        assert!(reused > 0, "no step re-bounded with the same structure");
    }

    /// The two-point fast path of the standalone costs equals the general local union-find
    /// wherever it applies, at the root and after selections (merged, pinned components).
    #[test]
    fn fast_standalone_cost_equals_the_general_one() {
        let (mut fast, mut checked) = (0, 0);
        for (n, seed) in [(8, 0.7), (10, 2.3), (12, 3.1)] {
            let pr = problem(n, seed, 300.0);
            let k = pr.candidates.len();
            let mut o = PairRelaxation::new(&pr);
            for step in 0..k {
                o.bound(); // fills rx/ry/cx/cy for the current node
                for p in (0..k).filter(|&p| o.is_open(p)) {
                    let c = &pr.candidates[p];
                    for coord in 0..2 {
                        let general = o.quotient_general(c, coord);
                        if let Some(f) = o.quotient_fast(c, coord) {
                            let tol = 1e-9 * general.abs().max(1.0);
                            assert!((f - general).abs() <= tol, "{f} vs {general}");
                            fast += 1;
                        }
                        checked += 1;
                    }
                }
                // Select every third open pair (a varied walk of merges).
                if let Some(p) = (0..k).filter(|&p| o.is_open(p)).nth(step % 3) {
                    o.select(p);
                }
            }
        }
        assert!(fast > 100 && fast < checked, "{fast} of {checked}");
    }

    #[test]
    fn bound_is_below_every_completion_by_brute_force() {
        let (mut checked, mut most) = (0, 0);
        for (n, seed) in [(6, 0.3), (7, 1.7), (8, 2.9), (9, 4.1)] {
            for lambda in [3.0, 30.0, 300.0] {
                let pr = problem(n, seed, lambda);
                most = most.max(pr.candidates.len());
                let mut o = PairRelaxation::new(&pr);
                // The root and every selection of up to two pairs.
                let k = pr.candidates.len();
                for a in 0..=k {
                    for b in a..=k {
                        let mut marks = Vec::new();
                        for p in [a, b] {
                            if p < k && o.is_open(p) {
                                marks.push((p, o.mark()));
                                o.select(p);
                            }
                        }
                        let nb = o.bound();
                        let opt = best_completion(&mut o, 0);
                        assert!(
                            nb.bound <= opt + 1e-9 * opt.abs().max(1.0),
                            "n {n} λ {lambda} sel {a},{b}: bound {} > best {opt}",
                            nb.bound
                        );
                        checked += 1;
                        for (p, m) in marks.into_iter().rev() {
                            o.deselect(p, m);
                        }
                    }
                }
            }
        }
        assert!(checked > 100 && most >= 8, "{checked} {most}");
    }
}
