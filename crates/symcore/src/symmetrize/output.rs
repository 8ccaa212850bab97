//! The output of a symmetrization: the symmetrized shape of the chosen axis (vertices
//! moved to their optimal positions, optionally contracted edges removed or the input kept
//! under `strict`), its quality figures, the mirror certificate and the report.

use super::sweep::Solved;
use super::{
    AngleResult, Axis, MirrorCheck, Quality, SymmetrizeOptions, SymmetrizeReport, Symmetrized,
};
use crate::clock::Deadline;
use crate::geometry::self_intersections;
use crate::miqp::MiqpStatus;
use crate::shape::{Ring, Shape};
use glam::DVec2;

/// The output shape of the chosen axis and its report.
#[allow(clippy::too_many_arguments)]
pub(super) fn finish(
    clean: &Shape,
    pts: &[DVec2],
    best: Solved,
    per_angle: Vec<AngleResult>,
    nodes: u64,
    status: MiqpStatus,
    refined: bool,
    scale: f64,
    settings: &SymmetrizeOptions,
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
                (true, Some(&x), Some(&y)) => frame.input_point(DVec2::new(x, y)),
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
