//! Maximum-weight assignment with dual potentials on sparse bipartite graphs (primal-dual
//! shortest augmenting paths): the symmetrization's pair relaxation bounds its matchings with
//! it (the fractional matching LP is half an assignment on the bipartite double cover).

/// Maximum-weight matching on a bipartite graph of `n` rows and `n` columns given by its
/// positive-weight edges `(row, column, weight)` (repeated edges keep the largest weight):
/// the value and optimal dual potentials `(u, v)`, both `≥ 0`, with `u_i + v_j ≥ w_ij` on
/// every edge and `Σu + Σv` = the value. With all other entries zero this is the same
/// optimum as the dense Hungarian algorithm on the full matrix, and `(u, v)` is also an optimal dual
/// there (`u, v ≥ 0` covers the zero entries).
///
/// Primal-dual shortest augmenting paths: every row in turn is the root of a Dijkstra over
/// reduced costs `u_i + v_j − w_ij ≥ 0` on the sparse edges only; the search ends at the
/// nearest free column or at the nearest reached row whose potential would drop to zero
/// (that row then stays unmatched, as if matched to a private zero-weight column), which
/// keeps `u ≥ 0` and complementary slackness. `O(n · (E + n²))` (the nearest column by a
/// linear scan, faster than a heap at the LP's component sizes).
#[cfg(test)]
pub(crate) fn assignment_max_sparse(
    n: usize,
    edges: &[(usize, usize, f64)],
) -> (f64, (Vec<f64>, Vec<f64>)) {
    let mut a = SparseAssignment::default();
    let value = a.solve(n, edges);
    (value, (a.u, a.v))
}

/// Reusable buffers of [`assignment_max_sparse`] (the bound evaluates one LP per node).
#[derive(Clone, Debug, Default)]
pub(crate) struct SparseAssignment {
    start: Vec<usize>,
    sorted: Vec<(usize, usize, f64)>,
    /// Row potentials of the last [`SparseAssignment::solve`].
    pub(crate) u: Vec<f64>,
    /// Column potentials of the last [`SparseAssignment::solve`].
    pub(crate) v: Vec<f64>,
    /// Per column its matched row, per row its matched column (`usize::MAX`: none).
    row_of: Vec<usize>,
    col_of: Vec<usize>,
    /// Per column its search distance and the row it was reached from; per row its distance.
    dist: Vec<f64>,
    prev: Vec<usize>,
    drow: Vec<f64>,
    /// This search's settled columns, reached rows and columns given a distance.
    settled: Vec<usize>,
    rows: Vec<usize>,
    touched: Vec<usize>,
    /// Reached columns not yet settled.
    frontier: Vec<usize>,
}

impl SparseAssignment {
    /// [`assignment_max_sparse`] into these buffers: returns the value; the potentials are
    /// left in [`SparseAssignment::u`] and [`SparseAssignment::v`].
    pub(crate) fn solve(&mut self, n: usize, edges: &[(usize, usize, f64)]) -> f64 {
        let SparseAssignment {
            start,
            sorted,
            u,
            v,
            row_of,
            col_of,
            dist,
            prev,
            drow,
            settled,
            rows,
            touched,
            frontier,
        } = self;
        // Rows' adjacency (CSR by counting; repeats are harmless to the search).
        start.clear();
        start.resize(n + 2, 0);
        for e in edges.iter().filter(|e| e.2 > 0.0) {
            start[e.0 + 2] += 1;
        }
        for i in 0..n {
            start[i + 2] += start[i + 1];
        }
        sorted.clear();
        sorted.resize(start[n + 1], (0, 0, 0.0));
        for &e in edges.iter().filter(|e| e.2 > 0.0) {
            sorted[start[e.0 + 1]] = e;
            start[e.0 + 1] += 1;
        }
        u.clear();
        u.resize(n, 0.0);
        for e in sorted.iter() {
            u[e.0] = u[e.0].max(e.2);
        }
        v.clear();
        v.resize(n, 0.0);
        const NONE: usize = usize::MAX;
        row_of.clear();
        row_of.resize(n, NONE);
        col_of.clear();
        col_of.resize(n, NONE);
        dist.clear();
        dist.resize(n, f64::INFINITY);
        prev.clear();
        prev.resize(n, NONE);
        drow.clear();
        drow.resize(n, 0.0);
        // Tight start: a row takes its best column when that is still free.
        for i in 0..n {
            if let Some(&(_, j, _)) = sorted[start[i]..start[i + 1]]
                .iter()
                .find(|e| e.2 == u[i] && row_of[e.1] == NONE)
            {
                row_of[j] = i;
                col_of[i] = j;
            }
        }
        for root in 0..n {
            if u[root] <= 0.0 || col_of[root] != NONE {
                continue;
            }
            frontier.clear();
            settled.clear();
            rows.clear();
            touched.clear();
            // End of the search: (distance, free column) or (distance, row leaving the matching).
            let mut reach = Some((root, 0.0));
            let mut exit = (f64::INFINITY, NONE);
            let (big_d, end) = loop {
                if let Some((i, d)) = reach.take() {
                    drow[i] = d;
                    rows.push(i);
                    if d + u[i] < exit.0 {
                        exit = (d + u[i], i);
                    }
                    for &(_, j, w) in &sorted[start[i]..start[i + 1]] {
                        let nd = d + (u[i] + v[j] - w).max(0.0);
                        if nd < dist[j] {
                            if dist[j] == f64::INFINITY {
                                touched.push(j);
                                frontier.push(j);
                            }
                            dist[j] = nd;
                            prev[j] = i;
                        }
                    }
                }
                // Nearest unsettled column (a linear scan: the LP's components are small).
                let mut best = (f64::INFINITY, usize::MAX);
                for (slot, &j) in frontier.iter().enumerate() {
                    if dist[j] < best.0 {
                        best = (dist[j], slot);
                    }
                }
                if best.1 == usize::MAX || exit.0 < best.0 {
                    // The root's exit is finite, so this ends every search.
                    break (exit.0, (1u8, exit.1));
                }
                let (d, k) = (best.0, frontier.swap_remove(best.1));
                settled.push(k);
                match row_of[k] {
                    NONE => break (d, (0u8, k)),
                    i => reach = Some((i, d)),
                }
            };
            // Potentials: reached rows down, settled columns up, by how far short of the end.
            for &i in rows.iter() {
                if drow[i] < big_d {
                    u[i] -= big_d - drow[i];
                }
            }
            for &j in settled.iter() {
                if dist[j] < big_d {
                    v[j] += big_d - dist[j];
                }
            }
            u.iter_mut().for_each(|x| *x = x.max(0.0));
            // Augment: along `prev` back to the root.
            let (mut j, mut i) = match end {
                (0, j) => (j, prev[j]),
                (_, i) => {
                    let j = col_of[i];
                    col_of[i] = NONE;
                    if j == NONE {
                        // The root itself leaves: nothing to flip.
                        (NONE, NONE)
                    } else {
                        row_of[j] = NONE;
                        (j, prev[j])
                    }
                }
            };
            while j != NONE {
                let next = col_of[i];
                row_of[j] = i;
                col_of[i] = j;
                if i == root {
                    break;
                }
                j = next;
                i = prev[j];
            }
            for &j in touched.iter() {
                dist[j] = f64::INFINITY;
                prev[j] = NONE;
            }
        }
        let mut value = 0.0;
        for i in 0..n {
            let j = col_of[i];
            if j != NONE {
                value += sorted[start[i]..start[i + 1]]
                    .iter()
                    .filter(|e| e.1 == j)
                    .fold(0.0f64, |m, e| m.max(e.2));
            }
        }
        value
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Maximum-weight assignment on an `n × n` weight matrix (row-major, weights ≥ 0): the value
    /// and the dual potentials `(u, v)` with `u_i + v_j ≥ w_ij` and `Σu + Σv` = the value
    /// (Hungarian algorithm with shortest augmenting paths, `O(n³)`).
    fn assignment_max(n: usize, w: &[f64]) -> (f64, (Vec<f64>, Vec<f64>)) {
        // Minimise cost c = −w; 1-based arrays as in the classic formulation.
        let mut u = vec![0.0f64; n + 1];
        let mut v = vec![0.0f64; n + 1];
        let mut p = vec![0usize; n + 1];
        let mut way = vec![0usize; n + 1];
        let mut minv = vec![f64::INFINITY; n + 1];
        let mut used = vec![false; n + 1];
        for i in 1..=n {
            p[0] = i;
            let mut j0 = 0usize;
            minv.iter_mut().for_each(|m| *m = f64::INFINITY);
            used.iter_mut().for_each(|u| *u = false);
            loop {
                used[j0] = true;
                let i0 = p[j0];
                let mut delta = f64::INFINITY;
                let mut j1 = 0usize;
                let row = &w[(i0 - 1) * n..i0 * n];
                let ui = u[i0];
                for j in 1..=n {
                    if !used[j] {
                        let cur = -row[j - 1] - ui - v[j];
                        if cur < minv[j] {
                            minv[j] = cur;
                            way[j] = j0;
                        }
                        if minv[j] < delta {
                            delta = minv[j];
                            j1 = j;
                        }
                    }
                }
                for j in 0..=n {
                    if used[j] {
                        u[p[j]] += delta;
                        v[j] -= delta;
                    } else {
                        minv[j] -= delta;
                    }
                }
                j0 = j1;
                if p[j0] == 0 {
                    break;
                }
            }
            loop {
                let j1 = way[j0];
                p[j0] = p[j1];
                j0 = j1;
                if j0 == 0 {
                    break;
                }
            }
        }
        let mut value = 0.0;
        for j in 1..=n {
            value += w[(p[j] - 1) * n + (j - 1)];
        }
        // Duals of the max problem: u'_i = −u_i, v'_j = −v_j satisfy u' + v' ≥ w.
        let uu = u[1..].iter().map(|x| -x).collect();
        let vv = v[1..].iter().map(|x| -x).collect();
        (value, (uu, vv))
    }

    /// Brute-force maximum assignment value of the dense `n × n` weights `w` (rows `k..n`,
    /// columns not `used`): the oracle for the assignment solvers.
    fn perms(k: usize, used: &mut Vec<bool>, n: usize, w: &[f64]) -> f64 {
        if k == n {
            return 0.0;
        }
        let mut best = f64::NEG_INFINITY;
        for j in 0..n {
            if !used[j] {
                used[j] = true;
                best = best.max(w[k * n + j] + perms(k + 1, used, n, w));
                used[j] = false;
            }
        }
        best
    }

    #[test]
    fn assignment_matches_brute_force_and_duals_certify_it() {
        for n in 1..=6 {
            for seed in 0..5u32 {
                let w: Vec<f64> = (0..n * n)
                    .map(|i| {
                        let x = ((i as f64 + 1.0) * (seed as f64 + 1.3) * 12.9898).sin() * 43758.5;
                        let f = x - x.floor();
                        if f < 0.4 { 0.0 } else { 100.0 * f }
                    })
                    .collect();
                let (value, (u, v)) = assignment_max(n, &w);
                let brute = perms(0, &mut vec![false; n], n, &w);
                assert!((value - brute).abs() < 1e-9, "n {n}: {value} vs {brute}");
                let dual: f64 = u.iter().sum::<f64>() + v.iter().sum::<f64>();
                assert!((dual - value).abs() < 1e-9);
                for i in 0..n {
                    for j in 0..n {
                        assert!(u[i] + v[j] >= w[i * n + j] - 1e-9);
                    }
                }
            }
        }
    }

    #[test]
    fn sparse_assignment_equals_dense_and_brute_force_with_a_nonnegative_certificate() {
        let mut checked = 0;
        for n in 1..=9usize {
            for seed in 0..40u32 {
                // Symmetric like the double cover (zero diagonal), random sparsity and ties.
                let mut w = vec![0.0f64; n * n];
                let mut edges = Vec::new();
                for i in 0..n {
                    for j in i + 1..n {
                        let x = (((i * 31 + j * 7) as f64 + 1.0) * (seed as f64 + 1.7) * 12.9898)
                            .sin()
                            * 43758.5;
                        let f = x - x.floor();
                        let keep = 0.25 + 0.5 * ((seed % 4) as f64 / 4.0);
                        if f < keep {
                            continue;
                        }
                        let g = if seed % 3 == 0 {
                            (10.0 * f).round()
                        } else {
                            100.0 * f
                        };
                        w[i * n + j] = g;
                        w[j * n + i] = g;
                        edges.push((i, j, g));
                        edges.push((j, i, g));
                        if seed % 5 == 0 {
                            edges.push((i, j, 0.5 * g)); // a weaker repeat is ignored
                        }
                    }
                }
                let (dense, _) = assignment_max(n, &w);
                let (value, (u, v)) = assignment_max_sparse(n, &edges);
                assert!(
                    (value - dense).abs() < 1e-9,
                    "n {n} seed {seed}: {value} vs {dense}"
                );
                if n <= 7 {
                    let brute = perms(0, &mut vec![false; n], n, &w);
                    assert!((value - brute).abs() < 1e-9);
                }
                let dual: f64 = u.iter().sum::<f64>() + v.iter().sum::<f64>();
                assert!(
                    (dual - value).abs() < 1e-9,
                    "n {n} seed {seed}: dual {dual}"
                );
                for i in 0..n {
                    assert!(u[i] >= 0.0 && v[i] >= 0.0);
                    for j in 0..n {
                        assert!(u[i] + v[j] >= w[i * n + j] - 1e-9);
                    }
                }
                checked += 1;
            }
        }
        assert_eq!(checked, 360);
    }
}
