//! Algorithm 1 (Wolter, Woo, Volz): the symmetry group of one closed polygon ring.
//!
//! Each vertex `i` becomes the symbol `(ℓ_i, θ_i)`: the length of the edge to the next
//! vertex and the signed turning angle at the vertex (the Manacher encoding — lengths plus
//! radii alone do not determine a polygon). With `S` the symbol string:
//! - rotations are the shifts `d` with `rotate(S, d) = S`: the first match of `S` in
//!   `S[1..] + S` gives the minimal shift `d`, and the rotation order `K = n / d`;
//! - reflections come from the reversed encoding `R_j = (ℓ_{n−1−j}, θ_{n−j})`, built by
//!   rearranging `S` (not by re-encoding the reversed polygon): `S_i = R_{i−c}` for all `i`
//!   means the reflection `i ↦ c − i`. Its axis passes through vertex `c/2` when `c` is even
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

use super::group::{self, Candidate, Mirror};
use super::kmp;
use super::labels::{circular_labels, linear_labels};
use super::points2d::Found;
use glam::DVec3;
use std::f64::consts::{PI, TAU};

/// The symbol labels of a ring of centred points, `(length label << 32) | angle label`.
pub fn encode(local: &[DVec3], tol: f64, angle_tol: f64) -> Vec<u64> {
    let n = local.len();
    let edge = |i: usize| (local[(i + 1) % n] - local[i]).truncate();
    let lengths: Vec<f64> = (0..n).map(|i| edge(i).length()).collect();
    let turns: Vec<f64> = (0..n)
        .map(|i| {
            let (a, b) = (edge((i + n - 1) % n), edge(i));
            a.perp_dot(b).atan2(a.dot(b))
        })
        .collect();
    let l_min = lengths.iter().copied().fold(f64::INFINITY, f64::min);
    let turn = if l_min > 2.0 * tol {
        (2.0 * tol / l_min).asin()
    } else {
        PI
    };
    let la = linear_labels(&lengths, 2.0 * tol);
    let aa = circular_labels(&turns, angle_tol + 2.0 * turn);
    la.iter()
        .zip(&aa)
        .map(|(&l, &a)| ((l as u64) << 32) | a as u64)
        .collect()
}

/// The group of a single closed ring (`local` = its vertices minus the centroid).
pub fn detect_ring(local: &[DVec3], tol: f64, angle_tol: f64) -> Found {
    let n = local.len();
    let s = encode(local, tol, angle_tol);
    let d = kmp::min_period(&s, |a, b| a == b).max(1);
    let big_k = n / d;
    let rev: Vec<u64> = (0..n)
        .map(|j| {
            let len_label = s[n - 1 - j] >> 32;
            let ang_label = s[(n - j) % n] & 0xFFFF_FFFF;
            (len_label << 32) | ang_label
        })
        .collect();
    let mirrors: Vec<usize> = kmp::cyclic_matches(&rev, &s, |a, b| a == b)
        .into_iter()
        .map(|k| (n - k) % n)
        .collect();

    for k in group::divisors_desc(big_k) {
        let dk = n / k;
        let gen_shift = if k == 1 {
            0
        } else {
            // Measured angle of the shift dk, snapped to 2πm/k.
            let (mut cr, mut dt) = (0.0, 0.0);
            for i in 0..n {
                let (p, q) = (local[i].truncate(), local[(i + dk) % n].truncate());
                cr += p.perp_dot(q);
                dt += p.dot(q);
            }
            let phi = cr.atan2(dt);
            let m = ((phi * k as f64 / TAU).round() as i64).rem_euclid(k as i64) as usize;
            match group::inv_mod(m, k) {
                Some(inv) => (inv * dk) % n,
                None => continue,
            }
        };
        let perm_r: Vec<u32> = (0..n).map(|i| ((i + gen_shift) % n) as u32).collect();
        let rot_only = Candidate {
            k,
            perm_r,
            mirror: None,
        };
        let Some(bound) = group::verify(local, &rot_only, tol) else {
            continue;
        };
        let mut seen = vec![false; dk];
        for &c in &mirrors {
            if std::mem::replace(&mut seen[c % dk], true) {
                continue;
            }
            let perm_s: Vec<u32> = (0..n).map(|i| ((c + n - i) % n) as u32).collect();
            let psi =
                group::fit_mirror_angle((0..n).map(|i| (local[i], local[perm_s[i] as usize])));
            let cand = Candidate {
                k,
                perm_r: rot_only.perm_r.clone(),
                mirror: Some(Mirror {
                    angle: psi,
                    perm: perm_s,
                }),
            };
            if let Some(b) = group::verify(local, &cand, tol) {
                return Found { cand, bound: b };
            }
        }
        return Found {
            cand: rot_only,
            bound,
        };
    }
    Found {
        cand: Candidate {
            k: 1,
            perm_r: group::identity(n),
            mirror: None,
        },
        bound: 0.0,
    }
}
