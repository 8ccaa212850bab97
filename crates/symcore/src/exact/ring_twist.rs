//! Symmetries of a closed ring that run against its traversal: a rotation that maps the
//! ring onto itself traversed backwards, or a mirror that keeps the traversal's direction.
//!
//! Algorithm 1 ([`super::polygon`]) takes the ring's cyclic shifts for rotations and its
//! reversals for mirrors. A rotation keeps the ring's turning number (how many times its
//! edge direction turns around), a reversal negates it, and a mirror does both; so a
//! symmetry pairs a rotation with a reversal (or a mirror with a shift) only when the
//! turning number is 0 — a self-intersecting ring such as the bow-tie
//! `(1 1, −1 −1, 1 −1, −1 1)`, whose half-turn reverses it and whose mirror in the x axis
//! shifts it by two (D₂, where Algorithm 1 sees D₁). For such rings the vertices also go
//! through the point-set search with edges mapped onto edges ([`super::multiring`], which
//! makes no assumption on how the ring's order maps), and the larger verified group is
//! kept. The turning number costs one pass without transcendental functions; other rings
//! are unaffected.

use super::group::Found;
use super::multiring;
use crate::shape::Shape;
use glam::DVec3;

/// The turning number of a closed ring of points (z ignored): the signed number of times
/// its edge direction passes the +x direction, turning each time by the smaller angle
/// (zero-length edges skipped). 0 for fewer than two non-zero edges.
pub fn turning_number(ring: &[DVec3]) -> i64 {
    let n = ring.len();
    let edges = (0..n)
        .map(|i| (ring[(i + 1) % n] - ring[i]).truncate())
        .filter(|e| *e != glam::DVec2::ZERO);
    let first = edges.clone().next();
    let mut prev = None;
    let mut count = 0i64;
    for e in edges.chain(first) {
        if let Some(a) = prev {
            let a: glam::DVec2 = a;
            let cross = a.perp_dot(e);
            // A turn of less than π from below the x axis to above it (counter-clockwise)
            // passes +x; the other way round, clockwise.
            if a.y < 0.0 && e.y >= 0.0 && cross > 0.0 {
                count += 1;
            } else if a.y >= 0.0 && e.y < 0.0 && cross < 0.0 {
                count -= 1;
            }
        }
        prev = Some(e);
    }
    count
}

/// Number of elements of a verified candidate.
fn order(f: &Found) -> usize {
    f.cand.k.max(1) * if f.cand.mirror.is_some() { 2 } else { 1 }
}

/// Algorithm 1's result, or the point-set search's with edges kept when the ring's
/// turning number is 0 and that finds more (`true`: the second).
pub fn or_against_traversal(
    shape: &Shape,
    local: &[DVec3],
    tol: f64,
    angle_tol: f64,
    found: Found,
) -> (Found, bool) {
    if turning_number(local) != 0 {
        return (found, false);
    }
    let other = multiring::detect(shape, local, tol, angle_tol);
    if order(&other) > order(&found) {
        (other, true)
    } else {
        (found, false)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::{ExactOptions, detect_shape};
    use crate::splitmix::SplitMix64 as Rng;
    use glam::DVec2;
    use std::f64::consts::{PI, TAU};

    fn ring(pts: &[(f64, f64)]) -> Vec<DVec2> {
        pts.iter().map(|&(x, y)| DVec2::new(x, y)).collect()
    }

    #[test]
    fn turning_numbers() {
        let sq = |pts: &[(f64, f64)]| {
            turning_number(
                &pts.iter()
                    .map(|&(x, y)| DVec3::new(x, y, 0.0))
                    .collect::<Vec<_>>(),
            )
        };
        let ccw = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)];
        assert_eq!(sq(&ccw), 1);
        let cw: Vec<(f64, f64)> = ccw.iter().rev().copied().collect();
        assert_eq!(sq(&cw), -1);
        assert_eq!(sq(&[(1.0, 1.0), (-1.0, -1.0), (1.0, -1.0), (-1.0, 1.0)]), 0);
        // A pentagram {5/2} turns around twice.
        let star: Vec<(f64, f64)> = (0..5)
            .map(|i| {
                let a = TAU * (2 * i) as f64 / 5.0;
                (a.cos(), a.sin())
            })
            .collect();
        assert_eq!(sq(&star), 2);
    }

    /// Every permutation of `0..n`.
    fn permutations(n: usize) -> Vec<Vec<usize>> {
        fn go(prefix: &mut Vec<usize>, used: &mut [bool], out: &mut Vec<Vec<usize>>) {
            if prefix.len() == used.len() {
                out.push(prefix.clone());
                return;
            }
            for i in 0..used.len() {
                if !used[i] {
                    used[i] = true;
                    prefix.push(i);
                    go(prefix, used, out);
                    prefix.pop();
                    used[i] = false;
                }
            }
        }
        let mut out = Vec::new();
        go(&mut Vec::new(), &mut vec![false; n], &mut out);
        out
    }

    /// Brute force: the vertex permutations that map the ring's edge set onto itself
    /// (whatever they do to its order), each realised by a rotation or a mirror about the
    /// vertex mean within `tol` (least squares over all vertices): `(rotations incl. the
    /// identity, mirrors)`.
    fn oracle(pts: &[DVec2], tol: f64) -> (usize, usize) {
        let n = pts.len();
        let c = pts.iter().copied().sum::<DVec2>() / n as f64;
        let edge = |a: usize, b: usize| (b + n - a) % n == 1 || (a + n - b) % n == 1;
        let (mut rot, mut refl) = (0, 0);
        for p in permutations(n) {
            if !(0..n).all(|i| edge(p[i], p[(i + 1) % n])) {
                continue;
            }
            for reflect in [false, true] {
                let (mut s1, mut s2) = (0.0, 0.0);
                for i in 0..n {
                    let (a, b) = (pts[i] - c, pts[p[i]] - c);
                    if reflect {
                        s1 += a.x * b.x - a.y * b.y;
                        s2 += a.y * b.x + a.x * b.y;
                    } else {
                        s1 += a.dot(b);
                        s2 += a.perp_dot(b);
                    }
                }
                let (sn, cs) = s2.atan2(s1).sin_cos();
                let g = |a: DVec2| {
                    if reflect {
                        DVec2::new(cs * a.x + sn * a.y, sn * a.x - cs * a.y)
                    } else {
                        DVec2::new(cs * a.x - sn * a.y, sn * a.x + cs * a.y)
                    }
                };
                if (0..n).all(|i| g(pts[i] - c).distance(pts[p[i]] - c) <= tol) {
                    if reflect {
                        refl += 1;
                    } else {
                        rot += 1;
                    }
                }
            }
        }
        (rot, refl)
    }

    fn name((rot, refl): (usize, usize)) -> String {
        format!("{}{rot}", if refl > 0 { "D" } else { "C" })
    }

    #[test]
    fn the_bow_tie_and_a_ring_through_the_centre() {
        let o = ExactOptions::default();
        let bow = ring(&[(1.0, 1.0), (-1.0, -1.0), (1.0, -1.0), (-1.0, 1.0)]);
        let r = detect_shape(&Shape::polygon(bow.clone()), &o).unwrap();
        assert_eq!((r.group.name.as_str(), r.group.order), ("D2", 4));
        assert_eq!(name(oracle(&bow, r.tolerance.abs)), "D2");
        // The half-turn reverses the ring: i ↦ 1 − i.
        let half = r
            .operations()
            .into_iter()
            .find(|op| op.angle_deg == 180.0)
            .unwrap();
        assert_eq!(half.permutation, vec![1, 0, 3, 2]);
        // Through its centre: the half-turn fixes the centre vertex and reverses the rest.
        let c = ring(&[
            (0.0, 0.0),
            (1.0, 1.0),
            (1.0, -1.0),
            (-1.0, 1.0),
            (-1.0, -1.0),
        ]);
        let r = detect_shape(&Shape::polygon(c.clone()), &o).unwrap();
        assert_eq!(r.group.name, name(oracle(&c, r.tolerance.abs)));
        assert_eq!(r.group.name, "C2");
        // A simple square is untouched (turning number 1).
        let sq = ring(&[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]);
        assert_eq!(
            detect_shape(&Shape::polygon(sq), &o).unwrap().group.name,
            "D4"
        );
    }

    #[test]
    fn rings_with_symmetries_against_their_order_match_brute_force() {
        let o = ExactOptions::default();
        let mut rng = Rng(19);
        let mut twisted = 0;
        for case in 0..300 {
            // A path A and its image under a mirror (A, σA: σ shifts the ring) or a
            // half-turn (A, reversed R(A): R reverses it), or a random ring.
            let m = 2 + rng.below(3);
            let a: Vec<DVec2> = (0..m)
                .map(|_| DVec2::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)))
                .collect();
            let pts: Vec<DVec2> = match case % 3 {
                0 => {
                    let t = rng.range(0.0, PI);
                    let (s2, c2) = (2.0 * t).sin_cos();
                    let refl = |p: DVec2| DVec2::new(c2 * p.x + s2 * p.y, s2 * p.x - c2 * p.y);
                    a.iter()
                        .copied()
                        .chain(a.iter().map(|&p| refl(p)))
                        .collect()
                }
                1 => a
                    .iter()
                    .copied()
                    .chain(a.iter().rev().map(|&p| -p))
                    .collect(),
                _ => (0..2 * m)
                    .map(|_| DVec2::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)))
                    .collect(),
            };
            let shape = Shape::polygon(pts.clone());
            let Ok((valid, _)) = crate::validate::validate(&shape) else {
                continue;
            };
            if valid.rings[0].len() != pts.len() {
                continue; // merged vertices
            }
            let r = detect_shape(&shape, &o).unwrap();
            let truth = oracle(&pts, r.tolerance.abs);
            assert_eq!(r.group.name, name(truth), "case {case}: {pts:?}");
            twisted += usize::from(r.algorithm == crate::exact::Algorithm::MultiRing);
        }
        assert!(twisted > 50, "{twisted}");
    }
}
