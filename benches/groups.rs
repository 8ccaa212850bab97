//! Speed of rotational and dihedral symmetrization (`--group`), one thread:
//! - `gear24_d24`: the bundled 24-tooth gear with noise of 1 % of its radius, as `D24`
//!   (goal < 50 ms);
//! - `gear192_d24`: the shared 192-edge gear (`../shared/anchors/miqp/gear192.obj`) as `D24`
//!   (goal < 200 ms, proven optimal);
//! - `planted/<group>`: planted shapes of ≤ 200 edges with noise of 1 % (goal < 100 ms each);
//! - `auto/<group>`: `--group auto` on the same planted shapes.
//!
//! `cargo bench --bench groups -- --quick`

use criterion::{Criterion, criterion_group, criterion_main};
use glam::DVec2;
use std::hint::black_box;
use symcore::{GroupChoice, Shape, SplitMix64, SymmetrizeOptions, symmetrize};
use symmetry::fixtures::{SHARED, clearly_planted_seed, load_obj, planted_group_polygon};

fn noisy(shape: &Shape, sigma: f64, seed: u64) -> Shape {
    let mut rng = SplitMix64(seed);
    let c = shape.vertices().fold(DVec2::ZERO, |a, p| a + p) / shape.vertex_count() as f64;
    let radius = shape.vertices().map(|p| p.distance(c)).fold(0.0, f64::max);
    let moved: Vec<DVec2> = shape
        .vertices()
        .map(|p| p + DVec2::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)) * sigma * radius)
        .collect();
    shape.with_positions(&moved).expect("same ring structure")
}

fn bench(c: &mut Criterion) {
    let one = SymmetrizeOptions::default().threads(Some(1));
    let d24 = one.clone().group(GroupChoice::Dihedral(24));
    let mut g = c.benchmark_group("groups");
    let gear = noisy(
        &load_obj(concat!(env!("CARGO_MANIFEST_DIR"), "/assets/gear24.obj")),
        0.01,
        24,
    );
    g.bench_function("gear24_d24", |b| {
        b.iter(|| symmetrize(black_box(&gear), &d24).unwrap())
    });
    let gear192 = load_obj(&format!("{SHARED}anchors/miqp/gear192.obj"));
    g.bench_function("gear192_d24", |b| {
        b.iter(|| symmetrize(black_box(&gear192), &d24).unwrap())
    });
    for (k, mirrors, m) in [
        (4u32, true, 3usize),
        (12, true, 3),
        (24, true, 2),
        (5, false, 3),
        (24, false, 3),
    ] {
        let seed = clearly_planted_seed(k, m, mirrors, u64::from(k), 0.1);
        let shape = planted_group_polygon(k, m, mirrors, 0.01, seed);
        let group = if mirrors {
            GroupChoice::Dihedral(k)
        } else {
            GroupChoice::Cyclic(k)
        };
        let o = one.clone().group(group);
        g.bench_function(format!("planted/{group}"), |b| {
            b.iter(|| symmetrize(black_box(&shape), &o).unwrap())
        });
        let a = one.clone().group(GroupChoice::Auto);
        g.bench_function(format!("auto/{group}"), |b| {
            b.iter(|| symmetrize(black_box(&shape), &a).unwrap())
        });
    }
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = bench
}
criterion_main!(benches);
