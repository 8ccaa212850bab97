//! The reference points of the search: the points whose images fix a candidate map, each
//! chosen among the well-conditioned ones for the fewest possible images (distance
//! signatures rule most images out).

use super::distances::{Distances, SIGNATURE_LEN};

/// Each point's *distance signature*: its [`SIGNATURE_LEN`] smallest distances to the
/// points, sorted. A permutation with pair deviation at most τ maps every point `i` to a
/// point whose signature matches `i`'s within τ entry by entry (two multisets paired within
/// τ have their sorted sequences within τ, and so their smallest entries), so a reference
/// point can only go to the points [`Signatures::compatible`] with it. On a noisy set with
/// few symmetries most points have few such partners, although nearly all lie at the same
/// distance from the centroid.
pub(super) struct Signatures<'f> {
    k: usize,
    /// Row-major, `k` sorted distances per point ([`Distances::signature`]).
    sorted: &'f [f64],
}

/// Signature entries compared first when choosing the first reference point (a cheap
/// upper bound on its number of compatible points); the [`FIRST_REF_FULL`] best are then
/// counted exactly.
const PROBES: [usize; 8] = [1, 2, 3, 4, 8, 16, 24, 31];

/// First-reference choices whose compatible points are counted exactly.
const FIRST_REF_FULL: usize = 4;

impl<'f> Signatures<'f> {
    pub(super) fn new(f: &'f Distances) -> Self {
        Self {
            k: SIGNATURE_LEN.min(f.pts.len()),
            sorted: &f.signature,
        }
    }

    fn row(&self, i: usize) -> &[f64] {
        &self.sorted[i * self.k..(i + 1) * self.k]
    }

    /// Whether `j`'s signature matches `i`'s within `tau` at every entry.
    pub(super) fn compatible(&self, i: usize, j: usize, tau: f64) -> bool {
        self.row(i)
            .iter()
            .zip(self.row(j))
            .all(|(a, b)| (a - b).abs() <= tau)
    }

    /// [`PROBES`] inside the signature, for a quick test.
    fn probes(&self) -> Vec<usize> {
        PROBES.iter().copied().filter(|&t| t < self.k).collect()
    }
}

/// Among the points scoring at least [`REF_SCORE_FRACTION`] of the best score, the one with
/// the fewest candidate images (`count`), ties to the higher score then the lower index.
/// Returns it with the best score.
/// `count(i, limit)` may stop above `limit` (a choice with more candidates than the best so
/// far cannot win).
fn pick(scores: &[f64], count: impl Fn(usize, usize) -> usize) -> (usize, f64) {
    let best = scores.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let mut pick = (usize::MAX, usize::MAX, f64::NEG_INFINITY);
    for (i, &s) in scores.iter().enumerate() {
        if s < REF_SCORE_FRACTION * best {
            continue;
        }
        let c = count(i, pick.0);
        if c < pick.0 || (c == pick.0 && s > pick.2) {
            pick = (c, i, s);
        }
    }
    (pick.1.min(scores.len().saturating_sub(1)), best)
}

/// The first reference point: among the points at least [`REF_SCORE_FRACTION`] of the
/// largest distance from the centroid, the one with the fewest points of its label whose
/// signatures are compatible with its own (ties to the farther point, then the lower index). The count is
/// bounded first on a few signature entries ([`Signatures::probes`]) for every choice, then
/// taken exactly for the [`FIRST_REF_FULL`] choices with the smallest bounds. Returns it
/// with the largest distance.
fn pick_first(
    norm: &[f64],
    sig: &Signatures<'_>,
    tau: f64,
    same: impl Fn(usize, usize) -> bool,
) -> (usize, f64) {
    let m = norm.len();
    let best = norm.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let probes = sig.probes();
    let near = |a: f64, b: f64| (a - b).abs() <= tau;
    // The count's candidates come from a window of the points sorted by the most spread of
    // the tested values (the norm or a probe entry): the others fail that test.
    let keys: Vec<Vec<f64>> = std::iter::once(norm.to_vec())
        .chain(
            probes
                .iter()
                .map(|&t| (0..m).map(|i| sig.row(i)[t]).collect()),
        )
        .collect();
    let spread = |v: &Vec<f64>| {
        let (lo, hi) = v
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
                (a.min(x), b.max(x))
            });
        hi - lo
    };
    let key = keys
        .iter()
        .max_by(|a, b| spread(a).total_cmp(&spread(b)))
        .map_or(norm, |v| v.as_slice());
    let sorted = sorted_by_value(key);
    // The tested values of each point in one row: its norm and its probe entries.
    let width = keys.len();
    let tested: Vec<f64> = (0..m)
        .flat_map(|i| keys.iter().map(move |v| v[i]))
        .collect();
    let order = |&(c, i): &(usize, usize)| (c, std::cmp::Reverse(norm[i].to_bits()), i);
    // Every point's bound at once: the test is symmetric, so each pair inside the sorted
    // key's window (wider than τ, so it holds every pair passing the test) is tested once
    // and counts for both points; each point also counts itself.
    let pad = tau + 1e-9 * (tau + key.iter().fold(0.0f64, |a, v| a.max(v.abs())));
    let mut bound = vec![1usize; m];
    for (a, &(va, i)) in sorted.iter().enumerate() {
        let ti = &tested[i as usize * width..(i as usize + 1) * width];
        for &(_, j) in sorted[a + 1..].iter().take_while(|e| e.0 <= va + pad) {
            let tj = &tested[j as usize * width..(j as usize + 1) * width];
            // All values compared at once: no branch per value in this O(m²) loop.
            let w = ti
                .iter()
                .zip(tj)
                .fold(0.0f64, |w, (x, y)| w.max((x - y).abs()));
            if w <= tau && same(i as usize, j as usize) {
                bound[i as usize] += 1;
                bound[j as usize] += 1;
            }
        }
    }
    // The FIRST_REF_FULL smallest bounds (in `order`) among the far points.
    let mut choices: Vec<(usize, usize)> = (0..m)
        .filter(|&i| norm[i] >= REF_SCORE_FRACTION * best)
        .map(|i| (bound[i], i))
        .collect();
    choices.sort_unstable_by_key(order);
    choices.truncate(FIRST_REF_FULL);
    let exact = choices
        .iter()
        .map(|&(_, i)| {
            let c = count_in_window(&sorted, key[i], tau, usize::MAX, |j| {
                same(i, j) && near(norm[j], norm[i]) && sig.compatible(i, j, tau)
            });
            (c, i)
        })
        .min_by_key(order);
    (exact.map_or(0, |e| e.1), best)
}

/// `(value, index)` pairs sorted by value.
fn sorted_by_value(v: &[f64]) -> Vec<(f64, u32)> {
    let mut s: Vec<(f64, u32)> = v.iter().copied().zip(0..v.len() as u32).collect();
    s.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    s
}

/// How many points `j` pass `test`, where `test` implies `|value(j) − v| ≤ tau`, or some
/// number above `limit` once more than `limit` pass: only the window of `sorted` (see
/// [`sorted_by_value`]) around `v` is tested, widened far beyond round-off so that no
/// point passing `test` lies outside it.
fn count_in_window(
    sorted: &[(f64, u32)],
    v: f64,
    tau: f64,
    limit: usize,
    test: impl Fn(usize) -> bool,
) -> usize {
    let pad = tau + 1e-9 * (tau + v.abs());
    let a = sorted.partition_point(|e| e.0 < v - pad);
    let mut c = 0;
    for e in sorted[a..].iter().take_while(|e| e.0 <= v + pad) {
        if test(e.1 as usize) {
            c += 1;
            if c > limit {
                break;
            }
        }
    }
    c
}

/// A reference point must score (distance from the centroid, triangle area, tetrahedron
/// volume) at least this fraction of the best: enough for a well-conditioned frame.
pub const REF_SCORE_FRACTION: f64 = 0.5;

/// The reference points: a far point, a large triangle, and in 3D a large tetrahedron
/// (skipping degenerate ones). Among the well-conditioned choices ([`REF_SCORE_FRACTION`])
/// each is the one with the fewest possible images at tolerance `tau` (points at its
/// distances from the centroid and the earlier references), which keeps the depth-first
/// search narrow: on a spherical set the farthest point is no better than any other, but a
/// point whose distance to the first reference is rare has few candidate images.
pub(super) fn reference_points(f: &Distances, tau: f64, sig: &Signatures<'_>) -> Vec<usize> {
    let m = f.pts.len();
    let norm: Vec<f64> = f.pts.iter().map(|p| p.length()).collect();
    let near = |a: f64, b: f64| (a - b).abs() <= tau;
    let same = |i: usize, j: usize| f.same_label(i, j);
    let (r1, n1) = pick_first(&norm, sig, tau, same);
    let mut refs = vec![r1];
    let a = f.pts[r1];
    let areas: Vec<f64> = f.pts.iter().map(|p| a.cross(*p).length()).collect();
    // Candidates at a point's distance from `r1` come from a window of `r1`'s sorted row.
    let row1 = sorted_by_value(&f.dist[r1 * m..(r1 + 1) * m]);
    let (r2, area) = pick(&areas, |i, limit| {
        count_in_window(&row1, f.d(i, r1), tau, limit, |j| {
            same(i, j) && near(norm[j], norm[i]) && near(f.d(j, r1), f.d(i, r1))
        })
    });
    if area <= 1e-9 * n1 * n1 {
        return refs;
    }
    refs.push(r2);
    if !f.planar {
        let n = a.cross(f.pts[r2]);
        let vols: Vec<f64> = f.pts.iter().map(|p| n.dot(*p).abs()).collect();
        let (r3, vol) = pick(&vols, |i, limit| {
            count_in_window(&row1, f.d(i, r1), tau, limit, |j| {
                same(i, j)
                    && near(norm[j], norm[i])
                    && near(f.d(j, r1), f.d(i, r1))
                    && near(f.d(j, r2), f.d(i, r2))
            })
        });
        if vol > 1e-9 * n1 * n1 * n1 {
            refs.push(r3);
        }
    }
    refs
}
