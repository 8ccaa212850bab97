//! Plain JSON for point sets and shapes.
//!
//! - Point sets: `{"points": [[x, y], …]}` or `{"points": [[x, y, z], …]}` (a bare array of
//!   points is accepted too), with optional `"labels": ["C", "O", …]`, one string (or
//!   integer) per point (another member with the reader's label field). Other members
//!   (`name`, `dim`, `expected`, … as in `../shared/data/pointsets/*.json`) are ignored,
//!   except that a `dim` of 2 or 3 must agree with the points' arity.
//! - Shapes: `{"rings": [{"points": [[x, y], …], "closed": true}, …]}`, the serde form of
//!   [`Shape`]; `closed` defaults to `true`.
//!
//! Numbers are parsed correctly rounded (serde_json's `float_roundtrip`), and written in
//! shortest round-trip form (ryu), so write → read is exact.

use super::{error_at, json_error, strip_bom};
use crate::error::{FormatError, FormatErrorKind};
use crate::shape::{Dim, PointCloud, Ring, Shape};
use glam::{DVec2, DVec3};
use serde_json::Value;

const NAME: &str = "json";

fn parse(text: &str) -> Result<Value, FormatError> {
    let text = strip_bom(text);
    if text.trim().is_empty() {
        return Err(error_at(NAME, 0, 0, FormatErrorKind::Empty, "empty input"));
    }
    serde_json::from_str(text).map_err(|e| json_error(NAME, &e))
}

fn structure(msg: impl Into<String>) -> FormatError {
    error_at(NAME, 0, 0, FormatErrorKind::Structure, msg)
}

/// One `[x, y]` or `[x, y, z]` position; returns the coordinates and the arity.
fn position(v: &Value, path: &str) -> Result<(DVec3, usize), FormatError> {
    let Some(arr) = v.as_array() else {
        return Err(structure(format!(
            "{path}: expected an array [x, y] or [x, y, z]"
        )));
    };
    if arr.len() != 2 && arr.len() != 3 {
        return Err(structure(format!(
            "{path}: a point has 2 or 3 coordinates, got {}",
            arr.len()
        )));
    }
    let mut xyz = [0.0; 3];
    for (k, (slot, c)) in xyz.iter_mut().zip(arr).enumerate() {
        *slot = c.as_f64().ok_or_else(|| {
            error_at(
                NAME,
                0,
                0,
                FormatErrorKind::BadNumber,
                format!("{path}[{k}]: `{c}` is not a number"),
            )
        })?;
    }
    Ok((DVec3::from_array(xyz), arr.len()))
}

/// Reads a point set.
///
/// # Examples
/// ```
/// let text = r#"{"name": "tri", "points": [[0, 0], [1, 0], [0, 1]]}"#;
/// let c = symcore::read_points(text, symcore::Format::Json).unwrap();
/// assert_eq!((c.points.len(), c.dim), (3, symcore::Dim::Two));
/// ```
pub fn read_points(text: &str, label_field: Option<&str>) -> Result<PointCloud, FormatError> {
    let v = parse(text)?;
    let (list, dim) = match &v {
        Value::Array(a) => (a, None),
        Value::Object(o) => match o.get("points") {
            Some(Value::Array(a)) => (a, o.get("dim").and_then(Value::as_u64)),
            Some(_) => return Err(structure("`points` must be an array")),
            None if o.contains_key("rings") => {
                return Ok(PointCloud::from_shape(&read_shape_value(&v)?));
            }
            None => return Err(structure("no `points` member")),
        },
        _ => return Err(structure("expected an object with `points`")),
    };
    if list.is_empty() {
        return Err(error_at(NAME, 0, 0, FormatErrorKind::Empty, "no points"));
    }
    let mut pts = Vec::with_capacity(list.len());
    let mut arity = 0;
    for (i, p) in list.iter().enumerate() {
        let (q, a) = position(p, &format!("points[{i}]"))?;
        if i > 0 && a != arity {
            return Err(structure(format!(
                "points[{i}] has {a} coordinates but points[0] has {arity}"
            )));
        }
        arity = a;
        pts.push(q);
    }
    if let Some(d) = dim
        && d as usize != arity
    {
        return Err(structure(format!(
            "`dim` is {d} but the points have {arity} coordinates"
        )));
    }
    let n = pts.len();
    let mut cloud = if arity == 3 {
        PointCloud::spatial(pts)
    } else {
        PointCloud::planar(pts.iter().map(|p| p.truncate()))
    };
    let field = label_field.unwrap_or("labels");
    match v.get(field) {
        Some(l) => cloud.labels = Some(labels(l, field, n)?),
        None if label_field.is_some() => {
            return Err(structure(format!(
                "no `{field}` member to read labels from"
            )));
        }
        None => {}
    }
    Ok(cloud)
}

/// The labels array `v` (member `field`) of a set of `n` points.
fn labels(v: &Value, field: &str, n: usize) -> Result<Vec<String>, FormatError> {
    let Some(list) = v.as_array() else {
        return Err(structure(format!("`{field}` must be an array of strings")));
    };
    if list.len() != n {
        return Err(structure(format!(
            "`{field}` has {} entries for {n} points (a label on some points only)",
            list.len()
        )));
    }
    list.iter()
        .enumerate()
        .map(|(i, l)| match l {
            Value::String(s) => Ok(s.clone()),
            Value::Number(x) if x.is_i64() || x.is_u64() => Ok(x.to_string()),
            other => Err(structure(format!(
                "{field}[{i}]: `{other}` is not a label (a string)"
            ))),
        })
        .collect()
}

fn read_shape_value(v: &Value) -> Result<Shape, FormatError> {
    let Some(rings) = v.get("rings") else {
        if v.get("points").is_some() {
            return Err(error_at(
                NAME,
                0,
                0,
                FormatErrorKind::Unsupported,
                "this JSON holds a point set (`points`), not a shape (`rings`)",
            ));
        }
        return Err(structure("no `rings` member"));
    };
    let Some(rings) = rings.as_array() else {
        return Err(structure("`rings` must be an array"));
    };
    let mut out = Vec::with_capacity(rings.len());
    for (r, ring) in rings.iter().enumerate() {
        let Some(points) = ring.get("points").and_then(Value::as_array) else {
            return Err(structure(format!("rings[{r}]: no `points` array")));
        };
        let closed = match ring.get("closed") {
            None => true,
            Some(Value::Bool(b)) => *b,
            Some(_) => return Err(structure(format!("rings[{r}].closed must be a boolean"))),
        };
        let mut pts = Vec::with_capacity(points.len());
        for (j, p) in points.iter().enumerate() {
            let (q, arity) = position(p, &format!("rings[{r}].points[{j}]"))?;
            if arity == 3 && q.z != 0.0 {
                return Err(error_at(
                    NAME,
                    0,
                    0,
                    FormatErrorKind::Unsupported,
                    format!("rings[{r}].points[{j}]: z = {} in a 2D shape", q.z),
                ));
            }
            pts.push(DVec2::new(q.x, q.y));
        }
        out.push(Ring {
            points: pts,
            closed,
        });
    }
    if out.is_empty() {
        return Err(error_at(NAME, 0, 0, FormatErrorKind::Empty, "no rings"));
    }
    Ok(Shape::new(out))
}

/// Reads a shape (`{"rings": …}`).
pub fn read_shape(text: &str) -> Result<Shape, FormatError> {
    read_shape_value(&parse(text)?)
}

/// A number in JSON (shortest round-trip; non-finite becomes `null`).
fn jnum(x: f64) -> String {
    serde_json::to_string(&x).unwrap_or_else(|_| "null".into())
}

/// Writes a shape as `{"rings": [...]}`, one point per line.
pub fn write_shape(shape: &Shape) -> String {
    let mut out = String::from("{\n \"rings\": [");
    for (r, ring) in shape.rings.iter().enumerate() {
        out.push_str(if r > 0 { ",\n  {" } else { "\n  {" });
        out.push_str(&format!("\"closed\": {}, \"points\": [", ring.closed));
        for (j, p) in ring.points.iter().enumerate() {
            out.push_str(if j > 0 { ",\n   " } else { "\n   " });
            out.push_str(&format!("[{}, {}]", jnum(p.x), jnum(p.y)));
        }
        out.push_str("\n  ]}");
    }
    out.push_str("\n ]\n}\n");
    out
}

/// Writes a point set as `{"dim": 2|3, "points": [...]}`.
pub fn write_points(cloud: &PointCloud) -> String {
    let dim = if cloud.dim == Dim::Three { 3 } else { 2 };
    let mut out = format!("{{\n \"dim\": {dim},\n");
    if let Some(labels) = &cloud.labels {
        let list = serde_json::to_string(labels).unwrap_or_else(|_| "[]".into());
        out.push_str(&format!(" \"labels\": {list},\n"));
    }
    out.push_str(" \"points\": [");
    for (i, p) in cloud.points.iter().enumerate() {
        out.push_str(if i > 0 { ",\n  " } else { "\n  " });
        if dim == 3 {
            out.push_str(&format!("[{}, {}, {}]", jnum(p.x), jnum(p.y), jnum(p.z)));
        } else {
            out.push_str(&format!("[{}, {}]", jnum(p.x), jnum(p.y)));
        }
    }
    out.push_str("\n ]\n}\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read_points_(text: &str) -> Result<PointCloud, FormatError> {
        read_points(text, None)
    }

    #[test]
    fn labels_are_read_and_written() {
        let text = r#"{"points": [[0, 0, 0], [0, 0, 1.128]], "labels": ["C", "O"]}"#;
        let c = read_points_(text).unwrap();
        assert_eq!(c.label(1), Some("O"));
        assert_eq!(read_points_(&write_points(&c)).unwrap(), c);
        let other = r#"{"points": [[0, 0], [1, 0]], "kind": ["a", 7]}"#;
        let c = read_points(other, Some("kind")).unwrap();
        assert_eq!(c.labels, Some(vec!["a".to_string(), "7".into()]));
        assert!(read_points(other, Some("labels")).is_err());
        let short = r#"{"points": [[0, 0], [1, 0]], "labels": ["a"]}"#;
        let e = read_points_(short).unwrap_err();
        assert_eq!(e.kind, FormatErrorKind::Structure);
        assert!(e.message.contains("some points only"), "{e}");
        let bad = r#"{"points": [[0, 0], [1, 0]], "labels": ["a", null]}"#;
        assert!(read_points_(bad).unwrap_err().message.contains("labels[1]"));
    }

    #[test]
    fn errors() {
        let e = read_points_("{\"points\": [[1, 2], [3]]}").unwrap_err();
        assert_eq!(e.kind, FormatErrorKind::Structure);
        assert!(e.message.contains("points[1]"));
        let e = read_points_("{\"points\": [[1, 2],\n [3, 1e999]]}").unwrap_err();
        assert_eq!((e.kind, e.position.line), (FormatErrorKind::NonFinite, 2));
        let e = read_points_("{\"points\": [[1, 2], [3, 4]").unwrap_err();
        assert_eq!(e.kind, FormatErrorKind::Syntax);
        let e = read_points_("{\"points\": [[1, \"a\"]]}").unwrap_err();
        assert_eq!(e.kind, FormatErrorKind::BadNumber);
        let deep = format!("{}{}", "[".repeat(500), "]".repeat(500));
        assert_eq!(
            read_points_(&deep).unwrap_err().kind,
            FormatErrorKind::TooDeep
        );
        assert_eq!(
            read_points_(" \n").unwrap_err().kind,
            FormatErrorKind::Empty
        );
        let e = read_shape("{\"points\": [[1, 2]]}").unwrap_err();
        assert_eq!(e.kind, FormatErrorKind::Unsupported);
    }

    #[test]
    fn shared_point_sets_read() {
        let dir = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../../shared/data/pointsets"
        );
        let mut n = 0;
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_some_and(|e| e == "json") {
                let text = std::fs::read_to_string(&path).unwrap();
                let c = read_points_(&text).unwrap();
                let v: Value = serde_json::from_str(&text).unwrap();
                let want = if v["dim"] == 3 { Dim::Three } else { Dim::Two };
                assert_eq!(c.dim, want, "{path:?}");
                assert_eq!(c.points.len(), v["points"].as_array().unwrap().len());
                assert_eq!(read_points_(&write_points(&c)).unwrap(), c);
                n += 1;
            }
        }
        assert!(n >= 18);
    }
}
