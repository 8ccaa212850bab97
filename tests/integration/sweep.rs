//! The sweep's cross-angle pruning (the symmetrize sweep): it never changes the
//! chosen axis, pairs or objective against a sweep that proves every angle
//! (`SymmetrizeOptions::all_angles`), its reports do not depend on the thread count, and it makes
//! exactly symmetric shapes fast (our D24 gear) while staying idempotent on them.

use crate::support::data::asset;
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};
use symcore::MiqpStatus;
use symcore::Shape;
use symcore::{
    AngleResult, Residual, SymmetrizeOptions, SymmetrizeReport, Symmetrized, symmetrize,
};
use symmetry::fixtures::{paper_shape, planted_mirror_polygon};

fn run(shape: &Shape, s: &SymmetrizeOptions) -> Symmetrized {
    symmetrize(shape, s).unwrap()
}

/// The ranking key of an angle's Eq. 8 value `v`.
fn key_of(a: &AngleResult, v: f64, s: &SymmetrizeOptions) -> f64 {
    match s.residual {
        Residual::Unbiased => v - s.lambda * a.candidates as f64,
        Residual::Paper => v,
    }
}

/// Checks a pruned sweep against a proven one; returns (pruned angles, nodes, nodes).
fn same_answer(name: &str, shape: &Shape, s: &SymmetrizeOptions) -> (usize, u64, u64) {
    let pruned = run(shape, s);
    let full = run(shape, &s.clone().all_angles(true));
    let (p, f): (&SymmetrizeReport, &SymmetrizeReport) = (&pruned.report, &full.report);
    assert_eq!(p.axis, f.axis, "{name}: axis");
    assert_eq!(p.pairs, f.pairs, "{name}: pairs");
    assert_eq!(
        p.objective.to_bits(),
        f.objective.to_bits(),
        "{name}: objective"
    );
    assert_eq!(p.deformation.to_bits(), f.deformation.to_bits(), "{name}");
    assert_eq!(p.bound.to_bits(), f.bound.to_bits(), "{name}: bound");
    assert_eq!((p.status, p.refined), (f.status, f.refined), "{name}");
    assert_eq!(p.status, MiqpStatus::Optimal, "{name}");
    for (v, w) in pruned.shape.vertices().zip(full.shape.vertices()) {
        assert_eq!(v, w, "{name}: output");
    }
    // The best key over the sweep (all angles proven).
    let best = f
        .per_angle
        .iter()
        .map(|a| key_of(a, a.objective, s))
        .fold(f64::INFINITY, f64::min);
    let mut count = 0;
    assert_eq!(p.per_angle.len(), f.per_angle.len());
    for (a, b) in p.per_angle.iter().zip(&f.per_angle) {
        let at = format!("{name} at {}°", a.angle_deg);
        assert_eq!(b.status, MiqpStatus::Optimal, "{at}: the proven sweep");
        assert_eq!((a.angle_deg, a.candidates), (b.angle_deg, b.candidates));
        if a.status == MiqpStatus::Pruned {
            count += 1;
            // A proven bound, which shows the angle cannot rank first.
            assert!(a.bound <= b.objective + 1e-9 * b.objective.abs(), "{at}");
            assert!(key_of(a, a.bound, s) > best, "{at}");
            assert!(
                a.objective >= b.objective - 1e-9 * b.objective.abs(),
                "{at}"
            );
        } else {
            // Solved to optimality: exactly the proven sweep's answer.
            assert_eq!(a.status, MiqpStatus::Optimal, "{at}");
            assert_eq!(a.objective.to_bits(), b.objective.to_bits(), "{at}");
            assert_eq!(a.deformation.to_bits(), b.deformation.to_bits(), "{at}");
            assert_eq!(a.selected, b.selected, "{at}");
        }
    }
    (count, p.nodes, f.nodes)
}

#[test]
fn pruning_never_changes_the_answer() {
    let mut shapes: Vec<(String, Shape)> = [
        "butterfly.obj",
        "letter_a.obj",
        "chair.svg",
        "star5.wkt",
        "leaf.txt",
    ]
    .iter()
    .map(|n| (n.to_string(), asset(n)))
    .collect();
    for n in ["bird", "butterfly", "self_intersection"] {
        shapes.push((format!("paper/{n}"), paper_shape(n)));
    }
    let mut rng = SmallRng::seed_from_u64(8);
    for seed in 0..4 {
        let alpha: f64 = rng.random_range(0.0..180.0);
        shapes.push((
            format!("planted {seed} at {alpha:.1}°"),
            planted_mirror_polygon(5, 70 + seed, alpha.to_radians(), 2.0),
        ));
    }
    let (mut pruned, mut nodes, mut full_nodes) = (0, 0, 0);
    for (name, shape) in &shapes {
        for s in [
            SymmetrizeOptions::default(),
            SymmetrizeOptions::default().residual(Residual::Paper),
            SymmetrizeOptions::default().refine(false).lambda(80.0),
            SymmetrizeOptions::default().hv_deg(Some(10.0)),
            // The paper's raw mode prunes the same way (its key is Eq. 8 itself).
            SymmetrizeOptions::paper(),
        ] {
            let (p, n, f) = same_answer(name, shape, &s);
            pruned += p;
            nodes += n;
            full_nodes += f;
        }
    }
    // Pruning happens, and it saves work.
    assert!(pruned > 3 * shapes.len(), "{pruned} pruned angles");
    assert!(2 * nodes < full_nodes, "{nodes} vs {full_nodes} nodes");
}

#[test]
fn all_angles_proves_every_angle_in_both_modes() {
    let shape = paper_shape("bird");
    for base in [SymmetrizeOptions::default(), SymmetrizeOptions::paper()] {
        let all = base.clone().all_angles(true);
        let r = run(&shape, &all).report;
        assert!(
            r.per_angle.iter().all(|a| a.status == MiqpStatus::Optimal),
            "{all:?}"
        );
        let r = run(&shape, &base).report;
        assert!(
            r.per_angle.iter().any(|a| a.status == MiqpStatus::Pruned),
            "{base:?}"
        );
        assert_eq!(r.status, MiqpStatus::Optimal);
    }
}

#[test]
fn thread_count_does_not_change_the_report() {
    // leaf.txt has an angle whose search the cutoff shapes (it is re-solved without it).
    for shape in [
        paper_shape("church"),
        asset("leaf.txt"),
        asset("house_facade.geojson"),
    ] {
        let report = |t| {
            let s = SymmetrizeOptions::default().threads(Some(t));
            let mut r = run(&shape, &s).report;
            r.time_ms = 0.0;
            r.parameters.threads = None;
            for a in &mut r.per_angle {
                a.time_ms = 0.0;
            }
            r
        };
        let one = report(1);
        assert!(one.per_angle.iter().any(|a| a.status == MiqpStatus::Pruned));
        for t in [2, 3] {
            // Everything, per-angle statuses, bounds and node counts included.
            assert_eq!(report(t), one, "{t} threads");
        }
    }
}

#[test]
fn exactly_symmetric_gear_is_fast_and_a_fixed_point() {
    // Our D24 gear: 18,188 nodes to prove every angle (> 60 s in debug builds), ~630 pruned;
    // the node limit only keeps a regression from hanging the test.
    let gear = asset("gear24.obj");
    let s = SymmetrizeOptions::default().node_limit(20_000);
    let out = run(&gear, &s);
    let r = &out.report;
    assert_eq!(r.status, MiqpStatus::Optimal);
    assert!(r.nodes < 5_000, "{} nodes", r.nodes);
    assert_eq!(r.axis.angle_deg, 0.0);
    // Every edge that has a mirror partner is paired; the two that cross the axis are their
    // own mirror images.
    assert_eq!(r.pairs.len(), 59);
    assert_eq!(r.unpaired.len(), 2);
    assert!(r.mirror_certificate.holds);
    assert!(r.deformation.abs() < 1e-9, "{}", r.deformation);
    for (a, b) in out.shape.vertices().zip(gear.vertices()) {
        assert!(a.distance(b) < 1e-9, "moved {b} to {a}");
    }
    // The mirror axes among the swept angles (every 30°) are solved, the others pruned (or
    // closed at their root, if the bound proves their start selection optimal).
    for a in &r.per_angle {
        let on_axis = (a.angle_deg.round() as i64) % 30 == 0;
        if on_axis {
            assert_eq!(a.status, MiqpStatus::Optimal, "{}°", a.angle_deg);
        } else {
            assert!(
                a.status == MiqpStatus::Pruned || (a.status == MiqpStatus::Optimal && a.nodes == 1),
                "{}°: {:?}",
                a.angle_deg,
                a.status
            );
        }
    }
    assert!(r.per_angle.iter().any(|a| a.status == MiqpStatus::Pruned));
    // Idempotence: once more changes nothing (the axis may be another of the tied mirror
    // axes: the output differs from the input by round-off).
    let again = run(&out.shape, &s).report;
    assert_eq!(again.status, MiqpStatus::Optimal);
    assert_eq!(again.pairs.len(), 59);
    assert!(again.deformation.abs() < 1e-9 && again.quality.max_displacement < 1e-9);
}
