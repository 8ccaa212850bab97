//! Behaviour of `symcore::symmetrize` beyond the reference optima: output symmetry,
//! idempotence, scale invariance, the ranking, limits as statuses, thread-count determinism,
//! the dense-QP path and the continuous axis refinement.

use glam::DVec2;
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};
use symcore::Shape;
use symcore::miqp::MiqpStatus;
use symcore::{AxisMode, RelaxationKind, Residual, SymmetrizeOptions, Symmetrized, symmetrize};
use symmetry::fixtures::{SHARED, load_obj, paper_shape, planted_mirror_polygon};

/// Shared shapes whose default sweep is proven optimal in a few seconds in debug builds.
const FAST: [&str; 5] = ["bird", "butterfly", "church", "tower", "self_intersection"];

/// [`planted_mirror_polygon`] moved off the origin (its axis angle is `alpha`).
fn planted(h: usize, seed: u64, alpha: f64, noise: f64) -> Shape {
    planted_mirror_polygon(h, seed, alpha, noise).map_points(|p| p + DVec2::new(7.0, -3.0))
}

/// Angle difference modulo 180°.
fn axis_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(180.0);
    d.min(180.0 - d)
}

fn reflect(out: &Symmetrized, p: DVec2) -> DVec2 {
    let a = &out.report.axis;
    let (o, d) = (
        DVec2::new(a.point[0], a.point[1]),
        DVec2::new(a.direction[0], a.direction[1]),
    );
    let q = p - o;
    o + 2.0 * q.dot(d) * d - q
}

/// Every selected pair's edges are exact mirror images (endpoints in either order), in the
/// input's numbering (`input`: the shape that was symmetrized).
fn assert_pairs_symmetric(name: &str, input: &Shape, out: &Symmetrized, tol: f64) {
    let numbered = out.in_input_numbering(input);
    let edges: Vec<(DVec2, DVec2)> = numbered.edges().map(|e| (e.a, e.b)).collect();
    for &[e, f] in &out.report.pairs {
        let (a, b) = edges[e];
        let (c, d) = edges[f];
        let (ra, rb) = (reflect(out, a), reflect(out, b));
        let err = (ra.distance(c).max(rb.distance(d))).min(ra.distance(d).max(rb.distance(c)));
        assert!(err <= tol, "{name}: pair {e}-{f} off by {err:e}");
    }
    assert!(out.report.symmetry_error <= tol, "{name}");
}

#[test]
fn selected_pairs_are_symmetric_to_1e_9() {
    // The shapes the debug-mode CI solves in seconds (the others: see the bench).
    for name in FAST {
        let shape = paper_shape(name);
        let out = symmetrize(&shape, &SymmetrizeOptions::default()).unwrap();
        let r = &out.report;
        assert_eq!(r.status, MiqpStatus::Optimal, "{name}");
        assert!(!r.pairs.is_empty(), "{name}");
        let radius = symcore::min_enclosing_circle(&shape.vertices().collect::<Vec<_>>())
            .unwrap()
            .radius;
        assert_pairs_symmetric(name, &shape, &out, 1e-9 * radius.max(1.0));
        // Pairs and unpaired edges partition the edges.
        let mut all: Vec<usize> = r
            .pairs
            .iter()
            .flatten()
            .copied()
            .chain(r.unpaired.clone())
            .collect();
        all.sort_unstable();
        assert_eq!(all, (0..shape.edge_count()).collect::<Vec<_>>(), "{name}");
        assert!(r.bound <= r.objective + 1e-9 * r.objective.abs());
        assert_eq!(r.per_angle.len(), 18);
    }
}

#[test]
fn symmetric_input_is_a_fixed_point() {
    for (seed, alpha_deg) in [(1u64, 30.0f64), (2, 0.0), (3, 120.0)] {
        let shape = planted(6, seed, alpha_deg.to_radians(), 0.0);
        let out = symmetrize(&shape, &SymmetrizeOptions::default()).unwrap();
        let r = &out.report;
        assert!(
            axis_diff(r.axis.angle_deg, alpha_deg) < 1e-6,
            "{alpha_deg}: {}",
            r.axis.angle_deg
        );
        let want: Vec<[usize; 2]> = (0..6).map(|k| [k, 11 - k]).collect();
        assert_eq!(r.pairs, want, "every edge pairs with its mirror");
        assert!(r.unpaired.is_empty());
        for (a, b) in out.shape.vertices().zip(shape.vertices()) {
            assert!(a.distance(b) < 1e-9, "moved {a} from {b}");
        }
        // And symmetrizing the output again changes nothing.
        let again = symmetrize(&out.shape, &SymmetrizeOptions::default()).unwrap();
        assert_eq!(again.report.pairs, r.pairs);
        for (a, b) in again.shape.vertices().zip(out.shape.vertices()) {
            assert!(a.distance(b) < 1e-9);
        }
    }
}

#[test]
fn scale_does_not_change_the_answer() {
    let shape = paper_shape("bird");
    let big = shape.map_points(|p| 1000.0 * p + DVec2::new(5e4, -2e4));
    // Exact equality without the refinement (its 1-D search is accurate to ~1e-7°).
    let swept = SymmetrizeOptions::default().refine(false);
    let a = symmetrize(&shape, &swept).unwrap();
    let b = symmetrize(&big, &swept).unwrap();
    assert_eq!(a.report.pairs, b.report.pairs);
    let (ra, rb) = (&a.report, &b.report);
    assert!(
        axis_diff(ra.axis.angle_deg, rb.axis.angle_deg) < 1e-9,
        "{} vs {}",
        ra.axis.angle_deg,
        rb.axis.angle_deg
    );
    assert!(
        (ra.objective - rb.objective).abs() <= 1e-9 * ra.objective,
        "{} vs {}",
        ra.objective,
        rb.objective
    );
    let radius = 1000.0 * a.report.frame_scale.recip();
    for (p, q) in a.shape.vertices().zip(b.shape.vertices()) {
        let want = 1000.0 * p + DVec2::new(5e4, -2e4);
        assert!(want.distance(q) <= 1e-9 * radius, "{want} vs {q}");
    }
    let a = symmetrize(&shape, &SymmetrizeOptions::default()).unwrap();
    let b = symmetrize(&big, &SymmetrizeOptions::default()).unwrap();
    assert_eq!(a.report.pairs, b.report.pairs);
    assert!(axis_diff(a.report.axis.angle_deg, b.report.axis.angle_deg) < 1e-4);
    // The paper's raw mode is not scale invariant: λ weighs differently.
    let pa = symmetrize(&shape, &SymmetrizeOptions::paper()).unwrap();
    let pb = symmetrize(&big, &SymmetrizeOptions::paper()).unwrap();
    assert_ne!(pa.report.pairs.len(), pb.report.pairs.len());
}

#[test]
fn unbiased_ranking_finds_the_axis_the_paper_misses() {
    for name in ["butterfly", "bird"] {
        let shape = paper_shape(name);
        let paper = symmetrize(&shape, &SymmetrizeOptions::paper()).unwrap();
        assert_eq!(
            paper.report.axis.angle_deg.round(),
            80.0,
            "{name}: paper mode"
        );
        let s = SymmetrizeOptions::default().refine(false);
        let ours = symmetrize(&shape, &s).unwrap();
        assert_eq!(ours.report.axis.angle_deg.round(), 0.0, "{name}: unbiased");
        // The paper's ranking is selectable on its own.
        let s = SymmetrizeOptions::paper()
            .residual(Residual::Paper)
            .refine(false);
        assert_eq!(
            symmetrize(&shape, &s)
                .unwrap()
                .report
                .axis
                .angle_deg
                .round(),
            80.0
        );
    }
}

#[test]
fn limits_are_statuses() {
    let gear = load_obj(&format!("{SHARED}anchors/miqp/gear192.obj"));
    let s = SymmetrizeOptions::paper()
        .axis(AxisMode::Angle { angle_deg: 0.0 })
        .node_limit(1);
    let out = symmetrize(&gear, &s).unwrap();
    assert_eq!(out.report.status, MiqpStatus::NodeLimit);
    assert!(out.report.bound < out.report.objective && out.report.gap > 0.0);
    assert_pairs_symmetric("gear", &gear, &out, 1e-9 * 100.0);
    let s = SymmetrizeOptions::paper().time_limit_s(Some(0.0));
    let out = symmetrize(&gear, &s).unwrap();
    assert_eq!(out.report.status, MiqpStatus::TimeLimit);
    assert!(out.report.bound <= out.report.objective);
}

#[test]
fn thread_count_does_not_change_results() {
    let shape = paper_shape("church");
    let run = |t| {
        let s = SymmetrizeOptions::default().threads(Some(t));
        symmetrize(&shape, &s).unwrap().report
    };
    let (a, b) = (run(1), run(2));
    assert_eq!(a.pairs, b.pairs);
    assert_eq!(a.axis, b.axis);
    assert_eq!(a.objective.to_bits(), b.objective.to_bits());
    let key = |r: &symcore::SymmetrizeReport| -> Vec<(u64, usize, u64)> {
        r.per_angle
            .iter()
            .map(|p| (p.objective.to_bits(), p.selected, p.nodes))
            .collect()
    };
    assert_eq!(key(&a), key(&b));
}

#[test]
fn dense_qp_path_gives_the_same_optimum() {
    let mut checked = 0;
    for seed in 0..4u64 {
        let shape = planted(3, 10 + seed, 0.3 * seed as f64, 1.5);
        for angle_deg in [0.0, 17.0, 90.0] {
            let angle_deg = angle_deg + (0.3 * seed as f64).to_degrees();
            let s = SymmetrizeOptions::default().axis(AxisMode::Angle { angle_deg });
            let oracle = symmetrize(&shape, &s).unwrap().report;
            let dense = symmetrize(&shape, &s.relaxation(RelaxationKind::DenseQp))
                .unwrap()
                .report;
            assert_eq!(dense.status, MiqpStatus::Optimal, "seed {seed} {angle_deg}");
            let rel = (oracle.objective - dense.objective).abs() / oracle.objective;
            assert!(
                rel < 1e-6,
                "seed {seed} {angle_deg}: {} vs {}",
                oracle.objective,
                dense.objective
            );
            assert_eq!(oracle.pairs, dense.pairs, "seed {seed} {angle_deg}");
            checked += 1;
        }
    }
    assert_eq!(checked, 12);
}

#[test]
fn refined_axis_follows_random_rotations() {
    let mut rng = SmallRng::seed_from_u64(6);
    for name in ["butterfly", "bird", "church", "tower"] {
        let shape = paper_shape(name);
        let base = symmetrize(&shape, &SymmetrizeOptions::default())
            .unwrap()
            .report;
        for _ in 0..2 {
            let rot: f64 = rng.random_range(0.0..180.0);
            let (s, c) = rot.to_radians().sin_cos();
            let turned = shape.map_points(|p| DVec2::new(c * p.x - s * p.y, s * p.x + c * p.y));
            let r = symmetrize(&turned, &SymmetrizeOptions::default())
                .unwrap()
                .report;
            let d = axis_diff(r.axis.angle_deg, base.axis.angle_deg + rot);
            assert!(d < 0.5, "{name} rotated {rot:.2}°: axis off by {d:.3}°");
            assert!(r.refined, "{name}");
        }
    }
    // The planted axis of a noisy shape at an angle between the sweep's steps.
    for seed in 0..3 {
        let alpha: f64 = 10.0 * seed as f64 + 33.7;
        let shape = planted(12, 40 + seed, alpha.to_radians(), 0.4);
        let r = symmetrize(&shape, &SymmetrizeOptions::default())
            .unwrap()
            .report;
        let d = axis_diff(r.axis.angle_deg, alpha);
        assert!(d < 0.5, "planted {alpha}: off by {d:.3}°");
    }
}
