//! One grouping's points in the working frame and their distance matrix, with what the
//! search reads from it: nearest neighbours, distance signatures, pair deviations.

use glam::{DMat3, DVec3};

/// The points of one grouping in the working frame, and their distances.
#[derive(Clone, Debug)]
pub struct Distances {
    /// Points relative to their centroid, in the working basis (z = 0 when planar).
    pub pts: Vec<DVec3>,
    /// Whether the search is planar (2D input, or a 3D set lying in a plane).
    pub planar: bool,
    /// Row-major distance matrix.
    pub dist: Vec<f64>,
    /// The largest distance from the centroid.
    pub radius: f64,
    /// The median nearest-neighbour distance (the typical point spacing); in a labelled
    /// set the nearest neighbour of the same label, and the radius when no two points share
    /// a label.
    pub spacing: f64,
    /// The median nearest-neighbour distance over points of any label (= `spacing` when
    /// unlabelled): how far a point can move and still be told from every other point.
    pub spacing_any: f64,
    /// Each point's [`NEAR_K`] nearest neighbours (row-major, fewer when `m ≤ NEAR_K`):
    /// the pairs a wrong permutation (swapped neighbours) usually breaks first.
    pub near: Vec<u32>,
    /// Each point's distance signature: its `min(`[`SIGNATURE_LEN`]`, m)` smallest
    /// distances to the points (itself included), sorted, row-major.
    pub signature: Vec<f64>,
    /// Each point's label id (empty when the set is unlabelled): a symmetry maps a point
    /// only onto a point of the same label.
    pub label: Vec<u32>,
}

/// Nearest neighbours per point checked before the full pair-deviation scan.
pub const NEAR_K: usize = 4;

/// The [`NEAR_K`] smallest `(distance bits, index)` of `row` without entry `skip`, in
/// order (slots past the row's length hold `u64::MAX`).
fn nearest_others(row: &[f64], skip: usize) -> [(u64, u32); NEAR_K] {
    let mut best = [(u64::MAX, u32::MAX); NEAR_K];
    for (j, d) in row.iter().enumerate() {
        let key = (d.to_bits(), j as u32);
        if j == skip || key >= best[NEAR_K - 1] {
            continue;
        }
        let mut t = NEAR_K - 1;
        while t > 0 && key < best[t - 1] {
            best[t] = best[t - 1];
            t -= 1;
        }
        best[t] = key;
    }
    best
}

impl Distances {
    /// Builds the frame from centred points and their label ids (if labelled).
    pub fn new(pts: Vec<DVec3>, planar: bool, labels: Option<Vec<u32>>) -> Self {
        let m = pts.len();
        // Whole rows in order (the same values as a mirrored half: `|a − b|` and `|b − a|`
        // round alike), which is faster than writing the lower half column by column.
        let mut dist = Vec::with_capacity(m * m);
        for &p in &pts {
            dist.extend(pts.iter().map(|&q| p.distance(q)));
        }
        let radius = pts.iter().map(|p| p.length()).fold(0.0, f64::max);
        // Per row, the signature is a selection of its smallest values (distances are
        // non-negative, so their bits order them as numbers, and integer keys select fast)
        // and the nearest neighbours one pass keeping the best few by (distance, index).
        let k = NEAR_K.min(m.saturating_sub(1));
        let sk = SIGNATURE_LEN.min(m);
        let mut near = Vec::with_capacity(m * k);
        let mut signature = Vec::with_capacity(m * sk);
        let mut nn: Vec<f64> = Vec::with_capacity(m);
        let mut nn_any: Vec<f64> = Vec::with_capacity(m);
        let mut bits: Vec<u64> = Vec::with_capacity(m);
        for i in 0..m {
            let row = &dist[i * m..(i + 1) * m];
            bits.clear();
            bits.extend(row.iter().map(|d| d.to_bits()));
            if sk < m {
                bits.select_nth_unstable(sk - 1);
            }
            bits[..sk].sort_unstable();
            signature.extend(bits[..sk].iter().map(|&b| f64::from_bits(b)));
            let best = nearest_others(row, i);
            let nearest = best
                .first()
                .filter(|_| k > 0)
                .map_or(f64::INFINITY, |e| f64::from_bits(e.0));
            nn_any.push(nearest);
            match &labels {
                // A point can be mistaken only for a point of its own label, so the
                // spacing that bounds the tolerance is the nearest same-label distance
                // (points alone in their label have none).
                Some(l) => nn.extend(
                    (0..m)
                        .filter(|&j| j != i && l[j] == l[i])
                        .map(|j| row[j])
                        .min_by(f64::total_cmp),
                ),
                None => nn.push(nearest),
            }
            near.extend(best[..k].iter().map(|e| e.1));
        }
        nn.sort_by(f64::total_cmp);
        nn_any.sort_by(f64::total_cmp);
        let spacing_any = nn_any
            .get(m / 2)
            .copied()
            .filter(|d| d.is_finite())
            .unwrap_or(radius);
        let spacing = nn
            .get(nn.len() / 2)
            .copied()
            .filter(|d| d.is_finite())
            .unwrap_or(radius);
        Self {
            pts,
            planar,
            dist,
            radius,
            spacing,
            spacing_any,
            near,
            signature,
            label: labels.unwrap_or_default(),
        }
    }

    /// Whether points `i` and `j` carry the same label (always, when unlabelled).
    pub fn same_label(&self, i: usize, j: usize) -> bool {
        self.label.is_empty() || self.label[i] == self.label[j]
    }

    /// The largest change of a nearest-neighbour distance under `perm` (a lower bound of
    /// [`Distances::pair_deviation`], in O(m)).
    pub fn near_pair_deviation(&self, perm: &[u32]) -> f64 {
        let m = self.pts.len();
        let k = self.near.len().checked_div(m).unwrap_or(0);
        let mut worst: f64 = 0.0;
        for i in 0..m {
            let pi = perm[i] as usize;
            for &j in &self.near[i * k..(i + 1) * k] {
                let pj = perm[j as usize] as usize;
                worst = worst.max((self.dist[i * m + j as usize] - self.dist[pi * m + pj]).abs());
            }
        }
        worst
    }

    /// The distance between points `i` and `j`.
    pub fn d(&self, i: usize, j: usize) -> f64 {
        self.dist[i * self.pts.len() + j]
    }

    /// `max |d(i,j) − d(π i, π j)|` over all pairs (stops early once above `stop_above`):
    /// the plain definition, which [`Distances::pair_deviation_bounded`] must equal.
    #[cfg(test)]
    pub fn pair_deviation(&self, perm: &[u32], stop_above: f64) -> f64 {
        let m = self.pts.len();
        let mut worst: f64 = 0.0;
        for i in 0..m {
            let pi = perm[i] as usize;
            let row = &self.dist[i * m + i + 1..(i + 1) * m];
            let prow = &self.dist[pi * m..(pi + 1) * m];
            worst = worst.max(row_deviation(row, prow, &perm[i + 1..]));
            if worst > stop_above {
                return worst;
            }
        }
        worst
    }
}

/// `max_j |row[j] − prow[perm[j]]|` (0 for an empty row): one row of a permutation's pair
/// deviation. Four independent running maxima: the max is exact in any order, and one chain
/// of dependent maxima would be the bottleneck of this O(m) inner loop.
fn row_deviation(row: &[f64], prow: &[f64], perm: &[u32]) -> f64 {
    let mut acc = [0.0f64; 4];
    let (rc, pc) = (row.chunks_exact(4), perm.chunks_exact(4));
    let (rr, pr) = (rc.remainder(), pc.remainder());
    for (r, p) in rc.zip(pc) {
        for t in 0..4 {
            let dev = (r[t] - prow[p[t] as usize]).abs();
            if dev > acc[t] {
                acc[t] = dev;
            }
        }
    }
    for (r, &p) in rr.iter().zip(pr) {
        acc[0] = acc[0].max((r - prow[p as usize]).abs());
    }
    acc[0].max(acc[1]).max(acc[2].max(acc[3]))
}

impl Distances {
    /// [`Distances::pair_deviation`] of `perm`, the same value, skipping the pairs that the
    /// residuals `res[i] = |q xᵢ − x_π(i)|` of an orthogonal map `q` prove cannot raise the
    /// maximum. `|d(i,j) − d(π i, π j)| ≤ res[i] + res[j]` (triangle inequality, `q`
    /// preserving distances), so once some deviation `w` is known (first the largest over
    /// the nearest-neighbour pairs), only the rows of the points with `2 res[i] > w` can
    /// hold a larger one; they are scanned in decreasing residual order, and the scan stops
    /// when `2 res[i]` falls below the largest deviation found. `slack` (far above
    /// round-off, plus what `q`'s departure from orthogonality allows) keeps every skipped
    /// pair strictly below it.
    pub fn pair_deviation_bounded(
        &self,
        perm: &[u32],
        res: &[f64],
        q: DMat3,
        stop_above: f64,
    ) -> f64 {
        let m = self.pts.len();
        let qtq = q.transpose() * q - DMat3::IDENTITY;
        let orth = qtq
            .to_cols_array()
            .iter()
            .fold(0.0f64, |a, x| a.max(x.abs()));
        let slack = 1e-9 * self.radius + 8.0 * orth * self.radius;
        let mut worst = self.near_pair_deviation(perm);
        if worst > stop_above {
            return worst;
        }
        let mut rows: Vec<u32> = (0..m as u32)
            .filter(|&i| 2.0 * res[i as usize] + slack > worst)
            .collect();
        rows.sort_unstable_by(|&a, &b| res[b as usize].total_cmp(&res[a as usize]).then(a.cmp(&b)));
        for &i in &rows {
            let i = i as usize;
            // Every pair not yet scanned has both residuals at most res[i].
            if 2.0 * res[i] + slack <= worst {
                break;
            }
            let pi = perm[i] as usize;
            let row = &self.dist[i * m..(i + 1) * m];
            let prow = &self.dist[pi * m..(pi + 1) * m];
            worst = worst.max(row_deviation(row, prow, perm));
            if worst > stop_above {
                return worst;
            }
        }
        worst
    }
}

/// Entries of a signature: the nearest neighbours discriminate most (on the shared sets 32
/// entries give the same fewest-partner counts as the whole sorted row) and a prefix costs
/// a selection instead of a sort of the row.
pub const SIGNATURE_LEN: usize = 32;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::splitmix::SplitMix64;

    #[test]
    fn the_bounded_pair_deviation_is_the_plain_one() {
        let mut rng = SplitMix64(11);
        for case in 0..300 {
            let m = 2 + rng.below(40);
            let planar = case % 2 == 0;
            let pts: Vec<DVec3> = (0..m)
                .map(|_| {
                    let z = if planar { 0.0 } else { rng.range(-1.0, 1.0) };
                    DVec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), z)
                })
                .collect();
            let d = Distances::new(pts.clone(), planar, None);
            // A permutation that swaps a few points: most pairs keep their distance.
            let mut perm: Vec<u32> = (0..m as u32).collect();
            for _ in 0..rng.below(4) {
                let (a, b) = (rng.below(m), rng.below(m));
                perm.swap(a, b);
            }
            let q = DMat3::IDENTITY;
            let res: Vec<f64> = (0..m)
                .map(|i| (q * pts[i] - pts[perm[i] as usize]).length())
                .collect();
            let plain = d.pair_deviation(&perm, f64::INFINITY);
            assert_eq!(
                d.pair_deviation_bounded(&perm, &res, q, f64::INFINITY),
                plain,
                "case {case}"
            );
            assert!(d.near_pair_deviation(&perm) <= plain);
        }
    }
}
