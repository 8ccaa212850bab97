//! Features as GeoJSON: a FeatureCollection (RFC 7946) read whole, and GeoJSONSeq
//! (RFC 8142: one GeoJSON text per line, optionally after an ASCII record separator)
//! read and written one feature at a time, so memory stays constant in the number of
//! features.
//!
//! Both readers are lenient where real files are sloppy and strict nowhere else:
//! - every element of `features` (every line of a sequence) becomes a [`Feature`]; one
//!   that cannot be decoded gets [`FeatureGeometry::Unreadable`] with the error and its raw
//!   geometry, and the rest are read;
//! - `NaN`, `Infinity` and `-Infinity` tokens (Python's `json` writes them) and `null`
//!   coordinates read as NaN, so validation names the vertex instead of the whole file
//!   failing to parse;
//! - a legacy (2008) `crs` member names the CRS ([`Crs::from_name`]); without one the
//!   layer has no declared CRS (RFC 7946 says WGS 84 longitude/latitude).
//!
//! The writers keep ring orientation and vertex order as given (so features round-trip
//! exactly), write a legacy `crs` member for a CRS other than WGS 84, and print `f64` in
//! shortest round-trip form; NaN is written as `null`.

use super::feature::{
    Coord, Crs, Feature, FeatureCollection, FeatureGeometry, Geometry, LayerInfo, RawGeometry,
};
use super::{MAX_NESTING, error_at, json_error, strip_bom};
use crate::error::{FormatError, FormatErrorKind};
use serde_json::{Map, Value, json};
use std::io::{BufRead, Write};

const NAME: &str = "geojson";
const SEQ: &str = "geojsonseq";

/// Replaces the non-JSON tokens `NaN`, `Infinity`, `-Infinity` outside strings by `null`;
/// `None` when there is none.
fn replace_non_finite(text: &str) -> Option<String> {
    let b = text.as_bytes();
    let mut out = String::with_capacity(text.len());
    let mut last = 0;
    let mut i = 0;
    let mut in_string = false;
    let mut changed = false;
    while i < b.len() {
        let c = b[i];
        if in_string {
            match c {
                b'\\' => i += 2,
                b'"' => {
                    in_string = false;
                    i += 1;
                }
                _ => i += 1,
            }
            continue;
        }
        if c == b'"' {
            in_string = true;
            i += 1;
            continue;
        }
        // Bytes, not `&text[i..]`: `i` may sit inside a multi-byte character of invalid
        // JSON; a token found starts with an ASCII byte, so slicing at it is safe.
        let rest = &b[i..];
        let token = ["-Infinity", "Infinity", "NaN"]
            .into_iter()
            .find(|t| rest.starts_with(t.as_bytes()));
        if let Some(t) = token {
            out.push_str(&text[last..i]);
            out.push_str("null");
            i += t.len();
            last = i;
            changed = true;
        } else {
            i += 1;
        }
    }
    if !changed {
        return None;
    }
    out.push_str(&text[last..]);
    Some(out)
}

/// Parses JSON, accepting the non-finite tokens (as `null`).
fn parse_lenient(text: &str, format: &'static str) -> Result<Value, FormatError> {
    let text = strip_bom(text);
    if text.trim().is_empty() {
        return Err(error_at(
            format,
            0,
            0,
            FormatErrorKind::Empty,
            "empty input",
        ));
    }
    match serde_json::from_str::<Value>(text) {
        Ok(v) => Ok(v),
        Err(e) => match replace_non_finite(text) {
            Some(fixed) => serde_json::from_str(&fixed).map_err(|_| json_error(format, &e)),
            None => Err(json_error(format, &e)),
        },
    }
}

fn structure(path: &str, msg: impl std::fmt::Display) -> FormatError {
    error_at(
        NAME,
        0,
        0,
        FormatErrorKind::Structure,
        format!("{path}: {msg}"),
    )
}

fn position(v: &Value, path: &str) -> Result<Coord, FormatError> {
    let a = v
        .as_array()
        .ok_or_else(|| structure(path, "a position must be an array of numbers"))?;
    if a.len() < 2 {
        return Err(structure(path, "a position needs at least 2 coordinates"));
    }
    let num = |k: usize| -> Result<f64, FormatError> {
        match &a[k] {
            Value::Number(n) => n
                .as_f64()
                .ok_or_else(|| structure(path, "coordinate out of range")),
            Value::Null => Ok(f64::NAN),
            _ => Err(structure(path, "a coordinate must be a number")),
        }
    };
    Ok(Coord {
        x: num(0)?,
        y: num(1)?,
        z: if a.len() >= 3 { Some(num(2)?) } else { None },
    })
}

fn array<'a>(v: &'a Value, path: &str) -> Result<&'a Vec<Value>, FormatError> {
    v.as_array()
        .ok_or_else(|| structure(path, "coordinates nested at the wrong depth"))
}

fn line(v: &Value, path: &str) -> Result<Vec<Coord>, FormatError> {
    array(v, path)?
        .iter()
        .enumerate()
        .map(|(i, p)| position(p, &format!("{path}[{i}]")))
        .collect()
}

fn lines(v: &Value, path: &str) -> Result<Vec<Vec<Coord>>, FormatError> {
    array(v, path)?
        .iter()
        .enumerate()
        .map(|(i, l)| line(l, &format!("{path}[{i}]")))
        .collect()
}

/// Decodes a GeoJSON geometry object; `path` names it in errors.
///
/// # Errors
/// [`FormatErrorKind::Structure`] for an unknown type or misshapen coordinates,
/// [`FormatErrorKind::TooDeep`] for collections nested deeper than [`MAX_NESTING`].
pub fn geometry_from_json(v: &Value, path: &str) -> Result<Geometry, FormatError> {
    geometry_at(v, path, 0)
}

fn geometry_at(v: &Value, path: &str, depth: usize) -> Result<Geometry, FormatError> {
    if depth > MAX_NESTING {
        return Err(error_at(
            NAME,
            0,
            0,
            FormatErrorKind::TooDeep,
            format!("{path}: GeometryCollections nested deeper than {MAX_NESTING}"),
        ));
    }
    let o = v
        .as_object()
        .ok_or_else(|| structure(path, "a geometry must be an object"))?;
    let t = o
        .get("type")
        .and_then(Value::as_str)
        .ok_or_else(|| structure(path, "a geometry needs a string `type`"))?;
    if t == "GeometryCollection" {
        let gs = o
            .get("geometries")
            .and_then(Value::as_array)
            .ok_or_else(|| structure(path, "a GeometryCollection needs `geometries`"))?;
        return gs
            .iter()
            .enumerate()
            .map(|(i, g)| geometry_at(g, &format!("{path}.geometries[{i}]"), depth + 1))
            .collect::<Result<_, _>>()
            .map(Geometry::GeometryCollection);
    }
    let c = o
        .get("coordinates")
        .ok_or_else(|| structure(path, format!("a {t} needs `coordinates`")))?;
    let cp = format!("{path}.coordinates");
    Ok(match t {
        "Point" => Geometry::Point(match c.as_array() {
            Some(a) if a.is_empty() => None,
            _ => Some(position(c, &cp)?),
        }),
        "MultiPoint" => Geometry::MultiPoint(line(c, &cp)?),
        "LineString" => Geometry::LineString(line(c, &cp)?),
        "MultiLineString" => Geometry::MultiLineString(lines(c, &cp)?),
        "Polygon" => Geometry::Polygon(lines(c, &cp)?),
        "MultiPolygon" => Geometry::MultiPolygon(
            array(c, &cp)?
                .iter()
                .enumerate()
                .map(|(i, p)| lines(p, &format!("{cp}[{i}]")))
                .collect::<Result<_, _>>()?,
        ),
        other => return Err(structure(path, format!("unknown geometry type `{other}`"))),
    })
}

fn position_json(p: &Coord) -> Value {
    let n = |x: f64| serde_json::Number::from_f64(x).map_or(Value::Null, Value::Number);
    match p.z {
        Some(z) => Value::Array(vec![n(p.x), n(p.y), n(z)]),
        None => Value::Array(vec![n(p.x), n(p.y)]),
    }
}

fn line_json(l: &[Coord]) -> Value {
    Value::Array(l.iter().map(position_json).collect())
}

fn lines_json(ls: &[Vec<Coord>]) -> Value {
    Value::Array(ls.iter().map(|l| line_json(l)).collect())
}

/// Encodes a geometry as a GeoJSON geometry object (NaN coordinates as `null`).
pub fn geometry_to_json(g: &Geometry) -> Value {
    let (t, c) = match g {
        Geometry::Point(p) => ("Point", p.as_ref().map_or(json!([]), position_json)),
        Geometry::MultiPoint(l) => ("MultiPoint", line_json(l)),
        Geometry::LineString(l) => ("LineString", line_json(l)),
        Geometry::MultiLineString(ls) => ("MultiLineString", lines_json(ls)),
        Geometry::Polygon(rs) => ("Polygon", lines_json(rs)),
        Geometry::MultiPolygon(ps) => (
            "MultiPolygon",
            Value::Array(ps.iter().map(|p| lines_json(p)).collect()),
        ),
        Geometry::GeometryCollection(gs) => {
            return json!({
                "type": "GeometryCollection",
                "geometries": gs.iter().map(geometry_to_json).collect::<Vec<_>>()
            });
        }
    };
    json!({"type": t, "coordinates": c})
}

/// Decodes one feature object (or a bare geometry, which becomes a feature without
/// properties). Never fails: what cannot be decoded is kept as
/// [`FeatureGeometry::Unreadable`].
pub fn feature_from_json(v: &Value, path: &str) -> Feature {
    let unreadable = |error: FormatError, raw: &Value| Feature {
        id: None,
        properties: None,
        geometry: FeatureGeometry::Unreadable {
            error,
            raw: RawGeometry::Json(raw.clone()),
        },
    };
    let Some(o) = v.as_object() else {
        return unreadable(structure(path, "a feature must be an object"), &Value::Null);
    };
    match o.get("type").and_then(Value::as_str) {
        Some("Feature") => {}
        Some(t) if t != "FeatureCollection" => {
            return Feature {
                id: None,
                properties: None,
                geometry: match geometry_from_json(v, path) {
                    Ok(g) => FeatureGeometry::Geometry(g),
                    Err(error) => FeatureGeometry::Unreadable {
                        error,
                        raw: RawGeometry::Json(v.clone()),
                    },
                },
            };
        }
        _ => {
            return unreadable(
                structure(
                    path,
                    "expected a Feature (`type` is missing or not `Feature`)",
                ),
                &Value::Null,
            );
        }
    }
    let id = o
        .get("id")
        .filter(|i| i.is_string() || i.is_number())
        .cloned();
    let properties = o.get("properties").and_then(Value::as_object).cloned();
    let geometry = match o.get("geometry") {
        None | Some(Value::Null) => FeatureGeometry::Null,
        Some(g) => match geometry_from_json(g, &format!("{path}.geometry")) {
            Ok(g) => FeatureGeometry::Geometry(g),
            Err(error) => FeatureGeometry::Unreadable {
                error,
                raw: RawGeometry::Json(g.clone()),
            },
        },
    };
    Feature {
        id,
        properties,
        geometry,
    }
}

/// Encodes a feature. A geometry that was unreadable is written back as it was read when
/// it came from GeoJSON, as `null` when it came from another format.
pub fn feature_to_json(f: &Feature) -> Value {
    let mut o = Map::new();
    o.insert("type".into(), json!("Feature"));
    if let Some(id) = &f.id {
        o.insert("id".into(), id.clone());
    }
    o.insert(
        "properties".into(),
        f.properties.clone().map_or(Value::Null, Value::Object),
    );
    let g = match &f.geometry {
        FeatureGeometry::Null => Value::Null,
        FeatureGeometry::Geometry(g) => geometry_to_json(g),
        FeatureGeometry::Unreadable { raw, .. } => match raw {
            RawGeometry::Json(v) => v.clone(),
            RawGeometry::Blob(_) => Value::Null,
        },
    };
    o.insert("geometry".into(), g);
    Value::Object(o)
}

fn crs_of(o: &Map<String, Value>) -> Option<Crs> {
    let name = o.get("crs")?.get("properties")?.get("name")?.as_str()?;
    Crs::from_name(name)
}

/// Reads a GeoJSON text as a layer: a FeatureCollection's features, or one feature for a
/// Feature or a bare Geometry.
///
/// # Errors
/// A [`FormatError`] when the text is no JSON, or is not a GeoJSON object.
///
/// # Examples
/// ```
/// use symcore::{FeatureGeometry, read_feature_collection};
/// let fc = read_feature_collection(r#"{"type": "FeatureCollection", "features": [
///   {"type": "Feature", "id": 1, "properties": {"h": 3},
///    "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [0, 1], [0, 0]]]}},
///   {"type": "Feature", "properties": null,
///    "geometry": {"type": "Polygon", "coordinates": [[[0, NaN], [1, 0], [0, 1], [0, 0]]]}},
///   {"type": "Feature", "properties": null, "geometry": {"type": "Circle"}}]}"#).unwrap();
/// assert_eq!(fc.features.len(), 3);
/// assert!(matches!(fc.features[2].geometry, FeatureGeometry::Unreadable { .. }));
/// ```
pub fn read_collection(text: &str) -> Result<FeatureCollection, FormatError> {
    let v = parse_lenient(text, NAME)?;
    let Some(o) = v.as_object() else {
        return Err(structure("document", "a GeoJSON text must be an object"));
    };
    let info = LayerInfo {
        name: o.get("name").and_then(Value::as_str).unwrap_or("").into(),
        crs: crs_of(o),
        columns: Vec::new(),
    };
    let features = match o.get("type").and_then(Value::as_str) {
        Some("FeatureCollection") => {
            let fs = o
                .get("features")
                .and_then(Value::as_array)
                .ok_or_else(|| structure("document", "a FeatureCollection needs `features`"))?;
            fs.iter()
                .enumerate()
                .map(|(i, f)| feature_from_json(f, &format!("features[{i}]")))
                .collect()
        }
        Some(_) => vec![feature_from_json(&v, "feature")],
        None => return Err(structure("document", "a GeoJSON object needs a `type`")),
    };
    Ok(FeatureCollection { info, features })
}

/// Whether a GeoJSON text is a FeatureCollection (looks at the top-level `type` only).
pub fn is_collection(text: &str) -> bool {
    parse_lenient(text, NAME)
        .ok()
        .and_then(|v| v.get("type").and_then(Value::as_str).map(str::to_string))
        .is_some_and(|t| t == "FeatureCollection")
}

fn io_err(format: &'static str, e: std::io::Error) -> FormatError {
    error_at(format, 0, 0, FormatErrorKind::Syntax, format!("I/O: {e}"))
}

/// Writes a FeatureCollection one feature at a time: [`CollectionWriter::begin`], then
/// [`CollectionWriter::write`] per feature, then [`CollectionWriter::finish`]. One
/// feature per line.
pub struct CollectionWriter<W: Write> {
    out: W,
    count: usize,
}

impl<W: Write> CollectionWriter<W> {
    /// Writes the header (with `name` and a legacy `crs` member when the CRS is not WGS 84).
    ///
    /// # Errors
    /// The writer's I/O error.
    pub fn begin(mut out: W, info: &LayerInfo) -> std::io::Result<Self> {
        out.write_all(b"{\"type\": \"FeatureCollection\",\n")?;
        if !info.name.is_empty() {
            writeln!(out, "\"name\": {},", Value::String(info.name.clone()))?;
        }
        if let Some(urn) = info
            .crs
            .as_ref()
            .filter(|c| c.srs_id != 4326)
            .and_then(Crs::urn)
        {
            writeln!(
                out,
                "\"crs\": {},",
                json!({"type": "name", "properties": {"name": urn}})
            )?;
        }
        out.write_all(b"\"features\": [\n")?;
        Ok(Self { out, count: 0 })
    }

    /// Writes one feature.
    ///
    /// # Errors
    /// The writer's I/O error.
    pub fn write(&mut self, f: &Feature) -> std::io::Result<()> {
        if self.count > 0 {
            self.out.write_all(b",\n")?;
        }
        self.count += 1;
        serde_json::to_writer(&mut self.out, &feature_to_json(f)).map_err(std::io::Error::other)
    }

    /// Closes the collection and returns the writer.
    ///
    /// # Errors
    /// The writer's I/O error.
    pub fn finish(mut self) -> std::io::Result<W> {
        self.out.write_all(b"\n]}\n")?;
        self.out.flush()?;
        Ok(self.out)
    }
}

/// Writes a whole layer as a FeatureCollection text.
pub fn write_collection(fc: &FeatureCollection) -> String {
    let mut w = match CollectionWriter::begin(Vec::new(), &fc.info) {
        Ok(w) => w,
        Err(_) => return String::new(),
    };
    for f in &fc.features {
        let _ = w.write(f); // writing to a Vec cannot fail
    }
    let bytes = w.finish().unwrap_or_default();
    String::from_utf8(bytes).unwrap_or_default()
}

/// Reads GeoJSONSeq (RFC 8142) one feature per call: blank lines are skipped, a leading
/// record separator (U+001E) is dropped, and a line that is no JSON becomes a feature with
/// an unreadable geometry naming the line. Memory holds one line at a time.
pub struct SeqReader<R: BufRead> {
    input: R,
    line: usize,
    buf: String,
}

impl<R: BufRead> SeqReader<R> {
    /// A reader over `input`.
    pub fn new(input: R) -> Self {
        Self {
            input,
            line: 0,
            buf: String::new(),
        }
    }

    /// The line number of the last feature read (1-based).
    pub fn line(&self) -> usize {
        self.line
    }
}

impl<R: BufRead> Iterator for SeqReader<R> {
    type Item = Result<Feature, FormatError>;

    fn next(&mut self) -> Option<Self::Item> {
        loop {
            self.buf.clear();
            match self.input.read_line(&mut self.buf) {
                Ok(0) => return None,
                Ok(_) => {}
                Err(e) => return Some(Err(io_err(SEQ, e))),
            }
            self.line += 1;
            let text = self.buf.trim_start_matches(['\u{1e}', '\u{feff}']).trim();
            if text.is_empty() {
                continue;
            }
            return Some(Ok(match parse_lenient(text, SEQ) {
                Ok(v) => {
                    let mut f = feature_from_json(&v, "feature");
                    if let FeatureGeometry::Unreadable { error, .. } = &mut f.geometry {
                        error.position.line = self.line;
                    }
                    f
                }
                Err(mut error) => {
                    error.position.line = self.line;
                    Feature {
                        id: None,
                        properties: None,
                        geometry: FeatureGeometry::Unreadable {
                            error,
                            raw: RawGeometry::Json(Value::Null),
                        },
                    }
                }
            }));
        }
    }
}

/// Writes one feature as a GeoJSONSeq line (no record separator, `\n` terminated).
///
/// # Errors
/// The writer's I/O error.
pub fn write_seq_feature(out: &mut dyn Write, f: &Feature) -> std::io::Result<()> {
    serde_json::to_writer(&mut *out, &feature_to_json(f)).map_err(std::io::Error::other)?;
    out.write_all(b"\n")
}

/// A GeoJSONSeq text as one GeoJSON FeatureCollection text (for the whole-shape readers;
/// the lines' JSON is kept as it is, foreign members included).
pub(crate) fn seq_as_collection(text: &str) -> Result<String, FormatError> {
    let mut features = Vec::new();
    for (i, l) in strip_bom(text).lines().enumerate() {
        let l = l.trim_start_matches('\u{1e}').trim();
        if l.is_empty() {
            continue;
        }
        let mut v = parse_lenient(l, SEQ).map_err(|mut e| {
            e.position.line = i + 1;
            e
        })?;
        if v.get("type").and_then(Value::as_str) != Some("Feature") {
            v = json!({"type": "Feature", "properties": null, "geometry": v});
        }
        features.push(v);
    }
    if features.is_empty() {
        return Err(error_at(SEQ, 0, 0, FormatErrorKind::Empty, "no features"));
    }
    Ok(json!({"type": "FeatureCollection", "features": features}).to_string())
}

/// A GeoJSON FeatureCollection text (as our writer makes it) as GeoJSONSeq, one Feature a
/// line.
pub(crate) fn collection_as_seq(fc_text: &str) -> String {
    let v: Value = serde_json::from_str(fc_text).unwrap_or(Value::Null);
    let mut out = String::new();
    for f in v
        .get("features")
        .and_then(Value::as_array)
        .into_iter()
        .flatten()
    {
        out.push_str(&f.to_string());
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn non_finite_tokens_become_nan_positions() {
        assert_eq!(
            replace_non_finite(r#"[NaN, "NaN", -Infinity]"#).unwrap(),
            r#"[null, "NaN", null]"#
        );
        assert!(replace_non_finite("[1, 2]").is_none());
        let f = feature_from_json(
            &parse_lenient(
                r#"{"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [NaN, 1]}}"#,
                NAME,
            )
            .unwrap(),
            "f",
        );
        let FeatureGeometry::Geometry(Geometry::Point(Some(p))) = f.geometry else {
            panic!("{f:?}")
        };
        assert!(p.x.is_nan());
    }

    #[test]
    fn collections_and_sequences_round_trip() {
        let text = r#"{"type": "FeatureCollection", "name": "b",
          "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::25832"}},
          "features": [
            {"type": "Feature", "id": "a", "properties": {"h": 3.5},
             "geometry": {"type": "MultiPolygon", "coordinates": [[[[0, 0], [1, 0], [0, 1], [0, 0]]]]}},
            {"type": "Feature", "properties": null, "geometry": null},
            {"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates": [0]}},
            7]}"#;
        let fc = read_collection(text).unwrap();
        assert_eq!(fc.info.crs.as_ref().unwrap().srs_id, 25832);
        assert_eq!(fc.info.name, "b");
        assert_eq!(fc.features.len(), 4);
        assert_eq!(fc.features[1].geometry, FeatureGeometry::Null);
        assert!(matches!(
            fc.features[2].geometry,
            FeatureGeometry::Unreadable { .. }
        ));
        let again = read_collection(&write_collection(&fc)).unwrap();
        assert_eq!(again.info, fc.info);
        assert_eq!(again.features[..3], fc.features[..3]);
        // A feature that was no object is written with a null geometry.
        assert_eq!(again.features[3].geometry, FeatureGeometry::Null);
        let fc = again;
        let mut seq = Vec::new();
        for f in &fc.features {
            write_seq_feature(&mut seq, f).unwrap();
        }
        let back: Vec<Feature> = SeqReader::new(&seq[..]).map(Result::unwrap).collect();
        assert_eq!(back[..2], fc.features[..2]);
        let FeatureGeometry::Unreadable { error, raw } = &back[2].geometry else {
            panic!()
        };
        assert_eq!(error.position.line, 3);
        assert!(
            matches!(&fc.features[2].geometry, FeatureGeometry::Unreadable { raw: r, .. } if r == raw)
        );
        // A broken line is a feature of its own, with its line number.
        let broken =
            b"\x1e{\"type\": \"Feature\", \"properties\": {}, \"geometry\": null}\n\n{oops\n";
        let fs: Vec<Feature> = SeqReader::new(&broken[..]).map(Result::unwrap).collect();
        assert_eq!(fs.len(), 2);
        let FeatureGeometry::Unreadable { error, .. } = &fs[1].geometry else {
            panic!()
        };
        assert_eq!(error.position.line, 3);
    }
}
