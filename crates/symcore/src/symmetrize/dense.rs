//! One axis's problem as a general MIQP ([`crate::miqp::Problem`]), for the dense QP
//! relaxation (`--relaxation dense-qp`): slow (a dense QP of `2·vertices` variables per node
//! and a weak bound) but independent of the closed form of [`super::relaxation`], so tests
//! check both give the same optimum.
//!
//! The model: variables `(x_0, y_0, x_1, y_1, …)`, `H = 2·diag(w)` for both coordinates,
//! `g = −2·w·x0`, constant `Σ w (x0² + y0²) + λ·P`; binary `z_p` with cost `−λ` and the
//! indicators `z_p = 1 ⇒ x_a + x_b = 0, y_a − y_b = 0` for both of its matches; the H/V
//! constraints as linear equalities; per edge, `Σ z ≤ 1` over its candidates; a displacement
//! bound as box bounds on the coordinates.

use super::hypotheses::Problem;
use crate::miqp::{BinaryLinear, LinearConstraint, Problem as MiqpProblem, Sense};

/// The dense MIQP of one axis's problem (see the module docs).
pub(crate) fn dense_problem(pr: &Problem) -> MiqpProblem {
    let n = pr.vertex_count();
    let dim = 2 * n;
    let k = pr.candidates.len();
    let mut h = vec![0.0; dim * dim];
    let mut g = vec![0.0; dim];
    let mut constant = pr.lambda * k as f64;
    for v in 0..n {
        let w = pr.w[v];
        h[(2 * v) * dim + 2 * v] = 2.0 * w;
        h[(2 * v + 1) * dim + 2 * v + 1] = 2.0 * w;
        g[2 * v] = -2.0 * w * pr.x0[v];
        g[2 * v + 1] = -2.0 * w * pr.y0[v];
        constant += w * (pr.x0[v] * pr.x0[v] + pr.y0[v] * pr.y0[v]);
    }
    let row = |pairs: &[(usize, f64)]| {
        let mut r = vec![0.0; dim];
        for &(i, c) in pairs {
            r[i] += c;
        }
        r
    };
    let mut p = MiqpProblem::new(dim, k)
        .h(h)
        .g(g)
        .constant(constant)
        .c(vec![-pr.lambda; k]);
    for (q, c) in pr.candidates.iter().enumerate() {
        for &(a, b) in &c.matches {
            p = p
                .indicator(q, row(&[(2 * a, 1.0), (2 * b, 1.0)]), Sense::Eq, 0.0)
                .indicator(
                    q,
                    row(&[(2 * a + 1, 1.0), (2 * b + 1, -1.0)]),
                    Sense::Eq,
                    0.0,
                );
        }
    }
    let hv = pr
        .hv_x
        .iter()
        .map(|&(s, t)| row(&[(2 * s, 1.0), (2 * t, -1.0)]))
        .chain(
            pr.hv_y
                .iter()
                .map(|&(s, t)| row(&[(2 * s + 1, 1.0), (2 * t + 1, -1.0)])),
        );
    for a in hv {
        p.linear.push(LinearConstraint {
            a,
            sense: Sense::Eq,
            b: 0.0,
        });
    }
    // The displacement bound as box constraints on every coordinate.
    if pr.coord_bound.is_finite() {
        for v in 0..n {
            p.lower[2 * v] = pr.x0[v] - pr.coord_bound;
            p.upper[2 * v] = pr.x0[v] + pr.coord_bound;
            p.lower[2 * v + 1] = pr.y0[v] - pr.coord_bound;
            p.upper[2 * v + 1] = pr.y0[v] + pr.coord_bound;
        }
    }
    p.binary_linear = pr
        .edge_candidates()
        .into_iter()
        .filter(|c| c.len() > 1)
        .map(BinaryLinear::at_most_one)
        .collect();
    p
}
