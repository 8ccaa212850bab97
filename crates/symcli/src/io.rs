//! Reading inputs and writing outputs: files or `-` for stdin/stdout, formats by extension
//! or by `--from`/`--to`.

use crate::CliError;
use std::io::{Read, Write};
use symcore::formats::{self, Format};
use symcore::shape::Shape;
use symcore::validate::{ValidationWarning, validate};

/// Reads a whole file, or stdin for `-`.
pub fn read_text(path: &str) -> Result<String, CliError> {
    if path == "-" {
        let mut s = String::new();
        std::io::stdin()
            .read_to_string(&mut s)
            .map_err(|e| CliError::Io(format!("stdin: {e}")))?;
        Ok(s)
    } else {
        std::fs::read_to_string(path).map_err(|e| CliError::Io(format!("{path}: {e}")))
    }
}

/// The format for `path`, from an explicit name or the extension (stdin needs a name).
pub fn pick_format(path: &str, explicit: Option<&str>) -> Result<Format, CliError> {
    match explicit {
        Some(name) => Ok(Format::from_name(name)?),
        None if path == "-" => Err(CliError::Usage(
            "reading stdin or writing stdout needs --from/--to".into(),
        )),
        None => Ok(Format::from_path(path)?),
    }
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
    let format = pick_format(path, from)?;
    let text = read_text(path)?;
    let raw =
        formats::read_shape(&text, format).map_err(|e| CliError::Input(format!("{path}: {e}")))?;
    let (shape, warnings) =
        validate(&raw).map_err(|e| CliError::Geometry(format!("{path}: {e}")))?;
    Ok(LoadedShape {
        shape,
        warnings,
        format,
        path: path.to_string(),
    })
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
