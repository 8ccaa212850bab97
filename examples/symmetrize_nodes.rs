//! Branch-and-bound node counts per (shape, angle) in the paper's mode, with a node limit:
//! the measurement behind the node-count table in `docs/symmetrize.md`.
//!
//! ```text
//! cargo run --release --example symmetrize_nodes -- NODE_LIMIT [--angle DEG] SHAPE.obj...
//! ```

use symcore::symmetrize::{AxisMode, Settings, SolveStatus, symmetrize};

fn main() {
    let mut args = std::env::args().skip(1);
    let limit: u64 = args
        .next()
        .and_then(|a| a.parse().ok())
        .unwrap_or(1_000_000);
    let mut args: Vec<String> = args.collect();
    let mut axis = Settings::paper().axis;
    if args.first().is_some_and(|a| a == "--angle") && args.len() > 1 {
        let angle_deg: f64 = args[1].parse().expect("--angle DEG");
        axis = AxisMode::Angle { angle_deg };
        args.drain(..2);
    }
    for path in args {
        let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
        let shape = symcore::read_shape(&text, symcore::Format::Obj).unwrap();
        let s = Settings {
            threads: Some(1),
            node_limit: limit,
            axis,
            all_angles: true,
            ..Settings::paper()
        };
        let t = std::time::Instant::now();
        let out = symmetrize(&shape, &s).unwrap();
        let (mut nodes, mut open) = (0u64, 0);
        let mut worst = (0u64, 0.0);
        for a in &out.report.per_angle {
            nodes += a.nodes;
            if a.status != SolveStatus::Optimal {
                open += 1;
            }
            if a.nodes > worst.0 {
                worst = (a.nodes, a.angle_deg);
            }
        }
        println!(
            "{path}: {} edges, total nodes {nodes}, unproven angles {open}, worst {} nodes at {}°, {:.0} ms",
            shape.edge_count(),
            worst.0,
            worst.1,
            t.elapsed().as_secs_f64() * 1e3
        );
        for a in &out.report.per_angle {
            if a.status != SolveStatus::Optimal {
                println!(
                    "  {}°: {:?} obj {:.4} bound {:.4} cands {}",
                    a.angle_deg, a.status, a.objective, a.bound, a.candidates
                );
            }
        }
    }
}
