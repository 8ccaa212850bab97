//! Labelled point sets and several inputs through the CLI: XYZ molecules, one JSON line per
//! input (and per XYZ frame) with `--approx` and `--exact`, a failing input reported in its
//! place, labels written back by `sym convert` and `sym rectify`, `--tolerance-rule paper`.

use crate::support::cli::{scratch_file, scratch_path, sym, sym_exit};
use serde_json::Value;

fn file(name: &str, text: &str) -> String {
    scratch_file("labels_cli", name, text)
}

fn lines(text: &str) -> Vec<Value> {
    text.lines()
        .map(|l| serde_json::from_str(l).unwrap_or_else(|e| panic!("{e}: {l}")))
        .collect()
}

/// The one (pretty) JSON object of a single input.
fn one(text: &str) -> Value {
    serde_json::from_str(text).unwrap_or_else(|e| panic!("{e}: {text}"))
}

const MOLECULES: &str = "3\nwater\nO 0 0 0.117\nH 0 0.757 -0.469\nH 0 -0.757 -0.469\n\
2\ncarbon monoxide\nC 0 0 0\nO 0 0 1.128\n\
3\ncarbon dioxide\nO 0 0 -1.16\nC 0 0 0\nO 0 0 1.16\n";

#[test]
fn one_json_line_per_input_and_frame() {
    let mols = file("mols.xyz", MOLECULES);
    let hex = file(
        "hex.txt",
        "1 0 a\n0.5 0.8660254 b\n-0.5 0.8660254 a\n-1 0 b\n-0.5 -0.8660254 a\n0.5 -0.8660254 b\n",
    );
    let out = sym(&["detect", &mols, &hex, "--approx", "--json"]).unwrap_or_else(|e| panic!("{e}"));
    let got = lines(&out);
    assert_eq!(got.len(), 4, "{out}");
    let groups: Vec<&str> = got
        .iter()
        .map(|v| {
            v["groupings"][0]["group"]["point_group_3d"]
                .as_str()
                .unwrap()
        })
        .collect();
    assert_eq!(groups, ["C2v", "C∞v", "D∞h", "D3h"]);
    assert_eq!(got[1]["input"]["frame"], 1);
    assert_eq!(got[3]["input"].get("frame"), None);
    assert_eq!(got[0]["groupings"][0]["labels"][0], "O");
    // Exact mode on the labelled hexagon: D3 (alternate points only map onto each other).
    let out = sym(&["detect", &hex, &hex, "--exact", "--json"]).unwrap_or_else(|e| panic!("{e}"));
    let got = lines(&out);
    assert_eq!(got.len(), 2);
    assert_eq!(got[0]["group"]["name"], "D3", "{out}");
}

#[test]
fn a_failing_input_is_reported_in_its_place() {
    let good = file("good.xyz", MOLECULES);
    let bad = file("bad.xyz", "2\nshort\nC 0 0 0\n");
    let (code, out) = sym_exit(&["detect", &good, &bad, "--approx", "--json"]);
    assert_eq!(code, 3, "{out}");
    let got = lines(&out);
    assert_eq!(got.len(), 4, "{out}");
    assert_eq!(got[3]["error"]["exit_code"], 3);
    assert!(
        got[3]["error"]["message"]
            .as_str()
            .unwrap()
            .contains("line 4"),
        "{out}"
    );
}

#[test]
fn labels_are_written_back() {
    let water = file(
        "water.xyz",
        "3\nwater\nO 0 0 0.117\nH 0 0.757 -0.469\nH 0 -0.757 -0.469\n",
    );
    let txt = scratch_path("labels_cli", "water.txt");
    sym(&["convert", &water, &txt]).unwrap_or_else(|e| panic!("{e}"));
    let text = std::fs::read_to_string(&txt).unwrap();
    assert!(text.lines().next().unwrap().ends_with(" O"), "{text}");
    // OBJ cannot hold labels.
    let obj = scratch_path("labels_cli", "water.obj");
    assert_ne!(sym_exit(&["convert", &water, &obj]).0, 0);
    // Rectified, the labels stay with their points.
    let noisy = file(
        "noisy.xyz",
        "3\nwater\nO 0.004 0 0.117\nH 0 0.757 -0.466\nH 0.002 -0.752 -0.469\n",
    );
    let out = scratch_path("labels_cli", "rect.xyz");
    sym(&["rectify", &noisy, "-o", &out]).unwrap_or_else(|e| panic!("{e}"));
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(text.contains("species"), "{text}");
    let v = one(&sym(&["detect", &out, "--approx", "--json"]).unwrap());
    assert_eq!(v["groupings"][0]["group"]["point_group_3d"], "C2v");
}

#[test]
fn tolerance_rule_paper() {
    let mols = file("co2.xyz", "3\nCO2\nO 0 0 -1.16\nC 0 0 0\nO 0 0 1.16\n");
    let v = one(&sym(&[
        "detect",
        &mols,
        "--approx",
        "--json",
        "--tolerance-rule",
        "paper",
    ])
    .unwrap());
    let g = &v["groupings"][0];
    assert_eq!(g["eps_source"], "paper");
    assert!((g["eps"].as_f64().unwrap() - 0.58).abs() < 1e-9, "{g}");
    assert_ne!(
        sym_exit(&[
            "detect",
            &mols,
            "--approx",
            "--tolerance-rule",
            "paper",
            "--eps",
            "0.1"
        ])
        .0,
        0
    );
}
