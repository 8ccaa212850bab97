//! The automatic stage-2 tolerance: the widest plateau of the symmetry count.
//!
//! One search at the top of the range ([`super::search`]) gives every candidate permutation
//! with its pair deviation, so the count as a function of the tolerance τ is a step function
//! known exactly: it is constant on `[vₖ, vₖ₊₁)` between consecutive distinct deviations.
//! The chosen τ lies on the widest such plateau (in absolute length) whose permutations form
//! a group; ties go to the smaller tolerance. Inside the plateau τ sits a quarter of the way
//! up ([`PLATEAU_POSITION`]), away from both steps.

use super::group::compose_table;
use serde::Serialize;

/// Where in the chosen plateau `[lo, hi)` the tolerance is put: `lo + 0.25 (hi − lo)`.
/// Any point inside gives the same permutations; a low point keeps the isometry
/// de-duplication (which merges maps agreeing within 2τ) conservative.
pub const PLATEAU_POSITION: f64 = 0.25;

/// One step of the count-versus-tolerance curve.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Plateau {
    /// `[lo, hi)`: tolerances giving this count.
    pub tolerance: [f64; 2],
    /// Number of permutations on the plateau.
    pub permutations: usize,
    /// Whether they form a group (`None` = not checked: a wider plateau was chosen first).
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

/// Picks the widest plateau whose permutations (the first `permutations` of `perms_by_dev`)
/// form a group, filling in `closed` for the plateaus checked. Returns its index, and
/// whether it is closed (if none is, the widest is returned with `false`).
pub fn choose(plats: &mut [Plateau], perms_by_dev: &[&[u32]]) -> Option<(usize, bool)> {
    let mut order: Vec<usize> = (0..plats.len()).collect();
    order.sort_by(|&a, &b| {
        let wa = plats[a].tolerance[1] - plats[a].tolerance[0];
        let wb = plats[b].tolerance[1] - plats[b].tolerance[0];
        wb.total_cmp(&wa).then(a.cmp(&b))
    });
    for &k in &order {
        let n = plats[k].permutations.min(perms_by_dev.len());
        let closed = compose_table(&perms_by_dev[..n]).is_some();
        plats[k].closed = Some(closed);
        if closed {
            return Some((k, true));
        }
    }
    order.first().map(|&k| (k, false))
}

/// The tolerance used inside a plateau.
pub fn position(p: &Plateau) -> f64 {
    p.tolerance[0] + PLATEAU_POSITION * (p.tolerance[1] - p.tolerance[0])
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
    fn the_widest_closed_plateau_wins() {
        // identity, a swap, and a 3-cycle: {e, swap} is a group, {e, swap, 3-cycle} is not.
        let e: &[u32] = &[0, 1, 2];
        let s: &[u32] = &[1, 0, 2];
        let c: &[u32] = &[1, 2, 0];
        let mut p = plateaus(&[0.0, 0.05, 0.3], 5.0);
        let (k, closed) = choose(&mut p, &[e, s, c]).unwrap_or((99, false));
        assert_eq!((k, closed), (1, true));
        assert_eq!(p[2].closed, Some(false));
    }
}
