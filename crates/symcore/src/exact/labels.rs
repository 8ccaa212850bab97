//! Real-valued symbols → integer labels, so that KMP compares with plain equality.
//!
//! Comparing reals "within a tolerance" is not transitive, and KMP silently misses matches
//! when its comparison is not an equivalence relation. Single-linkage clustering of the
//! sorted values restores transitivity: two values whose difference is at most `gap` always
//! land in the same cluster (every gap between them in sorted order is ≤ `gap`), so a true
//! symmetry (whose symbols differ by less than the bound) is never missed. Chains of close
//! values may merge clusters that should differ; that only adds candidates, and every
//! candidate is verified geometrically before it is reported.

/// Sort key of a finite `f64`, monotone in the value (sign-magnitude → two's complement).
fn key(v: f64) -> u64 {
    let b = v.to_bits();
    if b >> 63 == 1 { !b } else { b | (1 << 63) }
}

/// Labels with single linkage: sorted neighbours closer than or equal to `gap` share a
/// label. Labels are numbered in increasing value order, so the result is deterministic.
/// Non-finite values get a label of their own each (they never match anything).
pub fn linear_labels(values: &[f64], gap: f64) -> Vec<u32> {
    let mut order: Vec<(u64, u32)> = values
        .iter()
        .enumerate()
        .map(|(i, &v)| (key(v), i as u32))
        .collect();
    order.sort_unstable();
    let mut labels = vec![0u32; values.len()];
    let mut label = 0u32;
    let mut prev: Option<f64> = None;
    for &(_, i) in &order {
        let v = values[i as usize];
        if let Some(p) = prev
            && !(v.is_finite() && p.is_finite() && v - p <= gap)
        {
            label += 1;
        }
        labels[i as usize] = label;
        prev = Some(v);
    }
    labels
}

/// Like [`linear_labels`] for angles in `[−π, π]`: the lowest and the highest cluster also
/// merge when they are within `gap` across the ±π wrap.
pub fn circular_labels(values: &[f64], gap: f64) -> Vec<u32> {
    let mut labels = linear_labels(values, gap);
    let finite = || values.iter().copied().filter(|v| v.is_finite());
    let (lo, hi) = (
        finite().fold(f64::INFINITY, f64::min),
        finite().fold(f64::NEG_INFINITY, f64::max),
    );
    if lo.is_finite() && hi.is_finite() && lo + std::f64::consts::TAU - hi <= gap {
        let top = labels
            .iter()
            .zip(values)
            .filter(|(_, v)| **v == hi)
            .map(|(l, _)| *l)
            .next();
        let bottom = labels
            .iter()
            .zip(values)
            .filter(|(_, v)| **v == lo)
            .map(|(l, _)| *l)
            .next();
        if let (Some(top), Some(bottom)) = (top, bottom) {
            for l in &mut labels {
                if *l == top {
                    *l = bottom;
                }
            }
        }
    }
    labels
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn close_values_share_a_label_and_chains_merge() {
        let l = linear_labels(&[1.0, 1.05, 3.0, 1.1, -2.0, 3.04], 0.06);
        assert_eq!(l, vec![1, 1, 2, 1, 0, 2]);
        assert_eq!(linear_labels(&[], 1.0), Vec::<u32>::new());
        let l = linear_labels(&[0.0, f64::NAN, 0.0], 0.1);
        assert_eq!(l[0], l[2]);
        assert_ne!(l[0], l[1]);
    }

    #[test]
    fn wrap_around_merges_at_pi() {
        let pi = std::f64::consts::PI;
        let l = circular_labels(&[pi - 1e-4, 0.0, -pi + 1e-4], 1e-3);
        assert_eq!(l[0], l[2]);
        assert_ne!(l[0], l[1]);
        let l = circular_labels(&[pi - 0.1, -pi + 0.1], 1e-3);
        assert_ne!(l[0], l[1]);
    }

    #[test]
    fn pairs_within_gap_always_share_a_label() {
        // Random values: any pair within `gap` must be co-labelled (the no-miss property).
        let mut s = 3u64;
        let mut r = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        for _ in 0..200 {
            let v: Vec<f64> = (0..30).map(|_| r() * 4.0 - 2.0).collect();
            let gap = r() * 0.2;
            let l = linear_labels(&v, gap);
            for i in 0..v.len() {
                for j in 0..v.len() {
                    if (v[i] - v[j]).abs() <= gap {
                        assert_eq!(l[i], l[j]);
                    }
                }
            }
        }
    }
}
