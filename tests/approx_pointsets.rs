//! Acceptance tests of approximate symmetry detection on the shared point sets
//! (`../shared/data/pointsets/`, after Table 1 of Mills et al. 2001), planted symmetries
//! under random rigid motions and noise, and a brute-force oracle on small sets.

use glam::{DMat3, DVec3};
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};
use symcore::{ApproxOptions, ApproxResult, Format, PointCloud, detect_approx as detect};

const DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/data/pointsets/");

struct Set {
    name: String,
    cloud: PointCloud,
    eps: f64,
    max_tol: f64,
    /// (points, symmetries, point group, eps window)
    expected: Vec<(usize, usize, String, [f64; 2])>,
}

fn load_sets() -> Vec<Set> {
    let mut paths: Vec<_> = std::fs::read_dir(DIR)
        .unwrap_or_else(|e| panic!("{DIR}: {e}"))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    paths.sort();
    assert!(paths.len() >= 20, "expected the shared sets in {DIR}");
    paths
        .iter()
        .map(|p| {
            let text = std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{p:?}: {e}"));
            let v: serde_json::Value =
                serde_json::from_str(&text).unwrap_or_else(|e| panic!("{e}"));
            let f = |x: &serde_json::Value| x.as_f64().unwrap_or(f64::NAN);
            // The project's own reader (it ignores the metadata members).
            let cloud =
                symcore::read_points(&text, Format::Json).unwrap_or_else(|e| panic!("{p:?}: {e}"));
            let expected = v["expected"]
                .as_array()
                .map(|a| {
                    a.iter()
                        .map(|e| {
                            (
                                e["points"].as_u64().unwrap_or(0) as usize,
                                e["symmetries"].as_u64().unwrap_or(0) as usize,
                                e["point_group_3d"].as_str().unwrap_or("").to_string(),
                                [f(&e["eps_window"][0]), f(&e["eps_window"][1])],
                            )
                        })
                        .collect()
                })
                .unwrap_or_default();
            Set {
                name: v["name"].as_str().unwrap_or("?").to_string(),
                cloud,
                eps: f(&v["eps"]),
                max_tol: v["grouping_max_tol"].as_f64().unwrap_or(f64::INFINITY),
                expected,
            }
        })
        .collect()
}

/// The (points, symmetries, 3D group) of the listed groupings (merge distance below the
/// set's `grouping_max_tol`).
fn listed(r: &ApproxResult, max_tol: f64) -> Vec<(usize, usize, String)> {
    r.groupings
        .iter()
        .filter(|g| g.tolerance[0] < max_tol)
        .map(|g| (g.points, g.symmetries, g.group.point_group_3d.clone()))
        .collect()
}

fn expected(s: &Set) -> Vec<(usize, usize, String)> {
    s.expected.iter().map(|e| (e.0, e.1, e.2.clone())).collect()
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
    for s in load_sets() {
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
    for s in load_sets() {
        for opts in [
            ApproxOptions::default().max_groupings(s.expected.len().max(1)),
            ApproxOptions::default(),
        ] {
            let r = detect(&s.cloud, &opts).unwrap_or_else(|e| panic!("{}: {e}", s.name));
            assert!(r.groupings.len() >= s.expected.len(), "{}", s.name);
            for (g, e) in r.groupings.iter().zip(&s.expected) {
                assert_eq!(g.points, e.0, "{}", s.name);
                assert!(g.closed, "{}", s.name);
                let plateau = g.eps_plateau.unwrap_or_else(|| panic!("{}", s.name));
                assert!(
                    plateau[0] <= g.eps && g.eps < plateau[1],
                    "{}: eps {} off its plateau {plateau:?}",
                    s.name,
                    g.eps
                );
                if (g.symmetries, g.group.point_group_3d.as_str()) != (e.1, e.2.as_str()) {
                    failed.push(format!(
                        "{} ({}): got {} {} at eps {}, expected {} {}",
                        s.name, e.0, g.symmetries, g.group.point_group_3d, g.eps, e.1, e.2
                    ));
                } else if !(e.3[0] <= g.eps && g.eps <= e.3[1]) {
                    failed.push(format!(
                        "{} ({}): eps {} outside the window {:?}",
                        s.name, e.0, g.eps, e.3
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
    let s = load_sets()
        .into_iter()
        .find(|s| s.name == "cube2")
        .unwrap_or_else(|| panic!("cube2"));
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
    for s in load_sets() {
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

fn random_rotation(rng: &mut SmallRng) -> DMat3 {
    let axis = DVec3::new(
        rng.random_range(-1.0..1.0),
        rng.random_range(-1.0..1.0),
        rng.random_range(-1.0..1.0),
    );
    let axis = if axis.length() < 1e-3 {
        DVec3::Z
    } else {
        axis.normalize()
    };
    DMat3::from_axis_angle(axis, rng.random_range(0.0..std::f64::consts::TAU))
}

/// Closes generators into a group of matrices.
fn close(gens: &[DMat3]) -> Vec<DMat3> {
    let mut g = vec![DMat3::IDENTITY];
    let same = |a: &DMat3, b: &DMat3| (*a - *b).to_cols_array().iter().all(|d| d.abs() < 1e-6);
    let mut k = 0;
    while k < g.len() {
        for s in gens {
            let p = *s * g[k];
            if !g.iter().any(|h| same(h, &p)) {
                g.push(p);
            }
        }
        k += 1;
    }
    g
}

/// The orbits of generic seed points under a group, rigidly moved, with noise.
fn planted(
    group: &[DMat3],
    seeds: &[DVec3],
    noise: f64,
    rng: &mut SmallRng,
    planar: bool,
) -> Vec<DVec3> {
    let motion = if planar {
        DMat3::from_rotation_z(rng.random_range(0.0..6.3))
    } else {
        random_rotation(rng)
    };
    let shift = DVec3::new(
        rng.random_range(-5.0..5.0),
        rng.random_range(-5.0..5.0),
        if planar {
            0.0
        } else {
            rng.random_range(-5.0..5.0)
        },
    );
    seeds
        .iter()
        .flat_map(|s| group.iter().map(move |q| (*q, *s)))
        .map(|(q, seed_pt)| {
            let mut n = DVec3::new(
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
            ) * noise;
            if planar {
                n.z = 0.0;
            }
            motion * (q * seed_pt) + shift + n
        })
        .collect()
}

#[test]
fn planted_3d_groups_are_found_under_motion_and_noise() {
    let pi = std::f64::consts::PI;
    let rz = |n: f64| DMat3::from_rotation_z(2.0 * pi / n);
    let rx = DMat3::from_rotation_x(pi);
    let sz = DMat3::from_diagonal(DVec3::new(1.0, 1.0, -1.0));
    let sx = DMat3::from_diagonal(DVec3::new(-1.0, 1.0, 1.0));
    let inv = -DMat3::IDENTITY;
    let c3 = DMat3::from_axis_angle(DVec3::ONE.normalize(), 2.0 * pi / 3.0);
    let phi = (1.0 + 5f64.sqrt()) / 2.0;
    let c5 = DMat3::from_axis_angle(DVec3::new(0.0, 1.0, phi).normalize(), 2.0 * pi / 5.0);
    let cases: Vec<(Vec<DMat3>, &str)> = vec![
        (vec![rz(5.0)], "C5"),
        (vec![rz(3.0), sx], "C3v"),
        (vec![rz(4.0), sz], "C4h"),
        (vec![rz(4.0) * sz], "S4"),
        (vec![rz(3.0), rx], "D3"),
        (vec![rz(4.0), rx, sz], "D4h"),
        (vec![rz(4.0) * sz, rx], "D2d"),
        (vec![rx, c3], "T"),
        (vec![rz(4.0) * sz, c3], "Td"),
        (vec![rx, c3, inv], "Th"),
        (vec![rz(4.0), c3], "O"),
        (vec![rz(4.0), c3, inv], "Oh"),
        (vec![rx, c3, c5], "I"),
        (vec![rx, c3, c5, inv], "Ih"),
    ];
    let mut rng = SmallRng::seed_from_u64(7);
    for (gens, name) in cases {
        let g = close(&gens);
        // Two generic orbits: one orbit of a cyclic group is a planar polygon with more
        // symmetry than the group.
        let seeds = [DVec3::new(0.9, 0.35, 0.2), DVec3::new(-0.3, 0.55, 0.75)];
        let pts = planted(&g, &seeds, 0.002, &mut rng, false);
        let cloud = PointCloud::spatial(pts.clone());
        // The automatic curve has the planted count on it ...
        let auto = detect(&cloud, &ApproxOptions::default().max_groupings(1))
            .unwrap_or_else(|e| panic!("{e}"));
        assert!(
            auto.groupings[0]
                .sweep
                .iter()
                .any(|p| p.permutations == g.len()),
            "{name}"
        );
        assert_eq!(
            auto.groupings[0].symmetries,
            g.len(),
            "{name}, auto: {:?}",
            auto.groupings[0].sweep
        );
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
            .map(|p| {
                *p + DVec3::new(
                    rng.random_range(-1.0..1.0),
                    rng.random_range(-1.0..1.0),
                    rng.random_range(-1.0..1.0),
                ) * spacing
            })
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
            let rot = DMat3::from_rotation_z(std::f64::consts::TAU / n as f64);
            let mut gens = vec![rot];
            if dihedral {
                gens.push(DMat3::from_diagonal(DVec3::new(1.0, -1.0, 1.0)));
            }
            let g = close(&gens);
            // Two generic orbits: one orbit of Cn alone is a regular n-gon (Dn).
            let seeds = [DVec3::new(1.0, 0.3, 0.0), DVec3::new(0.2, -0.5, 0.0)];
            let pts = planted(&g, &seeds, 0.002, &mut rng, true);
            let cloud = PointCloud::planar(pts.iter().map(|p| p.truncate()));
            let auto = detect(&cloud, &ApproxOptions::default().max_groupings(1))
                .unwrap_or_else(|e| panic!("{e}"));
            assert!(
                auto.groupings[0]
                    .sweep
                    .iter()
                    .any(|p| p.permutations == g.len()),
                "n={n}"
            );
            // The automatic tolerance is never below the noise: the planted group is a
            // subgroup of what it finds. (It can be more: for n = 2 the two orbits form a
            // parallelogram 7% off a rhombus, whose D2 is the most stable plateau.)
            let found = auto.groupings[0].symmetries;
            assert!(
                found >= g.len() && found.is_multiple_of(g.len()),
                "n={n}, auto: {found} {:?}",
                auto.groupings[0].sweep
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

/// All permutations preserving every distance within eps, by enumeration.
fn brute_count(pts: &[DVec3], eps: f64) -> usize {
    fn rec(
        k: usize,
        perm: &mut Vec<usize>,
        used: &mut Vec<bool>,
        pts: &[DVec3],
        eps: f64,
    ) -> usize {
        if k == pts.len() {
            return 1;
        }
        let mut total = 0;
        for j in 0..pts.len() {
            if used[j] {
                continue;
            }
            let ok = (0..k)
                .all(|i| (pts[i].distance(pts[k]) - pts[perm[i]].distance(pts[j])).abs() <= eps);
            if ok {
                used[j] = true;
                perm.push(j);
                total += rec(k + 1, perm, used, pts, eps);
                perm.pop();
                used[j] = false;
            }
        }
        total
    }
    rec(0, &mut Vec::new(), &mut vec![false; pts.len()], pts, eps)
}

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
        sets.push(
            (0..n)
                .map(|_| {
                    DVec3::new(
                        rng.random_range(-1.0..1.0),
                        rng.random_range(-1.0..1.0),
                        rng.random_range(-1.0..1.0),
                    )
                })
                .collect(),
        );
    }
    for (k, base) in sets.into_iter().enumerate() {
        let q = random_rotation(&mut rng);
        let pts: Vec<DVec3> = base
            .iter()
            .map(|p| {
                q * *p
                    + DVec3::new(
                        rng.random_range(-1.0..1.0),
                        rng.random_range(-1.0..1.0),
                        rng.random_range(-1.0..1.0),
                    ) * 1e-4
            })
            .collect();
        let eps = 1e-3;
        let want = brute_count(&pts, eps);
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
    let run = |threads: usize, s: &Set, opts: &ApproxOptions| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("a thread pool");
        let r = pool.install(|| detect(&s.cloud, opts).unwrap_or_else(|e| panic!("{e}")));
        let mut v = serde_json::to_value(&r).expect("serialisable");
        v.as_object_mut().expect("an object").remove("time_ms");
        v
    };
    for s in load_sets() {
        for opts in [
            ApproxOptions::default().eps(s.eps),
            ApproxOptions::default(),
        ] {
            assert_eq!(run(1, &s, &opts), run(2, &s, &opts), "{}", s.name);
        }
    }
}
