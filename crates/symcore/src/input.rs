//! One way in: a text in a format becomes a validated shape, a validated polyhedron or a
//! validated point set, decided here once for every caller (the CLI, the wasm API, Rust code).
//!
//! | entry point | gives |
//! |---|---|
//! | [`read_input`] | an [`Input`]: the shape (validated, with GeoJSON metadata and what validation changed), the polyhedron (a closed oriented surface) or the point set (coordinates checked), as [`ReadAs`] asks |
//! | [`read_input_with`] | the same with [`ReadOptions`] (the label field) |
//! | [`read_inputs`] | every input a text holds: one per frame of an XYZ file, else one |
//! | [`convert`] | the text in another format (shape or point set), through [`read_input`] |
//!
//! The format readers ([`crate::read_shape`], [`crate::read_points`]) only check what the
//! format says; [`read_input`] adds the geometric checks of [`crate::validate()`] and
//! [`crate::validate_points`], so every input meets the same policy wherever it comes from.

use crate::error::{Error, FormatError, FormatErrorKind, OptionError};
use crate::formats::{self, Document, Format, ReadOptions};
use crate::polyhedron::{Polyhedron, read_polyhedron};
use crate::report::InputSummary;
use crate::shape::{PointCloud, Shape};
use crate::validate::{ValidationWarning, validate, validate_points};

/// How [`read_input`] reads a text.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ReadAs {
    /// A shape; point data is an error.
    Shape,
    /// A point set: point formats give their points, shape formats their vertices.
    Points,
    /// A shape, a polyhedron, or a point set when the text holds points rather than a
    /// shape: the shape reader finds point geometry ([`FormatErrorKind::Unsupported`]: a
    /// JSON or GeoJSON point set, a `MULTIPOINT`, 3D OBJ vertices) or no shape at all
    /// ([`FormatErrorKind::Empty`]: an OBJ of bare vertices, an SVG of circles), and the
    /// point reader succeeds. Otherwise the shape reader's error.
    ///
    /// An OBJ or OFF file whose faces have vertices off the plane z = 0 is a polyhedron
    /// ([`read_polyhedron`]); if its faces do not form a closed oriented surface, that is
    /// the error ([`Error::Mesh`], with the line) — read it as [`ReadAs::Points`] to use its
    /// vertices alone. (OBJ `l` polylines in space are no surface: the file's points.)
    ShapeOrPoints,
}

/// A validated input.
#[derive(Clone, Debug, PartialEq)]
pub enum Input {
    /// A shape that passed [`crate::validate()`] (normalised: repeats merged), with the
    /// metadata its format carries (GeoJSON Features) and what validation changed.
    Shape {
        /// The shape and its metadata.
        document: Document,
        /// What validation changed, in order.
        warnings: Vec<ValidationWarning>,
    },
    /// A closed oriented polyhedral surface ([`Polyhedron`], valid by construction).
    Polyhedron {
        /// The mesh.
        mesh: Polyhedron,
    },
    /// A point set whose coordinates passed [`crate::validate_points`].
    Points {
        /// The points, in input order.
        cloud: PointCloud,
        /// Why a text read as [`ReadAs::ShapeOrPoints`] is no shape (the shape reader's
        /// error); `None` when points were asked for.
        not_a_shape: Option<FormatError>,
    },
}

impl Input {
    /// The shape, if the input is one.
    pub fn shape(&self) -> Option<&Shape> {
        match self {
            Input::Shape { document, .. } => Some(&document.shape),
            _ => None,
        }
    }

    /// The polyhedron, if the input is one.
    pub fn polyhedron(&self) -> Option<&Polyhedron> {
        match self {
            Input::Polyhedron { mesh } => Some(mesh),
            _ => None,
        }
    }

    /// The point set, if the input is one.
    pub fn points(&self) -> Option<&PointCloud> {
        match self {
            Input::Points { cloud, .. } => Some(cloud),
            _ => None,
        }
    }

    /// What validation changed (nothing for polyhedra and point sets).
    pub fn warnings(&self) -> &[ValidationWarning] {
        match self {
            Input::Shape { warnings, .. } => warnings,
            Input::Polyhedron { .. } | Input::Points { .. } => &[],
        }
    }

    /// The report's summary of this input, read from `path` (empty when not from a file) in
    /// `format`.
    pub fn summary(&self, path: &str, format: Format) -> InputSummary {
        match self {
            Input::Shape { document, .. } => {
                InputSummary::of_shape(path, format.name(), &document.shape)
            }
            Input::Polyhedron { mesh } => InputSummary::of_polyhedron(path, format.name(), mesh),
            Input::Points { cloud, .. } => InputSummary::of_points(path, format.name(), cloud),
        }
    }
}

/// Reads `text` in `format` as [`ReadAs`] says and validates it.
///
/// # Errors
/// [`Error::Format`] when the text cannot be read as asked; [`Error::Geometry`] when the
/// shape or the points fail validation; [`Error::Mesh`] for faces in space that are not a
/// closed oriented surface.
///
/// # Examples
/// ```
/// use symcore::{Format, Input, ReadAs, read_input};
/// let square = "0 0\n1 0\n1 1\n0 1\n0 1\n";
/// let input = read_input(square, Format::Text, ReadAs::ShapeOrPoints).unwrap();
/// assert_eq!(input.shape().unwrap().vertex_count(), 4); // the repeated vertex is merged
/// assert_eq!(input.warnings().len(), 1);
/// // A JSON point set is no shape: read as points.
/// let pts = r#"{"points": [[0, 0, 1], [1, 0, 0]]}"#;
/// let input = read_input(pts, Format::Json, ReadAs::ShapeOrPoints).unwrap();
/// assert!(matches!(input, Input::Points { ref cloud, .. } if cloud.points.len() == 2));
/// assert!(read_input(pts, Format::Json, ReadAs::Shape).is_err());
/// // Faces in space: a polyhedron (a tetrahedron), or its vertices when points are asked for.
/// let tetra = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n";
/// let input = read_input(tetra, Format::Obj, ReadAs::ShapeOrPoints).unwrap();
/// assert_eq!(input.polyhedron().unwrap().face_count(), 4);
/// let input = read_input(tetra, Format::Obj, ReadAs::Points).unwrap();
/// assert_eq!(input.points().unwrap().points.len(), 4);
/// ```
pub fn read_input(text: &str, format: Format, read_as: ReadAs) -> Result<Input, Error> {
    read_input_with(text, format, read_as, &ReadOptions::default())
}

/// Both kinds of shape-reader error after which [`ReadAs::ShapeOrPoints`] reads points.
const FALL_BACK: [FormatErrorKind; 2] = [FormatErrorKind::Unsupported, FormatErrorKind::Empty];

/// [`read_input`] with [`ReadOptions`] (where point labels come from).
///
/// # Errors
/// As [`read_input`].
pub fn read_input_with(
    text: &str,
    format: Format,
    read_as: ReadAs,
    opts: &ReadOptions,
) -> Result<Input, Error> {
    read_with(text, format, read_as, &FALL_BACK, opts, true)
}

/// Every input a text holds: one per frame of a multi-frame XYZ file (one molecule each,
/// read as points), else the one [`read_input_with`] gives.
///
/// # Errors
/// As [`read_input`]; several frames asked for as a [`ReadAs::Shape`] are an error.
///
/// # Examples
/// ```
/// use symcore::{Format, ReadAs, ReadOptions, read_inputs};
/// let two = "2\nCO\nC 0 0 0\nO 0 0 1.128\n3\nwater\nO 0 0 0.117\nH 0 0.757 -0.469\nH 0 -0.757 -0.469\n";
/// let inputs = read_inputs(two, Format::Xyz, ReadAs::ShapeOrPoints, &ReadOptions::default())?;
/// assert_eq!(inputs.len(), 2);
/// assert_eq!(inputs[1].points().unwrap().label(0), Some("O"));
/// # Ok::<(), symcore::Error>(())
/// ```
pub fn read_inputs(
    text: &str,
    format: Format,
    read_as: ReadAs,
    opts: &ReadOptions,
) -> Result<Vec<Input>, Error> {
    if format == Format::Xyz && read_as != ReadAs::Shape {
        let frames = formats::read_point_frames(text, format, opts)?;
        if frames.len() > 1 {
            return frames
                .into_iter()
                .map(|cloud| {
                    validate_points(&cloud)?;
                    Ok(Input::Points {
                        cloud,
                        not_a_shape: None,
                    })
                })
                .collect();
        }
    }
    read_input_with(text, format, read_as, opts).map(|i| vec![i])
}

/// [`read_input_with`], falling back (with [`ReadAs::ShapeOrPoints`]) only on the shape
/// reader's errors of the kinds `fall_back`: to a polyhedron if `polyhedra` and the faces
/// are in space, else to points.
fn read_with(
    text: &str,
    format: Format,
    read_as: ReadAs,
    fall_back: &[FormatErrorKind],
    opts: &ReadOptions,
    polyhedra: bool,
) -> Result<Input, Error> {
    let (cloud, not_a_shape) = match read_as {
        ReadAs::Points => (formats::read_points_with(text, format, opts)?, None),
        ReadAs::Shape | ReadAs::ShapeOrPoints => match formats::read_document(text, format) {
            Ok(doc) => {
                let (shape, warnings) = validate(&doc.shape)?;
                let document = Document { shape, ..doc };
                return Ok(Input::Shape { document, warnings });
            }
            Err(e) if read_as == ReadAs::ShapeOrPoints && fall_back.contains(&e.kind) => {
                // The shape readers of OBJ and OFF stop at a face vertex with z ≠ 0.
                let in_space = e.kind == FormatErrorKind::Unsupported
                    && matches!(format, Format::Obj | Format::Off);
                if polyhedra && in_space {
                    match read_polyhedron(text, format) {
                        Ok(mesh) => return Ok(Input::Polyhedron { mesh }),
                        Err(mesh @ Error::Mesh(_)) => return Err(mesh),
                        // Not a surface at all (an OBJ `l` polyline in space): its points.
                        Err(_) => {}
                    }
                }
                match formats::read_points_with(text, format, opts) {
                    Ok(cloud) => (cloud, Some(e)),
                    Err(_) => return Err(e.into()),
                }
            }
            Err(e) => return Err(e.into()),
        },
    };
    validate_points(&cloud)?;
    Ok(Input::Points { cloud, not_a_shape })
}

/// An input written in another format by [`convert`].
#[derive(Clone, Debug, PartialEq)]
pub struct Converted {
    /// The text in the output format.
    pub text: String,
    /// What was read (and written).
    pub input: Input,
}

/// Reads `text` in `from` and writes it in `to`: a shape with its metadata (GeoJSON
/// Features) after validation, or, with `points` or for a text that holds point geometry
/// rather than a shape (a JSON point set, a `MULTIPOINT`, 3D OBJ vertices), the point set.
/// A text with no shape at all (an OBJ of bare vertices) is an error unless `points`.
///
/// # Errors
/// As [`read_input`]; [`Error::Option`] naming `to` when the output format cannot hold the
/// input (a 3D point set as SVG).
///
/// # Examples
/// ```
/// use symcore::{Format, convert};
/// let obj = convert("0 0\n1 0\n0 1\n", Format::Text, Format::Obj, false).unwrap();
/// assert!(obj.text.contains("f 1 2 3"));
/// let pts = r#"{"points": [[0, 0, 1], [1, 0, 0]]}"#;
/// assert_eq!(convert(pts, Format::Json, Format::Text, false).unwrap().text, "0.0 0.0 1.0\n1.0 0.0 0.0\n");
/// assert!(convert(pts, Format::Json, Format::Svg, false).is_err()); // SVG is planar
/// ```
pub fn convert(text: &str, from: Format, to: Format, points: bool) -> Result<Converted, Error> {
    convert_with(text, from, to, points, &ReadOptions::default())
}

/// [`convert`] with [`ReadOptions`] (where point labels come from); the labels are written
/// where the output format holds them.
///
/// # Errors
/// As [`convert`]; [`Error::Option`] naming `to` for a labelled set in a format without
/// labels (OBJ, WKT, SVG).
///
/// # Examples
/// ```
/// use symcore::{Format, ReadOptions, convert_with};
/// let co = "2\nCO\nC 0 0 0\nO 0 0 1.128\n";
/// let txt = convert_with(co, Format::Xyz, Format::Text, false, &ReadOptions::default())?;
/// assert_eq!(txt.text, "0.0 0.0 0.0 C\n0.0 0.0 1.128 O\n");
/// assert!(convert_with(co, Format::Xyz, Format::Obj, false, &ReadOptions::default()).is_err());
/// # Ok::<(), symcore::Error>(())
/// ```
pub fn convert_with(
    text: &str,
    from: Format,
    to: Format,
    points: bool,
    opts: &ReadOptions,
) -> Result<Converted, Error> {
    let read_as = if points {
        ReadAs::Points
    } else {
        ReadAs::ShapeOrPoints
    };
    let input = read_with(
        text,
        from,
        read_as,
        &[FormatErrorKind::Unsupported],
        opts,
        false,
    )?;
    let text = match &input {
        Input::Shape { document, .. } => {
            if !to.holds_polylines() && document.shape.rings.iter().any(|r| !r.closed) {
                return Err(OptionError::new(
                    "to",
                    to,
                    "OFF holds closed faces only: the shape's open polylines cannot be written",
                )
                .into());
            }
            formats::write_document(document, to)
        }
        // Not read here (`polyhedra` is off, so a mesh in space is its point set); written
        // as that point set all the same.
        Input::Polyhedron { mesh } => {
            let cloud = PointCloud::spatial(mesh.vertices().to_vec());
            formats::write_points(&cloud, to).map_err(|e| OptionError::new("to", to, e.message))?
        }
        Input::Points { cloud, .. } => {
            formats::write_points(cloud, to).map_err(|e| OptionError::new("to", to, e.message))?
        }
    };
    Ok(Converted { text, input })
}
