//! Valid output as a constraint of the search: a lazy constraint layered on either node
//! relaxation ([`ValidOutput`]).
//!
//! The answer must be a valid polygon ([`crate::validate_polygon_against`] the input's
//! nesting: simple rings, no two rings meeting, holes in their shells, no spikes). That is
//! not a constraint a relaxation can bound, so it is *lazy*: miqp's search asks
//! [`Relaxation::accepts`] only of a node's own solution that would become the incumbent, and
//! when it is invalid the node branches on the pairs that can repair it
//! ([`Relaxation::repairs`]).
//!
//! # Why the repair set is exact
//! A vertex's output position depends only on its union-find components (its x and y
//! components: their members, weights and intervals), and a completion changes a component
//! only by selecting a pair with a match vertex in it. A violation involves the vertices of
//! its edges (or of its rings). So a completion that selects no pair touching the components
//! of those vertices leaves every one of them where it is, and the violation stays. Hence
//! every valid completion selects one of the open pairs touching those components; when
//! there is none, the node has no valid completion. Branching on them (`z = 1`, then `z = 0`
//! with the set one smaller) keeps the search exact: "optimal" means optimal among valid
//! outputs, and the bound stays valid because it bounds all completions.
//!
//! # What is checked
//! The output exactly as [`super::output`] makes it: the selection replayed in ascending
//! order on fresh union-finds (so the positions are bit for bit the final ones), mapped back
//! to input coordinates, untouched vertices at their input positions. Only edges with a
//! moved endpoint are checked against the rest ([`crate::check_edges`]): the input is valid.
//! Contracted edges (zero length) are not faults; the output removes them afterwards, which
//! keeps validity (their neighbours count as adjacent).

use super::frame::AxisFrame;
use super::hypotheses::Problem;
use super::output::output_points;
use super::union_find::Dsu;
use crate::miqp::{Block, Incumbent, NodeBound, Relaxation};
use crate::shape::Shape;
use crate::{Nesting, Violation, check_edges};
use glam::DVec2;

/// What the lazy check needs of the input: the shape, its vertices, its nesting, and the
/// axis frame (to map frame positions back).
#[derive(Clone, Copy, Debug)]
pub(crate) struct OutputCheck<'a> {
    /// The (validated) input shape: ring structure and numbering of the output.
    pub(crate) input: &'a Shape,
    /// Its vertices, in global order.
    pub(crate) pts: &'a [DVec2],
    /// Its nesting, which the output must keep.
    pub(crate) nesting: &'a Nesting,
    /// The axis frame of the problem.
    pub(crate) frame: AxisFrame,
}

/// The exact positions of a selection in frame coordinates: the pairs replayed in ascending
/// order on fresh union-finds (the H/V constraints first), as the final output does.
pub(crate) fn replay(problem: &Problem, selected: &[usize]) -> (Dsu, Dsu) {
    let mut dx = Dsu::with_bounds(&problem.w, &problem.x0, problem.coord_bound);
    let mut dy = Dsu::with_bounds(&problem.w, &problem.y0, problem.coord_bound);
    for &(s, t) in &problem.hv_x {
        dx.union(s, t, false);
    }
    for &(s, t) in &problem.hv_y {
        dy.union(s, t, false);
    }
    for &p in selected {
        for (a, b) in problem.candidates[p].matches {
            dx.union(a, b, true);
            dy.union(a, b, false);
        }
    }
    (dx, dy)
}

/// A relaxation of one axis's problem with the valid-output lazy constraint (see the module
/// docs).
pub(crate) struct ValidOutput<'a, R> {
    inner: R,
    problem: &'a Problem,
    check: OutputCheck<'a>,
    /// The last checked selection, its violations and its union-finds (repairs read them).
    last: Option<(Vec<usize>, Vec<Violation>, Dsu, Dsu)>,
}

impl<'a, R: Relaxation> ValidOutput<'a, R> {
    pub(crate) fn new(inner: R, problem: &'a Problem, check: OutputCheck<'a>) -> Self {
        Self {
            inner,
            problem,
            check,
            last: None,
        }
    }

    /// The violations of the output of `selected` (cached for the last selection).
    fn violations_of(&mut self, selected: Vec<usize>) -> &[Violation] {
        if self.last.as_ref().is_none_or(|l| l.0 != selected) {
            let pr = self.problem;
            let (dx, dy) = replay(pr, &selected);
            let (x, y) = (dx.solution(), dy.solution());
            let out = output_points(self.check.pts, &self.check.frame, pr, &selected, &x, &y);
            let moved: Vec<usize> = (0..pr.edge_count())
                .filter(|&e| {
                    let (s, t) = pr.edge_vertices[e];
                    out[s] != self.check.pts[s] || out[t] != self.check.pts[t]
                })
                .collect();
            let violations = if moved.is_empty() {
                Vec::new()
            } else {
                match self.check.input.with_positions(&out) {
                    Some(shape) => check_edges(&shape, &moved, Some(self.check.nesting)),
                    None => Vec::new(),
                }
            };
            self.last = Some((selected, violations, dx, dy));
        }
        match &self.last {
            Some(l) => &l.1,
            None => &[],
        }
    }
}

impl<R: Relaxation> Relaxation for ValidOutput<'_, R> {
    type Mark = R::Mark;

    fn binaries(&self) -> usize {
        self.inner.binaries()
    }
    fn mark(&self) -> R::Mark {
        self.inner.mark()
    }
    fn undo(&mut self, mark: R::Mark) {
        self.inner.undo(mark)
    }
    fn select(&mut self, var: usize) {
        self.inner.select(var)
    }
    fn exclude(&mut self, var: usize) {
        self.inner.exclude(var)
    }
    fn is_open(&self, var: usize) -> bool {
        self.inner.is_open(var)
    }
    fn ones(&self) -> Vec<usize> {
        self.inner.ones()
    }
    fn value(&mut self) -> f64 {
        self.inner.value()
    }
    fn bound(&mut self, cands: &[usize], cutoff: f64) -> NodeBound {
        self.inner.bound(cands, cutoff)
    }
    fn reduced_cost(&self, var: usize) -> f64 {
        self.inner.reduced_cost(var)
    }
    fn blocks(&mut self, cands: &[usize]) -> Option<Vec<Block>> {
        self.inner.blocks(cands)
    }
    fn scores(&self) -> &[f64] {
        self.inner.scores()
    }
    fn cost(&self, var: usize) -> f64 {
        self.inner.cost(var)
    }
    /// The inner start, made valid: while its output is invalid, the selected pairs touching
    /// a violation's components are dropped (the empty selection, the input, is valid).
    fn start(&mut self) -> Option<Incumbent> {
        let mut ones = self.inner.start()?.ones;
        while !self.violations_of(ones.clone()).is_empty() {
            let pr = self.problem;
            let touched = self.touched_components();
            let before = ones.len();
            ones.retain(|&p| !touches(pr, &touched, p));
            if ones.len() == before {
                // Nothing selected causes it: drop everything (the input is valid).
                ones.clear();
            }
        }
        // Its value, from the root state.
        let m0 = self.inner.mark();
        for &p in &ones {
            if self.inner.is_open(p) {
                self.inner.select(p);
            }
        }
        let objective = self.inner.value();
        self.inner.undo(m0);
        Some(Incumbent { ones, objective })
    }
    fn solution(&mut self) -> Vec<f64> {
        self.inner.solution()
    }

    fn lazy(&self) -> bool {
        true
    }

    fn accepts(&mut self) -> bool {
        let sel = self.inner.ones();
        self.violations_of(sel).is_empty()
    }

    /// The open pairs of `cands` with a match vertex in the x or y component of a vertex of
    /// a violation (ascending).
    fn repairs(&mut self, cands: &[usize]) -> Vec<usize> {
        let sel = self.inner.ones();
        let _ = self.violations_of(sel);
        let pr = self.problem;
        let touched = self.touched_components();
        cands
            .iter()
            .copied()
            .filter(|&p| self.inner.is_open(p))
            .filter(|&p| touches(pr, &touched, p))
            .collect()
    }
}

/// The x and y components (by root) of the last checked selection that hold a vertex of one
/// of its violations, with those union-finds.
struct Touched<'d> {
    x: Vec<bool>,
    y: Vec<bool>,
    dx: &'d Dsu,
    dy: &'d Dsu,
}

/// Whether candidate `p` has a match vertex in a touched component.
fn touches(pr: &Problem, t: &Option<Touched<'_>>, p: usize) -> bool {
    let Some(t) = t else { return false };
    pr.candidates[p].matches.iter().any(|&(a, b)| {
        [a, b]
            .iter()
            .any(|&v| t.x[t.dx.find(v).0] || t.y[t.dy.find(v).0])
    })
}

impl<R> ValidOutput<'_, R> {
    fn touched_components(&self) -> Option<Touched<'_>> {
        let (_, violations, dx, dy) = self.last.as_ref()?;
        let pr = self.problem;
        let n = pr.vertex_count();
        let mut t = Touched {
            x: vec![false; n],
            y: vec![false; n],
            dx,
            dy,
        };
        // The vertices of the violations' edges (ring and nesting kinds list every edge of
        // their rings).
        for viol in violations {
            for &e in &viol.edges {
                if let Some(&(s, u)) = pr.edge_vertices.get(e) {
                    for v in [s, u] {
                        t.x[dx.find(v).0] = true;
                        t.y[dy.find(v).0] = true;
                    }
                }
            }
        }
        Some(t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::miqp::{MiqpOptions, MiqpStatus};
    use crate::symmetrize::RelaxationKind;
    use crate::symmetrize::axis::solve_axis;
    use crate::symmetrize::hypotheses::{RingLayout, build_problem};
    use crate::{Ring, validate_polygon, validate_polygon_against};

    /// A random star-shaped polygon (simple, so a valid input): `n` vertices at angles
    /// `2πk/n` (jittered) about a centre off the axis, radii in [1, 10] — spiky, so mirror
    /// images of its edges often cross other edges.
    fn star(n: usize, seed: u64) -> Shape {
        let mut rng = crate::SplitMix64(seed.wrapping_mul(0x9e37_79b9) ^ 0x51);
        let c = DVec2::new(6.0 * rng.unit() - 3.0, 2.0 * rng.unit() - 1.0);
        Shape::new(vec![Ring::closed(
            (0..n)
                .map(|k| {
                    let a = std::f64::consts::TAU * (k as f64 + 0.4 * rng.unit()) / n as f64;
                    c + DVec2::from_angle(a) * (1.0 + 9.0 * rng.unit())
                })
                .collect(),
        )])
    }

    /// The best valid output over every feasible selection (each edge in at most one pair),
    /// by brute force: the output of each selection is built and judged by the full check
    /// (`validate_polygon_against`, not the incremental one the search uses), independent of
    /// the search, its bounds and its repair sets. Also the best value ignoring validity.
    fn brute(pr: &Problem, input: &Shape, nesting: &Nesting, frame: &AxisFrame) -> (f64, f64) {
        let pts: Vec<DVec2> = input.vertices().collect();
        let mut best = (f64::INFINITY, f64::INFINITY);
        let k = pr.candidates.len();
        let mut chosen: Vec<usize> = Vec::new();
        let mut used = vec![false; pr.edge_count()];
        fn walk(
            p: usize,
            k: usize,
            pr: &Problem,
            used: &mut Vec<bool>,
            chosen: &mut Vec<usize>,
            visit: &mut dyn FnMut(&[usize]),
        ) {
            if p == k {
                visit(chosen);
                return;
            }
            walk(p + 1, k, pr, used, chosen, visit);
            let [a, b] = pr.candidates[p].edges;
            if !used[a] && !used[b] {
                used[a] = true;
                used[b] = true;
                chosen.push(p);
                walk(p + 1, k, pr, used, chosen, visit);
                chosen.pop();
                used[a] = false;
                used[b] = false;
            }
        }
        walk(0, k, pr, &mut used, &mut chosen, &mut |sel: &[usize]| {
            let (dx, dy) = replay(pr, sel);
            let value = dx.energy() + dy.energy() + pr.lambda * (k - sel.len()) as f64;
            best.1 = best.1.min(value);
            if value < best.0 {
                let out = output_points(&pts, frame, pr, sel, &dx.solution(), &dy.solution());
                let shape = input.with_positions(&out).unwrap();
                if validate_polygon_against(&shape, nesting).is_valid() {
                    best.0 = value;
                }
            }
        });
        best
    }

    /// The search with the lazy validity constraint reaches the best valid output of the
    /// brute force on small random polygons, with both relaxations; its root bound is at most
    /// that optimum; and the constraint matters on some of them (their unconstrained optimum
    /// is invalid).
    #[test]
    fn search_finds_the_best_valid_output_of_the_brute_force() {
        let (mut cases, mut binding) = (0, 0);
        for seed in 0..200u64 {
            let n = 5 + (seed % 4) as usize;
            let input = star(n, seed);
            let Some(nesting) = validate_polygon(&input).nesting else {
                continue;
            };
            let pts: Vec<DVec2> = input.vertices().collect();
            let angle = 0.4 * (seed as f64);
            let frame = AxisFrame {
                center: DVec2::ZERO,
                angle,
                scale: 1.0,
                f32_coords: false,
            };
            let fpts: Vec<DVec2> = pts.iter().map(|&p| frame.frame_point(p)).collect();
            for lambda in [5.0, 50.0] {
                let pr = build_problem(&RingLayout::of(&input), &fpts, lambda, None);
                if pr.candidates.len() > 16 {
                    continue;
                }
                let (valid_opt, any_opt) = brute(&pr, &input, &nesting, &frame);
                let check = OutputCheck {
                    input: &input,
                    pts: &pts,
                    nesting: &nesting,
                    frame,
                };
                let tol = 1e-9 * valid_opt.abs().max(1.0);
                for kind in [RelaxationKind::ClosedForm, RelaxationKind::DenseQp] {
                    let sol = solve_axis(&pr, kind, &MiqpOptions::default(), Some(check)).unwrap();
                    assert_eq!(sol.status, MiqpStatus::Optimal, "seed {seed} λ {lambda}");
                    assert!(
                        (sol.objective - valid_opt).abs() <= 1e-7 * valid_opt.abs().max(1.0),
                        "{kind:?} seed {seed} λ {lambda}: {} vs best valid {valid_opt}",
                        sol.objective
                    );
                }
                let root = MiqpOptions {
                    node_limit: Some(1),
                    ..MiqpOptions::default()
                };
                let part = solve_axis(&pr, RelaxationKind::ClosedForm, &root, Some(check)).unwrap();
                assert!(
                    part.bound <= valid_opt + tol,
                    "seed {seed}: root bound above"
                );
                binding += usize::from(any_opt < valid_opt - tol);
                cases += 1;
            }
        }
        assert!(cases >= 100, "{cases} cases");
        assert!(
            binding >= 5,
            "the constraint never mattered ({binding} of {cases})"
        );
    }
}
