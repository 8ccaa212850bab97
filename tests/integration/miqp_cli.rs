//! `sym miqp`: JSON in, JSON out, exit codes, limits.

use crate::support::cli::{scratch_file, sym as sym_text, sym_exit as sym};
use crate::support::data::read_text;
use serde_json::Value;

fn tmp(name: &str, text: &str) -> String {
    scratch_file("miqp_cli", name, text)
}

/// The numbers of a JSON array.
fn numbers(v: &Value) -> Vec<f64> {
    let a = v.as_array().unwrap_or_else(|| panic!("not an array: {v}"));
    a.iter().map(|x| x.as_f64().unwrap()).collect()
}

#[test]
fn portfolio_example_is_solved_to_optimality() {
    let (code, out) = sym(&["miqp", "assets/miqp/portfolio.json", "--json"]);
    assert_eq!(code, 0, "{out}");
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["status"], "optimal");
    let (x, z) = (numbers(&v["x"]), numbers(&v["z"]));
    assert_eq!(x.len(), 6);
    assert!(z.iter().all(|&zi| zi == 0.0 || zi == 1.0), "{z:?}");
    assert!(z.iter().sum::<f64>() >= 3.0, "at most 3 assets held: {z:?}");
    assert!((x.iter().sum::<f64>() - 1.0).abs() < 1e-9);
    for (xi, zi) in x.iter().zip(&z) {
        assert!(*xi >= -1e-12);
        if *zi == 1.0 {
            assert!(xi.abs() < 1e-9);
        }
    }
    let (obj, bound) = (
        v["objective"].as_f64().unwrap(),
        v["bound"].as_f64().unwrap(),
    );
    assert!(bound <= obj + 1e-12 && v["gap"].as_f64().unwrap() <= 1e-9);
    assert!(v["nodes"].as_u64().unwrap() >= 1);
    assert!(v["time_ms"].as_f64().is_some());
    // The same problem through the library gives the same objective.
    let p = symcore::miqp::json::parse_problem(&read_text("assets/miqp/portfolio.json")).unwrap();
    let r = p.solve(&symcore::miqp::MiqpOptions::default()).unwrap();
    assert_eq!(r.objective, obj);
    // Text mode.
    let (code, text) = sym(&["miqp", "assets/miqp/portfolio.json"]);
    assert_eq!(code, 0);
    assert!(text.starts_with("status: optimal\n"), "{text}");
}

#[test]
fn infeasible_problem_prints_status_and_exits_6() {
    let (code, out) = sym(&["miqp", "assets/miqp/infeasible.json", "--json"]);
    assert_eq!(code, 6);
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["status"], "infeasible");
    assert!(v["objective"].is_null());
}

#[test]
fn node_limit_is_a_status_and_deterministic() {
    let a = sym(&[
        "miqp",
        "assets/miqp/portfolio.json",
        "--json",
        "--node-limit",
        "2",
    ]);
    let b = sym(&[
        "miqp",
        "assets/miqp/portfolio.json",
        "--json",
        "--node-limit",
        "2",
    ]);
    assert_eq!(a.0, 0);
    let (va, vb): (Value, Value) = (
        serde_json::from_str(&a.1).unwrap(),
        serde_json::from_str(&b.1).unwrap(),
    );
    assert_eq!(va["status"], "node_limit");
    assert_eq!(va["nodes"], 2);
    for k in ["status", "objective", "bound", "gap", "x", "z", "nodes"] {
        assert_eq!(va[k], vb[k], "{k}");
    }
}

#[test]
fn malformed_problems_exit_3_with_a_message() {
    for (text, needle) in [
        ("{\"n\": 2", "malformed"),
        (r#"{"n": 2, "m": 0, "g": [1]}"#, "g: length 1, expected 2"),
        (
            r#"{"n": 2, "m": 0, "h": [[1, 3], [3, 1]]}"#,
            "not positive semidefinite",
        ),
        (
            r#"{"n": 1, "m": 1, "c": [0], "indicators": [{"z": 1, "a": [1], "sense": "eq", "b": 0}]}"#,
            "indicators[0].z",
        ),
        (
            r#"{"n": 1, "m": 0, "lower": [1], "upper": [0]}"#,
            "lower bound",
        ),
        (
            r#"{"n": 1, "m": 0, "linear": [{"a": [1], "sense": "ge", "b": 0}]}"#,
            "malformed",
        ),
    ] {
        let path = tmp("bad.json", text);
        let err = sym_text(&["miqp", &path]).expect_err(text);
        assert_eq!(err.exit_code(), 3, "{text}: {err}");
        assert!(err.to_string().contains(needle), "{text}: {err}");
    }
    let limit = sym_text(&["miqp", "assets/miqp/portfolio.json", "--time-limit=-1"]);
    assert_eq!(limit.unwrap_err().exit_code(), 2);
    let missing = sym_text(&["miqp", "no/such/file.json"]);
    assert_eq!(missing.unwrap_err().exit_code(), 5);
}
