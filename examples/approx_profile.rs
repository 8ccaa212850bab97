//! Times `approx::detect` on one shared point set: a quick check of a change without a
//! whole criterion run (`benches/approx.rs` gives the reported numbers).
//!
//! `cargo run --release --example approx_profile -- [set] [repeats] [eps|auto]
//! [max-groupings]` (default prism60, 50, automatic, 32): prints the minimum and median
//! wall time of `detect`, and per grouping its points, symmetries and search nodes.
//! `RAYON_NUM_THREADS=1` runs it on one thread. `prism:N:R` or `antiprism:N:R` in place of
//! the set name times a generated noisy stack of R rings of N points.

use std::hint::black_box;
use std::time::Instant;
use symcore::PointCloud;
use symcore::{ApproxOptions, detect_approx as detect};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let name = args.first().map_or("prism60", String::as_str);
    let reps: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(50);
    let eps: Option<f64> = args.get(2).and_then(|s| s.parse().ok());
    let path = format!(
        "{}/../shared/data/pointsets/{name}.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let fail = |e: &dyn std::fmt::Display| -> ! {
        eprintln!("approx_profile: {path}: {e}");
        std::process::exit(2)
    };
    // `prism:N:R` / `antiprism:N:R`: a generated noisy stack of R rings of N points
    // (`symmetry::fixtures::noisy_prism`, noise 1 % of the edge, as benches/approx.rs).
    let generated = name.split_once(':').and_then(|(kind, rest)| {
        let (n, r) = rest.split_once(':')?;
        let (n, r) = (n.parse().ok()?, r.parse().ok()?);
        let twisted = match kind {
            "prism" => false,
            "antiprism" => true,
            _ => return None,
        };
        Some(symmetry::fixtures::noisy_prism(n, r, twisted, 0.01, 250))
    });
    let cloud: PointCloud = match generated {
        Some(pts) => PointCloud::spatial(pts),
        None => {
            let text = std::fs::read_to_string(&path).unwrap_or_else(|e| fail(&e));
            symcore::read_points(&text, symcore::Format::Json).unwrap_or_else(|e| fail(&e))
        }
    };
    let groupings: usize = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(32);
    let opts = match eps {
        Some(e) => ApproxOptions::default().eps(e),
        None => ApproxOptions::default(),
    }
    .max_groupings(groupings);
    let mut times = Vec::with_capacity(reps);
    let mut last = None;
    for _ in 0..reps {
        let t = Instant::now();
        let r = detect(black_box(&cloud), &opts).unwrap_or_else(|e| fail(&e));
        times.push(t.elapsed().as_secs_f64() * 1e3);
        last = Some(r);
    }
    times.sort_by(f64::total_cmp);
    let Some(r) = last else {
        fail(&"no runs (repeats must be at least 1)")
    };
    println!(
        "{name}: {} grouping(s), min {:.3} ms, median {:.3} ms over {reps} runs",
        r.groupings.len(),
        times[0],
        times[reps / 2]
    );
    for (k, g) in r.groupings.iter().enumerate() {
        println!(
            "  grouping {k}: {} points, {} symmetries, eps {:.6}, {} nodes",
            g.points, g.symmetries, g.eps, g.nodes
        );
    }
}
