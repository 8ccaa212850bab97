//! Algorithm 1 (Wolter, Woo, Volz): the symmetry group of one closed polygon ring.
//!
//! Each vertex `i` becomes the symbol `(ℓ_i, θ_i)`: the length of the edge to the next
//! vertex and the signed turning angle at the vertex (the Manacher encoding — lengths plus
//! radii alone do not determine a polygon). With `S` the symbol string:
//! - rotations are the shifts `d` with `rotate(S, d) = S`: the minimal shift `d` (what the
//!   first match of `S` in `S[1..] + S` gives; found here by testing periods down the prime
//!   factors of `n`, see `min_cyclic_period`) and the rotation order `K = n / d`;
//! - reflections come from the reversed encoding `R_j = (ℓ_{n−1−j}, θ_{n−j})`, built by
//!   rearranging `S` (not by re-encoding the reversed polygon): `S_i = R_{i−c}` for all `i`
//!   means the reflection `i ↦ c − i`; both strings have period `d`, so KMP matches their
//!   first periods only (O(d)). Its axis passes through vertex `c/2` when `c` is even
//!   (or `(c + n)/2` for odd `n`) and through the midpoint of edge `(c − 1)/2` otherwise;
//!   the `K` axes are `π/K` apart through the centroid.
//!
//! The rotation by `2π/K` need not be the shift `d` itself (a star polygon {n/m} winds
//! around the centre `m` times): the angle of shift `d` is measured, snapped to `2πm/K`,
//! and the generator shift is `d · m⁻¹ mod n`.
//!
//! Symbols are compared through labels (single linkage with gaps derived from the
//! tolerance, see [`super::labels`]): edge lengths with gap `2·tol`, turning angles with gap
//! `angle_tol + 2·asin(2·tol/ℓ_min)` — the most a turning angle can move when its vertices
//! move by `tol`. Every candidate is then verified geometrically.

use super::group::{self, Found, Perm};
use super::kmp;
use super::labels::{circular_labels_with_period, linear_labels};
use super::par;
use glam::{DVec2, DVec3};
use std::f64::consts::{PI, TAU};

/// A pseudo-angle of the vector `(x, y)` in `[−2, 2]`: strictly increasing in
/// `atan2(y, x) ∈ (−π, π]` (±2 ↔ ±π, wrapping with period 4), without a transcendental
/// function. In each quadrant it is `y/(x + y)` up to sign and offset, whose derivative with
/// respect to the angle, `1/(cos θ + sin θ)²`, lies in `[1/2, 1]`: angles within `g` radians
/// have pseudo-angles within `g`, and pseudo-angles within `g` come from angles within `2g`.
/// `(0, 0)` gives 0 (a zero-length edge turns by nothing).
pub fn pseudo_angle(x: f64, y: f64) -> f64 {
    let (ax, ay) = (x.abs(), y.abs());
    if ax + ay == 0.0 {
        return 0.0;
    }
    // Upper half plane: [0, 1] for x ≥ 0, [1, 2] for x < 0.
    let up = if x >= 0.0 {
        ay / (ax + ay)
    } else {
        1.0 + ax / (ax + ay)
    };
    if y < 0.0 { -up } else { up }
}

/// The symbol labels of a ring of centred points, `(length label << 32) | angle label`.
///
/// The turning angle enters through its [`pseudo_angle`] (its labelling gap is the angle gap
/// itself, since the pseudo-angle moves no faster than the angle): cheaper than `atan2`,
/// and merging slightly more symbols only adds candidates, which are verified.
///
/// Also returns a spent buffer of `n` words (reused for the KMP failure table). With the
/// `parallel` feature the edge pass runs in chunks and the two labellings concurrently.
pub fn encode(local: &[DVec3], tol: f64, angle_tol: f64) -> (Vec<u64>, Vec<f64>) {
    let n = local.len();
    let edge = |i: usize| -> DVec2 {
        let j = if i + 1 == n { 0 } else { i + 1 };
        (local[j] - local[i]).truncate()
    };
    // Each chunk starts from the edge before it: the same values on any thread count.
    let (mut lengths, mut turns) = (vec![0.0f64; n], vec![0.0f64; n]);
    par::for_chunks_mut2(&mut lengths, &mut turns, |start, ls, ts| {
        let mut prev = edge(if start == 0 { n - 1 } else { start - 1 });
        for (i, (l, t)) in (start..).zip(ls.iter_mut().zip(ts.iter_mut())) {
            let e = edge(i);
            *t = pseudo_angle(prev.dot(e), prev.perp_dot(e));
            *l = e.length();
            prev = e;
        }
    });
    let l_min = par::map_chunks(n, |r| {
        lengths[r].iter().copied().fold(f64::INFINITY, f64::min)
    })
    .into_iter()
    .fold(f64::INFINITY, f64::min);
    let turn = if l_min > 2.0 * tol {
        (2.0 * tol / l_min).asin()
    } else {
        PI
    };
    let (la, aa) = par::join(
        n,
        || linear_labels(&lengths, 2.0 * tol),
        || circular_labels_with_period(&turns, angle_tol + 2.0 * turn, 4.0),
    );
    // Written over the lengths' buffer (same size and alignment: collected in place), and
    // the turns' buffer handed on for the KMP table: fewer fresh pages, fewer page faults.
    let s = lengths
        .into_iter()
        .zip(la.iter().zip(&aa))
        .map(|(_, (&l, &a))| ((l as u64) << 32) | a as u64)
        .collect();
    (s, turns)
}

/// A buffer for a KMP table of `len` words: the spent `n`-word buffer of [`encode`] when
/// the table fills much of it (its pages are already mapped), a fresh one when it is short
/// (cheaper than rewriting all `n` words).
fn kmp_scratch(spent: Vec<f64>, len: usize) -> Vec<usize> {
    if 4 * len > spent.len() {
        spent.into_iter().map(|_| 0usize).collect()
    } else {
        Vec::new()
    }
}

/// The smallest cyclic period `d` of `s` (`rotate(s, d) = s`, a divisor of `n`; `n` if
/// none is smaller, 0 if `s` is empty) — what the first match of `S` in `S[1..] + S` gives — by descending
/// through the prime factors of `n`: while `s` has period `d`, it has period `d/q` iff its
/// first `d` symbols do, an O(d) comparison (in parallel chunks). Periods dividing `n` are
/// the multiples of the smallest one, so the descent cannot stop above it. O(n·ω(n)) at worst
/// (ω ≤ 8 distinct primes below 10⁷), about 2n comparisons for a periodic string, and no
/// table of n words.
pub(crate) fn min_cyclic_period(s: &[u64]) -> usize {
    let n = s.len();
    let mut d = n;
    for q in group::prime_factors(n) {
        while d.is_multiple_of(q) && has_period(&s[..d], d / q) {
            d /= q;
        }
    }
    d
}

/// Whether `s[i] = s[i + p]` for all `i < len − p` (the first chunk checked alone first, so
/// that a mismatch near the start costs no parallel pass).
fn has_period(s: &[u64], p: usize) -> bool {
    let m = s.len() - p;
    let head = m.min(par::CHUNK);
    s[..head] == s[p..p + head]
        && par::map_chunks(m - head, |r| {
            s[head + r.start..head + r.end] == s[head + p + r.start..head + p + r.end]
        })
        .into_iter()
        .all(|eq| eq)
}

/// The angle by which the shift `i ↦ i + dk` turns the ring about the centre, estimated
/// from every `stride`-th vertex (weighted by |p|·|q|).
fn shift_angle(local: &[DVec3], dk: usize, stride: usize) -> f64 {
    let n = local.len();
    let (mut cr, mut dt) = (0.0, 0.0);
    for i in (0..n).step_by(stride) {
        let j = if i + dk >= n { i + dk - n } else { i + dk };
        let (p, q) = (local[i].truncate(), local[j].truncate());
        cr += p.perp_dot(q);
        dt += p.dot(q);
    }
    cr.atan2(dt)
}

/// The shift of the rotation by +2π/k, when the shift `dk` turns by `phi` ≈ 2πm/k (a star
/// polygon {n/m} winds m times): `dk · m⁻¹ mod n`. `None` unless m is a unit mod k.
fn generator_shift(phi: f64, k: usize, dk: usize) -> Option<usize> {
    let m = ((phi * k as f64 / TAU).round() as i64).rem_euclid(k as i64) as usize;
    group::inv_mod(m, k).map(|inv| (inv * dk) % (k * dk))
}

/// The group of a single closed ring (`local` = its vertices minus the centroid).
pub fn detect_ring(local: &[DVec3], tol: f64, angle_tol: f64) -> Found {
    let n = local.len();
    let (s, spent) = encode(local, tol, angle_tol);
    let eq = |a: &u64, b: &u64| a == b;
    let d = min_cyclic_period(&s);
    // The failure table of one period only (the mirror match below needs no more).
    let fail = kmp::failure_in(&s[..d], &eq, kmp_scratch(spent, d));
    let big_k = n / d;
    // The reversed encoding R_j, read from S by index (not stored).
    let rev = |j: usize| -> u64 {
        let len_label = s[n - 1 - j] >> 32;
        let ang_label = s[if j == 0 { 0 } else { n - j }] & 0xFFFF_FFFF;
        (len_label << 32) | ang_label
    };
    // rotate(rev, k) = S ⇔ the reflection i ↦ (n − k) − i. The matches are k₀ + j·d.
    // S and R both have period d, so the shifts that match are those of their first periods
    // (and the failure table of S[..d] is the start of S's): O(d), not O(n).
    let first_mirror =
        kmp::first_cyclic_match_by(d, rev, &s[..d], &fail[..d], eq).map(|k0| (n - k0) % n);

    for k in group::divisors_desc(big_k) {
        let dk = n / k;
        // The generator shift from a sample of the vertices first; if that candidate fails,
        // from all of them (a poor estimate must not lose a symmetry).
        let mut tried = None;
        for stride in [group::sample_stride(n), 1] {
            let gen_shift = if k == 1 {
                Some(0)
            } else {
                generator_shift(shift_angle(local, dk, stride), k, dk)
            };
            let Some(gen_shift) = gen_shift else {
                continue;
            };
            if tried.replace(gen_shift) == Some(gen_shift) {
                continue;
            }
            // The mirrors of D_k modulo its rotations: c₀ − j·d for j < dk/d.
            let mirrors = first_mirror
                .into_iter()
                .flat_map(|c0| (0..dk / d).map(move |j| (c0 + n - (j * d) % n) % n))
                .map(|c| Perm::reversal(n, c));
            let perm_r = Perm::shift(n, gen_shift);
            if let Some(found) = group::verify_rotation_and_mirrors(local, k, perm_r, mirrors, tol)
            {
                return found;
            }
        }
    }
    Found::trivial(n)
}
