//! Runs every case of `tests/bad_inputs/manifest.json` through its reader (and validation)
//! (or, stage `detect`, the exact detector's whole path from the text) and checks the error
//! kind and line; then feeds every bad file to every reader in every
//! mode to check that none panics.

use crate::support::data::{BAD_INPUTS, read_text};
use serde_json::Value;
use symcore::{Error, ExactOptions, Format, ReadAs, detect_exact, read_input, validate};

fn manifest() -> Vec<Value> {
    let v: Value =
        serde_json::from_str(&read_text(&format!("{BAD_INPUTS}/manifest.json"))).unwrap();
    v["cases"].as_array().unwrap().clone()
}

#[test]
fn every_case_fails_with_its_kind() {
    let cases = manifest();
    assert!(cases.len() >= 30, "{} cases", cases.len());
    let mut failures = Vec::new();
    for c in &cases {
        let file = c["file"].as_str().unwrap();
        let text = read_text(&format!("{BAD_INPUTS}/{file}"));
        let format = Format::from_name(c["format"].as_str().unwrap()).unwrap();
        let expect = c["expect"].as_str().unwrap();
        let points = c["read_as"] == "points";
        let got = match c["stage"].as_str().unwrap() {
            "read" => {
                let r = if points {
                    symcore::read_points(&text, format).map(|_| ())
                } else {
                    symcore::read_shape(&text, format).map(|_| ())
                };
                match r {
                    Ok(()) => "read succeeded".to_string(),
                    Err(e) => {
                        if let Some(line) = c.get("line").and_then(Value::as_u64)
                            && e.position.line as u64 != line
                        {
                            failures
                                .push(format!("{file}: line {} != {line}: {e}", e.position.line));
                        }
                        e.kind.name().to_string()
                    }
                }
            }
            "detect" => match detect_error(&text, format) {
                None => "detection succeeded".to_string(),
                Some((kind, line)) => {
                    if let Some(want) = c.get("line").and_then(Value::as_u64)
                        && line as u64 != want
                    {
                        failures.push(format!("{file}: line {line} != {want}"));
                    }
                    kind
                }
            },
            "validate" => match symcore::read_shape(&text, format) {
                Err(e) => format!("read failed: {e}"),
                Ok(s) => match validate(&s) {
                    Ok(_) => "validation passed".to_string(),
                    Err(e) => e.kind_name().to_string(),
                },
            },
            other => panic!("{file}: unknown stage {other}"),
        };
        if got != expect {
            failures.push(format!("{file}: expected {expect}, got {got}"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// What `sym detect --exact` meets on `text`: the error as `Variant/kind` with its line, or
/// `None` if detection succeeds.
fn detect_error(text: &str, format: Format) -> Option<(String, usize)> {
    let opts = ExactOptions::default();
    let e = match read_input(text, format, ReadAs::ShapeOrPoints) {
        Ok(input) => detect_exact(&input, &opts).err()?,
        Err(e) => e,
    };
    Some(match e {
        Error::Format(f) => (format!("Format/{}", f.kind.name()), f.position.line),
        Error::Geometry(g) => (format!("Geometry/{}", g.kind_name()), 0),
        Error::Mesh(m) => (format!("Mesh/{}", m.error.kind_name()), m.position.line),
        other => (format!("other: {other}"), 0),
    })
}

#[test]
fn no_reader_panics_on_any_bad_file() {
    for c in manifest() {
        let file = c["file"].as_str().unwrap();
        let text = read_text(&format!("{BAD_INPUTS}/{file}"));
        for f in Format::ALL {
            // Results do not matter here, only that each call returns; truncations
            // at every char boundary probe unterminated constructs.
            let mut cuts: Vec<usize> = (0..=text.len())
                .filter(|&i| text.is_char_boundary(i))
                .collect();
            if cuts.len() > 64 {
                let step = cuts.len() / 64;
                cuts = cuts.into_iter().step_by(step).collect();
            }
            for cut in cuts {
                let t = &text[..cut];
                if let Ok(s) = symcore::read_shape(t, f) {
                    let _ = validate(&s);
                }
                let _ = symcore::read_points(t, f);
                let _ = symcore::read_document(t, f);
                let _ = detect_error(t, f);
            }
        }
    }
}
