//! Stage 1: consistent tolerance levels by union-find over the sorted pair distances.
//!
//! All pairs are sorted by distance and merged one *level* at a time (distances equal within
//! [`TIE_REL`] form one level). The partition after a level is *consistent* when every class
//! is a complete graph of the pairs merged so far, i.e. every two points of a class are at
//! most the level's distance apart and every two points of different classes further. Each
//! consistent level is a [`Grouping`]: its classes replaced by their centroids, valid for
//! tolerances in `[distance just merged, next distance)`.
//!
//! **Labels.** Points with different labels are never merged (the paper: features of
//! different types never map onto each other): only pairs of equal labels are sorted and
//! merged, so a class holds one label and consistency is judged within each label (every
//! two points of a class are closer than every two points of one label in different
//! classes).
//!
//! Cost: `O(n² log n)` for the sort, near-constant time per merge.

use glam::DVec3;
use serde::Serialize;

/// Distances equal within this relative amount are one level: sets built with exactly tied
/// edges (the cube's triangles, the prism's pairs) must merge them together, and round-off in
/// the input makes exact equality useless.
pub const TIE_REL: f64 = 1e-9;

/// One consistent grouping.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Grouping {
    /// The distance merged at this level (0 for the raw set).
    pub merge_distance: f64,
    /// The next distance in the sorted list: the grouping holds for tolerances in
    /// `[merge_distance, next_distance)`.
    pub next_distance: f64,
    /// The classes as sorted indices into the input, ordered by their smallest member.
    pub classes: Vec<Vec<usize>>,
    /// The centroid of each class, in the order of `classes`.
    pub centroids: Vec<DVec3>,
    /// Each class's label id (of its points), in the order of `classes`; `None` when the
    /// set is unlabelled.
    pub labels: Option<Vec<u32>>,
}

/// Union-find with per-class node and edge counts.
struct Dsu {
    parent: Vec<usize>,
    nodes: Vec<usize>,
    edges: Vec<usize>,
    /// Classes that are not (yet) complete graphs.
    incomplete: usize,
}

impl Dsu {
    fn new(n: usize) -> Self {
        Self {
            parent: (0..n).collect(),
            nodes: vec![1; n],
            edges: vec![0; n],
            incomplete: 0,
        }
    }

    fn find(&mut self, mut x: usize) -> usize {
        while self.parent[x] != x {
            self.parent[x] = self.parent[self.parent[x]];
            x = self.parent[x];
        }
        x
    }

    fn complete(&self, r: usize) -> bool {
        let m = self.nodes[r];
        self.edges[r] == m * (m - 1) / 2
    }

    fn add_edge(&mut self, a: usize, b: usize) {
        let (ra, rb) = (self.find(a), self.find(b));
        if ra == rb {
            let was = self.complete(ra);
            self.edges[ra] += 1;
            self.update(was, self.complete(ra));
            return;
        }
        let before = usize::from(!self.complete(ra)) + usize::from(!self.complete(rb));
        // Union by size keeps the trees shallow.
        let (big, small) = if self.nodes[ra] >= self.nodes[rb] {
            (ra, rb)
        } else {
            (rb, ra)
        };
        self.parent[small] = big;
        self.nodes[big] += self.nodes[small];
        self.edges[big] += self.edges[small] + 1;
        let after = usize::from(!self.complete(big));
        self.incomplete = self.incomplete + after - before;
    }

    fn update(&mut self, was_complete: bool, is_complete: bool) {
        match (was_complete, is_complete) {
            (true, false) => self.incomplete += 1,
            (false, true) => self.incomplete -= 1,
            _ => {}
        }
    }
}

/// Options of stage 1. The first grouping (merge distance 0) is listed whatever
/// `min_points` and `max_tolerance` say.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GroupingLimits {
    /// Stop after this many groupings.
    pub max_groupings: usize,
    /// Skip groupings with fewer classes than this.
    pub min_points: usize,
    /// Stop at merge distances at or above this absolute length.
    pub max_tolerance: f64,
}

/// All consistent groupings of `points` (with their label ids, if labelled) in increasing
/// merge distance, without the trivial one-class grouping, limited by `limits`. `points`
/// must be finite (checked by the caller).
pub fn consistent_groupings(
    points: &[DVec3],
    labels: Option<&[u32]>,
    limits: GroupingLimits,
) -> Vec<Grouping> {
    let n = points.len();
    let same = |i: usize, j: usize| labels.is_none_or(|l| l[i] == l[j]);
    // Each pair as one integer key `(distance bits, i, j)`: distances are non-negative, so
    // their bits order them as numbers, and integer keys sort several times faster than
    // a comparison of (distance, i, j). The keys are distinct (each pair once), so the
    // unstable sort gives the one order.
    let mut keys: Vec<u128> = Vec::with_capacity(n * n.saturating_sub(1) / 2);
    for i in 0..n {
        for j in i + 1..n {
            if same(i, j) {
                let d = points[i].distance(points[j]);
                keys.push((u128::from(d.to_bits()) << 64) | ((i as u128) << 32) | j as u128);
            }
        }
    }
    let mut keys = SortedKeys::new(keys);
    let dist = |k: u128| f64::from_bits((k >> 64) as u64);
    let mut out = Vec::new();
    let first = keys.get(0).map_or(f64::INFINITY, dist);
    let min_classes = limits.min_points.max(2);
    // The first grouping (the raw set, or the merge of coincident points at distance 0) is
    // always listed, whatever its size: it is the input itself.
    let emit_ok = |classes: usize, lo: f64, out: &Vec<Grouping>| {
        let first = out.is_empty() && lo == 0.0;
        out.len() < limits.max_groupings
            && (first || (classes >= min_classes && lo < limits.max_tolerance))
    };
    if first > 0.0 && emit_ok(n, 0.0, &out) {
        out.push(singletons(points, labels, first));
    }
    let mut dsu = Dsu::new(n);
    let mut classes = n;
    let mut k = 0;
    // Classes only merge, so once there are too few no later level can be listed.
    while let Some(key) = keys.get(k)
        && classes >= min_classes
    {
        let d0 = dist(key);
        if d0 >= limits.max_tolerance || out.len() >= limits.max_groupings {
            break;
        }
        let mut end = k;
        while let Some(e) = keys.get(end)
            && dist(e) - d0 <= TIE_REL * dist(e)
        {
            let (a, b) = ((e >> 32) as u32, e as u32);
            if dsu.find(a as usize) != dsu.find(b as usize) {
                classes -= 1;
            }
            dsu.add_edge(a as usize, b as usize);
            end += 1;
        }
        k = end;
        let Some(next) = keys.get(k).map(dist) else {
            break; // the last level is the trivial one-class grouping
        };
        if dsu.incomplete == 0 && emit_ok(classes, d0, &out) {
            out.push(snapshot(&mut dsu, points, labels, d0, next));
        }
    }
    out
}

/// The pair keys, put in order one block at a time as stage 1 reads them (each block the
/// smallest keys left, selected in linear time, then sorted; blocks double in size): a run
/// that stops early, at the grouping limit or the largest tolerance, sorts only what it
/// read, and a full run costs about one sort.
struct SortedKeys {
    keys: Vec<u128>,
    /// `keys[..sorted]` is in order and holds the smallest keys.
    sorted: usize,
}

/// The first block of [`SortedKeys`].
const FIRST_BLOCK: usize = 4096;

impl SortedKeys {
    fn new(keys: Vec<u128>) -> Self {
        Self { keys, sorted: 0 }
    }

    /// The `k`-th smallest key.
    fn get(&mut self, k: usize) -> Option<u128> {
        while k >= self.sorted && self.sorted < self.keys.len() {
            let rest = &mut self.keys[self.sorted..];
            let block = self.sorted.max(FIRST_BLOCK).min(rest.len());
            if block < rest.len() {
                rest.select_nth_unstable(block - 1);
            }
            rest[..block].sort_unstable();
            self.sorted += block;
        }
        self.keys.get(k).copied()
    }
}

/// The raw set as the first grouping, as [`consistent_groupings`] lists it when no two
/// points of one label coincide (and the limits allow it): every point its own class,
/// valid below the smallest pair distance within a label. `None` when two such points
/// coincide, or no two points share a label. `O(n²)` without a sort, so a caller can start
/// on it before stage 1 ends.
pub fn raw_grouping(points: &[DVec3], labels: Option<&[u32]>) -> Option<Grouping> {
    let mut first = f64::INFINITY;
    for (i, p) in points.iter().enumerate() {
        for (j, q) in points.iter().enumerate().skip(i + 1) {
            if labels.is_none_or(|l| l[i] == l[j]) {
                first = first.min(p.distance(*q));
            }
        }
    }
    (first > 0.0 && first.is_finite()).then(|| singletons(points, labels, first))
}

fn singletons(points: &[DVec3], labels: Option<&[u32]>, next_distance: f64) -> Grouping {
    Grouping {
        merge_distance: 0.0,
        next_distance,
        classes: (0..points.len()).map(|i| vec![i]).collect(),
        centroids: points.to_vec(),
        labels: labels.map(<[u32]>::to_vec),
    }
}

fn snapshot(dsu: &mut Dsu, points: &[DVec3], labels: Option<&[u32]>, lo: f64, hi: f64) -> Grouping {
    let n = points.len();
    let mut slot = vec![usize::MAX; n];
    let mut classes: Vec<Vec<usize>> = Vec::new();
    for i in 0..n {
        let r = dsu.find(i);
        if slot[r] == usize::MAX {
            slot[r] = classes.len();
            classes.push(Vec::new());
        }
        classes[slot[r]].push(i);
    }
    let centroids = classes
        .iter()
        .map(|c| c.iter().map(|&i| points[i]).sum::<DVec3>() / c.len() as f64)
        .collect();
    let labels = labels.map(|l| classes.iter().map(|c| l[c[0]]).collect());
    Grouping {
        merge_distance: lo,
        next_distance: hi,
        classes,
        centroids,
        labels,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn all() -> GroupingLimits {
        GroupingLimits {
            max_groupings: usize::MAX,
            min_points: 2,
            max_tolerance: f64::INFINITY,
        }
    }

    /// Brute force: the partition at a level is consistent iff the "closer than or equal to
    /// d" relation is already transitive (an equivalence).
    fn brute(points: &[DVec3]) -> Vec<(f64, usize)> {
        let n = points.len();
        let mut ds: Vec<f64> = Vec::new();
        for i in 0..n {
            for j in i + 1..n {
                ds.push(points[i].distance(points[j]));
            }
        }
        ds.sort_by(f64::total_cmp);
        ds.dedup();
        let mut out = vec![(0.0, n)];
        for (k, &d) in ds.iter().enumerate() {
            if k + 1 == ds.len() {
                break;
            }
            let close = |i: usize, j: usize| points[i].distance(points[j]) <= d;
            let mut ok = true;
            for i in 0..n {
                for j in 0..n {
                    for l in 0..n {
                        if close(i, j) && close(j, l) && !close(i, l) {
                            ok = false;
                        }
                    }
                }
            }
            if ok {
                let mut seen = vec![false; n];
                let mut c = 0;
                for i in 0..n {
                    if !seen[i] {
                        c += 1;
                        for (j, s) in seen.iter_mut().enumerate() {
                            if close(i, j) {
                                *s = true;
                            }
                        }
                    }
                }
                out.push((d, c));
            }
        }
        out
    }

    #[test]
    fn matches_transitivity_brute_force() {
        let mut s = 12345u64;
        let mut rnd = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        for _ in 0..50 {
            let pts: Vec<DVec3> = (0..7)
                .map(|_| DVec3::new(rnd(), rnd(), rnd() * 0.3))
                .collect();
            let got: Vec<(f64, usize)> = consistent_groupings(&pts, None, all())
                .iter()
                .map(|g| (g.merge_distance, g.classes.len()))
                .collect();
            assert_eq!(got, brute(&pts));
        }
    }

    #[test]
    fn sorted_keys_read_in_order_across_blocks() {
        let mut rng = crate::splitmix::SplitMix64(11);
        // Several blocks, with repeated values (distinct keys in use, but the order must
        // not depend on that).
        let keys: Vec<u128> = (0..5 * FIRST_BLOCK + 123)
            .map(|_| u128::from(rng.next_u64() % 20_000))
            .collect();
        let mut want = keys.clone();
        want.sort_unstable();
        let mut lazy = SortedKeys::new(keys);
        assert_eq!(lazy.get(3), Some(want[3]));
        let got: Vec<u128> = (0..want.len()).map_while(|k| lazy.get(k)).collect();
        assert_eq!(got, want);
        assert_eq!(lazy.get(want.len()), None);
    }

    #[test]
    fn the_raw_grouping_is_what_stage_one_lists_first() {
        let mut rng = crate::splitmix::SplitMix64(7);
        let mut pts: Vec<DVec3> = (0..40)
            .map(|_| DVec3::new(rng.unit(), rng.unit(), rng.unit()))
            .collect();
        let first = consistent_groupings(&pts, None, all()).into_iter().next();
        assert_eq!(raw_grouping(&pts, None), first);
        assert!(raw_grouping(&pts, None).is_some());
        // Two coincident points: stage 1 merges them at distance 0 and lists no raw set.
        pts.push(pts[3]);
        assert_eq!(raw_grouping(&pts, None), None);
        let gs = consistent_groupings(&pts, None, all());
        assert_eq!(gs[0].merge_distance, 0.0);
        assert_eq!(gs[0].centroids.len(), 40);
    }

    #[test]
    fn ties_merge_at_one_level() {
        // An isosceles triple whose two short sides tie: merging one alone would be
        // inconsistent, so no 2-class level may appear.
        let pts = [
            DVec3::ZERO,
            DVec3::new(1.0, 0.0, 0.0),
            DVec3::new(0.5, 0.8, 0.0),
            DVec3::new(10.0, 0.0, 0.0),
        ];
        let got = consistent_groupings(&pts, None, all());
        let sizes: Vec<usize> = got.iter().map(|g| g.classes.len()).collect();
        assert_eq!(sizes, vec![4, 2]);
        assert_eq!(got[1].classes, vec![vec![0, 1, 2], vec![3]]);
        assert!((got[1].centroids[0] - DVec3::new(0.5, 0.8 / 3.0, 0.0)).length() < 1e-15);
    }

    #[test]
    fn labels_are_never_merged_across() {
        // Two tight pairs of different labels: within each label the pairs are far apart,
        // so the first merge is at the pair distance of label 0 only.
        let pts = [
            DVec3::ZERO,
            DVec3::new(0.1, 0.0, 0.0),
            DVec3::new(5.0, 0.0, 0.0),
            DVec3::new(5.3, 0.0, 0.0),
        ];
        let labels = [0, 1, 0, 1];
        let got = consistent_groupings(&pts, Some(&labels), all());
        // Pairs of one label: 0–2 (5.0) and 1–3 (5.2); merging either leaves a consistent
        // partition with a class of one label.
        let sizes: Vec<usize> = got.iter().map(|g| g.classes.len()).collect();
        assert_eq!(sizes, vec![4, 3]);
        assert_eq!(got[1].classes, vec![vec![0, 2], vec![1], vec![3]]);
        assert_eq!(got[1].labels, Some(vec![0, 1, 1]));
        for g in &got {
            for c in &g.classes {
                assert!(c.iter().all(|&i| labels[i] == labels[c[0]]));
            }
        }
        // The raw interval ends at the smallest distance within a label.
        assert_eq!(
            raw_grouping(&pts, Some(&labels)).unwrap().next_distance,
            5.0
        );
    }

    #[test]
    fn duplicates_skip_the_empty_raw_interval() {
        let pts = [DVec3::ZERO, DVec3::ZERO, DVec3::X, DVec3::Y * 3.0];
        let got = consistent_groupings(&pts, None, all());
        assert_eq!(got[0].classes.len(), 3);
        assert_eq!(got[0].merge_distance, 0.0);
        assert_eq!(got[0].next_distance, 1.0);
    }
}
