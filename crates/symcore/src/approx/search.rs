//! Stage 2: the symmetries of one grouping (the proto-symmetry search).
//!
//! The points are ordered as reference points: the centroid `c` (fixed by every symmetry),
//! a far point, a point making a large triangle with those two, and in 3D a point making a
//! large tetrahedron (among the well-conditioned choices, those with the fewest possible
//! images). A depth-first search tries every image of the reference points that keeps all
//! their pairwise distances (and their distances to `c`) within the tolerance τ and whose
//! distance signature (sorted nearest distances) matches the reference's within τ. Each
//! complete assignment fixes an orthogonal map `Q` about `c` (in 3D the orthogonal polar
//! factor, proper or improper; in 2D both handednesses are tried); every point is then sent
//! to the nearest *admissible* point of its image (one whose distances to the centroid and
//! to the reference images match within τ) within the match radius, read from a uniform
//! grid ([`super::grid`], cells of 1.5 τ; first within τ/2, where a true symmetry's image
//! almost always has its match, then within the whole radius); the result must be a
//! bijection (Kuhn's augmenting paths over the same admissible images within the match
//! radius repair near ties, building a point's candidate list only when a path needs it),
//! `Q` is refitted by least squares on all points and the match redone until it is stable
//! (a point keeps its previous match without a query when its image moved less than the
//! gap to the next admissible point). A frame's first extension starts from a guess, the
//! product of two permutations found before that sends the reference points to the frame's
//! images, and keeps a guessed match without a query when the image lies within half of
//! that point's nearest-neighbour distance (so it is the nearest point of all): a group's
//! elements after the first few are all such products, and the search visits the first
//! reference point's own branch (the identity and its stabiliser) first. The permutation
//! is kept if its residuals stay within the match radius and every pairwise distance is
//! preserved within τ (the maximum is exact; the residuals bound each pair's change, so
//! only the rows of the points with large residuals are scanned).
//!
//! Every shortcut here returns exactly what the plain procedure returns (the nearest
//! admissible point, the matching, the maximum deviation); only the work counted in
//! `nodes` differs.
//!
//! One search at the top of a tolerance range finds every permutation any smaller tolerance
//! would find, with its *pair deviation* `max |d(pᵢ,pⱼ) − d(p_π(i),p_π(j))|`; the automatic
//! tolerance ([`super::tolerance`]) reads the whole count-versus-tolerance curve from it.

use super::grid::Grid;
use super::group::FxHasher;
use super::linalg::{best_orthogonal, best_orthogonal_2d, outer};
use crate::clock::Deadline;
use glam::{DMat3, DVec3};
use std::collections::{HashMap, HashSet};
use std::hash::BuildHasherDefault;

/// The image of a point must lie within this many tolerances of its match: the frame fit
/// from three or four reference points can be off by a few τ at the far side of the set.
pub const MATCH_RADIUS_TAUS: f64 = 3.0;

/// The extension looks for a point's image first within this many tolerances
/// (the nearest-point query); the fitted map of a true symmetry is usually much closer.
pub const FIRST_RADIUS_TAUS: f64 = 0.5;

/// Cell size of the extension's grid in tolerances: half the match radius, so the first
/// query visits a few cells and the whole-radius query at most five per axis.
pub const GRID_CELL_TAUS: f64 = 1.5;

/// Refit-and-rematch rounds after the frame fit; the match is stable after one or two.
const REFIT_ROUNDS: usize = 3;

/// A frame's first extension looks for a guess ([`Searcher::extend`]) once this many
/// points are matched.
const GUESS_AFTER: usize = 2;

/// Why a search stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SearchStatus {
    /// Every branch was explored.
    Complete,
    /// The deterministic node limit was reached; the result is what was found so far.
    NodeLimit,
    /// The time limit passed; the result is what was found so far.
    TimeLimit,
}

/// The points of one grouping in the working frame.
#[derive(Clone, Debug)]
pub struct Frame {
    /// Points relative to their centroid, in the working basis (z = 0 when planar).
    pub pts: Vec<DVec3>,
    /// Whether the search is planar (2D input, or a 3D set lying in a plane).
    pub planar: bool,
    /// Row-major distance matrix.
    pub dist: Vec<f64>,
    /// The largest distance from the centroid.
    pub radius: f64,
    /// The median nearest-neighbour distance (the typical point spacing).
    pub spacing: f64,
    /// Each point's [`NEAR_K`] nearest neighbours (row-major, fewer when `m ≤ NEAR_K`):
    /// the pairs a wrong permutation (swapped neighbours) usually breaks first.
    pub near: Vec<u32>,
    /// Each point's distance signature: its `min(`[`SIGNATURE_LEN`]`, m)` smallest
    /// distances to the points (itself included), sorted, row-major.
    pub signature: Vec<f64>,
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

impl Frame {
    /// Builds the frame from centred points.
    pub fn new(pts: Vec<DVec3>, planar: bool) -> Self {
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
            nn.push(
                best.first()
                    .filter(|_| k > 0)
                    .map_or(f64::INFINITY, |e| f64::from_bits(e.0)),
            );
            near.extend(best[..k].iter().map(|e| e.1));
        }
        nn.sort_by(f64::total_cmp);
        let spacing = nn
            .get(m / 2)
            .copied()
            .filter(|d| d.is_finite())
            .unwrap_or(radius);
        Self {
            pts,
            planar,
            dist,
            radius,
            spacing,
            near,
            signature,
        }
    }

    /// Whether some point's distance to one of its nearest neighbours changes by more than
    /// `tau` under `perm`: an O(m) test that rejects most wrong permutations before
    /// [`Frame::pair_deviation`] (it implies a pair deviation above `tau`).
    pub fn breaks_near_pairs(&self, perm: &[u32], tau: f64) -> bool {
        self.near_pair_deviation(perm) > tau
    }

    /// The largest change of a nearest-neighbour distance under `perm` (a lower bound of
    /// [`Frame::pair_deviation`], in O(m)).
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

    fn d(&self, i: usize, j: usize) -> f64 {
        self.dist[i * self.pts.len() + j]
    }

    /// `max |d(i,j) − d(π i, π j)|` over all pairs (stops early once above `stop_above`).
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

impl Frame {
    /// [`Frame::pair_deviation`] of `perm`, the same value, skipping the pairs that the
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

/// One permutation found, with its fitted map.
#[derive(Clone, Debug)]
pub struct Found {
    /// `perm[i]` is the index point `i` maps to.
    pub perm: Vec<u32>,
    /// The least-squares orthogonal map in the working frame.
    pub q: DMat3,
    /// Largest pairwise-distance change.
    pub pair_dev: f64,
    /// Largest `|Q xᵢ − x_π(i)|`.
    pub res_max: f64,
    /// Root-mean-square of the same.
    pub res_rms: f64,
}

/// What a search returns.
#[derive(Clone, Debug)]
pub struct Outcome {
    /// Distinct permutations, identity first then lexicographic.
    pub found: Vec<Found>,
    /// Work done (DFS nodes plus nearest-neighbour queries).
    pub nodes: u64,
    /// Whether it finished.
    pub status: SearchStatus,
}

/// Each point's *distance signature*: its [`SIGNATURE_LEN`] smallest distances to the
/// points, sorted. A permutation with pair deviation at most τ maps every point `i` to a
/// point whose signature matches `i`'s within τ entry by entry (two multisets paired within
/// τ have their sorted sequences within τ, and so their smallest entries), so a reference
/// point can only go to the points [`Signatures::compatible`] with it. On a noisy set with
/// few symmetries most points have few such partners, although nearly all lie at the same
/// distance from the centroid.
struct Signatures<'f> {
    k: usize,
    /// Row-major, `k` sorted distances per point ([`Frame::signature`]).
    sorted: &'f [f64],
}

/// Entries of a signature: the nearest neighbours discriminate most (on the shared sets 32
/// entries give the same fewest-partner counts as the whole sorted row) and a prefix costs
/// a selection instead of a sort of the row.
pub const SIGNATURE_LEN: usize = 32;

/// Signature entries compared first when choosing the first reference point (a cheap
/// upper bound on its number of compatible points); the [`FIRST_REF_FULL`] best are then
/// counted exactly.
const PROBES: [usize; 8] = [1, 2, 3, 4, 8, 16, 24, 31];

/// First-reference choices whose compatible points are counted exactly.
const FIRST_REF_FULL: usize = 4;

impl<'f> Signatures<'f> {
    fn new(f: &'f Frame) -> Self {
        Self {
            k: SIGNATURE_LEN.min(f.pts.len()),
            sorted: &f.signature,
        }
    }

    fn row(&self, i: usize) -> &[f64] {
        &self.sorted[i * self.k..(i + 1) * self.k]
    }

    /// Whether `j`'s signature matches `i`'s within `tau` at every entry.
    fn compatible(&self, i: usize, j: usize, tau: f64) -> bool {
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

/// Limits for one search.
#[derive(Clone, Copy, Debug)]
pub struct Limits<'a> {
    /// Deterministic work limit.
    pub node_limit: u64,
    /// Wall-clock limit.
    pub deadline: &'a Deadline,
}

struct Searcher<'a> {
    f: &'a Frame,
    tau: f64,
    match_r: f64,
    refs: Vec<usize>,
    bands: Vec<Vec<usize>>,
    /// Per reference level, which points' signatures are compatible with the reference's.
    ref_ok: Vec<Vec<bool>>,
    /// The points by cell, for the nearest-admissible-image queries.
    grid: Grid,
    nodes: u64,
    limits: Limits<'a>,
    status: SearchStatus,
    seen: HashSet<Vec<u32>, BuildHasherDefault<FxHasher>>,
    found: Vec<Found>,
    /// Distances to the centroid.
    norms: Vec<f64>,
    /// The last extension's matches, for [`Searcher::nearest`] to reuse.
    prev: Matches,
    /// Scratch buffers of [`Searcher::extend`].
    perm_buf: Vec<u32>,
    used_buf: Vec<bool>,
    /// The order in which [`Searcher::extend`] visits the points: a point whose image had
    /// no admissible match moves to the front, so the next wrong frame (which usually fails
    /// on the same few points) is rejected after one or two candidate lists instead of
    /// several. Any order gives the same answer; this one only fails sooner.
    order: Vec<u32>,
    /// Guesses for the extension, from the permutations found so far ([`Known`]).
    known: Known,
    /// Scratch buffer of [`Searcher::guess`].
    guess_buf: Vec<u32>,
    /// Each point's distance to its nearest neighbour: an image nearer to a point than
    /// half of it has that point as its nearest point of all.
    isolation: Vec<f64>,
}

/// The permutations found so far, indexed by their images of the reference points, so that
/// a new frame's permutation can be guessed as a product of two of them
/// ([`Searcher::guess`]): a group's elements are products of the elements found before
/// them, and a guess costs a few array reads per point where a nearest-point query costs a
/// grid scan. Guesses are checked point by point ([`Searcher::nearest`]); a wrong one only
/// costs the check.
#[derive(Default)]
struct Known {
    /// Per found permutation, its inverse.
    inverse: Vec<Vec<u32>>,
    /// Found permutation by its images of the reference points (unused slots `u32::MAX`).
    by_refs: HashMap<[u32; 3], usize, BuildHasherDefault<FxHasher>>,
    /// Whether some found permutation sends the first reference point to this point.
    first_image: Vec<bool>,
}

/// Per point, its nearest admissible image in the last extension, the image point `y` it
/// was matched for, and the gap that separates it from the other admissible points
/// ([`Searcher::nearest`]).
struct Matches {
    nn: Vec<u32>,
    y: Vec<DVec3>,
    gap: Vec<f64>,
}

/// Finds every permutation of the frame's points that preserves all pairwise distances
/// within `tau` and comes from an orthogonal map about the centroid.
pub fn search(f: &Frame, tau: f64, limits: Limits<'_>) -> Outcome {
    let m = f.pts.len();
    let sig = Signatures::new(f);
    let refs = reference_points(f, tau, &sig);
    let ref_ok: Vec<Vec<bool>> = refs
        .iter()
        .map(|&r| (0..m).map(|j| sig.compatible(r, j, tau)).collect())
        .collect();
    let match_r = MATCH_RADIUS_TAUS * tau;
    let mut by_norm: Vec<(f64, usize)> = f.pts.iter().map(|p| p.length()).zip(0..m).collect();
    by_norm.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    let bands = refs
        .iter()
        .map(|&r| {
            let nr = f.pts[r].length();
            let lo = by_norm.partition_point(|e| e.0 < nr - tau);
            let hi = by_norm.partition_point(|e| e.0 <= nr + tau);
            let mut v: Vec<usize> = by_norm[lo..hi].iter().map(|e| e.1).collect();
            v.sort_unstable();
            v
        })
        .collect();
    let order = (0..m as u32).collect();
    let mut s = Searcher {
        f,
        tau,
        match_r,
        refs,
        bands,
        ref_ok,
        grid: Grid::new(&f.pts, GRID_CELL_TAUS * tau),
        nodes: (m * m) as u64,
        limits,
        status: SearchStatus::Complete,
        seen: HashSet::default(),
        found: Vec::new(),
        norms: f.pts.iter().map(|p| p.length()).collect(),
        prev: Matches {
            nn: vec![0; m],
            y: vec![DVec3::ZERO; m],
            gap: vec![0.0; m],
        },
        perm_buf: Vec::new(),
        used_buf: Vec::new(),
        order,
        known: Known {
            first_image: vec![false; m],
            ..Known::default()
        },
        guess_buf: Vec::new(),
        isolation: isolation(f),
    };
    let mut images = Vec::with_capacity(4);
    s.dfs(&mut images);
    let mut found = s.found;
    found.sort_by(|a, b| a.perm.cmp(&b.perm));
    Outcome {
        found,
        nodes: s.nodes,
        status: s.status,
    }
}

/// [`Known::by_refs`]'s key: the images of the (at most three) reference points.
fn refs_key(images: impl Iterator<Item = u32>) -> [u32; 3] {
    let mut key = [u32::MAX; 3];
    for (slot, j) in key.iter_mut().zip(images) {
        *slot = j;
    }
    key
}

/// Each point's distance to its nearest other point (infinite for a single point).
fn isolation(f: &Frame) -> Vec<f64> {
    let m = f.pts.len();
    let k = f.near.len().checked_div(m).unwrap_or(0);
    (0..m)
        .map(|i| {
            f.near
                .get(i * k)
                .filter(|_| k > 0)
                .map_or(f64::INFINITY, |&j| f.d(i, j as usize))
        })
        .collect()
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
/// largest distance from the centroid, the one with the fewest points whose signatures are
/// compatible with its own (ties to the farther point, then the lower index). The count is
/// bounded first on a few signature entries ([`Signatures::probes`]) for every choice, then
/// taken exactly for the [`FIRST_REF_FULL`] choices with the smallest bounds. Returns it
/// with the largest distance.
fn pick_first(norm: &[f64], sig: &Signatures<'_>, tau: f64) -> (usize, f64) {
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
            if w <= tau {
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
                near(norm[j], norm[i]) && sig.compatible(i, j, tau)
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
fn reference_points(f: &Frame, tau: f64, sig: &Signatures<'_>) -> Vec<usize> {
    let m = f.pts.len();
    let norm: Vec<f64> = f.pts.iter().map(|p| p.length()).collect();
    let near = |a: f64, b: f64| (a - b).abs() <= tau;
    let (r1, n1) = pick_first(&norm, sig, tau);
    let mut refs = vec![r1];
    let a = f.pts[r1];
    let areas: Vec<f64> = f.pts.iter().map(|p| a.cross(*p).length()).collect();
    // Candidates at a point's distance from `r1` come from a window of `r1`'s sorted row.
    let row1 = sorted_by_value(&f.dist[r1 * m..(r1 + 1) * m]);
    let (r2, area) = pick(&areas, |i, limit| {
        count_in_window(&row1, f.d(i, r1), tau, limit, |j| {
            near(norm[j], norm[i]) && near(f.d(j, r1), f.d(i, r1))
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
                near(norm[j], norm[i])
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

impl Searcher<'_> {
    fn tick(&mut self, work: u64) -> bool {
        if self.status != SearchStatus::Complete {
            return false;
        }
        self.nodes += work;
        if self.nodes >= self.limits.node_limit {
            self.status = SearchStatus::NodeLimit;
            return false;
        }
        if self.nodes % 4096 < work && self.limits.deadline.expired() {
            self.status = SearchStatus::TimeLimit;
            return false;
        }
        true
    }

    fn dfs(&mut self, images: &mut Vec<usize>) {
        let level = images.len();
        if level == self.refs.len() {
            self.complete(images);
            return;
        }
        let r = self.refs[level];
        let cands: Vec<usize> = if level == 0 {
            // The first reference point's own branch first: it holds the identity and the
            // other symmetries fixing that point, from which the later frames' permutations
            // are guessed. (The set found does not depend on the order.)
            let ok = &self.ref_ok[0];
            std::iter::once(r)
                .chain(self.bands[0].iter().copied().filter(|&j| j != r && ok[j]))
                .collect()
        } else {
            // Candidates at the right distance from the first image.
            let target = self.f.d(r, self.refs[0]);
            let mut band = Vec::new();
            self.band(images[0], target, &mut band);
            let nr = self.norms[r];
            let ok = &self.ref_ok[level];
            band.into_iter()
                .map(|j| j as usize)
                .filter(|&j| ok[j] && (self.norms[j] - nr).abs() <= self.tau)
                .collect()
        };
        for j in cands {
            if !self.tick(1) {
                return;
            }
            if images.contains(&j) {
                continue;
            }
            let ok = (1..level)
                .all(|l| (self.f.d(j, images[l]) - self.f.d(r, self.refs[l])).abs() <= self.tau);
            if ok {
                images.push(j);
                self.dfs(images);
                images.pop();
            }
        }
    }

    /// The points whose distance to `j` is within τ of `target`, into `out` (a scan of
    /// `j`'s distances: the depth-first search reads a band only per candidate image of a
    /// reference point).
    fn band(&mut self, j: usize, target: f64, out: &mut Vec<u32>) {
        let (lo, hi) = (target - self.tau, target + self.tau);
        out.clear();
        let m = self.f.pts.len();
        self.nodes += (m / 16) as u64;
        let d = &self.f.dist[j * m..(j + 1) * m];
        out.extend((0..m as u32).filter(|&k| {
            let x = d[k as usize];
            x >= lo && x <= hi
        }));
    }

    /// The admissible image of `i` nearest to `y` within the match radius (ties to the
    /// lower index): looked for first within [`FIRST_RADIUS_TAUS`]` · τ` (where it
    /// almost always is, and a point found there is nearer than any outside), then within
    /// the whole radius.
    ///
    /// With `reuse`, the previous extension's match of `i` (for the same reference images)
    /// is kept without a query when `y` moved so little that the match's *gap* (a lower
    /// bound on every other admissible point's distance from the previous image) still
    /// separates it: `|x_j − y| < gap − |y − y_prev|` (with a margin far above round-off)
    /// proves `j` is still the nearest. The refit after a frame fit moves images by about
    /// the residuals, so the second extension of a true symmetry needs few queries.
    ///
    /// A `guess` ([`Searcher::guess`]) is returned without a query when
    /// [`Searcher::confirm`] proves it is the answer.
    fn nearest(
        &mut self,
        i: usize,
        y: DVec3,
        images: &[usize],
        reuse: bool,
        guess: Option<u32>,
    ) -> Option<u32> {
        let margin = 1e-9 * (self.f.radius + self.match_r);
        if let Some(j) = guess
            && let Some(gap) = self.confirm(i, j, y, images, margin)
        {
            self.prev.nn[i] = j;
            self.prev.y[i] = y;
            self.prev.gap[i] = gap;
            return Some(j);
        }
        if reuse {
            let j = self.prev.nn[i];
            let lb = self.prev.gap[i] - y.distance(self.prev.y[i]) - margin;
            if self.f.pts[j as usize].distance(y) + margin < lb {
                self.prev.y[i] = y;
                self.prev.gap[i] = lb;
                return Some(j);
            }
        }
        let (j, gap) = self
            .nearest_within(i, y, FIRST_RADIUS_TAUS * self.tau, images)
            .or_else(|| self.nearest_within(i, y, self.match_r, images))?;
        self.prev.nn[i] = j;
        self.prev.y[i] = y;
        self.prev.gap[i] = gap;
        Some(j)
    }

    /// Whether `j` is what the two queries of [`Searcher::nearest`] return for the image
    /// `y` of `i`, proven without them; then a lower bound on its gap. It is when `j` is
    /// admissible, passes a query's radius test (the first radius, else the match radius,
    /// as the queries test it) and `y` lies within half of `j`'s isolation `s`: every other
    /// point `k` is then farther, `|x_k − y| ≥ |x_k − x_j| − |x_j − y| ≥ s − d > d`, so no
    /// query finds another point at least as near (and the first query finds none at all
    /// when `j` is outside its radius). The gap is at least `s − d`, capped by the radius.
    fn confirm(&self, i: usize, j: u32, y: DVec3, images: &[usize], margin: f64) -> Option<f64> {
        let ds = (self.f.pts[j as usize] - y).length_squared();
        let d = ds.sqrt();
        let s = self.isolation[j as usize];
        if 2.0 * d + margin >= s {
            return None;
        }
        let r = [FIRST_RADIUS_TAUS * self.tau, self.match_r]
            .into_iter()
            .find(|&r| ds <= r * r * (1.0 + 1e-9) && d <= r)?;
        self.admissible(i, j as usize, images)
            .then(|| (s - d - margin).min(r))
    }

    /// A guess at the permutation of the frame `images` (into `out`): `p ∘ s` for found
    /// permutations `p` and `s` where `s` sends the reference points to `p⁻¹(images)`, so
    /// that `p ∘ s` sends them to `images`. If the found permutations are part of a group,
    /// the frame's permutation is such a product once enough of the group is known.
    fn guess(&self, images: &[usize], out: &mut Vec<u32>) -> bool {
        let k = &self.known;
        for (p, inv) in self.found.iter().zip(&k.inverse) {
            if !k.first_image[inv[images[0]] as usize] {
                continue;
            }
            let Some(&s) = k.by_refs.get(&refs_key(images.iter().map(|&j| inv[j]))) else {
                continue;
            };
            out.clear();
            out.extend(self.found[s].perm.iter().map(|&x| p.perm[x as usize]));
            return true;
        }
        false
    }

    /// Records a found permutation for [`Searcher::guess`].
    fn remember(&mut self, perm: &[u32]) {
        let index = self.found.len();
        let mut inverse = vec![0u32; perm.len()];
        for (i, &j) in perm.iter().enumerate() {
            inverse[j as usize] = i as u32;
        }
        self.known.inverse.push(inverse);
        let key = refs_key(self.refs.iter().map(|&r| perm[r]));
        self.known.by_refs.entry(key).or_insert(index);
        self.known.first_image[perm[self.refs[0]] as usize] = true;
    }

    /// The admissible image of `i` nearest to `y` within `r`, with its gap: the distance of
    /// the second nearest admissible point within `r`, or `r`.
    fn nearest_within(&self, i: usize, y: DVec3, r: f64, images: &[usize]) -> Option<(u32, f64)> {
        // Squared distances screen the grid's extra points (with room for the rounding of
        // the square root, so no point within `r` is screened out).
        let r2 = r * r * (1.0 + 1e-9);
        let mut best: Option<(f64, u32)> = None;
        let mut second = r;
        self.grid.near(y, r, |j| {
            let ds = (self.f.pts[j as usize] - y).length_squared();
            if ds > r2 {
                return;
            }
            let d = ds.sqrt();
            if d > r {
                return;
            }
            let better = best.is_none_or(|b| (d, j) < b);
            if (better || d < second) && self.admissible(i, j as usize, images) {
                if better {
                    if let Some(b) = best {
                        second = second.min(b.0);
                    }
                    best = Some((d, j));
                } else {
                    second = second.min(d);
                }
            }
        });
        best.map(|b| (b.1, second))
    }

    /// Whether `j` can be the image of `i` given the reference images: distances to the
    /// centroid and to every reference point kept within τ.
    fn admissible(&self, i: usize, j: usize, images: &[usize]) -> bool {
        // Rows of the references and their images (the matrix is symmetric): each image
        // point's candidates read one contiguous row per reference.
        let m = self.f.pts.len();
        (self.norms[i] - self.norms[j]).abs() <= self.tau
            && self.refs.iter().zip(images).all(|(&r, &img)| {
                (self.f.dist[r * m + i] - self.f.dist[img * m + j]).abs() <= self.tau
            })
    }

    fn complete(&mut self, images: &[usize]) {
        // Admissibility does not depend on the map: if the point that rejected the last
        // frame has no admissible image at all here, every extension of this frame fails
        // on it, so the frame is dropped before a map is fitted (on a set where every
        // point is compatible with every other most frames end here).
        if let Some(&i) = self.order.first()
            && !(0..self.f.pts.len()).any(|j| self.admissible(i as usize, j, images))
        {
            return;
        }
        let pairs: Vec<(DVec3, DVec3)> = self
            .refs
            .iter()
            .zip(images)
            .map(|(&r, &j)| (self.f.pts[r], self.f.pts[j]))
            .collect();
        let qs: Vec<DMat3> = if self.f.planar {
            vec![
                best_orthogonal_2d(pairs.iter().copied(), true),
                best_orthogonal_2d(pairs.iter().copied(), false),
            ]
        } else if pairs.len() == 3 {
            let mut mm = DMat3::ZERO;
            for (x, y) in &pairs {
                mm += outer(*y, *x);
            }
            vec![best_orthogonal(mm)]
        } else {
            // A degenerate 3D set (collinear) is handled as planar by the caller; with
            // fewer than three references nothing sensible can be fitted here.
            Vec::new()
        };
        for q in qs {
            self.try_map(q, images);
        }
    }

    fn try_map(&mut self, mut q: DMat3, images: &[usize]) {
        let mut perm = None;
        for round in 0..REFIT_ROUNDS {
            let Some(p) = self.extend(q, images, round > 0) else {
                return;
            };
            if perm.as_ref() == Some(&p) {
                break; // stable: `q` is already the refit of `p`
            }
            q = self.refit(&p);
            perm = Some(p);
        }
        let Some(perm) = perm else {
            return;
        };
        if self.seen.contains(&perm) {
            return;
        }
        let m = self.f.pts.len() as u64;
        if !self.tick(m * m / 16 + 1) {
            return;
        }
        self.seen.insert(perm.clone());
        let res: Vec<f64> = perm
            .iter()
            .enumerate()
            .map(|(i, &j)| (q * self.f.pts[i] - self.f.pts[j as usize]).length())
            .collect();
        let (mut rmax, mut rss) = (0.0f64, 0.0);
        for &r in &res {
            rmax = rmax.max(r);
            rss += r * r;
        }
        if rmax > self.match_r {
            return; // not close to any orthogonal map
        }
        let dev = self.f.pair_deviation_bounded(&perm, &res, q, self.tau);
        if dev > self.tau {
            return;
        }
        self.remember(&perm);
        self.found.push(Found {
            perm,
            q,
            pair_dev: dev,
            res_max: rmax,
            res_rms: (rss / m as f64).sqrt(),
        });
    }

    /// Least-squares orthogonal map for a permutation (in 2D the better handedness).
    fn refit(&self, perm: &[u32]) -> DMat3 {
        let pairs = perm
            .iter()
            .enumerate()
            .map(|(i, &j)| (self.f.pts[i], self.f.pts[j as usize]));
        if self.f.planar {
            let a = best_orthogonal_2d(pairs.clone(), true);
            let b = best_orthogonal_2d(pairs.clone(), false);
            let err = |q: DMat3| {
                pairs
                    .clone()
                    .map(|(x, y)| (q * x - y).length_squared())
                    .sum::<f64>()
            };
            if err(b) < err(a) { b } else { a }
        } else {
            let mut mm = DMat3::ZERO;
            for (x, y) in pairs {
                mm += outer(y, x);
            }
            best_orthogonal(mm)
        }
    }

    /// Nearest admissible images ([`Searcher::nearest`]), repaired into a bijection if
    /// needed.
    /// `reuse`: the previous extension (same reference images) matched every point; else
    /// the matches are guessed ([`Searcher::guess`]) once the first [`GUESS_AFTER`] points
    /// have theirs (those are the points that rejected recent frames: most wrong frames
    /// fail there, before a guess is worth looking for).
    fn extend(&mut self, q: DMat3, images: &[usize], reuse: bool) -> Option<Vec<u32>> {
        let m = self.f.pts.len();
        let mut perm = std::mem::take(&mut self.perm_buf);
        perm.clear();
        perm.resize(m, u32::MAX);
        let mut used = std::mem::take(&mut self.used_buf);
        used.clear();
        used.resize(m, false);
        let mut clash = false;
        let mut ok = true;
        let mut done = 0u64;
        let mut guess = std::mem::take(&mut self.guess_buf);
        let mut guessed = false;
        for o in 0..m {
            if o == GUESS_AFTER && !reuse {
                guessed = self.guess(images, &mut guess);
            }
            let i = self.order[o] as usize;
            let hint = guessed.then(|| guess[i]);
            let Some(j) = self.nearest(i, q * self.f.pts[i], images, reuse, hint) else {
                self.order[..=o].rotate_right(1);
                ok = false;
                break;
            };
            perm[i] = j;
            done += 1;
            if std::mem::replace(&mut used[j as usize], true) {
                clash = true;
            }
        }
        let work = done + 1;
        self.used_buf = used;
        self.guess_buf = guess;
        // A failed extension leaves the previous matches partly overwritten, and
        // `try_map` stops: nothing reuses them.
        if !ok || !self.tick(work) {
            self.perm_buf = perm;
            return None;
        }
        if !clash {
            return Some(perm);
        }
        let repaired = self.matching(q, images, &perm);
        self.perm_buf = perm;
        repaired
    }

    /// The admissible images of `i` within the match radius of `y`, nearest first (ties
    /// to the lower index).
    fn candidates(&self, i: usize, y: DVec3, images: &[usize]) -> Vec<u32> {
        let mut near: Vec<(f64, u32)> = Vec::new();
        self.grid.near(y, self.match_r, |j| {
            let d = self.f.pts[j as usize].distance(y);
            if d <= self.match_r && self.admissible(i, j as usize, images) {
                near.push((d, j));
            }
        });
        near.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        near.into_iter().map(|e| e.1).collect()
    }

    /// Kuhn's augmenting paths (points in index order) over the admissible candidates
    /// within the match radius, nearest first. `nearest` is the extension's map, every
    /// point's first candidate: a point's whole list is built only when a path needs more
    /// than its first candidate, so a map with a few clashes costs a few lists (the result
    /// is the one with every list built up front).
    fn matching(&mut self, q: DMat3, images: &[usize], nearest: &[u32]) -> Option<Vec<u32>> {
        let m = self.f.pts.len();
        let mut c = Candidates {
            s: self,
            q,
            images,
            nearest,
            full: vec![None; m],
            work: 0,
        };
        let mut owner = vec![u32::MAX; m];
        let mut visited = vec![false; m];
        let mut ok = true;
        for i in 0..m {
            visited.fill(false);
            if !augment(i, &mut c, &mut owner, &mut visited) {
                ok = false;
                break;
            }
        }
        let work = c.work + m as u64;
        if !self.tick(work) || !ok {
            return None;
        }
        let mut perm = vec![0u32; m];
        for (j, &i) in owner.iter().enumerate() {
            perm[i as usize] = j as u32;
        }
        Some(perm)
    }
}

/// The candidate lists of [`Searcher::matching`], built on demand.
struct Candidates<'s, 'a> {
    s: &'s Searcher<'a>,
    q: DMat3,
    images: &'s [usize],
    nearest: &'s [u32],
    full: Vec<Option<Vec<u32>>>,
    work: u64,
}

impl Candidates<'_, '_> {
    /// The `t`-th candidate of point `i`.
    fn get(&mut self, i: usize, t: usize) -> Option<u32> {
        if t == 0 {
            return Some(self.nearest[i]);
        }
        if self.full[i].is_none() {
            let list = self.s.candidates(i, self.q * self.s.f.pts[i], self.images);
            self.work += list.len() as u64;
            self.full[i] = Some(list);
        }
        self.full[i].as_ref()?.get(t).copied()
    }
}

fn augment(i: usize, c: &mut Candidates<'_, '_>, owner: &mut [u32], visited: &mut [bool]) -> bool {
    let mut t = 0;
    while let Some(j) = c.get(i, t) {
        t += 1;
        let j = j as usize;
        if visited[j] {
            continue;
        }
        visited[j] = true;
        if owner[j] == u32::MAX || augment(owner[j] as usize, c, owner, visited) {
            owner[j] = i as u32;
            return true;
        }
    }
    false
}
