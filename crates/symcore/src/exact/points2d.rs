//! Algorithm 2a: symmetry of a planar point set, and the ring machinery the multi-ring and
//! 3D axial detectors share.
//!
//! Points are grouped into *rings* of equal radius about the centroid (single linkage on the
//! sorted radii with gap `2·tol`) and equal label (a symmetry maps a point only onto a point
//! of its label, so each label's points form rings of their own), each ring is sorted by
//! angle and encoded by its successive
//! angle differences (labelled, see [`super::labels`]); KMP on each ring gives its rotation
//! order `k_r` (minimal period) and one mirror (a match of the reversed encoding). The set's
//! rotation order is `gcd(k_r)`; its mirrors are the lines common to all rings. Points within
//! `tol / 2` of the centre are fixed by every operation. Sorting makes it O(n log n).
//!
//! The search then tries the candidate groups from the largest down and returns the first
//! one that [`super::group::verify`] accepts (and that an extra predicate, e.g. "edges map to
//! edges", accepts), so nothing unverified is ever reported.

use super::group::{self, Found};
use super::kmp;
use super::labels::linear_labels;
use glam::DVec3;
use std::f64::consts::{PI, TAU};

/// Points split into angle-sorted rings plus the points on the axis.
#[derive(Clone, Debug, Default)]
pub struct Rings {
    /// Each ring's point ids, sorted by angle (counter-clockwise), ties by id.
    pub rings: Vec<Vec<usize>>,
    /// Points at the centre (fixed by every operation).
    pub fixed: Vec<usize>,
    /// Every point's angle about the centre (`atan2`), computed once.
    pub angles: Vec<f64>,
}

fn radius(p: DVec3) -> f64 {
    p.truncate().length()
}

/// Sort key of a finite `f64`, monotone in the value.
fn key(v: f64) -> u64 {
    let b = v.to_bits();
    if b >> 63 == 1 { !b } else { b | (1 << 63) }
}

/// Splits `ids` into groups of equal `value` (single linkage with gap `gap`, see
/// [`linear_labels`]), groups in increasing value order, ids in increasing order within.
fn group_by(ids: &[usize], value: &[f64], gap: f64) -> Vec<Vec<usize>> {
    let vals: Vec<f64> = ids.iter().map(|&i| value[i]).collect();
    let labels = linear_labels(&vals, gap);
    let count = labels.iter().map(|&l| l as usize + 1).max().unwrap_or(0);
    let mut groups: Vec<Vec<usize>> = vec![Vec::new(); count];
    for (&i, &l) in ids.iter().zip(&labels) {
        groups[l as usize].push(i);
    }
    groups
}

/// Groups points into rings of equal label (`labels`: one id per point, if labelled) and
/// equal radius (and, with `by_z`, equal height) within `2·tol`.
pub fn split_rings(local: &[DVec3], tol: f64, by_z: bool, labels: Option<&[u32]>) -> Rings {
    let mut out = Rings {
        angles: local.iter().map(|p| p.y.atan2(p.x)).collect(),
        ..Rings::default()
    };
    let radii: Vec<f64> = local.iter().map(|&p| radius(p)).collect();
    let mut ids: Vec<usize> = Vec::with_capacity(local.len());
    for (i, &r) in radii.iter().enumerate() {
        if r <= 0.5 * tol {
            out.fixed.push(i);
        } else {
            ids.push(i);
        }
    }
    let gap = 2.0 * tol;
    // One label at a time (labels in id order, points in index order within each).
    let by_label: Vec<Vec<usize>> = match labels {
        None => vec![ids],
        Some(l) => {
            let mut sorted = ids;
            sorted.sort_unstable_by_key(|&i| (l[i], i));
            sorted
                .chunk_by(|&a, &b| l[a] == l[b])
                .map(<[usize]>::to_vec)
                .collect()
        }
    };
    let heights: Vec<f64> = local.iter().map(|p| p.z).collect();
    let groups: Vec<Vec<usize>> = by_label
        .iter()
        .flat_map(|ids| {
            if by_z {
                // Points on one ring share the height *and* the radius within the gap.
                group_by(ids, &heights, gap)
                    .iter()
                    .flat_map(|g| group_by(g, &radii, gap))
                    .collect::<Vec<_>>()
            } else {
                group_by(ids, &radii, gap)
            }
        })
        .collect();
    for mut g in groups {
        g.sort_unstable_by_key(|&i| (key(out.angles[i]), i));
        out.rings.push(g);
    }
    out
}

/// What KMP says about one ring.
#[derive(Clone, Debug)]
struct RingSym {
    /// Minimal shift of the rotation symmetry (divides the ring length).
    period: usize,
    /// One mirror: `j ↦ c − j` on the ring positions, with its axis angle (mod π).
    mirror: Option<(usize, f64)>,
    /// Angular noise allowance of this ring (radians).
    angle_slack: f64,
}

fn analyse_ring(
    local: &[DVec3],
    angles: &[f64],
    ring: &[usize],
    tol: f64,
    angle_tol: f64,
) -> RingSym {
    let len = ring.len();
    let r_min = ring
        .iter()
        .map(|&i| radius(local[i]))
        .fold(f64::INFINITY, f64::min);
    // A point displaced by ≤ tol at radius r turns by ≤ asin(tol / r); a difference of two
    // angles compared with another difference of two angles moves by ≤ 4 such turns.
    let turn = (tol / r_min).min(1.0).asin();
    let angle_slack = angle_tol + 4.0 * turn;
    let diffs: Vec<f64> = (0..len)
        .map(|j| {
            let a = angles[ring[j]];
            if j + 1 < len {
                angles[ring[j + 1]] - a
            } else {
                angles[ring[0]] + TAU - a
            }
        })
        .collect();
    let labels = linear_labels(&diffs, angle_slack);
    let eq = |a: &u32, b: &u32| a == b;
    let fail = kmp::failure(&labels, &eq);
    let period = kmp::period_from_failure(&fail);
    // Reversed encoding, built by rearranging: R_j = δ_{len−1−j}. S_i = R_{i−c} ⇔ j ↦ c − j.
    let rev = |j: usize| labels[len - 1 - j];
    let mirror = kmp::first_cyclic_match_by(len, rev, &labels, &fail, eq).map(|k| {
        let c = (len - k) % len;
        let pairs = (0..len).map(|j| (local[ring[j]], local[ring[(c + len - j) % len]]));
        (c, group::fit_mirror_angle(pairs))
    });
    RingSym {
        period,
        mirror,
        angle_slack: angle_tol + 2.0 * turn,
    }
}

/// Finds the largest verified group C_k / D_k of the ring structure whose generators also
/// satisfy `extra`. Never fails: C_1 (the identity) always verifies.
pub fn search(
    local: &[DVec3],
    rings: &Rings,
    tol: f64,
    angle_tol: f64,
    extra: &dyn Fn(&[u32]) -> bool,
) -> Found {
    let n = local.len();
    let syms: Vec<RingSym> = rings
        .rings
        .iter()
        .map(|r| analyse_ring(local, &rings.angles, r, tol, angle_tol))
        .collect();
    let orders: Vec<usize> = rings
        .rings
        .iter()
        .zip(&syms)
        .map(|(r, s)| r.len() / s.period.max(1))
        .collect();
    let big_k = orders.iter().fold(0, |g, &k| group::gcd(g, k)).max(1);

    // Mirror lines common to all rings, from the ring with the fewest (and, among those,
    // the best-defined axis: a ring of one point near the centre has a poor angle).
    let mut axes: Vec<f64> = Vec::new();
    if syms.iter().all(|s| s.mirror.is_some())
        && let Some(reference) = (0..syms.len()).min_by(|&i, &j| {
            (orders[i], syms[i].angle_slack, i)
                .partial_cmp(&(orders[j], syms[j].angle_slack, j))
                .unwrap_or(std::cmp::Ordering::Equal)
        })
        && let Some((_, psi_ref)) = syms[reference].mirror
    {
        let k_ref = orders[reference];
        let ref_slack = syms[reference].angle_slack;
        for m in 0..k_ref {
            let psi = psi_ref + PI * m as f64 / k_ref as f64;
            // Both axes are estimates: allow for the error of each.
            let common = syms.iter().zip(&orders).all(|(s, &k)| {
                s.mirror.is_some_and(|(_, psi_r)| {
                    group::dist_to_multiple(psi - psi_r, PI / k as f64) <= s.angle_slack + ref_slack
                })
            });
            if common {
                axes.push(psi);
            }
        }
    }
    if rings.rings.is_empty() {
        // Only centre points: every line through the centre is a mirror; report one.
        axes.push(0.0);
    }

    for k in group::divisors_desc(big_k) {
        let mut perm_r = group::identity(n);
        for ring in &rings.rings {
            let len = ring.len();
            let shift = len / k;
            for j in 0..len {
                perm_r[ring[j]] = ring[(j + shift) % len] as u32;
            }
        }
        if k > 1 && !extra(&perm_r) {
            continue;
        }
        // Distinct mirror candidates modulo π/k (D_k has k mirrors, π/k apart).
        let mut tried: Vec<f64> = Vec::new();
        let mirrors = axes
            .iter()
            .filter(|&&psi| {
                let key = psi.rem_euclid(PI / k as f64);
                let new = !tried
                    .iter()
                    .any(|&t| group::dist_to_multiple(t - key, PI / k as f64) <= 1e-9);
                if new {
                    tried.push(key);
                }
                new
            })
            .map(|&psi| {
                let mut perm_s = group::identity(n);
                for ((ring, s), &k_r) in rings.rings.iter().zip(&syms).zip(&orders) {
                    let Some((c0, psi_r)) = s.mirror else {
                        continue;
                    };
                    let len = ring.len();
                    // s_ψ = R(2(ψ − ψ_r)) ∘ s_{ψ_r}, and 2(ψ − ψ_r) is m ring steps of 2π/k_r.
                    let steps = ((psi - psi_r) / (PI / k_r as f64)).round() as i64;
                    let m = steps.rem_euclid(k_r as i64) as usize;
                    let c = (c0 + m * s.period) % len;
                    for j in 0..len {
                        perm_s[ring[j]] = ring[(c + len - j) % len] as u32;
                    }
                }
                perm_s
            })
            .filter(|perm_s| extra(perm_s));
        // The axis is refitted on all points: the reference ring's own axis can be far off
        // (a ring of one point near the centre has a poorly defined angle).
        let mirrors = mirrors.map(group::Perm::Table);
        let perm_r = group::Perm::Table(perm_r);
        if let Some(found) = group::verify_rotation_and_mirrors(local, k, perm_r, mirrors, tol) {
            return found;
        }
    }
    // Unreachable in practice (k = 1 always verifies); keep a safe answer anyway.
    Found::trivial(n)
}
