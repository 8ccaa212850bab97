//! `sym info` / `sym convert` end to end (in process): outputs and exit codes
//! (2 usage, 3 unreadable input, 4 invalid geometry, 5 I/O).

use crate::support::cli::{scratch_file, scratch_path, sym_exit as sym};
use crate::support::data::{BAD_INPUTS as BAD, PAPER, POINTSETS as POINTS, ROOT};
use serde_json::Value;

fn tmp(name: &str) -> String {
    scratch_path("cli", name)
}

#[test]
fn info_json_envelope() {
    let (code, out) = sym(&["-q", "info", &format!("{PAPER}/building.obj"), "--json"]);
    assert_eq!(code, 0);
    let v: Value = serde_json::from_str(&out).unwrap();
    for key in ["schema_version", "tool", "version", "command", "input"] {
        assert!(v.get(key).is_some(), "{key} missing");
    }
    assert_eq!(v["input"]["rings"], 5);
    assert_eq!(v["input"]["vertices"], 71);
    assert_eq!(v["input"]["format"], "obj");
    assert_eq!(v["ring_details"].as_array().unwrap().len(), 5);
}

#[test]
fn exit_codes() {
    // 2: usage (clap and after parsing).
    assert_eq!(sym(&["info"]).0, 2);
    assert_eq!(sym(&["info", "x.obj", "--bogus"]).0, 2);
    assert_eq!(
        sym(&["convert", &format!("{PAPER}/bird.obj"), "-"]).0,
        2,
        "stdout needs --to"
    );
    assert_eq!(
        sym(&["info", &format!("{PAPER}/bird.obj"), "--from", "dxf"]).0,
        2
    );
    assert_eq!(
        sym(&["convert", &format!("{PAPER}/bird.obj"), &tmp("x.dxf")]).0,
        2
    );
    // 3: unreadable input.
    assert_eq!(sym(&["info", &format!("{BAD}/wkt_unterminated.wkt")]).0, 3);
    assert_eq!(
        sym(&["info", &format!("{BAD}/obj_face_index_zero.obj")]).0,
        3
    );
    assert_eq!(sym(&["info", &format!("{BAD}/manifest.json")]).0, 3);
    assert_eq!(sym(&["info", &format!("{ROOT}/Cargo.toml")]).0, 3);
    // 4: invalid geometry.
    assert_eq!(
        sym(&["info", &format!("{BAD}/txt_two_vertex_ring.txt")]).0,
        4
    );
    assert_eq!(sym(&["info", &format!("{BAD}/obj_huge.obj")]).0, 4);
    // 5: I/O.
    assert_eq!(sym(&["info", &format!("{BAD}/does_not_exist.obj")]).0, 5);
    let no_dir = format!("{BAD}/no/such/dir/out.svg");
    assert_eq!(
        sym(&["convert", &format!("{PAPER}/bird.obj"), &no_dir]).0,
        5
    );
}

#[test]
fn convert_through_every_format_is_exact() {
    let src = format!("{PAPER}/Great_bell.obj");
    let (_, reference) = sym(&["convert", &src, "-", "--to", "txt"]);
    let mut prev = src.clone();
    for ext in ["geojson", "wkt", "svg", "json", "txt", "obj"] {
        let next = tmp(&format!("bell.{ext}"));
        assert_eq!(sym(&["convert", &prev, &next]).0, 0, "{prev} -> {next}");
        prev = next;
    }
    let (code, back) = sym(&["convert", &prev, "-", "--to", "txt"]);
    assert_eq!(code, 0);
    assert_eq!(back, reference);
}

#[test]
fn convert_keeps_geojson_properties() {
    let src = scratch_file(
        "cli",
        "props.geojson",
        r#"{"type": "FeatureCollection", "features": [
  {"type": "Feature", "id": "a", "properties": {"name": "left", "n": 1},
   "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [0, 1], [0, 0]]]}},
  {"type": "Feature", "properties": {"name": "right"},
   "geometry": {"type": "LineString", "coordinates": [[5, 0], [6, 1]]}}]}"#,
    );
    let (code, out) = sym(&["convert", &src, "-", "--to", "geojson"]);
    assert_eq!(code, 0);
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["features"][0]["id"], "a");
    assert_eq!(v["features"][0]["properties"]["name"], "left");
    assert_eq!(v["features"][1]["properties"]["name"], "right");
    assert_eq!(v["features"][1]["geometry"]["type"], "LineString");
}

#[test]
fn convert_point_sets() {
    let src = format!("{POINTS}/cube1.json");
    let (code, xyz) = sym(&["convert", &src, "-", "--to", "xyz"]);
    assert_eq!(code, 0);
    assert_eq!(xyz.lines().count(), 8);
    assert!(xyz.lines().all(|l| l.split_whitespace().count() == 3));
    // 3D points cannot be drawn as SVG.
    assert_eq!(sym(&["convert", &src, "-", "--to", "svg"]).0, 2);
    let (code, wkt) = sym(&[
        "convert",
        &format!("{POINTS}/hexx2_2d.json"),
        "-",
        "--to",
        "wkt",
    ]);
    assert_eq!(code, 0);
    assert!(wkt.starts_with("MULTIPOINT ("), "{wkt}");
}
