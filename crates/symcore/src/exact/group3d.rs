//! Finite groups of orthogonal 3×3 maps acting on indexed points: their elements, the
//! classification of an element (rotation, mirror, inversion, rotoreflection), Schoenflies
//! names, exact representations, and the geometric verification of a whole group.
//!
//! # Representation
//! A group is `G = ⋃_c ⟨r⟩·C_c`: a rotation `r` by 2π/k about a unit axis `u`, and a few
//! coset representatives `C_c` (`C_0 = I`) that each map the axis line to itself, so that
//! `C_c r C_c⁻¹ = r^{±1}`. An axial group (C_k, C_kv, C_kh, S_2k, D_k, D_kh, D_kd) has at
//! most four representatives whatever `k` — a D_k of a million-gon prism is not listed
//! element by element. The polyhedral groups (T, T_d, T_h, O, O_h, I, I_h) use `k = 1` and
//! all their (at most 120) elements as representatives. Elements are `(m, c) = r^m C_c`;
//! products are computed through the representatives' table (`C_i C_j = r^a C_l`).
//!
//! # Verification (the soundness argument)
//! As in [`super::group`], generalised to any finite group: for each orbit with base point
//! `i`, every element `g` gets its claimed image `φ(g) = π_g(i)` by a walk of the Cayley
//! graph from the identity (`φ(s·g) = π_s(φ(g))` for every generator `s`), and every edge
//! of that graph is checked against the generators' permutations, which makes `g ↦ π_g` a
//! well-defined action (any word of generators that equals `g` gives the same `π_g`). Then
//! with `q_g = g⁻¹(p_{φ(g)})`, for any element `h` and orbit point `j = φ(g)`:
//! `|h(p_j) − p_{π_h(j)}| = |h g q_g − (hg) q_{hg}| = |q_g − q_{hg}|`, so *every* operation
//! maps *every* point within `tol` of its image iff the `q_g` of each orbit lie within `tol`
//! of each other; the diagonal of their bounding box bounds that. One walk per orbit:
//! O(n·|S| + Σ_i |Stab(i)|) for |S| generators. The group must be exactly closed (the
//! representatives are built exactly, or [`rectify`]'d), so that the matrix of `h·g` is the
//! product of theirs.

use crate::approx::grid::Grid;
use crate::approx::linalg::{best_orthogonal, outer};
use glam::{DMat3, DVec3};
use std::f64::consts::{PI, TAU};

/// Rotation by `angle` about the unit axis `u`.
pub fn rotation(u: DVec3, angle: f64) -> DMat3 {
    DMat3::from_axis_angle(u, angle)
}

/// The reflection in the plane through the origin with unit normal `n`.
pub fn reflection(n: DVec3) -> DMat3 {
    DMat3::IDENTITY - outer(n, n) * 2.0
}

/// What an orthogonal map is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum OpKind {
    /// The identity.
    Identity,
    /// A proper rotation by `angle` ∈ (0, π] about `axis`.
    Rotation,
    /// A reflection in the plane with normal `axis`.
    Mirror,
    /// `p ↦ −p`.
    Inversion,
    /// A rotation by `angle` ∈ (0, π) about `axis` followed by the reflection in the plane
    /// perpendicular to it.
    Rotoreflection,
}

/// An orthogonal map described geometrically.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Op {
    /// The kind.
    pub kind: OpKind,
    /// Rotation (or rotoreflection) axis, or mirror normal; unit, sign canonical (the first
    /// component of magnitude > 10⁻⁹ positive). Zero for the identity and the inversion.
    pub axis: DVec3,
    /// Angle in `[0, π]` (a rotoreflection's rotation part).
    pub angle: f64,
}

/// Angles this close to 0 or π are taken as exactly 0 or π (the matrices are exact to
/// ~10⁻¹⁴; distinct angles of a finite group of order ≤ 4·10⁹ differ by far more).
const ANGLE_EPS: f64 = 1e-9;

fn canonical_sign(a: DVec3) -> DVec3 {
    for c in a.to_array() {
        if c.abs() > 1e-9 {
            return if c < 0.0 { -a } else { a };
        }
    }
    a
}

/// The rotation angle in `[0, π]` and unit axis of a proper rotation matrix.
fn rotation_parts(m: DMat3) -> (f64, DVec3) {
    let cos = ((m.x_axis.x + m.y_axis.y + m.z_axis.z - 1.0) * 0.5).clamp(-1.0, 1.0);
    // Antisymmetric part: 2 sin θ · axis.
    let w = DVec3::new(
        m.y_axis.z - m.z_axis.y,
        m.z_axis.x - m.x_axis.z,
        m.x_axis.y - m.y_axis.x,
    );
    let sin = 0.5 * w.length();
    let angle = sin.atan2(cos);
    if angle < ANGLE_EPS {
        return (0.0, DVec3::ZERO);
    }
    // Symmetric part: (M + Mᵀ)/2 − cos θ I = (1 − cos θ) a aᵀ; its largest column is the
    // best-conditioned estimate of ±a (exact at θ = π, where the antisymmetric part is 0).
    let s = (m + m.transpose()) * 0.5 - DMat3::from_diagonal(DVec3::splat(cos));
    let cols = [s.x_axis, s.y_axis, s.z_axis];
    let best = cols
        .iter()
        .copied()
        .max_by(|a, b| a.length_squared().total_cmp(&b.length_squared()))
        .unwrap_or(DVec3::X);
    let mut axis = best.normalize_or_zero();
    if axis.dot(w) < 0.0 {
        axis = -axis;
    }
    (angle, axis)
}

/// Classifies an orthogonal matrix.
pub fn classify(m: DMat3) -> Op {
    if m.determinant() > 0.0 {
        let (angle, axis) = rotation_parts(m);
        if angle == 0.0 {
            Op {
                kind: OpKind::Identity,
                axis: DVec3::ZERO,
                angle: 0.0,
            }
        } else {
            Op {
                kind: OpKind::Rotation,
                axis: canonical_sign(axis),
                angle,
            }
        }
    } else {
        // M = −R_a(φ) = σ_a ∘ R_a(φ + π): a rotoreflection by π − φ (mod sign).
        let (phi, axis) = rotation_parts(-m);
        let angle = PI - phi;
        if phi == 0.0 {
            Op {
                kind: OpKind::Inversion,
                axis: DVec3::ZERO,
                angle: PI,
            }
        } else if angle < ANGLE_EPS {
            Op {
                kind: OpKind::Mirror,
                axis: canonical_sign(axis),
                angle: 0.0,
            }
        } else {
            Op {
                kind: OpKind::Rotoreflection,
                axis: canonical_sign(axis),
                angle,
            }
        }
    }
}

/// The smallest `q ≤ max_den` such that `q·frac` is an integer within 10⁻⁷ (continued
/// fractions), or `max_den + 1` when there is none.
fn denominator(frac: f64, max_den: usize) -> usize {
    let x = frac.rem_euclid(1.0);
    if x.min(1.0 - x) < 1e-7 {
        return 1;
    }
    // Convergents p/q of x.
    let (mut p0, mut q0, mut p1, mut q1) = (0i128, 1i128, 1i128, 0i128);
    let mut y = x;
    for _ in 0..64 {
        let a = y.floor();
        let (p2, q2) = (a as i128 * p1 + p0, a as i128 * q1 + q0);
        if q2 as usize > max_den {
            break;
        }
        if (x - p2 as f64 / q2 as f64).abs() * (q2 as f64) < 1e-7 {
            return q2 as usize;
        }
        (p0, q0, p1, q1) = (p1, q1, p2, q2);
        let r = y - a;
        if r < 1e-15 {
            break;
        }
        y = 1.0 / r;
    }
    max_den + 1
}

/// The order of the cyclic group a rotation (or rotoreflection) angle generates, for an
/// element of a group of order at most `max_order`: the rotation `θ = 2πj/q` has order `q`.
pub fn angle_order(angle: f64, max_order: usize) -> usize {
    denominator(angle / TAU, max_order.max(1))
}

/// An element `r^m · C_c` of a [`Group3`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Elem {
    /// Power of the rotation `r`, `< k`.
    pub m: u32,
    /// Coset representative.
    pub c: u32,
}

/// A finite subgroup of O(3) (see the module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct Group3 {
    /// Unit axis of `r` (any unit vector when `k = 1`).
    pub axis: DVec3,
    /// Order of `r`.
    pub k: usize,
    /// Coset representatives, `cosets[0] = I`.
    pub cosets: Vec<DMat3>,
    /// Per representative: `C r C⁻¹ = r^eps`.
    eps: Vec<i8>,
    /// `prod[i·|C| + j] = (a, l)` with `C_i C_j = r^a C_l`.
    prod: Vec<(u32, u32)>,
}

impl Group3 {
    /// The group with rotation `r` (order `k` about `axis`) and the given representatives
    /// (the first must be the identity); `None` unless each representative maps the axis
    /// line to itself (when `k > 1`) and the products close up to `closure_tol` (Frobenius).
    pub fn new(axis: DVec3, k: usize, cosets: Vec<DMat3>, closure_tol: f64) -> Option<Self> {
        let k = k.max(1);
        let axis = axis.try_normalize().unwrap_or(DVec3::Z);
        let n = cosets.len();
        if n == 0
            || (cosets[0] - DMat3::IDENTITY)
                .abs()
                .to_cols_array()
                .iter()
                .sum::<f64>()
                > closure_tol
        {
            return None;
        }
        let mut eps = Vec::with_capacity(n);
        for c in &cosets {
            if k == 1 {
                eps.push(1);
                continue;
            }
            let d = (*c * axis).dot(axis);
            if (d.abs() - 1.0).abs() > closure_tol {
                return None;
            }
            // Conjugation maps the rotation about u to the one about det(C)·C u.
            let s = c.determinant().signum() * d.signum();
            eps.push(if s > 0.0 { 1 } else { -1 });
        }
        let prod = if k == 1 {
            table(&cosets, closure_tol)?
                .into_iter()
                .map(|l| (0, l))
                .collect()
        } else {
            axial_products(axis, k, &cosets, closure_tol)?
        };
        Some(Group3 {
            axis,
            k,
            cosets,
            eps,
            prod,
        })
    }

    /// The trivial group {I}.
    pub fn trivial() -> Self {
        Group3 {
            axis: DVec3::Z,
            k: 1,
            cosets: vec![DMat3::IDENTITY],
            eps: vec![1],
            prod: vec![(0, 0)],
        }
    }

    /// Number of elements.
    pub fn order(&self) -> usize {
        self.k * self.cosets.len()
    }

    /// The identity.
    pub fn identity(&self) -> Elem {
        Elem { m: 0, c: 0 }
    }

    /// Dense index of an element, `m·|C| + c`.
    pub fn index(&self, e: Elem) -> usize {
        e.m as usize * self.cosets.len() + e.c as usize
    }

    /// The element with dense index `i`.
    pub fn elem(&self, i: usize) -> Elem {
        let n = self.cosets.len();
        Elem {
            m: (i / n) as u32,
            c: (i % n) as u32,
        }
    }

    /// The matrix of an element.
    pub fn matrix(&self, e: Elem) -> DMat3 {
        if e.m == 0 {
            self.cosets[e.c as usize]
        } else {
            rotation(self.axis, TAU * e.m as f64 / self.k as f64) * self.cosets[e.c as usize]
        }
    }

    /// The product `x·y`.
    pub fn mul(&self, x: Elem, y: Elem) -> Elem {
        // r^a C_i r^b C_j = r^{a + ε_i b} C_i C_j = r^{a + ε_i b + t} C_l.
        let n = self.cosets.len();
        let k = self.k as i64;
        let (t, l) = self.prod[x.c as usize * n + y.c as usize];
        let m = x.m as i64 + self.eps[x.c as usize] as i64 * y.m as i64 + t as i64;
        Elem {
            m: m.rem_euclid(k) as u32,
            c: l,
        }
    }

    /// All elements, in index order.
    pub fn elements(&self) -> impl Iterator<Item = Elem> + '_ {
        (0..self.order()).map(|i| self.elem(i))
    }

    /// A small generating set: the `preferred` elements (in order) that enlarge the
    /// subgroup generated so far, then `r` (if `k > 1`), then representatives greedily
    /// while they enlarge it. At most a few elements for any finite group.
    pub fn generators_preferring(&self, preferred: &[Elem]) -> Vec<Elem> {
        let mut gens = Vec::new();
        let mut have = self.closure(&gens);
        for &e in preferred {
            if !have[self.index(e)] {
                gens.push(e);
                have = self.closure(&gens);
            }
        }
        if self.k > 1 && !have[self.index(Elem { m: 1, c: 0 })] {
            gens.push(Elem { m: 1, c: 0 });
            have = self.closure(&gens);
        }
        // Prefer representatives of high order (fewer generators), in index order on ties.
        let mut reps: Vec<usize> = (1..self.cosets.len()).collect();
        let ord = |c: usize| -> usize {
            let op = classify(self.cosets[c]);
            match op.kind {
                OpKind::Identity => 1,
                OpKind::Inversion | OpKind::Mirror => 2,
                _ => angle_order(op.angle, self.order()),
            }
        };
        reps.sort_by_key(|&c| (std::cmp::Reverse(ord(c)), c));
        for c in reps {
            let e = Elem { m: 0, c: c as u32 };
            if !have[self.index(e)] {
                gens.push(e);
                have = self.closure(&gens);
            }
        }
        gens
    }

    /// Membership flags (by dense index) of the subgroup the elements generate.
    pub fn closure(&self, gens: &[Elem]) -> Vec<bool> {
        let mut have = vec![false; self.order()];
        let id = self.identity();
        have[self.index(id)] = true;
        let mut stack = vec![id];
        while let Some(x) = stack.pop() {
            for &g in gens {
                let y = self.mul(g, x);
                let i = self.index(y);
                if !have[i] {
                    have[i] = true;
                    stack.push(y);
                }
            }
        }
        have
    }
}

/// `C_i C_j = r^a C_l` for a few representatives of an axial group (`r` = the turn by
/// 2π/k about `axis`), matched within `closure_tol`.
fn axial_products(
    axis: DVec3,
    k: usize,
    cosets: &[DMat3],
    closure_tol: f64,
) -> Option<Vec<(u32, u32)>> {
    let n = cosets.len();
    let (e1, e2) = axis.any_orthonormal_pair();
    let mut prod = Vec::with_capacity(n * n);
    for ci in cosets {
        for cj in cosets {
            let m = *ci * *cj;
            let mut best: Option<(f64, u32, u32)> = None;
            for (l, cl) in cosets.iter().enumerate() {
                let x = m * cl.transpose();
                // x must be a rotation about the axis by a multiple of 2π/k.
                let v = x * e1;
                let ang = v.dot(e2).atan2(v.dot(e1));
                let a = ((ang / TAU * k as f64).round() as i64).rem_euclid(k as i64) as u32;
                let r = rotation(axis, TAU * a as f64 / k as f64);
                let err = (x - r).abs().to_cols_array().iter().sum::<f64>();
                if best.is_none_or(|(b, _, _)| err < b) {
                    best = Some((err, a, l as u32));
                }
            }
            let (err, a, l) = best?;
            if err > closure_tol {
                return None;
            }
            prod.push((a, l));
        }
    }
    Some(prod)
}

/// An exact representation near approximately orthogonal matrices `mats` with the
/// multiplication table `table[i·n + j] = index of mats[i]·mats[j]`: the averages
/// `M_g ← polar((1/n) Σ_h M_{gh} M_hᵀ)` converge quadratically to matrices that multiply
/// exactly as the table says (a fixed point of the map is a representation). Stops when a
/// round moves nothing by more than 10⁻¹⁴, after at most 8 rounds.
pub fn rectify(mats: &[DMat3], table: &[u32]) -> Vec<DMat3> {
    let n = mats.len();
    let mut cur = mats.to_vec();
    for _ in 0..8 {
        let next: Vec<DMat3> = (0..n)
            .map(|g| {
                let sum = (0..n).fold(DMat3::ZERO, |acc, h| {
                    acc + cur[table[g * n + h] as usize] * cur[h].transpose()
                });
                best_orthogonal(sum)
            })
            .collect();
        let moved = cur
            .iter()
            .zip(&next)
            .map(|(a, b)| {
                (*a - *b)
                    .abs()
                    .to_cols_array()
                    .iter()
                    .copied()
                    .fold(0.0, f64::max)
            })
            .fold(0.0, f64::max);
        cur = next;
        if moved < 1e-14 {
            break;
        }
    }
    cur
}

/// The multiplication table of approximate matrices, `table[i·n + j] = l` with
/// `mats[i]·mats[j] ≈ mats[l]` (Frobenius within `tol`); `None` if some product is not in
/// the list (not a group).
pub fn table(mats: &[DMat3], tol: f64) -> Option<Vec<u32>> {
    let index = MatIndex::new(mats);
    let mut t = Vec::with_capacity(mats.len() * mats.len());
    for a in mats {
        for b in mats {
            t.push(index.find(mats, *a * *b, tol)?);
        }
    }
    Some(t)
}

/// Matrices sorted by the image of a fixed generic vector, so that finding one is a
/// binary search (distinct elements of a finite group move a generic vector apart).
pub struct MatIndex {
    /// (x of the key, index), sorted.
    keys: Vec<(f64, u32)>,
}

/// A vector no element of a finite group fixes unless it is the identity on it.
const PROBE: DVec3 = DVec3::new(
    0.267_261_241_912_424_4,
    0.534_522_483_824_848_8,
    0.801_783_725_737_273_2,
);

impl MatIndex {
    /// Indexes `mats`.
    pub fn new(mats: &[DMat3]) -> Self {
        let mut keys: Vec<(f64, u32)> = mats
            .iter()
            .enumerate()
            .map(|(i, m)| ((*m * PROBE).x, i as u32))
            .collect();
        keys.sort_by(|a, b| a.0.total_cmp(&b.0));
        MatIndex { keys }
    }

    /// The index of a matrix within `tol` of `p` (entry by entry, column by column),
    /// the smallest on ties.
    pub fn find(&self, mats: &[DMat3], p: DMat3, tol: f64) -> Option<u32> {
        // |(M − P)·PROBE|ₓ ≤ ‖M − P‖ columns' sum: a safe window.
        let x = (p * PROBE).x;
        let w = 3.0 * tol;
        let lo = self.keys.partition_point(|k| k.0 < x - w);
        self.keys[lo..]
            .iter()
            .take_while(|k| k.0 <= x + w)
            .map(|k| k.1)
            .filter(|&l| {
                let m = mats[l as usize];
                (p.x_axis - m.x_axis).length_squared() <= tol * tol
                    && (p.y_axis - m.y_axis).length_squared() <= tol * tol
                    && (p.z_axis - m.z_axis).length_squared() <= tol * tol
            })
            .min()
    }
}

/// Schoenflies name of a finite group from its elements' classifications.
///
/// Rules: the proper rotations form C_n, D_n (order 2n), T (12), O (24) or I (60)
/// (polyhedral when more than one axis has order ≥ 3); with improper elements,
/// C_n → C_nv (n mirrors), C_nh (one mirror), S_2n (none; `Ci` for n = 1), `Cs` for n = 1;
/// D_n → D_nh (n + 1 mirrors) or D_nd (n mirrors); T → T_h (with the inversion) or T_d;
/// O → O_h; I → I_h.
pub fn schoenflies(ops: &[Op]) -> String {
    let order = ops.len();
    let rotations: Vec<&Op> = ops.iter().filter(|o| o.kind == OpKind::Rotation).collect();
    let proper = rotations.len() + 1;
    let improper = order - proper;
    let mirrors = ops.iter().filter(|o| o.kind == OpKind::Mirror).count();
    let inversion = ops.iter().any(|o| o.kind == OpKind::Inversion);
    // Axis lines and their folds.
    let mut lines: Vec<(DVec3, usize)> = Vec::new();
    for o in &rotations {
        let f = angle_order(o.angle, order);
        match lines
            .iter_mut()
            .find(|(a, _)| a.dot(o.axis).abs() > 1.0 - 1e-9)
        {
            Some(l) => l.1 = l.1.max(f),
            None => lines.push((o.axis, f)),
        }
    }
    let high = lines.iter().filter(|l| l.1 >= 3).count();
    let n = lines.iter().map(|l| l.1).max().unwrap_or(1);
    if high > 1 {
        let base = match proper {
            12 => "T",
            24 => "O",
            _ => "I",
        };
        return match (base, improper > 0, inversion) {
            (b, false, _) => b.to_string(),
            ("T", true, true) => "Th".into(),
            ("T", true, false) => "Td".into(),
            (b, true, _) => format!("{b}h"),
        };
    }
    let dihedral = proper == 2 * n && n >= 2;
    match (dihedral, improper > 0) {
        (false, false) => format!("C{n}"),
        (true, false) => format!("D{n}"),
        (false, true) => match (n, mirrors) {
            (1, 1) => "Cs".into(),
            (1, _) => "Ci".into(),
            (_, 0) => format!("S{}", 2 * n),
            (_, 1) => format!("C{n}h"),
            _ => format!("C{n}v"),
        },
        (true, true) => {
            if mirrors == n + 1 {
                format!("D{n}h")
            } else {
                format!("D{n}d")
            }
        }
    }
}

/// Nearest-point lookup within a tolerance, over a uniform grid. The points are copied in
/// cell order, so that a query reads the few candidates of its cells from one place (the
/// input order is often spatially random: one cache miss per candidate otherwise).
pub struct Lookup<'a> {
    pts: &'a [DVec3],
    /// The points in cell order, and each one's input index.
    sorted: Vec<DVec3>,
    order: Vec<u32>,
    /// Over `sorted`.
    grid: Grid,
    tol: f64,
}

impl<'a> Lookup<'a> {
    /// A grid over `pts` for queries within `tol`. Cells are about the mean spacing (at
    /// least `4·tol`), so that a query visits one or two cells.
    pub fn new(pts: &'a [DVec3], tol: f64) -> Self {
        let (lo, hi) = pts.iter().fold(
            (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
            |(lo, hi), &p| (lo.min(p), hi.max(p)),
        );
        let ext = (hi - lo).max(DVec3::splat(tol));
        let spacing = (ext.x * ext.y * ext.z / pts.len().max(1) as f64).cbrt();
        let cell = spacing.max(4.0 * tol);
        let order = Grid::new(pts, cell).order().to_vec();
        let sorted: Vec<DVec3> = order.iter().map(|&i| pts[i as usize]).collect();
        Lookup {
            pts,
            grid: Grid::new(&sorted, cell),
            sorted,
            order,
            tol,
        }
    }

    /// The position (in cell order) of the point nearest to `y` within `r`, ties to the
    /// smallest input index.
    fn nearest_sorted(&self, y: DVec3, r: f64) -> Option<u32> {
        let mut best: Option<(f64, u32)> = None;
        let r2 = r * r;
        self.grid.near(y, r, |t| {
            let d = self.sorted[t as usize].distance_squared(y);
            let better = |(b, u): (f64, u32)| {
                d < b || (d == b && self.order[t as usize] < self.order[u as usize])
            };
            if d <= r2 && best.is_none_or(better) {
                best = Some((d, t));
            }
        });
        best.map(|(_, t)| t)
    }

    /// The index of the point nearest to `y` within the tolerance (the smallest index on
    /// ties), if any.
    pub fn nearest(&self, y: DVec3) -> Option<u32> {
        self.nearest_within(y, self.tol)
    }

    /// [`Lookup::nearest`] within another radius (at most a few cells).
    pub fn nearest_within(&self, y: DVec3, r: f64) -> Option<u32> {
        self.nearest_sorted(y, r).map(|t| self.order[t as usize])
    }

    /// Calls `f` with (at least) every point within `r` of `y`.
    pub fn visit(&self, y: DVec3, r: f64, mut f: impl FnMut(u32)) {
        self.grid.near(y, r, |t| f(self.order[t as usize]));
    }

    /// The permutation `i ↦ nearest(M p_i)`, or `None` if some image has no point within
    /// the tolerance or two points map to one. The points are taken in cell order (an
    /// isometry maps neighbours to neighbours, so successive queries touch nearby memory),
    /// in fixed chunks on rayon's pool with the `parallel` feature (each image on its own:
    /// the same result on any thread count).
    pub fn permutation(&self, m: DMat3) -> Option<Vec<u32>> {
        let n = self.pts.len();
        let mut images = vec![u32::MAX; n];
        super::par::for_chunks_mut(&mut images, |start, part| {
            for (slot, p) in part.iter_mut().zip(&self.sorted[start..]) {
                match self.nearest_sorted(m * *p, self.tol) {
                    Some(t) => *slot = t,
                    None => break,
                }
            }
        });
        let mut perm = vec![u32::MAX; n];
        let mut hit = vec![false; n];
        for (&i, &t) in self.order.iter().zip(&images) {
            if t == u32::MAX || std::mem::replace(&mut hit[t as usize], true) {
                return None;
            }
            perm[i as usize] = self.order[t as usize];
        }
        Some(perm)
    }

    /// Whether a spread sample of about 64 points maps within the tolerance of points: a
    /// cheap first test of a map that is usually not a symmetry.
    pub fn sample_maps(&self, m: DMat3) -> bool {
        let n = self.pts.len();
        (0..n)
            .step_by((n / 64).max(1))
            .all(|i| self.nearest(m * self.pts[i]).is_some())
    }
}

/// A generator of a verified group with its point permutation.
#[derive(Clone, Debug, PartialEq)]
pub struct Generator {
    /// The element.
    pub elem: Elem,
    /// `perm[i]` = image of point `i`.
    pub perm: Vec<u32>,
}

/// Verifies that `gens` (with their permutations) generate an action of `group` on `pts`
/// under which every element maps every point within `tol` of its image (module docs).
/// Returns the bound on every residual, or `None`.
pub fn verify(pts: &[DVec3], group: &Group3, gens: &[Generator], tol: f64) -> Option<f64> {
    let n = pts.len();
    let order = group.order();
    if gens
        .iter()
        .any(|g| g.perm.len() != n || g.perm.iter().any(|&j| j as usize >= n))
    {
        return None;
    }
    // Inverse matrices of the elements: stored for small groups, computed on the fly
    // for large axial ones.
    let stored: Option<Vec<DMat3>> = (order <= 4096).then(|| {
        group
            .elements()
            .map(|e| group.matrix(e).transpose())
            .collect()
    });
    let inv = |i: usize| -> DMat3 {
        match &stored {
            Some(s) => s[i],
            None => group.matrix(group.elem(i)).transpose(),
        }
    };
    let mut phi = vec![u32::MAX; order];
    let mut visited = vec![false; n];
    let mut queue: Vec<u32> = Vec::with_capacity(order);
    let mut bound = 0.0f64;
    for start in 0..n {
        if visited[start] {
            continue;
        }
        queue.clear();
        let id = group.index(group.identity());
        phi[id] = start as u32;
        queue.push(id as u32);
        let mut head = 0;
        while head < queue.len() {
            let e = queue[head] as usize;
            head += 1;
            let x = group.elem(e);
            let j = phi[e] as usize;
            for g in gens {
                let y = group.index(group.mul(g.elem, x));
                let img = g.perm[j];
                if phi[y] == u32::MAX {
                    phi[y] = img;
                    queue.push(y as u32);
                } else if phi[y] != img {
                    return None;
                }
            }
        }
        if queue.len() != order {
            return None;
        }
        let (mut lo, mut hi) = (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY));
        for &e in &queue {
            let e = e as usize;
            let j = phi[e] as usize;
            visited[j] = true;
            let q = inv(e) * pts[j];
            lo = lo.min(q);
            hi = hi.max(q);
            phi[e] = u32::MAX;
        }
        let d = (hi - lo).length();
        if d.is_nan() || d > tol {
            return None;
        }
        bound = bound.max(d);
    }
    Some(bound)
}

/// Exact residual of one map with its permutation: `max_i |M p_i − p_perm(i)|`.
pub fn residual(pts: &[DVec3], m: DMat3, perm: &[u32]) -> f64 {
    pts.iter()
        .zip(perm)
        .map(|(&p, &j)| (m * p).distance(pts[j as usize]))
        .fold(0.0, f64::max)
}

/// The permutation of any element, composed from the generators' along a walk of the
/// Cayley graph (valid after [`verify`]); `n` points. O(n·|word|).
pub fn element_permutation(group: &Group3, gens: &[Generator], target: Elem, n: usize) -> Vec<u32> {
    let order = group.order();
    // Breadth-first from the identity until the target: parent links.
    let mut parent: Vec<(u32, u32)> = vec![(u32::MAX, u32::MAX); order];
    let id = group.index(group.identity());
    let goal = group.index(target);
    parent[id] = (id as u32, u32::MAX);
    let mut queue = vec![id];
    let mut head = 0;
    while head < queue.len() && parent[goal].0 == u32::MAX {
        let e = queue[head];
        head += 1;
        for (gi, g) in gens.iter().enumerate() {
            let y = group.index(group.mul(g.elem, group.elem(e)));
            if parent[y].0 == u32::MAX {
                parent[y] = (e as u32, gi as u32);
                queue.push(y);
            }
        }
    }
    // target = g_l ⋯ g_1 (applied right to left): π = π_{g_l} ∘ … ∘ π_{g_1}.
    let mut word = Vec::new();
    let mut e = goal;
    while e != id && parent[e].0 != u32::MAX {
        word.push(parent[e].1 as usize);
        e = parent[e].0 as usize;
    }
    let mut perm: Vec<u32> = (0..n as u32).collect();
    for &gi in word.iter().rev() {
        let p = &gens[gi].perm;
        for x in perm.iter_mut() {
            *x = p[*x as usize];
        }
    }
    perm
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The proper rotations of the cube, generated by the 4-fold and 3-fold turns.
    fn octahedral() -> Vec<DMat3> {
        let a = rotation(DVec3::Z, PI / 2.0);
        let b = rotation(DVec3::ONE.normalize(), TAU / 3.0);
        let mut els = vec![DMat3::IDENTITY];
        let mut i = 0;
        while i < els.len() {
            for g in [a, b] {
                let p = g * els[i];
                if !els
                    .iter()
                    .any(|e| (*e - p).abs().to_cols_array().iter().sum::<f64>() < 1e-9)
                {
                    els.push(p);
                }
            }
            i += 1;
        }
        els
    }

    fn names(mats: &[DMat3]) -> String {
        schoenflies(&mats.iter().map(|&m| classify(m)).collect::<Vec<_>>())
    }

    #[test]
    fn classification_of_elements() {
        let u = DVec3::new(1.0, 2.0, 2.0) / 3.0;
        let r = classify(rotation(u, 1.0));
        assert_eq!(r.kind, OpKind::Rotation);
        assert!((r.angle - 1.0).abs() < 1e-12 && (r.axis - u).length() < 1e-12);
        let r = classify(rotation(-u, PI));
        assert!(r.kind == OpKind::Rotation && (r.angle - PI).abs() < 1e-12);
        assert!((r.axis - u).length() < 1e-9, "{:?}", r.axis);
        let m = classify(reflection(u));
        assert!(m.kind == OpKind::Mirror && (m.axis - u).length() < 1e-12);
        assert_eq!(classify(-DMat3::IDENTITY).kind, OpKind::Inversion);
        let s4 = classify(reflection(u) * rotation(u, PI / 2.0));
        assert!(s4.kind == OpKind::Rotoreflection && (s4.angle - PI / 2.0).abs() < 1e-12);
        assert_eq!(angle_order(s4.angle, 48), 4);
        assert_eq!(angle_order(TAU * 3.0 / 7.0, 14), 7);
        assert_eq!(angle_order(1.0, 100), 101);
        assert_eq!(classify(DMat3::IDENTITY).kind, OpKind::Identity);
    }

    #[test]
    fn schoenflies_names_of_generated_groups() {
        let o = octahedral();
        assert_eq!(o.len(), 24);
        assert_eq!(names(&o), "O");
        let mut oh = o.clone();
        oh.extend(o.iter().map(|m| -*m));
        assert_eq!(names(&oh), "Oh");
        // T: the rotations of O that are even on the 4 body diagonals = those of order 1, 2
        // about coordinate axes, and 3.
        let t: Vec<DMat3> = o
            .iter()
            .copied()
            .filter(|m| {
                let op = classify(*m);
                op.kind == OpKind::Identity
                    || (op.kind == OpKind::Rotation
                        && (angle_order(op.angle, 24) == 3
                            || (angle_order(op.angle, 24) == 2 && op.axis.max_element() > 0.999)))
            })
            .collect();
        assert_eq!((t.len(), names(&t).as_str()), (12, "T"));
        let mut th = t.clone();
        th.extend(t.iter().map(|m| -*m));
        assert_eq!(names(&th), "Th");
        // Td = T ∪ (O∖T)·(−1)
        let mut td = t.clone();
        td.extend(o.iter().filter(|m| !t.contains(m)).map(|m| -*m));
        assert_eq!(names(&td), "Td");
        // Axial families.
        let c = |n: usize| {
            (0..n)
                .map(|m| rotation(DVec3::Z, TAU * m as f64 / n as f64))
                .collect::<Vec<_>>()
        };
        let with = |g: &[DMat3], x: DMat3| {
            g.iter()
                .copied()
                .chain(g.iter().map(|m| x * *m))
                .collect::<Vec<_>>()
        };
        let sh = reflection(DVec3::Z);
        let sv = reflection(DVec3::X);
        let c2p = rotation(DVec3::X, PI);
        assert_eq!(names(&c(1)), "C1");
        assert_eq!(names(&c(5)), "C5");
        assert_eq!(names(&with(&c(5), sv)), "C5v");
        assert_eq!(names(&with(&c(5), sh)), "C5h");
        assert_eq!(names(&with(&c(1), sh)), "Cs");
        assert_eq!(names(&with(&c(1), -DMat3::IDENTITY)), "Ci");
        assert_eq!(names(&with(&c(3), sh * rotation(DVec3::Z, PI / 3.0))), "S6");
        assert_eq!(names(&with(&c(2), sh * rotation(DVec3::Z, PI / 2.0))), "S4");
        assert_eq!(names(&with(&c(4), c2p)), "D4");
        assert_eq!(names(&with(&c(2), c2p)), "D2");
        assert_eq!(names(&with(&with(&c(4), c2p), sh)), "D4h");
        assert_eq!(names(&with(&with(&c(2), c2p), sh)), "D2h");
        assert_eq!(names(&with(&with(&c(3), c2p), reflection(DVec3::Y))), "D3h");
        assert_eq!(names(&with(&with(&c(3), c2p), sv)), "D3d");
        let d4 = with(&c(4), c2p);
        let d4d = with(&d4, reflection(rotation(DVec3::Z, PI / 8.0) * DVec3::Y));
        assert_eq!(names(&d4d), "D4d");
        assert_eq!(
            names(&with(
                &with(&c(2), c2p),
                reflection(DVec3::new(1.0, 1.0, 0.0).normalize())
            )),
            "D2d"
        );
        assert_eq!(names(&with(&c(2), sh)), "C2h");
        assert_eq!(names(&with(&c(2), sv)), "C2v");
    }

    #[test]
    fn group3_products_and_verification() {
        // D4h about z as an axial group: r = C4, representatives I, σ_v(x), σ_h, σ_h σ_v.
        let sv = reflection(DVec3::Y);
        let sh = reflection(DVec3::Z);
        let g = Group3::new(DVec3::Z, 4, vec![DMat3::IDENTITY, sv, sh, sh * sv], 1e-9).unwrap();
        assert_eq!(g.order(), 16);
        for x in g.elements() {
            for y in g.elements() {
                let p = g.matrix(g.mul(x, y));
                let q = g.matrix(x) * g.matrix(y);
                assert!((p - q).abs().to_cols_array().iter().sum::<f64>() < 1e-12);
            }
        }
        let ops: Vec<Op> = g.elements().map(|e| classify(g.matrix(e))).collect();
        assert_eq!(schoenflies(&ops), "D4h");
        let gens = g.generators_preferring(&[]);
        assert_eq!(g.closure(&gens).iter().filter(|&&b| b).count(), 16);
        // A square prism's 8 corners (slightly noisy) with their generator permutations.
        let mut pts = Vec::new();
        for z in [-0.5, 0.5] {
            for q in 0..4 {
                let a = PI / 4.0 + q as f64 * PI / 2.0;
                pts.push(DVec3::new(a.cos(), a.sin(), z));
            }
        }
        pts[3].x += 1e-6;
        let look = Lookup::new(&pts, 1e-3);
        let gens: Vec<Generator> = gens
            .into_iter()
            .map(|e| Generator {
                elem: e,
                perm: look.permutation(g.matrix(e)).unwrap(),
            })
            .collect();
        let b = verify(&pts, &g, &gens, 1e-3).unwrap();
        assert!(b > 0.0 && b < 1e-5, "{b}");
        for e in g.elements() {
            let perm = element_permutation(&g, &gens, e, pts.len());
            assert!(residual(&pts, g.matrix(e), &perm) <= b + 1e-15);
        }
        // A wrong permutation (a transposition) is not an action.
        let mut bad = gens.clone();
        bad[0].perm.swap(0, 1);
        assert!(verify(&pts, &g, &bad, 1e-3).is_none());
        assert!(verify(&pts, &g, &gens, 1e-7).is_none());
        // Not closed: a representative that does not fix the axis.
        assert!(
            Group3::new(
                DVec3::Z,
                4,
                vec![
                    DMat3::IDENTITY,
                    reflection(DVec3::new(1.0, 0.0, 1.0).normalize())
                ],
                1e-9
            )
            .is_none()
        );
    }

    #[test]
    fn rectify_makes_a_noisy_group_exact() {
        let o = octahedral();
        let t = table(&o, 1e-6).unwrap();
        let noisy: Vec<DMat3> = o
            .iter()
            .enumerate()
            .map(|(i, m)| best_orthogonal(*m + DMat3::from_cols_array(&[1e-5 * i as f64; 9])))
            .collect();
        assert_eq!(table(&noisy, 1e-3).unwrap(), t);
        let r = rectify(&noisy, &t);
        for i in 0..24 {
            for j in 0..24 {
                let err = (r[i] * r[j] - r[t[i * 24 + j] as usize])
                    .abs()
                    .to_cols_array();
                assert!(err.iter().all(|e| *e < 1e-13));
            }
        }
        let g = Group3::new(DVec3::Z, 1, r, 1e-9).unwrap();
        assert_eq!(g.order(), 24);
    }
}
