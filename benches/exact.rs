//! Exact detection (Wolter–Woo–Volz) scaling: polygons and planar point sets of 10³…10⁶
//! vertices. Polygons should scale linearly, point sets as n log n. Measured: detection and
//! verification of the whole group (the listed operations are built on demand, not here).
//! Results and load conditions: docs/exact.md.
//!
//! `cargo bench --bench exact`

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use glam::DVec2;
use std::f64::consts::TAU;
use std::hint::black_box;
use symcore::Shape;
use symcore::exact::{ExactOptions, detect_points_2d, detect_shape};

const SIZES: [usize; 4] = [1_000, 10_000, 100_000, 1_000_000];

/// A regular n-gon (group D_n).
fn regular(n: usize) -> Vec<DVec2> {
    (0..n)
        .map(|i| DVec2::from_angle(TAU * i as f64 / n as f64) * 10.0 + DVec2::new(3.0, -2.0))
        .collect()
}

/// A star-shaped polygon with group D_8 and n vertices: one deterministic fundamental
/// domain of n/16 mirrored pairs repeated 8 times.
fn symmetric(n: usize) -> Vec<DVec2> {
    let k = 8;
    let m = (n / (2 * k)).max(1);
    let sector = TAU / k as f64;
    let half = sector / 2.0;
    let mut dom = Vec::with_capacity(2 * m);
    for i in 0..m {
        let a = half * (i as f64 + 0.5) / m as f64;
        let r = 1.0 + 0.3 * ((i * 7919 % 101) as f64 / 101.0);
        dom.push((a, r));
    }
    let mut ring: Vec<(f64, f64)> = dom.iter().map(|&(a, r)| (half - a, r)).rev().collect();
    ring.extend(dom.iter().map(|&(a, r)| (half + a, r)));
    (0..k)
        .flat_map(|j| {
            ring.iter()
                .map(move |&(a, r)| DVec2::from_angle(a + sector * j as f64) * r)
        })
        .collect()
}

/// A point set with group D_6: rings of 12 points (6 mirrored pairs) at distinct radii.
fn point_set(n: usize) -> Vec<DVec2> {
    let k = 6;
    let rings = (n / (2 * k)).max(1);
    let sector = TAU / k as f64;
    let mut pts = Vec::with_capacity(n);
    for l in 0..rings {
        let r = 1.0 + l as f64 / rings as f64;
        let a = sector * (0.05 + 0.4 * ((l * 7919 % 97) as f64 / 97.0));
        for j in 0..k {
            let b = sector * j as f64;
            pts.push(DVec2::from_angle(b + a) * r);
            pts.push(DVec2::from_angle(b - a) * r);
        }
    }
    pts
}

/// Exact inputs with vertices 10⁻⁵ apart: a tight tolerance, so that the labels separate
/// the symbols (the default 10⁻³ of the radius would merge neighbouring vertices).
fn opts() -> ExactOptions {
    ExactOptions::with_eps(1e-9)
}

fn polygons(c: &mut Criterion) {
    let opts = opts();
    let mut g = c.benchmark_group("exact_polygon");
    g.sample_size(10);
    for n in SIZES {
        g.throughput(Throughput::Elements(n as u64));
        let reg = Shape::polygon(regular(n));
        assert_eq!(detect_shape(&reg, &opts).unwrap().group.order, 2 * n);
        g.bench_with_input(BenchmarkId::new("regular", n), &reg, |b, s| {
            b.iter(|| black_box(detect_shape(s, &opts).unwrap().group.order))
        });
        let sym = Shape::polygon(symmetric(n));
        assert_eq!(detect_shape(&sym, &opts).unwrap().group.name, "D8");
        g.bench_with_input(BenchmarkId::new("d8", n), &sym, |b, s| {
            b.iter(|| black_box(detect_shape(s, &opts).unwrap().group.order))
        });
    }
    g.finish();
}

fn points(c: &mut Criterion) {
    let opts = opts();
    let mut g = c.benchmark_group("exact_points2d");
    g.sample_size(10);
    for n in SIZES {
        g.throughput(Throughput::Elements(n as u64));
        let pts = point_set(n);
        assert_eq!(detect_points_2d(&pts, &opts).unwrap().group.name, "D6");
        g.bench_with_input(BenchmarkId::new("d6_rings", n), &pts, |b, p| {
            b.iter(|| black_box(detect_points_2d(p, &opts).unwrap().group.order))
        });
    }
    g.finish();
}

criterion_group!(benches, polygons, points);
criterion_main!(benches);
