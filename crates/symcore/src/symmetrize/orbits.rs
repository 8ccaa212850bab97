//! Orbit hypotheses of one frame for a group `C_k` / `D_k`: which edge may be the image of
//! which under a generator, the vertex relations a selected hypothesis imposes, and what it
//! saves.
//!
//! In the solve frame (centre at the origin, the first mirror axis on Y, see
//! [`super::group`]) the binaries are *links*:
//! - **rotation links** `i → j`: edge `j` is `r·` edge `i`. Rotations keep the ring's
//!   direction, so `q_start(j) = r q_start(i)` and `q_end(j) = r q_end(i)`;
//! - **mirror links** `{i, j}` (`D_k` only, `i ≤ j`): edge `j` is `s·` edge `i` reversed
//!   (reflections reverse the direction): `q_end(j) = s q_start(i)`, `q_start(j) = s
//!   q_end(i)`; `i = j` is an edge that the mirror maps onto itself (it crosses the axis).
//!
//! The generators `r` and `s` generate the group, so chains of links give every element's
//! relation. Each edge has one slot per link kind and direction (rotation out, rotation in,
//! mirror) and every selected link uses its slots: each edge is the image of at most one edge
//! and has at most one image under each generator, which generalises the paper's "each edge
//! in at most one pair".
//!
//! **Proximity.** A link is a candidate when the generator maps both endpoints of edge `i`
//! within half the longer of the two edges of the endpoints of `j` they must match. The paper's
//! mirror test (opposite sides, y-intervals within half the longer edge) is about the same
//! for one axis; the endpoint form applies to rotations too and needs no side test.
//!
//! **Savings.** A selected link lowers the objective by the part of an edge's description it
//! makes redundant, in units of λ: under `C_k` a complete orbit of `k` edges is described by
//! one of them, so each of its `k` rotation links saves `λ (k − 1)/k`; under `D_k` an orbit
//! of `2k` edges has `2k` rotation links and `k` mirror links, saving `λ (k − 1)/(2k)` and
//! `λ` each (a self-mapped edge's mirror link `λ/2`), `λ (2k − 1)` in all. For `D1` this is
//! the paper's unbiased count: `λ` per pair.

use super::group::{Algebra, Element, PlanarGroup};
use super::hypotheses::RingLayout;
use glam::DVec2;

/// A link is a candidate when its endpoints land within this many times the longer edge's
/// length of the endpoints they must match.
const PROXIMITY: f64 = 0.5;

/// Which generator a link uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum LinkKind {
    /// `r`.
    Rotation,
    /// `s`.
    Mirror,
}

/// One candidate link.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Link {
    /// Rotation or mirror.
    pub(crate) kind: LinkKind,
    /// `[i, j]`: `j` is the image of `i`.
    pub(crate) edges: [usize; 2],
    /// Its vertex relations `(a, b)`: `q_b = g q_a` (`g` the generator); one for a
    /// self-mapped edge.
    pub(crate) relations: [(usize, usize); 2],
    /// How many of `relations` are used (1 or 2).
    pub(crate) n_relations: usize,
    /// Its slots (`3·edge + {0: rotation out, 1: rotation in, 2: mirror}`).
    pub(crate) slots: [usize; 2],
    /// How many of `slots` are used (1 or 2).
    pub(crate) n_slots: usize,
    /// What selecting it saves.
    pub(crate) saving: f64,
}

impl Link {
    /// The generator it uses.
    pub(crate) fn element(&self, alg: &Algebra) -> Element {
        match self.kind {
            LinkKind::Rotation => alg.r(),
            LinkKind::Mirror => alg.s(),
        }
    }

    /// Its relations.
    pub(crate) fn relations(&self) -> &[(usize, usize)] {
        &self.relations[..self.n_relations]
    }

    /// Its slots.
    pub(crate) fn slots(&self) -> &[usize] {
        &self.slots[..self.n_slots]
    }
}

/// The problem of one frame: minimise `Σ w |q − p|² − Σ_selected saving` over the links.
#[derive(Clone, Debug)]
pub(crate) struct OrbitProblem {
    /// The group.
    pub(crate) group: PlanarGroup,
    /// Its arithmetic.
    pub(crate) alg: Algebra,
    /// Frame positions of the vertices (global ids).
    pub(crate) p: Vec<DVec2>,
    /// Vertex weights `w = exp(π − γ)`.
    pub(crate) w: Vec<f64>,
    /// `(start, end)` per global edge.
    pub(crate) edge_vertices: Vec<(usize, usize)>,
    /// The candidate links.
    pub(crate) links: Vec<Link>,
    /// λ.
    pub(crate) lambda: f64,
    /// How far a vertex may move in frame units (`+∞`: unbounded).
    pub(crate) move_bound: f64,
}

impl OrbitProblem {
    /// Number of vertices.
    pub(crate) fn vertex_count(&self) -> usize {
        self.p.len()
    }

    /// Number of edges.
    pub(crate) fn edge_count(&self) -> usize {
        self.edge_vertices.len()
    }

    /// Slots: three per edge.
    pub(crate) fn slot_count(&self) -> usize {
        3 * self.edge_count()
    }

    /// The largest possible saving: every edge fully explained.
    pub(crate) fn full_saving(&self) -> f64 {
        let n = self.edge_count() as f64;
        let order = self.group.order() as f64;
        self.lambda * n * (order - 1.0) / order
    }
}

/// Builds the links of `group` in the frame whose vertex positions are `pts`.
pub(crate) fn build_orbit_problem(
    group: PlanarGroup,
    layout: &RingLayout,
    pts: &[DVec2],
    lambda: f64,
    move_bound: f64,
) -> OrbitProblem {
    let alg = Algebra::new(group.k());
    let edge_vertices = layout.edges();
    let w = layout.weights(pts);
    let get = |v: usize| pts.get(v).copied().unwrap_or(DVec2::ZERO);
    let len: Vec<f64> = edge_vertices
        .iter()
        .map(|&(s, t)| (get(t) - get(s)).length())
        .collect();
    let k = group.k() as f64;
    let (rot_saving, mir_saving) = match group {
        PlanarGroup::Cyclic(_) => (lambda * (k - 1.0) / k, 0.0),
        PlanarGroup::Dihedral(_) => (lambda * (k - 1.0) / (2.0 * k), lambda),
    };
    let mut links = Vec::new();
    let close = |a: DVec2, b: DVec2, tol: f64| (a - b).length() <= tol;
    if group.k() >= 2 {
        let r = alg.r();
        for (i, &(si, ti)) in edge_vertices.iter().enumerate() {
            let (a, b) = (alg.apply(r, get(si)), alg.apply(r, get(ti)));
            for (j, &(sj, tj)) in edge_vertices.iter().enumerate() {
                let tol = PROXIMITY * len[i].max(len[j]);
                if i != j && close(a, get(sj), tol) && close(b, get(tj), tol) {
                    links.push(Link {
                        kind: LinkKind::Rotation,
                        edges: [i, j],
                        relations: [(si, sj), (ti, tj)],
                        n_relations: 2,
                        slots: [3 * i, 3 * j + 1],
                        n_slots: 2,
                        saving: rot_saving,
                    });
                }
            }
        }
    }
    if group.has_mirrors() {
        let s = alg.s();
        for (i, &(si, ti)) in edge_vertices.iter().enumerate() {
            let (a, b) = (alg.apply(s, get(si)), alg.apply(s, get(ti)));
            for (j, &(sj, tj)) in edge_vertices.iter().enumerate().skip(i) {
                let tol = PROXIMITY * len[i].max(len[j]);
                if !(close(a, get(tj), tol) && close(b, get(sj), tol)) {
                    continue;
                }
                links.push(if i == j {
                    Link {
                        kind: LinkKind::Mirror,
                        edges: [i, i],
                        relations: [(si, ti), (si, ti)],
                        n_relations: 1,
                        slots: [3 * i + 2, 3 * i + 2],
                        n_slots: 1,
                        saving: 0.5 * mir_saving,
                    }
                } else {
                    Link {
                        kind: LinkKind::Mirror,
                        edges: [i, j],
                        relations: [(si, tj), (ti, sj)],
                        n_relations: 2,
                        slots: [3 * i + 2, 3 * j + 2],
                        n_slots: 2,
                        saving: mir_saving,
                    }
                });
            }
        }
    }
    OrbitProblem {
        group,
        alg,
        p: pts.to_vec(),
        w,
        edge_vertices,
        links,
        lambda,
        move_bound,
    }
}
