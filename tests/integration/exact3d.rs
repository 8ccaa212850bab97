//! Exact 3D symmetry of polyhedra and 3D point sets (Algorithm 3b, §6–8): known groups
//! under random rigid motions, scaling and 6-digit rounding; perturbations lower them; a
//! brute-force oracle (every vertex permutation preserving the faces, realised by an
//! orthogonal map) equals the detector on small polyhedra; bad input is a typed error.

use crate::support::oracles::face_preserving_isometries;
use glam::DVec3;
use rand::Rng;
use std::collections::HashSet;
use symcore::{
    Error, Exact3dResult, ExactOptions, Format, GeometryError, MeshError, Polyhedron,
    PolyhedronError, detect_exact_points_3d as detect_points_3d,
    detect_exact_polyhedron as detect_polyhedron, read_polyhedron,
};
// The shared fixtures of the root package (also used by benches/exact3d.rs).
use symmetry::fixtures3d::*;

fn read_obj(text: &str) -> Result<Polyhedron, Error> {
    read_polyhedron(text, Format::Obj)
}

fn opts() -> ExactOptions {
    ExactOptions::default()
}

/// The order of the group with this name, from its generators (independent of the
/// detector).
fn order_of(name: &str) -> usize {
    if name == "C1" {
        1
    } else {
        closure(&group_generators(name)).len()
    }
}

fn describe(r: &Exact3dResult) -> String {
    format!(
        "{} (order {:?}) {:?}",
        r.group.name, r.group.order, r.search
    )
}

/// The solid under `trials` random motions with 6-digit OBJ text: the polyhedron and its
/// bare vertices have the group `expected`; moving one vertex by 1 % of the radius lowers
/// the polyhedron's group. Returns how many tested axes Algorithm 3a could not order.
fn check_solid(label: &str, expected: &str, solid: &Solid, trials: usize, seed: u64) -> usize {
    let order = order_of(expected);
    let mut fallbacks = 0;
    let mut rng = rng(seed);
    for t in 0..trials {
        let moved = solid.mapped(random_motion(&mut rng));
        let poly = read_obj(&moved.obj_6_digits()).unwrap_or_else(|e| panic!("{label}: {e}"));
        let r = detect_polyhedron(&poly, &opts()).unwrap();
        assert_eq!(
            (r.group.name.as_str(), r.group.order),
            (expected, Some(order)),
            "{label}, trial {t}: {}",
            describe(&r)
        );
        assert!(r.residual_bound <= r.tolerance.abs);
        fallbacks += r.search.surface_fallbacks;
        let p = detect_points_3d(poly.vertices(), &opts()).unwrap();
        assert_eq!(
            p.group.name,
            expected,
            "{label} as points, trial {t}: {}",
            describe(&p)
        );
        if t == 0 && order > 1 {
            let mut v = poly.vertices().to_vec();
            let dir = DVec3::new(
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
            )
            .normalize();
            v[0] += dir * 0.01 * r.tolerance.radius;
            let faces: Vec<Vec<usize>> = poly
                .faces()
                .map(|f| f.iter().map(|&i| i as usize).collect())
                .collect();
            let bent = Polyhedron::new(v.clone(), faces).unwrap();
            let b = detect_polyhedron(&bent, &opts()).unwrap();
            assert!(
                b.group.order.unwrap() < order,
                "{label} bent: {}",
                describe(&b)
            );
            let bp = detect_points_3d(&v, &opts()).unwrap();
            assert!(
                bp.group.order.unwrap() < order,
                "{label} bent points: {}",
                describe(&bp)
            );
        }
    }
    fallbacks
}

/// [`check_solid`] where Algorithm 3a must order every tested axis itself (connected
/// convex surfaces: no fallback to Algorithm 2b with the faces checked).
fn check_convex(label: &str, expected: &str, solid: &Solid, trials: usize, seed: u64) {
    assert_eq!(
        check_solid(label, expected, solid, trials, seed),
        0,
        "{label}: 3a fell back"
    );
}

#[test]
fn platonic_and_archimedean_solids() {
    for (i, (name, group, verts)) in named_solids().into_iter().enumerate() {
        let solid = hull(&verts);
        assert_eq!(
            solid.vertices.len(),
            verts.len(),
            "{name}: every vertex on the hull"
        );
        check_convex(name, group, &solid, 3, 100 + i as u64);
    }
}

#[test]
fn archimedean_face_counts() {
    // The hulls have the solids' true faces (so the generators are right).
    let faces = |name: &str| {
        let (_, _, v) = named_solids().into_iter().find(|s| s.0 == name).unwrap();
        let h = hull(&v);
        let mut by_size = std::collections::BTreeMap::new();
        for f in &h.faces {
            *by_size.entry(f.len()).or_insert(0) += 1;
        }
        by_size.into_iter().collect::<Vec<_>>()
    };
    assert_eq!(faces("snub cube"), vec![(3, 32), (4, 6)]);
    assert_eq!(
        faces("truncated icosidodecahedron"),
        vec![(4, 30), (6, 20), (10, 12)]
    );
    assert_eq!(faces("truncated icosahedron"), vec![(5, 12), (6, 20)]);
    assert_eq!(faces("dodecahedron"), vec![(5, 12)]);
}

#[test]
fn prisms_antiprisms_pyramids_and_boxes() {
    for n in (3..=12).chain([15, 16, 24, 25, 36]) {
        check_convex(
            &format!("{n}-prism"),
            &format!("D{n}h"),
            &prism(n, 0.37),
            2,
            n as u64,
        );
        check_convex(
            &format!("{n}-antiprism"),
            &format!("D{n}d"),
            &antiprism(n, 0.37),
            2,
            50 + n as u64,
        );
        check_convex(
            &format!("{n}-pyramid"),
            &format!("C{n}v"),
            &pyramid(n, 1.3),
            2,
            99 + n as u64,
        );
    }
    check_convex("box", "D2h", &cuboid(1.0, 1.7, 2.3), 3, 7);
    check_convex("square box", "D4h", &cuboid(1.0, 1.0, 2.3), 3, 8);
    check_convex("cube box", "Oh", &cuboid(1.3, 1.3, 1.3), 3, 9);
}

#[test]
fn hulls_of_orbits_under_every_point_group() {
    let groups = [
        "C2", "C3", "C5", "C2v", "C3v", "C6v", "C2h", "C3h", "C4h", "S4", "S6", "S8", "D2", "D3",
        "D5", "D2h", "D4h", "D6h", "D2d", "D3d", "D5d", "Cs", "Ci", "T", "Td", "Th", "O", "Oh",
        "I", "Ih",
    ];
    let mut rng = rng(2024);
    for (i, g) in groups.iter().enumerate() {
        let gens = group_generators(g);
        let polyhedral = matches!(g.chars().next(), Some('T' | 'O' | 'I'));
        let seeds = random_seeds(&mut rng, if polyhedral { 1 } else { 3 });
        let solid = hull(&orbits(&gens, &seeds));
        let _ = check_solid(&format!("{g} orbit hull"), g, &solid, 2, 500 + i as u64);
    }
}

#[test]
fn non_convex_disconnected_and_self_intersecting_polyhedra() {
    let cube = hull(&named_solids()[1].2);
    // Two interpenetrating tetrahedra.
    let _ = check_solid("stella octangula", "Oh", &stella_octangula(), 2, 1);
    // A box in a box (the inner one seen from inside: reversed faces), then turned 45°.
    let inner = |turn: f64| {
        let q = glam::DQuat::from_rotation_z(turn);
        let mut s = cube.mapped(|p| q * p * 0.5);
        s.faces.iter_mut().for_each(|f| f.reverse());
        s
    };
    let _ = check_solid(
        "nested cubes",
        "Oh",
        &union(&[cube.clone(), inner(0.0)]),
        2,
        2,
    );
    // Turned by 45° the mirrors still agree; by 0.6 rad only the turns and σ_h do.
    let quarter = std::f64::consts::FRAC_PI_4;
    let _ = check_solid(
        "nested cubes at 45°",
        "D4h",
        &union(&[cube.clone(), inner(quarter)]),
        2,
        3,
    );
    let _ = check_solid(
        "nested cubes at 0.6",
        "C4h",
        &union(&[cube.clone(), inner(0.6)]),
        2,
        3,
    );
    // Genus 1: axes through the hole meet no face.
    let _ = check_solid(
        "square frame",
        "D4h",
        &picture_frame(1.0, 1.0, 0.5, 0.2),
        2,
        4,
    );
    let _ = check_solid(
        "rectangular frame",
        "D2h",
        &picture_frame(1.0, 1.6, 0.5, 0.2),
        2,
        5,
    );
    // Non-convex prisms over stars.
    let _ = check_solid("pentagram prism", "D5h", &extrude(&star(5, 0.4), 0.3), 2, 6);
    let _ = check_solid("hexagram prism", "D6h", &extrude(&star(6, 0.55), 0.3), 2, 7);
}

#[test]
fn irregular_hulls_are_c1() {
    let mut rng = rng(77);
    for t in 0..6 {
        let pts = random_seeds(&mut rng, 9 + 3 * t);
        let _ = check_solid("random hull", "C1", &hull(&pts), 1, t as u64);
    }
}

// ---------------------------------------------------------------------------------------
// Brute force: `support::oracles::face_preserving_isometries`.

fn detected(r: &Exact3dResult) -> HashSet<Vec<usize>> {
    r.elements().into_iter().map(|e| e.permutation).collect()
}

#[test]
fn brute_force_equals_the_detector_on_small_polyhedra() {
    let mut rng = rng(31);
    let mut cases: Vec<(String, Solid)> = vec![
        ("tetrahedron".into(), hull(&named_solids()[0].2)),
        ("octahedron".into(), hull(&named_solids()[2].2)),
        ("cube".into(), hull(&named_solids()[1].2)),
        ("box".into(), cuboid(1.0, 1.7, 2.3)),
        ("square box".into(), cuboid(1.0, 1.0, 2.3)),
        ("triangular prism".into(), prism(3, 0.37)),
        ("square antiprism".into(), antiprism(4, 0.37)),
        ("triangular antiprism".into(), antiprism(3, 0.37)),
        ("square pyramid".into(), pyramid(4, 1.3)),
        ("pentagonal pyramid".into(), pyramid(5, 1.3)),
        ("heptagonal pyramid".into(), pyramid(7, 0.8)),
        ("stella octangula".into(), stella_octangula()),
        (
            "bipyramid".into(),
            hull(&[
                DVec3::X,
                DVec3::new(-0.5, 0.866_025_403_784_438_6, 0.0),
                DVec3::new(-0.5, -0.866_025_403_784_438_6, 0.0),
                DVec3::Z * 1.4,
                -DVec3::Z * 1.4,
            ]),
        ),
    ];
    for g in ["C2v", "D2d", "S4", "C2h", "D2", "Cs", "C3v"] {
        let seeds = random_seeds(&mut rng, if g == "C3v" || g == "Cs" { 2 } else { 1 });
        let pts = orbits(&group_generators(g), &seeds);
        // (An orbit in a plane has no closed hull.)
        let h = hull(&pts);
        if pts.len() <= 8 && Polyhedron::new(h.vertices.clone(), h.faces.clone()).is_ok() {
            cases.push((format!("{g} orbit hull"), h));
        }
    }
    for t in 0..4 {
        cases.push((
            format!("random hull {t}"),
            hull(&random_seeds(&mut rng, 5 + t)),
        ));
    }
    // Hulls of a few points of the lattice {−1, 0, 1}³: accidental symmetries, coplanar faces.
    let mut lattice = 0;
    while lattice < 24 {
        let mut pts: Vec<DVec3> = Vec::new();
        while pts.len() < 4 + lattice % 5 {
            let mut c = || rng.random_range(-1..=1) as f64;
            let p = DVec3::new(c(), c(), c());
            if !pts.contains(&p) {
                pts.push(p);
            }
        }
        let h = hull(&pts);
        if h.vertices.len() <= 8 && Polyhedron::new(h.vertices.clone(), h.faces.clone()).is_ok() {
            cases.push((format!("lattice hull {lattice}"), h));
            lattice += 1;
        }
    }
    // A triangular prism with one square face split: faces break its D3h to C2v... or less.
    let mut split = prism(3, 0.5);
    let q = split.faces.remove(2);
    split.faces.push(vec![q[0], q[1], q[2]]);
    split.faces.push(vec![q[0], q[2], q[3]]);
    cases.push(("split prism".into(), split));
    for (label, solid) in cases {
        let moved = solid.mapped(random_motion(&mut rng));
        let poly = read_obj(&moved.obj_6_digits()).unwrap();
        let faces: Vec<Vec<usize>> = poly
            .faces()
            .map(|f| f.iter().map(|&v| v as usize).collect())
            .collect();
        let r = detect_polyhedron(&poly, &opts()).unwrap();
        let truth = face_preserving_isometries(poly.vertices(), Some(&faces), opts().eps);
        assert_eq!(detected(&r), truth, "{label}: {}", describe(&r));
        assert_eq!(r.group.order, Some(truth.len()));
        // The bare vertices, without faces.
        let p = detect_points_3d(poly.vertices(), &opts()).unwrap();
        let truth = face_preserving_isometries(poly.vertices(), None, opts().eps);
        assert_eq!(detected(&p), truth, "{label} as points: {}", describe(&p));
    }
}

// ---------------------------------------------------------------------------------------
// Bad input: typed errors, no panic.

#[test]
fn bad_polyhedra_and_point_sets_are_typed_errors() {
    let cube = hull(&named_solids()[1].2);
    let mut open = cube.clone();
    open.faces.pop();
    assert!(matches!(open_err(&open), PolyhedronError::OpenEdge { .. }));
    let mut flipped = cube.clone();
    flipped.faces[2].reverse();
    assert!(matches!(
        open_err(&flipped),
        PolyhedronError::InconsistentOrientation { .. }
    ));
    let mut nm = cube.clone();
    // A fin: a triangle on an existing edge, glued to a second triangle back to back.
    let (a, b) = (cube.faces[0][0], cube.faces[0][1]);
    nm.vertices.push(DVec3::new(5.0, 5.0, 5.0));
    let x = nm.vertices.len() - 1;
    nm.faces.push(vec![a, b, x]);
    nm.faces.push(vec![b, a, x]);
    assert!(matches!(
        open_err(&nm),
        PolyhedronError::NonManifoldEdge { count: 4, .. }
    ));
    let mut nan = cube.clone();
    nan.vertices[3].z = f64::NAN;
    assert_eq!(open_err(&nan), PolyhedronError::NonFinite { vertex: 3 });
    let flat = Solid {
        vertices: vec![DVec3::ZERO, DVec3::X, DVec3::X * 2.0, DVec3::Y],
        faces: vec![vec![0, 1, 2], vec![0, 2, 1]],
    };
    assert!(matches!(
        open_err(&flat),
        PolyhedronError::DegenerateFace { .. }
    ));
    // The reader says which line.
    let text = open.obj_6_digits();
    match read_obj(&text).unwrap_err() {
        Error::Mesh(MeshError {
            position,
            error: PolyhedronError::OpenEdge { face, .. },
            ..
        }) => {
            assert_eq!(position.line, cube.vertices.len() + face + 1);
        }
        e => panic!("{e}"),
    }
    let nan_text = "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n";
    assert!(matches!(read_obj(nan_text), Err(Error::Format(_))));
    // Points: one point, none, NaN, all equal.
    assert!(matches!(
        detect_points_3d(&[DVec3::ONE], &opts()),
        Err(Error::Geometry(GeometryError::TooFewVertices { .. }))
    ));
    assert!(matches!(
        detect_points_3d(&[], &opts()),
        Err(Error::Geometry(GeometryError::Empty))
    ));
    assert!(matches!(
        detect_points_3d(&[DVec3::ONE, DVec3::new(0.0, f64::NAN, 0.0)], &opts()),
        Err(Error::Geometry(GeometryError::NonFinite { .. }))
    ));
    assert!(matches!(
        detect_points_3d(&[DVec3::ONE; 3], &opts()),
        Err(Error::Geometry(GeometryError::ZeroExtent))
    ));
    let bad = ExactOptions::with_eps(2.0);
    assert!(matches!(
        detect_polyhedron(&cube.polyhedron(), &bad),
        Err(Error::Option(_))
    ));
}

fn open_err(s: &Solid) -> PolyhedronError {
    Polyhedron::new(s.vertices.clone(), s.faces.clone()).unwrap_err()
}
