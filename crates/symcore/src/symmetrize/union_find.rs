//! Union-find with parity, per-component energy sums and an undo log: the closed-form
//! solution of one coordinate of the symmetrization QP with a fixed set of constraints
//! `c_a = ±c_b` (see [`super::relaxation`]).

/// One entry of the undo log of a [`Dsu`].
#[derive(Clone, Copy, Debug)]
enum Undo {
    Merge {
        child: u32,
        parent: u32,
        old: Agg,
        energy: f64,
    },
    Conflict {
        root: u32,
        energy: f64,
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
}

impl Agg {
    fn cost(&self) -> f64 {
        if self.conflict {
            self.ss
        } else if self.w > 0.0 {
            (self.ss - self.s * self.s / self.w).max(0.0)
        } else {
            0.0
        }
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
    energy: f64,
}

impl Dsu {
    /// Singletons with weights `w` and rest coordinates `c0` (zero energy).
    pub(crate) fn new(w: &[f64], c0: &[f64]) -> Self {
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
                })
                .collect(),
            log: Vec::new(),
            energy: 0.0,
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

    /// `(Σw, mean position t = Σ w s c0 / Σ w, conflict)` of the component rooted at `r`.
    pub(crate) fn root_info(&self, r: usize) -> (f64, f64, bool) {
        match self.agg.get(r) {
            Some(a) if a.w > 0.0 => (a.w, a.s / a.w, a.conflict),
            Some(a) => (0.0, 0.0, a.conflict),
            None => (0.0, 0.0, false),
        }
    }

    /// Total energy `Σ` of the component costs.
    pub(crate) fn energy(&self) -> f64 {
        self.energy
    }

    /// Current log length, to [`Dsu::rollback`] to.
    pub(crate) fn mark(&self) -> usize {
        self.log.len()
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
                });
                self.energy -= self.agg[ra].cost();
                self.agg[ra].conflict = true;
                self.energy += self.agg[ra].cost();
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
        });
        self.energy -= old.cost() + child.cost();
        let sign = if rel { -1.0 } else { 1.0 };
        let merged = Agg {
            w: old.w + child.w,
            s: old.s + sign * child.s,
            ss: old.ss + child.ss,
            size: old.size + child.size,
            conflict: old.conflict || child.conflict,
        };
        self.agg[ra] = merged;
        self.parent[rb] = ra as u32;
        self.odd[rb] = rel;
        self.energy += merged.cost();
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
                }) => {
                    self.agg[parent as usize] = old;
                    self.parent[child as usize] = child;
                    self.odd[child as usize] = false;
                    self.energy = energy;
                }
                Some(Undo::Conflict { root, energy }) => {
                    self.agg[root as usize].conflict = false;
                    self.energy = energy;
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
                let a = self.agg[r];
                if a.conflict || a.w <= 0.0 {
                    0.0
                } else {
                    let t = a.s / a.w;
                    if p { -t } else { t }
                }
            })
            .collect()
    }
}
