//! Exact symmetry detection (Wolter, Woo and Volz, 1985): KMP cyclic matching for polygons,
//! planar point sets and 3D axial symmetry, with a round-off tolerance and geometric
//! verification of everything reported.
//!
//! | entry point | input | algorithm |
//! |---|---|---|
//! | [`detect_shape`] | a [`Shape`]: one closed ring → [`polygon`] (Algorithm 1); several rings or polylines → [`multiring`] | KMP on (edge length, turning angle) |
//! | [`detect_points_2d`] | planar points | [`points2d`] (Algorithm 2a): rings of equal radius, KMP per ring |
//! | [`detect_axial_3d`] | 3D points + an axis | [`axial3d`] (Algorithm 2b): cycles of equal (r, z) |
//! | [`certify_mirror`] | a shape + a line | checks one given mirror (for other engines) |
//!
//! The result, [`ExactResult`], names the group (`C5`, `D5`; `C5v` for 3D axial groups with
//! mirror planes), its centre, and the operations with their vertex permutations.
//!
//! # Tolerance
//! Real coordinates never match exactly, so symbols are compared with a tolerance:
//! - lengths relative to the radius `R` of the minimum enclosing circle of all vertices:
//!   `tol = eps · R` ([`ExactOptions::eps`], default `1e-3`). That finds the symmetry of shapes
//!   written with 6 significant digits (round-off ≤ 5·10⁻⁶ of a coordinate, so up to ~50 R away
//!   from the origin) and rejects a perturbation of 1 % of `R`;
//! - angles absolutely: [`ExactOptions::angle_tol_deg`] (default 0.01°) plus what a
//!   displacement of `tol` can do to an angle (e.g. `2·asin(2·tol/ℓ_min)` for a turning angle
//!   between edges of length ≥ `ℓ_min`).
//!
//! The tolerant comparison is not transitive, so it is only used to *propose* candidates:
//! real symbols are first mapped to integer labels by single linkage (values within the
//! tolerance always share a label, so no symmetry that holds within `tol` is missed), KMP runs
//! on the labels, and every candidate group is **verified geometrically**: each operation
//! must map every vertex within `tol` of its claimed image, and the permutations must form a
//! group action. The verification covers *all* operations in O(n) (see [`group`]), so a
//! false symmetry is never reported, whatever the labels said. A 3D tolerance uses the
//! largest distance of a point from the centroid as `R`.
//!
//! # Complexity
//! Labelling hashes the symbols into tolerance-wide buckets and sorts only the distinct
//! buckets (O(n) expected for a symmetric shape, O(n log n) at worst); matching and
//! verification are O(n), and no transcendental function is evaluated per vertex of a
//! polygon (turning angles enter through a pseudo-angle). The search tries the divisors of
//! the candidate order from the largest down, so it is O(n·τ(K)) in the worst case (τ =
//! number of divisors), O(n) when the first candidate holds. Point sets sort each ring by
//! angle: O(n log n).
//!
//! With the `parallel` feature (default; off in the wasm build), the per-vertex passes of
//! large inputs (the input check, centring, the enclosing circle, a polygon's encoding and
//! period test, and the verification of shift orbits) run on rayon's pool. They are cut
//! into fixed chunks whatever the thread count and combined in chunk order, so results are
//! bit-identical on one thread, on many, and without the feature.
//!
//! The result keeps the verified group (generator permutations and points), and builds an
//! operation's permutation and exact residual only when asked ([`ExactResult::operations`],
//! [`ExactResult::operation`], or serialising the report), so detecting a D₁₀₀₀₀₀₀ does not
//! build two million permutations.
//!
//! # Examples
//! ```
//! use glam::DVec2;
//! use symcore::exact::{detect_shape, ExactOptions};
//! use symcore::Shape;
//! let pentagon: Vec<DVec2> = (0..5)
//!     .map(|i| DVec2::from_angle(i as f64 * std::f64::consts::TAU / 5.0) * 2.0 + DVec2::new(3.0, 1.0))
//!     .collect();
//! let r = detect_shape(&Shape::polygon(pentagon), &ExactOptions::default()).unwrap();
//! assert_eq!((r.group.name.as_str(), r.group.order), ("D5", 10));
//! assert_eq!(r.operations().len(), 9); // 4 rotations + 5 mirrors (the identity is not listed)
//! assert_eq!(r.operations()[0].permutation, vec![1, 2, 3, 4, 0]); // built on demand
//! assert!((r.center[0] - 3.0).abs() < 1e-12);
//! ```

mod axes3d;
pub mod axial3d;
pub mod group;
mod group3d;
pub mod kmp;
pub mod labels;
pub mod multiring;
mod par;
pub mod points2d;
pub mod polygon;
mod ring_twist;
mod surface;

mod certify;
mod detect3d;
pub use certify::{MirrorCertificate, certify_mirror};
pub use detect3d::{
    Algorithm3d, Element3d, Exact3dResult, Group3dName, MirrorPlane, RotationAxis,
    RotoreflectionAxis, Search3d, detect_points_3d, detect_polyhedron,
};

use crate::error::{Error, GeometryError, OptionError};
use crate::geometry::min_enclosing_circle;

use crate::shape::Shape;
use glam::{DVec2, DVec3};
pub use group::Element;
use group::Found;
use group::Powers;
use serde::Serialize;
use std::f64::consts::PI;

/// Options of the exact detector.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct ExactOptions {
    /// Length tolerance relative to the minimum-enclosing-circle radius, in `(0, 1)`.
    /// Default `1e-3`.
    pub eps: f64,
    /// Absolute angle tolerance floor in degrees, in `[0, 180)`. Default `0.01`.
    pub angle_tol_deg: f64,
    /// List at most this many operations (the group is verified whole anyway; any operation
    /// can still be built with [`ExactResult::operation`]). The generators — the rotation by
    /// 360°/k and one mirror — are always listed. Default 64.
    pub max_listed_operations: usize,
    /// List operations only while their permutations hold at most this many entries in
    /// total (a regular million-gon has two million operations of a million entries each);
    /// the generators are listed regardless. Default `4_000_000`.
    pub max_permutation_entries: usize,
}

impl Default for ExactOptions {
    fn default() -> Self {
        Self {
            eps: 1e-3,
            angle_tol_deg: 0.01,
            max_listed_operations: 64,
            max_permutation_entries: 4_000_000,
        }
    }
}

impl ExactOptions {
    /// The defaults with another `eps`.
    pub fn with_eps(eps: f64) -> Self {
        Self {
            eps,
            ..Self::default()
        }
    }

    /// Rejects absurd values, naming the option.
    ///
    /// # Errors
    /// [`OptionError`] for `eps` NaN, ≤ 0 or ≥ 1, or `angle_tol_deg` NaN, < 0 or ≥ 180.
    pub fn validate(&self) -> Result<(), OptionError> {
        if !(self.eps > 0.0 && self.eps < 1.0) {
            return Err(OptionError::new(
                "eps",
                self.eps,
                "must be a number in (0, 1) (relative to the enclosing-circle radius)",
            ));
        }
        if !(self.angle_tol_deg >= 0.0 && self.angle_tol_deg < 180.0) {
            return Err(OptionError::new(
                "angle_tol_deg",
                self.angle_tol_deg,
                "must be a number of degrees in [0, 180)",
            ));
        }
        Ok(())
    }
}

/// The symmetry group's name and order.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct GroupName {
    /// `C1`, `C2`, …, `D1`, `D2`, … (planar); `Ck` / `Ckv` for 3D axial groups.
    pub name: String,
    /// Number of elements, identity included.
    pub order: usize,
}

/// Kind of an operation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum OperationKind {
    /// A rotation about the centre (2D) or the axis (3D).
    Rotation,
    /// A mirror line (2D) or a mirror plane containing the axis (3D).
    Reflection,
}

/// One symmetry operation (never the identity).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Operation {
    /// Rotation or reflection.
    #[serde(rename = "type")]
    pub kind: OperationKind,
    /// Rotation angle counter-clockwise in `(0, 360)`; for a reflection, the angle of the
    /// mirror line in `[0, 180)` (2D: from the x axis; 3D: from the frame's `e1`, see
    /// [`axial3d::frame`]).
    pub angle_deg: f64,
    /// A point on the rotation axis / mirror (the centre).
    pub point: Vec<f64>,
    /// Direction: the rotation axis (`[0, 0, 1]` in 2D) or the mirror line's direction
    /// (3D mirror planes: the axis direction; see `normal`).
    pub direction: Vec<f64>,
    /// Normal of a 3D mirror plane.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub normal: Option<Vec<f64>>,
    /// `permutation[i]` = the index of the vertex (point) that vertex `i` maps to, in the
    /// global numbering of [`crate::shape`].
    pub permutation: Vec<usize>,
    /// `max_i |g(p_i) − p_permutation[i]|`, in input units.
    pub max_residual: f64,
}

/// The tolerance that was used.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ToleranceUsed {
    /// Relative length tolerance.
    pub eps: f64,
    /// The radius `R` it is relative to.
    pub radius: f64,
    /// Absolute length tolerance `eps · R`.
    pub abs: f64,
    /// Absolute angle tolerance floor.
    pub angle_deg: f64,
}

/// Which algorithm produced the result.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Algorithm {
    /// Algorithm 1 on a single closed ring.
    Polygon,
    /// Point-set search on all vertices of a multi-ring shape, with edge preservation.
    MultiRing,
    /// Algorithm 2a.
    Points2d,
    /// Algorithm 2b.
    Axial3d,
}

/// The result of exact detection.
///
/// The group is kept whole (its generators' vertex permutations and the points), so any of
/// its operations can be built on demand ([`ExactResult::operation`]); the
/// [`listed`](ExactResult::listed) ones are what [`ExactResult::operations`] and the JSON
/// report give. Building an operation is O(n) (its permutation and exact residual), so
/// detection itself stays O(n) however large the group.
#[derive(Clone, PartialEq)]
pub struct ExactResult {
    /// Which algorithm ran.
    pub algorithm: Algorithm,
    /// Name and order of the symmetry group.
    pub group: GroupName,
    /// Order of the rotation subgroup.
    pub rotation_order: usize,
    /// Number of mirrors (lines in 2D, planes containing the axis in 3D).
    pub mirror_count: usize,
    /// Centre of symmetry (2D: the vertex mean, on every axis); 3D: the given axis point.
    pub center: Vec<f64>,
    /// 3D only: the unit axis direction.
    pub axis_direction: Option<Vec<f64>>,
    /// The listed operations, rotations by angle, then reflections by angle. The generators
    /// (the rotation by 360°/k and one mirror) are always listed; the others while
    /// [`ExactOptions::max_listed_operations`] and
    /// [`ExactOptions::max_permutation_entries`] allow.
    pub listed: Vec<Element>,
    /// Number of non-identity operations of the group (`order − 1`).
    pub operations_total: usize,
    /// Bound on the residual of *every* operation of the group, from the verification.
    pub residual_bound: f64,
    /// The tolerance used.
    pub tolerance: ToleranceUsed,
    /// Boxed: the result stays small to move around.
    action: Box<Action>,
}

/// What builds operations on demand: the verified group acting on the local points.
#[derive(Clone, PartialEq)]
struct Action {
    local: Vec<DVec3>,
    cand: group::Candidate,
    frame: Frame,
}

impl std::fmt::Debug for ExactResult {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ExactResult")
            .field("algorithm", &self.algorithm)
            .field("group", &self.group)
            .field("center", &self.center)
            .field("axis_direction", &self.axis_direction)
            .field("listed", &self.listed)
            .field("residual_bound", &self.residual_bound)
            .field("tolerance", &self.tolerance)
            .finish_non_exhaustive()
    }
}

impl ExactResult {
    /// The listed operations ([`ExactResult::listed`]), each with its vertex permutation and
    /// exact residual. O(n) per operation.
    pub fn operations(&self) -> Vec<Operation> {
        let powers = Powers::new(&self.action.cand.perm_r);
        self.listed
            .iter()
            .map(|&e| self.build_operation(e, &powers))
            .collect()
    }

    /// Any operation of the group: `r^m` (`reflect: false`, `m` in `1..rotation_order`,
    /// the rotation by `m·360°/k`) or the mirror `r^m ∘ s` (`reflect: true`, `m` in
    /// `0..rotation_order`, axis angle `ψ + m·180°/k`). `None` for the identity or an
    /// element the group does not have. O(n).
    pub fn operation(&self, e: Element) -> Option<Operation> {
        let k = self.rotation_order.max(1);
        let valid = if e.reflect {
            self.mirror_count > 0 && e.m < k
        } else {
            e.m >= 1 && e.m < k
        };
        valid.then(|| self.build_operation(e, &Powers::new(&self.action.cand.perm_r)))
    }

    /// Axis angle in `[0, 180)` degrees of the mirror `r^m ∘ s` (`m` in `0..rotation_order`;
    /// the mirrors are `180°/k` apart), without building the operation. `None` without
    /// mirrors.
    pub fn mirror_angle_deg(&self, m: usize) -> Option<f64> {
        (self.mirror_count > 0 && m < self.rotation_order.max(1))
            .then(|| mirror_angle_deg(&self.action.cand, m))
    }

    /// Largest exact residual among the listed operations (0 when none is listed). O(n)
    /// per listed operation.
    pub fn max_residual(&self) -> f64 {
        self.operations()
            .iter()
            .map(|o| o.max_residual)
            .fold(0.0, f64::max)
    }

    fn build_operation(&self, e: Element, powers: &Powers) -> Operation {
        let Action { local, cand, frame } = &*self.action;
        let perm = group::element_perm(cand, powers, e);
        let max_residual = group::residual(local, &perm, group::element_map(cand, e));
        let (kind, angle_deg, direction, normal) = if e.reflect {
            let angle_deg = mirror_angle_deg(cand, e.m);
            let a = angle_deg.to_radians();
            let d = frame.e1 * a.cos() + frame.e2 * a.sin();
            if frame.planar {
                (OperationKind::Reflection, angle_deg, frame.vec(d), None)
            } else {
                let nrm = frame.e3.cross(d);
                let (axis, nrm) = (frame.vec(frame.e3), frame.vec(nrm));
                (OperationKind::Reflection, angle_deg, axis, Some(nrm))
            }
        } else {
            let angle_deg = 360.0 * e.m as f64 / cand.k.max(1) as f64;
            let axis = if frame.planar {
                vec![0.0, 0.0, 1.0]
            } else {
                frame.vec(frame.e3)
            };
            (OperationKind::Rotation, angle_deg, axis, None)
        };
        Operation {
            kind,
            angle_deg,
            point: self.center.clone(),
            direction,
            normal,
            permutation: perm,
            max_residual,
        }
    }
}

/// The JSON shape of the report: the fields above with `operations` (the listed ones,
/// built now) and their `max_residual`.
impl Serialize for ExactResult {
    fn serialize<S: serde::Serializer>(&self, ser: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let ops = self.operations();
        let max_residual = ops.iter().map(|o| o.max_residual).fold(0.0, f64::max);
        let mut st = ser.serialize_struct("ExactResult", 11)?;
        st.serialize_field("algorithm", &self.algorithm)?;
        st.serialize_field("group", &self.group)?;
        st.serialize_field("rotation_order", &self.rotation_order)?;
        st.serialize_field("mirror_count", &self.mirror_count)?;
        st.serialize_field("center", &self.center)?;
        match &self.axis_direction {
            Some(a) => st.serialize_field("axis_direction", a)?,
            None => st.skip_field("axis_direction")?,
        }
        st.serialize_field("operations", &ops)?;
        st.serialize_field("operations_total", &self.operations_total)?;
        st.serialize_field("max_residual", &max_residual)?;
        st.serialize_field("residual_bound", &self.residual_bound)?;
        st.serialize_field("tolerance", &self.tolerance)?;
        st.end()
    }
}

/// Axis angle in `[0, 180)` degrees of the mirror `r^m ∘ s`.
fn mirror_angle_deg(cand: &group::Candidate, m: usize) -> f64 {
    let psi = cand.mirror.as_ref().map_or(0.0, |mi| mi.angle);
    norm_deg(
        (psi + PI * m as f64 / cand.k.max(1) as f64).to_degrees(),
        180.0,
    )
}

/// Vertices of a shape checked as [`crate::validate::validate`] would (same errors), without
/// copying the shape: finite, not too large, enough distinct vertices per ring, non-zero
/// extent. Returns the vertex mean.
fn check_shape(shape: &Shape) -> Result<(DVec2, Extremes), Error> {
    if shape.rings.is_empty() {
        return Err(GeometryError::Empty.into());
    }
    let (mut lo, mut hi) = (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY));
    let (mut sum, mut count) = (DVec2::ZERO, 0usize);
    let mut ext = Extremes::new();
    for (r, ring) in shape.rings.iter().enumerate() {
        let pts = &ring.points;
        // Fixed chunks, combined in order (see `par`): the same sum on any thread count.
        let parts = par::map_chunks(pts.len(), |range| {
            let mut part = RingScan::new();
            let mut last = range.start.checked_sub(1).map(|j| pts[j]);
            for (j, &p) in range.clone().zip(&pts[range]) {
                if !p.is_finite() {
                    part.error = Some(GeometryError::NonFinite { ring: r, vertex: j });
                    break;
                }
                let m = p.abs().max_element();
                if m > crate::validate::MAX_COORDINATE {
                    part.error = Some(GeometryError::TooLarge {
                        ring: r,
                        vertex: j,
                        value: m,
                        limit: crate::validate::MAX_COORDINATE,
                    });
                    break;
                }
                if last != Some(p) {
                    part.distinct += 1;
                }
                last = Some(p);
                part.lo = part.lo.min(p);
                part.hi = part.hi.max(p);
                part.sum += p;
                part.ext.note(count + j, p);
            }
            part
        });
        let mut distinct = 0usize;
        for part in parts {
            if let Some(e) = part.error {
                return Err(e.into());
            }
            distinct += part.distinct;
            lo = lo.min(part.lo);
            hi = hi.max(part.hi);
            sum += part.sum;
            ext.merge(&part.ext);
        }
        count += pts.len();
        // validate drops a closing vertex equal to the first (repeats already merged).
        if ring.closed && distinct > 1 && pts.first() == pts.last() {
            distinct -= 1;
        }
        let (min, what) = if ring.closed {
            (3, "closed ring")
        } else {
            (2, "polyline")
        };
        if distinct < min {
            return Err(GeometryError::TooFewVertices {
                ring: r,
                count: distinct,
                min,
                what,
            }
            .into());
        }
    }
    if hi - lo == DVec2::ZERO {
        return Err(GeometryError::ZeroExtent.into());
    }
    Ok((sum / count as f64, ext))
}

/// What [`check_shape`] gathers from one chunk of a ring.
struct RingScan {
    error: Option<GeometryError>,
    distinct: usize,
    lo: DVec2,
    hi: DVec2,
    sum: DVec2,
    ext: Extremes,
}

impl RingScan {
    fn new() -> Self {
        RingScan {
            error: None,
            distinct: 0,
            lo: DVec2::splat(f64::INFINITY),
            hi: DVec2::splat(f64::NEG_INFINITY),
            sum: DVec2::ZERO,
            ext: Extremes::new(),
        }
    }
}

/// Directions along which [`planar_setup`] records the extreme points.
const EXTREME_DIRS: [DVec2; 4] = [
    DVec2::X,
    DVec2::Y,
    DVec2::new(1.0, 1.0),
    DVec2::new(1.0, -1.0),
];

/// The indices of the extreme points along [`EXTREME_DIRS`] (both ways), gathered in a pass
/// that reads the points anyway (the input check), so that centring them is a plain copy.
/// Extreme in the input's coordinates is extreme after centring too (up to round-off, which
/// only changes the starting sample of [`enclosing_radius`], not its result).
#[derive(Clone, Copy)]
struct Extremes([(f64, usize, f64, usize); 4]);

impl Extremes {
    fn new() -> Self {
        Extremes([(f64::INFINITY, 0, f64::NEG_INFINITY, 0); 4])
    }

    fn note(&mut self, i: usize, p: DVec2) {
        for (e, d) in self.0.iter_mut().zip(&EXTREME_DIRS) {
            let v = p.dot(*d);
            if v < e.0 {
                (e.0, e.1) = (v, i);
            }
            if v > e.2 {
                (e.2, e.3) = (v, i);
            }
        }
    }

    /// Merges the extremes of later points (ties keep the earlier point, as [`Self::note`]).
    fn merge(&mut self, later: &Extremes) {
        for (e, l) in self.0.iter_mut().zip(&later.0) {
            if l.0 < e.0 {
                (e.0, e.1) = (l.0, l.1);
            }
            if l.2 > e.2 {
                (e.2, e.3) = (l.2, l.3);
            }
        }
    }

    fn indices(&self) -> impl Iterator<Item = usize> + '_ {
        self.0.iter().flat_map(|e| [e.1, e.3])
    }
}

/// Radius of the minimum enclosing circle, by guess and check: the circle of a few extreme
/// points (`sample`), grown by the points found outside it, until it contains every point
/// (then it is the minimum enclosing circle of the whole set: no smaller circle contains
/// its subset). A few O(n) passes instead of a shuffle of all points; falls back to
/// [`min_enclosing_circle`] of everything if the guesses do not settle.
fn enclosing_radius(local: &[DVec3], mut sample: Vec<DVec2>) -> f64 {
    let all = || local.iter().map(|p| p.truncate()).collect::<Vec<DVec2>>();
    if local.len() <= 64 {
        return min_enclosing_circle(&all()).map_or(0.0, |c| c.radius);
    }
    for _ in 0..32 {
        let Some(c) = min_enclosing_circle(&sample) else {
            break;
        };
        // The same containment slack as `min_enclosing_circle`.
        let lim = c.radius * (1.0 + 1e-12) + 1e-300;
        let lim2 = lim * lim;
        // Per chunk: the first 16 points outside, how many, and the farthest (the first of
        // equals), merged in order, as one pass in order would find them.
        let parts = par::map_chunks(local.len(), |range| {
            let mut far = (lim2, None);
            let (mut first, mut outside) = (Vec::new(), 0usize);
            for p in &local[range] {
                let p = p.truncate();
                let d2 = p.distance_squared(c.center);
                if d2 > lim2 && p.distance(c.center) > lim {
                    if outside < 16 {
                        first.push(p);
                    }
                    outside += 1;
                    if d2 > far.0 {
                        far = (d2, Some(p));
                    }
                }
            }
            (far, first, outside)
        });
        let mut far = (lim2, None);
        let mut outside = 0usize;
        for (f, first, count) in parts {
            sample.extend(first.into_iter().take(16usize.saturating_sub(outside)));
            outside += count;
            if f.1.is_some() && f.0 > far.0 {
                far = f;
            }
        }
        match far.1 {
            None if outside == 0 => return c.radius,
            Some(p) => sample.push(p),
            None => {}
        }
    }
    min_enclosing_circle(&all()).map_or(0.0, |c| c.radius)
}

/// Checks finiteness and size of every point, in input order.
fn check_points<'a>(
    points: impl Iterator<Item = &'a [f64]>,
    min: usize,
    what: &'static str,
) -> Result<usize, Error> {
    let mut count = 0;
    for (i, p) in points.enumerate() {
        if p.iter().any(|v| !v.is_finite()) {
            return Err(GeometryError::NonFinite { ring: 0, vertex: i }.into());
        }
        let m = p.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        if m > crate::validate::MAX_COORDINATE {
            return Err(GeometryError::TooLarge {
                ring: 0,
                vertex: i,
                value: m,
                limit: crate::validate::MAX_COORDINATE,
            }
            .into());
        }
        count += 1;
    }
    if count == 0 {
        return Err(GeometryError::Empty.into());
    }
    if count < min {
        return Err(GeometryError::TooFewVertices {
            ring: 0,
            count,
            min,
            what,
        }
        .into());
    }
    Ok(count)
}

/// Where the local frame sits in the world.
#[derive(Clone, Debug, PartialEq)]
struct Frame {
    origin: DVec3,
    e1: DVec3,
    e2: DVec3,
    e3: DVec3,
    planar: bool,
}

impl Frame {
    fn vec(&self, v: DVec3) -> Vec<f64> {
        if self.planar {
            vec![v.x, v.y]
        } else {
            vec![v.x, v.y, v.z]
        }
    }
}

/// Normalises an angle in degrees into `[0, period)`, snapping round-off at the top to 0.
fn norm_deg(a: f64, period: f64) -> f64 {
    let r = a.rem_euclid(period);
    if period - r < 1e-9 { 0.0 } else { r }
}

fn build_result(
    algorithm: Algorithm,
    local: Vec<DVec3>,
    found: Found,
    frame: Frame,
    tolerance: ToleranceUsed,
    opts: &ExactOptions,
) -> ExactResult {
    let Found { cand, bound } = found;
    let k = cand.k.max(1);
    let mirrors = if cand.mirror.is_some() { k } else { 0 };
    let order = k + mirrors;
    let name = match (algorithm, mirrors > 0) {
        (Algorithm::Axial3d, true) => format!("C{k}v"),
        (Algorithm::Axial3d, false) => format!("C{k}"),
        (_, true) => format!("D{k}"),
        (_, false) => format!("C{k}"),
    };
    let listed = listing(&cand, local.len(), opts);
    let center = frame.vec(frame.origin);
    ExactResult {
        algorithm,
        group: GroupName { name, order },
        rotation_order: k,
        mirror_count: mirrors,
        center,
        axis_direction: (!frame.planar).then(|| frame.vec(frame.e3)),
        listed,
        operations_total: order - 1,
        residual_bound: bound,
        tolerance,
        action: Box::new(Action { local, cand, frame }),
    }
}

/// Which operations are listed: the generators, then the others in canonical order
/// (rotations by angle, then mirrors by axis angle) up to the budget; sorted canonically.
/// O(budget), whatever the order of the group.
fn listing(cand: &group::Candidate, n: usize, opts: &ExactOptions) -> Vec<Element> {
    let k = cand.k.max(1);
    let has_mirror = cand.mirror.is_some();
    let order = if has_mirror { 2 * k } else { k };
    let mut listed: Vec<Element> = Vec::new();
    if k > 1 {
        listed.push(Element {
            m: 1,
            reflect: false,
        });
    }
    if has_mirror {
        listed.push(Element {
            m: 0,
            reflect: true,
        });
    }
    let budget = opts
        .max_listed_operations
        .min(opts.max_permutation_entries / n.max(1))
        .min(order - 1)
        .max(listed.len());
    // Mirrors by increasing axis angle ψ + 180°·m/k (mod 180°): from the first m past the
    // wrap.
    let psi = cand.mirror.as_ref().map_or(0.0, |m| m.angle).rem_euclid(PI);
    let wrap = (((PI - psi) * k as f64 / PI).ceil().max(0.0) as usize).min(k);
    let rotations = (2..k).map(|m| Element { m, reflect: false });
    let reflections = (0..if has_mirror { k } else { 0 }).map(|t| Element {
        m: (wrap + t) % k,
        reflect: true,
    });
    for e in rotations.chain(reflections) {
        if listed.len() >= budget {
            break;
        }
        if !listed.contains(&e) {
            listed.push(e);
        }
    }
    let angle = |e: &Element| {
        if e.reflect {
            mirror_angle_deg(cand, e.m)
        } else {
            e.m as f64
        }
    };
    listed.sort_by(|a, b| {
        (a.reflect, angle(a))
            .partial_cmp(&(b.reflect, angle(b)))
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    listed
}

/// The centred points (z = 0), and the tolerance from their enclosing circle (started from
/// the extreme points `ext`).
fn planar_setup(
    points: &[DVec2],
    mean: DVec2,
    ext: &Extremes,
    opts: &ExactOptions,
) -> (Vec<DVec3>, ToleranceUsed) {
    let mut local = vec![DVec3::ZERO; points.len()];
    par::for_chunks_mut(&mut local, |start, part| {
        for (l, &p) in part.iter_mut().zip(&points[start..]) {
            *l = (p - mean).extend(0.0);
        }
    });
    let sample = ext.indices().map(|i| local[i].truncate()).collect();
    let radius = enclosing_radius(&local, sample);
    let tolerance = ToleranceUsed {
        eps: opts.eps,
        radius,
        abs: opts.eps * radius,
        angle_deg: opts.angle_tol_deg,
    };
    (local, tolerance)
}

fn planar_frame(mean: DVec2) -> Frame {
    Frame {
        origin: mean.extend(0.0),
        e1: DVec3::X,
        e2: DVec3::Y,
        e3: DVec3::Z,
        planar: true,
    }
}

/// The exact symmetry group of a shape: Algorithm 1 for a single closed ring, the
/// multi-ring search (rings mapped to rings, edges to edges) otherwise.
///
/// Vertices are numbered as in [`crate::shape`]; the shape is used as given (validate it
/// first to merge repeated vertices — a zero-length edge counts as a straight vertex).
///
/// # Errors
/// [`Error::Option`] for absurd options; [`Error::Geometry`] for no rings, non-finite or too
/// large coordinates, a closed ring with < 3 vertices or a polyline with < 2, or zero extent.
///
/// # Examples
/// ```
/// use glam::DVec2;
/// use symcore::exact::{detect_shape, ExactOptions};
/// use symcore::Shape;
/// let rect = Shape::polygon(vec![
///     DVec2::new(0.0, 0.0), DVec2::new(2.0, 0.0), DVec2::new(2.0, 1.0), DVec2::new(0.0, 1.0),
/// ]);
/// let r = detect_shape(&rect, &ExactOptions::default()).unwrap();
/// assert_eq!(r.group.name, "D2");
/// let para = Shape::polygon(vec![
///     DVec2::new(0.0, 0.0), DVec2::new(2.0, 0.0), DVec2::new(2.5, 1.0), DVec2::new(0.5, 1.0),
/// ]);
/// assert_eq!(detect_shape(&para, &ExactOptions::default()).unwrap().group.name, "C2");
/// ```
pub fn detect_shape(shape: &Shape, opts: &ExactOptions) -> Result<ExactResult, Error> {
    opts.validate()?;
    let (mean, ext) = check_shape(shape)?;
    let (local, tolerance) = match &shape.rings[..] {
        [ring] => planar_setup(&ring.points, mean, &ext, opts),
        _ => planar_setup(&shape.vertices().collect::<Vec<_>>(), mean, &ext, opts),
    };
    if tolerance.radius.is_nan() || tolerance.radius <= 0.0 {
        return Err(GeometryError::ZeroExtent.into());
    }
    let angle_tol = opts.angle_tol_deg.to_radians();
    let single = shape.rings.len() == 1 && shape.rings[0].closed;
    let (algorithm, found) = if single {
        let found = polygon::detect_ring(&local, tolerance.abs, angle_tol);
        // A ring of turning number 0 may have symmetries against its order (the bow-tie).
        match ring_twist::or_against_traversal(shape, &local, tolerance.abs, angle_tol, found) {
            (found, false) => (Algorithm::Polygon, found),
            (found, true) => (Algorithm::MultiRing, found),
        }
    } else {
        (
            Algorithm::MultiRing,
            multiring::detect(shape, &local, tolerance.abs, angle_tol),
        )
    };
    Ok(build_result(
        algorithm,
        local,
        found,
        planar_frame(mean),
        tolerance,
        opts,
    ))
}

/// The exact symmetry group of a planar point set (Algorithm 2a). Points are numbered in
/// input order.
///
/// # Errors
/// As [`detect_shape`]; fewer than 3 points → [`GeometryError::TooFewVertices`]; all points
/// equal → [`GeometryError::ZeroExtent`].
///
/// # Examples
/// ```
/// use glam::DVec2;
/// use symcore::exact::{detect_points_2d, ExactOptions};
/// // A square of 4 points plus its centre: D4.
/// let pts = [DVec2::X, DVec2::Y, -DVec2::X, -DVec2::Y, DVec2::ZERO];
/// let r = detect_points_2d(&pts, &ExactOptions::default()).unwrap();
/// assert_eq!(r.group.name, "D4");
/// assert!(r.operations().iter().all(|o| o.permutation[4] == 4));
/// ```
pub fn detect_points_2d(points: &[DVec2], opts: &ExactOptions) -> Result<ExactResult, Error> {
    opts.validate()?;
    check_points(points.iter().map(|p| p.as_ref().as_slice()), 3, "point set")?;
    let mut ext = Extremes::new();
    let mut sum = DVec2::ZERO;
    for (i, &p) in points.iter().enumerate() {
        sum += p;
        ext.note(i, p);
    }
    let mean = sum / points.len() as f64;
    let (local, tolerance) = planar_setup(points, mean, &ext, opts);
    if tolerance.radius.is_nan() || tolerance.radius <= 0.0 {
        return Err(GeometryError::ZeroExtent.into());
    }
    let rings = points2d::split_rings(&local, tolerance.abs, false);
    let found = points2d::search(
        &local,
        &rings,
        tolerance.abs,
        opts.angle_tol_deg.to_radians(),
        &|_| true,
    );
    Ok(build_result(
        Algorithm::Points2d,
        local,
        found,
        planar_frame(mean),
        tolerance,
        opts,
    ))
}

/// Rotational symmetry of 3D points about the axis through `axis_point` along `axis_dir`,
/// and the mirror planes containing it (Algorithm 2b). The group is named `Ck` (rotations
/// only) or `Ckv` (with `k` mirror planes).
///
/// # Errors
/// As [`detect_points_2d`]; a zero or non-finite axis → [`Error::Option`] naming `axis`.
///
/// # Examples
/// ```
/// use glam::DVec3;
/// use symcore::exact::{detect_axial_3d, ExactOptions};
/// // A triangle at z = 0 and a twisted triangle at z = 1 about the z axis: C3, no mirrors.
/// let mut pts = Vec::new();
/// for i in 0..3 {
///     let a = i as f64 * std::f64::consts::TAU / 3.0;
///     pts.push(DVec3::new(a.cos(), a.sin(), 0.0));
///     pts.push(DVec3::new((a + 0.3).cos(), (a + 0.3).sin(), 1.0));
/// }
/// let r = detect_axial_3d(&pts, DVec3::ZERO, DVec3::Z, &ExactOptions::default()).unwrap();
/// assert_eq!((r.group.name.as_str(), r.rotation_order, r.mirror_count), ("C3", 3, 0));
/// ```
pub fn detect_axial_3d(
    points: &[DVec3],
    axis_point: DVec3,
    axis_dir: DVec3,
    opts: &ExactOptions,
) -> Result<ExactResult, Error> {
    opts.validate()?;
    check_points(points.iter().map(|p| p.as_ref().as_slice()), 2, "point set")?;
    let bad_axis = |why: &str| {
        Error::from(OptionError::new(
            "axis",
            format!("{axis_point},{axis_dir}"),
            why.to_string(),
        ))
    };
    if !axis_point.is_finite() || !axis_dir.is_finite() {
        return Err(bad_axis("must be six finite numbers px,py,pz,dx,dy,dz"));
    }
    let (e1, e2, e3) =
        axial3d::frame(axis_dir).ok_or_else(|| bad_axis("direction must be non-zero"))?;
    let mean = points.iter().copied().sum::<DVec3>() / points.len() as f64;
    let radius = points.iter().map(|p| p.distance(mean)).fold(0.0, f64::max);
    if radius.is_nan() || radius <= 0.0 {
        return Err(GeometryError::ZeroExtent.into());
    }
    let local: Vec<DVec3> = points
        .iter()
        .map(|&p| {
            let v = p - axis_point;
            DVec3::new(v.dot(e1), v.dot(e2), v.dot(e3))
        })
        .collect();
    let tolerance = ToleranceUsed {
        eps: opts.eps,
        radius,
        abs: opts.eps * radius,
        angle_deg: opts.angle_tol_deg,
    };
    let found = axial3d::detect(&local, tolerance.abs, opts.angle_tol_deg.to_radians());
    let frame = Frame {
        origin: axis_point,
        e1,
        e2,
        e3,
        planar: false,
    };
    Ok(build_result(
        Algorithm::Axial3d,
        local,
        found,
        frame,
        tolerance,
        opts,
    ))
}

/// An axis `px, py, pz, dx, dy, dz` (as `--axis` spells it) as a point and a direction.
///
/// # Errors
/// [`Error::Option`] naming `axis` unless there are exactly six finite numbers with a
/// non-zero direction.
///
/// # Examples
/// ```
/// use glam::DVec3;
/// let (p, d) = symcore::exact::axis_from_slice(&[1.0, 2.0, 3.0, 0.0, 0.0, 2.0]).unwrap();
/// assert_eq!((p, d), (DVec3::new(1.0, 2.0, 3.0), DVec3::new(0.0, 0.0, 2.0)));
/// assert!(symcore::exact::axis_from_slice(&[0.0; 6]).is_err());
/// ```
pub fn axis_from_slice(values: &[f64]) -> Result<(DVec3, DVec3), Error> {
    let bad = |why: &str| {
        Error::from(OptionError::new(
            "axis",
            format!("{values:?}"),
            why.to_string(),
        ))
    };
    let [px, py, pz, dx, dy, dz] = values[..] else {
        return Err(bad("needs six numbers px,py,pz,dx,dy,dz"));
    };
    if values.iter().any(|v| !v.is_finite()) {
        return Err(bad("all six numbers must be finite"));
    }
    let d = DVec3::new(dx, dy, dz);
    if d.length_squared() == 0.0 {
        return Err(bad("the direction must be non-zero"));
    }
    Ok((DVec3::new(px, py, pz), d))
}

#[cfg(test)]
mod tests;
