//! `assets/`: the generator (`examples/make_assets.rs`) reproduces every file byte for
//! byte, and every asset reads by its extension, validates without warnings and has the
//! rings, vertices and structure `assets/README.md` describes.

#[path = "../../examples/make_assets.rs"]
mod make_assets;

use crate::support::cli::sym_json;
use crate::support::data::{ASSETS, asset, read_points_file, read_text};
use symcore::Dim;
use symcore::self_intersections;
use symcore::validate;

/// (file, rings, vertices) of the shape assets.
const SHAPES: [(&str, usize, usize); 8] = [
    ("house_facade.geojson", 7, 39),
    ("chair.svg", 2, 19),
    ("gear24.obj", 2, 120),
    ("star5.wkt", 1, 10),
    ("leaf.txt", 1, 32),
    ("arch_window.svg", 4, 40),
    ("letter_a.obj", 2, 11),
    ("butterfly.obj", 1, 32),
];

/// (file, points, dimension) of the point-set assets.
const POINTS: [(&str, usize, Dim); 2] = [
    ("hex_points.geojson", 19, Dim::Two),
    ("cube_points.xyz", 8, Dim::Three),
];

#[test]
fn regenerating_gives_identical_files() {
    let generated = make_assets::assets();
    assert_eq!(generated.len(), SHAPES.len() + POINTS.len());
    for (name, text) in generated {
        let on_disk = read_text(&format!("{ASSETS}/{name}"));
        assert!(
            on_disk == text,
            "assets/{name} is stale: run `cargo run --example make_assets`"
        );
    }
}

#[test]
fn every_shape_asset_reads_and_validates() {
    for (name, rings, vertices) in SHAPES {
        let raw = asset(name);
        let (shape, warnings) = validate(&raw).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(warnings.is_empty(), "{name}: {warnings:?}");
        assert_eq!(shape, raw, "{name}: validation changed nothing");
        assert_eq!(
            (shape.rings.len(), shape.vertex_count()),
            (rings, vertices),
            "{name}"
        );
        assert!(shape.rings.iter().all(|r| r.closed), "{name}");
        assert!(
            self_intersections(&shape).is_empty(),
            "{name} crosses itself"
        );
        // Exterior counter-clockwise, holes clockwise (how the generator builds them).
        assert!(shape.rings[0].signed_area() > 0.0, "{name}");
        assert!(
            shape.rings[1..].iter().all(|r| r.signed_area() < 0.0),
            "{name}"
        );
    }
}

#[test]
fn every_point_asset_reads() {
    for (name, n, dim) in POINTS {
        let cloud = read_points_file(&format!("{ASSETS}/{name}"));
        assert_eq!((cloud.points.len(), cloud.dim), (n, dim), "{name}");
        assert!(cloud.points.iter().all(|p| p.is_finite()), "{name}");
    }
}

#[test]
fn sym_info_runs_on_every_shape_asset() {
    for (name, rings, _) in SHAPES {
        let v = sym_json(&["-q", "info", &format!("{ASSETS}/{name}"), "--json"]);
        assert_eq!(v["input"]["rings"], rings, "{name}");
    }
}

/// The planted symmetries are there: exact assets have their group, noisy ones none exactly.
#[test]
fn planted_symmetries_are_detected() {
    let groups = [
        ("gear24.obj", "D24"),
        ("star5.wkt", "D5"),
        ("chair.svg", "D1"),
        ("arch_window.svg", "D1"),
        ("letter_a.obj", "D1"),
        ("house_facade.geojson", "C1"),
        ("butterfly.obj", "C1"),
        ("leaf.txt", "C1"),
    ];
    for (name, group) in groups {
        let r =
            symcore::detect_exact_shape(&asset(name), &symcore::ExactOptions::default()).unwrap();
        assert_eq!(r.group.name, group, "{name}");
    }
}

/// The symmetrization demo: the butterfly's mirror axis comes back at the planted 12°.
#[test]
fn butterfly_symmetrizes_about_the_planted_axis() {
    let r = symcore::symmetrize(&asset("butterfly.obj"), &Default::default()).unwrap();
    let angle = r.report.axis.angle_deg.rem_euclid(180.0);
    assert!((angle - 12.0).abs() < 1.0, "axis at {angle}°");
}
