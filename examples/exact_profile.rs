//! Times the exact detector on the inputs of `benches/exact.rs` at one size: a quick check
//! of a change without a whole criterion run (the benches give the reported numbers).
//!
//! `cargo run --release --example exact_profile -- [n] [repeats]` (default 10⁶, 9):
//! prints the minimum and median wall time, CPU time of the calling thread and CPU time of
//! all threads (with the `parallel` feature the rayon workers do part of the work) of
//! `detect_shape` on a regular n-gon and on a D8 star polygon, and of `detect_points_2d` on
//! a D6 point set. `RAYON_NUM_THREADS=1` runs it on one thread.

use std::hint::black_box;
use std::time::Instant;
use symcore::Shape;
use symcore::{
    ExactOptions, detect_exact_points as detect_points_2d, detect_exact_shape as detect_shape,
};
use symmetry::fixtures::{d6_ring_points, d8_star_polygon, regular_polygon};

/// CPU time this thread has run, in ms (Linux `/proc/thread-self/schedstat`), if known:
/// on a shared machine the wall time mostly measures the other processes.
/// Its resolution is the kernel's (4 ms ticks on some VMs): use it on large inputs.
fn cpu_ms() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = s.split_whitespace().next()?.parse().ok()?;
    Some(ns / 1e6)
}

/// CPU time all threads of this process have run, in ms (the sum of
/// `/proc/self/task/*/schedstat`): with the `parallel` feature, the worker threads' share.
fn process_cpu_ms() -> Option<f64> {
    let mut total = 0.0;
    for task in std::fs::read_dir("/proc/self/task").ok()? {
        let s = std::fs::read_to_string(task.ok()?.path().join("schedstat")).ok()?;
        total += s.split_whitespace().next()?.parse::<f64>().ok()? / 1e6;
    }
    Some(total)
}

/// Minimum and median of `reps` runs of `f`: wall, thread CPU and process CPU time in ms.
fn time(reps: usize, mut f: impl FnMut() -> usize) -> ([f64; 6], usize) {
    let mut out = 0;
    let mut runs: Vec<[f64; 3]> = (0..reps)
        .map(|_| {
            let (start, c0, p0) = (Instant::now(), cpu_ms(), process_cpu_ms());
            out = black_box(f());
            let w = start.elapsed().as_secs_f64() * 1e3;
            let diff = |a: Option<f64>, b: Option<f64>| a.zip(b).map_or(f64::NAN, |(a, b)| a - b);
            [w, diff(cpu_ms(), c0), diff(process_cpu_ms(), p0)]
        })
        .collect();
    let mut stat = [0.0; 6];
    for c in 0..3 {
        runs.sort_by(|a, b| a[c].total_cmp(&b[c]));
        (stat[2 * c], stat[2 * c + 1]) = (runs[0][c], runs[reps / 2][c]);
    }
    (stat, out)
}

/// One timed case: runs the detector once, returns the group order.
type Case<'a> = Box<dyn Fn() -> usize + 'a>;

fn main() {
    let mut args = std::env::args().skip(1);
    let n: usize = args
        .next()
        .and_then(|a| a.parse().ok())
        .unwrap_or(1_000_000);
    let reps: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(9).max(1);
    let opts = ExactOptions::with_eps(1e-9);
    let reg = Shape::polygon(regular_polygon(n));
    let sym = Shape::polygon(d8_star_polygon(n));
    let pts = d6_ring_points(n);
    let cases: [(&str, Case); 3] = [
        (
            "regular polygon",
            Box::new(|| detect_shape(&reg, &opts).unwrap().group.order),
        ),
        (
            "D8 polygon",
            Box::new(|| detect_shape(&sym, &opts).unwrap().group.order),
        ),
        (
            "D6 point set",
            Box::new(|| detect_points_2d(&pts, &opts).unwrap().group.order),
        ),
    ];
    for (name, f) in cases {
        let ([w0, w1, c0, c1, p0, p1], order) = time(reps, f);
        println!(
            "{name:16} n={n:8} order {order:8}  wall min {w0:7.2} med {w1:7.2} ms  \
             thread cpu min {c0:7.2} med {c1:7.2} ms  process cpu min {p0:7.2} med {p1:7.2} ms"
        );
    }
}
