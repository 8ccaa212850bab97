//! Cyclic string matching with the Knuth–Morris–Pratt automaton, over any symbol type with
//! the comparison passed in.
//!
//! [`cyclic_matches`] answers "for which shifts `k` is `rotate(s, k)` equal to `t`?", where
//! `rotate(s, k)[i] = s[(i + k) mod n]`, in O(n): `t` is the pattern, `s + s[..n − 1]` the text.
//! This is the primitive of Wolter, Woo and Volz: rotations of a symbol string `S` are the
//! matches of `S` in `S[1..] + S`, reflections the matches of the reversed encoding.
//!
//! KMP is exact only when `eq` is an equivalence relation (transitive). The detectors
//! therefore never call it with a raw tolerance comparison: they first map real-valued
//! symbols to integer labels (see `super::labels`), so the comparison is plain equality.

/// The KMP failure function of `pattern`: `fail[i]` is the length of the longest proper
/// border (prefix that is also a suffix) of `pattern[..=i]`.
pub fn failure<T>(pattern: &[T], eq: &impl Fn(&T, &T) -> bool) -> Vec<usize> {
    failure_in(pattern, eq, Vec::new())
}

/// [`failure`], written into `buf` (its allocation reused when large enough).
pub fn failure_in<T>(
    pattern: &[T],
    eq: &impl Fn(&T, &T) -> bool,
    mut buf: Vec<usize>,
) -> Vec<usize> {
    buf.clear();
    buf.resize(pattern.len(), 0);
    let mut fail = buf;
    let mut k = 0usize;
    for i in 1..pattern.len() {
        while k > 0 && !eq(&pattern[i], &pattern[k]) {
            k = fail[k - 1];
        }
        if eq(&pattern[i], &pattern[k]) {
            k += 1;
        }
        fail[i] = k;
    }
    fail
}

/// Every shift `k` in `0..n` such that `rotate(s, k) == t` under `eq`, in increasing order.
/// Empty when the lengths differ or `s` is empty. O(n) comparisons.
pub fn cyclic_matches<T>(s: &[T], t: &[T], eq: impl Fn(&T, &T) -> bool) -> Vec<usize> {
    if s.is_empty() || t.len() != s.len() {
        return Vec::new();
    }
    let fail = failure(t, &eq);
    let mut out = Vec::new();
    scan(
        s.len(),
        |i| &s[i],
        t,
        &fail,
        &eq,
        |k| {
            out.push(k);
            true
        },
    );
    out
}

/// The smallest shift `k` with `rotate(s, k) == t`, given `fail = failure(t)` (so a
/// caller that already has it, e.g. from [`min_period`]'s work, does not rebuild it). All
/// matches are then `k + j·p` for the minimal period `p` of `t`. Stops at the first match.
#[cfg(test)]
pub fn first_cyclic_match<T>(
    s: &[T],
    t: &[T],
    fail: &[usize],
    eq: impl Fn(&T, &T) -> bool,
) -> Option<usize> {
    first_cyclic_match_by(s.len(), |i| &s[i], t, fail, eq)
}

/// [`first_cyclic_match`] with the text `s` given by `s_at(i)` for `i < n`, so that a text
/// that is a rearrangement of another string (a reversed encoding) need not be stored.
pub fn first_cyclic_match_by<T, R: std::borrow::Borrow<T>>(
    n: usize,
    s_at: impl Fn(usize) -> R,
    t: &[T],
    fail: &[usize],
    eq: impl Fn(&T, &T) -> bool,
) -> Option<usize> {
    if n == 0 || t.len() != n || fail.len() != n {
        return None;
    }
    let mut first = None;
    scan(n, s_at, t, fail, &eq, |k| {
        first = Some(k);
        false
    });
    first
}

/// Runs the KMP automaton of `t` over the text `s + s[..n − 1]`, calling `found(k)` for
/// each match at shift `k` until it returns `false`.
fn scan<T, R: std::borrow::Borrow<T>>(
    n: usize,
    s_at: impl Fn(usize) -> R,
    t: &[T],
    fail: &[usize],
    eq: &impl Fn(&T, &T) -> bool,
    mut found: impl FnMut(usize) -> bool,
) {
    let mut q = 0usize; // matched prefix length of t
    // Text = s[0..n] followed by s[0..n-1]: every rotation appears exactly once.
    for pos in 0..(2 * n - 1) {
        let c = s_at(if pos < n { pos } else { pos - n });
        let c = c.borrow();
        while q > 0 && !eq(c, &t[q]) {
            q = fail[q - 1];
        }
        if eq(c, &t[q]) {
            q += 1;
        }
        if q == n {
            if !found(pos + 1 - n) {
                return;
            }
            q = fail[n - 1];
        }
    }
}

/// The smallest cyclic period of `s` from its failure function (see [`min_period`]).
pub fn period_from_failure(fail: &[usize]) -> usize {
    let n = fail.len();
    if n == 0 {
        return 0;
    }
    let p = n - fail[n - 1];
    if n.is_multiple_of(p) { p } else { n }
}

/// The smallest shift `k ≥ 1` with `rotate(s, k) == s`, i.e. the first match of `s` in
/// `s[1..] + s` (Algorithm 1's rotation step). Always divides `n`; equals `n` when `s`
/// has no non-trivial rotational period. `0` for an empty `s`.
#[cfg(test)]
pub fn min_period<T>(s: &[T], eq: impl Fn(&T, &T) -> bool) -> usize {
    let n = s.len();
    if n == 0 {
        return 0;
    }
    // For a string, the smallest cyclic period is n − border(n) when that divides n.
    period_from_failure(&failure(s, &eq))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn naive(s: &[u8], t: &[u8]) -> Vec<usize> {
        let n = s.len();
        if n == 0 || t.len() != n {
            return Vec::new();
        }
        (0..n)
            .filter(|&k| (0..n).all(|i| s[(i + k) % n] == t[i]))
            .collect()
    }

    use crate::splitmix::SplitMix64 as Rng;

    #[test]
    fn matches_naive_on_random_and_periodic_strings() {
        let mut rng = Rng(7);
        for case in 0..3000 {
            let alphabet = 1 + rng.below(3) as u8;
            let n = 1 + rng.below(24);
            let s: Vec<u8> = if case % 3 == 0 {
                // periodic: a random block repeated, so many rotations match
                let p = 1 + rng.below(n);
                let block: Vec<u8> = (0..p).map(|_| rng.below(alphabet as usize) as u8).collect();
                (0..n).map(|i| block[i % p]).collect()
            } else {
                (0..n).map(|_| rng.below(alphabet as usize) as u8).collect()
            };
            let t: Vec<u8> = if case % 2 == 0 {
                let k = rng.below(n);
                (0..n).map(|i| s[(i + k) % n]).collect()
            } else {
                (0..n).map(|_| rng.below(alphabet as usize) as u8).collect()
            };
            let expected = naive(&s, &t);
            assert_eq!(
                cyclic_matches(&s, &t, |a, b| a == b),
                expected,
                "{s:?} {t:?}"
            );
            let eq = |a: &u8, b: &u8| a == b;
            assert_eq!(
                first_cyclic_match(&s, &t, &failure(&t, &eq), eq),
                expected.first().copied()
            );
            let all = naive(&s, &s);
            assert_eq!(
                min_period(&s, |a, b| a == b),
                all.get(1).copied().unwrap_or(n)
            );
        }
    }

    #[test]
    fn small_examples() {
        let eq = |a: &u8, b: &u8| a == b;
        assert_eq!(cyclic_matches(b"abcabc", b"abcabc", eq), vec![0, 3]);
        // rotate("abcd", 2) = "cdab"
        assert_eq!(cyclic_matches(b"abcd", b"cdab", eq), vec![2]);
        assert!(cyclic_matches(b"abcd", b"abdc", eq).is_empty());
        assert_eq!(
            first_cyclic_match(b"abcd", b"cdab", &failure(b"cdab", &eq), eq),
            Some(2)
        );
        assert_eq!(
            first_cyclic_match(b"abcd", b"abdc", &failure(b"abdc", &eq), eq),
            None
        );
        let t = *b"cdab";
        let rev = b"dcba"; // the text "abcd", read backwards from storage
        let at = |i: usize| rev[3 - i];
        assert_eq!(
            first_cyclic_match_by(4, at, &t, &failure(&t, &eq), eq),
            Some(2)
        );
        assert_eq!(min_period(b"abab", eq), 2);
        assert_eq!(min_period(b"abc", eq), 3);
    }

    #[test]
    fn degenerate_inputs() {
        let e: [u8; 0] = [];
        assert!(cyclic_matches(&e, &e, |a, b| a == b).is_empty());
        assert!(cyclic_matches(b"ab", b"abc", |a, b| a == b).is_empty());
        assert_eq!(cyclic_matches(b"a", b"a", |a, b| a == b), vec![0]);
        assert_eq!(min_period(&e, |a, b| a == b), 0);
        assert_eq!(
            cyclic_matches(b"aaaa", b"aaaa", |a, b| a == b),
            vec![0, 1, 2, 3]
        );
    }
}
