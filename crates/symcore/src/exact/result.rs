//! The result of exact detection: the verified group, its listed operations (built on
//! demand) and its JSON form.

use super::group::{self, Element, Found, Generators, Powers};
use super::options::ExactOptions;
use glam::{DVec2, DVec3};
use serde::Serialize;
use std::f64::consts::PI;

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
    /// mirror line in `[0, 180)` (2D: from the x axis; 3D: from the axis frame's `e1`, see
    /// [`ExactResult::plane_point`]).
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
    /// global numbering of [`Shape`](crate::Shape).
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
///
/// # Examples
/// ```
/// use glam::DVec2;
/// use symcore::{ExactOptions, Shape, detect_exact_shape};
/// let pentagon: Vec<DVec2> = (0..5)
///     .map(|i| DVec2::from_angle(i as f64 * std::f64::consts::TAU / 5.0) * 2.0 + DVec2::new(3.0, 1.0))
///     .collect();
/// let r = detect_exact_shape(&Shape::polygon(pentagon), &ExactOptions::default()).unwrap();
/// assert_eq!((r.group.name.as_str(), r.group.order), ("D5", 10));
/// assert_eq!(r.operations().len(), 9); // 4 rotations + 5 mirrors (the identity is not listed)
/// assert_eq!(r.operations()[0].permutation, vec![1, 2, 3, 4, 0]); // built on demand
/// assert!((r.center[0] - 3.0).abs() < 1e-12);
/// ```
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
    cand: Generators,
    placement: Placement,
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

    /// A point in the plane the result's mirror angles are measured in: a planar result's own
    /// coordinates; for a 3D axial result, the coordinates in the axis frame (unit vectors
    /// `e1`, `e2` perpendicular to the axis, fixed by its direction alone; the axis point at
    /// the origin), which is how a picture shows 3D points seen along the axis.
    pub fn plane_point(&self, p: DVec3) -> DVec2 {
        let f = &self.action.placement;
        if f.planar {
            p.truncate()
        } else {
            let v = p - f.origin;
            DVec2::new(v.dot(f.e1), v.dot(f.e2))
        }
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
        let Action {
            local,
            cand,
            placement,
        } = &*self.action;
        let perm = group::element_perm(cand, powers, e);
        let max_residual = group::residual(local, &perm, group::element_map(cand, e));
        let (kind, angle_deg, direction, normal) = if e.reflect {
            let angle_deg = mirror_angle_deg(cand, e.m);
            let a = angle_deg.to_radians();
            let d = placement.e1 * a.cos() + placement.e2 * a.sin();
            if placement.planar {
                (OperationKind::Reflection, angle_deg, placement.vec(d), None)
            } else {
                let nrm = placement.e3.cross(d);
                let (axis, nrm) = (placement.vec(placement.e3), placement.vec(nrm));
                (OperationKind::Reflection, angle_deg, axis, Some(nrm))
            }
        } else {
            let angle_deg = 360.0 * e.m as f64 / cand.k.max(1) as f64;
            let axis = if placement.planar {
                vec![0.0, 0.0, 1.0]
            } else {
                placement.vec(placement.e3)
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
fn mirror_angle_deg(cand: &Generators, m: usize) -> f64 {
    let psi = cand.mirror.as_ref().map_or(0.0, |mi| mi.angle);
    norm_deg(
        (psi + PI * m as f64 / cand.k.max(1) as f64).to_degrees(),
        180.0,
    )
}

/// Where the local frame of the detection (centre or axis along z) sits in the world.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Placement {
    pub(super) origin: DVec3,
    pub(super) e1: DVec3,
    pub(super) e2: DVec3,
    pub(super) e3: DVec3,
    pub(super) planar: bool,
}

impl Placement {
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

pub(super) fn planar_placement(mean: DVec2) -> Placement {
    Placement {
        origin: mean.extend(0.0),
        e1: DVec3::X,
        e2: DVec3::Y,
        e3: DVec3::Z,
        planar: true,
    }
}

pub(super) fn build_result(
    algorithm: Algorithm,
    local: Vec<DVec3>,
    found: Found,
    placement: Placement,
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
    let center = placement.vec(placement.origin);
    ExactResult {
        algorithm,
        group: GroupName { name, order },
        rotation_order: k,
        mirror_count: mirrors,
        center,
        axis_direction: (!placement.planar).then(|| placement.vec(placement.e3)),
        listed,
        operations_total: order - 1,
        residual_bound: bound,
        tolerance,
        action: Box::new(Action {
            local,
            cand,
            placement,
        }),
    }
}

/// Which operations are listed: the generators, then the others in canonical order
/// (rotations by angle, then mirrors by axis angle) up to the budget; sorted canonically.
/// O(budget), whatever the order of the group.
fn listing(cand: &Generators, n: usize, opts: &ExactOptions) -> Vec<Element> {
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
