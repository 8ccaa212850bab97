//! Feature layers end to end through the CLI: a FeatureCollection of footprints with bad
//! features among them is a batch (same features out, in order, properties and ids kept,
//! one report line each, exit 7 for the failures), the same on any thread count; GeoJSONSeq
//! and GeoPackage round trips keep geometry, attributes and CRS; geographic layers move in
//! metres.

use crate::support::cli::{scratch_path, sym_exit};
use serde_json::{Value, json};
use std::path::Path;
use symcore::{Feature, FeatureGeometry, GpkgReader};
use symmetry::footprints;

/// Runs `sym -q` in-process: (exit code, stdout).
fn sym(args: &[&str]) -> (u8, String) {
    let mut all = vec!["-q"];
    all.extend_from_slice(args);
    sym_exit(&all)
}

/// A scratch folder of its own for one test (`tag`).
fn dir(tag: &str) -> String {
    let d = scratch_path("gis", tag);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The bad features appended to a layer, with the status each must get.
fn bad_features() -> Vec<(Value, &'static str)> {
    vec![
        (
            json!({"type": "Feature", "id": "nan", "properties": {"name": "nan"},
                   "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [10, 0], [null, 5], [0, 10], [0, 0]]]}}),
            "invalid_geometry",
        ),
        (
            json!({"type": "Feature", "id": "empty", "properties": {"name": "empty"},
                   "geometry": {"type": "Polygon", "coordinates": []}}),
            "empty",
        ),
        (
            json!({"type": "Feature", "id": "point", "properties": {"name": "point"},
                   "geometry": {"type": "Point", "coordinates": [3, 4]}}),
            "unsupported",
        ),
        (
            json!({"type": "Feature", "id": "bowtie", "properties": {"name": "bowtie"},
                   "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [10, 10], [10, 0], [0, 10], [0, 0]]]}}),
            "invalid_geometry",
        ),
        (
            json!({"type": "Feature", "id": "null", "properties": {"name": "null"}, "geometry": null}),
            "empty",
        ),
        (
            json!({"type": "Feature", "id": "circle", "properties": {"name": "circle"},
                   "geometry": {"type": "Circle", "coordinates": [0, 0]}}),
            "unreadable",
        ),
    ]
}

/// `n` projected footprints with the bad features spliced in after every 50th, as
/// FeatureCollection text; returns the text and the expected status of the bad ones by id.
fn layer(n: usize) -> (String, Vec<(String, &'static str)>) {
    let mut v: Value = serde_json::from_str(&footprints::collection(n, 5, false)).unwrap();
    let fs = v["features"].as_array_mut().unwrap();
    let mut want = Vec::new();
    for (k, (f, status)) in bad_features().into_iter().enumerate() {
        want.push((f["id"].as_str().unwrap().to_string(), status));
        fs.insert((k * 50).min(fs.len()), f);
    }
    // NaN as Python's json writes it, not as null.
    let text = v.to_string().replacen("[null,5]", "[NaN,5]", 1);
    assert!(text.contains("NaN"));
    (text, want)
}

fn features(text: &str) -> Vec<Feature> {
    symcore::read_feature_collection(text).unwrap().features
}

#[test]
fn a_collection_of_footprints_is_a_batch_that_survives_bad_features() {
    let d = dir("batch");
    let (text, want) = layer(300);
    let input = format!("{d}/in.geojson");
    std::fs::write(&input, &text).unwrap();
    let (out, report) = (format!("{d}/out.geojson"), format!("{d}/r.ndjson"));
    let (code, _) = sym(&["symmetrize", &input, "-o", &out, "--report", &report]);
    assert_eq!(code, 7, "some features fail: exit 7");
    let before = features(&text);
    let after = features(&std::fs::read_to_string(&out).unwrap());
    assert_eq!(after.len(), before.len());
    let lines: Vec<Value> = std::fs::read_to_string(&report)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), before.len());
    let mut symmetrized = 0;
    for (i, (b, a)) in before.iter().zip(&after).enumerate() {
        assert_eq!(a.id, b.id, "feature {i}: id kept");
        assert_eq!(lines[i]["feature"], i);
        assert_eq!(lines[i]["id"], b.id.clone().unwrap_or(Value::Null));
        let (bp, ap) = (
            b.properties.as_ref().unwrap(),
            a.properties.as_ref().unwrap(),
        );
        for (k, v) in bp {
            assert_eq!(&ap[k], v, "feature {i}: property {k} kept");
        }
        let status = ap["sym_status"].as_str().unwrap();
        assert_eq!(lines[i]["outcome"], status);
        let bad = want
            .iter()
            .find(|(id, _)| Some(&json!(id)) == b.id.as_ref());
        match bad {
            Some((id, expected)) => {
                assert_eq!(status, *expected, "{id}: {}", ap["sym_error"]);
                assert!(
                    ap["sym_error"].as_str().is_some_and(|m| !m.is_empty()),
                    "{id}"
                );
                assert!(lines[i]["error"].is_string(), "{id}");
                // The input geometry is written back (NaN as null: JSON has no NaN).
                if *expected != "invalid_geometry" || id != "nan" {
                    assert_eq!(a.geometry, b.geometry, "{id}: input kept");
                }
            }
            None if status == "optimal" => {
                symmetrized += 1;
                assert_ne!(a.geometry, b.geometry, "feature {i} moved");
                assert_eq!(ap["sym_valid"], true);
                assert!(ap["sym_pairs"].as_u64().unwrap() >= 1);
                // The property is the report's displacement (metres here: EPSG:25832).
                // How far a footprint may move is issue 16's `--max-move`; without it the
                // default λ moves walls of L/T/U outlines by metres.
                let moved = ap["sym_max_move"].as_f64().unwrap();
                assert!(moved.is_finite() && moved >= 0.0, "feature {i}: {moved}");
                assert_eq!(lines[i]["quality"]["max_displacement"], ap["sym_max_move"]);
                assert_eq!(lines[i]["axis"]["angle_deg"], ap["sym_axis_deg"]);
            }
            None => {
                // Today only invalid output (crossing edges) fails a footprint; its input
                // is kept.
                assert_eq!(status, "invalid_output", "feature {i}");
                assert_eq!(a.geometry, b.geometry);
                assert_eq!(ap["sym_valid"], false);
            }
        }
    }
    assert!(symmetrized >= 200, "{symmetrized} of 300 symmetrized");
    // --no-props: the properties as they were.
    let out2 = format!("{d}/plain.geojson");
    sym(&["symmetrize", &input, "-o", &out2, "--no-props"]);
    let plain = features(&std::fs::read_to_string(&out2).unwrap());
    for (b, p) in before.iter().zip(&plain) {
        assert_eq!(p.properties, b.properties);
    }
    // (Debug text: NaN != NaN.)
    assert_eq!(
        format!(
            "{:?}",
            plain.iter().map(|f| &f.geometry).collect::<Vec<_>>()
        ),
        format!(
            "{:?}",
            after.iter().map(|f| &f.geometry).collect::<Vec<_>>()
        )
    );
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn the_output_is_the_same_on_any_thread_count() {
    let d = dir("threads");
    let input = format!("{d}/in.geojson");
    std::fs::write(&input, footprints::collection(120, 9, true)).unwrap();
    let run = |t: &str| {
        let out = format!("{d}/out{t}.geojson");
        let (code, _) = sym(&["symmetrize", &input, "-o", &out, "--threads", t]);
        assert!(code == 0 || code == 7, "{code}");
        std::fs::read(&out).unwrap()
    };
    let one = run("1");
    assert_eq!(run("2"), one);
    assert_eq!(run("3"), one);
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn geojsonseq_streams_to_the_same_answers() {
    let d = dir("seq");
    let (text, _) = layer(60);
    let fc = format!("{d}/in.geojson");
    std::fs::write(&fc, &text).unwrap();
    let seq = format!("{d}/in.geojsons");
    assert_eq!(sym(&["convert", &fc, &seq]).0, 0);
    let lines = std::fs::read_to_string(&seq).unwrap();
    assert_eq!(lines.lines().count(), features(&text).len());
    // Converting back gives the same features.
    let back = format!("{d}/back.geojson");
    assert_eq!(sym(&["convert", &seq, &back]).0, 0);
    assert_eq!(
        format!("{:?}", features(&std::fs::read_to_string(&back).unwrap())),
        format!("{:?}", features(&text))
    );
    let (a, b) = (format!("{d}/a.geojson"), format!("{d}/b.geojsonl"));
    assert_eq!(sym(&["symmetrize", &fc, "-o", &a]).0, 7);
    assert_eq!(sym(&["symmetrize", &seq, "-o", &b]).0, 7);
    let from_seq: Vec<Feature> = symcore::SeqReader::new(std::fs::read(&b).unwrap().as_slice())
        .map(Result::unwrap)
        .collect();
    // The same features, but an unreadable geometry's message names its line in the file
    // it came from (line 66 of the collection, line 7 of the sequence): compare statuses
    // there.
    let normal = |fs: Vec<Feature>| -> String {
        let fs: Vec<Feature> = fs
            .into_iter()
            .map(|mut f| {
                if let Some(p) = f.properties.as_mut()
                    && p["sym_status"] == "unreadable"
                {
                    p.remove("sym_error");
                }
                if let FeatureGeometry::Unreadable { .. } = f.geometry {
                    f.geometry = FeatureGeometry::Null;
                }
                f
            })
            .collect();
        format!("{fs:?}")
    };
    let from_fc = features(&std::fs::read_to_string(&a).unwrap());
    assert_eq!(from_fc.len(), from_seq.len());
    assert_eq!(normal(from_fc), normal(from_seq));
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn geopackage_round_trips_keep_geometry_attributes_and_crs() {
    let d = dir("gpkg");
    let (text, _) = layer(40);
    let fc = format!("{d}/in.geojson");
    std::fs::write(&fc, &text).unwrap();
    let gpkg = format!("{d}/in.gpkg");
    assert_eq!(sym(&["convert", &fc, &gpkg]).0, 0);
    let r = GpkgReader::open(Path::new(&gpkg), None).unwrap();
    assert_eq!(r.info().crs.as_ref().unwrap().srs_id, 25832);
    assert_eq!(r.info().name, "in");
    let from_gpkg: Vec<Feature> = r.map(Result::unwrap).collect();
    let original = features(&text);
    assert_eq!(from_gpkg.len(), original.len());
    // A GeoPackage is in `fid` order and integer ids become fids (as GDAL does), so the
    // bad features with string ids come first (and take fids 1, 2, ... that later integer
    // ids then cannot have): match features by their `name`.
    let name = |f: &Feature| f.properties.as_ref().unwrap()["name"].clone();
    for o in &original {
        let g = from_gpkg.iter().find(|g| name(g) == name(o)).unwrap();
        // Bit-identical geometry (WKB doubles), properties kept.
        if let FeatureGeometry::Geometry(_) = o.geometry {
            assert_eq!(format!("{:?}", g.geometry), format!("{:?}", o.geometry));
        }
        for (k, v) in o.properties.as_ref().unwrap() {
            assert_eq!(&g.properties.as_ref().unwrap()[k], v, "{k}");
        }
    }
    // Back to GeoJSON: the CRS is written as a legacy crs member.
    let back = format!("{d}/back.geojson");
    assert_eq!(sym(&["convert", &gpkg, &back]).0, 0);
    let back_fc =
        symcore::read_feature_collection(&std::fs::read_to_string(&back).unwrap()).unwrap();
    assert_eq!(back_fc.info.crs.unwrap().srs_id, 25832);
    // Symmetrize GeoPackage to GeoPackage: sym_* columns, CRS kept, bad rows kept.
    let out = format!("{d}/out.gpkg");
    assert_eq!(sym(&["symmetrize", &gpkg, "-o", &out]).0, 7);
    let r = GpkgReader::open(Path::new(&out), None).unwrap();
    assert_eq!(r.info().crs.as_ref().unwrap().srs_id, 25832);
    let cols: Vec<&str> = r.info().columns.iter().map(|c| c.name.as_str()).collect();
    for c in [
        "name",
        "kind",
        "height",
        "sym_status",
        "sym_axis_deg",
        "sym_max_move",
        "sym_valid",
    ] {
        assert!(cols.contains(&c), "{c} in {cols:?}");
    }
    let out_features: Vec<Feature> = r.map(Result::unwrap).collect();
    assert_eq!(out_features.len(), original.len());
    let statuses: Vec<&str> = out_features
        .iter()
        .map(|f| {
            f.properties.as_ref().unwrap()["sym_status"]
                .as_str()
                .unwrap()
        })
        .collect();
    assert!(statuses.contains(&"unsupported") && statuses.contains(&"optimal"));
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn geographic_layers_are_solved_in_metres() {
    let d = dir("geo");
    let input = format!("{d}/in.geojson");
    std::fs::write(&input, footprints::collection(20, 3, true)).unwrap();
    let moves = |extra: &[&str]| -> Vec<f64> {
        let out = format!("{d}/out.geojson");
        let mut args = vec!["symmetrize", input.as_str(), "-o", out.as_str()];
        args.extend_from_slice(extra);
        sym(&args);
        features(&std::fs::read_to_string(&out).unwrap())
            .iter()
            .filter_map(|f| f.properties.as_ref().unwrap()["sym_max_move"].as_f64())
            .collect()
    };
    let metres = moves(&[]);
    let degrees = moves(&["--crs", "planar"]);
    assert!(!metres.is_empty() && !degrees.is_empty());
    // --max-move is in metres on the ground too, and binding here.
    assert!(metres.iter().any(|&m| m > 0.5));
    let bounded = moves(&["--max-move", "0.5"]);
    assert_eq!(bounded.len(), metres.len());
    assert!(bounded.iter().all(|&m| m <= 0.5 + 1e-6), "{bounded:?}");
    // Vertex noise is ±0.15 m and footprints are 8–40 m: solved on the ground the moves
    // are millimetres to tens of metres; solved in degrees they are below 1e-3 (100 m).
    assert!(metres.iter().all(|&m| m > 1e-3 && m < 100.0), "{metres:?}");
    assert!(degrees.iter().all(|&m| m < 1e-3), "{degrees:?}");
    // The GeoPackage of a lon/lat GeoJSON says EPSG:4326.
    let gpkg = format!("{d}/ll.gpkg");
    assert_eq!(sym(&["symmetrize", &input, "-o", &gpkg]).0 % 7, 0);
    let r = GpkgReader::open(Path::new(&gpkg), None).unwrap();
    assert_eq!(r.info().crs.as_ref().unwrap().srs_id, 4326);
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn info_and_detect_give_one_result_per_feature_and_as_one_the_whole_layer() {
    let d = dir("info");
    let (text, _) = layer(10);
    let input = format!("{d}/in.geojson");
    std::fs::write(&input, &text).unwrap();
    let n = features(&text).len();
    let (code, out) = sym(&["info", &input, "--json"]);
    assert_eq!(code, 7, "bad features are failures");
    let lines: Vec<Value> = out
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), n);
    assert!(lines.iter().all(|l| l["feature"].is_u64()));
    // Five bad features cannot be read as shapes; the bowtie can, and info shows its
    // crossing.
    assert_eq!(lines.iter().filter(|l| l["error"].is_string()).count(), 5);
    let bowtie = lines.iter().find(|l| l["id"] == "bowtie").unwrap();
    assert_eq!(
        bowtie["self_intersections"].as_array().map(Vec::len),
        Some(1)
    );
    let (code, out) = sym(&["detect", &input, "--json"]);
    assert_eq!(code, 7);
    let lines: Vec<Value> = out
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), n);
    assert!(lines.iter().any(|l| l["group"]["name"].is_string()));
    // A clean layer: exit 0; --as-one reads it as one shape with every ring.
    let clean = format!("{d}/clean.geojson");
    std::fs::write(&clean, footprints::collection(5, 1, false)).unwrap();
    assert_eq!(sym(&["info", &clean]).0, 0);
    let (code, out) = sym(&["info", &clean, "--json", "--as-one"]);
    assert_eq!(code, 0);
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["input"]["rings"], 5);
    std::fs::remove_dir_all(&d).unwrap();
}
