//! The bad-input table `tests/bad_inputs.json`, checked natively through the same `api`
//! functions the wasm exports call (the Node test checks it again through the wasm build).

use serde_json::Value;
use symwasm::api;

fn cases() -> Vec<Value> {
    let text = include_str!("bad_inputs.json");
    let doc: Value = serde_json::from_str(text).expect("bad_inputs.json is valid JSON");
    doc["cases"].as_array().expect("a `cases` array").clone()
}

#[test]
fn every_bad_input_is_a_typed_error_from_every_entry_point() {
    let cases = cases();
    assert!(cases.len() >= 25, "only {} cases", cases.len());
    let mut failures = Vec::new();
    for c in &cases {
        let name = c["name"].as_str().unwrap_or("?");
        let format = c["format"].as_str().unwrap_or("");
        let text = c["text"].as_str().unwrap_or("");
        let results = [
            ("info", api::info(text, format).map(|_| ())),
            ("convert", api::convert(text, format, "obj").map(|_| ())),
            ("parse_shape", api::parse_shape(text, format).map(|_| ())),
            (
                "render_svg",
                api::render_svg(text, format, &api::RenderOpts::default()).map(|_| ()),
            ),
            (
                "symmetrize",
                api::symmetrize(text, format, &api::SymmetrizeOptions::default()).map(|_| ()),
            ),
        ];
        // `convert` converts a text holding points (3D vertices, MultiPoint) as a point set.
        let as_points = c["kind"].as_str() == Some("unsupported")
            && symcore::Format::from_name(format)
                .ok()
                .and_then(|f| symcore::read_points(text, f).ok())
                .is_some();
        for (entry, r) in results {
            if entry == "convert" && as_points {
                continue;
            }
            let Err(e) = r else {
                failures.push(format!("{name}: {entry} accepted it"));
                continue;
            };
            let (got_name, got_kind) = api::error_kind(&e);
            if let Some(want) = c["error"].as_str()
                && want != got_name
            {
                failures.push(format!(
                    "{name}: {entry} gave {got_name} ({e}), want {want}"
                ));
            }
            if let Some(want) = c["kind"].as_str()
                && want != got_kind
            {
                failures.push(format!(
                    "{name}: {entry} gave kind {got_kind} ({e}), want {want}"
                ));
            }
            if e.to_string().is_empty() {
                failures.push(format!("{name}: {entry} gave an empty message"));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Detection reads a text that is no valid shape as a point set, so some bad shapes are
/// fine inputs there; what must hold is that nothing panics and every failure is typed.
#[test]
fn detection_of_bad_inputs_never_panics_and_fails_with_a_message() {
    for c in cases() {
        let name = c["name"].as_str().unwrap_or("?");
        let format = c["format"].as_str().unwrap_or("");
        let text = c["text"].as_str().unwrap_or("");
        for mode in [api::DetectMode::Exact, api::DetectMode::Approx] {
            for points in [false, true] {
                let opts = api::DetectOptions {
                    mode,
                    points,
                    ..Default::default()
                };
                if let Err(e) = api::detect(text, format, &opts) {
                    assert!(!e.to_string().is_empty(), "{name}: {mode:?} empty message");
                    assert_ne!(api::error_kind(&e).0, "SymError", "{name}: {e}");
                }
            }
        }
    }
}
