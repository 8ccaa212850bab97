//! Approximate symmetry detection (Mills et al. 2001): the shared Table 1 sets (fixed and
//! automatic tolerance, all groupings) and growth with n on icosahedral sets of n = 12…1920.
//!
//! `cargo bench --bench approx`; the target is < 10 ms per Table 1 set.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use glam::{DMat3, DVec3};
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};
use std::hint::black_box;
use std::time::Duration;
use symcore::{ApproxOptions, Format, PointCloud, detect_approx as detect, read_points};

const DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/data/pointsets/");

/// A shared point set (read by the project's own JSON reader) and its `eps`; empty when the
/// shared data is not there.
fn load(name: &str) -> (PointCloud, f64) {
    let text = std::fs::read_to_string(format!("{DIR}{name}.json")).unwrap_or_default();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap_or_default();
    let cloud = read_points(&text, Format::Json).unwrap_or(PointCloud::spatial(Vec::new()));
    (cloud, v["eps"].as_f64().unwrap_or(0.0))
}

const TABLE1: &[&str] = &[
    "penta", "cube1", "cube2", "cubeoct1", "icosa1", "cubeoct2", "snubcube", "icosido1",
    "icosido2", "icosido4", "icosido6", "prism60", "rhombix",
];

fn table1(c: &mut Criterion) {
    let mut g = c.benchmark_group("approx_table1");
    for &name in TABLE1 {
        let (cloud, eps) = load(name);
        if cloud.points.is_empty() {
            continue;
        }
        g.bench_function(BenchmarkId::new("fixed_eps", name), |b| {
            b.iter(|| detect(black_box(&cloud), &ApproxOptions::default().eps(eps)))
        });
        g.bench_function(BenchmarkId::new("auto", name), |b| {
            b.iter(|| detect(black_box(&cloud), &ApproxOptions::default()))
        });
    }
    g.finish();
}

/// The icosahedral rotation group with inversion (order 120).
fn ih() -> Vec<DMat3> {
    let pi = std::f64::consts::PI;
    let phi = (1.0 + 5f64.sqrt()) / 2.0;
    let gens = [
        DMat3::from_rotation_x(pi),
        DMat3::from_axis_angle(DVec3::ONE.normalize(), 2.0 * pi / 3.0),
        DMat3::from_axis_angle(DVec3::new(0.0, 1.0, phi).normalize(), 2.0 * pi / 5.0),
        -DMat3::IDENTITY,
    ];
    let same = |a: &DMat3, b: &DMat3| (*a - *b).to_cols_array().iter().all(|d| d.abs() < 1e-6);
    let mut g = vec![DMat3::IDENTITY];
    let mut k = 0;
    while k < g.len() {
        for s in &gens {
            let p = *s * g[k];
            if !g.iter().any(|h| same(h, &p)) {
                g.push(p);
            }
        }
        k += 1;
    }
    g
}

/// `orbits` generic Ih orbits (120 points each) with noise 1e-3; 12 = an icosahedron.
fn ih_set(orbits: usize, rng: &mut SmallRng) -> Vec<DVec3> {
    let g = ih();
    if orbits == 0 {
        let phi = (1.0 + 5f64.sqrt()) / 2.0;
        let mut v = Vec::new();
        for a in [-1.0, 1.0] {
            for b in [-phi, phi] {
                v.extend([
                    DVec3::new(0.0, a, b),
                    DVec3::new(a, b, 0.0),
                    DVec3::new(b, 0.0, a),
                ]);
            }
        }
        return v;
    }
    let mut pts = Vec::new();
    for k in 0..orbits {
        let r = 1.0 + k as f64;
        let seed = DVec3::new(0.8, 0.35, 0.12 + 0.05 * k as f64).normalize() * r;
        for q in &g {
            let n = DVec3::new(
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
            );
            pts.push(*q * seed + n * 1e-3);
        }
    }
    pts
}

fn growth(c: &mut Criterion) {
    let mut g = c.benchmark_group("approx_growth");
    let mut rng = SmallRng::seed_from_u64(5);
    for orbits in [0usize, 1, 2, 4, 8, 16] {
        let pts = ih_set(orbits, &mut rng);
        let n = pts.len();
        let cloud = PointCloud::spatial(pts.clone());
        // Stage 1 alone, every level read (the worst case, all pairs sorted): no grouping is
        // large enough to be analysed.
        g.bench_function(BenchmarkId::new("stage1_all_levels", n), |b| {
            b.iter(|| {
                detect(
                    black_box(&cloud),
                    &ApproxOptions::default()
                        .max_groupings(usize::MAX)
                        .min_points(n + 1),
                )
            })
        });
        g.bench_function(BenchmarkId::new("detect_first_grouping_eps", n), |b| {
            b.iter(|| {
                detect(
                    black_box(&cloud),
                    &ApproxOptions::default().eps(0.01).max_groupings(1),
                )
            })
        });
        g.bench_function(BenchmarkId::new("detect_first_grouping_auto", n), |b| {
            b.iter(|| {
                detect(
                    black_box(&cloud),
                    &ApproxOptions::default().max_groupings(1),
                )
            })
        });
    }
    g.finish();
}

/// Noisy prism and antiprism stacks (D50h and D50d/D50h, 2–10 rings of 50 points, noise
/// 1 % of the edge, made like the shared prism60) in automatic mode, all groupings: the
/// cost should grow at most linearly in the points (issue 20: ≤ 10 ms per 100 points).
fn prisms(c: &mut Criterion) {
    let mut g = c.benchmark_group("approx_prisms");
    for twisted in [false, true] {
        for rings in [2usize, 4, 5, 6, 8, 10] {
            let pts = symmetry::fixtures::noisy_prism(50, rings, twisted, 0.01, 250);
            let cloud = PointCloud::spatial(pts);
            let kind = if twisted { "antiprism" } else { "prism" };
            g.bench_function(BenchmarkId::new(kind, 50 * rings), |b| {
                b.iter(|| detect(black_box(&cloud), &ApproxOptions::default()))
            });
        }
    }
    g.finish();
}

fn config() -> Criterion {
    Criterion::default()
        .sample_size(10)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(1))
}

criterion_group! {
    name = benches;
    config = config();
    targets = table1, growth, prisms
}
criterion_main!(benches);
