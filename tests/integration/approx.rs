//! Acceptance tests of approximate symmetry detection on the shared point sets
//! (`../shared/data/pointsets/`, after Table 1 of Mills et al. 2001), planted symmetries
//! under random rigid motions and noise, and a brute-force oracle on small sets.

use crate::support::data::{PointSet, point_set, point_sets};
use crate::support::oracles::distance_preserving_permutations;
use crate::support::planted::{
    cube_point, group_closure, planar_group, planted, point_group_generators, random_rotation,
};
use crate::support::threads::on_threads;
use glam::{DMat3, DVec3};
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};
use symcore::{ApproxOptions, ApproxResult, GroupingResult, PointCloud, detect_approx as detect};

/// The (points, symmetries, 3D group) of the listed groupings (merge distance below the
/// set's `grouping_max_tol`).
fn listed(r: &ApproxResult, max_tol: f64) -> Vec<(usize, usize, String)> {
    r.groupings
        .iter()
        .filter(|g| g.tolerance[0] < max_tol)
        .map(|g| (g.points, g.symmetries, g.group.point_group_3d.clone()))
        .collect()
}

fn expected(s: &PointSet) -> Vec<(usize, usize, String)> {
    s.expected
        .iter()
        .map(|e| (e.points, e.symmetries, e.point_group_3d.clone()))
        .collect()
}

/// Independent closure oracle: identity first, every product and inverse in the set, and
/// every permutation a bijection.
fn assert_is_group(perms: &[Vec<usize>], what: &str) {
    let set: std::collections::HashSet<&Vec<usize>> = perms.iter().collect();
    assert_eq!(set.len(), perms.len(), "{what}: duplicate permutations");
    let m = perms.first().map_or(0, Vec::len);
    assert_eq!(
        perms[0],
        (0..m).collect::<Vec<_>>(),
        "{what}: identity first"
    );
    for a in perms {
        let mut seen = vec![false; m];
        a.iter().for_each(|&j| seen[j] = true);
        assert!(seen.iter().all(|&x| x), "{what}: not a bijection");
        let mut inv = vec![0; m];
        a.iter().enumerate().for_each(|(i, &j)| inv[j] = i);
        assert!(set.contains(&inv), "{what}: inverse missing");
        for b in perms {
            let ab: Vec<usize> = b.iter().map(|&x| a[x]).collect();
            assert!(set.contains(&ab), "{what}: product missing");
        }
    }
}

#[test]
fn table1_sets_with_the_files_eps() {
    for s in point_sets() {
        let r = detect(&s.cloud, &ApproxOptions::default().eps(s.eps))
            .unwrap_or_else(|e| panic!("{}: {e}", s.name));
        assert_eq!(listed(&r, s.max_tol), expected(&s), "{}", s.name);
        for g in &r.groupings {
            assert!(g.closed, "{}: grouping of {} not closed", s.name, g.points);
            assert_is_group(&g.permutations, &s.name);
        }
    }
}

/// The automatic tolerance (one value for the whole set, on the most stable joint plateau)
/// lands inside every listed grouping's window and gives its expected count, whether only
/// the listed groupings are analysed or all of them (the default limits).
#[test]
fn table1_sets_with_the_automatic_tolerance() {
    let mut failed = Vec::new();
    for s in point_sets() {
        for opts in [
            ApproxOptions::default().max_groupings(s.expected.len().max(1)),
            ApproxOptions::default(),
        ] {
            let r = detect(&s.cloud, &opts).unwrap_or_else(|e| panic!("{}: {e}", s.name));
            assert!(r.groupings.len() >= s.expected.len(), "{}", s.name);
            for (g, e) in r.groupings.iter().zip(&s.expected) {
                assert_eq!(g.points, e.points, "{}", s.name);
                assert!(g.closed, "{}", s.name);
                let plateau = g.eps_plateau.unwrap_or_else(|| panic!("{}", s.name));
                assert!(
                    plateau[0] <= g.eps && g.eps < plateau[1],
                    "{}: eps {} off its plateau {plateau:?}",
                    s.name,
                    g.eps
                );
                if (g.symmetries, g.group.point_group_3d.as_str())
                    != (e.symmetries, e.point_group_3d.as_str())
                {
                    failed.push(format!(
                        "{} ({}): got {} {} at eps {}, expected {} {}",
                        s.name,
                        e.points,
                        g.symmetries,
                        g.group.point_group_3d,
                        g.eps,
                        e.symmetries,
                        e.point_group_3d
                    ));
                } else if !(e.eps_window[0] <= g.eps && g.eps <= e.eps_window[1]) {
                    failed.push(format!(
                        "{} ({}): eps {} outside the window {:?}",
                        s.name, e.points, g.eps, e.eps_window
                    ));
                }
            }
            // One tolerance for the whole set.
            assert!(
                r.groupings.windows(2).all(|w| w[0].eps == w[1].eps),
                "{}",
                s.name
            );
        }
    }
    assert!(
        failed.is_empty(),
        "automatic tolerance failed on:\n{}",
        failed.join("\n")
    );
}

#[test]
fn the_papers_cube2_example() {
    let s = point_set("cube2");
    let r = detect(&s.cloud, &ApproxOptions::default()).unwrap_or_else(|e| panic!("{e}"));
    let got: Vec<(usize, usize)> = r
        .groupings
        .iter()
        .map(|g| (g.points, g.symmetries))
        .collect();
    assert_eq!(&got[..2], &[(10, 6), (8, 48)]);
    assert_eq!(r.groupings[0].group.name, "C3v");
    assert_eq!(r.groupings[1].group.name, "Oh");
    assert_eq!(r.groupings[1].classes[0], vec![0, 1, 2]);
}

#[test]
fn rectified_sets_are_exactly_symmetric() {
    for s in point_sets() {
        let r = detect(&s.cloud, &ApproxOptions::default().eps(s.eps))
            .unwrap_or_else(|e| panic!("{}: {e}", s.name));
        for g in r.groupings.iter().filter(|g| g.symmetries > 1) {
            let rect = g.rectified.clone().unwrap_or_else(|| panic!("{}", s.name));
            // Moved by no more than the tolerance.
            for (a, b) in rect.iter().zip(&g.centroids) {
                assert!(a.distance(*b) <= s.eps, "{}", s.name);
            }
            let size = rect.iter().map(|p| p.length()).fold(0.0, f64::max);
            let cloud = PointCloud {
                dim: s.cloud.dim,
                points: rect,
                labels: None,
            };
            let again = detect(
                &cloud,
                &ApproxOptions::default().eps(1e-9 * size).max_groupings(1),
            )
            .unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(again.groupings[0].points, g.points, "{}", s.name);
            assert_eq!(
                again.groupings[0].symmetries, g.symmetries,
                "{} rectified",
                s.name
            );
        }
    }
}

// ---------- planted symmetries ----------

/// The first grouping at the automatic tolerance, whose count-versus-tolerance curve must
/// pass through the planted group's order `order`.
fn automatic_with_count_on_curve(cloud: &PointCloud, order: usize, what: &str) -> GroupingResult {
    let r = detect(cloud, &ApproxOptions::default().max_groupings(1))
        .unwrap_or_else(|e| panic!("{what}: {e}"));
    let first = r.groupings.into_iter().next();
    let g = first.unwrap_or_else(|| panic!("{what}: no grouping"));
    assert!(
        g.sweep.iter().any(|p| p.permutations == order),
        "{what}: {order} not on the curve {:?}",
        g.sweep
    );
    g
}

#[test]
fn planted_3d_groups_are_found_under_motion_and_noise() {
    let mut rng = SmallRng::seed_from_u64(7);
    for (name, gens) in point_group_generators() {
        let g = group_closure(&gens);
        // Two generic orbits: one orbit of a cyclic group is a planar polygon with more
        // symmetry than the group.
        let seeds = [DVec3::new(0.9, 0.35, 0.2), DVec3::new(-0.3, 0.55, 0.75)];
        let pts = planted(&g, &seeds, 0.002, &mut rng, false);
        let cloud = PointCloud::spatial(pts.clone());
        // The automatic curve has the planted count on it ...
        let auto = automatic_with_count_on_curve(&cloud, g.len(), name);
        assert_eq!(auto.symmetries, g.len(), "{name}, auto: {:?}", auto.sweep);
        // ... and a tolerance of ten times the noise finds exactly the group.
        let r = detect(&cloud, &ApproxOptions::default().eps(0.02).max_groupings(1))
            .unwrap_or_else(|e| panic!("{e}"));
        let top = &r.groupings[0];
        assert_eq!((top.points, top.symmetries), (pts.len(), g.len()), "{name}");
        assert_eq!(top.group.name, name);
        // Noise near the inter-point distance: no false symmetry at the spacing of the set.
        let spacing = (0..pts.len())
            .flat_map(|i| (0..pts.len()).filter(move |&j| j != i).map(move |j| (i, j)))
            .map(|(i, j)| pts[i].distance(pts[j]))
            .fold(f64::INFINITY, f64::min);
        let loud: Vec<DVec3> = pts
            .iter()
            .map(|p| *p + cube_point(&mut rng) * spacing)
            .collect();
        let loud = PointCloud::spatial(loud);
        let r = detect(&loud, &ApproxOptions::default().eps(0.05 * spacing))
            .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(r.groupings[0].symmetries, 1, "{name} with loud noise");
        // ... and the automatic tolerance does not invent one either.
        let r = detect(&loud, &ApproxOptions::default().max_groupings(1))
            .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(r.groupings[0].symmetries, 1, "{name} with loud noise, auto");
    }
}

#[test]
fn planted_2d_groups_are_found_under_motion_and_noise() {
    let mut rng = SmallRng::seed_from_u64(11);
    for n in 2..=9usize {
        for dihedral in [false, true] {
            let g = planar_group(n, dihedral);
            // Two generic orbits: one orbit of Cn alone is a regular n-gon (Dn).
            let seeds = [DVec3::new(1.0, 0.3, 0.0), DVec3::new(0.2, -0.5, 0.0)];
            let pts = planted(&g, &seeds, 0.002, &mut rng, true);
            let cloud = PointCloud::planar(pts.iter().map(|p| p.truncate()));
            let auto = automatic_with_count_on_curve(&cloud, g.len(), &format!("n={n}"));
            // The automatic tolerance is never below the noise: the planted group is a
            // subgroup of what it finds. (It can be more: for n = 2 the two orbits form a
            // parallelogram 7% off a rhombus, whose D2 is the most stable plateau.)
            let found = auto.symmetries;
            assert!(
                found >= g.len() && found.is_multiple_of(g.len()),
                "n={n}, auto: {found} {:?}",
                auto.sweep
            );
            let r = detect(&cloud, &ApproxOptions::default().eps(0.02).max_groupings(1))
                .unwrap_or_else(|e| panic!("{e}"));
            let top = &r.groupings[0];
            let name = if dihedral {
                format!("D{n}")
            } else {
                format!("C{n}")
            };
            assert_eq!(
                (top.symmetries, top.group.name.clone()),
                (g.len(), name),
                "n={n}"
            );
        }
    }
}

// ---------- brute force ----------

#[test]
fn brute_force_oracle_on_small_sets() {
    let mut rng = SmallRng::seed_from_u64(3);
    let shapes: Vec<Vec<DVec3>> = vec![
        // regular polygon-ish and polyhedra, random sets
        (0..6)
            .map(|k| {
                let a = k as f64 * std::f64::consts::TAU / 6.0;
                DVec3::new(a.cos(), a.sin(), 0.0)
            })
            .collect(),
        vec![
            DVec3::X,
            -DVec3::X,
            DVec3::Y,
            -DVec3::Y,
            DVec3::Z,
            -DVec3::Z,
        ],
        (0..8)
            .map(|k| {
                DVec3::new(
                    if k & 1 == 0 { 1.0 } else { -1.0 },
                    if k & 2 == 0 { 1.0 } else { -1.0 },
                    if k & 4 == 0 { 1.5 } else { -1.5 },
                )
            })
            .collect(),
        vec![
            DVec3::new(1.0, 1.0, 1.0),
            DVec3::new(1.0, -1.0, -1.0),
            DVec3::new(-1.0, 1.0, -1.0),
            DVec3::new(-1.0, -1.0, 1.0),
        ],
    ];
    let mut sets = shapes;
    for _ in 0..12 {
        let n = rng.random_range(3..=8);
        sets.push((0..n).map(|_| cube_point(&mut rng)).collect());
    }
    for (k, base) in sets.into_iter().enumerate() {
        let q = random_rotation(&mut rng);
        let pts: Vec<DVec3> = base
            .iter()
            .map(|p| q * *p + cube_point(&mut rng) * 1e-4)
            .collect();
        let eps = 1e-3;
        let want = distance_preserving_permutations(&pts, eps);
        let r = detect(
            &PointCloud::spatial(pts),
            &ApproxOptions::default().eps(eps).max_groupings(1),
        )
        .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(
            r.groupings[0].permutations.len(),
            want,
            "set {k}: {:?}",
            r.groupings[0]
        );
    }
}

/// The groupings are analysed in parallel: the result (everything but the wall time) is
/// the same on one thread and on two, with the file's `eps` and automatic.
#[test]
fn results_are_the_same_on_any_thread_count() {
    let run = |threads: usize, s: &PointSet, opts: &ApproxOptions| {
        let r = on_threads(threads, || {
            detect(&s.cloud, opts).unwrap_or_else(|e| panic!("{e}"))
        });
        let mut v = serde_json::to_value(&r).expect("serialisable");
        v.as_object_mut().expect("an object").remove("time_ms");
        v
    };
    for s in point_sets() {
        for opts in [
            ApproxOptions::default().eps(s.eps),
            ApproxOptions::default(),
        ] {
            assert_eq!(run(1, &s, &opts), run(2, &s, &opts), "{}", s.name);
        }
    }
}

// ---------- labels, degenerate sets, tolerance rules ----------

/// A regular unit hexagon with one vertex moved by about 10 % of an edge.
fn perturbed_hexagon() -> PointCloud {
    let mut pts: Vec<glam::DVec2> = (0..6)
        .map(|k| glam::DVec2::from_angle(k as f64 * std::f64::consts::TAU / 6.0))
        .collect();
    let k = pts
        .iter()
        .position(|p| p.distance(glam::DVec2::new(0.5, -0.866)) < 0.01)
        .unwrap();
    pts[k] = glam::DVec2::new(0.57, -0.80);
    PointCloud::planar(pts)
}

#[test]
fn the_perturbed_hexagon_is_d6_under_every_rule() {
    let c = perturbed_hexagon();
    for (what, opts) in [
        ("auto", ApproxOptions::default()),
        (
            "paper",
            ApproxOptions::default().tolerance_rule(symcore::ToleranceRule::Paper),
        ),
        ("eps 0.2", ApproxOptions::default().eps(0.2)),
    ] {
        let r = detect(&c, &opts).unwrap_or_else(|e| panic!("{e}"));
        let g = &r.groupings[0];
        assert_eq!(
            (g.points, g.group.name.as_str()),
            (6, "D6"),
            "{what}: {:?}",
            g.sweep
        );
        assert!(g.closed, "{what}");
    }
    // The paper's tolerance is half the smallest centroid distance.
    let r = detect(
        &c,
        &ApproxOptions::default().tolerance_rule(symcore::ToleranceRule::Paper),
    )
    .unwrap();
    let g = &r.groupings[0];
    let least = (0..6)
        .flat_map(|i| (i + 1..6).map(move |j| (i, j)))
        .map(|(i, j)| g.centroids[i].distance(g.centroids[j]))
        .fold(f64::INFINITY, f64::min);
    assert!(
        (g.eps - least / 2.0).abs() < 1e-12,
        "{} vs {}",
        g.eps,
        least / 2.0
    );
    assert_eq!(g.eps_source, "paper");
}

#[test]
fn planted_labelled_rings_keep_only_same_label_maps() {
    // A D6 ring (two orbits: 12 points) whose alternate points carry two labels: D3, and in
    // 3D with a labelled apex above the centre C3v; unlabelled D6 / C6v. Random rigid
    // motion and noise 0.2 % of the radius.
    let mut rng = SmallRng::seed_from_u64(20);
    for trial in 0..4 {
        let rot = random_rotation(&mut rng);
        let shift = DVec3::new(rng.random(), rng.random(), rng.random());
        let mut jitter = || DVec3::new(rng.random(), rng.random(), rng.random()) * 0.004 - 0.002;
        let ring: Vec<DVec3> = (0..6)
            .map(|k| {
                DVec3::new(0.0, 0.0, 0.0)
                    + glam::DVec2::from_angle(k as f64 * std::f64::consts::TAU / 6.0).extend(0.0)
            })
            .collect();
        let labels = ["a", "b", "a", "b", "a", "b"];
        let planar: Vec<DVec3> = ring.iter().map(|p| rot * *p + shift + jitter()).collect();
        let mut cone = planar.clone();
        cone.push(rot * DVec3::new(0.0, 0.0, 0.8) + shift + jitter());
        let name = |c: &PointCloud| {
            let r = detect(c, &ApproxOptions::default()).unwrap_or_else(|e| panic!("{e}"));
            let g = &r.groupings[0];
            if let Some(l) = &c.labels {
                for p in &g.permutations {
                    assert!(p.iter().enumerate().all(|(i, &j)| l[i] == l[j]), "{p:?}");
                }
            }
            g.group.point_group_3d.clone()
        };
        let what = format!("trial {trial}");
        assert_eq!(name(&PointCloud::spatial(planar.clone())), "D6h", "{what}");
        assert_eq!(
            name(&PointCloud::spatial(planar.clone()).with_labels(labels)),
            "D3h",
            "{what}"
        );
        assert_eq!(name(&PointCloud::spatial(cone.clone())), "C6v", "{what}");
        let mut l7 = labels.to_vec();
        l7.push("c");
        assert_eq!(
            name(&PointCloud::spatial(cone).with_labels(l7)),
            "C3v",
            "{what}"
        );
    }
}

#[test]
fn degenerate_sets_get_their_full_groups() {
    let name = |c: PointCloud| {
        let r = detect(&c, &ApproxOptions::default()).unwrap_or_else(|e| panic!("{e}"));
        r.groupings[0].group.point_group_3d.clone()
    };
    let line = |zs: &[f64]| {
        PointCloud::spatial(
            zs.iter()
                .map(|&z| DVec3::new(0.3, -0.2, 0.1) + DVec3::new(1.0, 2.0, 2.0) / 3.0 * z)
                .collect(),
        )
    };
    // Symmetric along the line: D∞h; not: C∞v.
    assert_eq!(name(line(&[-1.0, 0.0, 1.0])), "D∞h");
    assert_eq!(name(line(&[-2.0, 0.0, 1.0])), "C∞v");
    assert_eq!(
        name(line(&[0.0, 1.16, 2.32]).with_labels(["O", "C", "O"])),
        "D∞h"
    );
    assert_eq!(
        name(line(&[0.0, 1.07, 2.22]).with_labels(["H", "C", "N"])),
        "C∞v"
    );
    assert_eq!(
        name(PointCloud::spatial(vec![DVec3::new(1.0, 2.0, 3.0)])),
        "Kh"
    );
    // A coplanar square in 3D: D4h; a coplanar isosceles triangle: C2v.
    let sq: Vec<DVec3> = (0..4)
        .map(|k| glam::DVec2::from_angle(k as f64 * std::f64::consts::FRAC_PI_2).extend(0.0))
        .map(|p| DMat3::from_rotation_x(0.7) * p + DVec3::ONE)
        .collect();
    assert_eq!(name(PointCloud::spatial(sq)), "D4h");
    let tri = vec![
        DVec3::ZERO,
        DVec3::new(2.0, 0.0, 0.0),
        DVec3::new(1.0, 3.0, 0.0),
    ];
    assert_eq!(name(PointCloud::spatial(tri)), "C2v");
}
