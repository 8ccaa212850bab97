//! The whole symmetry group of a polyhedron (Algorithm 3b, Wolter, Woo and Volz §8) or of
//! a 3D point set without a given axis (§6), named in Schoenflies notation.
//!
//! 1. **Centre and tolerance.** Every symmetry fixes the vertex (point) centroid `c`.
//!    Lengths are compared within `tol = eps·R`, `R` the largest distance from `c`.
//! 2. **Linear sets** (every point within `tol/2` of one line through `c`) are `C∞v`, or
//!    `D∞h` when the heights along the line are symmetric.
//! 3. **Candidate axes** ([`super::axes3d`]): the symmetries of the smallest class of
//!    equivalent features (points at one radius; for a polyhedron, vertices of one degree
//!    or face centroids of one face size, at one radius) — by two-point frames — give the
//!    candidate lines: their rotation axes, mirror normals and rotoreflection axes. A class
//!    on one line gives that line alone.
//! 4. **Each axis is tested** for the stabiliser of its line, `Stab_G(ℓ)`: the rotations
//!    about it and the mirror planes containing it by Algorithm 3a ([`super::surface`];
//!    Algorithm 2b with the faces checked where 3a does not apply) for a polyhedron, by
//!    Algorithm 2b ([`super::axial3d`]) for points; then the elements that reverse the line
//!    (a horizontal mirror, a rotoreflection, a 2-fold axis across, the inversion): the
//!    smallest ring of points at one height and radius must map onto its partner ring at
//!    the opposite height, which leaves a few candidates (one per orbit of the rotations
//!    found), each fitted to all its point pairs and checked.
//! 5. **Combining.** When the class's group maps one line to itself (an axial group: C_k,
//!    C_kv, C_kh, S_2k, D_k, D_kh, D_kd), that line's stabiliser is the answer. Otherwise
//!    (T, T_d, T_h, O, O_h, I, I_h, ≤ 120 elements) the line with the largest stabiliser in
//!    the class group is tested as above, and the class group's other elements are decided
//!    coset by coset: `g ∈ G` iff `g·h ∈ G` for the `h` already found, so one direct test of
//!    `g` (every point's image within `tol` of a point, bijectively, faces onto faces)
//!    decides the coset `g·H`; found elements are closed under products. (The paper tests
//!    every candidate axis with Algorithm 3a; after the first axis, one O(n) test per coset
//!    — one for every polyhedral group once the first axis is known — decides the same
//!    elements for less.)
//! 6. **Verification.** The group is made exactly closed, its generators' permutations are
//!    found by nearest points, and every element is checked on every point in one pass per
//!    orbit ([`super::group3d::verify`]); for a polyhedron every generator must also map
//!    faces onto faces (keeping their orientation for rotations, reversing it otherwise).
//!    Nothing unverified is reported: if the combined group failed, its largest verified
//!    part would be.
//!
//! Complexity: Θ(n) for a polyhedron with a connected surface graph (classes by buckets,
//! 3a per tested axis, the check), plus O(m²) for a class of m features (m ≤ 120 for the
//! polyhedral groups); Θ(n log n) for point sets (Algorithm 2b sorts the rings).

use super::axes3d::{self, ClassSym};
use super::group::{self, Found};
use super::group3d::{
    self, Elem, Generator, Group3, Lookup, Op, OpKind, classify, reflection, rotation,
};
use super::labels::linear_labels;
use super::surface;
use super::{ExactOptions, ToleranceUsed, axial3d, points2d};
use crate::error::{Error, GeometryError};
use crate::polyhedron::Polyhedron;
use glam::{DMat3, DVec3};
use serde::Serialize;
use std::f64::consts::{PI, TAU};

/// What was analysed, and so which algorithm ran.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Algorithm3d {
    /// Algorithm 3b on a polyhedron (vertices and faces).
    Polyhedron,
    /// The axis proposal and Algorithm 2b on a 3D point set.
    Points3d,
}

/// The group's Schoenflies name and order.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Group3dName {
    /// `C1`, `Cs`, `Ci`, `C3v`, `D5d`, `S4`, `Td`, `Oh`, `Ih`, …; `C∞v` / `D∞h` for a
    /// linear set.
    pub name: String,
    /// Number of elements, identity included; `None` (JSON `null`) for the infinite
    /// groups of linear sets.
    pub order: Option<usize>,
}

/// A rotation axis with its largest fold.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RotationAxis {
    /// Unit direction (sign: first non-zero component positive).
    pub direction: [f64; 3],
    /// A point on it (the centre).
    pub point: [f64; 3],
    /// Largest rotation order about it (`None` = ∞, the axis of a linear set).
    pub fold: Option<usize>,
}

/// A mirror plane.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MirrorPlane {
    /// Unit normal (sign: first non-zero component positive).
    pub normal: [f64; 3],
    /// A point on it (the centre).
    pub point: [f64; 3],
}

/// A rotoreflection axis `S_n` (rotation by 360°/n, then the mirror across the axis), with
/// the largest such `n ≥ 3` (S₂ is the inversion, S₁ a mirror).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RotoreflectionAxis {
    /// Unit direction.
    pub direction: [f64; 3],
    /// A point on it (the centre).
    pub point: [f64; 3],
    /// The `n` of `S_n`.
    pub order: usize,
}

/// How the answer was found.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Search3d {
    /// Size of the class the candidate axes came from (0 for a linear set).
    pub class_size: usize,
    /// Distinct candidate lines.
    pub candidate_axes: usize,
    /// Lines whose stabiliser was computed.
    pub axes_tested: usize,
    /// Of those, how many Algorithm 3a could not order (Algorithm 2b with faces instead).
    pub surface_fallbacks: usize,
}

/// One element of the group, with its vertex (point) permutation.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Element3d {
    /// `identity`, `rotation`, `mirror`, `inversion` or `rotoreflection`.
    pub kind: &'static str,
    /// The orthogonal map (rows), applied about the centre: `x ↦ M (x − c) + c`.
    pub matrix: [[f64; 3]; 3],
    /// Rotation / rotoreflection axis or mirror normal (zero for identity, inversion).
    pub axis: [f64; 3],
    /// Rotation angle in degrees (for a rotoreflection, of its rotation part).
    pub angle_deg: f64,
    /// `permutation[i]` = the vertex (point) that vertex `i` maps to.
    pub permutation: Vec<usize>,
    /// `max_i |g(p_i) − p_permutation[i]|`.
    pub max_residual: f64,
}

/// The result of exact 3D detection. The JSON form lists the axes, planes and
/// rotoreflections (at most [`ExactOptions::max_listed_operations`] of each; the `_total`
/// fields count all); [`Exact3dResult::elements`] builds every element with its
/// permutation on demand.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Exact3dResult {
    /// What was analysed.
    pub algorithm: Algorithm3d,
    /// Name and order.
    pub group: Group3dName,
    /// The centroid, fixed by every symmetry.
    pub center: [f64; 3],
    /// Rotation axes, highest fold first.
    pub axes: Vec<RotationAxis>,
    /// Number of rotation axes.
    pub axes_total: usize,
    /// Mirror planes.
    pub mirror_planes: Vec<MirrorPlane>,
    /// Number of mirror planes.
    pub mirror_planes_total: usize,
    /// Whether `x ↦ 2c − x` is a symmetry.
    pub inversion: bool,
    /// Rotoreflection axes `S_n`, n ≥ 3.
    pub rotoreflections: Vec<RotoreflectionAxis>,
    /// Number of rotoreflection axes.
    pub rotoreflections_total: usize,
    /// Bound on the residual of every element on every point, in input units.
    pub residual_bound: f64,
    /// The tolerance used (`radius` = largest distance from the centre).
    pub tolerance: ToleranceUsed,
    /// How the answer was found.
    pub search: Search3d,
    /// The verified group, for [`Exact3dResult::elements`].
    #[serde(skip)]
    action: Option<Box<Action3d>>,
}

#[derive(Clone, Debug, PartialEq)]
struct Action3d {
    local: Vec<DVec3>,
    group: Group3,
    gens: Vec<Generator>,
}

impl Exact3dResult {
    /// Number of elements that [`Exact3dResult::elements`] lists (the order; 1 for a linear
    /// set, whose infinite group is not listed).
    pub fn element_count(&self) -> usize {
        self.action.as_ref().map_or(1, |a| a.group.order())
    }

    /// Every element with its permutation and residual (O(n) each; the identity first).
    /// A linear set lists only the identity.
    pub fn elements(&self) -> Vec<Element3d> {
        let Some(a) = &self.action else {
            return Vec::new();
        };
        a.group
            .elements()
            .map(|e| {
                let m = a.group.matrix(e);
                let perm = group3d::element_permutation(&a.group, &a.gens, e, a.local.len());
                let op = classify(m);
                let kind = match op.kind {
                    OpKind::Identity => "identity",
                    OpKind::Rotation => "rotation",
                    OpKind::Mirror => "mirror",
                    OpKind::Inversion => "inversion",
                    OpKind::Rotoreflection => "rotoreflection",
                };
                Element3d {
                    kind,
                    matrix: m.transpose().to_cols_array_2d(),
                    axis: op.axis.to_array(),
                    angle_deg: op.angle.to_degrees(),
                    max_residual: group3d::residual(&a.local, m, &perm),
                    permutation: perm.into_iter().map(|j| j as usize).collect(),
                }
            })
            .collect()
    }

    /// The report as text (what `sym detect` prints).
    pub fn to_text(&self) -> String {
        // Six decimals, and no "-0.000000" for a component that rounds to zero.
        let c = |x: f64| {
            let t = format!("{x:.6}");
            if t.trim_start_matches('-')
                .bytes()
                .all(|b| b == b'0' || b == b'.')
            {
                t.trim_start_matches('-').to_string()
            } else {
                t
            }
        };
        let v = |a: &[f64; 3]| format!("({}, {}, {})", c(a[0]), c(a[1]), c(a[2]));
        let mut s = String::new();
        let order = self.group.order.map_or("∞".to_string(), |o| o.to_string());
        s.push_str(&format!("group: {} (order {order})\n", self.group.name));
        s.push_str(&format!("centre: {}\n", v(&self.center)));
        s.push_str(&format!("rotation axes: {}\n", self.axes_total));
        for a in &self.axes {
            let fold = a.fold.map_or("∞".to_string(), |f| f.to_string());
            s.push_str(&format!("  C{fold:<3} direction {}\n", v(&a.direction)));
        }
        s.push_str(&format!("mirror planes: {}\n", self.mirror_planes_total));
        for p in &self.mirror_planes {
            s.push_str(&format!("  normal {}\n", v(&p.normal)));
        }
        s.push_str(&format!(
            "inversion: {}\n",
            if self.inversion { "yes" } else { "no" }
        ));
        s.push_str(&format!(
            "rotoreflections: {}\n",
            self.rotoreflections_total
        ));
        for r in &self.rotoreflections {
            s.push_str(&format!(
                "  S{:<3} direction {}\n",
                r.order,
                v(&r.direction)
            ));
        }
        s.push_str(&format!(
            "tolerance: eps {} × radius {:.6} = {:.3e}; residual bound {:.3e}\n",
            self.tolerance.eps, self.tolerance.radius, self.tolerance.abs, self.residual_bound
        ));
        s
    }
}

/// The centred input and its tolerances.
struct Ctx<'a> {
    local: Vec<DVec3>,
    tol: f64,
    angle_tol: f64,
    eps: f64,
    poly: Option<&'a Polyhedron>,
}

/// The stabiliser of a line: an axial group, exact by construction.
#[derive(Clone, Debug)]
struct Axial {
    u: DVec3,
    e1: DVec3,
    e2: DVec3,
    k: usize,
    /// Mirror plane containing the axis, at this angle from `e1` (radians).
    psi: Option<f64>,
    flip: Option<Flip>,
    used_fallback: bool,
}

/// An element reversing the axis.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Flip {
    /// The horizontal mirror after a turn by this angle (a multiple of π/k; 0 = σ_h).
    Turned(f64),
    /// A half-turn about the horizontal direction at this angle from `e1`.
    HalfTurn(f64),
}

impl Axial {
    fn in_plane(&self, angle: f64) -> DVec3 {
        self.e1 * angle.cos() + self.e2 * angle.sin()
    }

    /// The mirror plane containing the axis, if any.
    fn mirror(&self) -> Option<DMat3> {
        self.psi
            .map(|psi| reflection(self.u.cross(self.in_plane(psi)).normalize()))
    }

    /// The matrix of a flip of this axis.
    fn flip_matrix(&self, f: Flip) -> DMat3 {
        match f {
            Flip::Turned(t) => reflection(self.u) * rotation(self.u, t),
            Flip::HalfTurn(b) => rotation(self.in_plane(b), PI),
        }
    }

    /// The group: `r`, and the representatives I, mirror, flip, flip·mirror.
    fn group(&self) -> Option<Group3> {
        let mut reps = vec![DMat3::IDENTITY];
        let mirror = self.mirror();
        if let Some(s) = mirror {
            reps.push(s);
        }
        let flip = self.flip.map(|f| self.flip_matrix(f));
        if let Some(f) = flip {
            reps.push(f);
            if let Some(s) = mirror {
                reps.push(f * s);
            }
        }
        Group3::new(self.u, self.k, reps, 1e-9)
    }

    /// Its elements' matrices (the group is at most 4k elements).
    fn matrices(&self) -> Vec<DMat3> {
        self.group()
            .map(|g| g.elements().map(|e| g.matrix(e)).collect())
            .unwrap_or_else(|| vec![DMat3::IDENTITY])
    }
}

/// Checks the points (finite, not too large, at least `min`), returning their count.
fn check_points(points: &[DVec3], min: usize, what: &'static str) -> Result<(), Error> {
    for (i, p) in points.iter().enumerate() {
        if !p.is_finite() {
            return Err(GeometryError::NonFinite { ring: 0, vertex: i }.into());
        }
        let m = p.abs().max_element();
        if m > crate::validate::MAX_COORDINATE {
            return Err(GeometryError::TooLarge {
                ring: 0,
                vertex: i,
                value: m,
                limit: crate::validate::MAX_COORDINATE,
            }
            .into());
        }
    }
    if points.is_empty() {
        return Err(GeometryError::Empty.into());
    }
    if points.len() < min {
        return Err(GeometryError::TooFewVertices {
            ring: 0,
            count: points.len(),
            min,
            what,
        }
        .into());
    }
    Ok(())
}

/// The exact symmetry group of a polyhedron (Algorithm 3b): every rotation, mirror,
/// rotoreflection and the inversion that map the vertices onto vertices within the
/// tolerance and the faces onto faces.
///
/// # Errors
/// [`Error::Option`] for absurd options (a [`Polyhedron`] is valid by construction).
///
/// # Examples
/// ```
/// use glam::DVec3;
/// use symcore::{ExactOptions, detect_exact_polyhedron as detect_polyhedron};
/// use symcore::Polyhedron;
/// let v: Vec<DVec3> = (0..8)
///     .map(|i| DVec3::new((i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64))
///     .collect();
/// let faces = vec![
///     vec![0, 2, 3, 1], vec![4, 5, 7, 6], vec![0, 1, 5, 4],
///     vec![2, 6, 7, 3], vec![0, 4, 6, 2], vec![1, 3, 7, 5],
/// ];
/// let cube = Polyhedron::new(v, faces).unwrap();
/// let r = detect_polyhedron(&cube, &ExactOptions::default()).unwrap();
/// assert_eq!((r.group.name.as_str(), r.group.order), ("Oh", Some(48)));
/// assert_eq!((r.axes_total, r.mirror_planes_total, r.inversion), (13, 9, true));
/// ```
pub fn detect_polyhedron(poly: &Polyhedron, opts: &ExactOptions) -> Result<Exact3dResult, Error> {
    opts.validate()?;
    let (center, local, radius) = centred(poly.vertices());
    if radius.is_nan() || radius <= 0.0 {
        return Err(GeometryError::ZeroExtent.into());
    }
    let ctx = Ctx {
        tol: opts.eps * radius,
        angle_tol: opts.angle_tol_deg.to_radians(),
        eps: opts.eps,
        local,
        poly: Some(poly),
    };
    Ok(run(&ctx, center, radius, opts, Algorithm3d::Polyhedron))
}

/// The exact symmetry group of a 3D point set, without a given axis: the candidate axes
/// from the smallest class of equidistant points, Algorithm 2b on each. Points are
/// numbered in input order.
///
/// # Errors
/// [`Error::Option`] for absurd options; [`Error::Geometry`] for no points, one point,
/// non-finite or too large coordinates, or all points equal.
///
/// # Examples
/// ```
/// use glam::DVec3;
/// use symcore::{ExactOptions, detect_exact_points_3d as detect_points_3d};
/// // The 6 vertices of an octahedron: Oh; squashed along z: D4h.
/// let mut pts = vec![DVec3::X, -DVec3::X, DVec3::Y, -DVec3::Y, DVec3::Z, -DVec3::Z];
/// assert_eq!(detect_points_3d(&pts, &ExactOptions::default()).unwrap().group.name, "Oh");
/// pts[4].z = 0.5;
/// pts[5].z = -0.5;
/// assert_eq!(detect_points_3d(&pts, &ExactOptions::default()).unwrap().group.name, "D4h");
/// ```
pub fn detect_points_3d(points: &[DVec3], opts: &ExactOptions) -> Result<Exact3dResult, Error> {
    opts.validate()?;
    check_points(points, 2, "3D point set")?;
    let (center, local, radius) = centred(points);
    if radius.is_nan() || radius <= 0.0 {
        return Err(GeometryError::ZeroExtent.into());
    }
    let ctx = Ctx {
        tol: opts.eps * radius,
        angle_tol: opts.angle_tol_deg.to_radians(),
        eps: opts.eps,
        local,
        poly: None,
    };
    Ok(run(&ctx, center, radius, opts, Algorithm3d::Points3d))
}

/// The centroid, the centred points, and the largest distance from the centroid.
fn centred(points: &[DVec3]) -> (DVec3, Vec<DVec3>, f64) {
    let c = points.iter().copied().sum::<DVec3>() / points.len().max(1) as f64;
    let local: Vec<DVec3> = points.iter().map(|&p| p - c).collect();
    let r = local.iter().map(|p| p.length()).fold(0.0, f64::max);
    (c, local, r)
}

fn run(
    ctx: &Ctx,
    center: DVec3,
    radius: f64,
    opts: &ExactOptions,
    algorithm: Algorithm3d,
) -> Exact3dResult {
    let tolerance = ToleranceUsed {
        eps: opts.eps,
        radius,
        abs: ctx.tol,
        angle_deg: opts.angle_tol_deg,
    };
    if let Some(r) = linear(ctx, center, &tolerance, algorithm) {
        return r;
    }
    let look = Lookup::new(&ctx.local, ctx.tol);
    let mut s = Search {
        ctx,
        look: &look,
        known: Vec::new(),
        tested: Vec::new(),
        stats: Search3d {
            class_size: 0,
            candidate_axes: 0,
            axes_tested: 0,
            surface_fallbacks: 0,
        },
    };
    let mut candidates: Vec<Group3> = s.find_group().into_iter().collect();
    // The tested axes' own groups, largest first, in case the combination fails.
    let mut singles: Vec<Group3> = s.tested.iter().filter_map(Axial::group).collect();
    singles.sort_by_key(|g| std::cmp::Reverse(g.order()));
    candidates.extend(singles);
    candidates.push(Group3::trivial());
    for g in candidates {
        if let Some((gens, bound)) = s.verified(&g) {
            return build(
                ctx, center, tolerance, algorithm, s.stats, g, gens, bound, opts,
            );
        }
    }
    // Unreachable (the trivial group always verifies); a safe answer anyway.
    build(
        ctx,
        center,
        tolerance,
        algorithm,
        s.stats,
        Group3::trivial(),
        Vec::new(),
        0.0,
        opts,
    )
}

/// The state of one search: what has been tested and the permutations already known.
struct Search<'a> {
    ctx: &'a Ctx<'a>,
    look: &'a Lookup<'a>,
    /// Maps found to be symmetries, with their permutations (reused by the verification).
    known: Vec<(DMat3, Vec<u32>)>,
    tested: Vec<Axial>,
    stats: Search3d,
}

impl Search<'_> {
    /// The permutation of `m` if it maps every point (and face) onto one, remembered.
    fn direct(&mut self, m: DMat3) -> Option<Vec<u32>> {
        if let Some((_, p)) = self.known.iter().find(|(k, _)| axes3d::close(*k, m, 1e-9)) {
            return Some(p.clone());
        }
        if !self.look.sample_maps(m) {
            return None;
        }
        let perm = self.look.permutation(m)?;
        if let Some(poly) = self.ctx.poly
            && !surface::preserves_faces(poly, &perm, m.determinant() > 0.0)
        {
            return None;
        }
        self.known.push((m, perm.clone()));
        Some(perm)
    }

    /// Generators with their permutations, and the residual bound, if the group verifies
    /// (points, and faces for a polyhedron). Generators whose permutation is known are
    /// preferred; a known permutation is only reused for the same map (within 10⁻³, the
    /// noise of a fitted class map), and the walk checks it again anyway.
    fn verified(&mut self, g: &Group3) -> Option<(Vec<Generator>, f64)> {
        // (Known maps are generators r, s, f of tested axes or single elements: among the
        // representatives and r itself, not the other powers.)
        let preferred: Vec<Elem> = g
            .elements()
            .filter(|e| e.m <= 1)
            .filter(|&e| {
                let m = g.matrix(e);
                self.known.iter().any(|(k, _)| axes3d::close(*k, m, 1e-3))
            })
            .collect();
        let mut gens = Vec::new();
        for e in g.generators_preferring(&preferred) {
            let m = g.matrix(e);
            let perm = match self.known.iter().find(|(k, _)| axes3d::close(*k, m, 1e-3)) {
                Some((_, p)) => p.clone(),
                None => self.direct(m)?,
            };
            gens.push(Generator { elem: e, perm });
        }
        let bound = group3d::verify(&self.ctx.local, g, &gens, self.ctx.tol)?;
        Some((gens, bound))
    }

    /// `Stab_G(ℓ)` of one line, remembered.
    fn test(&mut self, u: DVec3, flips: bool) -> Axial {
        self.stats.axes_tested += 1;
        let ax = axial(self, u, flips);
        self.stats.surface_fallbacks += usize::from(ax.used_fallback);
        self.tested.push(ax.clone());
        ax
    }

    /// The candidate group (module docs, steps 3–5).
    fn find_group(&mut self) -> Option<Group3> {
        let ctx = self.ctx;
        let (pts, classes) = feature_classes(ctx);
        let ci = axes3d::reference_class(&pts, &classes)?;
        let class = &classes[ci];
        self.stats.class_size = class.len();
        let a: Vec<DVec3> = class.iter().map(|&i| pts[i as usize]).collect();
        let sym = if a.len() > axes3d::MAX_CLASS {
            match axes3d::inertia_line(&ctx.local, ctx.tol, ctx.eps) {
                Some(u) => ClassSym::Line {
                    dir: u,
                    fixed: false,
                },
                None => axes3d::class_symmetries(&a, ctx.tol),
            }
        } else {
            axes3d::class_symmetries(&a, ctx.tol)
        };
        match sym {
            ClassSym::Line { dir, fixed } => {
                self.stats.candidate_axes = 1;
                self.test(dir, !fixed).group()
            }
            ClassSym::Finite(els) if els.len() == 1 => None,
            ClassSym::Finite(els) => match axes3d::common_line(&els) {
                Some(l) => {
                    // An axial class group: its line is the only axis to test (the
                    // inversion alone fixes every line; any one will do).
                    self.stats.candidate_axes = 1;
                    let only_inversion =
                        els.len() == 2 && classify(els[1]).kind == OpKind::Inversion;
                    let l = if only_inversion { a[0].normalize() } else { l };
                    self.test(l, true).group()
                }
                None => self.polyhedral(&els),
            },
        }
    }

    /// The polyhedral case (module docs, step 5).
    fn polyhedral(&mut self, els: &[DMat3]) -> Option<Group3> {
        // Candidate lines with the class-group elements that fix them.
        let mut lines: Vec<(DVec3, usize, usize)> = Vec::new();
        for &m in els.iter().skip(1) {
            let Some(l) = axes3d::element_line(m) else {
                continue;
            };
            let op = classify(m);
            let ord = match op.kind {
                OpKind::Mirror => 2,
                _ => group3d::angle_order(op.angle, els.len()),
            };
            match lines
                .iter_mut()
                .find(|(d, _, _)| d.dot(l).abs() > 1.0 - 1e-4)
            {
                Some(entry) => entry.2 = entry.2.max(ord),
                None => lines.push((l, 0, ord)),
            }
        }
        for (l, stab, _) in &mut lines {
            *stab = els
                .iter()
                .filter(|m| (**m * *l).dot(*l).abs() > 1.0 - 1e-4)
                .count();
        }
        lines.sort_by(|a, b| b.1.cmp(&a.1).then(b.2.cmp(&a.2)));
        self.stats.candidate_axes = lines.len();
        let (l0, _, _) = *lines.first()?;
        // The most symmetric line's stabiliser, by Algorithm 3a / 2b.
        let ax = self.test(l0, true);
        let index = group3d::MatIndex::new(els);
        // The stabiliser's maps are replaced by the class group's elements they match: the
        // class group is exact (made so from its fitted maps), so products of its elements
        // are its elements again, whereas products of the axis test's maps with them drift
        // by the noise of both fits (enough, in noisy data, to make the closure below grow
        // spurious near-duplicates). The whole group is verified on every point at the end
        // either way.
        let mut have: Vec<DMat3> = ax
            .matrices()
            .into_iter()
            .map(|h| index.find(els, h, 1e-2).map_or(h, |j| els[j as usize]))
            .collect();
        let mut decided = vec![false; els.len()];
        let mark = |have: &[DMat3], decided: &mut [bool]| {
            for h in have {
                if let Some(j) = index.find(els, *h, 1e-2) {
                    decided[j as usize] = true;
                }
            }
        };
        mark(&have, &mut decided);
        // The rest coset by coset: g ∈ G iff g·h ∈ G for every h already in G, so one
        // direct test (every point's image a point, faces onto faces) decides a coset.
        for j in 0..els.len() {
            if decided[j] {
                continue;
            }
            let coset: Vec<DMat3> = have.iter().map(|h| els[j] * *h).collect();
            if self.direct(els[j]).is_some() {
                have.push(els[j]);
                have = close_products(have, 4 * els.len().max(30));
                mark(&have, &mut decided);
            } else {
                mark(&coset, &mut decided);
            }
        }
        let t = group3d::table(&have, 1e-3)?;
        let exact = group3d::rectify(&have, &t);
        Group3::new(DVec3::Z, 1, exact, 1e-9)
    }
}

/// The closure of matrices under products (matched within 10⁻³), at most `cap` elements.
fn close_products(mut have: Vec<DMat3>, cap: usize) -> Vec<DMat3> {
    let probe = DVec3::new(
        0.267_261_241_912_424_4,
        0.534_522_483_824_848_8,
        0.801_783_725_737_273_2,
    );
    let mut keys: Vec<DVec3> = have.iter().map(|m| *m * probe).collect();
    let gens = have.clone();
    let mut i = 0;
    while i < have.len() && have.len() <= cap {
        for g in &gens {
            let p = *g * have[i];
            let key = p * probe;
            // The key moves by at most 3·10⁻³ when the matrix moves by 10⁻³ per entry.
            let known = keys
                .iter()
                .zip(&have)
                .any(|(k, h)| k.distance_squared(key) <= 1e-5 && axes3d::close(*h, p, 1e-3));
            if !known {
                have.push(p);
                keys.push(key);
            }
        }
        i += 1;
    }
    have
}

/// `Stab_G(ℓ)` for the line through the centre along `u` (module docs, step 4).
fn axial(s: &mut Search, u: DVec3, flips: bool) -> Axial {
    let ctx = s.ctx;
    let (e1, e2, u) = axial3d::frame(u).unwrap_or((DVec3::X, DVec3::Y, DVec3::Z));
    let in_frame: Vec<DVec3> = ctx
        .local
        .iter()
        .map(|&p| DVec3::new(p.dot(e1), p.dot(e2), p.dot(u)))
        .collect();
    let (found, used_fallback) = match ctx.poly {
        Some(poly) => match surface::detect(poly, &in_frame, ctx.tol) {
            Some(f) => (f, false),
            None => {
                let rings = points2d::split_rings(&in_frame, ctx.tol, true, None);
                let f = points2d::search(&in_frame, &rings, ctx.tol, ctx.angle_tol, &|perm| {
                    surface::preserves_faces_either(poly, perm)
                });
                (f, true)
            }
        },
        None => (
            axial3d::detect(&in_frame, ctx.tol, ctx.angle_tol, None),
            false,
        ),
    };
    let mut ax = Axial {
        u,
        e1,
        e2,
        k: found.cand.k.max(1),
        psi: found.cand.mirror.as_ref().map(|m| m.angle),
        flip: None,
        used_fallback,
    };
    // Remember the verified generators' permutations.
    let n = in_frame.len();
    let table = |p: &group::Perm| (0..n).map(|i| p.get(i) as u32).collect::<Vec<u32>>();
    if ax.k > 1 {
        s.known
            .push((rotation(u, TAU / ax.k as f64), table(&found.cand.perm_r)));
    }
    if let (Some(m), Some(s_m)) = (&found.cand.mirror, ax.mirror()) {
        s.known.push((s_m, table(&m.perm)));
    }
    if flips {
        ax.flip = find_flip(s, &in_frame, &ax, &found);
    }
    ax
}

/// An element reversing the axis, if there is one (module docs, step 4).
fn find_flip(s: &mut Search, f: &[DVec3], ax: &Axial, found: &Found) -> Option<Flip> {
    let (ctx, look) = (s.ctx, s.look);
    let tol = ctx.tol;
    let n = f.len();
    let r: Vec<f64> = f.iter().map(|p| p.x.hypot(p.y)).collect();
    let az: Vec<f64> = f.iter().map(|p| p.z.abs()).collect();
    let zl = linear_labels(&az, 2.0 * tol);
    let rl = linear_labels(&r, 2.0 * tol);
    // The height class of z ≈ 0 maps to itself.
    let zero = (0..n)
        .min_by(|&i, &j| az[i].total_cmp(&az[j]))
        .filter(|&i| az[i] <= 0.5 * tol)
        .map(|i| zl[i]);
    let side = |i: usize| -> i8 {
        if Some(zl[i]) == zero {
            0
        } else if f[i].z > 0.0 {
            1
        } else {
            -1
        }
    };
    let rings = axes3d::group_by_key(
        (0..n)
            .filter(|&i| r[i] > 0.5 * tol)
            .map(|i| ((zl[i], rl[i], side(i)), i as u32)),
    );
    let key_of = |g: &[u32]| {
        let i = g[0] as usize;
        (zl[i], rl[i], side(i))
    };
    let r_max = r.iter().copied().fold(0.0, f64::max);
    let ring_r = |g: &[u32]| r[g[0] as usize];
    let pick = |far: bool| {
        rings
            .iter()
            .filter(|g| !far || ring_r(g) >= 0.25 * r_max)
            .min_by(|a, b| a.len().cmp(&b.len()).then(ring_r(b).total_cmp(&ring_r(a))))
    };
    // (No ring at all: every point on the axis, which a polyhedron cannot be and a point
    // set past `linear` is not.)
    let ring = pick(true).or_else(|| pick(false))?;
    let (zk, rk, sk) = key_of(ring);
    let partner = rings.iter().find(|g| key_of(g) == (zk, rk, -sk))?;
    if partner.len() != ring.len() {
        return None;
    }
    let p0 = ring
        .iter()
        .map(|&t| t as usize)
        .max_by(|&a, &b| r[a].total_cmp(&r[b]).then(b.cmp(&a)))?;
    // One image per orbit of the rotations (and mirrors) already found.
    let mut reps: Vec<usize> = Vec::new();
    let mut seen = vec![false; n];
    for &t in partner.iter() {
        let q = t as usize;
        if seen[q] {
            continue;
        }
        reps.push(q);
        let mut stack = vec![q];
        seen[q] = true;
        while let Some(x) = stack.pop() {
            let mut next = vec![found.cand.perm_r.get(x)];
            if let Some(m) = &found.cand.mirror {
                next.push(m.perm.get(x));
            }
            for y in next {
                if y < n && !seen[y] {
                    seen[y] = true;
                    stack.push(y);
                }
            }
        }
    }
    let k = ax.k as f64;
    let angle = |p: DVec3| p.y.atan2(p.x);
    // The angle a flip may have: a turned mirror's turn is a multiple of π/k (its square
    // is a power of r); with mirrors, half-turn axes lie at multiples of π/2k from them.
    let snap = |fl: Flip| match fl {
        Flip::Turned(t) => Flip::Turned((t / (PI / k)).round() * (PI / k)),
        Flip::HalfTurn(b) => Flip::HalfTurn(match ax.psi {
            Some(psi) => psi + ((b - psi) / (PI / (2.0 * k))).round() * (PI / (2.0 * k)),
            None => b,
        }),
    };
    for q in reps {
        let (a0, a1) = (angle(f[p0]), angle(f[q]));
        for guess in [Flip::Turned(a1 - a0), Flip::HalfTurn(0.5 * (a0 + a1))] {
            // Quick rejection: a spread sample under the guess.
            let mw = ax.flip_matrix(guess);
            let sample_ok = (0..n)
                .step_by((n / 64).max(1))
                .all(|i| look.nearest_within(mw * ctx.local[i], 8.0 * tol).is_some());
            if !sample_ok {
                continue;
            }
            // The guess from one point pair is usually exact to round-off: try it as it is
            // first, then refitted to every pair (within a loose 8·tol).
            let snapped = snap(guess);
            if s.direct(ax.flip_matrix(snapped)).is_some() {
                return Some(snapped);
            }
            let mut ps = Vec::with_capacity(n);
            for (i, p) in ctx.local.iter().enumerate() {
                match look.nearest_within(mw * *p, 8.0 * tol) {
                    Some(j) => ps.push((f[i], f[j as usize])),
                    None => break,
                }
            }
            if ps.len() < n {
                continue;
            }
            let fitted = snap(match guess {
                Flip::Turned(_) => {
                    let (mut sd, mut sc) = (0.0, 0.0);
                    for (p, q) in &ps {
                        sd += p.x * q.x + p.y * q.y;
                        sc += p.x * q.y - p.y * q.x;
                    }
                    Flip::Turned(sc.atan2(sd))
                }
                Flip::HalfTurn(_) => Flip::HalfTurn(group::fit_mirror_angle(ps.iter().copied())),
            });
            if s.direct(ax.flip_matrix(fitted)).is_some() {
                return Some(fitted);
            }
        }
    }
    None
}

/// A linear set: every point within `tol/2` of the principal line.
fn linear(
    ctx: &Ctx,
    center: DVec3,
    tolerance: &ToleranceUsed,
    algorithm: Algorithm3d,
) -> Option<Exact3dResult> {
    if ctx.poly.is_some() {
        return None;
    }
    let far = ctx
        .local
        .iter()
        .copied()
        .max_by(|a, b| a.length_squared().total_cmp(&b.length_squared()))?;
    let u = far.try_normalize()?;
    if ctx
        .local
        .iter()
        .any(|p| (*p - u * p.dot(u)).length() > 0.5 * ctx.tol)
    {
        return None;
    }
    // Symmetric heights: sorted z against sorted −z.
    let mut z: Vec<f64> = ctx.local.iter().map(|p| p.dot(u)).collect();
    z.sort_by(f64::total_cmp);
    let n = z.len();
    let dev = (0..n)
        .map(|i| (z[i] + z[n - 1 - i]).abs())
        .fold(0.0, f64::max);
    let flip = dev <= ctx.tol;
    let dir = canonical(u);
    let point = center.to_array();
    Some(Exact3dResult {
        algorithm,
        group: Group3dName {
            name: if flip { "D∞h" } else { "C∞v" }.into(),
            order: None,
        },
        center: point,
        axes: vec![RotationAxis {
            direction: dir.to_array(),
            point,
            fold: None,
        }],
        axes_total: 1,
        // Infinitely many planes contain the axis; only the perpendicular one is listed.
        mirror_planes: if flip {
            vec![MirrorPlane {
                normal: dir.to_array(),
                point,
            }]
        } else {
            Vec::new()
        },
        mirror_planes_total: usize::from(flip),
        inversion: flip,
        rotoreflections: Vec::new(),
        rotoreflections_total: 0,
        residual_bound: if flip { dev } else { 0.0 },
        tolerance: tolerance.clone(),
        search: Search3d {
            class_size: 0,
            candidate_axes: 1,
            axes_tested: 0,
            surface_fallbacks: 0,
        },
        action: None,
    })
}

fn canonical(a: DVec3) -> DVec3 {
    for c in a.to_array() {
        if c.abs() > 1e-9 {
            return if c < 0.0 { -a } else { a };
        }
    }
    a
}

/// Classes of features: points (with nearest-neighbour distances when the radius alone
/// leaves a large class), or vertices by degree and face centroids by face size.
fn feature_classes(ctx: &Ctx) -> (Vec<DVec3>, Vec<Vec<u32>>) {
    match ctx.poly {
        Some(poly) => {
            let mut pts = ctx.local.clone();
            let mut keys: Vec<u64> = (0..poly.vertex_count() as u32)
                .map(|v| (1u64 << 32) | poly.outgoing(v).len() as u64)
                .collect();
            let c = poly.vertices().iter().copied().sum::<DVec3>() / poly.vertex_count() as f64;
            for f in 0..poly.face_count() {
                pts.push(poly.face_centroid(f) - c);
                keys.push((2u64 << 32) | poly.face(f).len() as u64);
            }
            let classes = axes3d::classes(&pts, &keys, ctx.tol);
            (pts, classes)
        }
        None => {
            let pts = ctx.local.clone();
            let keys = vec![0u64; pts.len()];
            let mut classes = axes3d::classes(&pts, &keys, ctx.tol);
            let big = axes3d::reference_class(&pts, &classes)
                .is_some_and(|c| classes[c].len() > axes3d::MAX_CLASS);
            if big {
                let nn = axes3d::nearest_distances(&pts, ctx.tol);
                let labels = linear_labels(&nn, 2.0 * ctx.tol);
                let keys: Vec<u64> = labels.iter().map(|&l| l as u64).collect();
                classes = axes3d::classes(&pts, &keys, ctx.tol);
            }
            (pts, classes)
        }
    }
}

/// The result of a verified group.
#[allow(clippy::too_many_arguments)]
fn build(
    ctx: &Ctx,
    center: DVec3,
    tolerance: ToleranceUsed,
    algorithm: Algorithm3d,
    search: Search3d,
    g: Group3,
    gens: Vec<Generator>,
    bound: f64,
    opts: &ExactOptions,
) -> Exact3dResult {
    let ops: Vec<Op> = g.elements().map(|e| classify(g.matrix(e))).collect();
    let name = group3d::schoenflies(&ops);
    let order = g.order();
    let point = center.to_array();
    // Lines of each kind (merged within 10⁻⁶).
    let mut axes: Vec<(DVec3, usize)> = Vec::new();
    let mut rotos: Vec<(DVec3, usize)> = Vec::new();
    let mut planes: Vec<DVec3> = Vec::new();
    let mut inversion = false;
    let merge = |list: &mut Vec<(DVec3, usize)>, a: DVec3, f: usize| match list
        .iter_mut()
        .find(|(d, _)| d.dot(a).abs() > 1.0 - 1e-6)
    {
        Some(e) => e.1 = e.1.max(f),
        None => list.push((a, f)),
    };
    for op in &ops {
        match op.kind {
            OpKind::Identity => {}
            OpKind::Rotation => merge(&mut axes, op.axis, group3d::angle_order(op.angle, order)),
            OpKind::Mirror => {
                if !planes.iter().any(|d| d.dot(op.axis).abs() > 1.0 - 1e-6) {
                    planes.push(op.axis);
                }
            }
            OpKind::Inversion => inversion = true,
            OpKind::Rotoreflection => {
                // S_n with rotation part 2π/n·j: the axis's S_n is the smallest angle's.
                let nf = (TAU / op.angle).round() as usize;
                let exact = (TAU / nf as f64 - op.angle).abs() < 1e-6;
                if exact && nf >= 3 {
                    merge(&mut rotos, op.axis, nf);
                }
            }
        }
    }
    axes.sort_by(|a, b| b.1.cmp(&a.1).then(cmp_dir(a.0, b.0)));
    rotos.sort_by(|a, b| b.1.cmp(&a.1).then(cmp_dir(a.0, b.0)));
    planes.sort_by(|a, b| cmp_dir(*a, *b));
    let cap = opts.max_listed_operations;
    let arr = |v: DVec3| canonical(v).to_array();
    Exact3dResult {
        algorithm,
        group: Group3dName {
            name,
            order: Some(order),
        },
        center: point,
        axes_total: axes.len(),
        axes: axes
            .iter()
            .take(cap)
            .map(|&(d, f)| RotationAxis {
                direction: arr(d),
                point,
                fold: Some(f),
            })
            .collect(),
        mirror_planes_total: planes.len(),
        mirror_planes: planes
            .iter()
            .take(cap)
            .map(|&d| MirrorPlane {
                normal: arr(d),
                point,
            })
            .collect(),
        inversion,
        rotoreflections_total: rotos.len(),
        rotoreflections: rotos
            .iter()
            .take(cap)
            .map(|&(d, n)| RotoreflectionAxis {
                direction: arr(d),
                point,
                order: n,
            })
            .collect(),
        residual_bound: bound,
        tolerance,
        search,
        action: Some(Box::new(Action3d {
            local: ctx.local.clone(),
            group: g,
            gens,
        })),
    }
}

/// A fixed order of directions (lexicographic on the canonical sign).
fn cmp_dir(a: DVec3, b: DVec3) -> std::cmp::Ordering {
    let (a, b) = (canonical(a), canonical(b));
    b.x.total_cmp(&a.x)
        .then(b.y.total_cmp(&a.y))
        .then(b.z.total_cmp(&a.z))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn points(name: &str) -> String {
        let p: Vec<DVec3> = match name {
            "tetra" => vec![
                DVec3::new(1.0, 1.0, 1.0),
                DVec3::new(1.0, -1.0, -1.0),
                DVec3::new(-1.0, 1.0, -1.0),
                DVec3::new(-1.0, -1.0, 1.0),
            ],
            "cube" => (0..8)
                .map(|i| DVec3::new((i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64))
                .collect(),
            "box" => (0..8)
                .map(|i| {
                    DVec3::new(
                        (i & 1) as f64,
                        ((i >> 1) & 1) as f64 * 2.0,
                        ((i >> 2) & 1) as f64 * 3.0,
                    )
                })
                .collect(),
            "pentagon" => (0..5)
                .map(|i| {
                    DVec3::new(
                        (TAU * i as f64 / 5.0).cos(),
                        (TAU * i as f64 / 5.0).sin(),
                        0.0,
                    )
                })
                .collect(),
            "antiprism" => (0..8)
                .map(|i| {
                    let a = PI * i as f64 / 4.0;
                    DVec3::new(a.cos(), a.sin(), if i % 2 == 0 { 0.5 } else { -0.5 })
                })
                .collect(),
            "line" => vec![DVec3::ZERO, DVec3::X, DVec3::X * 3.0],
            "pair" => vec![DVec3::ZERO, DVec3::ONE],
            _ => unreachable!(),
        };
        let q = rotation(DVec3::new(0.2, 0.9, -0.4).normalize(), 0.77);
        let pts: Vec<DVec3> = p
            .iter()
            .map(|&x| q * x * 3.0 + DVec3::new(5.0, -2.0, 1.0))
            .collect();
        detect_points_3d(&pts, &ExactOptions::default())
            .unwrap()
            .group
            .name
    }

    #[test]
    fn small_point_sets() {
        assert_eq!(points("tetra"), "Td");
        assert_eq!(points("cube"), "Oh");
        assert_eq!(points("box"), "D2h");
        assert_eq!(points("pentagon"), "D5h");
        assert_eq!(points("antiprism"), "D4d");
        assert_eq!(points("line"), "C∞v");
        assert_eq!(points("pair"), "D∞h");
    }

    #[test]
    fn c2h_from_a_planar_class() {
        // Each orbit of C2h is a rectangle through the centre: the class group (D2h) is
        // fitted, so its inversion and mirrors must be made exact before their lines are
        // used (a fitted inversion has no axis).
        let sh = DMat3::from_diagonal(DVec3::new(1.0, 1.0, -1.0));
        let c2 = rotation(DVec3::Z, PI);
        let els = [DMat3::IDENTITY, c2, sh, sh * c2];
        let seeds = [
            DVec3::new(0.3, 0.5, 0.7),
            DVec3::new(-0.6, 0.2, 0.35),
            DVec3::new(0.1, -0.8, 0.4),
        ];
        let pts: Vec<DVec3> = seeds
            .iter()
            .flat_map(|s| els.iter().map(move |e| *e * *s))
            .collect();
        for (i, q) in [
            DMat3::IDENTITY,
            rotation(DVec3::new(0.2, 0.9, -0.4).normalize(), 0.77),
        ]
        .iter()
        .enumerate()
        {
            let p: Vec<DVec3> = pts.iter().map(|x| *q * *x).collect();
            let r = detect_points_3d(&p, &ExactOptions::default()).unwrap();
            assert_eq!(r.group.name, "C2h", "{i} {:?}", r.search);
        }
    }

    #[test]
    fn large_inputs_give_the_same_result_on_any_thread_count() {
        // I_h: 600 generic orbits (72 000 points, beyond the parallel threshold).
        let p = (1.0 + 5f64.sqrt()) / 2.0;
        let gens = [
            rotation(DVec3::new(0.0, 1.0, p).normalize(), TAU / 5.0),
            rotation(DVec3::Z, PI),
            -DMat3::IDENTITY,
        ];
        let mut els = vec![DMat3::IDENTITY];
        let mut i = 0;
        while i < els.len() {
            for g in gens {
                let m = g * els[i];
                if !els.iter().any(|e| axes3d::close(*e, m, 1e-9)) {
                    els.push(m);
                }
            }
            i += 1;
        }
        assert_eq!(els.len(), 120);
        let mut rng = crate::splitmix::SplitMix64(8);
        let mut pts = Vec::new();
        for _ in 0..600 {
            let s = DVec3::new(
                rng.range(-1.0, 1.0),
                rng.range(-1.0, 1.0),
                rng.range(-1.0, 1.0),
            );
            pts.extend(els.iter().map(|e| *e * s));
        }
        let run = |threads: usize| {
            let f = || detect_points_3d(&pts, &ExactOptions::default()).unwrap();
            #[cfg(feature = "parallel")]
            {
                rayon::ThreadPoolBuilder::new()
                    .num_threads(threads)
                    .build()
                    .unwrap()
                    .install(f)
            }
            #[cfg(not(feature = "parallel"))]
            {
                let _ = threads;
                f()
            }
        };
        let (one, two) = (run(1), run(2));
        assert_eq!(one, two);
        assert_eq!(one.group.name, "Ih");
    }

    #[test]
    fn odd_point_sets_do_not_panic() {
        // Duplicates, collinear and coplanar subsets, tiny sets, a point at the centre: any
        // answer is verified (residual within the tolerance), none panics.
        let mut rng = crate::splitmix::SplitMix64(99);
        for case in 0..400 {
            let n = 2 + rng.below(9);
            let mut pts: Vec<DVec3> = (0..n)
                .map(|_| {
                    let q = |r: &mut crate::splitmix::SplitMix64| {
                        (r.range(-2.0, 2.0) * 2.0).round() / 2.0
                    };
                    DVec3::new(
                        q(&mut rng),
                        q(&mut rng),
                        if case % 4 == 0 { 0.0 } else { q(&mut rng) },
                    )
                })
                .collect();
            if case % 5 == 0 {
                pts.push(pts[0]);
            }
            if case % 7 == 0 {
                let c = pts.iter().copied().sum::<DVec3>() / pts.len() as f64;
                pts.push(c);
            }
            match detect_points_3d(&pts, &ExactOptions::default()) {
                Ok(r) => {
                    assert!(r.residual_bound <= r.tolerance.abs, "case {case}");
                    for e in r.elements() {
                        assert!(
                            e.max_residual <= r.tolerance.abs * (1.0 + 1e-9),
                            "case {case}: {e:?}"
                        );
                    }
                }
                Err(e) => assert!(
                    matches!(e, Error::Geometry(GeometryError::ZeroExtent)),
                    "{e}"
                ),
            }
        }
    }

    #[test]
    fn bad_points_are_typed_errors() {
        let o = ExactOptions::default();
        assert!(matches!(
            detect_points_3d(&[DVec3::ONE], &o),
            Err(Error::Geometry(GeometryError::TooFewVertices {
                count: 1,
                ..
            }))
        ));
        assert!(matches!(
            detect_points_3d(&[], &o),
            Err(Error::Geometry(GeometryError::Empty))
        ));
        assert!(matches!(
            detect_points_3d(&[DVec3::ONE, DVec3::NAN], &o),
            Err(Error::Geometry(GeometryError::NonFinite { vertex: 1, .. }))
        ));
        assert!(matches!(
            detect_points_3d(&[DVec3::ONE, DVec3::ONE], &o),
            Err(Error::Geometry(GeometryError::ZeroExtent))
        ));
    }
}
