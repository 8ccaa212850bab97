//! Exact 3D detection (Algorithm 3b) scaling: geodesic spheres with icosahedral symmetry
//! (I_h) of 5 120 … 100 820 triangles, which should scale linearly in the faces (Algorithm
//! 3a per tested axis is Θ(n)), and 10⁶ 3D points with I_h symmetry (Algorithm 2b per
//! tested axis, Θ(n log n)). Measured: detection and verification of the whole group from
//! a validated `Polyhedron` / the points (the mesh validation is timed separately).
//! Results and load conditions: docs/exact.md (3D performance).
//!
//! `cargo bench --bench exact3d`

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use symcore::Polyhedron;
use symcore::{
    ExactOptions, detect_exact_points_3d as detect_points_3d,
    detect_exact_polyhedron as detect_polyhedron,
};
use symmetry::fixtures3d::{geodesic_sphere, icosahedral_points};

/// Frequencies ν: 20·ν² faces.
const FREQUENCIES: [usize; 4] = [16, 32, 50, 71];

fn spheres(c: &mut Criterion) {
    let opts = ExactOptions::default();
    let mut g = c.benchmark_group("exact3d_sphere");
    g.sample_size(10);
    for nu in FREQUENCIES {
        let s = geodesic_sphere(nu);
        let faces = s.faces.len();
        let poly = s.polyhedron();
        let r = detect_polyhedron(&poly, &opts).unwrap();
        assert_eq!(
            (r.group.name.as_str(), r.search.surface_fallbacks),
            ("Ih", 0)
        );
        g.throughput(Throughput::Elements(faces as u64));
        g.bench_with_input(BenchmarkId::new("detect", faces), &poly, |b, p| {
            b.iter(|| black_box(detect_polyhedron(p, &opts).unwrap().group.order))
        });
        g.bench_with_input(BenchmarkId::new("validate", faces), &s, |b, s| {
            b.iter(|| {
                black_box(
                    Polyhedron::new(s.vertices.clone(), s.faces.clone())
                        .unwrap()
                        .edge_count(),
                )
            })
        });
    }
    g.finish();
}

fn points(c: &mut Criterion) {
    let opts = ExactOptions::default();
    let mut g = c.benchmark_group("exact3d_points");
    g.sample_size(10);
    let pts = icosahedral_points(1_000_000, 7);
    assert_eq!(detect_points_3d(&pts, &opts).unwrap().group.name, "Ih");
    g.throughput(Throughput::Elements(pts.len() as u64));
    g.bench_with_input(BenchmarkId::new("ih", pts.len()), &pts, |b, p| {
        b.iter(|| black_box(detect_points_3d(p, &opts).unwrap().group.order))
    });
    g.finish();
}

criterion_group!(benches, spheres, points);
criterion_main!(benches);
