//! Regenerates the sample shapes in `assets/` (see `assets/README.md`).
//!
//! ```text
//! cargo run --example make_assets            # rewrite assets/
//! cargo run --example make_assets -- --check # exit 1 if a file differs from what it would write
//! ```
//!
//! Deterministic on every platform: the noise comes from a fixed-seed SplitMix64 generator
//! (`symcore::splitmix`: no dependency whose stream could change), and every coordinate is
//! rounded to a multiple of 1e-9, so that last-bit differences between platforms' `sin`/`cos`
//! cannot change the files. Writing goes through `symcore::formats`, so each file is what
//! `sym convert` would write.

use glam::{DVec2, DVec3};
use std::f64::consts::{PI, TAU};
use symcore::SplitMix64;
use symcore::{Document, FeatureMeta, Format};
use symcore::{PointCloud, Ring, Shape};

/// Seeded noise on the shared SplitMix64 stream (portable, fixed for a given seed).
struct Noise(SplitMix64);

impl Noise {
    /// Uniform in `[-amp, amp)`.
    fn uniform(&mut self, amp: f64) -> f64 {
        self.0.range(-1.0, 1.0) * amp
    }

    fn jitter(&mut self, p: DVec2, amp: f64) -> DVec2 {
        p + DVec2::new(self.uniform(amp), self.uniform(amp))
    }
}

/// Rounds to a multiple of 1e-9 (see the module docs).
fn q(x: f64) -> f64 {
    let r = (x * 1e9).round() / 1e9;
    if r == 0.0 { 0.0 } else { r }
}

fn qp(p: DVec2) -> DVec2 {
    DVec2::new(q(p.x), q(p.y))
}

fn pt(x: f64, y: f64) -> DVec2 {
    DVec2::new(x, y)
}

fn polar(r: f64, deg: f64) -> DVec2 {
    DVec2::from_angle(deg.to_radians()) * r
}

/// Rotates by `deg` about the origin, then translates.
fn place(points: Vec<DVec2>, deg: f64, offset: DVec2) -> Vec<DVec2> {
    let rot = DVec2::from_angle(deg.to_radians());
    points.into_iter().map(|p| rot.rotate(p) + offset).collect()
}

fn closed(points: Vec<DVec2>) -> Ring {
    Ring::closed(points.into_iter().map(qp).collect())
}

fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Vec<DVec2> {
    vec![pt(x0, y0), pt(x1, y0), pt(x1, y1), pt(x0, y1)]
}

/// Reversed (clockwise) copy: holes are written clockwise.
fn cw(mut points: Vec<DVec2>) -> Vec<DVec2> {
    points.reverse();
    points
}

/// House facade: gable roof with eaves, a door notch, five windows and a round attic window
/// (holes); mirror-symmetric about x = 5 before ±0.03 noise on every vertex.
fn house() -> Shape {
    let mut n = Noise(SplitMix64(1));
    let outer = vec![
        pt(0.0, 0.0),
        pt(4.2, 0.0),
        pt(4.2, 2.8),
        pt(5.8, 2.8),
        pt(5.8, 0.0),
        pt(10.0, 0.0),
        pt(10.0, 6.0),
        pt(10.6, 6.0),
        pt(5.0, 9.4),
        pt(-0.6, 6.0),
        pt(0.0, 6.0),
    ];
    let attic: Vec<DVec2> = (0..8)
        .map(|k| pt(5.0, 7.0) + polar(0.6, 22.5 + 45.0 * k as f64))
        .collect();
    let mut rings = vec![outer];
    for (x0, y0, x1, y1) in [
        (1.0, 1.2, 3.0, 2.8),
        (7.0, 1.2, 9.0, 2.8),
        (1.0, 3.8, 3.0, 5.3),
        (4.3, 3.8, 5.7, 5.3),
        (7.0, 3.8, 9.0, 5.3),
    ] {
        rings.push(cw(rect(x0, y0, x1, y1)));
    }
    rings.push(cw(attic));
    Shape::new(
        rings
            .into_iter()
            .map(|r| closed(r.into_iter().map(|p| n.jitter(p, 0.03)).collect()))
            .collect(),
    )
}

/// Chair seen from the front: legs, seat and backrest in one outline, the backrest's
/// opening as a hole. Exactly mirror-symmetric about x = 0.
fn chair() -> Shape {
    let outer = vec![
        pt(-2.0, 0.0),
        pt(-1.6, 0.0),
        pt(-1.6, 2.6),
        pt(1.6, 2.6),
        pt(1.6, 0.0),
        pt(2.0, 0.0),
        pt(2.0, 3.0),
        pt(1.8, 3.0),
        pt(1.8, 6.5),
        pt(1.2, 7.0),
        pt(-1.2, 7.0),
        pt(-1.8, 6.5),
        pt(-1.8, 3.0),
        pt(-2.0, 3.0),
    ];
    let opening = cw(vec![
        pt(-1.3, 3.6),
        pt(1.3, 3.6),
        pt(1.3, 6.0),
        pt(0.0, 6.4),
        pt(-1.3, 6.0),
    ]);
    Shape::new(vec![closed(outer), closed(opening)])
}

/// 24-tooth gear (trapezoidal teeth, root radius 4, tip radius 5) with a 24-gon hub hole:
/// dihedral symmetry D24, centred at the origin, exact up to the 1e-9 rounding.
fn gear() -> Shape {
    let mut outer = Vec::new();
    for k in 0..24 {
        let a = 15.0 * k as f64;
        outer.push(polar(4.0, a - 5.0));
        outer.push(polar(5.0, a - 3.0));
        outer.push(polar(5.0, a + 3.0));
        outer.push(polar(4.0, a + 5.0));
    }
    let hub: Vec<DVec2> = (0..24).map(|k| polar(1.2, -15.0 * k as f64)).collect();
    Shape::new(vec![closed(outer), closed(hub)])
}

/// Five-point star (outer radius 5, inner 2), rotated by 17° and moved to (2, -1):
/// D5, exact up to the rounding.
fn star() -> Shape {
    let pts: Vec<DVec2> = (0..10)
        .map(|k| polar(if k % 2 == 0 { 5.0 } else { 2.0 }, 90.0 + 36.0 * k as f64))
        .collect();
    Shape::new(vec![closed(place(pts, 17.0, pt(2.0, -1.0)))])
}

/// Leaf: two mirrored arcs from the stem (0, 0) to the tip (10, 0), widest near the stem,
/// rotated by 35°, ±0.02 noise.
fn leaf() -> Shape {
    let mut n = Noise(SplitMix64(5));
    let half = |x: f64| 2.2 * (PI * x / 10.0).sin().powf(0.8) * (1.0 - 0.3 * x / 10.0);
    let mut pts = Vec::new();
    for k in 0..=16 {
        let x = 10.0 * k as f64 / 16.0;
        pts.push(pt(x, -half(x)));
    }
    for k in (1..16).rev() {
        let x = 10.0 * k as f64 / 16.0;
        pts.push(pt(x, half(x)));
    }
    let pts = place(pts, 35.0, DVec2::ZERO)
        .into_iter()
        .map(|p| n.jitter(p, 0.02))
        .collect();
    Shape::new(vec![closed(pts)])
}

/// Arch window: a 4 × 5 frame with a semicircular top (radius 2, 16 segments), glazed as
/// two lower panes and a fan light (holes). Exactly mirror-symmetric about x = 2.
fn arch_window() -> Shape {
    let mut outer = vec![pt(0.0, 0.0), pt(4.0, 0.0), pt(4.0, 5.0)];
    for k in 1..16 {
        outer.push(pt(2.0, 5.0) + polar(2.0, 180.0 * k as f64 / 16.0));
    }
    outer.push(pt(0.0, 5.0));
    let mut fan = vec![pt(0.3, 5.2), pt(3.7, 5.2)];
    for k in 1..12 {
        fan.push(pt(2.0, 5.2) + polar(1.7, 180.0 * k as f64 / 12.0));
    }
    Shape::new(vec![
        closed(outer),
        closed(cw(rect(0.3, 0.3, 1.85, 4.9))),
        closed(cw(rect(2.15, 0.3, 3.7, 4.9))),
        closed(cw(fan)),
    ])
}

/// Capital letter A with its counter (hole); exactly mirror-symmetric about x = 3.
fn letter_a() -> Shape {
    let outer = vec![
        pt(0.0, 0.0),
        pt(1.4, 0.0),
        pt(2.0, 2.0),
        pt(4.0, 2.0),
        pt(4.6, 0.0),
        pt(6.0, 0.0),
        pt(3.7, 8.0),
        pt(2.3, 8.0),
    ];
    let counter = cw(vec![pt(2.4, 3.2), pt(3.6, 3.2), pt(3.0, 5.6)]);
    Shape::new(vec![closed(outer), closed(counter)])
}

/// Butterfly-like outline: a polar curve r(θ) that is even in θ (θ from the body axis), so
/// mirror-symmetric, fore and hind wings split by a notch, 32 vertices; then ±0.015 noise, rotated by 12°
/// and moved to (3, 1). The README's symmetrization demo.
fn butterfly() -> Shape {
    let mut n = Noise(SplitMix64(8));
    let pts: Vec<DVec2> = (0..32)
        .map(|k| {
            let t = TAU * k as f64 / 32.0;
            let s = t.sin().abs();
            // Lobes at 45° (fore wings, larger) and 135° (hind wings), a notch at 90°.
            let r = 0.2 + s.powf(0.6) * (1.0 + 0.25 * t.cos()) * (1.0 - 0.45 * (4.0 * t).cos());
            // θ = 0 points up the body axis (+y).
            pt(-r * t.sin(), r * t.cos())
        })
        .collect();
    let pts = place(pts, 12.0, pt(3.0, 1.0))
        .into_iter()
        .map(|p| n.jitter(p, 0.015))
        .collect();
    Shape::new(vec![closed(pts)])
}

/// 19 points of a hexagonal lattice patch (centre, rings at 1 and √3·1 and 2): D6, rotated
/// by 10°, ±0.005 noise.
fn hex_points() -> PointCloud {
    let mut n = Noise(SplitMix64(9));
    let mut pts = vec![DVec2::ZERO];
    for k in 0..6 {
        let a = 60.0 * k as f64;
        pts.push(polar(1.0, a));
        pts.push(polar(3f64.sqrt(), a + 30.0));
        pts.push(polar(2.0, a));
    }
    let pts = place(pts, 10.0, DVec2::ZERO)
        .into_iter()
        .map(|p| qp(n.jitter(p, 0.005)))
        .collect::<Vec<_>>();
    PointCloud::planar(pts)
}

/// The 8 corners of a cube with edge 2, rotated (30° about z, then 20° about x) and moved to
/// (1, 2, 3), ±0.002 noise: octahedral symmetry O_h in 3D.
fn cube_points() -> PointCloud {
    let mut n = Noise(SplitMix64(10));
    let rot = glam::DMat3::from_rotation_x(20f64.to_radians())
        * glam::DMat3::from_rotation_z(30f64.to_radians());
    let mut pts = Vec::new();
    for i in 0..8 {
        let c = DVec3::new(
            if i & 1 == 0 { -1.0 } else { 1.0 },
            if i & 2 == 0 { -1.0 } else { 1.0 },
            if i & 4 == 0 { -1.0 } else { 1.0 },
        );
        let p = rot * c
            + DVec3::new(1.0, 2.0, 3.0)
            + DVec3::new(n.uniform(0.002), n.uniform(0.002), n.uniform(0.002));
        pts.push(DVec3::new(q(p.x), q(p.y), q(p.z)));
    }
    PointCloud::spatial(pts)
}

/// Every asset: file name and contents.
pub fn assets() -> Vec<(&'static str, String)> {
    let mut props = serde_json::Map::new();
    props.insert("name".into(), "house facade".into());
    props.insert("symmetry".into(), "mirror about x = 5, before noise".into());
    props.insert("noise".into(), 0.03.into());
    let house = house();
    let house_doc = Document {
        features: vec![FeatureMeta {
            rings: house.rings.len(),
            id: Some("house".into()),
            properties: Some(props),
        }],
        shape: house,
    };
    let points = |c: &PointCloud, f: Format| {
        symcore::write_points(c, f).expect("2D sets and non-SVG formats always write")
    };
    vec![
        (
            "house_facade.geojson",
            symcore::write_document(&house_doc, Format::GeoJson),
        ),
        ("chair.svg", symcore::write_shape(&chair(), Format::Svg)),
        ("gear24.obj", symcore::write_shape(&gear(), Format::Obj)),
        ("star5.wkt", symcore::write_shape(&star(), Format::Wkt)),
        ("leaf.txt", symcore::write_shape(&leaf(), Format::Text)),
        (
            "arch_window.svg",
            symcore::write_shape(&arch_window(), Format::Svg),
        ),
        (
            "letter_a.obj",
            symcore::write_shape(&letter_a(), Format::Obj),
        ),
        (
            "butterfly.obj",
            symcore::write_shape(&butterfly(), Format::Obj),
        ),
        ("hex_points.geojson", points(&hex_points(), Format::GeoJson)),
        ("cube_points.xyz", points(&cube_points(), Format::Text)),
    ]
}

#[allow(dead_code)] // the assets test includes this file for `assets()` only
fn main() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/assets");
    let check = std::env::args().any(|a| a == "--check");
    let mut stale = 0;
    for (name, text) in assets() {
        let path = format!("{dir}/{name}");
        if check {
            if std::fs::read_to_string(&path).ok().as_deref() != Some(text.as_str()) {
                eprintln!("{path}: differs from the generator's output");
                stale += 1;
            }
        } else {
            std::fs::write(&path, text).unwrap_or_else(|e| panic!("{path}: {e}"));
            println!("wrote {path}");
        }
    }
    if stale > 0 {
        std::process::exit(1);
    }
}
