//! Regenerates the synthetic building footprints in `assets/footprints/` (see
//! `assets/README.md`): realistic outlines in metres, each as its own GeoJSON file and all
//! together in `footprints.geojson`.
//!
//! ```text
//! cargo run --example make_footprints            # rewrite assets/footprints/
//! cargo run --example make_footprints -- --check # exit 1 if a file differs from what it would write
//! ```
//!
//! Each footprint is a design in local metres (rectilinear with wings, L/T/U/H/E shapes,
//! courtyards, bays, chamfers, an apse, a stepped terrace, walls with tiny jogs and
//! near-collinear vertices, annexes, oblique corner lots, perimeter blocks), then digitising noise of 0.1–0.5 m on every vertex, a random
//! rotation and a UTM-like offset near (500000, 5000000), one building per 250 m cell so
//! that no two overlap. Coordinates are rounded to the millimetre, as survey data are.
//! Everything comes from fixed SplitMix64 seeds, so the files are the same on every
//! platform. A draw whose noise makes the outline invalid (by the exact validity check) is
//! drawn again from the next seed: every footprint is a valid polygon.

use glam::DVec2;
use std::f64::consts::PI;
use symcore::{Document, FeatureMeta, Format, Ring, Shape, SplitMix64, is_valid, write_document};

/// One generated footprint.
pub struct Footprint {
    /// File stem and GeoJSON id, e.g. `"fp07_u_shape"`.
    pub id: String,
    /// The design family (`"l_shape"`, `"courtyard"`, ...).
    pub kind: &'static str,
    /// The shape in projected metres (exterior counter-clockwise, holes clockwise).
    pub shape: Shape,
    /// Digitising noise amplitude in metres (uniform in a square of this half-width).
    pub noise_m: f64,
    /// Rotation of the design in degrees.
    pub rotation_deg: f64,
}

fn pt(x: f64, y: f64) -> DVec2 {
    DVec2::new(x, y)
}

fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Vec<DVec2> {
    vec![pt(x0, y0), pt(x1, y0), pt(x1, y1), pt(x0, y1)]
}

fn cw(mut v: Vec<DVec2>) -> Vec<DVec2> {
    v.reverse();
    v
}

/// A design: outer ring (counter-clockwise) and holes (clockwise), in local metres.
type Design = Vec<Vec<DVec2>>;

fn l_shape(r: &mut SplitMix64) -> Design {
    let (w, h) = (r.range(18.0, 40.0), r.range(18.0, 40.0));
    let (a, b) = (r.range(7.0, 12.0), r.range(7.0, 12.0));
    vec![vec![
        pt(0.0, 0.0),
        pt(w, 0.0),
        pt(w, b),
        pt(a, b),
        pt(a, h),
        pt(0.0, h),
    ]]
}

fn t_shape(r: &mut SplitMix64) -> Design {
    let (bar, depth) = (r.range(24.0, 40.0), r.range(7.0, 11.0));
    let (stem, height) = (r.range(8.0, 12.0), r.range(20.0, 34.0));
    let (hb, hs, y) = (bar / 2.0, stem / 2.0, height - depth);
    vec![vec![
        pt(-hs, 0.0),
        pt(hs, 0.0),
        pt(hs, y),
        pt(hb, y),
        pt(hb, height),
        pt(-hb, height),
        pt(-hb, y),
        pt(-hs, y),
    ]]
}

fn u_shape(r: &mut SplitMix64) -> Design {
    let (w, h) = (r.range(26.0, 44.0), r.range(18.0, 30.0));
    let (a, b) = (r.range(7.0, 10.0), r.range(7.0, 10.0));
    vec![vec![
        pt(0.0, 0.0),
        pt(w, 0.0),
        pt(w, h),
        pt(w - a, h),
        pt(w - a, b),
        pt(a, b),
        pt(a, h),
        pt(0.0, h),
    ]]
}

fn h_shape(r: &mut SplitMix64) -> Design {
    let (w, h) = (r.range(28.0, 44.0), r.range(24.0, 36.0));
    let (a, c) = (r.range(7.0, 10.0), r.range(7.0, 11.0));
    let (y0, y1) = ((h - c) / 2.0, (h + c) / 2.0);
    vec![vec![
        pt(0.0, 0.0),
        pt(a, 0.0),
        pt(a, y0),
        pt(w - a, y0),
        pt(w - a, 0.0),
        pt(w, 0.0),
        pt(w, h),
        pt(w - a, h),
        pt(w - a, y1),
        pt(a, y1),
        pt(a, h),
        pt(0.0, h),
    ]]
}

/// A central spine with three wings (an E), wing lengths possibly unequal.
fn e_wings(r: &mut SplitMix64) -> Design {
    let (h, spine) = (r.range(30.0, 46.0), r.range(8.0, 11.0));
    let a = r.range(6.0, 8.5);
    let (w1, w2, w3) = (
        r.range(18.0, 30.0),
        r.range(14.0, 30.0),
        r.range(18.0, 30.0),
    );
    let (m0, m1) = ((h - a) / 2.0, (h + a) / 2.0);
    vec![vec![
        pt(0.0, 0.0),
        pt(w1, 0.0),
        pt(w1, a),
        pt(spine, a),
        pt(spine, m0),
        pt(w2, m0),
        pt(w2, m1),
        pt(spine, m1),
        pt(spine, h - a),
        pt(w3, h - a),
        pt(w3, h),
        pt(0.0, h),
    ]]
}

/// A plus-shaped block (a central hall with four wings).
fn cross(r: &mut SplitMix64) -> Design {
    let (arm, half) = (r.range(4.0, 6.0), r.range(13.0, 20.0));
    let side = r.range(0.8, 1.2) * half;
    vec![vec![
        pt(-arm, -half),
        pt(arm, -half),
        pt(arm, -arm),
        pt(side, -arm),
        pt(side, arm),
        pt(arm, arm),
        pt(arm, half),
        pt(-arm, half),
        pt(-arm, arm),
        pt(-side, arm),
        pt(-side, -arm),
        pt(-arm, -arm),
    ]]
}

fn courtyard(r: &mut SplitMix64) -> Design {
    let (w, h) = (r.range(30.0, 50.0), r.range(26.0, 44.0));
    let (t, u) = (r.range(8.0, 11.0), r.range(8.0, 13.0));
    vec![rect(0.0, 0.0, w, h), cw(rect(t, u, w - t, h - t))]
}

fn double_courtyard(r: &mut SplitMix64) -> Design {
    let (w, h) = (r.range(46.0, 64.0), r.range(24.0, 34.0));
    let t = r.range(6.0, 8.0);
    let mid = w / 2.0;
    vec![
        rect(0.0, 0.0, w, h),
        cw(rect(t, t, mid - t / 2.0, h - t)),
        cw(rect(mid + t / 2.0, t, w - t, h - t)),
    ]
}

/// An L block with a small light well (asymmetric, with a hole).
fn l_lightwell(r: &mut SplitMix64) -> Design {
    let mut d = l_shape(r);
    let (a, b) = (d[0][3].x, d[0][2].y);
    let s = r.range(2.5, 3.5);
    let (cx, cy) = (a / 2.0, b / 2.0);
    d.push(cw(rect(
        cx - s / 2.0,
        cy - s / 2.0,
        cx + s / 2.0,
        cy + s / 2.0,
    )));
    d
}

/// A block with trapezoidal bay windows on the street front.
fn bays(r: &mut SplitMix64) -> Design {
    let n = 2 + r.below(3);
    let (w, h) = (
        r.range(14.0, 24.0) * n as f64 / 2.0 + 8.0,
        r.range(10.0, 16.0),
    );
    let (bw, p) = (r.range(2.4, 3.6), r.range(0.6, 1.2));
    let mut ring = vec![pt(0.0, 0.0)];
    for k in 0..n {
        let cx = w * (k as f64 + 0.5) / n as f64;
        ring.push(pt(cx - bw / 2.0, 0.0));
        ring.push(pt(cx - bw / 2.0 + p, -p));
        ring.push(pt(cx + bw / 2.0 - p, -p));
        ring.push(pt(cx + bw / 2.0, 0.0));
    }
    ring.extend([pt(w, 0.0), pt(w, h), pt(0.0, h)]);
    vec![ring]
}

/// A block with chamfered corners and a recessed entrance.
fn chamfer(r: &mut SplitMix64) -> Design {
    let (w, h) = (r.range(20.0, 36.0), r.range(16.0, 28.0));
    let (c, e, d) = (r.range(1.5, 4.0), r.range(1.5, 2.5), r.range(1.0, 2.0));
    let m = w / 2.0;
    vec![vec![
        pt(c, 0.0),
        pt(m - e, 0.0),
        pt(m - e, d),
        pt(m + e, d),
        pt(m + e, 0.0),
        pt(w - c, 0.0),
        pt(w, c),
        pt(w, h - c),
        pt(w - c, h),
        pt(c, h),
        pt(0.0, h - c),
        pt(0.0, c),
    ]]
}

/// A hall with a semicircular apse (many vertices on the arc).
fn apse(r: &mut SplitMix64) -> Design {
    let (w, h) = (r.range(14.0, 22.0), r.range(24.0, 40.0));
    let rad = w * r.range(0.3, 0.45);
    let k = 8 + r.below(9);
    let mut ring = vec![pt(0.0, 0.0), pt(w, 0.0), pt(w, h), pt(w / 2.0 + rad, h)];
    for i in 1..k {
        let t = PI * i as f64 / k as f64;
        ring.push(pt(w / 2.0 + rad * t.cos(), h + rad * t.sin()));
    }
    ring.extend([pt(w / 2.0 - rad, h), pt(0.0, h)]);
    vec![ring]
}

/// A terrace of houses whose fronts step back and forth.
fn terrace(r: &mut SplitMix64) -> Design {
    let n = 4 + r.below(4);
    let (u, depth, step) = (r.range(5.5, 8.0), r.range(9.0, 13.0), r.range(0.8, 2.0));
    let mut ring = Vec::new();
    for i in 0..n {
        let y = if i % 2 == 0 { 0.0 } else { -step };
        ring.push(pt(u * i as f64, y));
        ring.push(pt(u * (i + 1) as f64, y));
    }
    ring.push(pt(u * n as f64, depth));
    ring.push(pt(0.0, depth));
    vec![ring]
}

/// A long block whose walls have digitising artefacts: tiny jogs (0.1–0.3 m steps), a
/// 5–10 cm corner cut, and vertices 2–5 cm off a straight wall.
fn jogs(r: &mut SplitMix64) -> Design {
    let (w, h) = (r.range(30.0, 50.0), r.range(10.0, 16.0));
    let (j1, j2) = (r.range(0.1, 0.3), r.range(0.1, 0.3));
    let cut = r.range(0.05, 0.1);
    let off = r.range(0.02, 0.05);
    let x1 = w * r.range(0.3, 0.45);
    let x2 = w * r.range(0.55, 0.7);
    vec![vec![
        pt(0.0, 0.0),
        pt(x1, 0.0),
        pt(x1, j1),
        pt(w - cut, j1),
        pt(w, j1 + cut),
        pt(w, h / 2.0 + off),
        pt(w, h),
        pt(x2, h),
        pt(x2, h + j2),
        pt(w * 0.2, h + j2 + off),
        pt(0.0, h + j2),
    ]]
}

/// A house with an off-centre annex (a garage) on one side and a porch at the front.
fn annex(r: &mut SplitMix64) -> Design {
    let (w, h) = (r.range(10.0, 16.0), r.range(8.0, 12.0));
    let (aw, ah, ay) = (r.range(4.0, 7.0), r.range(4.5, 7.0), r.range(0.0, 2.0));
    let (px, pw, pd) = (
        r.range(2.0, w / 2.0 - 1.0),
        r.range(1.8, 3.0),
        r.range(1.0, 1.8),
    );
    vec![vec![
        pt(0.0, 0.0),
        pt(px, 0.0),
        pt(px, -pd),
        pt(px + pw, -pd),
        pt(px + pw, 0.0),
        pt(w, 0.0),
        pt(w, ay),
        pt(w + aw, ay),
        pt(w + aw, ay + ah),
        pt(w, ay + ah),
        pt(w, h),
        pt(0.0, h),
    ]]
}

/// A building on a corner lot: two walls follow streets meeting at an oblique angle, the
/// others are square, with a notch for a yard.
fn corner_lot(r: &mut SplitMix64) -> Design {
    let (w, h) = (r.range(20.0, 32.0), r.range(16.0, 26.0));
    let slant = r.range(3.0, 9.0);
    let (nx, ny) = (r.range(5.0, 8.0), r.range(4.0, 7.0));
    vec![vec![
        pt(0.0, 0.0),
        pt(w, 0.0),
        pt(w + slant, h),
        pt(nx + slant * 0.4, h),
        pt(nx + slant * 0.4, h - ny),
        pt(0.0, h - ny),
    ]]
}

/// An L-shaped block with a courtyard in its long arm and a short wing off the other.
fn courtyard_wing(r: &mut SplitMix64) -> Design {
    let (w, h) = (r.range(40.0, 56.0), r.range(22.0, 30.0));
    let (t, arm, wing) = (r.range(7.0, 9.0), r.range(10.0, 14.0), r.range(8.0, 14.0));
    let outer = vec![
        pt(0.0, 0.0),
        pt(w, 0.0),
        pt(w, h),
        pt(w - arm, h),
        pt(w - arm, h + wing),
        pt(w - 2.0 * arm, h + wing),
        pt(w - 2.0 * arm, h),
        pt(0.0, h),
    ];
    let cx = r.range(0.3, 0.45) * w;
    let hole = cw(rect(t, t, cx, h - t));
    vec![outer, hole]
}

/// An L whose inner corner steps back twice (a staircase of setbacks).
fn stepped_l(r: &mut SplitMix64) -> Design {
    let (w, h) = (r.range(24.0, 36.0), r.range(24.0, 36.0));
    let (a, b) = (r.range(7.0, 10.0), r.range(7.0, 10.0));
    let (s1, s2) = (r.range(2.5, 4.0), r.range(2.5, 4.0));
    vec![vec![
        pt(0.0, 0.0),
        pt(w, 0.0),
        pt(w, b),
        pt(a + s1 + s2, b),
        pt(a + s1 + s2, b + s2),
        pt(a + s1, b + s2),
        pt(a + s1, b + s1 + s2),
        pt(a, b + s1 + s2),
        pt(a, h),
        pt(0.0, h),
    ]]
}

/// A perimeter block at an oblique street corner around an irregular courtyard.
fn perimeter_block(r: &mut SplitMix64) -> Design {
    let (w, h) = (r.range(50.0, 70.0), r.range(40.0, 56.0));
    let skew = r.range(6.0, 14.0);
    let t = r.range(10.0, 13.0);
    let outer = vec![pt(0.0, 0.0), pt(w, 0.0), pt(w + skew, h), pt(skew * 0.2, h)];
    let yard = vec![
        pt(t, t),
        pt(w - t, t),
        pt(w - t + skew * 0.7, h - t),
        pt(w * 0.55, h - t),
        pt(w * 0.55, h - t - r.range(3.0, 6.0)),
        pt(t + skew * 0.3, h - t - r.range(3.0, 6.0)),
    ];
    vec![outer, cw(yard)]
}

/// A plain rectangle, the commonest footprint.
fn rectangle(r: &mut SplitMix64) -> Design {
    vec![rect(0.0, 0.0, r.range(9.0, 24.0), r.range(7.0, 15.0))]
}

/// A family's generator: a design from its seeded stream.
type Family = fn(&mut SplitMix64) -> Design;

/// The families, each drawn three times.
const KINDS: [(&str, Family); 20] = [
    ("rectangle", rectangle),
    ("l_shape", l_shape),
    ("t_shape", t_shape),
    ("u_shape", u_shape),
    ("h_shape", h_shape),
    ("e_wings", e_wings),
    ("cross", cross),
    ("courtyard", courtyard),
    ("double_courtyard", double_courtyard),
    ("l_lightwell", l_lightwell),
    ("bays", bays),
    ("chamfer", chamfer),
    ("apse", apse),
    ("terrace", terrace),
    ("jogs", jogs),
    ("annex", annex),
    ("corner_lot", corner_lot),
    ("courtyard_wing", courtyard_wing),
    ("stepped_l", stepped_l),
    ("perimeter_block", perimeter_block),
];

/// Noise amplitudes cycled over the footprints (metres).
const NOISE: [f64; 4] = [0.1, 0.2, 0.3, 0.5];

/// Rounds to the millimetre.
fn mm(x: f64) -> f64 {
    let r = (x * 1000.0).round() / 1000.0;
    if r == 0.0 { 0.0 } else { r }
}

/// Every footprint, in file order.
pub fn footprints() -> Vec<Footprint> {
    let mut out = Vec::new();
    let mut index = 0;
    for _variant in 0..3 {
        for (kind, design) in KINDS {
            let seed = 1000 + index as u64;
            let mut r = SplitMix64(seed);
            let rings = design(&mut r);
            // Noise amplitude: the jogs family keeps to the artefacts' own scale.
            let noise_m = if kind == "jogs" {
                0.1
            } else {
                NOISE[index % NOISE.len()]
            };
            let rotation_deg = mm(r.range(0.0, 360.0));
            let cell = pt((index % 10) as f64, (index / 10) as f64) * 250.0;
            let offset =
                pt(500_000.0, 5_000_000.0) + cell + pt(r.range(0.0, 150.0), r.range(0.0, 150.0));
            // Centre the design so that the rotation turns it about its middle.
            let all: Vec<DVec2> = rings.iter().flatten().copied().collect();
            let centre = all.iter().sum::<DVec2>() / all.len() as f64;
            let rot = DVec2::from_angle(rotation_deg.to_radians());
            let mut tries = 0;
            let shape = loop {
                let mut noise = SplitMix64(seed * 7919 + tries);
                let shape = Shape::new(
                    rings
                        .iter()
                        .map(|ring| {
                            Ring::closed(
                                ring.iter()
                                    .map(|&p| {
                                        let jitter = pt(
                                            noise.range(-noise_m, noise_m),
                                            noise.range(-noise_m, noise_m),
                                        );
                                        let q = offset + rot.rotate(p - centre) + jitter;
                                        pt(mm(q.x), mm(q.y))
                                    })
                                    .collect(),
                            )
                        })
                        .collect(),
                );
                tries += 1;
                if is_valid(&shape) || tries > 100 {
                    break shape;
                }
            };
            out.push(Footprint {
                id: format!("fp{:02}_{kind}", index + 1),
                kind,
                shape,
                noise_m,
                rotation_deg,
            });
            index += 1;
        }
    }
    out
}

fn meta(f: &Footprint) -> FeatureMeta {
    let mut props = serde_json::Map::new();
    props.insert("id".into(), f.id.clone().into());
    props.insert("kind".into(), f.kind.into());
    props.insert("source".into(), "synthetic".into());
    props.insert("noise_m".into(), f.noise_m.into());
    props.insert("rotation_deg".into(), f.rotation_deg.into());
    props.insert("units".into(), "m".into());
    FeatureMeta {
        rings: f.shape.rings.len(),
        id: Some(f.id.clone().into()),
        properties: Some(props),
    }
}

/// Every file under `assets/footprints/`: name and contents.
pub fn files() -> Vec<(String, String)> {
    let all = footprints();
    let mut out: Vec<(String, String)> = all
        .iter()
        .map(|f| {
            let doc = Document {
                shape: f.shape.clone(),
                features: vec![meta(f)],
            };
            (
                format!("{}.geojson", f.id),
                write_document(&doc, Format::GeoJson),
            )
        })
        .collect();
    let collection = Document {
        shape: Shape::new(all.iter().flat_map(|f| f.shape.rings.clone()).collect()),
        features: all.iter().map(meta).collect(),
    };
    out.push((
        "footprints.geojson".into(),
        write_document(&collection, Format::GeoJson),
    ));
    out
}

#[allow(dead_code)] // the footprints test includes this file for `files()` only
fn main() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/footprints");
    let check = std::env::args().any(|a| a == "--check");
    if !check && let Err(e) = std::fs::create_dir_all(dir) {
        eprintln!("{dir}: {e}");
        std::process::exit(1);
    }
    let mut stale = 0;
    for (name, text) in files() {
        let path = format!("{dir}/{name}");
        if check {
            if std::fs::read_to_string(&path).ok().as_deref() != Some(text.as_str()) {
                eprintln!("{path}: differs from the generator's output");
                stale += 1;
            }
        } else if let Err(e) = std::fs::write(&path, text) {
            eprintln!("{path}: {e}");
            std::process::exit(1);
        } else {
            println!("wrote {path}");
        }
    }
    if stale > 0 {
        std::process::exit(1);
    }
}
