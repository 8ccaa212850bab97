//! Speed of polygon symmetrization (paper mode, one thread, so numbers compare with the
//! reference solver times in `../shared/anchors/miqp/reference.jsonl`):
//! - `sweep/<shape>`: the full 18-angle sweep of each shared shape;
//! - `gear192_0deg`: the 192-edge gear at 0° (the paper: 56 minutes with Gurobi);
//! - `scaling/<edges>`: generated noisy symmetric shapes of 50…1000 edges at their axis;
//! - `default_sweep/<asset>`: the default mode's sweep (normalised, refined, cross-angle
//!   pruning) of our assets, one thread — what the browser page runs (goal for the butterfly:
//!   well under 200 ms in wasm).
//!
//! `cargo bench --bench symmetrize -- --quick`

use criterion::{Criterion, criterion_group, criterion_main};
use glam::DVec2;
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};
use std::hint::black_box;
use symcore::Shape;
use symcore::symmetrize::{AxisMode, Settings, symmetrize};

const SHARED: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/");
const SHAPES: [&str; 12] = [
    "Great_bell",
    "bird",
    "building",
    "building_2_windows",
    "butterfly",
    "church",
    "design1",
    "leaves",
    "self_intersection",
    "sofa",
    "tower",
    "tree",
];

fn load(path: &str) -> Shape {
    let text = std::fs::read_to_string(path).unwrap();
    symcore::formats::obj::read(&text).unwrap()
}

/// A noisy star-like polygon with `2h` edges, symmetric about the Y axis.
fn planted(h: usize, seed: u64, noise: f64) -> Shape {
    let mut rng = SmallRng::seed_from_u64(seed);
    let half: Vec<DVec2> = (0..=h)
        .map(|k| {
            let phi = -std::f64::consts::FRAC_PI_2 + std::f64::consts::PI * k as f64 / h as f64;
            let r = if k == 0 || k == h {
                1.0
            } else {
                rng.random_range(0.6..1.0)
            };
            r * DVec2::new(phi.cos(), phi.sin())
        })
        .collect();
    let mut pts = half.clone();
    pts.extend(half[1..h].iter().rev().map(|p| DVec2::new(-p.x, p.y)));
    Shape::polygon(
        pts.into_iter()
            .map(|p| {
                let n = DVec2::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0));
                40.0 * p + noise * n
            })
            .collect(),
    )
}

fn bench(c: &mut Criterion) {
    let single = Settings {
        threads: Some(1),
        ..Settings::paper()
    };
    let mut g = c.benchmark_group("sweep");
    for name in SHAPES {
        let shape = load(&format!("{SHARED}data/paper/{name}.obj"));
        g.bench_function(name, |b| {
            b.iter(|| symmetrize(black_box(&shape), &single).unwrap())
        });
    }
    g.finish();
    let gear = load(&format!("{SHARED}anchors/miqp/gear192.obj"));
    let at0 = Settings {
        axis: AxisMode::Angle { angle_deg: 0.0 },
        ..single.clone()
    };
    c.bench_function("gear192_0deg", |b| {
        b.iter(|| symmetrize(black_box(&gear), &at0).unwrap())
    });
    let mut g = c.benchmark_group("scaling");
    g.sample_size(10);
    for h in [25, 50, 100, 250, 500] {
        let shape = planted(h, 7, 0.5);
        let s = Settings {
            axis: AxisMode::Angle { angle_deg: 0.0 },
            threads: Some(1),
            ..Settings::default()
        };
        g.bench_function(format!("{}", 2 * h), |b| {
            b.iter(|| symmetrize(black_box(&shape), &s).unwrap())
        });
    }
    g.finish();
    let mut g = c.benchmark_group("default_sweep");
    let one = Settings {
        threads: Some(1),
        ..Settings::default()
    };
    for name in [
        "butterfly.obj",
        "gear24.obj",
        "arch_window.svg",
        "house_facade.geojson",
    ] {
        let path = format!("{}/assets/{name}", env!("CARGO_MANIFEST_DIR"));
        let text = std::fs::read_to_string(&path).unwrap();
        let format = symcore::formats::Format::from_path(&path).unwrap();
        let shape = symcore::formats::read_shape(&text, format).unwrap();
        g.bench_function(name, |b| {
            b.iter(|| symmetrize(black_box(&shape), &one).unwrap())
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
