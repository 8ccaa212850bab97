//! Readers and writers for the file formats the tools speak.
//!
//! | format | module | read | write |
//! |---|---|---|---|
//! | OBJ (`v`, `f`, `l`) | [`obj`] | shapes, point sets | shapes |
//! | plain text (`x y [z]`, blank line between rings) | [`text`] | shapes, point sets | shapes, point sets |
//!
//! Readers return typed [`FormatError`]s with the line where the problem is; they never
//! panic. Writers print `f64` in shortest round-trip form, so write → read gives back the
//! identical coordinates.

pub mod obj;
pub mod text;

use crate::error::{FormatError, FormatErrorKind};
use crate::shape::{PointCloud, Shape};

/// A supported file format.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Format {
    /// Wavefront OBJ.
    Obj,
    /// Plain text `x y` per line.
    Text,
}

impl Format {
    /// Short name, as `--from/--to` spell it.
    pub fn name(self) -> &'static str {
        match self {
            Format::Obj => "obj",
            Format::Text => "txt",
        }
    }

    /// Parses a `--from/--to` name.
    pub fn from_name(name: &str) -> Result<Format, FormatError> {
        match name.to_ascii_lowercase().as_str() {
            "obj" => Ok(Format::Obj),
            "txt" | "text" | "xy" | "xyz" => Ok(Format::Text),
            other => Err(FormatError::new(
                "unknown",
                0,
                FormatErrorKind::UnknownFormat,
                format!("unknown format `{other}`"),
            )),
        }
    }

    /// Guesses the format from a file name's extension.
    pub fn from_path(path: &str) -> Result<Format, FormatError> {
        let ext = path.rsplit_once('.').map(|(_, e)| e).unwrap_or("");
        Format::from_name(ext).map_err(|_| {
            FormatError::new(
                "unknown",
                0,
                FormatErrorKind::UnknownFormat,
                format!("cannot tell the format of `{path}` from its extension; use --from/--to"),
            )
        })
    }
}

/// Reads a shape from text in the given format.
pub fn read_shape(text: &str, format: Format) -> Result<Shape, FormatError> {
    match format {
        Format::Obj => obj::read(text),
        Format::Text => text::read_shape(text),
    }
}

/// Writes a shape as text in the given format.
pub fn write_shape(shape: &Shape, format: Format) -> String {
    match format {
        Format::Obj => obj::write(shape),
        Format::Text => text::write_shape(shape),
    }
}

/// Reads a point set (2D or 3D) from text in the given format.
pub fn read_points(text: &str, format: Format) -> Result<PointCloud, FormatError> {
    match format {
        Format::Obj => obj::read_points(text),
        Format::Text => text::read_points(text),
    }
}

/// Parses one finite `f64` token, with a typed error naming the line.
pub(crate) fn parse_number(
    format: &'static str,
    line: usize,
    token: &str,
) -> Result<f64, FormatError> {
    let v: f64 = token.parse().map_err(|_| {
        FormatError::new(
            format,
            line,
            FormatErrorKind::BadNumber,
            format!("`{token}` is not a number"),
        )
    })?;
    if !v.is_finite() {
        return Err(FormatError::new(
            format,
            line,
            FormatErrorKind::NonFinite,
            format!("`{token}` is not finite"),
        ));
    }
    Ok(v)
}
