//! One corpus, both detectors: the exact detector (`detect_exact_points`,
//! `detect_exact_shape`, `detect_exact_axial`) and the approximate one (`detect_approx`) run
//! on the same shapes and point sets, and must agree wherever both apply. The cases are a
//! table ([`planar_cases`], [`spatial_cases`], [`group_cases`]); one loop runs every row and reports every
//! disagreement at once.
//!
//! # What "agree" means
//!
//! The detectors answer different questions; they are compared where the questions meet.
//!
//! - **Tolerance.** The approximate detector accepts a permutation when every pair distance
//!   is kept within ε (absolute length). The exact detector accepts an isometry that moves
//!   every point within t of its partner, t = eps · R (R: the minimum enclosing circle's
//!   radius in the plane, the largest distance from the centroid in 3D). An isometry within
//!   t keeps every pair distance within 2t, so the exact detector runs at t = ε/2: what it
//!   finds, the approximate detector must find too, and they find the same where no
//!   near-symmetry has a residual between the two. The generated cases are built so (noise
//!   well below ε/2, the nearest non-symmetry well above ε); the shared point sets come with
//!   their own ε. Exact inputs ([`Tol::RoundOff`]) run the exact detector at its default
//!   (eps = 1e-3) and the approximate one at ε = 2e-3 · R.
//! - **What is counted.** The approximate detector counts distinct isometries of a grouping
//!   (permutations whose fitted maps agree within 2ε count once); the exact detector counts
//!   group elements. Only the approximate detector's grouping of all the points (the raw
//!   set: its first grouping when no two points coincide) is compared with the exact
//!   detector on those points; the other groupings are compared through their centroids.
//! - **Planar sets** are compared as 2D groups: the name `Cn` / `Dn` and the order (2n for
//!   `Dn`). The approximate detector's 3D name of a planar set (`Dnh`, with the plane's own
//!   mirror) is not compared.
//! - **Polygons.** The approximate detector sees only the vertex set; the exact shape
//!   detector also keeps the edges, so its group is a subgroup of the vertex set's. Both
//!   detectors run on the vertex set; the exact shape detector's group must divide theirs
//!   and equal the table's (which says where the edges break a symmetry of the vertices).
//! - **3D sets.** The exact detector only finds the symmetries that fix an axis: rotations
//!   about it and mirror planes containing it. For every rotation axis d of the group, the
//!   exact detector about d must find exactly the stabiliser of d in the approximate
//!   detector's group (its maps with M·d = d: proper ones are the rotations, improper ones
//!   the mirrors containing d); in the planted cases also exactly the stabiliser in the
//!   planted group, which neither detector computed. Where the exact detector finds less,
//!   a witness decides why ([`AxisVerdict`]): the ideal rotations about d and reflections
//!   in planes containing d, applied with the approximate detector's permutations, either
//!   map every point within t of its partner (then a symmetry the exact detector promises
//!   never to miss holds within its tolerance: a miss) or not (a tolerance difference).
//!   [`KNOWN_DIFFERENCES`] lists both kinds as they stand; every other grouping agrees.
//! - **Whole 3D groups.** The exact 3D point-set detector (`detect_exact_points_3d`: the
//!   axis proposal, then Algorithm 2b per axis) finds every symmetry, so on the vertex sets
//!   of the polyhedra of the exact 3D tests and on the planted groups ([`group_cases`]) its
//!   Schoenflies name and order must equal the approximate detector's raw grouping's, and
//!   the table's.
//!
//! Every case of at most [`BRUTE_MAX_POINTS`] points is also checked against a third voice
//! that shares neither detector's code: the brute-force count of distance-preserving
//! permutations at ε (`support::oracles`).

use crate::support::data::{
    ASSETS, PAPER, asset, paper_names, point_sets, read_points_file, valid,
};
use crate::support::oracles::distance_preserving_permutations;
use crate::support::planted::{
    group_closure, planar_group, planted_2d, planted_moved, point_group_generators,
};
use glam::{DMat3, DVec2, DVec3};
use rand::SeedableRng;
use rand::rngs::SmallRng;
use std::f64::consts::TAU;
use symcore::{
    ApproxOptions, ExactOptions, GroupingResult, PointCloud, Shape, detect_approx,
    detect_exact_axial, detect_exact_points, detect_exact_points_3d, detect_exact_shape,
    min_enclosing_circle,
};
use symmetry::fixtures::{d6_ring_points, d8_star_polygon, paper_shape, regular_polygon};
use symmetry::fixtures3d;

/// Cases with at most this many points are also counted by brute force.
const BRUTE_MAX_POINTS: usize = 10;

/// Two rotation axes closer than this (radians) are one; the axes of a point group are at
/// least 20.9° apart (a 5-fold and a 3-fold axis of the icosahedron).
const AXIS_TOL_RAD: f64 = 0.1;

/// The default relative tolerance of the exact detector (round-off).
const EXACT_ROUND_OFF: f64 = 1e-3;

/// How far the input may be from its symmetry.
#[derive(Clone, Copy, Debug)]
enum Tol {
    /// Exact up to round-off: the exact detector at its default tolerance, the approximate
    /// one at twice its absolute value.
    RoundOff,
    /// Noisy: the approximate detector at this absolute ε, the exact one at ε/2.
    Abs(f64),
}

impl Tol {
    /// `(exact eps relative to radius, approximate ε absolute)` for a set of radius `r`.
    fn for_radius(self, r: f64) -> (f64, f64) {
        match self {
            Tol::RoundOff => (EXACT_ROUND_OFF, 2.0 * EXACT_ROUND_OFF * r),
            Tol::Abs(eps) => (eps / (2.0 * r), eps),
        }
    }
}

/// What a planar case is made of.
enum Planar {
    /// A shape (polygon or several rings): the exact shape detector on it, both detectors on
    /// its vertex set.
    Shape(Shape),
    /// A point set: both detectors on it.
    Points(Vec<DVec2>),
}

/// One row of the planar table.
struct PlanarCase {
    name: String,
    input: Planar,
    tol: Tol,
    /// The vertex set's group, by construction (or the file's documentation).
    group: String,
    /// The shape's group where its edges break a symmetry of its vertices (else `group`).
    shape_group: Option<&'static str>,
}

fn case(name: impl Into<String>, input: Planar, tol: Tol, group: impl Into<String>) -> PlanarCase {
    PlanarCase {
        name: name.into(),
        input,
        tol,
        group: group.into(),
        shape_group: None,
    }
}

fn polygon(points: Vec<DVec2>) -> Planar {
    Planar::Shape(Shape::polygon(points))
}

/// A star with `k` points: radii 1 and `inner` alternating, the first tip on the x axis.
fn star(k: usize, inner: f64) -> Vec<DVec2> {
    (0..2 * k)
        .map(|i| DVec2::from_angle(TAU * i as f64 / (2 * k) as f64) * [1.0, inner][i % 2])
        .collect()
}

/// `assets/{name}` as planar points.
fn asset_points(name: &str) -> Vec<DVec2> {
    read_points_file(&format!("{ASSETS}/{name}")).points_2d()
}

fn pts(xy: &[(f64, f64)]) -> Vec<DVec2> {
    xy.iter().map(|&(x, y)| DVec2::new(x, y)).collect()
}

/// The 2D name of a planar set from the 3D name the shared files list (`Dnh` → `Dn`,
/// `C2v` → `D1`, `Cnh` → `Cn`, `Cs` → `C1`).
fn planar_name(point_group_3d: &str) -> String {
    match point_group_3d {
        "C2v" => "D1".into(),
        "Cs" => "C1".into(),
        g => g.strip_suffix('h').unwrap_or(g).to_string(),
    }
}

/// The planar table: generated polygons and point sets (exact, and planted under a random
/// rigid motion with noise), the assets, the paper's shapes, and the shared 2D point sets.
#[rustfmt::skip]
fn planar_cases() -> Vec<PlanarCase> {
    use Tol::{Abs, RoundOff};
    let poly = |xy: &[(f64, f64)]| polygon(pts(xy));
    let mut cases = vec![
        // name, input, tolerance, the vertex set's group
        case("equilateral triangle", polygon(regular_polygon(3)), RoundOff, "D3"),
        case("isosceles triangle", poly(&[(0.0, 0.0), (4.0, 0.0), (2.0, 5.0)]), RoundOff, "D1"),
        case("scalene triangle", poly(&[(0.0, 0.0), (4.0, 0.0), (1.0, 3.0)]), RoundOff, "C1"),
        case("square", polygon(regular_polygon(4)), RoundOff, "D4"),
        case("rectangle 3 × 1", poly(&[(0.0, 0.0), (3.0, 0.0), (3.0, 1.0), (0.0, 1.0)]), RoundOff, "D2"),
        case("parallelogram", poly(&[(0.0, 0.0), (3.0, 0.0), (4.0, 1.0), (1.0, 1.0)]), RoundOff, "C2"),
        case("rhombus", poly(&[(0.0, -1.0), (2.0, 0.0), (0.0, 1.0), (-2.0, 0.0)]), RoundOff, "D2"),
        case("kite", poly(&[(0.0, -3.0), (1.0, 0.0), (0.0, 1.0), (-1.0, 0.0)]), RoundOff, "D1"),
        case("regular 5-gon", polygon(regular_polygon(5)), RoundOff, "D5"),
        case("regular 7-gon", polygon(regular_polygon(7)), RoundOff, "D7"),
        case("regular 12-gon", polygon(regular_polygon(12)), RoundOff, "D12"),
        case("regular 60-gon", polygon(regular_polygon(60)), RoundOff, "D60"),
        case("star, 5 points", polygon(star(5, 0.4)), RoundOff, "D5"),
        case("star, 6 points", polygon(star(6, 0.7)), RoundOff, "D6"),
        case("D8 star (fixtures, 64 vertices)", polygon(d8_star_polygon(64)), RoundOff, "D8"),
        case("D6 rings (fixtures, 48 points)", Planar::Points(d6_ring_points(48)), RoundOff, "D6"),
        case(
            "square and its centre",
            Planar::Points(pts(&[(1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0), (0.0, 0.0)])),
            RoundOff,
            "D4",
        ),
        // The same five vertices as a polygon, the square notched to its centre: its edges
        // keep only the mirror through the notch.
        PlanarCase {
            shape_group: Some("D1"),
            ..case(
                "square notched to its centre",
                poly(&[(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (0.0, 0.0), (-1.0, 1.0)]),
                RoundOff,
                "D4",
            )
        },
        // The assets (assets/README.md): the exactly symmetric ones, and the noisy ones at
        // round-off (no symmetry then).
        case("assets/gear24.obj", Planar::Shape(asset("gear24.obj")), RoundOff, "D24"),
        case("assets/star5.wkt", Planar::Shape(asset("star5.wkt")), RoundOff, "D5"),
        case("assets/chair.svg", Planar::Shape(asset("chair.svg")), RoundOff, "D1"),
        case("assets/arch_window.svg", Planar::Shape(asset("arch_window.svg")), RoundOff, "D1"),
        case("assets/letter_a.obj", Planar::Shape(asset("letter_a.obj")), RoundOff, "D1"),
        case("assets/house_facade.geojson", Planar::Shape(asset("house_facade.geojson")), RoundOff, "C1"),
        case("assets/leaf.txt", Planar::Shape(asset("leaf.txt")), RoundOff, "C1"),
        case("assets/butterfly.obj", Planar::Shape(asset("butterfly.obj")), RoundOff, "C1"),
        // ±0.005 of noise at spacing 1.
        case("assets/hex_points.geojson", Planar::Points(asset_points("hex_points.geojson")), Abs(0.05), "D6"),
    ];
    // The paper's shapes are drawn by hand: no exact symmetry of their vertices.
    let paper = paper_names();
    assert_eq!(paper.len(), 12, "the paper's shapes in {PAPER}");
    for name in paper {
        let shape = paper_shape(&name);
        cases.push(case(
            format!("paper/{name}.obj"),
            Planar::Shape(shape),
            RoundOff,
            "C1",
        ));
    }
    // Planted: two generic orbits of Cn or Dn (one orbit of Cn alone is a regular n-gon),
    // under a random rigid motion; exact up to round-off, and with noise ≤ 0.002.
    let mut rng = SmallRng::seed_from_u64(19);
    let seeds = [DVec2::new(1.0, 0.3), DVec2::new(0.2, -0.5)];
    for n in 2..=8 {
        for dihedral in [false, true] {
            let group = planar_group(n, dihedral);
            let name = format!("{}{n}", if dihedral { "D" } else { "C" });
            for (noise, tol) in [(0.0, RoundOff), (0.002, Abs(0.02))] {
                let points = planted_2d(&group, &seeds, noise, &mut rng);
                let what = format!("planted {name}, noise {noise}");
                cases.push(case(what, Planar::Points(points), tol, name.clone()));
            }
        }
    }
    // The shared 2D sets at their own tolerance; the group of the raw set is the first
    // listed grouping's when that grouping holds every point.
    for set in point_sets()
        .into_iter()
        .filter(|s| s.cloud.dim == symcore::Dim::Two)
    {
        let raw = set
            .expected
            .first()
            .filter(|e| e.points == set.cloud.points.len());
        let raw = raw.unwrap_or_else(|| panic!("{}: no raw grouping listed", set.name));
        let group = planar_name(&raw.point_group_3d);
        let what = format!("pointsets/{}.json", set.name);
        cases.push(case(
            what,
            Planar::Points(set.cloud.points_2d()),
            Tol::Abs(set.eps),
            group,
        ));
    }
    cases
}

/// What both detectors said about one planar case.
struct PlanarRow {
    exact: (String, usize),
    approx: (String, usize),
    shape: Option<(String, usize)>,
    brute: Option<usize>,
}

/// The order of the 2D group called `name` (`Cn`: n, `Dn`: 2n).
fn order_of(name: &str) -> usize {
    let n: usize = name[1..]
        .parse()
        .unwrap_or_else(|_| panic!("group name {name}"));
    if name.starts_with('D') { 2 * n } else { n }
}

fn run_planar(c: &PlanarCase) -> Result<PlanarRow, String> {
    let (points, shape) = match &c.input {
        Planar::Shape(s) => {
            let s = valid(s);
            (s.vertices().collect::<Vec<_>>(), Some(s))
        }
        Planar::Points(p) => (p.clone(), None),
    };
    let radius = min_enclosing_circle(&points)
        .ok_or("no enclosing circle")?
        .radius;
    let (exact_eps, approx_eps) = c.tol.for_radius(radius);
    let exact_opts = ExactOptions::with_eps(exact_eps);
    let exact = detect_exact_points(&points, &exact_opts).map_err(|e| format!("exact: {e}"))?;
    let cloud = PointCloud::planar(points.iter().copied());
    let approx = detect_approx(
        &cloud,
        &ApproxOptions::default().eps(approx_eps).max_groupings(1),
    )
    .map_err(|e| format!("approx: {e}"))?;
    let raw = raw_grouping(&approx.groupings, points.len())?;
    let shape = match &shape {
        Some(s) => {
            let r = detect_exact_shape(s, &exact_opts).map_err(|e| format!("exact shape: {e}"))?;
            Some((r.group.name, r.group.order))
        }
        None => None,
    };
    let brute = (points.len() <= BRUTE_MAX_POINTS).then(|| {
        let p3: Vec<DVec3> = points.iter().map(|p| p.extend(0.0)).collect();
        distance_preserving_permutations(&p3, approx_eps)
    });
    Ok(PlanarRow {
        exact: (exact.group.name, exact.group.order),
        approx: (raw.group.name.clone(), raw.group.order),
        shape,
        brute,
    })
}

/// The grouping of all `n` points (the first one, when no two points coincide).
fn raw_grouping(groupings: &[GroupingResult], n: usize) -> Result<&GroupingResult, String> {
    match groupings.first() {
        Some(g) if g.points == n => Ok(g),
        Some(g) => Err(format!(
            "approx: first grouping has {} of {n} points",
            g.points
        )),
        None => Err("approx: no grouping".into()),
    }
}

/// The disagreements of one planar case (empty when everything agrees).
fn planar_failures(c: &PlanarCase, row: &PlanarRow) -> Vec<String> {
    let want = (c.group.clone(), order_of(&c.group));
    let mut out = Vec::new();
    if row.exact != row.approx {
        out.push(format!("exact {:?} ≠ approx {:?}", row.exact, row.approx));
    }
    if row.exact != want {
        out.push(format!("exact {:?}, expected {want:?}", row.exact));
    }
    if row.approx != want {
        out.push(format!("approx {:?}, expected {want:?}", row.approx));
    }
    if let Some(b) = row.brute
        && b != want.1
    {
        out.push(format!("brute force counts {b}, expected {}", want.1));
    }
    if let Some(shape) = &row.shape {
        let name = c.shape_group.unwrap_or(&c.group);
        if *shape != (name.to_string(), order_of(name)) {
            out.push(format!("exact shape {shape:?}, expected {name}"));
        }
        if !row.exact.1.is_multiple_of(shape.1) {
            out.push(format!(
                "shape order {} does not divide {}",
                shape.1, row.exact.1
            ));
        }
    }
    out
}

#[test]
fn planar_cases_agree() {
    let cases = planar_cases();
    assert!(cases.len() > 60, "{} cases", cases.len());
    let mut failures = Vec::new();
    for c in &cases {
        match run_planar(c) {
            Ok(row) => {
                let f = planar_failures(c, &row);
                eprintln!(
                    "{:42} exact {:>4} {:>3}  approx {:>4} {:>3}  shape {:>9}  brute {:>4}  {}",
                    c.name,
                    row.exact.0,
                    row.exact.1,
                    row.approx.0,
                    row.approx.1,
                    row.shape
                        .as_ref()
                        .map_or("-".into(), |s| format!("{} {}", s.0, s.1)),
                    row.brute.map_or("-".into(), |b| b.to_string()),
                    if f.is_empty() { "ok" } else { "DISAGREE" }
                );
                failures.extend(f.into_iter().map(|f| format!("{}: {f}", c.name)));
            }
            Err(e) => failures.push(format!("{}: {e}", c.name)),
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

// ---------- 3D: the stabilisers of the rotation axes ----------

/// One row of the 3D table: a point set, its tolerance, and the planted group (in the
/// set's own frame) when it was planted.
struct SpatialCase {
    name: String,
    points: Vec<DVec3>,
    /// The approximate detector's ε (absolute); the exact one runs at ε/2.
    eps: f64,
    planted: Option<Vec<DMat3>>,
    /// The approximate detector's group name expected for the raw set (or for each listed
    /// grouping of a shared set, in order).
    groups: Vec<String>,
    /// Compare only groupings whose merge distance is below this (the shared sets' limit).
    max_tol: f64,
}

/// The 3D table: the planted point groups under a random rigid motion with noise, the
/// cube asset, and every listed grouping of the shared 3D sets.
fn spatial_cases() -> Vec<SpatialCase> {
    let mut cases = Vec::new();
    let mut rng = SmallRng::seed_from_u64(23);
    let seeds = [DVec3::new(0.9, 0.35, 0.2), DVec3::new(-0.3, 0.55, 0.75)];
    for (name, gens) in point_group_generators() {
        let group = group_closure(&gens);
        let moved = planted_moved(&group, &seeds, 0.002, &mut rng, false);
        // The planted group acting about the set's centre: q ↦ R q Rᵀ.
        let q = moved.rotation;
        let world = group.iter().map(|m| q * *m * q.transpose()).collect();
        cases.push(SpatialCase {
            name: format!("planted {name}, noise 0.002"),
            points: moved.points,
            eps: 0.02,
            planted: Some(world),
            groups: vec![name.to_string()],
            max_tol: f64::INFINITY,
        });
    }
    let cube = read_points_file(&format!("{ASSETS}/cube_points.xyz"));
    cases.push(SpatialCase {
        name: "assets/cube_points.xyz".into(),
        points: cube.points,
        eps: 0.02,
        planted: None,
        groups: vec!["Oh".into()],
        max_tol: f64::INFINITY,
    });
    for set in point_sets()
        .into_iter()
        .filter(|s| s.cloud.dim == symcore::Dim::Three)
    {
        cases.push(SpatialCase {
            name: format!("pointsets/{}.json", set.name),
            points: set.cloud.points,
            eps: set.eps,
            planted: None,
            groups: set
                .expected
                .iter()
                .map(|e| e.point_group_3d.clone())
                .collect(),
            max_tol: set.max_tol,
        });
    }
    cases
}

/// A row-major matrix of the approximate detector as a [`DMat3`].
fn mat(rows: &[[f64; 3]; 3]) -> DMat3 {
    DMat3::from_cols_array_2d(rows).transpose()
}

/// The unit axis of a rotation `m ≠ I`: the null vector of `m − I` (the longest cross
/// product of two of its rows).
fn rotation_axis(m: DMat3) -> DVec3 {
    let r = m - DMat3::IDENTITY;
    let (a, b, c) = (r.row(0), r.row(1), r.row(2));
    [a.cross(b), a.cross(c), b.cross(c)]
        .into_iter()
        .max_by(|u, v| u.length_squared().total_cmp(&v.length_squared()))
        .unwrap_or(DVec3::Z)
        .normalize()
}

/// The distinct rotation axes of a group of maps (its proper non-identity ones).
fn axes_of(maps: &[DMat3]) -> Vec<DVec3> {
    let mut axes: Vec<DVec3> = Vec::new();
    for m in maps {
        let is_identity = (*m - DMat3::IDENTITY)
            .to_cols_array()
            .iter()
            .all(|x| x.abs() < 1e-3);
        if m.determinant() < 0.0 || is_identity {
            continue;
        }
        let d = rotation_axis(*m);
        if axes.iter().all(|a| a.dot(d).abs() < AXIS_TOL_RAD.cos()) {
            axes.push(d);
        }
    }
    axes
}

/// `(rotations, mirrors)` of the maps that fix the axis `d`: proper ones (the identity
/// included) and improper ones (the mirror planes containing `d`).
fn stabiliser(maps: &[DMat3], d: DVec3) -> (usize, usize) {
    let fixes = |m: &&DMat3| (**m * d).angle_between(d) < AXIS_TOL_RAD;
    let fixing: Vec<&DMat3> = maps.iter().filter(fixes).collect();
    let proper = fixing.iter().filter(|m| m.determinant() > 0.0).count();
    (proper, fixing.len() - proper)
}

/// An ideal operation about the axis `d` (through the origin) close to the fitted map `m`:
/// the rotation about `d` by the nearest multiple of 360°/`k`, or the reflection in the plane
/// containing `d` nearest to `m`'s mirror.
fn ideal_about(m: DMat3, d: DVec3, k: usize) -> DMat3 {
    if m.determinant() > 0.0 {
        let u = d.any_orthonormal_vector();
        let v = m * u;
        let v = v - d * v.dot(d);
        let step = TAU / k as f64;
        let angle = u.cross(v).dot(d).atan2(u.dot(v));
        DMat3::from_axis_angle(d, (angle / step).round() * step)
    } else {
        // The mirror's normal (m's eigenvector for −1) turned into the plane ⟂ d.
        let n = rotation_axis(-m);
        let n = (n - d * n.dot(d)).normalize();
        DMat3::IDENTITY - 2.0 * DMat3::from_cols(n * n.x, n * n.y, n * n.z)
    }
}

/// How the exact detector's answer about one axis compares with the approximate one's.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum AxisVerdict {
    /// The same `(rotations, mirrors)`.
    Agree,
    /// The exact detector finds less, and the difference is the tolerance: some element of
    /// the approximate stabiliser has no ideal operation about the axis within t = ε/2.
    Tolerance,
    /// The exact detector misses elements although ideal operations about the axis with the
    /// approximate detector's permutations map every point within t of its partner: the
    /// rotation subgroup (or the whole stabiliser) holds within the exact detector's own
    /// tolerance — against its documented promise that no such symmetry is missed.
    Missed,
}

/// What one grouping gave: its axes' verdicts and any hard failure.
struct GroupingCheck {
    summary: String,
    verdicts: Vec<(DVec3, AxisVerdict, String)>,
    failures: Vec<String>,
}

/// The comparisons of one grouping: about every rotation axis d, the exact detector's
/// `(rotation order, mirror count)` against the approximate detector's stabiliser of d (and
/// the planted one), with a witness for the difference (see [`AxisVerdict`]).
fn check_grouping(
    g: &GroupingResult,
    eps: f64,
    planted: Option<&[DMat3]>,
) -> Result<GroupingCheck, String> {
    // One fitted map (and its permutation) per distinct isometry.
    let mut maps = Vec::new();
    let mut perms = Vec::new();
    let mut seen = std::collections::BTreeSet::new();
    for iso in &g.isometries {
        if seen.insert(iso.class) {
            maps.push(mat(&iso.matrix));
            perms.push(&g.permutations[iso.permutation]);
        }
    }
    let pts = &g.centroids;
    let centre = pts.iter().copied().sum::<DVec3>() / pts.len() as f64;
    let radius = pts.iter().map(|p| p.distance(centre)).fold(0.0, f64::max);
    let (exact_eps, _) = Tol::Abs(eps).for_radius(radius);
    let t = eps / 2.0;
    let mut failures = Vec::new();
    let axes = axes_of(planted.unwrap_or(&maps));
    if let Some(p) = planted
        && (axes_of(&maps).len() != axes.len() || maps.len() != p.len())
    {
        failures.push(format!(
            "approx: {} maps and {} axes, planted {} and {}",
            maps.len(),
            axes_of(&maps).len(),
            p.len(),
            axes.len()
        ));
    }
    let mut verdicts = Vec::new();
    for &d in &axes {
        let exact = detect_exact_axial(pts, centre, d, &ExactOptions::with_eps(exact_eps))
            .map_err(|e| format!("exact about {d}: {e}"))?;
        if (exact.tolerance.abs - t).abs() > 1e-9 * t {
            failures.push(format!("exact used {} for t = {t}", exact.tolerance.abs));
        }
        let got = (exact.rotation_order, exact.mirror_count);
        let approx = stabiliser(&maps, d);
        if let Some(p) = planted {
            let want = stabiliser(p, d);
            if got != want {
                failures.push(format!("about {d:.3}: exact {got:?}, planted {want:?}"));
            }
        }
        if got.0 > approx.0 || got.1 > approx.1 {
            failures.push(format!(
                "about {d:.3}: exact {got:?} finds more than approx {approx:?}"
            ));
        }
        // The largest residual of the ideal rotations and mirrors about d.
        let (mut rot, mut mir) = (0.0f64, 0.0f64);
        for (m, perm) in maps.iter().zip(&perms) {
            if (*m * d).angle_between(d) >= AXIS_TOL_RAD {
                continue;
            }
            let q = ideal_about(*m, d, approx.0);
            let r = perm
                .iter()
                .enumerate()
                .map(|(i, &j)| (q * (pts[i] - centre) - (pts[j] - centre)).length())
                .fold(0.0, f64::max);
            if m.determinant() > 0.0 {
                rot = rot.max(r)
            } else {
                mir = mir.max(r)
            }
        }
        let verdict = if got == approx {
            AxisVerdict::Agree
        } else if rot <= t && (got.0 < approx.0 || mir <= t) {
            // The rotations hold within t and the exact detector lacks some, or the whole
            // stabiliser holds within t.
            AxisVerdict::Missed
        } else {
            AxisVerdict::Tolerance
        };
        let what = format!(
            "about {d:.3}: exact {got:?}, approx {approx:?}; ideal residuals: rotations {rot:.4}, mirrors {mir:.4}, t = {t}"
        );
        verdicts.push((d, verdict, what));
    }
    let summary = format!(
        "{} points, {} ({}), {} axes",
        g.points,
        g.group.name,
        maps.len(),
        axes.len()
    );
    Ok(GroupingCheck {
        summary,
        verdicts,
        failures,
    })
}

/// Where the detectors differ today, per (case, grouping's points): the number of axes
/// whose difference is the tolerance ([`AxisVerdict::Tolerance`]) and the number where the
/// exact detector misses symmetries that hold within its tolerance ([`AxisVerdict::Missed`],
/// findings to fix in the exact detector; shrink this table when they are). Every other
/// grouping must agree on every axis.
const KNOWN_DIFFERENCES: &[(&str, usize, usize, usize)] = &[
    // The paper's own coordinates (its Figure 1): the raw set misses its C3 axis (three
    // points 0.14 apart near one corner, close to the axis); the merged 8-point cube misses
    // rotations or mirrors about 6 of its 13 axes, and 3 more need more than t.
    ("pointsets/cube2.json", 10, 0, 1),
    ("pointsets/cube2.json", 8, 3, 6),
    // The icosahedra in noise: mirrors (and once the rotations) about some axes.
    ("pointsets/icosa1.json", 12, 0, 2),
    ("pointsets/icosido2.json", 30, 0, 16),
    ("pointsets/icosido4.json", 30, 0, 1),
    // penta's ε = 0.1 is only 1.26 times the lower end of its count's window: about the
    // pentagon's axis the ideal operations need 0.051 > t = 0.05 (a tolerance difference);
    // its triangle grouping's need 0.049 < t (a miss).
    ("pointsets/penta.json", 5, 1, 0),
    ("pointsets/penta.json", 3, 0, 1),
];

#[test]
fn spatial_axes_agree() {
    let mut failures = Vec::new();
    let mut checked = 0;
    let mut differences = Vec::new();
    for c in spatial_cases() {
        let cloud = PointCloud::spatial(c.points.clone());
        let r = match detect_approx(&cloud, &ApproxOptions::default().eps(c.eps)) {
            Ok(r) => r,
            Err(e) => {
                failures.push(format!("{}: approx: {e}", c.name));
                continue;
            }
        };
        let listed: Vec<&GroupingResult> = r
            .groupings
            .iter()
            .filter(|g| g.tolerance[0] < c.max_tol)
            .take(c.groups.len())
            .collect();
        if listed.first().is_none_or(|g| g.points != c.points.len()) {
            failures.push(format!("{}: the first grouping is not the raw set", c.name));
        }
        for (g, want) in listed.iter().zip(&c.groups) {
            let at = format!("{} ({} points)", c.name, g.points);
            if g.group.name != *want {
                failures.push(format!("{at}: approx {}, expected {want}", g.group.name));
            }
            // Planted groups are planted on the raw set.
            let planted = c.planted.as_deref().filter(|_| g.points == c.points.len());
            let check = match check_grouping(g, c.eps, planted) {
                Ok(check) => check,
                Err(e) => {
                    failures.push(format!("{at}: {e}"));
                    continue;
                }
            };
            checked += 1;
            let count = |v: AxisVerdict| check.verdicts.iter().filter(|x| x.1 == v).count();
            let (tolerance, missed) = (count(AxisVerdict::Tolerance), count(AxisVerdict::Missed));
            eprintln!(
                "{:28} {}  tolerance {tolerance}, missed {missed}",
                c.name, check.summary
            );
            for (_, v, what) in check.verdicts.iter().filter(|x| x.1 != AxisVerdict::Agree) {
                eprintln!("    {v:?} {what}");
            }
            if tolerance + missed > 0 {
                differences.push((c.name.clone(), g.points, tolerance, missed));
            }
            failures.extend(check.failures.into_iter().map(|f| format!("{at}: {f}")));
        }
    }
    let known: Vec<(String, usize, usize, usize)> = KNOWN_DIFFERENCES
        .iter()
        .map(|&(n, p, t, m)| (n.to_string(), p, t, m))
        .collect();
    if differences != known {
        failures.push(format!(
            "the differences changed: (case, points, tolerance axes, missed axes)\n got {differences:?}\n was {known:?}"
        ));
    }
    assert!(checked > 30, "{checked} groupings");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

// ---------- 3D: the whole point group ----------

/// One row of the whole-group table: a 3D vertex set, its tolerance and its group.
struct GroupCase {
    name: String,
    points: Vec<DVec3>,
    tol: Tol,
    group: String,
}

/// The whole-group table: the vertex sets of the polyhedra of the exact 3D tests (the
/// Platonic and Archimedean solids, prisms, antiprisms and pyramids, boxes, irregular hulls)
/// under a random rigid motion with scaling and 6-digit rounding, and the planted point
/// groups of [`spatial_cases`] in noise.
fn group_cases() -> Vec<GroupCase> {
    let mut rng = fixtures3d::rng(41);
    let mut solids: Vec<(String, String, Vec<DVec3>)> = fixtures3d::named_solids()
        .into_iter()
        .map(|(name, group, v)| (name.to_string(), group.to_string(), v))
        .collect();
    for n in [3, 5, 6, 8, 11] {
        // (The square prism of these proportions is no cube; the square antiprism's
        // height keeps it off the cube's and the octahedron's groups.)
        let dnh = if n == 3 {
            "D3h".to_string()
        } else {
            format!("D{n}h")
        };
        solids.push((
            format!("{n}-prism"),
            dnh,
            fixtures3d::prism(n, 0.37).vertices,
        ));
        let dnd = format!("D{n}d");
        solids.push((
            format!("{n}-antiprism"),
            dnd,
            fixtures3d::antiprism(n, 0.37).vertices,
        ));
        solids.push((
            format!("{n}-pyramid"),
            format!("C{n}v"),
            fixtures3d::pyramid(n, 1.3).vertices,
        ));
    }
    solids.push((
        "box 1 × 1.7 × 2.3".into(),
        "D2h".into(),
        fixtures3d::cuboid(1.0, 1.7, 2.3).vertices,
    ));
    solids.push((
        "box 1 × 1 × 2.3".into(),
        "D4h".into(),
        fixtures3d::cuboid(1.0, 1.0, 2.3).vertices,
    ));
    for t in 0..3 {
        let hull = fixtures3d::hull(&fixtures3d::random_seeds(&mut rng, 9 + 3 * t));
        solids.push((format!("irregular hull {t}"), "C1".into(), hull.vertices));
    }
    let mut cases: Vec<GroupCase> = solids
        .into_iter()
        .map(|(name, group, v)| {
            let motion = fixtures3d::random_motion(&mut rng);
            GroupCase {
                name: format!("{name} (vertices)"),
                points: v
                    .into_iter()
                    .map(|p| fixtures3d::round6(motion(p)))
                    .collect(),
                tol: Tol::RoundOff,
                group,
            }
        })
        .collect();
    for c in spatial_cases().into_iter().filter(|c| c.planted.is_some()) {
        cases.push(GroupCase {
            name: c.name,
            points: c.points,
            tol: Tol::Abs(c.eps),
            group: c.groups[0].clone(),
        });
    }
    cases
}

/// The whole group of every vertex set: the exact 3D detector (the axis proposal and
/// Algorithm 2b per axis) and the approximate detector's raw grouping give the same
/// Schoenflies name and order, and the table's; up to [`BRUTE_MAX_POINTS`] points the
/// brute-force count agrees too.
#[test]
fn whole_point_groups_agree() {
    let cases = group_cases();
    assert!(cases.len() > 40, "{} cases", cases.len());
    let mut failures = Vec::new();
    for c in &cases {
        let centre = c.points.iter().copied().sum::<DVec3>() / c.points.len() as f64;
        let radius = c
            .points
            .iter()
            .map(|p| p.distance(centre))
            .fold(0.0, f64::max);
        let (exact_eps, approx_eps) = c.tol.for_radius(radius);
        let exact = match detect_exact_points_3d(&c.points, &ExactOptions::with_eps(exact_eps)) {
            Ok(r) => (r.group.name, r.group.order.unwrap_or(0)),
            Err(e) => {
                failures.push(format!("{}: exact: {e}", c.name));
                continue;
            }
        };
        let cloud = PointCloud::spatial(c.points.clone());
        let opts = ApproxOptions::default().eps(approx_eps).max_groupings(1);
        let approx = match detect_approx(&cloud, &opts) {
            Ok(r) => match raw_grouping(&r.groupings, c.points.len()) {
                Ok(g) => (g.group.name.clone(), g.group.order),
                Err(e) => {
                    failures.push(format!("{}: {e}", c.name));
                    continue;
                }
            },
            Err(e) => {
                failures.push(format!("{}: approx: {e}", c.name));
                continue;
            }
        };
        let brute = (c.points.len() <= BRUTE_MAX_POINTS)
            .then(|| distance_preserving_permutations(&c.points, approx_eps));
        let mut f = Vec::new();
        if exact != approx {
            f.push(format!("exact {exact:?} ≠ approx {approx:?}"));
        }
        if exact.0 != c.group {
            f.push(format!("exact {exact:?}, expected {}", c.group));
        }
        if let Some(b) = brute
            && b != exact.1
        {
            f.push(format!("brute force counts {b}, exact {}", exact.1));
        }
        eprintln!(
            "{:36} {:>4} points  exact {:>4} {:>3}  approx {:>4} {:>3}  brute {:>4}  {}",
            c.name,
            c.points.len(),
            exact.0,
            exact.1,
            approx.0,
            approx.1,
            brute.map_or("-".into(), |b| b.to_string()),
            if f.is_empty() { "ok" } else { "DISAGREE" }
        );
        failures.extend(f.into_iter().map(|f| format!("{}: {f}", c.name)));
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
