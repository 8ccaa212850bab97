//! MIQP benches: the dense QP (cold vs warm start, 10…500 variables) and the
//! branch-and-bound on random instances (20…200 binaries, nodes per second under a
//! deterministic node limit).
//!
//! `cargo bench --bench miqp`; the QP sizes are `qp/cold/N`, `qp/warm/N`, the B&B runs
//! `bnb/M` (throughput = nodes).

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::Duration;
use symcore::miqp::qp::{QpSolver, QpStatus, Row, WarmStart};
use symcore::miqp::random::{RandomSpec, random_problem};
use symcore::miqp::{QpSettings, Sense, Settings};

use symcore::SplitMix64 as Rng;

/// A strictly convex QP with n variables, n/2 dense inequality rows and a box: H = MᵀM/n + I.
struct QpCase {
    n: usize,
    h: Vec<f64>,
    g: Vec<f64>,
    a: Vec<Vec<f64>>,
    b: Vec<f64>,
    lower: Vec<f64>,
    upper: Vec<f64>,
}

fn qp_case(n: usize, seed: u64) -> QpCase {
    let mut r = Rng(seed);
    let mm: Vec<f64> = (0..n * n).map(|_| r.range(-1.0, 1.0)).collect();
    let mut h = vec![0.0; n * n];
    for i in 0..n {
        for j in i..n {
            let s = (0..n).map(|k| mm[k * n + i] * mm[k * n + j]).sum::<f64>() / n as f64
                + if i == j { 1.0 } else { 0.0 };
            h[i * n + j] = s;
            h[j * n + i] = s;
        }
    }
    let g: Vec<f64> = (0..n).map(|_| 3.0 * r.range(-1.0, 1.0)).collect();
    let a: Vec<Vec<f64>> = (0..n / 2)
        .map(|_| (0..n).map(|_| r.range(-1.0, 1.0)).collect())
        .collect();
    let b: Vec<f64> = (0..n / 2).map(|_| 0.5 * r.range(-1.0, 1.0)).collect();
    QpCase {
        n,
        h,
        g,
        a,
        b,
        lower: vec![-1.0; n],
        upper: vec![1.0; n],
    }
}

fn rows<'a>(c: &'a QpCase, shift: f64) -> Vec<Row<'a>> {
    c.a.iter()
        .zip(&c.b)
        .map(|(a, &b)| Row {
            a,
            sense: Sense::Le,
            b: b + shift,
        })
        .collect()
}

fn bench_qp(cr: &mut Criterion) {
    let mut group = cr.benchmark_group("qp");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(2));
    for n in [10usize, 50, 100, 200, 500] {
        let c = qp_case(n, n as u64);
        let solver = QpSolver::new(c.n, &c.h, &c.g, &QpSettings::default()).unwrap();
        let base = solver
            .solve(&rows(&c, 0.0), &c.lower, &c.upper, None)
            .unwrap();
        assert_eq!(base.status, QpStatus::Optimal);
        // The next solve: right-hand sides moved a little (as between B&B nodes).
        let moved = rows(&c, 0.01);
        let warm = WarmStart {
            active: base.active.clone(),
            x: None,
        };
        let cold_sol = solver.solve(&moved, &c.lower, &c.upper, None).unwrap();
        let warm_sol = solver
            .solve(&moved, &c.lower, &c.upper, Some(&warm))
            .unwrap();
        eprintln!(
            "qp n={n}: {} active, iterations cold {} / warm {}, |Δobj| = {:e}",
            base.active.len(),
            cold_sol.iterations,
            warm_sol.iterations,
            (cold_sol.objective - warm_sol.objective).abs()
        );
        group.bench_with_input(BenchmarkId::new("cold", n), &n, |bch, _| {
            bch.iter(|| black_box(solver.solve(&moved, &c.lower, &c.upper, None).unwrap()))
        });
        group.bench_with_input(BenchmarkId::new("warm", n), &n, |bch, _| {
            bch.iter(|| {
                black_box(
                    solver
                        .solve(&moved, &c.lower, &c.upper, Some(&warm))
                        .unwrap(),
                )
            })
        });
        group.bench_with_input(BenchmarkId::new("factor", n), &n, |bch, _| {
            bch.iter(|| black_box(QpSolver::new(c.n, &c.h, &c.g, &QpSettings::default())))
        });
    }
    group.finish();
}

fn bench_bnb(cr: &mut Criterion) {
    let mut group = cr.benchmark_group("bnb");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(3));
    for m in [20usize, 50, 100, 200] {
        let p = random_problem(&RandomSpec::new(10, m), m as u64);
        let mut st = Settings::default();
        st.node_limit = Some(2_000);
        let r = p.solve(&st).unwrap();
        eprintln!(
            "bnb m={m}: {} after {} nodes, objective {:.6}, bound {:.6}, gap {:.2e}, {:.0} nodes/s",
            r.status.name(),
            r.nodes,
            r.objective,
            r.bound,
            r.gap,
            r.nodes as f64 / (r.time_ms / 1e3)
        );
        group.throughput(Throughput::Elements(r.nodes));
        group.bench_with_input(BenchmarkId::from_parameter(m), &m, |bch, _| {
            bch.iter(|| black_box(p.solve(&st).unwrap()))
        });
    }
    group.finish();
}

criterion_group!(benches, bench_qp, bench_bnb);
criterion_main!(benches);
