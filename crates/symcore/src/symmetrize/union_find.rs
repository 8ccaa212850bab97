//! Union-find with parity, per-component energy sums and an undo log: the closed-form
//! solution of one coordinate of the symmetrization QP with a fixed set of constraints
//! `c_a = ±c_b` (see [`super::relaxation`]).
//!
//! A component `C` has one free coordinate `t`: its vertices sit at `c_v = s_v·t` (signs
//! `s_v = ±1` from the parities), and its energy `Σ w_v (s_v t − c0_v)²` is a parabola in `t`
//! with minimum at the weighted mean `t* = Σ w s c0 / Σ w`. With a displacement bound
//! (`|c_v − c0_v| ≤ r_v`, [`Dsu::with_bounds`]) every vertex limits `t` to an interval, so `t`
//! lies in the intersection of its vertices' intervals, and weighted least squares on an
//! interval is solved by the *clipped* mean `clamp(t*, lo, hi)`: still closed form. An empty
//! interval makes the component infeasible (energy `+∞`); a parity conflict pins it at
//! `t = 0`, which must then lie in the interval.

/// One entry of the undo log of a [`Dsu`].
#[derive(Clone, Copy, Debug)]
enum Undo {
    Merge {
        child: u32,
        parent: u32,
        old: Agg,
        energy: f64,
        infeasible: u32,
    },
    Conflict {
        root: u32,
        energy: f64,
        infeasible: u32,
    },
}

/// Aggregates of one component (at its root).
#[derive(Clone, Copy, Debug, Default)]
struct Agg {
    w: f64,
    s: f64,
    ss: f64,
    size: u32,
    conflict: bool,
    /// The interval of `t` (infinite without a displacement bound).
    lo: f64,
    hi: f64,
}

impl Agg {
    /// Whether the component has a position within its interval.
    fn feasible(&self) -> bool {
        self.lo <= self.hi && (!self.conflict || (self.lo <= 0.0 && 0.0 <= self.hi))
    }

    /// The optimal `t`: 0 when pinned, else the mean clipped to the interval.
    fn position(&self) -> f64 {
        if self.conflict || self.w <= 0.0 {
            0.0
        } else {
            (self.s / self.w).max(self.lo).min(self.hi)
        }
    }

    /// The component's energy at its optimal `t` (only meaningful when feasible).
    fn cost(&self) -> f64 {
        if self.conflict {
            self.ss
        } else if self.w > 0.0 {
            let mean = self.s / self.w;
            if self.lo <= mean && mean <= self.hi {
                (self.ss - self.s * self.s / self.w).max(0.0)
            } else {
                let t = mean.max(self.lo).min(self.hi);
                (self.w * t * t - 2.0 * t * self.s + self.ss).max(0.0)
            }
        } else {
            0.0
        }
    }

    /// The cost counted in the total energy (0 for infeasible components, which are counted
    /// apart).
    fn counted(&self) -> f64 {
        if self.feasible() { self.cost() } else { 0.0 }
    }
}

/// Union-find with parity, component energy sums and an undo log (no path compression, so
/// every operation can be taken back exactly).
#[derive(Clone, Debug)]
pub(crate) struct Dsu {
    parent: Vec<u32>,
    odd: Vec<bool>,
    agg: Vec<Agg>,
    log: Vec<Undo>,
    /// Σ of the feasible components' costs, and how many are infeasible.
    energy: f64,
    infeasible: u32,
    /// Whether any interval is finite (else positions are plain means: the hot path of the
    /// bound skips the clipping).
    bounded: bool,
}

impl Dsu {
    /// Singletons with weights `w` and rest coordinates `c0` (zero energy).
    pub(crate) fn new(w: &[f64], c0: &[f64]) -> Self {
        Self::with_bounds(w, c0, f64::INFINITY)
    }

    /// Singletons with weights `w`, rest coordinates `c0`, and every coordinate allowed to
    /// move by at most `radius` (`+∞`: unbounded).
    pub(crate) fn with_bounds(w: &[f64], c0: &[f64], radius: f64) -> Self {
        let n = w.len().min(c0.len());
        Self {
            parent: (0..n as u32).collect(),
            odd: vec![false; n],
            agg: (0..n)
                .map(|v| Agg {
                    w: w[v],
                    s: w[v] * c0[v],
                    ss: w[v] * c0[v] * c0[v],
                    size: 1,
                    conflict: false,
                    lo: c0[v] - radius,
                    hi: c0[v] + radius,
                })
                .collect(),
            log: Vec::new(),
            energy: 0.0,
            infeasible: 0,
            bounded: radius.is_finite(),
        }
    }

    /// Root of `v` and the parity of `v` relative to it.
    pub(crate) fn find(&self, mut v: usize) -> (usize, bool) {
        let mut p = false;
        while let Some(&u) = self.parent.get(v) {
            if u as usize == v {
                break;
            }
            p ^= self.odd[v];
            v = u as usize;
        }
        (v, p)
    }

    /// `(Σw, optimal position t, conflict)` of the component rooted at `r` (`t` is the
    /// weighted mean, clipped to the component's interval).
    pub(crate) fn root_info(&self, r: usize) -> (f64, f64, bool) {
        match self.agg.get(r) {
            Some(a) if a.w > 0.0 && self.bounded => {
                (a.w, (a.s / a.w).max(a.lo).min(a.hi), a.conflict)
            }
            Some(a) if a.w > 0.0 => (a.w, a.s / a.w, a.conflict),
            Some(a) => (0.0, 0.0, a.conflict),
            None => (0.0, 0.0, false),
        }
    }

    /// Total energy `Σ` of the component costs (`+∞` when a component is infeasible).
    pub(crate) fn energy(&self) -> f64 {
        if self.infeasible > 0 {
            f64::INFINITY
        } else {
            self.energy
        }
    }

    /// Current log length, to [`Dsu::rollback`] to.
    pub(crate) fn mark(&self) -> usize {
        self.log.len()
    }

    /// Replaces component `r`'s aggregates, keeping the totals current.
    fn set(&mut self, r: usize, new: Agg) {
        let old = self.agg[r];
        self.energy -= old.counted();
        self.infeasible -= u32::from(!old.feasible());
        self.agg[r] = new;
        self.energy += new.counted();
        self.infeasible += u32::from(!new.feasible());
    }

    /// Adds the constraint `c_a = −c_b` (`odd`) or `c_a = c_b`.
    pub(crate) fn union(&mut self, a: usize, b: usize, odd: bool) {
        if a >= self.parent.len() || b >= self.parent.len() {
            return;
        }
        let (mut ra, mut pa) = self.find(a);
        let (mut rb, mut pb) = self.find(b);
        if ra == rb {
            if (pa ^ pb) != odd && !self.agg[ra].conflict {
                self.log.push(Undo::Conflict {
                    root: ra as u32,
                    energy: self.energy,
                    infeasible: self.infeasible,
                });
                let mut pinned = self.agg[ra];
                pinned.conflict = true;
                self.set(ra, pinned);
            }
            return;
        }
        if self.agg[ra].size < self.agg[rb].size {
            std::mem::swap(&mut ra, &mut rb);
            std::mem::swap(&mut pa, &mut pb);
        }
        let rel = pa ^ pb ^ odd;
        let old = self.agg[ra];
        let child = self.agg[rb];
        self.log.push(Undo::Merge {
            child: rb as u32,
            parent: ra as u32,
            old,
            energy: self.energy,
            infeasible: self.infeasible,
        });
        // The child's coordinate is ±t in the parent's frame.
        let sign = if rel { -1.0 } else { 1.0 };
        let (clo, chi) = if rel {
            (-child.hi, -child.lo)
        } else {
            (child.lo, child.hi)
        };
        let merged = Agg {
            w: old.w + child.w,
            s: old.s + sign * child.s,
            ss: old.ss + child.ss,
            size: old.size + child.size,
            conflict: old.conflict || child.conflict,
            lo: old.lo.max(clo),
            hi: old.hi.min(chi),
        };
        // (In this order of operations the unbounded energy is bit for bit the sum it
        // always was.)
        self.energy -= old.counted() + child.counted();
        self.infeasible -= u32::from(!old.feasible()) + u32::from(!child.feasible());
        self.agg[ra] = merged;
        self.energy += merged.counted();
        self.infeasible += u32::from(!merged.feasible());
        self.parent[rb] = ra as u32;
        self.odd[rb] = rel;
    }

    /// Takes back every operation after `mark`.
    pub(crate) fn rollback(&mut self, mark: usize) {
        while self.log.len() > mark {
            match self.log.pop() {
                Some(Undo::Merge {
                    child,
                    parent,
                    old,
                    energy,
                    infeasible,
                }) => {
                    self.agg[parent as usize] = old;
                    self.parent[child as usize] = child;
                    self.odd[child as usize] = false;
                    self.energy = energy;
                    self.infeasible = infeasible;
                }
                Some(Undo::Conflict {
                    root,
                    energy,
                    infeasible,
                }) => {
                    self.agg[root as usize].conflict = false;
                    self.energy = energy;
                    self.infeasible = infeasible;
                }
                None => break,
            }
        }
    }

    /// The optimal coordinates: `c_v = s_v · t` per component (0 on conflicts).
    pub(crate) fn solution(&self) -> Vec<f64> {
        (0..self.parent.len())
            .map(|v| {
                let (r, p) = self.find(v);
                let t = self.agg[r].position();
                if p { -t } else { t }
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Brute force of one component: minimise Σ w (s t − c0)² over a fine grid of `t` in the
    /// intersection of the vertices' intervals (independent of the clipped-mean formula).
    fn grid_min(w: &[f64], c0: &[f64], signs: &[f64], radius: f64) -> f64 {
        // (Unbounded: every optimum of these data lies in [−10, 10].)
        let (mut lo, mut hi) = (-10.0f64, 10.0f64);
        for i in 0..w.len() {
            // |s t − c0| ≤ r  ⇔  t ∈ [s c0 − r, s c0 + r] (s = ±1).
            lo = lo.max(signs[i] * c0[i] - radius);
            hi = hi.min(signs[i] * c0[i] + radius);
        }
        if lo > hi {
            return f64::INFINITY;
        }
        let mut best = f64::INFINITY;
        for k in 0..=200_000 {
            let t = lo + (hi - lo) * k as f64 / 200_000.0;
            let e: f64 = (0..w.len())
                .map(|i| w[i] * (signs[i] * t - c0[i]).powi(2))
                .sum();
            best = best.min(e);
        }
        best
    }

    #[test]
    fn bounded_energy_is_the_clipped_mean_and_rolls_back_exactly() {
        let w = [1.0, 2.0, 0.5, 3.0];
        let c0 = [1.0, -1.5, 0.25, 2.0];
        for radius in [0.1, 0.6, 1.0, 2.0, f64::INFINITY] {
            let mut d = Dsu::with_bounds(&w, &c0, radius);
            assert_eq!(d.energy(), 0.0);
            let m0 = d.mark();
            d.union(0, 1, true); // c0 = −c1
            d.union(1, 2, false); // c1 = c2
            d.union(2, 3, true); // c2 = −c3
            // signs relative to vertex 0: +, −, −, +
            let want = grid_min(&w, &c0, &[1.0, -1.0, -1.0, 1.0], radius);
            let got = d.energy();
            if want.is_finite() {
                assert!(
                    (got - want).abs() <= 1e-6 * want.max(1.0),
                    "{radius}: {got} vs {want}"
                );
                for (v, x) in d.solution().into_iter().enumerate() {
                    assert!(
                        (x - c0[v]).abs() <= radius + 1e-12,
                        "vertex {v} moved too far"
                    );
                }
            } else {
                assert_eq!(got, f64::INFINITY, "radius {radius}");
            }
            d.rollback(m0);
            assert_eq!(d.energy(), 0.0);
            assert_eq!(d.solution(), c0.to_vec());
        }
    }

    #[test]
    fn a_pinned_component_needs_zero_inside_its_interval() {
        let w = [1.0, 1.0];
        let c0 = [0.5, 0.7];
        // c0 = c1 and c0 = −c1: pinned at 0, which moves vertex 1 by 0.7.
        for (radius, feasible) in [(0.6, false), (0.8, true)] {
            let mut d = Dsu::with_bounds(&w, &c0, radius);
            d.union(0, 1, false);
            d.union(0, 1, true);
            assert_eq!(d.energy().is_finite(), feasible, "{radius}");
            if feasible {
                assert!((d.energy() - (0.25 + 0.49)).abs() < 1e-12);
            }
        }
    }
}
