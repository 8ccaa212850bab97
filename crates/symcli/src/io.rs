//! Reading inputs and writing outputs: files or `-` for stdin/stdout, formats by extension,
//! by `--from`/`--to`, or (stdin only) guessed from the content.

use crate::CliError;
use std::io::{Read, Write};
use symcore::formats::{self, Document, Format};
use symcore::shape::{PointCloud, Shape};
use symcore::validate::{ValidationWarning, validate};

/// Reads a whole file, or stdin for `-`. Text that is not UTF-8 is unreadable input
/// (exit 3); a file that cannot be opened is an I/O error (exit 5).
pub fn read_text(path: &str) -> Result<String, CliError> {
    let (name, res) = if path == "-" {
        let mut s = String::new();
        let r = std::io::stdin().read_to_string(&mut s).map(|_| s);
        ("stdin", r)
    } else {
        (path, std::fs::read_to_string(path))
    };
    res.map_err(|e| match e.kind() {
        std::io::ErrorKind::InvalidData => CliError::Input(format!("{name}: not UTF-8 text")),
        _ => CliError::Io(format!("{name}: {e}")),
    })
}

/// The format for `path`, from an explicit name or the extension. For `-` without a name,
/// `sniff` (the content) decides; writing stdout needs `--to`.
pub fn pick_format(path: &str, explicit: Option<&str>) -> Result<Format, CliError> {
    match explicit {
        // An unknown --from/--to name is a usage error; an unknown extension means the
        // input cannot be read as anything we know.
        Some(name) => Format::from_name(name).map_err(|e| CliError::Usage(e.message)),
        None if path == "-" => Err(CliError::Usage(
            "writing stdout needs --to (obj, txt, geojson, wkt, svg, json)".into(),
        )),
        None => Format::from_path(path).map_err(|e| CliError::Input(e.message)),
    }
}

/// Reads an input's text and decides its format (explicit, by extension, or guessed from
/// stdin's content).
pub fn read_input(path: &str, from: Option<&str>) -> Result<(String, Format), CliError> {
    let text = read_text(path)?;
    let format = input_format(path, from, &text)?;
    Ok((text, format))
}

/// The input format: explicit, by extension, or guessed from stdin's content.
fn input_format(path: &str, explicit: Option<&str>, text: &str) -> Result<Format, CliError> {
    if path == "-" && explicit.is_none() {
        return formats::sniff(text)
            .ok_or_else(|| CliError::Usage("cannot guess the format of stdin; use --from".into()));
    }
    pick_format(path, explicit)
}

/// A shape read and validated, with where it came from.
pub struct LoadedShape {
    /// The validated, normalised shape.
    pub shape: Shape,
    /// What validation changed.
    pub warnings: Vec<ValidationWarning>,
    /// The format used.
    pub format: Format,
    /// The path given.
    pub path: String,
}

/// Reads and validates a shape; errors carry the path.
pub fn load_shape(path: &str, from: Option<&str>) -> Result<LoadedShape, CliError> {
    let (doc, warnings, format) = load_document(path, from)?;
    Ok(LoadedShape {
        shape: doc.shape,
        warnings,
        format,
        path: path.to_string(),
    })
}

/// Reads and validates a shape with its metadata (GeoJSON properties).
pub fn load_document(
    path: &str,
    from: Option<&str>,
) -> Result<(Document, Vec<ValidationWarning>, Format), CliError> {
    let (text, format) = read_input(path, from)?;
    let doc = formats::read_document(&text, format)
        .map_err(|e| CliError::Input(format!("{path}: {e}")))?;
    let (doc, warnings) = validate_document(path, doc)?;
    Ok((doc, warnings, format))
}

/// Validates a document's shape in place.
pub fn validate_document(
    path: &str,
    mut doc: Document,
) -> Result<(Document, Vec<ValidationWarning>), CliError> {
    let (shape, warnings) =
        validate(&doc.shape).map_err(|e| CliError::Geometry(format!("{path}: {e}")))?;
    doc.shape = shape;
    Ok((doc, warnings))
}

/// Reads a point set (2D or 3D).
pub fn load_points(path: &str, from: Option<&str>) -> Result<(PointCloud, Format), CliError> {
    let (text, format) = read_input(path, from)?;
    let cloud =
        formats::read_points(&text, format).map_err(|e| CliError::Input(format!("{path}: {e}")))?;
    check_points(path, &cloud)?;
    Ok((cloud, format))
}

/// Rejects non-finite or overflowing points (the point-set side of the validation policy).
pub fn check_points(path: &str, cloud: &PointCloud) -> Result<(), CliError> {
    if let Some(i) = cloud.points.iter().position(|p| !p.is_finite()) {
        return Err(CliError::Geometry(format!(
            "{path}: point {i} is not finite"
        )));
    }
    let limit = symcore::validate::MAX_COORDINATE;
    if let Some(i) = cloud
        .points
        .iter()
        .position(|p| p.abs().max_element() > limit)
    {
        return Err(CliError::Geometry(format!(
            "{path}: point {i} exceeds the coordinate limit {limit:e}"
        )));
    }
    Ok(())
}

/// Writes text to a file, or to `out` for `-`.
pub fn write_text(path: &str, text: &str, out: &mut dyn Write) -> Result<(), CliError> {
    if path == "-" {
        out.write_all(text.as_bytes())
            .map_err(|e| CliError::Io(format!("stdout: {e}")))
    } else {
        std::fs::write(path, text).map_err(|e| CliError::Io(format!("{path}: {e}")))
    }
}

/// Prints a JSON value (pretty) followed by a newline.
pub fn print_json(value: &impl serde::Serialize, out: &mut dyn Write) -> Result<(), CliError> {
    let s = serde_json::to_string_pretty(value).map_err(|e| CliError::Io(format!("json: {e}")))?;
    writeln!(out, "{s}").map_err(|e| CliError::Io(format!("stdout: {e}")))
}
