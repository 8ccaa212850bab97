//! Synthetic building footprints for the batch tests, benches and examples: rectangles and
//! L, T and U outlines of 8–40 m, rotated at random, with extra vertices along the walls
//! (4–60 vertices in all) and vertex noise, laid out on a 100 m grid. Deterministic in the
//! seed (SplitMix64).

use glam::DVec2;
use serde_json::{Value, json};
use symcore::SplitMix64;

/// The outline kinds, in the order footprint `i` cycles through them.
pub const KINDS: [&str; 4] = ["rect", "L", "T", "U"];

/// Centre of the geographic layout (Zürich), degrees.
const LON0: f64 = 8.54;
const LAT0: f64 = 47.37;

/// One footprint's ring (counter-clockwise, no closing repeat), in metres about the
/// origin of its grid cell.
fn outline(kind: &str, rng: &mut SplitMix64) -> Vec<DVec2> {
    let mut u = |lo: f64, hi: f64| rng.range(lo, hi);
    let w = u(8.0, 40.0);
    let h = u(8.0, 40.0);
    let a = u(0.3, 0.7);
    let b = u(0.3, 0.7);
    let p = |x: f64, y: f64| DVec2::new(x, y);
    match kind {
        "rect" => vec![p(0.0, 0.0), p(w, 0.0), p(w, h), p(0.0, h)],
        "L" => vec![
            p(0.0, 0.0),
            p(w, 0.0),
            p(w, h * a),
            p(w * b, h * a),
            p(w * b, h),
            p(0.0, h),
        ],
        "T" => {
            let (s0, s1) = (w * (0.5 - a / 2.0 * 0.6), w * (0.5 + a / 2.0 * 0.6));
            vec![
                p(s0, 0.0),
                p(s1, 0.0),
                p(s1, h * b),
                p(w, h * b),
                p(w, h),
                p(0.0, h),
                p(0.0, h * b),
                p(s0, h * b),
            ]
        }
        _ => {
            let (s0, s1) = (w * (0.5 - a * 0.3), w * (0.5 + a * 0.3));
            vec![
                p(0.0, 0.0),
                p(w, 0.0),
                p(w, h),
                p(s1, h),
                p(s1, h * b),
                p(s0, h * b),
                p(s0, h),
                p(0.0, h),
            ]
        }
    }
}

/// Footprint `i` of the layout with `seed`: its kind and ring in metres (grid position
/// included), with up to `max_extra` collinear extra vertices per wall and noise of
/// ±`noise` metres on every vertex.
pub fn footprint(i: usize, seed: u64, noise: f64, max_extra: u64) -> (&'static str, Vec<DVec2>) {
    let mut rng = SplitMix64(seed ^ (i as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15));
    let kind = KINDS[i % KINDS.len()];
    let base = outline(kind, &mut rng);
    let theta = rng.unit() * std::f64::consts::TAU;
    let rot = DVec2::from_angle(theta);
    let origin = DVec2::new((i % 100) as f64 * 100.0, (i / 100) as f64 * 100.0);
    let mut ring = Vec::new();
    for k in 0..base.len() {
        let (s, e) = (base[k], base[(k + 1) % base.len()]);
        let extra = rng.next_u64() % (max_extra + 1);
        for j in 0..=extra {
            let t = j as f64 / (extra + 1) as f64;
            ring.push(s.lerp(e, t));
        }
    }
    ring.truncate(60);
    let mut jitter = || (rng.unit() * 2.0 - 1.0) * noise;
    let ring = ring
        .into_iter()
        .map(|q| origin + rot.rotate(q) + DVec2::new(jitter(), jitter()))
        .collect();
    (kind, ring)
}

/// Metres about the layout origin → longitude/latitude about Zürich (local equirectangular).
pub fn to_lon_lat(p: DVec2) -> DVec2 {
    let k = std::f64::consts::PI * 6_371_008.8 / 180.0;
    DVec2::new(LON0 + p.x / (k * LAT0.to_radians().cos()), LAT0 + p.y / k)
}

/// The GeoJSON Feature of footprint `i`, with properties `name`, `kind`, `height`.
pub fn feature(i: usize, seed: u64, geographic: bool) -> Value {
    let (kind, ring) = footprint(i, seed, 0.15, 3);
    let mut coords: Vec<Value> = ring
        .iter()
        .map(|&p| {
            let q = if geographic {
                to_lon_lat(p)
            } else {
                p + DVec2::new(500_000.0, 5_200_000.0)
            };
            json!([q.x, q.y])
        })
        .collect();
    coords.push(coords[0].clone());
    json!({
        "type": "Feature",
        "id": i,
        "properties": {"name": format!("b{i}"), "kind": kind, "height": 3.0 + (i % 7) as f64},
        "geometry": {"type": "Polygon", "coordinates": [coords]}
    })
}

/// A FeatureCollection of `n` footprints: longitude/latitude (RFC 7946) when `geographic`,
/// else metres in EPSG:25832 (declared with a legacy `crs` member).
pub fn collection(n: usize, seed: u64, geographic: bool) -> String {
    let features: Vec<Value> = (0..n).map(|i| feature(i, seed, geographic)).collect();
    let mut fc = json!({"type": "FeatureCollection", "features": features});
    if !geographic {
        fc["crs"] = json!({"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::25832"}});
    }
    fc.to_string()
}
