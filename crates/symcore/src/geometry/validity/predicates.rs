//! Exact geometric predicates on `f64` inputs: the sign of a polynomial in the input
//! coordinates, always the sign of its exact value.
//!
//! Each predicate runs in two stages. A floating-point filter decides when it can prove
//! the sign: for the degree-2 determinants (`orient`, `cross_dir`) the a-priori error
//! bound of Shewchuk's `orient2dfast` (*Adaptive Precision Floating-Point Arithmetic and
//! Fast Robust Geometric Predicates*, 1997), `|det| > (3 + 16ε)ε · (|l| + |r|)`, plus a tiny
//! absolute slack for underflow; for the higher-degree predicates on crossing points,
//! interval arithmetic rounded outwards by one ulp per operation. When the filter cannot
//! decide, the polynomial is evaluated exactly in [`Dyadic`] numbers. The filters only ever
//! say "undecided", never a wrong sign, so the answers are those of exact arithmetic for
//! every finite input (non-finite inputs are filtered out before any predicate runs).
//!
//! Points are vertices ([`Pt::V`]) or proper crossings of two segments ([`Pt::X`]), kept
//! symbolically as the four endpoints, so comparing crossings is exact too (degree up to 5).

use super::dyadic::Dyadic;
use glam::DVec2;
use std::cmp::Ordering;

/// Shewchuk's `ccwerrboundA = (3 + 16ε)ε`, `ε = 2⁻⁵³`.
const ERR_A: f64 = (3.0 + 16.0 * f64::EPSILON / 2.0) * (f64::EPSILON / 2.0);

/// Absolute slack for rounding in the subnormal range (each operation's absolute error
/// there is at most 2⁻¹⁰⁷⁵ ≈ 2.5e-324); results this small go to the exact stage.
const UNDERFLOW_SLACK: f64 = 1e-300;

/// The numbers a predicate's polynomial is evaluated in: intervals (filter) or exact.
trait Num: Clone {
    fn lift(x: f64) -> Self;
    fn add(&self, o: &Self) -> Self;
    fn sub(&self, o: &Self) -> Self;
    fn mul(&self, o: &Self) -> Self;
}

impl Num for Dyadic {
    fn lift(x: f64) -> Self {
        Dyadic::from_f64(x)
    }
    fn add(&self, o: &Self) -> Self {
        Dyadic::add(self, o)
    }
    fn sub(&self, o: &Self) -> Self {
        Dyadic::sub(self, o)
    }
    fn mul(&self, o: &Self) -> Self {
        Dyadic::mul(self, o)
    }
}

/// A closed interval `[lo, hi]` that contains the exact value.
#[derive(Clone, Copy, Debug)]
struct Iv {
    lo: f64,
    hi: f64,
}

fn next_up(x: f64) -> f64 {
    if x.is_nan() || x == f64::INFINITY {
        return x;
    }
    if x == 0.0 {
        return f64::from_bits(1);
    }
    let b = x.to_bits();
    f64::from_bits(if x > 0.0 { b + 1 } else { b - 1 })
}

fn next_down(x: f64) -> f64 {
    -next_up(-x)
}

impl Iv {
    /// The sign if the interval proves it.
    fn sign(&self) -> Option<Ordering> {
        if self.lo > 0.0 {
            Some(Ordering::Greater)
        } else if self.hi < 0.0 {
            Some(Ordering::Less)
        } else if self.lo == 0.0 && self.hi == 0.0 {
            Some(Ordering::Equal)
        } else {
            None // straddles zero, or NaN from an overflow
        }
    }
}

impl Num for Iv {
    fn lift(x: f64) -> Self {
        Iv { lo: x, hi: x }
    }
    // Round-to-nearest is within half an ulp of the exact result, so one ulp outwards is
    // always enough.
    fn add(&self, o: &Self) -> Self {
        Iv {
            lo: next_down(self.lo + o.lo),
            hi: next_up(self.hi + o.hi),
        }
    }
    fn sub(&self, o: &Self) -> Self {
        Iv {
            lo: next_down(self.lo - o.hi),
            hi: next_up(self.hi - o.lo),
        }
    }
    fn mul(&self, o: &Self) -> Self {
        let c = [
            self.lo * o.lo,
            self.lo * o.hi,
            self.hi * o.lo,
            self.hi * o.hi,
        ];
        if c.iter().any(|v| v.is_nan()) {
            return Iv {
                lo: f64::NAN,
                hi: f64::NAN,
            };
        }
        let lo = c.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = c.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        Iv {
            lo: next_down(lo),
            hi: next_up(hi),
        }
    }
}

fn sign_exact(d: &Dyadic) -> Ordering {
    d.signum()
}

/// Product of two signs.
pub(super) fn mul_sign(a: Ordering, b: Ordering) -> Ordering {
    match (a, b) {
        (Ordering::Equal, _) | (_, Ordering::Equal) => Ordering::Equal,
        (x, y) if x == y => Ordering::Greater,
        _ => Ordering::Less,
    }
}

/// Exact comparison of two finite floats (`−0 = 0`).
pub(super) fn cmp_f64(a: f64, b: f64) -> Ordering {
    if a < b {
        Ordering::Less
    } else if a > b {
        Ordering::Greater
    } else {
        Ordering::Equal
    }
}

/// Lexicographic order of two vertices: by x, then y (the sweep's order).
pub(super) fn cmp_xy(p: DVec2, q: DVec2) -> Ordering {
    cmp_f64(p.x, q.x).then_with(|| cmp_f64(p.y, q.y))
}

/// Sign of `p·q − r·s` where `p, q, r, s` are each a difference of two inputs, given as
/// pairs: the shape of both degree-2 determinants.
fn det2(p: (f64, f64), q: (f64, f64), r: (f64, f64), s: (f64, f64)) -> Ordering {
    let (dp, dq, dr, ds) = (p.0 - p.1, q.0 - q.1, r.0 - r.1, s.0 - s.1);
    // A zero difference is exact (finite floats subtract to zero only when equal), so a
    // product with a zero factor is exactly zero.
    let l_zero = dp == 0.0 || dq == 0.0;
    let r_zero = dr == 0.0 || ds == 0.0;
    if l_zero && r_zero {
        return Ordering::Equal;
    }
    let (left, right) = (dp * dq, dr * ds);
    let det = left - right;
    let sum = left.abs() + right.abs();
    if sum.is_finite() {
        let bound = ERR_A * sum + UNDERFLOW_SLACK;
        if det > bound {
            return Ordering::Greater;
        }
        if -det > bound {
            return Ordering::Less;
        }
    }
    let d = |x: (f64, f64)| Dyadic::from_f64(x.0).sub(&Dyadic::from_f64(x.1));
    sign_exact(&d(p).mul(&d(q)).sub(&d(r).mul(&d(s))))
}

/// Orientation of `c` relative to the directed line `a → b`: `Greater` if `a, b, c` turn
/// counter-clockwise (c on the left), `Less` if clockwise, `Equal` if collinear.
pub(super) fn orient(a: DVec2, b: DVec2, c: DVec2) -> Ordering {
    // cross(a − c, b − c) = cross(b − a, c − a)
    det2((a.x, c.x), (b.y, c.y), (a.y, c.y), (b.x, c.x))
}

/// Sign of `cross(b − a, d − c)`: `Greater` if direction `c → d` is counter-clockwise
/// from direction `a → b` (by less than a half turn), `Equal` if parallel.
pub(super) fn cross_dir(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> Ordering {
    det2((b.x, a.x), (d.y, c.y), (b.y, a.y), (d.x, c.x))
}

/// The crossing point of segments `p1p2` and `p3p4`, which cross properly (each has its
/// endpoints strictly on opposite sides of the other's line).
#[derive(Clone, Copy, Debug)]
pub(super) struct XPt {
    p: [DVec2; 4],
    /// Sign of `D = o1 − o2` (equal to the sign of `o1`, see [`XPt::new`]).
    d_sign: Ordering,
}

impl XPt {
    /// The crossing of `p1p2` with `p3p4`; `None` unless they cross properly.
    pub(super) fn new(p1: DVec2, p2: DVec2, p3: DVec2, p4: DVec2) -> Option<XPt> {
        let (o1, o2) = (orient(p3, p4, p1), orient(p3, p4, p2));
        let (o3, o4) = (orient(p1, p2, p3), orient(p1, p2, p4));
        let opposite = |a: Ordering, b: Ordering| a != Ordering::Equal && a == b.reverse();
        (opposite(o1, o2) && opposite(o3, o4)).then_some(XPt {
            p: [p1, p2, p3, p4],
            // o1 and o2 have opposite strict signs, so D = o1 − o2 has the sign of o1.
            d_sign: o1,
        })
    }

    /// Whether `self` and `o` are the crossing of the same two segments.
    fn same_as(&self, o: &XPt) -> bool {
        let seg = |p: &[DVec2; 4], k: usize| (p[2 * k], p[2 * k + 1]);
        let same = |a: (DVec2, DVec2), b: (DVec2, DVec2)| {
            (a.0 == b.0 && a.1 == b.1) || (a.0 == b.1 && a.1 == b.0)
        };
        (same(seg(&self.p, 0), seg(&o.p, 0)) && same(seg(&self.p, 1), seg(&o.p, 1)))
            || (same(seg(&self.p, 0), seg(&o.p, 1)) && same(seg(&self.p, 1), seg(&o.p, 0)))
    }

    /// Whether the line `a b` carries one of the two crossing segments.
    fn on_own_segment(&self, a: DVec2, b: DVec2) -> bool {
        let [p1, p2, p3, p4] = self.p;
        let same = |u: DVec2, v: DVec2| (a == u && b == v) || (a == v && b == u);
        same(p1, p2) || same(p3, p4)
    }

    /// A floating-point approximation of the point.
    pub(super) fn approx(&self) -> DVec2 {
        let [p1, p2, p3, p4] = self.p;
        let o1 = (p4 - p3).perp_dot(p1 - p3);
        let o2 = (p4 - p3).perp_dot(p2 - p3);
        let t = o1 / (o1 - o2);
        let t = if t.is_finite() {
            t.clamp(0.0, 1.0)
        } else {
            0.5
        };
        p1 + t * (p2 - p1)
    }
}

/// `orient` of `c` relative to `a → b` as a polynomial.
fn orient_t<T: Num>(a: DVec2, b: DVec2, c: DVec2) -> T {
    let f = T::lift;
    f(a.x)
        .sub(&f(c.x))
        .mul(&f(b.y).sub(&f(c.y)))
        .sub(&f(a.y).sub(&f(c.y)).mul(&f(b.x).sub(&f(c.x))))
}

/// `(o1, D)` of a crossing: the point is `p1 + (o1 / D)(p2 − p1)`.
fn x_param<T: Num>(x: &XPt) -> (T, T) {
    let [p1, p2, p3, p4] = x.p;
    let o1: T = orient_t(p3, p4, p1);
    let o2: T = orient_t(p3, p4, p2);
    let d = o1.sub(&o2);
    (o1, d)
}

/// `D · (X_axis − v_axis)` for a crossing `X` and a vertex coordinate `v`.
fn x_minus_v<T: Num>(x: &XPt, axis: usize, v: f64) -> T {
    let (o1, d) = x_param::<T>(x);
    let (a, b) = (x.p[0][axis], x.p[1][axis]);
    T::lift(a)
        .sub(&T::lift(v))
        .mul(&d)
        .add(&o1.mul(&T::lift(b).sub(&T::lift(a))))
}

/// `D·E · (X_axis − Y_axis)` for two crossings.
fn x_minus_y<T: Num>(x: &XPt, y: &XPt, axis: usize) -> T {
    let (o1, d) = x_param::<T>(x);
    let (r1, e) = x_param::<T>(y);
    let (a, b) = (x.p[0][axis], x.p[1][axis]);
    let (c, g) = (y.p[0][axis], y.p[1][axis]);
    let f = T::lift;
    f(a).sub(&f(c))
        .mul(&d)
        .mul(&e)
        .add(&o1.mul(&f(b).sub(&f(a))).mul(&e))
        .sub(&r1.mul(&f(g).sub(&f(c))).mul(&d))
}

/// `D · orient(a, b, X)` for a crossing `X`.
fn orient_x<T: Num>(a: DVec2, b: DVec2, x: &XPt) -> T {
    let [p1, p2, p3, p4] = x.p;
    let o1: T = orient_t(p3, p4, p1);
    let o2: T = orient_t(p3, p4, p2);
    let a1: T = orient_t(a, b, p1);
    let a2: T = orient_t(a, b, p2);
    o1.mul(&a2).sub(&o2.mul(&a1))
}

/// Evaluates `$f::<Iv>(args)` and falls back to `$f::<Dyadic>(args)` when undecided.
macro_rules! filtered {
    ($f:ident ( $($arg:expr),* )) => {
        match $f::<Iv>($($arg),*).sign() {
            Some(s) => s,
            None => sign_exact(&$f::<Dyadic>($($arg),*)),
        }
    };
}

/// A sweep event point: a vertex, or the proper crossing of two segments.
#[derive(Clone, Copy, Debug)]
pub(super) enum Pt {
    /// An input vertex.
    V(DVec2),
    /// A proper crossing.
    X(XPt),
}

impl Pt {
    /// A floating-point approximation of the point.
    pub(super) fn approx(&self) -> DVec2 {
        match self {
            Pt::V(v) => *v,
            Pt::X(x) => x.approx(),
        }
    }
}

/// Exact lexicographic order of two points.
pub(super) fn cmp_pt(p: &Pt, q: &Pt) -> Ordering {
    match (p, q) {
        (Pt::V(a), Pt::V(b)) => cmp_xy(*a, *b),
        (Pt::X(x), Pt::V(v)) => cmp_x_v(x, *v),
        (Pt::V(v), Pt::X(x)) => cmp_x_v(x, *v).reverse(),
        // The same crossing found again (the usual case of equality): no arithmetic.
        (Pt::X(x), Pt::X(y)) if x.same_as(y) => Ordering::Equal,
        (Pt::X(x), Pt::X(y)) => {
            let s = mul_sign(x.d_sign, y.d_sign);
            mul_sign(filtered!(x_minus_y(x, y, 0)), s)
                .then_with(|| mul_sign(filtered!(x_minus_y(x, y, 1)), s))
        }
    }
}

fn cmp_x_v(x: &XPt, v: DVec2) -> Ordering {
    mul_sign(filtered!(x_minus_v(x, 0, v.x)), x.d_sign)
        .then_with(|| mul_sign(filtered!(x_minus_v(x, 1, v.y)), x.d_sign))
}

/// [`orient`] with a point that may be a crossing.
pub(super) fn orient_pt(a: DVec2, b: DVec2, p: &Pt) -> Ordering {
    match p {
        Pt::V(c) => orient(a, b, *c),
        // A crossing lies on both its segments (exactly zero: the filter cannot tell).
        Pt::X(x) if x.on_own_segment(a, b) => Ordering::Equal,
        Pt::X(x) => mul_sign(filtered!(orient_x(a, b, x)), x.d_sign),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_rational::BigRational;
    use num_traits::{Signed, Zero};
    use rand::rngs::SmallRng;
    use rand::{Rng, SeedableRng};

    type Q = BigRational;

    fn q(x: f64) -> Q {
        Q::from_float(x).unwrap()
    }

    fn sign(r: &Q) -> Ordering {
        if r.is_zero() {
            Ordering::Equal
        } else if r.is_positive() {
            Ordering::Greater
        } else {
            Ordering::Less
        }
    }

    /// The oracle: the crossing point as a pair of rationals, solved by Cramer's rule.
    fn crossing(p: [DVec2; 4]) -> (Q, Q) {
        let [a, b, c, d] = p.map(|v| (q(v.x), q(v.y)));
        let (rx, ry) = (&b.0 - &a.0, &b.1 - &a.1);
        let (sx, sy) = (&d.0 - &c.0, &d.1 - &c.1);
        let den = &rx * &sy - &ry * &sx;
        let t = ((&c.0 - &a.0) * &sy - (&c.1 - &a.1) * &sx) / den;
        (&a.0 + &t * rx, &a.1 + &t * ry)
    }

    /// Near-degenerate points: small integers, then nudged by a few ulps, sometimes far from
    /// the origin so that the filter is stressed.
    fn draw(rng: &mut SmallRng, far: bool) -> DVec2 {
        let base = if far { 5e6 } else { 0.0 };
        let mut c = || {
            let mut x = base + rng.random_range(0..4) as f64;
            for _ in 0..rng.random_range(0..3) {
                x = if rng.random_bool(0.5) {
                    next_up(x)
                } else {
                    next_down(x)
                };
            }
            x
        };
        DVec2::new(c(), c())
    }

    #[test]
    fn orientation_and_crossing_predicates_match_rational_arithmetic() {
        let mut rng = SmallRng::seed_from_u64(3);
        let mut crossings = 0;
        for case in 0..40_000 {
            let far = case % 2 == 1;
            let p: Vec<DVec2> = (0..8).map(|_| draw(&mut rng, far)).collect();
            let (a, b, c) = (p[0], p[1], p[2]);
            let o = (q(b.x) - q(a.x)) * (q(c.y) - q(a.y)) - (q(b.y) - q(a.y)) * (q(c.x) - q(a.x));
            assert_eq!(orient(a, b, c), sign(&o), "{a} {b} {c}");
            let d = p[3];
            let cd = (q(b.x) - q(a.x)) * (q(d.y) - q(c.y)) - (q(b.y) - q(a.y)) * (q(d.x) - q(c.x));
            assert_eq!(cross_dir(a, b, c, d), sign(&cd));
            let (Some(x), Some(y)) = (
                XPt::new(p[0], p[1], p[2], p[3]),
                XPt::new(p[4], p[5], p[6], p[7]),
            ) else {
                continue;
            };
            crossings += 1;
            let (xx, xy) = crossing(x.p);
            let (yx, yy) = crossing(y.p);
            let lex = |ax: &Q, ay: &Q, bx: &Q, by: &Q| ax.cmp(bx).then(ay.cmp(by));
            assert_eq!(cmp_pt(&Pt::X(x), &Pt::X(y)), lex(&xx, &xy, &yx, &yy));
            assert_eq!(cmp_pt(&Pt::X(x), &Pt::X(x)), Ordering::Equal);
            let v = p[0];
            assert_eq!(
                cmp_pt(&Pt::X(x), &Pt::V(v)),
                lex(&xx, &xy, &q(v.x), &q(v.y))
            );
            let (e, f) = (p[4], p[5]);
            let ox = (q(f.x) - q(e.x)) * (&xy - q(e.y)) - (q(f.y) - q(e.y)) * (&xx - q(e.x));
            assert_eq!(orient_pt(e, f, &Pt::X(x)), sign(&ox));
        }
        assert!(crossings > 1000, "{crossings}");
    }

    #[test]
    fn crossing_through_a_vertex_compares_equal_to_it() {
        // The diagonals of a square cross at its centre, which is also a vertex elsewhere.
        let x = XPt::new(
            DVec2::new(0.0, 0.0),
            DVec2::new(2.0, 2.0),
            DVec2::new(0.0, 2.0),
            DVec2::new(2.0, 0.0),
        )
        .unwrap();
        assert_eq!(cmp_pt(&Pt::X(x), &Pt::V(DVec2::ONE)), Ordering::Equal);
        assert_eq!(x.approx(), DVec2::ONE);
        let far = DVec2::new(0.1, 0.7);
        assert_eq!(
            orient_pt(DVec2::ZERO, DVec2::new(4.0, 4.0), &Pt::X(x)),
            Ordering::Equal
        );
        assert_eq!(cmp_pt(&Pt::V(far), &Pt::X(x)), Ordering::Less);
    }

    #[test]
    fn extreme_magnitudes_are_exact() {
        // Products that underflow or overflow in f64.
        let t = 1e-200;
        assert_eq!(
            orient(
                DVec2::ZERO,
                DVec2::new(t, t),
                DVec2::new(2.0 * t, next_up(2.0 * t))
            ),
            Ordering::Greater
        );
        // 2t + 5e-324 rounds to 2t: collinear.
        assert_eq!(
            orient(
                DVec2::ZERO,
                DVec2::new(t, t),
                DVec2::new(2.0 * t, 2.0 * t + 5e-324)
            ),
            Ordering::Equal
        );
        let h = 1e300;
        assert_eq!(
            orient(DVec2::new(-h, -h), DVec2::new(h, h), DVec2::new(0.0, 1.0)),
            Ordering::Greater
        );
        assert_eq!(
            orient(
                DVec2::new(-h, -h),
                DVec2::new(h, h),
                DVec2::new(h / 2.0, h / 2.0)
            ),
            Ordering::Equal
        );
    }
}
