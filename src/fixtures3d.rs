//! Polyhedra and 3D point sets with known symmetry groups, for the exact 3D detector's tests
//! and benches: the Platonic and Archimedean solids, prisms, antiprisms, pyramids, boxes,
//! orbits of random points under every point group, their convex hulls (with true polygonal
//! faces), geodesic spheres; random rigid motions and 6-significant-digit OBJ text.
//!
//! Everything here is built independently of the detector (plain geometry), so that it can
//! serve as an oracle.

use glam::{DMat3, DQuat, DVec3};
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};
use std::f64::consts::{PI, TAU};
use symcore::Polyhedron;

/// The golden ratio.
pub const PHI: f64 = 1.618_033_988_749_895;

/// A solid: vertices and faces (counter-clockwise seen from outside).
#[derive(Clone, Debug)]
pub struct Solid {
    /// Vertices.
    pub vertices: Vec<DVec3>,
    /// Faces as vertex index lists.
    pub faces: Vec<Vec<usize>>,
}

impl Solid {
    /// As a validated polyhedron.
    pub fn polyhedron(&self) -> Polyhedron {
        Polyhedron::new(self.vertices.clone(), self.faces.clone()).expect("a valid solid")
    }

    /// The same faces on moved vertices.
    pub fn mapped(&self, f: impl Fn(DVec3) -> DVec3) -> Solid {
        Solid {
            vertices: self.vertices.iter().map(|&p| f(p)).collect(),
            faces: self.faces.clone(),
        }
    }

    /// OBJ text with every coordinate rounded to 6 significant digits.
    pub fn obj_6_digits(&self) -> String {
        let mut s = String::new();
        for p in &self.vertices {
            s.push_str(&format!("v {} {} {}\n", sig6(p.x), sig6(p.y), sig6(p.z)));
        }
        for f in &self.faces {
            s.push('f');
            for &i in f {
                s.push_str(&format!(" {}", i + 1));
            }
            s.push('\n');
        }
        s
    }
}

/// `x` written with 6 significant digits.
pub fn sig6(x: f64) -> String {
    format!("{x:.5e}")
}

/// `p` rounded to 6 significant digits per coordinate.
pub fn round6(p: DVec3) -> DVec3 {
    let r = |x: f64| sig6(x).parse::<f64>().unwrap_or(x);
    DVec3::new(r(p.x), r(p.y), r(p.z))
}

/// A random rigid motion with scaling: a uniform rotation, a scale in [0.05, 50] and a
/// shift of up to 10 scaled units.
pub fn random_motion(rng: &mut SmallRng) -> impl Fn(DVec3) -> DVec3 + use<> {
    let q = DQuat::from_xyzw(
        rng.random_range(-1.0..1.0),
        rng.random_range(-1.0..1.0),
        rng.random_range(-1.0..1.0),
        rng.random_range(-1.0..1.0),
    )
    .normalize();
    let scale = 10f64.powf(rng.random_range(-1.3..1.7));
    let shift = DVec3::new(
        rng.random_range(-10.0..10.0),
        rng.random_range(-10.0..10.0),
        rng.random_range(-10.0..10.0),
    ) * scale;
    move |p| q * p * scale + shift
}

/// A seeded generator.
pub fn rng(seed: u64) -> SmallRng {
    SmallRng::seed_from_u64(seed)
}

/// The convex hull of points in general enough position, with its true polygonal faces:
/// every plane through three points with all points on one side (within 10⁻⁹ of the
/// extent) is a face, its points sorted around the face centre, counter-clockwise seen
/// from outside. Points not on the hull are dropped (indices renumbered). Brute force,
/// O(n⁴): meant for a few hundred points at most.
pub fn hull(points: &[DVec3]) -> Solid {
    let n = points.len();
    let c = points.iter().copied().sum::<DVec3>() / n as f64;
    let ext = points.iter().map(|p| p.distance(c)).fold(0.0, f64::max);
    let eps = 1e-9 * ext;
    let mut faces: Vec<Vec<usize>> = Vec::new();
    let mut seen: std::collections::HashSet<Vec<usize>> = std::collections::HashSet::new();
    for i in 0..n {
        for j in i + 1..n {
            for k in j + 1..n {
                let nrm = (points[j] - points[i]).cross(points[k] - points[i]);
                if nrm.length() <= 1e-9 * ext * ext {
                    continue;
                }
                let nrm = nrm.normalize();
                let d = nrm.dot(points[i]);
                let (mut above, mut below) = (false, false);
                let mut on = Vec::new();
                for (m, p) in points.iter().enumerate() {
                    let s = nrm.dot(*p) - d;
                    if s > eps {
                        above = true;
                    } else if s < -eps {
                        below = true;
                    } else {
                        on.push(m);
                    }
                    if above && below {
                        break;
                    }
                }
                if above && below {
                    continue;
                }
                if !seen.insert(on.clone()) {
                    continue;
                }
                // Outward normal: away from the centre.
                let out = if nrm.dot(c) - d > 0.0 { -nrm } else { nrm };
                let fc = on.iter().map(|&m| points[m]).sum::<DVec3>() / on.len() as f64;
                let e1 = (points[on[0]] - fc).normalize();
                let e2 = out.cross(e1);
                let mut sorted = on.clone();
                sorted.sort_by(|&a, &b| {
                    let (pa, pb) = (points[a] - fc, points[b] - fc);
                    pa.dot(e2)
                        .atan2(pa.dot(e1))
                        .total_cmp(&pb.dot(e2).atan2(pb.dot(e1)))
                });
                faces.push(sorted);
            }
        }
    }
    // Keep only vertices on faces.
    let mut used: Vec<Option<usize>> = vec![None; n];
    let mut verts = Vec::new();
    for f in &mut faces {
        for v in f.iter_mut() {
            let id = *used[*v].get_or_insert_with(|| {
                verts.push(points[*v]);
                verts.len() - 1
            });
            *v = id;
        }
    }
    Solid {
        vertices: verts,
        faces,
    }
}

/// Every signed permutation-generated point from `tuples`: `even` keeps only even
/// permutations of the coordinates; `signs` filters the sign patterns (bit i = coordinate i
/// negative); duplicates removed.
fn expand(tuples: &[[f64; 3]], even: bool, signs: impl Fn(u32) -> bool) -> Vec<DVec3> {
    let perms: &[[usize; 3]] = if even {
        &[[0, 1, 2], [1, 2, 0], [2, 0, 1]]
    } else {
        &[
            [0, 1, 2],
            [1, 2, 0],
            [2, 0, 1],
            [0, 2, 1],
            [2, 1, 0],
            [1, 0, 2],
        ]
    };
    let mut out: Vec<DVec3> = Vec::new();
    for t in tuples {
        for p in perms {
            for s in 0..8u32 {
                if !signs(s) {
                    continue;
                }
                let v = DVec3::new(
                    t[p[0]] * if s & 1 != 0 { -1.0 } else { 1.0 },
                    t[p[1]] * if s & 2 != 0 { -1.0 } else { 1.0 },
                    t[p[2]] * if s & 4 != 0 { -1.0 } else { 1.0 },
                );
                if !out.iter().any(|q| q.distance(v) < 1e-9) {
                    out.push(v);
                }
            }
        }
    }
    out
}

/// Vertex sets of the Platonic and Archimedean solids (not the snub dodecahedron) with
/// their names and symmetry groups.
pub fn named_solids() -> Vec<(&'static str, &'static str, Vec<DVec3>)> {
    let any = |_| true;
    let p = PHI;
    let r2 = 2f64.sqrt();
    // Tribonacci constant, for the snub cube.
    let t = (1.0 + (19.0 - 3.0 * 33f64.sqrt()).cbrt() + (19.0 + 3.0 * 33f64.sqrt()).cbrt()) / 3.0;
    let even_minus = |s: u32| s.count_ones().is_multiple_of(2);
    let mut snub = expand(&[[1.0, 1.0 / t, t]], true, |s| {
        (3 - s.count_ones()) % 2 == 0
    });
    let odd: Vec<DVec3> = expand(&[[1.0, 1.0 / t, t]], true, |s| {
        (3 - s.count_ones()) % 2 == 1
    })
    .into_iter()
    .map(|v| DVec3::new(v.y, v.x, v.z))
    .collect();
    snub.extend(odd);
    vec![
        (
            "tetrahedron",
            "Td",
            expand(&[[1.0, 1.0, 1.0]], true, even_minus),
        ),
        ("cube", "Oh", expand(&[[1.0, 1.0, 1.0]], true, any)),
        ("octahedron", "Oh", expand(&[[1.0, 0.0, 0.0]], false, any)),
        ("dodecahedron", "Ih", {
            let mut v = expand(&[[1.0, 1.0, 1.0]], true, any);
            v.extend(expand(&[[0.0, 1.0 / p, p]], true, any));
            v
        }),
        ("icosahedron", "Ih", expand(&[[0.0, 1.0, p]], true, any)),
        (
            "truncated tetrahedron",
            "Td",
            expand(&[[3.0, 1.0, 1.0]], false, even_minus),
        ),
        (
            "cuboctahedron",
            "Oh",
            expand(&[[1.0, 1.0, 0.0]], false, any),
        ),
        (
            "truncated cube",
            "Oh",
            expand(&[[r2 - 1.0, 1.0, 1.0]], false, any),
        ),
        (
            "truncated octahedron",
            "Oh",
            expand(&[[0.0, 1.0, 2.0]], false, any),
        ),
        (
            "rhombicuboctahedron",
            "Oh",
            expand(&[[1.0, 1.0, 1.0 + r2]], false, any),
        ),
        (
            "truncated cuboctahedron",
            "Oh",
            expand(&[[1.0, 1.0 + r2, 1.0 + 2.0 * r2]], false, any),
        ),
        ("snub cube", "O", snub),
        ("icosidodecahedron", "Ih", {
            let mut v = expand(&[[0.0, 0.0, p]], false, any);
            v.extend(expand(&[[0.5, p / 2.0, p * p / 2.0]], true, any));
            v
        }),
        (
            "truncated dodecahedron",
            "Ih",
            expand(
                &[
                    [0.0, 1.0 / p, 2.0 + p],
                    [1.0 / p, p, 2.0 * p],
                    [p, 2.0, p + 1.0],
                ],
                true,
                any,
            ),
        ),
        (
            "truncated icosahedron",
            "Ih",
            expand(
                &[
                    [0.0, 1.0, 3.0 * p],
                    [1.0, 2.0 + p, 2.0 * p],
                    [p, 2.0, p * p * p],
                ],
                true,
                any,
            ),
        ),
        (
            "rhombicosidodecahedron",
            "Ih",
            expand(
                &[
                    [1.0, 1.0, p * p * p],
                    [p * p, p, 2.0 * p],
                    [2.0 + p, 0.0, p * p],
                ],
                true,
                any,
            ),
        ),
        (
            "truncated icosidodecahedron",
            "Ih",
            expand(
                &[
                    [1.0 / p, 1.0 / p, 3.0 + p],
                    [2.0 / p, p, 1.0 + 2.0 * p],
                    [1.0 / p, p * p, 3.0 * p - 1.0],
                    [2.0 * p - 1.0, 2.0, 2.0 + p],
                    [p, 3.0, 2.0 * p],
                ],
                true,
                any,
            ),
        ),
    ]
}

/// A right prism over a regular n-gon of radius 1, height `2h` (D_nh unless it is a cube).
pub fn prism(n: usize, h: f64) -> Solid {
    let mut v = Vec::new();
    for z in [-h, h] {
        for i in 0..n {
            let a = TAU * i as f64 / n as f64;
            v.push(DVec3::new(a.cos(), a.sin(), z));
        }
    }
    let mut f: Vec<Vec<usize>> = vec![(0..n).rev().collect(), (n..2 * n).collect()];
    for i in 0..n {
        let j = (i + 1) % n;
        f.push(vec![i, j, n + j, n + i]);
    }
    Solid {
        vertices: v,
        faces: f,
    }
}

/// An antiprism over a regular n-gon of radius 1, height `2h` (D_nd).
pub fn antiprism(n: usize, h: f64) -> Solid {
    let mut v = Vec::new();
    for i in 0..n {
        let a = TAU * i as f64 / n as f64;
        v.push(DVec3::new(a.cos(), a.sin(), -h));
    }
    for i in 0..n {
        let a = TAU * (i as f64 + 0.5) / n as f64;
        v.push(DVec3::new(a.cos(), a.sin(), h));
    }
    let mut f: Vec<Vec<usize>> = vec![(0..n).rev().collect(), (n..2 * n).collect()];
    for i in 0..n {
        let j = (i + 1) % n;
        f.push(vec![i, j, n + i]);
        f.push(vec![j, n + j, n + i]);
    }
    Solid {
        vertices: v,
        faces: f,
    }
}

/// A pyramid over a regular n-gon of radius 1 with its apex at height `h` (C_nv).
pub fn pyramid(n: usize, h: f64) -> Solid {
    let mut v: Vec<DVec3> = (0..n)
        .map(|i| {
            let a = TAU * i as f64 / n as f64;
            DVec3::new(a.cos(), a.sin(), 0.0)
        })
        .collect();
    v.push(DVec3::new(0.0, 0.0, h));
    let mut f: Vec<Vec<usize>> = vec![(0..n).rev().collect()];
    for i in 0..n {
        f.push(vec![i, (i + 1) % n, n]);
    }
    Solid {
        vertices: v,
        faces: f,
    }
}

/// An axis-aligned box with edge lengths `a, b, c`.
pub fn cuboid(a: f64, b: f64, c: f64) -> Solid {
    hull(
        &(0..8)
            .map(|i| {
                DVec3::new(
                    a * ((i & 1) as f64 - 0.5),
                    b * (((i >> 1) & 1) as f64 - 0.5),
                    c * (((i >> 2) & 1) as f64 - 0.5),
                )
            })
            .collect::<Vec<_>>(),
    )
}

/// The closure of generator matrices under products (at most 480 elements).
pub fn closure(gens: &[DMat3]) -> Vec<DMat3> {
    let mut els = vec![DMat3::IDENTITY];
    let mut i = 0;
    while i < els.len() && els.len() <= 480 {
        for g in gens {
            let p = *g * els[i];
            if !els
                .iter()
                .any(|e| (*e - p).to_cols_array().iter().all(|x| x.abs() < 1e-9))
            {
                els.push(p);
            }
        }
        i += 1;
    }
    els
}

fn rot(axis: DVec3, angle: f64) -> DMat3 {
    DMat3::from_axis_angle(axis.normalize(), angle)
}

fn mirror(n: DVec3) -> DMat3 {
    let n = n.normalize();
    DMat3::IDENTITY - DMat3::from_cols(n * n.x, n * n.y, n * n.z) * 2.0
}

/// Generators of the point group named `name` (Schoenflies: `C5`, `C3v`, `C4h`, `S6`,
/// `D3`, `D6h`, `D4d`, `Cs`, `Ci`, `T`, `Td`, `Th`, `O`, `Oh`, `I`, `Ih`), in a standard
/// frame (main axis z).
pub fn group_generators(name: &str) -> Vec<DMat3> {
    let z = DVec3::Z;
    let digits: String = name.chars().filter(|c| c.is_ascii_digit()).collect();
    let n: usize = digits.parse().unwrap_or(1);
    let cn = |n: usize| rot(z, TAU / n as f64);
    let sh = mirror(z);
    let c2x = rot(DVec3::X, PI);
    let t = vec![rot(DVec3::ONE, TAU / 3.0), rot(z, PI)];
    let o = vec![rot(DVec3::ONE, TAU / 3.0), rot(z, PI / 2.0)];
    let i = vec![rot(DVec3::new(0.0, 1.0, PHI), TAU / 5.0), rot(z, PI)];
    let with = |mut g: Vec<DMat3>, x: DMat3| {
        g.push(x);
        g
    };
    match name {
        "Cs" => vec![sh],
        "Ci" => vec![-DMat3::IDENTITY],
        "T" => t,
        "Td" => with(t, mirror(DVec3::new(1.0, -1.0, 0.0))),
        "Th" => with(t, -DMat3::IDENTITY),
        "O" => o,
        "Oh" => with(o, -DMat3::IDENTITY),
        "I" => i,
        "Ih" => with(i, -DMat3::IDENTITY),
        _ if name.starts_with('S') => vec![sh * rot(z, TAU / n as f64)],
        _ if name.starts_with('C') && name.ends_with('v') => vec![cn(n), mirror(DVec3::Y)],
        _ if name.starts_with('C') && name.ends_with('h') => vec![cn(n), sh],
        _ if name.starts_with('C') => vec![cn(n)],
        _ if name.ends_with('h') => vec![cn(n), c2x, sh],
        _ if name.ends_with('d') => {
            vec![cn(n), c2x, mirror(rot(z, PI / (2 * n) as f64) * DVec3::Y)]
        }
        _ => vec![cn(n), c2x],
    }
}

/// The orbit points of `seeds` under the group generated by `gens`.
pub fn orbits(gens: &[DMat3], seeds: &[DVec3]) -> Vec<DVec3> {
    let els = closure(gens);
    let mut out: Vec<DVec3> = Vec::new();
    for &s in seeds {
        for e in &els {
            let p = *e * s;
            if !out.iter().any(|q| q.distance(p) < 1e-9) {
                out.push(p);
            }
        }
    }
    out
}

/// `count` random points in the unit ball's shell `0.3 ≤ r ≤ 1`.
pub fn random_seeds(rng: &mut SmallRng, count: usize) -> Vec<DVec3> {
    (0..count)
        .map(|_| {
            loop {
                let p = DVec3::new(
                    rng.random_range(-1.0..1.0),
                    rng.random_range(-1.0..1.0),
                    rng.random_range(-1.0..1.0),
                );
                if (0.3..=1.0).contains(&p.length()) {
                    break p;
                }
            }
        })
        .collect()
}

/// The geodesic sphere of frequency `nu` (every face of the icosahedron cut into `nu²`
/// triangles, vertices pushed onto the unit sphere): 20·nu² faces, 10·nu² + 2 vertices,
/// symmetry I_h.
pub fn geodesic_sphere(nu: usize) -> Solid {
    let ico = hull(&expand(&[[0.0, 1.0, PHI]], true, |_| true));
    let mut verts: Vec<DVec3> = Vec::new();
    let mut index: std::collections::HashMap<(i64, i64, i64), usize> =
        std::collections::HashMap::new();
    let mut id = |p: DVec3, verts: &mut Vec<DVec3>| -> usize {
        // Points are exact combinations of corners: quantise to merge shared edges.
        let k = (
            (p.x * 1e9).round() as i64,
            (p.y * 1e9).round() as i64,
            (p.z * 1e9).round() as i64,
        );
        *index.entry(k).or_insert_with(|| {
            verts.push(p);
            verts.len() - 1
        })
    };
    let mut faces = Vec::new();
    for f in &ico.faces {
        let (a, b, c) = (ico.vertices[f[0]], ico.vertices[f[1]], ico.vertices[f[2]]);
        let at = |i: usize, j: usize| {
            a + (b - a) * (i as f64 / nu as f64) + (c - a) * (j as f64 / nu as f64)
        };
        let grid: Vec<Vec<usize>> = (0..=nu)
            .map(|i| (0..=nu - i).map(|j| id(at(i, j), &mut verts)).collect())
            .collect();
        for i in 0..nu {
            for j in 0..nu - i {
                faces.push(vec![grid[i][j], grid[i + 1][j], grid[i][j + 1]]);
                if i + j + 1 < nu {
                    faces.push(vec![grid[i + 1][j], grid[i + 1][j + 1], grid[i][j + 1]]);
                }
            }
        }
    }
    Solid {
        vertices: verts.into_iter().map(|p| p.normalize()).collect(),
        faces,
    }
}

/// About `n` points with I_h symmetry: orbits of 120 generic points at distinct radii, plus
/// the 12-point orbit of a 5-fold axis (so the smallest class is small, as in most data).
pub fn icosahedral_points(n: usize, seed: u64) -> Vec<DVec3> {
    let els = closure(&group_generators("Ih"));
    let mut rng = rng(seed);
    let mut out = orbits(
        &group_generators("Ih"),
        &[DVec3::new(0.0, 1.0, PHI).normalize() * 1.2],
    );
    while out.len() + els.len() <= n {
        let s = random_seeds(&mut rng, 1)[0];
        out.extend(els.iter().map(|e| *e * s));
    }
    out
}

/// The prism over a simple (possibly non-convex) polygon given counter-clockwise in the
/// xy-plane, from `z = −h` to `z = h`; its ends are single faces.
pub fn extrude(polygon: &[(f64, f64)], h: f64) -> Solid {
    let n = polygon.len();
    let mut v: Vec<DVec3> = Vec::with_capacity(2 * n);
    for z in [-h, h] {
        v.extend(polygon.iter().map(|&(x, y)| DVec3::new(x, y, z)));
    }
    let mut f: Vec<Vec<usize>> = vec![(0..n).rev().collect(), (n..2 * n).collect()];
    for i in 0..n {
        let j = (i + 1) % n;
        f.push(vec![i, j, n + j, n + i]);
    }
    Solid {
        vertices: v,
        faces: f,
    }
}

/// A pentagram-shaped star (10 corners, tips at radius 1, notches at radius `inner`).
pub fn star(points: usize, inner: f64) -> Vec<(f64, f64)> {
    (0..2 * points)
        .map(|i| {
            let a = PI * i as f64 / points as f64;
            let r = if i % 2 == 0 { 1.0 } else { inner };
            (r * a.cos(), r * a.sin())
        })
        .collect()
}

/// A rectangular picture frame (a genus-1 surface): outer half-sizes `a × b`, inner
/// `a·t × b·t`, height `2h`. An axis through its hole meets no face.
pub fn picture_frame(a: f64, b: f64, t: f64, h: f64) -> Solid {
    let corner = |s: f64, k: usize| {
        let (x, y) = [(1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)][k];
        (a * s * x, b * s * y)
    };
    let mut v = Vec::new();
    // 0..4 outer bottom, 4..8 outer top, 8..12 inner bottom, 12..16 inner top.
    for (s, z) in [(1.0, -h), (1.0, h), (t, -h), (t, h)] {
        for k in 0..4 {
            let (x, y) = corner(s, k);
            v.push(DVec3::new(x, y, z));
        }
    }
    let mut f = Vec::new();
    for k in 0..4 {
        let m = (k + 1) % 4;
        f.push(vec![k, m, 4 + m, 4 + k]); // outer wall
        f.push(vec![8 + m, 8 + k, 12 + k, 12 + m]); // inner wall, facing the hole
        f.push(vec![4 + k, 4 + m, 12 + m, 12 + k]); // top
        f.push(vec![m, k, 8 + k, 8 + m]); // bottom
    }
    Solid {
        vertices: v,
        faces: f,
    }
}

/// Several solids as one polyhedron with disconnected surfaces.
pub fn union(parts: &[Solid]) -> Solid {
    let mut out = Solid {
        vertices: Vec::new(),
        faces: Vec::new(),
    };
    for p in parts {
        let base = out.vertices.len();
        out.vertices.extend(&p.vertices);
        out.faces.extend(
            p.faces
                .iter()
                .map(|f| f.iter().map(|&i| i + base).collect::<Vec<_>>()),
        );
    }
    out
}

/// The stella octangula: two interpenetrating regular tetrahedra (disconnected,
/// self-intersecting), O_h; both oriented outward (`p ↦ −p` turns faces inside out, so
/// the second one's faces are reversed).
pub fn stella_octangula() -> Solid {
    let t = hull(&named_solids()[0].2);
    let mut u = t.mapped(|p| -p);
    u.faces.iter_mut().for_each(|f| f.reverse());
    union(&[t, u])
}
