//! Seeded random MIQP instances for benchmarks and measurements (deterministic: the same
//! spec and seed give the same problem on every platform).
//!
//! The instances look like the symmetrization problems the solver was built for: a strictly
//! convex quadratic in a few continuous variables inside a box, every binary switching on
//! one or two sparse indicator constraints (equalities or `≤`), binaries grouped in
//! at-most-one sets, costs mostly negative (switching a binary on pays but moves x).

use super::problem::{BinaryLinear, Problem, Sense};

/// The shape of a random instance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RandomSpec {
    /// Continuous variables.
    pub n: usize,
    /// Binaries.
    pub m: usize,
    /// Size of the consecutive at-most-one groups of binaries (0 or 1 = no groups).
    pub group: usize,
    /// Non-zeros per indicator row (clamped to n).
    pub nnz: usize,
    /// Probability that a binary gets a second indicator.
    pub second_indicator: f64,
    /// Probability that an indicator is `≤` rather than `=`.
    pub le_share: f64,
}

impl RandomSpec {
    /// n continuous, m binaries, groups of 4, 2 non-zeros per row, 30 % second indicators,
    /// 30 % `≤` rows.
    pub fn new(n: usize, m: usize) -> Self {
        Self {
            n,
            m,
            group: 4,
            nnz: 2,
            second_indicator: 0.3,
            le_share: 0.3,
        }
    }
}

/// A random instance (see the module docs). H = MᵀM/n + 0.1·I is positive definite, x lies
/// in the box [−2, 2]ⁿ, so every node relaxation is bounded; all-zero z is feasible.
pub fn random_problem(spec: &RandomSpec, seed: u64) -> Problem {
    let (n, m) = (spec.n, spec.m);
    let mut r = crate::splitmix::SplitMix64(seed ^ 0x005E_ED0F_1A2B_3C4D);
    let mm: Vec<f64> = (0..n * n).map(|_| r.range(-1.0, 1.0)).collect();
    let mut h = vec![0.0; n * n];
    for i in 0..n {
        for j in i..n {
            let s: f64 = (0..n).map(|k| mm[k * n + i] * mm[k * n + j]).sum::<f64>()
                / n.max(1) as f64
                + if i == j { 0.1 } else { 0.0 };
            h[i * n + j] = s;
            h[j * n + i] = s;
        }
    }
    let g: Vec<f64> = (0..n).map(|_| r.range(-1.0, 1.0)).collect();
    let c: Vec<f64> = (0..m).map(|_| r.range(-1.5, 0.2)).collect();
    let mut p = Problem::new(n, m)
        .h(h)
        .g(g)
        .c(c)
        .lower(vec![-2.0; n])
        .upper(vec![2.0; n]);
    let nnz = spec.nnz.clamp(1, n.max(1));
    for k in 0..m {
        let rows = if r.unit() < spec.second_indicator {
            2
        } else {
            1
        };
        for _ in 0..rows {
            let mut a = vec![0.0; n];
            for _ in 0..nnz {
                let i = r.below(n);
                a[i] = r.range(-1.0, 1.0);
            }
            let sense = if r.unit() < spec.le_share {
                Sense::Le
            } else {
                Sense::Eq
            };
            let b = r.range(-1.0, 1.0);
            if n > 0 {
                p = p.indicator(k, a, sense, b);
            }
        }
    }
    if spec.group > 1 {
        let mut k = 0;
        while k < m {
            let end = (k + spec.group).min(m);
            p.binary_linear
                .push(BinaryLinear::at_most_one((k..end).collect()));
            k = end;
        }
    }
    p
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn instances_are_valid_and_reproducible() {
        for (n, m) in [(1, 1), (3, 7), (8, 40)] {
            let spec = RandomSpec::new(n, m);
            let a = random_problem(&spec, 7);
            a.validate().unwrap();
            assert_eq!(a, random_problem(&spec, 7));
            assert_ne!(a, random_problem(&spec, 8));
            assert_eq!(a.max_violation(&vec![0.0; n], &vec![false; m]), 0.0);
        }
    }
}
