//! Times our exact solver against the reference solvers (Gurobi 13, SCIP 10) of
//! `../shared/anchors/miqp/reference.jsonl` on the same (shape, angle), in the paper's mode,
//! one thread, and prints Markdown tables (the ones in `docs/symmetrize.md`), plus the gear
//! at 0° and a scaling curve on generated noisy symmetric shapes. Per shape: every angle
//! proven (`all_angles`, timed per angle against the reference) and the sweep as
//! `sym symmetrize --paper` runs it (angles that cannot win pruned with a proof).
//!
//! ```text
//! cargo run --release --example symmetrize_vs_reference [SHAPE...]
//! cargo run --release --example symmetrize_vs_reference -- --scaling [NODE_LIMIT]
//! ```
//!
//! With shapes given, only those (and the gear if `gear192` is among them) are run;
//! `--scaling` runs only the scaling curve (default node limit 1,000,000 per size).

use std::collections::BTreeMap;
use symcore::{AxisMode, SymmetrizeOptions, symmetrize};
use symmetry::fixtures::{SHARED, load_obj, planted_mirror_polygon};

#[derive(Default)]
struct Ref {
    gurobi: Option<f64>,
    scip: Option<(f64, bool)>,
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.first().is_some_and(|a| a == "--scaling") {
        let limit = args
            .get(1)
            .and_then(|a| a.parse().ok())
            .unwrap_or(1_000_000);
        scaling(limit);
        return;
    }
    let text = std::fs::read_to_string(format!("{SHARED}anchors/miqp/reference.jsonl")).unwrap();
    let mut refs: BTreeMap<(String, i64), Ref> = BTreeMap::new();
    for line in text.lines().filter(|l| !l.trim().is_empty()) {
        let r: serde_json::Value = serde_json::from_str(line).unwrap();
        let key = (
            r["shape"].as_str().unwrap().to_string(),
            r["theta_deg"].as_i64().unwrap(),
        );
        let e = refs.entry(key).or_default();
        let (status, t) = (r["status"].as_str().unwrap(), r["wall_s"].as_f64().unwrap());
        match (r["solver"].as_str().unwrap(), status) {
            ("gurobi-ind", "optimal") => e.gurobi = Some(e.gurobi.map_or(t, |g: f64| g.min(t))),
            ("gurobi-bilin", "optimal") => e.gurobi = Some(e.gurobi.map_or(t, |g: f64| g.min(t))),
            ("scip-bigm", s) if s != "error" => e.scip = Some((t, s == "optimal")),
            _ => {}
        }
    }
    // Optional arguments: the shapes to time (default: all).
    let explicit = !args.is_empty();
    let mut shapes: Vec<String> = args;
    if shapes.is_empty() {
        shapes = refs.keys().map(|k| k.0.clone()).collect();
        shapes.dedup();
    }
    println!(
        "| shape | edges | sweep proven (pruned), ms | every angle proven, ms | all optimal | Gurobi solved | min / median ratio vs Gurobi | SCIP total, s | ratio vs SCIP (sum) |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    let pruned = SymmetrizeOptions::paper().threads(Some(1));
    let single = pruned.clone().all_angles(true);
    for name in &shapes {
        if name == "gear192" {
            continue;
        }
        let shape = load_obj(&format!("{SHARED}data/paper/{name}.obj"));
        // Best of 3 runs per angle to tame the shared machine's noise.
        let mut best: Vec<f64> = vec![f64::INFINITY; 18];
        let mut optimal = true;
        for _ in 0..3 {
            let out = symmetrize(&shape, &single).unwrap();
            for (i, a) in out.report.per_angle.iter().enumerate() {
                best[i] = best[i].min(a.time_ms);
                optimal &= a.status == symcore::miqp::MiqpStatus::Optimal;
            }
        }
        let sweep: f64 = best.iter().sum();
        let mut quick = f64::INFINITY;
        for _ in 0..3 {
            let t = std::time::Instant::now();
            let out = symmetrize(&shape, &pruned).unwrap();
            assert_eq!(out.report.status, symcore::miqp::MiqpStatus::Optimal);
            quick = quick.min(t.elapsed().as_secs_f64() * 1e3);
        }
        let mut ratios = Vec::new();
        let mut scip_sum = 0.0;
        for (i, &ms) in best.iter().enumerate() {
            let r = &refs[&(name.clone(), 10 * i as i64)];
            if let Some(g) = r.gurobi {
                ratios.push(g * 1e3 / ms.max(1e-3));
            }
            if let Some((t, _)) = r.scip {
                scip_sum += t;
            }
        }
        ratios.sort_by(f64::total_cmp);
        let gr = if ratios.is_empty() {
            "—".to_string()
        } else {
            format!("{:.0}× / {:.0}×", ratios[0], ratios[ratios.len() / 2])
        };
        println!(
            "| {name} | {} | {quick:.2} | {sweep:.2} | {} | {}/18 | {gr} | {scip_sum:.1} | {:.0}× |",
            shape.edge_count(),
            if optimal { "yes" } else { "no" },
            ratios.len(),
            scip_sum * 1e3 / sweep.max(1e-3)
        );
    }
    if explicit && !shapes.iter().any(|s| s == "gear192") {
        return;
    }
    let gear = load_obj(&format!("{SHARED}anchors/miqp/gear192.obj"));
    let s = single
        .clone()
        .axis(AxisMode::Angle { angle_deg: 0.0 })
        .node_limit(1_000_000);
    let out = symmetrize(&gear, &s).unwrap();
    let a = &out.report.per_angle[0];
    println!(
        "\ngear192 at 0° (node limit 1,000,000): {:?}, objective {:.6}, bound {:.6}, {} pairs, {} nodes, {:.1} ms (SCIP: 7.9% gap after 300 s; paper: 56 min with Gurobi)",
        a.status, a.objective, a.bound, a.selected, a.nodes, a.time_ms
    );
    if !explicit {
        scaling(10_000_000);
    }
}

/// The scaling curve: generated noisy symmetric shapes of 50…1000 edges, solved at their axis
/// (default normalised mode, one thread) with a node limit.
fn scaling(node_limit: u64) {
    println!("\n| edges | candidates | status | gap | nodes | time, ms |");
    println!("|---|---|---|---|---|---|");
    for h in [25, 50, 100, 250, 500] {
        let shape = planted_mirror_polygon(h, 7, 0.0, 0.5);
        let s = SymmetrizeOptions::default()
            .axis(AxisMode::Angle { angle_deg: 0.0 })
            .threads(Some(1))
            .node_limit(node_limit);
        let out = symmetrize(&shape, &s).unwrap();
        let r = &out.report;
        let a = &r.per_angle[0];
        println!(
            "| {} | {} | {:?} | {:.1e} | {} | {:.1} |",
            2 * h,
            a.candidates,
            a.status,
            r.gap,
            a.nodes,
            a.time_ms
        );
    }
}
