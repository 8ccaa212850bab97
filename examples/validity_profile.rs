//! Times the exact validity check next to the old floating-point `self_intersections`, and
//! the incremental `check_edges`, on the paper's shapes and on generated polygons of
//! growing size: a quick look at the cost a branch-and-bound would pay per node.
//!
//! `cargo run --release --example validity_profile -- [repeats] [NAME]` (default 21
//! repeats, all shapes; NAME keeps the shapes whose name contains it): prints the median
//! time per call in microseconds (thread CPU time where Linux gives it, else wall).

use glam::DVec2;
use std::hint::black_box;
use std::time::Instant;
use symcore::{
    Format, Ring, Shape, SplitMix64, check_edges, read_shape, self_intersections, validate_polygon,
};

/// CPU time of this thread in µs (Linux), or `None`.
fn cpu_us() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    Some(s.split_whitespace().next()?.parse::<f64>().ok()? / 1e3)
}

/// Median µs per call of `f`, each sample a batch long enough for the clock.
fn median_us(reps: usize, mut f: impl FnMut() -> usize) -> f64 {
    let t0 = Instant::now();
    let mut batch = 1;
    while t0.elapsed().as_micros() < 20_000 && batch < 1 << 20 {
        for _ in 0..batch {
            black_box(f());
        }
        batch *= 2;
    }
    let mut samples: Vec<f64> = (0..reps)
        .map(|_| {
            let (w, c) = (Instant::now(), cpu_us());
            for _ in 0..batch {
                black_box(f());
            }
            let us = match (c, cpu_us()) {
                (Some(a), Some(b)) if b > a => b - a,
                _ => w.elapsed().as_secs_f64() * 1e6,
            };
            us / batch as f64
        })
        .collect();
    samples.sort_by(f64::total_cmp);
    samples[samples.len() / 2]
}

/// A simple star-shaped ring of n vertices with radial noise, plus a hole.
fn star(n: usize, seed: u64) -> Shape {
    let mut rng = SplitMix64(seed);
    let ring = |n: usize, r0: f64, sign: f64, rng: &mut SplitMix64| {
        Ring::closed(
            (0..n)
                .map(|k| {
                    let t = sign * k as f64 * std::f64::consts::TAU / n as f64;
                    let r = r0 * rng.range(0.8, 1.0);
                    DVec2::new(5e5 + r * t.cos(), 5e6 + r * t.sin())
                })
                .collect(),
        )
    };
    let outer = ring(n, 100.0, 1.0, &mut rng);
    let hole = ring((n / 8).max(3), 40.0, -1.0, &mut rng);
    Shape::new(vec![outer, hole])
}

fn main() {
    let reps = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(21);
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/data/paper");
    let mut shapes: Vec<(String, Shape)> = Vec::new();
    let mut names: Vec<_> = std::fs::read_dir(dir)
        .map(|d| d.filter_map(|e| e.ok()).map(|e| e.path()).collect())
        .unwrap_or_default();
    names.sort();
    for p in names {
        let Ok(text) = std::fs::read_to_string(&p) else {
            continue;
        };
        if let Ok(s) = read_shape(&text, Format::Obj) {
            let name = p
                .file_stem()
                .unwrap_or_default()
                .to_string_lossy()
                .into_owned();
            shapes.push((name, s));
        }
    }
    for n in [16, 64, 256, 1024, 4096, 16384] {
        shapes.push((format!("star n={n}"), star(n, n as u64)));
    }
    println!(
        "{:24} {:>6} {:>12} {:>14} {:>16} {:>8}",
        "shape", "edges", "validate µs", "old check µs", "check 4 edges µs", "valid"
    );
    let filter = std::env::args().nth(2).unwrap_or_default();
    for (name, s) in shapes.iter().filter(|(n, _)| n.contains(&filter)) {
        let n = s.edge_count();
        let full = median_us(reps, || validate_polygon(s).violations.len());
        let old = median_us(reps, || self_intersections(s).len());
        let q: Vec<usize> = (0..4).map(|k| k * n / 4).collect();
        let inc = median_us(reps, || check_edges(s, &q, None).len());
        let valid = validate_polygon(s).is_valid();
        println!("{name:24} {n:>6} {full:>12.1} {old:>14.1} {inc:>16.1} {valid:>8}");
    }
}
