//! The sweep's status: an ordered sequence of segment ids kept as a treap (a binary search
//! tree in order, a heap in fixed pseudo-random priorities), driven by split and merge.
//!
//! The order is never compared directly: [`Treap::split`] takes a predicate that is true on
//! a prefix of the sequence (for the sweep, "this segment passes below the event point"), so
//! the tree needs no comparator tied to the sweep position. Priorities are a SplitMix64 hash
//! of the segment id: the shape of the tree, and so everything the sweep does, depends only
//! on the input; the expected depth is O(log n).

use crate::splitmix::SplitMix64;

/// No node.
pub(super) const NIL: u32 = u32::MAX;

/// An arena treap over segment ids `0..n`; each id is in at most one tree at a time.
pub(super) struct Treap {
    left: Vec<u32>,
    right: Vec<u32>,
    prio: Vec<u64>,
}

impl Treap {
    /// Room for ids `0..n`, all detached.
    pub(super) fn new(n: usize) -> Treap {
        Treap {
            left: vec![NIL; n],
            right: vec![NIL; n],
            prio: (0..n as u64)
                .map(|i| SplitMix64(i ^ 0x005E_ED0F_7EA9).next_u64())
                .collect(),
        }
    }

    /// Splits `t` into the longest prefix on which `pred` holds and the rest.
    /// `pred` must be true on a prefix of the in-order sequence and false after it.
    pub(super) fn split(&mut self, t: u32, pred: &mut impl FnMut(usize) -> bool) -> (u32, u32) {
        if t == NIL {
            return (NIL, NIL);
        }
        let i = t as usize;
        if pred(i) {
            let (l, r) = self.split(self.right[i], pred);
            self.right[i] = l;
            (t, r)
        } else {
            let (l, r) = self.split(self.left[i], pred);
            self.left[i] = r;
            (l, t)
        }
    }

    /// The concatenation of `a` and `b` (every node of `a` before every node of `b`).
    pub(super) fn merge(&mut self, a: u32, b: u32) -> u32 {
        if a == NIL {
            return b;
        }
        if b == NIL {
            return a;
        }
        let (i, j) = (a as usize, b as usize);
        if self.prio[i] > self.prio[j] {
            self.right[i] = self.merge(self.right[i], b);
            a
        } else {
            self.left[j] = self.merge(a, self.left[j]);
            b
        }
    }

    /// A tree of the given ids in this order (they must be detached).
    pub(super) fn build(&mut self, ids: &[usize]) -> u32 {
        let mut t = NIL;
        for &i in ids {
            self.left[i] = NIL;
            self.right[i] = NIL;
            t = self.merge(t, i as u32);
        }
        t
    }

    /// The ids of `t` in order; detaches nothing (call [`Treap::build`] to reuse them).
    pub(super) fn in_order(&self, t: u32, out: &mut Vec<usize>) {
        let mut stack = Vec::new();
        let mut cur = t;
        while cur != NIL || !stack.is_empty() {
            while cur != NIL {
                stack.push(cur);
                cur = self.left[cur as usize];
            }
            let Some(top) = stack.pop() else { break };
            out.push(top as usize);
            cur = self.right[top as usize];
        }
    }

    /// First id of `t`, if any.
    pub(super) fn first(&self, mut t: u32) -> Option<usize> {
        if t == NIL {
            return None;
        }
        while self.left[t as usize] != NIL {
            t = self.left[t as usize];
        }
        Some(t as usize)
    }

    /// Last id of `t`, if any.
    pub(super) fn last(&self, mut t: u32) -> Option<usize> {
        if t == NIL {
            return None;
        }
        while self.right[t as usize] != NIL {
            t = self.right[t as usize];
        }
        Some(t as usize)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn split_merge_and_build_keep_the_order() {
        let mut t = Treap::new(100);
        let ids: Vec<usize> = (0..100).collect();
        let root = t.build(&ids);
        let (a, b) = t.split(root, &mut |i| i < 37);
        let mut out = Vec::new();
        t.in_order(a, &mut out);
        assert_eq!(out, (0..37).collect::<Vec<_>>());
        assert_eq!((t.first(b), t.last(b)), (Some(37), Some(99)));
        let (m, c) = t.split(b, &mut |i| i < 50);
        let mut mid = Vec::new();
        t.in_order(m, &mut mid);
        mid.reverse();
        let m = t.build(&mid);
        let am = t.merge(a, m);
        let root = t.merge(am, c);
        let mut all = Vec::new();
        t.in_order(root, &mut all);
        let mut expect: Vec<usize> = (0..37).collect();
        expect.extend((37..50).rev());
        expect.extend(50..100);
        assert_eq!(all, expect);
        assert_eq!(t.first(NIL), None);
    }
}
