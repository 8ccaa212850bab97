//! The browser API as plain Rust: text in, serialisable values out, typed errors.
//!
//! Everything the wasm bindings in the crate root export goes through one function here, so
//! the logic can be tested natively (`cargo test -p symwasm`) and stays identical to what the
//! `sym` CLI does with the same input: the CLI reads a file, validates it and calls the same
//! symcore entry points; this module does the same on a string.

use serde::Serialize;
use symcore::Error;
use symcore::error::OptionError;
use symcore::formats::{self, Format};
use symcore::report::{InputSummary, Report, ShapeInfo};
use symcore::shape::{PointCloud, Shape};
use symcore::validate::{ValidationWarning, validate};

/// `input.path` of reports made in the browser: there is no file.
pub const NO_PATH: &str = "";

/// The crate version (the same as `sym --version`).
pub fn version() -> &'static str {
    env!("CARGO_PKG_VERSION")
}

/// Parses a format name as the CLI's `--from/--to` spell it (`obj`, `txt`, ...).
///
/// # Errors
/// [`symcore::error::FormatErrorKind::UnknownFormat`] for a name no reader knows.
pub fn format(name: &str) -> Result<Format, Error> {
    Ok(Format::from_name(name)?)
}

/// Reads and validates a shape, as the CLI's loader does.
///
/// # Errors
/// A [`symcore::error::FormatError`] for unreadable text, a
/// [`symcore::error::GeometryError`] for unusable geometry.
pub fn load_shape(text: &str, format_name: &str) -> Result<(Shape, Vec<ValidationWarning>), Error> {
    let raw = formats::read_shape(text, format(format_name)?)?;
    Ok(validate(&raw)?)
}

/// `sym convert`: reads `text` as `from`, validates it, writes it as `to`.
///
/// # Errors
/// As [`load_shape`], plus an unknown `to` format.
///
/// # Examples
/// ```
/// let obj = symwasm::api::convert("0 0\n1 0\n0 1\n", "txt", "obj").unwrap();
/// assert!(obj.contains("f 1 2 3"));
/// let back = symwasm::api::convert(&obj, "obj", "txt").unwrap();
/// assert_eq!(back.lines().filter(|l| !l.is_empty()).count(), 3);
/// ```
pub fn convert(text: &str, from: &str, to: &str) -> Result<String, Error> {
    let to = format(to)?;
    let (shape, _) = load_shape(text, from)?;
    Ok(formats::write_shape(&shape, to))
}

/// `sym info --json`: the same report, with an empty `input.path`.
///
/// # Errors
/// As [`load_shape`].
///
/// # Examples
/// ```
/// let r = symwasm::api::info("0 0\n2 0\n2 2\n0 2\n", "txt").unwrap();
/// assert_eq!(r.input.edges, 4);
/// assert_eq!(r.results.area, 4.0);
/// ```
pub fn info(text: &str, format_name: &str) -> Result<Report<ShapeInfo>, Error> {
    let (shape, warnings) = load_shape(text, format_name)?;
    let warnings = warnings.iter().map(ToString::to_string).collect();
    let info = ShapeInfo::of(&shape, warnings);
    let fmt = format(format_name)?;
    let input = InputSummary::of_shape(NO_PATH, fmt.name(), &shape);
    Ok(Report::new("info", input, info))
}

/// The validated shape itself, for drawing: `{rings: [{points: [[x, y], ...], closed}]}`.
///
/// # Errors
/// As [`load_shape`].
pub fn parse_shape(text: &str, format_name: &str) -> Result<Shape, Error> {
    Ok(load_shape(text, format_name)?.0)
}

/// A point set (2D or 3D) for drawing and detection: `{dim, points: [[x, y, z], ...]}`.
///
/// # Errors
/// A [`symcore::error::FormatError`] for unreadable text or an unknown format.
pub fn parse_points(text: &str, format_name: &str) -> Result<PointCloud, Error> {
    Ok(formats::read_points(text, format(format_name)?)?)
}

/// Writes a shape given as JSON (the form [`parse_shape`] returns) in format `to`, after
/// validating it like any other input.
///
/// # Errors
/// An [`OptionError`] named `shape` when the JSON is not a shape; otherwise as [`load_shape`].
pub fn write_shape(shape_json: &str, to: &str) -> Result<String, Error> {
    let to = format(to)?;
    let shape: Shape = serde_json::from_str(shape_json)
        .map_err(|e| OptionError::new("shape", abbreviate(shape_json), e.to_string()))?;
    let (shape, _) = validate(&shape)?;
    Ok(formats::write_shape(&shape, to))
}

/// Parses a JS options object (already `JSON.stringify`-ed; `undefined` arrives as an empty
/// string) into `T`, whose serde attributes give the CLI's defaults and reject unknown keys.
///
/// # Errors
/// An [`OptionError`] named `options` that quotes serde's message (which names the field).
pub fn parse_options<T: serde::de::DeserializeOwned + Default>(json: &str) -> Result<T, Error> {
    let trimmed = json.trim();
    if trimmed.is_empty() || trimmed == "null" {
        return Ok(T::default());
    }
    serde_json::from_str(trimmed)
        .map_err(|e| OptionError::new("options", abbreviate(trimmed), e.to_string()).into())
}

/// Serialises a result for the JS side (which `JSON.parse`s it: f64 survive exactly, since
/// serde_json prints the shortest round-trip form).
///
/// # Errors
/// An [`OptionError`] named `output` if serialisation fails (only non-string map keys can
/// make it fail; none of our types has them).
pub fn to_json<T: Serialize>(value: &T) -> Result<String, Error> {
    serde_json::to_string(value).map_err(|e| OptionError::new("output", "", e.to_string()).into())
}

/// First 60 characters of a value, for error messages.
fn abbreviate(s: &str) -> String {
    let mut out: String = s.chars().take(60).collect();
    if out.len() < s.len() {
        out.push('…');
    }
    out
}

/// The JS `Error.name` and a machine-readable kind for each error, so the page can tell a
/// bad file from a bad option without parsing messages.
pub fn error_kind(e: &Error) -> (&'static str, String) {
    match e {
        Error::Format(f) => ("FormatError", format!("{:?}", f.kind).to_ascii_lowercase()),
        Error::Geometry(g) => {
            let dbg = format!("{g:?}");
            let variant = dbg.split([' ', '{', '(']).next().unwrap_or("").to_string();
            ("GeometryError", variant.to_ascii_lowercase())
        }
        Error::Option(o) => ("OptionError", o.name.to_string()),
        Error::Problem(_) => ("ProblemError", "problem".to_string()),
        _ => ("SymError", "other".to_string()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn info_matches_the_geometry_of_a_square_with_a_hole() {
        let text = "0 0\n4 0\n4 4\n0 4\n\n1 1\n1 2\n2 2\n2 1\n";
        let r = info(text, "txt").unwrap();
        assert_eq!(r.input.rings, 2);
        assert_eq!(r.input.vertices, 8);
        assert_eq!(r.results.area, 15.0);
        assert_eq!(r.command, "info");
        assert_eq!(r.input.path, NO_PATH);
        assert!(r.results.ring_details[1].hole);
    }

    #[test]
    fn bad_inputs_are_typed_errors() {
        let e = info("0 0\n1 x\n", "txt").unwrap_err();
        assert_eq!(error_kind(&e).0, "FormatError");
        assert_eq!(error_kind(&e).1, "badnumber");
        assert!(e.to_string().contains("line 2"), "{e}");
        let e = info("0 0\n1 0\n", "txt").unwrap_err();
        assert_eq!(error_kind(&e), ("GeometryError", "toofewvertices".into()));
        let e = info("0 0\n1 0\n0 1\n", "nope").unwrap_err();
        assert_eq!(error_kind(&e).1, "unknownformat");
        let e = convert("0 0\n1 0\n0 1\n", "txt", "nope").unwrap_err();
        assert_eq!(error_kind(&e).0, "FormatError");
        let e = write_shape("{\"rings\": 3}", "obj").unwrap_err();
        assert_eq!(error_kind(&e), ("OptionError", "shape".into()));
    }

    #[test]
    fn shape_json_round_trips_through_write_shape() {
        let text = "0 0\n3 0\n3 1.5\n0.1 2.7\n";
        let shape = parse_shape(text, "txt").unwrap();
        let json = to_json(&shape).unwrap();
        let out = write_shape(&json, "txt").unwrap();
        assert_eq!(parse_shape(&out, "txt").unwrap(), shape);
        assert_eq!(convert(text, "txt", "txt").unwrap(), out);
    }

    #[derive(serde::Deserialize, Default, Debug, PartialEq)]
    #[serde(default, deny_unknown_fields, rename_all = "camelCase")]
    struct Opts {
        time_limit: Option<f64>,
        step_deg: f64,
    }

    #[test]
    fn options_default_when_absent_and_reject_unknown_keys() {
        assert_eq!(parse_options::<Opts>("").unwrap(), Opts::default());
        assert_eq!(parse_options::<Opts>("null").unwrap(), Opts::default());
        let o: Opts = parse_options(r#"{"timeLimit": 2.5}"#).unwrap();
        assert_eq!(o.time_limit, Some(2.5));
        let e = parse_options::<Opts>(r#"{"lamda": 3}"#).unwrap_err();
        assert_eq!(error_kind(&e), ("OptionError", "options".into()));
        assert!(e.to_string().contains("lamda"), "{e}");
    }
}
