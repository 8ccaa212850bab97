//! The output of a symmetrization: the symmetrized shape of the chosen axis (vertices moved
//! to their optimal positions, contracted edges removed unless kept, the input unchanged when
//! it already is mirror symmetric), its validity, quality figures, the mirror certificate and
//! the report.

use super::hypotheses::Problem;
use super::sweep::Solved;
use super::{
    AngleResult, Axis, CertificateScope, MirrorCheck, Quality, SymmetrizeOptions, SymmetrizeReport,
    Symmetrized,
};
use crate::clock::Deadline;
use crate::miqp::MiqpStatus;
use crate::shape::{Ring, Shape};
use crate::{Nesting, Violation, validate_polygon, validate_polygon_against};
use glam::DVec2;

use super::frame::AxisFrame;

/// The output position of every vertex: a vertex in a selected match or an H/V constraint
/// sits at its optimal frame position `(x, y)` mapped back to input coordinates; every other
/// vertex keeps its input position exactly (no round trip through the frame).
pub(super) fn output_points(
    pts: &[DVec2],
    frame: &AxisFrame,
    problem: &Problem,
    selected: &[usize],
    x: &[f64],
    y: &[f64],
) -> Vec<DVec2> {
    let mut touched = vec![false; pts.len()];
    let matches = selected
        .iter()
        .filter_map(|&p| problem.candidates.get(p))
        .flat_map(|c| c.matches);
    for (a, b) in matches
        .chain(problem.hv_x.iter().copied())
        .chain(problem.hv_y.iter().copied())
    {
        for v in [a, b] {
            if let Some(t) = touched.get_mut(v) {
                *t = true;
            }
        }
    }
    (0..pts.len())
        .map(|v| match (touched[v], x.get(v), y.get(v)) {
            (true, Some(&x), Some(&y)) => frame.input_point(DVec2::new(x, y)),
            _ => pts[v],
        })
        .collect()
}

/// What [`finish`] needs of the run besides the chosen axis.
pub(super) struct RunFacts<'a> {
    /// The validated input and its vertices.
    pub(super) clean: &'a Shape,
    pub(super) pts: &'a [DVec2],
    /// The input's nesting (`None` when the input is not a valid polygon).
    pub(super) nesting: Option<&'a Nesting>,
    pub(super) per_angle: Vec<AngleResult>,
    pub(super) nodes: u64,
    pub(super) status: MiqpStatus,
    pub(super) refined: bool,
    pub(super) scale: f64,
    pub(super) radius: f64,
    pub(super) clock: &'a Deadline,
}

/// The output shape of the chosen axis and its report.
pub(super) fn finish(best: Solved, run: RunFacts<'_>, settings: &SymmetrizeOptions) -> Symmetrized {
    let (clean, pts) = (run.clean, run.pts);
    let frame = best.frame;
    let pr = &best.problem;
    let sol = &best.sol;
    let axis = Axis::new(frame.center, frame.angle);
    let tolerance = 1e-9 * run.radius.max(f64::MIN_POSITIVE);
    let feasible = sol.objective.is_finite();
    let mut status = run.status;
    if !feasible {
        status = MiqpStatus::Infeasible;
    }
    let selected: &[usize] = if feasible { &sol.selected } else { &[] };
    let matches: Vec<(usize, usize)> = selected
        .iter()
        .filter_map(|&p| pr.candidates.get(p))
        .flat_map(|c| c.matches)
        .collect();
    // A fixed point: an input that already is mirror symmetric about the axis comes back
    // unchanged (the closed form would move it by round-off).
    let input_symmetric = certify(clean, &axis, tolerance).holds;
    let mut out_pts = if feasible && !input_symmetric {
        output_points(pts, &frame, pr, selected, &sol.x, &sol.y)
    } else {
        pts.to_vec()
    };
    let d = DVec2::new(axis.direction[0], axis.direction[1]);
    let reflect = |p: DVec2| {
        let q = p - frame.center;
        frame.center + 2.0 * q.dot(d) * d - q
    };
    let symmetry_error = matches
        .iter()
        .map(|&(a, b)| reflect(out_pts[a]).distance(out_pts[b]))
        .fold(0.0, f64::max);
    // Contracted edges: both endpoints at one point (exactly: the closed form puts them
    // there by construction).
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
    let _ = out_pts;
    let mut pairs: Vec<[usize; 2]> = selected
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
    let unpaired: Vec<usize> = (0..pr.edge_count()).filter(|&e| !used[e]).collect();
    let deformation = if input_symmetric {
        0.0
    } else {
        sol.deformation.max(0.0)
    };
    let gap = if sol.objective.abs() > 0.0 {
        ((sol.objective - sol.bound) / sol.objective.abs()).max(0.0)
    } else {
        0.0
    };
    let per_angle = if run.per_angle.is_empty() {
        vec![best.angle_result()]
    } else {
        run.per_angle
    };
    // The certificate of the final output: the whole shape when its mirror holds; else only
    // the selected matches (unpaired edges need not be symmetric), which then agrees with
    // `symmetry_error`.
    let whole = certify(&shape, &axis, tolerance);
    let mirror_certificate = if whole.holds || unpaired.is_empty() || returned_input {
        whole
    } else {
        MirrorCheck {
            scope: CertificateScope::Pairs,
            holds: symmetry_error <= tolerance,
            max_residual: symmetry_error,
            tolerance,
        }
    };
    let report = SymmetrizeReport {
        parameters: settings.clone(),
        frame_scale: run.scale,
        axis,
        refined: run.refined,
        objective: sol.objective,
        deformation,
        tolerance_term: pr.lambda * (pr.candidates.len() - selected.len()) as f64,
        bound: sol.bound,
        gap,
        status,
        candidates: pr.candidates.len(),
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
        nodes: run.nodes,
        time_ms: run.clock.elapsed_ms(),
        group: None,
    };
    Symmetrized { shape, report }
}

/// The exact detector's independent verdict on a whole shape ([`crate::certify_mirror`]) at
/// `tolerance` (1e-9 of the enclosing radius: far above the solver's round-off, far below any
/// real asymmetry).
pub(super) fn certify(shape: &Shape, axis: &Axis, tolerance: f64) -> MirrorCheck {
    let point = DVec2::new(axis.point[0], axis.point[1]);
    let direction = DVec2::new(axis.direction[0], axis.direction[1]);
    match crate::exact::certify_mirror(shape, point, direction, tolerance) {
        Ok(c) => MirrorCheck {
            scope: CertificateScope::Whole,
            holds: c.holds,
            max_residual: c.max_residual,
            tolerance,
        },
        // A shape the detector cannot read (a ring contracted below three vertices).
        Err(_) => MirrorCheck {
            scope: CertificateScope::Whole,
            holds: false,
            max_residual: f64::INFINITY,
            tolerance,
        },
    }
}

/// Removes every contracted edge (both endpoints at one point) by dropping its start vertex,
/// and maps each input vertex to its output vertex (a dropped vertex to the one that took its
/// place). A ring that would keep fewer than three (two when open) vertices is kept whole.
pub(super) fn remove_contracted(shape: &Shape) -> (Shape, Vec<usize>) {
    let mut rings = Vec::with_capacity(shape.rings.len());
    let mut map = Vec::with_capacity(shape.vertex_count());
    let mut out_offset = 0;
    for r in &shape.rings {
        let n = r.points.len();
        let next = |j: usize| if r.closed { (j + 1) % n } else { j + 1 };
        let dropped = |j: usize| next(j) != j && r.points.get(next(j)) == Some(&r.points[j]);
        let keep: Vec<usize> = (0..n).filter(|&j| !dropped(j)).collect();
        let min = if r.closed { 3 } else { 2 };
        if keep.len() < min || keep.len() == n {
            map.extend((0..n).map(|j| out_offset + j));
            out_offset += n;
            rings.push(r.clone());
            continue;
        }
        // Output index of each kept vertex; a dropped vertex maps to the next kept one
        // along the ring (its point equals it).
        let mut index = vec![usize::MAX; n];
        for (i, &j) in keep.iter().enumerate() {
            index[j] = i;
        }
        for j in 0..n {
            let mut k = j;
            let mut steps = 0;
            while index[k] == usize::MAX && steps < n {
                k = next(k).min(n - 1);
                steps += 1;
            }
            map.push(out_offset + index[k].min(keep.len() - 1));
        }
        out_offset += keep.len();
        rings.push(Ring {
            points: keep.iter().map(|&j| r.points[j]).collect(),
            closed: r.closed,
        });
    }
    (Shape::new(rings), map)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn contracted_edges_are_removed_and_vertices_mapped() {
        let p = |x: f64, y: f64| DVec2::new(x, y);
        // Vertices 1 and 2 coincide (edge 1 contracted), as do 4 and 0 (edge 4, closing).
        let s = Shape::polygon(vec![
            p(0.0, 0.0),
            p(2.0, 0.0),
            p(2.0, 0.0),
            p(2.0, 2.0),
            p(0.0, 0.0),
        ]);
        let (out, map) = remove_contracted(&s);
        let v: Vec<DVec2> = out.vertices().collect();
        assert_eq!(v, vec![p(0.0, 0.0), p(2.0, 0.0), p(2.0, 2.0)]);
        assert_eq!(map, vec![0, 1, 1, 2, 0]);
        for (i, &m) in map.iter().enumerate() {
            assert_eq!(v[m], s.vertices().nth(i).unwrap());
        }
        // Nothing contracted: unchanged, identity map.
        let t = Shape::polygon(vec![p(0.0, 0.0), p(1.0, 0.0), p(0.0, 1.0)]);
        let (same, id) = remove_contracted(&t);
        assert_eq!(same, t);
        assert_eq!(id, vec![0, 1, 2]);
    }
}
