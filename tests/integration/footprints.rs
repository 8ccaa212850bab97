//! `assets/footprints/`: the generator (`examples/make_footprints.rs`) reproduces every file
//! byte for byte, and every footprint reads, is a valid polygon by the exact check, and
//! appears in the collection with its properties.

#[path = "../../examples/make_footprints.rs"]
mod make_footprints;

use symcore::{Format, read_document, read_shape, validate_polygon};

const DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/footprints");

#[test]
fn regenerating_gives_identical_files() {
    for (name, text) in make_footprints::files() {
        let on_disk = std::fs::read_to_string(format!("{DIR}/{name}"))
            .unwrap_or_else(|e| panic!("assets/footprints/{name}: {e}"));
        assert!(
            on_disk == text,
            "assets/footprints/{name} is stale: run `cargo run --example make_footprints`"
        );
    }
}

#[test]
fn every_footprint_is_valid_and_in_the_collection() {
    let all = make_footprints::footprints();
    assert_eq!(all.len(), 60);
    let text = std::fs::read_to_string(format!("{DIR}/footprints.geojson")).unwrap();
    let doc = read_document(&text, Format::GeoJson).unwrap();
    assert_eq!(doc.features.len(), all.len());
    let mut rings = 0;
    for (f, meta) in all.iter().zip(&doc.features) {
        let text = std::fs::read_to_string(format!("{DIR}/{}.geojson", f.id)).unwrap();
        let shape = read_shape(&text, Format::GeoJson).unwrap();
        assert_eq!(shape, f.shape, "{}", f.id);
        let report = validate_polygon(&shape);
        assert!(report.is_valid(), "{}: {:?}", f.id, report.violations);
        // Exterior first and counter-clockwise; holes inside it.
        assert!(shape.rings[0].signed_area() > 0.0, "{}", f.id);
        let nesting = report.nesting.unwrap();
        assert!((1..shape.rings.len()).all(|r| nesting.parent[r] == Some(0)));
        let props = meta.properties.as_ref().unwrap();
        assert_eq!(props["id"], f.id.as_str());
        assert_eq!(props["kind"], f.kind);
        assert_eq!(props["source"], "synthetic");
        let noise = props["noise_m"].as_f64().unwrap();
        assert!((0.1..=0.5).contains(&noise), "{}", f.id);
        // Projected metres near (500000, 5000000), a building-sized extent.
        let b = shape.bbox().unwrap();
        assert!(b.min.x > 499_000.0 && b.max.y < 5_003_000.0, "{}", f.id);
        assert!(b.size().max_element() < 120.0, "{}", f.id);
        assert_eq!(
            doc.shape.rings[rings..rings + shape.rings.len()],
            shape.rings[..]
        );
        rings += shape.rings.len();
    }
    // No two footprints of the collection overlap: the whole collection is valid.
    assert!(validate_polygon(&doc.shape).is_valid());
}
