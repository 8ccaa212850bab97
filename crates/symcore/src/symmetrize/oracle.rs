//! The problem-specific relaxation: exact energies of fixed selections in closed form, and a
//! cheap valid lower bound on every completion of a partial selection.
//!
//! # Closed form for fixed binaries
//! With the selected pairs fixed, the constraints are only `x_a = −x_b`, `y_a = y_b` (and the
//! optional H/V `x_s = x_t`, `y_s = y_t`), so the QP splits into connected components:
//! - **y**: a component's vertices share one `y`, the weighted mean of their `y0`;
//! - **x**: a component has sign labels `s_v = ±1` with `x_v = s_v·t`, and
//!   `t = Σ w s x0 / Σ w`; when the x-constraints form an odd cycle (a parity conflict), the
//!   only solution is `x = 0` on the whole component (pinned to the axis).
//!
//! A union-find with parity and an undo log ([`Dsu`]) keeps the component sums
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
//! only by [`assignment_max_sparse`]; [`assignment_max`] is the dense reference). `brute_force`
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
//! `bound + y_{e₀} + y_{e₁} − (λ − s'_p)` ([`Oracle::reduced_cost`]). And the open pairs fall
//! into groups that touch disjoint sets of components ([`Oracle::components`]): the energy of
//! a completion is the sum of what each group's pairs add, so the search solves groups
//! separately ([`super::solve`]).

use super::hypotheses::{Candidate, Problem};

/// One entry of the undo log of a [`Dsu`].
#[derive(Clone, Copy, Debug)]
enum Undo {
    Merge {
        child: u32,
        parent: u32,
        old: Agg,
        energy: f64,
    },
    Conflict {
        root: u32,
        energy: f64,
    },
}

/// Aggregates of one component (at its root).
#[derive(Clone, Copy, Debug, Default)]
struct Agg {
    w: f64,
    s: f64,
    ss: f64,
    size: u32,
    conflict: bool,
}

impl Agg {
    fn cost(&self) -> f64 {
        if self.conflict {
            self.ss
        } else if self.w > 0.0 {
            (self.ss - self.s * self.s / self.w).max(0.0)
        } else {
            0.0
        }
    }
}

/// Union-find with parity, component energy sums and an undo log (no path compression, so
/// every operation can be taken back exactly).
#[derive(Clone, Debug)]
pub struct Dsu {
    parent: Vec<u32>,
    odd: Vec<bool>,
    agg: Vec<Agg>,
    log: Vec<Undo>,
    energy: f64,
}

impl Dsu {
    /// Singletons with weights `w` and rest coordinates `c0` (zero energy).
    pub fn new(w: &[f64], c0: &[f64]) -> Self {
        let n = w.len().min(c0.len());
        Self {
            parent: (0..n as u32).collect(),
            odd: vec![false; n],
            agg: (0..n)
                .map(|v| Agg {
                    w: w[v],
                    s: w[v] * c0[v],
                    ss: w[v] * c0[v] * c0[v],
                    size: 1,
                    conflict: false,
                })
                .collect(),
            log: Vec::new(),
            energy: 0.0,
        }
    }

    /// Root of `v` and the parity of `v` relative to it.
    pub fn find(&self, mut v: usize) -> (usize, bool) {
        let mut p = false;
        while let Some(&u) = self.parent.get(v) {
            if u as usize == v {
                break;
            }
            p ^= self.odd[v];
            v = u as usize;
        }
        (v, p)
    }

    /// Whether `v` is in a component of more than one vertex or with a parity conflict.
    pub fn nontrivial(&self, v: usize) -> bool {
        let (r, _) = self.find(v);
        self.agg.get(r).is_some_and(|a| a.size > 1 || a.conflict)
    }

    /// `(Σw, mean position t = Σ w s c0 / Σ w, conflict)` of the component rooted at `r`.
    pub fn root_info(&self, r: usize) -> (f64, f64, bool) {
        match self.agg.get(r) {
            Some(a) if a.w > 0.0 => (a.w, a.s / a.w, a.conflict),
            Some(a) => (0.0, 0.0, a.conflict),
            None => (0.0, 0.0, false),
        }
    }

    /// Total energy `Σ` of the component costs.
    pub fn energy(&self) -> f64 {
        self.energy
    }

    /// Current log length, to [`Dsu::rollback`] to.
    pub fn mark(&self) -> usize {
        self.log.len()
    }

    /// Adds the constraint `c_a = −c_b` (`odd`) or `c_a = c_b`.
    pub fn union(&mut self, a: usize, b: usize, odd: bool) {
        if a >= self.parent.len() || b >= self.parent.len() {
            return;
        }
        let (mut ra, mut pa) = self.find(a);
        let (mut rb, mut pb) = self.find(b);
        if ra == rb {
            if (pa ^ pb) != odd && !self.agg[ra].conflict {
                self.log.push(Undo::Conflict {
                    root: ra as u32,
                    energy: self.energy,
                });
                self.energy -= self.agg[ra].cost();
                self.agg[ra].conflict = true;
                self.energy += self.agg[ra].cost();
            }
            return;
        }
        if self.agg[ra].size < self.agg[rb].size {
            std::mem::swap(&mut ra, &mut rb);
            std::mem::swap(&mut pa, &mut pb);
        }
        let rel = pa ^ pb ^ odd;
        let old = self.agg[ra];
        let child = self.agg[rb];
        self.log.push(Undo::Merge {
            child: rb as u32,
            parent: ra as u32,
            old,
            energy: self.energy,
        });
        self.energy -= old.cost() + child.cost();
        let sign = if rel { -1.0 } else { 1.0 };
        let merged = Agg {
            w: old.w + child.w,
            s: old.s + sign * child.s,
            ss: old.ss + child.ss,
            size: old.size + child.size,
            conflict: old.conflict || child.conflict,
        };
        self.agg[ra] = merged;
        self.parent[rb] = ra as u32;
        self.odd[rb] = rel;
        self.energy += merged.cost();
    }

    /// Takes back every operation after `mark`.
    pub fn rollback(&mut self, mark: usize) {
        while self.log.len() > mark {
            match self.log.pop() {
                Some(Undo::Merge {
                    child,
                    parent,
                    old,
                    energy,
                }) => {
                    self.agg[parent as usize] = old;
                    self.parent[child as usize] = child;
                    self.odd[child as usize] = false;
                    self.energy = energy;
                }
                Some(Undo::Conflict { root, energy }) => {
                    self.agg[root as usize].conflict = false;
                    self.energy = energy;
                }
                None => break,
            }
        }
    }

    /// The optimal coordinates: `c_v = s_v · t` per component (0 on conflicts).
    pub fn solution(&self) -> Vec<f64> {
        (0..self.parent.len())
            .map(|v| {
                let (r, p) = self.find(v);
                let a = self.agg[r];
                if a.conflict || a.w <= 0.0 {
                    0.0
                } else {
                    let t = a.s / a.w;
                    if p { -t } else { t }
                }
            })
            .collect()
    }
}

/// State of a candidate during the search.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CandState {
    /// Not decided.
    Free,
    /// Selected (`z = 1`).
    One,
    /// Excluded (`z = 0`).
    Zero,
}

/// The search state: selected pairs, the two component structures and scratch for bounds.
#[derive(Clone, Debug)]
pub struct Oracle<'a> {
    /// The problem.
    pub problem: &'a Problem,
    dx: Dsu,
    dy: Dsu,
    /// Per candidate, its state.
    pub state: Vec<CandState>,
    /// Per edge, whether a selected pair uses it.
    pub edge_used: Vec<bool>,
    /// Number of selected pairs.
    pub selected: usize,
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
    /// LP-optimal (see [`Oracle::bound_on`] on re-bounding after fixing).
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

/// What a bound evaluation found.
#[derive(Clone, Copy, Debug)]
pub struct NodeBound {
    /// Lower bound on every completion of the current selection.
    pub bound: f64,
    /// The open candidate to branch on (optimistic gain `g_p = λ − s'_p > 0`), if any: the one
    /// maximising `1.5·g_p − alt(e₀) − alt(e₁)` (a regret leaning to large gains; measured
    /// better than `g_p`, `1·`, `2·` and `3·g_p`), where `alt(e)` is the best gain of
    /// another pair on edge `e`.
    pub branch: Option<usize>,
}

impl<'a> Oracle<'a> {
    /// The root state (nothing selected; H/V constraints applied).
    pub fn new(problem: &'a Problem) -> Self {
        let n = problem.vertex_count();
        let mut dx = Dsu::new(&problem.w, &problem.x0);
        let mut dy = Dsu::new(&problem.w, &problem.y0);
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
            state: vec![CandState::Free; k],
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
    pub fn energy(&self) -> f64 {
        self.dx.energy() + self.dy.energy()
    }

    /// Eq. 8 value of the current selection.
    pub fn value(&self) -> f64 {
        self.energy() + self.problem.lambda * (self.problem.candidates.len() - self.selected) as f64
    }

    /// Whether candidate `p` can still be selected (free and both edges unused).
    pub fn is_open(&self, p: usize) -> bool {
        self.state.get(p) == Some(&CandState::Free)
            && self.problem.candidates[p]
                .edges
                .iter()
                .all(|&e| !self.edge_used.get(e).copied().unwrap_or(true))
    }

    /// Undo marks of the two structures.
    pub fn mark(&self) -> (usize, usize) {
        (self.dx.mark(), self.dy.mark())
    }

    /// Selects candidate `p` (caller checks [`Oracle::is_open`]); undo with [`Oracle::deselect`].
    pub fn select(&mut self, p: usize) {
        let c = self.problem.candidates[p];
        for (a, b) in c.matches {
            self.dx.union(a, b, true);
            self.dy.union(a, b, false);
        }
        for e in c.edges {
            self.edge_used[e] = true;
        }
        self.state[p] = CandState::One;
        self.selected += 1;
        self.moves += 1;
    }

    /// Takes back [`Oracle::select`] of `p` done at `mark`.
    pub fn deselect(&mut self, p: usize, mark: (usize, usize)) {
        self.dx.rollback(mark.0);
        self.dy.rollback(mark.1);
        let c = self.problem.candidates[p];
        for e in c.edges {
            self.edge_used[e] = false;
        }
        self.state[p] = CandState::Free;
        self.selected -= 1;
        self.moves += 1;
    }

    /// Energy increase if `p` were added now (exact), leaving the state unchanged.
    pub fn marginal(&mut self, p: usize) -> f64 {
        let before = self.energy();
        let mark = self.mark();
        self.select(p);
        let after = self.energy();
        self.deselect(p, mark);
        after - before
    }

    /// Optimal vertex positions of the current selection, `(x, y)`.
    pub fn positions(&self) -> (Vec<f64>, Vec<f64>) {
        (self.dx.solution(), self.dy.solution())
    }

    /// Selected candidate ids (ascending).
    pub fn selection(&self) -> Vec<usize> {
        (0..self.state.len())
            .filter(|&p| self.state[p] == CandState::One)
            .collect()
    }

    /// The lower bound of the module docs on every completion of the current selection.
    pub fn bound(&mut self) -> NodeBound {
        let all: Vec<usize> = (0..self.problem.candidates.len()).collect();
        self.bound_on(&all, f64::INFINITY)
    }

    /// Whether candidate `p` is free and both its edges are unused.
    #[inline]
    fn open_now(&self, p: usize) -> bool {
        let c = &self.problem.candidates[p];
        self.state[p] == CandState::Free
            && !self.edge_used[c.edges[0]]
            && !self.edge_used[c.edges[1]]
    }

    /// [`Oracle::bound`] over the completions that select only candidates of `cands` (the
    /// others stay unselected). The relief (the matching dual `Σ y_e`) is over the alive
    /// edges of `cands`; [`Oracle::reduced_cost`] and [`Oracle::components`] read this
    /// evaluation's scratch.
    ///
    /// The dual is first tightened by coordinate descent; unless that already puts the bound
    /// at or above `cutoff`, it is replaced by an optimal dual of the fractional matching LP
    /// (half the maximum assignment on the bipartite double cover of the alive edges:
    /// `y_e = (u_e + v_e) / 2` from the assignment's potentials, feasible because the double
    /// cover has both orientations of every pair and a zero-weight self-assignment per edge).
    pub fn bound_on(&mut self, cands: &[usize], cutoff: f64) -> NodeBound {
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
        NodeBound {
            bound: self.value() - relief,
            branch: pick.or(best).map(|(_, p)| p),
        }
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

    /// After [`Oracle::bound_on`]: a lower bound on how much more than that bound every
    /// completion selecting the open candidate `p` costs, `y_{e₀} + y_{e₁} − (λ − s'_p) ≥ 0`
    /// (the dual stays feasible for the matchings that avoid `p`'s edges, whose dual
    /// variables drop out). `+∞` for candidates that were not open.
    pub fn reduced_cost(&self, p: usize) -> f64 {
        let c = &self.problem.candidates[p];
        let s = self.slack[p];
        if s == f64::NEG_INFINITY {
            return f64::INFINITY;
        }
        (self.dual[c.edges[0]] + self.dual[c.edges[1]] - s).max(0.0)
    }

    /// After [`Oracle::bound_on`]`(cands)`: the open candidates of `cands` (state
    /// [`CandState::Free`], both edges unused) grouped into independent subproblems, each
    /// with its relief (`Σ y_e` over its alive edges). Two candidates are in one group when
    /// they are linked by a chain of candidates sharing a super-vertex (a current component,
    /// in `x` or `y`), so the energy of a completion is the sum over groups of what each
    /// group's selected candidates add: the subproblems can be solved one by one. Groups
    /// and their members are in ascending order of their smallest candidate.
    pub fn components(&mut self, cands: &[usize]) -> Vec<(Vec<usize>, f64)> {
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
        let mut groups: Vec<(Vec<usize>, f64)> = Vec::new();
        for &p in &open {
            let id0 = ids(self, p)[0];
            let r = find(&mut self.cpar, id0);
            if self.cslot[r] == u32::MAX {
                self.cslot[r] = groups.len() as u32;
                groups.push((Vec::new(), 0.0));
            }
            groups[self.cslot[r] as usize].0.push(p);
        }
        for &e in &self.elist {
            let (s, _) = pr.edge_vertices[e];
            let r = find(&mut self.cpar, self.rx[s].0);
            if let Some(g) = groups.get_mut(self.cslot[r] as usize) {
                g.1 += self.dual[e];
            }
        }
        groups
    }

    /// `s''_p`: least energy increase of one pair's matches on the quotient problem whose
    /// points are the current components (weight `W / c`, position = the component's mean,
    /// pinned at 0 on a parity conflict), using `rx/ry/cx/cy` of the current node.
    fn quotient_cost(&self, cand: &Candidate) -> f64 {
        (0..2)
            .map(|coord| {
                self.quotient_fast(cand, coord)
                    .unwrap_or_else(|| self.quotient_general(cand, coord))
            })
            .sum()
    }

    /// [`Oracle::quotient_cost`]'s part in one coordinate (`0`: x, `1`: y) when the pair's
    /// four vertices are in four distinct super-vertices (the common case), else `None`.
    fn quotient_fast(&self, cand: &Candidate, coord: usize) -> Option<f64> {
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

    /// [`Oracle::quotient_cost`]'s part in one coordinate, in general: a local union-find
    /// with parity over the ≤ 4 super-vertices the pair's matches join.
    fn quotient_general(&self, cand: &Candidate, coord: usize) -> f64 {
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

/// Maximum-weight assignment on an `n × n` weight matrix (row-major, weights ≥ 0): the value
/// and the dual potentials `(u, v)` with `u_i + v_j ≥ w_ij` and `Σu + Σv` = the value
/// (Hungarian algorithm with shortest augmenting paths, `O(n³)`).
pub fn assignment_max(n: usize, w: &[f64]) -> (f64, (Vec<f64>, Vec<f64>)) {
    // Minimise cost c = −w; 1-based arrays as in the classic formulation.
    let mut u = vec![0.0f64; n + 1];
    let mut v = vec![0.0f64; n + 1];
    let mut p = vec![0usize; n + 1];
    let mut way = vec![0usize; n + 1];
    let mut minv = vec![f64::INFINITY; n + 1];
    let mut used = vec![false; n + 1];
    for i in 1..=n {
        p[0] = i;
        let mut j0 = 0usize;
        minv.iter_mut().for_each(|m| *m = f64::INFINITY);
        used.iter_mut().for_each(|u| *u = false);
        loop {
            used[j0] = true;
            let i0 = p[j0];
            let mut delta = f64::INFINITY;
            let mut j1 = 0usize;
            let row = &w[(i0 - 1) * n..i0 * n];
            let ui = u[i0];
            for j in 1..=n {
                if !used[j] {
                    let cur = -row[j - 1] - ui - v[j];
                    if cur < minv[j] {
                        minv[j] = cur;
                        way[j] = j0;
                    }
                    if minv[j] < delta {
                        delta = minv[j];
                        j1 = j;
                    }
                }
            }
            for j in 0..=n {
                if used[j] {
                    u[p[j]] += delta;
                    v[j] -= delta;
                } else {
                    minv[j] -= delta;
                }
            }
            j0 = j1;
            if p[j0] == 0 {
                break;
            }
        }
        loop {
            let j1 = way[j0];
            p[j0] = p[j1];
            j0 = j1;
            if j0 == 0 {
                break;
            }
        }
    }
    let mut value = 0.0;
    for j in 1..=n {
        value += w[(p[j] - 1) * n + (j - 1)];
    }
    // Duals of the max problem: u'_i = −u_i, v'_j = −v_j satisfy u' + v' ≥ w.
    let uu = u[1..].iter().map(|x| -x).collect();
    let vv = v[1..].iter().map(|x| -x).collect();
    (value, (uu, vv))
}

/// Maximum-weight matching on a bipartite graph of `n` rows and `n` columns given by its
/// positive-weight edges `(row, column, weight)` (repeated edges keep the largest weight):
/// the value and optimal dual potentials `(u, v)`, both `≥ 0`, with `u_i + v_j ≥ w_ij` on
/// every edge and `Σu + Σv` = the value. With all other entries zero this is the same
/// optimum as [`assignment_max`] on the dense matrix, and `(u, v)` is also an optimal dual
/// there (`u, v ≥ 0` covers the zero entries).
///
/// Primal-dual shortest augmenting paths: every row in turn is the root of a Dijkstra over
/// reduced costs `u_i + v_j − w_ij ≥ 0` on the sparse edges only; the search ends at the
/// nearest free column or at the nearest reached row whose potential would drop to zero
/// (that row then stays unmatched, as if matched to a private zero-weight column), which
/// keeps `u ≥ 0` and complementary slackness. `O(n · (E + n²))` (the nearest column by a
/// linear scan, faster than a heap at the LP's component sizes).
pub fn assignment_max_sparse(
    n: usize,
    edges: &[(usize, usize, f64)],
) -> (f64, (Vec<f64>, Vec<f64>)) {
    let mut a = SparseAssignment::default();
    let value = a.solve(n, edges);
    (value, (a.u, a.v))
}

/// Reusable buffers of [`assignment_max_sparse`] (the bound evaluates one LP per node).
#[derive(Clone, Debug, Default)]
pub struct SparseAssignment {
    start: Vec<usize>,
    sorted: Vec<(usize, usize, f64)>,
    /// Row potentials of the last [`SparseAssignment::solve`].
    pub u: Vec<f64>,
    /// Column potentials of the last [`SparseAssignment::solve`].
    pub v: Vec<f64>,
    /// Per column its matched row, per row its matched column (`usize::MAX`: none).
    row_of: Vec<usize>,
    col_of: Vec<usize>,
    /// Per column its search distance and the row it was reached from; per row its distance.
    dist: Vec<f64>,
    prev: Vec<usize>,
    drow: Vec<f64>,
    /// This search's settled columns, reached rows and columns given a distance.
    settled: Vec<usize>,
    rows: Vec<usize>,
    touched: Vec<usize>,
    /// Reached columns not yet settled.
    frontier: Vec<usize>,
}

impl SparseAssignment {
    /// [`assignment_max_sparse`] into these buffers: returns the value; the potentials are
    /// left in [`SparseAssignment::u`] and [`SparseAssignment::v`].
    pub fn solve(&mut self, n: usize, edges: &[(usize, usize, f64)]) -> f64 {
        let SparseAssignment {
            start,
            sorted,
            u,
            v,
            row_of,
            col_of,
            dist,
            prev,
            drow,
            settled,
            rows,
            touched,
            frontier,
        } = self;
        // Rows' adjacency (CSR by counting; repeats are harmless to the search).
        start.clear();
        start.resize(n + 2, 0);
        for e in edges.iter().filter(|e| e.2 > 0.0) {
            start[e.0 + 2] += 1;
        }
        for i in 0..n {
            start[i + 2] += start[i + 1];
        }
        sorted.clear();
        sorted.resize(start[n + 1], (0, 0, 0.0));
        for &e in edges.iter().filter(|e| e.2 > 0.0) {
            sorted[start[e.0 + 1]] = e;
            start[e.0 + 1] += 1;
        }
        u.clear();
        u.resize(n, 0.0);
        for e in sorted.iter() {
            u[e.0] = u[e.0].max(e.2);
        }
        v.clear();
        v.resize(n, 0.0);
        const NONE: usize = usize::MAX;
        row_of.clear();
        row_of.resize(n, NONE);
        col_of.clear();
        col_of.resize(n, NONE);
        dist.clear();
        dist.resize(n, f64::INFINITY);
        prev.clear();
        prev.resize(n, NONE);
        drow.clear();
        drow.resize(n, 0.0);
        // Tight start: a row takes its best column when that is still free.
        for i in 0..n {
            if let Some(&(_, j, _)) = sorted[start[i]..start[i + 1]]
                .iter()
                .find(|e| e.2 == u[i] && row_of[e.1] == NONE)
            {
                row_of[j] = i;
                col_of[i] = j;
            }
        }
        for root in 0..n {
            if u[root] <= 0.0 || col_of[root] != NONE {
                continue;
            }
            frontier.clear();
            settled.clear();
            rows.clear();
            touched.clear();
            // End of the search: (distance, free column) or (distance, row leaving the matching).
            let mut reach = Some((root, 0.0));
            let mut exit = (f64::INFINITY, NONE);
            let (big_d, end) = loop {
                if let Some((i, d)) = reach.take() {
                    drow[i] = d;
                    rows.push(i);
                    if d + u[i] < exit.0 {
                        exit = (d + u[i], i);
                    }
                    for &(_, j, w) in &sorted[start[i]..start[i + 1]] {
                        let nd = d + (u[i] + v[j] - w).max(0.0);
                        if nd < dist[j] {
                            if dist[j] == f64::INFINITY {
                                touched.push(j);
                                frontier.push(j);
                            }
                            dist[j] = nd;
                            prev[j] = i;
                        }
                    }
                }
                // Nearest unsettled column (a linear scan: the LP's components are small).
                let mut best = (f64::INFINITY, usize::MAX);
                for (slot, &j) in frontier.iter().enumerate() {
                    if dist[j] < best.0 {
                        best = (dist[j], slot);
                    }
                }
                if best.1 == usize::MAX || exit.0 < best.0 {
                    // The root's exit is finite, so this ends every search.
                    break (exit.0, (1u8, exit.1));
                }
                let (d, k) = (best.0, frontier.swap_remove(best.1));
                settled.push(k);
                match row_of[k] {
                    NONE => break (d, (0u8, k)),
                    i => reach = Some((i, d)),
                }
            };
            // Potentials: reached rows down, settled columns up, by how far short of the end.
            for &i in rows.iter() {
                if drow[i] < big_d {
                    u[i] -= big_d - drow[i];
                }
            }
            for &j in settled.iter() {
                if dist[j] < big_d {
                    v[j] += big_d - dist[j];
                }
            }
            u.iter_mut().for_each(|x| *x = x.max(0.0));
            // Augment: along `prev` back to the root.
            let (mut j, mut i) = match end {
                (0, j) => (j, prev[j]),
                (_, i) => {
                    let j = col_of[i];
                    col_of[i] = NONE;
                    if j == NONE {
                        // The root itself leaves: nothing to flip.
                        (NONE, NONE)
                    } else {
                        row_of[j] = NONE;
                        (j, prev[j])
                    }
                }
            };
            while j != NONE {
                let next = col_of[i];
                row_of[j] = i;
                col_of[i] = j;
                if i == root {
                    break;
                }
                j = next;
                i = prev[j];
            }
            for &j in touched.iter() {
                dist[j] = f64::INFINITY;
                prev[j] = NONE;
            }
        }
        let mut value = 0.0;
        for i in 0..n {
            let j = col_of[i];
            if j != NONE {
                value += sorted[start[i]..start[i + 1]]
                    .iter()
                    .filter(|e| e.1 == j)
                    .fold(0.0f64, |m, e| m.max(e.2));
            }
        }
        value
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shape::Shape;
    use crate::symmetrize::hypotheses::{RingLayout, build_problem};
    use glam::DVec2;

    /// Least Eq. 8 value over every feasible completion of `o`'s current selection.
    fn best_completion(o: &mut Oracle<'_>, from: usize) -> f64 {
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

    /// Brute-force maximum assignment value of the dense `n × n` weights `w` (rows `k..n`,
    /// columns not `used`): the oracle for the assignment solvers.
    fn perms(k: usize, used: &mut Vec<bool>, n: usize, w: &[f64]) -> f64 {
        if k == n {
            return 0.0;
        }
        let mut best = f64::NEG_INFINITY;
        for j in 0..n {
            if !used[j] {
                used[j] = true;
                best = best.max(w[k * n + j] + perms(k + 1, used, n, w));
                used[j] = false;
            }
        }
        best
    }

    #[test]
    fn assignment_matches_brute_force_and_duals_certify_it() {
        for n in 1..=6 {
            for seed in 0..5u32 {
                let w: Vec<f64> = (0..n * n)
                    .map(|i| {
                        let x = ((i as f64 + 1.0) * (seed as f64 + 1.3) * 12.9898).sin() * 43758.5;
                        let f = x - x.floor();
                        if f < 0.4 { 0.0 } else { 100.0 * f }
                    })
                    .collect();
                let (value, (u, v)) = assignment_max(n, &w);
                let brute = perms(0, &mut vec![false; n], n, &w);
                assert!((value - brute).abs() < 1e-9, "n {n}: {value} vs {brute}");
                let dual: f64 = u.iter().sum::<f64>() + v.iter().sum::<f64>();
                assert!((dual - value).abs() < 1e-9);
                for i in 0..n {
                    for j in 0..n {
                        assert!(u[i] + v[j] >= w[i * n + j] - 1e-9);
                    }
                }
            }
        }
    }

    #[test]
    fn sparse_assignment_equals_dense_and_brute_force_with_a_nonnegative_certificate() {
        let mut checked = 0;
        for n in 1..=9usize {
            for seed in 0..40u32 {
                // Symmetric like the double cover (zero diagonal), random sparsity and ties.
                let mut w = vec![0.0f64; n * n];
                let mut edges = Vec::new();
                for i in 0..n {
                    for j in i + 1..n {
                        let x = (((i * 31 + j * 7) as f64 + 1.0) * (seed as f64 + 1.7) * 12.9898)
                            .sin()
                            * 43758.5;
                        let f = x - x.floor();
                        let keep = 0.25 + 0.5 * ((seed % 4) as f64 / 4.0);
                        if f < keep {
                            continue;
                        }
                        let g = if seed % 3 == 0 {
                            (10.0 * f).round()
                        } else {
                            100.0 * f
                        };
                        w[i * n + j] = g;
                        w[j * n + i] = g;
                        edges.push((i, j, g));
                        edges.push((j, i, g));
                        if seed % 5 == 0 {
                            edges.push((i, j, 0.5 * g)); // a weaker repeat is ignored
                        }
                    }
                }
                let (dense, _) = assignment_max(n, &w);
                let (value, (u, v)) = assignment_max_sparse(n, &edges);
                assert!(
                    (value - dense).abs() < 1e-9,
                    "n {n} seed {seed}: {value} vs {dense}"
                );
                if n <= 7 {
                    let brute = perms(0, &mut vec![false; n], n, &w);
                    assert!((value - brute).abs() < 1e-9);
                }
                let dual: f64 = u.iter().sum::<f64>() + v.iter().sum::<f64>();
                assert!(
                    (dual - value).abs() < 1e-9,
                    "n {n} seed {seed}: dual {dual}"
                );
                for i in 0..n {
                    assert!(u[i] >= 0.0 && v[i] >= 0.0);
                    for j in 0..n {
                        assert!(u[i] + v[j] >= w[i * n + j] - 1e-9);
                    }
                }
                checked += 1;
            }
        }
        assert_eq!(checked, 360);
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
            let mut o = Oracle::new(&pr);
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
                } else if r < 7 && o.state[p] == CandState::Free {
                    // Exclude `p` after a bound, as the search's fixing does.
                    o.bound();
                    o.state[p] = CandState::Zero;
                } else if r < 8 && o.state[p] == CandState::Zero {
                    o.state[p] = CandState::Free;
                } else if let Some((q, m)) = stack.pop() {
                    o.deselect(q, m);
                }
                let got = o.bound();
                reused = reused.max(o.reuses);
                let mut fresh = Oracle::new(&pr);
                for &(q, _) in &stack {
                    fresh.select(q);
                }
                for q in 0..k {
                    if o.state[q] == CandState::Zero {
                        fresh.state[q] = CandState::Zero;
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
            let mut o = Oracle::new(&pr);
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
                let mut o = Oracle::new(&pr);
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
