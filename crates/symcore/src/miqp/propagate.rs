//! Bound propagation over the binaries' linear constraints (`Σ a_i z_i (=|≤) b`): fixing one
//! binary may force others (in `Σ z ≤ 1`, a one forces the rest to zero). Used by
//! [`super::DenseRelaxation`], which keeps the fixings of a node.

use super::problem::{BinaryLinear, Sense};

/// The value of one binary at a node.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) enum Fixing {
    /// Not fixed yet.
    #[default]
    Free,
    /// Fixed to 0.
    Zero,
    /// Fixed to 1.
    One,
}

/// Slack on binary-constraint right-hand sides: coefficients are user floats, and a
/// constraint like Σ 0.1·z ≤ 0.3 must accept three ones despite round-off.
pub(crate) const BINARY_FEAS_TOL: f64 = 1e-9;

/// Constraint propagation over the binaries' linear constraints.
#[derive(Clone, Debug)]
pub(crate) struct Propagator {
    cons: Vec<BinaryLinear>,
    /// For each binary, the constraints that contain it.
    of_var: Vec<Vec<usize>>,
}

impl Propagator {
    pub(crate) fn new(m: usize, cons: &[BinaryLinear]) -> Self {
        let mut of_var = vec![Vec::new(); m];
        for (ci, c) in cons.iter().enumerate() {
            for &k in &c.z {
                if let Some(list) = of_var.get_mut(k)
                    && list.last() != Some(&ci)
                {
                    list.push(ci);
                }
            }
        }
        Self {
            cons: cons.to_vec(),
            of_var,
        }
    }

    /// Propagates the constraints touched by `changed` (and then by what they fix) to a
    /// fixpoint, pushing every binary it fixes to `fixed`. Returns false when some
    /// constraint cannot be satisfied.
    pub(crate) fn propagate(
        &self,
        fix: &mut [Fixing],
        changed: &[usize],
        fixed: &mut Vec<usize>,
    ) -> bool {
        let mut queue: Vec<usize> = Vec::new();
        for &k in changed {
            if let Some(list) = self.of_var.get(k) {
                queue.extend_from_slice(list);
            }
        }
        queue.sort_unstable();
        queue.dedup();
        queue.reverse();
        let mut queued = queue.clone();
        while let Some(ci) = queue.pop() {
            if let Some(p) = queued.iter().position(|&q| q == ci) {
                queued.swap_remove(p);
            }
            let Some(c) = self.cons.get(ci) else { continue };
            let start = fixed.len();
            if !propagate_one(c, fix, fixed) {
                return false;
            }
            for &k in &fixed[start..] {
                for &cj in &self.of_var[k] {
                    if cj != ci && !queued.contains(&cj) {
                        queued.push(cj);
                        queue.push(cj);
                    }
                }
            }
        }
        true
    }

    /// Propagates every constraint (at the root).
    pub(crate) fn propagate_all(&self, fix: &mut [Fixing], fixed: &mut Vec<usize>) -> bool {
        // Constraints without members still need a check (e.g. 0 ≤ -1).
        for c in &self.cons {
            if c.z.is_empty() && !propagate_one(c, fix, fixed) {
                return false;
            }
        }
        let all: Vec<usize> = (0..fix.len()).collect();
        self.propagate(fix, &all, fixed)
    }

    /// Whether a complete assignment (`ones[k]` = z_k) satisfies every constraint.
    pub(crate) fn satisfied(&self, ones: &[bool]) -> bool {
        self.cons.iter().all(|c| {
            let lhs: f64 =
                c.z.iter()
                    .enumerate()
                    .filter(|&(_, &k)| ones.get(k).copied().unwrap_or(false))
                    .map(|(i, _)| c.coef_at(i))
                    .sum();
            match c.sense {
                Sense::Le => lhs <= c.b + BINARY_FEAS_TOL,
                Sense::Eq => (lhs - c.b).abs() <= BINARY_FEAS_TOL,
            }
        })
    }
}

/// Bound propagation on one constraint; pushes newly fixed binaries to `newly`.
fn propagate_one(c: &BinaryLinear, fix: &mut [Fixing], newly: &mut Vec<usize>) -> bool {
    // lhs ranges over [lo, hi] given the current fixings.
    let (mut lo, mut hi) = (0.0, 0.0);
    for (i, &k) in c.z.iter().enumerate() {
        let a = c.coef_at(i);
        match fix.get(k).copied().unwrap_or(Fixing::Zero) {
            Fixing::One => {
                lo += a;
                hi += a;
            }
            Fixing::Zero => {}
            Fixing::Free => {
                if a < 0.0 {
                    lo += a;
                } else {
                    hi += a;
                }
            }
        }
    }
    let tol = BINARY_FEAS_TOL;
    if lo > c.b + tol {
        return false;
    }
    let eq = c.sense == Sense::Eq;
    if eq && hi < c.b - tol {
        return false;
    }
    for (i, &k) in c.z.iter().enumerate() {
        if fix.get(k).copied() != Some(Fixing::Free) {
            continue;
        }
        let a = c.coef_at(i);
        // Setting k against its contribution to `lo` raises lo by |a|: forbidden if > b.
        let forced = if lo + a.abs() > c.b + tol {
            Some(if a > 0.0 { Fixing::Zero } else { Fixing::One })
        } else if eq && hi - a.abs() < c.b - tol {
            Some(if a > 0.0 { Fixing::One } else { Fixing::Zero })
        } else {
            None
        };
        if let Some(f) = forced
            && a != 0.0
        {
            fix[k] = f;
            // Keep lo/hi current for the remaining members.
            if a > 0.0 {
                if f == Fixing::One {
                    lo += a;
                } else {
                    hi -= a;
                }
            } else if f == Fixing::One {
                hi += a;
            } else {
                lo -= a;
            }
            newly.push(k);
        }
    }
    !(lo > c.b + tol || (eq && hi < c.b - tol))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_one_fixes_the_rest_of_an_at_most_one_set() {
        let p = Propagator::new(4, &[BinaryLinear::at_most_one(vec![0, 1, 2])]);
        let mut f = vec![Fixing::Free; 4];
        f[1] = Fixing::One;
        let mut fixed = Vec::new();
        assert!(p.propagate(&mut f, &[1], &mut fixed));
        assert_eq!(
            f,
            vec![Fixing::Zero, Fixing::One, Fixing::Zero, Fixing::Free]
        );
        assert_eq!(fixed, vec![0, 2]);
        f[0] = Fixing::One;
        assert!(!p.propagate(&mut f, &[0], &mut fixed));
    }

    #[test]
    fn an_equality_forces_its_last_free_member_to_one() {
        let c = BinaryLinear {
            z: vec![0, 1],
            coef: Vec::new(),
            sense: Sense::Eq,
            b: 1.0,
        };
        let p = Propagator::new(2, &[c]);
        let mut f = vec![Fixing::Zero, Fixing::Free];
        let mut fixed = Vec::new();
        assert!(p.propagate(&mut f, &[0], &mut fixed));
        assert_eq!(f, vec![Fixing::Zero, Fixing::One]);
        assert!(p.satisfied(&[false, true]));
        assert!(!p.satisfied(&[true, true]));
    }
}
