//! Shapes shared by the integration tests, benches and examples: the paper's shapes and the
//! reference gear from `../shared` (read by path, never copied into the project), generated
//! noisy mirror-symmetric polygons with a known axis, and the exact detector's workloads.
//! (Helpers only the tests use live in `tests/support/`.)

use glam::DVec2;
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};
use std::f64::consts::TAU;
use symcore::Shape;

/// The shared read-only data folder (`../shared/` from the workspace root).
pub const SHARED: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/");

/// Reads an OBJ polygon; panics with the path on failure (test and bench support only).
pub fn load_obj(path: &str) -> Shape {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    symcore::read_shape(&text, symcore::Format::Obj).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// One of the symmetrization paper's shapes, `../shared/data/paper/{name}.obj`.
pub fn paper_shape(name: &str) -> Shape {
    load_obj(&format!("{SHARED}data/paper/{name}.obj"))
}

/// A noisy star-like polygon with `2h` edges, mirror symmetric before the noise about the
/// axis at `alpha` radians (0 = the Y axis, counter-clockwise) through the origin: vertex 0
/// at the bottom and vertex `h` at the top lie on the axis, edge `k` mirrors edge
/// `2h − 1 − k`; radius about 40, each coordinate then moved by up to `noise`. The same
/// `(h, seed, alpha, noise)` always gives the same polygon.
pub fn planted_mirror_polygon(h: usize, seed: u64, alpha: f64, noise: f64) -> Shape {
    let mut rng = SmallRng::seed_from_u64(seed);
    let half: Vec<DVec2> = (0..=h)
        .map(|k| {
            let phi = -std::f64::consts::FRAC_PI_2 + std::f64::consts::PI * k as f64 / h as f64;
            let r = if k == 0 || k == h {
                1.0
            } else {
                rng.random_range(0.6..1.0)
            };
            r * DVec2::new(phi.cos(), phi.sin())
        })
        .collect();
    let mut pts = half.clone();
    pts.extend(half[1..h].iter().rev().map(|p| DVec2::new(-p.x, p.y)));
    let (s, c) = alpha.sin_cos();
    Shape::polygon(
        pts.into_iter()
            .map(|p| {
                let q = DVec2::new(c * p.x - s * p.y, s * p.x + c * p.y);
                let n = DVec2::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0));
                40.0 * q + noise * n
            })
            .collect(),
    )
}

/// A star-shaped polygon whose exact group is `D_k` (`mirrors`) or `C_k` before the noise:
/// `m` vertices per fundamental domain (the half sector of `D_k`, the sector of `C_k`) at
/// random angles and radii in `[0.5, 1]`, then a random rotation, scale in `[0.5, 20.5]` and
/// shift, noise of up to `sigma` (of the radius) per coordinate and a random start vertex.
/// (`C_k` needs `m ≥ 3`: two vertices per sector always have a mirror too.)
pub fn planted_group_polygon(k: u32, m: usize, mirrors: bool, sigma: f64, seed: u64) -> Shape {
    let mut rng = SmallRng::seed_from_u64(seed);
    let kf = f64::from(k);
    let span = if mirrors { TAU / (2.0 * kf) } else { TAU / kf };
    let dom: Vec<(f64, f64)> = (0..m)
        .map(|i| {
            let a = span * (i as f64 + rng.random_range(0.2..0.8)) / m as f64;
            (a, rng.random_range(0.5..1.0))
        })
        .collect();
    let mut unit: Vec<(f64, f64)> = Vec::new();
    if mirrors {
        unit.extend(dom.iter().rev().map(|&(a, r)| (-a, r)));
    }
    unit.extend(dom.iter().copied());
    let mut pts: Vec<DVec2> = (0..k)
        .flat_map(|j| {
            let base = TAU * f64::from(j) / kf;
            unit.iter()
                .map(move |&(a, r)| DVec2::from_angle(base + a) * r)
        })
        .collect();
    let rot = DVec2::from_angle(rng.random_range(0.0..TAU));
    let scale = rng.random_range(0.5..20.5);
    let shift = DVec2::new(
        rng.random_range(-100.0..100.0),
        rng.random_range(-100.0..100.0),
    );
    let start = rng.random_range(0..pts.len());
    pts.rotate_left(start);
    Shape::polygon(
        pts.into_iter()
            .map(|p| {
                let n = DVec2::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0));
                rot.rotate(p + sigma * n) * scale + shift
            })
            .collect(),
    )
}

/// The first seed from `seed` on (stepping by 1,000,003) whose noise-free
/// [`planted_group_polygon`] has exactly its group and no larger one at `eps` of its radius
/// (the exact detector): a shape closer than that to a larger group is fairly symmetrized to
/// the larger one at the default λ, so it does not test which group is chosen.
pub fn clearly_planted_seed(k: u32, m: usize, mirrors: bool, seed: u64, eps: f64) -> u64 {
    let want = format!("{}{k}", if mirrors { "D" } else { "C" });
    (0..)
        .map(|j: u64| seed.wrapping_add(j.wrapping_mul(1_000_003)))
        .find(|&s| {
            let shape = planted_group_polygon(k, m, mirrors, 0.0, s);
            symcore::detect_exact_shape(&shape, &symcore::ExactOptions::with_eps(eps))
                .is_ok_and(|r| r.group.name == want)
        })
        .unwrap_or(seed)
}

// Exact-detection workloads (benches/exact.rs, examples/exact_profile.rs).

/// A regular n-gon (group D_n).
pub fn regular_polygon(n: usize) -> Vec<DVec2> {
    (0..n)
        .map(|i| DVec2::from_angle(TAU * i as f64 / n as f64) * 10.0 + DVec2::new(3.0, -2.0))
        .collect()
}

/// A star-shaped polygon with group D_8 and n vertices: one deterministic fundamental
/// domain of n/16 mirrored pairs repeated 8 times.
pub fn d8_star_polygon(n: usize) -> Vec<DVec2> {
    let k = 8;
    let m = (n / (2 * k)).max(1);
    let sector = TAU / k as f64;
    let half = sector / 2.0;
    let mut dom = Vec::with_capacity(2 * m);
    for i in 0..m {
        let a = half * (i as f64 + 0.5) / m as f64;
        let r = 1.0 + 0.3 * ((i * 7919 % 101) as f64 / 101.0);
        dom.push((a, r));
    }
    let mut ring: Vec<(f64, f64)> = dom.iter().map(|&(a, r)| (half - a, r)).rev().collect();
    ring.extend(dom.iter().map(|&(a, r)| (half + a, r)));
    (0..k)
        .flat_map(|j| {
            ring.iter()
                .map(move |&(a, r)| DVec2::from_angle(a + sector * j as f64) * r)
        })
        .collect()
}

/// A point set with group D_6: rings of 12 points (6 mirrored pairs) at distinct radii.
pub fn d6_ring_points(n: usize) -> Vec<DVec2> {
    let k = 6;
    let rings = (n / (2 * k)).max(1);
    let sector = TAU / k as f64;
    let mut pts = Vec::with_capacity(n);
    for l in 0..rings {
        let r = 1.0 + l as f64 / rings as f64;
        let a = sector * (0.05 + 0.4 * ((l * 7919 % 97) as f64 / 97.0));
        for j in 0..k {
            let b = sector * j as f64;
            pts.push(DVec2::from_angle(b + a) * r);
            pts.push(DVec2::from_angle(b - a) * r);
        }
    }
    pts
}

// Approximate-detection workloads (benches/approx.rs, tests/integration/approx.rs).

/// A noisy stack of `rings` coaxial regular `n`-gons (radius 1, heights evenly spaced in
/// `[-0.15·(rings−1)/2, +0.15·(rings−1)/2]`, as the shared `prism60` stacks its rings), every
/// coordinate then moved by a uniform amount of up to `noise` times the ring edge. With
/// `twisted`, every other ring is turned by π/n: an antiprism stack. The group before the
/// noise is D_nh for a prism stack; for an antiprism stack D_nd when `rings` is even (the
/// mirror in z swaps the two kinds of ring) and D_nh when it is odd. `n·rings` points.
pub fn noisy_prism(
    n: usize,
    rings: usize,
    twisted: bool,
    noise: f64,
    seed: u64,
) -> Vec<glam::DVec3> {
    let mut rng = SmallRng::seed_from_u64(seed);
    let edge = 2.0 * (std::f64::consts::PI / n as f64).sin();
    let step = 0.15;
    let mut pts = Vec::with_capacity(n * rings);
    for r in 0..rings {
        let z = step * (r as f64 - (rings as f64 - 1.0) / 2.0);
        let turn = if twisted && r % 2 == 1 {
            std::f64::consts::PI / n as f64
        } else {
            0.0
        };
        for k in 0..n {
            let a = TAU * k as f64 / n as f64 + turn;
            let mut jitter = || rng.random_range(-noise..=noise) * edge;
            pts.push(glam::DVec3::new(
                a.cos() + jitter(),
                a.sin() + jitter(),
                z + jitter(),
            ));
        }
    }
    pts
}
