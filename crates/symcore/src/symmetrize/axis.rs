//! One axis: its MIQP (Eq. 8) solved by miqp's branch-and-bound ([`crate::miqp::solve_with`])
//! with the closed-form pair relaxation ([`PairRelaxation`], the default) or, for checking,
//! the dense QP relaxation ([`super::dense`]); then the optimal vertex positions of the
//! selection, in closed form.

use super::RelaxationKind;
use super::dense::dense_problem;
use super::hypotheses::Problem;
use super::relaxation::PairRelaxation;
use super::valid::{OutputCheck, ValidOutput, replay};
use crate::error::Error;
use crate::miqp::{DenseRelaxation, MiqpOptions, MiqpStatus, solve_with};

/// The optimum (or best found) of one axis.
#[derive(Clone, Debug)]
pub(crate) struct AxisSolution {
    /// Selected candidate ids (ascending).
    pub(crate) selected: Vec<usize>,
    /// Eq. 8 value.
    pub(crate) objective: f64,
    /// Deformation energy `E_d`.
    pub(crate) deformation: f64,
    /// Proven lower bound on the optimum.
    pub(crate) bound: f64,
    /// How the search ended.
    pub(crate) status: MiqpStatus,
    /// Branch-and-bound nodes.
    pub(crate) nodes: u64,
    /// Optimal frame x of every vertex for `selected`.
    pub(crate) x: Vec<f64>,
    /// Optimal frame y of every vertex for `selected`.
    pub(crate) y: Vec<f64>,
}

/// Solves one axis's problem to proven optimality (or until a limit or the cutoff of
/// `options`).
///
/// # Errors
/// [`Error::Miqp`] when the search cannot run (bad options; for the dense relaxation, a QP it
/// cannot set up). Limits and the cutoff are statuses.
pub(crate) fn solve_axis(
    problem: &Problem,
    relaxation: RelaxationKind,
    options: &MiqpOptions,
    check: Option<OutputCheck<'_>>,
) -> Result<AxisSolution, Error> {
    let result = match (relaxation, check) {
        (RelaxationKind::ClosedForm, None) => {
            solve_with(&mut PairRelaxation::new(problem), options, None)?
        }
        (RelaxationKind::ClosedForm, Some(check)) => {
            let mut relax = ValidOutput::new(PairRelaxation::new(problem), problem, check);
            solve_with(&mut relax, options, None)?
        }
        (RelaxationKind::DenseQp, check) => {
            let dense = dense_problem(problem);
            let mut inner = DenseRelaxation::new(&dense, &options.qp)?;
            match check {
                None => solve_with(&mut inner, options, None)?,
                Some(check) => {
                    solve_with(&mut ValidOutput::new(inner, problem, check), options, None)?
                }
            }
        }
    };
    let selected: Vec<usize> = (0..result.z.len()).filter(|&p| result.z[p]).collect();
    // The selection's exact energy and positions, in closed form (the dense QP's equalities
    // hold to ~1e-9 only), replayed exactly as the lazy validity check replays it.
    let (dx, dy) = replay(problem, &selected);
    let (x, y) = (dx.solution(), dy.solution());
    Ok(AxisSolution {
        objective: result.objective,
        deformation: dx.energy() + dy.energy(),
        bound: result.bound,
        status: result.status,
        nodes: result.nodes,
        selected,
        x,
        y,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::miqp::Relaxation;
    use crate::shape::{Ring, Shape};
    use crate::symmetrize::hypotheses::{RingLayout, build_problem};
    use glam::DVec2;

    /// Least Eq. 8 value over every feasible selection (brute force over the candidates'
    /// subsets, checking only that no two selected pairs share an edge).
    fn brute(problem: &Problem) -> f64 {
        fn walk(pr: &Problem, from: usize, used: &mut Vec<bool>, chosen: &mut Vec<usize>) -> f64 {
            let mut o = PairRelaxation::new(pr);
            for &p in chosen.iter() {
                o.select(p);
            }
            let mut best = Relaxation::value(&mut o);
            for p in from..pr.candidates.len() {
                let [a, b] = pr.candidates[p].edges;
                if used[a] || used[b] {
                    continue;
                }
                used[a] = true;
                used[b] = true;
                chosen.push(p);
                best = best.min(walk(pr, p + 1, used, chosen));
                chosen.pop();
                used[a] = false;
                used[b] = false;
            }
            best
        }
        walk(
            problem,
            0,
            &mut vec![false; problem.edge_count()],
            &mut Vec::new(),
        )
    }

    /// A noisy ring of `n` vertices around `(0, cy)`.
    fn ring(n: usize, seed: f64, cy: f64) -> Ring {
        Ring::closed(
            (0..n)
                .map(|k| {
                    let a = std::f64::consts::TAU * k as f64 / n as f64;
                    let r = 10.0 * (1.0 + 0.15 * (seed * (k as f64 + 1.0)).sin());
                    DVec2::new(
                        r * a.cos() + (seed * 7.0 + k as f64).cos(),
                        cy + r * a.sin(),
                    )
                })
                .collect(),
        )
    }

    /// The search (independent blocks, reduced-cost fixing, LP dual) reaches the brute-force
    /// optimum with both relaxations, on single rings and on two rings stacked far apart (two
    /// independent blocks from the root); under a node limit its bound stays below the
    /// optimum and at or above the root's, and rises above it on some instances.
    #[test]
    fn search_matches_brute_force() {
        let (mut cases, mut risen) = (0, 0);
        for (n, seed) in [(6, 0.3), (7, 1.7), (8, 2.9), (9, 4.1), (10, 5.3)] {
            for two in [false, true] {
                let mut rings = vec![ring(n, seed, 0.0)];
                if two {
                    rings.push(ring(5, seed + 1.0, 100.0));
                }
                let s = Shape::new(rings);
                let pts: Vec<DVec2> = s.vertices().collect();
                for lambda in [3.0, 30.0, 300.0] {
                    let pr = build_problem(&RingLayout::of(&s), &pts, lambda, None);
                    let opt = brute(&pr);
                    let options = MiqpOptions::default();
                    let tol = 1e-9 * opt.abs().max(1.0);
                    for kind in [RelaxationKind::ClosedForm, RelaxationKind::DenseQp] {
                        if kind == RelaxationKind::DenseQp && (n > 8 || two) {
                            continue; // the dense QP is slow; small cases check it
                        }
                        let sol = solve_axis(&pr, kind, &options, None).unwrap();
                        assert_eq!(sol.status, MiqpStatus::Optimal);
                        assert!(
                            (sol.objective - opt).abs() <= 1e-7 * opt.abs().max(1.0),
                            "{kind:?} n {n} two {two} λ {lambda}: {} vs {opt}",
                            sol.objective
                        );
                    }
                    let sol = solve_axis(&pr, RelaxationKind::ClosedForm, &options, None).unwrap();
                    let mut check = PairRelaxation::new(&pr);
                    for &p in &sol.selected {
                        assert!(check.is_open(p));
                        check.select(p);
                    }
                    assert!((check.value() - sol.objective).abs() <= tol);
                    let mut root = f64::NEG_INFINITY;
                    for limit in [1, 2, 5, 10, 20] {
                        let lim = MiqpOptions {
                            node_limit: Some(limit),
                            ..MiqpOptions::default()
                        };
                        let part = solve_axis(&pr, RelaxationKind::ClosedForm, &lim, None).unwrap();
                        assert!(part.bound <= opt + tol, "limit {limit}: {}", part.bound);
                        assert!(part.objective >= opt - tol);
                        if limit == 1 {
                            root = part.bound;
                        } else if part.status == MiqpStatus::NodeLimit {
                            // The least bound over the open nodes: never below the root's.
                            assert!(part.bound >= root - tol, "limit {limit}: {}", part.bound);
                            risen += usize::from(part.bound > root + tol);
                        }
                    }
                    cases += 1;
                }
            }
        }
        assert_eq!(cases, 30);
        // Under a node limit the reported bound rises above the root's (best-first order).
        assert!(risen > 0, "the bound never rose above the root's");
    }

    /// A cutoff above the optimum changes nothing (bit for bit); a cutoff at or below it
    /// proves that nothing beats it (status `pruned`, bound between the cutoff minus the
    /// tolerance and the optimum), with at most the full search's nodes.
    #[test]
    fn cutoff_prunes_exactly_below_the_optimum() {
        for (n, seed) in [(9, 4.1), (10, 5.3), (12, 0.7)] {
            let s = Shape::new(vec![ring(n, seed, 0.0)]);
            let pts: Vec<DVec2> = s.vertices().collect();
            let pr = build_problem(&RingLayout::of(&s), &pts, 300.0, None);
            let kind = RelaxationKind::ClosedForm;
            let full = solve_axis(&pr, kind, &MiqpOptions::default(), None).unwrap();
            assert_eq!(full.status, MiqpStatus::Optimal);
            let above = MiqpOptions {
                cutoff: Some(full.objective + 1.0),
                ..MiqpOptions::default()
            };
            let same = solve_axis(&pr, kind, &above, None).unwrap();
            assert_eq!(same.status, MiqpStatus::Optimal);
            assert_eq!(same.selected, full.selected);
            assert_eq!(same.objective.to_bits(), full.objective.to_bits());
            for cutoff in [full.objective, full.objective - 1.0, full.objective - 1e4] {
                let o = MiqpOptions {
                    cutoff: Some(cutoff),
                    ..MiqpOptions::default()
                };
                let below = solve_axis(&pr, kind, &o, None).unwrap();
                assert_eq!(below.status, MiqpStatus::Pruned, "{n} {cutoff}");
                assert!(below.bound <= full.objective + 1e-9, "{n} {cutoff}");
                assert!(below.bound >= cutoff.min(full.objective) - 1e-6 - 1e-10 * cutoff.abs());
                assert!(below.objective >= full.objective - 1e-9);
                assert!(below.nodes <= full.nodes);
            }
        }
    }
}
