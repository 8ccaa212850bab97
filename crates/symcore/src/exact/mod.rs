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
//! The public entry points are re-exported at the crate root ([`crate::detect_exact`] and
//! the three algorithms, renamed `detect_exact_shape`, `detect_exact_points`,
//! `detect_exact_axial`); their docs hold the tolerance and complexity notes.

mod axes3d;
mod axial3d;
mod group;
mod group3d;
mod kmp;
mod labels;
mod multiring;
mod par;
mod points2d;
mod polygon;
mod ring_twist;
mod surface;

mod certify;
mod detect3d;
mod input;
mod options;
mod result;

pub use certify::{MirrorCertificate, certify_mirror};
pub use detect3d::{
    Algorithm3d, Element3d, Exact3dResult, Group3dName, MirrorPlane, RotationAxis,
    RotoreflectionAxis, Search3d, detect_points_3d, detect_polyhedron,
};
pub use group::Element;
pub use options::ExactOptions;
pub use result::{Algorithm, ExactResult, GroupName, Operation, OperationKind, ToleranceUsed};

use crate::error::{Error, GeometryError, OptionError};
use crate::input::Input;
use crate::report::{ExactOutcome, ExactReport};
use crate::shape::{Dim, Shape};
use glam::{DVec2, DVec3};
use input::{Extremes, check_shape, planar_setup};
use result::{Placement, build_result, planar_placement};

/// The exact symmetry group of a shape: Algorithm 1 for a single closed ring, the
/// multi-ring search (rings mapped to rings, edges to edges) otherwise.
///
/// Vertices are numbered as in [`Shape`](crate::Shape); the shape is used as given (validate it
/// first to merge repeated vertices — a zero-length edge counts as a straight vertex).
///
/// # Errors
/// [`Error::Option`] for absurd options; [`Error::Geometry`] for no rings, non-finite or too
/// large coordinates, a closed ring with < 3 vertices or a polyline with < 2, or zero extent.
///
/// # Examples
/// ```
/// use glam::DVec2;
/// use symcore::{ExactOptions, Shape, detect_exact_shape as detect_shape};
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
        planar_placement(mean),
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
/// use symcore::{ExactOptions, detect_exact_points as detect_points_2d};
/// // A square of 4 points plus its centre: D4.
/// let pts = [DVec2::X, DVec2::Y, -DVec2::X, -DVec2::Y, DVec2::ZERO];
/// let r = detect_points_2d(&pts, &ExactOptions::default()).unwrap();
/// assert_eq!(r.group.name, "D4");
/// assert!(r.operations().iter().all(|o| o.permutation[4] == 4));
/// ```
pub fn detect_points_2d(points: &[DVec2], opts: &ExactOptions) -> Result<ExactResult, Error> {
    points_2d(points, None, opts)
}

/// [`detect_points_2d`] of a point set whose points carry label ids (one per point, if
/// labelled): operations map points only onto points of their label.
fn points_2d(
    points: &[DVec2],
    labels: Option<&[u32]>,
    opts: &ExactOptions,
) -> Result<ExactResult, Error> {
    opts.validate()?;
    crate::validate::check_points(points.iter().map(|p| p.as_ref().as_slice()), 3, "point set")?;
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
    let rings = points2d::split_rings(&local, tolerance.abs, false, labels);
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
        planar_placement(mean),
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
/// use symcore::{ExactOptions, detect_exact_axial as detect_axial_3d};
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
    axial_3d(points, None, axis_point, axis_dir, opts)
}

/// [`detect_axial_3d`] of points with label ids (one per point, if labelled).
fn axial_3d(
    points: &[DVec3],
    labels: Option<&[u32]>,
    axis_point: DVec3,
    axis_dir: DVec3,
    opts: &ExactOptions,
) -> Result<ExactResult, Error> {
    opts.validate()?;
    crate::validate::check_points(points.iter().map(|p| p.as_ref().as_slice()), 2, "point set")?;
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
    let found = axial3d::detect(
        &local,
        tolerance.abs,
        opts.angle_tol_deg.to_radians(),
        labels,
    );
    let placement = Placement {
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
        placement,
        tolerance,
        opts,
    ))
}

/// The exact symmetry of a validated input ([`crate::read_input`]), the algorithm chosen by
/// what it is: a shape → [`detect_shape`]; a polyhedron → [`detect_polyhedron`]; a point set
/// with [`ExactOptions::axis`] → [`detect_axial_3d`] about it; a planar point set (or a 3D one
/// whose z are all 0) → [`detect_points_2d`]; any other 3D point set → [`detect_points_3d`]
/// (the whole group). Read the input as [`ExactOptions::read_as`] says. The report holds an
/// [`ExactOutcome::Axial`] result for the first and the last two, an
/// [`ExactOutcome::PointGroup`] for the others. In a labelled
/// point set ([`crate::PointCloud::labels`]) every operation maps points only onto points
/// of the same label (rings are keyed by radius and label); the whole-group 3D detector does
/// not read labels yet, so a labelled 3D set without an axis is an [`Error::Option`].
///
/// # Tolerance
/// Real coordinates never match exactly, so symbols are compared with a tolerance:
/// - lengths relative to the radius `R` of the minimum enclosing circle of all vertices:
///   `tol = eps · R` ([`ExactOptions::eps`], default `1e-3`). That finds the symmetry of shapes
///   written with 6 significant digits (round-off ≤ 5·10⁻⁶ of a coordinate, so up to ~50 R away
///   from the origin) and rejects a perturbation of 1 % of `R`;
/// - angles absolutely: [`ExactOptions::angle_tol_deg`] (default 0.01°) plus what a
///   displacement of `tol` can do to an angle (e.g. `2·asin(2·tol/ℓ_min)` for a turning angle
///   between edges of length ≥ `ℓ_min`).
///
/// The tolerant comparison is not transitive, so it is only used to *propose* candidates:
/// real symbols are first mapped to integer labels by single linkage (values within the
/// tolerance always share a label, so no symmetry that holds within `tol` is missed), KMP runs
/// on the labels, and every candidate group is **verified geometrically**: each operation
/// must map every vertex within `tol` of its claimed image, and the permutations must form a
/// group action. The verification covers *all* operations in O(n) (see the `group` module), so a
/// false symmetry is never reported, whatever the labels said. A 3D tolerance uses the
/// largest distance of a point from the centroid as `R`.
///
/// # Complexity
/// Labelling hashes the symbols into tolerance-wide buckets and sorts only the distinct
/// buckets (O(n) expected for a symmetric shape, O(n log n) at worst); matching and
/// verification are O(n), and no transcendental function is evaluated per vertex of a
/// polygon (turning angles enter through a pseudo-angle). The search tries the divisors of
/// the candidate order from the largest down, so it is O(n·τ(K)) in the worst case (τ =
/// number of divisors), O(n) when the first candidate holds. Point sets sort each ring by
/// angle: O(n log n).
///
/// With the `parallel` feature (default; off in the wasm build), the per-vertex passes of
/// large inputs (the input check, centring, the enclosing circle, a polygon's encoding and
/// period test, and the verification of shift orbits) run on rayon's pool. They are cut
/// into fixed chunks whatever the thread count and combined in chunk order, so results are
/// bit-identical on one thread, on many, and without the feature.
///
/// The result keeps the verified group (generator permutations and points), and builds an
/// operation's permutation and exact residual only when asked ([`ExactResult::operations`],
/// [`ExactResult::operation`], or serialising the report), so detecting a D₁₀₀₀₀₀₀ does not
/// build two million permutations.
///
///
/// # Errors
/// As the algorithm chosen; a polyhedron with an axis is an [`Error::Option`] naming
/// `axis` (an axis restricts a point set; read the mesh as points for that).
///
/// # Examples
/// ```
/// use symcore::{ExactOptions, Format, detect_exact, read_input};
/// let opts = ExactOptions::default();
/// let rect = read_input("0 0\n2 0\n2 1\n0 1\n", Format::Text, opts.read_as()).unwrap();
/// let report = detect_exact(&rect, &opts).unwrap();
/// assert_eq!(report.result.group_name(), "D2");
/// // The eight corners of a cube: the whole group in space, or the group about one axis.
/// let cube = "0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n";
/// let points = read_input(cube, Format::Text, opts.read_as()).unwrap();
/// let whole = detect_exact(&points, &opts).unwrap().result;
/// assert_eq!((whole.group_name(), whole.order()), ("Oh", Some(48)));
/// assert_eq!(whole.point_group().unwrap().axes_total, 13);
/// let mut about_z = ExactOptions::default();
/// about_z.axis = Some([0.5, 0.5, 0.0, 0.0, 0.0, 1.0]);
/// let points = read_input(cube, Format::Text, about_z.read_as()).unwrap();
/// assert_eq!(detect_exact(&points, &about_z).unwrap().result.group_name(), "C4v");
/// ```
pub fn detect_exact(input: &Input, opts: &ExactOptions) -> Result<ExactReport, Error> {
    opts.validate()?;
    if let Input::Points { cloud, .. } = input {
        crate::validate::check_labels(cloud)?;
    }
    let labels = input.points().and_then(|c| c.label_ids());
    let labels = labels.as_deref();
    let result: ExactOutcome = match (input, opts.axis) {
        (Input::Shape { document, .. }, _) => detect_shape(&document.shape, opts)?.into(),
        (Input::Polyhedron { .. }, Some(a)) => {
            return Err(OptionError::new(
                "axis",
                format!("{a:?}"),
                "restricts a point set to one axis; a polyhedron's whole group is found \
                 without it (read the mesh as points to use an axis)",
            )
            .into());
        }
        (Input::Polyhedron { mesh }, None) => detect_polyhedron(mesh, opts)?.into(),
        (Input::Points { cloud, .. }, Some(a)) => axial_3d(
            &cloud.points,
            labels,
            DVec3::new(a[0], a[1], a[2]),
            DVec3::new(a[3], a[4], a[5]),
            opts,
        )?
        .into(),
        (Input::Points { cloud, .. }, None) => {
            if cloud.dim == Dim::Three && cloud.points.iter().any(|p| p.z != 0.0) {
                if labels.is_some() {
                    return Err(OptionError::new(
                        "axis",
                        "none",
                        "the whole-group 3D detector does not read point labels yet: give                          an axis, or use approximate detection for labelled 3D sets",
                    )
                    .into());
                }
                detect_points_3d(&cloud.points, opts)?.into()
            } else {
                points_2d(&cloud.points_2d(), labels, opts)?.into()
            }
        }
    };
    Ok(ExactReport::new(result, input.warnings()))
}

#[cfg(test)]
mod tests;
