//! Times exact 3D detection in-process: `cargo run --release -p symcore --example
//! exact3d_profile -- [nu] [repeats]` (a geodesic sphere of 20·nu² faces) and 10⁶ points.
#[allow(dead_code)]
#[path = "../../../src/fixtures3d.rs"]
mod fixtures3d;
use std::time::Instant;
use symcore::{
    ExactOptions, detect_exact_points_3d as detect_points_3d,
    detect_exact_polyhedron as detect_polyhedron,
};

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
    let mut times = Vec::new();
    for _ in 0..reps {
        let t = Instant::now();
        let r = detect_polyhedron(&poly, &opts).unwrap();
        times.push(t.elapsed().as_secs_f64() * 1e3);
        assert_eq!(r.group.name, "Ih", "{:?}", r.search);
    }
    times.sort_by(f64::total_cmp);
    println!(
        "  detect: min {:.1} ms, median {:.1} ms",
        times[0],
        times[times.len() / 2]
    );
    if args.get(3).is_some_and(|a| a == "points") {
        let pts = fixtures3d::icosahedral_points(1_000_000, 7);
        let mut times = Vec::new();
        for _ in 0..reps {
            let t = Instant::now();
            let r = detect_points_3d(&pts, &opts).unwrap();
            times.push(t.elapsed().as_secs_f64() * 1e3);
            assert_eq!(r.group.name, "Ih", "{:?}", r.search);
        }
        times.sort_by(f64::total_cmp);
        println!(
            "points {}: min {:.1} ms, median {:.1} ms",
            pts.len(),
            times[0],
            times[times.len() / 2]
        );
    }
}
