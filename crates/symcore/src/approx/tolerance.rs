//! The automatic stage-2 tolerance: the most stable plateau of the symmetry counts.
//!
//! One search per grouping at the top of its scan range ([`super::search`]) gives every
//! candidate permutation with its pair deviation, so the count as a function of the
//! tolerance τ is a step function known exactly: constant on `[vₖ, vₖ₊₁)` between
//! consecutive distinct deviations ([`plateaus`]).
//!
//! **One tolerance for the whole set.** τ measures how far the input is from exactly
//! symmetric (its noise), which every grouping of the set shares: the groupings are the same
//! points seen at different merge levels. So τ is chosen once, on the *joint* curve of all
//! analysed groupings ([`choose_joint`]): the breakpoints of every grouping's curve cut
//! `[0, top)` into joint plateaus on which no count changes, where `top` is the smallest scan
//! top (half the smallest typical point spacing, beyond which matching is ambiguous for
//! some grouping). A joint plateau qualifies when every grouping's permutations form a
//! group on it; the widest qualifying one wins.
//!
//! **Stability on a soft log scale.** Width is measured as `ln((hi + τ₀)/(lo + τ₀))` with
//! `τ₀ =` [`SOFT_FLOOR_OF_TOP`]` · top`. Far above τ₀ this is the log scale (a tolerance is a
//! length with no natural unit, so doubling it is the same step at any size; an absolute
//! width would favour the wide but flimsy plateaus high up, where a pentagon's four
//! centroids pass for a square); far below τ₀ it is linear, so the identity's plateau
//! `[0, v₁)` has a finite width instead of an infinite one. τ₀ sets where "noise" ends: the
//! shared Table 1 sets (noise about 1% of the edge) give every expected grouping for τ₀
//! from 0.15 to 1.5 times `top`; the planted property tests (noise 0.2%, where a second,
//! spurious D2d appears over S4 at 60 times the noise) need at most 0.35. 0.25 lies inside
//! both ranges.
//!
//! Inside the chosen plateau τ sits a quarter of the way up on the same scale
//! ([`PLATEAU_POSITION`]): away from both steps, and low, which keeps the isometry
//! de-duplication (maps agreeing within 2τ merge) conservative.

use super::group::is_group;
use serde::Serialize;

/// Where in the chosen plateau `[lo, hi)` the tolerance is put, as a fraction of its width
/// on the soft log scale.
pub const PLATEAU_POSITION: f64 = 0.25;

/// `τ₀` of the soft log scale as a fraction of the joint scan top.
pub const SOFT_FLOOR_OF_TOP: f64 = 0.25;

/// One step of the count-versus-tolerance curve.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Plateau {
    /// `[lo, hi)`: tolerances giving this count.
    pub tolerance: [f64; 2],
    /// Number of permutations on the plateau.
    pub permutations: usize,
    /// Whether they form a group (`None` = not checked: a more stable plateau was chosen first).
    pub closed: Option<bool>,
}

/// The plateaus of a sorted list of pair deviations, up to `top`.
pub fn plateaus(devs_sorted: &[f64], top: f64) -> Vec<Plateau> {
    let mut out = Vec::new();
    let mut k = 0;
    while k < devs_sorted.len() {
        let v = devs_sorted[k];
        let mut e = k;
        while e < devs_sorted.len() && devs_sorted[e] == v {
            e += 1;
        }
        let hi = devs_sorted.get(e).copied().unwrap_or(top).max(v);
        out.push(Plateau {
            tolerance: [v, hi],
            permutations: e,
            closed: None,
        });
        k = e;
    }
    out
}

/// One grouping's curve, as [`choose_joint`] reads it.
pub struct Curve<'a> {
    /// Its plateaus ([`plateaus`]); `closed` is filled in for those checked.
    pub sweep: &'a mut Vec<Plateau>,
    /// Its permutations in increasing pair deviation (plateau `k` holds the first
    /// `sweep[k].permutations`).
    pub perms_by_dev: Vec<&'a [u32]>,
    /// The top of its scan.
    pub top: f64,
}

/// The soft-log width of `[lo, hi)`.
pub fn stability(lo: f64, hi: f64, tau0: f64) -> f64 {
    ((hi + tau0) / (lo + tau0)).ln()
}

/// The tolerance inside `[lo, hi)`: [`PLATEAU_POSITION`] of the way up on the soft log scale.
pub fn position(lo: f64, hi: f64, tau0: f64) -> f64 {
    let t = (lo + tau0) * ((hi + tau0) / (lo + tau0)).powf(PLATEAU_POSITION) - tau0;
    t.clamp(lo, hi)
}

/// Index of the plateau of `sweep` containing `t` (the last one starting at or below it).
pub fn plateau_at(sweep: &[Plateau], t: f64) -> Option<usize> {
    sweep
        .partition_point(|p| p.tolerance[0] <= t)
        .checked_sub(1)
}

fn closed_at(c: &mut Curve<'_>, k: usize) -> bool {
    if let Some(x) = c.sweep[k].closed {
        return x;
    }
    let n = c.sweep[k].permutations.min(c.perms_by_dev.len());
    let x = is_group(&c.perms_by_dev[..n]);
    c.sweep[k].closed = Some(x);
    x
}

/// The chosen set-wide tolerance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Choice {
    /// The tolerance.
    pub eps: f64,
    /// The joint plateau it lies on (no grouping's count changes inside).
    pub plateau: [f64; 2],
}

/// Picks one tolerance for all `curves`: the most stable joint plateau below the smallest
/// scan top on which every grouping's permutations form a group (module docs). `None` when
/// there is no curve.
pub fn choose_joint(curves: &mut [Curve<'_>]) -> Option<Choice> {
    let top = curves.iter().map(|c| c.top).fold(f64::INFINITY, f64::min);
    if !top.is_finite() {
        return None;
    }
    let tau0 = SOFT_FLOOR_OF_TOP * top;
    let mut cuts: Vec<f64> = curves
        .iter()
        .flat_map(|c| c.sweep.iter().map(|p| p.tolerance[0]))
        .filter(|&v| v < top)
        .chain([0.0, top])
        .collect();
    cuts.sort_by(f64::total_cmp);
    cuts.dedup();
    let mut joint: Vec<(f64, f64)> = cuts.windows(2).map(|w| (w[0], w[1])).collect();
    // Most stable first; ties to the smaller tolerance.
    joint.sort_by(|a, b| {
        stability(b.0, b.1, tau0)
            .total_cmp(&stability(a.0, a.1, tau0))
            .then(a.0.total_cmp(&b.0))
    });
    for &(lo, hi) in &joint {
        let all_closed = curves.iter_mut().all(|c| match plateau_at(c.sweep, lo) {
            Some(k) => closed_at(c, k),
            None => true,
        });
        if all_closed {
            return Some(Choice {
                eps: position(lo, hi, tau0),
                plateau: [lo, hi],
            });
        }
    }
    // The identity alone is always a group, so [0, first deviation) qualifies; this is
    // reached only when a curve is empty.
    joint.first().map(|&(lo, hi)| Choice {
        eps: position(lo, hi, tau0),
        plateau: [lo, hi],
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plateaus_are_the_steps_of_the_count() {
        let p = plateaus(&[0.0, 0.1, 0.1, 0.3], 1.0);
        let got: Vec<([f64; 2], usize)> = p.iter().map(|p| (p.tolerance, p.permutations)).collect();
        assert_eq!(got, vec![([0.0, 0.1], 1), ([0.1, 0.3], 3), ([0.3, 1.0], 4)]);
    }

    #[test]
    fn the_most_stable_closed_plateau_wins() {
        // identity, a swap, and a 3-cycle: {e, swap} is a group, {e, swap, 3-cycle} is not.
        let e: &[u32] = &[0, 1, 2];
        let s: &[u32] = &[1, 0, 2];
        let c: &[u32] = &[1, 2, 0];
        let mut p = plateaus(&[0.0, 0.05, 0.3], 1.0);
        let mut curves = [Curve {
            sweep: &mut p,
            perms_by_dev: vec![e, s, c],
            top: 1.0,
        }];
        let got = choose_joint(&mut curves).map(|c| c.plateau);
        assert_eq!(got, Some([0.05, 0.3]));
        assert_eq!(p[2].closed, Some(false));
    }

    #[test]
    fn a_wide_plateau_high_up_loses_to_a_long_one_on_the_log_scale() {
        // {e, s} on [0.04, 0.28) (ratio 7) against {e, s, t, u} on [0.32, 0.59), wider in
        // absolute length but less than a doubling: the pentagon's 4-point grouping.
        let e: &[u32] = &[0, 1, 2, 3];
        let s: &[u32] = &[1, 0, 2, 3];
        let t: &[u32] = &[0, 1, 3, 2];
        let u: &[u32] = &[1, 0, 3, 2];
        let mut p = plateaus(&[0.0, 0.04, 0.28, 0.32], 0.59);
        let mut curves = [Curve {
            sweep: &mut p,
            perms_by_dev: vec![e, s, t, u],
            top: 0.59,
        }];
        let got = choose_joint(&mut curves).map(|c| c.plateau);
        assert_eq!(got, Some([0.04, 0.28]));
    }

    #[test]
    fn the_tolerance_is_shared_by_the_groupings() {
        // Grouping A alone would pick [0.05, 1.0); grouping B changes at 0.3 and its
        // permutations are not a group above it, so the joint choice is [0.05, 0.3).
        let e: &[u32] = &[0, 1];
        let s: &[u32] = &[1, 0];
        let e3: &[u32] = &[0, 1, 2];
        let c3: &[u32] = &[1, 2, 0];
        let mut a = plateaus(&[0.0, 0.05], 1.0);
        let mut b = plateaus(&[0.0, 0.3], 1.0);
        let mut curves = [
            Curve {
                sweep: &mut a,
                perms_by_dev: vec![e, s],
                top: 1.0,
            },
            Curve {
                sweep: &mut b,
                perms_by_dev: vec![e3, c3],
                top: 1.0,
            },
        ];
        let got = choose_joint(&mut curves).map(|c| c.plateau);
        assert_eq!(got, Some([0.05, 0.3]));
    }
}
