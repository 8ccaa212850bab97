//! # symwasm — symcore in the browser
//!
//! A thin wasm-bindgen adapter: each export parses its arguments, calls one function of
//! [`api`] (which calls symcore exactly as the `sym` CLI does) and converts the result.
//! No logic lives here.
//!
//! | JS export | returns | CLI equivalent |
//! |---|---|---|
//! | `version()` | string | `sym --version` |
//! | `convert(text, from, to)` | string | `sym convert` |
//! | `info(text, format)` | report object | `sym info --json` |
//! | `parseShape(text, format)` | `{rings: [{points, closed}]}` | — (for drawing) |
//! | `parsePoints(text, format)` | `{dim, points}` | — (for drawing) |
//! | `writeShape(shape, to)` | string | — (downloads of a result shape) |
//! | `symmetrize(text, format, options)` | report object + `output` shape | `sym symmetrize --report -` |
//! | `detect(text, format, options)` | report object | `sym detect --json` |
//! | `renderSvg(text, format, options)` | string | `sym render -o out.svg` |
//! | `renderPng(text, format, options)` | `Uint8Array` | `sym render -o out.png` |
//!
//! Options are plain JS objects; a missing key takes its default, an unknown key is an
//! `OptionError`. `detect` takes the detector's own options ([`symcore::ExactOptions`],
//! [`symcore::ApproxOptions`]) plus `mode` and `points`, the renderers
//! [`symcore::RenderOptions`] plus `vertices` and `labels`; keys are the Rust field names,
//! in camelCase or snake_case (`maxGroupings`, `timeLimitS`, `lineWidth`). `symmetrize` takes
//! the flags of `sym symmetrize` (see [`api::SymmetrizeOptions`], [`api::DetectOptions`],
//! [`api::RenderOpts`]).
//!
//! Results are built with serde_json and handed to JS through `JSON.parse`, so every number
//! is bit-identical to the CLI's JSON output.
//!
//! # Errors
//! Every failure is a thrown JS `Error` whose `message` is the typed symcore error's message,
//! whose `name` is `FormatError`, `GeometryError`, `OptionError`, `RenderError` or
//! `MiqpError`, and whose `kind` property says more (e.g. `badnumber`, `toofewvertices`,
//! `allocation`, or the option's key).
//! symcore never panics on user data; should a bug panic anyway, the hook installed at start
//! logs the message to the console before the module aborts.

pub mod api;

use serde::Serialize;
use symcore::Error;
use wasm_bindgen::prelude::*;

#[wasm_bindgen]
extern "C" {
    /// `console.error`, for the panic hook.
    #[wasm_bindgen(js_namespace = console, js_name = error)]
    fn console_error(message: &str);
}

/// Runs when the module is instantiated: routes panics to the console.
#[wasm_bindgen(start)]
pub fn start() {
    std::panic::set_hook(Box::new(|info| {
        console_error(&format!("symwasm panicked (a bug, please report): {info}"));
    }));
}

/// Converts a typed error into a thrown JS `Error` (see the crate docs).
fn throw(e: Error) -> JsValue {
    let (name, kind) = api::error_kind(&e);
    let err = js_sys::Error::new(&e.to_string());
    err.set_name(name);
    // Reflect::set only fails on frozen objects; a fresh Error is not.
    let _ = js_sys::Reflect::set(&err, &"kind".into(), &kind.into());
    err.into()
}

/// Serialises a result and parses it into a JS value.
fn to_js<T: Serialize>(value: &T) -> Result<JsValue, JsValue> {
    let json = api::to_json(value).map_err(throw)?;
    js_sys::JSON::parse(&json)
}

/// `JSON.stringify` of a JS argument (`""` for `undefined`).
fn stringify(value: &JsValue) -> Result<String, JsValue> {
    if value.is_undefined() || value.is_null() {
        return Ok(String::new());
    }
    Ok(js_sys::JSON::stringify(value)?
        .as_string()
        .unwrap_or_default())
}

/// The library version.
#[wasm_bindgen]
pub fn version() -> String {
    api::version().to_string()
}

/// Reads `text` as format `from` and writes it as format `to` (`obj`, `txt`, ...).
#[wasm_bindgen]
pub fn convert(text: &str, from: &str, to: &str) -> Result<String, JsValue> {
    api::convert(text, from, to).map_err(throw)
}

/// The `sym info --json` report of a shape.
#[wasm_bindgen]
pub fn info(text: &str, format: &str) -> Result<JsValue, JsValue> {
    to_js(&api::info(text, format).map_err(throw)?)
}

/// The validated shape as `{rings: [{points: [[x, y], ...], closed}]}`.
#[wasm_bindgen(js_name = parseShape)]
pub fn parse_shape(text: &str, format: &str) -> Result<JsValue, JsValue> {
    to_js(&api::parse_shape(text, format).map_err(throw)?)
}

/// A point set as `{dim: "Two" | "Three", points: [[x, y, z], ...]}`.
#[wasm_bindgen(js_name = parsePoints)]
pub fn parse_points(text: &str, format: &str) -> Result<JsValue, JsValue> {
    to_js(&api::parse_points(text, format).map_err(throw)?)
}

/// Writes a shape object (as `parseShape` returns it) in format `to`.
#[wasm_bindgen(js_name = writeShape)]
pub fn write_shape(shape: &JsValue, to: &str) -> Result<String, JsValue> {
    api::write_shape(&stringify(shape)?, to).map_err(throw)
}

/// `sym detect --json`: options `{mode: "exact" | "approx", points, ...}` and the detector's
/// own (all optional; see [`api::DetectOptions`]).
#[wasm_bindgen]
pub fn detect(text: &str, format: &str, options: &JsValue) -> Result<JsValue, JsValue> {
    let opts: api::DetectOptions = api::parse_options(&stringify(options)?).map_err(throw)?;
    to_js(&api::detect(text, format, &opts).map_err(throw)?)
}

/// `sym render` to SVG text: options `{width, height, margin, background, lineWidth, vertices,
/// labels, ...}` (see [`api::RenderOpts`]).
#[wasm_bindgen(js_name = renderSvg)]
pub fn render_svg(text: &str, format: &str, options: &JsValue) -> Result<String, JsValue> {
    let opts: api::RenderOpts = api::parse_options(&stringify(options)?).map_err(throw)?;
    api::render_svg(text, format, &opts).map_err(throw)
}

/// `sym render` to PNG bytes (a `Uint8Array`); options as [`render_svg`].
#[wasm_bindgen(js_name = renderPng)]
pub fn render_png(text: &str, format: &str, options: &JsValue) -> Result<Vec<u8>, JsValue> {
    let opts: api::RenderOpts = api::parse_options(&stringify(options)?).map_err(throw)?;
    api::render_png(text, format, &opts).map_err(throw)
}

/// `sym symmetrize --report -`: the report object, with the symmetrized shape as `output`.
/// Options `{lambda, axis, step, hv, residual, maxMove, allowInvalid, keepContracted,
/// timeLimit, nodeLimit, paper, noRefine, strict, allAngles}` (all optional; see
/// [`api::SymmetrizeOptions`]).
#[wasm_bindgen]
pub fn symmetrize(text: &str, format: &str, options: &JsValue) -> Result<JsValue, JsValue> {
    let opts: api::SymmetrizeOptions = api::parse_options(&stringify(options)?).map_err(throw)?;
    to_js(&api::symmetrize(text, format, &opts).map_err(throw)?)
}
