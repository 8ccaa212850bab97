//! GeoJSON (RFC 7946) through the `geojson` crate.
//!
//! **Reading** accepts a bare Geometry, a Feature or a FeatureCollection. `Polygon` and
//! `MultiPolygon` rings become closed rings (exterior, then its holes, in file order, with
//! the closing repeat dropped), `LineString`/`MultiLineString` become open polylines,
//! `GeometryCollection`s are flattened (at most [`MAX_NESTING`] deep). `Point`/`MultiPoint`
//! are point sets ([`read_points`]); [`read`] rejects them as [`FormatErrorKind::Unsupported`].
//! A third coordinate must be 0 in shapes; in point sets it makes the set 3D.
//! Each Feature's `id` and `properties` are kept in the [`Document`].
//!
//! **Point labels** come from a Feature property named by the reader's label field
//! ([`super::ReadOptions::label_field`], `sym … --label-field NAME`): every position of a
//! Feature's geometry gets that Feature's value (a string, or a number written as one); a
//! Feature without it is an error naming the Feature. Without a label field, points are
//! unlabelled, unless the FeatureCollection has the foreign member `"sym:label_field"`
//! naming the property, which the writer adds when it writes a labelled set (one Point
//! Feature per point, the label in `"label"`), so that write → read keeps the labels.
//!
//! **Writing** gives a FeatureCollection. Exterior rings are written counter-clockwise and
//! holes clockwise, as RFC 7946 §3.1.6 asks, and every ring is closed (first position
//! repeated). Where a ring had to be reversed for that, its index within the Geometry is
//! listed in the foreign member `"sym:reversed_rings"`, so that our reader restores the
//! original vertex order and numbering exactly; other readers see a plain, valid GeoJSON.
//! A hole is attached to the polygon before it when that polygon's exterior contains it;
//! otherwise it starts a polygon of its own, so the ring order always survives.

use super::{Document, FeatureMeta, MAX_NESTING, error_at, json_error, line_col, strip_bom};
use crate::error::{FormatError, FormatErrorKind};
use crate::geometry::point_in_ring;
use crate::shape::{Dim, PointCloud, Ring, Shape};
use geojson::{GeoJson, Geometry, GeometryValue, Position};
use glam::{DVec2, DVec3};
use serde_json::{Map, Value, json};

const NAME: &str = "geojson";

/// Foreign member listing the rings (indices within one Geometry) written reversed.
pub const REVERSED_MEMBER: &str = "sym:reversed_rings";

/// Foreign member of a FeatureCollection naming the property that holds point labels.
pub const LABEL_FIELD_MEMBER: &str = "sym:label_field";

/// The property the writer puts point labels in.
pub const LABEL_PROPERTY: &str = "label";

/// What one traversal collects.
#[derive(Default)]
struct Collected {
    rings: Vec<Ring>,
    points: Vec<DVec3>,
    spatial: bool,
    /// Per Feature: the label (if a label field was asked for), and how many points and
    /// rings it added.
    labels: Vec<(Option<String>, usize, usize)>,
}

fn err(kind: FormatErrorKind, msg: impl Into<String>) -> FormatError {
    error_at(NAME, 0, 0, kind, msg)
}

fn parse(text: &str) -> Result<GeoJson, FormatError> {
    let text = strip_bom(text);
    if text.trim().is_empty() {
        return Err(err(FormatErrorKind::Empty, "empty input"));
    }
    serde_json::from_str::<GeoJson>(text).map_err(|e| {
        let fe = json_error(NAME, &e);
        if fe.kind != FormatErrorKind::Structure {
            return fe;
        }
        // The geojson crate checks structure after parsing an object, so its errors point
        // at the object's end, or nowhere for the document itself: find the innermost
        // Feature/Geometry that fails, and name and place its start.
        let Ok(v) = serde_json::from_str::<Value>(text) else {
            return fe;
        };
        let mut path = Vec::new();
        blame(&v, &mut path);
        if path.is_empty() && fe.position.line != 0 {
            return fe; // serde_json's own position is the better one
        }
        let offset = locate(text, &path).unwrap_or(0);
        let (line, column) = line_col(text, offset);
        let name = if path.is_empty() {
            "document".to_string()
        } else {
            path_string(&path)
        };
        error_at(
            NAME,
            line,
            column,
            fe.kind,
            format!("{name}: {}", fe.message),
        )
    })
}

/// One step of a JSON path.
#[derive(Clone, Debug, PartialEq)]
enum Seg {
    Key(String),
    Index(usize),
}

fn path_string(path: &[Seg]) -> String {
    let mut s = String::new();
    for seg in path {
        match seg {
            Seg::Key(k) if s.is_empty() => s.push_str(k),
            Seg::Key(k) => {
                s.push('.');
                s.push_str(k);
            }
            Seg::Index(i) => s.push_str(&format!("[{i}]")),
        }
    }
    s
}

/// Appends to `path` the way to the innermost member Feature/Geometry of `v` that the
/// geojson crate rejects (`v` itself when no member does).
fn blame(v: &Value, path: &mut Vec<Seg>) {
    let Some(obj) = v.as_object() else { return };
    let fails_as = |kind: &str, v: &Value| match kind {
        "feature" => serde_json::from_value::<geojson::Feature>(v.clone()).is_err(),
        _ => serde_json::from_value::<Geometry>(v.clone()).is_err(),
    };
    let (member, kind) = match obj.get("type").and_then(Value::as_str) {
        Some("FeatureCollection") => ("features", "feature"),
        Some("GeometryCollection") => ("geometries", "geometry"),
        Some("Feature") => {
            if let Some(g) = obj.get("geometry").filter(|g| !g.is_null())
                && fails_as("geometry", g)
            {
                path.push(Seg::Key("geometry".into()));
                blame(g, path);
            }
            return;
        }
        _ => return,
    };
    if let Some(items) = obj.get(member).and_then(Value::as_array) {
        for (i, item) in items.iter().enumerate() {
            if fails_as(kind, item) {
                path.push(Seg::Key(member.into()));
                path.push(Seg::Index(i));
                blame(item, path);
                return;
            }
        }
    }
}

/// Parses a path as our messages spell it (`features[2].geometry.coordinates[0][3]`); a
/// leading `geometry`/`feature` names the document itself. `None` if it is not a path.
fn parse_path(s: &str) -> Option<Vec<Seg>> {
    let mut out = Vec::new();
    for (n, part) in s.split('.').enumerate() {
        let (name, mut rest) = part.split_at(part.find('[').unwrap_or(part.len()));
        if name.is_empty() || !name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
            return None;
        }
        if !(n == 0 && rest.is_empty() && (name == "geometry" || name == "feature")) {
            out.push(Seg::Key(name.to_string()));
        }
        while !rest.is_empty() {
            let close = rest.find(']')?;
            out.push(Seg::Index(rest.get(1..close)?.parse().ok()?));
            rest = &rest[close + 1..];
            if !rest.is_empty() && !rest.starts_with('[') {
                return None;
            }
        }
    }
    Some(out)
}

/// Byte offset where the value at `target` starts in the JSON `text` (a small scanner that
/// tracks the path of every value; it assumes `text` is valid JSON).
fn locate(text: &str, target: &[Seg]) -> Option<usize> {
    // Frames: an object with the key whose value comes next (None: expecting a key), or an
    // array with the index of the next value.
    enum Frame {
        Obj(Option<String>),
        Arr(usize),
    }
    let at_target = |stack: &[Frame]| {
        stack.len() == target.len()
            && stack.iter().zip(target).all(|(f, t)| match (f, t) {
                (Frame::Obj(Some(k)), Seg::Key(want)) => k == want,
                (Frame::Arr(i), Seg::Index(want)) => i == want,
                _ => false,
            })
    };
    let b = text.as_bytes();
    let mut stack: Vec<Frame> = Vec::new();
    let mut i = 0;
    while i < b.len() {
        let c = b[i];
        match c {
            b' ' | b'\t' | b'\n' | b'\r' | b':' => i += 1,
            b',' => {
                match stack.last_mut() {
                    Some(Frame::Arr(n)) => *n += 1,
                    Some(Frame::Obj(k)) => *k = None,
                    None => {}
                }
                i += 1;
            }
            b'}' | b']' => {
                stack.pop();
                i += 1;
            }
            _ => {
                let is_key = matches!(stack.last(), Some(Frame::Obj(None)));
                if !is_key && at_target(&stack) {
                    return Some(i);
                }
                match c {
                    b'{' => {
                        stack.push(Frame::Obj(None));
                        i += 1;
                    }
                    b'[' => {
                        stack.push(Frame::Arr(0));
                        i += 1;
                    }
                    b'"' => {
                        let start = i + 1;
                        i += 1;
                        while i < b.len() && b[i] != b'"' {
                            i += if b[i] == b'\\' { 2 } else { 1 };
                        }
                        if is_key && let Some(Frame::Obj(k)) = stack.last_mut() {
                            *k = Some(text.get(start..i.min(b.len()))?.to_string());
                        }
                        i += 1;
                    }
                    _ => {
                        while i < b.len() && !b",}] \t\n\r".contains(&b[i]) {
                            i += 1;
                        }
                    }
                }
            }
        }
    }
    None
}

/// Gives an error found while walking the parsed document (its message starts with the
/// JSON path) the line and column of that value.
fn place(text: &str, mut e: FormatError) -> FormatError {
    if e.position.line != 0 {
        return e;
    }
    let text = strip_bom(text);
    let Some(path) = e.message.split_once(": ").and_then(|(p, _)| parse_path(p)) else {
        return e;
    };
    if let Some(offset) = locate(text, &path) {
        let (line, column) = line_col(text, offset);
        e.position.line = line;
        e.position.column = column;
    }
    e
}

/// Converts one position; `planar` demands z = 0.
fn pos(p: &Position, path: &str, planar: bool, out: &mut Collected) -> Result<DVec3, FormatError> {
    let c = p.as_slice();
    let (Some(&x), Some(&y)) = (c.first(), c.get(1)) else {
        return Err(err(
            FormatErrorKind::Structure,
            format!("{path}: a position needs at least 2 coordinates"),
        ));
    };
    let z = c.get(2).copied().unwrap_or(0.0);
    if let Some(bad) = c.iter().find(|v| !v.is_finite()) {
        return Err(err(
            FormatErrorKind::NonFinite,
            format!("{path}: coordinate {bad} is not finite"),
        ));
    }
    if c.len() >= 3 {
        if planar && z != 0.0 {
            return Err(err(
                FormatErrorKind::Unsupported,
                format!("{path}: z = {z} in a 2D shape (z must be 0)"),
            ));
        }
        out.spatial = true;
    }
    Ok(DVec3::new(x, y, z))
}

/// A ring from positions; `closed` rings lose their closing repeat.
fn ring(
    coords: &[Position],
    closed: bool,
    reversed: bool,
    path: &str,
    out: &mut Collected,
) -> Result<Ring, FormatError> {
    let mut pts = Vec::with_capacity(coords.len());
    for (j, p) in coords.iter().enumerate() {
        pts.push(pos(p, &format!("{path}[{j}]"), true, out)?.truncate());
    }
    if closed && pts.len() >= 2 && pts.first() == pts.last() {
        pts.pop();
    }
    if reversed && pts.len() > 1 {
        // Undo the writer's reversal, which kept the first vertex first.
        pts[1..].reverse();
    }
    Ok(if closed {
        Ring::closed(pts)
    } else {
        Ring::open(pts)
    })
}

/// The `sym:reversed_rings` indices of a geometry.
fn reversed_set(g: &Geometry) -> Vec<u64> {
    g.foreign_members
        .as_ref()
        .and_then(|m| m.get(REVERSED_MEMBER))
        .and_then(Value::as_array)
        .map(|a| a.iter().filter_map(Value::as_u64).collect())
        .unwrap_or_default()
}

fn collect(
    g: &Geometry,
    depth: usize,
    path: &str,
    shapes: bool,
    out: &mut Collected,
) -> Result<(), FormatError> {
    if depth > MAX_NESTING {
        return Err(err(
            FormatErrorKind::TooDeep,
            format!("{path}: GeometryCollections nested deeper than {MAX_NESTING}"),
        ));
    }
    let rev = reversed_set(g);
    let mut local = 0u64;
    let mut next_ring = |coords: &[Position], closed: bool, path: String, out: &mut Collected| {
        let r = ring(coords, closed, rev.contains(&local), &path, out);
        local += 1;
        r.map(|r| out.rings.push(r))
    };
    match &g.value {
        GeometryValue::Point { coordinates } => {
            if shapes {
                return Err(point_in_shape(path));
            }
            let p = pos(coordinates, path, false, out)?;
            out.points.push(p);
        }
        GeometryValue::MultiPoint { coordinates } => {
            if shapes {
                return Err(point_in_shape(path));
            }
            for (i, c) in coordinates.iter().enumerate() {
                let p = pos(c, &format!("{path}.coordinates[{i}]"), false, out)?;
                out.points.push(p);
            }
        }
        GeometryValue::LineString { coordinates } => {
            next_ring(coordinates, false, format!("{path}.coordinates"), out)?;
        }
        GeometryValue::MultiLineString { coordinates } => {
            for (i, l) in coordinates.iter().enumerate() {
                next_ring(l, false, format!("{path}.coordinates[{i}]"), out)?;
            }
        }
        GeometryValue::Polygon { coordinates } => {
            for (i, l) in coordinates.iter().enumerate() {
                next_ring(l, true, format!("{path}.coordinates[{i}]"), out)?;
            }
        }
        GeometryValue::MultiPolygon { coordinates } => {
            for (k, poly) in coordinates.iter().enumerate() {
                for (i, l) in poly.iter().enumerate() {
                    next_ring(l, true, format!("{path}.coordinates[{k}][{i}]"), out)?;
                }
            }
        }
        GeometryValue::GeometryCollection { geometries } => {
            for (i, sub) in geometries.iter().enumerate() {
                collect(
                    sub,
                    depth + 1,
                    &format!("{path}.geometries[{i}]"),
                    shapes,
                    out,
                )?;
            }
        }
    }
    Ok(())
}

fn point_in_shape(path: &str) -> FormatError {
    err(
        FormatErrorKind::Unsupported,
        format!("{path}: Point/MultiPoint is a point set, not a shape; read it as points"),
    )
}

fn id_value(id: &geojson::feature::Id) -> Value {
    match id {
        geojson::feature::Id::String(s) => Value::String(s.clone()),
        geojson::feature::Id::Number(n) => Value::Number(n.clone()),
    }
}

/// The label property `field` of a Feature (`path` names it in errors).
fn feature_label(f: &geojson::Feature, field: &str, path: &str) -> Result<String, FormatError> {
    match f.properties.as_ref().and_then(|p| p.get(field)) {
        Some(Value::String(s)) => Ok(s.clone()),
        Some(Value::Number(n)) => Ok(n.to_string()),
        Some(other) => Err(err(
            FormatErrorKind::Structure,
            format!("{path}.properties.{field}: `{other}` is not a label (a string or number)"),
        )),
        None => Err(err(
            FormatErrorKind::Structure,
            format!("{path}: no property `{field}` (a label on some points only)"),
        )),
    }
}

/// Walks the document; returns collected geometry and per-Feature metadata. With
/// `label_field`, every Feature's label is read ([`feature_label`]).
fn traverse(
    gj: &GeoJson,
    shapes: bool,
    label_field: Option<&str>,
) -> Result<(Collected, Vec<FeatureMeta>), FormatError> {
    let mut out = Collected::default();
    let mut features = Vec::new();
    let mut feature = |f: &geojson::Feature, path: &str, out: &mut Collected| {
        let before = out.rings.len();
        let points_before = out.points.len();
        let label = label_field
            .map(|field| feature_label(f, field, path))
            .transpose()?;
        if let Some(g) = &f.geometry {
            collect(g, 0, &format!("{path}.geometry"), shapes, out)?;
        }
        let (points, rings) = (out.points.len() - points_before, out.rings.len() - before);
        out.labels.push((label, points, rings));
        features.push(FeatureMeta {
            rings,
            id: f.id.as_ref().map(id_value),
            properties: f.properties.clone(),
        });
        Ok::<(), FormatError>(())
    };
    match gj {
        GeoJson::Geometry(_) if label_field.is_some() => {
            return Err(err(
                FormatErrorKind::Structure,
                "a bare Geometry has no properties to read labels from",
            ));
        }
        GeoJson::Geometry(g) => collect(g, 0, "geometry", shapes, &mut out)?,
        GeoJson::Feature(f) => feature(f, "feature", &mut out)?,
        GeoJson::FeatureCollection(fc) => {
            for (i, f) in fc.features.iter().enumerate() {
                feature(f, &format!("features[{i}]"), &mut out)?;
            }
        }
    }
    Ok((out, features))
}

/// Reads a shape with its Feature metadata.
///
/// # Examples
/// ```
/// let doc = symcore::read_document(r#"{"type": "Feature", "properties": {"name": "tri"},
///   "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [0, 1], [0, 0]]]}}"#,
///   symcore::Format::GeoJson).unwrap();
/// assert_eq!(doc.shape.vertex_count(), 3);
/// assert_eq!(doc.features[0].properties.as_ref().unwrap()["name"], "tri");
/// ```
pub fn read(text: &str) -> Result<Document, FormatError> {
    let gj = parse(text)?;
    let (c, features) = traverse(&gj, true, None).map_err(|e| place(text, e))?;
    if c.rings.is_empty() {
        return Err(err(FormatErrorKind::Empty, "no polygon or line geometry"));
    }
    Ok(Document {
        shape: Shape::new(c.rings),
        features,
    })
}

/// Reads a point set: the positions of `Point`/`MultiPoint` geometries, or, when there are
/// none, the vertices of the polygons and lines. 3D when any position has a z. Labelled
/// from the Feature property `label_field` (or the collection's `sym:label_field`).
pub fn read_points(text: &str, label_field: Option<&str>) -> Result<PointCloud, FormatError> {
    let gj = parse(text)?;
    let own = match &gj {
        GeoJson::FeatureCollection(fc) => fc
            .foreign_members
            .as_ref()
            .and_then(|m| m.get(LABEL_FIELD_MEMBER))
            .and_then(Value::as_str)
            .map(str::to_string),
        _ => None,
    };
    let field = label_field.or(own.as_deref());
    let (c, _) = traverse(&gj, false, field).map_err(|e| place(text, e))?;
    let from_points = !c.points.is_empty();
    // Each Feature's label, once per position it added (its points, or the vertices of
    // its rings when the set is read from ring vertices).
    let labels: Option<Vec<String>> = field.map(|_| {
        let mut next_ring = 0;
        let mut out = Vec::new();
        for (l, points, rings) in &c.labels {
            let n = if from_points {
                *points
            } else {
                let r = &c.rings[next_ring..next_ring + rings];
                next_ring += rings;
                r.iter().map(Ring::len).sum()
            };
            out.extend(std::iter::repeat_n(l.clone().unwrap_or_default(), n));
        }
        out
    });
    let mut cloud = if from_points {
        if c.spatial {
            PointCloud::spatial(c.points)
        } else {
            PointCloud::planar(c.points.iter().map(|p| p.truncate()))
        }
    } else {
        if c.rings.is_empty() {
            return Err(err(FormatErrorKind::Empty, "no positions"));
        }
        PointCloud::from_shape(&Shape::new(c.rings))
    };
    cloud.labels = labels;
    Ok(cloud)
}

fn position_json(p: DVec2) -> Value {
    json!([p.x, p.y])
}

/// A ring as closed GeoJSON positions, oriented CCW (`ccw`) or CW; returns whether it was
/// reversed.
fn ring_json(r: &Ring, ccw: bool) -> (Value, bool) {
    let mut pts = r.points.clone();
    let area = r.signed_area();
    let reverse = r.closed && pts.len() > 2 && ((ccw && area < 0.0) || (!ccw && area > 0.0));
    if reverse {
        pts[1..].reverse();
    }
    if r.closed
        && let Some(&first) = pts.first()
    {
        pts.push(first);
    }
    (
        Value::Array(pts.into_iter().map(position_json).collect()),
        reverse,
    )
}

/// A Geometry for a slice of rings.
fn geometry_json(rings: &[Ring], shape_holes: &[bool]) -> Value {
    let mut parts: Vec<Value> = Vec::new();
    let mut reversed: Vec<usize> = Vec::new();
    let mut local = 0;
    let mut i = 0;
    while i < rings.len() {
        let closed = rings[i].closed;
        let mut j = i;
        while j < rings.len() && rings[j].closed == closed {
            j += 1;
        }
        if closed {
            // Polygons: a ring starts one unless it is a hole inside the current exterior.
            let mut polys: Vec<Vec<Value>> = Vec::new();
            let mut exterior: Option<&Ring> = None;
            for (k, r) in rings[i..j].iter().enumerate() {
                let hole = shape_holes.get(i + k).copied().unwrap_or(false);
                let inside = exterior.is_some_and(|e| {
                    hole && r.points.first().is_some_and(|&p| point_in_ring(p, e))
                });
                let (v, rev) = ring_json(r, !inside);
                if rev {
                    reversed.push(local);
                }
                local += 1;
                match polys.last_mut() {
                    Some(poly) if inside => poly.push(v),
                    _ => {
                        polys.push(vec![v]);
                        exterior = Some(r);
                    }
                }
            }
            parts.push(if polys.len() == 1 {
                json!({"type": "Polygon", "coordinates": polys.pop().unwrap_or_default()})
            } else {
                json!({"type": "MultiPolygon", "coordinates": polys})
            });
        } else {
            let lines: Vec<Value> = rings[i..j].iter().map(|r| ring_json(r, true).0).collect();
            local += lines.len();
            parts.push(if lines.len() == 1 {
                json!({"type": "LineString", "coordinates": lines[0]})
            } else {
                json!({"type": "MultiLineString", "coordinates": lines})
            });
        }
        i = j;
    }
    if parts.len() == 1 {
        let mut g = parts.pop().unwrap_or(Value::Null);
        if !reversed.is_empty()
            && let Some(o) = g.as_object_mut()
        {
            o.insert(REVERSED_MEMBER.into(), json!(reversed));
        }
        g
    } else {
        // Mixed closed rings and polylines: the reversed indices count rings across the
        // whole collection, but a reader looks at each member Geometry, so renumber.
        let mut base = 0;
        for part in &mut parts {
            let n = ring_count(part);
            let mine: Vec<usize> = reversed
                .iter()
                .filter(|&&r| r >= base && r < base + n)
                .map(|r| r - base)
                .collect();
            if !mine.is_empty()
                && let Some(o) = part.as_object_mut()
            {
                o.insert(REVERSED_MEMBER.into(), json!(mine));
            }
            base += n;
        }
        json!({"type": "GeometryCollection", "geometries": parts})
    }
}

/// Number of rings in a Geometry written by [`geometry_json`] (non-collection).
fn ring_count(g: &Value) -> usize {
    let coords = &g["coordinates"];
    match g["type"].as_str() {
        Some("Polygon") | Some("MultiLineString") => coords.as_array().map_or(0, Vec::len),
        Some("LineString") => 1,
        Some("MultiPolygon") => coords.as_array().map_or(0, |ps| {
            ps.iter().filter_map(Value::as_array).map(Vec::len).sum()
        }),
        _ => 0,
    }
}

/// Writes a document as a FeatureCollection (see the module docs for orientation).
pub fn write(doc: &Document) -> String {
    let shape = &doc.shape;
    let holes = shape.hole_flags();
    let fits = !doc.features.is_empty()
        && doc.features.iter().map(|f| f.rings).sum::<usize>() == shape.rings.len();
    let metas = if fits {
        doc.features.clone()
    } else {
        vec![FeatureMeta {
            rings: shape.rings.len(),
            id: None,
            properties: doc.features.first().and_then(|f| f.properties.clone()),
        }]
    };
    let mut features = Vec::with_capacity(metas.len());
    let mut start = 0;
    for m in &metas {
        let end = start + m.rings;
        let rings = shape.rings.get(start..end).unwrap_or_default();
        let holes = holes.get(start..end).unwrap_or_default();
        let mut f = Map::new();
        f.insert("type".into(), json!("Feature"));
        if let Some(id) = &m.id {
            f.insert("id".into(), id.clone());
        }
        f.insert(
            "properties".into(),
            Value::Object(m.properties.clone().unwrap_or_default()),
        );
        f.insert(
            "geometry".into(),
            if rings.is_empty() {
                Value::Null
            } else {
                geometry_json(rings, holes)
            },
        );
        features.push(Value::Object(f));
        start = end;
    }
    let fc = json!({"type": "FeatureCollection", "features": features});
    let mut out = String::new();
    pretty(&fc, 0, &mut out);
    out.push('\n');
    out
}

/// Writes a point set as one MultiPoint Feature, or a labelled set as one Point Feature per
/// point with its label in [`LABEL_PROPERTY`] (and [`LABEL_FIELD_MEMBER`] naming it).
pub fn write_points(cloud: &PointCloud) -> String {
    let coords: Vec<Value> = cloud
        .points
        .iter()
        .map(|p| match cloud.dim {
            Dim::Two => json!([p.x, p.y]),
            Dim::Three => json!([p.x, p.y, p.z]),
        })
        .collect();
    let fc = match &cloud.labels {
        None => json!({"type": "FeatureCollection", "features": [
            {"type": "Feature", "properties": {}, "geometry": {"type": "MultiPoint", "coordinates": coords}}
        ]}),
        Some(labels) => {
            let features: Vec<Value> = coords
                .into_iter()
                .zip(labels)
                .map(|(c, l)| {
                    json!({"type": "Feature", "properties": {LABEL_PROPERTY: l},
                           "geometry": {"type": "Point", "coordinates": c}})
                })
                .collect();
            json!({"type": "FeatureCollection", LABEL_FIELD_MEMBER: LABEL_PROPERTY, "features": features})
        }
    };
    let mut out = String::new();
    pretty(&fc, 0, &mut out);
    out.push('\n');
    out
}

/// Pretty JSON with positions (arrays of numbers) kept on one line.
fn pretty(v: &Value, indent: usize, out: &mut String) {
    let pad = |n: usize| " ".repeat(n);
    match v {
        Value::Array(a) if a.is_empty() => out.push_str("[]"),
        Value::Array(a) if a.iter().all(Value::is_number) => {
            out.push('[');
            for (i, x) in a.iter().enumerate() {
                if i > 0 {
                    out.push_str(", ");
                }
                out.push_str(&x.to_string());
            }
            out.push(']');
        }
        Value::Array(a) => {
            out.push_str("[\n");
            for (i, x) in a.iter().enumerate() {
                out.push_str(&pad(indent + 1));
                pretty(x, indent + 1, out);
                out.push_str(if i + 1 < a.len() { ",\n" } else { "\n" });
            }
            out.push_str(&pad(indent));
            out.push(']');
        }
        Value::Object(o) if o.is_empty() => out.push_str("{}"),
        Value::Object(o) => {
            out.push_str("{\n");
            for (i, (k, x)) in o.iter().enumerate() {
                out.push_str(&pad(indent + 1));
                out.push_str(&Value::String(k.clone()).to_string());
                out.push_str(": ");
                pretty(x, indent + 1, out);
                out.push_str(if i + 1 < o.len() { ",\n" } else { "\n" });
            }
            out.push_str(&pad(indent));
            out.push('}');
        }
        other => out.push_str(&other.to_string()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(o: DVec2, s: f64, ccw: bool) -> Ring {
        let mut p = vec![
            o,
            o + DVec2::new(s, 0.0),
            o + DVec2::new(s, s),
            o + DVec2::new(0.0, s),
        ];
        if !ccw {
            p[1..].reverse();
        }
        Ring::closed(p)
    }

    #[test]
    fn orientation_is_rfc7946_and_order_survives() {
        // CW exterior, CCW hole, then a second polygon and a polyline.
        let shape = Shape::new(vec![
            square(DVec2::ZERO, 10.0, false),
            square(DVec2::ONE, 2.0, true),
            square(DVec2::new(20.0, 0.0), 1.0, true),
            Ring::open(vec![DVec2::new(-1.0, -1.0), DVec2::new(-2.0, -3.0)]),
        ]);
        let doc = Document {
            shape: shape.clone(),
            features: vec![FeatureMeta {
                rings: 4,
                id: Some(json!(7)),
                properties: Some(
                    json!({"name": "x"})
                        .as_object()
                        .cloned()
                        .unwrap_or_default(),
                ),
            }],
        };
        let text = write(&doc);
        let v: Value = serde_json::from_str(&text).unwrap();
        let g = &v["features"][0]["geometry"];
        assert_eq!(g["type"], "GeometryCollection");
        let mp = &g["geometries"][0];
        assert_eq!(mp["type"], "MultiPolygon");
        // Check orientation in the file.
        let area = |ring: &Value| {
            let pts: Vec<DVec2> = ring
                .as_array()
                .unwrap()
                .iter()
                .map(|p| DVec2::new(p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
                .collect();
            Ring::closed(pts[..pts.len() - 1].to_vec()).signed_area()
        };
        assert!(area(&mp["coordinates"][0][0]) > 0.0);
        assert!(area(&mp["coordinates"][0][1]) < 0.0);
        assert!(area(&mp["coordinates"][1][0]) > 0.0);
        let back = read(&text).unwrap();
        assert_eq!(back.shape, shape);
        assert_eq!(back.features, doc.features);
    }

    #[test]
    fn errors() {
        let e = read(r#"{"type": "Polygon", "coordinates": [[[0, 0], [1, 0]"#).unwrap_err();
        assert_eq!(e.kind, FormatErrorKind::Syntax);
        assert!(e.position.line > 0);
        let e = read(r#"{"type": "Circle", "coordinates": [0, 0]}"#).unwrap_err();
        assert_eq!(e.kind, FormatErrorKind::Structure);
        let e = read(r#"{"type": "MultiPoint", "coordinates": [[0, 0]]}"#).unwrap_err();
        assert_eq!(e.kind, FormatErrorKind::Unsupported);
        let e =
            read(r#"{"type": "LineString", "coordinates": [[0, 0, 1], [1, 0, 0]]}"#).unwrap_err();
        assert_eq!(e.kind, FormatErrorKind::Unsupported);
        let mut deep = String::new();
        for _ in 0..100 {
            deep.push_str(r#"{"type": "GeometryCollection", "geometries": ["#);
        }
        deep.push_str(&"]}".repeat(100));
        assert_eq!(read(&deep).unwrap_err().kind, FormatErrorKind::TooDeep);
        let e = read(r#"{"type": "FeatureCollection", "features": []}"#).unwrap_err();
        assert_eq!(e.kind, FormatErrorKind::Empty);
    }

    #[test]
    fn structural_errors_name_path_line_and_column() {
        let text = r#"{"type": "FeatureCollection", "features": [
  {"type": "Feature", "properties": null,
   "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [0, 1], [0, 0]]]}},
  {"type": "Feature", "properties": {"a": "x\"]"},
   "geometry": {"type": "Polygon", "coordinates": [[0, 0], [1, 0], [0, 1]]}}]}"#;
        let e = read(text).unwrap_err();
        assert_eq!(e.kind, FormatErrorKind::Structure);
        assert_eq!((e.position.line, e.position.column), (5, 16), "{e}");
        assert!(e.message.starts_with("features[1].geometry: "), "{e}");
        // Errors found after parsing: the offending position.
        let text = "{\"type\": \"LineString\",\n \"coordinates\": [[0, 0],\n  [1, 0, 2]]}";
        let e = read(text).unwrap_err();
        assert_eq!(e.kind, FormatErrorKind::Unsupported);
        assert_eq!((e.position.line, e.position.column), (3, 3), "{e}");
        let e = read(r#"{"type": "Feature", "geometry": {"type": "Point", "coordinates": [1]}}"#)
            .unwrap_err();
        assert_eq!((e.position.line, e.position.column), (1, 33), "{e}");
    }

    #[test]
    fn paths_parse() {
        assert_eq!(
            parse_path("features[2].geometry.coordinates[0][3]").unwrap(),
            vec![
                Seg::Key("features".into()),
                Seg::Index(2),
                Seg::Key("geometry".into()),
                Seg::Key("coordinates".into()),
                Seg::Index(0),
                Seg::Index(3)
            ]
        );
        assert_eq!(parse_path("geometry").unwrap(), vec![]);
        assert!(parse_path("ring 0, vertex 1").is_none());
        assert!(parse_path("a[1]b").is_none());
    }

    #[test]
    fn points() {
        let c = read_points(
            r#"{"type": "MultiPoint", "coordinates": [[0, 0, 1], [1, 2, 3]]}"#,
            None,
        )
        .unwrap();
        assert_eq!(c.dim, Dim::Three);
        assert_eq!(read_points(&write_points(&c), None).unwrap(), c);
    }

    #[test]
    fn point_labels_from_properties() {
        let text = r#"{"type": "FeatureCollection", "features": [
          {"type": "Feature", "properties": {"el": "C"}, "geometry": {"type": "Point", "coordinates": [0, 0]}},
          {"type": "Feature", "properties": {"el": 8},
           "geometry": {"type": "MultiPoint", "coordinates": [[1, 0], [2, 0]]}}]}"#;
        let c = read_points(text, Some("el")).unwrap();
        assert_eq!(
            c.labels,
            Some(vec!["C".to_string(), "8".into(), "8".into()])
        );
        assert_eq!(read_points(text, None).unwrap().labels, None);
        // Written with the member naming the property: read back without being told.
        let back = read_points(&write_points(&c), None).unwrap();
        assert_eq!(back, c);
        let e = read_points(text, Some("name")).unwrap_err();
        assert_eq!(e.kind, FormatErrorKind::Structure);
        assert!(e.message.contains("features[0]"), "{e}");
        // Ring vertices take their Feature's label.
        let poly = r#"{"type": "FeatureCollection", "features": [
          {"type": "Feature", "properties": {"k": "a"}, "geometry": {"type": "Polygon",
           "coordinates": [[[0, 0], [1, 0], [0, 1], [0, 0]]]}},
          {"type": "Feature", "properties": {"k": "b"}, "geometry": {"type": "LineString",
           "coordinates": [[5, 5], [6, 6]]}}]}"#;
        let c = read_points(poly, Some("k")).unwrap();
        assert_eq!(c.labels.unwrap().join(""), "aaabb");
    }
}
