//! Perfect matchings by Kuhn's augmenting paths: the repair of a map that sends two items to
//! the same slot (the approximate detector's nearest-point extension).

/// A perfect matching of `n` items to `n` slots, or `None` when some item cannot be placed.
///
/// `candidate(i, t)` is item `i`'s `t`-th acceptable slot in order of preference (`None`
/// past its last). Items are placed in index order, each by an augmenting path (depth first)
/// that tries its candidates in order, so the result is a function of the candidate lists
/// alone. A list is read only as far as the paths need: `candidate` may build it on the
/// first call with `t > 0`. Returns `slot[i]` for every item.
pub(crate) fn perfect_matching(
    n: usize,
    mut candidate: impl FnMut(usize, usize) -> Option<u32>,
) -> Option<Vec<u32>> {
    let mut owner = vec![u32::MAX; n];
    let mut visited = vec![false; n];
    for i in 0..n {
        visited.fill(false);
        if !augment(i, &mut candidate, &mut owner, &mut visited) {
            return None;
        }
    }
    let mut slot = vec![0u32; n];
    for (j, &i) in owner.iter().enumerate() {
        slot[i as usize] = j as u32;
    }
    Some(slot)
}

/// One augmenting path from item `i`: the first free slot among its candidates, or the first
/// taken one whose owner can move on.
fn augment(
    i: usize,
    candidate: &mut impl FnMut(usize, usize) -> Option<u32>,
    owner: &mut [u32],
    visited: &mut [bool],
) -> bool {
    let mut t = 0;
    while let Some(j) = candidate(i, t) {
        t += 1;
        let j = j as usize;
        if visited[j] {
            continue;
        }
        visited[j] = true;
        if owner[j] == u32::MAX || augment(owner[j] as usize, candidate, owner, visited) {
            owner[j] = i as u32;
            return true;
        }
    }
    false
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every perfect matching of a small bipartite graph, by brute force over permutations.
    fn perfect_matchings(lists: &[Vec<u32>]) -> Vec<Vec<u32>> {
        fn rec(
            lists: &[Vec<u32>],
            i: usize,
            used: &mut Vec<bool>,
            cur: &mut Vec<u32>,
            out: &mut Vec<Vec<u32>>,
        ) {
            if i == lists.len() {
                out.push(cur.clone());
                return;
            }
            for &j in &lists[i] {
                if !used[j as usize] {
                    used[j as usize] = true;
                    cur.push(j);
                    rec(lists, i + 1, used, cur, out);
                    cur.pop();
                    used[j as usize] = false;
                }
            }
        }
        let mut out = Vec::new();
        rec(
            lists,
            0,
            &mut vec![false; lists.len()],
            &mut Vec::new(),
            &mut out,
        );
        out
    }

    #[test]
    fn finds_a_perfect_matching_exactly_when_one_exists() {
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = |k: u64| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state % k
        };
        for _ in 0..2000 {
            let n = 1 + next(6) as usize;
            let lists: Vec<Vec<u32>> = (0..n)
                .map(|_| {
                    let mut l: Vec<u32> = (0..n as u32).filter(|_| next(3) == 0).collect();
                    let r = next(n as u64) as usize % l.len().max(1);
                    l.rotate_left(r);
                    l
                })
                .collect();
            let all = perfect_matchings(&lists);
            let got = perfect_matching(n, |i, t| lists[i].get(t).copied());
            match got {
                Some(slot) => assert!(all.contains(&slot), "{lists:?}: {slot:?}"),
                None => assert!(all.is_empty(), "{lists:?}: missed {:?}", all[0]),
            }
        }
    }

    #[test]
    fn the_first_choices_win_when_they_do_not_clash() {
        let lists = [vec![2, 0], vec![0, 1], vec![1, 2]];
        assert_eq!(
            perfect_matching(3, |i, t| lists[i].get(t).copied()),
            Some(vec![2, 0, 1])
        );
        assert_eq!(perfect_matching(2, |_, t| (t == 0).then_some(0)), None);
        assert_eq!(perfect_matching(0, |_, _| None), Some(vec![]));
    }
}
