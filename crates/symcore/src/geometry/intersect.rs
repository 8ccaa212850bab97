//! Self-intersection detection: which pairs of non-adjacent edges touch or cross.
//!
//! A sweep over the x-extents of the edges (sorted once) tests only pairs whose bounding
//! boxes overlap, so typical shapes cost O(n log n + candidate pairs) instead of O(n²).

use crate::shape::Shape;
use glam::DVec2;
use serde::{Deserialize, Serialize};

/// A pair of edges (global ids, `a < b`) that touch or cross although they are not
/// consecutive edges of one ring.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
pub struct Crossing {
    /// Smaller edge id.
    pub a: usize,
    /// Larger edge id.
    pub b: usize,
}

fn orient(a: DVec2, b: DVec2, c: DVec2) -> f64 {
    (b - a).perp_dot(c - a)
}

fn on_segment(a: DVec2, b: DVec2, p: DVec2) -> bool {
    p.x >= a.x.min(b.x) && p.x <= a.x.max(b.x) && p.y >= a.y.min(b.y) && p.y <= a.y.max(b.y)
}

/// Whether closed segments `ab` and `cd` share at least one point.
pub fn segments_intersect(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> bool {
    let (d1, d2) = (orient(c, d, a), orient(c, d, b));
    let (d3, d4) = (orient(a, b, c), orient(a, b, d));
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    (d1 == 0.0 && on_segment(c, d, a))
        || (d2 == 0.0 && on_segment(c, d, b))
        || (d3 == 0.0 && on_segment(a, b, c))
        || (d4 == 0.0 && on_segment(a, b, d))
}

/// All pairs of edges that intersect, except consecutive edges of a ring meeting only at
/// their shared vertex. Sorted by `(a, b)`.
///
/// Consecutive edges that overlap along a segment (a spike folding back) are reported.
pub fn self_intersections(shape: &Shape) -> Vec<Crossing> {
    let edges: Vec<_> = shape.edges().collect();
    let mut order: Vec<usize> = (0..edges.len()).collect();
    let min_x = |i: usize| edges[i].a.x.min(edges[i].b.x);
    order.sort_by(|&i, &j| min_x(i).total_cmp(&min_x(j)).then(i.cmp(&j)));
    let mut active: Vec<usize> = Vec::new();
    let mut out = Vec::new();
    for &i in &order {
        let e = &edges[i];
        let lo = min_x(i);
        active.retain(|&j| edges[j].a.x.max(edges[j].b.x) >= lo);
        let (ey0, ey1) = (e.a.y.min(e.b.y), e.a.y.max(e.b.y));
        for &j in &active {
            let f = &edges[j];
            if f.a.y.max(f.b.y) < ey0 || f.a.y.min(f.b.y) > ey1 {
                continue;
            }
            if !segments_intersect(e.a, e.b, f.a, f.b) {
                continue;
            }
            let shared = [e.start, e.end]
                .iter()
                .filter(|v| **v == f.start || **v == f.end)
                .count();
            if shared > 0 {
                // Adjacent edges: a crossing only if they overlap beyond the shared vertex
                // (collinear fold-back), or both ends are shared (a 2-vertex ring).
                let (p, q) = if e.start == f.start || e.start == f.end {
                    (e.a, e.b)
                } else {
                    (e.b, e.a)
                };
                let other = if f.a == p { f.b } else { f.a };
                let folds = orient(p, q, other) == 0.0 && (q - p).dot(other - p) > 0.0;
                if !folds || shared == 2 {
                    continue;
                }
            }
            out.push(Crossing {
                a: i.min(j),
                b: i.max(j),
            });
        }
        active.push(i);
    }
    out.sort();
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shape::{Ring, Shape};

    fn brute(shape: &Shape) -> usize {
        let edges: Vec<_> = shape.edges().collect();
        let mut n = 0;
        for i in 0..edges.len() {
            for j in i + 1..edges.len() {
                let (e, f) = (&edges[i], &edges[j]);
                let adjacent =
                    e.start == f.start || e.start == f.end || e.end == f.start || e.end == f.end;
                if !adjacent && segments_intersect(e.a, e.b, f.a, f.b) {
                    n += 1;
                }
            }
        }
        n
    }

    #[test]
    fn bowtie_has_one_crossing() {
        let s = Shape::polygon(vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(1.0, 0.0),
            DVec2::new(0.0, 1.0),
        ]);
        assert_eq!(self_intersections(&s), vec![Crossing { a: 0, b: 2 }]);
    }

    #[test]
    fn simple_polygon_has_none_and_sweep_matches_brute_force() {
        let star: Vec<DVec2> = (0..5)
            .map(|k| {
                let t = k as f64 * 4.0 * std::f64::consts::PI / 5.0;
                DVec2::new(t.cos(), t.sin())
            })
            .collect();
        let s = Shape::polygon(star);
        assert_eq!(self_intersections(&s).len(), brute(&s));
        assert_eq!(brute(&s), 5);
        let sq = Shape::new(vec![Ring::closed(vec![
            DVec2::ZERO,
            DVec2::X,
            DVec2::ONE,
            DVec2::Y,
        ])]);
        assert!(self_intersections(&sq).is_empty());
    }
}
