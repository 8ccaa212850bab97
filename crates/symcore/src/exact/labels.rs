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
///
/// O(n) expected when the values fall into few buckets of width `gap` (a symmetric shape
/// has few distinct symbols): values are hashed into buckets of width `gap·(1 + 10⁻⁴)`,
/// only the distinct buckets are sorted, and neighbouring buckets are linked when the gap
/// between them is at most `gap`. Two values within `gap` fall into the same or adjacent
/// buckets, so they always share a label; values merely in the same bucket (at most
/// `gap·(1 + 10⁻⁴)` apart) may share one too, which only adds candidates.
pub fn linear_labels(values: &[f64], gap: f64) -> Vec<u32> {
    labels_and_count(values, gap).0
}

/// What a labelling found: per value its label, the number of labels of finite values
/// (they are `0..count`, in value order; non-finite values come after), and the smallest
/// and largest finite value.
struct Labelled {
    labels: Vec<u32>,
    count: u32,
    lo: f64,
    hi: f64,
}

/// Bucket ids are `(v − v₀)/width` with a relative error of a few ulps; below this many
/// buckets that error stays far below the width's slack [`SLACK`], so two values within
/// `gap` are never two buckets apart. Beyond it, the values are sorted instead.
const MAX_BUCKETS: f64 = 1e10;
/// Bucket width = `gap · (1 + SLACK)`.
const SLACK: f64 = 1e-4;
/// Added to bucket coordinates before truncating them.
const OFFSET: f64 = (1u64 << 34) as f64;

fn labels_and_count(values: &[f64], gap: f64) -> (Vec<u32>, u32) {
    let l = labelled(values, gap);
    (l.labels, l.count)
}

fn labelled(values: &[f64], gap: f64) -> Labelled {
    let origin = values.iter().copied().find(|v| v.is_finite());
    match origin {
        // Few values: sorting them is cheaper than setting up a table.
        Some(v0) if gap > 0.0 && values.len() > 64 => {
            bucket_labels(values, gap, v0).unwrap_or_else(|| sorted_labels(values, gap))
        }
        _ => sorted_labels(values, gap),
    }
}

/// Single linkage by sorting every value (the general fallback).
fn sorted_labels(values: &[f64], gap: f64) -> Labelled {
    let mut order: Vec<(u64, u32)> = values
        .iter()
        .enumerate()
        .filter(|(_, v)| v.is_finite())
        .map(|(i, &v)| (key(v), i as u32))
        .collect();
    order.sort_unstable();
    let mut labels = vec![u32::MAX; values.len()];
    let mut label = 0u32;
    let mut prev: Option<f64> = None;
    for &(_, i) in &order {
        let v = values[i as usize];
        if let Some(p) = prev
            && v - p > gap
        {
            label += 1;
        }
        labels[i as usize] = label;
        prev = Some(v);
    }
    let count = if order.is_empty() { 0 } else { label + 1 };
    for (extra, l) in (count..).zip(labels.iter_mut().filter(|l| **l == u32::MAX)) {
        *l = extra;
    }
    let value = |o: Option<&(u64, u32)>| o.map(|&(_, i)| values[i as usize]);
    Labelled {
        labels,
        count,
        lo: value(order.first()).unwrap_or(f64::NAN),
        hi: value(order.last()).unwrap_or(f64::NAN),
    }
}

/// Open-addressing hash table from bucket id to a dense slot number.
struct Buckets {
    keys: Vec<i64>,
    slots: Vec<u32>,
    mask: usize,
    /// Per slot: bucket id, smallest and largest value.
    ids: Vec<i64>,
    min: Vec<f64>,
    max: Vec<f64>,
}

impl Buckets {
    const EMPTY: i64 = i64::MIN;

    fn new() -> Self {
        Self {
            keys: vec![Self::EMPTY; 64],
            slots: vec![0; 64],
            mask: 63,
            ids: Vec::new(),
            min: Vec::new(),
            max: Vec::new(),
        }
    }

    fn home(&self, id: i64) -> usize {
        ((id as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15) >> 32) as usize & self.mask
    }

    /// The slot of bucket `id`, created if new.
    fn insert(&mut self, id: i64) -> u32 {
        let mut h = self.home(id);
        loop {
            let k = self.keys[h];
            if k == id {
                return self.slots[h];
            }
            if k == Self::EMPTY {
                break;
            }
            h = (h + 1) & self.mask;
        }
        let s = self.ids.len() as u32;
        self.keys[h] = id;
        self.slots[h] = s;
        self.ids.push(id);
        self.min.push(f64::INFINITY);
        self.max.push(f64::NEG_INFINITY);
        if 2 * self.ids.len() > self.keys.len() {
            self.grow();
        }
        s
    }

    /// Records values in `[lo, hi]` in slot `s`.
    fn note(&mut self, s: u32, lo: f64, hi: f64) {
        let s = s as usize;
        self.min[s] = self.min[s].min(lo);
        self.max[s] = self.max[s].max(hi);
    }

    fn grow(&mut self) {
        let size = 2 * self.keys.len();
        self.keys = vec![Self::EMPTY; size];
        self.slots = vec![0; size];
        self.mask = size - 1;
        for (s, &id) in self.ids.iter().enumerate() {
            let mut h = self.home(id);
            while self.keys[h] != Self::EMPTY {
                h = (h + 1) & self.mask;
            }
            self.keys[h] = id;
            self.slots[h] = s as u32;
        }
    }
}

/// Single linkage through buckets of width `gap·(1 + SLACK)` counted from `v0` (see
/// [`linear_labels`]); `None` when the values span more than [`MAX_BUCKETS`].
fn bucket_labels(values: &[f64], gap: f64, v0: f64) -> Option<Labelled> {
    let inv = 1.0 / (gap * (1.0 + SLACK));
    let mut table = Buckets::new();
    // The current run of values in one bucket (consecutive symbols often share one).
    let (mut cur_id, mut cur_slot) = (i64::MIN, u32::MAX);
    let (mut cmin, mut cmax) = (f64::INFINITY, f64::NEG_INFINITY);
    let mut too_wide = false;
    let mut slot: Vec<u32> = values
        .iter()
        .map(|&v| {
            let x = (v - v0) * inv;
            // (NaN-safe: a non-finite x is out of range too.)
            if x.abs().partial_cmp(&MAX_BUCKETS) != Some(std::cmp::Ordering::Less) {
                too_wide |= v.is_finite();
                return u32::MAX;
            }
            // Shifted to be positive, so truncation is the floor (2³⁴ > MAX_BUCKETS; its
            // rounding, ≤ 2⁻¹⁸ of a bucket, is also far below SLACK).
            let id = (x + OFFSET) as i64;
            if id != cur_id {
                if cur_slot != u32::MAX {
                    table.note(cur_slot, cmin, cmax);
                }
                cur_slot = table.insert(id);
                cur_id = id;
                (cmin, cmax) = (v, v);
            } else {
                if v < cmin {
                    cmin = v;
                }
                if v > cmax {
                    cmax = v;
                }
            }
            cur_slot
        })
        .collect();
    if too_wide {
        return None;
    }
    if cur_slot != u32::MAX {
        table.note(cur_slot, cmin, cmax);
    }
    let mut order: Vec<u32> = (0..table.ids.len() as u32).collect();
    order.sort_unstable_by_key(|&s| table.ids[s as usize]);
    let mut label_of = vec![0u32; order.len()];
    let mut label = 0u32;
    for (t, &s) in order.iter().enumerate() {
        if t > 0 {
            let (p, s) = (order[t - 1] as usize, s as usize);
            let linked = table.ids[s] == table.ids[p] + 1 && table.min[s] - table.max[p] <= gap;
            if !linked {
                label += 1;
            }
        }
        label_of[s as usize] = label;
    }
    let count = if order.is_empty() { 0 } else { label + 1 };
    let mut extra = count;
    for l in &mut slot {
        *l = match label_of.get(*l as usize) {
            Some(&lab) => lab,
            None => {
                extra += 1;
                extra - 1
            }
        };
    }
    let (lo, hi) = match (order.first(), order.last()) {
        (Some(&a), Some(&b)) => (table.min[a as usize], table.max[b as usize]),
        _ => (f64::NAN, f64::NAN),
    };
    Some(Labelled {
        labels: slot,
        count,
        lo,
        hi,
    })
}

/// Like [`linear_labels`] for angles (or any circular quantity) in `[−period/2,
/// period/2]`: the lowest and the highest cluster also merge when they are within `gap`
/// across the wrap.
pub fn circular_labels_with_period(values: &[f64], gap: f64, period: f64) -> Vec<u32> {
    let Labelled {
        mut labels,
        count,
        lo,
        hi,
    } = labelled(values, gap);
    if count < 2 {
        return labels;
    }
    if lo + period - hi <= gap {
        // The highest cluster is label count − 1, the lowest 0.
        for l in &mut labels {
            if *l == count - 1 {
                *l = 0;
            }
        }
    }
    labels
}

/// [`circular_labels_with_period`] for angles in radians, `[−π, π]`.
#[cfg(test)]
pub fn circular_labels(values: &[f64], gap: f64) -> Vec<u32> {
    circular_labels_with_period(values, gap, std::f64::consts::TAU)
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
    fn buckets_agree_with_sorting() {
        // The hashed buckets give the partition of plain sorted single linkage, in the same
        // order.
        let mut s = 11u64;
        let mut r = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut compared = 0;
        for case in 0..300 {
            let n = 65 + case % 200;
            let v: Vec<f64> = (0..n).map(|_| (r() * 8.0 - 4.0).powi(3)).collect();
            let gap = r() * 0.3;
            // Skip the rare sets with a sorted gap inside the bucket slack, where the
            // buckets may (harmlessly) merge two clusters.
            let mut sorted = v.clone();
            sorted.sort_by(f64::total_cmp);
            if sorted
                .windows(2)
                .any(|w| w[1] - w[0] > gap && w[1] - w[0] <= gap * (1.0 + 2.0 * SLACK))
            {
                continue;
            }
            compared += 1;
            let (a, ca) = labels_and_count(&v, gap);
            let b = sorted_labels(&v, gap);
            assert_eq!((a, ca), (b.labels, b.count), "{v:?} {gap}");
        }
        assert!(compared > 250, "{compared}");
        // Gap 0 and a huge span take the sorting path.
        assert_eq!(linear_labels(&[2.0, 1.0, 2.0], 0.0), vec![1, 0, 1]);
        assert_eq!(
            linear_labels(&[1e300, -1e300, 1e300], 1e-300),
            vec![1, 0, 1]
        );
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
