//! Readers and writers for the file formats the tools speak: one module per format, and the
//! dispatch by [`Format`] (whose docs list the formats and the guarantees).

mod feature;
mod feature_json;
mod geojson;
#[cfg(feature = "gpkg")]
mod gpkg;
mod json;
mod obj;
pub(crate) mod off;
mod svg;
mod text;
mod wkb;
mod wkt;
mod xyz;

pub use xyz::ELEMENTS;

pub use feature::{
    Column, Coord, Crs, Feature, FeatureCollection, FeatureGeometry, Geometry, LayerInfo,
    RawGeometry, ShapeRefusal, WGS84_WKT,
};
pub use feature_json::{
    CollectionWriter, SeqReader, feature_from_json, feature_to_json, geometry_from_json,
    geometry_to_json, is_collection as is_feature_collection,
    read_collection as read_feature_collection, write_collection as write_feature_collection,
    write_seq_feature,
};
#[cfg(feature = "gpkg")]
pub use gpkg::{GpkgReader, GpkgWriter, gpkg_layers};
pub use wkb::{decode_gpkg_blob, decode_wkb, encode_gpkg_blob, encode_wkb};

use crate::error::{FormatError, FormatErrorKind, Position};
use crate::shape::{Dim, PointCloud, Shape};

/// Deepest nesting any reader accepts (GeoJSON `GeometryCollection`s, SVG `<g>` groups,
/// WKT parentheses). Real files nest a handful of levels; the limit only stops inputs
/// built to exhaust the stack.
pub const MAX_NESTING: usize = 64;

/// A supported file format.
///
/// | format | name | extensions | read | write |
/// |---|---|---|---|---|
/// | OBJ (`v`, `f`, `l`) | `obj` | `.obj` | shapes, point sets (`v`) | shapes, point sets |
/// | plain text (`x y [z] [label]`, blank line between rings) | `txt` | `.txt` `.xy` | shapes, point sets (labelled) | shapes, point sets (labelled) |
/// | XYZ (standard and extended, frames; or plain text lines) | `xyz` | `.xyz` | point sets (labelled: elements), text-line shapes | point sets (labelled: extended XYZ) |
/// | GeoJSON (RFC 7946) | `geojson` | `.geojson` | shapes (+ Feature properties), point sets | shapes, point sets |
/// | GeoJSONSeq (RFC 8142) | `geojsonseq` | `.geojsons` `.geojsonl` | as GeoJSON (the lines' features) | as GeoJSON, one Feature a line |
/// | WKT | `wkt` | `.wkt` | shapes, point sets (`MULTIPOINT`) | shapes, point sets |
/// | SVG | `svg` | `.svg` | shapes (`polygon`, `polyline`, `path`), point sets (`circle`) | shapes, 2D point sets |
/// | JSON (`{"points": …}` / `{"rings": …}`) | `json` | `.json` | point sets (`labels`), shapes | point sets (`labels`), shapes |
/// | OFF (`OFF`, counts, vertices, faces) | `off` | `.off` | polyhedra ([`crate::read_polyhedron`]), shapes (planar faces), point sets | shapes (rings as faces), point sets |
///
/// These are the text formats. Feature layers (GeoJSON FeatureCollections, GeoJSONSeq read
/// as a stream, and GeoPackage `.gpkg` files with the `gpkg` cargo feature) are read
/// feature by feature through [`read_feature_collection`], [`SeqReader`] and
/// `GpkgReader`, each feature a [`Feature`] with a [`Geometry`].
///
/// Point labels (element symbols, feature types) are read from the text label column, XYZ
/// element symbols and extended XYZ columns, JSON `labels` and, with
/// [`ReadOptions::label_field`], GeoJSON Point properties; formats without labels (OBJ, WKT,
/// SVG) refuse to write a labelled set.
///
/// # Untrusted input
/// Readers return a typed [`FormatError`] with the line (and column where it is known) and
/// a [`FormatErrorKind`]; they never panic, and nesting (GeoJSON collections, SVG groups,
/// WKT parentheses) is bounded by [`MAX_NESTING`]. Readers only check what the format
/// itself says; geometric checks (too few vertices, repeated vertices, huge coordinates)
/// are [`crate::validate()`]'s job, so every format gets the same policy.
///
/// # Exact round trips
/// Writers print `f64` in shortest round-trip form (Rust's `{:?}`, or serde_json's ryu), and
/// the readers parse with correctly rounded `f64` parsing, so write → read gives back
/// bit-identical coordinates in the same ring and vertex order (SVG's y flip is a negation,
/// which is exact). OFF has no polylines: an open ring is written as a face and reads back
/// closed ([`Format::holds_polylines`]).
///
/// # Examples
/// ```
/// use symcore::{Format, read_shape, write_shape};
/// let shape = read_shape("POLYGON ((0 0, 4 0, 4 3, 0 0))", Format::Wkt).unwrap();
/// assert_eq!(shape.vertex_count(), 3); // the closing repeat is dropped
/// let svg = write_shape(&shape, Format::Svg);
/// assert_eq!(read_shape(&svg, Format::Svg).unwrap(), shape);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Format {
    /// Wavefront OBJ.
    Obj,
    /// Plain text `x y` per line (`x y z` for 3D point sets, optionally a label).
    Text,
    /// GeoJSON (RFC 7946).
    GeoJson,
    /// Well-known text.
    Wkt,
    /// SVG (y flipped on import and export).
    Svg,
    /// JSON `{"points": [[x, y], …]}` point sets (or `{"rings": …}` shapes).
    Json,
    /// GeoJSONSeq (RFC 8142): one GeoJSON Feature (or Geometry) per line.
    GeoJsonSeq,
    /// XYZ molecules (standard or extended XYZ, one or several frames); plain text lines
    /// when the file has no atom count line.
    Xyz,
    /// Object File Format: a polyhedron's vertices and faces.
    Off,
}

impl Format {
    /// Every format, in a fixed order.
    pub const ALL: [Format; 9] = [
        Format::Obj,
        Format::Text,
        Format::GeoJson,
        Format::Wkt,
        Format::Svg,
        Format::Json,
        Format::GeoJsonSeq,
        Format::Xyz,
        Format::Off,
    ];

    /// Short name, as `--from/--to` spell it.
    pub fn name(self) -> &'static str {
        match self {
            Format::Obj => "obj",
            Format::Text => "txt",
            Format::GeoJson => "geojson",
            Format::Wkt => "wkt",
            Format::Svg => "svg",
            Format::Json => "json",
            Format::GeoJsonSeq => "geojsonseq",
            Format::Xyz => "xyz",
            Format::Off => "off",
        }
    }

    /// Whether the format can hold open polylines (all but OFF, whose faces are closed).
    ///
    /// # Examples
    /// ```
    /// use symcore::Format;
    /// assert!(Format::Obj.holds_polylines());
    /// assert!(!Format::Off.holds_polylines());
    /// ```
    pub fn holds_polylines(self) -> bool {
        self != Format::Off
    }

    /// Parses a `--from/--to` name (case-insensitive; `text` and `xy` mean [`Format::Text`]).
    ///
    /// # Examples
    /// ```
    /// use symcore::Format;
    /// assert_eq!(Format::from_name("GeoJSON").unwrap(), Format::GeoJson);
    /// assert_eq!(Format::from_name("xy").unwrap(), Format::Text);
    /// assert_eq!(Format::from_name("xyz").unwrap(), Format::Xyz);
    /// assert!(Format::from_name("dxf").is_err());
    /// ```
    pub fn from_name(name: &str) -> Result<Format, FormatError> {
        match name.to_ascii_lowercase().as_str() {
            "obj" => Ok(Format::Obj),
            "txt" | "text" | "xy" => Ok(Format::Text),
            "xyz" => Ok(Format::Xyz),
            "geojson" => Ok(Format::GeoJson),
            "wkt" => Ok(Format::Wkt),
            "svg" => Ok(Format::Svg),
            "json" => Ok(Format::Json),
            "geojsonseq" | "geojsons" | "geojsonl" => Ok(Format::GeoJsonSeq),
            "off" => Ok(Format::Off),
            other => Err(FormatError::new(
                "unknown",
                0,
                FormatErrorKind::UnknownFormat,
                format!(
                    "unknown format `{other}` (known: obj, txt, xyz, geojson, geojsonseq, wkt, svg, json, off)"
                ),
            )),
        }
    }

    /// Guesses the format from a file name's extension
    /// (`.obj .txt .xy .xyz .geojson .geojsons .geojsonl .json .wkt .svg .off`).
    pub fn from_path(path: &str) -> Result<Format, FormatError> {
        let file = path.rsplit(['/', '\\']).next().unwrap_or(path);
        let ext = file.rsplit_once('.').map(|(_, e)| e).unwrap_or("");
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

impl Format {
    /// Guesses the format of a text from its content (for stdin without `--from`): `<` → SVG,
    /// a record separator or several lines that each hold a JSON object → GeoJSONSeq,
    /// a JSON object or array → GeoJSON when it has a `"type"` member, else JSON, a WKT
    /// keyword → WKT, an OBJ element tag (`v`, `f`, `l`, `o`, `g`, …) → OBJ, an OFF header
    /// (`OFF`, `COFF`, `NOFF`, `CNOFF`) → OFF, a line that is one whole number (an atom count)
    /// → XYZ, a number or a labelled point line (`C 0 0 0`) → text.
    ///
    /// # Examples
    /// ```
    /// use symcore::Format;
    /// assert_eq!(Format::sniff("  polygon ((0 0, 1 0, 0 1, 0 0))"), Some(Format::Wkt));
    /// assert_eq!(Format::sniff("# c\nv 0 0 0\n"), Some(Format::Obj));
    /// assert_eq!(Format::sniff("OFF\n4 4 6\n"), Some(Format::Off));
    /// assert_eq!(Format::sniff("1.5 2\n"), Some(Format::Text));
    /// assert_eq!(Format::sniff("3\nwater\nO 0 0 0\n"), Some(Format::Xyz));
    /// assert_eq!(Format::sniff("C 0 0 0\nO 0 0 1.13\n"), Some(Format::Text));
    /// assert_eq!(Format::sniff("hello"), None);
    /// ```
    pub fn sniff(text: &str) -> Option<Format> {
        let t = strip_bom(text).trim_start();
        match t.chars().next()? {
            '<' => return Some(Format::Svg),
            '\u{1e}' => return Some(Format::GeoJsonSeq),
            '{' if is_json_sequence(t) => return Some(Format::GeoJsonSeq),
            '{' | '[' => {
                return Some(if t.contains("\"type\"") {
                    Format::GeoJson
                } else {
                    Format::Json
                });
            }
            _ => {}
        }
        let word: String = t
            .chars()
            .take_while(|c| c.is_ascii_alphabetic() || *c == '=')
            .collect::<String>()
            .to_ascii_uppercase();
        const WKT: [&str; 8] = [
            "POINT",
            "MULTIPOINT",
            "LINESTRING",
            "MULTILINESTRING",
            "POLYGON",
            "MULTIPOLYGON",
            "GEOMETRYCOLLECTION",
            "SRID=",
        ];
        if WKT.iter().any(|k| word.starts_with(k)) {
            return Some(Format::Wkt);
        }
        let first = t
            .lines()
            .map(|l| l.split('#').next().unwrap_or("").trim())
            .find(|l| !l.is_empty())?;
        let tag = first
            .split(|c: char| c.is_whitespace() || c == ',')
            .next()?;
        const OBJ: [&str; 10] = ["v", "vt", "vn", "f", "l", "o", "g", "s", "mtllib", "usemtl"];
        let fields: Vec<&str> = first
            .split(|c: char| c.is_whitespace() || c == ',')
            .filter(|f| !f.is_empty())
            .collect();
        let number = |f: &&str| f.parse::<f64>().is_ok();
        if OBJ.contains(&tag) {
            Some(Format::Obj)
        } else if off::is_header(tag) {
            Some(Format::Off)
        } else if fields.len() == 1 && tag.parse::<usize>().is_ok() {
            Some(Format::Xyz)
        } else if number(&tag) || (fields.len() >= 3 && fields[1..].iter().all(number)) {
            Some(Format::Text)
        } else {
            None
        }
    }
}

/// Whether a text's first line is a whole JSON object and another line follows.
fn is_json_sequence(t: &str) -> bool {
    let Some((first, rest)) = t.split_once('\n') else {
        return false;
    };
    !rest.trim().is_empty()
        && rest.trim_start().starts_with('{')
        && serde_json::from_str::<serde_json::Value>(first).is_ok_and(|v| v.is_object())
}

impl std::fmt::Display for Format {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// A shape plus the metadata a format carries beside the geometry (today: GeoJSON
/// Features), so that converting keeps it.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Document {
    /// The geometry, rings in file order.
    pub shape: Shape,
    /// GeoJSON Features in file order, each owning the next [`FeatureMeta::rings`] rings of
    /// [`Document::shape`]. Empty for formats without features.
    pub features: Vec<FeatureMeta>,
}

/// The non-geometric part of one GeoJSON Feature.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FeatureMeta {
    /// How many consecutive rings of the shape belong to this Feature.
    pub rings: usize,
    /// The Feature's `id`, if any.
    pub id: Option<serde_json::Value>,
    /// The Feature's `properties` object (`None` for `null`/absent).
    pub properties: Option<serde_json::Map<String, serde_json::Value>>,
}

/// Reads a shape from text in the given format.
///
/// # Errors
/// A [`FormatError`] with position and kind; point-only inputs (GeoJSON `MultiPoint`, WKT
/// `MULTIPOINT`, JSON `{"points"}`) give [`FormatErrorKind::Unsupported`].
///
/// # Examples
/// ```
/// use symcore::{Format, FormatErrorKind, read_shape};
/// let s = read_shape("v 0 0 0\nv 4 0 0\nv 0 3 0\nf 1 2 3\n", Format::Obj).unwrap();
/// assert_eq!((s.rings.len(), s.edge_count(), s.area()), (1, 3, 6.0));
/// let e = read_shape("v 0 0 0\nv 1 x 0\n", Format::Obj).unwrap_err();
/// assert_eq!((e.kind, e.position.line), (FormatErrorKind::BadNumber, 2));
/// let points = read_shape(r#"{"points": [[0, 0], [1, 1]]}"#, Format::Json).unwrap_err();
/// assert_eq!(points.kind, FormatErrorKind::Unsupported);
/// ```
pub fn read_shape(text: &str, format: Format) -> Result<Shape, FormatError> {
    match format {
        Format::Obj => obj::read(text),
        Format::Text => text::read_shape(text),
        Format::GeoJson => geojson::read(text).map(|d| d.shape),
        Format::Wkt => wkt::read_shape(text),
        Format::Svg => svg::read_shape(text),
        Format::Json => json::read_shape(text),
        Format::GeoJsonSeq => geojson::read(&feature_json::seq_as_collection(text)?)
            .map(|d| d.shape)
            .map_err(seq_error),
        Format::Xyz => xyz::read_shape(text),
        Format::Off => off::read_shape(text),
    }
}

/// A GeoJSON error found while reading a GeoJSONSeq text.
fn seq_error(mut e: FormatError) -> FormatError {
    e.format = "geojsonseq";
    e
}

/// Reads a shape and its metadata (GeoJSON Feature ids and properties).
///
/// # Errors
/// As [`read_shape`].
///
/// # Examples
/// ```
/// use symcore::{Format, read_document, write_document};
/// let text = r#"{"type": "Feature", "id": 7, "properties": {"name": "tri"},
///   "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [0, 1], [0, 0]]]}}"#;
/// let doc = read_document(text, Format::GeoJson).unwrap();
/// assert_eq!(doc.features[0].id, Some(serde_json::json!(7)));
/// // Converting keeps the properties.
/// let again = read_document(&write_document(&doc, Format::GeoJson), Format::GeoJson).unwrap();
/// assert_eq!(again, doc);
/// ```
pub fn read_document(text: &str, format: Format) -> Result<Document, FormatError> {
    match format {
        Format::GeoJson => geojson::read(text),
        Format::GeoJsonSeq => {
            geojson::read(&feature_json::seq_as_collection(text)?).map_err(seq_error)
        }
        _ => Ok(Document {
            shape: read_shape(text, format)?,
            features: Vec::new(),
        }),
    }
}

/// Writes a shape as text in the given format (exact round trips: see [`Format`]).
///
/// # Examples
/// ```
/// use glam::DVec2;
/// use symcore::{Format, Shape, write_shape};
/// let tri = Shape::polygon(vec![DVec2::ZERO, DVec2::X, DVec2::Y]);
/// assert_eq!(write_shape(&tri, Format::Wkt), "POLYGON ((0.0 0.0, 1.0 0.0, 0.0 1.0, 0.0 0.0))\n");
/// ```
pub fn write_shape(shape: &Shape, format: Format) -> String {
    match format {
        Format::Obj => obj::write(shape),
        Format::Text => text::write_shape(shape),
        Format::GeoJson => geojson::write(&Document {
            shape: shape.clone(),
            features: Vec::new(),
        }),
        Format::Wkt => wkt::write_shape(shape),
        Format::Svg => svg::write_shape(shape),
        Format::Json => json::write_shape(shape),
        Format::GeoJsonSeq => feature_json::collection_as_seq(&geojson::write(&Document {
            shape: shape.clone(),
            features: Vec::new(),
        })),
        Format::Xyz => text::write_shape(shape),
        Format::Off => off::write(shape),
    }
}

/// Writes a shape with its metadata; formats without metadata write the shape only.
/// Feature metadata whose ring counts do not add up to the shape's rings is dropped
/// (the shape is then written as one Feature).
///
/// # Examples
/// ```
/// use glam::DVec2;
/// use symcore::{Document, FeatureMeta, Format, Shape, read_document, write_document};
/// let doc = Document {
///     shape: Shape::polygon(vec![DVec2::ZERO, DVec2::X, DVec2::Y]),
///     features: vec![FeatureMeta { rings: 1, id: Some(7.into()), properties: None }],
/// };
/// let text = write_document(&doc, Format::GeoJson);
/// assert_eq!(read_document(&text, Format::GeoJson).unwrap().features[0].id, Some(7.into()));
/// assert_eq!(write_document(&doc, Format::Wkt), symcore::write_shape(&doc.shape, Format::Wkt));
/// ```
pub fn write_document(doc: &Document, format: Format) -> String {
    match format {
        Format::GeoJson => geojson::write(doc),
        Format::GeoJsonSeq => feature_json::collection_as_seq(&geojson::write(doc)),
        _ => write_shape(&doc.shape, format),
    }
}

/// Options of the point readers ([`read_points_with`], [`read_point_frames`]).
///
/// # Examples
/// ```
/// use symcore::{Format, ReadOptions, read_points_with};
/// let text = r#"{"type": "FeatureCollection", "features": [
///   {"type": "Feature", "properties": {"el": "C"}, "geometry": {"type": "Point", "coordinates": [0, 0, 0]}},
///   {"type": "Feature", "properties": {"el": "O"}, "geometry": {"type": "Point", "coordinates": [0, 0, 1.13]}}]}"#;
/// let co = read_points_with(text, Format::GeoJson, &ReadOptions::default().label_field("el"))?;
/// assert_eq!(co.labels, Some(vec!["C".to_string(), "O".to_string()]));
/// # Ok::<(), symcore::FormatError>(())
/// ```
#[derive(Clone, Debug, Default, PartialEq, Eq)]
#[non_exhaustive]
pub struct ReadOptions {
    /// Where point labels come from, for the formats that name their fields: a GeoJSON
    /// Feature property, a JSON member (instead of `labels`), an extended XYZ column
    /// (instead of `species`). `None` reads each format's default (GeoJSON points are then
    /// unlabelled, unless written by this crate with its `sym:label_field` member).
    pub label_field: Option<String>,
}

impl ReadOptions {
    /// Sets the label field.
    pub fn label_field(mut self, name: impl Into<String>) -> Self {
        self.label_field = Some(name.into());
        self
    }
}

/// Reads a point set (2D or 3D) from text in the given format.
///
/// Formats that hold shapes give their vertices (OBJ `v` lines, SVG vertices, GeoJSON
/// positions of any geometry); GeoJSON/WKT/JSON points with a third coordinate make a 3D set.
/// Labels are read as [`Format`] lists; [`read_points_with`] chooses the label field.
///
/// # Errors
/// A [`FormatError`] with position and kind, as [`read_shape`]; an XYZ file of several
/// frames is a [`FormatErrorKind::Structure`] error (read it with [`read_point_frames`]).
///
/// # Examples
/// ```
/// use symcore::{Dim, Format, read_points};
/// let c = read_points("MULTIPOINT Z ((0 0 1), (2 0 1))", Format::Wkt).unwrap();
/// assert_eq!((c.dim, c.points.len()), (Dim::Three, 2));
/// let v = read_points("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", Format::Obj).unwrap();
/// assert_eq!((v.dim, v.points.len()), (Dim::Two, 3)); // a shape file gives its vertices
/// ```
pub fn read_points(text: &str, format: Format) -> Result<PointCloud, FormatError> {
    read_points_with(text, format, &ReadOptions::default())
}

/// [`read_points`] with [`ReadOptions`].
///
/// # Errors
/// As [`read_points`]; a label field for a format without named fields (OBJ, text, WKT,
/// SVG) is [`FormatErrorKind::Unsupported`], a label field that some point lacks
/// [`FormatErrorKind::Structure`].
pub fn read_points_with(
    text: &str,
    format: Format,
    opts: &ReadOptions,
) -> Result<PointCloud, FormatError> {
    if let Some(f) = &opts.label_field
        && !matches!(format, Format::GeoJson | Format::Json | Format::Xyz)
    {
        return Err(FormatError::new(
            format.name(),
            0,
            FormatErrorKind::Unsupported,
            format!(
                "label field `{f}`: only geojson, json and xyz name their fields (text labels are a column)"
            ),
        ));
    }
    let label_field = opts.label_field.as_deref();
    match format {
        Format::Obj => obj::read_points(text),
        Format::Text => text::read_points(text),
        Format::GeoJson => geojson::read_points(text, label_field),
        Format::Wkt => wkt::read_points(text),
        Format::Svg => svg::read_points(text),
        Format::GeoJsonSeq => {
            geojson::read_points(&feature_json::seq_as_collection(text)?, label_field)
                .map_err(seq_error)
        }
        Format::Json => json::read_points(text, label_field),
        Format::Xyz => xyz::read_points(text, opts),
        Format::Off => off::read_points(text),
    }
}

/// Every point set a text holds: the frames of an XYZ file (one molecule each), or the one
/// set of any other format.
///
/// # Errors
/// As [`read_points_with`].
///
/// # Examples
/// ```
/// use symcore::{Format, ReadOptions, read_point_frames};
/// let two = "2\nCO\nC 0 0 0\nO 0 0 1.128\n2\nH2\nH 0 0 0\nH 0 0 0.741\n";
/// let frames = read_point_frames(two, Format::Xyz, &ReadOptions::default())?;
/// assert_eq!(frames.len(), 2);
/// assert_eq!(frames[1].label(0), Some("H"));
/// # Ok::<(), symcore::FormatError>(())
/// ```
pub fn read_point_frames(
    text: &str,
    format: Format,
    opts: &ReadOptions,
) -> Result<Vec<PointCloud>, FormatError> {
    match format {
        Format::Xyz => xyz::read_frames(text, opts),
        _ => read_points_with(text, format, opts).map(|c| vec![c]),
    }
}

/// Writes a point set in the given format, with its labels where the format holds them
/// (text label column, extended XYZ, JSON `labels`, GeoJSON Point properties).
///
/// # Errors
/// [`FormatErrorKind::Unsupported`] for a 3D set in SVG (a 2D picture), a labelled set in a
/// format without labels (OBJ, WKT, SVG, OFF), or a label the text or XYZ column cannot hold
/// (whitespace; in text also an empty label or one that reads as a number).
///
/// # Examples
/// ```
/// use glam::DVec3;
/// use symcore::{Format, PointCloud, read_points, write_points};
/// let c = PointCloud::spatial(vec![DVec3::new(0.1, 0.2, 0.3), DVec3::ONE]);
/// let text = write_points(&c, Format::Text).unwrap();
/// assert_eq!(read_points(&text, Format::Text).unwrap(), c);
/// assert!(write_points(&c, Format::Svg).is_err());
/// ```
pub fn write_points(cloud: &PointCloud, format: Format) -> Result<String, FormatError> {
    if cloud.labels.is_some()
        && matches!(
            format,
            Format::Obj | Format::Wkt | Format::Svg | Format::Off
        )
    {
        return Err(FormatError::new(
            format.name(),
            0,
            FormatErrorKind::Unsupported,
            format!("{format} cannot hold point labels; use xyz, txt, json or geojson"),
        ));
    }
    Ok(match format {
        Format::Obj => obj::write_points(cloud),
        Format::Text => text::write_points(cloud)?,
        Format::Xyz => xyz::write_points(cloud)?,
        Format::GeoJson => geojson::write_points(cloud),
        Format::Wkt => wkt::write_points(cloud),
        Format::Svg => {
            if cloud.dim == Dim::Three {
                return Err(FormatError::new(
                    "svg",
                    0,
                    FormatErrorKind::Unsupported,
                    "SVG cannot hold a 3D point set; use xyz, obj, json, geojson or wkt",
                ));
            }
            svg::write_points(cloud)
        }
        Format::Json => json::write_points(cloud),
        Format::GeoJsonSeq => feature_json::collection_as_seq(&geojson::write_points(cloud)),
        Format::Off => off::write_points(cloud),
    })
}

/// A [`FormatError`] at a line and column.
pub(crate) fn error_at(
    format: &'static str,
    line: usize,
    column: usize,
    kind: FormatErrorKind,
    message: impl Into<String>,
) -> FormatError {
    FormatError {
        format,
        position: Position { line, column },
        kind,
        message: message.into(),
    }
}

/// 1-based column of `token` inside `line` when `token` is a sub-slice of it, else 0.
pub(crate) fn column_of(line: &str, token: &str) -> usize {
    let start = line.as_ptr() as usize;
    let at = token.as_ptr() as usize;
    if at >= start && at + token.len() <= start + line.len() {
        line[..at - start].chars().count() + 1
    } else {
        0
    }
}

/// 1-based `(line, column)` of byte offset `offset` in `text`.
pub(crate) fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    let before = &text[..offset];
    let line = before.matches('\n').count() + 1;
    let col = before
        .rsplit_once('\n')
        .map_or(before, |(_, rest)| rest)
        .chars()
        .count()
        + 1;
    (line, col)
}

/// Drops a leading UTF-8 byte-order mark.
pub(crate) fn strip_bom(text: &str) -> &str {
    text.strip_prefix('\u{feff}').unwrap_or(text)
}

/// Shortest round-trip decimal form of an `f64`.
pub(crate) fn num(x: f64) -> String {
    format!("{x:?}")
}

/// Parses one finite `f64` token, with a typed error naming the line and column.
pub(crate) fn parse_number_at(
    format: &'static str,
    line: usize,
    column: usize,
    token: &str,
) -> Result<f64, FormatError> {
    let v: f64 = token.parse().map_err(|_| {
        error_at(
            format,
            line,
            column,
            FormatErrorKind::BadNumber,
            format!("`{token}` is not a number"),
        )
    })?;
    if !v.is_finite() {
        return Err(error_at(
            format,
            line,
            column,
            FormatErrorKind::NonFinite,
            format!("`{token}` is not finite"),
        ));
    }
    Ok(v)
}

/// Maps a serde_json error to a [`FormatError`] with its line and column.
pub(crate) fn json_error(format: &'static str, e: &serde_json::Error) -> FormatError {
    use serde_json::error::Category;
    let msg = e.to_string();
    // serde_json has no error codes beyond the category; these two messages are stable
    // parts of its API surface (documented in its error module).
    let kind = if msg.contains("recursion limit exceeded") {
        FormatErrorKind::TooDeep
    } else if msg.contains("number out of range") {
        FormatErrorKind::NonFinite
    } else {
        match e.classify() {
            Category::Syntax | Category::Eof | Category::Io => FormatErrorKind::Syntax,
            Category::Data => FormatErrorKind::Structure,
        }
    };
    if e.line() == 0 && msg.is_empty() {
        return error_at(format, 0, 0, FormatErrorKind::Empty, "no JSON value");
    }
    error_at(format, e.line(), e.column(), kind, msg)
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::{DVec2, DVec3};

    #[test]
    fn names_and_extensions() {
        for f in Format::ALL {
            assert_eq!(Format::from_name(f.name()).unwrap(), f);
        }
        assert_eq!(
            Format::from_path("a/b.c/x.GeoJSON").unwrap(),
            Format::GeoJson
        );
        assert_eq!(Format::from_path("pts.xyz").unwrap(), Format::Xyz);
        assert_eq!(Format::from_path("pts.xy").unwrap(), Format::Text);
        assert_eq!(Format::from_path("p.json").unwrap(), Format::Json);
        let e = Format::from_path("dir.obj/noext").unwrap_err();
        assert_eq!(e.kind, FormatErrorKind::UnknownFormat);
    }

    #[test]
    fn positions() {
        let line = "v 1 x 3";
        assert_eq!(column_of(line, &line[4..5]), 5);
        assert_eq!(column_of(line, "other"), 0);
        assert_eq!(line_col("ab\ncd\né", 7), (3, 1));
        assert_eq!(line_col("ab\ncd", 4), (2, 2));
    }

    #[test]
    fn every_format_round_trips_shapes_and_points() {
        let shape = Shape::new(vec![
            crate::shape::Ring::closed(vec![
                DVec2::new(0.0, -0.0),
                DVec2::new(10.0, 0.1),
                DVec2::new(1.0 / 3.0, 1e-7),
            ]),
            crate::shape::Ring::open(vec![DVec2::new(-5.5, 2e20), DVec2::new(3.0, 4.0)]),
        ]);
        let planar = PointCloud::planar(vec![DVec2::new(0.1, 0.2), DVec2::new(-3.0, 1e-9)]);
        let spatial =
            PointCloud::spatial(vec![DVec3::new(0.1, 0.2, 0.3), DVec3::new(1.0, 2.0, -0.0)]);
        for f in Format::ALL {
            let text = write_shape(&shape, f);
            let back = read_shape(&text, f).unwrap_or_else(|e| panic!("{f}: {e}\n{text}"));
            let bits = |s: &Shape| -> Vec<(u64, u64)> {
                s.vertices()
                    .map(|p| (p.x.to_bits(), p.y.to_bits()))
                    .collect()
            };
            assert_eq!(bits(&back), bits(&shape), "{f}");
            if f.holds_polylines() {
                assert_eq!(back, shape, "{f}");
            } else {
                // OFF: the polyline comes back as a closed face, everything else as written.
                let closed: Vec<bool> = back.rings.iter().map(|r| r.closed).collect();
                assert_eq!(closed, [true, true]);
            }
            for cloud in [&planar, &spatial] {
                let Ok(text) = write_points(cloud, f) else {
                    assert!(f == Format::Svg && cloud.dim == Dim::Three);
                    continue;
                };
                let back = read_points(&text, f).unwrap_or_else(|e| panic!("{f}: {e}\n{text}"));
                assert_eq!(&back, cloud, "{f}\n{text}");
            }
        }
    }
}
