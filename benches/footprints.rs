//! Throughput of per-feature symmetrization on building footprints (the GIS batch path of
//! `sym symmetrize layer.geojson` and of the Python `symmetrize_many`): 512 synthetic
//! footprints of 4–60 vertices (`symmetry::footprints`: rectangles, L, T, U outlines, extra
//! wall vertices, ±0.15 m noise), default options (2 s per-feature limit, never reached),
//! on 1 and 2 threads. Reported as footprints per second (criterion's element throughput).
//! Goal: ≥ 10,000 footprints/s on 2 cores.
//!
//! `cargo bench --bench footprints -- --quick`

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use symcore::{BatchOptions, read_feature_collection, symmetrize_features};
use symmetry::footprints;

const N: usize = 512;

fn bench(c: &mut Criterion) {
    let fc = read_feature_collection(&footprints::collection(N, 17, false)).unwrap();
    let mut g = c.benchmark_group("footprints");
    g.throughput(Throughput::Elements(N as u64));
    g.sample_size(10);
    for threads in [1usize, 2] {
        let mut opts = BatchOptions::default();
        opts.threads = Some(threads);
        g.bench_function(format!("{threads}_threads"), |b| {
            b.iter(|| symmetrize_features(black_box(&fc.features), &opts, &|| {}).unwrap())
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
