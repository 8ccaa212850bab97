//! The automatic stage-2 tolerance: the most stable plateau of the symmetry counts.
//!
//! One search per grouping at the top of its scan range ([`super::search`]) gives every
//! candidate permutation with its pair deviation, so the count as a function of the
//! tolerance τ is a step function known exactly: constant on `[vₖ, vₖ₊₁)` between
//! consecutive distinct deviations ([`plateaus`]).
//!
//! What the rule assumes, and why each part is what it is:
//!
//! 1. **τ is one length for the whole set.** It measures how far the input is from exactly
//!    symmetric, which every grouping shares: the groupings are the same points seen at
//!    different merge levels. So one τ is chosen for all analysed groupings
//!    ([`choose_joint`]); the breakpoints of every grouping's curve cut the range into
//!    *joint plateaus* on which no count changes.
//! 2. **τ stays below the unambiguity bound** `T`: half the typical point spacing (the
//!    paper's τ, half the smallest centroid distance, taken at the median point so that one
//!    close pair does not decide it; [`super::AUTO_TOP_SPACING`]), the smallest over the
//!    groupings. Beyond it a point's image could be matched to a neighbour.
//! 3. **Every grouping's reading must be a group** at τ (closure of its permutations), or
//!    it is no symmetry at all.
//! 4. **A tolerance is as stable as its least stable reading.** Each grouping's count holds
//!    on its own plateau around τ; the joint plateau's score is the smallest of those
//!    plateaus' stabilities over the groupings (a step of one grouping does not shorten the
//!    plateaus of the others, but a fragile reading anywhere makes the answer fragile).
//! 5. **Stability is measured on the distances τ applies to.** τ is an allowance on pair
//!    distances; a length has no unit, so only its ratio to those distances means anything,
//!    and the shortest typical distance, the spacing `s = 2T`, is the one it changes most: a
//!    plateau `[a, b)` allows the relative distance changes `1 + τ/s` from `1 + a/s` to
//!    `1 + b/s`, and its stability is the log-width of that range, `ln((s + b)/(s + a))`
//!    ([`stability`]). Far below the spacing this is linear in τ (the identity's plateau
//!    `[0, v₁)` is finite, not infinitely wide as on a plain log scale), near it it is
//!    relative (a doubling of a large τ is a large step).
//! 6. **τ sits at the geometric mean of the chosen plateau's ends** ([`position`]): as far
//!    in ratio from the step below (the largest deviation accepted) as from the step above
//!    (the smallest rejected); on the identity's plateau `[0, v₁)`, halfway.
//!
//! No constant here is fitted to data. On the shared sets (`../shared/data/pointsets/`)
//! and the perturbed hexagon of the tests the choice gives every expected grouping for any
//! scale from `s/8` to `4s` in place of `s` in 5 (a check of the rule, not its source).
//!
use super::group::is_group;
use serde::Serialize;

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

/// The stability of the plateau `[lo, hi)` measured from the resolution `r`:
/// `ln((r + hi)/(r + lo))`.
pub fn stability(lo: f64, hi: f64, r: f64) -> f64 {
    ((hi + r) / (lo + r)).ln()
}

/// The tolerance inside `[lo, hi)`: the geometric mean of its ends, or `hi / 2` when
/// `lo = 0`.
pub fn position(lo: f64, hi: f64) -> f64 {
    let t = if lo > 0.0 { (lo * hi).sqrt() } else { 0.5 * hi };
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

/// Picks one tolerance for all `curves`: the joint plateau below the smallest scan top on
/// which every grouping's permutations form a group, with the largest score (the smallest
/// stability of the groupings' own plateaus there; module docs). `None` when there is no
/// curve.
pub fn choose_joint(curves: &mut [Curve<'_>]) -> Option<Choice> {
    let top = curves.iter().map(|c| c.top).fold(f64::INFINITY, f64::min);
    if !top.is_finite() {
        return None;
    }
    // Four points enter every pair deviation, so the top deviation T stands for point
    // displacements of T/4: below that the scale is linear (module docs, 5).
    let floor = top / 4.0;
    let mut cuts: Vec<f64> = curves
        .iter()
        .flat_map(|c| c.sweep.iter().map(|p| p.tolerance[0]))
        .filter(|&v| v < top)
        .chain([0.0, top])
        .collect();
    cuts.sort_by(f64::total_cmp);
    cuts.dedup();
    // Each joint plateau with its score: the least stable reading over the groupings.
    let score = |lo: f64| {
        curves
            .iter()
            .map(|c| {
                let own = plateau_at(c.sweep, lo).map_or([0.0, top], |k| c.sweep[k].tolerance);
                stability(own[0], own[1].min(top), floor)
            })
            .fold(f64::INFINITY, f64::min)
    };
    let mut joint: Vec<(f64, f64, f64)> =
        cuts.windows(2).map(|w| (w[0], w[1], score(w[0]))).collect();
    // Best score first; ties to the smaller tolerance.
    joint.sort_by(|a, b| b.2.total_cmp(&a.2).then(a.0.total_cmp(&b.0)));
    for &(lo, hi, _) in &joint {
        let all_closed = curves.iter_mut().all(|c| match plateau_at(c.sweep, lo) {
            Some(k) => closed_at(c, k),
            None => true,
        });
        if all_closed {
            return Some(Choice {
                eps: position(lo, hi),
                plateau: [lo, hi],
            });
        }
    }
    // The identity alone is always a group, so [0, first deviation) qualifies; this is
    // reached only when a curve is empty.
    joint.first().map(|&(lo, hi, _)| Choice {
        eps: position(lo, hi),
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
        // {e, s} on [0.04, 0.28) against {e, s, t, u} on [0.32, 0.59), wider in absolute
        // length but nearer the spacing 1.18, where widths are relative: the pentagon's
        // 4-point grouping.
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
