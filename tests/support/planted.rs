//! Planted symmetries: finite matrix groups closed from generators, random rigid motions,
//! and orbits of seed points under a group, moved and perturbed.
//!
//! The groups are built from their generators by plain multiplication, never by the
//! detectors' code, so a test that plants a group and asks a detector for it checks the
//! detector against geometry alone.

use glam::{DMat3, DVec2, DVec3};
use rand::Rng;
use rand::rngs::SmallRng;

/// A point uniform in the cube `[-1, 1]³`.
pub fn cube_point(rng: &mut SmallRng) -> DVec3 {
    DVec3::new(
        rng.random_range(-1.0..1.0),
        rng.random_range(-1.0..1.0),
        rng.random_range(-1.0..1.0),
    )
}

/// A random rotation of space (axis from the cube, angle uniform).
pub fn random_rotation(rng: &mut SmallRng) -> DMat3 {
    let axis = cube_point(rng);
    let axis = if axis.length() < 1e-3 {
        DVec3::Z
    } else {
        axis.normalize()
    };
    DMat3::from_axis_angle(axis, rng.random_range(0.0..std::f64::consts::TAU))
}

/// The group the generators generate: products until nothing new appears (matrices within
/// 1e-6 entry-wise are one).
pub fn group_closure(gens: &[DMat3]) -> Vec<DMat3> {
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

/// The planar group `Cn` (`dihedral: false`) or `Dn` of order `2n` (mirror: the x axis), as
/// matrices of space acting on the plane z = 0.
pub fn planar_group(n: usize, dihedral: bool) -> Vec<DMat3> {
    let mut gens = vec![DMat3::from_rotation_z(std::f64::consts::TAU / n as f64)];
    if dihedral {
        gens.push(DMat3::from_diagonal(DVec3::new(1.0, -1.0, 1.0)));
    }
    group_closure(&gens)
}

/// The orbits of `seeds` under `group` (seed by seed, in group order), moved by a random
/// rigid motion (`planar`: a rotation about z and a shift in the plane) and each point
/// moved by up to `noise` per coordinate (in the plane when `planar`).
pub fn planted(
    group: &[DMat3],
    seeds: &[DVec3],
    noise: f64,
    rng: &mut SmallRng,
    planar: bool,
) -> Vec<DVec3> {
    planted_moved(group, seeds, noise, rng, planar).points
}

/// A planted set and the rotation of the rigid motion that placed it (the group acts on
/// the set as `rotation · g · rotationᵀ` about its centre).
pub struct Moved {
    /// The points.
    pub points: Vec<DVec3>,
    /// The rotation applied to the group's frame.
    pub rotation: DMat3,
}

/// [`planted`], with the motion.
pub fn planted_moved(
    group: &[DMat3],
    seeds: &[DVec3],
    noise: f64,
    rng: &mut SmallRng,
    planar: bool,
) -> Moved {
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
    let points = seeds
        .iter()
        .flat_map(|s| group.iter().map(move |q| (*q, *s)))
        .map(|(q, seed_pt)| {
            let mut n = cube_point(rng) * noise;
            if planar {
                n.z = 0.0;
            }
            motion * (q * seed_pt) + shift + n
        })
        .collect();
    Moved {
        points,
        rotation: motion,
    }
}

/// [`planted`] in the plane: the orbits of planar seeds as 2D points.
pub fn planted_2d(group: &[DMat3], seeds: &[DVec2], noise: f64, rng: &mut SmallRng) -> Vec<DVec2> {
    let seeds: Vec<DVec3> = seeds.iter().map(|s| s.extend(0.0)).collect();
    planted(group, &seeds, noise, rng, true)
        .into_iter()
        .map(|p| p.truncate())
        .collect()
}

/// Generators of 3D point groups with their Schoenflies names, one of each family: cyclic,
/// vertical and horizontal mirrors, rotoreflection, dihedral, and the cubic and icosahedral
/// groups.
pub fn point_group_generators() -> Vec<(&'static str, Vec<DMat3>)> {
    let pi = std::f64::consts::PI;
    let rz = |n: f64| DMat3::from_rotation_z(2.0 * pi / n);
    let rx = DMat3::from_rotation_x(pi);
    let sz = DMat3::from_diagonal(DVec3::new(1.0, 1.0, -1.0));
    let sx = DMat3::from_diagonal(DVec3::new(-1.0, 1.0, 1.0));
    let inv = -DMat3::IDENTITY;
    let c3 = DMat3::from_axis_angle(DVec3::ONE.normalize(), 2.0 * pi / 3.0);
    let phi = (1.0 + 5f64.sqrt()) / 2.0;
    let c5 = DMat3::from_axis_angle(DVec3::new(0.0, 1.0, phi).normalize(), 2.0 * pi / 5.0);
    vec![
        ("C5", vec![rz(5.0)]),
        ("C3v", vec![rz(3.0), sx]),
        ("C4h", vec![rz(4.0), sz]),
        ("S4", vec![rz(4.0) * sz]),
        ("D3", vec![rz(3.0), rx]),
        ("D4h", vec![rz(4.0), rx, sz]),
        ("D2d", vec![rz(4.0) * sz, rx]),
        ("T", vec![rx, c3]),
        ("Td", vec![rz(4.0) * sz, c3]),
        ("Th", vec![rx, c3, inv]),
        ("O", vec![rz(4.0), c3]),
        ("Oh", vec![rz(4.0), c3, inv]),
        ("I", vec![rx, c3, c5]),
        ("Ih", vec![rx, c3, c5, inv]),
    ]
}
