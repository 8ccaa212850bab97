//! Times exact 3D detection in-process: `cargo run --release -p symcore --example
//! exact3d_profile -- [nu] [repeats] [points]` (a geodesic sphere of 20·nu² faces, and with
//! `points` 10⁶ points with I_h symmetry): wall and process CPU time (all threads), min and median.
#[allow(dead_code)]
#[path = "../../../src/fixtures3d.rs"]
mod fixtures3d;
use std::time::Instant;
use symcore::{
    ExactOptions, detect_exact_points_3d as detect_points_3d,
    detect_exact_polyhedron as detect_polyhedron,
};

/// CPU time all threads of this process have run, in ms (Linux `/proc/self/task/*/schedstat`),
/// if known: on a shared machine the wall time mostly measures the other processes.
fn process_cpu_ms() -> f64 {
    let mut total = 0.0;
    for task in std::fs::read_dir("/proc/self/task")
        .into_iter()
        .flatten()
        .flatten()
    {
        let s = std::fs::read_to_string(task.path().join("schedstat")).unwrap_or_default();
        total += s
            .split_whitespace()
            .next()
            .and_then(|n| n.parse::<f64>().ok())
            .unwrap_or(f64::NAN)
            / 1e6;
    }
    total
}

/// Runs `f` `reps` times: `(min wall, median wall, min CPU, median CPU)` in ms.
fn timed(reps: usize, mut f: impl FnMut()) -> (f64, f64, f64, f64) {
    let (mut wall, mut cpu) = (Vec::new(), Vec::new());
    for _ in 0..reps {
        let (t, c) = (Instant::now(), process_cpu_ms());
        f();
        wall.push(t.elapsed().as_secs_f64() * 1e3);
        cpu.push(process_cpu_ms() - c);
    }
    wall.sort_by(f64::total_cmp);
    cpu.sort_by(f64::total_cmp);
    (wall[0], wall[reps / 2], cpu[0], cpu[reps / 2])
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let nu: usize = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(71);
    let reps: usize = args.get(2).and_then(|a| a.parse().ok()).unwrap_or(5);
    let opts = ExactOptions::default();
    let s = fixtures3d::geodesic_sphere(nu);
    let t = Instant::now();
    let poly = s.polyhedron();
    println!(
        "sphere nu={nu}: {} faces, validate {:.1} ms",
        s.faces.len(),
        t.elapsed().as_secs_f64() * 1e3
    );
    let (w0, w1, c0, c1) = timed(reps, || {
        let r = detect_polyhedron(&poly, &opts).unwrap();
        assert_eq!(r.group.name, "Ih", "{:?}", r.search);
    });
    println!(
        "  detect: wall min {w0:.1} ms, median {w1:.1} ms; CPU min {c0:.1} ms, median {c1:.1} ms"
    );
    if args.get(3).is_some_and(|a| a == "points") {
        let pts = fixtures3d::icosahedral_points(1_000_000, 7);
        let (w0, w1, c0, c1) = timed(reps, || {
            let r = detect_points_3d(&pts, &opts).unwrap();
            assert_eq!(r.group.name, "Ih", "{:?}", r.search);
        });
        println!(
            "points {}: wall min {w0:.1} ms, median {w1:.1} ms; CPU min {c0:.1} ms, median {c1:.1} ms",
            pts.len()
        );
    }
}
