//! Compares the MIQP branching rules by node count on seeded random instances.
//!
//! `cargo run --release --example miqp_branching [SEEDS]` prints, per instance size and
//! rule, the geometric mean and the maximum of the nodes, the mean time, and how many
//! instances were solved to optimality within the node limit. Every rule must reach the
//! same optimum (checked).

use symcore::miqp::{BranchRule, MiqpOptions, MiqpStatus};
use symcore::miqp::{RandomSpec, random_problem};

const RULES: [(&str, BranchRule); 5] = [
    ("oracle", BranchRule::Hint),
    ("most-promising", BranchRule::MostPromising),
    ("most-fractional", BranchRule::MostFractional),
    ("pseudocost", BranchRule::Pseudocost),
    ("first-free", BranchRule::FirstOpen),
];

fn main() {
    let seeds: u64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(20);
    let node_limit = 100_000;
    println!("| n | m | rule | solved | geo-mean nodes | max nodes | mean ms |");
    println!("|---|---|---|---|---|---|---|");
    for (n, m) in [(6usize, 16usize), (8, 24), (10, 32)] {
        let spec = RandomSpec::new(n, m);
        let mut optimum: Vec<Option<f64>> = vec![None; seeds as usize];
        for (name, rule) in RULES {
            let (mut solved, mut log_sum, mut max, mut ms) = (0u64, 0.0f64, 0u64, 0.0f64);
            for seed in 0..seeds {
                let p = random_problem(&spec, seed);
                let mut st = MiqpOptions::default();
                st.branching = rule;
                st.node_limit = Some(node_limit);
                let r = p.solve(&st).expect("valid instance");
                log_sum += (r.nodes.max(1) as f64).ln();
                max = max.max(r.nodes);
                ms += r.time_ms;
                if r.status == MiqpStatus::Optimal {
                    solved += 1;
                    let slot = &mut optimum[seed as usize];
                    match slot {
                        None => *slot = Some(r.objective),
                        Some(v) => assert!(
                            (*v - r.objective).abs() <= 1e-8 * v.abs().max(1.0),
                            "seed {seed}: {name} found {} but another rule {v}",
                            r.objective
                        ),
                    }
                }
            }
            println!(
                "| {n} | {m} | {name} | {solved}/{seeds} | {:.0} | {max} | {:.1} |",
                (log_sum / seeds as f64).exp(),
                ms / seeds as f64
            );
        }
    }
}
