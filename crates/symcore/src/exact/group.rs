//! Candidate groups C_k / D_k acting on indexed points (given by their [`Generators`]), and
//! their geometric verification.
//!
//! Points live in a *local frame*: the symmetry centre (2D) or axis (3D) is the z axis
//! through the origin. A candidate is the generator rotation `r` (by +2π/k about z) and
//! optionally one mirror `s` (the vertical plane through the z axis at angle ψ), each with
//! the vertex permutation it is claimed to induce.
//!
//! # Verification (the soundness argument)
//! Call `q_g = g⁻¹(p_{g(i)})` for every element `g` of the group and a base vertex `i`.
//! For any element `h` and vertex `j = g(i)` of the orbit, `|h(p_j) − p_{h(j)}| =
//! |q_g − q_{hg}|` because `hg` is an isometry. So *every* operation maps *every* vertex to
//! its claimed image within `tol` if and only if, for every orbit, all `q_g` lie within
//! `tol` of each other. We check the sufficient condition "the diagonal of the `q_g`'s
//! axis-aligned bounding box is at most `tol`" (the diagonal bounds every distance between
//! two of them) in one pass of O(|G|) per orbit, O(n) in total, after checking that the
//! permutations really form a group action (`r` is a bijection with `r^k = id`, `s² = id`,
//! `(rs)² = id`). Nothing accumulates: each `q_g` is computed directly from the input
//! point with the exact angle of `g` (the incremental rotation is re-synchronised with a
//! fresh `sin_cos` every 256 steps, so its round-off stays ~10⁻¹⁴ of the radius).
//! Group elements are `r^m` and `r^m ∘ s` (the mirror at angle ψ + πm/k).

use super::par;
use glam::{DVec2, DVec3};
use std::f64::consts::PI;

/// A mirror: the plane through the z axis containing the direction (cos ψ, sin ψ, 0).
#[derive(Clone, Debug, PartialEq)]
pub struct Mirror {
    /// Axis angle ψ in radians.
    pub angle: f64,
    /// Claimed permutation of `s`.
    pub perm: Perm,
}

/// A candidate group by its generators: the rotation `r` of C_k, and for D_k a mirror `s`.
#[derive(Clone, Debug, PartialEq)]
pub struct Generators {
    /// Rotation order.
    pub k: usize,
    /// Claimed permutation of the rotation by +2π/k.
    pub perm_r: Perm,
    /// The mirror, for D_k.
    pub mirror: Option<Mirror>,
}

/// A vertex permutation: a table, or (for a polygon ring) the index arithmetic of a cyclic
/// shift `i ↦ (i + shift) mod n` or a reversal `i ↦ (c − i) mod n` — no 4 bytes a vertex.
#[derive(Clone, Debug, PartialEq)]
pub enum Perm {
    /// `i ↦ t[i]`.
    Table(Vec<u32>),
    /// `i ↦ (i + shift) mod n`, `shift < n`.
    Shift {
        /// Number of points.
        n: usize,
        /// The shift.
        shift: usize,
    },
    /// `i ↦ (c − i) mod n`, `c < n`.
    Reversal {
        /// Number of points.
        n: usize,
        /// The index sum `i + image`.
        c: usize,
    },
}

impl From<Vec<u32>> for Perm {
    fn from(t: Vec<u32>) -> Self {
        Perm::Table(t)
    }
}

impl Perm {
    /// `i ↦ (i + shift) mod n`.
    pub fn shift(n: usize, shift: usize) -> Self {
        Perm::Shift {
            n,
            shift: shift % n.max(1),
        }
    }

    /// `i ↦ (c − i) mod n`.
    pub fn reversal(n: usize, c: usize) -> Self {
        Perm::Reversal { n, c: c % n.max(1) }
    }

    /// The number of points it acts on.
    pub fn len(&self) -> usize {
        match self {
            Perm::Table(t) => t.len(),
            Perm::Shift { n, .. } | Perm::Reversal { n, .. } => *n,
        }
    }

    /// The image of `i < n` (an arithmetic form maps into `0..n` by construction).
    #[inline]
    pub fn get(&self, i: usize) -> usize {
        match *self {
            Perm::Table(ref t) => t[i] as usize,
            Perm::Shift { n, shift } => shift_index(i, shift, n),
            Perm::Reversal { n, c } => reversal_index(i, c, n),
        }
    }

    /// Whether it permutes-or-maps `0..n` into `0..n` (the table form can hold anything).
    fn in_range(&self, n: usize) -> bool {
        match self {
            Perm::Table(t) => t.len() == n && t.iter().all(|&j| (j as usize) < n),
            Perm::Shift { n: m, shift: x } | Perm::Reversal { n: m, c: x } => *m == n && *x < n,
        }
    }
}

#[inline]
fn shift_index(i: usize, shift: usize, n: usize) -> usize {
    let j = i + shift;
    if j >= n { j - n } else { j }
}

#[inline]
fn reversal_index(i: usize, c: usize, n: usize) -> usize {
    if i <= c { c - i } else { c + n - i }
}

/// Rotates the xy part by `angle` (cos/sin given).
fn rot(p: DVec3, c: f64, s: f64) -> DVec3 {
    DVec3::new(c * p.x - s * p.y, s * p.x + c * p.y, p.z)
}

/// Reflects the xy part across the line at angle ψ (cos 2ψ / sin 2ψ given).
fn refl(p: DVec3, c2: f64, s2: f64) -> DVec3 {
    DVec3::new(c2 * p.x + s2 * p.y, s2 * p.x - c2 * p.y, p.z)
}

/// The identity permutation of `n` points.
pub fn identity(n: usize) -> Vec<u32> {
    (0..n as u32).collect()
}

/// Verifies a candidate (see the module docs). Returns the bound on the residual of every
/// operation of the group (the largest bounding-box diagonal of an orbit's `q_g`), or
/// `None` if the permutations are not a group action or the bound exceeds `tol`.
///
/// One pass over each orbit, nothing stored: O(n) time, O(n) bits of extra memory (none
/// for a shift `r`, whose orbits are known; their walks run in parallel chunks with the
/// `parallel` feature and give the same bits on any thread count, see the private `par` module).
pub fn verify(local: &[DVec3], cand: &Generators, tol: f64) -> Option<f64> {
    let n = local.len();
    let k = cand.k.max(1);
    if !cand.perm_r.in_range(n) {
        return None;
    }
    if let Some(m) = &cand.mirror
        && !m.perm.in_range(n)
    {
        return None;
    }
    // A shift and a reversal form a group action by construction (s² = id and
    // (r s)² = id hold identically), so only tables need the per-vertex check.
    let known_action = matches!(
        (&cand.perm_r, cand.mirror.as_ref().map(|m| &m.perm)),
        (Perm::Shift { .. }, None | Some(Perm::Reversal { .. }))
    );
    // One monomorphised walk per pair of forms (the form is matched once, not per vertex).
    match &cand.perm_r {
        Perm::Table(t) => verify_r(
            local,
            k,
            |i| t[i] as usize,
            Orbits::Marked,
            known_action,
            cand.mirror.as_ref(),
            tol,
        ),
        // The orbits of i ↦ i + shift are the residues mod gcd(shift, n): one start each,
        // no visited marks, and the j-th vertex of an orbit is known without walking to it.
        &Perm::Shift { shift, .. } => verify_r(
            local,
            k,
            |i| shift_index(i, shift, n),
            Orbits::Shift { shift },
            known_action,
            cand.mirror.as_ref(),
            tol,
        ),
        &Perm::Reversal { c, .. } => verify_r(
            local,
            k,
            |i| reversal_index(i, c, n),
            Orbits::Marked,
            known_action,
            cand.mirror.as_ref(),
            tol,
        ),
    }
}

/// How [`verify_walk`] finds the orbits of `r`.
#[derive(Clone, Copy)]
enum Orbits {
    /// By walking from every unvisited vertex (a table of visited marks).
    Marked,
    /// `r = i ↦ (i + shift) mod n`: the orbits start at `0..gcd(shift, n)`, and the vertex
    /// `m` steps into an orbit is `(start + m·shift) mod n`, so long orbits are cut into
    /// pieces (walked in parallel, see [`super::par`]).
    Shift { shift: usize },
}

fn verify_r(
    local: &[DVec3],
    k: usize,
    r: impl Fn(usize) -> usize + Sync,
    orbits: Orbits,
    known_action: bool,
    mirror: Option<&Mirror>,
    tol: f64,
) -> Option<f64> {
    let n = local.len();
    let Some(m) = mirror else {
        return verify_walk(
            local,
            k,
            r,
            orbits,
            known_action,
            None::<(fn(usize) -> usize, f64)>,
            tol,
        );
    };
    match &m.perm {
        Perm::Table(t) => verify_walk(
            local,
            k,
            r,
            orbits,
            known_action,
            Some((|i| t[i] as usize, m.angle)),
            tol,
        ),
        &Perm::Shift { shift, .. } => verify_walk(
            local,
            k,
            r,
            orbits,
            known_action,
            Some((|i| shift_index(i, shift, n), m.angle)),
            tol,
        ),
        &Perm::Reversal { c, .. } => verify_walk(
            local,
            k,
            r,
            orbits,
            known_action,
            Some((|i| reversal_index(i, c, n), m.angle)),
            tol,
        ),
    }
}

/// The mirror of a walk: its permutation and (cos 2ψ, sin 2ψ).
type WalkMirror<S> = Option<(S, f64, f64)>;

/// The bounding box of the `q_g` of steps `ms` of the orbit through `j` (the vertex at step
/// `ms.start`), calling `visit` on each vertex; also returns the vertex after the last step.
/// `ms.start` must be a multiple of 256 (where the rotation is re-synchronised), so that a
/// piece gives the same bits as the whole walk.
#[inline]
fn walk_piece<S: Fn(usize) -> usize>(
    local: &[DVec3],
    k: usize,
    mut j: usize,
    ms: std::ops::Range<usize>,
    r: &impl Fn(usize) -> usize,
    mirror: &WalkMirror<S>,
    mut visit: impl FnMut(usize),
) -> (DVec3, DVec3, usize) {
    let (sd, cd) = (-2.0 * PI / k as f64).sin_cos();
    let (mut lo, mut hi) = (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY));
    let (mut c, mut s) = (1.0f64, 0.0f64);
    for m in ms {
        if m % 256 == 0 {
            // Re-synchronise the incremental rotation to keep round-off at 1 ulp-ish.
            (s, c) = (-2.0 * PI * m as f64 / k as f64).sin_cos();
        }
        // A point on the axis is its own cycle, walked k times.
        visit(j);
        let q = rot(local[j], c, s);
        (lo, hi) = (lo.min(q), hi.max(q));
        if let Some((sp, c2, s2)) = mirror {
            let q = rot(refl(local[sp(j)], *c2, *s2), c, s);
            (lo, hi) = (lo.min(q), hi.max(q));
        }
        j = r(j);
        (c, s) = (c * cd - s * sd, s * cd + c * sd);
    }
    (lo, hi, j)
}

/// The diagonal of a box, `None` when it exceeds `tol` (or is NaN).
fn diagonal_within(lo: DVec3, hi: DVec3, tol: f64) -> Option<f64> {
    let d = (hi - lo).length();
    (d <= tol).then_some(d)
}

/// The checks of [`verify`] on permutations given as functions with images in `0..n`
/// (`known_action`: the group-action relations hold by construction).
fn verify_walk<S: Fn(usize) -> usize + Sync>(
    local: &[DVec3],
    k: usize,
    r: impl Fn(usize) -> usize + Sync,
    orbits: Orbits,
    known_action: bool,
    mirror: Option<(S, f64)>,
    tol: f64,
) -> Option<f64> {
    let n = local.len();
    let mirror: WalkMirror<S> = match mirror {
        Some((s, angle)) => {
            if !known_action {
                for i in 0..n {
                    let si = s(i);
                    if s(si) != i {
                        return None;
                    }
                    // (r s)² = id  ⇔  s r s = r⁻¹
                    if r(s(r(si))) != i {
                        return None;
                    }
                }
            }
            let (s2, c2) = (2.0 * angle).sin_cos();
            Some((s, c2, s2))
        }
        None => None,
    };
    match orbits {
        Orbits::Shift { shift } => walk_shift_orbits(local, k, shift, &r, &mirror, tol),
        Orbits::Marked => {
            let mut visited = vec![false; n];
            let mut bound = 0.0f64;
            for start in 0..n {
                if visited[start] {
                    continue;
                }
                let (lo, hi, j) = walk_piece(local, k, start, 0..k, &r, &mirror, |j| {
                    visited[j] = true;
                });
                if j != start {
                    return None;
                }
                bound = bound.max(diagonal_within(lo, hi, tol)?);
            }
            Some(bound)
        }
    }
}

/// [`verify_walk`] for `r = i ↦ (i + shift) mod n`: the orbits start at `0..gcd(shift, n)`;
/// an orbit of at least [`par::CHUNK`] steps is cut into pieces of that many steps, shorter
/// ones are taken [`par::CHUNK`] steps' worth at a time. Boxes merge by min/max, exact in any
/// order, so the bound is the same bits as one walk.
fn walk_shift_orbits<S: Fn(usize) -> usize + Sync>(
    local: &[DVec3],
    k: usize,
    shift: usize,
    r: &(impl Fn(usize) -> usize + Sync),
    mirror: &WalkMirror<S>,
    tol: f64,
) -> Option<f64> {
    let n = local.len();
    // Every orbit closes after k steps iff k·shift ≡ 0 (mod n).
    if !(k as u128 * shift as u128).is_multiple_of(n as u128) {
        return None;
    }
    let at =
        |start: usize, m: usize| ((start as u128 + m as u128 * shift as u128) % n as u128) as usize;
    let g = gcd(shift, n);
    let none = |_| {};
    if k >= par::CHUNK {
        let mut bound = 0.0f64;
        for start in 0..g {
            let boxes = par::map_chunks(k, |ms| {
                let (lo, hi, _) = walk_piece(local, k, at(start, ms.start), ms, r, mirror, none);
                (lo, hi)
            });
            let (lo, hi) = boxes.into_iter().fold(
                (DVec3::INFINITY, DVec3::NEG_INFINITY),
                |(a, b), (lo, hi)| (a.min(lo), b.max(hi)),
            );
            bound = bound.max(diagonal_within(lo, hi, tol)?);
        }
        return Some(bound);
    }
    let per = par::CHUNK / k;
    let parts = par::map_chunks_of(g, per, g * k >= par::PAR_MIN, |starts| {
        let mut bound = 0.0f64;
        for start in starts {
            let (lo, hi, _) = walk_piece(local, k, start, 0..k, r, mirror, none);
            bound = bound.max(diagonal_within(lo, hi, tol)?);
        }
        Some(bound)
    });
    parts.into_iter().try_fold(0.0f64, |b, p| Some(b.max(p?)))
}

/// The outcome of a search: a verified candidate and its residual bound.
pub struct Found {
    /// The verified group.
    pub cand: Generators,
    /// Bound on every operation's residual.
    pub bound: f64,
}

impl Found {
    /// The trivial group C₁ of `n` points (always holds).
    pub fn trivial(n: usize) -> Self {
        Found {
            cand: Generators {
                k: 1,
                perm_r: Perm::shift(n, 0),
                mirror: None,
            },
            bound: 0.0,
        }
    }
}

/// Stride of the sample of points from which an angle (a generator's turn, a mirror's
/// axis) is first estimated: about 4096 points. A poor estimate only fails verification,
/// after which the estimate from every point is tried.
pub fn sample_stride(n: usize) -> usize {
    (n / 4096).max(1)
}

/// The first verified group among D_k with each mirror permutation of `mirrors` (in order;
/// the axis is fitted to the pairs, see [`sample_stride`]), else C_k alone; `None` if not even C_k holds.
///
/// The first mirror is verified together with the rotation (one verification for a
/// symmetric input); only when it fails is the rotation checked on its own, so that a
/// failing rotation does not cost one verification per mirror candidate.
pub fn verify_rotation_and_mirrors(
    local: &[DVec3],
    k: usize,
    perm_r: Perm,
    mirrors: impl Iterator<Item = Perm>,
    tol: f64,
) -> Option<Found> {
    let n = local.len();
    let mut rot_only = Generators {
        k,
        perm_r,
        mirror: None,
    };
    let mut rot_bound: Option<f64> = None;
    for (idx, perm_s) in mirrors.enumerate() {
        if idx == 1 {
            rot_bound = Some(verify(local, &rot_only, tol)?);
        }
        // The axis from a sample of the pairs first; if that fails, from all of them.
        let fit = |stride: usize| {
            fit_mirror_angle(
                (0..n)
                    .step_by(stride)
                    .map(|i| (local[i], local[perm_s.get(i)])),
            )
        };
        let coarse = fit(sample_stride(n));
        let mut cand = Generators {
            k,
            perm_r: rot_only.perm_r,
            mirror: Some(Mirror {
                angle: coarse,
                perm: perm_s,
            }),
        };
        if let Some(bound) = verify(local, &cand, tol) {
            return Some(Found { cand, bound });
        }
        if let Some(m) = &mut cand.mirror {
            let full = fit_mirror_angle((0..n).map(|i| (local[i], local[m.perm.get(i)])));
            if full != coarse {
                m.angle = full;
                if let Some(bound) = verify(local, &cand, tol) {
                    return Some(Found { cand, bound });
                }
            }
        }
        rot_only.perm_r = cand.perm_r;
    }
    let bound = match rot_bound {
        Some(b) => b,
        None => verify(local, &rot_only, tol)?,
    };
    Some(Found {
        cand: rot_only,
        bound,
    })
}

/// One element of a verified group: `r^m` or `r^m ∘ s`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Element {
    /// Power of the generator rotation.
    pub m: usize,
    /// Whether the mirror is applied first.
    pub reflect: bool,
}

/// Fast powers of `r` through its cycle decomposition.
pub struct Powers {
    cycle_of: Vec<u32>,
    pos: Vec<u32>,
    cycles: Vec<Vec<u32>>,
}

impl Powers {
    /// Decomposes a permutation (assumed valid, as after [`verify`]).
    pub fn new(perm: &Perm) -> Self {
        let n = perm.len();
        let mut cycle_of = vec![u32::MAX; n];
        let mut pos = vec![0u32; n];
        let mut cycles = Vec::new();
        for i in 0..n {
            if cycle_of[i] != u32::MAX {
                continue;
            }
            let id = cycles.len() as u32;
            let mut cyc = Vec::new();
            let mut j = i;
            while cycle_of[j] == u32::MAX {
                cycle_of[j] = id;
                pos[j] = cyc.len() as u32;
                cyc.push(j as u32);
                j = perm.get(j);
            }
            cycles.push(cyc);
        }
        Self {
            cycle_of,
            pos,
            cycles,
        }
    }

    /// `r^m(i)`.
    pub fn apply(&self, i: usize, m: usize) -> usize {
        let c = &self.cycles[self.cycle_of[i] as usize];
        c[(self.pos[i] as usize + m) % c.len()] as usize
    }
}

/// The permutation an element induces.
pub fn element_perm(cand: &Generators, powers: &Powers, e: Element) -> Vec<usize> {
    let n = cand.perm_r.len();
    (0..n)
        .map(|i| {
            let base = match (&cand.mirror, e.reflect) {
                (Some(m), true) => m.perm.get(i),
                _ => i,
            };
            powers.apply(base, e.m)
        })
        .collect()
}

/// The element as a map of local points.
pub fn element_map(cand: &Generators, e: Element) -> impl Fn(DVec3) -> DVec3 + use<> {
    let k = cand.k.max(1) as f64;
    let mirror_angle = cand.mirror.as_ref().map(|m| m.angle + PI * e.m as f64 / k);
    let (s, c) = match (e.reflect, mirror_angle) {
        (true, Some(a)) => (2.0 * a).sin_cos(),
        _ => (2.0 * PI * e.m as f64 / k).sin_cos(),
    };
    let reflect = e.reflect && mirror_angle.is_some();
    move |p| if reflect { refl(p, c, s) } else { rot(p, c, s) }
}

/// Exact residual of one element: `max_i |g(p_i) − p_{perm(i)}|`.
pub fn residual(local: &[DVec3], perm: &[usize], g: impl Fn(DVec3) -> DVec3) -> f64 {
    local
        .iter()
        .zip(perm)
        .map(|(&p, &j)| g(p).distance(local[j]))
        .fold(0.0, f64::max)
}

/// Axis angle ψ (mod π) of the mirror that best explains the pairs `(p, image of p)` of
/// centred points: ψ maximises Σ (u·(p_i + p_π(i)))² − Σ (u·(p_i − p_π(i)))² over unit `u`.
pub fn fit_mirror_angle(pairs: impl Iterator<Item = (DVec3, DVec3)>) -> f64 {
    let (mut a, mut b, mut d) = (0.0, 0.0, 0.0);
    for (p, q) in pairs {
        let (p, q) = (p.truncate(), q.truncate());
        let (w, v): (DVec2, DVec2) = (p + q, p - q);
        a += w.x * w.x - v.x * v.x;
        b += w.x * w.y - v.x * v.y;
        d += w.y * w.y - v.y * v.y;
    }
    0.5 * (2.0 * b).atan2(a - d)
}

/// Distance of `x` to the nearest multiple of `period`.
pub fn dist_to_multiple(x: f64, period: f64) -> f64 {
    let r = x.rem_euclid(period);
    r.min(period - r)
}

/// Greatest common divisor.
pub fn gcd(a: usize, b: usize) -> usize {
    if b == 0 { a } else { gcd(b, a % b) }
}

/// Divisors of `n ≥ 1`, largest first.
pub fn divisors_desc(n: usize) -> Vec<usize> {
    let mut small = Vec::new();
    let mut large = Vec::new();
    let mut d = 1;
    while d * d <= n {
        if n.is_multiple_of(d) {
            small.push(d);
            if d * d != n {
                large.push(n / d);
            }
        }
        d += 1;
    }
    large.extend(small.into_iter().rev());
    large.sort_unstable_by(|a, b| b.cmp(a));
    large
}

/// The distinct prime factors of `n`, increasing (none for `n ≤ 1`).
pub fn prime_factors(mut n: usize) -> Vec<usize> {
    let mut out = Vec::new();
    let mut p = 2;
    while p * p <= n {
        if n.is_multiple_of(p) {
            out.push(p);
            while n.is_multiple_of(p) {
                n /= p;
            }
        }
        p += 1;
    }
    if n > 1 {
        out.push(n);
    }
    out
}

/// Inverse of `a` modulo `m` (`None` unless gcd(a, m) = 1).
pub fn inv_mod(a: usize, m: usize) -> Option<usize> {
    if m == 1 {
        return Some(0);
    }
    let (mut old_r, mut r) = (a as i128, m as i128);
    let (mut old_s, mut s) = (1i128, 0i128);
    while r != 0 {
        let q = old_r / r;
        (old_r, r) = (r, old_r - q * r);
        (old_s, s) = (s, old_s - q * s);
    }
    (old_r == 1).then(|| old_s.rem_euclid(m as i128) as usize)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> Vec<DVec3> {
        vec![
            DVec3::new(1.0, 0.0, 0.0),
            DVec3::new(0.0, 1.0, 0.0),
            DVec3::new(-1.0, 0.0, 0.0),
            DVec3::new(0.0, -1.0, 0.0),
        ]
    }

    #[test]
    fn square_is_d4_and_wrong_permutations_fail() {
        let pts = square();
        let r = vec![1, 2, 3, 0];
        let s = vec![0, 3, 2, 1]; // mirror in the x axis
        let cand = Generators {
            k: 4,
            perm_r: r.clone().into(),
            mirror: Some(Mirror {
                angle: 0.0,
                perm: s.into(),
            }),
        };
        assert!(verify(&pts, &cand, 1e-9).is_some());
        // wrong direction of rotation
        let bad = Generators {
            k: 4,
            perm_r: vec![3, 0, 1, 2].into(),
            mirror: None,
        };
        assert!(verify(&pts, &bad, 1e-9).is_none());
        // not a permutation
        let bad = Generators {
            k: 4,
            perm_r: vec![1, 1, 3, 0].into(),
            mirror: None,
        };
        assert!(verify(&pts, &bad, 1e-9).is_none());
        // mirror at the wrong angle
        let bad = Generators {
            k: 4,
            perm_r: r.into(),
            mirror: Some(Mirror {
                angle: 0.1,
                perm: vec![0, 3, 2, 1].into(),
            }),
        };
        assert!(verify(&pts, &bad, 1e-3).is_none());
    }

    #[test]
    fn arithmetic_forms_match_their_tables_and_verify_alike() {
        for n in 1..12usize {
            for x in 0..n {
                let sh = Perm::shift(n, x);
                let rv = Perm::reversal(n, x);
                for i in 0..n {
                    assert_eq!(sh.get(i), (i + x) % n);
                    assert_eq!(rv.get(i), (x + n - i) % n);
                }
            }
        }
        let pts = square();
        let d4 = |r: Perm, s: Perm| Generators {
            k: 4,
            perm_r: r,
            mirror: Some(Mirror {
                angle: 0.0,
                perm: s,
            }),
        };
        let table = d4(vec![1, 2, 3, 0].into(), vec![0, 3, 2, 1].into());
        let arith = d4(Perm::shift(4, 1), Perm::reversal(4, 0));
        assert_eq!(verify(&pts, &table, 1e-9), verify(&pts, &arith, 1e-9));
        assert!(verify(&pts, &arith, 1e-9).is_some());
        // wrong direction, wrong mirror, wrong size, C2 claimed as a quarter turn
        assert!(verify(&pts, &d4(Perm::shift(4, 3), Perm::reversal(4, 0)), 1e-9).is_none());
        assert!(verify(&pts, &d4(Perm::shift(4, 1), Perm::reversal(4, 1)), 1e-9).is_none());
        assert!(verify(&pts, &d4(Perm::shift(5, 1), Perm::reversal(4, 0)), 1e-9).is_none());
        let c2 = Generators {
            k: 4,
            perm_r: Perm::shift(4, 2),
            mirror: None,
        };
        assert!(verify(&pts, &c2, 1e-9).is_none());
    }

    #[test]
    fn every_element_residual_is_within_the_bound() {
        let mut pts = square();
        pts[1].x += 1e-4;
        let cand = Generators {
            k: 4,
            perm_r: vec![1, 2, 3, 0].into(),
            mirror: Some(Mirror {
                angle: 0.0,
                perm: vec![0, 3, 2, 1].into(),
            }),
        };
        let bound = verify(&pts, &cand, 1e-2).unwrap();
        let pw = Powers::new(&cand.perm_r);
        for m in 0..4 {
            for reflect in [false, true] {
                let e = Element { m, reflect };
                let perm = element_perm(&cand, &pw, e);
                let res = residual(&pts, &perm, element_map(&cand, e));
                assert!(res <= bound + 1e-15, "{e:?} {res} {bound}");
            }
        }
        assert!(verify(&pts, &cand, 1e-5).is_none());
    }

    #[test]
    fn number_theory_helpers() {
        assert_eq!(divisors_desc(12), vec![12, 6, 4, 3, 2, 1]);
        assert_eq!(divisors_desc(1), vec![1]);
        assert_eq!(inv_mod(2, 5), Some(3));
        assert_eq!(inv_mod(2, 4), None);
        assert_eq!(inv_mod(0, 1), Some(0));
        assert_eq!(gcd(12, 18), 6);
        assert_eq!(prime_factors(1_000_000), vec![2, 5]);
        assert_eq!(prime_factors(97), vec![97]);
        assert_eq!(prime_factors(360), vec![2, 3, 5]);
        assert!(prime_factors(1).is_empty());
        assert!((dist_to_multiple(-0.1, 1.0) - 0.1).abs() < 1e-12);
    }
}
