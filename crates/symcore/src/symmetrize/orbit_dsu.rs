//! Union-find over vertices labelled by group elements, with closed-form component energies
//! and an undo log: the exact energy of any fixed selection of orbit relations.
//!
//! A relation `q_b = h·q_a` (frame positions, `h` in `C_k` / `D_k`) joins two components.
//! Every vertex stores `q_v = g_v·q_root`; a component keeps `W = Σ w`, `S = Σ w g_v⁻¹ p_v`
//! and `Q = Σ w |p_v|²` (`p` the input frame positions), and its *stabiliser*: the elements
//! `t` with `q_root = t·q_root` forced by relations that close a cycle. With `u = g⁻¹ p` the
//! energy `Σ w |g_v q − p_v|² = Σ w |q − u_v|²` (the elements are orthogonal), so the
//! optimum is the weighted mean `S/W` projected onto the fixed set of the stabiliser:
//! - trivial stabiliser: `q = S/W`, energy `Q − |S|²/W`;
//! - one reflection (mirror line through the centre with unit direction `d`): `q = d (S·d)/W`,
//!   energy `Q − (S·d)²/W` (the vertex lies on that mirror);
//! - a rotation, or two different reflections: `q = 0`, energy `Q` (pinned to the centre).

use super::group::{Algebra, Element};
use glam::DVec2;

/// The fixed set a component's stabiliser leaves.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Stabiliser {
    /// Only the identity: the component moves freely.
    Free,
    /// One reflection: the root lies on its mirror line.
    Line(Element),
    /// A rotation or two reflections: the root is the centre.
    Point,
}

/// Sums of one component (kept at its root).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Component {
    /// `Σ w`.
    pub(crate) w: f64,
    /// `Σ w g⁻¹ p` (in the root's frame).
    pub(crate) s: DVec2,
    /// `Σ w |p|²`.
    pub(crate) q: f64,
    /// Its stabiliser.
    pub(crate) stab: Stabiliser,
}

impl Component {
    /// The projection of the weighted mean onto the stabiliser's fixed set (the root's
    /// optimal position).
    pub(crate) fn position(&self, alg: &Algebra) -> DVec2 {
        match self.stab {
            Stabiliser::Free => self.s / self.w,
            Stabiliser::Line(m) => {
                let d = alg.mirror_direction(m);
                d * (self.s.dot(d) / self.w)
            }
            Stabiliser::Point => DVec2::ZERO,
        }
    }

    /// The least energy of the component.
    pub(crate) fn energy(&self, alg: &Algebra) -> f64 {
        let e = match self.stab {
            Stabiliser::Free => self.q - self.s.length_squared() / self.w,
            Stabiliser::Line(m) => {
                let d = alg.mirror_direction(m);
                self.q - self.s.dot(d).powi(2) / self.w
            }
            Stabiliser::Point => self.q,
        };
        e.max(0.0)
    }

    /// The stabiliser after adding the element `t`.
    fn with(&self, t: Element) -> Stabiliser {
        if t == Element::IDENTITY {
            return self.stab;
        }
        if !t.mirror {
            return Stabiliser::Point;
        }
        match self.stab {
            Stabiliser::Free => Stabiliser::Line(t),
            Stabiliser::Line(m) if m == t => self.stab,
            _ => Stabiliser::Point,
        }
    }
}

#[derive(Clone, Copy, Debug)]
enum Undo {
    /// `child` was attached under `root`, whose sums and size were `old`, `old_size`.
    Union {
        child: u32,
        root: u32,
        old: Component,
        old_size: u32,
        old_energy: f64,
    },
    /// `root`'s stabiliser grew; its sums were `old`.
    Stab {
        root: u32,
        old: Component,
        old_energy: f64,
    },
}

/// The union-find (see the module docs).
#[derive(Clone, Debug)]
pub(crate) struct OrbitDsu {
    pub(crate) alg: Algebra,
    parent: Vec<u32>,
    /// `q_v = rel[v] · q_parent(v)`.
    rel: Vec<Element>,
    size: Vec<u32>,
    comp: Vec<Component>,
    energy: f64,
    log: Vec<Undo>,
}

impl OrbitDsu {
    /// Singletons at positions `p` with weights `w`.
    pub(crate) fn new(alg: Algebra, w: &[f64], p: &[DVec2]) -> Self {
        let n = w.len().min(p.len());
        Self {
            alg,
            parent: (0..n as u32).collect(),
            rel: vec![Element::IDENTITY; n],
            size: vec![1; n],
            comp: (0..n)
                .map(|v| Component {
                    w: w[v],
                    s: w[v] * p[v],
                    q: w[v] * p[v].length_squared(),
                    stab: Stabiliser::Free,
                })
                .collect(),
            energy: 0.0,
            log: Vec::new(),
        }
    }

    /// `(root, g)` with `q_v = g · q_root`.
    pub(crate) fn find(&self, v: usize) -> (usize, Element) {
        let mut g = Element::IDENTITY;
        let mut v = v;
        while self.parent[v] as usize != v {
            g = self.alg.compose(g, self.rel[v]);
            v = self.parent[v] as usize;
        }
        (v, g)
    }

    /// The sums of `root`'s component.
    pub(crate) fn component(&self, root: usize) -> &Component {
        &self.comp[root]
    }

    /// Whether `v`'s component is a free singleton (its vertex stays where it is).
    pub(crate) fn untouched(&self, v: usize) -> bool {
        let (r, _) = self.find(v);
        self.size[r] == 1 && self.comp[r].stab == Stabiliser::Free
    }

    /// Total energy of all components.
    pub(crate) fn energy(&self) -> f64 {
        self.energy.max(0.0)
    }

    /// The element `t` with `q_root(b) = t · q_root(a)` that `q_b = h · q_a` imposes, and the
    /// two roots.
    pub(crate) fn relation(&self, a: usize, b: usize, h: Element) -> (usize, usize, Element) {
        let (ra, ga) = self.find(a);
        let (rb, gb) = self.find(b);
        let alg = &self.alg;
        let t = alg.compose(alg.inverse(gb), alg.compose(h, ga));
        (ra, rb, t)
    }

    /// Imposes `q_b = h · q_a`.
    pub(crate) fn relate(&mut self, a: usize, b: usize, h: Element) {
        let (ra, rb, t) = self.relation(a, b, h);
        let old_energy = self.energy;
        if ra == rb {
            let old = self.comp[ra];
            let stab = old.with(t);
            if stab != old.stab {
                let e0 = old.energy(&self.alg);
                self.comp[ra].stab = stab;
                self.energy += self.comp[ra].energy(&self.alg) - e0;
                self.log.push(Undo::Stab {
                    root: ra as u32,
                    old,
                    old_energy,
                });
            }
            return;
        }
        // Attach the smaller tree: q_child = t_child · q_root.
        let (root, child, t_child) = if self.size[ra] >= self.size[rb] {
            (ra, rb, t)
        } else {
            (rb, ra, self.alg.inverse(t))
        };
        let old = self.comp[root];
        let c = self.comp[child];
        let alg = &self.alg;
        let e0 = old.energy(alg) + c.energy(alg);
        // A member of `child` with u in the child's frame has t⁻¹ u in the root's; a
        // stabiliser element σ of the child becomes t⁻¹ σ t.
        let mut merged = Component {
            w: old.w + c.w,
            s: old.s + alg.apply_inverse(t_child, c.s),
            q: old.q + c.q,
            stab: old.stab,
        };
        merged.stab = match c.stab {
            Stabiliser::Free => merged.stab,
            Stabiliser::Point => Stabiliser::Point,
            Stabiliser::Line(m) => {
                let conj = alg.compose(alg.inverse(t_child), alg.compose(m, t_child));
                merged.with(conj)
            }
        };
        let e1 = merged.energy(alg);
        self.comp[root] = merged;
        self.parent[child] = root as u32;
        self.rel[child] = t_child;
        let old_size = self.size[root];
        self.size[root] += self.size[child];
        self.energy += e1 - e0;
        self.log.push(Undo::Union {
            child: child as u32,
            root: root as u32,
            old,
            old_size,
            old_energy,
        });
    }

    /// The undo mark.
    pub(crate) fn mark(&self) -> usize {
        self.log.len()
    }

    /// Takes back every relation since `mark`.
    pub(crate) fn undo(&mut self, mark: usize) {
        while self.log.len() > mark {
            match self.log.pop() {
                Some(Undo::Union {
                    child,
                    root,
                    old,
                    old_size,
                    old_energy,
                }) => {
                    let (c, r) = (child as usize, root as usize);
                    self.parent[c] = child;
                    self.rel[c] = Element::IDENTITY;
                    self.comp[r] = old;
                    self.size[r] = old_size;
                    self.energy = old_energy;
                }
                Some(Undo::Stab {
                    root,
                    old,
                    old_energy,
                }) => {
                    self.comp[root as usize] = old;
                    self.energy = old_energy;
                }
                None => break,
            }
        }
    }

    /// The optimal frame position of every vertex: `g_v · q_root`; `bounded(root)` may
    /// replace a root's position (the displacement bound).
    pub(crate) fn positions(&self, root_position: impl Fn(usize) -> DVec2) -> Vec<DVec2> {
        (0..self.parent.len())
            .map(|v| {
                let (r, g) = self.find(v);
                self.alg.apply(g, root_position(r))
            })
            .collect()
    }

    /// The members of every non-singleton component, as `(root, [(vertex, g_v)])`, roots
    /// ascending.
    pub(crate) fn members(&self) -> Vec<(usize, Vec<(usize, Element)>)> {
        let mut by_root: Vec<Vec<(usize, Element)>> = vec![Vec::new(); self.parent.len()];
        for v in 0..self.parent.len() {
            let (r, g) = self.find(v);
            by_root[r].push((v, g));
        }
        by_root
            .into_iter()
            .enumerate()
            .filter(|(r, m)| m.len() > 1 || self.comp[*r].stab != Stabiliser::Free)
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::splitmix::SplitMix64;

    /// Energy of explicit positions.
    fn energy_of(w: &[f64], p: &[DVec2], q: &[DVec2]) -> f64 {
        (0..w.len())
            .map(|v| w[v] * (q[v] - p[v]).length_squared())
            .sum()
    }

    #[test]
    fn energies_are_those_of_the_positions_and_roll_back_exactly() {
        let mut rng = SplitMix64(7);
        for k in [2u32, 3, 4, 6] {
            let alg = Algebra::new(k);
            let n = 9;
            let p: Vec<DVec2> = (0..n)
                .map(|_| DVec2::new(rng.unit() * 4.0 - 2.0, rng.unit() * 4.0 - 2.0))
                .collect();
            let w: Vec<f64> = (0..n).map(|_| 0.5 + rng.unit()).collect();
            let mut d = OrbitDsu::new(alg.clone(), &w, &p);
            let elems = alg.elements(true);
            let mut marks = Vec::new();
            for step in 0..12 {
                let a = (rng.next_u64() % n as u64) as usize;
                let b = (rng.next_u64() % n as u64) as usize;
                let h = elems[(rng.next_u64() % elems.len() as u64) as usize];
                marks.push((d.mark(), d.energy()));
                d.relate(a, b, h);
                let q = d.positions(|r| d.component(r).position(&d.alg));
                // The positions satisfy the relation and have the reported energy.
                assert!(
                    (q[b] - alg.apply(h, q[a])).length() < 1e-9,
                    "k {k} step {step}"
                );
                let e = energy_of(&w, &p, &q);
                assert!(
                    (e - d.energy()).abs() < 1e-9 * (1.0 + e),
                    "k {k} {e} {}",
                    d.energy()
                );
            }
            while let Some((m, e)) = marks.pop() {
                d.undo(m);
                assert_eq!(d.energy(), e);
            }
            assert_eq!(d.energy(), 0.0);
        }
    }

    #[test]
    fn the_closed_form_is_the_least_energy_by_brute_force() {
        // Two vertices related by a rotation of C3 and a third pinned by a mirror: compare with
        // a grid search over the root positions.
        let alg = Algebra::new(3);
        let p = [
            DVec2::new(1.0, 0.2),
            DVec2::new(-0.4, 0.9),
            DVec2::new(0.3, -0.5),
        ];
        let w = [1.0, 2.0, 0.5];
        let mut d = OrbitDsu::new(alg.clone(), &w, &p);
        d.relate(0, 1, alg.r());
        d.relate(2, 2, alg.s());
        let mut best = f64::INFINITY;
        for i in -300..=300 {
            for j in -300..=300 {
                let q0 = DVec2::new(i as f64 / 200.0, j as f64 / 200.0);
                let q1 = alg.apply(alg.r(), q0);
                let e01 = w[0] * (q0 - p[0]).length_squared() + w[1] * (q1 - p[1]).length_squared();
                best = best.min(e01);
            }
        }
        let line: f64 = (-600..=600)
            .map(|i| {
                let q = DVec2::new(0.0, i as f64 / 400.0);
                w[2] * (q - p[2]).length_squared()
            })
            .fold(f64::INFINITY, f64::min);
        assert!(
            (d.energy() - (best + line)).abs() < 1e-3,
            "{} {}",
            d.energy(),
            best + line
        );
    }
}
