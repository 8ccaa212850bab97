//! Oracle test of the MIQP branch-and-bound: thousands of seeded random MIQPs with at most
//! 12 binaries, each solved by enumerating every binary assignment with the dense QP
//! (indicators of the ones enforced, mixed constraints with z plugged in). The B&B optimum
//! must equal the enumeration's to 1e-9 relative on every seed.

use crate::support::compare::close;
use crate::support::oracles::miqp_by_enumeration as enumerate;
use symcore::SplitMix64 as Rng;
use symcore::miqp::{
    BinaryLinear, BranchRule, MiqpOptions, MiqpStatus, NodeSelection, Problem, Sense,
};

fn random_problem(seed: u64) -> Problem {
    let mut rng = Rng(seed.wrapping_mul(0x2545_F491_4F6C_DD1D) ^ 0xABCD);
    let n = 1 + rng.below(5);
    // Mostly small, a few up to 12 binaries.
    let m = if matches!(seed % 50, 0) {
        10 + rng.below(3)
    } else {
        1 + rng.below(8)
    };
    let semidefinite = seed % 7 == 3;
    let rank = if semidefinite {
        n.saturating_sub(1).max(1)
    } else {
        n
    };
    let mm = rng.vec(rank * n, -1.0, 1.0);
    let shift = if semidefinite { 0.0 } else { 0.05 };
    let mut h = vec![0.0; n * n];
    for i in 0..n {
        for j in 0..n {
            let s: f64 = (0..rank).map(|k| mm[k * n + i] * mm[k * n + j]).sum();
            h[i * n + j] = s + if i == j { shift } else { 0.0 };
        }
    }
    // Keep symmetric bit for bit.
    for i in 0..n {
        for j in 0..i {
            h[i * n + j] = h[j * n + i];
        }
    }
    let mut p = Problem::new(n, m)
        .h(h)
        .g(rng.vec(n, -2.0, 2.0))
        .c(rng.vec(m, -2.0, 0.5))
        .constant(rng.range(-1.0, 1.0));
    // A box (always for semidefinite H, so the QPs stay bounded).
    for i in 0..n {
        if semidefinite || rng.unit() < 0.4 {
            p.lower[i] = rng.range(-3.0, -0.5);
            p.upper[i] = rng.range(0.5, 3.0);
        }
    }
    for _ in 0..rng.below(3) {
        p = p.linear(rng.vec(n, -1.0, 1.0), Sense::Le, rng.range(0.0, 1.5));
    }
    for k in 0..m {
        for _ in 0..1 + rng.below(2) {
            let mut a = vec![0.0; n];
            for v in a.iter_mut() {
                if rng.unit() < 0.6 {
                    *v = rng.range(-1.0, 1.0);
                }
            }
            let sense = if rng.unit() < 0.6 {
                Sense::Eq
            } else {
                Sense::Le
            };
            p = p.indicator(k, a, sense, rng.range(-1.0, 1.0));
        }
    }
    for _ in 0..rng.below(4) {
        let members: Vec<usize> = (0..m).filter(|_| rng.unit() < 0.4).collect();
        if members.is_empty() {
            continue;
        }
        let kind = rng.below(6);
        p.binary_linear.push(match kind {
            0 => BinaryLinear {
                z: members,
                coef: Vec::new(),
                sense: Sense::Eq,
                b: 1.0,
            },
            1 => {
                let coef = rng.vec(members.len(), 0.2, 1.0);
                BinaryLinear {
                    z: members,
                    coef,
                    sense: Sense::Le,
                    b: rng.range(0.5, 1.5),
                }
            }
            2 => BinaryLinear {
                z: members,
                coef: Vec::new(),
                sense: Sense::Le,
                b: 2.0,
            },
            _ => BinaryLinear::at_most_one(members),
        });
    }
    if rng.unit() < 0.15 {
        let a = rng.vec(n, -1.0, 1.0);
        let d = rng.vec(m, -1.0, 1.0);
        p = p.mixed(a, d, Sense::Le, rng.range(0.0, 1.0));
    }
    p
}

#[test]
fn branch_and_bound_matches_enumeration() {
    let seeds = 2500u64;
    let mut feasible = 0;
    for seed in 0..seeds {
        let p = random_problem(seed);
        p.validate().expect("generator makes valid problems");
        let truth = enumerate(&p);
        let mut st = MiqpOptions::default();
        // Exercise every branching rule and node selection across seeds.
        st.branching = match seed % 5 {
            0 => BranchRule::Hint,
            1 => BranchRule::MostPromising,
            2 => BranchRule::Pseudocost,
            3 => BranchRule::MostFractional,
            _ => BranchRule::FirstOpen,
        };
        st.node_selection = match seed % 3 {
            0 => NodeSelection::default(),
            1 => NodeSelection::BestBound,
            _ => NodeSelection::DepthFirst,
        };
        st.greedy_start = seed % 7 != 0;
        let r = p.solve(&st).expect("solves");
        match truth {
            Some(v) => {
                feasible += 1;
                assert_eq!(r.status, MiqpStatus::Optimal, "seed {seed}: {r:?}");
                assert!(
                    close(r.objective, v, 1e-9),
                    "seed {seed}: B&B {} vs enumeration {v}",
                    r.objective
                );
                assert!(
                    p.max_violation(&r.x, &r.z) <= 1e-7,
                    "seed {seed}: infeasible answer"
                );
                assert!(
                    close(p.objective(&r.x, &r.z), r.objective, 1e-9),
                    "seed {seed}"
                );
                assert!(
                    r.bound <= r.objective + 1e-12 && r.gap <= 1e-9,
                    "seed {seed}"
                );
            }
            None => assert_eq!(r.status, MiqpStatus::Infeasible, "seed {seed}: {r:?}"),
        }
    }
    assert!(
        feasible > seeds as usize / 2,
        "generator too often infeasible"
    );
}

#[test]
fn node_limit_is_deterministic() {
    for seed in [50u64, 100, 150, 200] {
        let p = random_problem(seed);
        let mut st = MiqpOptions::default();
        st.node_limit = Some(5);
        let a = p.solve(&st).unwrap();
        for _ in 0..3 {
            let b = p.solve(&st).unwrap();
            assert_eq!(a.status, b.status);
            assert_eq!(a.nodes, b.nodes);
            assert_eq!(a.z, b.z);
            assert_eq!(a.x, b.x);
            assert_eq!(a.objective.to_bits(), b.objective.to_bits());
            assert_eq!(a.bound.to_bits(), b.bound.to_bits());
        }
        assert!(a.nodes <= 5);
        if let Some(v) = enumerate(&p) {
            assert!(
                a.bound <= v + 1e-9,
                "seed {seed}: bound {} above optimum {v}",
                a.bound
            );
        }
    }
}

#[test]
fn tiny_time_limit_returns_incumbent_and_honest_bound() {
    let mut checked = 0;
    for seed in 0..400u64 {
        let mut p = random_problem(seed);
        // z = 0 must be feasible for the greedy start: drop equality sets.
        p.binary_linear.retain(|c| c.sense == Sense::Le);
        p.mixed.clear();
        let Some(v) = enumerate(&p) else { continue };
        let mut st = MiqpOptions::default();
        st.time_limit_s = Some(0.0);
        let r = p.solve(&st).unwrap();
        assert_eq!(r.status, MiqpStatus::TimeLimit, "seed {seed}");
        assert!(r.has_solution(), "seed {seed}: no incumbent");
        assert!(p.max_violation(&r.x, &r.z) <= 1e-7);
        assert!(r.objective >= v - 1e-9 * v.abs().max(1.0));
        assert!(
            r.bound <= v + 1e-9,
            "seed {seed}: bound {} above optimum {v}",
            r.bound
        );
        checked += 1;
    }
    assert!(checked > 100);
}
