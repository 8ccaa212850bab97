//! Bentley–Ottmann sweep with exact predicates: every pair of closed segments that share a
//! point, in O((n + k) log n) expected time for n segments and k such pairs.
//!
//! The sweep line moves over the points in lexicographic order (x, then y), which is the
//! sweep of a line turned by an infinitesimal angle, so vertical segments need no special
//! case: a segment runs from its smaller endpoint `l` to its larger `r`. Events are the
//! endpoints and the proper crossings found between status neighbours; crossings are kept
//! symbolically ([`Pt::X`]) and compared exactly.
//!
//! At an event point `p` the status splits into three runs — segments passing below `p`,
//! through `p`, above `p` (`orient` of `p` against each segment is monotone along a correct
//! status) — in the style of de Berg et al., *Computational Geometry*, §2.1, which handles
//! every degeneracy: several segments through one point, endpoints on other segments,
//! vertical segments, collinear overlaps. The segments through `p` and those starting at
//! `p` meet there, and every pair of them is reported unless both were already through `p`
//! on one line (a collinear overlap is reported once, where the later of the two starts).
//! Each pair is reported exactly once, so the reporting costs O(k).
//!
//! The same sweep answers "which segment lies directly below this point" for a list of
//! query points, which is how ring nesting is found in O(log n) per ring.

use super::predicates::{Pt, XPt, cmp_pt, cmp_xy, cross_dir, orient_pt};
use super::treap::{NIL, Treap};
use glam::DVec2;
use std::cmp::Ordering;
use std::collections::BTreeSet;

/// A segment with `l < r` in lexicographic order (callers drop zero-length edges).
#[derive(Clone, Copy, Debug)]
pub(super) struct Seg {
    /// Lexicographically smaller endpoint.
    pub l: DVec2,
    /// Lexicographically larger endpoint.
    pub r: DVec2,
}

impl Seg {
    /// The segment between two distinct points, oriented for the sweep.
    pub(super) fn new(a: DVec2, b: DVec2) -> Seg {
        if cmp_xy(a, b) == Ordering::Greater {
            Seg { l: b, r: a }
        } else {
            Seg { l: a, r: b }
        }
    }
}

/// What the sweep found.
pub(super) struct SweepResult {
    /// Pairs `(i, j)`, `i < j`, of segment indices that share at least one point; sorted.
    pub pairs: Vec<(usize, usize)>,
    /// For each query point, the segment passing strictly below it and nearest to it
    /// along the sweep line (`None` if there is none).
    pub below: Vec<Option<usize>>,
}

/// A crossing event, ordered exactly by its position.
#[derive(Clone, Copy, Debug)]
struct XKey(XPt);

impl PartialEq for XKey {
    fn eq(&self, o: &Self) -> bool {
        self.cmp(o) == Ordering::Equal
    }
}
impl Eq for XKey {}
impl PartialOrd for XKey {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for XKey {
    fn cmp(&self, o: &Self) -> Ordering {
        cmp_pt(&Pt::X(self.0), &Pt::X(o.0))
    }
}

/// Runs the sweep over `segs`, answering the `below` queries on the way.
pub(super) fn sweep(segs: &[Seg], queries: &[DVec2]) -> SweepResult {
    // Endpoint events, sorted once; crossing events in an ordered set (equal points merge).
    let mut ends: Vec<(DVec2, usize, bool)> = Vec::with_capacity(2 * segs.len());
    for (i, s) in segs.iter().enumerate() {
        ends.push((s.l, i, true));
        ends.push((s.r, i, false));
    }
    // (Each entry is distinct: an unstable sort gives one order.)
    ends.sort_unstable_by(|a, b| cmp_xy(a.0, b.0).then(a.1.cmp(&b.1)).then(b.2.cmp(&a.2)));
    let mut qorder: Vec<usize> = (0..queries.len()).collect();
    qorder.sort_by(|&a, &b| cmp_xy(queries[a], queries[b]).then(a.cmp(&b)));

    let mut crossings: BTreeSet<XKey> = BTreeSet::new();
    let mut tree = Treap::new(segs.len());
    let mut root = NIL;
    let mut pairs = Vec::new();
    let mut below = vec![None; queries.len()];
    let (mut next_end, mut next_query) = (0, 0);
    let (mut upper, mut through, mut group_end) = (Vec::new(), Vec::new(), Vec::new());
    let mut block: Vec<usize> = Vec::new();
    let below_of = |s: usize, p: &Pt| orient_pt(segs[s].l, segs[s].r, p) == Ordering::Greater;

    loop {
        let p = match (ends.get(next_end), crossings.first()) {
            (None, None) => break,
            (Some(e), None) => Pt::V(e.0),
            (None, Some(x)) => Pt::X(x.0),
            (Some(e), Some(x)) => {
                if cmp_pt(&Pt::X(x.0), &Pt::V(e.0)) == Ordering::Less {
                    Pt::X(x.0)
                } else {
                    Pt::V(e.0)
                }
            }
        };
        while let Some(x) = crossings.first() {
            if cmp_pt(&Pt::X(x.0), &p) != Ordering::Equal {
                break;
            }
            crossings.pop_first();
        }
        upper.clear();
        while let Some(e) = ends.get(next_end) {
            if cmp_pt(&Pt::V(e.0), &p) != Ordering::Equal {
                break;
            }
            if e.2 {
                upper.push(e.1);
            }
            next_end += 1;
        }

        // Queries that fall strictly before p see the status as it is now.
        while let Some(&q) = qorder.get(next_query) {
            let qp = Pt::V(queries[q]);
            if cmp_pt(&qp, &p) != Ordering::Less {
                break;
            }
            let (lo, hi) = tree.split(root, &mut |s| below_of(s, &qp));
            below[q] = tree.last(lo);
            root = tree.merge(lo, hi);
            next_query += 1;
        }

        let (lo, rest) = tree.split(root, &mut |s| below_of(s, &p));
        let (mid, hi) = tree.split(rest, &mut |s| {
            orient_pt(segs[s].l, segs[s].r, &p) == Ordering::Equal
        });
        through.clear();
        tree.in_order(mid, &mut through);

        while let Some(&q) = qorder.get(next_query) {
            if cmp_pt(&Pt::V(queries[q]), &p) != Ordering::Equal {
                break;
            }
            below[q] = tree.last(lo);
            next_query += 1;
        }

        // Report. Segments through p on one line are contiguous in the status: only pairs
        // across those runs are new (a run's pairs were reported where the later one began).
        for (k, &a) in upper.iter().enumerate() {
            for &b in upper[k + 1..].iter().chain(&through) {
                pairs.push((a.min(b), a.max(b)));
            }
        }
        group_end.clear();
        group_end.resize(through.len(), through.len());
        for k in (0..through.len().saturating_sub(1)).rev() {
            let (s, t) = (segs[through[k]], segs[through[k + 1]]);
            group_end[k] = if cross_dir(s.l, s.r, t.l, t.r) == Ordering::Equal {
                group_end[k + 1]
            } else {
                k + 1
            };
        }
        for (k, &a) in through.iter().enumerate() {
            for &b in &through[group_end[k]..] {
                pairs.push((a.min(b), a.max(b)));
            }
        }

        // Re-insert what continues past p, in the order just after p: by direction
        // (all directions point into the half-plane (−90°, 90°], where this order is total).
        block.clear();
        block.extend(
            through
                .iter()
                .copied()
                .filter(|&s| cmp_pt(&Pt::V(segs[s].r), &p) != Ordering::Equal)
                .chain(upper.iter().copied()),
        );
        block.sort_by(|&a, &b| {
            let (s, t) = (segs[a], segs[b]);
            cross_dir(s.l, s.r, t.l, t.r).reverse().then(a.cmp(&b))
        });
        let (below_p, above_p) = (tree.last(lo), tree.first(hi));
        let new = tree.build(&block);
        let left = tree.merge(lo, new);
        root = tree.merge(left, hi);
        let mut check = |s: Option<usize>, t: Option<usize>| {
            if let (Some(s), Some(t)) = (s, t) {
                let (s, t) = (segs[s], segs[t]);
                if let Some(x) = XPt::new(s.l, s.r, t.l, t.r)
                    && cmp_pt(&Pt::X(x), &p) == Ordering::Greater
                {
                    crossings.insert(XKey(x));
                }
            }
        };
        match (block.first(), block.last()) {
            (Some(&f), Some(&l)) => {
                check(below_p, Some(f));
                check(Some(l), above_p);
            }
            _ => check(below_p, above_p),
        }
    }
    pairs.sort_unstable();
    pairs.dedup();
    SweepResult { pairs, below }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::splitmix::SplitMix64;

    /// Every pair by the textbook test on exact orientations (the classification code is
    /// tested against an independent rational oracle in `validity::tests`).
    fn brute(segs: &[Seg]) -> Vec<(usize, usize)> {
        use super::super::predicates::orient;
        let on = |s: &Seg, p: DVec2| {
            orient(s.l, s.r, p) == Ordering::Equal
                && cmp_xy(s.l, p) != Ordering::Greater
                && cmp_xy(p, s.r) != Ordering::Greater
        };
        let mut out = Vec::new();
        for i in 0..segs.len() {
            for j in i + 1..segs.len() {
                let (s, t) = (&segs[i], &segs[j]);
                let (o1, o2) = (orient(s.l, s.r, t.l), orient(s.l, s.r, t.r));
                let (o3, o4) = (orient(t.l, t.r, s.l), orient(t.l, t.r, s.r));
                let proper = o1 != Ordering::Equal
                    && o1 == o2.reverse()
                    && o3 != Ordering::Equal
                    && o3 == o4.reverse();
                if proper || on(s, t.l) || on(s, t.r) || on(t, s.l) || on(t, s.r) {
                    out.push((i, j));
                }
            }
        }
        out
    }

    #[test]
    fn sweep_finds_the_same_pairs_as_all_pairs_on_grids_and_floats() {
        let mut rng = SplitMix64(21);
        for case in 0..4000 {
            let n = 2 + rng.below(14);
            let grid = 2 + rng.below(5);
            let segs: Vec<Seg> = (0..n)
                .filter_map(|_| {
                    let mut p = || {
                        if case % 3 == 0 {
                            DVec2::new(rng.range(0.0, 1.0), rng.range(0.0, 1.0))
                        } else {
                            DVec2::new(rng.below(grid) as f64, rng.below(grid) as f64)
                        }
                    };
                    let (a, b) = (p(), p());
                    (a != b).then(|| Seg::new(a, b))
                })
                .collect();
            let got = sweep(&segs, &[]).pairs;
            assert_eq!(got, brute(&segs), "case {case}: {segs:?}");
        }
    }

    #[test]
    fn below_queries() {
        // Two horizontal segments y = 0 and y = 2 over [0, 4]; queries above, between, below.
        let segs = [
            Seg::new(DVec2::new(0.0, 0.0), DVec2::new(4.0, 0.0)),
            Seg::new(DVec2::new(0.0, 2.0), DVec2::new(4.0, 2.0)),
        ];
        let q = [
            DVec2::new(1.0, 3.0),
            DVec2::new(2.0, 1.0),
            DVec2::new(3.0, -1.0),
            DVec2::new(9.0, 9.0),
            DVec2::new(0.0, 2.0),
        ];
        let r = sweep(&segs, &q);
        assert_eq!(r.below, vec![Some(1), Some(0), None, None, Some(0)]);
        assert!(r.pairs.is_empty());
    }
}
