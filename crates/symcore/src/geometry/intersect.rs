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
fn segments_intersect(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> bool {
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
///
/// # Examples
/// ```
/// use glam::DVec2;
/// use symcore::{Shape, self_intersections};
/// // A bow tie: edges 0 and 2 cross in the middle.
/// let bow = Shape::polygon(vec![DVec2::ZERO, DVec2::new(2.0, 2.0), DVec2::new(2.0, 0.0), DVec2::new(0.0, 2.0)]);
/// let c = self_intersections(&bow);
/// assert_eq!(c.iter().map(|c| (c.a, c.b)).collect::<Vec<_>>(), vec![(0, 2)]);
/// let square = Shape::polygon(vec![DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y]);
/// assert!(self_intersections(&square).is_empty());
/// ```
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
    use rand::rngs::SmallRng;
    use rand::{Rng, SeedableRng};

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

    /// The documented rule, pair by pair over all O(n²) pairs: edges that share no
    /// vertex are reported when they touch; edges sharing one vertex only when they
    /// overlap along a segment of positive length; the two edges of a 2-vertex ring never.
    fn brute_pairs(shape: &Shape) -> Vec<Crossing> {
        let edges: Vec<_> = shape.edges().collect();
        let mut out = Vec::new();
        for i in 0..edges.len() {
            for j in i + 1..edges.len() {
                let (e, f) = (&edges[i], &edges[j]);
                let shared = [e.start, e.end]
                    .iter()
                    .filter(|v| **v == f.start || **v == f.end)
                    .count();
                let hit = match shared {
                    0 => segments_intersect(e.a, e.b, f.a, f.b),
                    1 => {
                        let d = e.b - e.a;
                        let collinear =
                            orient(e.a, e.b, f.a) == 0.0 && orient(e.a, e.b, f.b) == 0.0;
                        // Overlap of the projections onto e's direction.
                        let t = |p: DVec2| (p - e.a).dot(d);
                        let (f0, f1) = (t(f.a).min(t(f.b)), t(f.a).max(t(f.b)));
                        let lo = f0.max(0.0);
                        let hi = f1.min(d.dot(d));
                        collinear && d != DVec2::ZERO && hi > lo
                    }
                    _ => false,
                };
                if hit {
                    out.push(Crossing { a: i, b: j });
                }
            }
        }
        out
    }

    fn random_shape(rng: &mut SmallRng, grid: bool) -> Shape {
        let rings = rng.random_range(1..4);
        let mut out = Vec::new();
        for _ in 0..rings {
            let n = rng.random_range(2..14);
            let points = (0..n)
                .map(|_| {
                    if grid {
                        // A 5x5 grid: many collinear, touching and repeated points.
                        DVec2::new(rng.random_range(0..5) as f64, rng.random_range(0..5) as f64)
                    } else {
                        DVec2::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0))
                    }
                })
                .collect();
            out.push(if rng.random_bool(0.8) {
                Ring::closed(points)
            } else {
                Ring::open(points)
            });
        }
        Shape::new(out)
    }

    #[test]
    fn sweep_matches_brute_force_on_random_polygons() {
        let mut rng = SmallRng::seed_from_u64(7);
        for case in 0..3000 {
            let s = random_shape(&mut rng, case % 2 == 0);
            assert_eq!(
                self_intersections(&s),
                brute_pairs(&s),
                "case {case}: {s:?}"
            );
        }
        // Large inputs: a noisy star-shaped polygon (simple) and a random walk over 400
        // points in a square (thousands of crossings).
        let big: Vec<DVec2> = (0..1500)
            .map(|k| {
                let t = k as f64 * std::f64::consts::TAU / 1500.0;
                let r = rng.random_range(0.5..1.0);
                DVec2::new(r * t.cos(), r * t.sin())
            })
            .collect();
        let s = Shape::polygon(big);
        assert!(self_intersections(&s).is_empty());
        assert!(brute_pairs(&s).is_empty());
        let walk: Vec<DVec2> = (0..400)
            .map(|_| DVec2::new(rng.random_range(0.0..1.0), rng.random_range(0.0..1.0)))
            .collect();
        let s = Shape::polygon(walk);
        let sweep = self_intersections(&s);
        assert!(sweep.len() > 1000, "{}", sweep.len());
        assert_eq!(sweep, brute_pairs(&s));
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
