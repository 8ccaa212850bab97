//! Symmetrization to a group `C_k` / `D_k` (`k ≥ 2`): the frames to try, one orbit problem
//! per frame solved by miqp's branch-and-bound, the continuous refinement of centre and
//! orientation, and the output with its group report.
//!
//! - **Frames.** The centre starts at the minimum enclosing circle's; `D_k` sweeps the first
//!   axis over `[0°, 180°/k)` in steps of `min(step, 180°/(4k))` (the other axes follow);
//!   `C_k` has one frame (a rotation about the centre has no orientation). An input that
//!   already has the group exactly (the exact detector at 1e-9 of its radius) is answered
//!   unchanged.
//! - **Refinement.** With the best frame's relations fixed, the energy is a quadratic in the
//!   centre (exact minimiser from six samples) and smooth in the orientation (golden
//!   section over one sweep step, the centre re-optimised at each angle); the problem is then
//!   solved again at the refined frame and kept when better.
//! - **Output.** Moved vertices at their optimal positions, the others exactly at the input's;
//!   contracted edges removed as for the mirror; the exact detector's group of the output as
//!   the certificate.

use super::frame::AxisFrame;
use super::group::{Algebra, PlanarGroup};
use super::hypotheses::RingLayout;
use super::orbit_dsu::OrbitDsu;
use super::orbit_search::OrbitSearch;
use super::orbits::{LinkKind, OrbitProblem, build_orbit_problem};
use super::output::{certify, remove_contracted};
use super::sweep::{first_min, map_vec};
use super::valid::OutputCheck;
use super::{
    AngleResult, Axis, GroupCertificate, GroupReport, MirrorCheck, Quality, SymmetrizeOptions,
    SymmetrizeReport, Symmetrized,
};
use crate::clock::Deadline;
use crate::error::Error;
use crate::miqp::{MiqpOptions, MiqpStatus, solve_with};

/// Nodes of the first pass that ranks the frames of a sweep.
const FIRST_PASS_NODES: u64 = 50;
use crate::shape::Shape;
use crate::{Nesting, Violation, validate_polygon, validate_polygon_against};
use glam::DVec2;
use std::f64::consts::PI;

/// The run's fixed facts.
pub(super) struct GroupRun<'a> {
    pub(super) clean: &'a Shape,
    pub(super) pts: &'a [DVec2],
    pub(super) center: DVec2,
    pub(super) radius: f64,
    pub(super) scale: f64,
    pub(super) nesting: Option<&'a Nesting>,
    pub(super) settings: &'a SymmetrizeOptions,
    pub(super) deadline: Deadline,
}

/// One frame's solve.
#[derive(Clone, Debug)]
pub(super) struct GroupSolved {
    pub(super) frame: AxisFrame,
    pub(super) problem: OrbitProblem,
    /// Selected links, ascending.
    pub(super) selected: Vec<usize>,
    /// `E_d − Σ savings` (the search's objective; `+∞`: none found).
    pub(super) key: f64,
    pub(super) bound: f64,
    pub(super) deformation: f64,
    pub(super) status: MiqpStatus,
    pub(super) nodes: u64,
    pub(super) time_ms: f64,
}

impl GroupSolved {
    /// Objective in the report's form: `E_d + ` the savings not made (`≥ 0`).
    fn objective(&self) -> f64 {
        self.key + self.problem.full_saving()
    }

    pub(super) fn angle_result(&self) -> AngleResult {
        AngleResult {
            angle_deg: self.frame.angle.to_degrees().rem_euclid(360.0),
            candidates: self.problem.links.len(),
            objective: self.objective(),
            deformation: self.deformation,
            residual: self.key,
            selected: self.selected.len(),
            status: self.status,
            bound: self.bound + self.problem.full_saving(),
            nodes: self.nodes,
            time_ms: self.time_ms,
        }
    }
}

impl GroupRun<'_> {
    pub(super) fn frame(&self, center: DVec2, angle: f64) -> AxisFrame {
        AxisFrame {
            center,
            angle,
            scale: self.scale,
            f32_coords: false,
        }
    }

    fn move_bound(&self) -> f64 {
        self.settings
            .max_move
            .map_or(f64::INFINITY, |d| d * self.scale)
    }

    fn problem_at(&self, group: PlanarGroup, frame: AxisFrame) -> OrbitProblem {
        let fp: Vec<DVec2> = self.pts.iter().map(|&p| frame.frame_point(p)).collect();
        build_orbit_problem(
            group,
            &RingLayout::of(self.clean),
            &fp,
            self.settings.lambda,
            self.move_bound(),
        )
    }

    fn enforce(&self) -> Option<&Nesting> {
        self.nesting.filter(|_| !self.settings.allow_invalid)
    }

    /// Solves one frame to the run's limits.
    pub(super) fn solve_at(
        &self,
        group: PlanarGroup,
        frame: AxisFrame,
    ) -> Result<GroupSolved, Error> {
        let options = self.settings.search_options(self.deadline);
        self.solve_with_options(group, frame, &options)
    }

    /// Solves one frame with `options`.
    fn solve_with_options(
        &self,
        group: PlanarGroup,
        frame: AxisFrame,
        options: &MiqpOptions,
    ) -> Result<GroupSolved, Error> {
        let problem = self.problem_at(group, frame);
        let clock = Deadline::unlimited();
        let check = self.enforce().map(|nesting| OutputCheck {
            input: self.clean,
            pts: self.pts,
            nesting,
            frame,
        });
        let (selected, key, bound, status, nodes) = {
            let mut search = OrbitSearch::new(&problem, check);
            let r = solve_with(&mut search, options, None)?;
            let sel: Vec<usize> = (0..r.z.len()).filter(|&p| r.z[p]).collect();
            (sel, r.objective, r.bound, r.status, r.nodes)
        };
        let deformation = {
            let mut s = OrbitSearch::new(&problem, None);
            for &p in &selected {
                crate::miqp::Relaxation::select(&mut s, p);
            }
            crate::miqp::Relaxation::value(&mut s) + selected_saving(&problem, &selected)
        };
        Ok(GroupSolved {
            frame,
            problem,
            selected,
            key,
            bound,
            deformation,
            status,
            nodes,
            time_ms: clock.elapsed_ms(),
        })
    }

    /// The frames of the sweep.
    fn frames(&self, group: PlanarGroup) -> Vec<AxisFrame> {
        match group {
            PlanarGroup::Cyclic(_) => vec![self.frame(self.center, 0.0)],
            PlanarGroup::Dihedral(k) => {
                let span = 180.0 / k as f64;
                let step = self.settings.step_deg.min(span / 4.0);
                let n = ((span / step) - 1e-9).ceil().max(1.0) as usize;
                (0..n)
                    .map(|i| self.frame(self.center, (i as f64 * step).to_radians()))
                    .collect()
            }
        }
    }

    /// Solves every frame, the most promising first (see the module docs): a first pass of a
    /// few nodes ranks the frames; the best is solved to the end, and every other one only
    /// as far as it could still beat it (status `pruned` once its bound shows it cannot).
    fn sweep(&self, group: PlanarGroup, frames: Vec<AxisFrame>) -> Result<Vec<GroupSolved>, Error> {
        let full = self.settings.search_options(self.deadline);
        let solve_all = |opts: &MiqpOptions| {
            map_vec(frames.clone(), self.settings.threads, &|_, f| {
                self.solve_with_options(group, f, opts)
            })
            .into_iter()
            .collect::<Result<Vec<_>, Error>>()
        };
        if frames.len() < 2 || self.settings.all_angles {
            return solve_all(&full);
        }
        let mut first_opts = full.clone();
        first_opts.node_limit = Some(FIRST_PASS_NODES.min(self.settings.node_limit));
        let first = solve_all(&first_opts)?;
        let lead = first_min(first.iter().map(|s| s.key)).unwrap_or(0);
        let finish = |s: GroupSolved, opts: &MiqpOptions| -> Result<GroupSolved, Error> {
            if s.status == MiqpStatus::Optimal {
                return Ok(s);
            }
            let mut again = self.solve_with_options(group, s.frame, opts)?;
            again.nodes += s.nodes;
            again.time_ms += s.time_ms;
            Ok(again)
        };
        let lead_solved = finish(first[lead].clone(), &full)?;
        let threshold = lead_solved.key;
        let tol = full.tolerance(threshold);
        let rest = map_vec(first, self.settings.threads, &|i, s| {
            if i == lead {
                return Ok(None);
            }
            if s.status == MiqpStatus::Optimal {
                return Ok(Some(s));
            }
            if s.bound >= threshold - tol {
                return Ok(Some(GroupSolved {
                    status: MiqpStatus::Pruned,
                    ..s
                }));
            }
            let mut cut = full.clone();
            cut.cutoff = Some(threshold - tol);
            let pass_key = s.key;
            let mut r = finish(s, &cut)?;
            if r.key < threshold - tol && pass_key >= threshold - tol {
                // It beats the lead: solve it without the cutoff, so that the answer is
                // exactly a full solve's.
                r = finish(
                    GroupSolved {
                        status: MiqpStatus::Unknown,
                        ..r
                    },
                    &full,
                )?;
            } else if r.key >= threshold - tol
                && matches!(r.status, MiqpStatus::Optimal | MiqpStatus::Infeasible)
            {
                r.status = MiqpStatus::Pruned;
            }
            Ok(Some(r))
        });
        let mut lead_solved = Some(lead_solved);
        rest.into_iter()
            .map(|r: Result<Option<GroupSolved>, Error>| match r? {
                Some(s) => Ok(s),
                None => lead_solved
                    .take()
                    .ok_or(crate::error::GeometryError::Empty.into()),
            })
            .collect()
    }

    /// Sweeps, refines and returns the best frame's solve, with every frame's result and
    /// the total node count.
    pub(super) fn solve(
        &self,
        group: PlanarGroup,
    ) -> Result<(GroupSolved, Vec<AngleResult>, u64, bool), Error> {
        let frames = self.frames(group);
        let step = match group {
            PlanarGroup::Dihedral(k) => (self.settings.step_deg.min(45.0 / k as f64)).to_radians(),
            PlanarGroup::Cyclic(_) => 0.0,
        };
        let solved = self.sweep(group, frames)?;
        let per_angle: Vec<AngleResult> = solved.iter().map(GroupSolved::angle_result).collect();
        let mut nodes: u64 = solved.iter().map(|s| s.nodes).sum();
        let best = first_min(solved.iter().map(|s| {
            if s.status == MiqpStatus::Pruned {
                f64::INFINITY
            } else {
                s.key
            }
        }))
        .unwrap_or(0);
        // Proven best over the frames unless a search that a limit stopped could still beat
        // the chosen frame (or is the chosen frame).
        let best_key = solved.get(best).map_or(f64::INFINITY, |s| s.key);
        let status = solved
            .iter()
            .enumerate()
            .filter(|&(i, s)| {
                let open = !matches!(s.status, MiqpStatus::Optimal | MiqpStatus::Pruned);
                open && (i == best || s.bound < best_key)
            })
            .map(|(_, s)| s.status)
            .next()
            .unwrap_or(MiqpStatus::Optimal);
        let mut best = solved
            .into_iter()
            .nth(best)
            .ok_or(crate::error::GeometryError::Empty)?;
        best.status = status;
        let mut refined = false;
        if self.settings.refine && !best.selected.is_empty() {
            let (center, angle) = refine_frame(self, &best, step);
            let cand = self.solve_at(group, self.frame(center, angle))?;
            nodes += cand.nodes;
            let slack = 1e-12 * (best.deformation.abs() + self.settings.lambda);
            if cand.key < best.key - slack {
                best = cand;
                refined = true;
            }
        }
        Ok((best, per_angle, nodes, refined))
    }
}

fn selected_saving(problem: &OrbitProblem, selected: &[usize]) -> f64 {
    selected.iter().map(|&p| problem.links[p].saving).sum()
}

/// The least energy of `best`'s relations in the frame `(center, angle)` (no displacement
/// bound: the refinement only moves the frame).
fn frame_energy(run: &GroupRun<'_>, best: &GroupSolved, center: DVec2, angle: f64) -> f64 {
    let frame = run.frame(center, angle);
    let p: Vec<DVec2> = run.pts.iter().map(|&q| frame.frame_point(q)).collect();
    let pr = &best.problem;
    let mut dsu = OrbitDsu::new(pr.alg.clone(), &pr.w, &p);
    for &l in &best.selected {
        let link = pr.links[l];
        let h = link.element(&pr.alg);
        for &(a, b) in link.relations() {
            dsu.relate(a, b, h);
        }
    }
    dsu.energy()
}

/// The centre minimising the energy at `angle`: the energy is a quadratic in the centre, so
/// six samples give it exactly.
fn best_center(run: &GroupRun<'_>, best: &GroupSolved, c0: DVec2, angle: f64) -> DVec2 {
    let h = 0.01 * run.radius;
    let e = |dx: f64, dy: f64| frame_energy(run, best, c0 + DVec2::new(dx, dy) * h, angle);
    let (e0, ex, emx, ey, emy, exy) = (
        e(0., 0.),
        e(1., 0.),
        e(-1., 0.),
        e(0., 1.),
        e(0., -1.),
        e(1., 1.),
    );
    // E(x, y) = e0 + gx x + gy y + ½ (a x² + 2 b x y + c y²) in units of h.
    let (gx, gy) = (0.5 * (ex - emx), 0.5 * (ey - emy));
    let (a, c) = (ex + emx - 2.0 * e0, ey + emy - 2.0 * e0);
    let b = exy - e0 - gx - gy - 0.5 * (a + c);
    let det = a * c - b * b;
    let scale = a.abs() + c.abs();
    let well_posed = det.is_finite() && scale > 0.0 && det > 1e-12 * scale * scale;
    if !well_posed {
        return c0;
    }
    let x = -(c * gx - b * gy) / det;
    let y = -(a * gy - b * gx) / det;
    let cand = c0 + DVec2::new(x, y) * h;
    if frame_energy(run, best, cand, angle) <= e0 {
        cand
    } else {
        c0
    }
}

/// Refines the best frame's centre and (for `D_k`) its orientation within `step` (see the
/// module docs).
fn refine_frame(run: &GroupRun<'_>, best: &GroupSolved, step: f64) -> (DVec2, f64) {
    let a0 = best.frame.angle;
    let mut center = best_center(run, best, best.frame.center, a0);
    if step <= 0.0 {
        return (center, a0);
    }
    let f = |a: f64, c0: DVec2| {
        let c = best_center(run, best, c0, a);
        (frame_energy(run, best, c, a), c)
    };
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut lo, mut hi) = (a0 - step, a0 + step);
    let mut x1 = hi - g * (hi - lo);
    let mut x2 = lo + g * (hi - lo);
    let (mut f1, _) = f(x1, center);
    let (mut f2, _) = f(x2, center);
    for _ in 0..40 {
        if f1 <= f2 {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - g * (hi - lo);
            f1 = f(x1, center).0;
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + g * (hi - lo);
            f2 = f(x2, center).0;
        }
    }
    let a = 0.5 * (lo + hi);
    let (ea, ca) = f(a, center);
    let (e0, _) = f(a0, center);
    if ea < e0 {
        center = ca;
        (center, a)
    } else {
        (center, a0)
    }
}

/// The input's own frame for `group` when it already has the group exactly (the exact
/// detector at 1e-9 of its radius): its centre and the angle of one of its mirrors.
pub(super) fn exact_frame(shape: &Shape, group: PlanarGroup) -> Option<(DVec2, f64)> {
    let opts = crate::ExactOptions::with_eps(1e-9);
    let r = crate::exact::detect_shape(shape, &opts).ok()?;
    if !group.is_contained_in(&r.group.name) {
        return None;
    }
    let ops = r.operations();
    let center = ops
        .first()
        .and_then(|op| op.point.get(..2).map(|p| DVec2::new(p[0], p[1])))?;
    let angle = if group.has_mirrors() {
        ops.iter()
            .find(|op| op.kind == crate::OperationKind::Reflection)
            .and_then(|op| op.direction.get(..2).map(|d| (-d[0]).atan2(d[1])))?
    } else {
        0.0
    };
    Some((center, angle))
}

/// The output and report of the chosen frame.
pub(super) fn finish_group(
    run: &GroupRun<'_>,
    best: GroupSolved,
    per_angle: Vec<AngleResult>,
    nodes: u64,
    refined: bool,
    fixed_point: bool,
) -> Symmetrized {
    let (clean, pts, settings) = (run.clean, run.pts, run.settings);
    let pr = &best.problem;
    let frame = best.frame;
    let group = pr.group;
    let tolerance = 1e-9 * run.radius.max(f64::MIN_POSITIVE);
    let mut status = best.status;
    let feasible = best.key.is_finite();
    if !feasible {
        status = MiqpStatus::Infeasible;
    }
    let selected: Vec<usize> = if feasible {
        best.selected.clone()
    } else {
        Vec::new()
    };
    let mut search = OrbitSearch::new(pr, None);
    for &p in &selected {
        crate::miqp::Relaxation::select(&mut search, p);
    }
    let mut out_pts = if fixed_point {
        pts.to_vec()
    } else {
        search
            .output_points(pts, &frame)
            .unwrap_or_else(|| pts.to_vec())
    };
    // Largest residual of a selected relation, in input units.
    let alg = Algebra::new(group.k());
    let to_frame = |p: DVec2| frame.frame_point(p);
    let symmetry_error = selected
        .iter()
        .flat_map(|&l| {
            let link = pr.links[l];
            let h = link.element(&alg);
            link.relations()
                .iter()
                .map(|&(a, b)| {
                    (alg.apply(h, to_frame(out_pts[a])) - to_frame(out_pts[b])).length()
                        / frame.scale
                })
                .collect::<Vec<_>>()
        })
        .fold(0.0, f64::max);
    let contracted_edges: Vec<usize> = pr
        .edge_vertices
        .iter()
        .enumerate()
        .filter(|&(_, &(s, t))| out_pts[s] == out_pts[t])
        .map(|(e, _)| e)
        .collect();
    let full = clean
        .with_positions(&out_pts)
        .unwrap_or_else(|| clean.clone());
    let (mut shape, mut vertex_map) = if settings.keep_contracted {
        (full, (0..pts.len()).collect())
    } else {
        remove_contracted(&full)
    };
    let check = |s: &Shape| match run.nesting {
        Some(n) => validate_polygon_against(s, n),
        None => validate_polygon(s),
    };
    let mut violations: Vec<Violation> = check(&shape).violations;
    let returned_input = settings.strict && !violations.is_empty();
    if returned_input {
        shape = clean.clone();
        vertex_map = (0..pts.len()).collect();
        out_pts = pts.to_vec();
        violations = check(&shape).violations;
    }
    let _ = &out_pts;
    let self_intersections: Vec<[usize; 2]> = violations
        .iter()
        .filter(|v| v.kind.is_edge_pair() && v.edges.len() == 2)
        .map(|v| [v.edges[0], v.edges[1]])
        .collect();
    let outv: Vec<DVec2> = shape.vertices().collect();
    let disp: Vec<f64> = (0..pts.len())
        .map(|v| {
            outv.get(vertex_map[v])
                .map_or(f64::INFINITY, |&q| q.distance(pts[v]))
        })
        .collect();
    let n = pts.len().max(1) as f64;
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
    // Orbits: edges joined by selected links.
    let m = pr.edge_count();
    let mut parent: Vec<usize> = (0..m).collect();
    fn root(parent: &mut [usize], mut e: usize) -> usize {
        while parent[e] != e {
            parent[e] = parent[parent[e]];
            e = parent[e];
        }
        e
    }
    for &l in &selected {
        let [i, j] = pr.links[l].edges;
        let (a, b) = (root(&mut parent, i), root(&mut parent, j));
        if a != b {
            parent[a.max(b)] = a.min(b);
        }
    }
    let mut orbits: Vec<Vec<usize>> = vec![Vec::new(); m];
    for e in 0..m {
        let r = root(&mut parent, e);
        orbits[r].push(e);
    }
    let orbits: Vec<Vec<usize>> = orbits.into_iter().filter(|o| o.len() > 1).collect();
    let mut in_link = vec![false; m];
    for &l in &selected {
        for e in pr.links[l].edges {
            in_link[e] = true;
        }
    }
    let unpaired: Vec<usize> = (0..m).filter(|&e| !in_link[e]).collect();
    let mut pairs: Vec<[usize; 2]> = selected
        .iter()
        .filter(|&&l| pr.links[l].kind == LinkKind::Mirror)
        .map(|&l| pr.links[l].edges)
        .collect();
    pairs.sort_unstable();
    let k = group.k();
    let axes: Vec<Axis> = if group.has_mirrors() {
        (0..k)
            .map(|i| Axis::new(frame.center, frame.angle + PI * i as f64 / k as f64))
            .collect()
    } else {
        Vec::new()
    };
    let axis = Axis::new(frame.center, frame.angle);
    let (certificate, exact_orbits) = group_certificate(&shape, group, tolerance);
    // The output's own orbits when it has the group and keeps the input's numbering (every
    // edge, also where neighbouring relations imply a link that was no candidate); else the
    // edges the selected links join.
    let identity = vertex_map.iter().enumerate().all(|(i, &m)| i == m);
    let orbits = match exact_orbits {
        Some(o) if certificate.contains && identity => o,
        _ => orbits,
    };
    let mirror_certificate: MirrorCheck = certify(&shape, &axis, tolerance);
    let deformation = if fixed_point {
        0.0
    } else {
        best.deformation.max(0.0)
    };
    let objective = best.objective();
    let bound = best.bound + pr.full_saving();
    let gap = if objective.abs() > 0.0 {
        ((objective - bound) / objective.abs()).max(0.0)
    } else {
        0.0
    };
    let report = SymmetrizeReport {
        parameters: settings.clone(),
        frame_scale: run.scale,
        axis,
        refined,
        objective,
        deformation,
        tolerance_term: (objective - deformation).max(0.0),
        bound,
        gap,
        status,
        candidates: pr.links.len(),
        pairs,
        unpaired,
        quality,
        symmetry_error,
        contracted_edges,
        vertex_map,
        valid: violations.is_empty(),
        input_valid: run.nesting.is_some(),
        violations,
        self_intersections,
        returned_input,
        mirror_certificate,
        per_angle,
        nodes,
        time_ms: 0.0,
        group: Some(GroupReport {
            group: crate::exact::GroupName {
                name: group.name(),
                order: group.order(),
            },
            center: [frame.center.x, frame.center.y],
            axes,
            rotation_deg: 360.0 / k as f64,
            orbits,
            certificate,
            auto: Vec::new(),
        }),
    };
    Symmetrized { shape, report }
}

/// The exact detector's group of the output at 1e-9 of the input's radius, whether it
/// contains the requested group, and the output's edge orbits under the detected group
/// (output edge ids; `None` when the detector cannot read the output).
fn group_certificate(
    shape: &Shape,
    group: PlanarGroup,
    tolerance: f64,
) -> (GroupCertificate, Option<Vec<Vec<usize>>>) {
    let mut opts = crate::ExactOptions::with_eps(1e-9);
    opts.max_listed_operations = 2 * super::MAX_GROUP_K as usize;
    match crate::exact::detect_shape(shape, &opts) {
        Ok(r) => {
            let orbits = edge_orbits(shape, &r.operations());
            (
                GroupCertificate {
                    contains: group.is_contained_in(&r.group.name),
                    detected: r.group,
                    tolerance,
                },
                Some(orbits),
            )
        }
        Err(_) => (
            GroupCertificate {
                contains: false,
                detected: crate::exact::GroupName {
                    name: "C1".into(),
                    order: 1,
                },
                tolerance,
            },
            None,
        ),
    }
}

/// The orbits of the edges of `shape` under the vertex permutations of `ops` (edges as
/// unordered vertex pairs); orbits of one edge left out.
fn edge_orbits(shape: &Shape, ops: &[crate::exact::Operation]) -> Vec<Vec<usize>> {
    let edges: Vec<(usize, usize)> = shape.edges().map(|e| (e.start, e.end)).collect();
    let key = |a: usize, b: usize| (a.min(b), a.max(b));
    let index: std::collections::HashMap<(usize, usize), usize> = edges
        .iter()
        .enumerate()
        .map(|(i, &(a, b))| (key(a, b), i))
        .collect();
    let mut parent: Vec<usize> = (0..edges.len()).collect();
    fn root(parent: &mut [usize], mut e: usize) -> usize {
        while parent[e] != e {
            parent[e] = parent[parent[e]];
            e = parent[e];
        }
        e
    }
    for op in ops {
        for (i, &(a, b)) in edges.iter().enumerate() {
            let (Some(&pa), Some(&pb)) = (op.permutation.get(a), op.permutation.get(b)) else {
                continue;
            };
            if let Some(&j) = index.get(&key(pa, pb)) {
                let (x, y) = (root(&mut parent, i), root(&mut parent, j));
                if x != y {
                    parent[x.max(y)] = x.min(y);
                }
            }
        }
    }
    let mut orbits: Vec<Vec<usize>> = vec![Vec::new(); edges.len()];
    for e in 0..edges.len() {
        let r = root(&mut parent, e);
        orbits[r].push(e);
    }
    orbits.into_iter().filter(|o| o.len() > 1).collect()
}
