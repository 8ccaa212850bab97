//! The relaxation of one frame's orbit problem ([`super::orbits`]) for miqp's
//! branch-and-bound: exact values of fixed selections ([`super::orbit_dsu`]), a valid
//! bound on every completion, the displacement bound and valid output as constraints.
//!
//! # The bound
//! The pattern of the mirror relaxation ([`super::relaxation`]), for links. With `F1` the
//! selected links and components `A` (sums `W_A`, optimum `u_A`), any completion `T` has
//! energy `≥ E(F1) + Σ_A W_A |q_A − u_A|²` (`q_A` the root's final position; a component's
//! energy at `q` is `E_A + W_A|q − u_A|²` on its fixed set, `+∞` off it). Each relation
//! endpoint of a link of `T` *claims* `W_A / c_A` of its vertex's component, where `c_A`
//! counts the component's vertex–slot incidences that are still alive (a free slot of an
//! incident edge with an open candidate): a slot is used by at most one link of `T`, so the
//! claims never exceed `W_A`. The least energy of one relation `q_b = h q_a` under its claims
//! is `αβ/(α+β) |u_A − t⁻¹ u_B|²` between two components (`t` the relation between their
//! roots) and `(α+β)·dist(u_A, Fix t)²` inside one, and the sum over a link's relations is at
//! most their joint least energy. So with `gain_p = saving_p − s'_p`,
//! `bound = E(F1) − Σ_{F1} saving − max_T Σ_{p∈T} gain_p`, and the max is at most
//! `Σ_slots y_slot` with `y_slot = max_{p ∋ slot} gain_p⁺ / |slots(p)|` (each slot in at
//! most one link of `T`). The same duals give reduced costs.
//!
//! # Lazy constraints
//! The displacement bound and valid output are checked on a node's own solution only:
//! [`Relaxation::value`] is the exact value under the displacement bound (`+∞` when the
//! selection cannot meet it), and an invalid output branches on the open links that touch a
//! component of a violating vertex (no other completion moves those vertices; see
//! [`super::valid`]).

use super::frame::AxisFrame;
use super::orbit_dsu::{Component, OrbitDsu, Stabiliser};
use super::orbits::OrbitProblem;
use super::valid::OutputCheck;
use crate::miqp::{Incumbent, NodeBound, Relaxation};
use crate::{Violation, check_edges};
use glam::DVec2;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum State {
    Free,
    One,
    Zero,
}

/// The search state (see the module docs).
pub(crate) struct OrbitSearch<'a> {
    pr: &'a OrbitProblem,
    dsu: OrbitDsu,
    state: Vec<State>,
    slot_used: Vec<bool>,
    /// Fixings in order (link, selected?).
    log: Vec<(usize, bool)>,
    saving: f64,
    check: Option<OutputCheck<'a>>,
    /// Per link, its reduced cost after the last bound.
    reduced: Vec<f64>,
    /// Per link, its last gain (scores).
    gain: Vec<f64>,
    /// The last checked selection and its violations.
    last: Option<(Vec<usize>, Vec<Violation>)>,
}

/// Undo mark: `(dsu mark, log length, saving)`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct OrbitMark(usize, usize, f64);

impl<'a> OrbitSearch<'a> {
    pub(crate) fn new(pr: &'a OrbitProblem, check: Option<OutputCheck<'a>>) -> Self {
        let n = pr.links.len();
        Self {
            pr,
            dsu: OrbitDsu::new(pr.alg.clone(), &pr.w, &pr.p),
            state: vec![State::Free; n],
            slot_used: vec![false; pr.slot_count()],
            log: Vec::new(),
            saving: 0.0,
            check,
            reduced: vec![0.0; n],
            gain: vec![0.0; n],
            last: None,
        }
    }

    fn apply(&mut self, p: usize) {
        let link = self.pr.links[p];
        let h = link.element(&self.pr.alg);
        for &(a, b) in link.relations() {
            self.dsu.relate(a, b, h);
        }
        for &s in link.slots() {
            self.slot_used[s] = true;
        }
        self.saving += link.saving;
    }

    /// The root positions under the displacement bound, or `None` when some component
    /// cannot meet it.
    fn bounded_roots(&self) -> Option<Vec<(usize, DVec2)>> {
        let d = self.pr.move_bound;
        let alg = &self.pr.alg;
        let mut out = Vec::new();
        for (root, members) in self.dsu.members() {
            let comp = self.dsu.component(root);
            let c = comp.position(alg);
            let u: Vec<DVec2> = members
                .iter()
                .map(|&(v, g)| alg.apply_inverse(g, self.pr.p[v]))
                .collect();
            let q = if d.is_finite() {
                bounded_position(comp, alg, c, &u, d)?
            } else {
                c
            };
            out.push((root, q));
        }
        Some(out)
    }

    /// The frame position of every vertex of the current selection (`None`: the
    /// displacement bound cannot be met). Vertices in no relation keep their positions.
    pub(crate) fn frame_positions(&self) -> Option<Vec<DVec2>> {
        let roots = self.bounded_roots()?;
        let mut at = vec![None; self.pr.vertex_count()];
        for (r, q) in roots {
            at[r] = Some(q);
        }
        let pr = self.pr;
        let q = self
            .dsu
            .positions(|r| at[r].unwrap_or_else(|| self.dsu.component(r).position(&pr.alg)));
        Some(q)
    }

    /// The energy of explicit frame positions.
    fn energy_of(&self, q: &[DVec2]) -> f64 {
        (0..q.len())
            .map(|v| self.pr.w[v] * (q[v] - self.pr.p[v]).length_squared())
            .sum()
    }

    /// The output in input coordinates: moved vertices through the frame, the others exactly
    /// where they were.
    pub(crate) fn output_points(&self, pts: &[DVec2], frame: &AxisFrame) -> Option<Vec<DVec2>> {
        let q = self.frame_positions()?;
        Some(
            (0..q.len())
                .map(|v| {
                    if self.dsu.untouched(v) {
                        pts[v]
                    } else {
                        frame.input_point(q[v])
                    }
                })
                .collect(),
        )
    }

    fn violations(&mut self) -> &[Violation] {
        let sel = self.ones();
        if self.last.as_ref().is_none_or(|l| l.0 != sel) {
            let mut viol = Vec::new();
            if let Some(check) = self.check
                && let Some(out) = self.output_points(check.pts, &check.frame)
            {
                let moved: Vec<usize> = (0..self.pr.edge_count())
                    .filter(|&e| {
                        let (s, t) = self.pr.edge_vertices[e];
                        out[s] != check.pts[s] || out[t] != check.pts[t]
                    })
                    .collect();
                if !moved.is_empty()
                    && let Some(shape) = check.input.with_positions(&out)
                {
                    viol = check_edges(&shape, &moved, Some(check.nesting));
                }
            }
            self.last = Some((sel, viol));
        }
        match &self.last {
            Some(l) => &l.1,
            None => &[],
        }
    }

    /// Least energy of one relation `q_b = h q_a` under the claims `α`, `β` of its
    /// components (see the module docs).
    fn relation_cost(&self, a: usize, b: usize, claim: &[f64], p: usize) -> f64 {
        let alg = &self.pr.alg;
        let h = self.pr.links[p].element(alg);
        let (ra, rb, t) = self.dsu.relation(a, b, h);
        let (ca, cb) = (self.dsu.component(ra), self.dsu.component(rb));
        let (ua, ub) = (ca.position(alg), cb.position(alg));
        let (al, be) = (claim[ra], claim[rb]);
        if ra == rb {
            let dist2 = match (t.mirror, t == super::group::Element::IDENTITY) {
                (_, true) => 0.0,
                (false, false) => ua.length_squared(),
                (true, false) => {
                    let d = alg.mirror_direction(t);
                    (ua - d * ua.dot(d)).length_squared()
                }
            };
            (al + be) * dist2
        } else if al + be > 0.0 {
            al * be / (al + be) * (ua - alg.apply_inverse(t, ub)).length_squared()
        } else {
            0.0
        }
    }
}

/// The position on `comp`'s fixed set nearest its optimum `c` that keeps every member within
/// `d` of its input (`u` the members' inputs in the root's frame); `None` when there is none.
fn bounded_position(
    comp: &Component,
    alg: &super::group::Algebra,
    c: DVec2,
    u: &[DVec2],
    d: f64,
) -> Option<DVec2> {
    let slack = d * (1.0 + 1e-12);
    let ok = |q: DVec2| u.iter().all(|&x| (q - x).length() <= slack);
    match comp.stab {
        Stabiliser::Point => ok(DVec2::ZERO).then_some(DVec2::ZERO),
        Stabiliser::Line(m) => {
            let e = alg.mirror_direction(m);
            let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
            for &x in u {
                let along = x.dot(e);
                let off2 = (x - e * along).length_squared();
                let h2 = d * d - off2;
                if h2 < 0.0 {
                    return None;
                }
                let h = h2.sqrt();
                lo = lo.max(along - h);
                hi = hi.min(along + h);
            }
            (lo <= hi).then(|| e * c.dot(e).clamp(lo, hi))
        }
        Stabiliser::Free => {
            if ok(c) {
                return Some(c);
            }
            let consider = |q: DVec2, best: &mut Option<(f64, DVec2)>| {
                if ok(q) {
                    let dist = (q - c).length_squared();
                    if best.is_none_or(|(b, _)| dist < b) {
                        *best = Some((dist, q));
                    }
                }
            };
            let mut best: Option<(f64, DVec2)> = None;
            for &x in u {
                let v = c - x;
                let l = v.length();
                if l > 0.0 {
                    consider(x + v * (d / l), &mut best);
                }
            }
            if best.is_some() {
                return best.map(|b| b.1);
            }
            // The nearest point is a corner of the intersection: two circles meet there.
            for (i, &x) in u.iter().enumerate() {
                for &y in &u[i + 1..] {
                    let v = y - x;
                    let l = v.length();
                    if l == 0.0 || l > 2.0 * d {
                        continue;
                    }
                    let mid = x + v * 0.5;
                    let h = (d * d - 0.25 * l * l).max(0.0).sqrt();
                    let n = DVec2::new(-v.y, v.x) / l;
                    consider(mid + n * h, &mut best);
                    consider(mid - n * h, &mut best);
                }
            }
            best.map(|b| b.1)
        }
    }
}

impl Relaxation for OrbitSearch<'_> {
    type Mark = OrbitMark;

    fn binaries(&self) -> usize {
        self.pr.links.len()
    }

    fn mark(&self) -> OrbitMark {
        OrbitMark(self.dsu.mark(), self.log.len(), self.saving)
    }

    fn undo(&mut self, mark: OrbitMark) {
        while self.log.len() > mark.1 {
            let Some((p, selected)) = self.log.pop() else {
                break;
            };
            self.state[p] = State::Free;
            if selected {
                for &s in self.pr.links[p].slots() {
                    self.slot_used[s] = false;
                }
            }
        }
        self.dsu.undo(mark.0);
        self.saving = mark.2;
    }

    fn select(&mut self, var: usize) {
        self.state[var] = State::One;
        self.log.push((var, true));
        self.apply(var);
    }

    fn exclude(&mut self, var: usize) {
        self.state[var] = State::Zero;
        self.log.push((var, false));
    }

    fn is_open(&self, var: usize) -> bool {
        self.state.get(var) == Some(&State::Free)
            && self.pr.links[var]
                .slots()
                .iter()
                .all(|&s| !self.slot_used[s])
    }

    fn ones(&self) -> Vec<usize> {
        (0..self.state.len())
            .filter(|&p| self.state[p] == State::One)
            .collect()
    }

    fn value(&mut self) -> f64 {
        let e = if self.pr.move_bound.is_finite() {
            match self.frame_positions() {
                Some(q) => self.energy_of(&q),
                None => return f64::INFINITY,
            }
        } else {
            self.dsu.energy()
        };
        e - self.saving
    }

    fn bound(&mut self, cands: &[usize], _cutoff: f64) -> NodeBound {
        let pr = self.pr;
        let base = self.dsu.energy() - self.saving;
        let open: Vec<usize> = cands.iter().copied().filter(|&p| self.is_open(p)).collect();
        // Alive slots, and per component the count of vertex–slot incidences.
        let mut alive = vec![false; pr.slot_count()];
        for &p in &open {
            for &s in pr.links[p].slots() {
                alive[s] = true;
            }
        }
        let mut count = vec![0u32; pr.vertex_count()];
        for (e, &(s, t)) in pr.edge_vertices.iter().enumerate() {
            let a = (0..3).filter(|&k| alive[3 * e + k]).count() as u32;
            if a > 0 {
                count[self.dsu.find(s).0] += a;
                count[self.dsu.find(t).0] += a;
            }
        }
        let claim: Vec<f64> = (0..pr.vertex_count())
            .map(|r| {
                if count[r] > 0 {
                    self.dsu.component(r).w / count[r] as f64
                } else {
                    0.0
                }
            })
            .collect();
        let mut y = vec![0.0f64; pr.slot_count()];
        let mut best: Option<(f64, usize)> = None;
        for &p in &open {
            let link = pr.links[p];
            let cost: f64 = link
                .relations()
                .iter()
                .map(|&(a, b)| self.relation_cost(a, b, &claim, p))
                .sum();
            let g = link.saving - cost;
            self.gain[p] = g;
            if g > 0.0 {
                let share = g / link.n_slots as f64;
                for &s in link.slots() {
                    y[s] = y[s].max(share);
                }
                if best.is_none_or(|(b, _)| g > b) {
                    best = Some((g, p));
                }
            }
        }
        let relief: f64 = y.iter().sum();
        for &p in &open {
            let link = pr.links[p];
            let ys: f64 = link.slots().iter().map(|&s| y[s]).sum();
            self.reduced[p] = (ys - self.gain[p]).max(0.0);
        }
        NodeBound::new(base - relief, best.map(|b| b.1))
    }

    fn reduced_cost(&self, var: usize) -> f64 {
        self.reduced.get(var).copied().unwrap_or(0.0)
    }

    fn scores(&self) -> &[f64] {
        &self.gain
    }

    fn cost(&self, var: usize) -> f64 {
        -self.pr.links[var].saving
    }

    fn start(&mut self) -> Option<Incumbent> {
        // Greedy: links by their own energy, each kept when it lowers the value (and keeps
        // the output valid); two passes.
        let pr = self.pr;
        let mark = self.mark();
        let mut order: Vec<(f64, usize)> = (0..pr.links.len())
            .map(|p| {
                let m = self.mark();
                self.select(p);
                let e = self.dsu.energy();
                self.undo(m);
                (e, p)
            })
            .collect();
        order.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        // Validity is checked once per pass; only when the pass's result is invalid is it
        // run again checking every step (a check costs far more than a value).
        let mut value = self.value();
        for _ in 0..2 {
            let pass = self.mark();
            let before = value;
            for checked in [false, true] {
                if checked {
                    if !self.lazy() || self.accepts() {
                        break;
                    }
                    self.undo(pass);
                    value = before;
                }
                for &(_, p) in &order {
                    if !self.is_open(p) {
                        continue;
                    }
                    let m = self.mark();
                    self.select(p);
                    let v = self.value();
                    let ok = v < value - 1e-12 * value.abs().max(1.0)
                        && (!checked || !self.lazy() || self.accepts());
                    if ok {
                        value = v;
                    } else {
                        self.undo(m);
                    }
                }
            }
        }
        let ones = self.ones();
        self.undo(mark);
        value.is_finite().then_some(Incumbent {
            ones,
            objective: value,
        })
    }

    fn lazy(&self) -> bool {
        self.check.is_some()
    }

    fn accepts(&mut self) -> bool {
        self.violations().is_empty()
    }

    fn repairs(&mut self, cands: &[usize]) -> Vec<usize> {
        let pr = self.pr;
        let viol: Vec<Violation> = self.violations().to_vec();
        let mut touched = vec![false; pr.vertex_count()];
        for v in &viol {
            for &e in &v.edges {
                if let Some(&(s, t)) = pr.edge_vertices.get(e) {
                    touched[self.dsu.find(s).0] = true;
                    touched[self.dsu.find(t).0] = true;
                }
            }
        }
        cands
            .iter()
            .copied()
            .filter(|&p| self.is_open(p))
            .filter(|&p| {
                pr.links[p]
                    .relations()
                    .iter()
                    .any(|&(a, b)| touched[self.dsu.find(a).0] || touched[self.dsu.find(b).0])
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::miqp::{LinearConstraint, MiqpOptions, MiqpStatus, Problem as Dense, Sense};
    use crate::shape::{Ring, Shape};
    use crate::splitmix::SplitMix64;
    use crate::symmetrize::group::PlanarGroup;
    use crate::symmetrize::hypotheses::RingLayout;
    use crate::symmetrize::orbits::build_orbit_problem;

    /// The least energy of a set of vertex relations, by a dense QP that knows nothing of
    /// orbits: variables `(x_v, y_v)`, the relations as linear equalities.
    fn dense_energy(pr: &OrbitProblem, chosen: &[usize]) -> f64 {
        let n = pr.vertex_count();
        let dim = 2 * n;
        let mut h = vec![0.0; dim * dim];
        let mut g = vec![0.0; dim];
        let mut constant = 0.0;
        for v in 0..n {
            h[2 * v * dim + 2 * v] = 2.0 * pr.w[v];
            h[(2 * v + 1) * dim + 2 * v + 1] = 2.0 * pr.w[v];
            g[2 * v] = -2.0 * pr.w[v] * pr.p[v].x;
            g[2 * v + 1] = -2.0 * pr.w[v] * pr.p[v].y;
            constant += pr.w[v] * pr.p[v].length_squared();
        }
        let mut p = Dense::new(dim, 0).h(h).g(g).constant(constant);
        for &l in chosen {
            let link = pr.links[l];
            let e = link.element(&pr.alg);
            // q_b = M q_a: the matrix's columns are the images of the unit vectors.
            let c0 = pr.alg.apply(e, glam::DVec2::X);
            let c1 = pr.alg.apply(e, glam::DVec2::Y);
            for &(a, b) in link.relations() {
                for (row_b, m0, m1) in [(0usize, c0.x, c1.x), (1, c0.y, c1.y)] {
                    let mut r = vec![0.0; dim];
                    r[2 * b + row_b] += 1.0;
                    r[2 * a] -= m0;
                    r[2 * a + 1] -= m1;
                    p.linear.push(LinearConstraint {
                        a: r,
                        sense: Sense::Eq,
                        b: 0.0,
                    });
                }
            }
        }
        let r = p.solve(&MiqpOptions::default()).expect("dense QP");
        assert_eq!(r.status, MiqpStatus::Optimal);
        r.objective
    }

    /// The least objective over every slot-feasible selection, each by [`dense_energy`].
    fn brute(pr: &OrbitProblem) -> f64 {
        fn walk(
            pr: &OrbitProblem,
            from: usize,
            used: &mut Vec<bool>,
            chosen: &mut Vec<usize>,
        ) -> f64 {
            let saving: f64 = chosen.iter().map(|&l| pr.links[l].saving).sum();
            let mut best = dense_energy(pr, chosen) - saving;
            for l in from..pr.links.len() {
                let slots = pr.links[l].slots().to_vec();
                if slots.iter().any(|&s| used[s]) {
                    continue;
                }
                for &s in &slots {
                    used[s] = true;
                }
                chosen.push(l);
                best = best.min(walk(pr, l + 1, used, chosen));
                chosen.pop();
                for &s in &slots {
                    used[s] = false;
                }
            }
            best
        }
        walk(pr, 0, &mut vec![false; pr.slot_count()], &mut Vec::new())
    }

    /// A small noisy polygon about the origin with roughly `k`-fold structure, so that it has
    /// candidate links of both kinds, some of them competing.
    fn instance(group: PlanarGroup, seed: u64) -> Option<OrbitProblem> {
        let mut rng = SplitMix64(seed);
        let k = group.k() as usize;
        let per = 1 + rng.below(2);
        let n = k * per;
        let pts: Vec<glam::DVec2> = (0..n)
            .map(|i| {
                let a =
                    2.0 * std::f64::consts::PI * (i as f64 + 0.5 + rng.range(-0.3, 0.3)) / n as f64;
                glam::DVec2::from_angle(a) * rng.range(30.0, 50.0)
            })
            .collect();
        let shape = Shape::new(vec![Ring::closed(pts.clone())]);
        let pr = build_orbit_problem(group, &RingLayout::of(&shape), &pts, 300.0, f64::INFINITY);
        (pr.links.len() >= 2 && pr.links.len() <= 11).then_some(pr)
    }

    #[test]
    fn search_equals_brute_force_with_an_independent_qp() {
        let mut checked = 0;
        for seed in 0..200u64 {
            let group = [
                PlanarGroup::Cyclic(3),
                PlanarGroup::Dihedral(2),
                PlanarGroup::Dihedral(3),
                PlanarGroup::Cyclic(4),
            ][seed as usize % 4];
            let Some(mut pr) = instance(group, seed) else {
                continue;
            };
            // A smaller λ makes selections compete with their energies.
            pr.lambda = 30.0;
            for l in &mut pr.links {
                l.saving *= 0.1;
            }
            let want = brute(&pr);
            let mut s = OrbitSearch::new(&pr, None);
            let got = crate::miqp::solve_with(&mut s, &MiqpOptions::default(), None).unwrap();
            assert_eq!(got.status, MiqpStatus::Optimal);
            assert!(
                (got.objective - want).abs() <= 1e-6 * (1.0 + want.abs()),
                "seed {seed} {group:?}: search {} brute {want}",
                got.objective
            );
            checked += 1;
            if checked >= 30 {
                break;
            }
        }
        assert!(checked >= 20, "only {checked} instances");
    }

    #[test]
    fn the_displacement_bound_holds_and_is_exact_on_one_component() {
        // Three vertices related by C3 about the origin, far from a common radius: with a
        // bound each must stay within `d` of its input.
        let pts = [
            glam::DVec2::new(10.0, 0.0),
            glam::DVec2::from_angle(2.0 * std::f64::consts::PI / 3.0) * 14.0,
            glam::DVec2::from_angle(4.0 * std::f64::consts::PI / 3.0) * 12.0,
        ];
        let shape = Shape::new(vec![Ring::closed(pts.to_vec())]);
        for d in [0.5, 1.5, 2.5, 100.0] {
            let pr = build_orbit_problem(
                PlanarGroup::Cyclic(3),
                &RingLayout::of(&shape),
                &pts,
                300.0,
                d,
            );
            let mut s = OrbitSearch::new(&pr, None);
            for l in 0..pr.links.len() {
                if s.is_open(l) {
                    s.select(l);
                }
            }
            match s.frame_positions() {
                Some(q) => {
                    for v in 0..3 {
                        assert!((q[v] - pts[v]).length() <= d * (1.0 + 1e-9), "d {d} v {v}");
                    }
                    // The closed form at most this far: a grid search over the root's
                    // position finds nothing better under the bound.
                    let e = s.energy_of(&q);
                    let alg = &pr.alg;
                    let mut best = f64::INFINITY;
                    for i in -400..=400 {
                        for j in -100..=100 {
                            let r0 = glam::DVec2::new(8.0 + i as f64 * 0.02, j as f64 * 0.02);
                            let qs = [
                                r0,
                                alg.apply(alg.r(), r0),
                                alg.apply(alg.r(), alg.apply(alg.r(), r0)),
                            ];
                            if (0..3).all(|v| (qs[v] - pts[v]).length() <= d) {
                                best = best.min(s.energy_of(&qs));
                            }
                        }
                    }
                    assert!(e <= best + 1e-6, "d {d}: {e} vs grid {best}");
                }
                None => {
                    // Infeasible: radii 10, 14, 12 need a common radius within d of each.
                    assert!(d < 2.0, "d {d} should be feasible");
                }
            }
        }
    }
}
