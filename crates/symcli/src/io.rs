//! Reading inputs and writing outputs: files or `-` for stdin/stdout, formats by extension,
//! by `--from`/`--to`, or (stdin only) guessed from the content. What a text holds and
//! whether it is valid is symcore's [`read_input`](symcore::read_input); this module only
//! finds the text and its format.

use crate::CliError;
use std::io::{Read, Write};
use symcore::{Format, Input, PointCloud, ReadAs, ReadOptions, Shape, ValidationWarning};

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
            "writing stdout needs --to (obj, txt, xyz, geojson, wkt, svg, json)".into(),
        )),
        None => Format::from_path(path).map_err(|e| CliError::Input(e.message)),
    }
}

/// Reads an input's text and decides its format (explicit, by extension, or guessed from
/// stdin's content).
pub fn read_source(path: &str, from: Option<&str>) -> Result<(String, Format), CliError> {
    let text = read_text(path)?;
    let format = if path == "-" && from.is_none() {
        Format::sniff(&text)
            .ok_or_else(|| CliError::Usage("cannot guess the format of stdin; use --from".into()))?
    } else {
        pick_format(path, from)?
    };
    Ok((text, format))
}

/// Reads and validates an input as `read_as` says; errors name the path.
pub fn load(path: &str, from: Option<&str>, read_as: ReadAs) -> Result<(Input, Format), CliError> {
    let (text, format) = read_source(path, from)?;
    let input =
        symcore::read_input(&text, format, read_as).map_err(|e| CliError::about(path, e))?;
    Ok((input, format))
}

/// Reads and validates every input a file holds (one per frame of a multi-frame XYZ file,
/// else one) as `read_as` says; errors name the path.
pub fn load_all(
    path: &str,
    from: Option<&str>,
    read_as: ReadAs,
    read: &ReadOptions,
) -> Result<(Vec<Input>, Format), CliError> {
    let (text, format) = read_source(path, from)?;
    check_label_field(read, format)?;
    let inputs =
        symcore::read_inputs(&text, format, read_as, read).map_err(|e| CliError::about(path, e))?;
    Ok((inputs, format))
}

/// `--label-field` names a field of the formats that have named fields only.
pub fn check_label_field(read: &ReadOptions, format: Format) -> Result<(), CliError> {
    match &read.label_field {
        Some(f) if !matches!(format, Format::GeoJson | Format::Json | Format::Xyz) => {
            Err(CliError::Usage(format!(
                "--label-field {f}: {format} has no named fields (geojson properties, json \
                 members and extended xyz columns do; text labels are a column of their own)"
            )))
        }
        _ => Ok(()),
    }
}

/// The reader options from `--label-field`.
pub fn read_options(label_field: Option<&str>) -> ReadOptions {
    match label_field {
        Some(f) => ReadOptions::default().label_field(f),
        None => ReadOptions::default(),
    }
}

/// What `read_input` never gives for what was asked.
fn other_kind(path: &str) -> CliError {
    CliError::Input(format!("{path}: read as the other kind of input"))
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
    let (text, format) = read_source(path, from)?;
    shape_from_text(path, &text, format)
}

/// Validates a shape from a text already read from `path`; errors carry the path.
pub fn shape_from_text(path: &str, text: &str, format: Format) -> Result<LoadedShape, CliError> {
    let input =
        symcore::read_input(text, format, ReadAs::Shape).map_err(|e| CliError::about(path, e))?;
    let Input::Shape { document, warnings } = input else {
        return Err(other_kind(path));
    };
    let (shape, path) = (document.shape, path.to_string());
    Ok(LoadedShape {
        shape,
        warnings,
        format,
        path,
    })
}

/// A point set read from a file, with where it came from.
pub struct LoadedPoints {
    /// The points (a shape file gives its vertices), coordinates checked.
    pub cloud: PointCloud,
    /// The format used.
    pub format: Format,
    /// The path given.
    pub path: String,
}

impl LoadedPoints {
    /// The report's summary of this input.
    pub fn summary(&self) -> symcore::InputSummary {
        symcore::InputSummary::of_points(&self.path, self.format.name(), &self.cloud)
    }
}

/// Reads a point set (2D or 3D; a shape file gives its vertices) with the reader options
/// `read`; errors carry the path.
pub fn load_points(
    path: &str,
    from: Option<&str>,
    read: &ReadOptions,
) -> Result<LoadedPoints, CliError> {
    let (text, format) = read_source(path, from)?;
    check_label_field(read, format)?;
    let input = symcore::read_input_with(&text, format, ReadAs::Points, read)
        .map_err(|e| CliError::about(path, e))?;
    let Input::Points { cloud, .. } = input else {
        return Err(other_kind(path));
    };
    let path = path.to_string();
    Ok(LoadedPoints {
        cloud,
        format,
        path,
    })
}

/// Writes text to a file, or to `out` for `-`.
pub fn write_text(path: &str, text: &str, out: &mut dyn Write) -> Result<(), CliError> {
    write_bytes(path, text.as_bytes(), out)
}

/// Writes bytes to a file, or to `out` for `-`.
pub fn write_bytes(path: &str, bytes: &[u8], out: &mut dyn Write) -> Result<(), CliError> {
    if path == "-" {
        out.write_all(bytes)
            .map_err(|e| CliError::Io(format!("stdout: {e}")))
    } else {
        std::fs::write(path, bytes).map_err(|e| CliError::Io(format!("{path}: {e}")))
    }
}

/// Prints a JSON value (pretty) followed by a newline.
pub fn print_json(value: &impl serde::Serialize, out: &mut dyn Write) -> Result<(), CliError> {
    let s = serde_json::to_string_pretty(value).map_err(|e| CliError::Io(format!("json: {e}")))?;
    writeln!(out, "{s}").map_err(|e| CliError::Io(format!("stdout: {e}")))
}

/// Prints a JSON value on one line (JSON Lines: one object per input of a batch).
pub fn print_json_line(value: &impl serde::Serialize, out: &mut dyn Write) -> Result<(), CliError> {
    let s = serde_json::to_string(value).map_err(|e| CliError::Io(format!("json: {e}")))?;
    writeln!(out, "{s}").map_err(|e| CliError::Io(format!("stdout: {e}")))
}
