//! Exact detection (Wolter–Woo–Volz) scaling: polygons and planar point sets of 10³…10⁶
//! vertices. Polygons should scale linearly, point sets as n log n. Measured: detection and
//! verification of the whole group (the listed operations are built on demand, not here).
//! Results and load conditions: docs/exact.md.
//!
//! `cargo bench --bench exact`

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use symcore::Shape;
use symcore::{
    ExactOptions, detect_exact_points as detect_points_2d, detect_exact_shape as detect_shape,
};
use symmetry::fixtures::{d6_ring_points, d8_star_polygon, regular_polygon};

const SIZES: [usize; 4] = [1_000, 10_000, 100_000, 1_000_000];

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
        for (name, vertices, group) in [
            ("regular", regular_polygon(n), format!("D{n}")),
            ("d8", d8_star_polygon(n), "D8".to_string()),
        ] {
            let shape = Shape::polygon(vertices);
            assert_eq!(detect_shape(&shape, &opts).unwrap().group.name, group);
            g.bench_with_input(BenchmarkId::new(name, n), &shape, |b, s| {
                b.iter(|| black_box(detect_shape(s, &opts).unwrap().group.order))
            });
        }
    }
    g.finish();
}

fn points(c: &mut Criterion) {
    let opts = opts();
    let mut g = c.benchmark_group("exact_points2d");
    g.sample_size(10);
    for n in SIZES {
        g.throughput(Throughput::Elements(n as u64));
        let pts = d6_ring_points(n);
        assert_eq!(detect_points_2d(&pts, &opts).unwrap().group.name, "D6");
        g.bench_with_input(BenchmarkId::new("d6_rings", n), &pts, |b, p| {
            b.iter(|| black_box(detect_points_2d(p, &opts).unwrap().group.order))
        });
    }
    g.finish();
}

criterion_group!(benches, polygons, points);
criterion_main!(benches);
