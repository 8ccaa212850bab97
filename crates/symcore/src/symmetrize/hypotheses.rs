//! Symmetry hypotheses: which edge pairs may be mirror images across the axis `x' = 0`,
//! which endpoints they match, and the vertex weights of the deformation energy.
//!
//! This is step 4–6 of `../shared/anchors/miqp/README.md`, in the solve frame (centred,
//! rotated so that the axis is `x' = 0`, optionally normalised; see [`super::frame`]).
//!
//! - **Candidates.** Edges `i < j` are rejected when both lie wholly on the same side
//!   (`side = +1` iff `x' > 0`), or when their y-intervals are apart by more than half the
//!   longer edge.
//! - **Patterns.** Both horizontal-ish (`|dy| < |dx|`): left of one ↔ right of the other;
//!   otherwise bottom ↔ bottom, top ↔ top. Ties go to the edge's start vertex
//!   (bottom/left = end vertex only if strictly lower/lefter), as the paper's code does.
//! - **Weights.** `w_v = exp(π − γ_v)` with γ_v the angle between the two ring neighbours;
//!   the two endpoints of an open polyline have no angle and get `w = 1`, the weight of a
//!   straight vertex (moving a free end costs like moving a point in the middle of a
//!   straight run).
//! - **H/V constraints** (optional, Eq. 11): an edge within `hv_deg` of the x axis gets
//!   `y_s = y_t`, within `hv_deg` of the y axis `x_s = x_t`.

use crate::geometry::vertex_angle;
use glam::DVec2;

/// One endpoint match `(a, b)`: `x_a + x_b = 0` and `y_a = y_b` (global vertex ids).
pub type Match = (usize, usize);

/// A candidate pair of edges and the two endpoint matches it imposes when selected.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PairCandidate {
    /// Global edge ids, `edges[0] < edges[1]`.
    pub edges: [usize; 2],
    /// The two endpoint matches.
    pub matches: [Match; 2],
}

/// The symmetrization problem at one axis, in the solve frame.
///
/// Objective (Eq. 8): `Σ_v w_v ((x_v − x0_v)² + (y_v − y0_v)²) + λ · Σ_p (1 − z_p)`.
#[derive(Clone, Debug)]
pub struct Problem {
    /// Frame x coordinate of every vertex (global vertex ids).
    pub x0: Vec<f64>,
    /// Frame y coordinate of every vertex.
    pub y0: Vec<f64>,
    /// Vertex weights `w_v`.
    pub w: Vec<f64>,
    /// Endpoints `(start, end)` of every global edge.
    pub edge_vertices: Vec<(usize, usize)>,
    /// The candidate pairs.
    pub candidates: Vec<PairCandidate>,
    /// The tolerance weight λ.
    pub lambda: f64,
    /// Always-on constraints `x_s = x_t` (near-vertical edges, H/V option).
    pub hv_x: Vec<(usize, usize)>,
    /// Always-on constraints `y_s = y_t` (near-horizontal edges, H/V option).
    pub hv_y: Vec<(usize, usize)>,
    /// How far each frame coordinate of a vertex may move (`+∞`: unbounded): the
    /// displacement bound `max_move / √2` in frame units, so that a vertex moves by at most
    /// `max_move` in the plane.
    pub coord_bound: f64,
}

impl Problem {
    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.x0.len()
    }

    /// Number of edges.
    pub fn edge_count(&self) -> usize {
        self.edge_vertices.len()
    }

    /// PairCandidate ids per edge (each list ascending).
    pub fn edge_candidates(&self) -> Vec<Vec<usize>> {
        let mut out = vec![Vec::new(); self.edge_count()];
        for (p, c) in self.candidates.iter().enumerate() {
            for e in c.edges {
                if let Some(list) = out.get_mut(e) {
                    list.push(p);
                }
            }
        }
        out
    }
}

/// Ring structure needed to build a [`Problem`]: per ring, its global vertex offset, length
/// and whether it is closed.
#[derive(Clone, Debug)]
pub struct RingLayout {
    /// `(first global vertex id, vertex count, closed)` per ring.
    pub rings: Vec<(usize, usize, bool)>,
}

impl RingLayout {
    /// The layout of a shape.
    pub fn of(shape: &crate::shape::Shape) -> Self {
        let mut off = 0;
        let rings = shape
            .rings
            .iter()
            .map(|r| {
                let e = (off, r.len(), r.closed);
                off += r.len();
                e
            })
            .collect();
        Self { rings }
    }

    /// Global edges `(start, end)` in global edge order (see [`crate::Shape`]).
    pub fn edges(&self) -> Vec<(usize, usize)> {
        let mut out = Vec::new();
        for &(off, n, closed) in &self.rings {
            let m = match (closed, n) {
                (_, 0 | 1) => 0,
                (true, _) => n,
                (false, _) => n - 1,
            };
            for k in 0..m {
                out.push((off + k, off + (k + 1) % n));
            }
        }
        out
    }

    /// Vertex weights `w_v = exp(π − γ_v)` from frame positions `pts` (open ends: 1).
    pub fn weights(&self, pts: &[DVec2]) -> Vec<f64> {
        let mut w = vec![1.0; pts.len()];
        for &(off, n, closed) in &self.rings {
            for j in 0..n {
                let (prev, next) = if closed {
                    if n < 3 {
                        continue;
                    }
                    ((j + n - 1) % n, (j + 1) % n)
                } else {
                    if j == 0 || j + 1 >= n {
                        continue;
                    }
                    (j - 1, j + 1)
                };
                let (Some(&a), Some(&v), Some(&b)) =
                    (pts.get(off + prev), pts.get(off + j), pts.get(off + next))
                else {
                    continue;
                };
                if let Some(slot) = w.get_mut(off + j) {
                    *slot = (std::f64::consts::PI - vertex_angle(a, v, b)).exp();
                }
            }
        }
        w
    }
}

/// Builds the candidate pairs and the problem from frame positions.
///
/// `hv_deg = Some(t)` adds the H/V constraints for edges within `t` degrees of an axis.
pub fn build_problem(
    layout: &RingLayout,
    pts: &[DVec2],
    lambda: f64,
    hv_deg: Option<f64>,
) -> Problem {
    let edge_vertices = layout.edges();
    let w = layout.weights(pts);
    let get = |v: usize| pts.get(v).copied().unwrap_or(DVec2::ZERO);
    struct EdgeInfo {
        side: i8, // +1 / −1 when both endpoints on one side, 0 when it straddles
        ymin: f64,
        ymax: f64,
        len: f64,
        horizontal: bool,
        bottom_top: (usize, usize),
        left_right: (usize, usize),
    }
    let side = |p: DVec2| if p.x > 0.0 { 1i8 } else { -1i8 };
    let info: Vec<EdgeInfo> = edge_vertices
        .iter()
        .map(|&(s, t)| {
            let (a, b) = (get(s), get(t));
            let d = b - a;
            let (sa, sb) = (side(a), side(b));
            EdgeInfo {
                side: if sa == sb { sa } else { 0 },
                ymin: a.y.min(b.y),
                ymax: a.y.max(b.y),
                len: d.length(),
                horizontal: d.y.abs() < d.x.abs(),
                // Ties go to the start vertex (the paper's code stores edge k as (v_{k+1}, v_k)).
                bottom_top: if b.y < a.y { (t, s) } else { (s, t) },
                left_right: if b.x < a.x { (t, s) } else { (s, t) },
            }
        })
        .collect();
    let mut candidates = Vec::new();
    for (i, ei) in info.iter().enumerate() {
        for (j, ej) in info.iter().enumerate().skip(i + 1) {
            if ei.side != 0 && ei.side == ej.side {
                continue;
            }
            let overlap = ei.ymax.min(ej.ymax) - ei.ymin.max(ej.ymin);
            if overlap < -0.5 * ei.len.max(ej.len) {
                continue;
            }
            let matches = if ei.horizontal && ej.horizontal {
                [
                    (ei.left_right.0, ej.left_right.1),
                    (ei.left_right.1, ej.left_right.0),
                ]
            } else {
                [
                    (ei.bottom_top.0, ej.bottom_top.0),
                    (ei.bottom_top.1, ej.bottom_top.1),
                ]
            };
            candidates.push(PairCandidate {
                edges: [i, j],
                matches,
            });
        }
    }
    let (mut hv_x, mut hv_y) = (Vec::new(), Vec::new());
    if let Some(t) = hv_deg {
        let tan = t.to_radians().tan();
        for &(s, e) in &edge_vertices {
            let d = get(e) - get(s);
            if d.y.abs() <= tan * d.x.abs() {
                hv_y.push((s, e));
            } else if d.x.abs() <= tan * d.y.abs() {
                hv_x.push((s, e));
            }
        }
    }
    Problem {
        x0: pts.iter().map(|p| p.x).collect(),
        y0: pts.iter().map(|p| p.y).collect(),
        w,
        edge_vertices,
        candidates,
        lambda,
        hv_x,
        hv_y,
        coord_bound: f64::INFINITY,
    }
}
