//! The driver: axis sweep (parallel with rayon behind the `parallel` feature, sequential
//! otherwise, same results), ranking, cross-angle pruning, and the continuous refinement of
//! the best axis ([`super::refine`]); the output is made by [`super::output`].
//!
//! - **Determinism.** Every axis is solved independently with a deterministic node limit;
//!   results are collected in angle order and the best is the first minimum (ties go to the
//!   smaller angle), whatever the thread count.
//! - **Cross-angle pruning** (default, in paper mode too; off with
//!   [`SymmetrizeOptions::all_angles`] and for a single axis). Only the best angle matters, and the ranking key
//!   differs from an axis's Eq. 8 objective by a per-axis constant (`λ·candidates` for the
//!   unbiased key, 0 for the paper's), so a key threshold is an objective cutoff at every
//!   axis. (1) A first pass runs the solver's start heuristic and root node at every axis;
//!   (2) the axis with the smallest first-pass key is solved in full, and its key `K` is the
//!   threshold; (3) every other axis is solved with the cutoff that stands for `K` plus a
//!   margin (twice the gap tolerance and 1e-9 relative): an axis that cannot rank below it
//!   ends as soon as its bound shows so ([`MiqpStatus::Pruned`], reporting its best found
//!   and its proven bound), often at the root. An axis that can get below the cutoff ends
//!   with exactly a full solve's answer (the cutoff changes the search only when it is below
//!   the start incumbent; then the axis is re-solved without it), so the chosen angle, its
//!   pairs and objective are those of a sweep that proves every angle. `K` comes from a
//!   deterministic pass, not from racing threads: reports, node counts included, do not
//!   depend on the thread count. (The refinement's re-solves run without a cutoff: they
//!   nearly always beat the best key, so one saves nothing.)
//! - **Refinement** ([`super::refine`]): the best axis's matches fixed, its angle and
//!   offset are optimised continuously; the MIQP is then re-solved at the refined axis (twice
//!   at most) and kept if it ranks better.

use super::axis::{AxisSolution, solve_axis};
use super::frame::AxisFrame;
use super::hypotheses::{Match, Problem, RingLayout, build_problem};
use super::output::{RunFacts, finish};
use super::refine::refine_axis;
use super::valid::OutputCheck;
use super::{AngleResult, Axis, AxisMode, Residual, SymmetrizeOptions, Symmetrized};
use crate::clock::Deadline;
use crate::error::{Error, GeometryError};
use crate::geometry::min_enclosing_circle;
use crate::miqp::{MiqpOptions, MiqpStatus};
use crate::shape::Shape;
use crate::{Nesting, validate_polygon};
use glam::DVec2;

/// One solved axis.
#[derive(Clone, Debug)]
pub(super) struct Solved {
    pub(super) frame: AxisFrame,
    pub(super) problem: Problem,
    pub(super) sol: AxisSolution,
    pub(super) time_ms: f64,
}

impl Solved {
    pub(super) fn key(&self, residual: Residual) -> f64 {
        match residual {
            Residual::Paper => self.sol.objective,
            Residual::Unbiased => {
                self.sol.deformation - self.problem.lambda * self.sol.selected.len() as f64
            }
        }
    }

    pub(super) fn angle_result(&self) -> AngleResult {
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

    pub(super) fn matches(&self) -> Vec<Match> {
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
    clean: &'a Shape,
    pts: &'a [DVec2],
    settings: &'a SymmetrizeOptions,
    limits: MiqpOptions,
    /// The input's nesting when validity is a constraint of the search.
    enforce: Option<&'a Nesting>,
}

impl Ctx<'_> {
    fn problem_at(&self, frame: AxisFrame) -> Problem {
        let fpts: Vec<DVec2> = self.pts.iter().map(|&p| frame.frame_point(p)).collect();
        let mut problem = build_problem(
            &self.layout,
            &fpts,
            self.settings.lambda,
            self.settings.hv_deg,
        );
        if let Some(d) = self.settings.max_move {
            // Per coordinate D/√2 (a box inside the disc of radius D), in frame units.
            problem.coord_bound = d * frame.scale * std::f64::consts::FRAC_1_SQRT_2;
        }
        problem
    }

    fn solve_at(&self, frame: AxisFrame) -> Result<Solved, Error> {
        let clock = Deadline::unlimited();
        let problem = self.problem_at(frame);
        let mut s = self.solve_problem(frame, problem, &self.limits)?;
        s.time_ms = clock.elapsed_ms();
        Ok(s)
    }

    fn solve_problem(
        &self,
        frame: AxisFrame,
        problem: Problem,
        limits: &MiqpOptions,
    ) -> Result<Solved, Error> {
        let clock = Deadline::unlimited();
        let check = self.enforce.map(|nesting| OutputCheck {
            input: self.clean,
            pts: self.pts,
            nesting,
            frame,
        });
        let sol = solve_axis(&problem, self.settings.relaxation, limits, check)?;
        Ok(Solved {
            frame,
            problem,
            sol,
            time_ms: clock.elapsed_ms(),
        })
    }

    /// The first pass at an axis: the solver's start heuristic and the root node only (its
    /// incumbent, and its root bound unless the root already closes the search).
    fn first_pass(&self, frame: AxisFrame) -> Result<Solved, Error> {
        let clock = Deadline::unlimited();
        let problem = self.problem_at(frame);
        let mut limits = self.limits.clone();
        limits.node_limit = Some(1);
        let mut s = self.solve_problem(frame, problem, &limits)?;
        s.time_ms = clock.elapsed_ms();
        Ok(s)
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
        let tol = self.limits.tolerance(scale);
        self.objective_of_key(problem, threshold)
            + 2.0 * tol
            + 1e-9 * (scale + self.settings.lambda)
    }

    /// Finishes an axis after its [`Ctx::first_pass`] when only a key below `threshold`
    /// matters: the search starts from the cutoff that stands for `threshold`, so it closes
    /// nodes that cannot get there, and an axis whose root bound is already beyond it is done
    /// ([`MiqpStatus::Pruned`]). An axis that can get there ends with the same answer as a
    /// solve without the cutoff (it is re-solved without it if the cutoff shaped its search).
    fn finish_below(&self, first: Solved, threshold: f64) -> Result<Solved, Error> {
        let mut first = first;
        if first.sol.status == MiqpStatus::Optimal {
            return Ok(first);
        }
        let cutoff = self.cutoff(&first.problem, threshold);
        let tol = self.limits.tolerance(cutoff);
        if first.sol.bound >= cutoff - tol {
            first.sol.status = MiqpStatus::Pruned;
            return Ok(first);
        }
        let (pass_nodes, pass_ms, pass_value) =
            (first.sol.nodes, first.time_ms, first.sol.objective);
        let mut limits = self.limits.clone();
        limits.cutoff = Some(cutoff);
        let mut s = self.solve_problem(first.frame, first.problem, &limits)?;
        if s.sol.objective < cutoff && pass_value >= cutoff {
            // Something beats the cutoff, which was below the start incumbent and so shaped
            // the search: solve again without it, so that the answer (near-ties included) is
            // exactly a full solve's.
            let nodes = s.sol.nodes;
            let ms = s.time_ms;
            s = self.solve_problem(s.frame, s.problem, &self.limits)?;
            s.sol.nodes += nodes;
            s.time_ms += ms;
        }
        s.sol.nodes += pass_nodes;
        s.time_ms += pass_ms;
        Ok(s)
    }

    /// Solves an axis without a cutoff after its [`Ctx::first_pass`].
    fn finish_full(&self, first: Solved) -> Result<Solved, Error> {
        if first.sol.status == MiqpStatus::Optimal {
            return Ok(first);
        }
        let (pass_nodes, pass_ms) = (first.sol.nodes, first.time_ms);
        let mut s = self.solve_problem(first.frame, first.problem, &self.limits)?;
        s.sol.nodes += pass_nodes;
        s.time_ms += pass_ms;
        Ok(s)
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
pub(super) fn map_vec<T: Send, U: Send>(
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
pub(super) fn first_min(keys: impl Iterator<Item = f64>) -> Option<usize> {
    let mut best: Option<(usize, f64)> = None;
    for (i, k) in keys.enumerate() {
        if best.is_none_or(|(_, b)| k < b) {
            best = Some((i, k));
        }
    }
    best.map(|(i, _)| i)
}

/// The mirror (`D1`) symmetrization with a progress callback `progress(done, total)` over
/// the axes.
///
/// # Errors
/// As [`super::symmetrize`].
pub(super) fn symmetrize_mirror(
    shape: &Shape,
    settings: &SymmetrizeOptions,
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
    // Validity is a constraint of the search (not in paper mode or with allow_invalid), for
    // a valid input: then the input itself (no pair selected) is a valid answer.
    let input_validity = validate_polygon(&clean);
    let input_nesting = input_validity
        .nesting
        .filter(|_| input_validity.violations.is_empty());
    let enforce = input_nesting
        .as_ref()
        .filter(|_| !settings.paper && !settings.allow_invalid);
    let ctx = Ctx {
        layout: RingLayout::of(&clean),
        clean: &clean,
        pts: &pts,
        settings,
        limits: settings.search_options(deadline),
        enforce,
    };
    let frame_at = |center: DVec2, angle: f64| AxisFrame {
        center,
        angle,
        scale,
        f32_coords,
    };
    let frames: Vec<AxisFrame> = match settings.axis {
        AxisMode::Sweep => {
            let n = ((180.0 / settings.step_deg) - 1e-9).ceil().max(1.0) as usize;
            let mut frames: Vec<AxisFrame> = (0..n)
                .map(|i| frame_at(circle.center, (i as f64 * settings.step_deg).to_radians()))
                .collect();
            // The input's exact mirror axes join the sweep (not in paper mode): an input that
            // already is mirror symmetric is then answered at its own axis, unchanged.
            if !settings.paper {
                frames.extend(
                    exact_mirrors(&clean)
                        .into_iter()
                        .map(|(point, angle)| frame_at(point, angle)),
                );
            }
            frames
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
    // Cross-angle pruning (see the module docs); every angle is proven with `all_angles` and
    // for a single axis.
    let prune = settings.axis == AxisMode::Sweep && !settings.all_angles && total > 1;
    let solved: Vec<Solved> = if prune {
        let first = map_vec(frames, settings.threads, &|_, f| ctx.first_pass(f))
            .into_iter()
            .collect::<Result<Vec<Solved>, Error>>()?;
        let lead = first_min(first.iter().map(|s| s.key(residual))).ok_or(GeometryError::Empty)?;
        let mut slots: Vec<Option<Solved>> = first.into_iter().map(Some).collect();
        let lead_first = slots[lead].take().ok_or(GeometryError::Empty)?;
        let lead_solved = ctx.finish_full(lead_first)?;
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
            .map(|s| match s {
                Some(r) => r,
                None => lead_solved.take().ok_or(GeometryError::Empty.into()),
            })
            .collect::<Result<Vec<Solved>, Error>>()?
    } else {
        map_vec(frames, settings.threads, &|_, f| {
            let s = ctx.solve_at(f);
            tick();
            s
        })
        .into_iter()
        .collect::<Result<Vec<Solved>, Error>>()?
    };
    let best_idx = first_min(solved.iter().map(|s| {
        if s.sol.status == MiqpStatus::Pruned {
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
                let open = !matches!(s.sol.status, MiqpStatus::Optimal | MiqpStatus::Pruned);
                open && (i == best_idx || s.sol.bound < ctx.cutoff(&s.problem, best_key))
            })
            .map(|(_, s)| s.sol.status)
            .next()
            .unwrap_or(MiqpStatus::Optimal)
    } else {
        solved
            .iter()
            .map(|s| s.sol.status)
            .find(|&st| st != MiqpStatus::Optimal)
            .unwrap_or(MiqpStatus::Optimal)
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
            let cand = ctx.solve_at(frame_at(center, angle))?;
            nodes += cand.sol.nodes;
            if cand.sol.status != MiqpStatus::Optimal && status == MiqpStatus::Optimal {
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
    let run = RunFacts {
        clean: &clean,
        pts: &pts,
        nesting: input_nesting.as_ref(),
        per_angle,
        nodes,
        status,
        refined,
        scale,
        radius: circle.radius,
        clock: &run_clock,
    };
    Ok(finish(best, run, settings))
}

/// At most this many of the input's exact mirror axes join a sweep (a regular n-gon has n).
const EXACT_AXES: usize = 4;

/// The input's exact mirror axes (the exact detector at its round-off tolerance), as
/// `(point, angle θ)` with direction `(−sin θ, cos θ)`.
fn exact_mirrors(shape: &Shape) -> Vec<(DVec2, f64)> {
    let Ok(result) = crate::exact::detect_shape(shape, &crate::ExactOptions::default()) else {
        return Vec::new();
    };
    result
        .operations()
        .into_iter()
        .filter(|op| op.kind == crate::OperationKind::Reflection)
        .filter_map(|op| {
            let (p, d) = (op.point.get(..2)?, op.direction.get(..2)?);
            Some((DVec2::new(p[0], p[1]), (-d[0]).atan2(d[1])))
        })
        .take(EXACT_AXES)
        .collect()
}
