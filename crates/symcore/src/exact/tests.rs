//! Oracle tests: planted symmetry under random rigid motions and 6-digit round-off,
//! perturbations beyond tolerance, regular polygons, point-set rings, 3D axial cases.

use super::*;
use crate::geometry::min_enclosing_circle;
use crate::shape::Ring;
use glam::{DQuat, DVec2, DVec3};
use std::f64::consts::{PI, TAU};

use crate::splitmix::SplitMix64 as Rng;

/// Rounds to 6 significant digits, as the paper's OBJ files are written.
fn sig6(v: f64) -> f64 {
    format!("{v:.5e}").parse().unwrap_or(v)
}

/// `count` values in `[lo, hi]` at least `sep` apart from each other (rejection sampling).
fn separated(rng: &mut Rng, count: usize, lo: f64, hi: f64, sep: f64) -> Vec<f64> {
    'again: loop {
        let v: Vec<f64> = (0..count).map(|_| rng.range(lo, hi)).collect();
        for i in 0..count {
            for j in 0..i {
                if (v[i] - v[j]).abs() < sep {
                    continue 'again;
                }
            }
        }
        return v;
    }
}

/// Vertices (polar, about the origin) of a random star-shaped polygon whose group is
/// exactly C_k (`mirror = false`) or D_k: a random fundamental domain repeated.
fn planted_polar(rng: &mut Rng, k: usize, mirror: bool) -> Vec<(f64, f64)> {
    let sector = TAU / k as f64;
    loop {
        let mut dom: Vec<(f64, f64)> = Vec::new(); // (angle within sector, radius)
        if mirror {
            let half = sector / 2.0;
            let off = rng.below(3) + usize::from(k <= 2); // off-axis points in (0, half)
            let on0 = rng.below(2) == 1;
            let on1 = rng.below(2) == 1;
            let count = off + usize::from(on0) + usize::from(on1);
            if count == 0 {
                continue;
            }
            let radii = separated(rng, count, 0.35, 1.0, 0.04);
            // Off-axis angles away from the axes and from half/2 (which would add symmetry).
            let angles = separated(rng, off, 0.12 * half, 0.88 * half, 0.1 * half);
            if angles.iter().any(|a| (a - half / 2.0).abs() < 0.06 * half) {
                continue;
            }
            let mut ri = radii.into_iter();
            let mut pts: Vec<(f64, f64)> = Vec::new();
            if on0 {
                pts.push((0.0, ri.next().unwrap_or(1.0)));
            }
            for &a in &angles {
                let r = ri.next().unwrap_or(1.0);
                pts.push((a, r));
                pts.push((sector - a, r));
            }
            if on1 {
                pts.push((half, ri.next().unwrap_or(1.0)));
            }
            dom = pts;
        } else {
            let m = if k == 1 {
                4 + rng.below(3)
            } else {
                2 + rng.below(3)
            };
            let radii = separated(rng, m, 0.35, 1.0, 0.04);
            let angles = separated(rng, m, 0.02 * sector, 0.98 * sector, 0.08 * sector);
            // A mirror needs all angles congruent mod sector/2: keep them away from that.
            let a0 = angles[0];
            if angles.iter().skip(1).all(|a| {
                let d = (a - a0).rem_euclid(sector / 2.0);
                d.min(sector / 2.0 - d) < 0.05 * sector
            }) {
                continue;
            }
            for (a, r) in angles.into_iter().zip(radii) {
                dom.push((a, r));
            }
        }
        dom.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut all = Vec::new();
        for j in 0..k {
            for &(a, r) in &dom {
                all.push((a + sector * j as f64, r));
            }
        }
        if all.len() < 3 {
            continue;
        }
        if k == 1 {
            // C1/D1: radii about the vertex mean must stay distinct for the group to be exact.
            let pts: Vec<DVec2> = all.iter().map(|&(a, r)| DVec2::from_angle(a) * r).collect();
            let mean = pts.iter().copied().sum::<DVec2>() / pts.len() as f64;
            let d: Vec<f64> = pts.iter().map(|p| p.distance(mean)).collect();
            let close = (0..d.len()).any(|i| (0..i).any(|j| (d[i] - d[j]).abs() < 0.02));
            if close && !mirror {
                continue;
            }
        }
        return all;
    }
}

/// A random similarity, a random start vertex and orientation, then 6-digit round-off.
fn place(rng: &mut Rng, pts: &[DVec2]) -> Vec<DVec2> {
    let angle = rng.range(0.0, TAU);
    let scale = rng.range(0.5, 20.0);
    let shift = DVec2::new(rng.range(-5.0, 5.0), rng.range(-5.0, 5.0)) * scale;
    let mut out: Vec<DVec2> = pts
        .iter()
        .map(|&p| {
            let q = DVec2::from_angle(angle).rotate(p) * scale + shift;
            DVec2::new(sig6(q.x), sig6(q.y))
        })
        .collect();
    let start = rng.below(out.len());
    out.rotate_left(start);
    if rng.below(2) == 1 {
        out.reverse();
    }
    out
}

fn name(k: usize, mirror: bool) -> String {
    format!("{}{k}", if mirror { "D" } else { "C" })
}

fn polar_to_xy(polar: &[(f64, f64)]) -> Vec<DVec2> {
    polar
        .iter()
        .map(|&(a, r)| DVec2::from_angle(a) * r)
        .collect()
}

/// Checks the operations against the brute-force geometric meaning of each one.
fn check_operations(points: &[DVec2], r: &ExactResult) {
    let c = DVec2::new(r.center[0], r.center[1]);
    for op in &r.operations() {
        let map = match op.kind {
            OperationKind::Rotation => crate::geometry::rotate_about(c, op.angle_deg.to_radians()),
            OperationKind::Reflection => crate::geometry::reflect_across_line(
                c,
                DVec2::new(op.direction[0], op.direction[1]),
            )
            .unwrap(),
        };
        let mut seen = vec![false; points.len()];
        for (i, &p) in points.iter().enumerate() {
            let j = op.permutation[i];
            assert!(!std::mem::replace(&mut seen[j], true), "not a bijection");
            let d = map.transform_point2(p).distance(points[j]);
            assert!(
                d <= r.tolerance.abs * (1.0 + 1e-9),
                "{d} > {}",
                r.tolerance.abs
            );
            assert!(d <= op.max_residual + 1e-12);
        }
        assert!(op.max_residual <= r.residual_bound + 1e-12);
    }
}

#[test]
fn planted_polygons_give_exactly_their_group() {
    let opts = ExactOptions::default();
    let mut rng = Rng(2026);
    let mut checked = 0;
    for seed in 0..2400 {
        let k = 1 + seed % 24;
        let mirror = (seed / 24) % 2 == 1;
        let polar = planted_polar(&mut rng, k, mirror);
        let pts = place(&mut rng, &polar_to_xy(&polar));
        let shape = Shape::polygon(pts.clone());
        let r = detect_shape(&shape, &opts).unwrap();
        assert_eq!(
            r.group.name,
            name(k, mirror),
            "seed {seed}: {} vertices",
            pts.len()
        );
        assert_eq!(r.group.order, if mirror { 2 * k } else { k });
        assert_eq!(r.operations().len(), r.group.order - 1);
        if seed % 10 == 0 {
            check_operations(&pts, &r);
        }
        checked += 1;
    }
    assert_eq!(checked, 2400);
}

#[test]
fn planted_polygons_perturbed_by_one_percent_are_c1() {
    let opts = ExactOptions::default();
    let mut rng = Rng(99);
    for seed in 0..600 {
        let k = 2 + seed % 23;
        let mirror = seed % 2 == 1;
        let polar = planted_polar(&mut rng, k, mirror);
        if polar.len() < 8 {
            continue;
        }
        let mut xy = polar_to_xy(&polar);
        for p in &mut xy {
            *p += DVec2::from_angle(rng.range(0.0, TAU)) * 0.01;
        }
        let pts = place(&mut rng, &xy);
        let r = detect_shape(&Shape::polygon(pts), &opts).unwrap();
        assert_eq!(r.group.name, "C1", "seed {seed} k {k}");
    }
}

#[test]
fn regular_polygons_up_to_1000_are_dihedral() {
    let opts = ExactOptions::default();
    let mut rng = Rng(5);
    let sizes: Vec<usize> = (3..=40)
        .chain([64, 97, 120, 360, 500, 720, 997, 1000])
        .collect();
    for n in sizes {
        let polar: Vec<(f64, f64)> = (0..n).map(|i| (TAU * i as f64 / n as f64, 1.0)).collect();
        let pts = place(&mut rng, &polar_to_xy(&polar));
        let r = detect_shape(&Shape::polygon(pts.clone()), &opts).unwrap();
        assert_eq!(r.group.name, format!("D{n}"), "n = {n}");
        assert_eq!(r.mirror_count, n);
        if n <= 40 {
            check_operations(&pts, &r);
        }
    }
}

#[test]
fn rectangles_parallelograms_and_stars() {
    let opts = ExactOptions::default();
    let poly =
        |v: &[(f64, f64)]| Shape::polygon(v.iter().map(|&(x, y)| DVec2::new(x, y)).collect());
    let g = |s: &Shape| detect_shape(s, &opts).unwrap().group.name;
    assert_eq!(
        g(&poly(&[(0.0, 0.0), (3.0, 0.0), (3.0, 1.0), (0.0, 1.0)])),
        "D2"
    );
    assert_eq!(
        g(&poly(&[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)])),
        "D4"
    );
    assert_eq!(
        g(&poly(&[(0.0, 0.0), (3.0, 0.0), (4.0, 1.0), (1.0, 1.0)])),
        "C2"
    );
    // rhombus: D2 with axes through vertices
    assert_eq!(
        g(&poly(&[(0.0, -1.0), (2.0, 0.0), (0.0, 1.0), (-2.0, 0.0)])),
        "D2"
    );
    // isosceles trapezoid: D1 with the axis through edge midpoints
    let trap = poly(&[(0.0, 0.0), (4.0, 0.0), (3.0, 1.0), (1.0, 1.0)]);
    let r = detect_shape(&trap, &opts).unwrap();
    assert_eq!(r.group.name, "D1");
    assert_eq!(r.operations()[0].permutation, vec![1, 0, 3, 2]);
    assert!(r.operations()[0].direction[0].abs() < 1e-9, "vertical axis");
    // kite: D1 with the axis through two vertices
    let kite = poly(&[(0.0, 2.0), (-1.0, 0.0), (0.0, -1.0), (1.0, 0.0)]);
    let r = detect_shape(&kite, &opts).unwrap();
    assert_eq!(r.group.name, "D1");
    assert_eq!(r.operations()[0].permutation, vec![0, 3, 2, 1]);
    // star polygons {n/m}: self-intersecting, the vertex order winds m times
    for (n, m) in [(5, 2), (7, 2), (7, 3), (8, 3), (12, 5)] {
        let pts: Vec<DVec2> = (0..n)
            .map(|i| DVec2::from_angle(TAU * (i * m) as f64 / n as f64) * 3.0)
            .collect();
        let r = detect_shape(&Shape::polygon(pts.clone()), &opts).unwrap();
        assert_eq!(r.group.name, format!("D{n}"), "{{{n}/{m}}}");
        check_operations(&pts, &r);
    }
    // concave star (alternating radii), and a pinwheel (C6)
    let star: Vec<DVec2> = (0..12)
        .map(|i| DVec2::from_angle(TAU * i as f64 / 12.0) * if i % 2 == 0 { 2.0 } else { 0.8 })
        .collect();
    assert_eq!(g(&Shape::polygon(star)), "D6");
    let wheel: Vec<DVec2> = (0..12)
        .map(|i| {
            let a = TAU * (i / 2) as f64 / 6.0 + if i % 2 == 1 { 0.35 } else { 0.0 };
            DVec2::from_angle(a) * if i % 2 == 0 { 2.0 } else { 0.8 }
        })
        .collect();
    assert_eq!(g(&Shape::polygon(wheel)), "C6");
}

#[test]
fn tolerance_finds_six_digits_and_rejects_one_percent() {
    // A regular 7-gon far from the origin, written with 6 significant digits.
    let pts: Vec<DVec2> = (0..7)
        .map(|i| {
            let q = DVec2::from_angle(TAU * i as f64 / 7.0) * 10.0 + DVec2::new(300.0, -200.0);
            DVec2::new(sig6(q.x), sig6(q.y))
        })
        .collect();
    let opts = ExactOptions::default();
    assert_eq!(
        detect_shape(&Shape::polygon(pts.clone()), &opts)
            .unwrap()
            .group
            .name,
        "D7"
    );
    let mut bent = pts.clone();
    bent[3] += DVec2::new(0.1, 0.0); // 1 % of the radius
    assert_eq!(
        detect_shape(&Shape::polygon(bent.clone()), &opts)
            .unwrap()
            .group
            .name,
        "C1"
    );
    // A 5 % tolerance swallows the 1 % bend.
    let loose = ExactOptions::with_eps(0.05);
    assert_eq!(
        detect_shape(&Shape::polygon(bent), &loose)
            .unwrap()
            .group
            .name,
        "D7"
    );
    // Moved radially, vertex 3 keeps its own mirror: D1, with the axis through vertex 3.
    let c = DVec2::new(300.0, -200.0);
    let mut radial = pts.clone();
    radial[3] = c + (pts[3] - c) * 1.01;
    let r = detect_shape(&Shape::polygon(radial), &opts).unwrap();
    assert_eq!(r.group.name, "D1");
    assert_eq!(r.operations()[0].permutation[3], 3);
}

#[test]
fn bad_input_is_a_typed_error() {
    let opts = ExactOptions::default();
    let nan = Shape::polygon(vec![DVec2::ZERO, DVec2::X, DVec2::new(f64::NAN, 1.0)]);
    assert!(matches!(
        detect_shape(&nan, &opts),
        Err(Error::Geometry(GeometryError::NonFinite {
            ring: 0,
            vertex: 2
        }))
    ));
    let two = Shape::polygon(vec![DVec2::ZERO, DVec2::X]);
    assert!(matches!(
        detect_shape(&two, &opts),
        Err(Error::Geometry(GeometryError::TooFewVertices { .. }))
    ));
    assert!(matches!(
        detect_shape(&Shape::default(), &opts),
        Err(Error::Geometry(_))
    ));
    let same = [DVec2::ONE; 4];
    assert!(matches!(
        detect_points_2d(&same, &opts),
        Err(Error::Geometry(GeometryError::ZeroExtent))
    ));
    assert!(matches!(
        detect_points_2d(
            &[DVec2::ONE, DVec2::new(f64::INFINITY, 0.0), DVec2::ZERO],
            &opts
        ),
        Err(Error::Geometry(GeometryError::NonFinite { vertex: 1, .. }))
    ));
    assert!(matches!(
        detect_points_2d(&[DVec2::ONE, DVec2::ZERO], &opts),
        Err(Error::Geometry(GeometryError::TooFewVertices {
            count: 2,
            ..
        }))
    ));
    let square = Shape::polygon(vec![DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y]);
    for eps in [0.0, -1.0, 1.0, 2.0, f64::NAN, f64::INFINITY] {
        let e = detect_shape(&square, &ExactOptions::with_eps(eps)).unwrap_err();
        assert!(
            matches!(e, Error::Option(OptionError { name: "eps", .. })),
            "{eps}"
        );
    }
    let o = ExactOptions {
        angle_tol_deg: f64::NAN,
        ..ExactOptions::default()
    };
    assert!(detect_shape(&square, &o).is_err());
    let pts = [DVec3::X, DVec3::Y, DVec3::Z];
    for dir in [DVec3::ZERO, DVec3::new(f64::NAN, 0.0, 1.0)] {
        assert!(matches!(
            detect_axial_3d(&pts, DVec3::ZERO, dir, &opts),
            Err(Error::Option(OptionError { name: "axis", .. }))
        ));
    }
    assert!(certify_mirror(&square, DVec2::ZERO, DVec2::ZERO, 1e-3).is_err());
    assert!(certify_mirror(&square, DVec2::ZERO, DVec2::X, 0.0).is_err());
    assert!(certify_mirror(&nan, DVec2::ZERO, DVec2::X, 1e-3).is_err());
}

#[test]
fn listing_is_capped_but_the_group_is_whole() {
    let pts: Vec<DVec2> = (0..200)
        .map(|i| DVec2::from_angle(TAU * i as f64 / 200.0))
        .collect();
    let opts = ExactOptions {
        max_listed_operations: 3,
        ..ExactOptions::default()
    };
    let r = detect_shape(&Shape::polygon(pts.clone()), &opts).unwrap();
    assert_eq!(
        (r.group.order, r.operations_total, r.operations().len()),
        (400, 399, 3)
    );
    // the generators are kept: the 1.8° rotation and a mirror
    assert!(
        r.operations()
            .iter()
            .any(|o| o.kind == OperationKind::Rotation && (o.angle_deg - 1.8).abs() < 1e-9)
    );
    assert!(
        r.operations()
            .iter()
            .any(|o| o.kind == OperationKind::Reflection)
    );
    check_operations(&pts, &r);
}

/// A random point set with group C_k / D_k: orbits of random points, optionally the centre.
fn planted_points(rng: &mut Rng, k: usize, mirror: bool, centre: bool) -> Vec<DVec2> {
    let orbits = 1 + rng.below(4);
    let radii = separated(rng, orbits, 0.3, 1.0, 0.05);
    let sector = TAU / k as f64;
    let mut pts = Vec::new();
    for (o, &r) in radii.iter().enumerate() {
        // Orbit 0 of a C_k set is chiral (two points per sector); the others random.
        // (a = sector/4 would make a mirrored orbit a regular 2k-gon, and a = 0.2·sector
        // would give the chiral orbit's two 10-gons a common mirror)
        let a = rng.range(0.06, 0.16) * sector;
        for j in 0..k {
            let base = sector * j as f64;
            if mirror {
                pts.push(DVec2::from_angle(base + a) * r);
                pts.push(DVec2::from_angle(base - a) * r);
            } else {
                pts.push(DVec2::from_angle(base + a) * r);
                if o == 0 {
                    pts.push(DVec2::from_angle(base + 0.7 * sector) * (r + 0.03));
                }
            }
        }
    }
    if centre {
        pts.push(DVec2::ZERO);
    }
    pts
}

fn shuffle<T>(rng: &mut Rng, v: &mut [T]) {
    for i in (1..v.len()).rev() {
        let j = rng.below(i + 1);
        v.swap(i, j);
    }
}

#[test]
fn planted_point_sets_give_exactly_their_group() {
    let opts = ExactOptions::default();
    let mut rng = Rng(31);
    for seed in 0..1200 {
        let k = 1 + seed % 24;
        let mirror = (seed / 24) % 2 == 1;
        let centre = (seed / 48) % 2 == 1;
        let mut pts = planted_points(&mut rng, k, mirror, centre);
        if pts.len() < 3 {
            continue;
        }
        let mut placed = place(&mut rng, &pts);
        shuffle(&mut rng, &mut placed);
        pts = placed;
        let r = detect_points_2d(&pts, &opts).unwrap();
        let expect = if k == 1 && !mirror && pts.len() < 3 {
            "C1".into()
        } else {
            name(k, mirror)
        };
        assert_eq!(
            r.group.name,
            expect,
            "seed {seed} k {k} centre {centre} n {}",
            pts.len()
        );
        if seed % 10 == 0 {
            check_operations(&pts, &r);
        }
        // Perturbed by 1 %: no symmetry left.
        if pts.len() >= 8 {
            let radius = r.tolerance.radius;
            let bent: Vec<DVec2> = pts
                .iter()
                .map(|&p| p + DVec2::from_angle(rng.range(0.0, TAU)) * 0.01 * radius)
                .collect();
            assert_eq!(
                detect_points_2d(&bent, &opts).unwrap().group.name,
                "C1",
                "seed {seed}"
            );
        }
    }
}

#[test]
fn rings_with_different_groups_meet_at_their_gcd() {
    let opts = ExactOptions::default();
    let ring = |n: usize, r: f64, phase_deg: f64| -> Vec<DVec2> {
        (0..n)
            .map(|i| DVec2::from_angle(TAU * i as f64 / n as f64 + phase_deg.to_radians()) * r)
            .collect()
    };
    // hexagon (D6) + square (D4) sharing the x axis as a mirror → D2, with the centre point
    let mut pts = ring(6, 2.0, 0.0);
    pts.extend(ring(4, 1.0, 0.0));
    pts.push(DVec2::ZERO);
    let r = detect_points_2d(&pts, &opts).unwrap();
    assert_eq!(r.group.name, "D2");
    assert!(r.operations().iter().all(|o| o.permutation[10] == 10));
    check_operations(&pts, &r);
    // turn the square by 10°: the mirrors no longer agree → C2
    let mut pts = ring(6, 2.0, 0.0);
    pts.extend(ring(4, 1.0, 10.0));
    assert_eq!(detect_points_2d(&pts, &opts).unwrap().group.name, "C2");
    // 12-gon + 8-gon + triangle → gcd(12, 8, 3) = 1 but all share the x axis → D1
    let mut pts = ring(12, 3.0, 0.0);
    pts.extend(ring(8, 2.0, 0.0));
    pts.extend(ring(3, 1.0, 0.0));
    assert_eq!(detect_points_2d(&pts, &opts).unwrap().group.name, "D1");
    // 12-gon + 8-gon → D4
    let mut pts = ring(12, 3.0, 0.0);
    pts.extend(ring(8, 2.0, 0.0));
    assert_eq!(detect_points_2d(&pts, &opts).unwrap().group.name, "D4");
}

#[test]
fn multi_ring_shapes_map_rings_to_rings() {
    let opts = ExactOptions::default();
    let rect = |x0: f64, y0: f64, x1: f64, y1: f64| {
        Ring::closed(vec![
            DVec2::new(x0, y0),
            DVec2::new(x1, y0),
            DVec2::new(x1, y1),
            DVec2::new(x0, y1),
        ])
    };
    // A facade: wall + door in the middle + two windows placed symmetrically → D1.
    let facade = |shift: f64| {
        Shape::new(vec![
            rect(0.0, 0.0, 10.0, 6.0),
            rect(4.0, 0.5, 6.0, 3.0),
            rect(1.0, 3.5, 3.0, 5.0),
            rect(7.0 + shift, 3.5, 9.0 + shift, 5.0),
        ])
    };
    let r = detect_shape(&facade(0.0), &opts).unwrap();
    assert_eq!(
        (r.algorithm, r.group.name.as_str()),
        (Algorithm::MultiRing, "D1")
    );
    // the mirror maps the left window (ring 2, vertices 8..12) onto the right one (12..16)
    assert!((8..12).all(|v| (12..16).contains(&r.operations()[0].permutation[v])));
    // one window moved: the mirror breaks → C1
    assert_eq!(detect_shape(&facade(0.2), &opts).unwrap().group.name, "C1");
    // Four congruent triangles around the centre, each starting at a different vertex,
    // plus a square hole: C4 (the petals are chiral).
    let petal = |j: usize, start: usize| {
        let base = [
            DVec2::new(2.0, 0.0),
            DVec2::new(3.0, 0.2),
            DVec2::new(2.5, 1.0),
        ];
        let mut v: Vec<DVec2> = base
            .iter()
            .map(|&p| DVec2::from_angle(TAU * j as f64 / 4.0).rotate(p))
            .collect();
        v.rotate_left(start);
        Ring::closed(v)
    };
    let mut rings: Vec<Ring> = (0..4).map(|j| petal(j, j % 3)).collect();
    rings.push(rect(-1.0, -1.0, 1.0, 1.0));
    let r = detect_shape(&Shape::new(rings), &opts).unwrap();
    assert_eq!(r.group.name, "C4");
    // Vertex sets that agree but edges that do not: a square whose two rings join
    // the same four corners differently is not symmetric under the quarter turn.
    let zig = Shape::new(vec![
        Ring::open(vec![
            DVec2::new(1.0, 0.0),
            DVec2::new(0.0, 1.0),
            DVec2::new(-1.0, 0.0),
        ]),
        Ring::open(vec![DVec2::new(0.0, -1.0), DVec2::new(0.3, -0.3)]),
    ]);
    let r = detect_shape(&zig, &opts).unwrap();
    assert!(r.group.order <= 2, "{}", r.group.name);
}

#[test]
fn planted_axial_3d_groups() {
    let opts = ExactOptions::default();
    let mut rng = Rng(77);
    for seed in 0..400 {
        let k = 1 + seed % 16;
        let mirror = (seed / 16) % 2 == 1;
        let on_axis = seed % 3 == 0;
        let sector = TAU / k as f64;
        let mut local = Vec::new();
        let layers = 1 + rng.below(3);
        let radii = separated(&mut rng, layers, 0.3, 1.0, 0.05);
        for (l, &r) in radii.iter().enumerate() {
            let z = rng.range(-1.0, 1.0);
            let a = rng.range(0.06, 0.16) * sector;
            for j in 0..k {
                let base = sector * j as f64;
                local.push(DVec3::new(r * (base + a).cos(), r * (base + a).sin(), z));
                if mirror {
                    local.push(DVec3::new(r * (base - a).cos(), r * (base - a).sin(), z));
                } else if l == 0 {
                    let b = base + 0.7 * sector;
                    local.push(DVec3::new(1.1 * r * b.cos(), 1.1 * r * b.sin(), z + 0.3));
                }
            }
        }
        if on_axis {
            local.push(DVec3::new(0.0, 0.0, 0.5));
        }
        if local.len() < 3 {
            continue;
        }
        let q = DQuat::from_euler(
            glam::EulerRot::ZYX,
            rng.range(0.0, TAU),
            rng.range(0.0, PI),
            rng.range(0.0, TAU),
        );
        let shift = DVec3::new(
            rng.range(-3.0, 3.0),
            rng.range(-3.0, 3.0),
            rng.range(-3.0, 3.0),
        );
        let r6 = |v: DVec3| DVec3::new(sig6(v.x), sig6(v.y), sig6(v.z));
        let mut world: Vec<DVec3> = local.iter().map(|&p| r6(q * p + shift)).collect();
        shuffle(&mut rng, &mut world);
        let axis_point = r6(shift);
        let axis_dir = r6(q * DVec3::Z);
        let r = detect_axial_3d(&world, axis_point, axis_dir, &opts).unwrap();
        let expect = format!("C{k}{}", if mirror { "v" } else { "" });
        assert_eq!(r.group.name, expect, "seed {seed}");
        assert_eq!(r.rotation_order, k);
        assert_eq!(r.mirror_count, if mirror { k } else { 0 });
        // brute-force meaning of each listed operation
        for op in &r.operations() {
            for (i, &p) in world.iter().enumerate() {
                let v = p - axis_point;
                let img = match op.kind {
                    OperationKind::Rotation => {
                        DQuat::from_axis_angle(axis_dir.normalize(), op.angle_deg.to_radians()) * v
                    }
                    OperationKind::Reflection => {
                        let nrm = DVec3::from_slice(op.normal.as_deref().unwrap());
                        v - 2.0 * v.dot(nrm) * nrm
                    }
                };
                let d = (img + axis_point).distance(world[op.permutation[i]]);
                assert!(d <= r.tolerance.abs, "seed {seed}: {d}");
            }
        }
        // A wrong axis (tilted by 2°) loses the symmetry unless it is trivial anyway.
        if k >= 3 {
            let tilted = DQuat::from_axis_angle(q * DVec3::X, 2f64.to_radians()) * axis_dir;
            let r = detect_axial_3d(&world, axis_point, tilted, &opts).unwrap();
            assert_eq!(r.rotation_order, 1, "seed {seed}");
        }
    }
}

#[test]
fn certificates_of_given_mirrors() {
    let mut rng = Rng(8);
    for seed in 0..200 {
        let k = 1 + seed % 8;
        let polar = planted_polar(&mut rng, k, true);
        let pts = place(&mut rng, &polar_to_xy(&polar));
        let shape = Shape::polygon(pts.clone());
        let r = detect_shape(&shape, &ExactOptions::default()).unwrap();
        let op = r
            .operations()
            .into_iter()
            .find(|o| o.kind == OperationKind::Reflection)
            .unwrap();
        let c = DVec2::new(op.point[0], op.point[1]);
        let d = DVec2::new(op.direction[0], op.direction[1]);
        let cert = certify_mirror(&shape, c, d, r.tolerance.abs).unwrap();
        assert!(cert.holds, "seed {seed}");
        assert_eq!(cert.permutation, op.permutation);
        assert!(cert.max_residual <= r.tolerance.abs);
        // the same line turned by 3° is no mirror
        let bad = certify_mirror(
            &shape,
            c,
            DVec2::from_angle(0.05).rotate(d),
            r.tolerance.abs,
        )
        .unwrap();
        assert!(!bad.holds);
    }
    // points mirror but edges do not: the two diagonals of a square as polylines vs a Z
    let z = Shape::new(vec![Ring::open(vec![
        DVec2::new(-1.0, 1.0),
        DVec2::new(1.0, 1.0),
        DVec2::new(-1.0, -1.0),
        DVec2::new(1.0, -1.0),
    ])]);
    let cert = certify_mirror(&z, DVec2::ZERO, DVec2::Y, 1e-9).unwrap();
    assert!(
        !cert.holds,
        "the Z is not mirror-symmetric about the y axis"
    );
    assert!(
        !certify_mirror(&z, DVec2::ZERO, DVec2::new(1.0, 0.0), 1e-9)
            .unwrap()
            .holds
    );
    assert!(
        detect_shape(&z, &ExactOptions::default())
            .unwrap()
            .group
            .name
            == "C2"
    );
}

#[test]
fn results_are_deterministic_and_serialise() {
    let pts: Vec<DVec2> = (0..5)
        .map(|i| DVec2::from_angle(TAU * i as f64 / 5.0))
        .collect();
    let a = detect_shape(&Shape::polygon(pts.clone()), &ExactOptions::default()).unwrap();
    let b = detect_shape(&Shape::polygon(pts), &ExactOptions::default()).unwrap();
    assert_eq!(a, b);
    let json = serde_json::to_value(&a).unwrap();
    assert_eq!(json["group"]["name"], "D5");
    assert_eq!(json["group"]["order"], 10);
    assert_eq!(json["operations"][0]["type"], "rotation");
    assert!((json["operations"][0]["angle_deg"].as_f64().unwrap() - 72.0).abs() < 1e-9);
    assert_eq!(json["operations"][4]["type"], "reflection");
    assert!(json["tolerance"]["abs"].as_f64().unwrap() > 0.0);
}

/// Brute-force oracle: the least-squares orthogonal map about the vertex mean that sends
/// every `a[i]` to `b[σ(i)]` (`det = +1` rotation, `-1` reflection), and its largest miss.
fn fitted_residual(points: &[DVec2], sigma: &[usize], reflect: bool) -> f64 {
    let c = points.iter().copied().sum::<DVec2>() / points.len() as f64;
    let (mut s1, mut s2) = (0.0, 0.0);
    for (i, &j) in sigma.iter().enumerate() {
        let (a, b) = (points[i] - c, points[j] - c);
        if reflect {
            s1 += a.x * b.x - a.y * b.y;
            s2 += a.y * b.x + a.x * b.y;
        } else {
            s1 += a.dot(b);
            s2 += a.perp_dot(b);
        }
    }
    let t = s2.atan2(s1);
    let (sn, cs) = t.sin_cos();
    let g = |a: DVec2| {
        if reflect {
            DVec2::new(cs * a.x + sn * a.y, sn * a.x - cs * a.y)
        } else {
            DVec2::new(cs * a.x - sn * a.y, sn * a.x + cs * a.y)
        }
    };
    sigma
        .iter()
        .enumerate()
        .map(|(i, &j)| g(points[i] - c).distance(points[j] - c))
        .fold(0.0, f64::max)
}

/// `(rotations incl. identity, reflections)` among the correspondences, by brute force.
fn brute_counts(points: &[DVec2], sigmas: &[Vec<usize>], tol: f64) -> (usize, usize) {
    let mut rot = 0;
    let mut refl = 0;
    for s in sigmas {
        if fitted_residual(points, s, false) <= tol {
            rot += 1;
        }
        if fitted_residual(points, s, true) <= tol {
            refl += 1;
        }
    }
    (rot, refl)
}

fn brute_name((rot, refl): (usize, usize)) -> String {
    assert!(
        refl == 0 || refl == rot,
        "not a dihedral count: {rot} rotations, {refl} mirrors"
    );
    name(rot, refl > 0)
}

#[test]
fn small_polygons_match_brute_force_over_dihedral_relabelings() {
    let opts = ExactOptions::default();
    let mut rng = Rng(77);
    let mut symmetric = 0;
    for seed in 0..600 {
        let xy = match seed % 3 {
            // planted C_k / D_k
            0 => {
                let (k, mirror) = (1 + rng.below(6), rng.below(2) == 1);
                polar_to_xy(&planted_polar(&mut rng, k, mirror))
            }
            // planted, then 1 % noise (breaks everything)
            1 => {
                let (k, mirror) = (1 + rng.below(6), rng.below(2) == 1);
                let mut xy = polar_to_xy(&planted_polar(&mut rng, k, mirror));
                for p in &mut xy {
                    *p += DVec2::from_angle(rng.range(0.0, TAU)) * 0.01;
                }
                xy
            }
            // a random star-shaped polygon
            _ => {
                let n = 3 + rng.below(8);
                let mut a: Vec<f64> = (0..n).map(|_| rng.range(0.0, TAU)).collect();
                a.sort_by(f64::total_cmp);
                a.iter()
                    .map(|&t| DVec2::from_angle(t) * rng.range(0.3, 1.0))
                    .collect()
            }
        };
        if xy.len() > 40 {
            continue;
        }
        let pts = place(&mut rng, &xy);
        let n = pts.len();
        let r = detect_shape(&Shape::polygon(pts.clone()), &opts).unwrap();
        // All 2n relabelings that keep the cycle: i → i + s and i → s − i.
        let shifts: Vec<Vec<usize>> = (0..n)
            .map(|s| (0..n).map(|i| (i + s) % n).collect())
            .collect();
        let flips: Vec<Vec<usize>> = (0..n)
            .map(|s| (0..n).map(|i| (s + n - i) % n).collect())
            .collect();
        let tol = r.tolerance.abs;
        let rot = brute_counts(&pts, &shifts, tol).0;
        let refl = brute_counts(&pts, &flips, tol).1;
        assert_eq!(
            r.group.name,
            brute_name((rot, refl)),
            "seed {seed}, {n} vertices"
        );
        check_operations(&pts, &r);
        symmetric += usize::from(r.group.order > 1);
    }
    assert!(symmetric > 120, "{symmetric}");
}

/// Every permutation of `0..n` (Heap's algorithm).
fn permutations(n: usize) -> Vec<Vec<usize>> {
    let mut p: Vec<usize> = (0..n).collect();
    let mut c = vec![0; n];
    let mut out = vec![p.clone()];
    let mut i = 1;
    while i < n {
        if c[i] < i {
            p.swap(if i % 2 == 0 { 0 } else { c[i] }, i);
            out.push(p.clone());
            c[i] += 1;
            i = 1;
        } else {
            c[i] = 0;
            i += 1;
        }
    }
    out
}

#[test]
fn small_point_sets_match_brute_force_over_all_permutations() {
    let opts = ExactOptions::default();
    let perms: Vec<Vec<Vec<usize>>> = (0..=7).map(permutations).collect();
    let mut rng = Rng(4242);
    let mut symmetric = 0;
    let mut tried = 0;
    while tried < 150 {
        let seed = tried;
        let raw = match seed % 3 {
            0 => {
                let (k, mirror, centre) = (1 + rng.below(6), rng.below(2) == 1, rng.below(2) == 1);
                planted_points(&mut rng, k, mirror, centre)
            }
            1 => {
                // a regular k-gon, one point pushed off by 2 % (or not), maybe the centre
                let k = 3 + rng.below(4);
                let mut v: Vec<DVec2> = (0..k)
                    .map(|i| DVec2::from_angle(TAU * i as f64 / k as f64))
                    .collect();
                if rng.below(2) == 1 {
                    v[0] *= 1.02;
                }
                if rng.below(2) == 1 {
                    v.push(DVec2::ZERO);
                }
                v
            }
            _ => (0..3 + rng.below(5))
                .map(|_| DVec2::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)))
                .collect(),
        };
        if raw.len() < 3 || raw.len() > 7 {
            continue;
        }
        tried += 1;
        let mut pts = place(&mut rng, &raw);
        shuffle(&mut rng, &mut pts);
        let r = detect_points_2d(&pts, &opts).unwrap();
        let counts = brute_counts(&pts, &perms[pts.len()], r.tolerance.abs);
        assert_eq!(r.group.name, brute_name(counts), "seed {seed}: {pts:?}");
        check_operations(&pts, &r);
        symmetric += usize::from(r.group.order > 1);
    }
    assert!(symmetric > 50, "{symmetric}");
}

/// The planar sets of `../shared/data/pointsets` (noisy, 1 % of an edge): at the README's
/// tolerance (`eps`, an absolute length) each has its known group; at the default
/// (10⁻³ of the radius) the noise breaks every symmetry.
#[test]
fn shared_planar_point_sets_have_their_known_groups() {
    let dir = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../../shared/data/pointsets"
    );
    let mut seen = 0;
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        let file = path.file_name().unwrap().to_string_lossy().to_string();
        if !file.ends_with("_2d.json") {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        let meta: serde_json::Value = serde_json::from_str(&text).unwrap();
        let cloud =
            crate::formats::read_points(&text, crate::formats::Format::from_path(&file).unwrap())
                .unwrap();
        let pts = cloud.points_2d();
        let full = meta["expected"]
            .as_array()
            .unwrap()
            .iter()
            .find(|e| e["points"].as_u64() == Some(pts.len() as u64))
            .unwrap();
        let order = full["symmetries"].as_u64().unwrap() as usize;
        let g3 = full["point_group_3d"].as_str().unwrap();
        // The 3-D point group of a planar set → its planar group.
        let expect = match g3 {
            "C2v" => "D1".to_string(),
            "Cs" => "C1".to_string(),
            _ if g3.starts_with('D') && g3.ends_with('h') => format!("D{}", &g3[1..g3.len() - 1]),
            _ if g3.starts_with('C') && g3.ends_with('h') => format!("C{}", &g3[1..g3.len() - 1]),
            _ => panic!("{file}: unexpected group {g3}"),
        };
        let radius = min_enclosing_circle(&pts).unwrap().radius;
        let eps = meta["eps"].as_f64().unwrap() / radius;
        let r = detect_points_2d(&pts, &ExactOptions::with_eps(eps)).unwrap();
        assert_eq!(
            (r.group.name.as_str(), r.group.order),
            (expect.as_str(), order),
            "{file}"
        );
        check_operations(&pts, &r);
        let r = detect_points_2d(&pts, &ExactOptions::default()).unwrap();
        assert_eq!(r.group.name, "C1", "{file} at the default tolerance");
        seen += 1;
    }
    assert_eq!(seen, 8);
}

/// The paper's shapes are only approximately symmetric: C1 at the default tolerance.
#[test]
fn paper_shapes_are_c1_at_the_default_tolerance() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/data/paper");
    let mut seen = 0;
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().and_then(|e| e.to_str()) != Some("obj") {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        let raw = crate::read_shape(&text, crate::Format::Obj).unwrap();
        let (shape, _) = crate::validate::validate(&raw).unwrap();
        let r = detect_shape(&shape, &ExactOptions::default()).unwrap();
        assert_eq!(r.group.name, "C1", "{}", path.display());
        seen += 1;
    }
    assert!(seen >= 10, "{seen}");
}

/// Large planted groups (n ≥ 8192, so angles are first estimated from a sample of the
/// points, see `group::sample_stride`): still exactly their group, at the default tolerance
/// with 6 significant digits, for polygons and point sets, with and without mirrors.
#[test]
fn large_planted_groups_are_exact_with_sampled_estimates() {
    let mut rng = Rng(77);
    for (case, &k) in [3usize, 8, 13, 40].iter().enumerate() {
        for mirror in [false, true] {
            // A star polygon: per sector m vertices (mirrored pairs for D_k), random radii.
            let m = 10_000 / k + 1;
            let sector = TAU / k as f64;
            let mut dom: Vec<(f64, f64)> = (0..m)
                .map(|i| {
                    let a = sector * (i as f64 + rng.range(0.2, 0.8)) / m as f64;
                    (if mirror { a / 2.0 } else { a }, rng.range(1.0, 1.3))
                })
                .collect();
            if mirror {
                let back: Vec<(f64, f64)> =
                    dom.iter().rev().map(|&(a, r)| (sector - a, r)).collect();
                dom.extend(back);
            }
            let polar: Vec<(f64, f64)> = (0..k)
                .flat_map(|j| dom.iter().map(move |&(a, r)| (a + sector * j as f64, r)))
                .collect();
            let pts = place(&mut rng, &polar_to_xy(&polar));
            assert!(pts.len() >= 8192);
            let r = detect_shape(&Shape::polygon(pts.clone()), &ExactOptions::default()).unwrap();
            assert_eq!(r.group.name, name(k, mirror), "polygon case {case}");
            check_operations(&pts, &r);
            // The same points as a set (the angle order is lost).
            let mut shuffled = pts.clone();
            for i in (1..shuffled.len()).rev() {
                shuffled.swap(i, rng.below(i + 1));
            }
            let r = detect_points_2d(&shuffled, &ExactOptions::default()).unwrap();
            assert_eq!(r.group.name, name(k, mirror), "point set case {case}");
        }
    }
}

/// Runs `f` on a rayon pool of `threads` threads (with the `parallel` feature; without it,
/// on this thread).
fn on_threads<R: Send>(threads: usize, f: impl FnOnce() -> R + Send) -> R {
    #[cfg(feature = "parallel")]
    {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(f)
    }
    #[cfg(not(feature = "parallel"))]
    {
        let _ = threads;
        f()
    }
}

/// Inputs above `par::PAR_MIN` are cut into fixed chunks whatever the thread count: the
/// result (group, centre, tolerance, residual bound, the verified action) is bit-identical
/// on 1 and 2 threads, for long orbits (a regular n-gon: one orbit cut into pieces), short
/// ones (a D8 star), a failing candidate (perturbed → C1), errors, and point sets.
#[test]
fn large_inputs_give_the_same_bits_on_any_thread_count() {
    let n = 3 * par::PAR_MIN + 17;
    let regular: Vec<DVec2> = (0..n)
        .map(|i| DVec2::from_angle(TAU * i as f64 / n as f64) * 10.0 + DVec2::new(3.0, -2.0))
        .collect();
    let k = 8;
    let m = 3 * par::PAR_MIN / (2 * k) + 5;
    let half = TAU / (2 * k) as f64;
    let dom: Vec<(f64, f64)> = (0..m)
        .map(|i| {
            let a = half * (i as f64 + 0.5) / m as f64;
            (a, 1.0 + 0.3 * ((i * 7919 % 101) as f64 / 101.0))
        })
        .collect();
    let mut sector: Vec<(f64, f64)> = dom.iter().map(|&(a, r)| (half - a, r)).rev().collect();
    sector.extend(dom.iter().map(|&(a, r)| (half + a, r)));
    let star: Vec<DVec2> = (0..k)
        .flat_map(|j| {
            sector
                .iter()
                .map(move |&(a, r)| DVec2::from_angle(a + 2.0 * half * j as f64) * r)
        })
        .collect();
    let mut bent = star.clone();
    bent[100_000] *= 1.01;
    let mut broken = star.clone();
    broken[150_001].y = f64::NAN;
    let opts = ExactOptions::with_eps(1e-9);
    let run = |threads: usize| {
        on_threads(threads, || {
            let shapes = [&regular, &star, &bent, &broken];
            let polys: Vec<_> = shapes
                .iter()
                .map(|p| detect_shape(&Shape::polygon((*p).clone()), &opts))
                .collect();
            (polys, detect_points_2d(&star, &opts))
        })
    };
    let (one, two) = (run(1), run(2));
    assert_eq!(one, two);
    let names: Vec<String> = one
        .0
        .iter()
        .map(|r| {
            r.as_ref()
                .map_or_else(|e| e.to_string(), |r| r.group.name.clone())
        })
        .collect();
    assert_eq!(names[..3], [format!("D{n}"), "D8".into(), "C1".into()]);
    assert!(names[3].contains("150001"), "{}", names[3]);
    assert_eq!(one.1.unwrap().group.name, "D8");
}

/// The prime-factor descent finds the same smallest cyclic period as KMP (the first match
/// of S in S[1..] + S), on random and block-periodic strings, short and beyond one chunk.
#[test]
fn cyclic_period_by_prime_factors_matches_kmp() {
    let mut rng = Rng(5);
    for case in 0..4000 {
        let n = if case % 100 == 0 {
            par::CHUNK * (1 + rng.below(6)) + rng.below(3) * 720
        } else {
            1 + rng.below(72)
        };
        let alphabet = 1 + rng.below(3) as u64;
        let p = if case % 2 == 0 {
            let divs = group::divisors_desc(n);
            divs[rng.below(divs.len())]
        } else {
            n
        };
        let block: Vec<u64> = (0..p).map(|_| rng.next_u64() % alphabet).collect();
        let mut s: Vec<u64> = (0..n).map(|i| block[i % p]).collect();
        if case % 7 == 0 {
            // One late mismatch.
            let i = n - 1 - rng.below(n.min(3));
            s[i] += 1;
        }
        assert_eq!(
            polygon::min_cyclic_period(&s),
            kmp::min_period(&s, |a, b| a == b),
            "{n} {p}"
        );
    }
}
