//! Stage 2: the symmetries of one grouping (the proto-symmetry search).
//!
//! The points are ordered as reference points: the centroid `c` (fixed by every symmetry),
//! a far point, a point making a large triangle with those two, and in 3D a point making a
//! large tetrahedron (among the well-conditioned choices, those with the fewest possible
//! images). A depth-first search tries every image of the reference points that keeps all
//! their pairwise distances (and their distances to `c`) within the tolerance τ and whose
//! distance signature (sorted nearest distances) matches the reference's within τ (and,
//! in a labelled set, that carries the reference's label: every image is a point of the
//! same label). Each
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

use super::ApproxStatus;
use super::distances::Distances;
use super::grid::Grid;
use super::group::FxHasher;
use super::linalg::{best_orthogonal, best_orthogonal_2d, outer};
use super::reference::{Signatures, reference_points};
use crate::clock::Deadline;
use crate::matching::perfect_matching;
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
    pub status: ApproxStatus,
}

impl Outcome {
    /// The outcome of a set with nothing to search (one point): the identity alone.
    pub fn identity(m: usize) -> Self {
        Outcome {
            found: vec![Found {
                perm: (0..m as u32).collect(),
                q: DMat3::IDENTITY,
                pair_dev: 0.0,
                res_max: 0.0,
                res_rms: 0.0,
            }],
            nodes: 0,
            status: ApproxStatus::Complete,
        }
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
    f: &'a Distances,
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
    status: ApproxStatus,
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
pub fn search(f: &Distances, tau: f64, limits: Limits<'_>) -> Outcome {
    let m = f.pts.len();
    let sig = Signatures::new(f);
    let refs = reference_points(f, tau, &sig);
    let ref_ok: Vec<Vec<bool>> = refs
        .iter()
        .map(|&r| {
            (0..m)
                .map(|j| f.same_label(r, j) && sig.compatible(r, j, tau))
                .collect()
        })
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
        status: ApproxStatus::Complete,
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
fn isolation(f: &Distances) -> Vec<f64> {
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

impl Searcher<'_> {
    fn tick(&mut self, work: u64) -> bool {
        if self.status != ApproxStatus::Complete {
            return false;
        }
        self.nodes += work;
        if self.nodes >= self.limits.node_limit {
            self.status = ApproxStatus::NodeLimit;
            return false;
        }
        if self.nodes % 4096 < work && self.limits.deadline.expired() {
            self.status = ApproxStatus::TimeLimit;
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

    /// Whether `j` can be the image of `i` given the reference images: the same label, and
    /// distances to the centroid and to every reference point kept within τ.
    fn admissible(&self, i: usize, j: usize, images: &[usize]) -> bool {
        // Rows of the references and their images (the matrix is symmetric): each image
        // point's candidates read one contiguous row per reference.
        let m = self.f.pts.len();
        self.f.same_label(i, j)
            && (self.norms[i] - self.norms[j]).abs() <= self.tau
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

    /// The extension's map `nearest` repaired into a bijection by
    /// [`crate::matching::perfect_matching`] over the admissible candidates within the match
    /// radius, nearest first. `nearest` is every point's first candidate: a point's whole list
    /// is built only when a path needs more than its first candidate, so a map with a few
    /// clashes costs a few lists (the result is the one with every list built up front).
    fn matching(&mut self, q: DMat3, images: &[usize], nearest: &[u32]) -> Option<Vec<u32>> {
        let m = self.f.pts.len();
        let mut full: Vec<Option<Vec<u32>>> = vec![None; m];
        let mut work = m as u64;
        let this = &*self;
        let perm = perfect_matching(m, |i, t| {
            if t == 0 {
                return Some(nearest[i]);
            }
            let list = full[i].get_or_insert_with(|| {
                let list = this.candidates(i, q * this.f.pts[i], images);
                work += list.len() as u64;
                list
            });
            list.get(t).copied()
        });
        if !self.tick(work) {
            return None;
        }
        perm
    }
}
