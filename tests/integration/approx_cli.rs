//! `sym detect --approx` and `sym rectify` end to end: outputs, the JSON envelope, the
//! picture, exit codes for bad input, and determinism.

use crate::support::cli::{scratch_file, scratch_path, sym, sym_json as json};
use crate::support::data::POINTSETS;

fn tmp(name: &str) -> String {
    scratch_path("approx_cli", name)
}

/// Writes a scratch input file and returns its path.
fn input_file(name: &str, text: &str) -> String {
    scratch_file("approx_cli", name, text)
}

fn set(name: &str) -> String {
    format!("{POINTSETS}/{name}.json")
}

#[test]
fn detect_reports_the_papers_cube2_groupings() {
    let file = set("cube2");
    let text = sym(&["detect", &file, "--approx"]).unwrap_or_else(|e| panic!("{e}"));
    assert!(text.contains("grouping 0 (default): 10 points"), "{text}");
    assert!(text.contains("group C3v (order 6"), "{text}");
    assert!(text.contains("grouping 1: 8 points"), "{text}");
    assert!(text.contains("merged: [0, 1, 2]"), "{text}");
    assert!(text.contains("group Oh (order 48"), "{text}");
    let v = json(&["detect", &file, "--approx", "--json"]);
    assert_eq!(v["schema_version"], 1);
    assert_eq!(v["command"], "detect");
    assert_eq!(v["mode"], "approx");
    assert_eq!(v["input"]["vertices"], 10);
    let g = &v["groupings"];
    assert_eq!(
        (g[0]["points"].as_u64(), g[0]["symmetries"].as_u64()),
        (Some(10), Some(6))
    );
    assert_eq!(
        (g[1]["points"].as_u64(), g[1]["symmetries"].as_u64()),
        (Some(8), Some(48))
    );
    assert_eq!(g[1]["group"]["name"], "Oh");
    assert_eq!(g[1]["group"]["order"], 48);
    assert_eq!(g[1]["permutations"].as_array().map(Vec::len), Some(48));
    assert_eq!(g[1]["tolerance"].as_array().map(Vec::len), Some(2));
    assert_eq!(g[0]["eps_source"], "auto");
}

#[test]
fn eps_and_max_groupings_are_honoured() {
    let file = set("penta_2d");
    let v = json(&[
        "detect",
        &file,
        "--approx",
        "--eps",
        "0.2",
        "--max-groupings",
        "2",
        "--json",
    ]);
    let g = v["groupings"].as_array().cloned().unwrap_or_default();
    assert_eq!(g.len(), 2);
    assert_eq!(g[0]["eps"], 0.2);
    assert_eq!(g[0]["eps_source"], "fixed");
    assert_eq!(
        (g[0]["symmetries"].as_u64(), g[1]["symmetries"].as_u64()),
        (Some(10), Some(2))
    );
    assert_eq!(g[0]["group"]["name"], "D5");
}

#[test]
fn polygon_files_and_plain_text_points_work() {
    // A polygon file: its vertices (a noisy square).
    let obj = input_file(
        "square.obj",
        "v 1 1.01 0\nv -0.99 1 0\nv -1 -1 0\nv 1 -0.98 0\nf 1 2 3 4\n",
    );
    let v = json(&["detect", &obj, "--approx", "--points", "--json"]);
    assert_eq!(v["groupings"][0]["symmetries"], 8);
    // Plain `x y z` points: a noisy octahedron.
    let xyz = input_file(
        "octa.xyz",
        "1 0 0\n-1 0.01 0\n0 1 0\n0 -1 0.01\n0 0 1\n0.01 0 -1\n",
    );
    let v = json(&["detect", &xyz, "--approx", "--json"]);
    assert_eq!(v["dim"], 3);
    assert_eq!(v["groupings"][0]["group"]["name"], "Oh");
}

#[test]
fn rectify_writes_an_exactly_symmetric_set() {
    let file = set("cube2");
    let out = tmp("cube8.xyz");
    let s = sym(&["rectify", &file, "-o", &out, "--grouping", "1", "--json"])
        .unwrap_or_else(|e| panic!("{e}"));
    let v: serde_json::Value = serde_json::from_str(&s).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(
        (v["grouping"].as_u64(), v["points"].as_u64()),
        (Some(1), Some(8))
    );
    assert_eq!(v["group"], "Oh");
    // Read back: exactly symmetric, so a round-off tolerance still finds all 48.
    let first_grouping = |path: &str| {
        let args = [
            "detect",
            path,
            "--approx",
            "--eps",
            "1e-9",
            "--max-groupings",
            "1",
            "--json",
        ];
        let v = json(&args);
        (
            v["groupings"][0]["points"].clone(),
            v["groupings"][0]["symmetries"].clone(),
        )
    };
    assert_eq!(first_grouping(&out), (8.into(), 48.into()));
    // Default grouping: the most points, then the largest group.
    let out0 = tmp("cube10.json");
    sym(&["rectify", &file, "-o", &out0]).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(first_grouping(&out0), (10.into(), 6.into()));
}

#[test]
fn png_is_written() {
    let file = set("hexx2_2d");
    let png = tmp("hexx2.png");
    sym(&["detect", &file, "--approx", "--png", &png]).unwrap_or_else(|e| panic!("{e}"));
    let bytes = std::fs::read(&png).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(&bytes[1..4], b"PNG");
    let png3 = tmp("icosa.png");
    let file3 = set("icosa1");
    sym(&["detect", &file3, "--approx", "--png", &png3]).unwrap_or_else(|e| panic!("{e}"));
    assert!(std::fs::metadata(&png3).is_ok_and(|m| m.len() > 100));
}

#[test]
fn bad_inputs_give_typed_errors_and_exit_codes() {
    let code = |args: &[&str]| sym(args).err().map(|e| e.exit_code());
    assert_eq!(code(&["detect", "/nonexistent/p.xyz", "--approx"]), Some(5));
    let bad = input_file("bad.xyz", "1 2 3\n4 five 6\n");
    assert_eq!(code(&["detect", &bad, "--approx"]), Some(3));
    // One point is a valid set (group Kh), not an error.
    let one = input_file("one.xyz", "1 2 3\n");
    let text = sym(&["detect", &one, "--approx", "--json"]).unwrap_or_else(|e| panic!("{e}"));
    assert!(text.contains("\"point_group_3d\": \"Kh\""), "{text}");
    let same = input_file("same.xyz", "1 2 3\n1 2 3\n1 2 3\n");
    let e = sym(&["detect", &same, "--approx"]).err();
    assert_eq!(e.as_ref().map(|e| e.exit_code()), Some(4));
    assert!(e.is_some_and(|e| e.to_string().contains("same.xyz")));
    let sq = set("square2_2d");
    assert_eq!(code(&["detect", &sq, "--approx", "--eps", "-1"]), Some(2));
    assert_eq!(
        code(&["detect", &sq, "--approx", "--max-groupings", "0"]),
        Some(2)
    );
    assert_eq!(
        code(&["detect", &sq, "--approx", "--axis", "0,0,0,0,0,1"]),
        Some(2)
    );
    assert_eq!(
        code(&["rectify", &sq, "-o", &tmp("x.xyz"), "--grouping", "7"]),
        Some(2)
    );
    assert_eq!(
        code(&["rectify", &sq, "-o", "-", "--json", "--to", "txt"]),
        Some(2)
    );
}

#[test]
fn output_is_deterministic() {
    let file = set("snubcube");
    let strip = |mut v: serde_json::Value| {
        v["time_ms"] = serde_json::Value::Null;
        v
    };
    let a = strip(json(&["detect", &file, "--approx", "--json"]));
    let b = strip(json(&["detect", &file, "--approx", "--json"]));
    assert_eq!(a, b);
}
