//! The driver: axis sweep (parallel with rayon behind the `parallel` feature, sequential
//! otherwise, same results), ranking, continuous refinement of the best axis, and the output
//! shape with its report.
//!
//! - **Determinism.** Every axis is solved independently with a deterministic node limit;
//!   results are collected in angle order and the best is the first minimum (ties go to the
//!   smaller angle), whatever the thread count.
//! - **Cross-angle pruning** (default, in paper mode too; off with [`Settings::all_angles`],
//!   for a single axis and with the dense QP). Only the best angle matters, and the ranking key
//!   differs from an axis's Eq. 8 objective by a per-axis constant (`λ·candidates` for the
//!   unbiased key, 0 for the paper's), so a key threshold is an objective cutoff at every
//!   axis. (1) A first pass runs the solver's start heuristic and root node at every axis;
//!   (2) the axis with the smallest first-pass key is solved in full, and its key `K` is the
//!   threshold; (3) every other axis is solved with the cutoff that stands for `K` plus a
//!   margin (twice the gap tolerance and 1e-9 relative): an axis that cannot rank below it
//!   ends as soon as its bound shows so ([`SolveStatus::Pruned`], reporting its best found
//!   and its proven bound), often at the root. An axis that can get below the cutoff ends
//!   with exactly a full solve's answer (the cutoff changes the search only when it is below
//!   the start incumbent; then the axis is re-solved without it), so the chosen angle, its
//!   pairs and objective are those of a sweep that proves every angle. `K` comes from a
//!   deterministic pass, not from racing threads: reports, node counts included, do not
//!   depend on the thread count. (The refinement's re-solves run without a cutoff: they
//!   nearly always beat the best key, so one saves nothing.)
//! - **Refinement.** With the best axis's matches fixed, the deformation energy is a
//!   function of the axis angle θ and offset c: for fixed θ it is a quadratic in c (closed
//!   form), and θ is found by a grid over ±one sweep step and golden-section search. The
//!   MIQP is then re-solved at the refined axis (twice at most) and kept if it ranks at least
//!   as well.

use super::dense::solve_dense;
use super::frame::Frame;
use super::hypotheses::{Match, Problem, RingLayout, build_problem};
use super::oracle::{Dsu, Oracle};
use super::solve::{Solution, SolveLimits, SolveStatus, solve};
use super::{
    AngleResult, Axis, AxisMode, MirrorCheck, QpBackend, Quality, Residual, Settings,
    SymmetrizeReport, Symmetrized,
};
use crate::clock::Deadline;
use crate::error::{Error, GeometryError};
use crate::geometry::{min_enclosing_circle, self_intersections};
use crate::shape::{Ring, Shape};
use glam::DVec2;

/// One solved axis.
#[derive(Clone, Debug)]
struct Solved {
    frame: Frame,
    problem: Problem,
    sol: Solution,
    time_ms: f64,
}

impl Solved {
    fn key(&self, residual: Residual) -> f64 {
        match residual {
            Residual::Paper => self.sol.objective,
            Residual::Unbiased => {
                self.sol.deformation - self.problem.lambda * self.sol.selected.len() as f64
            }
        }
    }

    fn angle_result(&self) -> AngleResult {
        AngleResult {
            angle_deg: Axis::new(self.frame.center, self.frame.angle).angle_deg,
            candidates: self.problem.candidates.len(),
            objective: self.sol.objective,
            deformation: self.sol.deformation,
            residual: self.key(Residual::Unbiased),
            selected: self.sol.selected.len(),
            status: self.sol.status,
            bound: self.sol.bound,
            nodes: self.sol.nodes,
            time_ms: self.time_ms,
        }
    }

    fn matches(&self) -> Vec<Match> {
        self.sol
            .selected
            .iter()
            .filter_map(|&p| self.problem.candidates.get(p))
            .flat_map(|c| c.matches)
            .collect()
    }
}

struct Ctx<'a> {
    layout: RingLayout,
    pts: &'a [DVec2],
    settings: &'a Settings,
    limits: SolveLimits,
}

impl Ctx<'_> {
    fn problem_at(&self, frame: Frame) -> Problem {
        let fpts: Vec<DVec2> = self.pts.iter().map(|&p| frame.to_frame(p)).collect();
        build_problem(
            &self.layout,
            &fpts,
            self.settings.lambda,
            self.settings.hv_deg,
        )
    }

    fn solve_at(&self, frame: Frame) -> Solved {
        let clock = Deadline::unlimited();
        let problem = self.problem_at(frame);
        let mut s = self.solve_problem(frame, problem, &self.limits);
        s.time_ms = clock.elapsed_ms();
        s
    }

    fn solve_problem(&self, frame: Frame, problem: Problem, limits: &SolveLimits) -> Solved {
        let clock = Deadline::unlimited();
        let sol = match self.settings.qp {
            QpBackend::Oracle => solve(&problem, limits),
            QpBackend::Dense => match solve_dense(&problem, limits) {
                Some(mut d) => {
                    // Exact positions of the selection (the QP's equalities hold to ~1e-9).
                    let mut o = Oracle::new(&problem);
                    for &p in &d.selected {
                        o.select(p);
                    }
                    (d.x, d.y) = o.positions();
                    d
                }
                None => solve(&problem, limits),
            },
        };
        Solved {
            frame,
            problem,
            sol,
            time_ms: clock.elapsed_ms(),
        }
    }

    /// The first pass at an axis: the solver's start heuristic and the root node only (its
    /// incumbent, and its root bound unless the root already closes the search).
    fn first_pass(&self, frame: Frame) -> Solved {
        let clock = Deadline::unlimited();
        let problem = self.problem_at(frame);
        let limits = SolveLimits {
            node_limit: 1,
            ..self.limits
        };
        let mut s = self.solve_problem(frame, problem, &limits);
        s.time_ms = clock.elapsed_ms();
        s
    }

    /// The Eq. 8 value at `problem` that a ranking key `key` stands for (the key differs from
    /// Eq. 8 by a per-axis constant).
    fn objective_of_key(&self, problem: &Problem, key: f64) -> f64 {
        key + key_offset(problem, self.settings.residual)
    }

    /// The objective cutoff at `problem` above which a selection cannot rank below
    /// `threshold` (a key), with a margin that covers the gap tolerance and round-off.
    fn cutoff(&self, problem: &Problem, threshold: f64) -> f64 {
        let offset = key_offset(problem, self.settings.residual);
        let scale = threshold.abs() + offset.abs();
        let tol = self.limits.abs_gap.max(self.limits.rel_gap * scale);
        self.objective_of_key(problem, threshold)
            + 2.0 * tol
            + 1e-9 * (scale + self.settings.lambda)
    }

    /// Finishes an axis after its [`Ctx::first_pass`] when only a key below `threshold`
    /// matters: the search starts from the cutoff that stands for `threshold`, so it closes
    /// nodes that cannot get there, and an axis whose root bound is already beyond it is done
    /// ([`SolveStatus::Pruned`]). An axis that can get there ends with the same answer as a
    /// solve without the cutoff (it is re-solved without it if the cutoff shaped its search).
    fn finish_below(&self, first: Solved, threshold: f64) -> Solved {
        let mut first = first;
        if first.sol.status == SolveStatus::Optimal {
            return first;
        }
        let cutoff = self.cutoff(&first.problem, threshold);
        let tol = self.limits.abs_gap.max(self.limits.rel_gap * cutoff.abs());
        if first.sol.bound >= cutoff - tol {
            first.sol.status = SolveStatus::Pruned;
            return first;
        }
        let (pass_nodes, pass_ms, pass_value) =
            (first.sol.nodes, first.time_ms, first.sol.objective);
        let limits = SolveLimits {
            cutoff,
            ..self.limits
        };
        let mut s = self.solve_problem(first.frame, first.problem, &limits);
        if s.sol.objective < cutoff && pass_value >= cutoff {
            // Something beats the cutoff, which was below the start incumbent and so shaped
            // the search: solve again without it, so that the answer (near-ties included) is
            // exactly a full solve's.
            let nodes = s.sol.nodes;
            let ms = s.time_ms;
            s = self.solve_problem(s.frame, s.problem, &self.limits);
            s.sol.nodes += nodes;
            s.time_ms += ms;
        }
        s.sol.nodes += pass_nodes;
        s.time_ms += pass_ms;
        s
    }

    /// Solves an axis without a cutoff after its [`Ctx::first_pass`].
    fn finish_full(&self, first: Solved) -> Solved {
        if first.sol.status == SolveStatus::Optimal {
            return first;
        }
        let (pass_nodes, pass_ms) = (first.sol.nodes, first.time_ms);
        let mut s = self.solve_problem(first.frame, first.problem, &self.limits);
        s.sol.nodes += pass_nodes;
        s.time_ms += pass_ms;
        s
    }
}

/// Ranking key − Eq. 8 value of every selection at `problem`'s axis, negated: Eq. 8 =
/// key + offset (`λ·candidates` for the unbiased key, 0 for the paper's).
fn key_offset(problem: &Problem, residual: Residual) -> f64 {
    match residual {
        Residual::Paper => 0.0,
        Residual::Unbiased => problem.lambda * problem.candidates.len() as f64,
    }
}

/// Maps `f(index, item)` over `items` in parallel (rayon) or sequentially; the output is in
/// the items' order.
fn map_vec<T: Send, U: Send>(
    items: Vec<T>,
    threads: Option<usize>,
    f: &(dyn Fn(usize, T) -> U + Sync),
) -> Vec<U> {
    #[cfg(feature = "parallel")]
    if threads != Some(1) {
        use rayon::prelude::*;
        let par = move || {
            items
                .into_par_iter()
                .enumerate()
                .map(|(i, t)| f(i, t))
                .collect::<Vec<U>>()
        };
        let pool =
            threads.and_then(|t| rayon::ThreadPoolBuilder::new().num_threads(t).build().ok());
        return match pool {
            Some(pool) => pool.install(par),
            None => par(),
        };
    }
    let _ = threads;
    items
        .into_iter()
        .enumerate()
        .map(|(i, t)| f(i, t))
        .collect()
}

/// Index of the first minimum (ties go to the smaller index; NaN never wins).
fn first_min(keys: impl Iterator<Item = f64>) -> Option<usize> {
    let mut best: Option<(usize, f64)> = None;
    for (i, k) in keys.enumerate() {
        if best.is_none_or(|(_, b)| k < b) {
            best = Some((i, k));
        }
    }
    best.map(|(i, _)| i)
}

/// [`super::symmetrize`] with a progress callback `progress(done, total)` over the axes.
///
/// # Errors
/// As [`super::symmetrize`].
pub fn symmetrize_with_progress(
    shape: &Shape,
    settings: &Settings,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Symmetrized, Error> {
    settings.validate()?;
    let run_clock = Deadline::unlimited();
    let (clean, _warnings) = crate::validate::validate(shape)?;
    let pts: Vec<DVec2> = clean.vertices().collect();
    let circle = min_enclosing_circle(&pts).ok_or(GeometryError::Empty)?;
    if circle.radius.is_nan() || circle.radius <= 0.0 {
        return Err(GeometryError::ZeroExtent.into());
    }
    let scale = if settings.paper {
        1.0
    } else {
        settings.reference_radius / circle.radius
    };
    let f32_coords = settings.paper;
    let deadline = Deadline::new(settings.time_limit_s);
    let ctx = Ctx {
        layout: RingLayout::of(&clean),
        pts: &pts,
        settings,
        limits: SolveLimits {
            node_limit: settings.node_limit,
            deadline,
            abs_gap: 1e-9,
            rel_gap: settings.rel_gap,
            cutoff: f64::INFINITY,
        },
    };
    let frame_at = |center: DVec2, angle: f64| Frame {
        center,
        angle,
        scale,
        f32_coords,
    };
    let frames: Vec<Frame> = match settings.axis {
        AxisMode::Sweep => {
            let n = ((180.0 / settings.step_deg) - 1e-9).ceil().max(1.0) as usize;
            (0..n)
                .map(|i| frame_at(circle.center, (i as f64 * settings.step_deg).to_radians()))
                .collect()
        }
        AxisMode::Angle { angle_deg } => vec![frame_at(circle.center, angle_deg.to_radians())],
        AxisMode::Y => vec![frame_at(circle.center, 0.0)],
        AxisMode::Line { point, direction } => {
            let angle = (-direction[0]).atan2(direction[1]);
            vec![frame_at(DVec2::new(point[0], point[1]), angle)]
        }
    };
    let total = frames.len();
    let done = std::sync::atomic::AtomicUsize::new(0);
    let tick = || {
        let d = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
        progress(d, total);
    };
    let residual = settings.residual;
    // Cross-angle pruning (see the module docs); every angle is proven with `all_angles`,
    // for a single axis and on the dense path (which has no cutoff).
    let prune = settings.axis == AxisMode::Sweep
        && !settings.all_angles
        && settings.qp == QpBackend::Oracle
        && total > 1;
    let solved: Vec<Solved> = if prune {
        let first = map_vec(frames, settings.threads, &|_, f| ctx.first_pass(f));
        let lead = first_min(first.iter().map(|s| s.key(residual))).ok_or(GeometryError::Empty)?;
        let mut slots: Vec<Option<Solved>> = first.into_iter().map(Some).collect();
        let lead_first = slots[lead].take().ok_or(GeometryError::Empty)?;
        let lead_solved = ctx.finish_full(lead_first);
        tick();
        let threshold = lead_solved.key(residual);
        let rest = map_vec(slots, settings.threads, &|_, slot| {
            slot.map(|first| {
                let s = ctx.finish_below(first, threshold);
                tick();
                s
            })
        });
        let mut lead_solved = Some(lead_solved);
        rest.into_iter()
            .map(|s| s.or_else(|| lead_solved.take()))
            .collect::<Option<Vec<Solved>>>()
            .ok_or(GeometryError::Empty)?
    } else {
        map_vec(frames, settings.threads, &|_, f| {
            let s = ctx.solve_at(f);
            tick();
            s
        })
    };
    let best_idx = first_min(solved.iter().map(|s| {
        if s.sol.status == SolveStatus::Pruned {
            f64::INFINITY
        } else {
            s.key(residual)
        }
    }))
    .ok_or(GeometryError::Empty)?;
    let per_angle: Vec<AngleResult> = solved.iter().map(Solved::angle_result).collect();
    let mut nodes: u64 = per_angle.iter().map(|a| a.nodes).sum();
    let mut status = if prune {
        // Proven best over the sweep unless a search that a limit stopped could still beat
        // the chosen angle (or is the chosen angle).
        let best_key = solved[best_idx].key(residual);
        solved
            .iter()
            .enumerate()
            .filter(|&(i, s)| {
                let open = !matches!(s.sol.status, SolveStatus::Optimal | SolveStatus::Pruned);
                open && (i == best_idx || s.sol.bound < ctx.cutoff(&s.problem, best_key))
            })
            .map(|(_, s)| s.sol.status)
            .next()
            .unwrap_or(SolveStatus::Optimal)
    } else {
        solved
            .iter()
            .map(|s| s.sol.status)
            .find(|&st| st != SolveStatus::Optimal)
            .unwrap_or(SolveStatus::Optimal)
    };
    let mut best = solved
        .into_iter()
        .nth(best_idx)
        .ok_or(GeometryError::Empty)?;
    let mut refined = false;
    if settings.axis == AxisMode::Sweep && settings.refine && !settings.paper {
        let step = settings.step_deg.to_radians();
        for _round in 0..2 {
            let matches = best.matches();
            if matches.is_empty() {
                break;
            }
            let (center, angle) = refine_axis(&pts, &best.problem.w, &matches, best.frame, step);
            // Only a real improvement: the key is dominated by λ·|selected|, so a relative
            // slack would accept a worse deformation, and moving an axis for a round-off gain
            // would move an already symmetric shape.
            let slack = 1e-12 * (best.sol.deformation.abs() + settings.lambda);
            // No cutoff here: the re-solve almost always beats the best key (that is what the
            // refined axis is for), so a cutoff saves nothing (measured: +1 node per round).
            let cand = ctx.solve_at(frame_at(center, angle));
            nodes += cand.sol.nodes;
            if cand.sol.status != SolveStatus::Optimal && status == SolveStatus::Optimal {
                status = cand.sol.status;
            }
            let better = cand.key(residual) < best.key(residual) - slack;
            let moved = (cand.frame.angle - best.frame.angle).abs() > 1e-12
                || cand.frame.center.distance(best.frame.center) > 1e-12 * circle.radius;
            if !better {
                break;
            }
            best = cand;
            refined = true;
            if !moved {
                break;
            }
        }
    }
    Ok(finish(
        &clean,
        &pts,
        best,
        per_angle,
        nodes,
        status,
        refined,
        scale,
        settings,
        &run_clock,
        circle.radius,
    ))
}

/// Deformation energy of fixed `matches` as a function of the axis angle, minimised over
/// the axis offset in closed form; returns the refined `(center, angle)`.
fn refine_axis(
    pts: &[DVec2],
    w: &[f64],
    matches: &[Match],
    frame: Frame,
    step: f64,
) -> (DVec2, f64) {
    let n = pts.len();
    let zeros = vec![0.0; n];
    let mut dx = Dsu::new(w, &zeros);
    for &(a, b) in matches {
        dx.union(a, b, true);
    }
    let roots: Vec<(usize, bool)> = (0..n).map(|v| dx.find(v)).collect();
    let mut conflict = vec![false; n];
    for (v, &(r, _)) in roots.iter().enumerate() {
        let _ = v;
        if let Some(c) = conflict.get_mut(r) {
            *c = dx.root_info(r).2;
        }
    }
    let energy = |theta: f64| -> (f64, f64) {
        let f = Frame {
            angle: theta,
            f32_coords: false,
            ..frame
        };
        let fp: Vec<DVec2> = pts.iter().map(|&p| f.to_frame(p)).collect();
        // y: plain components.
        let ys: Vec<f64> = fp.iter().map(|p| p.y).collect();
        let mut dy = Dsu::new(w, &ys);
        for &(a, b) in matches {
            dy.union(a, b, false);
        }
        // x: quadratic in the offset c per component.
        let mut acc = vec![[0.0f64; 5]; n]; // A, B, C, S1, S0
        for v in 0..n {
            let (r, s) = roots[v];
            let sg = if s { -1.0 } else { 1.0 };
            let (wv, x) = (w[v], fp[v].x);
            let a = &mut acc[r];
            a[0] += wv;
            a[1] += wv * x;
            a[2] += wv * x * x;
            a[3] += wv * sg * x;
            a[4] += wv * sg;
        }
        let (mut al, mut be, mut ga) = (0.0, 0.0, 0.0);
        for r in 0..n {
            let [a, b, c, s1, s0] = acc[r];
            if a <= 0.0 {
                continue;
            }
            if conflict[r] {
                al += a;
                be += -2.0 * b;
                ga += c;
            } else {
                al += a - s0 * s0 / a;
                be += -2.0 * b + 2.0 * s1 * s0 / a;
                ga += c - s1 * s1 / a;
            }
        }
        let c = if al > 1e-300 { -be / (2.0 * al) } else { 0.0 };
        (ga + be * c + al * c * c + dy.energy(), c)
    };
    let th0 = frame.angle;
    let grid = 40;
    let mut best = (energy(th0).0, th0);
    for k in 0..=grid {
        let t = th0 - step + 2.0 * step * k as f64 / grid as f64;
        let e = energy(t).0;
        if e < best.0 {
            best = (e, t);
        }
    }
    let h = 2.0 * step / grid as f64;
    let (mut lo, mut hi) = (best.1 - h, best.1 + h);
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut x1, mut x2) = (hi - g * (hi - lo), lo + g * (hi - lo));
    let (mut f1, mut f2) = (energy(x1).0, energy(x2).0);
    for _ in 0..60 {
        if f1 < f2 {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - g * (hi - lo);
            f1 = energy(x1).0;
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + g * (hi - lo);
            f2 = energy(x2).0;
        }
    }
    let theta = if f1.min(f2) < best.0 {
        0.5 * (lo + hi)
    } else {
        best.1
    };
    let (_, c) = energy(theta);
    let (s, co) = theta.sin_cos();
    (frame.center + (c / frame.scale) * DVec2::new(co, s), theta)
}

#[allow(clippy::too_many_arguments)]
fn finish(
    clean: &Shape,
    pts: &[DVec2],
    best: Solved,
    per_angle: Vec<AngleResult>,
    nodes: u64,
    status: SolveStatus,
    refined: bool,
    scale: f64,
    settings: &Settings,
    run_clock: &Deadline,
    radius: f64,
) -> Symmetrized {
    let frame = best.frame;
    let pr = &best.problem;
    let matches = best.matches();
    // Vertices the solution moves: in a selected match or an H/V constraint; the others
    // keep their input position exactly (no f32 round trip).
    let mut touched = vec![false; pts.len()];
    for &(a, b) in matches.iter().chain(&pr.hv_x).chain(&pr.hv_y) {
        for v in [a, b] {
            if let Some(t) = touched.get_mut(v) {
                *t = true;
            }
        }
    }
    let out_pts: Vec<DVec2> = (0..pts.len())
        .map(
            |v| match (touched[v], best.sol.x.get(v), best.sol.y.get(v)) {
                (true, Some(&x), Some(&y)) => frame.from_frame(DVec2::new(x, y)),
                _ => pts[v],
            },
        )
        .collect();
    let axis = Axis::new(frame.center, frame.angle);
    let d = DVec2::new(axis.direction[0], axis.direction[1]);
    let reflect = |p: DVec2| {
        let q = p - frame.center;
        frame.center + 2.0 * q.dot(d) * d - q
    };
    let symmetry_error = matches
        .iter()
        .map(|&(a, b)| reflect(out_pts[a]).distance(out_pts[b]))
        .fold(0.0, f64::max);
    let mut shape = clean
        .with_positions(&out_pts)
        .unwrap_or_else(|| clean.clone());
    // Degenerate edges: contracted to a point.
    let tiny = 1e-9 * radius;
    let degenerate_edges: Vec<usize> = pr
        .edge_vertices
        .iter()
        .enumerate()
        .filter(|&(_, &(s, t))| out_pts[s].distance(out_pts[t]) <= tiny)
        .map(|(e, _)| e)
        .collect();
    if settings.remove_degenerate && !degenerate_edges.is_empty() {
        shape = remove_degenerate(&shape, tiny);
    }
    let crossings: Vec<[usize; 2]> = self_intersections(&shape)
        .into_iter()
        .map(|c| [c.a, c.b])
        .collect();
    let returned_input = settings.strict && !crossings.is_empty();
    if returned_input {
        shape = clean.clone();
    }
    let n = pts.len().max(1) as f64;
    let disp: Vec<f64> = shape
        .vertices()
        .zip(pts)
        .map(|(a, &b)| a.distance(b))
        .collect();
    let (area_before, area_after) = (clean.area(), shape.area());
    let quality = Quality {
        max_displacement: disp.iter().copied().fold(0.0, f64::max),
        rms_displacement: (disp.iter().map(|d| d * d).sum::<f64>() / n).sqrt(),
        area_before,
        area_after,
        area_change_rel: if area_before.abs() > 0.0 {
            (area_after - area_before) / area_before
        } else {
            0.0
        },
    };
    let mut pairs: Vec<[usize; 2]> = best
        .sol
        .selected
        .iter()
        .filter_map(|&p| pr.candidates.get(p).map(|c| c.edges))
        .collect();
    pairs.sort_unstable();
    let mut used = vec![false; pr.edge_count()];
    for p in &pairs {
        for &e in p {
            used[e] = true;
        }
    }
    let unpaired = (0..pr.edge_count()).filter(|&e| !used[e]).collect();
    let sol = &best.sol;
    let gap = if sol.objective.abs() > 0.0 {
        ((sol.objective - sol.bound) / sol.objective.abs()).max(0.0)
    } else {
        0.0
    };
    let per_angle = if per_angle.is_empty() {
        vec![best.angle_result()]
    } else {
        per_angle
    };
    let mirror_certificate = certify(&shape, &axis, radius);
    let report = SymmetrizeReport {
        parameters: settings.clone(),
        frame_scale: scale,
        axis,
        refined,
        objective: sol.objective,
        deformation: sol.deformation,
        tolerance_term: pr.lambda * (pr.candidates.len() - sol.selected.len()) as f64,
        bound: sol.bound,
        gap,
        status,
        candidates: pr.candidates.len(),
        pairs,
        unpaired,
        quality,
        symmetry_error,
        degenerate_edges,
        self_intersections: crossings,
        returned_input,
        mirror_certificate,
        per_angle,
        nodes,
        time_ms: run_clock.elapsed_ms(),
    };
    Symmetrized { shape, report }
}

/// The exact detector's independent verdict on the output ([`crate::exact::certify_mirror`])
/// at 1e-9 of the enclosing radius: far above the solver's round-off, far below any real
/// asymmetry.
fn certify(shape: &Shape, axis: &Axis, radius: f64) -> MirrorCheck {
    let tolerance = 1e-9 * radius.max(f64::MIN_POSITIVE);
    let point = DVec2::new(axis.point[0], axis.point[1]);
    let direction = DVec2::new(axis.direction[0], axis.direction[1]);
    match crate::exact::certify_mirror(shape, point, direction, tolerance) {
        Ok(c) => MirrorCheck {
            holds: c.holds,
            max_residual: c.max_residual,
            tolerance,
        },
        // An output that is no longer a valid shape (contracted edges removed) is not certified.
        Err(_) => MirrorCheck {
            holds: false,
            max_residual: f64::INFINITY,
            tolerance,
        },
    }
}

/// Drops the start vertex of every edge shorter than `tiny` (rings that would become too
/// small are kept as they are).
fn remove_degenerate(shape: &Shape, tiny: f64) -> Shape {
    let rings = shape
        .rings
        .iter()
        .map(|r| {
            let n = r.points.len();
            let keep: Vec<DVec2> = (0..n)
                .filter(|&j| {
                    let next = if r.closed { (j + 1) % n } else { j + 1 };
                    match r.points.get(next) {
                        Some(&q) if next != j => r.points[j].distance(q) > tiny,
                        _ => true,
                    }
                })
                .map(|j| r.points[j])
                .collect();
            let min = if r.closed { 3 } else { 2 };
            if keep.len() >= min {
                Ring {
                    points: keep,
                    closed: r.closed,
                }
            } else {
                r.clone()
            }
        })
        .collect();
    Shape::new(rings)
}
