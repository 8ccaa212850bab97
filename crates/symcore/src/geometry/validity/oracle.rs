//! The test oracle: the validity rules by brute force over all pairs of edges, in exact
//! rational arithmetic (`num-rational` big rationals), sharing no code with the module's
//! predicates, sweep or classification. Where the module uses orientation signs, this
//! solves for the intersection parameters (Cramer's rule) and projects collinear edges
//! onto a parameter line; adjacency is found by walking the ring; point-in-ring by the
//! ray's intersection abscissa. Slow (O(n²) big-rational work) and simple on purpose.

use super::ViolationKind;
use crate::shape::Shape;
use glam::DVec2;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};

type Q = BigRational;

fn q(x: f64) -> Q {
    Q::from_float(x).expect("the oracle takes finite input")
}

#[derive(Clone)]
struct P {
    x: Q,
    y: Q,
}

fn p(v: DVec2) -> P {
    P {
        x: q(v.x),
        y: q(v.y),
    }
}

fn sub(a: &P, b: &P) -> P {
    P {
        x: &a.x - &b.x,
        y: &a.y - &b.y,
    }
}

fn cross(a: &P, b: &P) -> Q {
    &a.x * &b.y - &a.y * &b.x
}

fn dot(a: &P, b: &P) -> Q {
    &a.x * &b.x + &a.y * &b.y
}

/// A violation as the oracle states it: kind, edges, vertices (all ascending).
pub(super) type Found = (ViolationKind, Vec<usize>, Vec<usize>);

struct E {
    id: usize,
    ring: usize,
    local: usize,
    start: usize,
    end: usize,
    a: DVec2,
    b: DVec2,
}

/// Whether, walking ring `r` forward from local vertex `from` to `to`, every vertex is at
/// the position of `from` (only zero-length edges in between).
fn zero_chain(shape: &Shape, r: usize, from: usize, to: usize) -> bool {
    let ring = &shape.rings[r];
    let n = ring.points.len();
    if !ring.closed && to < from {
        return false;
    }
    let mut k = from;
    loop {
        if ring.points[k] != ring.points[from] {
            return false;
        }
        if k == to {
            return true;
        }
        k = (k + 1) % n;
    }
}

/// (adjacent at one vertex, adjacent at both ends).
fn adjacent(shape: &Shape, e: &E, f: &E) -> (bool, bool) {
    if e.ring != f.ring {
        return (false, false);
    }
    let n = shape.rings[e.ring].points.len();
    let (e_end, f_end) = ((e.local + 1) % n, (f.local + 1) % n);
    let ef = zero_chain(shape, e.ring, e_end, f.local);
    let fe = zero_chain(shape, e.ring, f_end, e.local);
    (ef || fe, ef && fe)
}

/// Whether point `v` lies on the closed segment `c d`.
fn on_segment(v: &P, c: &P, d: &P) -> bool {
    let s = sub(d, c);
    let w = sub(v, c);
    if !cross(&w, &s).is_zero() {
        return false;
    }
    let t = dot(&w, &s);
    !t.is_negative() && t <= dot(&s, &s)
}

/// All violations of the edge-pair and ring kinds (finite input), and the nesting when
/// there are none.
pub(super) fn brute(shape: &Shape) -> (Vec<Found>, Option<Vec<Option<usize>>>) {
    let edges: Vec<E> = shape
        .edges()
        .map(|e| E {
            id: e.id,
            ring: e.ring,
            local: e.local,
            start: e.start,
            end: e.end,
            a: e.a,
            b: e.b,
        })
        .filter(|e| e.a != e.b)
        .collect();
    let mut out = Vec::new();
    for (i, e) in edges.iter().enumerate() {
        for f in &edges[i + 1..] {
            if let Some(kind) = pair_kind(shape, e, f) {
                let (a, b, c, d) = (p(e.a), p(e.b), p(f.a), p(f.b));
                let mut vs = Vec::new();
                if !matches!(kind, ViolationKind::Crossing) {
                    for (v, id) in [(&a, e.start), (&b, e.end)] {
                        if on_segment(v, &c, &d) {
                            vs.push(id);
                        }
                    }
                    for (v, id) in [(&c, f.start), (&d, f.end)] {
                        if on_segment(v, &a, &b) {
                            vs.push(id);
                        }
                    }
                }
                vs.sort_unstable();
                vs.dedup();
                out.push((kind, vec![e.id, f.id], vs));
            }
        }
    }
    let mut edge_base = 0;
    for ring in &shape.rings {
        let count = ring.edge_count();
        if ring.closed && degenerate(&ring.points) {
            out.push((
                ViolationKind::DegenerateRing,
                (edge_base..edge_base + count).collect(),
                Vec::new(),
            ));
        }
        edge_base += count;
    }
    out.sort();
    let nesting = out.is_empty().then(|| nesting(shape));
    (out, nesting)
}

/// Number of pairs of non-zero edges that share a point.
pub(super) fn meeting_pairs(shape: &Shape) -> usize {
    let segs: Vec<(P, P)> = shape
        .edges()
        .filter(|e| e.a != e.b)
        .map(|e| (p(e.a), p(e.b)))
        .collect();
    let mut n = 0;
    for i in 0..segs.len() {
        for j in i + 1..segs.len() {
            if meet(&segs[i], &segs[j]).is_some() {
                n += 1;
            }
        }
    }
    n
}

/// How two closed segments meet: `Some((t, u, overlap))` with the parameters of one common
/// point (`overlap` when they share a segment of positive length), `None` if disjoint.
fn meet(e: &(P, P), f: &(P, P)) -> Option<(Q, Q, bool)> {
    let (a, b) = e;
    let (c, d) = f;
    let r = sub(b, a);
    let s = sub(d, c);
    let qa = sub(c, a);
    let den = cross(&r, &s);
    if !den.is_zero() {
        let t = cross(&qa, &s) / &den;
        let u = cross(&qa, &r) / &den;
        let unit = |x: &Q| !x.is_negative() && *x <= Q::one();
        return (unit(&t) && unit(&u)).then_some((t, u, false));
    }
    if !cross(&qa, &r).is_zero() {
        return None; // parallel lines
    }
    let rr = dot(&r, &r);
    let t0 = dot(&qa, &r) / &rr;
    let t1 = dot(&sub(d, a), &r) / &rr;
    let (lo, hi) = if t0 < t1 { (t0, t1) } else { (t1, t0) };
    let lo = if lo.is_negative() { Q::zero() } else { lo };
    let hi = if hi > Q::one() { Q::one() } else { hi };
    if lo > hi {
        return None;
    }
    let overlap = lo < hi;
    Some((lo, Q::zero(), overlap))
}

fn pair_kind(shape: &Shape, e: &E, f: &E) -> Option<ViolationKind> {
    let (one, both) = adjacent(shape, e, f);
    if both {
        return None;
    }
    let (t, u, overlap) = meet(&(p(e.a), p(e.b)), &(p(f.a), p(f.b)))?;
    let collinear = cross(&sub(&p(e.b), &p(e.a)), &sub(&p(f.b), &p(f.a))).is_zero();
    if collinear {
        return match (overlap, one) {
            (true, true) => Some(ViolationKind::Spike),
            (true, false) => Some(ViolationKind::Overlap),
            (false, true) => None,
            (false, false) => Some(ViolationKind::CoincidentVertices),
        };
    }
    let end = |x: &Q| x.is_zero() || x.is_one();
    match (end(&t), end(&u)) {
        (false, false) => Some(ViolationKind::Crossing),
        (true, true) if one => None,
        (true, true) => Some(ViolationKind::CoincidentVertices),
        _ => Some(ViolationKind::Touch),
    }
}

fn degenerate(points: &[DVec2]) -> bool {
    let mut distinct: Vec<DVec2> = Vec::new();
    for &v in points {
        if !distinct.contains(&v) {
            distinct.push(v);
        }
    }
    if distinct.len() < 3 {
        return true;
    }
    let (a, b) = (p(distinct[0]), p(distinct[1]));
    distinct[2..]
        .iter()
        .all(|&c| cross(&sub(&b, &a), &sub(&p(c), &a)).is_zero())
}

/// Whether `v` is inside the closed ring `pts` (not on it): the parity of the crossings of
/// the rightward ray, each at its exact abscissa.
fn inside(v: DVec2, pts: &[DVec2]) -> bool {
    let (vx, vy) = (q(v.x), q(v.y));
    let mut inside = false;
    for k in 0..pts.len() {
        let (u, w) = (pts[k], pts[(k + 1) % pts.len()]);
        if (u.y > v.y) != (w.y > v.y) {
            let (ux, uy, wx, wy) = (q(u.x), q(u.y), q(w.x), q(w.y));
            let x = &ux + (&vy - &uy) * (&wx - &ux) / (&wy - &uy);
            if vx < x {
                inside = !inside;
            }
        }
    }
    inside
}

/// Each closed ring's innermost container, by testing every ring against every other.
fn nesting(shape: &Shape) -> Vec<Option<usize>> {
    let usable = |r: usize| {
        let ring = &shape.rings[r];
        ring.closed && ring.points.windows(2).any(|w| w[0] != w[1])
    };
    let n = shape.rings.len();
    let containers: Vec<Vec<usize>> = (0..n)
        .map(|i| {
            if !usable(i) {
                return Vec::new();
            }
            (0..n)
                .filter(|&j| j != i && usable(j))
                .filter(|&j| inside(shape.rings[i].points[0], &shape.rings[j].points))
                .collect()
        })
        .collect();
    (0..n)
        .map(|i| {
            containers[i]
                .iter()
                .copied()
                .max_by_key(|&j| containers[j].len())
        })
        .collect()
}
