//! Runs the exact validity check on shapes given as JSON lines, for scripts that compare it
//! with other tools (`scripts/validity_vs_shapely.py`) or measure outputs.
//!
//! ```text
//! cargo run --release --example validity_check < shapes.jsonl > reports.jsonl
//! cargo run --release --example validity_check -- FILE...   # shape files, one report each
//! ```
//!
//! Each input line is a shape as `sym convert --to json` writes it, `{"rings": [{"closed":
//! true, "points": [[x, y], ...]}, ...]}`, optionally with `"parent": [null, 0, ...]`, the
//! reference nesting (each ring's containing ring) to judge the nesting against. Each output
//! line is the `ValidityReport` as JSON with a `"valid"` member added; a line that does not
//! parse gives `{"error": "..."}`. Files are read by extension with `symcore::read_shape`.

use serde_json::{Value, json};
use std::io::{BufRead, Write};
use symcore::{Format, Nesting, Shape, read_shape, validate_polygon, validate_polygon_against};

fn report(shape: &Shape, parent: Option<Vec<Option<usize>>>) -> Value {
    let r = match parent {
        Some(parent) => validate_polygon_against(shape, &Nesting { parent }),
        None => validate_polygon(shape),
    };
    let mut v = serde_json::to_value(&r).unwrap_or(Value::Null);
    if let Value::Object(m) = &mut v {
        m.insert("valid".into(), r.is_valid().into());
    }
    v
}

fn line(text: &str) -> Value {
    let value: Value = match serde_json::from_str(text) {
        Ok(v) => v,
        Err(e) => return json!({ "error": e.to_string() }),
    };
    let parent = value
        .get("parent")
        .and_then(|p| serde_json::from_value::<Vec<Option<usize>>>(p.clone()).ok());
    let rings = value.get("rings").cloned().unwrap_or(Value::Null);
    match serde_json::from_value::<Shape>(json!({ "rings": rings })) {
        Ok(shape) => report(&shape, parent),
        Err(e) => json!({ "error": e.to_string() }),
    }
}

fn main() {
    let files: Vec<String> = std::env::args().skip(1).collect();
    let stdout = std::io::stdout();
    let mut out = stdout.lock();
    if files.is_empty() {
        for text in std::io::stdin().lock().lines() {
            let Ok(text) = text else { break };
            if text.trim().is_empty() {
                continue;
            }
            let _ = writeln!(out, "{}", line(&text));
        }
        return;
    }
    for path in files {
        let v = match (std::fs::read_to_string(&path), Format::from_path(&path)) {
            (Ok(text), Ok(format)) => match read_shape(&text, format) {
                Ok(shape) => report(&shape, None),
                Err(e) => json!({ "error": e.to_string() }),
            },
            (Err(e), _) => json!({ "error": e.to_string() }),
            (_, Err(e)) => json!({ "error": e.to_string() }),
        };
        let _ = writeln!(out, "{}", json!({ "path": path, "report": v }));
    }
}
