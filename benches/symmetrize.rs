//! Speed of polygon symmetrization (paper mode, one thread, so numbers compare with the
//! reference solver times in `../shared/anchors/miqp/reference.jsonl`):
//! - `sweep/<shape>`: the full 18-angle sweep of each shared shape, proven optimal (angles
//!   that cannot beat the best are pruned with a proof, as `sym symmetrize --paper` does);
//! - `all_angles/<shape>`: the same sweep proving every angle's own optimum (the paper's
//!   per-angle table, `--paper --all-angles`), for the shapes where that takes < 2 s;
//! - `gear192_0deg`: the 192-edge gear at 0° (the paper: 56 minutes with Gurobi);
//! - `scaling/<edges>`: generated noisy symmetric shapes of 50…1000 edges at their axis;
//! - `default_sweep/<asset>`: the default mode's sweep (normalised, refined, cross-angle
//!   pruning) of our assets, one thread — what the browser page runs (goal for the butterfly:
//!   well under 200 ms in wasm).
//!
//! `cargo bench --bench symmetrize -- --quick`

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use symcore::symmetrize::{AxisMode, Settings, symmetrize};
use symmetry::fixtures::{SHARED, load_obj, planted_mirror_polygon};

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

fn bench(c: &mut Criterion) {
    let single = Settings {
        threads: Some(1),
        ..Settings::paper()
    };
    let mut g = c.benchmark_group("sweep");
    for name in SHAPES {
        let shape = load_obj(&format!("{SHARED}data/paper/{name}.obj"));
        g.bench_function(name, |b| {
            b.iter(|| symmetrize(black_box(&shape), &single).unwrap())
        });
    }
    g.finish();
    let every = Settings {
        all_angles: true,
        ..single.clone()
    };
    let mut g = c.benchmark_group("all_angles");
    g.sample_size(10);
    for name in SHAPES {
        // Seconds to minutes: Great_bell 4.8 s, sofa ~20 s, building ~2 min (docs/symmetrize.md).
        if matches!(name, "Great_bell" | "sofa" | "building") {
            continue;
        }
        let shape = load_obj(&format!("{SHARED}data/paper/{name}.obj"));
        g.bench_function(name, |b| {
            b.iter(|| symmetrize(black_box(&shape), &every).unwrap())
        });
    }
    g.finish();
    let gear = load_obj(&format!("{SHARED}anchors/miqp/gear192.obj"));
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
        let shape = planted_mirror_polygon(h, 7, 0.0, 0.5);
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
        let format = symcore::Format::from_path(&path).unwrap();
        let shape = symcore::read_shape(&text, format).unwrap();
        g.bench_function(name, |b| {
            b.iter(|| symmetrize(black_box(&shape), &one).unwrap())
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
