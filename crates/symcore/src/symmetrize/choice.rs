//! Which group a run enforces: the mirror (`D1`, the paper's formulation, [`super::sweep`]),
//! a fixed `Ck` / `Dk` ([`super::group_solve`]), or `auto`.
//!
//! # The `auto` rule
//! Groups are proposed by the exact detector run at growing tolerances (1e-3 … 1e-1 of the
//! enclosing radius): every `Ck` / `Dk` (`k ≥ 2`) it finds on the way and their subgroups of
//! the same kind are solved (at most 12, largest first), and so is `D1`. Each solve's key is `E_d − Σ savings` in the same solve frame, where a relation
//! saves λ times the part of an edge's description it makes redundant ([`super::orbits`]): a
//! larger group explains more of each edge, so it may cost more deformation — up to λ per
//! edge description it makes redundant, exactly the price the paper puts on a mirror pair. A
//! group is *eligible* only when it explains the whole shape: the output has it exactly (the
//! certificate holds) and is valid; its key then counts every edge as explained
//! (`E_d − λ n (|G| − 1)/|G|`), since the output's own symmetry does. The answer is the eligible group with the least key;
//! ties go to `D1`, then to the larger group. So a shape that a group fits only in part
//! (a few edges that happen to match under a rotation) stays `D1`.

use super::group::{GroupChoice, PlanarGroup};
use super::group_solve::{GroupRun, exact_frame, finish_group};
use super::sweep::symmetrize_mirror;
use super::{AutoCandidate, Axis, GroupCertificate, GroupReport, SymmetrizeOptions, Symmetrized};
use crate::clock::Deadline;
use crate::error::{Error, GeometryError};
use crate::geometry::min_enclosing_circle;
use crate::shape::Shape;
use crate::validate_polygon;
use glam::DVec2;

/// [`super::symmetrize`] with a progress callback `progress(done, total)` over the axes (of
/// the mirror sweep).
///
/// # Errors
/// As [`super::symmetrize`].
pub fn symmetrize_with_progress(
    shape: &Shape,
    settings: &SymmetrizeOptions,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Symmetrized, Error> {
    settings.validate()?;
    match settings.group.fixed() {
        Some(PlanarGroup::Dihedral(1)) | Some(PlanarGroup::Cyclic(1)) => {
            symmetrize_mirror(shape, settings, progress)
        }
        Some(group) => {
            let clock = Deadline::unlimited();
            let input = Prepared::of(shape)?;
            let run = input.run(settings);
            let (mut out, _) = solve_group(&run, group)?;
            out.report.time_ms = clock.elapsed_ms();
            Ok(out)
        }
        None => symmetrize_auto(shape, settings, progress),
    }
}

/// The validated input, its vertices, enclosing circle and nesting.
struct Prepared {
    clean: Shape,
    pts: Vec<DVec2>,
    center: DVec2,
    radius: f64,
    nesting: Option<crate::Nesting>,
}

impl Prepared {
    fn of(shape: &Shape) -> Result<Self, Error> {
        let (clean, _warnings) = crate::validate::validate(shape)?;
        let pts: Vec<DVec2> = clean.vertices().collect();
        let circle = min_enclosing_circle(&pts).ok_or(GeometryError::Empty)?;
        if circle.radius.is_nan() || circle.radius <= 0.0 {
            return Err(GeometryError::ZeroExtent.into());
        }
        let v = validate_polygon(&clean);
        let nesting = v.nesting.filter(|_| v.violations.is_empty());
        Ok(Self {
            clean,
            pts,
            center: circle.center,
            radius: circle.radius,
            nesting,
        })
    }

    fn run<'a>(&'a self, settings: &'a SymmetrizeOptions) -> GroupRun<'a> {
        GroupRun {
            clean: &self.clean,
            pts: &self.pts,
            center: self.center,
            radius: self.radius,
            scale: settings.reference_radius / self.radius,
            nesting: self.nesting.as_ref(),
            settings,
            deadline: Deadline::new(settings.time_limit_s),
        }
    }
}

/// Solves one group (the input's own frame when it already has the group exactly) and
/// returns the output with its key `E_d − Σ savings`.
fn solve_group(run: &GroupRun<'_>, group: PlanarGroup) -> Result<(Symmetrized, f64), Error> {
    if let Some((center, angle)) = exact_frame(run.clean, group) {
        let s = run.solve_at(group, run.frame(center, angle))?;
        let key = s.key;
        let per_angle = vec![s.angle_result()];
        let nodes = s.nodes;
        return Ok((finish_group(run, s, per_angle, nodes, false, true), key));
    }
    let (best, per_angle, nodes, refined) = run.solve(group)?;
    let key = best.key;
    Ok((
        finish_group(run, best, per_angle, nodes, refined, false),
        key,
    ))
}

/// At most this many groups are proposed.
const MAX_PROPOSALS: usize = 12;

/// The groups the exact detector finds at growing tolerances, and their subgroups of the
/// same kind (`D_d`, `C_d` for `d | k`, `d ≥ 2`): a noisy shape may reach a larger group at a
/// tolerance where its own is skipped over. Largest first, at most [`MAX_PROPOSALS`].
fn proposals(shape: &Shape) -> Vec<PlanarGroup> {
    let mut out: Vec<PlanarGroup> = Vec::new();
    for eps in [1e-3, 2e-3, 5e-3, 1e-2, 2e-2, 3e-2, 5e-2, 7e-2, 1e-1] {
        let opts = crate::ExactOptions::with_eps(eps);
        let Ok(r) = crate::exact::detect_shape(shape, &opts) else {
            continue;
        };
        let name = r.group.name.as_str();
        let (kind, k) = name.split_at(1.min(name.len()));
        let Ok(k) = k.parse::<u32>() else { continue };
        for d in (2..=k.min(super::MAX_GROUP_K)).filter(|d| k % d == 0) {
            let g = match kind {
                "C" => PlanarGroup::Cyclic(d),
                "D" => PlanarGroup::Dihedral(d),
                _ => continue,
            };
            if !out.contains(&g) {
                out.push(g);
            }
        }
    }
    out.sort_by_key(|g| std::cmp::Reverse((g.order(), g.has_mirrors())));
    out.truncate(MAX_PROPOSALS);
    out
}

fn symmetrize_auto(
    shape: &Shape,
    settings: &SymmetrizeOptions,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Symmetrized, Error> {
    let clock = Deadline::unlimited();
    let mirror_settings = settings.clone().group(GroupChoice::Mirror);
    let mirror = symmetrize_mirror(shape, &mirror_settings, progress)?;
    let mirror_key = mirror.report.deformation - settings.lambda * mirror.report.pairs.len() as f64;
    let mut tried = vec![AutoCandidate {
        group: "D1".into(),
        key: mirror_key,
        eligible: true,
    }];
    let mut best: (f64, Symmetrized) = (mirror_key, mirror);
    let input = Prepared::of(shape)?;
    let run = input.run(settings);
    for group in proposals(&input.clean) {
        let (out, key) = solve_group(&run, group)?;
        let eligible = out.report.valid
            && out
                .report
                .group
                .as_ref()
                .is_some_and(|g| g.certificate.contains);
        // An eligible output has the group exactly, so every edge is explained, also where
        // the relations of neighbouring edges imply a link that was not a candidate.
        let key = if eligible {
            let order = group.order() as f64;
            let edges = input.clean.edge_count() as f64;
            out.report.deformation - settings.lambda * edges * (order - 1.0) / order
        } else {
            key
        };
        tried.push(AutoCandidate {
            group: group.name(),
            key,
            eligible,
        });
        let slack = 1e-9 * (best.0.abs() + settings.lambda);
        if eligible && key < best.0 - slack {
            best = (key, out);
        }
    }
    let mut out = best.1;
    let report = &mut out.report;
    report.parameters = settings.clone();
    let group = report.group.take().unwrap_or_else(|| mirror_group(report));
    report.group = Some(GroupReport {
        auto: tried,
        ..group
    });
    report.time_ms = clock.elapsed_ms();
    Ok(out)
}

/// The group fields of a mirror result.
fn mirror_group(report: &super::SymmetrizeReport) -> GroupReport {
    let axis: Axis = report.axis;
    GroupReport {
        group: crate::exact::GroupName {
            name: "D1".into(),
            order: 2,
        },
        center: axis.point,
        axes: vec![axis],
        rotation_deg: 360.0,
        orbits: report.pairs.iter().map(|p| p.to_vec()).collect(),
        certificate: GroupCertificate {
            detected: crate::exact::GroupName {
                name: if report.mirror_certificate.holds {
                    "D1".into()
                } else {
                    "C1".into()
                },
                order: if report.mirror_certificate.holds {
                    2
                } else {
                    1
                },
            },
            contains: report.mirror_certificate.holds,
            tolerance: report.mirror_certificate.tolerance,
        },
        auto: Vec::new(),
    }
}
